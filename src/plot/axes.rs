//! Shared chart machinery: pixel ↔ data mapping, ticks and their labels, the title and
//! legend header, markers, and building a plotters chart whose mesh matches our mapping.

use super::{fonts, PlotError, Style};
use plotters::coord::ranged1d::{DefaultFormatting, KeyPointHint, Ranged};
use plotters::element::DashedPathElement;
use plotters::prelude::*;
use plotters::style::text_anchor::{HPos, Pos, VPos};
use serde::{Deserialize, Serialize};

/// A rectangle of device pixels; `x1` and `y1` are exclusive.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
pub struct PixelRect {
    /// Left edge, px.
    pub x0: i32,
    /// Top edge, px.
    pub y0: i32,
    /// Right edge (exclusive), px.
    pub x1: i32,
    /// Bottom edge (exclusive), px.
    pub y1: i32,
}

impl PixelRect {
    /// Width in px.
    pub fn width(&self) -> u32 {
        (self.x1 - self.x0).max(0) as u32
    }
    /// Height in px.
    pub fn height(&self) -> u32 {
        (self.y1 - self.y0).max(0) as u32
    }
    /// Whether a (fractional) pixel position lies inside.
    pub fn contains(&self, px: f64, py: f64) -> bool {
        px >= self.x0 as f64 && px < self.x1 as f64 && py >= self.y0 as f64 && py < self.y1 as f64
    }
}

/// One axis' mapping between data values and device pixels. `lo` maps to pixel `p0` and
/// `hi` to `p1` (for a vertical axis `p0` is the bottom row); on a log axis the mapping is
/// linear in log10 of the value. `lo > hi` is allowed (reversed axis).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct AxisMap {
    /// Data value at `p0`.
    pub lo: f64,
    /// Data value at `p1`.
    pub hi: f64,
    /// Logarithmic (base 10) axis.
    pub log: bool,
    /// Pixel of `lo`.
    pub p0: i32,
    /// Pixel of `hi`.
    pub p1: i32,
}

impl AxisMap {
    fn t(&self, v: f64) -> f64 {
        if self.log {
            v.log10()
        } else {
            v
        }
    }

    fn frac(&self, v: f64) -> Option<f64> {
        let (a, b, c) = (self.t(self.lo), self.t(self.hi), self.t(v));
        if !(c.is_finite() && a.is_finite() && b.is_finite()) || a == b {
            return None;
        }
        Some((c - a) / (b - a))
    }

    /// The (fractional) pixel of a data value; `None` for non-finite values or, on a log
    /// axis, values ≤ 0.
    pub fn to_pixel(&self, v: f64) -> Option<f64> {
        self.frac(v)
            .map(|f| self.p0 as f64 + f * (self.p1 - self.p0) as f64)
    }

    /// The whole pixel plotters draws a value at (the same rounding as plotters' mesh).
    pub(crate) fn px_i32(&self, v: f64) -> Option<i32> {
        let f = self.frac(v)?;
        let p = self.p0 as f64 + ((self.p1 - self.p0) as f64 * f + 1e-3).floor();
        if p.abs() > 1e7 {
            return None;
        }
        Some(p as i32)
    }

    /// The data value at a (fractional) pixel.
    pub fn to_value(&self, p: f64) -> Option<f64> {
        if self.p1 == self.p0 || !p.is_finite() {
            return None;
        }
        let f = (p - self.p0 as f64) / (self.p1 - self.p0) as f64;
        let (a, b) = (self.t(self.lo), self.t(self.hi));
        let tv = a + f * (b - a);
        Some(if self.log { 10f64.powf(tv) } else { tv })
    }

    /// Data units per pixel at a value (for tolerances and hover radii).
    pub fn units_per_pixel(&self, v: f64) -> Option<f64> {
        let p = self.to_pixel(v)?;
        Some((self.to_value(p + 0.5)? - self.to_value(p - 0.5)?).abs())
    }
}

/// Where a chart's plotting area is and how it maps data to device pixels; returned by the
/// draw functions and used by the `hover()` functions.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct ChartLayout {
    /// The plotting area (inside the axes), device px.
    pub plot: PixelRect,
    /// Horizontal axis.
    pub x: AxisMap,
    /// Vertical axis.
    pub y: AxisMap,
}

