//! Coupled shaft–oil-film equilibrium of all journals (paper §2.4, eqs. 3–6 and 12–14).

pub mod condense;
pub mod error;
pub mod films;
pub mod newton;
pub mod rig;
pub mod system;

pub use condense::Condensation;
pub use error::EquilibriumError;
pub use films::HydrodynamicFilms;
pub use newton::{
    CondensedShaft, FilmReaction, IterationRecord, JournalFilms, NewtonOptions, NewtonOutcome,
    Relaxation,
};
pub use rig::{BearingState, EquilibriumState, NodeDeflection, PointOptions, Rig, DEFAULT_LAMBDA};
pub use system::{CoupledSystem, ShaftData};
