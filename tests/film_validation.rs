#![cfg(not(target_arch = "wasm32"))]
//! Validation of the finite-length Reynolds solver (issue 3). Every tolerance is justified
//! in docs/validation.md, section "Reynolds solver (issue 3)".

use rotorlab::film::reference::{long_bearing_force_rt, short_bearing_xy};
use rotorlab::film::{
    Bearing, Cavitation, CoefficientOptions, DynamicCoefficients, FilmError, FilmSolver, Grid,
    JournalState,
};
use std::f64::consts::{PI, TAU};

const RPM3000: f64 = rotorlab::units::rpm_to_rad_s(3000.0);

/// max |a − b| / max |b| over the entries of two 2 × 2 matrices.
fn rel_matrix(a: &[[f64; 2]; 2], b: &[[f64; 2]; 2]) -> f64 {
    let scale = b.iter().flatten().fold(0.0f64, |m, v| m.max(v.abs()));
    a.iter()
        .flatten()
        .zip(b.iter().flatten())
        .fold(0.0f64, |m, (x, y)| m.max((x - y).abs()))
        / scale
}

fn rel(a: f64, b: f64) -> f64 {
    (a - b).abs() / b.abs()
}

fn table1_bearing(grid: Grid) -> Bearing {
    Bearing::new(0.06, 1.1 * 0.06, 30e-6, 9e-3)
        .unwrap()
        .with_grid(grid)
}

#[test]
fn ocvirk_short_bearing_forces_and_all_eight_coefficients() {
    // Two small L/D; the short-bearing model error is O((L/D)²), so the Richardson
    // extrapolation (4 X(L/D) − X(2 L/D)) / 3 must approach the closed form much closer.
    let (eps, phi) = (0.5, 0.7);
    let state = JournalState::from_polar(eps, phi, 0.0, 0.0);
    let run = |ld: f64| {
        let b = Bearing::new(0.05, 0.05 * ld, 50e-6, 0.01)
            .unwrap()
            .with_grid(Grid::new(288, 9));
        let mut solver = FilmSolver::new(&b).unwrap();
        let (sol, co) = solver.coefficients(&state, RPM3000).unwrap();
        (b, sol.force_n, co)
    };
    let (b1, f1, c1) = run(0.05);
    let (_, f2, c2) = run(0.1);
    let r1 = short_bearing_xy(&b1, eps, phi, RPM3000);
    // The reference scales as L³: compare the L/D = 0.1 result scaled by 1/8.
    let extrap = |x1: f64, x2: f64| (4.0 * x1 - x2 / 8.0) / 3.0;
    let fscale = r1.force_n[0].hypot(r1.force_n[1]);
    for i in 0..2 {
        let direct = (f1[i] - r1.force_n[i]).abs() / fscale;
        let richardson = (extrap(f1[i], f2[i]) - r1.force_n[i]).abs() / fscale;
        assert!(direct < 0.01, "F[{i}] direct {direct}");
        assert!(richardson < 0.002, "F[{i}] extrapolated {richardson}");
    }
    let ex = |a: &DynamicCoefficients, b: &DynamicCoefficients, k: bool| {
        let (ma, mb) = if k { (a.k, b.k) } else { (a.c, b.c) };
        let mut out = [[0.0; 2]; 2];
        for i in 0..2 {
            for j in 0..2 {
                out[i][j] = extrap(ma[i][j], mb[i][j]);
            }
        }
        out
    };
    let (dk, dc) = (rel_matrix(&c1.k, &r1.k), rel_matrix(&c1.c, &r1.c));
    let (ek, ec) = (
        rel_matrix(&ex(&c1, &c2, true), &r1.k),
        rel_matrix(&ex(&c1, &c2, false), &r1.c),
    );
    println!("Ocvirk: direct K {dk:.2e} C {dc:.2e}; extrapolated K {ek:.2e} C {ec:.2e}");
    assert!(dk < 0.01 && dc < 0.01, "direct K {dk} C {dc}");
    assert!(ek < 0.002 && ec < 0.002, "extrapolated K {ek} C {ec}");
    // Every coefficient individually (none is small at this attitude).
    for i in 0..2 {
        for j in 0..2 {
            assert!(rel(c1.k[i][j], r1.k[i][j]) < 0.015, "K[{i}][{j}]");
            assert!(rel(c1.c[i][j], r1.c[i][j]) < 0.015, "C[{i}][{j}]");
        }
    }
}

