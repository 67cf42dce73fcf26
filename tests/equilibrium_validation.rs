//! Validation of the coupled shaft–oil-film equilibrium (issue 5; tolerances justified in
//! docs/validation.md, "Coupled equilibrium").
#![cfg(not(target_arch = "wasm32"))]

use rotorlab::equilibrium::{
    EquilibriumError, EquilibriumState, NewtonOptions, PointOptions, Relaxation, Rig,
};
use rotorlab::rotor::{self, Dof, RotorModel};

fn solve_sweep(rig: &Rig, speed: f64, loads: &[f64]) -> Vec<EquilibriumState> {
    let mut films = rig.films(speed).unwrap();
    let opts = PointOptions::default();
    let mut out: Vec<EquilibriumState> = Vec::new();
    for &f in loads {
        let s = rig
            .solve(&mut films, f, speed, out.last(), &opts)
            .unwrap_or_else(|e| panic!("F = {f} N: {e}"));
        out.push(s);
    }
    out
}

/// Total external load of the rig: (ΣF_x, ΣF_y, moments) for the balance scale.
fn external_scale(rig: &Rig, load: f64) -> f64 {
    let a = &rig.assembly;
    let mut fy = 0.0;
    for node in 0..a.n_nodes() {
        let d = rotor::dof(node, Dof::Y);
        fy += a.f_g[d] + load * a.f_end_unit[d];
    }
    fy.abs()
}

#[test]
fn every_converged_state_balances_forces_and_moments() {
    let rig = Rig::default_rig().unwrap();
    let loads = [0.0, 5.0, 12.5, 25.0, 30.0];
    for speed in [1000.0, 3000.0, 8000.0] {
        for s in solve_sweep(&rig, speed, &loads) {
            let w = external_scale(&rig, s.load_n);
            let span = rig.assembly.node_z.last().unwrap();
            let [fx, fy, mx, my] = s.balance;
            assert!(
                fx.abs() < 1e-6 * w && fy.abs() < 1e-6 * w,
                "{speed} rpm {:?}",
                s.balance
            );
            assert!(mx.abs() < 1e-6 * w * span && my.abs() < 1e-6 * w * span);
            assert!(s.residual_rel < 1e-5 && s.iterations <= 200);
            for b in &s.bearings {
                assert!(b.eccentricity.is_finite() && b.eccentricity < 1.0);
                assert!(b.film_min_m > 0.0 && b.m_r >= b.eccentricity);
            }
        }
    }
}

