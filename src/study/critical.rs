//! The first synchronous critical speed of the rig at a fixed end load, as needed for the
//! paper's Fig. 12 ("at the first synchronous critical speed"): the lowest spin speed at
//! which the lowest oscillatory mode of eq. 15 — shaft, disks and the four journals' full
//! non-symmetric K_oil, C_oil from the coupled equilibrium at that speed — has a damped
//! frequency equal to the 1X line Ω/60 while crossing it from above. (The films' own
//! half-frequency whirl modes, at ≈ Ω/2, stay below 1X and never cross it.)
//!
//! This uses only the rotor's modal analysis (`rotor::modal_analysis`) and live equilibria;
//! the branch tracking of the dynamics module is not needed, because the crossing mode's
//! frequency rank is unambiguous inside a bracket.

use serde::Serialize;

use super::StudyError;
use crate::equilibrium::{EquilibriumState, PointOptions, Rig};
use crate::rotor::{modal_analysis, ModalMethod, SupportCoefficients, Whirl};
use nalgebra::Matrix2;

/// The first synchronous critical speed found.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct FirstCritical {
    /// End load of the search, N.
    pub load_n: f64,
    /// Critical speed, rpm.
    pub speed_rpm: f64,
    /// Damped frequency of the mode there, Hz (= speed/60 to the tolerance).
    pub freq_hz: f64,
    /// Whirl of that mode.
    pub whirl: Whirl,
    /// Damping ratio of that mode.
    pub damping_ratio: f64,
    /// Oscillatory modes that stay below 1X at this speed (the films' half-frequency
    /// whirl modes).
    pub sub_synchronous_below: usize,
    /// |f − Ω/60| / (Ω/60) at the reported speed.
    pub residual_rel: f64,
    /// Equilibrium + modal evaluations used.
    pub evaluations: usize,
}

/// The oscillatory modes at one speed, sorted by damped frequency: (Hz, whirl, ζ).
fn modes_at(
    rig: &Rig,
    load_n: f64,
    speed_rpm: f64,
    warm: &mut Option<EquilibriumState>,
    opts: &PointOptions,
) -> Result<Vec<(f64, Whirl, f64)>, StudyError> {
    let mut films = rig.films(speed_rpm)?;
    let state = match rig.solve(&mut films, load_n, speed_rpm, warm.as_ref(), opts) {
        Ok(s) => s,
        Err(_) => rig.solve(&mut films, load_n, speed_rpm, None, opts)?,
    };
    let extra: Vec<SupportCoefficients> = state
        .bearings
        .iter()
        .map(|b| SupportCoefficients {
            node: b.node,
            k: Matrix2::new(b.k[0][0], b.k[0][1], b.k[1][0], b.k[1][1]),
            c: Matrix2::new(b.c[0][0], b.c[0][1], b.c[1][0], b.c[1][1]),
        })
        .collect();
    *warm = Some(state);
    let omega = speed_rpm * std::f64::consts::TAU / 60.0;
    let modal = modal_analysis(&rig.assembly, omega, &extra, ModalMethod::Full)
        .map_err(|e| StudyError::Dynamics(e.to_string()))?;
    let mut m: Vec<(f64, Whirl, f64)> = modal
        .modes
        .iter()
        .filter(|m| !m.rigid_body && m.frequency_hz > 0.0)
        .map(|m| (m.frequency_hz, m.whirl, m.damping_ratio))
        .collect();
    m.sort_by(|a, b| a.0.total_cmp(&b.0));
    Ok(m)
}

/// Number of oscillatory modes below the 1X line.
fn below_1x(modes: &[(f64, Whirl, f64)], speed_rpm: f64) -> usize {
    modes.iter().filter(|m| m.0 < speed_rpm / 60.0).count()
}

