//! The hydrodynamic journal films of the coupled solve: one Reynolds solver per journal
//! (src/film), evaluated with its exact tangent (the film Jacobian of the Newton matrix).
//!
//! Every evaluation is remembered per journal (state, solution and, once asked for, the
//! tangent), so that the tangent of the state just solved reuses the factorisation of the
//! solve, and the converged state's dynamic coefficients reuse the last Newton evaluation.

use super::error::EquilibriumError;
use super::newton::{FilmReaction, JournalFilms};
use crate::film::{
    Bearing, CoefficientMethod, DynamicCoefficients, FilmError, FilmJacobian, FilmSolution,
    FilmSolver, JournalState, TangentParts,
};

/// The last evaluation of one journal's film.
#[derive(Debug, Clone, Copy)]
struct Evaluation {
    state: JournalState,
    omega: f64,
    solution: FilmSolution,
    /// ∂f/∂[x, y, S_x, S_y] once asked for.
    displacement: Option<[[f64; 4]; 4]>,
    /// The full tangent (displacements and rates) once asked for.
    jacobian: Option<FilmJacobian>,
}

/// One [`FilmSolver`] per journal at a common spin speed Ω.
pub struct HydrodynamicFilms {
    solvers: Vec<FilmSolver>,
    /// Spin speed Ω, rad/s.
    pub omega_rad_s: f64,
    /// How [`crate::equilibrium::Rig::solve`] obtains the 8 coefficients of eq. 16 at the
    /// converged state: by default [`CoefficientMethod::Tangent`], the exact tangent of the
    /// discrete model, which comes almost free from the last Newton evaluation and agrees
    /// with the centred differences of eq. 16 to ≤ 3e-4 (docs/validation.md); set
    /// [`CoefficientMethod::CentredDifferences`] for eq. 16 as written.
    pub coefficient_method: CoefficientMethod,
    last: Vec<Option<Evaluation>>,
}

impl HydrodynamicFilms {
    /// Solvers for `bearings` at spin speed `omega_rad_s` (rad/s).
    pub fn new(bearings: &[Bearing], omega_rad_s: f64) -> Result<Self, EquilibriumError> {
        let solvers = bearings
            .iter()
            .map(FilmSolver::new)
            .collect::<Result<Vec<_>, _>>()?;
        Ok(Self {
            last: vec![None; solvers.len()],
            solvers,
            omega_rad_s,
            coefficient_method: CoefficientMethod::Tangent,
        })
    }

    /// The solver of journal `i` (its pressure field is that of the last evaluation).
    pub fn solver(&mut self, i: usize) -> &mut FilmSolver {
        // The caller may solve other states with it: forget what it last held.
        self.last[i] = None;
        &mut self.solvers[i]
    }

    /// The bearing of journal `i`.
    pub fn bearing(&self, i: usize) -> &Bearing {
        self.solvers[i].bearing()
    }

    /// The static journal state of journal `i` at `u` = [x, y, S_x, S_y] (m, m, –, –).
    pub fn state(&self, i: usize, u: [f64; 4]) -> JournalState {
        let c = self.bearing(i).clearance_m;
        JournalState::from_cartesian(u[0] / c, u[1] / c, u[2], u[3])
    }

    /// The last evaluation of journal `i` if it was of `state` at the current speed.
    fn last_of(&self, i: usize, state: &JournalState) -> Option<Evaluation> {
        self.last[i].filter(|e| e.state == *state && e.omega == self.omega_rad_s)
    }

    /// Solves journal `i` at `state` unless its last evaluation was exactly that.
    fn solution(&mut self, i: usize, state: &JournalState) -> Result<FilmSolution, FilmError> {
        if let Some(e) = self.last_of(i, state) {
            return Ok(e.solution);
        }
        let omega = self.omega_rad_s;
        let solution = self.solvers[i].solve(state, omega)?;
        self.last[i] = Some(Evaluation {
            state: *state,
            omega,
            solution,
            displacement: None,
            jacobian: None,
        });
        Ok(solution)
    }

    /// ∂f/∂[x, y, S_x, S_y] of journal `i` at `state`, from the factorisation of the last
    /// solve when that was of `state` (four right-hand sides).
    fn displacement_tangent(
        &mut self,
        i: usize,
        state: &JournalState,
    ) -> Result<(FilmSolution, [[f64; 4]; 4]), FilmError> {
        let omega = self.omega_rad_s;
        if let Some(e) = self.last_of(i, state) {
            if let Some(d) = e.displacement.or(e.jacobian.map(|j| j.displacement)) {
                return Ok((e.solution, d));
            }
            let parts = TangentParts::Displacement;
            if let Some(j) = self.solvers[i].jacobian_of_last_solve(state, omega, parts)? {
                self.last[i] = Some(Evaluation {
                    displacement: Some(j.displacement),
                    ..e
                });
                return Ok((e.solution, j.displacement));
            }
        }
        let (solution, j) = self.full_tangent(i, state)?;
        Ok((solution, j.displacement))
    }

