#![cfg(not(target_arch = "wasm32"))]
//! Validation of the rotor finite elements (issue 4) against closed-form solutions.
//! Tolerances are justified in docs/validation.md, "Rotor finite elements (issue 4)".

use nalgebra::DMatrix;
use rotorlab::rotor::{
    cmac, dof, modal_analysis, quadratic_eigen, Assembly, Dof, ModalMethod, RotorModel,
    SupportCoefficients, Whirl,
};

const STEEL_E: f64 = 211e9;
const STEEL_NU: f64 = 0.3;
const STEEL_RHO: f64 = 7810.0;

fn uniform_shaft_toml(length: f64, od: f64, n: usize, e: f64, rho: f64, extra: &str) -> String {
    format!(
        r#"
gravity = false
[materials.m]
E = {e:e}
nu = {STEEL_NU}
rho = {rho}
[[shaft.elements]]
length = {length}
od = {od}
material = "m"
n = {n}
{extra}
"#
    )
}

/// Keeps the rows/columns `keep` of a square matrix (eliminates constrained DOFs).
fn sub(a: &DMatrix<f64>, keep: &[usize]) -> DMatrix<f64> {
    DMatrix::from_fn(keep.len(), keep.len(), |i, j| a[(keep[i], keep[j])])
}

/// Positive (forward) and negative (backward, as |ω|) damped frequencies in rad/s of an
/// undamped system with DOFs `fixed` removed, from the eigenvalues of the full solve.
fn constrained_frequencies(asm: &Assembly, speed: f64, fixed: &[usize]) -> (Vec<f64>, Vec<f64>) {
    let keep: Vec<usize> = (0..asm.n_dof()).filter(|d| !fixed.contains(d)).collect();
    let (k, c) = asm.system_matrices(speed, &[]).unwrap();
    let eig = quadratic_eigen(&sub(&asm.m, &keep), &sub(&c, &keep), &sub(&k, &keep), true).unwrap();
    let vecs = eig.vectors.unwrap();
    // Whirl sense of each eigenvector from the orbit at the kept translational DOFs.
    let mut fw = Vec::new();
    let mut bw = Vec::new();
    for (j, l) in eig.eigenvalues.iter().enumerate() {
        if l.im <= 0.0 {
            continue;
        }
        let mut sense = 0.0;
        for node in 0..asm.n_nodes() {
            let (ix, iy) = (dof(node, Dof::X), dof(node, Dof::Y));
            if let (Some(px), Some(py)) = (
                keep.iter().position(|&d| d == ix),
                keep.iter().position(|&d| d == iy),
            ) {
                let i = rotorlab::rotor::Complex64::new(0.0, 1.0);
                let (x, y) = (vecs[(px, j)], vecs[(py, j)]);
                sense += (x + i * y).norm_sqr() - (x - i * y).norm_sqr();
            }
        }
        if sense > 0.0 {
            fw.push(l.im);
        } else {
            bw.push(l.im);
        }
    }
    fw.sort_by(f64::total_cmp);
    bw.sort_by(f64::total_cmp);
    (fw, bw)
}

/// Root of f in [a, b] by bisection (f(a), f(b) of opposite sign).
fn bisect(f: impl Fn(f64) -> f64, mut a: f64, mut b: f64) -> f64 {
    let mut fa = f(a);
    assert!(fa * f(b) <= 0.0, "no sign change in [{a}, {b}]");
    for _ in 0..200 {
        let m = 0.5 * (a + b);
        let fm = f(m);
        if fm == 0.0 {
            return m;
        }
        if fa * fm < 0.0 {
            b = m;
        } else {
            a = m;
            fa = fm;
        }
    }
    0.5 * (a + b)
}

/// Root of f bracketed around a guess (±5 %).
fn root_near(f: impl Fn(f64) -> f64, guess: f64) -> f64 {
    bisect(f, guess * 0.95, guess * 1.05)
}

