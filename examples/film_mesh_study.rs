//! Mesh study of the Reynolds solver (docs/validation.md, "Reynolds solver (issue 3)"):
//! coefficients on N_θ × N_z against the 2× refined grid at ε = 0.8, half-Sommerfeld.
//! Run: `cargo run --release --example film_mesh_study`.

use rotorlab::film::{Bearing, FilmSolver, Grid, JournalState};

/// max |a − b| / max |b| over a 2 × 2 matrix.
fn rel(a: &[[f64; 2]; 2], b: &[[f64; 2]; 2]) -> f64 {
    let scale = b.iter().flatten().fold(0.0f64, |m, v| m.max(v.abs()));
    let diff = a
        .iter()
        .flatten()
        .zip(b.iter().flatten())
        .fold(0.0f64, |m, (x, y)| m.max((x - y).abs()));
    diff / scale
}

fn main() {
    let omega = 3000.0 * std::f64::consts::TAU / 60.0;
    let grids = [
        (36, 9),
        (48, 11),
        (60, 13),
        (72, 13),
        (72, 15),
        (72, 17),
        (96, 21),
    ];
    for (nt, nz) in grids {
        let grid = Grid::new(nt, nz);
        let mut worst = (0.0f64, 0.0);
        for ld in [0.25, 0.5, 1.0, 1.1, 1.5, 2.0] {
            for phi in [0.0, 0.7, 2.0] {
                let state = JournalState::from_polar(0.8, phi, 0.0, 0.0);
                let run = |g: Grid| {
                    let b = Bearing::new(0.06, ld * 0.06, 30e-6, 9e-3)
                        .unwrap()
                        .with_grid(g);
                    FilmSolver::new(&b)
                        .unwrap()
                        .coefficients(&state, omega)
                        .unwrap()
                        .1
                };
                let (coarse, fine) = (run(grid), run(grid.refined(2)));
                let e = rel(&coarse.k, &fine.k).max(rel(&coarse.c, &fine.c));
                if e > worst.0 {
                    worst = (e, ld);
                }
            }
        }
        println!(
            "{nt:>3} x {nz:<3} worst coefficient error {:.3} % (at L/D {})",
            100.0 * worst.0,
            worst.1
        );
    }
}
