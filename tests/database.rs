#![cfg(not(target_arch = "wasm32"))]
//! The coefficient database: binary format round trip and corruption classes (with proptest
//! fuzzing of truncations, bit flips and CRC-valid mutations), bilinear lookup, the fill rule,
//! λ_RMS with its cluster bootstrap on synthetic data, and shard split + merge.

use proptest::prelude::*;
use rotorlab::database::{
    lambda_rms, lambda_rms_bootstrap, merge, rig_fingerprint, Axis, BearingRecord, ClusterSums,
    Database, DatabaseMeta, DbError, FieldDtype, Shard, SplitMix64, StateRecord, BEARING_SCALARS,
    MAGIC, N_BEARING_SCALARS,
};
use std::sync::OnceLock;

// ---------------------------------------------------------------------------------------
// Synthetic databases
// ---------------------------------------------------------------------------------------

fn names(nb: usize) -> Vec<String> {
    (1..=nb).map(|b| format!("J{b}")).collect()
}

fn meta(nb: usize) -> DatabaseMeta {
    let mut m = DatabaseMeta::new(rig_fingerprint("synthetic rig"), names(nb));
    m.description = "synthetic test database".into();
    m
}

/// Non-uniform axes (so that interpolation weights are not all ½).
fn axes(nl: usize, ns: usize) -> (Vec<f64>, Vec<f64>) {
    let loads = (0..nl)
        .map(|i| 30.0 * (i as f64 / (nl - 1).max(1) as f64).powf(1.3))
        .collect();
    let speeds = (0..ns)
        .map(|j| 1000.0 + 7000.0 * (j as f64 / (ns - 1).max(1) as f64).powf(0.8))
        .collect();
    (loads, speeds)
}

/// Random values with some unconverged states and bearings; unconverged entries hold NaN,
/// garbage or odd bit patterns (negative zero, subnormals, NaN payloads) to test bit-exactness.
fn random_db(nl: usize, ns: usize, nb: usize, seed: u64) -> Database {
    let (loads, speeds) = axes(nl, ns);
    let mut db = Database::new(meta(nb), loads, speeds).unwrap();
    let mut rng = SplitMix64::new(seed);
    for i in 0..nl {
        for j in 0..ns {
            let converged = rng.next_f64() > 0.15;
            let bearings = (0..nb)
                .map(|_| {
                    let ok = rng.next_f64() > 0.05;
                    let mut v: [f64; N_BEARING_SCALARS] =
                        std::array::from_fn(|_| (rng.next_f64() - 0.3) * 1e6);
                    if !(converged && ok) {
                        let odd = [
                            f64::NAN,
                            f64::from_bits(0x7ff8_dead_beef_0001),
                            -0.0,
                            f64::from_bits(1),
                            f64::NEG_INFINITY,
                        ];
                        for x in v.iter_mut() {
                            *x = odd[rng.below(odd.len() as u64) as usize];
                        }
                    }
                    BearingRecord::from_values(v, ok)
                })
                .collect();
            let state = StateRecord {
                converged,
                iterations: rng.below(60) as u32,
                residual: if converged {
                    rng.next_f64() * 1e-8
                } else {
                    f64::NAN
                },
                bearings,
            };
            db.set_state(i, j, state).unwrap();
        }
    }
    db
}

/// Every entry converged, every scalar k of bearing b the bilinear function
/// a + b₁F + b₂Ω + b₃FΩ (coefficients depending on k and b).
fn coeff(k: usize, b: usize) -> [f64; 4] {
    let x = (k * 7 + b * 3) as f64;
    [1.0 + x, 0.5 - 0.03 * x, 2e-3 * (x - 4.0), 1e-5 * (x + 1.0)]
}

fn bilinear_value(k: usize, b: usize, f: f64, w: f64) -> f64 {
    let c = coeff(k, b);
    c[0] + c[1] * f + c[2] * w + c[3] * f * w
}

/// Rounding tolerance for reproducing `bilinear_value(k, b, ·, ·)` on the grid: 64 ulp of the
/// largest |term| over the axes' range (values are sums of four terms, interpolation combines
/// four such corner values with weights summing to 1; a few ulp of the term scale is the
/// expected error, 64 leaves margin yet is ~10^10 below any interpolation mistake).
fn rounding_tol(k: usize, b: usize) -> f64 {
    let c = coeff(k, b);
    let scale = c[0].abs() + 30.0 * c[1].abs() + 8000.0 * c[2].abs() + 240_000.0 * c[3].abs();
    64.0 * f64::EPSILON * scale
}

fn bilinear_db(nl: usize, ns: usize, nb: usize) -> Database {
    let (loads, speeds) = axes(nl, ns);
    let mut db = Database::new(meta(nb), loads.clone(), speeds.clone()).unwrap();
    for (i, &f) in loads.iter().enumerate() {
        for (j, &w) in speeds.iter().enumerate() {
            let bearings = (0..nb)
                .map(|b| {
                    BearingRecord::from_values(
                        std::array::from_fn(|k| bilinear_value(k, b, f, w)),
                        true,
                    )
                })
                .collect();
            db.set_state(
                i,
                j,
                StateRecord {
                    converged: true,
                    iterations: 5,
                    residual: 1e-10,
                    bearings,
                },
            )
            .unwrap();
        }
    }
    db
}

fn same_bits(a: &Database, b: &Database) -> bool {
    let cells_a: Vec<_> = a.cells().collect();
    let cells_b: Vec<_> = b.cells().collect();
    cells_a.len() == cells_b.len()
        && cells_a
            .iter()
            .zip(&cells_b)
            .all(|((ia, ja, sa), (ib, jb, sb))| {
                ia == ib
                    && ja == jb
                    && sa.converged == sb.converged
                    && sa.iterations == sb.iterations
                    && sa.residual.to_bits() == sb.residual.to_bits()
                    && sa.bearings.iter().zip(&sb.bearings).all(|(ra, rb)| {
                        ra.converged == rb.converged
                            && ra
                                .values()
                                .iter()
                                .zip(rb.values())
                                .all(|(x, y)| x.to_bits() == y.to_bits())
                    })
            })
}