impl ChartLayout {
    /// Data → device pixel (fractional); `None` for values that cannot be placed.
    pub fn to_pixel(&self, x: f64, y: f64) -> Option<(f64, f64)> {
        Some((self.x.to_pixel(x)?, self.y.to_pixel(y)?))
    }

    /// Device pixel → data; `None` outside the plotting area.
    pub fn to_data(&self, px: f64, py: f64) -> Option<(f64, f64)> {
        if !self.plot.contains(px, py) {
            return None;
        }
        Some((self.x.to_value(px)?, self.y.to_value(py)?))
    }

    /// Data → the whole pixel plotters draws it at.
    pub(crate) fn px(&self, x: f64, y: f64) -> Option<(i32, i32)> {
        Some((self.x.px_i32(x)?, self.y.px_i32(y)?))
    }
}

/// One plotters axis: linear in the (possibly log10-transformed) value from `lo` to `hi`
/// (either order), with the tick positions we choose. The mapping is plotters' own
/// (`RangedCoordf64`), which [`AxisMap::px_i32`] reproduces.
#[derive(Debug, Clone)]
pub(crate) struct TickedAxis {
    lo: f64,
    hi: f64,
    ticks: Vec<f64>,
}

impl Ranged for TickedAxis {
    type FormatOption = DefaultFormatting;
    type ValueType = f64;

    fn map(&self, v: &f64, limit: (i32, i32)) -> i32 {
        let f = (v - self.lo) / (self.hi - self.lo);
        let len = limit.1 - limit.0;
        if !f.is_finite() || len == 0 {
            return limit.0;
        }
        limit.0 + (len as f64 * f + 1e-3).floor().clamp(-1e7, 1e7) as i32
    }

    fn key_points<H: KeyPointHint>(&self, hint: H) -> Vec<f64> {
        if hint.weight().allow_light_points() {
            vec![]
        } else {
            self.ticks.clone()
        }
    }

    fn range(&self) -> std::ops::Range<f64> {
        self.lo..self.hi
    }
}

/// The coordinate type of every chart.
pub(crate) type Coord = Cartesian2d<TickedAxis, TickedAxis>;

/// One axis as we want it drawn: range, scale, ticks and their labels, description.
#[derive(Debug, Clone)]
pub(crate) struct AxisSpec {
    pub lo: f64,
    pub hi: f64,
    pub log: bool,
    pub ticks: Vec<f64>,
    pub labels: Vec<String>,
    pub desc: String,
}

/// How to choose an automatic axis range.
#[derive(Debug, Clone, Copy)]
pub(crate) struct AutoRange {
    pub include_zero: bool,
    pub log: bool,
    /// Fraction of the span added on both sides before rounding to ticks.
    pub pad: f64,
    /// Extend the range to the enclosing ticks.
    pub snap: bool,
    /// Draw the axis from high to low.
    pub reversed: bool,
    /// Target number of ticks.
    pub ticks: usize,
}

impl Default for AutoRange {
    fn default() -> Self {
        AutoRange {
            include_zero: false,
            log: false,
            pad: 0.04,
            snap: true,
            reversed: false,
            ticks: 6,
        }
    }
}

impl AxisSpec {
    /// An axis spanning the finite values given (positive ones on a log axis).
    pub fn auto<I: IntoIterator<Item = f64>>(
        values: I,
        desc: &str,
        opts: AutoRange,
    ) -> Result<AxisSpec, PlotError> {
        let mut lo = f64::INFINITY;
        let mut hi = f64::NEG_INFINITY;
        for v in values {
            if v.is_finite() && (!opts.log || v > 0.0) {
                lo = lo.min(v);
                hi = hi.max(v);
            }
        }
        if lo > hi {
            return Err(PlotError::NoData(format!(
                "no finite values for axis '{desc}'"
            )));
        }
        if opts.log {
            Ok(Self::log_axis(lo, hi, desc, opts))
        } else {
            if opts.include_zero {
                lo = lo.min(0.0);
                hi = hi.max(0.0);
            }
            Ok(Self::linear(lo, hi, desc, opts))
        }
    }

