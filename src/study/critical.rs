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

/// One oscillatory mode at a speed: (damped frequency Hz, whirl, ζ).
type ModeAt = (f64, Whirl, f64);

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

/// The frequency at `speed_rpm` of the mode nearest to `guess_hz` (branch continuation by
/// frequency inside a small speed interval), with its whirl and damping ratio.
fn nearest(modes: &[(f64, Whirl, f64)], guess_hz: f64) -> Option<(f64, Whirl, f64)> {
    modes
        .iter()
        .copied()
        .min_by(|a, b| (a.0 - guess_hz).abs().total_cmp(&(b.0 - guess_hz).abs()))
}

/// Searches `[lo_rpm, hi_rpm]` on `n_grid` speeds for the first interval in which a mode
/// crosses the 1X line from above: a mode with f > Ω/60 at the interval's start whose
/// continuation (the mode nearest in frequency) has f ≤ Ω/60 at its end — a synchronous
/// critical speed. Modes that stay below 1X (e.g. the films' half-frequency whirl modes)
/// and modes that appear or vanish (over-damped ↔ oscillatory) are not crossings. The
/// crossing is refined by the Illinois (modified regula falsi) method on f(Ω) − Ω/60, the
/// branch followed by frequency (nearest to the linear interpolation across the bracket), to
/// `rel_tol` in speed. `None` when no mode crosses 1X in the range.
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
    let mut prev: Option<(f64, Vec<ModeAt>)> = None;
    let mut found = None;
    'grid: for i in 0..n_grid {
        let s = lo_rpm + (hi_rpm - lo_rpm) * i as f64 / (n_grid - 1) as f64;
        let modes = modes_at(rig, load_n, s, &mut warm, opts)?;
        evaluations += 1;
        if let Some((sp, mp)) = &prev {
            for m in mp {
                if m.0 <= sp / 60.0 {
                    continue;
                }
                let Some(next) = nearest(&modes, m.0) else {
                    continue;
                };
                if next.0 <= s / 60.0 {
                    // Refine this crossing; if it is not a clean sign change, go on.
                    if let Some(c) = refine(
                        rig,
                        load_n,
                        (*sp, m.0),
                        (s, next.0),
                        rel_tol,
                        opts,
                        &mut warm,
                        &mut evaluations,
                    )? {
                        found = Some(c);
                        break 'grid;
                    }
                }
            }
        }
        prev = Some((s, modes));
    }
    Ok(found.map(|mut c: FirstCritical| {
        c.evaluations = evaluations;
        c
    }))
}

/// Illinois refinement of a bracketed crossing (speeds rpm and the branch's frequencies Hz at
/// both ends); `None` if the followed branch does not change sign of f − Ω/60.
#[allow(clippy::too_many_arguments)]
fn refine(
    rig: &Rig,
    load_n: f64,
    (mut a, fa0): (f64, f64),
    (mut b, fb0): (f64, f64),
    rel_tol: f64,
    opts: &PointOptions,
    warm: &mut Option<EquilibriumState>,
    evaluations: &mut usize,
) -> Result<Option<FirstCritical>, StudyError> {
    let (a0, b0) = (a, b);
    let guess = |s: f64| fa0 + (fb0 - fa0) * (s - a0) / (b0 - a0);
    let mut g = |s: f64,
                 warm: &mut Option<EquilibriumState>|
     -> Result<Option<(f64, Whirl, f64, f64)>, StudyError> {
        let modes = modes_at(rig, load_n, s, warm, opts)?;
        *evaluations += 1;
        Ok(nearest(&modes, guess(s)).map(|m| (m.0 - s / 60.0, m.1, m.2, m.0)))
    };
    let (mut ga, mut gb) = (fa0 - a / 60.0, fb0 - b / 60.0);
    if !(ga > 0.0 && gb <= 0.0) {
        return Ok(None);
    }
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
        let Some((gs, ..)) = g(s, warm)? else {
            return Ok(None);
        };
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
    let Some((gs, whirl, zeta, f)) = g(s, warm)? else {
        return Ok(None);
    };
    let modes = modes_at(rig, load_n, s, warm, opts)?;
    *evaluations += 1;
    Ok(Some(FirstCritical {
        load_n,
        speed_rpm: s,
        freq_hz: f,
        whirl,
        damping_ratio: zeta,
        sub_synchronous_below: modes.iter().filter(|m| m.0 < 0.999 * s / 60.0).count(),
        residual_rel: gs.abs() / (s / 60.0),
        evaluations: 0,
    }))
}
