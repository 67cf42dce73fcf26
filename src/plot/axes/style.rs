//! Colours, marker glyphs, text (the [`Pen`], which sizes fonts for the backend) and
//! polylines — the drawing primitives every chart shares.

use super::super::{fonts, PlotError, Style};
use plotters::element::DashedPathElement;
use plotters::prelude::*;
use plotters::style::text_anchor::{HPos, Pos, VPos};

/// Okabe–Ito colour-blind-safe categorical palette (yellow left out: unreadable on white).
pub(crate) const PALETTE: [RGBColor; 7] = [
    RGBColor(0, 114, 178),   // blue
    RGBColor(213, 94, 0),    // vermillion
    RGBColor(0, 158, 115),   // bluish green
    RGBColor(204, 121, 167), // reddish purple
    RGBColor(230, 159, 0),   // orange
    RGBColor(86, 180, 233),  // sky blue
    RGBColor(0, 0, 0),       // black
];

pub(crate) fn palette(i: usize) -> RGBColor {
    PALETTE[i % PALETTE.len()]
}

pub(crate) const INK: RGBColor = RGBColor(34, 34, 34);
pub(crate) const GRID: RGBColor = RGBColor(225, 225, 225);
pub(crate) const MUTED: RGBColor = RGBColor(120, 120, 120);
pub(crate) const WHITE_RGB: RGBColor = RGBColor(255, 255, 255);

/// Marker shapes.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(crate) enum Shape {
    Circle,
    Square,
    Triangle,
    Diamond,
    Cross,
}

// ---------------------------------------------------------------------------------------
// Text

/// Converts CSS px to plotters' font size for this backend: plotters' SVG backend writes
/// `font-size = size / 1.24` while the canvas backend uses `size` px, so SVG needs 1.24×.
fn backend_font_factor<DB: DrawingBackend>() -> f64 {
    if std::any::type_name::<DB>().contains("SVGBackend") {
        1.24
    } else {
        1.0
    }
}

/// Helper bound to one backend type and style.
pub(crate) struct Pen<'s> {
    pub style: &'s Style,
    factor: f64,
}

impl<'s> Pen<'s> {
    pub fn new<DB: DrawingBackend>(style: &'s Style) -> Result<Self, PlotError> {
        style.validate()?;
        fonts::ensure(&style.font_family);
        Ok(Pen {
            style,
            factor: backend_font_factor::<DB>(),
        })
    }

    /// A text style at `rel` × the base font size.
    pub fn text(&self, rel: f64, color: RGBColor) -> TextStyle<'s> {
        let size = self.style.font_size * rel * self.style.scale * self.factor;
        let mut ts = TextStyle::from((self.style.font_family.as_str(), size).into_font());
        ts.color = color.to_backend_color();
        ts
    }

    /// The base font size in device px.
    pub fn font_px(&self, rel: f64) -> f64 {
        self.style.font_size * rel * self.style.scale
    }

    pub fn measure<DB: DrawingBackend>(
        &self,
        area: &DrawingArea<DB, plotters::coord::Shift>,
        text: &str,
        rel: f64,
    ) -> Result<(u32, u32), PlotError> {
        if text.is_empty() {
            return Ok((0, 0));
        }
        let ts = self.text(rel, INK);
        area.estimate_text_size(text, &ts).map_err(PlotError::from)
    }

    /// Draws text at an absolute pixel with an anchor.
    #[allow(clippy::too_many_arguments)]
    pub fn draw_text<DB: DrawingBackend>(
        &self,
        screen: &DrawingArea<DB, plotters::coord::Shift>,
        text: &str,
        (x, y): (i32, i32),
        rel: f64,
        color: RGBColor,
        h: HPos,
        v: VPos,
    ) -> Result<(), PlotError> {
        if text.is_empty() {
            return Ok(());
        }
        let ts = self.text(rel, color).pos(Pos::new(h, v));
        screen.draw_text(text, &ts, (x, y))?;
        Ok(())
    }
}

/// Draws a marker centred at an absolute pixel.
pub(crate) fn draw_marker<DB: DrawingBackend>(
    screen: &DrawingArea<DB, plotters::coord::Shift>,
    (x, y): (i32, i32),
    shape: Shape,
    radius: i32,
    fill: RGBColor,
    edge: RGBColor,
    stroke: u32,
) -> Result<(), PlotError> {
    let r = radius.max(1);
    let fill_style = ShapeStyle {
        color: fill.to_rgba(),
        filled: true,
        stroke_width: 0,
    };
    let edge_style = ShapeStyle {
        color: edge.to_rgba(),
        filled: false,
        stroke_width: stroke,
    };
    match shape {
        Shape::Circle => {
            screen.draw(&Circle::new((x, y), r, fill_style))?;
            screen.draw(&Circle::new((x, y), r, edge_style))?;
        }
        Shape::Square => {
            screen.draw(&Rectangle::new(
                [(x - r, y - r), (x + r, y + r)],
                fill_style,
            ))?;
            screen.draw(&Rectangle::new(
                [(x - r, y - r), (x + r, y + r)],
                edge_style,
            ))?;
        }
        Shape::Triangle | Shape::Diamond => {
            let pts = if shape == Shape::Triangle {
                let h = (r as f64 * 1.2) as i32;
                vec![(x, y - h), (x + h, y + h * 3 / 4), (x - h, y + h * 3 / 4)]
            } else {
                let h = (r as f64 * 1.3) as i32;
                vec![(x, y - h), (x + h, y), (x, y + h), (x - h, y)]
            };
            screen.draw(&Polygon::new(pts.clone(), fill_style))?;
            let mut closed = pts.clone();
            closed.push(pts[0]);
            screen.draw(&PathElement::new(closed, edge_style))?;
        }
        Shape::Cross => {
            let s = ShapeStyle {
                color: edge.to_rgba(),
                filled: false,
                stroke_width: stroke.max(2),
            };
            screen.draw(&PathElement::new(vec![(x - r, y - r), (x + r, y + r)], s))?;
            screen.draw(&PathElement::new(vec![(x - r, y + r), (x + r, y - r)], s))?;
        }
    }
    Ok(())
}

/// Draws a polyline (absolute pixels), solid or dashed.
pub(crate) fn draw_polyline<DB: DrawingBackend>(
    screen: &DrawingArea<DB, plotters::coord::Shift>,
    pts: Vec<(i32, i32)>,
    color: RGBColor,
    stroke: u32,
    dash: Option<(i32, i32)>,
) -> Result<(), PlotError> {
    if pts.len() < 2 {
        return Ok(());
    }
    let s = ShapeStyle {
        color: color.to_rgba(),
        filled: false,
        stroke_width: stroke,
    };
    match dash {
        None => screen.draw(&PathElement::new(pts, s))?,
        Some((on, off)) => screen.draw(&DashedPathElement::new(pts, on, off, s))?,
    }
    Ok(())
}
