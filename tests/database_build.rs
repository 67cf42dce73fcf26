#![cfg(not(target_arch = "wasm32"))]
//! The database builder (`rotorlab::database::build`): a tiny built grid against direct
//! coupled solves, sharded builds against the full build, unconverged points and recovery.

use rotorlab::database::build::{build_database, model_fingerprint, solve_column, BuildOptions};
use rotorlab::database::{merge, Database, DbError, Shard, StateRecord};
use rotorlab::equilibrium::{
    EquilibriumState, HydrodynamicFilms, NewtonOptions, PointOptions, Relaxation, Rig,
};
use rotorlab::film::CoefficientMethod;
use std::sync::OnceLock;

fn rig() -> &'static Rig {
    static R: OnceLock<Rig> = OnceLock::new();
    R.get_or_init(|| Rig::default_rig().unwrap())
}

const LOADS: [f64; 3] = [0.0, 12.0, 30.0];
const SPEEDS: [f64; 2] = [1500.0, 6500.0];

fn tiny() -> &'static Database {
    static D: OnceLock<Database> = OnceLock::new();
    D.get_or_init(|| {
        let mut calls = 0;
        let db = build_database(
            rig(),
            &LOADS,
            &SPEEDS,
            Shard::FULL,
            &BuildOptions::default(),
            &mut |n| calls += n,
        )
        .unwrap();
        assert_eq!(
            calls,
            LOADS.len() * SPEEDS.len(),
            "one progress unit per state"
        );
        db
    })
}

/// A film set as the builder uses it: eq. 16's centred differences for K and C (the
/// builder's default; `Rig::solve` alone defaults to the exact tangent).
fn films(speed_rpm: f64) -> HydrodynamicFilms {
    let mut f = rig().films(speed_rpm).unwrap();
    f.coefficient_method = CoefficientMethod::CentredDifferences;
    f
}

fn popts() -> PointOptions {
    PointOptions::default()
}

/// The options of the builder's continuation step: full Newton steps from a warm start.
fn popts_warm() -> PointOptions {
    let mut p = PointOptions::default();
    p.newton.relaxation = Relaxation::fixed(1.0);
    p
}

/// Largest |a − b| / scale over the bearing values of two records, with per-field scales:
/// the largest magnitude of that field over the bearings (so near-zero entries such as an
/// off-diagonal K or a tiny γ are compared on the scale of their field).
fn max_rel_diff(a: &StateRecord, b: &StateRecord) -> f64 {
    let n = a.bearings[0].values().len();
    let mut worst = 0.0f64;
    for f in 0..n {
        let scale = a
            .bearings
            .iter()
            .chain(&b.bearings)
            .map(|r| r.values()[f].abs())
            .fold(0.0, f64::max)
            .max(1e-300);
        for (ra, rb) in a.bearings.iter().zip(&b.bearings) {
            let (va, vb) = (ra.values()[f], rb.values()[f]);
            // φ and α are angles: compare on the circle.
            let d = if f == 9 || f == 11 {
                let d = (va - vb).rem_euclid(std::f64::consts::TAU);
                d.min(std::f64::consts::TAU - d) / std::f64::consts::PI
            } else {
                (va - vb).abs() / scale
            };
            worst = worst.max(d);
        }
    }
    worst
}

#[test]
fn tiny_grid_reproduces_the_continuation_bit_for_bit() {
    // The builder's forward pass is Rig::solve warm-started (full Newton steps) from the
    // previous load of the column, on one film set per column: replaying that chain gives
    let db = tiny();
    assert_eq!(db.converged_states(), LOADS.len() * SPEEDS.len());
    for (j, &speed) in SPEEDS.iter().enumerate() {
        let mut films = films(speed);
        let mut prev: Option<EquilibriumState> = None;
        for (i, &load) in LOADS.iter().enumerate() {
            let p = if prev.is_some() {
                popts_warm()
            } else {
                popts()
            };
            let s = rig()
                .solve(&mut films, load, speed, prev.as_ref(), &p)
                .unwrap();
            assert_eq!(
                db.state(i, j).unwrap(),
                &StateRecord::from(&s),
                "cell ({i}, {j})"
            );
            prev = Some(s);
        }
    }
}

