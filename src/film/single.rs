//! Static equilibrium of one bearing: the journal position (ε, φ) at which the film carries
//! a given load, for a fixed journal inclination (validation and teaching page).
//!
//! Sign convention: `load_n` = W is the external load applied to the journal that the
//! film must carry (gravity on a horizontal rotor is W = [0, +m g] since y points down).
//! Equilibrium means F_oil + W = 0, i.e. the film force is F_oil = −W.

use super::coefficients::Direction;
use super::error::FilmError;
use super::forces::{check_omega, FilmSolution};
use super::geometry::JournalState;
use super::reference::short_bearing;
use super::reynolds::FilmSolver;
use serde::{Deserialize, Serialize};

/// Controls of the damped Newton iteration.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct EquilibriumOptions {
    /// Newton iterations allowed.
    pub max_iterations: usize,
    /// Convergence: |F_oil + W| ≤ tolerance · |W| (or · 6μ(R/C)²RL|Ω| at zero load).
    pub tolerance: f64,
    /// Film-contact guard: a step may not thin the minimum film below this fraction of
    /// the current minimum (tilted edges included); longer steps are halved.
    pub film_guard: f64,
    /// Starting point (ξ, η are used, slopes are overridden); `None` starts from the
    /// short-bearing (Ocvirk) estimate.
    pub initial: Option<JournalState>,
}

impl Default for EquilibriumOptions {
    fn default() -> Self {
        Self {
            max_iterations: 100,
            tolerance: 1e-9,
            film_guard: 0.25,
            initial: None,
        }
    }
}

/// A converged single-bearing equilibrium.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Equilibrium {
    /// Journal state at equilibrium (static, the requested slopes).
    pub state: JournalState,
    /// The film solution there (force ≈ −W).
    pub solution: FilmSolution,
    /// Newton iterations used.
    pub iterations: usize,
    /// Final relative residual |F_oil + W| / scale.
    pub residual: f64,
}

impl FilmSolver {
    /// Equilibrium position for the external load W = `load_n` (N, see the module doc for
    /// the sign) at fixed slopes `s_x`, `s_y` and speed `omega_rad_s`, default options.
    pub fn equilibrium(
        &mut self,
        load_n: [f64; 2],
        s_x: f64,
        s_y: f64,
        omega_rad_s: f64,
    ) -> Result<Equilibrium, FilmError> {
        self.equilibrium_with(
            load_n,
            s_x,
            s_y,
            omega_rad_s,
            &EquilibriumOptions::default(),
        )
    }