/// A short, very stiff two-journal shaft with an off-centre disk: the reactions follow the
/// lever rule and each journal sits exactly where a single bearing carrying that reaction,
/// at the same tilt, would sit.
#[test]
fn stiff_shaft_reduces_to_independent_single_bearing_equilibria() {
    let toml = r#"
name = "stiff two-journal shaft"
gravity = true
[materials.stiff]
E = 2.11e13
nu = 0.3
rho = 7810
[[shaft.stations]]
z = 0.0
od = 0.04
material = "stiff"
n = 1
[[shaft.stations]]
z = 0.05
od = 0.04
material = "stiff"
n = 2
[[shaft.stations]]
z = 0.12
od = 0.04
material = "stiff"
n = 4
[[shaft.stations]]
z = 0.30
od = 0.04
material = "stiff"
n = 1
[[shaft.stations]]
z = 0.35
[[disks]]
name = "D"
z = 0.12
mass = 6.0
od = 0.12
[[supports]]
name = "A"
z = 0.05
type = "journal"
diameter = 0.04
length = 0.02
clearance = 40e-6
viscosity = 0.01
[[supports]]
name = "B"
z = 0.30
type = "journal"
diameter = 0.04
length = 0.02
clearance = 40e-6
viscosity = 0.01
[end_load]
z = 0.35
"#;
    let rig = Rig::new(RotorModel::from_toml_str(toml).unwrap(), None).unwrap();
    let speed = 3000.0;
    let state = solve_sweep(&rig, speed, &[4.0]).pop().unwrap();
    // Lever rule from the assembled loads (gravity of shaft and disk, 4 N at the tip).
    let a = &rig.assembly;
    let (mut w, mut m) = (0.0, 0.0);
    for node in 0..a.n_nodes() {
        let fy = a.f_g[rotor::dof(node, Dof::Y)] + 4.0 * a.f_end_unit[rotor::dof(node, Dof::Y)];
        w += fy;
        m += fy * a.node_z[node] + a.f_g[rotor::dof(node, Dof::PhiY)];
    }
    let (za, zb) = (state.bearings[0].z_m, state.bearings[1].z_m);
    let rb = (m - za * w) / (zb - za);
    let ra = w - rb;
    let fa = state.bearings[0].force_n;
    let fb = state.bearings[1].force_n;
    assert!(
        (fa[1] + ra).abs() < 1e-6 * w && (fb[1] + rb).abs() < 1e-6 * w,
        "{fa:?} {fb:?} {ra} {rb}"
    );
    assert!(fa[0].abs() < 1e-6 * w && fb[0].abs() < 1e-6 * w);
    // Each journal against a single-bearing equilibrium at its own tilt.
    let mut films = rig.films(speed).unwrap();
    for (i, r) in [ra, rb].into_iter().enumerate() {
        let b = &state.bearings[i];
        let d = &state.deflection[b.node];
        let single = films
            .solver(i)
            .equilibrium([0.0, r], d.s_x, d.s_y, rotorlab::units::rpm_to_rad_s(speed))
            .unwrap();
        let e = single.state.eccentricity();
        assert!(
            (e - b.eccentricity).abs() < 1e-6 * e,
            "{e} vs {}",
            b.eccentricity
        );
        assert!((single.state.attitude() - b.attitude_rad).abs() < 1e-6);
        // The shaft is stiff (100× steel's E): the tilt is the rigid-body tilt of the two
        // journal positions, up to the small elastic bending slope (≈ 2 % here).
        let rigid = (state.deflection[state.bearings[1].node].y_m
            - state.deflection[state.bearings[0].node].y_m)
            / (zb - za);
        assert!(
            (d.s_y - rigid).abs() < 0.05 * rigid.abs().max(1e-9),
            "{} vs {rigid}",
            d.s_y
        );
    }
}

#[test]
fn default_rig_at_zero_load_is_nearly_symmetric() {
    let rig = Rig::default_rig().unwrap();
    let s = solve_sweep(&rig, 3000.0, &[0.0]).pop().unwrap();
    let b = &s.bearings;
    let rel = |a: f64, c: f64| (a - c).abs() / a.abs().max(c.abs());
    for (i, j) in [(0, 3), (1, 2)] {
        assert!(
            rel(b[i].eccentricity, b[j].eccentricity) < 0.01,
            "{} {}",
            b[i].name,
            b[j].name
        );
        assert!(rel(b[i].m_r, b[j].m_r) < 0.01);
        let (wi, wj) = (
            b[i].force_n[0].hypot(b[i].force_n[1]),
            b[j].force_n[0].hypot(b[j].force_n[1]),
        );
        assert!(rel(wi, wj) < 0.01, "{wi} {wj}");
        let (ki, kj) = (b[i].k[0][0] + b[i].k[1][1], b[j].k[0][0] + b[j].k[1][1]);
        assert!(rel(ki, kj) < 0.01, "{ki} {kj}");
    }
}

/// The paper's Fig. 8 trend at 3000 rpm over F = 0–25 N: J4's M_r at least doubles while J1
/// and J3 fall. (Table in docs/validation.md.)
#[test]
fn end_load_strengthens_j4_and_weakens_j1_and_j3() {
    let rig = Rig::default_rig().unwrap();
    let loads: Vec<f64> = (0..=5).map(|i| 5.0 * f64::from(i)).collect();
    let s = solve_sweep(&rig, 3000.0, &loads);
    let m = |k: usize, b: usize| s[k].bearings[b].m_r;
    let last = loads.len() - 1;
    assert!(
        m(last, 3) >= 2.0 * m(0, 3),
        "J4: {} → {}",
        m(0, 3),
        m(last, 3)
    );
    assert!(m(last, 0) < m(0, 0), "J1: {} → {}", m(0, 0), m(last, 0));
    assert!(m(last, 2) < m(0, 2), "J3: {} → {}", m(0, 2), m(last, 2));
    // Monotone along the sweep for J4 and J3.
    for k in 1..=last {
        assert!(m(k, 3) > m(k - 1, 3) && m(k, 2) < m(k - 1, 2));
    }
}

