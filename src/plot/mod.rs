//! Charts shared by the browser page and the `study` report.
//!
//! Every chart is a function generic over plotters' [`DrawingBackend`]:
//!
//! ```text
//! fn draw_xxx<DB: DrawingBackend>(area: &DrawingArea<DB, Shift>, data: &XxxData, style: &Style)
//!     -> Result<XxxLayout, PlotError>
//! ```
//!
//! so the same code renders to SVG natively (tests, the CLI report; see [`svg`]) and to an
//! HTML canvas in the page (plotters-canvas' `CanvasBackend`, wired up in `src/web.rs`).
//! The data types are plain numbers and labels — no physics types — so that the physics
//! modules and the plots can evolve independently. Each data type has a `to_csv()` (the
//! page's "CSV of the data behind it") and a `hover()` that maps a pixel position back to
//! the nearest datum using the layout returned by the draw function.
//!
//! Pixel sizes: the drawing area is in device pixels (a canvas of CSS size × devicePixelRatio);
//! [`Style::scale`] multiplies every font size, line width, marker size and margin, so the
//! page passes `scale = devicePixelRatio` and the chart looks the same, only sharper. Layouts
//! and hover positions are in the same device pixels (multiply CSS mouse offsets by the
//! ratio). See docs/plots.md.
//!
//! Text: in wasm plotters measures text through the DOM (main thread only); natively it
//! uses DejaVu Sans, embedded in the native build only and registered on first use.
//!
//! [`DrawingBackend`]: plotters::prelude::DrawingBackend

mod axes;
pub mod bars;
pub mod campbell;
pub mod colormap;
mod fonts;
pub mod heatmap;
pub mod lines;
pub mod modes;
pub mod orbit;
pub mod rotor;
pub mod svg;

pub use axes::{AxisMap, ChartLayout, PixelRect};
pub use bars::{
    draw_participation, BarHit, BarSeries, ParticipationData, ParticipationLayout,
    ParticipationMeasure,
};
pub use campbell::{draw_campbell, CampbellBranch, CampbellData, CriticalSpeed, Whirl};
pub use colormap::{viridis, RgbaImage};
pub use heatmap::{
    draw_film_thickness, draw_pressure_map, FieldMarker, FieldPaint, FilmStation,
    FilmThicknessData, PressureMapData,
};
pub use lines::{draw_line_chart, LineChartData, PointMarker, Series, SeriesKind};
pub use modes::{
    draw_mode_shapes, ModeBranch, ModeShapeCurve, ModeShapeData, ModeShapeLayout, ShaftMark,
};
pub use orbit::{
    cascade_chart, draw_orbits, spectrum_chart, time_trace_chart, OrbitData, OrbitPanel,
};
pub use rotor::{
    draw_rotor_sketch, DiskSketch, JournalSketch, RotorSketchData, RotorSketchLayout, SketchPlanes,
    SupportSketch,
};

use plotters::drawing::DrawingAreaErrorKind;
use serde::{Deserialize, Serialize};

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

/// Appearance shared by all charts.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Style {
    /// Device pixels per CSS pixel (the page passes `devicePixelRatio`; 1 for SVG). Font
    /// sizes, line widths, marker sizes and margins are multiplied by it.
    pub scale: f64,
    /// Base font size in CSS px (tick labels, legend); titles are 1.2× this.
    pub font_size: f64,
    /// CSS font family. Natively this family name is bound to the embedded DejaVu Sans.
    pub font_family: String,
}

impl Default for Style {
    fn default() -> Self {
        Style {
            scale: 1.0,
            font_size: 13.0,
            font_family: "sans-serif".to_string(),
        }
    }
}

impl Style {
    /// The default style at a device-pixel ratio (`window.devicePixelRatio` in the page).
    pub fn with_scale(scale: f64) -> Self {
        Style {
            scale,
            ..Style::default()
        }
    }

    pub(crate) fn validate(&self) -> Result<(), PlotError> {
        if !(self.scale.is_finite() && self.scale > 0.0 && self.scale <= 16.0) {
            return Err(PlotError::InvalidStyle(format!(
                "scale must be in (0, 16], got {}",
                self.scale
            )));
        }
        if !(self.font_size.is_finite() && self.font_size >= 4.0 && self.font_size <= 72.0) {
            return Err(PlotError::InvalidStyle(format!(
                "font_size must be in [4, 72] CSS px, got {}",
                self.font_size
            )));
        }
        if self.font_family.trim().is_empty() {
            return Err(PlotError::InvalidStyle("font_family is empty".to_string()));
        }
        Ok(())
    }

    /// A length in CSS px converted to device px.
    pub(crate) fn px(&self, css: f64) -> f64 {
        css * self.scale
    }

    /// A length in CSS px converted to whole device px (at least 1).
    pub(crate) fn pxi(&self, css: f64) -> i32 {
        (css * self.scale).round().max(1.0) as i32
    }

    /// A line width in CSS px converted to a whole stroke width in device px (at least 1).
    pub(crate) fn stroke(&self, css: f64) -> u32 {
        (css * self.scale).round().max(1.0) as u32
    }
}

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

/// The shape check of every chart's `validate()`: `Err(PlotError::Shape)` naming the array
/// (`what` is only built on error) unless it has `expected` values.
pub(crate) fn check_len(
    what: impl FnOnce() -> String,
    got: usize,
    expected: usize,
) -> Result<(), PlotError> {
    if got == expected {
        Ok(())
    } else {
        Err(PlotError::Shape {
            what: what(),
            got,
            expected,
        })
    }
}

/// A grid axis must be finite and strictly increasing (`name` is the field's name).
pub(crate) fn check_increasing(name: &str, nodes: &[f64]) -> Result<(), PlotError> {
    if nodes.iter().any(|v| !v.is_finite()) || nodes.windows(2).any(|w| w[1] <= w[0]) {
        return Err(PlotError::InvalidData(format!(
            "{name} must be finite and strictly increasing"
        )));
    }
    Ok(())
}

/// Quotes a CSV field when needed (RFC 4180).
pub(crate) fn csv_field(s: &str) -> String {
    if s.contains([',', '"', '\n', '\r']) {
        format!("\"{}\"", s.replace('"', "\"\""))
    } else {
        s.to_string()
    }
}

/// A number as a CSV field: shortest round-trip form, empty for NaN/∞.
pub(crate) fn csv_num(v: f64) -> String {
    if v.is_finite() {
        format!("{v}")
    } else {
        String::new()
    }
}

/// One CSV line from fields already escaped.
pub(crate) fn csv_line(out: &mut String, fields: &[String]) {
    out.push_str(&fields.join(","));
    out.push('\n');
}
