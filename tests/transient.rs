//! The nonlinear transient on the Reynolds films (issue 17): the linear limit, the stability
//! threshold, the oil-whirl limit cycle, the time-step study, energy conservation and the
//! typed contact error. Tolerances are justified in docs/validation.md ("Transient orbits").
//!
//! Every film here runs on a coarse 36 × 9 Reynolds grid (the page’s coarsest live grid): each test compares the transient
//! with a linear analysis (or with itself) on the same discrete film, so the grid's own
//! discretisation error cancels, and the suite stays cheap.

use rotorlab::dynamics::{
    campbell, unbalance_response, CampbellOptions, DynamicModel, FixedSource, LiveSource, Unbalance,
};
use rotorlab::equilibrium::{PointOptions, Rig};
use rotorlab::film::Grid;
use rotorlab::rotor::{Assembly, LinearSupport, RotorModel, SupportCoefficients, SupportKind};
use rotorlab::transient::{
    disk_unbalances, static_state, steady_run, synchronous_harmonic, IntegratorOptions, Kick,
    RunOptions, Simulation, TransientError, TransientModel,
};

const GRID: Grid = Grid {
    n_theta: 36,
    n_z: 9,
};
const MODES: usize = 8;

fn rig() -> Rig {
    Rig::new(RotorModel::default_rig(), Some(GRID)).unwrap()
}

/// The Craig–Bampton model the transient uses (journals and disks retained).
fn reduced(rig: &Rig) -> DynamicModel {
    let disks: Vec<usize> = rig.model.disks.iter().map(|d| d.node).collect();
    DynamicModel::craig_bampton(&rig.assembly, MODES, &disks).unwrap()
}

fn disk_unbalance(rig: &Rig, u: f64) -> Vec<Unbalance> {
    disk_unbalances(&rig.model.disks, u)
}

fn forces_only(revolutions: f64) -> RunOptions {
    RunOptions {
        revolutions,
        film_moments: false,
        n_modes: MODES,
        ..RunOptions::default()
    }
}

/// Amplitude and phase (rad) of the synchronous x and y motion of every journal over the
/// last `revs` revolutions of a run.
fn journal_harmonics(
    run: &rotorlab::transient::SteadyRun,
    per_rev: usize,
    revs: usize,
) -> Vec<[(f64, f64); 2]> {
    let n = revs * per_rev;
    let t0 = run.trace.time_s[run.trace.len() - n];
    let omega_t0 = run.speed_rpm * std::f64::consts::TAU / 60.0 * t0;
    run.trace
        .journals
        .iter()
        .map(|j| {
            [
                synchronous_harmonic(&j.x_m[j.x_m.len() - n..], per_rev, omega_t0),
                synchronous_harmonic(&j.y_m[j.y_m.len() - n..], per_rev, omega_t0),
            ]
        })
        .collect()
}

#[test]
fn a_small_unbalance_orbit_matches_the_linear_unbalance_response() {
    let rig = rig();
    let speed = 2000.0;
    let load = 10.0;
    let unbalances = disk_unbalance(&rig, 2e-6);
    let opts = RunOptions {
        load_n: load,
        unbalances: unbalances.clone(),
        ..forces_only(60.0)
    };
    let run = steady_run(&rig, speed, &opts, None, &mut |_| true).unwrap();
    let per_rev = opts.integrator.steps_per_revolution;
    let got = journal_harmonics(&run, per_rev, 16);
    // The linear response on the same equilibrium's coefficients (eq. 17, 2 × 2 K and C).
    let supports: Vec<SupportCoefficients> = run
        .equilibrium
        .bearings
        .iter()
        .map(|b| SupportCoefficients {
            node: b.node,
            k: nalgebra::Matrix2::new(b.k[0][0], b.k[0][1], b.k[1][0], b.k[1][1]),
            c: nalgebra::Matrix2::new(b.c[0][0], b.c[0][1], b.c[1][0], b.c[1][1]),
        })
        .collect();
    let model = reduced(&rig);
    let nodes: Vec<usize> = run.equilibrium.bearings.iter().map(|b| b.node).collect();
    let lin = unbalance_response(
        &model,
        &mut FixedSource { supports },
        &[speed],
        &unbalances,
        &nodes,
    )
    .unwrap();
    let (mut worst_amp, mut worst_deg) = (0.0f64, 0.0f64);
    for (k, n) in lin.nodes.iter().enumerate() {
        let pairs = [
            (got[k][0], n.x_amp_m[0], n.x_phase_deg[0]),
            (got[k][1], n.y_amp_m[0], n.y_phase_deg[0]),
        ];
        for ((amp, ph), lin_amp, lin_deg) in pairs {
            let da = (amp - lin_amp).abs() / lin_amp;
            let dp = ((ph.to_degrees() - lin_deg + 540.0).rem_euclid(360.0) - 180.0).abs();
            worst_amp = worst_amp.max(da);
            worst_deg = worst_deg.max(dp);
        }
    }
    let c = run.trace.journals[0].clearance_m;
    let largest = lin.nodes.iter().map(|n| n.major_m[0]).fold(0.0, f64::max);
    eprintln!(
        "linear limit: largest journal orbit {:.3} C, amplitude error {:.3} %, phase {:.3}°",
        largest / c,
        100.0 * worst_amp,
        worst_deg
    );
    assert!(largest < 0.1 * c, "a small orbit: {:.3} C", largest / c);
    assert!(worst_amp <= 0.02, "amplitude error {worst_amp:.4}");
    assert!(worst_deg <= 2.0, "phase error {worst_deg:.3}°");
}

