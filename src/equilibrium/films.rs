//! The hydrodynamic journal films of the coupled solve: one Reynolds solver per journal
//! (src/film), evaluated with its exact tangent (the film Jacobian of the Newton matrix).

use super::newton::{FilmReaction, JournalFilms};
use super::EquilibriumError;
use crate::film::{Bearing, FilmError, FilmSolver, JournalState};

/// One [`FilmSolver`] per journal at a common spin speed Ω.
pub struct HydrodynamicFilms {
    solvers: Vec<FilmSolver>,
    /// Spin speed Ω, rad/s.
    pub omega_rad_s: f64,
}

impl HydrodynamicFilms {
    /// Solvers for `bearings` at spin speed `omega_rad_s` (rad/s).
    pub fn new(bearings: &[Bearing], omega_rad_s: f64) -> Result<Self, EquilibriumError> {
        let solvers = bearings
            .iter()
            .map(FilmSolver::new)
            .collect::<Result<Vec<_>, _>>()?;
        Ok(Self {
            solvers,
            omega_rad_s,
        })
    }

    /// The solver of journal `i` (its pressure field is that of the last evaluation).
    pub fn solver(&mut self, i: usize) -> &mut FilmSolver {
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
        let omega = self.omega_rad_s;
        let (sol, jac) = self.solvers[i]
            .jacobian(&state, omega)
            .map_err(|e| match e {
                FilmError::FilmContact { h_min, .. } => {
                    EquilibriumError::FilmContact { journal: i, h_min }
                }
                FilmError::EccentricityTooLarge { .. } => EquilibriumError::FilmContact {
                    journal: i,
                    h_min: 0.0,
                },
                other => EquilibriumError::Film(other),
            })?;
        Ok(FilmReaction {
            force: sol.force_n,
            moment: sol.moment_nm,
            jacobian: jac.displacement,
            h_min: sol.film_min_m / c,
        })
    }
}
