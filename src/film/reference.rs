//! Closed-form reference solutions for an aligned journal with half-Sommerfeld (π-film)
//! cavitation: the short-bearing (Ocvirk) limit L/D → 0 with its eight dynamic
//! coefficients, and the long-bearing (Sommerfeld/Gümbel) limit L/D → ∞. Used by the
//! validation tests, the equilibrium starting guess and the teaching page.
//!
//! Frame: e_r along the eccentricity (angle φ), e_t = e_r rotated by +90° (towards the
//! rotation); Ω > 0. With u = θ − φ and H = 1 − ε cos u the positive-pressure region is
//! u ∈ (−π, 0).
//!
//! # Short bearing
//! Dropping the circumferential Poiseuille term, eq. 9 integrates to
//! p = 3 μ (L/C)² (z*² − ¼) (Ω ∂H/∂θ + 2 ∂H/∂t) / H³, and eq. 11 gives
//! F = K₀ ∫_{p>0} G [cos θ, sin θ] dθ with K₀ = μ R L³ / (2 C²), G = (Ω H_θ + 2 H_t)/H³.
//! Differentiating under the integral (G = 0 on the region's edges, so the moving edges
//! contribute nothing) and using
//! ∫₀^π sin²v/h³ = π/(2(1−ε²)^{3/2}), ∫₀^π sin v cos v/h³ = 2ε/(1−ε²)²,
//! ∫₀^π cos²v/h³ = π(1+2ε²)/(2(1−ε²)^{5/2}), with h = 1 − ε cos v and
//! ∂/∂ε ∫ f/h³ = 3 ∫ f cos v/h⁴, ∫₀^π sin³v/h⁴ = 4/(3(1−ε²)²), one obtains
//!
//! F_r = −K₀ Ω 2ε²/(1−ε²)², F_t = K₀ Ω π ε / (2 (1−ε²)^{3/2}),
//! K_rr = (K₀Ω/C) 4ε(1+ε²)/(1−ε²)³,  K_rt = (K₀Ω/C) π / (2(1−ε²)^{3/2}),
//! K_tr = −(K₀Ω/C) π(1+2ε²)/(2(1−ε²)^{5/2}),  K_tt = (K₀Ω/C) 2ε/(1−ε²)²,
//! C_rr = (K₀/C) π(1+2ε²)/(1−ε²)^{5/2},  C_rt = C_tr = −(K₀/C) 4ε/(1−ε²)²,
//! C_tt = (K₀/C) π/(1−ε²)^{3/2},
//!
//! with K_ab = −∂F_a/∂b, C_ab = −∂F_a/∂ḃ (eq. 16 in the rotating frame).
//!
//! # Long bearing
//! The Sommerfeld pressure P = −ε sin u (2 − ε cos u)/((2 + ε²) H²) truncated to u ∈ (−π, 0)
//! integrates to F_r = −12 μ Ω R³ L ε² / (C² (1−ε²)(2+ε²)),
//! F_t = 6 π μ Ω R³ L ε / (C² (1−ε²)^{1/2} (2+ε²)).

use super::bearing::Bearing;
use serde::{Deserialize, Serialize};
use std::f64::consts::PI;

/// Short-bearing (Ocvirk) force and coefficients in the (e_r, e_t) frame.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct ShortBearing {
    /// [F_r, F_t], N.
    pub force_rt: [f64; 2],
    /// Stiffness [[rr, rt], [tr, tt]], N/m.
    pub k_rt: [[f64; 2]; 2],
    /// Damping [[rr, rt], [tr, tt]], N·s/m.
    pub c_rt: [[f64; 2]; 2],
}

/// The same quantities in the x–y frame of the shared conventions.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct ReferenceXy {
    /// [F_x, F_y], N.
    pub force_n: [f64; 2],
    /// Stiffness [[xx, xy], [yx, yy]], N/m.
    pub k: [[f64; 2]; 2],
    /// Damping [[xx, xy], [yx, yy]], N·s/m.
    pub c: [[f64; 2]; 2],
}