/// The exact bending root of mode n (ω > 0; backward roots via ω → −ω in the caller),
/// searched independently of the FE result in [0.7, 1.3] × the Euler–Bernoulli value
/// (the shear branch lies two orders of magnitude higher).
fn exact_root(beam: &Beam, n: usize, spin: f64, sign: f64) -> f64 {
    let eb = beam.euler_bernoulli(n);
    bisect(|w| beam.char_eq(n, spin, sign * w), 0.7 * eb, 1.3 * eb)
}

// ---------------------------------------------------------------------------------------
// 1. Simply supported uniform Timoshenko beam: exact frequency equation.
// ---------------------------------------------------------------------------------------

struct Beam {
    l: f64,
    e: f64,
    g: f64,
    rho: f64,
    a: f64,
    i: f64,
    kappa: f64,
}

impl Beam {
    fn new(l: f64, d: f64) -> Self {
        let g = STEEL_E / (2.0 * (1.0 + STEEL_NU));
        Self {
            l,
            e: STEEL_E,
            g,
            rho: STEEL_RHO,
            a: std::f64::consts::PI * d * d / 4.0,
            i: std::f64::consts::PI * d.powi(4) / 64.0,
            kappa: 6.0 * (1.0 + STEEL_NU) / (7.0 + 6.0 * STEEL_NU),
        }
    }

    /// Exact Timoshenko frequency equation of the pinned–pinned beam, mode n, spin Ω, for
    /// whirl e^{iωt} of w = x + iy (ω > 0 forward, ω < 0 backward):
    /// (κGA k² − ρAω²)(EI k² + κGA − ρI(ω² − 2Ωω)) − (κGA k)² = 0, k = nπ/L.
    /// Euler–Bernoulli frequency (nπ/L)² √(EI/ρA) (rad/s).
    fn euler_bernoulli(&self, n: usize) -> f64 {
        (n as f64 * std::f64::consts::PI / self.l).powi(2)
            * (self.e * self.i / (self.rho * self.a)).sqrt()
    }

    fn char_eq(&self, n: usize, spin: f64, w: f64) -> f64 {
        let k = n as f64 * std::f64::consts::PI / self.l;
        let kga = self.kappa * self.g * self.a;
        let a = kga * k * k - self.rho * self.a * w * w;
        let b = self.e * self.i * k * k + kga - self.rho * self.i * (w * w - 2.0 * spin * w);
        (a * b - (kga * k).powi(2)) / (kga * kga * k * k)
    }
}

fn pinned_pinned(n_el: usize, l: f64, d: f64) -> (Assembly, Vec<usize>) {
    let model =
        RotorModel::from_toml_str(&uniform_shaft_toml(l, d, n_el, STEEL_E, STEEL_RHO, "")).unwrap();
    let asm = Assembly::new(&model).unwrap();
    let last = asm.n_nodes() - 1;
    let fixed = vec![
        dof(0, Dof::X),
        dof(0, Dof::Y),
        dof(last, Dof::X),
        dof(last, Dof::Y),
    ];
    (asm, fixed)
}

/// Sorted frequencies (rad/s) of the constrained pinned–pinned beam at rest.
fn at_rest(n_el: usize, l: f64, d: f64) -> Vec<f64> {
    let (asm, fixed) = pinned_pinned(n_el, l, d);
    let (fw, bw) = constrained_frequencies(&asm, 0.0, &fixed);
    let mut all: Vec<f64> = fw.into_iter().chain(bw).collect();
    all.sort_by(f64::total_cmp);
    all
}

/// Relative frequency tolerance of modes 1–3 of the L/D = 10 beam on 40 elements
/// (h = D/4, Φ ≈ 35): about twice the measured discretisation error, which in this
/// shear-dominated element regime falls as h² (docs/validation.md).
const BEAM40_TOL: [f64; 3] = [1e-5, 1.5e-4, 6e-4];

