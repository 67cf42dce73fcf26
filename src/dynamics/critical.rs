//! Synchronous critical speeds: where a branch's whirl frequency meets the 1X line,
//! f(Ω) = Ω/60 (Hz, rpm).
//!
//! g(Ω) = f_branch(Ω) − Ω/60 is bracketed on the Campbell grid (a sign change between two
//! adjacent points of the branch) and the root refined by Brent's method with fresh
//! coefficient look-ups and eigen-solves at each trial speed; at a trial speed the branch's
//! mode is the one with the largest cMAC (eq. 18) against the branch's point at the left end
//! of the bracket, so the refinement can never jump to a neighbouring branch. The speed is
//! converged to `critical_rel_tol` relative (default 1e-9).
//!
//! A sign change of g need not be a crossing: where the speed continuation hands a branch
//! from one mode to another between two grid points (modes veering or an over-damped mode
//! turning oscillatory), g jumps. The refinement then converges on the jump, not on a root,
//! and its residual |f − Ω/60|/(Ω/60) stays large; such brackets (residual above
//! [`JUMP_RESIDUAL`]) are not reported as critical speeds.

use nalgebra::DVector;
use serde::Serialize;

use super::campbell::{Campbell, CampbellOptions};
use super::model::{cmac_mass, DynMode, DynamicModel};
use super::sources::{CoefficientSource, JournalCoefficients};
use super::{rpm_to_rad_s, DynamicsError};
use crate::rotor::{Complex64, Whirl};

/// One synchronous critical speed of a branch.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct CriticalSpeed {
    /// Label of the branch (set with the branch labels).
    pub label: String,
    /// Index of the branch in [`Campbell::branches`].
    pub branch: usize,
    /// Critical speed, rpm.
    pub speed_rpm: f64,
    /// Eigenvalue [Re λ, Im λ] there (1/s).
    pub eigenvalue: [f64; 2],
    /// Whirl frequency there, Hz (= speed/60 to the tolerance).
    pub frequency_hz: f64,
    /// Damping ratio there.
    pub damping_ratio: f64,
    /// Log decrement there.
    pub log_dec: f64,
    /// Whirl direction there.
    pub whirl: Whirl,
    /// Forward share of the orbit radii there.
    pub forward_fraction: f64,
    /// cMAC of the mode found against the branch's grid point left of the crossing.
    pub cmac_to_grid: f64,
    /// |f − Ω/60| / (Ω/60) at the returned speed.
    pub residual_rel: f64,
    /// Eigen-solves used by the refinement.
    pub evaluations: usize,
    /// Mode shape there (model coordinates, mass-normalised).
    #[serde(skip)]
    pub shape: DVector<Complex64>,
    /// The journal coefficients at the critical speed.
    #[serde(skip)]
    pub coefficients: JournalCoefficients,
}

struct Eval {
    g: f64,
    mode: DynMode,
    cmac: f64,
    coef: JournalCoefficients,
}

fn evaluate(
    model: &DynamicModel,
    source: &mut dyn CoefficientSource,
    speed_rpm: f64,
    reference: &DVector<Complex64>,
    n_candidates: usize,
) -> Result<Eval, DynamicsError> {
    let coef = source.at(speed_rpm)?;
    let modes = model.modes(rpm_to_rad_s(speed_rpm), &coef.supports, n_candidates)?;
    let (cmac, mode) = modes
        .into_iter()
        .map(|m| (cmac_mass(model.mass(), reference, &m.shape), m))
        .max_by(|a, b| a.0.total_cmp(&b.0))
        .ok_or(DynamicsError::NoModes { speed_rpm })?;
    Ok(Eval {
        g: mode.frequency_hz - speed_rpm / 60.0,
        mode,
        cmac,
        coef,
    })
}

