//! The coupled Newton iteration of all journals at once (paper eqs. 12–14).
//!
//! Unknowns: the condensed journal DOFs u_b = [x, φx, y, φy] of every journal node (the
//! journal-centre displacements χ of eq. 12 and the section rotations). Residual, eq. 13
//! restricted to the condensed DOFs (the interior equations hold exactly by construction):
//!
//!   r(u_b) = K_c u_b − f_c − Σ_i E_iᵀ F_i(x_i, y_i, S_x,i, S_y,i),
//!
//! where F_i = [F_x, F_y, M_φx, M_φy] is the film reaction of journal i (the moments enter only
//! when `film_moments` is on; the paper's eq. 3 uses forces only) and the centreline slopes
//! S = A u_b + s₀ come from the shaft with its shear correction (eq. 4). The Newton matrix is
//! J = K_c + Σ_i E_iᵀ K_film,i D_i with K_film,i = −∂F_i/∂(x, y, S_x, S_y).

use nalgebra::{DMatrix, DVector};

use super::error::EquilibriumError;

/// The film reaction of one journal and its derivatives, in SI units.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct FilmReaction {
    /// [F_x, F_y] on the journal, N (eq. 11).
    pub force: [f64; 2],
    /// Generalised moments [M_φx, M_φy] on the journal, N·m.
    pub moment: [f64; 2],
    /// ∂[F_x, F_y, M_φx, M_φy] / ∂[x, y, S_x, S_y] (N/m, N, N·m/m, N·m).
    pub jacobian: [[f64; 4]; 4],
    /// Minimum film thickness h_min / C over the bearing, tilted edges included.
    pub h_min: f64,
}

/// What the coupled solve needs to know about the journal films: evaluate bearing `i` at
/// journal-centre displacement (x, y) in m and centreline slopes (S_x, S_y).
pub trait JournalFilms {
    /// Number of journals.
    fn count(&self) -> usize;
    /// Radial clearance C of journal `i`, m.
    fn clearance(&self, i: usize) -> f64;
    /// Film reaction of journal `i` at `u` = [x, y, S_x, S_y].
    fn reaction(&mut self, i: usize, u: [f64; 4]) -> Result<FilmReaction, EquilibriumError>;
    /// Film force and moment of journal `i` at `u` when the Jacobian is not needed (yet):
    /// the returned `jacobian` is unspecified (zeros, say). Defaults to the full reaction.
    fn force(&mut self, i: usize, u: [f64; 4]) -> Result<FilmReaction, EquilibriumError> {
        self.reaction(i, u)
    }
    /// ∂[F_x, F_y, M_φx, M_φy] / ∂[x, y, S_x, S_y] of journal `i` at `u` (implementations
    /// may make this cheap right after [`JournalFilms::force`] at the same `u`). Defaults to
    /// the full reaction's Jacobian.
    fn tangent(&mut self, i: usize, u: [f64; 4]) -> Result<[[f64; 4]; 4], EquilibriumError> {
        Ok(self.reaction(i, u)?.jacobian)
    }
}

/// How the Newton step is damped.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct Relaxation {
    /// Relaxation factor of the first step (the paper's 0.4).
    pub initial: f64,
    /// Largest factor the step may grow to after successful steps (0.4 keeps the paper's
    /// fixed relaxation throughout).
    pub max: f64,
    /// Growth per successful step (the residual fell).
    pub growth: f64,
}

impl Default for Relaxation {
    fn default() -> Self {
        Self {
            initial: 0.4,
            max: 1.0,
            growth: 1.5,
        }
    }
}

impl Relaxation {
    /// The paper's fixed relaxation factor ω for every step.
    pub fn fixed(omega: f64) -> Self {
        Self {
            initial: omega,
            max: omega,
            growth: 1.0,
        }
    }
}

