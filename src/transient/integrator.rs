//! The implicit time stepper: HHT-α (α = 0: Newmark's average acceleration, the trapezoidal
//! rule) with Newton iterations on the film tangent, fixed steps per revolution and step
//! halving when a step does not converge. See the module docs of [`crate::transient`].

use nalgebra::{DMatrix, DVector};
use serde::{Deserialize, Serialize};

use super::error::{invalid, TransientError};
use super::model::{TransientModel, UnbalanceLoad};
use super::trace::Trace;
use crate::dynamics::Unbalance;
use crate::film::{FilmError, FilmMinimum, FilmSolver};

/// Controls of the time integration.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct IntegratorOptions {
    /// Fixed time steps per revolution, h = 2π / (Ω N) (≥ 16; default 64).
    pub steps_per_revolution: usize,
    /// HHT-α parameter in [−1/3, 0]: 0 (default) is the trapezoidal rule (no numerical
    /// damping, discrete energy conserved on linear undamped models); negative values damp
    /// the highest frequencies.
    pub alpha: f64,
    /// Newton stops when the largest node displacement of the update is below this
    /// fraction of the smallest clearance (default 1e-8).
    pub tolerance: f64,
    /// Newton iterations per step before the step is halved (default 10).
    pub max_iterations: usize,
    /// Step halvings allowed before the run fails (default 5).
    pub max_halvings: usize,
    /// Film contact: the run ends when h_min/C falls to this (default 0.02).
    pub contact_h_min: f64,
    /// Iterations on one film tangent before it is recomputed within a step (default 3).
    pub tangent_refresh: usize,
    /// Include the gyroscopic matrix Ω G (default true).
    pub gyroscopics: bool,
}

impl Default for IntegratorOptions {
    fn default() -> Self {
        Self {
            steps_per_revolution: 64,
            alpha: 0.0,
            tolerance: 1e-8,
            max_iterations: 10,
            max_halvings: 5,
            contact_h_min: 0.02,
            tangent_refresh: 3,
            gyroscopics: true,
        }
    }
}

impl IntegratorOptions {
    fn validate(&self) -> Result<(), TransientError> {
        if self.steps_per_revolution < 16 || self.steps_per_revolution > 100_000 {
            return Err(invalid(
                "steps per revolution",
                format!("{} (allowed 16–100000)", self.steps_per_revolution),
            ));
        }
        if !(-1.0 / 3.0 - 1e-12..=0.0).contains(&self.alpha) {
            return Err(invalid("alpha", format!("{} not in [−1/3, 0]", self.alpha)));
        }
        if !(self.tolerance > 0.0 && self.tolerance < 1e-2) {
            return Err(invalid(
                "tolerance",
                format!("{} not in (0, 0.01)", self.tolerance),
            ));
        }
        if !(self.contact_h_min > 0.0 && self.contact_h_min < 0.5) {
            return Err(invalid(
                "contact h_min",
                format!("{} not in (0, 0.5)", self.contact_h_min),
            ));
        }
        if self.max_iterations == 0 || self.tangent_refresh == 0 {
            return Err(invalid("iterations", "must be ≥ 1"));
        }
        Ok(())
    }
}

/// Work counters of a run.
#[derive(Debug, Clone, Copy, Default, PartialEq, Serialize)]
pub struct Counters {
    /// Accepted steps (including sub-steps of halved steps).
    pub steps: usize,
    /// Newton iterations.
    pub iterations: usize,
    /// Film force solves (one per journal and iteration).
    pub film_solves: usize,
    /// Film tangents (solve + 8 right-hand sides).
    pub film_tangents: usize,
    /// Steps that had to be halved.
    pub halvings: usize,
}

/// An impulsive kick: a velocity jump Δṙ = M⁻¹ Tᵀ P from an impulse P (N·s) at one node or
/// at every journal.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Kick {
    /// Impulse magnitude, N·s.
    pub impulse_n_s: f64,
    /// Direction, degrees from +x towards +y.
    pub direction_deg: f64,
    /// The node it acts at; `None`: every journal gets the same impulse.
    pub node: Option<usize>,
}