    /// A linear axis over `[lo, hi]` (ordered), padded and snapped as `opts` says.
    pub fn linear(lo: f64, hi: f64, desc: &str, opts: AutoRange) -> AxisSpec {
        let (mut lo, mut hi) = widen_degenerate(lo, hi);
        let span = hi - lo;
        let pad = span * opts.pad;
        if !(opts.include_zero && lo == 0.0) {
            lo -= pad;
        }
        if !(opts.include_zero && hi == 0.0) {
            hi += pad;
        }
        let step = nice_step(hi - lo, opts.ticks.max(2));
        if opts.snap {
            lo = (lo / step + 1e-9).floor() * step;
            hi = (hi / step - 1e-9).ceil() * step;
        }
        let ticks = ticks_in(lo, hi, step);
        let labels = format_ticks(&ticks, step);
        let (lo, hi) = if opts.reversed { (hi, lo) } else { (lo, hi) };
        AxisSpec {
            lo,
            hi,
            log: false,
            ticks,
            labels,
            desc: desc.to_string(),
        }
    }

    /// A linear axis with a fixed range and tick step (e.g. θ from 0 to 360° every 90°).
    pub fn fixed(lo: f64, hi: f64, step: f64, desc: &str) -> AxisSpec {
        let ticks = ticks_in(lo.min(hi), lo.max(hi), step);
        let labels = format_ticks(&ticks, step);
        AxisSpec {
            lo,
            hi,
            log: false,
            ticks,
            labels,
            desc: desc.to_string(),
        }
    }

    fn log_axis(lo: f64, hi: f64, desc: &str, opts: AutoRange) -> AxisSpec {
        let (mut a, mut b) = (lo.log10(), hi.log10());
        if b - a < 1e-9 {
            a -= 0.5;
            b += 0.5;
        }
        let span = b - a;
        a -= span * opts.pad.max(0.03);
        b += span * opts.pad.max(0.03);
        // Snap to whole decades only when that costs little (a short range) or nothing
        // else would give two ticks.
        if opts.snap && (span < 1.0 || b.floor() - a.ceil() < 1.0) {
            a = a.floor();
            b = b.ceil();
        }
        let decades: Vec<i32> = ((a.ceil() as i32)..=(b.floor() as i32)).collect();
        let mut ticks = Vec::new();
        let mults: &[f64] = if decades.len() <= 2 {
            &[1.0, 2.0, 5.0]
        } else {
            &[1.0]
        };
        for k in (a.floor() as i32)..=(b.ceil() as i32) {
            for m in mults {
                let v = m * 10f64.powi(k);
                let lv = v.log10();
                if lv >= a - 1e-9 && lv <= b + 1e-9 {
                    ticks.push(v);
                }
            }
        }
        let labels = ticks.iter().map(|&v| format_log_tick(v)).collect();
        let (lo, hi) = (10f64.powf(a), 10f64.powf(b));
        let (lo, hi) = if opts.reversed { (hi, lo) } else { (lo, hi) };
        AxisSpec {
            lo,
            hi,
            log: true,
            ticks,
            labels,
            desc: desc.to_string(),
        }
    }

    /// The value as plotters sees it (log10 on a log axis).
    pub fn t(&self, v: f64) -> f64 {
        if self.log {
            v.log10()
        } else {
            v
        }
    }

    fn coord(&self) -> TickedAxis {
        TickedAxis {
            lo: self.t(self.lo),
            hi: self.t(self.hi),
            ticks: self.ticks.iter().map(|&v| self.t(v)).collect(),
        }
    }

    /// The label of a tick given in plotters' (transformed) value.
    fn label_of(&self, tv: f64) -> String {
        self.ticks
            .iter()
            .zip(&self.labels)
            .find(|(v, _)| (self.t(**v) - tv).abs() <= 1e-9 * (1.0 + tv.abs()))
            .map(|(_, l)| l.clone())
            .unwrap_or_default()
    }
}

fn widen_degenerate(lo: f64, hi: f64) -> (f64, f64) {
    if hi > lo {
        return (lo, hi);
    }
    let d = if lo == 0.0 { 1.0 } else { lo.abs() * 0.1 };
    (lo - d, hi + d)
}