// ---------------------------------------------------------------------------------------
// Byte-level helpers following docs/database-format.md
// ---------------------------------------------------------------------------------------

fn fix_crc(bytes: &mut [u8]) {
    let n = bytes.len();
    let crc = crc32fast::hash(&bytes[..n - 4]);
    bytes[n - 4..].copy_from_slice(&crc.to_le_bytes());
}

fn u32_at(bytes: &[u8], o: usize) -> u32 {
    u32::from_le_bytes(bytes[o..o + 4].try_into().unwrap())
}

fn u64_at(bytes: &[u8], o: usize) -> u64 {
    u64::from_le_bytes(bytes[o..o + 8].try_into().unwrap())
}

/// Byte offsets of the speed axis and of the payload, from the documented layout.
fn offsets(bytes: &[u8]) -> (usize, usize) {
    let n_bearings = u32_at(bytes, 44) as usize;
    let n_loads = u32_at(bytes, 48) as usize;
    let desc_len = u32_at(bytes, 64) as usize;
    let payload_len = u64_at(bytes, 68) as usize;
    let mut o = 76 + desc_len;
    for _ in 0..n_bearings {
        o += 1 + bytes[o] as usize;
    }
    let speeds = o + 8 * n_loads;
    (speeds, bytes.len() - 4 - payload_len)
}

// ---------------------------------------------------------------------------------------
// Round trip
// ---------------------------------------------------------------------------------------

#[test]
fn round_trip_is_bit_exact() {
    for (nl, ns, nb, seed) in [(1, 1, 1, 1), (3, 4, 2, 2), (7, 5, 4, 3), (31, 71, 4, 4)] {
        let db = random_db(nl, ns, nb, seed);
        let bytes = db.to_bytes();
        let back = Database::from_bytes(&bytes).unwrap();
        assert!(same_bits(&db, &back), "{nl}×{ns}×{nb}");
        assert_eq!(back.to_bytes(), bytes);
        assert_eq!(back.meta(), db.meta());
        assert_eq!(back.loads(), db.loads());
        assert_eq!(back.speeds(), db.speeds());
        assert_eq!(back.converged_states(), db.converged_states());
    }
}

#[test]
fn header_follows_the_documented_layout() {
    let db = random_db(3, 4, 2, 9);
    let bytes = db.to_bytes();
    assert_eq!(&bytes[0..8], b"\x89RLDB\r\n\x1a");
    assert_eq!(MAGIC, *b"\x89RLDB\r\n\x1a");
    assert_eq!(u32_at(&bytes, 8), 1);
    assert_eq!(u64_at(&bytes, 12), bytes.len() as u64);
    assert_eq!(u64_at(&bytes, 20), rig_fingerprint("synthetic rig"));
    assert_eq!(f64::from_le_bytes(bytes[28..36].try_into().unwrap()), 1.5);
    assert_eq!((u32_at(&bytes, 36), u32_at(&bytes, 40)), (0, 1));
    assert_eq!(
        (u32_at(&bytes, 44), u32_at(&bytes, 48), u32_at(&bytes, 52)),
        (2, 3, 4)
    );
    assert_eq!(u32_at(&bytes, 56), 12);
    assert_eq!(u32_at(&bytes, 60), 20);
    assert_eq!(u32_at(&bytes, 64) as usize, db.meta().description.len());
    let (speeds_at, payload_at) = offsets(&bytes);
    assert_eq!(payload_at % 8, 0);
    for (j, &w) in db.speeds().iter().enumerate() {
        let o = speeds_at + 8 * j;
        assert_eq!(f64::from_le_bytes(bytes[o..o + 8].try_into().unwrap()), w);
    }
    // Element 5 (record 2, bearing 1) of `k_xy` where the field table says it is.
    let f = db
        .field_table()
        .into_iter()
        .find(|f| f.name == "k_xy")
        .unwrap();
    assert_eq!(
        (f.unit.as_str(), f.dtype, f.stride),
        ("N/m", FieldDtype::F64, 8)
    );
    let o = payload_at + f.offset as usize + 5 * 8;
    let v = f64::from_le_bytes(bytes[o..o + 8].try_into().unwrap());
    let cell = db.cells().nth(2).unwrap().2;
    assert_eq!(v.to_bits(), cell.bearings[1].k[0][1].to_bits());
    let crc = u32_at(&bytes, bytes.len() - 4);
    assert_eq!(crc, crc32fast::hash(&bytes[..bytes.len() - 4]));
}

#[test]
fn shipped_grid_size_fits_the_budget() {
    // 31 loads × 71 speeds × 4 bearings in f64, sized by the formula of
    // docs/database-format.md: align8(76 + description + Σ(1 + name) + 8 (N_F + N_Ω)
    // + field table) + N_cells (8 + 4 + 1) + N_cells N_b (16 · 8 + 1) + 4.
    let db = random_db(31, 71, 4, 5);
    let bytes = db.to_bytes();
    let table: usize = db
        .field_table()
        .iter()
        .map(|f| 2 + f.name.len() + f.unit.len() + 2 + 8 + 4)
        .sum();
    assert_eq!(table, 477);
    let header = 76 + db.meta().description.len() + 4 * 3 + 8 * (31 + 71) + table;
    let payload = 2201 * (8 + 4 + 1) + 8804 * (16 * 8 + 1);
    assert_eq!(bytes.len(), header.div_ceil(8) * 8 + payload + 4);
    assert!(bytes.len() < 1_170_000);
}

// ---------------------------------------------------------------------------------------
// Corruption classes: each yields its own error
// ---------------------------------------------------------------------------------------

fn decode(bytes: &[u8]) -> DbError {
    Database::from_bytes(bytes).expect_err("corrupt database decoded")
}

