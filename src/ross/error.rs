//! Typed errors of the ROSS import and export: one variant per failure class.

use thiserror::Error;

use crate::rotor::ModelError;

/// Why a ROSS file could not be imported, or a model not exported.
#[derive(Debug, Clone, PartialEq, Error)]
pub enum RossError {
    /// The file is not TOML.
    #[error("not a TOML file: {message}")]
    Syntax {
        /// The TOML parser's message (with line and column).
        message: String,
    },
    /// The file is TOML but not a ROSS rotor, or an entry lacks a field or has a wrong value.
    #[error("{entry}: {message}")]
    Corrupt {
        /// The entry (table name, e.g. `ShaftElement_Shaft Element 3`), or `file`.
        entry: String,
        /// What is wrong.
        message: String,
    },
    /// An element rotorlab cannot represent (and has no documented approximation for).
    #[error("element `{tag}` ({element}) is not supported: {reason}")]
    Unsupported {
        /// The element's ROSS tag.
        tag: String,
        /// Its ROSS class, e.g. `MagneticBearingElement`.
        element: String,
        /// What rotorlab lacks, in words.
        reason: String,
    },
    /// The converted model breaks a rule of rotorlab's model format.
    #[error("the imported model is invalid: {0}")]
    Invalid(#[from] ModelError),
    /// A rotorlab support with no ROSS counterpart (export).
    #[error("support `{name}` cannot be exported to ROSS: {reason}")]
    NotExportable {
        /// The support's name.
        name: String,
        /// Why.
        reason: String,
    },
}