/// A tick step of 1, 2 or 5 × 10^k giving about `n` intervals over `span`.
pub(crate) fn nice_step(span: f64, n: usize) -> f64 {
    let raw = (span / n as f64).abs();
    if !(raw.is_finite() && raw > 0.0) {
        return 1.0;
    }
    let mag = 10f64.powf(raw.log10().floor());
    let norm = raw / mag;
    let m = if norm <= 1.0 {
        1.0
    } else if norm <= 2.0 {
        2.0
    } else if norm <= 5.0 {
        5.0
    } else {
        10.0
    };
    m * mag
}

fn ticks_in(lo: f64, hi: f64, step: f64) -> Vec<f64> {
    let mut out = Vec::new();
    if !(step > 0.0 && lo.is_finite() && hi.is_finite()) {
        return out;
    }
    let first = (lo / step - 1e-9).ceil() as i64;
    let last = (hi / step + 1e-9).floor() as i64;
    if last - first > 200 {
        return out;
    }
    for k in first..=last {
        let v = k as f64 * step;
        out.push(if v.abs() < step * 1e-9 { 0.0 } else { v });
    }
    out
}

/// Tick labels with just enough decimals for the step; scientific for very large or small.
pub(crate) fn format_ticks(ticks: &[f64], step: f64) -> Vec<String> {
    let maxabs = ticks.iter().fold(0.0f64, |m, v| m.max(v.abs()));
    let step_exp = step.abs().log10().floor() as i32;
    ticks
        .iter()
        .map(|&v| {
            if v == 0.0 {
                return "0".to_string();
            }
            if !(1e-3..1e5).contains(&maxabs) {
                let e = v.abs().log10().floor() as i32;
                let dec = (e - step_exp).max(0) as usize;
                let m = v / 10f64.powi(e);
                clean_neg_zero(format!("{m:.dec$}e{e}"))
            } else {
                let dec = (-step_exp).max(0) as usize;
                clean_neg_zero(format!("{v:.dec$}"))
            }
        })
        .collect()
}

fn clean_neg_zero(s: String) -> String {
    if s.starts_with('-') && s[1..].chars().all(|c| c == '0' || c == '.') {
        s[1..].to_string()
    } else {
        s
    }
}

/// A log-axis tick m·10^e (m ∈ {1, 2, 5}): plain for 1e-3 ≤ v < 1e5, else `"2e6"`.
fn format_log_tick(v: f64) -> String {
    let e = (v.log10() + 1e-9).floor() as i32;
    let m = (v / 10f64.powi(e)).round() as i64;
    if (-3..5).contains(&e) {
        let dec = (-e).max(0) as usize;
        format!("{v:.dec$}")
    } else {
        format!("{m}e{e}")
    }
}

/// A value with `sig` significant digits, scientific outside [1e-3, 1e6).
pub fn format_sig(v: f64, sig: usize) -> String {
    if !v.is_finite() {
        return "n/a".to_string();
    }
    if v == 0.0 {
        return "0".to_string();
    }
    let sig = sig.max(1);
    let e = v.abs().log10().floor() as i32;
    if !(-3..6).contains(&e) {
        let s = format!("{:.*e}", sig - 1, v);
        return s;
    }
    let dec = (sig as i32 - 1 - e).max(0) as usize;
    clean_neg_zero(format!("{v:.dec$}"))
}

// ---------------------------------------------------------------------------------------
// Colours and glyphs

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

/// Marker shapes.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(crate) enum Shape {
    Circle,
    Square,
    Triangle,
    Diamond,
    Cross,
}

/// What a legend entry shows before its label.
#[derive(Debug, Clone, Copy)]
pub(crate) enum Glyph {
    Line {
        color: RGBColor,
        dashed: bool,
    },
    LineMarker {
        color: RGBColor,
        shape: Shape,
    },
    Marker {
        shape: Shape,
        fill: RGBColor,
        edge: RGBColor,
    },
    Swatch(RGBColor),
}

#[derive(Debug, Clone)]
pub(crate) struct LegendItem {
    pub label: String,
    pub glyph: Glyph,
}