#[test]
fn each_corruption_class_has_its_own_error() {
    let db = random_db(3, 4, 2, 11);
    let good = db.to_bytes();
    let (speeds_at, payload_at) = offsets(&good);

    // Truncated (also inside the preamble, and an empty buffer).
    for n in [0, 5, 8, 19, 20, 75, good.len() - 1] {
        assert!(
            matches!(decode(&good[..n]), DbError::Truncated { .. }),
            "prefix of {n}: {:?}",
            decode(&good[..n])
        );
    }
    assert_eq!(
        decode(&good[..100]),
        DbError::Truncated {
            needed: good.len() as u64,
            available: 100
        }
    );

    // Bad magic.
    let mut b = good.clone();
    b[3] ^= 0x20;
    assert!(matches!(decode(&b), DbError::BadMagic { .. }));
    assert!(matches!(decode(b"PK\x03\x04"), DbError::BadMagic { .. }));

    // Unsupported version.
    let mut b = good.clone();
    b[8..12].copy_from_slice(&2u32.to_le_bytes());
    assert_eq!(
        decode(&b),
        DbError::UnsupportedVersion {
            found: 2,
            supported: 1
        }
    );

    // Trailing bytes.
    let mut b = good.clone();
    b.push(0);
    assert_eq!(decode(&b), DbError::TrailingBytes { extra: 1 });

    // Checksum mismatch: a payload bit, a header bit, the CRC itself.
    for at in [payload_at + 17, 30, good.len() - 2] {
        let mut b = good.clone();
        b[at] ^= 0x04;
        assert!(
            matches!(decode(&b), DbError::ChecksumMismatch { .. }),
            "byte {at}"
        );
    }

    // Non-monotonic axis (CRC made valid so the content check is reached).
    let mut b = good.clone();
    let (a, c) = (speeds_at + 8, speeds_at + 16);
    let tmp: Vec<u8> = b[a..a + 8].to_vec();
    b.copy_within(c..c + 8, a);
    b[c..c + 8].copy_from_slice(&tmp);
    fix_crc(&mut b);
    assert!(matches!(
        decode(&b),
        DbError::NonMonotonicAxis {
            axis: Axis::Speed,
            index: 2,
            ..
        }
    ));

    // Non-finite axis value.
    let mut b = good.clone();
    b[speeds_at..speeds_at + 8].copy_from_slice(&f64::NAN.to_le_bytes());
    fix_crc(&mut b);
    assert_eq!(
        decode(&b),
        DbError::NonFiniteAxis {
            axis: Axis::Speed,
            index: 0
        }
    );

    // Non-finite value in a converged entry: names field, cell and bearing.
    let (slot, i, j, b_idx) = db
        .cells()
        .enumerate()
        .find_map(|(s, (i, j, st))| (0..2).find(|&b| st.is_valid(b)).map(|b| (s, i, j, b)))
        .unwrap();
    let f = db
        .field_table()
        .into_iter()
        .find(|f| f.name == "h_min")
        .unwrap();
    let mut b = good.clone();
    let o = payload_at + f.offset as usize + (slot * 2 + b_idx) * 8;
    b[o..o + 8].copy_from_slice(&f64::INFINITY.to_le_bytes());
    fix_crc(&mut b);
    assert_eq!(
        decode(&b),
        DbError::NonFinite {
            field: "h_min".into(),
            i_load: i,
            i_speed: j,
            bearing: Some(b_idx)
        }
    );
    // … whereas the same value in an unconverged entry is accepted.
    let (slot_u, _) = db
        .cells()
        .enumerate()
        .find(|(_, (_, _, st))| !st.converged)
        .map(|(s, (i, j, _))| (s, (i, j)))
        .unwrap();
    let mut b = good.clone();
    let o = payload_at + f.offset as usize + (slot_u * 2) * 8;
    b[o..o + 8].copy_from_slice(&f64::INFINITY.to_le_bytes());
    fix_crc(&mut b);
    assert!(Database::from_bytes(&b).is_ok());

    // Non-finite residual of a converged state.
    let f = db
        .field_table()
        .into_iter()
        .find(|f| f.name == "residual")
        .unwrap();
    let conv_slot = db.cells().position(|(_, _, st)| st.converged).unwrap();
    let mut b = good.clone();
    let o = payload_at + f.offset as usize + conv_slot * 8;
    b[o..o + 8].copy_from_slice(&f64::NAN.to_le_bytes());
    fix_crc(&mut b);
    assert!(matches!(
        decode(&b),
        DbError::NonFinite { field, bearing: None, .. } if field == "residual"
    ));

    // Bad field table: renamed field (missing), wrong unit, stride beyond the payload.
    let table_at = speeds_at + 8 * db.n_speeds();
    let find = |bytes: &[u8], needle: &[u8]| {
        (table_at..payload_at)
            .find(|&o| bytes[o..].starts_with(needle))
            .unwrap()
    };
    let mut b = good.clone();
    let o = find(&b, b"\x04k_xx");
    b[o + 4] = b'z';
    fix_crc(&mut b);
    assert!(matches!(
        decode(&b),
        DbError::BadFieldTable { field, .. } if field == "k_xx"
    ));
    let mut b = good.clone();
    let o = find(&b, b"\x05p_max\x02Pa");
    b[o + 8] = b'X';
    fix_crc(&mut b);
    assert!(matches!(
        decode(&b),
        DbError::BadFieldTable { field, reason } if field == "p_max" && reason.contains("unit")
    ));
    let mut b = good.clone();
    let o = find(&b, b"\x04c_yy\x05N*s/m") + 11 + 2 + 8;
    b[o..o + 4].copy_from_slice(&1000u32.to_le_bytes());
    fix_crc(&mut b);
    assert!(matches!(
        decode(&b),
        DbError::BadFieldTable { field, reason } if field == "c_yy" && reason.contains("beyond")
    ));
    let mut b = good.clone();
    let o = find(&b, b"\x03eps\x011");
    b[o + 6] = 9; // dtype code
    fix_crc(&mut b);
    assert!(matches!(decode(&b), DbError::BadFieldTable { field, .. } if field == "eps"));

    // Bad counts: records inconsistent with the grid.
    let mut b = good.clone();
    b[56..60].copy_from_slice(&11u32.to_le_bytes());
    fix_crc(&mut b);
    assert!(matches!(decode(&b), DbError::BadCounts { .. }));

    // Malformed: a converged flag that is neither 0 nor 1; non-zero padding.
    let f = db
        .field_table()
        .into_iter()
        .find(|f| f.name == "state_converged")
        .unwrap();
    let mut b = good.clone();
    b[payload_at + f.offset as usize] = 7;
    fix_crc(&mut b);
    assert!(matches!(decode(&b), DbError::Malformed { .. }));
    let table_end = table_at
        + db.field_table()
            .iter()
            .map(|f| 2 + f.name.len() + f.unit.len() + 2 + 8 + 4)
            .sum::<usize>();
    assert!(table_end <= payload_at && payload_at - table_end < 8);
    if table_end < payload_at {
        let mut b = good.clone();
        b[payload_at - 1] = 1;
        fix_crc(&mut b);
        assert!(matches!(decode(&b), DbError::Malformed { .. }));
    }
}