/// Stopping rules and limits (eq. 14 and §2.4).
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct NewtonOptions {
    /// Step damping.
    pub relaxation: Relaxation,
    /// r_rel tolerance of eq. 14.
    pub tol_rel: f64,
    /// Absolute free-DOF residual, N.
    pub tol_abs: f64,
    /// Closure |g| tolerance: largest journal update per step in clearances.
    pub tol_closure: f64,
    /// Iteration limit.
    pub max_iterations: usize,
    /// Smallest admissible film thickness h/C of a trial step; steps below it are halved.
    pub h_floor: f64,
    /// Whether film moments enter the rotational journal DOFs (not in the paper's eq. 3).
    pub film_moments: bool,
    /// Keep the factorised Newton matrix for the next step while the residual falls at
    /// least half as fast as the relaxed linear model predicts (‖r‖ ≤ (1 − ω/2) ‖r₀‖, no
    /// backtracking) and r_rel is still above 100 × `tol_rel`; otherwise (and with `false`,
    /// every step) the film tangents are recomputed, so the last steps are exact Newton
    /// steps. Saves the tangent solves of the early iterations; stopping rules unchanged.
    /// [`crate::equilibrium::CoupledSystem::solve`] applies it to warm starts only (from a
    /// cold start the early steps move far, and a kept matrix would cost an iteration).
    #[serde(default = "yes")]
    pub reuse_jacobian: bool,
}

fn yes() -> bool {
    true
}

impl Default for NewtonOptions {
    fn default() -> Self {
        Self {
            relaxation: Relaxation::default(),
            tol_rel: 1e-5,
            tol_abs: 1e-10,
            tol_closure: 1e-6,
            max_iterations: 200,
            h_floor: 2e-3,
            film_moments: false,
            reuse_jacobian: true,
        }
    }
}

/// One iteration's record.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
pub struct IterationRecord {
    /// r_rel before the step (eq. 14).
    pub residual_rel: f64,
    /// ‖R_f‖ before the step, N (mixed N and N·m as the DOFs are).
    pub residual_abs: f64,
    /// Relaxation factor of the accepted step.
    pub relaxation: f64,
    /// Largest journal update of the step in clearances (|g|).
    pub closure: f64,
}

/// The linear shaft data the Newton iteration needs, already condensed.
#[derive(Debug, Clone)]
pub struct CondensedShaft {
    /// K_c (n_b × n_b), n_b = 4 × journals, per journal [x, φx, y, φy].
    pub k_c: DMatrix<f64>,
    /// f_c for the current loads.
    pub f_c: DVector<f64>,
    /// Slope map A (2 n_j × n_b): [S_x,i, S_y,i] = A u_b + s₀.
    pub a: DMatrix<f64>,
    /// Slope offset s₀ from the loads (2 n_j).
    pub s0: DVector<f64>,
    /// ‖f_ext,f‖ of eq. 14 (the free-DOF external load norm), N.
    pub f_ext_norm: f64,
}

/// The result of a converged (or failed) iteration.
#[derive(Debug, Clone)]
pub struct NewtonOutcome {
    /// Final journal DOFs.
    pub u_b: DVector<f64>,
    /// Film reactions at `u_b` (with their Jacobians at `u_b`).
    pub reactions: Vec<FilmReaction>,
    /// Iteration history.
    pub history: Vec<IterationRecord>,
    /// Final r_rel.
    pub residual_rel: f64,
    /// Final ‖R_f‖.
    pub residual_abs: f64,
}

impl CondensedShaft {
    fn journal_state(&self, u_b: &DVector<f64>, i: usize) -> [f64; 4] {
        let s = &self.a * u_b + &self.s0;
        [u_b[4 * i], u_b[4 * i + 2], s[2 * i], s[2 * i + 1]]
    }
}

/// Evaluates the forces of all films at `u_b` (Jacobians unspecified, see [`tangents`]); an
/// error if a film rejects the state (contact) or its film is thinner than `h_floor`.
fn evaluate<F: JournalFilms>(
    shaft: &CondensedShaft,
    films: &mut F,
    u_b: &DVector<f64>,
    h_floor: f64,
) -> Result<Vec<FilmReaction>, EquilibriumError> {
    let s = &shaft.a * u_b + &shaft.s0;
    let mut out = Vec::with_capacity(films.count());
    for i in 0..films.count() {
        let u = [u_b[4 * i], u_b[4 * i + 2], s[2 * i], s[2 * i + 1]];
        let r = films.force(i, u)?;
        if r.h_min.is_nan() || r.h_min <= h_floor {
            return Err(EquilibriumError::FilmContact {
                journal: i,
                h_min: r.h_min,
            });
        }
        out.push(r);
    }
    Ok(out)
}

