//! The offline load × speed coefficient database (paper §2.4 end, §2.6 end).
//!
//! For every operating state — end load F_a (N) × rotational speed Ω_j (rpm) — the builder
//! stores, per bearing, the coupled equilibrium attitude (ε, φ, γ, α), the inclination term
//! q_r and flexible-deformation index M_r of eq. 6, p_max, h_min and the eight dynamic
//! coefficients K, C of eq. 16, plus per state the convergence flag, Newton iterations and the
//! relative residual of eq. 14. The online analyses interpolate K and C bilinearly in (F, Ω)
//! ([`LookupTable`]); M_r is post-processing only and never an interpolation variable.
//!
//! * [`Database`] — the data model: axes, records, statistics; [`Database::to_bytes`] /
//!   [`Database::from_bytes`] implement the binary format of `docs/database-format.md`
//!   (works on `&[u8]`, so also in wasm).
//! * [`LookupTable`] — the fill rule for unconverged entries and the bilinear lookup.
//! * [`LambdaRms`] — λ_RMS by global RMS balancing with a cluster-bootstrap CI.
//! * [`Shard`], [`merge`] — sharded builds.
//!
//! A builder creates `Database::new(meta, loads, speeds)` (or [`Database::new_shard`]), then
//! calls [`Database::set_state`] for each solved cell; cells never set stay unconverged.

pub mod build;
mod error;
mod format;
mod identity;
mod lambda;
mod lookup;
mod merge;
mod records;
mod shard;
mod table;

pub use error::{Axis, DbError};
pub use format::{FieldDesc, FieldDtype, FieldScope, FORMAT_VERSION, MAGIC};
pub use identity::check_model;
pub use lambda::{
    flexible_deformation_index, inclination_term, lambda_rms, lambda_rms_bootstrap, ClusterSums,
    LambdaRms, SplitMix64, DEFAULT_BOOTSTRAP_SAMPLES, DEFAULT_BOOTSTRAP_SEED,
};
pub use lookup::{Interpolated, LookupTable};
pub use merge::merge;
pub use records::{BearingRecord, StateRecord, BEARING_SCALARS, N_BEARING_SCALARS};
pub use shard::Shard;
pub use table::{Database, DatabaseMeta, DEFAULT_LAMBDA};