/// Searches `[lo_rpm, hi_rpm]` on `n_grid` speeds for the first speed interval over which
/// the number N(Ω) of oscillatory modes below 1X grows — a mode crossing 1X from above,
/// i.e. a synchronous critical speed. Sub-synchronous modes that stay below 1X throughout
/// (the half-frequency oil-whirl modes of the films, at ≈ Ω/2) only offset N. The crossing
/// mode is the (N(a)+1)-th lowest; its f(Ω) − Ω/60 is refined by the Illinois (modified
/// regula falsi) method to `rel_tol` in speed. `None` when no mode crosses 1X in the range.
pub fn first_synchronous_critical(
    rig: &Rig,
    load_n: f64,
    (lo_rpm, hi_rpm): (f64, f64),
    n_grid: usize,
    rel_tol: f64,
    opts: &PointOptions,
) -> Result<Option<FirstCritical>, StudyError> {
    if !(lo_rpm > 0.0 && hi_rpm > lo_rpm && n_grid >= 2 && rel_tol > 0.0) {
        return Err(StudyError::Input(format!(
            "critical-speed search {lo_rpm}–{hi_rpm} rpm on {n_grid} speeds"
        )));
    }
    let mut warm = None;
    let mut evaluations = 0;
    let mut prev: Option<(f64, usize)> = None;
    let mut bracket = None;
    for i in 0..n_grid {
        let s = lo_rpm + (hi_rpm - lo_rpm) * i as f64 / (n_grid - 1) as f64;
        let modes = modes_at(rig, load_n, s, &mut warm, opts)?;
        evaluations += 1;
        let n = below_1x(&modes, s);
        if let Some((sp, np)) = prev {
            if n > np {
                bracket = Some((sp, s, np));
                break;
            }
        }
        prev = Some((s, n));
    }
    let Some((mut a, mut b, k)) = bracket else {
        return Ok(None);
    };
    let g = |s: f64,
             warm: &mut Option<EquilibriumState>|
     -> Result<(f64, Whirl, f64, f64), StudyError> {
        let modes = modes_at(rig, load_n, s, warm, opts)?;
        let m = modes
            .get(k)
            .ok_or_else(|| StudyError::Dynamics(format!("mode {k} missing at {s} rpm")))?;
        Ok((m.0 - s / 60.0, m.1, m.2, m.0))
    };
    let (mut ga, ..) = g(a, &mut warm)?;
    let (mut gb, ..) = g(b, &mut warm)?;
    evaluations += 2;
    if !(ga > 0.0 && gb <= 0.0) {
        return Err(StudyError::Dynamics(format!(
            "critical-speed bracket {a}–{b} rpm: f − Ω/60 = {ga}, {gb}"
        )));
    }
    // Illinois iteration; equilibria warm-started from the previous trial speed.
    let mut side = 0i32;
    let mut best = (b, gb);
    for _ in 0..100 {
        if (b - a).abs() <= rel_tol * b.abs() {
            break;
        }
        let s = (a * gb - b * ga) / (gb - ga);
        let s = if s > a.min(b) && s < a.max(b) {
            s
        } else {
            0.5 * (a + b)
        };
        let (gs, ..) = g(s, &mut warm)?;
        evaluations += 1;
        if gs.abs() < best.1.abs() {
            best = (s, gs);
        }
        if gs == 0.0 {
            a = s;
            b = s;
            break;
        }
        if gs > 0.0 {
            a = s;
            ga = gs;
            if side == -1 {
                gb *= 0.5;
            }
            side = -1;
        } else {
            b = s;
            gb = gs;
            if side == 1 {
                ga *= 0.5;
            }
            side = 1;
        }
        if gs.abs() <= rel_tol * s / 60.0 {
            break;
        }
    }
    let s = if a == b { a } else { best.0 };
    let (gs, whirl, zeta, f) = g(s, &mut warm)?;
    evaluations += 1;
    Ok(Some(FirstCritical {
        load_n,
        speed_rpm: s,
        freq_hz: f,
        whirl,
        damping_ratio: zeta,
        sub_synchronous_below: k,
        residual_rel: gs.abs() / (s / 60.0),
        evaluations,
    }))
}