#[test]
fn warm_start_and_paper_relaxation_reach_the_same_state() {
    // All three solves stop on a tighter r_rel (1e-10 instead of eq. 14's 1e-5): two
    // iterates that both merely satisfy 1e-5 may differ by ~1e-5 in ε on this flexible rig,
    // and the claim here is that the paths lead to the same state, not where they stop.
    let rig = Rig::default_rig().unwrap();
    let mut films = rig.films(3000.0).unwrap();
    let mut opts = PointOptions::default();
    opts.newton.tol_rel = 1e-10;
    let cold = rig.solve(&mut films, 20.0, 3000.0, None, &opts).unwrap();
    let near = rig.solve(&mut films, 19.0, 3000.0, None, &opts).unwrap();
    let warm = rig
        .solve(&mut films, 20.0, 3000.0, Some(&near), &opts)
        .unwrap();
    let paper = PointOptions {
        newton: NewtonOptions {
            relaxation: Relaxation::fixed(0.4),
            tol_rel: 1e-10,
            ..NewtonOptions::default()
        },
        ..PointOptions::default()
    };
    let fixed = rig.solve(&mut films, 20.0, 3000.0, None, &paper).unwrap();
    assert!(fixed.iterations <= 200 && fixed.iterations > cold.iterations);
    assert!(fixed
        .history
        .iter()
        .all(|h| (h.relaxation - 0.4).abs() < 1e-12));
    for other in [&warm, &fixed] {
        for (a, b) in cold.bearings.iter().zip(&other.bearings) {
            assert!((a.eccentricity - b.eccentricity).abs() < 1e-6);
            assert!((a.m_r - b.m_r).abs() < 1e-6);
        }
    }
}

#[test]
fn impossible_load_is_a_typed_error_not_a_nan() {
    let rig = Rig::default_rig().unwrap();
    let mut films = rig.films(1000.0).unwrap();
    let opts = PointOptions {
        newton: NewtonOptions {
            max_iterations: 60,
            ..NewtonOptions::default()
        },
        ..PointOptions::default()
    };
    match rig.solve(&mut films, 5.0e4, 1000.0, None, &opts) {
        Err(EquilibriumError::NotConverged {
            last,
            iterations,
            residual_rel,
            ..
        }) => {
            assert_eq!(last.len(), 16);
            assert!(iterations <= 60 && residual_rel.is_finite());
        }
        Err(EquilibriumError::FilmContact { .. }) | Err(EquilibriumError::Film(_)) => {}
        Err(e) => panic!("unexpected error kind: {e}"),
        Ok(s) => panic!("50 kN cannot be carried: {:?}", s.bearings[3].eccentricity),
    }
    assert!(rig
        .solve(&mut films, f64::NAN, 1000.0, None, &opts)
        .is_err());
}

#[test]
fn continuation_step_reaches_the_cold_state_in_fewer_iterations() {
    // `Rig::solve_continued` takes undamped Newton steps from the neighbouring state; it must
    // land on the same equilibrium as a cold damped solve (both to r_rel < 1e-10, see
    // `warm_start_and_paper_relaxation_reach_the_same_state`; exact Newton matrices at every
    // step, since the chord reuse of warm starts only pays at eq. 14's 1e-5) with fewer
    // iterations: 3 against 5 here.
    let rig = Rig::default_rig().unwrap();
    let mut films = rig.films(3000.0).unwrap();
    let mut opts = PointOptions::default();
    opts.newton.tol_rel = 1e-10;
    opts.newton.reuse_jacobian = false;
    let near = rig.solve(&mut films, 12.0, 3000.0, None, &opts).unwrap();
    let cold = rig.solve(&mut films, 12.5, 3000.0, None, &opts).unwrap();
    let cont = rig
        .solve_continued(&mut films, 12.5, 3000.0, Some(&near), &opts)
        .unwrap();
    assert!(
        cont.iterations < cold.iterations,
        "{} vs {}",
        cont.iterations,
        cold.iterations
    );
    for (a, b) in cold.bearings.iter().zip(&cont.bearings) {
        assert!((a.eccentricity - b.eccentricity).abs() < 1e-6);
        assert!((a.m_r - b.m_r).abs() < 1e-6);
        assert!((a.attitude_rad - b.attitude_rad).abs() < 1e-6);
    }
    // Without a warm state it is the plain cold solve.
    let again = rig
        .solve_continued(&mut films, 12.5, 3000.0, None, &opts)
        .unwrap();
    assert_eq!(again.iterations, cold.iterations);
}