#[test]
fn tiny_grid_matches_cold_direct_solves_at_its_nodes() {
    // Each node against an independent cold solve. Both stop on eq. 14's r_rel < 1e-5, so
    // two solves of the same state (one warm, one cold) may stop at different iterates below
    // that bound: their fields differ by up to the stopping residual amplified by the
    // conditioning of the coupled system. On the default rig the largest difference seen is
    // 6e-6 of a field's scale (on Rig A, where the last Newton step over-shot the bound by
    // far, 1.2e-11). 1e-4 of each field's scale (and 1e-4·π on the angles) is an order below
    // the > 1e-3 by which neighbouring cells differ, so a mixed-up cell still fails.
    let db = tiny();
    let mut worst = 0.0f64;
    for (j, &speed) in SPEEDS.iter().enumerate() {
        let mut films = films(speed);
        for (i, &load) in LOADS.iter().enumerate() {
            let cold = rig()
                .solve(&mut films, load, speed, None, &popts())
                .unwrap();
            let rec = StateRecord::from(&cold);
            let stored = db.state(i, j).unwrap();
            assert!(stored.converged && stored.residual < 1e-5);
            let d = max_rel_diff(stored, &rec);
            worst = worst.max(d);
            assert!(d < 1e-4, "cell ({i}, {j}): relative difference {d:e}");
            // And the cells really differ from each other (the comparison can fail).
            if i > 0 {
                assert!(max_rel_diff(stored, db.state(i - 1, j).unwrap()) > 1e-3);
            }
        }
    }
    eprintln!("largest relative difference to cold solves: {worst:e}");
}

#[test]
fn tiny_grid_metadata() {
    let db = tiny();
    assert_eq!(db.meta().fingerprint, model_fingerprint(&rig().model));
    assert_eq!(db.meta().bearing_names, vec!["J1", "J2", "J3", "J4"]);
    assert_eq!(db.meta().lambda, 1.5);
    assert!(db.meta().description.contains("film grid 72x15"));
    assert_eq!(db.loads(), &LOADS);
    assert_eq!(db.speeds(), &SPEEDS);
    // Round trip and lookup work on a built database.
    let back = Database::from_bytes(&db.to_bytes()).unwrap();
    assert_eq!(back.to_bytes(), db.to_bytes());
    let t = db.lookup_table().unwrap();
    let at = t.lookup(12.0, 6500.0).unwrap();
    assert!(at.all_converged());
}

#[test]
fn sharded_build_and_merge_equal_the_full_build_bit_for_bit() {
    let loads = [0.0, 10.0, 20.0];
    let speeds = [1000.0, 3000.0, 5000.0, 8000.0];
    let opts = BuildOptions::default();
    let full = build_database(rig(), &loads, &speeds, Shard::FULL, &opts, &mut |_| {}).unwrap();
    let full_bytes = full.to_bytes();
    for count in [2, 3] {
        let shards: Vec<Database> = Shard::all(count)
            .map(|s| {
                let db = build_database(rig(), &loads, &speeds, s, &opts, &mut |_| {}).unwrap();
                // Through the file format, as an array job would hand them over.
                Database::from_bytes(&db.to_bytes()).unwrap()
            })
            .collect();
        let merged = merge(&shards).unwrap();
        assert!(merged.to_bytes() == full_bytes, "{count} shards");
    }
}

#[test]
fn failed_points_become_unconverged_records() {
    // 400 N at 1000 rpm drives J4 into contact (no equilibrium above the film floor); the
    // column around it still converges and the failed record holds NaN, flagged.
    let loads = [0.0, 20.0, 400.0];
    let col = solve_column(rig(), &loads, 1000.0, &BuildOptions::default());
    assert_eq!(col.len(), 3);
    assert!(col[0].converged && col[1].converged);
    assert!(!col[2].converged);
    assert!(col[2].bearings.iter().all(|b| !b.converged));
    assert!(col[2].bearings[0].eccentricity.is_nan());
    // The direct solve fails too, cold and warm.
    let mut films = films(1000.0);
    assert!(rig()
        .solve(&mut films, 400.0, 1000.0, None, &popts())
        .is_err());
    // A database with the failed cell: statistics skip it, the file decodes, the lookup
    // fills it and flags it.
    let mut db = build_database(
        rig(),
        &loads,
        &[1000.0, 2000.0],
        Shard::FULL,
        &BuildOptions::default(),
        &mut |_| {},
    )
    .unwrap();
    assert_eq!(db.state(2, 0).unwrap().converged, col[2].converged);
    let n_conv = db.converged_states();
    assert!(n_conv < 6);
    let back = Database::from_bytes(&db.to_bytes()).unwrap();
    assert_eq!(back.converged_states(), n_conv);
    let t = db.lookup_table().unwrap();
    let at = t.lookup(400.0, 1000.0).unwrap();
    assert!(!at.all_converged());
    assert!(at.bearings.iter().all(|b| b.eccentricity.is_finite()));
    // Setting the failed record again is accepted (NaN allowed in unconverged records).
    db.set_state(2, 0, col[2].clone()).unwrap();
}