/// Why one step attempt failed (the stepper halves the step and retries).
#[derive(Debug, Clone)]
enum StepFailure {
    Contact { journal: usize, min: FilmMinimum },
    Film { journal: usize, error: FilmError },
    Diverged(String),
}

/// The film loads at one trial state.
struct FilmLoads {
    /// Σ Lᵀ W (f − f_s).
    g: DVector<f64>,
    /// ∂g/∂r and ∂g/∂ṙ when asked for.
    tangent: Option<(DMatrix<f64>, DMatrix<f64>)>,
}

/// A running transient: the model, one film solver per journal, the state and the trace.
pub struct Simulation {
    model: TransientModel,
    solvers: Vec<FilmSolver>,
    opts: IntegratorOptions,
    omega: f64,
    unbalance: Vec<UnbalanceLoad>,
    /// Structural damping plus Ω G.
    damping: DMatrix<f64>,
    t: f64,
    r: DVector<f64>,
    v: DVector<f64>,
    a: DVector<f64>,
    /// D ṙ + K r − g − f at the current state (the HHT-α history term).
    rest: DVector<f64>,
    length_scale: f64,
    counters: Counters,
    trace: Trace,
}

impl Simulation {
    /// A simulation of `model` spinning at `speed_rpm` with `unbalances`, at rest in its
    /// static equilibrium (r = 0, ṙ = 0) at t = 0. `speed_rpm` must equal the model's
    /// static-state speed when it has films (the films were balanced at that speed).
    pub fn new(
        model: TransientModel,
        speed_rpm: f64,
        unbalances: &[Unbalance],
        opts: IntegratorOptions,
    ) -> Result<Self, TransientError> {
        opts.validate()?;
        if !(speed_rpm.is_finite() && speed_rpm > 0.0) {
            return Err(invalid(
                "speed",
                format!("{speed_rpm} rpm must be positive"),
            ));
        }
        if !model.journals.is_empty() && (speed_rpm - model.speed_rpm).abs() > 1e-9 * speed_rpm {
            return Err(invalid(
                "speed",
                format!(
                    "{speed_rpm} rpm differs from the static state's {} rpm",
                    model.speed_rpm
                ),
            ));
        }
        let solvers = model
            .journals
            .iter()
            .map(|j| {
                FilmSolver::new(&j.bearing).map_err(|source| TransientError::Film {
                    journal: j.name.clone(),
                    source,
                })
            })
            .collect::<Result<Vec<_>, _>>()?;
        let omega = crate::units::rpm_to_rad_s(speed_rpm);
        let damping = if opts.gyroscopics {
            &model.damping + &model.gyroscopic * omega
        } else {
            model.damping.clone()
        };
        let m = model.size();
        let length_scale = model
            .journals
            .iter()
            .map(|j| j.bearing.clearance_m)
            .fold(f64::INFINITY, f64::min);
        let unbalance = model.unbalance_loads(unbalances)?;
        let trace = Trace::new(&model, speed_rpm);
        let mut sim = Self {
            model,
            solvers,
            opts,
            omega,
            unbalance,
            damping,
            t: 0.0,
            r: DVector::zeros(m),
            v: DVector::zeros(m),
            a: DVector::zeros(m),
            rest: DVector::zeros(m),
            length_scale,
            counters: Counters::default(),
            trace,
        };
        sim.refresh_acceleration()?;
        sim.record();
        Ok(sim)
    }

    /// The model.
    pub fn model(&self) -> &TransientModel {
        &self.model
    }

    /// Simulated time, s.
    pub fn time_s(&self) -> f64 {
        self.t
    }

    /// Revolutions since t = 0.
    pub fn revolutions(&self) -> f64 {
        self.t * self.omega / std::f64::consts::TAU
    }

    /// The time step of the fixed grid, s.
    pub fn step_s(&self) -> f64 {
        std::f64::consts::TAU / (self.omega * self.opts.steps_per_revolution as f64)
    }

