//! Unit conversions and evenly spaced grids, each written once for the whole crate.
//!
//! Speeds are given in rpm at every interface (files, CLI, page) and used in rad/s inside
//! the physics: Ω = 2π n / 60. Frequencies are reported in Hz: f = ω / 2π.

use std::f64::consts::TAU;

/// rpm → rad/s (Ω = 2π n / 60).
pub const fn rpm_to_rad_s(rpm: f64) -> f64 {
    rpm * TAU / 60.0
}

/// rad/s → Hz (f = ω / 2π).
pub const fn rad_s_to_hz(rad_s: f64) -> f64 {
    rad_s / TAU
}

/// `n` evenly spaced values from `start` to `stop` inclusive, the last exactly `stop`
/// (n = 1: just `start`; n = 0: none) — the axis syntax `start:stop:n` of the CLI.
pub fn linspace(start: f64, stop: f64, n: usize) -> Vec<f64> {
    match n {
        0 => Vec::new(),
        1 => vec![start],
        _ => (0..n)
            .map(|i| {
                if i == n - 1 {
                    stop
                } else {
                    start + (stop - start) * i as f64 / (n - 1) as f64
                }
            })
            .collect(),
    }
}

/// A range `start:stop:n` that [`checked_linspace`] refuses.
#[derive(Debug, Clone, Copy, PartialEq, thiserror::Error)]
#[error(
    "{}:{}:{n} needs finite ends, max > min and 1 ≤ n ≤ {} (docs/limits.md)",
    crate::limits::show(*.start),
    crate::limits::show(*.stop),
    crate::limits::MAX_AXIS_POINTS
)]
pub struct RangeError {
    /// First value.
    pub start: f64,
    /// Last value.
    pub stop: f64,
    /// Number of values.
    pub n: usize,
}

/// [`linspace`] of an increasing sweep: finite ends, 1 ≤ n ≤ [`crate::limits::MAX_AXIS_POINTS`]
/// (checked before allocating: the page's Campbell sweep) and, for n > 1, stop > start.
pub fn checked_linspace(start: f64, stop: f64, n: usize) -> Result<Vec<f64>, RangeError> {
    if !(start.is_finite() && stop.is_finite())
        || n == 0
        || n > crate::limits::MAX_AXIS_POINTS
        || (n > 1 && stop <= start)
    {
        return Err(RangeError { start, stop, n });
    }
    Ok(linspace(start, stop, n))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn linspace_hits_both_ends() {
        assert_eq!(linspace(0.0, 30.0, 31)[7], 7.0);
        let s = linspace(1000.0, 8000.0, 71);
        assert_eq!((s[0], s[70], s[10]), (1000.0, 8000.0, 2000.0));
        assert_eq!(linspace(2.0, 5.0, 1), vec![2.0]);
        assert!(linspace(2.0, 5.0, 0).is_empty());
        // The last value is `stop` exactly, also where start + (stop − start) would round.
        assert_eq!(*linspace(0.1, 0.7, 3).last().unwrap(), 0.7);
    }

    #[test]
    fn checked_linspace_refuses_empty_and_decreasing_ranges() {
        assert_eq!(checked_linspace(1.0, 2.0, 3).unwrap(), vec![1.0, 1.5, 2.0]);
        assert_eq!(checked_linspace(1.0, 1.0, 1).unwrap(), vec![1.0]);
        for (a, b, n) in [
            (2.0, 1.0, 3),
            (1.0, 2.0, 0),
            (f64::NAN, 2.0, 3),
            (1.0, 1.0, 2),
        ] {
            let e = checked_linspace(a, b, n).unwrap_err();
            assert!(e.to_string().contains("needs finite ends"), "{e}");
        }
    }

    #[test]
    fn speed_conversions_are_inverse() {
        assert!((rpm_to_rad_s(3000.0) - 100.0 * std::f64::consts::PI).abs() < 1e-12);
        assert!((rad_s_to_hz(rpm_to_rad_s(3000.0)) - 50.0).abs() < 1e-12);
    }
}