/// The rig fingerprint: 64-bit FNV-1a of the UTF-8 bytes of the canonical model text.
///
/// FNV-1a 64: `h = 0xcbf29ce484222325`; for each byte `h = (h ^ byte) · 0x100000001b3`
/// (wrapping). No normalisation is applied here: the caller passes the model's canonical text
/// (for instance the parsed model re-serialised), so that comments or formatting of a user's
/// file do not change the fingerprint but any change of a value does. It identifies a rig; it
/// is not a cryptographic hash.
pub fn rig_fingerprint(canonical_model_text: &str) -> u64 {
    let mut h: u64 = 0xcbf2_9ce4_8422_2325;
    for &byte in canonical_model_text.as_bytes() {
        h ^= u64::from(byte);
        h = h.wrapping_mul(0x0000_0100_0000_01b3);
    }
    h
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn fnv1a_test_vectors() {
        // Reference values of the FNV-1a 64-bit hash (Fowler/Noll/Vo test suite).
        assert_eq!(rig_fingerprint(""), 0xcbf2_9ce4_8422_2325);
        assert_eq!(rig_fingerprint("a"), 0xaf63_dc4c_8601_ec8c);
        assert_eq!(rig_fingerprint("foobar"), 0x8594_4171_f739_67e8);
    }

    fn meta() -> DatabaseMeta {
        DatabaseMeta::new(7, vec!["J1".into(), "J2".into()])
    }

    #[test]
    fn new_validates_axes_and_meta() {
        let ok = |l: Vec<f64>, s: Vec<f64>| Database::new(meta(), l, s);
        assert!(matches!(
            ok(vec![], vec![1.0]),
            Err(DbError::EmptyAxis { axis: Axis::Load })
        ));
        assert!(matches!(
            ok(vec![0.0, 1.0], vec![1.0, f64::NAN]),
            Err(DbError::NonFiniteAxis {
                axis: Axis::Speed,
                index: 1
            })
        ));
        assert!(matches!(
            ok(vec![0.0, 1.0, 1.0], vec![1.0]),
            Err(DbError::NonMonotonicAxis {
                axis: Axis::Load,
                index: 2,
                ..
            })
        ));
        let mut m = meta();
        m.lambda = 0.0;
        assert!(matches!(
            Database::new(m, vec![0.0], vec![1.0]),
            Err(DbError::BadLambda(_))
        ));
        let mut m = meta();
        m.bearing_names = vec!["J1".into(), "J1".into()];
        assert!(matches!(
            Database::new(m, vec![0.0], vec![1.0]),
            Err(DbError::BadBearingNames { .. })
        ));
    }

    #[test]
    fn set_state_checks_cell_count_and_finiteness() {
        let mut db = Database::new(meta(), vec![0.0, 10.0], vec![1000.0, 2000.0, 3000.0]).unwrap();
        let mut s = StateRecord::unconverged(2);
        assert!(matches!(
            db.set_state(2, 0, s.clone()),
            Err(DbError::CellOutOfRange { .. })
        ));
        assert!(matches!(
            db.set_state(0, 0, StateRecord::unconverged(3)),
            Err(DbError::BearingCountMismatch {
                expected: 2,
                found: 3
            })
        ));
        // NaN is fine in an unconverged state …
        db.set_state(1, 2, s.clone()).unwrap();
        // … but not in a converged bearing of a converged state.
        s.converged = true;
        s.residual = 1e-9;
        s.bearings[1] = BearingRecord::from_values([1.0; N_BEARING_SCALARS], true);
        s.bearings[1].c[1][0] = f64::INFINITY;
        assert_eq!(
            db.set_state(1, 2, s.clone()),
            Err(DbError::NonFinite {
                field: "c_yx".into(),
                i_load: 1,
                i_speed: 2,
                bearing: Some(1)
            })
        );
        s.bearings[1].c[1][0] = 2.0;
        db.set_state(1, 2, s.clone()).unwrap();
        // (NaN ≠ NaN, so compare the converged bearing and the state's own fields.)
        let stored = db.state(1, 2).unwrap();
        assert_eq!(stored.bearings[1], s.bearings[1]);
        assert!(stored.converged && stored.residual == 1e-9);
        assert_eq!(db.converged_states(), 1);
        assert!((db.converged_fraction() - 1.0 / 6.0).abs() < 1e-15);
        assert_eq!(db.valid_entries(0), 0);
        assert_eq!(db.valid_entries(1), 1);
    }

    #[test]
    fn shard_database_holds_only_owned_cells() {
        let shard = Shard::new(1, 2).unwrap();
        let mut db = Database::new_shard(
            meta(),
            vec![0.0, 10.0],
            vec![1.0, 2.0, 3.0, 4.0, 5.0],
            shard,
        )
        .unwrap();
        assert_eq!(db.n_cells(), 4);
        assert!(matches!(
            db.set_state(0, 2, StateRecord::unconverged(2)),
            Err(DbError::NotOwned { .. })
        ));
        db.set_state(1, 3, StateRecord::unconverged(2)).unwrap();
        let cells: Vec<(usize, usize)> = db.cells().map(|(i, j, _)| (i, j)).collect();
        assert_eq!(cells, vec![(0, 1), (0, 3), (1, 1), (1, 3)]);
        assert!(matches!(
            Database::new_shard(
                meta(),
                vec![0.0],
                vec![1.0, 2.0],
                Shard { index: 2, count: 3 }
            ),
            Err(DbError::BadShard { .. })
        ));
    }

    #[test]
    fn record_values_round_trip() {
        let v: [f64; N_BEARING_SCALARS] = std::array::from_fn(|i| i as f64 + 0.5);
        let r = BearingRecord::from_values(v, true);
        assert_eq!(r.values(), v);
        assert_eq!(r.k[0][1], 1.5);
        assert_eq!(r.k_matrix()[(0, 1)], 1.5);
        assert_eq!(r.c_matrix()[(1, 0)], 6.5);
        assert_eq!(r.film_min_m, 15.5);
    }
}