// ---------------------------------------------------------------------------------------
// Fuzzing: ≥ 10^5 cases in total
// ---------------------------------------------------------------------------------------

fn fuzz_bytes() -> &'static Vec<u8> {
    static B: OnceLock<Vec<u8>> = OnceLock::new();
    B.get_or_init(|| random_db(3, 4, 2, 77).to_bytes())
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 50_000, failure_persistence: None, ..ProptestConfig::default() })]

    /// Every proper prefix is `Truncated`.
    #[test]
    fn truncations_are_reported(cut in 0usize..100_000) {
        let good = fuzz_bytes();
        let n = cut % good.len();
        let r = Database::from_bytes(&good[..n]);
        prop_assert!(matches!(r, Err(DbError::Truncated { .. })), "prefix {}: {:?}", n, r);
    }

    /// Every single-bit flip is caught, by the check of the region it falls in.
    #[test]
    fn bit_flips_are_caught(pos in 0usize..100_000, bit in 0u8..8) {
        let good = fuzz_bytes();
        let at = pos % good.len();
        let mut b = good.clone();
        b[at] ^= 1 << bit;
        let r = Database::from_bytes(&b);
        let ok = match at {
            0..=7 => matches!(r, Err(DbError::BadMagic { .. })),
            8..=11 => matches!(r, Err(DbError::UnsupportedVersion { .. })),
            12..=19 => matches!(r, Err(DbError::Truncated { .. } | DbError::TrailingBytes { .. })),
            _ => matches!(r, Err(DbError::ChecksumMismatch { .. })),
        };
        prop_assert!(ok, "flip at {} bit {}: {:?}", at, bit, r);
    }

    /// CRC-valid mutations (random byte writes plus a random cut or insertion, with the total
    /// length and CRC rewritten) exercise the structural decoder: it must never panic, and
    /// whatever it accepts must encode and decode again.
    #[test]
    fn crc_valid_mutations_never_panic(seed in any::<u64>()) {
        let mut rng = SplitMix64::new(seed);
        let mut b = fuzz_bytes().clone();
        let body_end = b.len() - 4;
        for _ in 0..1 + rng.below(4) {
            let at = 20 + rng.below((body_end - 20) as u64) as usize;
            b[at] = match rng.below(4) {
                0 => 0,
                1 => 0xff,
                2 => b[at].wrapping_add(1),
                _ => rng.next_u64() as u8,
            };
        }
        match rng.below(3) {
            0 => {
                let at = 76 + rng.below((body_end - 76) as u64) as usize;
                let n = (rng.below(16) as usize).min(body_end - at);
                b.drain(at..at + n);
            }
            1 => {
                let at = 76 + rng.below((body_end - 76) as u64) as usize;
                for _ in 0..rng.below(16) {
                    b.insert(at, rng.next_u64() as u8);
                }
            }
            _ => {}
        }
        let n = b.len() as u64;
        b[12..20].copy_from_slice(&n.to_le_bytes());
        fix_crc(&mut b);
        if let Ok(db) = Database::from_bytes(&b) {
            prop_assert!(Database::from_bytes(&db.to_bytes()).is_ok());
        }
    }

    /// Arbitrary bytes behind a valid magic and version.
    #[test]
    fn garbage_never_panics(seed in any::<u64>(), len in 0usize..400) {
        let mut rng = SplitMix64::new(seed);
        let mut b: Vec<u8> = (0..len).map(|_| rng.next_u64() as u8).collect();
        let pre = [&MAGIC[..], &1u32.to_le_bytes()].concat();
        let k = pre.len().min(b.len());
        b[..k].copy_from_slice(&pre[..k]);
        let _ = Database::from_bytes(&b);
    }
}

// ---------------------------------------------------------------------------------------
// Lookup
// ---------------------------------------------------------------------------------------

const ANGLES: [usize; 2] = [9, 11];

#[test]
fn interpolation_is_exact_at_nodes() {
    let db = random_db(6, 7, 3, 21);
    let table = db.lookup_table().unwrap();
    for (i, j, st) in db.cells() {
        let r = table.lookup(db.loads()[i], db.speeds()[j]).unwrap();
        for b in 0..3 {
            assert_eq!(r.bearings[b].converged, st.is_valid(b));
            let node = table.node(i, j, b).unwrap();
            assert_eq!(r.bearings[b], node);
            if st.is_valid(b) {
                // A valid node is returned bit for bit.
                for (x, y) in r.bearings[b].values().iter().zip(st.bearings[b].values()) {
                    assert_eq!(x.to_bits(), y.to_bits());
                }
            }
        }
        assert_eq!(r.any_unconverged, (0..3).any(|b| !st.is_valid(b)));
    }
}