    /// The reduced state (r, ṙ).
    pub fn state(&self) -> (&DVector<f64>, &DVector<f64>) {
        (&self.r, &self.v)
    }

    /// Sets the reduced state (r, ṙ), e.g. a displaced start of a linear model.
    pub fn set_state(&mut self, r: DVector<f64>, v: DVector<f64>) -> Result<(), TransientError> {
        let m = self.model.size();
        if r.len() != m || v.len() != m || r.iter().chain(v.iter()).any(|x| !x.is_finite()) {
            return Err(invalid("state", format!("needs {m} finite coordinates")));
        }
        self.r = r;
        self.v = v;
        self.refresh_acceleration()
    }

    /// The work counters so far.
    pub fn counters(&self) -> Counters {
        self.counters
    }

    /// The recorded samples (one per fixed step).
    pub fn trace(&self) -> &Trace {
        &self.trace
    }

    /// Takes the trace out, leaving an empty one (same layout) to continue recording into.
    pub fn take_trace(&mut self) -> Trace {
        let fresh = Trace::new(&self.model, self.trace.speed_rpm);
        std::mem::replace(&mut self.trace, fresh)
    }

    /// Applies an impulsive kick (velocity jump), then continues from there.
    pub fn kick(&mut self, kick: &Kick) -> Result<(), TransientError> {
        if !(kick.impulse_n_s.is_finite() && kick.direction_deg.is_finite()) {
            return Err(invalid("kick", "impulse and direction must be finite"));
        }
        let (c, s) = (
            kick.direction_deg.to_radians().cos(),
            kick.direction_deg.to_radians().sin(),
        );
        let mut p = DVector::zeros(self.model.size());
        let nodes: Vec<usize> = match kick.node {
            Some(n) if n < self.model.n_nodes() => vec![n],
            Some(n) => return Err(invalid("kick node", format!("{n} beyond the mesh"))),
            None => self.model.journals.iter().map(|j| j.node).collect(),
        };
        if nodes.is_empty() {
            return Err(invalid("kick", "the model has no journals: give a node"));
        }
        for n in nodes {
            let xy = self.model.node_xy.rows(2 * n, 2);
            p += xy.row(0).transpose() * (kick.impulse_n_s * c);
            p += xy.row(1).transpose() * (kick.impulse_n_s * s);
        }
        let dv = self
            .model
            .mass
            .clone()
            .cholesky()
            .ok_or_else(|| invalid("model", "mass matrix not positive definite"))?
            .solve(&p);
        self.v += dv;
        self.refresh_acceleration()
    }

    /// Integrates `revolutions` more revolutions (rounded to whole steps), recording every
    /// step; `progress` is called after each step with the fraction done and may return
    /// `false` to stop early (the state stays consistent).
    pub fn advance(
        &mut self,
        revolutions: f64,
        progress: &mut dyn FnMut(f64) -> bool,
    ) -> Result<(), TransientError> {
        if !(revolutions.is_finite() && revolutions >= 0.0) {
            return Err(invalid("revolutions", format!("{revolutions}")));
        }
        let n = (revolutions * self.opts.steps_per_revolution as f64).round() as usize;
        let h = self.step_s();
        for k in 0..n {
            self.advance_step(h, 0)?;
            self.record();
            if !progress((k + 1) as f64 / n as f64) {
                break;
            }
        }
        Ok(())
    }

    /// One step of size h, halved recursively up to `max_halvings` times on failure.
    fn advance_step(&mut self, h: f64, depth: usize) -> Result<(), TransientError> {
        match self.try_step(h) {
            Ok(()) => Ok(()),
            Err(fail) if depth < self.opts.max_halvings => {
                let _ = fail;
                self.counters.halvings += 1;
                self.advance_step(0.5 * h, depth + 1)?;
                self.advance_step(0.5 * h, depth + 1)
            }
            Err(fail) => Err(self.failure_error(fail, depth)),
        }
    }

