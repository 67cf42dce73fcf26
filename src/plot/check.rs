//! Data checks shared by every chart's `validate()`.

use super::error::PlotError;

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