#[test]
fn long_bearing_limit_at_large_l_over_d() {
    // End leakage reduces the load by a boundary layer of width ~R at each end, i.e. a
    // relative deficit ∝ D/L: it must halve from L/D = 8 to 16, and the Richardson value
    // 2 F(16) − F(8) must match the Gümbel closed form.
    let eps = 0.6;
    let state = JournalState::from_polar(eps, 0.0, 0.0, 0.0);
    let run = |ld: f64| {
        let nz = (16.0 * ld) as usize + 1;
        let b = Bearing::new(0.05, 0.05 * ld, 50e-6, 0.01)
            .unwrap()
            .with_grid(Grid::new(96, nz));
        let mut solver = FilmSolver::new(&b).unwrap();
        let sol = solver.solve(&state, RPM3000).unwrap();
        let f = long_bearing_force_rt(&b, eps, RPM3000);
        // φ = 0: e_r = +x, e_t = +y.
        (sol.force_n, f)
    };
    let (f8, r8) = run(8.0);
    let (f16, r16) = run(16.0);
    let w = |f: [f64; 2]| f[0].hypot(f[1]);
    let deficit8 = 1.0 - w(f8) / w(r8);
    let deficit16 = 1.0 - w(f16) / w(r16);
    println!("long bearing deficits: L/D 8 {deficit8:.4}, 16 {deficit16:.4}");
    assert!(deficit16 > 0.0 && deficit16 < 0.05, "{deficit16}");
    let ratio = deficit8 / deficit16;
    assert!((1.8..2.2).contains(&ratio), "deficit ratio {ratio}");
    // Richardson per component, per unit length.
    for i in 0..2 {
        let extrapolated = 2.0 * f16[i] / 16.0 - f8[i] / 8.0;
        let reference = r16[i] / 16.0;
        let e = (extrapolated - reference).abs() / (r16[0].hypot(r16[1]) / 16.0);
        assert!(e < 0.005, "component {i}: {e}");
    }
}

#[test]
fn default_grid_coefficients_within_one_percent_of_the_refined_grid() {
    let g = Grid::default();
    assert_eq!(g, Grid::new(72, 15));
    for (ld, phi, ki) in [
        (0.5, 0.7, 0.0),
        (1.1, 2.0, 0.0),
        (2.0, 0.0, 0.0),
        (1.0, 0.7, 0.1),
    ] {
        let l = 0.06 * ld;
        let gamma = f64::atan(ki * 30e-6 / l);
        let state = JournalState::from_polar(0.8, phi, gamma, phi + 1.0);
        let run = |grid: Grid| {
            let b = Bearing::new(0.06, l, 30e-6, 9e-3).unwrap().with_grid(grid);
            FilmSolver::new(&b)
                .unwrap()
                .coefficients(&state, RPM3000)
                .unwrap()
        };
        let (s1, c1) = run(g);
        let (s2, c2) = run(g.refined(2));
        let (ek, ec) = (rel_matrix(&c1.k, &c2.k), rel_matrix(&c1.c, &c2.c));
        let ef = rel(s1.load_capacity_n, s2.load_capacity_n);
        println!("L/D {ld} ki {ki}: K {ek:.4} C {ec:.4} W {ef:.4}");
        assert!(ek < 0.01 && ec < 0.01, "L/D {ld}: K {ek} C {ec}");
        assert!(ef < 0.005, "load {ef}");
    }
}