#[test]
fn interpolation_is_linear_along_edges_and_reproduces_bilinear_data() {
    let db = bilinear_db(5, 6, 2);
    let table = db.lookup_table().unwrap();
    let (loads, speeds) = (db.loads(), db.speeds());
    // Bilinear interpolation reproduces a bilinear function anywhere (to rounding), in
    // particular linearly along each grid line.
    let mut rng = SplitMix64::new(3);
    let mut points: Vec<(f64, f64)> = Vec::new();
    for _ in 0..200 {
        points.push((30.0 * rng.next_f64(), 1000.0 + 7000.0 * rng.next_f64()));
    }
    for &f in loads {
        for t in [0.1, 0.5, 0.77] {
            points.push((f, speeds[2] + t * (speeds[3] - speeds[2])));
        }
    }
    for &w in speeds {
        for t in [0.25, 0.6] {
            points.push((loads[1] + t * (loads[2] - loads[1]), w));
        }
    }
    for (f, w) in points {
        let r = table.lookup(f, w).unwrap();
        assert!(!r.any_unconverged && !r.clamped);
        for b in 0..2 {
            let v = r.bearings[b].values();
            for k in (0..N_BEARING_SCALARS).filter(|k| !ANGLES.contains(k)) {
                let want = bilinear_value(k, b, f, w);
                assert!(
                    (v[k] - want).abs() <= rounding_tol(k, b),
                    "{} at ({f}, {w}): {} vs {want}",
                    BEARING_SCALARS[k].0,
                    v[k]
                );
            }
        }
    }
    // Along an edge: the value is linear in the fraction t (second differences vanish).
    let at = |t: f64| {
        table
            .lookup(loads[3], speeds[1] + t * (speeds[2] - speeds[1]))
            .unwrap()
            .bearings[1]
            .k[0][1]
    };
    let (a, m, c) = (at(0.0), at(0.5), at(1.0));
    assert!((m - 0.5 * (a + c)).abs() <= rounding_tol(1, 1));
}

#[test]
fn angles_interpolate_as_directions() {
    let pi = std::f64::consts::PI;
    let mut db = bilinear_db(2, 2, 1);
    for (i, j, phi) in [
        (0, 0, pi - 0.05),
        (1, 0, -pi + 0.05),
        (0, 1, 0.3),
        (1, 1, 0.5),
    ] {
        let mut st = db.state(i, j).unwrap().clone();
        st.bearings[0].attitude_rad = phi;
        db.set_state(i, j, st).unwrap();
    }
    let table = db.lookup_table().unwrap();
    let (l, s) = (db.loads().to_vec(), db.speeds().to_vec());
    // Midway between π − 0.05 and −π + 0.05 is π (not 0).
    let r = table.lookup(0.5 * (l[0] + l[1]), s[0]).unwrap();
    assert!(
        (r.bearings[0].attitude_rad.abs() - pi).abs() < 1e-12,
        "{}",
        r.bearings[0].attitude_rad
    );
    // Between 0.3 and 0.5 the midpoint is 0.4 (symmetric directions).
    let r = table.lookup(0.5 * (l[0] + l[1]), s[1]).unwrap();
    assert!((r.bearings[0].attitude_rad - 0.4).abs() < 1e-12);
}

#[test]
fn out_of_range_errors_or_clamps() {
    let db = bilinear_db(3, 3, 1);
    let table = db.lookup_table().unwrap();
    assert!(matches!(
        table.lookup(-1.0, 2000.0),
        Err(DbError::OutOfRange {
            axis: Axis::Load,
            ..
        })
    ));
    assert!(matches!(
        table.lookup(10.0, 9000.0),
        Err(DbError::OutOfRange {
            axis: Axis::Speed,
            ..
        })
    ));
    assert!(matches!(
        table.lookup(f64::NAN, 2000.0),
        Err(DbError::NonFiniteQuery { .. })
    ));
    let c = table.lookup_clamped(31.0, 500.0).unwrap();
    assert!(c.clamped);
    assert_eq!((c.load, c.speed_rpm), (30.0, 1000.0));
    assert_eq!(c.bearings, table.lookup(30.0, 1000.0).unwrap().bearings);
    assert!(!table.lookup_clamped(5.0, 5000.0).unwrap().clamped);
}

// ---------------------------------------------------------------------------------------
// Fill rule
// ---------------------------------------------------------------------------------------

fn invalidate(db: &mut Database, i: usize, j: usize, bearing: Option<usize>) {
    let mut st = db.state(i, j).unwrap().clone();
    match bearing {
        None => {
            st.converged = false;
            for r in &mut st.bearings {
                *r = BearingRecord::unconverged();
            }
        }
        Some(b) => st.bearings[b] = BearingRecord::unconverged(),
    }
    db.set_state(i, j, st).unwrap();
}

