//! The speed sweep: checked speed lists, equally spaced grids, and one step of a sweep —
//! the journal coefficients at a speed and the lowest oscillatory modes of eq. 15 with them.
//! The Campbell diagram ([`super::campbell`]), the critical-speed refinement
//! ([`super::critical`]) and the unbalance response ([`super::unbalance`]) all walk speeds
//! this way.

use super::error::{invalid, DynamicsError};
use super::model::{DynMode, DynamicModel};
use super::sources::{CoefficientSource, JournalCoefficients};

pub use crate::units::rpm_to_rad_s;

/// Checks a speed list: non-empty, finite, ≥ 0 (a standing rotor on linear supports is
/// fine; journal sources reject Ω = 0 themselves), strictly increasing.
pub(crate) fn check_speeds(speeds_rpm: &[f64]) -> Result<(), DynamicsError> {
    if speeds_rpm.is_empty() {
        return Err(invalid("speeds", "empty"));
    }
    for (i, &s) in speeds_rpm.iter().enumerate() {
        if !(s.is_finite() && s >= 0.0) {
            return Err(invalid("speeds", format!("{s} rpm is not finite and ≥ 0")));
        }
        if i > 0 && s <= speeds_rpm[i - 1] {
            return Err(invalid("speeds", "must be strictly increasing"));
        }
    }
    Ok(())
}

/// `n` equally spaced values from `a` to `b` inclusive (n = 1: just `a`): the checked
/// [`crate::units::checked_linspace`] with the error in this module's terms.
pub fn linspace(a: f64, b: f64, n: usize) -> Result<Vec<f64>, DynamicsError> {
    crate::units::checked_linspace(a, b, n).map_err(|e| invalid("range", e.to_string()))
}

/// One step of a sweep: the coefficients at `speed_rpm` from `source` and the lowest
/// `max_modes` oscillatory modes of `model` with them.
pub fn modes_at(
    model: &DynamicModel,
    source: &mut dyn CoefficientSource,
    speed_rpm: f64,
    max_modes: usize,
) -> Result<(JournalCoefficients, Vec<DynMode>), DynamicsError> {
    let coef = source.at(speed_rpm)?;
    let modes = model.modes(rpm_to_rad_s(speed_rpm), &coef.supports, max_modes)?;
    Ok((coef, modes))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn speed_lists_must_be_non_negative_finite_and_increasing() {
        assert!(check_speeds(&[1000.0, 2000.0]).is_ok());
        assert!(check_speeds(&[]).is_err());
        // A standing rotor (Ω = 0) on linear supports is analysed; journal sources refuse
        // Ω = 0 themselves.
        assert!(check_speeds(&[0.0, 1000.0]).is_ok());
        assert!(check_speeds(&[-1.0, 1000.0]).is_err());
        assert!(check_speeds(&[1000.0, f64::NAN]).is_err());
        assert!(check_speeds(&[2000.0, 2000.0]).is_err());
    }

    #[test]
    fn linspace_hits_both_ends_and_rejects_empty_or_reversed_ranges() {
        let s = linspace(1000.0, 8000.0, 71).unwrap();
        assert_eq!((s[0], s[10], s[70]), (1000.0, 2000.0, 8000.0));
        assert_eq!(linspace(3.0, 3.0, 1).unwrap(), vec![3.0]);
        assert!(linspace(1.0, 2.0, 0).is_err());
        assert!(linspace(2.0, 1.0, 3).is_err());
        assert!(linspace(1.0, f64::INFINITY, 3).is_err());
    }
}