    /// Equilibrium by damped Newton on (ξ, η) with the exact film Jacobian, a backtracking
    /// line search on |F_oil + W| and the film-contact guard of `options`.
    pub fn equilibrium_with(
        &mut self,
        load_n: [f64; 2],
        s_x: f64,
        s_y: f64,
        omega_rad_s: f64,
        options: &EquilibriumOptions,
    ) -> Result<Equilibrium, FilmError> {
        check_omega(omega_rad_s)?;
        for (name, value) in [("load_x_n", load_n[0]), ("load_y_n", load_n[1])] {
            if !value.is_finite() {
                return Err(FilmError::InvalidParameter {
                    name,
                    value,
                    reason: "must be finite",
                });
            }
        }
        let w = load_n[0].hypot(load_n[1]);
        if omega_rad_s == 0.0 && w > 0.0 {
            return Err(FilmError::InvalidParameter {
                name: "omega_rad_s",
                value: omega_rad_s,
                reason: "a non-rotating journal carries no steady load",
            });
        }
        if !(options.film_guard > 0.0 && options.film_guard < 1.0) {
            return Err(FilmError::InvalidParameter {
                name: "film_guard",
                value: options.film_guard,
                reason: "must lie in (0, 1)",
            });
        }
        let b = &self.bearing;
        let rc = b.radius_m() / b.clearance_m;
        let f_unit =
            6.0 * b.viscosity_pa_s * rc * rc * b.radius_m() * b.length_m * omega_rad_s.abs();
        let scale = if w > 0.0 { w } else { f_unit };

        let mut state = match options.initial {
            Some(s) => JournalState::from_cartesian(s.xi, s.eta, s_x, s_y),
            None => self.initial_guess(load_n, s_x, s_y, omega_rad_s),
        };
        let residual_of = |sol: &FilmSolution| {
            (sol.force_n[0] + load_n[0]).hypot(sol.force_n[1] + load_n[1]) / scale
        };
        let mut solution = self.solve(&state, omega_rad_s)?;
        let mut residual = residual_of(&solution);
        for iteration in 0..=options.max_iterations {
            if residual <= options.tolerance {
                return Ok(Equilibrium {
                    state,
                    solution,
                    iterations: iteration,
                    residual,
                });
            }
            if iteration == options.max_iterations {
                break;
            }
            // J = ∂F/∂(ξ, η) at the current (just solved) point.
            let cols = self.tangent_columns(
                omega_rad_s,
                &[Direction::Displacement(0), Direction::Displacement(1)],
            );
            let (jx, jy) = (cols[0], cols[1]);
            let r = [
                solution.force_n[0] + load_n[0],
                solution.force_n[1] + load_n[1],
            ];
            let det = jx[0] * jy[1] - jy[0] * jx[1];
            if !(det.is_finite() && det != 0.0) {
                break;
            }
            let step = [
                -(jy[1] * r[0] - jy[0] * r[1]) / det,
                -(-jx[1] * r[0] + jx[0] * r[1]) / det,
            ];
            let h_now = state.min_film(&self.bearing).h_min;
            let mut lambda = 1.0;
            let mut accepted = false;
            for _ in 0..40 {
                let trial = JournalState::from_cartesian(
                    state.xi + lambda * step[0],
                    state.eta + lambda * step[1],
                    s_x,
                    s_y,
                );
                let admissible = trial.eccentricity() < 1.0
                    && trial.min_film(&self.bearing).h_min >= options.film_guard * h_now;
                if admissible {
                    if let Ok(sol) = self.solve(&trial, omega_rad_s) {
                        let res = residual_of(&sol);
                        if res < (1.0 - 1e-4 * lambda) * residual {
                            state = trial;
                            solution = sol;
                            residual = res;
                            accepted = true;
                            break;
                        }
                    }
                }
                lambda *= 0.5;
            }
            if !accepted {
                break;
            }
        }
        Err(FilmError::EquilibriumNotConverged {
            iterations: options.max_iterations,
            residual,
        })
    }

    /// Short-bearing (Ocvirk) estimate of the equilibrium, kept clear of film contact.
    fn initial_guess(&self, load: [f64; 2], s_x: f64, s_y: f64, omega: f64) -> JournalState {
        let w = load[0].hypot(load[1]);
        if w == 0.0 {
            return JournalState::from_cartesian(0.0, 0.0, s_x, s_y);
        }
        let b = &self.bearing;
        let force = |eps: f64| {
            let f = short_bearing(b, eps, omega.abs()).force_rt;
            f[0].hypot(f[1])
        };
        let (mut lo, mut hi) = (0.0, 0.99);
        if force(hi) < w {
            lo = hi;
        } else {
            for _ in 0..60 {
                let mid = 0.5 * (lo + hi);
                if force(mid) < w {
                    lo = mid;
                } else {
                    hi = mid;
                }
            }
        }
        let edge = 0.5 * b.length_m / b.clearance_m * s_x.hypot(s_y);
        let eps = lo.min(0.8 * (1.0 - edge)).max(0.0);
        let psi = (std::f64::consts::PI * (1.0 - eps * eps).sqrt() / (4.0 * eps.max(1e-9))).atan();
        let phi = load[1].atan2(load[0]) + omega.signum() * psi;
        JournalState::from_cartesian(eps * phi.cos(), eps * phi.sin(), s_x, s_y)
    }
}
