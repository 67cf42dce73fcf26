//! Axis ranges and ticks: automatic ranges (linear and log), 1-2-5 tick steps, tick labels
//! with just enough decimals, and the plotters coordinate type that draws our ticks.

use super::super::PlotError;
use plotters::coord::ranged1d::{DefaultFormatting, KeyPointHint, Ranged};
use plotters::prelude::*;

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
        let (lo, hi) = if opts.reversed { (hi, lo) } else { (lo, hi) };
        Self::fixed(lo, hi, step, desc)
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

    pub(super) fn coord(&self) -> TickedAxis {
        TickedAxis {
            lo: self.t(self.lo),
            hi: self.t(self.hi),
            ticks: self.ticks.iter().map(|&v| self.t(v)).collect(),
        }
    }

    /// The label of a tick given in plotters' (transformed) value.
    pub(super) fn label_of(&self, tv: f64) -> String {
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