/// Ocvirk short-bearing solution at eccentricity ratio `eps` (0 ≤ ε < 1) and speed
/// `omega` ≥ 0 (rad/s).
pub fn short_bearing(bearing: &Bearing, eps: f64, omega: f64) -> ShortBearing {
    let (r, l, c, mu) = (
        bearing.radius_m(),
        bearing.length_m,
        bearing.clearance_m,
        bearing.viscosity_pa_s,
    );
    let k0 = mu * r * l.powi(3) / (2.0 * c * c);
    let q = 1.0 - eps * eps;
    let ks = k0 * omega / c;
    let cs = k0 / c;
    ShortBearing {
        force_rt: [
            -k0 * omega * 2.0 * eps * eps / (q * q),
            k0 * omega * PI * eps / (2.0 * q.powf(1.5)),
        ],
        k_rt: [
            [
                ks * 4.0 * eps * (1.0 + eps * eps) / q.powi(3),
                ks * PI / (2.0 * q.powf(1.5)),
            ],
            [
                -ks * PI * (1.0 + 2.0 * eps * eps) / (2.0 * q.powf(2.5)),
                ks * 2.0 * eps / (q * q),
            ],
        ],
        c_rt: [
            [
                cs * PI * (1.0 + 2.0 * eps * eps) / q.powf(2.5),
                -cs * 4.0 * eps / (q * q),
            ],
            [-cs * 4.0 * eps / (q * q), cs * PI / q.powf(1.5)],
        ],
    }
}

/// The Ocvirk solution rotated to x–y for a journal at attitude `phi` (rad).
pub fn short_bearing_xy(bearing: &Bearing, eps: f64, phi: f64, omega: f64) -> ReferenceXy {
    let sb = short_bearing(bearing, eps, omega);
    let (c, s) = (phi.cos(), phi.sin());
    let q = [[c, -s], [s, c]];
    let rotate_vec = |v: [f64; 2]| {
        [
            q[0][0] * v[0] + q[0][1] * v[1],
            q[1][0] * v[0] + q[1][1] * v[1],
        ]
    };
    let rotate_mat = |m: [[f64; 2]; 2]| {
        let mut out = [[0.0; 2]; 2];
        for (i, row) in out.iter_mut().enumerate() {
            for (j, v) in row.iter_mut().enumerate() {
                for a in 0..2 {
                    for b in 0..2 {
                        *v += q[i][a] * m[a][b] * q[j][b];
                    }
                }
            }
        }
        out
    };
    ReferenceXy {
        force_n: rotate_vec(sb.force_rt),
        k: rotate_mat(sb.k_rt),
        c: rotate_mat(sb.c_rt),
    }
}