#[test]
fn simply_supported_timoshenko_beam_at_rest() {
    // Stubby beam L/D = 10: shear and rotary inertia lower mode 3 by ~9 % from
    // Euler–Bernoulli, so the test sees them.
    let beam = Beam::new(1.0, 0.1);
    let all = at_rest(40, beam.l, 0.1);
    for n in 1..=3 {
        let fe = all[2 * (n - 1)];
        // The x and y planes give the same frequency twice.
        assert!((all[2 * n - 1] - fe).abs() < 1e-9 * fe);
        let exact = exact_root(&beam, n, 0.0, 1.0);
        let rel = (fe - exact) / exact;
        // Consistent mass: the FE frequency is an upper bound.
        assert!(
            rel > 0.0 && rel < BEAM40_TOL[n - 1],
            "mode {n}: FE {fe} exact {exact} rel {rel:e}"
        );
        if n == 3 {
            let eb = beam.euler_bernoulli(3);
            assert!(
                exact < 0.95 * eb,
                "shear/rotary inertia must matter: {exact} vs EB {eb}"
            );
        }
    }
}

#[test]
fn simply_supported_timoshenko_beam_spinning_splits_forward_and_backward() {
    let beam = Beam::new(1.0, 0.1);
    let (asm, fixed) = pinned_pinned(40, beam.l, 0.1);
    let spin = 5000.0; // rad/s
    let (fw, bw) = constrained_frequencies(&asm, spin, &fixed);
    for n in 1..=3 {
        let (f, b) = (fw[n - 1], bw[n - 1]);
        let exact_f = exact_root(&beam, n, spin, 1.0);
        let exact_b = exact_root(&beam, n, spin, -1.0);
        let tol = BEAM40_TOL[n - 1];
        assert!((f / exact_f - 1.0).abs() < tol, "FW{n}: {f} vs {exact_f}");
        assert!((b / exact_b - 1.0).abs() < tol, "BW{n}: {b} vs {exact_b}");
        // The split itself: the FE errors of FW and BW nearly cancel in it.
        let split = exact_f - exact_b;
        assert!(split > 0.01 * exact_f, "mode {n}: split {split}");
        assert!(
            ((f - b) / split - 1.0).abs() < 5e-3,
            "mode {n}: split {} vs {split}",
            f - b
        );
    }
}

#[test]
fn mesh_convergence_of_the_pinned_pinned_beam() {
    // (a) Stubby beam (L/D = 10), fine meshes (element shorter than the diameter, Φ ≫ 1):
    // the error falls as h², and Richardson extrapolation of 20 and 40 elements reproduces
    // the exact Timoshenko frequencies.
    let beam = Beam::new(1.0, 0.1);
    let f20 = at_rest(20, beam.l, 0.1);
    let f40 = at_rest(40, beam.l, 0.1);
    for (n, tol) in [(1usize, 1e-6), (3, 2e-5)] {
        let exact = exact_root(&beam, n, 0.0, 1.0);
        let (e20, e40) = (f20[2 * n - 2] / exact - 1.0, f40[2 * n - 2] / exact - 1.0);
        let ratio = e20 / e40;
        assert!(
            (3.7..4.3).contains(&ratio),
            "mode {n}: error ratio {ratio} ({e20:e}, {e40:e})"
        );
        let richardson = f40[2 * n - 2] + (f40[2 * n - 2] - f20[2 * n - 2]) / 3.0;
        assert!(
            (richardson / exact - 1.0).abs() < tol,
            "mode {n}: Richardson {richardson} vs {exact}"
        );
    }
    // (b) Slender beam (L/D = 50), coarse meshes (Φ < 0.4): the cubic interpolation
    // converges as h⁴ (factor 16 per halving; demand > 10).
    let slender = Beam::new(1.0, 0.02);
    let exact = exact_root(&slender, 3, 0.0, 1.0);
    let errs: Vec<f64> = [2usize, 4, 8]
        .iter()
        .map(|&n_el| at_rest(n_el, slender.l, 0.02)[4] / exact - 1.0)
        .collect();
    for pair in errs.windows(2) {
        assert!(pair[0] > 0.0 && pair[1] > 0.0, "{errs:?}");
        assert!(pair[0] / pair[1] > 10.0, "convergence too slow: {errs:?}");
    }
}

