#![cfg(not(target_arch = "wasm32"))]
//! Hostile input (issue 20, docs/limits.md): structure-aware property tests that generate
//! database files, rotor models and CLI arguments a careless or hostile user could produce —
//! consistent counts with wrong content, huge counts, duplicate names, impossible physics —
//! and assert "a typed error or a valid result, in bounded time and memory; never a panic,
//! a NaN or an abort".
//!
//! Bounded run (scripts/test, `cargo test --test hostile`): a few hundred inputs per property.
//! Long run on demand: `ROTORLAB_FUZZ_CASES=1000000 cargo test --release --test hostile`
//! (docs/validation.md, "Hostile-input fuzzing", has the result). The CLI property spawns the
//! binary per input and runs at most [`CLI_CASES_MAX`] inputs whatever the variable says.

use std::time::{Duration, Instant};

use proptest::prelude::*;
use proptest::test_runner::{Config, TestCaseError, TestRunner};

use rotorlab::database::{BearingRecord, Database, DatabaseMeta, StateRecord, N_BEARING_SCALARS};
use rotorlab::limits;
use rotorlab::rotor::{modal_analysis, Assembly, ModalMethod, RotorModel, SupportCoefficients};

/// Wall-time bound of one input (generous: an optimised test build needs milliseconds;
/// the point is that no input runs for minutes or hangs).
const CASE_BUDGET: Duration = Duration::from_secs(10);

/// The CLI property's ceiling (one process per input).
const CLI_CASES_MAX: u32 = 2_000;

/// Cases per property: `ROTORLAB_FUZZ_CASES` or `default`.
fn cases(default: u32) -> u32 {
    std::env::var("ROTORLAB_FUZZ_CASES")
        .ok()
        .and_then(|v| v.parse().ok())
        .unwrap_or(default)
}

fn runner(n: u32) -> TestRunner {
    TestRunner::new(Config {
        cases: n,
        failure_persistence: None,
        max_shrink_iters: 200,
        ..Config::default()
    })
}

fn within_budget(t0: Instant, what: &str) -> Result<(), TestCaseError> {
    let dt = t0.elapsed();
    prop_assert!(dt < CASE_BUDGET, "{what} took {dt:?}");
    Ok(())
}

// ---------------------------------------------------------------------------------------
// Numbers a hostile user types
// ---------------------------------------------------------------------------------------

fn hostile_f64() -> impl Strategy<Value = f64> {
    prop_oneof![
        4 => -10.0..10.0f64,
        1 => Just(0.0),
        1 => Just(-0.0),
        1 => Just(f64::NAN),
        1 => Just(f64::INFINITY),
        1 => Just(f64::NEG_INFINITY),
        1 => Just(f64::MAX),
        1 => Just(f64::MIN_POSITIVE),
        1 => Just(1e300),
        1 => Just(-1e300),
        1 => Just(1e16),
        1 => Just(1e-300),
        2 => any::<f64>(),
    ]
}

/// A value near `typical` most of the time, hostile otherwise.
fn around(typical: f64) -> impl Strategy<Value = f64> {
    prop_oneof![
        3 => (0.2..5.0f64).prop_map(move |f| typical * f),
        1 => hostile_f64(),
    ]
}

// ---------------------------------------------------------------------------------------
// Database files
// ---------------------------------------------------------------------------------------

/// A physically plausible record, or (with `wild`) one with impossible values.
fn record(wild: bool, x: [f64; 4]) -> BearingRecord {
    let mut v = [0.0; N_BEARING_SCALARS];
    for (k, item) in v.iter_mut().enumerate().take(8) {
        *item = 1e6 * (1.0 + x[0]) * (k as f64 + 1.0);
    }
    v[8] = x[1].abs().fract(); // eps
    v[10] = 1e-3 * x[2].abs().fract(); // gamma
    v[13] = v[8]; // m_r
    v[14] = 1e6; // p_max
    v[15] = 1e-5; // h_min
    if wild {
        // One field made impossible (eps ≥ 1, negative h_min, …) or merely huge.
        let k = (x[3].abs() * 16.0) as usize % 16;
        v[k] = x[0] * 1e300 - 1.0;
    }
    BearingRecord::from_values(v, x[3] > -0.5)
}

