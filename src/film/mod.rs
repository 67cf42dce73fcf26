//! One hydrodynamic journal bearing: film geometry (eqs. 7–8), the finite-length Reynolds
//! equation (eqs. 9–10), forces and moments (eq. 11) and the dynamic coefficients (eq. 16).
//!
//! Typical use: build a [`Bearing`], make one [`FilmSolver`] for it (per thread), then call
//! [`FilmSolver::solve`], [`FilmSolver::coefficients`], [`FilmSolver::jacobian`] or
//! [`FilmSolver::equilibrium`] as often as needed — none of them allocates.
//!
//! ```
//! use rotorlab::film::{Bearing, FilmSolver, JournalState};
//! let bearing = Bearing::new(0.06, 0.066, 30e-6, 9e-3).unwrap();
//! let mut solver = FilmSolver::new(&bearing).unwrap();
//! let omega = rotorlab::units::rpm_to_rad_s(3000.0);
//! let state = JournalState::from_polar(0.6, 1.0, 0.0, 0.0);
//! let sol = solver.solve(&state, omega).unwrap();
//! assert!(sol.load_capacity_n > 0.0);
//! ```

mod banded;
pub mod bearing;
pub mod coefficients;
pub mod error;
pub mod forces;
pub mod geometry;
pub mod reference;
pub mod reynolds;
pub mod single;

pub use banded::use_portable_kernels;
pub use bearing::{Bearing, Cavitation, Grid, Groove, UnknownCavitation};
pub(crate) use coefficients::TangentParts;
pub use coefficients::{CoefficientMethod, CoefficientOptions, DynamicCoefficients, FilmJacobian};
pub use error::FilmError;
pub use forces::FilmSolution;
pub use geometry::{film_thickness, FilmMinimum, JournalState};
pub use reynolds::FilmSolver;
pub use single::{Equilibrium, EquilibriumOptions};
