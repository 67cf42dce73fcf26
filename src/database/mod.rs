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
mod shard;

pub use error::{Axis, DbError};
pub use format::{FieldDesc, FieldDtype, FieldScope, FORMAT_VERSION, MAGIC};
pub use identity::check_model;
pub use lambda::{
    flexible_deformation_index, inclination_term, lambda_rms, lambda_rms_bootstrap, ClusterSums,
    LambdaRms, SplitMix64, DEFAULT_BOOTSTRAP_SAMPLES, DEFAULT_BOOTSTRAP_SEED,
};
pub use lookup::{Interpolated, LookupTable};
pub use shard::{merge, Shard};

/// λ of eq. 6 used for the stored M_r unless the builder says otherwise (the paper's 1.5).
pub const DEFAULT_LAMBDA: f64 = 1.5;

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

/// Number of f64 scalars stored per (state, bearing).
pub const N_BEARING_SCALARS: usize = 16;

/// Names and units (ASCII) of the per-bearing f64 scalars, in [`BearingRecord::values`] order.
/// These are the names used in the file's field table and in error messages.
pub const BEARING_SCALARS: [(&str, &str); N_BEARING_SCALARS] = [
    ("k_xx", "N/m"),
    ("k_xy", "N/m"),
    ("k_yx", "N/m"),
    ("k_yy", "N/m"),
    ("c_xx", "N*s/m"),
    ("c_xy", "N*s/m"),
    ("c_yx", "N*s/m"),
    ("c_yy", "N*s/m"),
    ("eps", "1"),
    ("phi", "rad"),
    ("gamma", "rad"),
    ("alpha", "rad"),
    ("q_r", "1"),
    ("m_r", "1"),
    ("p_max", "Pa"),
    ("h_min", "m"),
];

/// Indices in [`BearingRecord::values`] of the angles that are interpolated as directions
/// (φ and α): see [`LookupTable`].
pub(crate) const ANGLE_SCALARS: [usize; 2] = [9, 11];

/// One bearing at one operating state. Units SI; axes and sign conventions as in the crate's
/// coordinate rules (y downward, eq. 5 angles, eq. 16 coefficients).
#[derive(Clone, Debug, PartialEq, serde::Serialize)]
pub struct BearingRecord {
    /// Stiffness K_ij = −∂F_i/∂x_j, row-major `k[i][j]`, i, j ∈ {x, y}, N/m (eq. 16).
    pub k: [[f64; 2]; 2],
    /// Damping C_ij = −∂F_i/∂ẋ_j, row-major, N·s/m (eq. 16).
    pub c: [[f64; 2]; 2],
    /// Eccentricity ratio ε = e/C (eq. 5).
    pub eccentricity: f64,
    /// Attitude angle φ = atan2(η, ξ), rad (eq. 5).
    pub attitude_rad: f64,
    /// Inclination angle γ, rad (eq. 5).
    pub inclination_rad: f64,
    /// Inclination azimuth α, rad (eq. 5).
    pub inclination_azimuth_rad: f64,
    /// Dimensionless inclination term q_r = (L_b / 2C) tan γ (eq. 6).
    pub q_r: f64,
    /// Flexible-deformation index M_r = √(ε² + (λ q_r)²) at the database's λ (eq. 6).
    pub m_r: f64,
    /// Peak film pressure, Pa.
    pub pressure_max_pa: f64,
    /// Minimum film thickness (tilted edges included), m.
    pub film_min_m: f64,
    /// Whether this bearing's entry is valid (equilibrium and coefficient extraction succeeded).
    /// Only meaningful in a converged state; see [`StateRecord::is_valid`].
    pub converged: bool,
}

impl BearingRecord {
    /// An unconverged placeholder: every value NaN, `converged == false`.
    pub fn unconverged() -> BearingRecord {
        BearingRecord::from_values([f64::NAN; N_BEARING_SCALARS], false)
    }

    /// The scalars in [`BEARING_SCALARS`] order.
    pub fn values(&self) -> [f64; N_BEARING_SCALARS] {
        let (k, c) = (&self.k, &self.c);
        [
            k[0][0],
            k[0][1],
            k[1][0],
            k[1][1],
            c[0][0],
            c[0][1],
            c[1][0],
            c[1][1],
            self.eccentricity,
            self.attitude_rad,
            self.inclination_rad,
            self.inclination_azimuth_rad,
            self.q_r,
            self.m_r,
            self.pressure_max_pa,
            self.film_min_m,
        ]
    }

