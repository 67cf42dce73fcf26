//! Input limits and the shared checks of user-given numbers (documented in `docs/limits.md`).
//!
//! Every count that decides how much memory or time an input asks for is compared with one of
//! the limits below **before** anything is allocated, by the library function that would do
//! the allocating — so the CLI, the model and database readers and the wasm facade are guarded
//! by the same code. A limit error names the flag or key, the value given, the limit and, where
//! there is one, the way past it.
//!
//! The number checks ([`check_lambda`], [`check_eccentricity`], [`check_speed_rpm`] …) are
//! the single validation of those quantities: the CLI flags, the model file and the database
//! decoder call the same functions, so a value one of them refuses none of the others accepts.
//! [`show`] formats a number for a message: plain where that is short, scientific otherwise
//! (never 300 digits).

use std::fmt;

/// Largest number of shaft elements (sum of the subdivisions `n` of all shaft entries).
///
/// Modal analysis works on dense matrices of 4 (elements + 1) DOF; the state-space eigen-solve
/// is O(DOF³). At 400 elements (1 604 DOF) one reduced solve took 13.6 s on the loaded 2-core
/// machine (the fuzz harness's time bound), at 200 it is 8× less; at 1 500 a solve ran out of
/// 4 GB after 39 s, at 10 000 the dense matrices alone are ~13 GB. The default rig has 36.
pub const MAX_ELEMENTS: usize = 200;

/// Largest number of supports (journal bearings and linear springs) in one model; also the
/// largest number of bearings a database may name. A multi-support rig has a handful.
pub const MAX_SUPPORTS: usize = 64;

/// Largest number of disks in one model.
pub const MAX_DISKS: usize = 1_000;

/// Largest number of materials in one model.
pub const MAX_MATERIALS: usize = 256;

/// Longest name (support, disk, material, bearing in a database), in bytes; the database
/// format stores a name's length in one byte.
pub const MAX_NAME_BYTES: usize = 255;

/// Longest model file the readers accept, in bytes (a model is a few KB).
pub const MAX_MODEL_BYTES: usize = 4 << 20;

/// Largest number of values on one axis: a database axis, a `--speeds`/`--loads` sweep.
/// Every value is at least one eigen-solve or coupled equilibrium (~1–10 ms).
pub const MAX_AXIS_POINTS: usize = 10_000;

/// Largest number of (load, speed) cells of a database or of a two-axis sweep (`track`).
/// At ~10 ms per coupled equilibrium, 250 000 cells are ~40 CPU-minutes; in memory a cell
/// takes ~0.6 KB with four bearings, so the page stays below ~150 MB.
pub const MAX_CELLS: usize = 250_000;

/// Largest number of stored (cell, bearing) entries of a database (cells × bearings).
pub const MAX_DB_ENTRIES: usize = 1_000_000;

/// Largest number of bootstrap samples of the λ_RMS confidence interval: each sample
/// resamples every state, so time is samples × states; 100 000 samples over the default
/// database take a few seconds. Beyond ~10 000 the percentiles no longer move.
pub const MAX_BOOTSTRAP_SAMPLES: usize = 100_000;

/// Largest worker-thread count of `build-db --threads`.
pub const MAX_THREADS: usize = 1_024;

/// Largest branch count (`--branches`) and eigen-mode count (`--modes`, `--cb-modes`).
pub const MAX_MODES: usize = 400;

/// Largest λ of M_r = √(ε² + (λ q_r)²) (eq. 6): λ is O(1) (the paper's 1.5, λ_RMS of a
/// database is of that order); beyond 10⁶ λ q_r overflows no sooner but carries no meaning.
pub const MAX_LAMBDA: f64 = 1e6;

/// Largest eccentricity ratio a user may ask for (`--eps`): at ε = 0.999 the minimum film is
/// 0.1 % of the clearance and the pressure peak is resolved by no practical grid.
pub const MAX_ECCENTRICITY: f64 = 0.999;

/// Largest |speed| in rpm (a flag, an axis value): well above any journal bearing.
pub const MAX_SPEED_RPM: f64 = 1e6;

/// Largest |load| in N (end load, bearing load).
pub const MAX_LOAD_N: f64 = 1e9;

