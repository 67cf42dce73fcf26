//! Why a coupled equilibrium could not be found: one variant per failure class.

/// Why a coupled equilibrium could not be found.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum EquilibriumError {
    /// The model cannot be set up (bad DOFs, indefinite shaft …).
    #[error("model: {0}")]
    Model(String),
    /// A film reports contact or a film thinner than the admissible floor.
    #[error("film contact at journal {journal}: h_min/C = {h_min:.3e}")]
    FilmContact {
        /// Journal index.
        journal: usize,
        /// Minimum film thickness h/C reached.
        h_min: f64,
    },
    /// A film solve failed for another reason than contact.
    #[error("film solve: {0}")]
    Film(#[from] crate::film::FilmError),
    /// Newton did not converge; carries the last iterate.
    #[error("not converged after {iterations} iterations (r_rel = {residual_rel:.3e}): {reason}")]
    NotConverged {
        /// Iterations done.
        iterations: usize,
        /// r_rel of the last iterate (eq. 14).
        residual_rel: f64,
        /// Last iterate u_b.
        last: Vec<f64>,
        /// What stopped it.
        reason: String,
    },
}