#[derive(Clone, Debug)]
enum Mutation {
    None,
    /// Overwrite the u32 header count at fixed-header offset 36 + 4 k (shard index, shard
    /// count, bearings, loads, speeds, records, fields, description length).
    Count(usize, u32),
    /// Overwrite the payload length (u64 at offset 68).
    PayloadLen(u64),
    /// Overwrite one f64 anywhere after the fixed header.
    F64(usize, f64),
    /// Overwrite one byte.
    Byte(usize, u8),
    /// Truncate to a fraction of the length.
    Truncate(f64),
}

fn mutation() -> impl Strategy<Value = Mutation> {
    let huge = prop_oneof![
        Just(u32::MAX),
        Just(300_000u32),
        Just(0u32),
        0..40u32,
        any::<u32>()
    ];
    prop_oneof![
        2 => Just(Mutation::None),
        4 => (0..8usize, huge).prop_map(|(k, v)| Mutation::Count(k, v)),
        1 => prop_oneof![Just(u64::MAX), any::<u64>(), 0..10_000u64].prop_map(Mutation::PayloadLen),
        3 => (any::<usize>(), hostile_f64()).prop_map(|(o, v)| Mutation::F64(o, v)),
        2 => (any::<usize>(), any::<u8>()).prop_map(|(o, v)| Mutation::Byte(o, v)),
        1 => (0.0..1.0f64).prop_map(Mutation::Truncate),
    ]
}

/// Rewrites the declared total length and the CRC so that the decoder gets past the
/// envelope to the structural checks (a hostile file has a valid CRC).
fn reseal(bytes: &mut [u8]) {
    if bytes.len() < 24 {
        return;
    }
    let total = bytes.len() as u64;
    bytes[12..20].copy_from_slice(&total.to_le_bytes());
    let n = bytes.len() - 4;
    let crc = crc32fast::hash(&bytes[..n]);
    bytes[n..].copy_from_slice(&crc.to_le_bytes());
}

fn apply(mut bytes: Vec<u8>, m: &Mutation, seal: bool) -> Vec<u8> {
    let len = bytes.len();
    match *m {
        Mutation::None => {}
        Mutation::Count(k, v) => bytes[36 + 4 * k..40 + 4 * k].copy_from_slice(&v.to_le_bytes()),
        Mutation::PayloadLen(v) => bytes[68..76].copy_from_slice(&v.to_le_bytes()),
        Mutation::F64(o, v) => {
            let o = 76 + o % (len - 76 - 12);
            bytes[o..o + 8].copy_from_slice(&v.to_le_bytes());
        }
        Mutation::Byte(o, v) => bytes[o % len] = v,
        Mutation::Truncate(f) => bytes.truncate((len as f64 * f) as usize),
    }
    if seal {
        reseal(&mut bytes);
    }
    bytes
}

type DbCase = (
    Vec<String>,
    usize,
    usize,
    Vec<(bool, [f64; 4])>,
    Mutation,
    bool,
);

fn db_case() -> impl Strategy<Value = DbCase> {
    let names = prop::collection::vec(
        prop_oneof![
            Just("J1".to_string()),
            Just("J2".to_string()),
            "[A-Z][0-9]{1,3}"
        ],
        1..5,
    );
    (names, 1..4usize, 1..4usize).prop_flat_map(|(names, nl, ns)| {
        let n = nl * ns * names.len();
        (
            Just(names),
            Just(nl),
            Just(ns),
            prop::collection::vec((prop::bool::weighted(0.1), any::<[f64; 4]>()), n),
            mutation(),
            prop::bool::weighted(0.8),
        )
    })
}