/// The lowest speed of `speeds` at which a Campbell branch (live coefficients at `load_n` on
/// the same grid and model, forces only) has lost its damping, interpolated linearly in ζ
/// between the grid speeds around the first sign change.
fn zero_damping_speed(rig: &Rig, load_n: f64, speeds: &[f64]) -> f64 {
    let model = reduced(rig);
    let mut src = LiveSource::new(rig, load_n, PointOptions::default()).unwrap();
    let opts = CampbellOptions {
        critical: None,
        ..CampbellOptions::default()
    };
    let c = campbell(&model, &mut src, speeds, &opts).unwrap();
    let zeta: Vec<f64> = speeds
        .iter()
        .map(|&s| {
            c.branches
                .iter()
                .flat_map(|b| b.points.iter().filter(move |p| p.speed_rpm == s))
                .map(|p| p.mode.damping_ratio)
                .fold(f64::INFINITY, f64::min)
        })
        .collect();
    let k = zeta
        .iter()
        .position(|&z| z < 0.0)
        .expect("a threshold in range");
    assert!(k > 0, "unstable from the first speed");
    let (z0, z1) = (zeta[k - 1], zeta[k]);
    speeds[k - 1] + (speeds[k] - speeds[k - 1]) * z0 / (z0 - z1)
}

/// Mean per-revolution largest distance of J1…J4 from their static positions over
/// revolutions [a, b) of a run, in clearances (the largest over the journals).
fn whirl_level(run: &rotorlab::transient::SteadyRun, per_rev: usize, a: usize, b: usize) -> f64 {
    run.trace
        .journals
        .iter()
        .map(|j| {
            let (x0, y0) = (j.x_m[0], j.y_m[0]);
            let mut sum = 0.0;
            for rev in a..b {
                let r = (rev * per_rev..(rev + 1) * per_rev)
                    .map(|k| (j.x_m[k] - x0).hypot(j.y_m[k] - y0))
                    .fold(0.0, f64::max);
                sum += r;
            }
            sum / (b - a) as f64 / j.clearance_m
        })
        .fold(0.0, f64::max)
}

const KICK: Kick = Kick {
    impulse_n_s: 2e-3,
    direction_deg: 0.0,
    node: None,
};

#[test]
fn a_kick_decays_one_step_below_the_campbell_threshold_and_grows_one_step_above() {
    let rig = rig();
    let step = 250.0;
    let speeds: Vec<f64> = (0..=20).map(|k| 3000.0 + step * k as f64).collect();
    for load in [0.0, 30.0] {
        let threshold = zero_damping_speed(&rig, load, &speeds);
        let mut levels = Vec::new();
        for speed in [threshold - step, threshold + step] {
            let opts = RunOptions {
                load_n: load,
                kick: Some(KICK),
                ..forces_only(40.0)
            };
            let run = steady_run(&rig, speed, &opts, None, &mut |_| true).unwrap();
            let per_rev = opts.integrator.steps_per_revolution;
            levels.push((
                whirl_level(&run, per_rev, 5, 15),
                whirl_level(&run, per_rev, 30, 40),
            ));
        }
        eprintln!(
            "threshold F = {load} N: Campbell zero damping {threshold:.0} rpm; whirl level \
             (revs 5–15 → 30–40, /C) below {:.4} → {:.4}, above {:.4} → {:.4}",
            levels[0].0, levels[0].1, levels[1].0, levels[1].1
        );
        assert!(levels[0].1 < levels[0].0, "decays below: {:?}", levels[0]);
        assert!(levels[1].1 > levels[1].0, "grows above: {:?}", levels[1]);
    }
}

#[test]
fn above_the_threshold_the_whirl_settles_into_a_bounded_sub_synchronous_limit_cycle() {
    let rig = rig();
    // F = 30 N: the Campbell threshold is 5019 rpm on this grid.
    let speed = 5400.0;
    let opts = RunOptions {
        load_n: 30.0,
        kick: Some(Kick {
            impulse_n_s: 1e-2,
            ..KICK
        }),
        spectrum_revolutions: 16,
        ..forces_only(100.0)
    };
    let run = steady_run(&rig, speed, &opts, None, &mut |_| true).unwrap();
    let per_rev = opts.integrator.steps_per_revolution;
    let ratio = run.dominant_order().unwrap();
    let h_min = run.h_min.iter().copied().fold(f64::INFINITY, f64::min);
    let early = whirl_level(&run, per_rev, 2, 6);
    let mid = whirl_level(&run, per_rev, 68, 84);
    let late = whirl_level(&run, per_rev, 84, 100);
    eprintln!(
        "limit cycle at {speed} rpm, F = 30 N: dominant {ratio:.3}X, whirl level {early:.3} → \
         {mid:.3} → {late:.3} C, h_min/C {h_min:.3}"
    );
    assert!(ratio > 0.2 && ratio < 0.6, "sub-synchronous: {ratio}");
    assert!(h_min > 0.0 && late < 1.0);
    assert!(late > 2.0 * early, "grew from the kick: {early} → {late}");
    // Settled: the last two 16-revolution windows agree (measured to 1e-3).
    assert!((late - mid).abs() < 0.02 * late, "settled: {mid} → {late}");
}

