//! Native benchmarks of rotorlab's kernels (criterion). Each kernel here has a twin in
//! `scripts/bench-wasm` so that the wasm/native ratio is measured side by side; results
//! are recorded in docs/performance.md.

use criterion::{criterion_group, criterion_main, Criterion};
use std::hint::black_box;

fn film_thickness_field(c: &mut Criterion) {
    // The same work as the wasm bench's `minFilmThickness(0.8, 30, 0.4, 60, 4096)`.
    c.bench_function("min_film_thickness_4096", |b| {
        b.iter(|| {
            rotorlab::web::min_film_thickness(
                black_box(0.8),
                black_box(30.0),
                black_box(0.4),
                black_box(60.0),
                4096,
            )
        })
    });
}

/// A synthetic 31 loads × 71 speeds × 4 bearings database (the browser-sized grid) with
/// ~5 % unconverged states, so that decoding and the fill rule see realistic content.
fn synthetic_database() -> rotorlab::database::Database {
    use rotorlab::database::{BearingRecord, Database, DatabaseMeta, SplitMix64, StateRecord};
    let loads: Vec<f64> = (0..31).map(f64::from).collect();
    let speeds: Vec<f64> = (0..71).map(|j| 1000.0 + 100.0 * f64::from(j)).collect();
    let names = (1..=4).map(|b| format!("J{b}")).collect();
    let mut db = Database::new(DatabaseMeta::new(1, names), loads, speeds).unwrap();
    let mut rng = SplitMix64::new(2024);
    for i in 0..31 {
        for j in 0..71 {
            let converged = rng.next_f64() > 0.05;
            let bearings = (0..4)
                .map(|_| BearingRecord::from_values(std::array::from_fn(|_| rng.next_f64()), true))
                .collect();
            let state = StateRecord {
                converged,
                iterations: 9,
                residual: 1e-9,
                bearings,
            };
            db.set_state(i, j, state).unwrap();
        }
    }
    db
}

fn database(c: &mut Criterion) {
    let db = synthetic_database();
    let bytes = db.to_bytes();
    c.bench_function("db_decode_31x71x4", |b| {
        b.iter(|| rotorlab::database::Database::from_bytes(black_box(&bytes)).unwrap())
    });
    c.bench_function("db_lookup_table_31x71x4", |b| {
        b.iter(|| black_box(&db).lookup_table().unwrap())
    });
    let table = db.lookup_table().unwrap();
    let mut rng = rotorlab::database::SplitMix64::new(7);
    let points: Vec<(f64, f64)> = (0..10_000)
        .map(|_| (30.0 * rng.next_f64(), 1000.0 + 7000.0 * rng.next_f64()))
        .collect();
    c.bench_function("db_lookup_10k", |b| {
        b.iter(|| {
            let mut acc = 0.0;
            for &(f, w) in black_box(&points) {
                acc += table.lookup(f, w).unwrap().bearings[3].k[0][0];
            }
            acc
        })
    });
}

/// The default rig (112 DOF) with its four journals replaced by isotropic 3e6 N/m springs
/// (damping 300 N s/m), at 3000 rpm.
fn rotor_rig() -> (
    rotorlab::rotor::Assembly,
    Vec<rotorlab::rotor::SupportCoefficients>,
) {
    use rotorlab::rotor::{Assembly, RotorModel, SupportCoefficients};
    let asm = Assembly::new(&RotorModel::default_rig()).expect("default rig assembles");
    let extra = asm
        .journals
        .iter()
        .map(|j| SupportCoefficients::isotropic(j.node, 3e6, 300.0))
        .collect();
    (asm, extra)
}

