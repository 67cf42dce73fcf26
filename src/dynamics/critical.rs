//! Synchronous critical speeds: where a branch's whirl frequency meets the 1X line,
//! f(Ω) = Ω/60 (Hz, rpm).
//!
//! g(Ω) = f_branch(Ω) − Ω/60 is bracketed on the Campbell grid (a sign change between two
//! adjacent points of the branch) and the root refined by Brent's method with fresh
//! coefficient look-ups and eigen-solves at each trial speed; at a trial speed the branch's
//! mode is the one with the largest cMAC (eq. 18) against the branch's point at the left end
//! of the bracket, so the refinement can never jump to a neighbouring branch. The speed is
//! converged to [`CriticalOptions::rel_tol`] relative (default 1e-9).
//!
//! A sign change of g need not be a crossing: where the speed continuation hands a branch
//! from one mode to another between two grid points (modes veering or an over-damped mode
//! turning oscillatory), g jumps. The refinement then converges on the jump, not on a root,
//! and its residual |f − Ω/60|/(Ω/60) stays large; such brackets (residual above
//! [`JUMP_RESIDUAL`]) are not reported as critical speeds.

//! The search works on any sequence of (speed, mode) points that follow one mode — a
//! tracked branch of [`super::branches`] — and knows nothing of branch tracking or labels.

use nalgebra::DVector;
use serde::Serialize;

use super::error::DynamicsError;
use super::mode::ModeSummary;
use super::model::{cmac_mass, DynMode, DynamicModel};
use super::sources::{CoefficientSource, JournalCoefficients};
use super::sweep::modes_at;
use crate::rotor::Complex64;

/// Options of the critical-speed root finding.
#[derive(Debug, Clone, PartialEq)]
pub struct CriticalOptions {
    /// Relative tolerance of the root finding (on the speed).
    pub rel_tol: f64,
    /// Iteration cap of one refinement.
    pub max_iterations: usize,
}

impl Default for CriticalOptions {
    fn default() -> Self {
        Self {
            rel_tol: 1e-9,
            max_iterations: 60,
        }
    }
}

/// One synchronous critical speed of a branch.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct CriticalSpeed {
    /// Label of the branch (set with the branch labels).
    pub label: String,
    /// Index of the branch in the Campbell diagram's branches.
    pub branch: usize,
    /// Critical speed, rpm.
    pub speed_rpm: f64,
    /// Eigenvalue [Re λ, Im λ] there (1/s).
    pub eigenvalue: [f64; 2],
    /// The mode there (its frequency = speed/60 to the tolerance).
    #[serde(flatten)]
    pub mode: ModeSummary,
    /// cMAC of the mode found against the branch's grid point left of the crossing.
    pub cmac_to_grid: f64,
    /// |f − Ω/60| / (Ω/60) at the returned speed.
    pub residual_rel: f64,
    /// Eigen-solves used by the refinement.
    pub evaluations: usize,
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
    let (coef, modes) = modes_at(model, source, speed_rpm, n_candidates)?;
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
/// have opposite signs (or one is zero), following the mode most similar to `reference` among
/// the lowest `n_candidates` modes at each trial speed.
#[allow(clippy::too_many_arguments)]
pub fn refine_critical(
    model: &DynamicModel,
    source: &mut dyn CoefficientSource,
    branch: usize,
    (a, ga): (f64, f64),
    (b, gb): (f64, f64),
    reference: &DVector<Complex64>,
    n_candidates: usize,
    opts: &CriticalOptions,
) -> Result<CriticalSpeed, DynamicsError> {
    let nc = n_candidates;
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
    for _ in 0..opts.max_iterations.max(1) {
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
        let tol1 = 0.5 * opts.rel_tol * b.abs();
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
    let (eigenvalue, mode) = ModeSummary::split(e.mode);
    CriticalSpeed {
        label: String::new(),
        branch,
        speed_rpm,
        eigenvalue,
        residual_rel: (mode.frequency_hz - f1x).abs() / f1x,
        mode,
        cmac_to_grid: e.cmac,
        evaluations,
        coefficients: e.coef,
    }
}

/// Whether the window (a, b) of a branch, with g = f − Ω/60 = `ga` at a and `gb` at b,
/// brackets a crossing: a sign change, or g(a) = 0 unless a crossing was already found
/// (then a is the previous window's right end, counted there).
fn brackets(ga: f64, gb: f64, found_before: bool) -> bool {
    if ga == 0.0 {
        return !found_before;
    }
    (ga > 0.0) != (gb > 0.0)
}

/// Finds and refines every 1X crossing along the points of branch `branch` (speed, mode),
/// bracketed between adjacent points; brackets whose refinement ends on a jump of the
/// branch (residual above [`JUMP_RESIDUAL`]) are left out.
pub fn branch_criticals(
    model: &DynamicModel,
    source: &mut dyn CoefficientSource,
    branch: usize,
    points: &[(f64, &ModeSummary)],
    n_candidates: usize,
    opts: &CriticalOptions,
) -> Result<Vec<CriticalSpeed>, DynamicsError> {
    let mut found = Vec::new();
    for w in points.windows(2) {
        let ((sa, ma), (sb, mb)) = (w[0], w[1]);
        let (ga, gb) = (ma.above_1x_hz(sa), mb.above_1x_hz(sb));
        if brackets(ga, gb, !found.is_empty()) {
            let cr = refine_critical(
                model,
                source,
                branch,
                (sa, ga),
                (sb, gb),
                &ma.shape,
                n_candidates,
                opts,
            )?;
            if cr.residual_rel <= JUMP_RESIDUAL {
                found.push(cr);
            }
        }
    }
    Ok(found)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_sign_change_of_f_minus_1x_brackets_a_crossing() {
        assert!(brackets(0.5, -0.5, false));
        assert!(brackets(-0.5, 0.5, true));
        assert!(!brackets(0.5, 0.25, false));
        assert!(!brackets(-0.5, -0.25, true));
    }

    #[test]
    fn a_point_exactly_on_the_line_counts_once() {
        // g(a) = 0 starts a bracket unless the previous window already ended there.
        assert!(brackets(0.0, -1.0, false));
        assert!(!brackets(0.0, -1.0, true));
        // g(b) = 0 closes the window on the line.
        assert!(brackets(1.0, 0.0, false));
    }

    #[test]
    fn default_tolerance_converges_the_speed_to_1e_9() {
        let o = CriticalOptions::default();
        assert_eq!((o.rel_tol, o.max_iterations), (1e-9, 60));
    }
}