    /// The record from scalars in [`BEARING_SCALARS`] order.
    pub fn from_values(v: [f64; N_BEARING_SCALARS], converged: bool) -> BearingRecord {
        BearingRecord {
            k: [[v[0], v[1]], [v[2], v[3]]],
            c: [[v[4], v[5]], [v[6], v[7]]],
            eccentricity: v[8],
            attitude_rad: v[9],
            inclination_rad: v[10],
            inclination_azimuth_rad: v[11],
            q_r: v[12],
            m_r: v[13],
            pressure_max_pa: v[14],
            film_min_m: v[15],
            converged,
        }
    }

    /// K as an nalgebra matrix (N/m).
    pub fn k_matrix(&self) -> nalgebra::Matrix2<f64> {
        let k = &self.k;
        nalgebra::Matrix2::new(k[0][0], k[0][1], k[1][0], k[1][1])
    }

    /// C as an nalgebra matrix (N·s/m).
    pub fn c_matrix(&self) -> nalgebra::Matrix2<f64> {
        let c = &self.c;
        nalgebra::Matrix2::new(c[0][0], c[0][1], c[1][0], c[1][1])
    }
}

/// One operating state (F_a, Ω_j): the coupled equilibrium's outcome and its four (n) bearings.
#[derive(Clone, Debug, PartialEq, serde::Serialize)]
pub struct StateRecord {
    /// Whether the coupled equilibrium converged (eq. 14 residual below tolerance).
    pub converged: bool,
    /// Newton iterations used.
    pub iterations: u32,
    /// Final relative equilibrium residual (eq. 14), dimensionless.
    pub residual: f64,
    /// One record per bearing, in the database's bearing order.
    pub bearings: Vec<BearingRecord>,
}

impl StateRecord {
    /// An unconverged placeholder with `n_bearings` NaN bearings, 0 iterations, NaN residual.
    pub fn unconverged(n_bearings: usize) -> StateRecord {
        StateRecord {
            converged: false,
            iterations: 0,
            residual: f64::NAN,
            bearings: vec![BearingRecord::unconverged(); n_bearings],
        }
    }

    /// Whether bearing `b`'s entry is a directly converged one: the state converged *and* the
    /// bearing's own flag is set. Only valid entries enter statistics; others are filled.
    pub fn is_valid(&self, b: usize) -> bool {
        self.converged && self.bearings.get(b).is_some_and(|r| r.converged)
    }
}

/// What a database is about: rig, λ of the stored M_r, bearing names, free description.
#[derive(Clone, Debug, PartialEq, serde::Serialize)]
pub struct DatabaseMeta {
    /// [`rig_fingerprint`] of the rig's canonical model text.
    pub fingerprint: u64,
    /// λ of eq. 6 used for the stored M_r (finite, > 0).
    pub lambda: f64,
    /// Bearing names (1–255 bytes each, distinct), e.g. `J1 … J4`.
    pub bearing_names: Vec<String>,
    /// Free text (builder version, Reynolds grid, tolerances …), < 16 MiB.
    pub description: String,
}

impl DatabaseMeta {
    /// Metadata with λ = [`DEFAULT_LAMBDA`] and an empty description.
    pub fn new(fingerprint: u64, bearing_names: Vec<String>) -> DatabaseMeta {
        DatabaseMeta {
            fingerprint,
            lambda: DEFAULT_LAMBDA,
            bearing_names,
            description: String::new(),
        }
    }

    fn validate(&self) -> Result<(), DbError> {
        if crate::limits::check_lambda("λ", self.lambda).is_err() {
            return Err(DbError::BadLambda(self.lambda));
        }
        let bad = |what: String| Err(DbError::BadBearingNames { what });
        if self.bearing_names.is_empty() {
            return bad("no bearings".into());
        }
        check_bearing_count(self.bearing_names.len() as u64)?;
        let mut seen = std::collections::HashSet::with_capacity(self.bearing_names.len());
        for (b, name) in self.bearing_names.iter().enumerate() {
            if name.is_empty() || name.len() > crate::limits::MAX_NAME_BYTES {
                return bad(format!(
                    "name {b} must be 1–{} bytes",
                    crate::limits::MAX_NAME_BYTES
                ));
            }
            if !seen.insert(name.as_str()) {
                return bad(format!("`{name}` repeated"));
            }
        }
        if self.description.len() >= 1 << 24 {
            return Err(DbError::DescriptionTooLong {
                len: self.description.len(),
            });
        }
        Ok(())
    }
}

