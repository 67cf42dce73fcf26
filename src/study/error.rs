//! Why the study could not be run: one variant per failure class.

use crate::database::DbError;
use crate::equilibrium::EquilibriumError;
use crate::film::FilmError;

/// Why the study could not be run.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum StudyError {
    /// Bad options.
    #[error("input: {0}")]
    Input(String),
    /// A coupled equilibrium needed for a figure failed.
    #[error("equilibrium: {0}")]
    Equilibrium(#[from] EquilibriumError),
    /// A film solve of the validation section failed.
    #[error("film: {0}")]
    Film(#[from] FilmError),
    /// The database.
    #[error("database: {0}")]
    Database(#[from] DbError),
    /// Modal analysis.
    #[error("dynamics: {0}")]
    Dynamics(String),
    /// Drawing a figure.
    #[error("plot: {0}")]
    Plot(#[from] crate::plot::PlotError),
}
