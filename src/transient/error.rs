//! Typed errors of the transient integration: one variant per failure class. A run never
//! returns NaN: contact, a Newton failure or a bad argument stops it with one of these,
//! saying when (simulated time and revolution) and where (journal).

use thiserror::Error;

use crate::dynamics::DynamicsError;
use crate::equilibrium::EquilibriumError;
use crate::film::FilmError;

/// Errors of [`crate::transient`].
#[derive(Clone, Debug, Error, PartialEq)]
pub enum TransientError {
    /// A bad argument (speed, step count, unbalance node …), in the user's terms.
    #[error("invalid {name}: {message}")]
    InvalidArgument {
        /// Which argument.
        name: &'static str,
        /// What is wrong.
        message: String,
    },
    /// The starting point, the coupled static equilibrium, could not be found.
    #[error("static equilibrium at {speed_rpm} rpm, {load_n} N: {source}")]
    Equilibrium {
        /// Speed, rpm.
        speed_rpm: f64,
        /// End load, N.
        load_n: f64,
        /// Why.
        source: EquilibriumError,
    },
    /// The reduced (Craig–Bampton) model could not be built.
    #[error("reduced model: {0}")]
    Model(#[from] DynamicsError),
    /// The film at a journal closed to `h_min` (fraction of the clearance) at or below the
    /// contact threshold: the journal touches its bearing and the run ends there.
    #[error(
        "film contact at journal {journal} at t = {time_s:.6} s (revolution {revolution:.2}): \
         h_min/C = {h_min:.3e} at θ = {theta_deg:.1}°, z = {z_mm:.2} mm"
    )]
    FilmContact {
        /// Journal name (J1 …).
        journal: String,
        /// Simulated time, s.
        time_s: f64,
        /// Revolutions since the start.
        revolution: f64,
        /// h_min / C reached (≤ the contact threshold; 0 if the film closed).
        h_min: f64,
        /// Circumferential position of the thinnest film, degrees.
        theta_deg: f64,
        /// Axial position of the thinnest film from the bearing centre, mm.
        z_mm: f64,
    },
    /// Newton did not converge within a step, even after the step was cut the allowed
    /// number of times.
    #[error(
        "time step not converged at t = {time_s:.6} s (revolution {revolution:.2}) after \
         {halvings} step halvings: {reason}"
    )]
    NotConverged {
        /// Simulated time of the step start, s.
        time_s: f64,
        /// Revolutions since the start.
        revolution: f64,
        /// Step halvings tried.
        halvings: usize,
        /// What failed last.
        reason: String,
    },
    /// A film solve failed for a reason other than contact.
    #[error("film solve at journal {journal}: {source}")]
    Film {
        /// Journal name.
        journal: String,
        /// The film error.
        source: FilmError,
    },
}

pub(crate) fn invalid(name: &'static str, message: impl Into<String>) -> TransientError {
    TransientError::InvalidArgument {
        name,
        message: message.into(),
    }
}
