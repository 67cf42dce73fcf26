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

criterion_group!(benches, film_thickness_field);
criterion_main!(benches);