/// [`DbError::TooLarge`] beyond [`crate::limits::MAX_SUPPORTS`] bearings.
pub(crate) fn check_bearing_count(n: u64) -> Result<(), DbError> {
    crate::limits::check_count(
        "bearing count",
        u128::from(n),
        crate::limits::MAX_SUPPORTS,
        "",
    )
    .map_err(DbError::TooLarge)
}

/// [`DbError::TooLarge`] if an axis, the cells or the (cell, bearing) entries of a database
/// exceed docs/limits.md (checked before anything is allocated).
pub(crate) fn check_dimensions(
    n_loads: u64,
    n_speeds: u64,
    n_cells: u64,
    n_bearings: u64,
) -> Result<(), DbError> {
    use crate::limits::{check_count, MAX_AXIS_POINTS, MAX_CELLS, MAX_DB_ENTRIES};
    let hint = "split the build into several databases";
    check_bearing_count(n_bearings)?;
    check_count("load count", n_loads.into(), MAX_AXIS_POINTS, hint)
        .and_then(|()| check_count("speed count", n_speeds.into(), MAX_AXIS_POINTS, hint))
        .and_then(|()| {
            check_count(
                "cell count (loads × speeds)",
                n_cells.into(),
                MAX_CELLS,
                hint,
            )
        })
        .and_then(|()| {
            check_count(
                "entry count (cells × bearings)",
                u128::from(n_cells) * u128::from(n_bearings),
                MAX_DB_ENTRIES,
                hint,
            )
        })
        .map_err(DbError::TooLarge)
}

/// The load × speed coefficient database (or one shard of it).
///
/// Cells are indexed `(i_load, i_speed)`. A shard database holds only the cells its
/// [`Shard`] owns. Records are kept exactly as set or decoded (unconverged entries may hold
/// NaN); the fill rule is applied by [`LookupTable::new`], never written back.
#[derive(Clone, Debug, PartialEq)]
pub struct Database {
    meta: DatabaseMeta,
    loads: Vec<f64>,
    speeds: Vec<f64>,
    shard: Shard,
    /// Owned cells, slot = i_load · n_columns + column position.
    states: Vec<StateRecord>,
}

/// Checks an axis: non-empty, finite, strictly increasing, < 2^32 values.
pub(crate) fn validate_axis(axis: Axis, values: &[f64]) -> Result<(), DbError> {
    if values.is_empty() {
        return Err(DbError::EmptyAxis { axis });
    }
    if values.len() > u32::MAX as usize {
        return Err(DbError::BadCounts {
            what: format!("{axis} axis longer than 2^32 − 1"),
        });
    }
    for (index, &value) in values.iter().enumerate() {
        if !value.is_finite() {
            return Err(DbError::NonFiniteAxis { axis, index });
        }
        if index > 0 && value <= values[index - 1] {
            return Err(DbError::NonMonotonicAxis {
                axis,
                index,
                previous: values[index - 1],
                value,
            });
        }
    }
    Ok(())
}

impl Database {
    /// An empty full database (every cell unconverged) over `loads` (N) × `speeds` (rpm).
    ///
    /// Both axes must be non-empty, finite and strictly increasing; λ finite and positive;
    /// bearing names 1–255 bytes and distinct.
    pub fn new(meta: DatabaseMeta, loads: Vec<f64>, speeds: Vec<f64>) -> Result<Database, DbError> {
        Database::new_shard(meta, loads, speeds, Shard::FULL)
    }

