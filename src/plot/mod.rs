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
mod check;
pub mod colormap;
mod csv;
mod error;
mod fonts;
pub mod heatmap;
mod hover;
pub mod lines;
pub mod modes;
pub mod orbit;
pub mod rotor;
mod style;
pub mod svg;

pub use axes::{AxisMap, ChartLayout, PixelRect};
pub use bars::{
    draw_participation, BarHit, BarSeries, ParticipationData, ParticipationLayout,
    ParticipationMeasure,
};
pub use campbell::{draw_campbell, CampbellBranch, CampbellData, CriticalSpeed, Whirl};
pub use colormap::{viridis, RgbaImage};
pub use error::PlotError;
pub use heatmap::{
    draw_film_thickness, draw_pressure_map, FieldMarker, FieldPaint, FilmStation,
    FilmThicknessData, PressureMapData,
};
pub use hover::HoverHit;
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
pub use style::Style;