/// Largest support stiffness relative to the shaft's own lateral stiffness scale E I / ℓ³ of
/// its stiffest element (docs/limits.md): on the default rig the modes reach the pinned-support
/// limit (to 1e-6) at ~65× and the lowest bending pair turned into "0 Hz rigid body" modes at
/// 6.5e4×; 1e3 leaves a factor 65 on both sides.
pub const MAX_SUPPORT_STIFFNESS_RATIO: f64 = 1e3;

/// A limit exceeded or a number outside its allowed range, in the user's terms.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
pub enum LimitError {
    /// A count above its limit.
    #[error("{what} = {given} exceeds the limit of {limit}{}", hint_text(.hint))]
    TooMany {
        /// The flag or key (e.g. `--speeds COUNT`, `shaft elements`).
        what: String,
        /// The count asked for.
        given: u128,
        /// The limit.
        limit: usize,
        /// How to go past it, or what to do instead (may be empty).
        hint: String,
    },
    /// A number outside its allowed range.
    #[error("{what} = {} is outside the allowed range {range}{}", show(*.given), hint_text(.hint))]
    OutOfRange {
        /// The flag or key.
        what: String,
        /// The value given.
        given: f64,
        /// The allowed range, in words (e.g. `(0, 1e6]`).
        range: String,
        /// What to do (may be empty).
        hint: String,
    },
}

fn hint_text(hint: &str) -> String {
    if hint.is_empty() {
        String::new()
    } else {
        format!(" ({hint})")
    }
}

/// [`LimitError::TooMany`] if `given > limit`.
pub fn check_count(what: &str, given: u128, limit: usize, hint: &str) -> Result<(), LimitError> {
    if given > limit as u128 {
        return Err(LimitError::TooMany {
            what: what.to_string(),
            given,
            limit,
            hint: hint.to_string(),
        });
    }
    Ok(())
}

fn out_of_range(what: &str, given: f64, range: &str, hint: &str) -> LimitError {
    LimitError::OutOfRange {
        what: what.to_string(),
        given,
        range: range.to_string(),
        hint: hint.to_string(),
    }
}

/// λ of M_r (eq. 6): finite, 0 < λ ≤ [`MAX_LAMBDA`].
pub fn check_lambda(what: &str, lambda: f64) -> Result<f64, LimitError> {
    if lambda.is_finite() && lambda > 0.0 && lambda <= MAX_LAMBDA {
        Ok(lambda)
    } else {
        Err(out_of_range(
            what,
            lambda,
            &format!("(0, {}]", show(MAX_LAMBDA)),
            "the paper uses 1.5; db-info prints λ_RMS of a database",
        ))
    }
}

/// Eccentricity ratio requested by a user: 0 ≤ ε ≤ [`MAX_ECCENTRICITY`].
pub fn check_eccentricity(what: &str, eps: f64) -> Result<f64, LimitError> {
    if (0.0..=MAX_ECCENTRICITY).contains(&eps) {
        Ok(eps)
    } else {
        Err(out_of_range(
            what,
            eps,
            &format!("[0, {MAX_ECCENTRICITY}]"),
            "ε = 1 is journal-on-bearing contact",
        ))
    }
}

/// A speed in rpm: finite, |Ω| ≤ [`MAX_SPEED_RPM`].
pub fn check_speed_rpm(what: &str, rpm: f64) -> Result<f64, LimitError> {
    if rpm.is_finite() && rpm.abs() <= MAX_SPEED_RPM {
        Ok(rpm)
    } else {
        Err(out_of_range(
            what,
            rpm,
            &format!("[-{0}, {0}] rpm", show(MAX_SPEED_RPM)),
            "",
        ))
    }
}

/// A load in N: finite, |F| ≤ [`MAX_LOAD_N`].
pub fn check_load_n(what: &str, load: f64) -> Result<f64, LimitError> {
    if load.is_finite() && load.abs() <= MAX_LOAD_N {
        Ok(load)
    } else {
        Err(out_of_range(
            what,
            load,
            &format!("[-{0}, {0}] N", show(MAX_LOAD_N)),
            "",
        ))
    }
}

/// An angle in degrees: finite, |a| ≤ 10⁶ (any direction is reachable within ±360°).
pub fn check_angle_deg(what: &str, deg: f64) -> Result<f64, LimitError> {
    if deg.is_finite() && deg.abs() <= 1e6 {
        Ok(deg)
    } else {
        Err(out_of_range(what, deg, "[-1e6, 1e6] degrees", ""))
    }
}