    /// The full tangent of journal `i` at `state`, reusing the last solve's factorisation and
    /// an already computed displacement half where possible.
    fn full_tangent(
        &mut self,
        i: usize,
        state: &JournalState,
    ) -> Result<(FilmSolution, FilmJacobian), FilmError> {
        let omega = self.omega_rad_s;
        if let Some(e) = self.last_of(i, state) {
            if let Some(j) = e.jacobian {
                return Ok((e.solution, j));
            }
            let parts = if e.displacement.is_some() {
                TangentParts::Velocity
            } else {
                TangentParts::Both
            };
            if let Some(mut j) = self.solvers[i].jacobian_of_last_solve(state, omega, parts)? {
                if let Some(d) = e.displacement {
                    j = FilmJacobian {
                        displacement: d,
                        ..j
                    };
                }
                self.last[i] = Some(Evaluation {
                    jacobian: Some(j),
                    ..e
                });
                return Ok((e.solution, j));
            }
        }
        let (solution, j) = self.solvers[i].jacobian(state, omega)?;
        self.last[i] = Some(Evaluation {
            state: *state,
            omega,
            solution,
            displacement: None,
            jacobian: Some(j),
        });
        Ok((solution, j))
    }

    /// The solution and the 8 dynamic coefficients (eq. 16) of journal `i` at `state`, by
    /// [`HydrodynamicFilms::coefficient_method`]. The tangent method reuses the last
    /// evaluation of the same state (after a converged Newton solve: no new solve at all).
    /// Afterwards the solver holds the pressure field of `state`.
    pub fn coefficients(
        &mut self,
        i: usize,
        state: &JournalState,
    ) -> Result<(FilmSolution, DynamicCoefficients), FilmError> {
        let omega = self.omega_rad_s;
        let method = self.coefficient_method;
        let reynolds = self.bearing(i).cavitation == crate::film::Cavitation::Reynolds;
        if method == CoefficientMethod::Tangent && !reynolds && omega != 0.0 && omega.is_finite() {
            let (solution, j) = self.full_tangent(i, state)?;
            let c = self.bearing(i).clearance_m;
            return Ok((solution, j.coefficients(&solution, c, omega)));
        }
        // Centred differences leave the solver at `state` but without a usable factor.
        let out = self.solvers[i].coefficients_by(state, omega, method)?;
        self.last[i] = Some(Evaluation {
            state: *state,
            omega,
            solution: out.0,
            displacement: None,
            jacobian: None,
        });
        Ok(out)
    }

    /// The solution of journal `i` at `state` (reusing the last evaluation of that state);
    /// afterwards the solver holds its pressure field.
    pub fn solve_at(&mut self, i: usize, state: &JournalState) -> Result<FilmSolution, FilmError> {
        self.solution(i, state)
    }
}

/// Film errors of journal `i` as coupled-solve errors (contact is typed).
fn film_error(i: usize, e: FilmError) -> EquilibriumError {
    match e {
        FilmError::FilmContact { h_min, .. } => EquilibriumError::FilmContact { journal: i, h_min },
        FilmError::EccentricityTooLarge { .. } => EquilibriumError::FilmContact {
            journal: i,
            h_min: 0.0,
        },
        other => EquilibriumError::Film(other),
    }
}

impl JournalFilms for HydrodynamicFilms {
    fn count(&self) -> usize {
        self.solvers.len()
    }

    fn clearance(&self, i: usize) -> f64 {
        self.bearing(i).clearance_m
    }

    fn reaction(&mut self, i: usize, u: [f64; 4]) -> Result<FilmReaction, EquilibriumError> {
        let state = self.state(i, u);
        let c = self.clearance(i);
        let (sol, jac) = self
            .displacement_tangent(i, &state)
            .map_err(|e| film_error(i, e))?;
        Ok(FilmReaction {
            force: sol.force_n,
            moment: sol.moment_nm,
            jacobian: jac,
            h_min: sol.film_min_m / c,
        })
    }

    fn force(&mut self, i: usize, u: [f64; 4]) -> Result<FilmReaction, EquilibriumError> {
        let state = self.state(i, u);
        let c = self.clearance(i);
        let sol = self.solution(i, &state).map_err(|e| film_error(i, e))?;
        Ok(FilmReaction {
            force: sol.force_n,
            moment: sol.moment_nm,
            jacobian: [[0.0; 4]; 4],
            h_min: sol.film_min_m / c,
        })
    }