#[test]
fn second_order_mesh_convergence() {
    // Successive refinements of the load and coefficients shrink by ≈ 4 (second order):
    // ratio of the differences (g, 2g) and (2g, 4g) lies in [2.5, 6].
    let b0 = table1_bearing(Grid::new(36, 9));
    let state = JournalState::from_polar(0.6, 0.9, 0.0, 0.0);
    let mut loads = Vec::new();
    let mut kxx = Vec::new();
    for f in [1, 2, 4] {
        let b = b0.clone().with_grid(b0.grid.refined(f));
        let (sol, co) = FilmSolver::new(&b)
            .unwrap()
            .coefficients(&state, RPM3000)
            .unwrap();
        loads.push(sol.load_capacity_n);
        kxx.push(co.k[0][0] + co.k[1][1]);
    }
    let order = |v: &[f64]| (v[1] - v[0]) / (v[2] - v[1]);
    println!("ratios: load {} trace K {}", order(&loads), order(&kxx));
    assert!((2.5..6.0).contains(&order(&loads)), "{}", order(&loads));
    assert!((2.5..6.0).contains(&order(&kxx)), "{}", order(&kxx));
}

#[test]
fn aligned_journal_has_zero_moments_and_tilt_gives_restoring_moments() {
    let b = table1_bearing(Grid::default());
    let mut solver = FilmSolver::new(&b).unwrap();
    for (eps, phi) in [(0.3, 0.0), (0.7, 1.3), (0.9, 4.0)] {
        let sol = solver
            .solve(&JournalState::from_polar(eps, phi, 0.0, 0.0), RPM3000)
            .unwrap();
        let scale = sol.load_capacity_n * b.length_m;
        for m in sol.moment_nm {
            assert!(m.abs() < 1e-12 * scale, "moment {m} vs {scale}");
        }
    }
    // A tilted concentric journal: zero net force (symmetry θ → θ + π, z → −z) but a
    // moment; its direct angular stiffness −∂M_φx/∂S_x is positive.
    let s = JournalState::from_cartesian(0.0, 0.0, 2e-4, 0.0);
    let sol = solver.solve(&s, RPM3000).unwrap();
    let m = sol.moment_nm[0].hypot(sol.moment_nm[1]);
    assert!(m > 0.0);
    assert!(
        sol.load_capacity_n < 1e-10 * m / b.length_m,
        "{}",
        sol.load_capacity_n
    );
    let (_, jac) = solver
        .jacobian(&JournalState::from_polar(0.5, 1.0, 0.0, 0.0), RPM3000)
        .unwrap();
    let k = jac.stiffness_dof_order();
    assert!(k[1][1] > 0.0 && k[3][3] > 0.0, "angular stiffness {:?}", k);
    // Aligned journal: force does not depend on the slopes to first order, by symmetry.
    let scale = k[0][0].abs() * b.length_m;
    assert!(k[0][1].abs() < 1e-9 * scale && k[0][3].abs() < 1e-9 * scale);
}

#[test]
fn coefficients_insensitive_to_the_perturbation_size() {
    let b = table1_bearing(Grid::default());
    let mut solver = FilmSolver::new(&b).unwrap();
    for (eps, gamma) in [(0.5, 0.0), (0.8, 0.0), (0.6, 0.003f64.to_radians())] {
        let state = JournalState::from_polar(eps, 0.9, gamma, 2.0);
        let (_, base) = solver.coefficients(&state, RPM3000).unwrap();
        for factor in [0.25, 4.0] {
            let options = CoefficientOptions {
                displacement_step: 1e-4 * factor,
                velocity_step: 1e-4 * factor,
            };
            let (_, c) = solver.coefficients_with(&state, RPM3000, &options).unwrap();
            let (ek, ec) = (rel_matrix(&c.k, &base.k), rel_matrix(&c.c, &base.c));
            println!("eps {eps} ×{factor}: K {ek:.2e} C {ec:.2e}");
            assert!(ek < 0.002 && ec < 0.002, "eps {eps} ×{factor}: {ek} {ec}");
            // Signs preserved.
            for (x, y) in c.k.iter().flatten().zip(base.k.iter().flatten()) {
                assert_eq!(x.signum(), y.signum());
            }
        }
    }
}