#[test]
fn halving_the_time_step_changes_the_orbit_by_less_than_half_a_percent() {
    let rig = rig();
    let mut amplitude = Vec::new();
    for steps in [64, 128] {
        let mut opts = RunOptions {
            load_n: 10.0,
            unbalances: disk_unbalance(&rig, 2e-5),
            ..forces_only(32.0)
        };
        opts.integrator.steps_per_revolution = steps;
        let run = steady_run(&rig, 2000.0, &opts, None, &mut |_| true).unwrap();
        let h = journal_harmonics(&run, steps, 16);
        let c = run.trace.journals[0].clearance_m;
        amplitude.push(
            h.iter()
                .flat_map(|j| [j[0].0 / c, j[1].0 / c])
                .collect::<Vec<_>>(),
        );
    }
    let worst = amplitude[0]
        .iter()
        .zip(&amplitude[1])
        .map(|(a, b)| (a - b).abs() / b)
        .fold(0.0, f64::max);
    eprintln!(
        "step halving: 1X amplitudes /C {:.5?} → {:.5?}, worst change {:.4} %",
        amplitude[0],
        amplitude[1],
        100.0 * worst
    );
    assert!(worst < 5e-3, "{worst}");
}

#[test]
fn energy_is_conserved_on_linear_undamped_supports_without_gyroscopics() {
    let mut model = RotorModel::default_rig();
    for s in model.supports.iter_mut() {
        s.kind = SupportKind::Linear(LinearSupport {
            k: [[1e6, 0.0], [0.0, 1e6]],
            c: [[0.0; 2]; 2],
        });
    }
    let disk = model.disks[1].node;
    let asm = Assembly::new(&model).unwrap();
    let tm = TransientModel::linear(&asm, MODES).unwrap();
    for (alpha, gyroscopics) in [(0.0, false), (0.0, true), (-0.1, false)] {
        let opts = IntegratorOptions {
            alpha,
            gyroscopics,
            ..IntegratorOptions::default()
        };
        let mut sim = Simulation::new(tm.clone(), 3000.0, &[], opts).unwrap();
        sim.kick(&Kick {
            impulse_n_s: 1e-2,
            direction_deg: 30.0,
            node: Some(disk),
        })
        .unwrap();
        let e0 = {
            let (r, v) = sim.state();
            tm.energy(r, v)
        };
        let mut energies = Vec::new();
        for _ in 0..100 {
            sim.advance(1.0, &mut |_| true).unwrap();
            let (r, v) = sim.state();
            energies.push(tm.energy(r, v));
        }
        let drift = energies
            .iter()
            .map(|e| (e - e0).abs() / e0)
            .fold(0.0, f64::max);
        eprintln!(
            "energy, α = {alpha}, gyroscopics {gyroscopics}: max |ΔE|/E₀ over 100 revs {drift:.3e}"
        );
        if alpha == 0.0 {
            assert!(drift < 1e-9, "{drift:e}");
        } else {
            // HHT-α dissipates: energy never grows, and falls.
            assert!(energies.windows(2).all(|w| w[1] <= w[0] * (1.0 + 1e-12)));
            assert!(energies[99] < e0);
        }
    }
}

#[test]
fn a_huge_unbalance_ends_in_a_typed_film_contact_error_not_a_nan() {
    let rig = rig();
    let opts = RunOptions {
        unbalances: disk_unbalance(&rig, 2e-3),
        ..forces_only(20.0)
    };
    match steady_run(&rig, 3000.0, &opts, None, &mut |_| true) {
        Err(TransientError::FilmContact {
            journal,
            time_s,
            revolution,
            h_min,
            ..
        }) => {
            eprintln!(
                "contact: {journal} at t = {time_s:.4} s (rev {revolution:.2}), h_min/C {h_min:.3}"
            );
            assert!(journal.starts_with('J') && time_s > 0.0 && revolution < 20.0);
            assert!(h_min.is_finite() && h_min <= 0.02);
        }
        other => panic!("expected contact, got {other:?}"),
    }
    // Bad arguments are errors in the user's terms.
    let bad = RunOptions {
        revolutions: -1.0,
        ..forces_only(1.0)
    };
    assert!(matches!(
        steady_run(&rig, 3000.0, &bad, None, &mut |_| true),
        Err(TransientError::InvalidArgument { .. })
    ));
    let _ = static_state(&rig, 0.0, 3000.0, false, None).unwrap();
}