// ---------------------------------------------------------------------------------------
// 2. Rigid rotor on two springs.
// ---------------------------------------------------------------------------------------

#[test]
fn rigid_rotor_on_two_springs_bounce_and_tilt() {
    // A shaft 10⁴ times stiffer than steel (ρ of steel) carrying a central disk, on two
    // isotropic springs at its ends: a rigid rotor to ~1e-6.
    let (l, d, k) = (0.4, 0.05, 1e6);
    let (md, ipd, idd) = (5.0, 0.05, 0.03);
    let disk = format!(
        "[[disks]]\nz = {}\nmass = {md}\npolar_inertia = {ipd}\ndiametral_inertia = {idd}\n\
         [[supports]]\nnode = 0\ntype = \"linear\"\nkxx = {k:e}\nkyy = {k:e}\n\
         [[supports]]\nnode = 8\ntype = \"linear\"\nkxx = {k:e}\nkyy = {k:e}\n",
        l / 2.0
    );
    let model = RotorModel::from_toml_str(&uniform_shaft_toml(
        l,
        d,
        8,
        STEEL_E * 1e4,
        STEEL_RHO,
        &disk,
    ))
    .unwrap();
    let asm = Assembly::new(&model).unwrap();
    let ms = STEEL_RHO * std::f64::consts::PI * d * d / 4.0 * l;
    let m = ms + md;
    let it = ms * (l * l / 12.0 + d * d / 16.0) + idd;
    let ip = ms * d * d / 8.0 + ipd;
    let a = l / 2.0;
    let bounce = (2.0 * k / m).sqrt();
    for spin in [0.0, 1000.0] {
        let r = modal_analysis(&asm, spin, &[], ModalMethod::Full).unwrap();
        // Tilt: I_t ω² ∓ I_p Ω ω − 2 k a² = 0.
        let disc = ((ip * spin).powi(2) + 4.0 * it * 2.0 * k * a * a).sqrt();
        let tilt_f = (ip * spin + disc) / (2.0 * it);
        let tilt_b = (disc - ip * spin) / (2.0 * it);
        let w: Vec<(f64, Whirl)> = r
            .modes
            .iter()
            .take(4)
            .map(|m| (m.frequency_hz * 2.0 * std::f64::consts::PI, m.whirl))
            .collect();
        let tol = 1e-5;
        assert!(
            (w[0].0 / bounce - 1.0).abs() < tol,
            "bounce {} vs {bounce}",
            w[0].0
        );
        assert!(
            (w[1].0 / bounce - 1.0).abs() < tol,
            "bounce {} vs {bounce}",
            w[1].0
        );
        assert!(
            (w[2].0 / tilt_b - 1.0).abs() < tol,
            "tilt BW {} vs {tilt_b}",
            w[2].0
        );
        assert!(
            (w[3].0 / tilt_f - 1.0).abs() < tol,
            "tilt FW {} vs {tilt_f}",
            w[3].0
        );
        if spin > 0.0 {
            assert_eq!(w[2].1, Whirl::Backward);
            assert_eq!(w[3].1, Whirl::Forward);
            assert!(tilt_f > 1.5 * tilt_b);
        }
    }
}

// ---------------------------------------------------------------------------------------
// 3. Overhung disk on a massless cantilever.
// ---------------------------------------------------------------------------------------

