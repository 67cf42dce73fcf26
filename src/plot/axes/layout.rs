//! Where a chart is: pixel rectangles, the data ↔ pixel mapping of each axis, and finding
//! the datum nearest to the pointer (for the `hover()` functions).

use super::super::HoverHit;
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

impl Near {
    /// The hover result for this candidate, reported as `series` with the readout `text`.
    pub fn hit(&self, series: usize, text: String) -> HoverHit {
        HoverHit {
            series,
            index: self.index,
            x: self.x,
            y: self.y,
            pixel: self.pixel,
            distance_px: self.dist,
            text,
        }
    }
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
}