/// Everything a reader may do with a decoded database: statistics, the lookup table and
/// lookups must give typed errors or finite values.
fn use_database(db: &Database) -> Result<(), TestCaseError> {
    prop_assert!(db.n_cells() <= limits::MAX_CELLS);
    prop_assert!(db.n_bearings() <= limits::MAX_SUPPORTS);
    let _ = db.lambda_rms(50, 1);
    if let Ok(t) = db.lookup_table() {
        let (l, s) = (db.loads(), db.speeds());
        for (f, w) in [(l[0], s[0]), (l[l.len() - 1], s[s.len() - 1])] {
            let r = t.lookup_clamped(0.5 * f + 0.25, w).unwrap();
            for b in &r.bearings {
                prop_assert!(b.k.iter().flatten().all(|v| v.is_finite()), "{b:?}");
            }
        }
    }
    Ok(())
}

fn database_property(case: DbCase) -> Result<(), TestCaseError> {
    let (names, nl, ns, recs, m, seal) = case;
    let t0 = Instant::now();
    let meta = DatabaseMeta::new(7, names.clone());
    let loads: Vec<f64> = (0..nl).map(|i| 10.0 * i as f64).collect();
    let speeds: Vec<f64> = (0..ns).map(|j| 1000.0 + 500.0 * j as f64).collect();
    let mut db = match Database::new(meta, loads, speeds) {
        Ok(db) => db,
        Err(_) => {
            // Only duplicate names are refused here.
            let mut u = names.clone();
            u.sort();
            u.dedup();
            prop_assert!(u.len() < names.len());
            return Ok(());
        }
    };
    let nb = names.len();
    for i in 0..nl {
        for j in 0..ns {
            let base = (i * ns + j) * nb;
            let bearings = (0..nb)
                .map(|b| record(recs[base + b].0, recs[base + b].1))
                .collect();
            let st = StateRecord {
                converged: recs[base].1[2] > -0.8,
                iterations: 3,
                residual: 1e-10,
                bearings,
            };
            // Non-finite converged values are refused by set_state; the cell stays empty.
            let _ = db.set_state(i, j, st);
        }
    }
    let bytes = apply(db.to_bytes(), &m, seal);
    match Database::read(&bytes) {
        Ok(back) => {
            back.check_physical().unwrap();
            use_database(&back)?;
        }
        Err(e) => prop_assert!(!e.to_string().is_empty()),
    }
    within_budget(t0, "database case")
}

#[test]
fn hostile_database_files_give_typed_errors_or_usable_databases() {
    runner(cases(2_000))
        .run(&db_case(), database_property)
        .unwrap();
}

/// A file with 300 000 distinct bearing names and a valid CRC (the quadratic name check of
/// issue 20 took minutes) is refused by the count limit at once.
#[test]
fn a_database_with_300000_bearing_names_is_refused_quickly() {
    let meta = DatabaseMeta::new(7, vec!["J1".into()]);
    let db = Database::new(meta, vec![0.0], vec![1000.0]).unwrap();
    let bytes = db.to_bytes();
    // Rebuild the variable header with 300 000 names of 6 bytes.
    let n: u32 = 300_000;
    let mut out = bytes[..76].to_vec();
    out[44..48].copy_from_slice(&n.to_le_bytes());
    for k in 0..n {
        let name = format!("B{k:05}");
        out.push(name.len() as u8);
        out.extend_from_slice(name.as_bytes());
    }
    out.extend_from_slice(&[0; 4]);
    reseal(&mut out);
    let t0 = Instant::now();
    let err = Database::read(&out).unwrap_err().to_string();
    assert!(t0.elapsed() < Duration::from_secs(1), "{:?}", t0.elapsed());
    assert!(
        err.contains("bearing count") && err.contains("300000"),
        "{err}"
    );
}

#[test]
fn impossible_converged_entries_are_refused_by_the_reader() {
    let meta = DatabaseMeta::new(7, vec!["J1".into()]);
    let mut db = Database::new(meta, vec![0.0], vec![1000.0]).unwrap();
    let mut r = record(false, [0.1, 0.3, 0.2, 0.5]);
    r.eccentricity = 1.2;
    db.set_state(
        0,
        0,
        StateRecord {
            converged: true,
            iterations: 3,
            residual: 1e-10,
            bearings: vec![r],
        },
    )
    .unwrap();
    let bytes = db.to_bytes();
    // The structural decoder is bit-exact; the reader for outside files refuses.
    assert!(Database::from_bytes(&bytes).is_ok());
    let err = Database::read(&bytes).unwrap_err().to_string();
    assert!(
        err.contains("eps") && err.contains("1.2") && err.contains("[0, 1)"),
        "{err}"
    );
}

