//! The one mode summary of the dynamic results: what a Campbell point, a critical speed and a
//! load-tracked state report about their mode (whirl frequency, damping, whirl direction and
//! the mass-normalised shape). The records embed it with `#[serde(flatten)]`, so their JSON
//! lists the fields inline.

use nalgebra::DVector;
use serde::Serialize;

use super::model::DynMode;
use crate::rotor::{Complex64, Whirl};

/// A mode as the results report it (from a [`DynMode`], without its undamped frequency).
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct ModeSummary {
    /// Whirl frequency Im λ / 2π (Hz).
    pub frequency_hz: f64,
    /// Damping ratio ζ (negative: unstable).
    pub damping_ratio: f64,
    /// Logarithmic decrement δ.
    pub log_dec: f64,
    /// Whirl direction.
    pub whirl: Whirl,
    /// Forward share of the orbit radii (1 FW, 0 BW).
    pub forward_fraction: f64,
    /// Mode shape in model coordinates (mass-normalised).
    #[serde(skip)]
    pub shape: DVector<Complex64>,
}

impl ModeSummary {
    /// The eigenvalue [Re λ, Im λ] (1/s) and the summary of `m`.
    pub fn split(m: DynMode) -> ([f64; 2], Self) {
        ([m.eigenvalue.re, m.eigenvalue.im], Self::from(m))
    }

    /// f − Ω/60 at spin speed `speed_rpm`: positive above the 1X line.
    pub fn above_1x_hz(&self, speed_rpm: f64) -> f64 {
        self.frequency_hz - speed_rpm / 60.0
    }
}

impl From<DynMode> for ModeSummary {
    fn from(m: DynMode) -> Self {
        Self {
            frequency_hz: m.frequency_hz,
            damping_ratio: m.damping_ratio,
            log_dec: m.log_dec,
            whirl: m.whirl,
            forward_fraction: m.forward_fraction,
            shape: m.shape,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn mode() -> DynMode {
        DynMode {
            eigenvalue: Complex64::new(-2.0, 300.0),
            frequency_hz: 47.7,
            natural_frequency_hz: 47.8,
            damping_ratio: 0.0067,
            log_dec: 0.042,
            whirl: Whirl::Backward,
            forward_fraction: 0.1,
            shape: DVector::from_element(2, Complex64::new(0.5, 0.0)),
        }
    }

    #[test]
    fn split_keeps_the_eigenvalue_and_every_reported_field() {
        let m = mode();
        let (ev, s) = ModeSummary::split(m.clone());
        assert_eq!(ev, [-2.0, 300.0]);
        assert_eq!(s.frequency_hz, m.frequency_hz);
        assert_eq!(s.damping_ratio, m.damping_ratio);
        assert_eq!(s.log_dec, m.log_dec);
        assert_eq!(s.whirl, m.whirl);
        assert_eq!(s.forward_fraction, m.forward_fraction);
        assert_eq!(s.shape, m.shape);
    }

    #[test]
    fn json_lists_the_summary_fields_in_order_without_the_shape() {
        let s = ModeSummary::from(mode());
        let j = serde_json::to_string(&s).unwrap();
        assert_eq!(
            j,
            r#"{"frequency_hz":47.7,"damping_ratio":0.0067,"log_dec":0.042,"whirl":"backward","forward_fraction":0.1}"#
        );
        assert!((s.above_1x_hz(2862.0) - 0.0).abs() < 1e-12);
    }
}