/// Refines one crossing between speeds `a` < `b` (rpm) where g(a) = `ga` and g(b) = `gb`
/// have opposite signs (or one is zero), following the mode most similar to `reference`.
#[allow(clippy::too_many_arguments)]
pub fn refine_critical(
    model: &DynamicModel,
    source: &mut dyn CoefficientSource,
    branch: usize,
    (a, ga): (f64, f64),
    (b, gb): (f64, f64),
    reference: &DVector<Complex64>,
    opts: &CampbellOptions,
) -> Result<CriticalSpeed, DynamicsError> {
    let nc = opts.n_candidates();
    // Brent's method (Brent 1973; as in Press et al., zbrent), with fresh evaluations.
    let (mut a, mut fa, mut b, mut fb) = (a, ga, b, gb);
    let mut evaluations = 0;
    let mut last: Option<Eval> = None;
    if fa == 0.0 || fb == 0.0 {
        let s = if fa == 0.0 { a } else { b };
        let e = evaluate(model, source, s, reference, nc)?;
        return Ok(finish(branch, s, e, 1));
    }
    let (mut c, mut fc) = (b, fb);
    let (mut d, mut e) = (b - a, b - a);
    for _ in 0..opts.max_refine_iterations.max(1) {
        if (fb > 0.0) == (fc > 0.0) {
            c = a;
            fc = fa;
            d = b - a;
            e = d;
        }
        if fc.abs() < fb.abs() {
            a = b;
            b = c;
            c = a;
            fa = fb;
            fb = fc;
            fc = fa;
        }
        let tol1 = 0.5 * opts.critical_rel_tol * b.abs();
        let xm = 0.5 * (c - b);
        if (xm.abs() <= tol1 || fb == 0.0) && last.is_some() {
            break;
        }
        if e.abs() >= tol1 && fa.abs() > fb.abs() {
            let s = fb / fa;
            let (mut p, mut q);
            if a == c {
                p = 2.0 * xm * s;
                q = 1.0 - s;
            } else {
                let qq = fa / fc;
                let r = fb / fc;
                p = s * (2.0 * xm * qq * (qq - r) - (b - a) * (r - 1.0));
                q = (qq - 1.0) * (r - 1.0) * (s - 1.0);
            }
            if p > 0.0 {
                q = -q;
            }
            p = p.abs();
            let min1 = 3.0 * xm * q - (tol1 * q).abs();
            let min2 = (e * q).abs();
            if 2.0 * p < min1.min(min2) {
                e = d;
                d = p / q;
            } else {
                d = xm;
                e = d;
            }
        } else {
            d = xm;
            e = d;
        }
        a = b;
        fa = fb;
        b += if d.abs() > tol1 { d } else { tol1.copysign(xm) };
        let ev = evaluate(model, source, b, reference, nc)?;
        evaluations += 1;
        fb = ev.g;
        last = Some(ev);
    }
    let ev = last.expect("at least one evaluation");
    Ok(finish(branch, b, ev, evaluations))
}

/// Largest relative residual |f − Ω/60|/(Ω/60) of a refined bracket that still counts as a
/// crossing; converged roots reach ≈ 1e-9, jumps of a branch between modes stay at O(0.1).
pub const JUMP_RESIDUAL: f64 = 1e-6;

fn finish(branch: usize, speed_rpm: f64, e: Eval, evaluations: usize) -> CriticalSpeed {
    let f1x = speed_rpm / 60.0;
    CriticalSpeed {
        label: String::new(),
        branch,
        speed_rpm,
        eigenvalue: [e.mode.eigenvalue.re, e.mode.eigenvalue.im],
        frequency_hz: e.mode.frequency_hz,
        damping_ratio: e.mode.damping_ratio,
        log_dec: e.mode.log_dec,
        whirl: e.mode.whirl,
        forward_fraction: e.mode.forward_fraction,
        cmac_to_grid: e.cmac,
        residual_rel: (e.mode.frequency_hz - f1x).abs() / f1x,
        evaluations,
        shape: e.mode.shape,
        coefficients: e.coef,
    }
}

/// Finds and refines every 1X crossing of every branch of `c` (bracketed between adjacent
/// points of the branch), storing them in [`super::Branch::criticals`].
pub fn critical_speeds(
    model: &DynamicModel,
    source: &mut dyn CoefficientSource,
    c: &mut Campbell,
    opts: &CampbellOptions,
) -> Result<(), DynamicsError> {
    for bi in 0..c.branches.len() {
        let mut found = Vec::new();
        let pts = &c.branches[bi].points;
        for w in pts.windows(2) {
            let ga = w[0].frequency_hz - w[0].speed_rpm / 60.0;
            let gb = w[1].frequency_hz - w[1].speed_rpm / 60.0;
            if ga == 0.0 && !found.is_empty() {
                continue; // counted as the previous window's right end
            }
            if (ga > 0.0) != (gb > 0.0) || ga == 0.0 {
                let cr = refine_critical(
                    model,
                    source,
                    bi,
                    (w[0].speed_rpm, ga),
                    (w[1].speed_rpm, gb),
                    &w[0].shape,
                    opts,
                )?;
                if cr.residual_rel <= JUMP_RESIDUAL {
                    found.push(cr);
                }
            }
        }
        c.branches[bi].criticals = found;
    }
    Ok(())
}