    /// An empty shard: only the cells `shard` owns ([`Shard::owns`]); `shard.count` must not
    /// exceed the number of speeds.
    pub fn new_shard(
        meta: DatabaseMeta,
        loads: Vec<f64>,
        speeds: Vec<f64>,
        shard: Shard,
    ) -> Result<Database, DbError> {
        meta.validate()?;
        validate_axis(Axis::Load, &loads)?;
        validate_axis(Axis::Speed, &speeds)?;
        let shard = Shard::new(shard.index, shard.count)?;
        shard.check_grid(speeds.len())?;
        let n = loads.len() * shard.n_columns(speeds.len());
        check_dimensions(
            loads.len() as u64,
            speeds.len() as u64,
            n as u64,
            meta.bearing_names.len() as u64,
        )?;
        let states = vec![StateRecord::unconverged(meta.bearing_names.len()); n];
        Ok(Database {
            meta,
            loads,
            speeds,
            shard,
            states,
        })
    }

    /// Assembles a database from decoded parts (slots already in order, lengths checked).
    pub(crate) fn from_parts(
        meta: DatabaseMeta,
        loads: Vec<f64>,
        speeds: Vec<f64>,
        shard: Shard,
        states: Vec<StateRecord>,
    ) -> Database {
        Database {
            meta,
            loads,
            speeds,
            shard,
            states,
        }
    }

    /// Metadata.
    pub fn meta(&self) -> &DatabaseMeta {
        &self.meta
    }

    /// Replaces the free-text description (< 16 MiB).
    pub fn set_description(&mut self, description: String) -> Result<(), DbError> {
        if description.len() >= 1 << 24 {
            return Err(DbError::DescriptionTooLong {
                len: description.len(),
            });
        }
        self.meta.description = description;
        Ok(())
    }

    /// The load axis F_a, N.
    pub fn loads(&self) -> &[f64] {
        &self.loads
    }

    /// The speed axis Ω_j, rpm.
    pub fn speeds(&self) -> &[f64] {
        &self.speeds
    }

    /// The shard this database holds (`0/1` for a full database).
    pub fn shard(&self) -> Shard {
        self.shard
    }

    /// Number of loads.
    pub fn n_loads(&self) -> usize {
        self.loads.len()
    }

    /// Number of speeds.
    pub fn n_speeds(&self) -> usize {
        self.speeds.len()
    }

    /// Number of bearings.
    pub fn n_bearings(&self) -> usize {
        self.meta.bearing_names.len()
    }

    /// Number of cells held (all of them for a full database, the owned ones for a shard).
    pub fn n_cells(&self) -> usize {
        self.states.len()
    }

    fn n_columns(&self) -> usize {
        self.shard.n_columns(self.speeds.len())
    }

    /// Storage slot of a held cell (`None` outside the grid or not owned).
    pub(crate) fn slot(&self, i_load: usize, i_speed: usize) -> Option<usize> {
        if i_load >= self.loads.len() || i_speed >= self.speeds.len() {
            return None;
        }
        let p = self.shard.column_position(i_speed)?;
        Some(i_load * self.n_columns() + p)
    }

    /// The cell `(i_load, i_speed)` of a held slot.
    pub(crate) fn cell_of_slot(&self, slot: usize) -> (usize, usize) {
        let nc = self.n_columns();
        (slot / nc, (slot % nc) * self.shard.count + self.shard.index)
    }

    /// The state of cell (`i_load`, `i_speed`), `None` outside the grid or not owned.
    pub fn state(&self, i_load: usize, i_speed: usize) -> Option<&StateRecord> {
        self.slot(i_load, i_speed).map(|s| &self.states[s])
    }

    /// Stores the solved state of cell (`i_load`, `i_speed`).
    ///
    /// Errors: [`DbError::CellOutOfRange`], [`DbError::NotOwned`] (shard),
    /// [`DbError::BearingCountMismatch`], and [`DbError::NonFinite`] if the state is converged
    /// and its residual, or any value of a converged bearing, is NaN or infinite (such a
    /// record could not be decoded again).
    pub fn set_state(
        &mut self,
        i_load: usize,
        i_speed: usize,
        state: StateRecord,
    ) -> Result<(), DbError> {
        if i_load >= self.loads.len() || i_speed >= self.speeds.len() {
            return Err(DbError::CellOutOfRange {
                i_load,
                i_speed,
                n_loads: self.loads.len(),
                n_speeds: self.speeds.len(),
            });
        }
        let slot = self
            .slot(i_load, i_speed)
            .ok_or_else(|| DbError::NotOwned {
                i_load,
                i_speed,
                shard: self.shard.to_string(),
            })?;
        if state.bearings.len() != self.n_bearings() {
            return Err(DbError::BearingCountMismatch {
                expected: self.n_bearings(),
                found: state.bearings.len(),
            });
        }
        check_finite(&state, i_load, i_speed)?;
        self.states[slot] = state;
        Ok(())
    }