    fn tangent(&mut self, i: usize, u: [f64; 4]) -> Result<[[f64; 4]; 4], EquilibriumError> {
        let state = self.state(i, u);
        let (_, jac) = self
            .displacement_tangent(i, &state)
            .map_err(|e| film_error(i, e))?;
        Ok(jac)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::equilibrium::{PointOptions, Rig};
    use crate::film::CoefficientOptions;
    use nalgebra::DVector;

    /// Largest |a − b| over a 2 × 2 matrix, relative to its largest |b|, and the largest
    /// entry-wise relative difference.
    fn diffs(a: &[[f64; 2]; 2], b: &[[f64; 2]; 2]) -> (f64, f64) {
        let scale = b.iter().flatten().fold(0.0f64, |m, v| m.max(v.abs()));
        let pairs = a.iter().flatten().zip(b.iter().flatten());
        pairs.fold((0.0f64, 0.0f64), |(s, e), (x, y)| {
            (s.max((x - y).abs() / scale), e.max(((x - y) / y).abs()))
        })
    }

    #[test]
    fn rig_coefficients_from_the_tangent_agree_with_centred_differences() {
        // The default rig's journals run at ε ≈ 0.03–0.24, where the cavitation boundary
        // crosses many cells and eq. 16's centred differences are least smooth. The paper's
        // criterion is 0.2 %: the tangent must agree with the baseline centred differences
        // to 0.2 % of each matrix's largest entry (measured ≤ 1.1e-4), and entry by entry
        // with the centred differences of a 4× smaller step (measured ≤ 1.1e-3; the
        // baseline-step differences themselves move by up to 2.1e-3 between these steps).
        let rig = Rig::default_rig().unwrap();
        let mut films = rig.films(3000.0).unwrap();
        assert_eq!(films.coefficient_method, CoefficientMethod::Tangent);
        let opts = PointOptions::default();
        let fine = CoefficientOptions {
            displacement_step: 2.5e-5,
            velocity_step: 2.5e-5,
        };
        let (mut scaled, mut entry) = (0.0f64, 0.0f64);
        for load in [0.0, 12.5, 25.0] {
            films.coefficient_method = CoefficientMethod::Tangent;
            let tan = rig.solve(&mut films, load, 3000.0, None, &opts).unwrap();
            films.coefficient_method = CoefficientMethod::CentredDifferences;
            let cd = rig.solve(&mut films, load, 3000.0, None, &opts).unwrap();
            let u = DVector::from_column_slice(&tan.journal_dofs);
            let inputs = rig.system.journal_inputs(rig.model.gravity, load, &u);
            for (i, (t, c)) in tan.bearings.iter().zip(&cd.bearings).enumerate() {
                assert_eq!(t.eccentricity, c.eccentricity, "same Newton either way");
                let (sk, _) = diffs(&t.k, &c.k);
                let (sc, _) = diffs(&t.c, &c.c);
                scaled = scaled.max(sk).max(sc);
                let state = films.state(i, inputs[i]);
                let omega = films.omega_rad_s;
                let (_, f) = films
                    .solver(i)
                    .coefficients_with(&state, omega, &fine)
                    .unwrap();
                let (_, ek) = diffs(&t.k, &f.k);
                let (_, ec) = diffs(&t.c, &f.c);
                entry = entry.max(ek).max(ec);
                assert!(t.k != c.k, "computed independently");
            }
        }
        assert!(scaled < 2e-3, "scaled {scaled:.3e}");
        assert!(entry < 2e-3, "entry-wise {entry:.3e}");
    }

    #[test]
    fn warm_solve_with_and_without_jacobian_reuse_agree() {
        let rig = Rig::default_rig().unwrap();
        let mut films = rig.films(3000.0).unwrap();
        let opts = PointOptions::default();
        let near = rig.solve(&mut films, 12.0, 3000.0, None, &opts).unwrap();
        let reuse = rig
            .solve(&mut films, 12.5, 3000.0, Some(&near), &opts)
            .unwrap();
        let mut every = opts.clone();
        every.newton.reuse_jacobian = false;
        let fresh = rig
            .solve(&mut films, 12.5, 3000.0, Some(&near), &every)
            .unwrap();
        assert!(reuse.residual_rel < 1e-5 && fresh.residual_rel < 1e-5);
        for (a, b) in reuse.bearings.iter().zip(&fresh.bearings) {
            // Both stop at r_rel < 1e-5 with steps below 1e-6 C: ε agrees to ~1e-6.
            assert!((a.eccentricity - b.eccentricity).abs() < 2e-6);
            let (s, _) = diffs(&a.k, &b.k);
            assert!(s < 1e-4, "{s:.3e}");
        }
    }
}
