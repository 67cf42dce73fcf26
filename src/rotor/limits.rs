//! Size limits and identities of a rotor model (docs/limits.md): the element, support, disk
//! and material counts against [`crate::limits`], name lengths, and unique support and disk
//! names (a database column, a chart series and a report row are found by name; two supports
//! called `J1` would feed one database column to two journals).
//!
//! Called by the model validator before anything is meshed or assembled.

use std::collections::HashSet;

use super::error::ModelError;
use super::{RotorModel, ShaftSegment};
use crate::limits::{MAX_DISKS, MAX_ELEMENTS, MAX_MATERIALS, MAX_NAME_BYTES, MAX_SUPPORTS};

/// The shaft's element count (Σ n) against [`MAX_ELEMENTS`], before anything is meshed.
pub(crate) fn check_elements(segments: &[ShaftSegment]) -> Result<(), ModelError> {
    let elements: u128 = segments.iter().map(|s| s.n as u128).sum();
    if elements > MAX_ELEMENTS as u128 {
        return Err(ModelError::new(
            "shaft",
            format!(
                "the shaft has {elements} elements (the sum of every entry's `n`), above the limit of {MAX_ELEMENTS}: \
                 dense modal analysis grows as (4 × elements)³. Use fewer, longer elements where the shaft is uniform \
                 (the default rig converges with 36)"
            ),
        ));
    }
    Ok(())
}

/// Checks the counts, name lengths and name uniqueness of `model`. Keys in the error are
/// those of the TOML form.
pub(crate) fn check_model_limits(model: &RotorModel) -> Result<(), ModelError> {
    check_elements(&model.segments)?;
    let count = |key: &str, n: usize, limit: usize| {
        if n > limit {
            Err(ModelError::new(
                key,
                format!("{n} entries, above the limit of {limit}"),
            ))
        } else {
            Ok(())
        }
    };
    count("supports", model.supports.len(), MAX_SUPPORTS)?;
    count("disks", model.disks.len(), MAX_DISKS)?;
    count("materials", model.materials.len(), MAX_MATERIALS)?;
    unique_names(
        "supports",
        model.supports.iter().map(|s| s.name.as_str()),
        true,
    )?;
    unique_names("disks", model.disks.iter().map(|d| d.name.as_str()), false)?;
    Ok(())
}

/// Names of one table: at most [`MAX_NAME_BYTES`] bytes and pairwise distinct; non-empty
/// if `required`.
fn unique_names<'a>(
    table: &str,
    names: impl Iterator<Item = &'a str>,
    required: bool,
) -> Result<(), ModelError> {
    let mut seen: HashSet<&str> = HashSet::new();
    for (i, name) in names.enumerate() {
        let key = format!("{table}[{i}].name");
        if name.len() > MAX_NAME_BYTES {
            return Err(ModelError::new(
                key,
                format!(
                    "a name of {} bytes, above the limit of {MAX_NAME_BYTES}",
                    name.len()
                ),
            ));
        }
        if name.is_empty() {
            if required {
                return Err(ModelError::new(key, "must not be empty"));
            }
            continue;
        }
        if !seen.insert(name) {
            return Err(ModelError::new(
                key,
                format!(
                    "`{name}` is used by an earlier entry of [[{table}]]: names must be unique"
                ),
            ));
        }
    }
    Ok(())
}