fn rotor_kernels(c: &mut Criterion) {
    use rotorlab::rotor::{modal_analysis, quadratic_eigen, Assembly, ModalMethod, RotorModel};
    let model = RotorModel::default_rig();
    c.bench_function("rotor_parse_default_rig", |b| {
        b.iter(|| RotorModel::from_toml_str(black_box(rotorlab::rotor::DEFAULT_RIG_TOML)))
    });
    c.bench_function("rotor_assembly_112dof", |b| {
        b.iter(|| Assembly::new(black_box(&model)))
    });
    let (asm, extra) = rotor_rig();
    let speed = 3000.0 * std::f64::consts::PI / 30.0;
    c.bench_function("rotor_modal_full_112dof", |b| {
        b.iter(|| modal_analysis(&asm, black_box(speed), &extra, ModalMethod::Full))
    });
    c.bench_function("rotor_modal_reduced30_112dof", |b| {
        b.iter(|| {
            modal_analysis(
                &asm,
                black_box(speed),
                &extra,
                ModalMethod::Reduced { n_basis: 30 },
            )
        })
    });
    c.bench_function("rotor_modal_reduced20_112dof", |b| {
        b.iter(|| {
            modal_analysis(
                &asm,
                black_box(speed),
                &extra,
                ModalMethod::Reduced { n_basis: 20 },
            )
        })
    });
    let masters = asm.journal_dofs();
    c.bench_function("rotor_condense_journals_112dof", |b| {
        b.iter(|| asm.condense(black_box(&asm.k_s), &masters))
    });
    let (k, cm) = asm.system_matrices(speed, &extra).expect("matrices");
    c.bench_function("rotor_eigenvalues_only_112dof", |b| {
        b.iter(|| quadratic_eigen(&asm.m, black_box(&cm), &k, false))
    });
}

/// The Reynolds solver on the default production grid (72 × 15, half-Sommerfeld) for the
/// paper's Table 1 bearing at ε = 0.8, 3000 rpm, slightly tilted.
fn film_solver(c: &mut Criterion) {
    use rotorlab::film::{Bearing, FilmSolver, JournalState};
    let bearing = Bearing::new(0.06, 0.066, 30e-6, 9e-3).unwrap();
    let mut solver = FilmSolver::new(&bearing).unwrap();
    let omega = 3000.0 * std::f64::consts::TAU / 60.0;
    let state = JournalState::from_polar(0.8, 0.7, 0.002f64.to_radians(), 1.2);
    c.bench_function("film_static_solve_72x15", |b| {
        b.iter(|| solver.solve(black_box(&state), omega).unwrap())
    });
    c.bench_function("film_coefficients_8_72x15", |b| {
        b.iter(|| solver.coefficients(black_box(&state), omega).unwrap())
    });
    c.bench_function("film_jacobian_4x4_72x15", |b| {
        b.iter(|| solver.jacobian(black_box(&state), omega).unwrap())
    });
    c.bench_function("film_equilibrium_72x15", |b| {
        b.iter(|| {
            solver
                .equilibrium(black_box([0.0, 20_000.0]), 0.0, 0.0, omega)
                .unwrap()
        })
    });
    // The portable band kernels (what wasm32 runs, there in simd128) on this CPU: the fair
    // native baseline of the wasm/native ratio when the native figure uses AVX2 + FMA.
    rotorlab::film::use_portable_kernels(true);
    let mut portable = FilmSolver::new(&bearing).unwrap();
    rotorlab::film::use_portable_kernels(false);
    c.bench_function("film_static_solve_72x15_portable", |b| {
        b.iter(|| portable.solve(black_box(&state), omega).unwrap())
    });
    c.bench_function("film_coefficients_8_72x15_portable", |b| {
        b.iter(|| portable.coefficients(black_box(&state), omega).unwrap())
    });
    c.bench_function("film_jacobian_4x4_72x15_portable", |b| {
        b.iter(|| portable.jacobian(black_box(&state), omega).unwrap())
    });
}

#[path = "../tests/plot_samples/mod.rs"]
mod plot_samples;

fn plot_kernels(c: &mut Criterion) {
    use rotorlab::plot::{draw_campbell, svg::render_svg, Style};
    // A 73 × 21 node (θ, z*) grid rasterised for a 600 × 300 px plotting area.
    let (p, _) = plot_samples::field(73, 21, 0.7, 0.5);
    c.bench_function("plot_heatmap_rgba_600x300", |b| {
        b.iter(|| black_box(&p).rgba(600, 300).unwrap())
    });
    // Four branches × 57 speeds, four criticals, 1X line, rendered to an SVG string.
    let data = plot_samples::campbell(57);
    let style = Style::default();
    c.bench_function("plot_campbell_svg", |b| {
        b.iter(|| render_svg(760, 460, |a| draw_campbell(a, black_box(&data), &style)).unwrap())
    });
}