// ---------------------------------------------------------------------------------------
// Rotor models
// ---------------------------------------------------------------------------------------

#[derive(Clone, Debug)]
struct Seg {
    length: f64,
    od: f64,
    n: i64,
}

#[derive(Clone, Debug)]
enum Sup {
    Linear {
        name: String,
        z: f64,
        k: f64,
    },
    Journal {
        name: String,
        z: f64,
        d: f64,
        c: f64,
        grooves: Vec<(f64, f64)>,
    },
}

#[derive(Clone, Debug)]
struct ModelCase {
    segs: Vec<Seg>,
    sups: Vec<Sup>,
    disks: Vec<(String, f64, f64)>,
    extra_k: f64,
    speed: f64,
}

fn toml_f64(v: f64) -> String {
    if v.is_nan() {
        "nan".into()
    } else if v.is_infinite() {
        if v > 0.0 {
            "inf".into()
        } else {
            "-inf".into()
        }
    } else {
        format!("{v:e}")
    }
}

impl ModelCase {
    fn to_toml(&self) -> String {
        let mut s = String::from(
            "name = \"fuzz\"\ngravity = true\n[materials.steel]\nE = 211e9\nnu = 0.3\nrho = 7810\n",
        );
        for g in &self.segs {
            s += &format!(
                "[[shaft.elements]]\nlength = {}\nod = {}\nmaterial = \"steel\"\nn = {}\n",
                toml_f64(g.length),
                toml_f64(g.od),
                g.n
            );
        }
        for (name, z, m) in &self.disks {
            s += &format!(
                "[[disks]]\nname = \"{name}\"\nz = {}\nmass = {}\npolar_inertia = 1e-3\ndiametral_inertia = 6e-4\n",
                toml_f64(*z),
                toml_f64(*m)
            );
        }
        for sup in &self.sups {
            match sup {
                Sup::Linear { name, z, k } => {
                    s += &format!(
                        "[[supports]]\nname = \"{name}\"\nz = {}\ntype = \"linear\"\nkxx = {k}\nkyy = {k}\ncxx = 100\ncyy = 100\n",
                        toml_f64(*z),
                        k = toml_f64(*k)
                    )
                }
                Sup::Journal { name, z, d, c, grooves } => {
                    s += &format!(
                        "[[supports]]\nname = \"{name}\"\nz = {}\ntype = \"journal\"\ndiameter = {}\nlength = 0.015\nclearance = {}\nviscosity = 0.025\n",
                        toml_f64(*z),
                        toml_f64(*d),
                        toml_f64(*c)
                    );
                    if !grooves.is_empty() {
                        let g: Vec<String> = grooves
                            .iter()
                            .map(|(a, b)| format!("[{}, {}]", toml_f64(*a), toml_f64(*b)))
                            .collect();
                        s += &format!("grooves = [{}]\n", g.join(", "));
                    }
                }
            }
        }
        s
    }
}

fn name() -> impl Strategy<Value = String> {
    prop_oneof![Just("J1".to_string()), Just("J2".to_string()), "[a-z]{1,4}"]
}