/// Fills the Jacobians of `reactions` (evaluated at `u_b`).
fn tangents<F: JournalFilms>(
    shaft: &CondensedShaft,
    films: &mut F,
    u_b: &DVector<f64>,
    reactions: &mut [FilmReaction],
) -> Result<(), EquilibriumError> {
    let s = &shaft.a * u_b + &shaft.s0;
    for (i, r) in reactions.iter_mut().enumerate() {
        let u = [u_b[4 * i], u_b[4 * i + 2], s[2 * i], s[2 * i + 1]];
        r.jacobian = films.tangent(i, u)?;
    }
    Ok(())
}

fn residual(
    shaft: &CondensedShaft,
    u_b: &DVector<f64>,
    reactions: &[FilmReaction],
    film_moments: bool,
) -> DVector<f64> {
    let mut r = &shaft.k_c * u_b - &shaft.f_c;
    for (i, f) in reactions.iter().enumerate() {
        r[4 * i] -= f.force[0];
        r[4 * i + 2] -= f.force[1];
        if film_moments {
            r[4 * i + 1] -= f.moment[0];
            r[4 * i + 3] -= f.moment[1];
        }
    }
    r
}

fn jacobian(
    shaft: &CondensedShaft,
    reactions: &[FilmReaction],
    film_moments: bool,
) -> DMatrix<f64> {
    let nb = shaft.k_c.nrows();
    let mut j = shaft.k_c.clone();
    for (i, f) in reactions.iter().enumerate() {
        // D_i: rows of ∂[x, y, S_x, S_y]/∂u_b.
        let mut d = DMatrix::zeros(4, nb);
        d[(0, 4 * i)] = 1.0;
        d[(1, 4 * i + 2)] = 1.0;
        for c in 0..nb {
            d[(2, c)] = shaft.a[(2 * i, c)];
            d[(3, c)] = shaft.a[(2 * i + 1, c)];
        }
        let jf = DMatrix::from_fn(4, 4, |r, c| f.jacobian[r][c]);
        let dfdu = jf * d; // ∂[Fx, Fy, Mx, My]/∂u_b
        let rows = [4 * i, 4 * i + 2, 4 * i + 1, 4 * i + 3];
        let used = if film_moments { 4 } else { 2 };
        for (k, &row) in rows.iter().enumerate().take(used) {
            for c in 0..nb {
                j[(row, c)] -= dfdu[(k, c)];
            }
        }
    }
    j
}