/// One coupled FSI point of the default rig (4 journals, 72 × 15 film grid) at 12.5 N and
/// 3000 rpm: cold (from the journals held centred) and warm-started from 12 N.
fn equilibrium_point(c: &mut Criterion) {
    use rotorlab::equilibrium::{PointOptions, Rig};
    let rig = Rig::default_rig().expect("default rig");
    let mut films = rig.films(3000.0).expect("films");
    let opts = PointOptions::default();
    c.bench_function("equilibrium_point_cold", |b| {
        b.iter(|| {
            rig.solve(&mut films, black_box(12.5), 3000.0, None, &opts)
                .unwrap()
        })
    });
    let near = rig.solve(&mut films, 12.0, 3000.0, None, &opts).unwrap();
    c.bench_function("equilibrium_point_warm", |b| {
        b.iter(|| {
            rig.solve(&mut films, black_box(12.5), 3000.0, Some(&near), &opts)
                .unwrap()
        })
    });
    // The continuation step the page's sliders and the database builder use: undamped
    // Newton from the neighbouring state (falls back to the damped start if that fails).
    c.bench_function("equilibrium_point_continued", |b| {
        b.iter(|| {
            rig.solve_continued(&mut films, black_box(12.5), 3000.0, Some(&near), &opts)
                .unwrap()
        })
    });
    // Portable band kernels (see film_solver), for the wasm/native comparison.
    rotorlab::film::use_portable_kernels(true);
    let mut portable = rig.films(3000.0).expect("films");
    rotorlab::film::use_portable_kernels(false);
    c.bench_function("equilibrium_point_warm_portable", |b| {
        b.iter(|| {
            rig.solve(&mut portable, black_box(12.5), 3000.0, Some(&near), &opts)
                .unwrap()
        })
    });
}

/// One database speed column of the default rig: 31 loads 0–30 N by continuation
/// (`database::build::solve_column`, serial), at the slowest (1000 rpm) and a mid speed;
/// throughput in states/s.
fn db_build_column(c: &mut Criterion) {
    use rotorlab::database::build::{solve_column, BuildOptions};
    use rotorlab::equilibrium::Rig;
    use rotorlab::units::linspace;
    let rig = Rig::default_rig().expect("default rig");
    let loads = linspace(0.0, 30.0, 31);
    let opts = BuildOptions::default();
    let mut g = c.benchmark_group("db_build_column_31_loads");
    g.sample_size(10);
    g.throughput(criterion::Throughput::Elements(loads.len() as u64));
    for speed in [1000.0, 4500.0] {
        g.bench_function(format!("{speed}rpm"), |b| {
            b.iter(|| solve_column(&rig, black_box(&loads), speed, &opts))
        });
    }
    g.finish();
}

/// Rotordynamics on the shipped database `www/data/default-rig.rldb` (the page's case;
/// scripts/bench-wasm has the twins): a Campbell diagram of the default rig at 25 N over
/// 141 speeds 1000–8000 rpm on the session's Craig–Bampton model, including the critical
/// speeds and the chart conversion; and a load continuation over 31 loads (71 speeds each).
fn dynamics_kernels(c: &mut Criterion) {
    use rotorlab::dynamics::{linspace, track_loads, TableSource, TrackOptions};
    use rotorlab::view::Session;
    let path = concat!(env!("CARGO_MANIFEST_DIR"), "/www/data/default-rig.rldb");
    let bytes = std::fs::read(path).expect("www/data/default-rig.rldb");
    let session = Session::default_rig(&bytes).expect("session");
    c.bench_function("dyn_campbell_141", |b| {
        b.iter(|| {
            session
                .campbell_view(black_box(25.0), 1000.0, 8000.0, 141)
                .unwrap()
        })
    });
    let loads = linspace(0.0, 30.0, 31).unwrap();
    let speeds = linspace(1000.0, 8000.0, 71).unwrap();
    let mut g = c.benchmark_group("dyn");
    g.sample_size(10);
    g.bench_function("dyn_track_31_loads", |b| {
        b.iter(|| {
            let mut make =
                |f: f64| -> Result<Box<dyn rotorlab::dynamics::CoefficientSource + '_>, _> {
                    Ok(Box::new(TableSource::new(
                        &session.table,
                        &session.assembly,
                        f,
                        true,
                    )?))
                };
            track_loads(
                &session.model,
                &mut make,
                &loads,
                &speeds,
                &TrackOptions::default(),
            )
            .unwrap()
        })
    });
    g.finish();
}

criterion_group!(dyn_benches, dynamics_kernels);
criterion_group!(
    benches,
    db_build_column,
    equilibrium_point,
    film_thickness_field,
    film_solver,
    database,
    rotor_kernels
);
criterion_group!(plot_benches, plot_kernels);
criterion_main!(dyn_benches, benches, plot_benches);
