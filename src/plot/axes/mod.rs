//! Shared chart machinery, one concern per file:
//!
//! * [`layout`] — pixel ↔ data mapping ([`ChartLayout`]) and nearest-datum search for hover;
//! * [`ticks`] — axis ranges, tick steps and labels, the plotters coordinate type;
//! * [`style`] — colours, markers, text ([`style::Pen`]) and polylines;
//! * [`legend`] — the header: background, title, wrapped legend rows, "no data";
//! * [`frame`] — a plotters chart whose mesh matches our mapping, and its size checks.

mod frame;
mod layout;
mod legend;
mod style;
mod ticks;

pub(crate) use frame::{check_size, draw_mesh, frame, FrameOpts};
pub(crate) use layout::{nearest, pixel_runs};
pub use layout::{AxisMap, ChartLayout, PixelRect};
pub(crate) use legend::{header, no_data, Glyph, LegendItem};
pub(crate) use style::{draw_marker, draw_polyline, palette, Pen, Shape, INK, MUTED, WHITE_RGB};
pub(crate) use ticks::{format_sig, nice_step, AutoRange, AxisSpec};