    /// The held cells `(i_load, i_speed, state)` in storage order (load-major).
    pub fn cells(&self) -> impl Iterator<Item = (usize, usize, &StateRecord)> + '_ {
        self.states.iter().enumerate().map(|(s, st)| {
            let (i, j) = self.cell_of_slot(s);
            (i, j, st)
        })
    }

    /// The states in storage order (what the file stores), for the format and lookup code.
    pub(crate) fn states_slice(&self) -> &[StateRecord] {
        &self.states
    }

    /// Number of held states whose coupled equilibrium converged.
    pub fn converged_states(&self) -> usize {
        self.states.iter().filter(|s| s.converged).count()
    }

    /// Converged states / held states (a shard counts only its own cells).
    pub fn converged_fraction(&self) -> f64 {
        self.converged_states() as f64 / self.states.len() as f64
    }

    /// Number of valid (state converged and bearing converged) entries of bearing `b`.
    pub fn valid_entries(&self, b: usize) -> usize {
        self.states.iter().filter(|s| s.is_valid(b)).count()
    }

    /// The held part of this database that `shard` owns, as a shard database (this database
    /// must be full). Used to write shards and in tests; a builder normally starts from
    /// [`Database::new_shard`].
    pub fn extract_shard(&self, shard: Shard) -> Result<Database, DbError> {
        if !self.shard.is_full() {
            return Err(DbError::IncompleteDatabase {
                shard: self.shard.to_string(),
            });
        }
        let mut out = Database::new_shard(
            self.meta.clone(),
            self.loads.clone(),
            self.speeds.clone(),
            shard,
        )?;
        for (i, j) in shard.cells(self.n_loads(), self.n_speeds()) {
            let s = self.states[self.slot(i, j).expect("full database holds every cell")].clone();
            let slot = out.slot(i, j).expect("shard owns its cells");
            out.states[slot] = s;
        }
        Ok(out)
    }

    /// Builds the lookup table (applies the fill rule); the database must be full.
    pub fn lookup_table(&self) -> Result<LookupTable, DbError> {
        LookupTable::new(self)
    }

    /// Per-state sums for λ_RMS (one cluster per converged state with ≥ 1 valid bearing).
    pub fn lambda_clusters(&self) -> Vec<ClusterSums> {
        self.states
            .iter()
            .filter_map(|s| {
                let mut c = ClusterSums::default();
                for (b, r) in s.bearings.iter().enumerate() {
                    if s.is_valid(b) {
                        c.sum_eps2 += r.eccentricity * r.eccentricity;
                        c.sum_qr2 += r.q_r * r.q_r;
                        c.n_pairs += 1;
                    }
                }
                (c.n_pairs > 0).then_some(c)
            })
            .collect()
    }

    /// λ_RMS over the valid (state, bearing) pairs with an `n_samples` cluster-bootstrap 95 %
    /// percentile CI from `seed` (see [`lambda_rms_bootstrap`]).
    pub fn lambda_rms(&self, n_samples: usize, seed: u64) -> Result<LambdaRms, DbError> {
        lambda_rms_bootstrap(&self.lambda_clusters(), n_samples, seed)
    }
}

/// [`DbError::NonFinite`] for the first non-finite value of a converged state.
pub(crate) fn check_finite(
    state: &StateRecord,
    i_load: usize,
    i_speed: usize,
) -> Result<(), DbError> {
    if !state.converged {
        return Ok(());
    }
    let err = |field: &str, bearing| DbError::NonFinite {
        field: field.to_string(),
        i_load,
        i_speed,
        bearing,
    };
    if !state.residual.is_finite() {
        return Err(err("residual", None));
    }
    for (b, r) in state.bearings.iter().enumerate() {
        if !r.converged {
            continue;
        }
        if let Some(f) = r.values().iter().position(|v| !v.is_finite()) {
            return Err(err(BEARING_SCALARS[f].0, Some(b)));
        }
    }
    Ok(())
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