impl LegendItem {
    pub fn new(label: impl Into<String>, glyph: Glyph) -> Self {
        LegendItem {
            label: label.into(),
            glyph,
        }
    }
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

// ---------------------------------------------------------------------------------------
// Header (background, title, legend) and chart frames

pub(crate) struct Header<DB: DrawingBackend> {
    /// Absolute-coordinate view of the whole area.
    pub screen: DrawingArea<DB, plotters::coord::Shift>,
    /// What is left below the title and legend.
    pub body: DrawingArea<DB, plotters::coord::Shift>,
}

/// Minimum sizes every chart needs, in CSS px.
pub(crate) fn check_size<DB: DrawingBackend>(
    area: &DrawingArea<DB, plotters::coord::Shift>,
    style: &Style,
    min_w_css: f64,
    min_h_css: f64,
) -> Result<(), PlotError> {
    let (w, h) = area.dim_in_pixel();
    let (mw, mh) = (
        style.px(min_w_css).ceil() as u32,
        style.px(min_h_css).ceil() as u32,
    );
    if w < mw || h < mh {
        return Err(PlotError::AreaTooSmall {
            width: w,
            height: h,
            min_width: mw,
            min_height: mh,
        });
    }
    Ok(())
}

/// Fills the background (unless `fill` is false), draws the title and the legend rows and
/// returns the body area below them.
pub(crate) fn header<DB: DrawingBackend>(
    area: &DrawingArea<DB, plotters::coord::Shift>,
    pen: &Pen,
    title: &str,
    legend: &[LegendItem],
    fill: bool,
) -> Result<Header<DB>, PlotError> {
    let screen = area.use_screen_coord();
    if fill {
        area.fill(&WHITE)?;
    }
    let (w, _) = area.dim_in_pixel();
    let (ax, ay) = area.get_base_pixel();
    let s = pen.style;
    let mut y = ay + s.pxi(6.0);
    if !title.is_empty() {
        pen.draw_text(
            &screen,
            title,
            (ax + w as i32 / 2, y),
            1.2,
            INK,
            HPos::Center,
            VPos::Top,
        )?;
        y += pen.font_px(1.2).ceil() as i32 + s.pxi(6.0);
    }
    if !legend.is_empty() {
        let rows = legend_rows(area, pen, legend, w as i32 - s.pxi(16.0))?;
        let row_h = (pen.font_px(1.0) * 1.5).ceil() as i32;
        for row in rows {
            let total: i32 =
                row.iter().map(|(_, w)| *w).sum::<i32>() + s.pxi(14.0) * (row.len() as i32 - 1);
            let mut x = ax + (w as i32 - total) / 2;
            let cy = y + row_h / 2;
            for (item, iw) in row {
                draw_legend_item(&screen, pen, item, (x, cy))?;
                x += iw + s.pxi(14.0);
            }
            y += row_h;
        }
        y += s.pxi(2.0);
    }
    let used = (y - ay).max(0) as u32;
    let (_, body) = area.split_vertically(used);
    Ok(Header { screen, body })
}

fn glyph_width(style: &Style) -> i32 {
    style.pxi(22.0)
}

fn legend_rows<'l, DB: DrawingBackend>(
    area: &DrawingArea<DB, plotters::coord::Shift>,
    pen: &Pen,
    legend: &'l [LegendItem],
    max_w: i32,
) -> Result<Vec<Vec<(&'l LegendItem, i32)>>, PlotError> {
    let s = pen.style;
    let gap = s.pxi(14.0);
    let mut rows: Vec<Vec<(&LegendItem, i32)>> = vec![vec![]];
    let mut cur = 0;
    for item in legend {
        let (tw, _) = pen.measure(area, &item.label, 1.0)?;
        let iw = glyph_width(s) + s.pxi(5.0) + tw as i32;
        let row = rows.last_mut().expect("non-empty");
        if !row.is_empty() && cur + gap + iw > max_w {
            rows.push(vec![(item, iw)]);
            cur = iw;
        } else {
            if !row.is_empty() {
                cur += gap;
            }
            cur += iw;
            row.push((item, iw));
        }
    }
    Ok(rows)
}

