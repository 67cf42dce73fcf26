//! Criterion bench of the nonlinear transient (issue 17): wall time of one simulated
//! revolution at 3000 rpm on the default rig (F = 0, disk unbalance, film moments on,
//! 64 steps per revolution), on the page's coarsest live grid 36 × 9 and on the default
//! 72 × 15. Revolutions per wall second = 1 / median. Recorded in docs/performance.md.

use criterion::{criterion_group, criterion_main, Criterion};
use rotorlab::equilibrium::Rig;
use rotorlab::film::Grid;
use rotorlab::rotor::RotorModel;
use rotorlab::transient::{
    disk_unbalances, static_state, IntegratorOptions, Simulation, TransientModel, DEFAULT_MODES,
};

fn simulation(grid: Grid) -> Simulation {
    let rig = Rig::new(RotorModel::default_rig(), Some(grid)).unwrap();
    let eq = static_state(&rig, 0.0, 3000.0, true, None).unwrap();
    let model = TransientModel::on_films(&rig, &eq, DEFAULT_MODES, true).unwrap();
    let unbalances = disk_unbalances(&rig.model.disks, 2e-6);
    let mut sim =
        Simulation::new(model, 3000.0, &unbalances, IntegratorOptions::default()).unwrap();
    // Past the start-up transient's first steps.
    sim.advance(2.0, &mut |_| true).unwrap();
    sim
}

fn transient_revolution(c: &mut Criterion) {
    let mut g = c.benchmark_group("transient_revolution_3000rpm");
    g.sample_size(10);
    for grid in [Grid::new(36, 9), Grid::DEFAULT] {
        let mut sim = simulation(grid);
        g.bench_function(format!("{}x{}", grid.n_theta, grid.n_z), |b| {
            b.iter(|| {
                sim.advance(1.0, &mut |_| true).unwrap();
                // Keep memory flat over many iterations.
                sim.take_trace();
            })
        });
    }
    g.finish();
}

criterion_group!(benches, transient_revolution);
criterion_main!(benches);