#[test]
fn overhung_disk_on_massless_cantilever_with_gyroscopics() {
    // One Timoshenko element (exact for tip loads), ρ = 0, clamped at node 0 (its four
    // DOFs removed), disk at the tip.
    let (l, d) = (0.3, 0.02);
    let (m, ip, id) = (2.0, 0.02, 0.011);
    let disk = format!(
        "[[disks]]\nnode = 1\nmass = {m}\npolar_inertia = {ip}\ndiametral_inertia = {id}\n"
    );
    let model =
        RotorModel::from_toml_str(&uniform_shaft_toml(l, d, 1, STEEL_E, 0.0, &disk)).unwrap();
    let asm = Assembly::new(&model).unwrap();
    let fixed: Vec<usize> = (0..4).collect();
    // Closed form: tip flexibility of a Timoshenko cantilever.
    let beam = Beam::new(l, d);
    let ei = beam.e * beam.i;
    let f11 = l.powi(3) / (3.0 * ei) + l / (beam.kappa * beam.g * beam.a);
    let f12 = l * l / (2.0 * ei);
    let f22 = l / ei;
    let det = f11 * f22 - f12 * f12;
    let (k11, k12, k22) = (f22 / det, -f12 / det, f11 / det);
    // (k11 − mω²)(k22 − I_d ω² + I_p Ω ω) − k12² = 0; ω > 0 forward, ω < 0 backward.
    let char_eq = |spin: f64, w: f64| {
        ((k11 - m * w * w) * (k22 - id * w * w + ip * spin * w) - k12 * k12) / (k11 * k22)
    };
    // At rest: the two planes give each root twice.
    let (fw, bw) = constrained_frequencies(&asm, 0.0, &fixed);
    let mut all: Vec<f64> = fw.into_iter().chain(bw).collect();
    all.sort_by(f64::total_cmp);
    assert_eq!(all.len(), 4);
    for j in 0..2 {
        let exact = root_near(|w| char_eq(0.0, w), all[2 * j]);
        assert!(
            (all[2 * j] / exact - 1.0).abs() < 1e-12
                && (all[2 * j + 1] / exact - 1.0).abs() < 1e-12
        );
    }
    let mut previous = (vec![all[0], all[2]], vec![all[0], all[2]]);
    for spin in [200.0, 1000.0] {
        let (fw, bw) = constrained_frequencies(&asm, spin, &fixed);
        assert_eq!((fw.len(), bw.len()), (2, 2), "{fw:?} {bw:?}");
        for j in 0..2 {
            let ef = root_near(|w| char_eq(spin, w), fw[j]);
            let eb = root_near(|w| char_eq(spin, -w), bw[j]);
            assert!(
                (fw[j] / ef - 1.0).abs() < 1e-12,
                "FW{j} at Ω={spin}: {} vs {ef}",
                fw[j]
            );
            assert!(
                (bw[j] / eb - 1.0).abs() < 1e-12,
                "BW{j} at Ω={spin}: {} vs {eb}",
                bw[j]
            );
        }
        // The sign convention: forward whirl stiffens with speed, backward softens.
        let (pf, pb) = &previous;
        for j in 0..2 {
            assert!(
                fw[j] > pf[j] && bw[j] < pb[j],
                "Ω={spin}: FW {fw:?} BW {bw:?}"
            );
        }
        previous = (fw, bw);
    }
}

#[test]
fn massless_nodes_are_a_typed_error() {
    let model = RotorModel::from_toml_str(&uniform_shaft_toml(
        0.3,
        0.02,
        3,
        STEEL_E,
        0.0,
        "[[disks]]\nnode = 3\nmass = 1.0\npolar_inertia = 1e-3\ndiametral_inertia = 1e-3\n",
    ))
    .unwrap();
    let asm = Assembly::new(&model).unwrap();
    let err = modal_analysis(&asm, 0.0, &[], ModalMethod::Full).unwrap_err();
    assert!(
        matches!(err, rotorlab::rotor::RotorError::MassNotPositiveDefinite),
        "{err}"
    );
}

// ---------------------------------------------------------------------------------------
// 4. Free-free shaft: rigid-body modes.
// ---------------------------------------------------------------------------------------