fn model_case() -> impl Strategy<Value = ModelCase> {
    let n = prop_oneof![
        8 => 1..8i64,
        1 => Just(0i64),
        1 => Just(-3i64),
        1 => 190..220i64,
        1 => Just(1500i64),
        1 => Just(10_000i64),
        1 => Just(i64::MAX),
    ];
    let seg = (around(0.2), around(0.03), n).prop_map(|(length, od, n)| Seg { length, od, n });
    let z = prop_oneof![4 => 0.0..0.6f64, 1 => hostile_f64()].boxed();
    let k = prop_oneof![3 => 1e6..1e9f64, 1 => Just(1e16), 1 => Just(1e300), 1 => hostile_f64()]
        .boxed();
    let groove = (
        around(90.0),
        prop_oneof![around(20.0), Just(360.0), Just(200.0)],
    );
    let sup = prop_oneof![
        (name(), z.clone(), k.clone()).prop_map(|(name, z, k)| Sup::Linear { name, z, k }),
        (
            name(),
            z.clone(),
            prop_oneof![4 => Just(0.025), 1 => Just(1e10), 1 => hostile_f64()],
            around(55e-6),
            prop::collection::vec(groove, 0..3)
        )
            .prop_map(|(name, z, d, c, grooves)| Sup::Journal {
                name,
                z,
                d,
                c,
                grooves
            }),
    ];
    (
        prop::collection::vec(seg, 1..4),
        prop::collection::vec(sup, 0..4),
        prop::collection::vec((name(), z, around(1.0)), 0..3),
        k,
        prop_oneof![3 => 0.0..1000.0f64, 1 => hostile_f64()],
    )
        .prop_map(|(segs, sups, disks, extra_k, speed)| ModelCase {
            segs,
            sups,
            disks,
            extra_k,
            speed,
        })
}

fn model_property(case: ModelCase) -> Result<(), TestCaseError> {
    let t0 = Instant::now();
    let text = case.to_toml();
    let model = match RotorModel::from_toml_str(&text) {
        Ok(m) => m,
        Err(e) => {
            prop_assert!(!e.to_string().is_empty());
            return within_budget(t0, "model parse");
        }
    };
    let asm = match Assembly::new(&model) {
        Ok(a) => a,
        Err(e) => {
            prop_assert!(!e.to_string().is_empty());
            return within_budget(t0, "assembly");
        }
    };
    prop_assert!(asm.n_dof() <= 4 * (limits::MAX_ELEMENTS + 1));
    let extra: Vec<SupportCoefficients> = asm
        .journals
        .iter()
        .map(|j| SupportCoefficients::isotropic(j.node, case.extra_k, 100.0))
        .collect();
    match modal_analysis(
        &asm,
        case.speed,
        &extra,
        ModalMethod::Reduced { n_basis: 12 },
    ) {
        Ok(m) => {
            for mode in &m.modes {
                prop_assert!(
                    mode.frequency_hz.is_finite() && mode.damping_ratio.is_finite(),
                    "{mode:?}"
                );
            }
        }
        Err(e) => prop_assert!(!e.to_string().is_empty()),
    }
    within_budget(t0, "model case")
}

#[test]
fn hostile_models_give_typed_errors_or_finite_modes() {
    runner(cases(1_000))
        .run(&model_case(), model_property)
        .unwrap();
}

// ---------------------------------------------------------------------------------------
// CLI arguments
// ---------------------------------------------------------------------------------------

fn num_text() -> impl Strategy<Value = String> {
    prop_oneof![
        3 => hostile_f64().prop_map(|v| format!("{v}")),
        1 => Just("4000000000".to_string()),
        1 => Just("18446744073709551615".to_string()),
        1 => Just("1e308".to_string()),
        1 => Just("abc".to_string()),
        1 => Just("0.99999".to_string()),
    ]
}

fn range_text() -> impl Strategy<Value = String> {
    let count = prop_oneof![
        3 => (0..4u64).prop_map(|n| n.to_string()),
        1 => Just("4000000000".to_string()),
        1 => Just("18446744073709551615".to_string()),
        1 => Just("99999999999999999999999999".to_string()),
        1 => Just("-1".to_string()),
    ];
    (num_text(), num_text(), count).prop_map(|(a, b, n)| format!("{a}:{b}:{n}"))
}