#[test]
fn tangent_jacobian_matches_centred_differences() {
    let b = table1_bearing(Grid::default());
    let mut solver = FilmSolver::new(&b).unwrap();
    let state = JournalState::from_polar(0.7, 0.8, 0.004f64.to_radians(), 1.5);
    let (_, co) = solver.coefficients(&state, RPM3000).unwrap();
    let (_, jac) = solver.jacobian(&state, RPM3000).unwrap();
    let (ek, ec) = (
        rel_matrix(&jac.stiffness(), &co.k),
        rel_matrix(&jac.damping(), &co.c),
    );
    assert!(ek < 1e-4 && ec < 1e-4, "{ek} {ec}");
    // Slope columns against centred differences of force and moment.
    let h = 1e-7;
    for q in 0..2 {
        let mut plus = state;
        let mut minus = state;
        if q == 0 {
            plus.s_x += h;
            minus.s_x -= h;
        } else {
            plus.s_y += h;
            minus.s_y -= h;
        }
        let fp = solver.solve(&plus, RPM3000).unwrap();
        let fm = solver.solve(&minus, RPM3000).unwrap();
        let d = [
            (fp.force_n[0] - fm.force_n[0]) / (2.0 * h),
            (fp.force_n[1] - fm.force_n[1]) / (2.0 * h),
            (fp.moment_nm[0] - fm.moment_nm[0]) / (2.0 * h),
            (fp.moment_nm[1] - fm.moment_nm[1]) / (2.0 * h),
        ];
        let fscale = d[0].hypot(d[1]);
        let mscale = d[2].hypot(d[3]);
        for (i, di) in d.iter().enumerate() {
            let scale = if i < 2 { fscale } else { mscale };
            let got = jac.displacement[i][2 + q];
            assert!(
                (got - di).abs() / scale < 1e-4,
                "d f{i}/dS{q}: {got} vs {di}"
            );
        }
    }
    // Tilt-rate column against a centred difference in Ṡ_x, with the dimensionless step
    // (L/C) ΔṠ / Ω = 1e-4 (the film rate scales with L/C).
    let h = 1e-4 * RPM3000 * b.clearance_m / b.length_m;
    let fp = solver
        .solve(&state.with_tilt_rate(h, 0.0), RPM3000)
        .unwrap();
    let fm = solver
        .solve(&state.with_tilt_rate(-h, 0.0), RPM3000)
        .unwrap();
    let dm = (fp.moment_nm[0] - fm.moment_nm[0]) / (2.0 * h);
    assert!(
        rel(jac.velocity[2][2], dm) < 1e-4,
        "{} {dm}",
        jac.velocity[2][2]
    );
}

#[test]
fn reynolds_cavitation_dominates_half_sommerfeld_pointwise() {
    // For the M-matrix of the discrete problem, the Swift–Stieber solution P_R of the
    // complementarity problem satisfies P_R ≥ max(P_HS, 0) node by node (proof in
    // docs/validation.md), so its peak is at least the half-Sommerfeld peak.
    for (eps, gamma) in [(0.4, 0.0), (0.8, 0.0), (0.7, 0.005f64.to_radians())] {
        let state = JournalState::from_polar(eps, 1.0, gamma, 2.5);
        let field = |cav: Cavitation| {
            let b = table1_bearing(Grid::default()).with_cavitation(cav);
            let mut solver = FilmSolver::new(&b).unwrap();
            let sol = solver.solve(&state, RPM3000).unwrap();
            (sol, solver.pressure_field_pa())
        };
        let (hs, p_hs) = field(Cavitation::HalfSommerfeld);
        let (re, p_re) = field(Cavitation::Reynolds);
        let pmax = p_re.iter().fold(0.0f64, |a, &v| a.max(v));
        for (r, h) in p_re.iter().zip(&p_hs) {
            assert!(*r >= 0.0);
            assert!(*r >= *h - 1e-9 * pmax, "{r} < {h}");
        }
        assert!(re.pressure_max_pa >= hs.pressure_max_pa * (1.0 - 1e-9));
        assert!(re.linear_solves > 1 && hs.linear_solves == 1);
        println!(
            "eps {eps}: W HS {:.1} N, Reynolds {:.1} N; p_max {:.3} / {:.3} MPa; {} solves",
            hs.load_capacity_n,
            re.load_capacity_n,
            hs.pressure_max_pa / 1e6,
            re.pressure_max_pa / 1e6,
            re.linear_solves
        );
    }
}

