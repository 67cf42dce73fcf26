//! The plot layer's error type: drawing never panics on bad data.

use plotters::drawing::DrawingAreaErrorKind;

/// Errors of the plot layer. Drawing never panics on bad data: it returns one of these.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum PlotError {
    /// The drawing backend (SVG writer, canvas) reported a failure.
    #[error("drawing failed: {0}")]
    Backend(String),
    /// Nothing finite to plot. The area has been cleared and shows the title and a
    /// "no data" note, so the caller may simply display it.
    #[error("nothing to plot: {0}")]
    NoData(String),
    /// Two arrays that must match in length do not.
    #[error("{what}: {got} values, expected {expected}")]
    Shape {
        /// Which array.
        what: String,
        /// Its length.
        got: usize,
        /// The length it must have.
        expected: usize,
    },
    /// Data that cannot be drawn (for example a grid axis that is not increasing).
    #[error("invalid data: {0}")]
    InvalidData(String),
    /// The drawing area is too small for the chart's axes and labels.
    #[error(
        "drawing area too small: {width}×{height} px, needs at least {min_width}×{min_height}"
    )]
    AreaTooSmall {
        /// Width of the area given, device px.
        width: u32,
        /// Height of the area given, device px.
        height: u32,
        /// Minimum width at this style's scale, device px.
        min_width: u32,
        /// Minimum height at this style's scale, device px.
        min_height: u32,
    },
    /// A style field out of range (scale or font size not positive and finite).
    #[error("invalid style: {0}")]
    InvalidStyle(String),
    /// Encoding the heat-map raster as PNG failed (SVG export only).
    #[error("PNG encoding failed: {0}")]
    Encode(String),
}

impl<E: std::error::Error + Send + Sync> From<DrawingAreaErrorKind<E>> for PlotError {
    fn from(e: DrawingAreaErrorKind<E>) -> Self {
        PlotError::Backend(e.to_string())
    }
}