#[test]
fn fill_rule_interpolates_along_load_then_speed() {
    let (nl, ns) = (6, 5);
    let mut db = bilinear_db(nl, ns, 2);
    // Interior gap at speed 1 (loads 2, 3), an end gap at speed 3 (loads 4, 5), a whole
    // speed column 4 unconverged, one bearing-only failure at (1, 0) for bearing 1.
    for (i, j) in [(2, 1), (3, 1), (4, 3), (5, 3)] {
        invalidate(&mut db, i, j, None);
    }
    for i in 0..nl {
        invalidate(&mut db, i, 4, None);
    }
    invalidate(&mut db, 1, 0, Some(1));
    let table = db.lookup_table().unwrap();
    let (f, w) = (db.loads().to_vec(), db.speeds().to_vec());
    let k = 0; // k_xx
    let node = |i, j, b| table.node(i, j, b).unwrap();
    let exact = |i: usize, j: usize, b| bilinear_value(k, b, f[i], w[j]);

    // Interior gap: linear in F between loads 1 and 4 at speed 1 — exact for bilinear data.
    for i in [2, 3] {
        let n = node(i, 1, 0);
        assert!(!n.converged);
        assert!((n.values()[k] - exact(i, 1, 0)).abs() <= rounding_tol(k, 0));
    }
    // End gap: constant, copied from load 3 at speed 3.
    for i in [4, 5] {
        assert_eq!(node(i, 3, 0).values()[k], exact(3, 3, 0));
    }
    // Empty column 4: from column 3 along the speed axis (constant: no column beyond).
    for i in 0..nl {
        assert_eq!(node(i, 4, 1).values()[k], node(i, 3, 1).values()[k]);
        assert!(!node(i, 4, 1).converged);
    }
    // Bearing-only failure: bearing 1 filled, bearing 0 untouched and still valid.
    assert!(!node(1, 0, 1).converged && node(1, 0, 0).converged);
    assert!((node(1, 0, 1).values()[k] - exact(1, 0, 1)).abs() <= rounding_tol(k, 1));
    // The filled values are finite although the records hold NaN.
    for i in 0..nl {
        for j in 0..ns {
            for b in 0..2 {
                assert!(node(i, j, b).values().iter().all(|v| v.is_finite()));
            }
        }
    }
    // Lookups touching a filled corner are flagged; the records were not modified.
    let mid = |a: f64, b: f64| 0.5 * (a + b);
    assert!(
        table
            .lookup(mid(f[1], f[2]), mid(w[0], w[1]))
            .unwrap()
            .any_unconverged
    );
    let clean = table.lookup(mid(f[0], f[1]), mid(w[2], w[3])).unwrap();
    assert!(!clean.any_unconverged && clean.bearings.iter().all(|r| r.converged));
    let r = table.lookup(f[1], w[0]).unwrap();
    assert!(r.any_unconverged && r.bearings[0].converged && !r.bearings[1].converged);
    assert!(db.state(2, 1).unwrap().bearings[0].k[0][0].is_nan());
    // Statistics never count them.
    assert_eq!(db.converged_states(), nl * ns - 4 - nl);
    assert_eq!(db.valid_entries(0), nl * ns - 4 - nl);
    assert_eq!(db.valid_entries(1), nl * ns - 4 - nl - 1);
}

#[test]
fn fill_between_columns_is_linear_in_speed() {
    let mut db = bilinear_db(3, 5, 1);
    for i in 0..3 {
        invalidate(&mut db, i, 2, None);
    }
    let table = db.lookup_table().unwrap();
    let (f, w) = (db.loads().to_vec(), db.speeds().to_vec());
    for (i, &fi) in f.iter().enumerate() {
        let v = table.node(i, 2, 0).unwrap().values()[5];
        let want = bilinear_value(5, 0, fi, w[2]);
        assert!((v - want).abs() <= rounding_tol(5, 0));
    }
}

#[test]
fn a_bearing_without_converged_entries_cannot_be_filled() {
    let mut db = bilinear_db(2, 2, 2);
    for (i, j) in [(0, 0), (0, 1), (1, 0), (1, 1)] {
        invalidate(&mut db, i, j, Some(1));
    }
    assert_eq!(
        db.lookup_table().unwrap_err(),
        DbError::NoConvergedEntries {
            bearing: 1,
            name: "J2".into()
        }
    );
}

// ---------------------------------------------------------------------------------------
// λ_RMS and the cluster bootstrap
// ---------------------------------------------------------------------------------------

fn set_eps_q(db: &mut Database, i: usize, j: usize, b: usize, eps: f64, q_r: f64) {
    let mut st = db.state(i, j).unwrap().clone();
    st.bearings[b].eccentricity = eps;
    st.bearings[b].q_r = q_r;
    db.set_state(i, j, st).unwrap();
}

#[test]
fn lambda_is_exact_for_proportional_data_and_ignores_unconverged_states() {
    let lambda0 = 2.3545;
    let mut db = bilinear_db(7, 9, 4);
    let mut rng = SplitMix64::new(8);
    for i in 0..7 {
        for j in 0..9 {
            for b in 0..4 {
                let q = 0.05 + rng.next_f64();
                set_eps_q(&mut db, i, j, b, lambda0 * q, q);
            }
        }
    }
    // Unconverged states and bearings with wild values must not count.
    for (i, j) in [(6, 0), (6, 1), (5, 0)] {
        let mut st = db.state(i, j).unwrap().clone();
        st.converged = false;
        st.bearings[0].eccentricity = 1e6;
        db.set_state(i, j, st).unwrap();
    }
    let mut st = db.state(0, 0).unwrap().clone();
    st.bearings[2].converged = false;
    st.bearings[2].eccentricity = f64::NAN;
    db.set_state(0, 0, st).unwrap();

    let l = db.lambda_rms(1000, 1).unwrap();
    assert!((l.lambda - lambda0).abs() < 1e-12);
    assert!((l.ci_low - lambda0).abs() < 1e-12 && (l.ci_high - lambda0).abs() < 1e-12);
    assert_eq!(l.n_states, 63 - 3);
    assert_eq!(l.n_pairs, 60 * 4 - 1);
    assert_eq!(l.n_samples, 1000);
}

#[test]
fn lambda_matches_the_formula_on_a_small_database() {
    let mut db = bilinear_db(2, 1, 2);
    set_eps_q(&mut db, 0, 0, 0, 0.3, 0.1);
    set_eps_q(&mut db, 0, 0, 1, 0.4, 0.2);
    set_eps_q(&mut db, 1, 0, 0, 0.5, 0.1);
    set_eps_q(&mut db, 1, 0, 1, 0.6, 0.3);
    let want = ((0.09f64 + 0.16 + 0.25 + 0.36) / (0.01 + 0.04 + 0.01 + 0.09)).sqrt();
    let l = db.lambda_rms(200, 5).unwrap();
    assert!((l.lambda - want).abs() < 1e-14);
    assert!(l.ci_low <= l.ci_high);
    // Deterministic: the same seed gives the same CI.
    assert_eq!(db.lambda_rms(200, 5).unwrap(), l);
    assert!(db.lambda_rms(1, 0).is_ok());
    assert!(matches!(
        db.lambda_rms(0, 0),
        Err(DbError::BadCounts { .. })
    ));
}