/// Damped Newton from `u0` (eqs. 12–14). On failure the error carries the last iterate.
pub fn solve<F: JournalFilms>(
    shaft: &CondensedShaft,
    films: &mut F,
    u0: DVector<f64>,
    opts: &NewtonOptions,
) -> Result<NewtonOutcome, EquilibriumError> {
    let nj = films.count();
    let norm_ref = shaft.f_ext_norm.max(1e-6);
    let mut u = u0;
    let mut reactions = evaluate(shaft, films, &u, opts.h_floor)?;
    let mut r = residual(shaft, &u, &reactions, opts.film_moments);
    let mut history = Vec::new();
    let mut omega = opts.relaxation.initial;
    let mut last_closure = f64::INFINITY;
    // The factorised Newton matrix, and whether `reactions` carry their Jacobians at `u`.
    let mut newton_lu = None;
    let mut fresh = false;
    while history.len() < opts.max_iterations {
        let r_abs = r.norm();
        let r_rel = r_abs / norm_ref;
        if !r_abs.is_finite() {
            break;
        }
        if r_abs < opts.tol_abs || (r_rel < opts.tol_rel && last_closure < opts.tol_closure) {
            if !fresh {
                tangents(shaft, films, &u, &mut reactions)?;
            }
            return Ok(NewtonOutcome {
                u_b: u,
                reactions,
                history,
                residual_rel: r_rel,
                residual_abs: r_abs,
            });
        }
        // Whether the matrix is a kept one, not built from the tangents at u.
        let stale = newton_lu.is_some();
        let lu = match newton_lu.take() {
            Some(lu) => lu,
            None => {
                if !fresh {
                    tangents(shaft, films, &u, &mut reactions)?;
                    fresh = true;
                }
                jacobian(shaft, &reactions, opts.film_moments).lu()
            }
        };
        let Some(step) = lu.solve(&(-&r)) else {
            if stale {
                continue; // retry with the tangents at u
            }
            return Err(EquilibriumError::NotConverged {
                iterations: history.len(),
                residual_rel: r_rel,
                last: u.as_slice().to_vec(),
                reason: "singular Newton matrix".into(),
            });
        };
        // Backtrack on film contact (and on a residual blow-up) by halving the relaxation.
        let mut accepted = None;
        let mut w = omega;
        for _ in 0..30 {
            let trial = &u + w * &step;
            match evaluate(shaft, films, &trial, opts.h_floor) {
                Ok(rx) => {
                    let rt = residual(shaft, &trial, &rx, opts.film_moments);
                    if rt.norm().is_finite() && rt.norm() < 10.0 * r_abs.max(opts.tol_abs) {
                        accepted = Some((trial, rx, rt, w));
                        break;
                    }
                }
                Err(EquilibriumError::FilmContact { .. }) | Err(EquilibriumError::Film(_)) => {}
                Err(e) => return Err(e),
            }
            w *= 0.5;
        }
        let Some((trial, rx, rt, w)) = accepted else {
            if stale {
                continue; // the old matrix pointed the wrong way: retry with fresh tangents
            }
            return Err(EquilibriumError::NotConverged {
                iterations: history.len(),
                residual_rel: r_rel,
                last: u.as_slice().to_vec(),
                reason: "no admissible step (film contact along the Newton direction)".into(),
            });
        };
        let closure = (0..nj)
            .map(|i| {
                let c = films.clearance(i);
                (w * step[4 * i] / c)
                    .abs()
                    .max((w * step[4 * i + 2] / c).abs())
            })
            .fold(0.0, f64::max);
        history.push(IterationRecord {
            residual_rel: r_rel,
            residual_abs: r_abs,
            relaxation: w,
            closure,
        });
        let decreased = rt.norm() < r_abs;
        // Keep the matrix while the step did what the relaxed linear model promised, and
        // only far from convergence: the last steps are exact Newton steps, so the final
        // residual is as small as without reuse (quadratic convergence).
        let far = rt.norm() / norm_ref >= 100.0 * opts.tol_rel;
        if opts.reuse_jacobian && far && w == omega && rt.norm() <= (1.0 - 0.5 * w) * r_abs {
            newton_lu = Some(lu);
        }
        omega = if decreased {
            (w * opts.relaxation.growth).min(opts.relaxation.max)
        } else {
            w
        };
        last_closure = closure;
        u = trial;
        reactions = rx;
        r = rt;
        fresh = false;
    }
    let r_abs = r.norm();
    Err(EquilibriumError::NotConverged {
        iterations: history.len(),
        residual_rel: r_abs / norm_ref,
        last: u.as_slice().to_vec(),
        reason: format!("{} iterations without convergence", opts.max_iterations),
    })
}