#[test]
fn free_free_shaft_has_exactly_four_rigid_body_modes() {
    let (l, d) = (1.0, 0.03);
    let model =
        RotorModel::from_toml_str(&uniform_shaft_toml(l, d, 20, STEEL_E, STEEL_RHO, "")).unwrap();
    let asm = Assembly::new(&model).unwrap();
    let r = modal_analysis(&asm, 0.0, &[], ModalMethod::Full).unwrap();
    let rigid: Vec<_> = r.modes.iter().filter(|m| m.rigid_body).collect();
    assert_eq!(rigid.len(), 4);
    assert!(r.modes[..4].iter().all(|m| m.rigid_body));
    // The first elastic pair: free-free Euler–Bernoulli (4.730)²√(EI/ρA)/L², lowered a
    // little by shear and rotary inertia (L/D = 33).
    let eb = 4.730_040_745f64.powi(2) * (STEEL_E * d * d / 16.0 / STEEL_RHO).sqrt() / (l * l);
    let w1 = r.modes[4].frequency_hz * 2.0 * std::f64::consts::PI;
    assert!(w1 < eb && w1 > 0.995 * eb, "first elastic {w1} vs EB {eb}");
    assert!((r.modes[5].frequency_hz / r.modes[4].frequency_hz - 1.0).abs() < 1e-9);
}

#[test]
fn spinning_free_rotor_keeps_three_zero_modes_and_nutates_forward() {
    let (l, d) = (1.0, 0.03);
    let model =
        RotorModel::from_toml_str(&uniform_shaft_toml(l, d, 20, STEEL_E, STEEL_RHO, "")).unwrap();
    let asm = Assembly::new(&model).unwrap();
    // Fast enough that the nutation (≈ 4 rad/s for this slender shaft) lies well above
    // the rigid-body tolerance (1e-6 of the mesh frequency scale, below 2 rad/s here).
    let spin = 3000.0;
    let r = modal_analysis(&asm, spin, &[], ModalMethod::Full).unwrap();
    assert!(r.scale * rotorlab::rotor::modal::RIGID_BODY_TOLERANCE < 0.5 * spin * 1.35e-3);
    assert_eq!(r.modes.iter().filter(|m| m.rigid_body).count(), 3);
    // Nutation of a free rigid cylinder: ω = I_p Ω / I_t, I_p = mD²/8, I_t = m(L²/12 + D²/16).
    let nut = spin * (d * d / 8.0) / (l * l / 12.0 + d * d / 16.0);
    let m = &r.modes[3];
    let w = m.frequency_hz * 2.0 * std::f64::consts::PI;
    assert!((w / nut - 1.0).abs() < 3e-5, "nutation {w} vs {nut}");
    assert_eq!(m.whirl, Whirl::Forward);
}

// ---------------------------------------------------------------------------------------
// 5. The reduced (modal truncation) solve against the full one, on the default rig.
// ---------------------------------------------------------------------------------------

