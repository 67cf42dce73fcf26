//! What the pointer is over: the common answer of every chart's `hover()`.

use serde::{Deserialize, Serialize};

/// What the pointer is over: returned by each data type's `hover()`.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct HoverHit {
    /// Index of the series, branch, station or panel the datum belongs to.
    pub series: usize,
    /// Index of the datum within it.
    pub index: usize,
    /// The datum's abscissa in data units.
    pub x: f64,
    /// The datum's ordinate in data units.
    pub y: f64,
    /// Where the datum is drawn, device px.
    pub pixel: (f64, f64),
    /// Distance from the pointer to the datum, device px.
    pub distance_px: f64,
    /// A ready-made readout, e.g. `"J4: F = 12.5 N, M_r = 0.612"`.
    pub text: String,
}