/// Axial grooves `(centre_deg, width_deg)`: centres finite, each width in (0, 360) and the
/// widths together below the full circumference (a film needs an uncut arc to carry load).
/// `what(g)` names groove `g` (a flag or key); `all` names the set.
pub fn check_grooves(
    grooves: &[(f64, f64)],
    what: &dyn Fn(usize) -> String,
    all: &str,
) -> Result<(), LimitError> {
    check_count(all, grooves.len() as u128, 64, "")?;
    let mut total = 0.0;
    for (g, &(centre, width)) in grooves.iter().enumerate() {
        check_angle_deg(&format!("{} centre", what(g)), centre)?;
        if !(width > 0.0 && width < 360.0) {
            return Err(out_of_range(
                &format!("{} width", what(g)),
                width,
                "(0, 360) degrees",
                "",
            ));
        }
        total += width;
    }
    if total >= 360.0 {
        return Err(out_of_range(
            &format!("{all} (total width)"),
            total,
            "below 360 degrees",
            "grooves covering the whole circumference leave no film to carry the load",
        ));
    }
    Ok(())
}

/// A number for a message or a table: `{}` when that is short (|v| in [10⁻⁴, 10⁶) or 0),
/// otherwise scientific with up to 6 significant digits. Never prints 300 digits.
pub fn show(v: f64) -> String {
    Show(v).to_string()
}

/// [`show`] as a `Display` value (for `format!` without an intermediate String).
#[derive(Clone, Copy, Debug)]
pub struct Show(pub f64);

impl fmt::Display for Show {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let v = self.0;
        let a = v.abs();
        if !v.is_finite() || v == 0.0 || (1e-4..1e6).contains(&a) {
            let plain = format!("{v}");
            if plain.len() <= 16 {
                return f.write_str(&plain);
            }
            return write!(f, "{}", format!("{v:.6}").trim_end_matches('0'));
        }
        let s = format!("{v:.5e}");
        // Trim trailing zeros of the mantissa: 1.50000e6 → 1.5e6.
        let (m, e) = s.split_once('e').unwrap_or((&s, "0"));
        let m = m.trim_end_matches('0').trim_end_matches('.');
        write!(f, "{m}e{e}")
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn show_never_prints_hundreds_of_digits() {
        assert_eq!(show(1e300), "1e300");
        assert_eq!(show(-2.5e-12), "-2.5e-12");
        assert_eq!(show(1.5), "1.5");
        assert_eq!(show(0.0), "0");
        assert_eq!(show(4000.0), "4000");
        assert_eq!(show(1e6), "1e6");
        assert_eq!(show(f64::NAN), "NaN");
        assert_eq!(show(f64::INFINITY), "inf");
        assert!(show(f64::MAX).len() < 16);
        assert!(show(1.0 / 3.0).len() <= 16);
    }

    #[test]
    fn limit_errors_name_the_flag_the_value_and_the_range() {
        let e = check_lambda("--lambda", 0.0).unwrap_err().to_string();
        assert!(
            e.contains("--lambda") && e.contains("= 0") && e.contains("(0, 1e6]"),
            "{e}"
        );
        let e = check_count(
            "--speeds COUNT",
            4_000_000_000,
            MAX_AXIS_POINTS,
            "use fewer",
        )
        .unwrap_err()
        .to_string();
        assert!(e.contains("4000000000") && e.contains("10000"), "{e}");
        assert!(check_lambda("λ", f64::NAN).is_err());
        assert!(check_lambda("λ", 1e308).is_err());
        assert_eq!(check_lambda("λ", 1.5), Ok(1.5));
    }

    #[test]
    fn grooves_may_not_cover_the_circumference() {
        let name = |g: usize| format!("--groove #{}", g + 1);
        assert!(check_grooves(&[(90.0, 20.0), (270.0, 20.0)], &name, "--groove").is_ok());
        let e = check_grooves(&[(0.0, 200.0), (180.0, 160.0)], &name, "--groove")
            .unwrap_err()
            .to_string();
        assert!(e.contains("total width") && e.contains("360"), "{e}");
        assert!(check_grooves(&[(0.0, 360.0)], &name, "--groove").is_err());
        assert!(check_grooves(&[(f64::INFINITY, 10.0)], &name, "--groove").is_err());
    }
}