#[test]
fn reduced_modal_analysis_matches_the_full_solve_on_candidate_d() {
    // Candidate D (rigs/candidate-d.toml, the default rig before candidate E). On the current
    // default rig the truncation converges much more slowly — |Δλ|/|λ| of the first pair
    // 1.1e-3 at n_b = 30, 7.2e-4 at 60, 2.4e-4 at 120 of 148 DOF, 5e-9 at 146 — because its
    // heavy Ø100 mm disks on a Ø9 mm shaft couple the low modes gyroscopically to the mesh's
    // highest ones (docs/validation.md). The dynamics code uses the Craig–Bampton model,
    // tested against the full solve on the default rig in tests/dynamics.rs.
    let text = std::fs::read_to_string("rigs/candidate-d.toml").unwrap();
    let asm = Assembly::new(&RotorModel::from_toml_str(&text).unwrap()).unwrap();
    let speed = rotorlab::units::rpm_to_rad_s(3000.0);
    // Light and heavy support damping (N s/m); basis sizes 30 and 20 with their
    // tolerances on |Δλ|/|λ|, |Δζ| and 1 − cMAC (about 5× the measured worst case on
    // candidate D: |Δλ|/|λ| 7.4e-6 / 3.0e-5, |Δζ| 4.9e-7 / 1.2e-6, 1 − cMAC 1.05e-4 for both
    // bases — the cMAC is limited by a close FW/BW pair on isotropic supports, whose shapes
    // mix slightly, not by the truncation).
    for cj in [300.0, 3000.0] {
        let extra: Vec<_> = asm
            .journals
            .iter()
            .map(|j| SupportCoefficients::isotropic(j.node, 3e6, cj))
            .collect();
        let full = modal_analysis(&asm, speed, &extra, ModalMethod::Full).unwrap();
        for (n_basis, tol_l, tol_z, tol_c) in [(30, 4e-5, 3e-6, 5e-4), (20, 1.5e-4, 6e-6, 5e-4)] {
            let red =
                modal_analysis(&asm, speed, &extra, ModalMethod::Reduced { n_basis }).unwrap();
            for (a, b) in full.modes.iter().zip(&red.modes).take(8) {
                let dl = (a.eigenvalue - b.eigenvalue).norm() / a.eigenvalue.norm();
                assert!(
                    dl < tol_l,
                    "c={cj}, n_b={n_basis}: λ {} vs {}",
                    a.eigenvalue,
                    b.eigenvalue
                );
                assert!(
                    (a.damping_ratio - b.damping_ratio).abs() < tol_z,
                    "c={cj}: ζ {} vs {}",
                    a.damping_ratio,
                    b.damping_ratio
                );
                assert_eq!(a.whirl, b.whirl);
                let c = cmac(&a.shape, &b.shape, &asm.m).unwrap();
                assert!(c > 1.0 - tol_c, "c={cj}, n_b={n_basis}: cMAC {c}");
            }
        }
        // Distinct modes are (nearly) M-orthogonal: small cMAC between modes 1 and 3.
        let c13 = cmac(&full.modes[0].shape, &full.modes[2].shape, &asm.m).unwrap();
        assert!(c13 < 0.05, "cMAC between different modes {c13}");
    }
}

// ---------------------------------------------------------------------------------------
// 6. Model file errors name the key and the line.
// ---------------------------------------------------------------------------------------

const GOOD: &str = r#"[materials.steel]
E = 211e9
nu = 0.3
rho = 7810

[[shaft.elements]]
length = 0.5
od = 0.02
material = "steel"
n = 4

[[supports]]
node = 0
type = "linear"
kxx = 1e6
kyy = 1e6
"#;

fn error_of(src: &str) -> rotorlab::rotor::ModelError {
    RotorModel::from_toml_str(src).expect_err("must be rejected")
}

#[test]
fn model_format_example_parses() {
    let doc = include_str!("../docs/model-format.md");
    let start = doc.find("```toml\n").expect("example block") + 8;
    let end = start + doc[start..].find("```").expect("end of block");
    let model = RotorModel::from_toml_str(&doc[start..end]).unwrap();
    assert_eq!(
        (model.disks.len(), model.supports.len(), model.n_nodes()),
        (2, 2, 13)
    );
    assert_eq!(model.journals().len(), 1);
    let asm = Assembly::new(&model).unwrap();
    assert_eq!(asm.journals[0].node, 10);
    // Impeller from geometry: ρ π (od² − id²) w / 4.
    let m = 2700.0 * std::f64::consts::PI * (0.04 - 0.0009) * 0.02 / 4.0;
    assert!((model.disks[0].mass - m).abs() < 1e-12 * m);
}

#[test]
fn good_model_parses() {
    assert!(RotorModel::from_toml_str(GOOD).is_ok());
}

