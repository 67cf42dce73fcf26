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
}

criterion_group!(benches, film_thickness_field, film_solver);
criterion_main!(benches);
