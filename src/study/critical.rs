//! The first synchronous critical speed of the rig at a fixed end load, as needed for the
//! paper's Fig. 12 ("at the first synchronous critical speed"): the lowest spin speed at
//! which a mode of eq. 15 — shaft, disks and the four journals' full non-symmetric K_oil,
//! C_oil from the coupled equilibrium at that speed — has a damped frequency equal to the
//! 1X line Ω/60 while crossing it from above. (The films' own half-frequency whirl modes, at
//! ≈ Ω/2, stay below 1X and never cross it.)
//!
//! A thin layer over the dynamics module: a Campbell sweep with live equilibria
//! ([`crate::dynamics::LiveSource`]) on the study's Craig–Bampton model, whose branches are
//! continued by cMAC and whose 1X crossings are refined by Brent's method
//! ([`crate::dynamics::critical`]); this picks the lowest downward crossing.

use serde::Serialize;

use super::modal::CB_MODES;
use super::StudyError;
use crate::dynamics::{
    campbell, rpm_to_rad_s, CampbellOptions, CriticalOptions, DynamicModel, DynamicsError,
    LiveSource,
};
use crate::equilibrium::{PointOptions, Rig};
use crate::rotor::Whirl;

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
    /// Equilibrium + modal evaluations used (grid speeds and root-finding steps).
    pub evaluations: usize,
}

fn err(e: DynamicsError) -> StudyError {
    StudyError::Dynamics(e.to_string())
}

/// Searches `lo_rpm`–`hi_rpm` on `n_grid` equally spaced speeds (live equilibria at
/// `load_n`, warm-started along speed) for the lowest crossing of the 1X line from above,
/// refined to `rel_tol` relative in speed; `None` if no branch crosses downwards.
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
    let speeds: Vec<f64> = (0..n_grid)
        .map(|i| lo_rpm + (hi_rpm - lo_rpm) * i as f64 / (n_grid - 1) as f64)
        .collect();
    let model = DynamicModel::craig_bampton(&rig.assembly, CB_MODES, &[]).map_err(err)?;
    let copts = CampbellOptions {
        critical: Some(CriticalOptions {
            rel_tol,
            ..CriticalOptions::default()
        }),
        ..CampbellOptions::default()
    };
    let mut src = LiveSource::new(rig, load_n, opts.clone()).map_err(err)?;
    let c = campbell(&model, &mut src, &speeds, &copts).map_err(err)?;
    // The lowest critical whose bracket starts above the line (a downward crossing).
    let downward = c.all_criticals().into_iter().find(|cr| {
        c.branches[cr.branch]
            .points
            .windows(2)
            .find(|w| w[0].speed_rpm <= cr.speed_rpm && cr.speed_rpm <= w[1].speed_rpm)
            .is_some_and(|w| w[0].mode.frequency_hz > w[0].speed_rpm / 60.0)
    });
    let Some(cr) = downward else {
        return Ok(None);
    };
    let f1x = cr.speed_rpm / 60.0;
    let modes = model
        .modes(
            rpm_to_rad_s(cr.speed_rpm),
            &cr.coefficients.supports,
            usize::MAX,
        )
        .map_err(err)?;
    let below = modes
        .iter()
        .filter(|m| m.frequency_hz > 0.0 && m.frequency_hz < f1x * (1.0 - 1e-6))
        .count();
    let refine_steps: usize = c
        .branches
        .iter()
        .flat_map(|b| &b.criticals)
        .map(|x| x.evaluations)
        .sum();
    Ok(Some(FirstCritical {
        load_n,
        speed_rpm: cr.speed_rpm,
        freq_hz: cr.mode.frequency_hz,
        whirl: cr.mode.whirl,
        damping_ratio: cr.mode.damping_ratio,
        sub_synchronous_below: below,
        residual_rel: cr.residual_rel,
        evaluations: n_grid + refine_steps,
    }))
}