fn draw_legend_item<DB: DrawingBackend>(
    screen: &DrawingArea<DB, plotters::coord::Shift>,
    pen: &Pen,
    item: &LegendItem,
    (x, cy): (i32, i32),
) -> Result<(), PlotError> {
    let s = pen.style;
    let gw = glyph_width(s);
    let lw = s.stroke(2.0);
    match item.glyph {
        Glyph::Line { color, dashed } => {
            let dash = dashed.then(|| (s.pxi(5.0), s.pxi(3.0)));
            draw_polyline(screen, vec![(x, cy), (x + gw, cy)], color, lw, dash)?;
        }
        Glyph::LineMarker { color, shape } => {
            draw_polyline(screen, vec![(x, cy), (x + gw, cy)], color, lw, None)?;
            draw_marker(screen, (x + gw / 2, cy), shape, s.pxi(3.5), color, color, 1)?;
        }
        Glyph::Marker { shape, fill, edge } => {
            draw_marker(
                screen,
                (x + gw / 2, cy),
                shape,
                s.pxi(5.0),
                fill,
                edge,
                s.stroke(1.2),
            )?;
        }
        Glyph::Swatch(color) => {
            let h = s.pxi(5.0);
            screen.draw(&Rectangle::new(
                [(x + s.pxi(3.0), cy - h), (x + gw - s.pxi(3.0), cy + h)],
                color.filled(),
            ))?;
        }
    }
    pen.draw_text(
        screen,
        &item.label,
        (x + gw + s.pxi(5.0), cy),
        1.0,
        INK,
        HPos::Left,
        VPos::Center,
    )
}

/// Draws the "no data" note in the middle of the body and returns the error to report.
pub(crate) fn no_data<DB: DrawingBackend>(
    header: &Header<DB>,
    pen: &Pen,
    why: String,
) -> PlotError {
    let (w, h) = header.body.dim_in_pixel();
    let (x0, y0) = header.body.get_base_pixel();
    let _ = pen.draw_text(
        &header.screen,
        "no data",
        (x0 + w as i32 / 2, y0 + h as i32 / 2),
        1.0,
        MUTED,
        HPos::Center,
        VPos::Center,
    );
    PlotError::NoData(why)
}

/// Options for one chart frame.
#[derive(Debug, Clone, Copy)]
pub(crate) struct FrameOpts {
    pub grid: bool,
    /// Extra space at the right of the plotting area, CSS px.
    pub right: f64,
    /// Extra space at the top of the plotting area, CSS px.
    pub top: f64,
    /// Draw the x tick labels and description.
    pub x_labels: bool,
}

impl Default for FrameOpts {
    fn default() -> Self {
        FrameOpts {
            grid: true,
            right: 14.0,
            top: 6.0,
            x_labels: true,
        }
    }
}

/// A plotters chart whose plotting area and mapping match the returned [`ChartLayout`].
pub(crate) struct Frame<'a, DB: DrawingBackend> {
    pub chart: ChartContext<'a, DB, Coord>,
    pub layout: ChartLayout,
}

/// Builds a chart in `area` for the two axes (nothing is drawn yet; call [`draw_mesh`]).
pub(crate) fn frame<'a, DB: DrawingBackend>(
    area: &'a DrawingArea<DB, plotters::coord::Shift>,
    pen: &Pen,
    x: &AxisSpec,
    y: &AxisSpec,
    opts: FrameOpts,
) -> Result<Frame<'a, DB>, PlotError> {
    let s = pen.style;
    let tick = s.pxi(4.0);
    let font_h = pen.font_px(1.0).ceil() as i32;
    let mut max_lw = 0;
    for l in &y.labels {
        max_lw = max_lw.max(pen.measure(area, l, 1.0)?.0 as i32);
    }
    let y_desc_h = if y.desc.is_empty() {
        0
    } else {
        font_h + s.pxi(6.0)
    };
    let y_area = 2 * tick + max_lw + s.pxi(4.0) + y_desc_h;
    let x_area = if opts.x_labels {
        2 * tick
            + font_h
            + s.pxi(4.0)
            + if x.desc.is_empty() {
                0
            } else {
                font_h + s.pxi(6.0)
            }
    } else {
        tick
    };
    let (w, h) = area.dim_in_pixel();
    let right = s.pxi(opts.right);
    let top = s.pxi(opts.top);
    if (w as i32) < y_area + right + s.pxi(20.0) || (h as i32) < x_area + top + s.pxi(20.0) {
        return Err(PlotError::AreaTooSmall {
            width: w,
            height: h,
            min_width: (y_area + right + s.pxi(20.0)) as u32,
            min_height: (x_area + top + s.pxi(20.0)) as u32,
        });
    }
    let chart = ChartBuilder::on(area)
        .margin_top(top as u32)
        .margin_right(right as u32)
        .x_label_area_size(x_area as u32)
        .y_label_area_size(y_area as u32)
        .build_cartesian_2d(x.coord(), y.coord())?;
    let (xr, yr) = chart.plotting_area().get_pixel_range();
    let plot = PixelRect {
        x0: xr.start,
        y0: yr.start,
        x1: xr.end,
        y1: yr.end,
    };
    let layout = ChartLayout {
        plot,
        x: AxisMap {
            lo: x.lo,
            hi: x.hi,
            log: x.log,
            p0: plot.x0,
            p1: plot.x1 - 1,
        },
        y: AxisMap {
            lo: y.lo,
            hi: y.hi,
            log: y.log,
            p0: plot.y1 - 1,
            p1: plot.y0,
        },
    };
    Ok(Frame { chart, layout })
}

