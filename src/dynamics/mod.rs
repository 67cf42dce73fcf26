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
//! One module per idea (each imports only those above it in this list):
//! * [`error`] — the errors of the dynamic analyses;
//! * [`sources`] — where K_oil, C_oil come from at a given speed;
//! * [`support_tables`] — the model's speed-dependent linear supports added to a source;
//! * [`model`] — the eigen-model: the full assembly or a Craig–Bampton reduction with the
//!   journal DOFs retained, computed once and reused at every speed, and the per-speed modes;
//! * [`mode`] — the one mode summary the results report (f, ζ, δ, whirl, shape);
//! * [`sweep`] — speed lists and one step of a sweep (coefficients, then modes);
//! * [`participation`] — generalised bearing-stiffness and bearing-location displacement
//!   participation (docs/theory.md);
//! * [`critical`] — synchronous critical speeds by root finding on f(Ω) − Ω/60 along a branch;
//! * [`branches`] — branch tracking over speed by cMAC (eq. 18) assignment;
//! * [`labels`] — the branch labels FW, BW, H1, …, M1, …;
//! * [`campbell`] — the Campbell diagram, composing sweep, tracking, critical speeds and
//!   labels;
//! * [`tracking`] — continuation of the synchronous branches over the end load;
//! * [`unbalance`] — steady-state unbalance response; [`orbit`] — a node's synchronous
//!   orbit (axes, whirl sense).
//!
//! Nothing here knows of charts or the browser: the chart data and the page's session are
//! built from these results in the presentation layer (`src/view/`).
//!
//! Units: speeds in rpm at the API (rad/s inside), frequencies in Hz, SI otherwise.

pub mod branches;
pub mod campbell;
pub mod critical;
pub mod error;
pub mod labels;
pub mod mode;
pub mod model;
pub mod orbit;
pub mod participation;
pub mod sources;
pub mod support_tables;
pub mod sweep;
pub mod tracking;
pub mod unbalance;

pub use branches::{Branch, BranchOptions, BranchPoint, BranchTracker};
pub use campbell::{campbell, critical_speeds, Campbell, CampbellOptions};
pub use critical::{refine_critical, CriticalOptions, CriticalSpeed};
pub use error::DynamicsError;
pub use mode::ModeSummary;
pub use model::{cmac_mass, DynMode, DynamicModel, ModelKind};
pub use orbit::{orbit, Orbit, OrbitWhirl};
pub use participation::{participation, Participation};
pub use sources::{CoefficientSource, FixedSource, JournalCoefficients, LiveSource, TableSource};
pub use support_tables::WithSupportTables;
pub use sweep::{linspace, rpm_to_rad_s};
pub use tracking::{track_loads, LoadTracking, TrackOptions, TrackPoint, TrackedBranch};
pub use unbalance::{unbalance_response, NodeResponse, Unbalance, UnbalanceResponse};