    fn failure_error(&self, fail: StepFailure, halvings: usize) -> TransientError {
        let revolution = self.revolutions();
        match fail {
            StepFailure::Contact { journal, min } => self.contact_error(journal, min),
            StepFailure::Film { journal, error } => TransientError::Film {
                journal: self.model.journals[journal].name.clone(),
                source: error,
            },
            StepFailure::Diverged(reason) => TransientError::NotConverged {
                time_s: self.t,
                revolution,
                halvings,
                reason,
            },
        }
    }

    fn contact_error(&self, journal: usize, min: FilmMinimum) -> TransientError {
        let j = &self.model.journals[journal];
        TransientError::FilmContact {
            journal: j.name.clone(),
            time_s: self.t,
            revolution: self.revolutions(),
            h_min: min.h_min.max(0.0),
            theta_deg: min.theta_rad.to_degrees(),
            z_mm: min.z_star * j.bearing.length_m * 1e3,
        }
    }

    /// The unbalance load Tᵀ f_u at time t.
    fn external(&self, t: f64) -> DVector<f64> {
        let mut f = DVector::zeros(self.model.size());
        let w2 = self.omega * self.omega;
        for (fx, fy, beta) in &self.unbalance {
            let ph = self.omega * t + beta;
            f.axpy(w2 * ph.cos(), fx, 1.0);
            f.axpy(w2 * ph.sin(), fy, 1.0);
        }
        f
    }

    /// Film loads g(r, ṙ) and optionally their tangents.
    fn film_loads(
        &mut self,
        r: &DVector<f64>,
        v: &DVector<f64>,
        tangent: bool,
    ) -> Result<FilmLoads, StepFailure> {
        let m = self.model.size();
        let mut g = DVector::zeros(m);
        let mut tan = tangent.then(|| (DMatrix::zeros(m, m), DMatrix::zeros(m, m)));
        let used = if self.model.film_moments { 4 } else { 2 };
        for (i, j) in self.model.journals.iter().enumerate() {
            let state = j.state(r, v);
            let min = state.min_film(&j.bearing);
            if min.h_min.is_nan() || min.h_min <= self.opts.contact_h_min {
                return Err(StepFailure::Contact { journal: i, min });
            }
            let fail = |error: FilmError| match error {
                FilmError::FilmContact { .. } | FilmError::EccentricityTooLarge { .. } => {
                    StepFailure::Contact { journal: i, min }
                }
                error => StepFailure::Film { journal: i, error },
            };
            let solver = &mut self.solvers[i];
            let (sol, jac) = if tangent {
                self.counters.film_tangents += 1;
                let (s, jac) = solver.jacobian(&state, self.omega).map_err(fail)?;
                (s, Some(jac))
            } else {
                self.counters.film_solves += 1;
                (solver.solve(&state, self.omega).map_err(fail)?, None)
            };
            let f = [
                sol.force_n[0],
                sol.force_n[1],
                sol.moment_nm[0],
                sol.moment_nm[1],
            ];
            let mut df = DVector::zeros(4);
            for k in 0..used {
                df[k] = f[k] - j.static_reaction[k];
            }
            g += j.l.transpose() * df;
            if let (Some((gd, gv)), Some(jac)) = (tan.as_mut(), jac) {
                let mut jd = DMatrix::zeros(4, 4);
                let mut jv = DMatrix::zeros(4, 4);
                for p in 0..used {
                    for q in 0..4 {
                        jd[(p, q)] = jac.displacement[p][q];
                        jv[(p, q)] = jac.velocity[p][q];
                    }
                }
                let lt = j.l.transpose();
                *gd += &lt * (jd * &j.d);
                *gv += &lt * (jv * &j.d);
            }
        }
        Ok(FilmLoads { g, tangent: tan })
    }

    /// a = M⁻¹ (f + g − D ṙ − K r) and the history term at the current state.
    fn refresh_acceleration(&mut self) -> Result<(), TransientError> {
        let (r, v) = (self.r.clone(), self.v.clone());
        let loads = self
            .film_loads(&r, &v, false)
            .map_err(|f| self.failure_error(f, 0))?;
        let f = self.external(self.t);
        self.rest = &self.damping * &v + &self.model.stiffness * &r - &loads.g - f;
        let chol = self
            .model
            .mass
            .clone()
            .cholesky()
            .ok_or_else(|| invalid("model", "mass matrix not positive definite"))?;
        self.a = chol.solve(&(-&self.rest));
        Ok(())
    }