#[test]
fn a_column_comes_back_in_the_order_of_its_loads() {
    let sorted = solve_column(rig(), &[0.0, 12.0, 30.0], 4000.0, &BuildOptions::default());
    let shuffled = solve_column(rig(), &[30.0, 0.0, 12.0], 4000.0, &BuildOptions::default());
    assert_eq!(shuffled[0], sorted[2]);
    assert_eq!(shuffled[1], sorted[0]);
    assert_eq!(shuffled[2], sorted[1]);
}

#[test]
fn failed_points_are_recovered_from_the_converged_neighbour_above() {
    // The recovery pass needs a column whose lowest load fails cold while the load above it
    // converges cold. On the default rig (candidate E) every cold solve at 1000 rpm takes 5
    // iterations from the lift-off limit near −35.4 N up to 28 N and 6 above, so no iteration
    // limit separates a lower load from a higher one; candidate D (rigs/candidate-d.toml) has
    // such a pair. With an iteration limit of 6, a cold solve there at −24 N and 1000 rpm fails
    // (without the limit it reports 6 iterations) while −22 N converges cold (5); the recovery
    // pass then solves −24 N warm from the −22 N state, exactly as a direct warm solve does.
    static D: OnceLock<Rig> = OnceLock::new();
    let rig = || {
        D.get_or_init(|| {
            let text = std::fs::read_to_string("rigs/candidate-d.toml").unwrap();
            Rig::new(
                rotorlab::rotor::RotorModel::from_toml_str(&text).unwrap(),
                None,
            )
            .unwrap()
        })
    };
    let opts = BuildOptions {
        newton: NewtonOptions {
            max_iterations: 6,
            ..NewtonOptions::default()
        },
        ..BuildOptions::default()
    };
    let p = PointOptions {
        newton: opts.newton,
        ..PointOptions::default()
    };
    let mut films = rig().films(1000.0).unwrap();
    films.coefficient_method = CoefficientMethod::CentredDifferences;
    assert!(rig().solve(&mut films, -24.0, 1000.0, None, &p).is_err());
    let above = rig().solve(&mut films, -22.0, 1000.0, None, &p).unwrap();
    let mut p_warm = p.clone();
    p_warm.newton.relaxation = Relaxation::fixed(1.0);
    let warm = rig()
        .solve(&mut films, -24.0, 1000.0, Some(&above), &p_warm)
        .unwrap();
    let col = solve_column(rig(), &[-24.0, -22.0], 1000.0, &opts);
    assert!(col[0].converged && col[1].converged);
    assert_eq!(col[1], StateRecord::from(&above));
    assert_eq!(col[0], StateRecord::from(&warm));
}

#[test]
fn nothing_converges_with_a_zero_iteration_budget() {
    let opts = BuildOptions {
        newton: NewtonOptions {
            max_iterations: 0,
            ..NewtonOptions::default()
        },
        ..BuildOptions::default()
    };
    let db = build_database(
        rig(),
        &[0.0, 5.0],
        &[2000.0],
        Shard::FULL,
        &opts,
        &mut |_| {},
    )
    .unwrap();
    assert_eq!(db.converged_states(), 0);
    assert_eq!(db.converged_fraction(), 0.0);
    assert!(matches!(
        db.lookup_table(),
        Err(DbError::NoConvergedEntries { bearing: 0, .. })
    ));
    assert!(matches!(
        db.lambda_rms(100, 1),
        Err(DbError::DegenerateLambda { .. })
    ));
}

