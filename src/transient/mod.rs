//! Nonlinear transient of the flexible rotor on its finite-length Reynolds films: journal
//! orbits in time, oil whirl growing into a limit cycle, unbalance orbits, run-up cascades.
//!
//! # Equations
//! The shaft is the Craig–Bampton model of the dynamics code ([`crate::dynamics::DynamicModel`],
//! x and y of every journal retained, fixed-interface modes and residual vectors), written
//! as a perturbation r of the coupled static equilibrium q_s at end load F and speed Ω
//! (gravity and the end load are in q_s; src/equilibrium), q = q_s + T r:
//!
//! M r̈ + (C₀ + Ω G) ṙ + K₀ r = Σ_i L_iᵀ W [f_i(y_i, ẏ_i) − f_i(y_s,i, 0)] + Tᵀ f_u(t),
//!
//! * M, K₀, C₀, G = Tᵀ(·)T: mass, shaft (+ linear supports) stiffness and damping,
//!   gyroscopic matrix (per rad/s);
//! * y_i = y_s,i + D_i r = [x, y, S_x, S_y] of journal i (centre displacement and the
//!   centreline slopes of eq. 4), ẏ_i = D_i ṙ;
//! * f_i = [F_x, F_y, M_φx, M_φy]: the film force and moment of eq. 11 from the finite-length
//!   Reynolds solve (eqs. 7–10) at the journal's current position, inclination **and their
//!   rates** — the squeeze term 2 ∂H/∂t of eq. 9 with
//!   ∂H/∂t = −(ẋ/C + (L_b/C) Ṡ_x z*) cos θ − (ẏ/C + (L_b/C) Ṡ_y z*) sin θ —
//!   with the rig's cavitation model (half-Sommerfeld as the paper, or Reynolds);
//! * L_i: rows of T at x, y, φx, φy of the journal node (moments act on the section
//!   rotations as in the coupled equilibrium); W = diag(1, 1, 1, 1), or diag(1, 1, 0, 0)
//!   without film moments (the paper's eq. 3); the static state is solved with the same
//!   choice, so r = 0 is an exact equilibrium of the reduced model;
//! * f_u: unbalance U = m e at node n, angle β: F_x = U Ω² cos(Ωt + β),
//!   F_y = U Ω² sin(Ωt + β) (the convention of [`crate::dynamics::unbalance`]).
//!
//! # Integrator
//! HHT-α ([`IntegratorOptions::alpha`], α ∈ [−1/3, 0], γ = ½ − α, β = ¼(1 − α)²) on a fixed
//! grid of N steps per revolution (h = 2π/(ΩN), default N = 64). α = 0 (the default) is
//! Newmark's average-acceleration (trapezoidal) rule: second order, unconditionally stable,
//! no numerical damping — so stability thresholds are the films' own — and, on a linear
//! undamped model, it conserves the discrete energy ½ṙᵀMṙ + ½rᵀK₀r exactly (to the Newton
//! tolerance); its only error there is a period elongation (ωh)²/12. Each step solves the
//! nonlinear residual by Newton's method with the iteration matrix
//!
//! J = M/(βh²) + (1 + α)[(C₀ + ΩG − G_v) γ/(βh) + K₀ − G_d],
//! G_d = Σ L_iᵀ W (∂f_i/∂y) D_i, G_v = Σ L_iᵀ W (∂f_i/∂ẏ) D_i,
//!
//! from the films' exact tangents (displacement and velocity derivatives of the discrete
//! Reynolds model, [`crate::film::FilmSolver::jacobian`]), computed at the predictor and
//! refreshed every [`IntegratorOptions::tangent_refresh`] iterations (a modified Newton
//! iteration; the converged state does not depend on it). A step whose Newton iteration
//! does not converge is halved (up to [`IntegratorOptions::max_halvings`] times).
//!
//! # Contact
//! A film whose minimum (tilted edges included) falls to
//! [`IntegratorOptions::contact_h_min`] of the clearance ends the run with
//! [`TransientError::FilmContact`] — time, revolution, journal, h_min and where — never a NaN.
//!
//! # Outputs
//! [`Trace`]: journal-centre orbits in their clearances, h_min, disk orbits, per step;
//! [`Spectrum`]: full spectra of the last revolutions with peaks in multiples of 1X;
//! [`run_up`]: a cascade of steady runs (waterfall).

pub mod error;
pub mod integrator;
pub mod model;
pub mod run;
pub mod spectrum;
pub mod trace;

pub use error::TransientError;
pub use integrator::{Counters, IntegratorOptions, Kick, Simulation};
pub use model::{OutputNode, TransientJournal, TransientModel, DEFAULT_MODES};
pub use run::{
    disk_unbalances, orbit_radius, run_up, static_state, steady_run, CascadeRow, RunOptions,
    SteadyRun,
};
pub use spectrum::{orbit_spectrum, synchronous_harmonic, Peak, Spectrum};
pub use trace::{JournalTrace, NodeTrace, Trace};
