//! The parsing and checking of CLI numbers shared by every subcommand: ranges, λ, speeds,
//! loads, angles, grids, grooves. Each check is the library's (`rotorlab::limits`), so a
//! flag accepts exactly what the model file and the database accept; each message names the
//! flag, the value given and the allowed range.

use std::path::Path;

use rotorlab::film::Grid;
use rotorlab::limits::{self, LimitError};
use rotorlab::rotor::RotorModel;

/// `--model FILE.toml` (at most [`limits::MAX_MODEL_BYTES`]), or the default rig without it.
/// Errors name the file.
pub fn read_model(path: Option<&Path>) -> Result<RotorModel, String> {
    let Some(path) = path else {
        return Ok(RotorModel::default_rig());
    };
    let shown = path.display();
    let len = std::fs::metadata(path)
        .map_err(|e| format!("cannot read {shown}: {e}"))?
        .len();
    limits::check_count(
        &format!("{shown}: file size (bytes)"),
        len.into(),
        limits::MAX_MODEL_BYTES,
        "a model file is a few KB",
    )
    .map_err(|e| e.to_string())?;
    let text = std::fs::read_to_string(path).map_err(|e| format!("cannot read {shown}: {e}"))?;
    RotorModel::from_toml_str(&text).map_err(|e| format!("{shown}: {e}"))
}

/// What the values of a range are, for their range check.
#[derive(Clone, Copy, Debug)]
pub enum Quantity {
    /// rpm.
    Speed,
    /// N.
    Load,
}

impl Quantity {
    fn check(self, what: &str, v: f64) -> Result<f64, LimitError> {
        match self {
            Quantity::Speed => limits::check_speed_rpm(what, v),
            Quantity::Load => limits::check_load_n(what, v),
        }
    }
}

/// Parses `--FLAG START:STOP:COUNT` into COUNT evenly spaced values (both ends included).
///
/// COUNT is checked against [`limits::MAX_AXIS_POINTS`] before anything is allocated,
/// START and STOP against the quantity's range; STOP must exceed START when COUNT > 1.
pub fn parse_range(flag: &str, spec: &str, q: Quantity, example: &str) -> Result<Vec<f64>, String> {
    let bad = || format!("--{flag} must look like START:STOP:COUNT (e.g. {example}), got `{spec}`");
    let parts: Vec<&str> = spec.split(':').map(str::trim).collect();
    let [a, b, n] = parts.as_slice() else {
        return Err(bad());
    };
    let start: f64 = a.parse().map_err(|_| bad())?;
    let stop: f64 = b.parse().map_err(|_| bad())?;
    // COUNT: parse as u128 so that any digit string gets the limit message, not "bad".
    let count: u128 = n.parse().map_err(|_| bad())?;
    limits::check_count(
        &format!("--{flag} COUNT"),
        count,
        limits::MAX_AXIS_POINTS,
        "use fewer points, or several runs over sub-ranges",
    )
    .map_err(|e| e.to_string())?;
    if count == 0 {
        return Err(format!("--{flag}: COUNT must be at least 1, got `{spec}`"));
    }
    let start = q
        .check(&format!("--{flag} START"), start)
        .map_err(|e| e.to_string())?;
    let stop = q
        .check(&format!("--{flag} STOP"), stop)
        .map_err(|e| e.to_string())?;
    if count > 1 && stop <= start {
        return Err(format!(
            "--{flag}: STOP must exceed START when COUNT > 1, got `{spec}`"
        ));
    }
    Ok(rotorlab::units::linspace(start, stop, count as usize))
}

/// `--lambda`: the library's λ check.
pub fn lambda(v: f64) -> Result<f64, String> {
    limits::check_lambda("--lambda", v).map_err(|e| e.to_string())
}

/// `--FLAG` in rpm.
pub fn speed(flag: &str, v: f64) -> Result<f64, String> {
    limits::check_speed_rpm(&format!("--{flag}"), v).map_err(|e| e.to_string())
}

/// `--FLAG` in N.
pub fn load(flag: &str, v: f64) -> Result<f64, String> {
    limits::check_load_n(&format!("--{flag}"), v).map_err(|e| e.to_string())
}

/// `--FLAG` in degrees.
pub fn angle(flag: &str, v: f64) -> Result<f64, String> {
    limits::check_angle_deg(&format!("--{flag}"), v).map_err(|e| e.to_string())
}

/// `--FLAG N` against a count limit.
pub fn count(flag: &str, n: usize, limit: usize, hint: &str) -> Result<usize, String> {
    limits::check_count(&format!("--{flag}"), n as u128, limit, hint).map_err(|e| e.to_string())?;
    Ok(n)
}

/// `--grid NTHETAxNZ`, validated (parity, minimum and the banded solver's size limit).
pub fn grid(text: &str) -> Result<Grid, String> {
    let g = Grid::parse(text)
        .ok_or_else(|| format!("--grid must look like NTHETAxNZ (e.g. 72x15), got `{text}`"))?;
    g.validate().map_err(|e| format!("--grid {text}: {e}"))?;
    Ok(g)
}

/// `--groove CENTRE_DEG:WIDTH_DEG` (repeatable), checked like the model file's `grooves`.
pub fn grooves(specs: &[String]) -> Result<Vec<(f64, f64)>, String> {
    let parsed = specs
        .iter()
        .map(|g| {
            g.split_once(':')
                .and_then(|(a, b)| Some((a.trim().parse().ok()?, b.trim().parse().ok()?)))
                .ok_or_else(|| format!("--groove must look like CENTRE_DEG:WIDTH_DEG, got `{g}`"))
        })
        .collect::<Result<Vec<(f64, f64)>, String>>()?;
    let name = |g: usize| format!("--groove {}", specs[g]);
    limits::check_grooves(&parsed, &name, "--groove").map_err(|e| e.to_string())?;
    Ok(parsed)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn ranges_are_bounded_before_allocation() {
        let e =
            parse_range("speeds", "1:2:4000000000", Quantity::Speed, "1000:8000:141").unwrap_err();
        assert!(e.contains("--speeds COUNT") && e.contains("10000"), "{e}");
        let e = parse_range(
            "loads",
            "0:1:99999999999999999999999",
            Quantity::Load,
            "0:30:31",
        )
        .unwrap_err();
        assert!(e.contains("exceeds the limit"), "{e}");
        assert!(parse_range("speeds", "1:inf:3", Quantity::Speed, "").is_err());
        assert!(parse_range("speeds", "5:1:3", Quantity::Speed, "").is_err());
        assert_eq!(
            parse_range("speeds", "1000:2000:3", Quantity::Speed, "").unwrap(),
            vec![1000.0, 1500.0, 2000.0]
        );
    }

    #[test]
    fn grooves_covering_the_circumference_are_refused() {
        let e = grooves(&["0:200".into(), "180:170".into()]).unwrap_err();
        assert!(e.contains("total width"), "{e}");
        assert_eq!(grooves(&["90:20".into()]).unwrap(), vec![(90.0, 20.0)]);
    }
}