/// The per-journal film inputs [x, y, S_x, S_y] at `u_b`.
pub fn journal_inputs(shaft: &CondensedShaft, u_b: &DVector<f64>, count: usize) -> Vec<[f64; 4]> {
    (0..count).map(|i| shaft.journal_state(u_b, i)).collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A hardening, cross-coupled film: F = −k (1 + |χ|²) [χ_x + c χ_y, χ_y − c χ_x] · C, with a
    /// tilt term −k_t S that makes the slopes matter, and h_min = 1 − |χ|.
    struct MockFilm {
        k: f64,
        kt: f64,
        c: f64,
        clearance: f64,
    }

    impl JournalFilms for MockFilm {
        fn count(&self) -> usize {
            2
        }
        fn clearance(&self, _: usize) -> f64 {
            self.clearance
        }
        fn reaction(&mut self, _: usize, u: [f64; 4]) -> Result<FilmReaction, EquilibriumError> {
            let (cl, k, c) = (self.clearance, self.k, self.c);
            let f = |u: [f64; 4]| {
                let (xi, eta) = (u[0] / cl, u[1] / cl);
                let g = 1.0 + xi * xi + eta * eta;
                [
                    -k * cl * g * (xi + c * eta) - self.kt * u[2],
                    -k * cl * g * (eta - c * xi) - self.kt * u[3],
                    0.0,
                    0.0,
                ]
            };
            let mut jac = [[0.0; 4]; 4];
            for j in 0..4 {
                let h = if j < 2 { 1e-7 * cl } else { 1e-7 };
                let (mut up, mut um) = (u, u);
                up[j] += h;
                um[j] -= h;
                let (fp, fm) = (f(up), f(um));
                for i in 0..4 {
                    jac[i][j] = (fp[i] - fm[i]) / (2.0 * h);
                }
            }
            let v = f(u);
            let eps = (u[0] * u[0] + u[1] * u[1]).sqrt() / cl;
            Ok(FilmReaction {
                force: [v[0], v[1]],
                moment: [0.0, 0.0],
                jacobian: jac,
                h_min: 1.0 - eps,
            })
        }
    }

    fn toy_shaft() -> CondensedShaft {
        // Two journals joined by a soft spring in x and y, rotations held by springs; the
        // slopes follow the journal translations through A.
        let mut k_c = DMatrix::zeros(8, 8);
        for &(a, b) in &[(0usize, 4usize), (2, 6)] {
            k_c[(a, a)] += 1e4;
            k_c[(b, b)] += 1e4;
            k_c[(a, b)] -= 1e4;
            k_c[(b, a)] -= 1e4;
        }
        for d in [1, 3, 5, 7] {
            k_c[(d, d)] = 10.0;
        }
        let f_c = DVector::from_column_slice(&[0.0, 0.0, 20.0, 0.0, 5.0, 0.0, 40.0, 0.0]);
        let mut a = DMatrix::zeros(4, 8);
        a[(0, 0)] = -2.0; // S_x,1 = 2 (x_2 − x_1) per metre of span, say
        a[(0, 4)] = 2.0;
        a[(2, 0)] = -2.0;
        a[(2, 4)] = 2.0;
        a[(1, 2)] = -2.0;
        a[(1, 6)] = 2.0;
        a[(3, 2)] = -2.0;
        a[(3, 6)] = 2.0;
        CondensedShaft {
            k_c,
            f_c: f_c.clone(),
            a,
            s0: DVector::zeros(4),
            f_ext_norm: f_c.norm(),
        }
    }

    fn film() -> MockFilm {
        MockFilm {
            k: 1e6,
            kt: 50.0,
            c: 0.8,
            clearance: 50e-6,
        }
    }

    #[test]
    fn converges_to_the_balanced_state() {
        let shaft = toy_shaft();
        let mut films = film();
        let out = solve(
            &shaft,
            &mut films,
            DVector::zeros(8),
            &NewtonOptions::default(),
        )
        .unwrap();
        assert!(out.residual_rel < 1e-5);
        // Independent check: the residual recomputed from scratch.
        let rx: Vec<_> = (0..2)
            .map(|i| {
                films
                    .reaction(i, journal_inputs(&shaft, &out.u_b, 2)[i])
                    .unwrap()
            })
            .collect();
        let r = residual(&shaft, &out.u_b, &rx, false);
        assert!(r.norm() / shaft.f_ext_norm < 1e-5, "{r}");
        // The journals really moved into the clearance (not a trivial answer).
        assert!(out.u_b[2].abs() > 1e-6 && out.u_b[6].abs() > 1e-6);
    }

    #[test]
    fn fixed_relaxation_is_linear_and_adaptive_is_faster() {
        let shaft = toy_shaft();
        // Exact Newton steps (a kept, older matrix may overshoot and beat the bound below).
        let fixed = NewtonOptions {
            relaxation: Relaxation::fixed(0.4),
            reuse_jacobian: false,
            ..NewtonOptions::default()
        };
        let slow = solve(&shaft, &mut film(), DVector::zeros(8), &fixed).unwrap();
        let fast = solve(
            &shaft,
            &mut film(),
            DVector::zeros(8),
            &NewtonOptions::default(),
        )
        .unwrap();
        // ω = 0.4 contracts the error by at most 0.6 a step: ≥ ln(1e-5)/ln(0.6) ≈ 22 steps.
        assert!(slow.history.len() >= 20, "{}", slow.history.len());
        assert!(slow
            .history
            .iter()
            .all(|h| (h.relaxation - 0.4).abs() < 1e-15));
        assert!(fast.history.len() < slow.history.len());
        assert!((&slow.u_b - &fast.u_b).norm() < 1e-4 * slow.u_b.norm());
    }

    /// Counts the evaluations of a film model.
    struct Counting<F> {
        inner: F,
        reactions: usize,
    }

    impl<F: JournalFilms> JournalFilms for Counting<F> {
        fn count(&self) -> usize {
            self.inner.count()
        }
        fn clearance(&self, i: usize) -> f64 {
            self.inner.clearance(i)
        }
        fn reaction(&mut self, i: usize, u: [f64; 4]) -> Result<FilmReaction, EquilibriumError> {
            self.reactions += 1;
            self.inner.reaction(i, u)
        }
    }

    #[test]
    fn kept_newton_matrix_saves_tangents_and_reaches_the_same_state() {
        let shaft = toy_shaft();
        let every = NewtonOptions {
            reuse_jacobian: false,
            ..NewtonOptions::default()
        };
        let mut a = Counting {
            inner: film(),
            reactions: 0,
        };
        let mut b = Counting {
            inner: film(),
            reactions: 0,
        };
        let exact = solve(&shaft, &mut a, DVector::zeros(8), &every).unwrap();
        let kept = solve(&shaft, &mut b, DVector::zeros(8), &NewtonOptions::default()).unwrap();
        // The default trait methods make every force and tangent a full reaction: the kept
        // matrix needs fewer tangents (2 journals each) for at most a few more forces.
        let (n_exact, n_kept) = (exact.history.len(), kept.history.len());
        assert!(
            b.reactions < a.reactions,
            "{} vs {}",
            b.reactions,
            a.reactions
        );
        assert!(n_kept <= n_exact + 3, "{n_kept} vs {n_exact}");
        assert!((&exact.u_b - &kept.u_b).norm() < 1e-4 * exact.u_b.norm());
        // The returned reactions carry their Jacobians at the final state.
        let inputs = journal_inputs(&shaft, &kept.u_b, 2);
        for (i, r) in kept.reactions.iter().enumerate() {
            assert_eq!(r.jacobian, film().reaction(i, inputs[i]).unwrap().jacobian);
        }
    }

    #[test]
    fn contact_steps_are_backtracked_not_taken() {
        // A load far beyond what the mock film carries at ε < 1 with its floor: the solver must
        // stop with a typed error, never return a state with h ≤ floor.
        let mut shaft = toy_shaft();
        shaft.f_c *= 1e4;
        shaft.f_ext_norm *= 1e4;
        let opts = NewtonOptions {
            max_iterations: 50,
            ..NewtonOptions::default()
        };
        match solve(&shaft, &mut film(), DVector::zeros(8), &opts) {
            Ok(out) => assert!(out.reactions.iter().all(|r| r.h_min > opts.h_floor)),
            Err(EquilibriumError::NotConverged { last, .. }) => assert_eq!(last.len(), 8),
            Err(e) => panic!("unexpected error {e}"),
        }
    }
}
