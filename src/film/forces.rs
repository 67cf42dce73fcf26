//! Integration of the film pressure (paper eq. 11, composite Simpson) into forces and
//! generalised moments, and the scalar results of a static solve: p_max, h_min, load
//! capacity, attitude angle and Sommerfeld number.

use super::error::FilmError;
use super::geometry::{angle_in_period, JournalState};
use super::reynolds::{wrap_angle, FilmSolver};
use serde::{Deserialize, Serialize};
use std::f64::consts::TAU;

/// The result of one film solve. Angles θ are measured from +x towards +y, axial positions
/// `*_z_m` are z − z_c (m) from the bearing centre plane, positive along +z.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct FilmSolution {
    /// Oil-film force on the journal [F_x, F_y], N (eq. 11): F = −∫∫ p [cos θ, sin θ] R dθ dz.
    pub force_n: [f64; 2],
    /// Generalised moments on the journal [M_φx, M_φy], N·m, conjugate to the slopes:
    /// M_φx = ∫ (z − z_c) dF_x, M_φy = ∫ (z − z_c) dF_y.
    pub moment_nm: [f64; 2],
    /// Load capacity W = |F|, N.
    pub load_capacity_n: f64,
    /// Attitude angle ψ between the load line and the line of centres, rad: the angle from
    /// the direction of the carried load (−F) to the eccentricity direction φ, positive in
    /// the θ direction, in (−π, π]. `None` for a concentric journal or zero load.
    pub attitude_angle_rad: Option<f64>,
    /// Sommerfeld number S = μ N L D (R/C)² / W with N = |Ω|/2π in rev/s. `None` at zero
    /// load.
    pub sommerfeld: Option<f64>,
    /// Peak film pressure, Pa (discrete maximum refined by a separable parabolic fit through
    /// the maximum node and its neighbours; 0 when there is no positive pressure).
    pub pressure_max_pa: f64,
    /// θ of the peak pressure, rad in [0, 2π).
    pub pressure_max_theta_rad: f64,
    /// z − z_c of the peak pressure, m.
    pub pressure_max_z_m: f64,
    /// Minimum film thickness h_min, m (exact over the surface, tilted edges included).
    pub film_min_m: f64,
    /// θ of the minimum film, rad in [0, 2π).
    pub film_min_theta_rad: f64,
    /// z − z_c of the minimum film, m (±L_b/2 for a tilted journal, 0 if aligned).
    pub film_min_z_m: f64,
    /// Eccentricity ratio ε (eq. 5).
    pub eccentricity: f64,
    /// Attitude φ of the eccentricity vector, rad (eq. 5).
    pub attitude_rad: f64,
    /// Inclination γ, rad (eq. 5).
    pub inclination_rad: f64,
    /// Inclination azimuth α, rad (eq. 5).
    pub inclination_azimuth_rad: f64,
    /// Linear solves used (1 for half-Sommerfeld; active-set iterations for Reynolds).
    pub linear_solves: usize,
}

impl FilmSolver {
    /// Solves the Reynolds equation for `state` at spin speed `omega_rad_s` (rad/s, about
    /// +z; negative reverses the rotation) and integrates the result. Allocation-free.
    pub fn solve(
        &mut self,
        state: &JournalState,
        omega_rad_s: f64,
    ) -> Result<FilmSolution, FilmError> {
        check_omega(omega_rad_s)?;
        self.set_geometry(state)?;
        let solves = self.solve_pressure(state, omega_rad_s, false)?;
        let solution = self.summarise(state, omega_rad_s, solves)?;
        self.set_last(state, omega_rad_s);
        Ok(solution)
    }

    /// Force and moment [F_x, F_y, M_φx, M_φy] (N, N·m) of the current pressure field.
    pub(super) fn generalised_force(&self) -> [f64; 4] {
        integrate_field(self, &self.p, None)
    }

    /// Builds the full solution summary from the current pressure field.
    pub(super) fn summarise(
        &self,
        state: &JournalState,
        omega: f64,
        solves: usize,
    ) -> Result<FilmSolution, FilmError> {
        let b = &self.bearing;
        let f = self.generalised_force();
        if f.iter().any(|v| !v.is_finite()) {
            return Err(FilmError::NonFiniteResult { what: "film force" });
        }
        let (pmax, theta_p, z_p) = self.peak_pressure();
        let pressure_max_pa = pmax * self.pressure_scale();
        if !pressure_max_pa.is_finite() {
            return Err(FilmError::NonFiniteResult {
                what: "peak pressure",
            });
        }
        let load = f[0].hypot(f[1]);
        let eps = state.eccentricity();
        let phi = state.attitude();
        let attitude_angle_rad = if load > 0.0 && eps > 0.0 {
            Some(wrap_angle(phi - (-f[1]).atan2(-f[0])))
        } else {
            None
        };
        let rc = b.radius_m() / b.clearance_m;
        let sommerfeld = (load > 0.0).then(|| {
            b.viscosity_pa_s * omega.abs() / TAU * b.length_m * b.diameter_m * rc * rc / load
        });
        let min = state.min_film(b);
        Ok(FilmSolution {
            force_n: [f[0], f[1]],
            moment_nm: [f[2], f[3]],
            load_capacity_n: load,
            attitude_angle_rad,
            sommerfeld,
            pressure_max_pa,
            pressure_max_theta_rad: theta_p,
            pressure_max_z_m: z_p * b.length_m,
            film_min_m: min.h_min * b.clearance_m,
            film_min_theta_rad: min.theta_rad,
            film_min_z_m: min.z_star * b.length_m,
            eccentricity: eps,
            attitude_rad: phi,
            inclination_rad: state.inclination(),
            inclination_azimuth_rad: state.inclination_azimuth(),
            linear_solves: solves,
        })
    }