/// Long-bearing (Gümbel half-Sommerfeld) force [F_r, F_t] (N) for the bearing's length.
pub fn long_bearing_force_rt(bearing: &Bearing, eps: f64, omega: f64) -> [f64; 2] {
    let (r, l, c, mu) = (
        bearing.radius_m(),
        bearing.length_m,
        bearing.clearance_m,
        bearing.viscosity_pa_s,
    );
    let unit = mu * omega * r.powi(3) * l / (c * c);
    let q = 1.0 - eps * eps;
    [
        -12.0 * unit * eps * eps / (q * (2.0 + eps * eps)),
        6.0 * PI * unit * eps / (q.sqrt() * (2.0 + eps * eps)),
    ]
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Composite Simpson of f over (a, b) with n (even) intervals.
    fn simpson(f: impl Fn(f64) -> f64, a: f64, b: f64, n: usize) -> f64 {
        let h = (b - a) / n as f64;
        let mut s = f(a) + f(b);
        for i in 1..n {
            s += f(a + i as f64 * h) * if i % 2 == 1 { 4.0 } else { 2.0 };
        }
        s * h / 3.0
    }

    #[test]
    fn short_bearing_closed_forms_match_quadrature_of_the_integrand() {
        // Differentiate F = K0 ∫_{G<0} G [cos, sin] du numerically in the (r, t) frame and
        // integrate by quadrature: checks every algebraic step of the closed forms.
        let b = Bearing::new(0.05, 0.01, 50e-6, 0.02).unwrap();
        let (eps, omega) = (0.6, 300.0);
        let (r, l, c, mu) = (b.radius_m(), b.length_m, b.clearance_m, b.viscosity_pa_s);
        let k0 = mu * r * l.powi(3) / (2.0 * c * c);
        // G for displacement (dr, dt) (m) and velocity (vr, vt) (m/s).
        let force = |dr: f64, dt: f64, vr: f64, vt: f64| {
            let (e_r, e_t) = (eps + dr / c, dt / c);
            let g = |u: f64| {
                let h = 1.0 - e_r * u.cos() - e_t * u.sin();
                let h_theta = e_r * u.sin() - e_t * u.cos();
                let h_t = -(vr * u.cos() + vt * u.sin()) / c;
                ((omega * h_theta + 2.0 * h_t) / h.powi(3)).min(0.0)
            };
            [
                k0 * simpson(|u| g(u) * u.cos(), -PI, PI, 20000),
                k0 * simpson(|u| g(u) * u.sin(), -PI, PI, 20000),
            ]
        };
        let sb = short_bearing(&b, eps, omega);
        let f0 = force(0.0, 0.0, 0.0, 0.0);
        for (f, e) in f0.iter().zip(sb.force_rt) {
            assert!((f - e).abs() < 1e-6 * e.abs());
        }
        let (dx, dv) = (1e-9, 1e-5);
        for j in 0..2 {
            let (p, m) = if j == 0 {
                (force(dx, 0.0, 0.0, 0.0), force(-dx, 0.0, 0.0, 0.0))
            } else {
                (force(0.0, dx, 0.0, 0.0), force(0.0, -dx, 0.0, 0.0))
            };
            let (pv, mv) = if j == 0 {
                (force(0.0, 0.0, dv, 0.0), force(0.0, 0.0, -dv, 0.0))
            } else {
                (force(0.0, 0.0, 0.0, dv), force(0.0, 0.0, 0.0, -dv))
            };
            for i in 0..2 {
                let k = -(p[i] - m[i]) / (2.0 * dx);
                let cc = -(pv[i] - mv[i]) / (2.0 * dv);
                let (ke, ce) = (sb.k_rt[i][j], sb.c_rt[i][j]);
                assert!((k - ke).abs() < 1e-5 * ke.abs(), "K[{i}][{j}] {k} vs {ke}");
                assert!(
                    (cc - ce).abs() < 1e-5 * ce.abs(),
                    "C[{i}][{j}] {cc} vs {ce}"
                );
            }
        }
    }

    #[test]
    fn long_bearing_closed_form_matches_quadrature() {
        let b = Bearing::new(0.05, 0.5, 50e-6, 0.02).unwrap();
        let (eps, omega) = (0.7, 200.0);
        let p_scale = 6.0 * b.viscosity_pa_s * omega * (b.radius_m() / b.clearance_m).powi(2);
        let p = |u: f64| {
            let h = 1.0 - eps * u.cos();
            (-eps * u.sin() * (2.0 - eps * u.cos()) / ((2.0 + eps * eps) * h * h)).max(0.0)
        };
        let unit = -p_scale * b.radius_m() * b.length_m;
        let fr = unit * simpson(|u| p(u) * u.cos(), -PI, PI, 20000);
        let ft = unit * simpson(|u| p(u) * u.sin(), -PI, PI, 20000);
        let f = long_bearing_force_rt(&b, eps, omega);
        assert!((fr - f[0]).abs() < 1e-6 * f[0].abs(), "{fr} {}", f[0]);
        assert!((ft - f[1]).abs() < 1e-6 * f[1].abs(), "{ft} {}", f[1]);
    }

    #[test]
    fn rotation_to_xy_preserves_invariants() {
        let b = Bearing::new(0.05, 0.01, 50e-6, 0.02).unwrap();
        let rt = short_bearing(&b, 0.5, 100.0);
        let xy = short_bearing_xy(&b, 0.5, 1.2, 100.0);
        let tr = |m: [[f64; 2]; 2]| m[0][0] + m[1][1];
        assert!((tr(rt.k_rt) - tr(xy.k)).abs() < 1e-9 * tr(rt.k_rt).abs());
        assert!((tr(rt.c_rt) - tr(xy.c)).abs() < 1e-9 * tr(rt.c_rt).abs());
        let n = |v: [f64; 2]| v[0].hypot(v[1]);
        assert!((n(rt.force_rt) - n(xy.force_n)).abs() < 1e-9 * n(rt.force_rt));
    }
}