/// Draws axes, ticks, tick labels, descriptions and (optionally) grid lines.
pub(crate) fn draw_mesh<DB: DrawingBackend>(
    fr: &mut Frame<'_, DB>,
    pen: &Pen,
    x: &AxisSpec,
    y: &AxisSpec,
    opts: FrameOpts,
) -> Result<(), PlotError> {
    let s = pen.style;
    let fx = |v: &f64| x.label_of(*v);
    let fy = |v: &f64| y.label_of(*v);
    let axis_style = ShapeStyle {
        color: INK.to_rgba(),
        filled: false,
        stroke_width: s.stroke(1.0),
    };
    let grid_style = ShapeStyle {
        color: if opts.grid {
            GRID.to_rgba()
        } else {
            TRANSPARENT
        },
        filled: false,
        stroke_width: s.stroke(1.0),
    };
    let label_style = pen.text(1.0, INK);
    let no_label = |_: &f64| String::new();
    let mut mesh = fr.chart.configure_mesh();
    mesh.x_labels(x.ticks.len().max(1))
        .y_labels(y.ticks.len().max(1))
        .y_label_formatter(&fy)
        .y_desc(y.desc.clone())
        .label_style(label_style.clone())
        .axis_desc_style(label_style)
        .bold_line_style(grid_style)
        .light_line_style(TRANSPARENT)
        .axis_style(axis_style)
        .set_all_tick_mark_size(s.pxi(4.0));
    if opts.x_labels {
        mesh.x_label_formatter(&fx).x_desc(x.desc.clone());
    } else {
        mesh.x_label_formatter(&no_label);
    }
    if !opts.grid {
        mesh.disable_mesh();
    }
    mesh.draw()?;
    // Close the box: top and right edges.
    let p = fr.layout.plot;
    let screen = fr.chart.plotting_area().use_screen_coord();
    screen.draw(&PathElement::new(
        vec![(p.x0, p.y0), (p.x1 - 1, p.y0), (p.x1 - 1, p.y1 - 1)],
        ShapeStyle {
            color: INK.mix(0.35),
            filled: false,
            stroke_width: s.stroke(1.0),
        },
    ))?;
    Ok(())
}

/// Splits a series of (possibly non-finite) points into runs of finite pixels.
pub(crate) fn pixel_runs(
    layout: &ChartLayout,
    pts: impl IntoIterator<Item = (f64, f64)>,
) -> Vec<Vec<(i32, i32)>> {
    let mut runs = vec![];
    let mut cur: Vec<(i32, i32)> = vec![];
    for (x, y) in pts {
        match layout.px(x, y) {
            Some(p) => cur.push(p),
            None => {
                if !cur.is_empty() {
                    runs.push(std::mem::take(&mut cur));
                }
            }
        }
    }
    if !cur.is_empty() {
        runs.push(cur);
    }
    runs
}

/// The candidate nearest to the pointer.
pub(crate) struct Near {
    pub series: usize,
    pub index: usize,
    pub x: f64,
    pub y: f64,
    pub pixel: (f64, f64),
    pub dist: f64,
}