    /// Peak of P̂ (refined) and its (θ, z*).
    fn peak_pressure(&self) -> (f64, f64, f64) {
        let (nt, m) = (self.nt, self.m);
        let mut best = (0.0, usize::MAX);
        for node in 0..nt * m {
            if self.carries_pressure(node) && self.p[node] > best.0 {
                best = (self.p[node], node);
            }
        }
        if best.1 == usize::MAX {
            return (0.0, 0.0, 0.0);
        }
        let node = best.1;
        let (i, jj) = (node / m, node % m);
        let value = |n: usize| self.p[n].max(0.0);
        let pc = value(node);
        let pe = value(((i + 1) % nt) * m + jj);
        let pw = value(((i + nt - 1) % nt) * m + jj);
        let pn = if jj + 1 < m { value(node + 1) } else { 0.0 };
        let ps = if jj > 0 { value(node - 1) } else { 0.0 };
        let fit = |minus: f64, plus: f64| {
            let curvature = plus - 2.0 * pc + minus;
            if curvature < 0.0 {
                let t = (-(plus - minus) / (2.0 * curvature)).clamp(-0.5, 0.5);
                (t, -(plus - minus).powi(2) / (8.0 * curvature))
            } else {
                (0.0, 0.0)
            }
        };
        let (ti, ci) = fit(pw, pe);
        let (tj, cj) = fit(ps, pn);
        let theta = angle_in_period((i as f64 + ti) * self.d_theta);
        let z = self.z_n[jj + 1] + tj * self.d_z;
        (pc + ci + cj, theta, z)
    }
}

/// Integrates the film pressure (eq. 11) into [F_x, F_y, M_φx, M_φy] =
/// −6μ(R/C)² R L ∫∫ P̂⁺ [cos θ, sin θ, L z* cos θ, L z* sin θ] dθ dz*, or, with `dp`, the
/// exact derivative of that discrete functional along the nodal direction `dp`.
///
/// Axially: composite Simpson over the N_z nodes (eq. 11, as the paper). Circumferentially:
/// the periodic trapezoid rule on the piecewise-linear interpolant of P̂ with the
/// cavitation boundary located inside its cell (the positive part of a cell whose ends
/// differ in sign is integrated exactly). A plain nodal Simpson rule over the truncated
/// field would be second order for the forces but only first order for their derivatives
/// (the derivative of the truncated field jumps at the boundary), which would spoil the
/// dynamic coefficients; see docs/validation.md.
pub(super) fn integrate_field(solver: &FilmSolver, p: &[f64], dp: Option<&[f64]>) -> [f64; 4] {
    let (nt, m) = (solver.nt, solver.m);
    let b = &solver.bearing;
    let h = solver.d_theta;
    let scale = -solver.pressure_scale() * b.radius_m() * b.length_m;
    let mut acc = [0.0; 4];
    for jj in 0..m {
        let (mut fc, mut fs) = (0.0, 0.0);
        for i in 0..nt {
            let ip1 = if i + 1 == nt { 0 } else { i + 1 };
            let (pa, pb) = (p[i * m + jj], p[ip1 * m + jj]);
            let (ca, sa, cb, sb) = (
                solver.cos_n[i],
                solver.sin_n[i],
                solver.cos_n[ip1],
                solver.sin_n[ip1],
            );
            // (weight at end a, weight at end b) of the cell's contribution.
            let (wa, wb) = match dp {
                None => {
                    if pa >= 0.0 && pb >= 0.0 {
                        (pa, pb)
                    } else if pa > 0.0 {
                        (pa * pa / (pa - pb), 0.0)
                    } else if pb > 0.0 {
                        (0.0, pb * pb / (pb - pa))
                    } else {
                        (0.0, 0.0)
                    }
                }
                Some(d) => {
                    let (da, db) = (d[i * m + jj], d[ip1 * m + jj]);
                    if pa >= 0.0 && pb >= 0.0 {
                        (da, db)
                    } else if pa > 0.0 {
                        let t = pa / (pa - pb);
                        (2.0 * t * da - t * t * (da - db), 0.0)
                    } else if pb > 0.0 {
                        let t = pb / (pb - pa);
                        (0.0, 2.0 * t * db - t * t * (db - da))
                    } else {
                        (0.0, 0.0)
                    }
                }
            };
            fc += wa * ca + wb * cb;
            fs += wa * sa + wb * sb;
        }
        let w = 0.5 * h * solver.w_z[jj + 1];
        let z = solver.z_n[jj + 1];
        acc[0] += w * fc;
        acc[1] += w * fs;
        acc[2] += w * z * fc;
        acc[3] += w * z * fs;
    }
    [
        scale * acc[0],
        scale * acc[1],
        scale * b.length_m * acc[2],
        scale * b.length_m * acc[3],
    ]
}

/// Spin speed must be finite.
pub(super) fn check_omega(omega: f64) -> Result<(), FilmError> {
    if omega.is_finite() {
        Ok(())
    } else {
        Err(FilmError::InvalidParameter {
            name: "omega_rad_s",
            value: omega,
            reason: "must be finite",
        })
    }
}