    /// One HHT-α step of size h with Newton iterations; on success the state advances.
    fn try_step(&mut self, h: f64) -> Result<(), StepFailure> {
        let alpha = self.opts.alpha;
        let gamma = 0.5 - alpha;
        let beta = 0.25 * (1.0 - alpha).powi(2);
        let (r0, v0, a0) = (self.r.clone(), self.v.clone(), self.a.clone());
        let kinematics = |r1: &DVector<f64>| {
            let dr = r1 - &r0;
            let a1 = &dr / (beta * h * h) - &v0 / (beta * h) - &a0 * (0.5 / beta - 1.0);
            let v1 = &v0 + (&a0 * (1.0 - gamma) + &a1 * gamma) * h;
            (v1, a1)
        };
        let f1 = self.external(self.t + h);
        let mut r1 = &r0 + &v0 * h + &a0 * (0.5 * h * h);
        let mut lu = None;
        let mut since_tangent = 0;
        // Newton's length scale: the clearance, or (no films) the motion's own size.
        let scale = if self.length_scale.is_finite() {
            self.length_scale
        } else {
            self.model
                .max_displacement(&r0)
                .max(self.model.max_displacement(&r1))
                .max(1e-300)
        };
        for _ in 0..self.opts.max_iterations {
            self.counters.iterations += 1;
            let (v1, a1) = kinematics(&r1);
            let refresh = lu.is_none() || since_tangent >= self.opts.tangent_refresh;
            let loads = self.film_loads(&r1, &v1, refresh && !self.model.journals.is_empty())?;
            let res = &self.model.mass * &a1
                + (&self.damping * &v1 + &self.model.stiffness * &r1 - &loads.g - &f1)
                    * (1.0 + alpha)
                - &self.rest * alpha;
            if refresh {
                let cv = gamma / (beta * h);
                let mut j = &self.model.mass / (beta * h * h)
                    + (&self.damping * cv + &self.model.stiffness) * (1.0 + alpha);
                if let Some((gd, gv)) = &loads.tangent {
                    j -= (gd + gv * cv) * (1.0 + alpha);
                }
                lu = Some(j.lu());
                since_tangent = 0;
            }
            since_tangent += 1;
            let dr = lu
                .as_ref()
                .and_then(|l| l.solve(&res))
                .ok_or_else(|| StepFailure::Diverged("singular iteration matrix".into()))?;
            r1 -= &dr;
            let size = self.model.max_displacement(&dr);
            if !size.is_finite() {
                return Err(StepFailure::Diverged("non-finite Newton update".into()));
            }
            if size <= self.opts.tolerance * scale {
                let (v1, a1) = kinematics(&r1);
                // The converged state must be clear of contact.
                for (i, j) in self.model.journals.iter().enumerate() {
                    let min = j.state(&r1, &v1).min_film(&j.bearing);
                    if min.h_min.is_nan() || min.h_min <= self.opts.contact_h_min {
                        return Err(StepFailure::Contact { journal: i, min });
                    }
                }
                // History term at the new state: g is linear in the last (tiny) update.
                let g = match &loads.tangent {
                    Some((gd, gv)) => &loads.g - (gd + gv * (gamma / (beta * h))) * &dr,
                    None => loads.g,
                };
                self.rest = &self.damping * &v1 + &self.model.stiffness * &r1 - g - &f1;
                self.r = r1;
                self.v = v1;
                self.a = a1;
                self.t += h;
                self.counters.steps += 1;
                return Ok(());
            }
        }
        Err(StepFailure::Diverged(format!(
            "Newton did not converge in {} iterations",
            self.opts.max_iterations
        )))
    }

    fn record(&mut self) {
        let (r, t) = (&self.r, self.t);
        self.trace.push(&self.model, t, r, &self.v);
    }
}