/// Nearest of a set of candidate data points `(series, index, x, y)` to a pixel, by pixel
/// distance; `None` outside the plotting area or without candidates.
pub(crate) fn nearest<I>(layout: &ChartLayout, px: f64, py: f64, cands: I) -> Option<Near>
where
    I: IntoIterator<Item = (usize, usize, f64, f64)>,
{
    if !layout.plot.contains(px, py) {
        return None;
    }
    let mut best: Option<Near> = None;
    for (series, index, x, y) in cands {
        if let Some((qx, qy)) = layout.to_pixel(x, y) {
            let dist = ((qx - px).powi(2) + (qy - py).powi(2)).sqrt();
            if best.as_ref().is_none_or(|b| dist < b.dist) {
                best = Some(Near {
                    series,
                    index,
                    x,
                    y,
                    pixel: (qx, qy),
                    dist,
                });
            }
        }
    }
    best
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn nice_steps_are_1_2_5() {
        assert_eq!(nice_step(10.0, 5), 2.0);
        assert_eq!(nice_step(7.0, 6), 2.0);
        assert_eq!(nice_step(0.9, 6), 0.2);
        assert_eq!(nice_step(3000.0, 6), 500.0);
    }

    #[test]
    fn tick_labels_have_the_step_precision() {
        let t = ticks_in(0.0, 1.0, 0.2);
        assert_eq!(
            format_ticks(&t, 0.2),
            ["0", "0.2", "0.4", "0.6", "0.8", "1.0"]
        );
        let t = ticks_in(0.0, 1.2e8, 2e7);
        assert_eq!(format_ticks(&t, 2e7)[1], "2e7");
        assert_eq!(format_ticks(&t, 2e7)[6], "1.2e8");
        assert_eq!(format_ticks(&[-0.04, 0.0, 0.1], 0.1), ["0.0", "0", "0.1"]);
    }

    #[test]
    fn log_ticks() {
        assert_eq!(format_log_tick(1e6), "1e6");
        assert_eq!(format_log_tick(2e-5), "2e-5");
        assert_eq!(format_log_tick(0.05), "0.05");
        assert_eq!(format_log_tick(5000.0), "5000");
    }

    #[test]
    fn significant_digits() {
        assert_eq!(format_sig(2883.6771, 5), "2883.7");
        assert_eq!(format_sig(0.056_8, 3), "0.0568");
        assert_eq!(format_sig(1.25e8, 3), "1.25e8");
        assert_eq!(format_sig(f64::NAN, 3), "n/a");
    }

    #[test]
    fn axis_map_round_trips_linear_log_and_reversed() {
        for (lo, hi, log) in [(0.0, 10.0, false), (1e3, 1e8, true), (5.0, -5.0, false)] {
            let m = AxisMap {
                lo,
                hi,
                log,
                p0: 400,
                p1: 20,
            };
            for v in [lo, hi, if log { 3.3e5 } else { 1.7 }] {
                let p = m.to_pixel(v).unwrap();
                let back = m.to_value(p).unwrap();
                assert!(
                    (back - v).abs() <= 1e-9 * v.abs().max(1.0),
                    "{v} -> {p} -> {back}"
                );
            }
        }
    }

    #[test]
    fn log_axis_rejects_non_positive_values() {
        let m = AxisMap {
            lo: 1.0,
            hi: 100.0,
            log: true,
            p0: 0,
            p1: 100,
        };
        assert_eq!(m.to_pixel(0.0), None);
        assert_eq!(m.to_pixel(-1.0), None);
        assert_eq!(m.to_pixel(10.0), Some(50.0));
    }

    #[test]
    fn degenerate_ranges_are_widened() {
        let a = AxisSpec::auto([3.0, 3.0], "v", AutoRange::default()).unwrap();
        assert!(a.lo < 3.0 && a.hi > 3.0);
        let z = AxisSpec::auto([0.0], "v", AutoRange::default()).unwrap();
        assert!(z.lo < 0.0 && z.hi > 0.0);
        assert!(AxisSpec::auto([f64::NAN], "v", AutoRange::default()).is_err());
        let l = AxisSpec::auto(
            [5.0, -1.0],
            "v",
            AutoRange {
                log: true,
                ..Default::default()
            },
        )
        .unwrap();
        assert!(l.lo <= 5.0 && l.hi >= 5.0 && l.log);
    }
}