#[test]
fn table1_peak_pressure_rises_steeply_with_inclination() {
    // Paper Table 1 (D 60 mm, L/D 1.1, C 30 µm, μ 9 mPa·s, 3000 rpm). The paper does not
    // give ε or the tilt plane; ε = 0.82 with the tilt plane 30° ahead of the line of
    // centres (α = φ + 30°) reproduces all four published maxima (docs/validation.md).
    let paper = [33.4, 39.5, 62.9, 371.3];
    let tolerance = [0.05, 0.05, 0.05, 0.10];
    let b = table1_bearing(Grid::new(144, 41));
    let mut solver = FilmSolver::new(&b).unwrap();
    let phi = 0.6;
    let mut previous = 0.0;
    for (k, gamma_deg) in [0.0f64, 0.004, 0.007, 0.010].into_iter().enumerate() {
        let state = JournalState::from_polar(0.82, phi, gamma_deg.to_radians(), phi + PI / 6.0);
        let sol = solver.solve(&state, RPM3000).unwrap();
        let p = sol.pressure_max_pa / 1e6;
        println!(
            "γ = {gamma_deg}°: p_max = {p:.1} MPa (paper {}), h_min = {:.2} µm",
            paper[k],
            sol.film_min_m * 1e6
        );
        assert!(
            rel(p, paper[k]) < tolerance[k],
            "γ {gamma_deg}: {p} vs {}",
            paper[k]
        );
        assert!(p > previous);
        previous = p;
    }
    // Steep: the last 0.003° adds far more than the first 0.004°.
    assert!(previous / paper[0] > 8.0);
}

#[test]
fn single_bearing_equilibrium_carries_the_load() {
    let b = table1_bearing(Grid::default());
    let mut solver = FilmSolver::new(&b).unwrap();
    for (w, beta, slope) in [
        (2000.0, PI / 2.0, 0.0),
        (20000.0, 1.0, 0.0),
        (5000.0, PI / 2.0, 3e-5),
    ] {
        let load = [w * f64::cos(beta), w * f64::sin(beta)];
        let eq = solver.equilibrium(load, slope, -slope, RPM3000).unwrap();
        let f = eq.solution.force_n;
        assert!((f[0] + load[0]).hypot(f[1] + load[1]) <= 1e-9 * w);
        // Journal moves ahead of the load line in the rotation direction.
        let psi = eq.solution.attitude_angle_rad.unwrap();
        assert!(psi > 0.0 && psi < PI / 2.0, "attitude {psi}");
        // Sommerfeld number consistent with its definition.
        let rc = b.radius_m() / b.clearance_m;
        let s = b.viscosity_pa_s * 50.0 * b.length_m * b.diameter_m * rc * rc / w;
        assert!(rel(eq.solution.sommerfeld.unwrap(), s) < 1e-9);
        assert!(eq.iterations < 30, "{} iterations", eq.iterations);
    }
    // A heavier load sits at a larger eccentricity.
    let e1 = solver.equilibrium([0.0, 5e3], 0.0, 0.0, RPM3000).unwrap();
    let e2 = solver.equilibrium([0.0, 5e4], 0.0, 0.0, RPM3000).unwrap();
    assert!(e2.state.eccentricity() > e1.state.eccentricity());
    // Zero load: the concentric journal (even tilted) is the equilibrium.
    let e0 = solver.equilibrium([0.0, 0.0], 1e-4, 0.0, RPM3000).unwrap();
    assert!(e0.state.eccentricity() < 1e-12);
    // No rotation cannot carry a load.
    assert!(matches!(
        solver.equilibrium([0.0, 100.0], 0.0, 0.0, 0.0),
        Err(FilmError::InvalidParameter { .. })
    ));
}