/// Synthetic clusters of `m` pairs: q ~ U(0.1, 1.1) per cluster-and-pair, ε = λ₀ q √(1 + δ)
/// with δ ~ U(−0.6, 0.6) shared by the cluster (`shared`) or drawn per pair. E[ε²] = λ₀² E[q²],
/// so the population λ is exactly λ₀.
fn synthetic_clusters(
    n: usize,
    m: usize,
    lambda0: f64,
    shared: bool,
    seed: u64,
) -> Vec<ClusterSums> {
    let mut rng = SplitMix64::new(seed);
    (0..n)
        .map(|_| {
            let mut c = ClusterSums::default();
            let q_cluster = 0.1 + rng.next_f64();
            let delta_cluster = 1.2 * rng.next_f64() - 0.6;
            for _ in 0..m {
                let q = if shared {
                    q_cluster
                } else {
                    0.1 + rng.next_f64()
                };
                let delta = if shared {
                    delta_cluster
                } else {
                    1.2 * rng.next_f64() - 0.6
                };
                let eps = lambda0 * q * (1.0 + delta).sqrt();
                c.sum_eps2 += eps * eps;
                c.sum_qr2 += q * q;
                c.n_pairs += 1;
            }
            c
        })
        .collect()
}

/// Delta-method standard error of √(ΣA/ΣB) from cluster totals (A_c, B_c).
fn delta_se(pairs: &[(f64, f64)]) -> f64 {
    let n = pairs.len() as f64;
    let (sa, sb) = pairs
        .iter()
        .fold((0.0, 0.0), |(a, b), p| (a + p.0, b + p.1));
    let r = sa / sb;
    let mean_b = sb / n;
    let var = pairs.iter().map(|(a, b)| (a - r * b).powi(2)).sum::<f64>() / (n - 1.0);
    let se_r = (var / n).sqrt() / mean_b;
    se_r / (2.0 * r.sqrt())
}

#[test]
fn bootstrap_ci_width_matches_the_cluster_delta_method() {
    let lambda0 = 2.0;
    // Strong within-state correlation: all four pairs of a state share q and δ.
    let clusters = synthetic_clusters(2000, 4, lambda0, true, 42);
    let l = lambda_rms_bootstrap(&clusters, 1000, 7).unwrap();
    let cluster_se = delta_se(
        &clusters
            .iter()
            .map(|c| (c.sum_eps2, c.sum_qr2))
            .collect::<Vec<_>>(),
    );
    // The same pairs treated as independent (what a pair bootstrap would assume).
    let pairs: Vec<(f64, f64)> = clusters
        .iter()
        .flat_map(|c| std::iter::repeat_n((c.sum_eps2 / 4.0, c.sum_qr2 / 4.0), 4))
        .collect();
    let pair_se = delta_se(&pairs);
    let width = l.ci_high - l.ci_low;
    let predicted = 2.0 * 1.959_964 * cluster_se;
    // ±15 %: the percentile end points of 1000 samples carry ≈ 3 % noise on the width.
    assert!(
        (width / predicted - 1.0).abs() < 0.15,
        "width {width}, delta method {predicted}"
    );
    // Resampling states, not pairs, widens the CI by ≈ √4 here.
    assert!(width > 1.6 * 2.0 * 1.959_964 * pair_se);
    assert!(l.ci_low < l.lambda && l.lambda < l.ci_high);
    assert!((l.lambda - lambda_rms(&clusters).unwrap()).abs() == 0.0);
}

#[test]
fn bootstrap_ci_covers_the_true_lambda_about_95_percent_of_the_time() {
    let lambda0 = 2.3545;
    let trials = 200;
    let covered = (0..trials)
        .filter(|&t| {
            let clusters = synthetic_clusters(200, 4, lambda0, false, 1000 + t);
            let l = lambda_rms_bootstrap(&clusters, 1000, 2000 + t).unwrap();
            l.ci_low <= lambda0 && lambda0 <= l.ci_high
        })
        .count();
    // Expected 190 of 200 (binomial σ ≈ 3.1); [180, 199] rejects both a CI that is too
    // narrow (coverage < ~90 %) and one that always covers.
    assert!(
        (180..=199).contains(&covered),
        "covered {covered} of {trials}"
    );
}

// ---------------------------------------------------------------------------------------
// Shards
// ---------------------------------------------------------------------------------------

#[test]
fn shard_split_and_merge_reproduce_the_database() {
    let db = random_db(5, 9, 3, 31);
    let whole = db.to_bytes();
    for count in [1, 2, 3, 4, 9] {
        let files: Vec<Vec<u8>> = Shard::all(count)
            .map(|s| db.extract_shard(s).unwrap().to_bytes())
            .collect();
        // Shard files hold only their own cells.
        let sizes: usize = files.iter().map(Vec::len).sum();
        assert!(sizes < whole.len() + count * 1024, "count {count}");
        let mut shards: Vec<Database> = files
            .iter()
            .map(|f| Database::from_bytes(f).unwrap())
            .collect();
        shards.reverse(); // order of the arguments does not matter
        let merged = merge(&shards).unwrap();
        assert_eq!(merged.to_bytes(), whole, "count {count}");
    }
}

#[test]
fn a_sharded_build_reproduces_the_unsharded_one() {
    // What a builder does: new_shard + set_state for the cells the shard owns.
    let db = random_db(4, 7, 2, 32);
    let shards: Vec<Database> = Shard::all(3)
        .map(|s| {
            let mut part = Database::new_shard(
                db.meta().clone(),
                db.loads().to_vec(),
                db.speeds().to_vec(),
                s,
            )
            .unwrap();
            for (i, j) in s.cells(db.n_loads(), db.n_speeds()) {
                part.set_state(i, j, db.state(i, j).unwrap().clone())
                    .unwrap();
            }
            part
        })
        .collect();
    assert_eq!(merge(&shards).unwrap().to_bytes(), db.to_bytes());
    assert!(matches!(
        shards[0].lookup_table(),
        Err(DbError::IncompleteDatabase { .. })
    ));
}

