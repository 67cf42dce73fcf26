//! Rotordynamics on the coefficient database: Campbell diagrams, synchronous critical speeds,
//! cMAC branch tracking over speed and end load, support participation and unbalance response
//! (paper §2.5, eqs. 15–18, §3.2).
//!
//! Eq. 15, M q̈ + (C_s + C_oil + Ω G) q̇ + (K_s + K_oil) q = f(t), is solved with the complete
//! non-symmetric 2 × 2 oil-film matrices of eq. 17 at the journals J1–J4, which come from a
//! [`sources::CoefficientSource`]: the database by bilinear lookup at a fixed end load
//! ([`sources::TableSource`]), live coupled equilibria warm-started along speed
//! ([`sources::LiveSource`]) or fixed coefficients ([`sources::FixedSource`]).
//!
//! One module per idea:
//! * [`sources`] — where K_oil, C_oil come from at a given speed;
//! * [`support_tables`] — the model's speed-dependent linear supports added to a source;
//! * [`model`] — the eigen-model: the full assembly or a Craig–Bampton reduction with the
//!   journal DOFs retained, computed once and reused at every speed, and the per-speed modes;
//! * [`campbell`] — the speed sweep with cMAC branch tracking (eq. 18) and branch labels;
//! * [`critical`] — synchronous critical speeds by root finding on f(Ω) − Ω/60;
//! * [`tracking`] — continuation of the synchronous branches over the end load;
//! * [`participation`] — generalised bearing-stiffness and bearing-location displacement
//!   participation (docs/theory.md);
//! * [`unbalance`] — steady-state unbalance response; [`orbit`] — a node's synchronous
//!   orbit (axes, whirl sense);
//! * [`session`] — the interactive session behind the page's `DynamicsSession`;
//! * [`plots`] — conversion to the chart data types of [`crate::plot`].
//!
//! Units: speeds in rpm at the API (rad/s inside), frequencies in Hz, SI otherwise.

pub mod campbell;
pub mod critical;
pub mod model;
pub mod orbit;
pub mod participation;
pub mod plots;
pub mod session;
pub mod sources;
pub mod support_tables;
pub mod tracking;
pub mod unbalance;

pub use campbell::{campbell, Branch, BranchPoint, Campbell, CampbellOptions};
pub use critical::{critical_speeds, refine_critical, CriticalSpeed};
pub use model::{cmac_mass, DynMode, DynamicModel, ModelKind};
pub use orbit::{orbit, Orbit, OrbitWhirl};
pub use participation::{participation, Participation};
pub use session::{linspace, CampbellView, Session};
pub use sources::{CoefficientSource, FixedSource, JournalCoefficients, LiveSource, TableSource};
pub use support_tables::WithSupportTables;
pub use tracking::{track_loads, LoadTracking, TrackOptions, TrackPoint, TrackedBranch};
pub use unbalance::{unbalance_response, NodeResponse, Unbalance, UnbalanceResponse};

use crate::database::DbError;
use crate::equilibrium::EquilibriumError;
use crate::rotor::RotorError;

/// rpm → rad/s.
pub fn rpm_to_rad_s(rpm: f64) -> f64 {
    rpm * std::f64::consts::TAU / 60.0
}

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