#[test]
fn bad_input_gives_typed_errors_not_nan() {
    let b = table1_bearing(Grid::default());
    let mut solver = FilmSolver::new(&b).unwrap();
    let solve = |solver: &mut FilmSolver, s: JournalState| solver.solve(&s, RPM3000);
    assert!(matches!(
        solve(
            &mut solver,
            JournalState::from_cartesian(1.0, 0.0, 0.0, 0.0)
        ),
        Err(FilmError::EccentricityTooLarge { .. })
    ));
    // ε = 0.5 but the edge closes: (L/C)/2 · tan γ = 0.6 > 0.5 with the tilt in the plane
    // of the eccentricity.
    let gamma = (1.2 * 30e-6 / b.length_m).atan();
    assert!(matches!(
        solve(&mut solver, JournalState::from_polar(0.5, 0.3, gamma, 0.3)),
        Err(FilmError::FilmContact { .. })
    ));
    assert!(matches!(
        solve(
            &mut solver,
            JournalState::from_cartesian(0.2, f64::NAN, 0.0, 0.0)
        ),
        Err(FilmError::NonFiniteState { .. })
    ));
    assert!(solver
        .solve(&JournalState::from_cartesian(0.2, 0.1, 0.0, 0.0), f64::NAN)
        .is_err());
    assert!(matches!(
        FilmSolver::new(&b.clone().with_grid(Grid::new(10, 15))),
        Err(FilmError::InvalidGrid { .. })
    ));
    let mut bad = b.clone();
    bad.clearance_m = -1.0;
    assert!(matches!(
        FilmSolver::new(&bad),
        Err(FilmError::InvalidParameter { .. })
    ));
    // Extremely thin but positive film: finite results.
    let sol = solve(
        &mut solver,
        JournalState::from_polar(0.999_999, 0.3, 0.0, 0.0),
    )
    .unwrap();
    assert!(sol.pressure_max_pa.is_finite() && sol.load_capacity_n.is_finite());
}

#[test]
fn grooves_hold_zero_pressure_and_cut_the_load() {
    let plain = table1_bearing(Grid::default());
    let state = JournalState::from_polar(0.6, PI / 2.0, 0.0, 0.0);
    let mut s_plain = FilmSolver::new(&plain).unwrap();
    let w_plain = s_plain.solve(&state, RPM3000).unwrap().load_capacity_n;
    // A 30° groove centred in the pressure zone (just before the minimum film at φ).
    let centre = PI / 2.0 - 0.6;
    let grooved = plain.clone().with_groove(centre, 30f64.to_radians());
    let mut s_groove = FilmSolver::new(&grooved).unwrap();
    let w_groove = s_groove.solve(&state, RPM3000).unwrap().load_capacity_n;
    assert!(w_groove < 0.8 * w_plain, "{w_groove} vs {w_plain}");
    let p = s_groove.pressure_field_pa();
    let nz = grooved.grid.n_z;
    for (i, theta) in s_groove.theta_nodes().into_iter().enumerate() {
        let d = ((theta - centre + PI).rem_euclid(TAU) - PI).abs();
        if d <= 15f64.to_radians() {
            assert!(p[i * nz..(i + 1) * nz].iter().all(|&v| v == 0.0));
        }
    }
    // A groove in the cavitated half changes nothing under half-Sommerfeld.
    let opposite = plain.with_groove(PI / 2.0 + PI / 2.0 + 0.2, 20f64.to_radians());
    let w_opp = FilmSolver::new(&opposite)
        .unwrap()
        .solve(&state, RPM3000)
        .unwrap()
        .load_capacity_n;
    assert!(rel(w_opp, w_plain) < 0.05);
}

#[test]
fn pure_squeeze_film_resists_the_motion() {
    // Without rotation a journal approaching the wall along +y is pushed back (−y).
    let b = table1_bearing(Grid::default());
    let mut solver = FilmSolver::new(&b).unwrap();
    let s = JournalState::from_polar(0.5, PI / 2.0, 0.0, 0.0).with_velocity(0.0, 1e-3);
    let sol = solver.solve(&s, 0.0).unwrap();
    assert!(sol.force_n[1] < 0.0);
    assert!(sol.force_n[0].abs() < 1e-9 * sol.force_n[1].abs());
}