#[test]
fn merge_rejects_inconsistent_shard_sets() {
    let db = random_db(3, 6, 2, 33);
    let split = |d: &Database, n| -> Vec<Database> {
        Shard::all(n).map(|s| d.extract_shard(s).unwrap()).collect()
    };
    let base = split(&db, 3);
    assert_eq!(merge(&[]).unwrap_err(), DbError::NoShards);
    assert_eq!(
        merge(&base[..2]).unwrap_err(),
        DbError::MissingShard { index: 2, count: 3 }
    );
    assert_eq!(
        merge(&[base[0].clone(), base[1].clone(), base[1].clone()]).unwrap_err(),
        DbError::DuplicateShard { index: 1, count: 3 }
    );
    let mut m = db.meta().clone();
    m.fingerprint ^= 1;
    let mut relabelled = Database::new(m, db.loads().to_vec(), db.speeds().to_vec()).unwrap();
    for (i, j, st) in db.cells() {
        relabelled.set_state(i, j, st.clone()).unwrap();
    }
    let foreign = split(&relabelled, 3);
    let e = merge(&[base[0].clone(), foreign[1].clone(), base[2].clone()]).unwrap_err();
    assert!(
        matches!(e, DbError::ShardMismatch { ref what, .. } if what == "rig fingerprint"),
        "{e:?}"
    );
    let mut speeds = db.speeds().to_vec();
    speeds[5] += 1.0;
    let other = Database::new(db.meta().clone(), db.loads().to_vec(), speeds).unwrap();
    let shifted = split(&other, 3);
    let e = merge(&[base[0].clone(), base[1].clone(), shifted[2].clone()]).unwrap_err();
    assert!(
        matches!(e, DbError::ShardMismatch { ref what, .. } if what == "speed axis"),
        "{e:?}"
    );
    let two = split(&db, 2);
    let e = merge(&[base[0].clone(), two[1].clone()]).unwrap_err();
    assert!(
        matches!(e, DbError::ShardMismatch { ref what, .. } if what == "shard count"),
        "{e:?}"
    );
}

// ---------------------------------------------------------------------------------------
// CLI: db-info and merge-db
// ---------------------------------------------------------------------------------------

fn scratch_dir(tag: &str) -> std::path::PathBuf {
    let d = std::env::temp_dir().join(format!("rotorlab-db-{tag}-{}", std::process::id()));
    std::fs::create_dir_all(&d).unwrap();
    d
}

fn rotorlab(args: &[&std::ffi::OsStr]) -> std::process::Output {
    std::process::Command::new(env!("CARGO_BIN_EXE_rotorlab"))
        .args(args)
        .output()
        .unwrap()
}

#[test]
fn cli_db_info_and_merge_db() {
    let dir = scratch_dir("cli");
    let db = random_db(4, 6, 3, 55);
    let whole = dir.join("whole.rldb");
    std::fs::write(&whole, db.to_bytes()).unwrap();

    let out = rotorlab(&["db-info".as_ref(), whole.as_os_str(), "--json".as_ref()]);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let v: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    assert_eq!(v["states"], 24);
    assert_eq!(v["converged_states"], db.converged_states());
    assert_eq!(v["loads"]["count"], 4);
    assert_eq!(v["speeds"]["max"], 8000.0);
    assert_eq!(v["bearings"][2]["name"], "J3");
    assert_eq!(v["bearings"][2]["valid_entries"], db.valid_entries(2));
    let l = db
        .lambda_rms(1000, rotorlab::database::DEFAULT_BOOTSTRAP_SEED)
        .unwrap();
    // serde_json's default float parser may be 1 ulp off the printed shortest value.
    let close = |a: &serde_json::Value, b: f64| (a.as_f64().unwrap() - b).abs() <= 1e-15 * b.abs();
    assert!(close(&v["lambda_rms"]["lambda"], l.lambda));
    assert!(close(&v["lambda_rms"]["ci_low"], l.ci_low));
    assert!(close(&v["lambda_rms"]["ci_high"], l.ci_high));
    assert_eq!(v["lambda_rms"]["n_samples"], 1000);
    let text = rotorlab(&["db-info".as_ref(), whole.as_os_str()]);
    let text = String::from_utf8(text.stdout).unwrap();
    assert!(
        text.contains("λ_RMS") && text.contains("4 values, 0 … 30 N"),
        "{text}"
    );

    let mut shard_paths = Vec::new();
    for s in Shard::all(3) {
        let p = dir.join(format!("shard-{}.rldb", s.index));
        std::fs::write(&p, db.extract_shard(s).unwrap().to_bytes()).unwrap();
        shard_paths.push(p);
    }
    let merged = dir.join("merged.rldb");
    let _ = std::fs::remove_file(&merged);
    let mut args: Vec<&std::ffi::OsStr> = vec!["merge-db".as_ref(), merged.as_os_str()];
    args.extend(shard_paths.iter().rev().map(|p| p.as_os_str()));
    let out = rotorlab(&args);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    assert_eq!(std::fs::read(&merged).unwrap(), db.to_bytes());
    // Refuses to overwrite without --force; typed errors name the problem.
    assert!(!rotorlab(&args).status.success());
    let out = rotorlab(&[
        "merge-db".as_ref(),
        dir.join("partial.rldb").as_os_str(),
        shard_paths[0].as_os_str(),
        shard_paths[2].as_os_str(),
    ]);
    assert!(!out.status.success());
    assert!(String::from_utf8_lossy(&out.stderr).contains("shard 1/3 missing"));
    let bad = dir.join("bad.rldb");
    let mut b = db.to_bytes();
    b.truncate(100);
    std::fs::write(&bad, b).unwrap();
    let out = rotorlab(&["db-info".as_ref(), bad.as_os_str()]);
    assert!(!out.status.success());
    assert!(String::from_utf8_lossy(&out.stderr).contains("truncated"));
    std::fs::remove_dir_all(&dir).unwrap();
}
