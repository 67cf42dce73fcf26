//! The errors of the dynamic analyses, one variant per failure class.

use crate::database::DbError;
use crate::equilibrium::EquilibriumError;
use crate::rotor::RotorError;

/// Errors of the dynamic analyses.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum DynamicsError {
    /// Assembly or eigen-solve failed.
    #[error("rotor: {0}")]
    Rotor(#[from] RotorError),
    /// The database could not be read or looked up.
    #[error("database: {0}")]
    Database(#[from] DbError),
    /// A live equilibrium failed.
    #[error("equilibrium at {speed_rpm} rpm: {source}")]
    Equilibrium {
        /// Speed of the failed state, rpm.
        speed_rpm: f64,
        /// The equilibrium error.
        source: EquilibriumError,
    },
    /// A bad argument (empty speed list, non-finite value …).
    #[error("invalid {name}: {message}")]
    InvalidArgument {
        /// Which argument.
        name: String,
        /// What is wrong.
        message: String,
    },
    /// The database has no bearing of this name, or the model no journal of it.
    #[error("bearing `{name}`: {message}")]
    Bearing {
        /// Bearing name.
        name: String,
        /// What is wrong.
        message: String,
    },
    /// Support coefficients act at a node whose (x, y) DOFs the reduced model does not
    /// retain.
    #[error("node {node} is not a retained (boundary) node of the reduced model")]
    NotRetained {
        /// The node.
        node: usize,
    },
    /// A speed lies outside the database's speed axis and clamping was not allowed.
    #[error("speed {speed_rpm} rpm outside the database ({min}–{max} rpm)")]
    OutOfTable {
        /// The speed asked for, rpm.
        speed_rpm: f64,
        /// Axis minimum, rpm.
        min: f64,
        /// Axis maximum, rpm.
        max: f64,
    },
    /// No oscillatory mode to track.
    #[error("no oscillatory modes at {speed_rpm} rpm")]
    NoModes {
        /// Speed, rpm.
        speed_rpm: f64,
    },
}

pub(crate) fn invalid(name: &str, message: impl Into<String>) -> DynamicsError {
    DynamicsError::InvalidArgument {
        name: name.into(),
        message: message.into(),
    }
}
