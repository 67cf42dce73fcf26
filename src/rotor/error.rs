//! Typed errors of the rotor module.

use thiserror::Error;

/// An error in a rotor model: which key is wrong, where (1-based line and column in the
/// TOML source when the model came from a file) and why.
#[derive(Debug, Clone, PartialEq, Error)]
#[error("{}", self.render())]
pub struct ModelError {
    /// Dotted path of the offending key as written in the file, e.g. `supports[2].kxx`
    /// (array indices are 0-based); empty when the whole file is at fault (TOML syntax).
    pub key: String,
    /// 1-based line of the key (or of its table when the key is missing); `None` for models
    /// built in code rather than parsed from TOML.
    pub line: Option<usize>,
    /// 1-based column matching `line`.
    pub column: Option<usize>,
    /// What is wrong, in words.
    pub message: String,
}

impl ModelError {
    /// An error about `key` without a source position (models built in code).
    pub fn new(key: impl Into<String>, message: impl Into<String>) -> Self {
        Self {
            key: key.into(),
            line: None,
            column: None,
            message: message.into(),
        }
    }

    fn render(&self) -> String {
        let mut s = String::new();
        if let Some(line) = self.line {
            s.push_str(&format!("line {line}"));
            if let Some(col) = self.column {
                s.push_str(&format!(", column {col}"));
            }
            s.push_str(": ");
        }
        if !self.key.is_empty() {
            s.push_str(&format!("`{}`: ", self.key));
        }
        s.push_str(&self.message);
        s
    }
}

/// Errors of assembly, condensation and modal analysis.
#[derive(Debug, Clone, PartialEq, Error)]
pub enum RotorError {
    /// The model is invalid (bad key, missing field, unphysical value).
    #[error("invalid rotor model: {0}")]
    Model(#[from] ModelError),
    /// A node index beyond the mesh.
    #[error("node {node} does not exist (the mesh has {n_nodes} nodes, 0..{last})", last = n_nodes.saturating_sub(1))]
    NoSuchNode {
        /// The requested node.
        node: usize,
        /// Number of nodes of the mesh.
        n_nodes: usize,
    },
    /// A vector or matrix of the wrong size was passed.
    #[error("{what}: expected length {expected}, got {got}")]
    DimensionMismatch {
        /// Which argument.
        what: String,
        /// Expected length.
        expected: usize,
        /// Actual length.
        got: usize,
    },
    /// A non-finite or otherwise unusable numeric argument.
    #[error("invalid argument `{name}`: {message}")]
    InvalidArgument {
        /// Argument name.
        name: String,
        /// Why it is invalid.
        message: String,
    },
    /// The mass matrix is not positive definite (a node without mass or rotary inertia,
    /// e.g. a massless shaft between disks).
    #[error("the mass matrix is not positive definite: every DOF needs mass or inertia (massless shaft nodes must be condensed out)")]
    MassNotPositiveDefinite,
    /// Static condensation failed because the retained (slave) part of the stiffness is
    /// singular: the shaft can still move as a rigid body with the master DOFs held.
    #[error("static condensation: the stiffness of the condensed-out DOFs is singular (the shaft is free with the master DOFs held; keep x and y of at least two nodes as masters, or add supports)")]
    SingularCondensation,
    /// A stiffness that must be inverted is singular (e.g. the flexibility of a shaft with
    /// rigid-body freedom).
    #[error("{0} is singular (the structure has rigid-body freedom: add supports)")]
    Singular(String),
    /// A support so much stiffer than the shaft that the eigen-solve would lose the shaft's
    /// bending modes to round-off (docs/limits.md, "Stiff supports").
    #[error(
        "{what} at node {node}: stiffness {} N/m is {}× the shaft's own lateral stiffness scale {} N/m, above the limit of {}×: the eigen-solve would lose the bending modes to round-off. Such a support acts as a rigid pin; give at most {} N/m, which already gives the pinned-support modes",
        crate::limits::show(*.stiffness),
        crate::limits::show(*.stiffness / *.shaft),
        crate::limits::show(*.shaft),
        crate::limits::show(crate::limits::MAX_SUPPORT_STIFFNESS_RATIO),
        crate::limits::show(crate::limits::MAX_SUPPORT_STIFFNESS_RATIO * *.shaft)
    )]
    SupportTooStiff {
        /// Which support (name or flag).
        what: String,
        /// Its node.
        node: usize,
        /// Largest |K_ij| of the support, N/m.
        stiffness: f64,
        /// The shaft's stiffness scale (largest translational diagonal of K_s), N/m.
        shaft: f64,
    },
    /// The eigen-solver failed to converge.
    #[error("eigen-solver did not converge ({0})")]
    EigenSolver(String),
}