#[test]
fn unknown_key_is_named_with_its_line() {
    let src = GOOD.replace("kyy = 1e6", "kyy = 1e6\nkzz = 5.0");
    let e = error_of(&src);
    assert_eq!(e.key, "supports[0].kzz", "{e}");
    assert_eq!(e.line, Some(17), "{e}");
    assert!(e.message.contains("unknown field"), "{e}");
}

#[test]
fn missing_field_is_named_with_its_table_line() {
    let src = GOOD.replace("od = 0.02\n", "");
    let e = error_of(&src);
    assert_eq!(e.key, "shaft.elements[0].od", "{e}");
    assert!(e.message.contains("missing field"), "{e}");
    // The table that lacks it starts at line 6.
    assert!(matches!(e.line, Some(6..=9)), "{e}");
}

#[test]
fn negative_length_is_named_with_its_line() {
    let e = error_of(&GOOD.replace("length = 0.5", "length = -0.5"));
    assert_eq!(e.key, "shaft.elements[0].length");
    assert_eq!(e.line, Some(7), "{e}");
}

#[test]
fn poisson_ratio_out_of_range_is_named() {
    let e = error_of(&GOOD.replace("nu = 0.3", "nu = 0.7"));
    assert_eq!(e.key, "materials.steel.nu");
    assert_eq!(e.line, Some(3), "{e}");
}

#[test]
fn support_on_a_missing_node_is_named() {
    let e = error_of(&GOOD.replace("node = 0", "node = 9"));
    assert_eq!(e.key, "supports[0].node");
    assert_eq!(e.line, Some(13), "{e}");
    assert!(e.message.contains("does not exist"), "{e}");
}

#[test]
fn position_without_a_node_is_named() {
    let e = error_of(&GOOD.replace("node = 0", "z = 0.33"));
    assert_eq!(e.key, "supports[0].z");
    assert_eq!(e.line, Some(13), "{e}");
}

#[test]
fn wrong_type_is_named_with_its_line() {
    let e = error_of(&GOOD.replace("kxx = 1e6", "kxx = \"stiff\""));
    assert_eq!(e.key, "supports[0].kxx", "{e}");
    assert_eq!(e.line, Some(15), "{e}");
}

#[test]
fn journal_data_is_validated() {
    let journal = "[[supports]]\nnode = 4\ntype = \"journal\"\ndiameter = 0.02\nlength = 0.01\nclearance = -5e-5\nviscosity = 0.0035\n";
    let e = error_of(&format!("{GOOD}\n{journal}"));
    assert_eq!(e.key, "supports[1].clearance");
    assert_eq!(e.line, Some(23), "{e}");
    let e = error_of(&format!(
        "{GOOD}\n{}",
        journal.replace("-5e-5", "5e-5").replace(
            "viscosity = 0.0035\n",
            "viscosity = 0.0035\ncavitation = \"jfo\"\n"
        )
    ));
    assert_eq!(e.key, "supports[1].cavitation");
    let e = error_of(&format!(
        "{GOOD}\n{}",
        journal
            .replace("-5e-5", "5e-5")
            .replace("length = 0.01\n", "")
    ));
    assert!(e.message.contains("missing field `length`"), "{e}");
    let e = error_of(&format!(
        "{GOOD}\n{}",
        journal.replace("-5e-5", "5e-5") + "kxx = 1e6\n"
    ));
    assert_eq!(e.key, "supports[1].kxx");
}

#[test]
fn toml_syntax_error_has_a_line() {
    let e = error_of(&GOOD.replace("rho = 7810", "rho = = 7810"));
    assert_eq!(e.line, Some(4), "{e}");
}

#[test]
fn displayed_error_mentions_key_and_line() {
    let e = error_of(&GOOD.replace("length = 0.5", "length = -0.5"));
    let s = e.to_string();
    assert!(
        s.contains("line 7") && s.contains("shaft.elements[0].length"),
        "{s}"
    );
}