#[test]
fn bad_axes_and_shards_are_errors() {
    let o = BuildOptions::default();
    assert!(matches!(
        build_database(rig(), &[1.0, 0.0], &[1000.0], Shard::FULL, &o, &mut |_| {}),
        Err(DbError::NonMonotonicAxis { .. })
    ));
    assert!(matches!(
        build_database(
            rig(),
            &[0.0],
            &[1000.0],
            Shard { index: 1, count: 2 },
            &o,
            &mut |_| {}
        ),
        Err(DbError::BadShard { .. })
    ));
    let bad_lambda = BuildOptions {
        lambda: f64::NAN,
        ..BuildOptions::default()
    };
    assert!(matches!(
        build_database(
            rig(),
            &[0.0],
            &[1000.0],
            Shard::FULL,
            &bad_lambda,
            &mut |_| {}
        ),
        Err(DbError::BadLambda(_))
    ));
}

fn scratch_dir(tag: &str) -> std::path::PathBuf {
    let d = std::env::temp_dir().join(format!("rotorlab-dbb-{tag}-{}", std::process::id()));
    std::fs::create_dir_all(&d).unwrap();
    d
}

fn rotorlab(args: &[&str]) -> std::process::Output {
    std::process::Command::new(env!("CARGO_BIN_EXE_rotorlab"))
        .args(args)
        .output()
        .unwrap()
}

#[test]
fn cli_build_db_shards_merge_to_the_library_build() {
    let dir = scratch_dir("cli");
    let path = |name: &str| dir.join(name).to_str().unwrap().to_string();
    let axes = ["--loads", "0:20:3", "--speeds", "2000:6000:3"];
    let full = path("full.rldb");
    let _ = std::fs::remove_file(&full);
    let mut args = vec!["build-db", "--threads", "2", "--json", "--out", &full];
    args.extend(axes);
    let out = rotorlab(&args);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let v: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    assert_eq!(v["states"], 9);
    assert_eq!(v["converged_states"], 9);
    // The CLI (rayon pool) writes exactly what the serial library build produces.
    let lib = build_database(
        rig(),
        &[0.0, 10.0, 20.0],
        &[2000.0, 4000.0, 6000.0],
        Shard::FULL,
        &BuildOptions::default(),
        &mut |_| {},
    )
    .unwrap();
    assert!(std::fs::read(&full).unwrap() == lib.to_bytes());
    // Refuses to overwrite; --skip-existing keeps the file and succeeds.
    assert!(!rotorlab(&args).status.success());
    let mut skip = args.clone();
    skip.push("--skip-existing");
    assert!(rotorlab(&skip).status.success());
    // Two shards on one thread each, merged: byte-identical.
    let shards: Vec<String> = (0..2).map(|i| path(&format!("s{i}.rldb"))).collect();
    for (i, s) in shards.iter().enumerate() {
        let _ = std::fs::remove_file(s);
        let spec = format!("{i}/2");
        let mut a = vec!["build-db", "--threads", "1", "--shard", &spec, "--out", s];
        a.extend(axes);
        let out = rotorlab(&a);
        assert!(
            out.status.success(),
            "{}",
            String::from_utf8_lossy(&out.stderr)
        );
    }
    let merged = path("merged.rldb");
    let _ = std::fs::remove_file(&merged);
    let out = rotorlab(&["merge-db", &merged, &shards[1], &shards[0]]);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    assert!(std::fs::read(&merged).unwrap() == std::fs::read(&full).unwrap());
    // Bad axis specifications are errors.
    let out = rotorlab(&[
        "build-db",
        "--loads",
        "0:30",
        "--speeds",
        "1000:8000:2",
        "--out",
        &path("x.rldb"),
    ]);
    assert!(!out.status.success());
    assert!(String::from_utf8_lossy(&out.stderr).contains("START:STOP:COUNT"));
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn fine_continuation_steps_take_fewer_iterations_than_cold_starts() {
    // On the paper's 0.1 N load step, full Newton steps from the neighbour converge in fewer
    // iterations than the damped cold start (this is what makes the full grid affordable).
    let col = solve_column(rig(), &[10.0, 10.1, 10.2], 3000.0, &BuildOptions::default());
    eprintln!(
        "iterations {:?}",
        col.iter().map(|c| c.iterations).collect::<Vec<_>>()
    );
    assert!(col.iter().all(|c| c.converged && c.residual < 1e-5));
    assert!(col[1].iterations < col[0].iterations);
    assert!(col[2].iterations < col[0].iterations);
}