fn cli_args() -> impl Strategy<Value = Vec<String>> {
    let v = |xs: &[&str]| xs.iter().map(|s| s.to_string()).collect::<Vec<String>>();
    prop_oneof![
        (num_text(), num_text(), num_text(), num_text(), num_text()).prop_map(
            move |(d, c, s, e, a)| {
                let mut x = v(&[
                    "bearing",
                    "--length-m",
                    "0.015",
                    "--viscosity-pa-s",
                    "0.025",
                ]);
                x.extend(["--diameter-m".into(), d, "--clearance-m".into(), c]);
                x.extend(["--speed-rpm".into(), s, "--eps".into(), e]);
                x.extend(["--attitude-deg".into(), a, "--grid".into(), "24x5".into()]);
                x
            }
        ),
        (
            num_text(),
            num_text(),
            prop::collection::vec("[0-9]{1,3}:[0-9]{1,3}", 0..3)
        )
            .prop_map(move |(w, s, grooves)| {
                let mut x = v(&["bearing", "--diameter-m", "0.025", "--length-m", "0.015"]);
                x.extend(v(&[
                    "--clearance-m",
                    "55e-6",
                    "--viscosity-pa-s",
                    "0.025",
                    "--grid",
                    "24x5",
                ]));
                x.extend(["--load-n".into(), w, "--load-angle-deg".into(), "90".into()]);
                x.extend(["--speed-rpm".into(), s]);
                for g in grooves {
                    x.extend(["--groove".into(), g]);
                }
                x
            }),
        (num_text(), num_text(), num_text()).prop_map(move |(f, s, l)| {
            let mut x = v(&["equilibrium", "--grid", "24x5"]);
            x.extend([
                "--load-n".into(),
                f,
                "--speed-rpm".into(),
                s,
                "--lambda".into(),
                l,
            ]);
            x
        }),
        (range_text(), num_text()).prop_map(move |(r, f)| {
            let mut x = v(&["campbell", "--db", "/nonexistent.rldb"]);
            x.extend(["--speeds".into(), r, "--load-n".into(), f]);
            x
        }),
        (range_text(), range_text(), num_text()).prop_map(move |(l, s, lam)| {
            let mut x = v(&[
                "build-db",
                "--out",
                "/nonexistent-dir/x.rldb",
                "--grid",
                "24x5",
            ]);
            x.extend([
                "--loads".into(),
                l,
                "--speeds".into(),
                s,
                "--lambda".into(),
                lam,
            ]);
            x
        }),
        num_text().prop_map(move |n| {
            let db = concat!(env!("CARGO_MANIFEST_DIR"), "/www/data/default-rig.rldb");
            let mut x = v(&["db-info", db, "--bootstrap"]);
            x.push(n);
            x
        }),
    ]
}

fn cli_property(args: Vec<String>) -> Result<(), TestCaseError> {
    let t0 = Instant::now();
    let out = std::process::Command::new(env!("CARGO_BIN_EXE_rotorlab"))
        .args(&args)
        .output()
        .expect("runs the binary");
    let stderr = String::from_utf8_lossy(&out.stderr);
    let stdout = String::from_utf8_lossy(&out.stdout);
    // 0 success, 1–2 our errors (clap's usage errors are 2); 101 is a panic, None a signal.
    let code = out.status.code();
    prop_assert!(matches!(code, Some(0..=2)), "{args:?}: {code:?}\n{stderr}");
    prop_assert!(!stderr.contains("panicked"), "{args:?}: {stderr}");
    if code == Some(0) {
        prop_assert!(!stdout.contains("NaN"), "{args:?}: {stdout}");
        prop_assert!(stdout.lines().all(|l| l.len() < 400), "{args:?}: {stdout}");
    } else {
        prop_assert!(!stderr.trim().is_empty(), "{args:?}");
        // In the user's terms: no internal state names, no 300-digit numbers.
        prop_assert!(
            !stderr.contains("journal state component"),
            "{args:?}: {stderr}"
        );
        prop_assert!(!stderr.contains("positive definite"), "{args:?}: {stderr}");
        // (A long digit string the user typed may be quoted back.)
        prop_assert!(
            !stderr
                .split(|c: char| !c.is_ascii_digit())
                .any(|d| d.len() > 40 && !args.iter().any(|a| a.contains(d))),
            "{args:?}: {stderr}"
        );
    }
    within_budget(t0, "CLI case")
}

#[test]
fn hostile_cli_arguments_give_clear_errors_or_finite_output() {
    runner(cases(200).min(CLI_CASES_MAX))
        .run(&cli_args(), cli_property)
        .unwrap();
}
