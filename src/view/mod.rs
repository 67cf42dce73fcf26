//! The presentation layer: the chart data the page and the study both use, built from the
//! results of the physics core ([`crate::dynamics`], [`crate::database`]) into the plot types
//! of [`crate::plot`]. The core never imports this module; the page's facade
//! ([`crate::web`]) and the study ([`crate::study`]) do.
//!
//! * [`dynamics`] — Campbell diagram, mode shapes, participation bars and the list of
//!   critical speeds from a [`crate::dynamics::Campbell`];
//! * [`session`] — the page's dynamics session: one rig, its Craig–Bampton model and a
//!   database, answering Campbell requests with those charts;
//! * [`database`] — the summary of a coefficient database the page's status line and the
//!   study report show.

pub mod database;
pub mod dynamics;
pub mod session;

pub use database::DatabaseSummary;
pub use dynamics::{
    campbell_data, critical_summaries, mode_shape_data, participation_data, real_shape,
    CriticalSummary,
};
pub use session::{CampbellView, Session, SESSION_CB_MODES};
