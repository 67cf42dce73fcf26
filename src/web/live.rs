//! The live coupled solve of the page: a [`LiveSession`] runs in the Web Worker
//! (www/worker.js), holds the default rig, its film solvers and the last converged state for
//! warm starts, and returns a [`LiveState`] — everything the charts need, in plain numbers.
//!
//! The session is rebuilt (rig and films) only when the cavitation model or the film grid
//! changes; load and speed changes reuse it and warm-start from the last converged state.

use serde::{Deserialize, Serialize};
use wasm_bindgen::prelude::*;

use crate::equilibrium::{
    BearingState, EquilibriumError, EquilibriumState, HydrodynamicFilms, PointOptions, Rig,
};
use crate::film::{Bearing, Cavitation, Grid, JournalState};
use crate::rotor::{RotorModel, SupportKind};

/// Film grids the page offers for the live solve, coarsest first (N_θ × N_z). The last is
/// the production grid of the database ([`Grid::DEFAULT`]).
pub const LIVE_GRIDS: [(usize, usize); 4] = [(36, 9), (48, 11), (60, 13), (72, 15)];

/// The live grid used unless the URL says otherwise.
pub const DEFAULT_LIVE_GRID: (usize, usize) = (48, 11);

/// Cavitation model names as the page spells them (the CLI spelling).
pub const CAVITATION_MODELS: [&str; 2] = Cavitation::NAMES;

/// Why a live request failed.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum LiveError {
    /// A control value the session does not accept.
    #[error("{0}")]
    Invalid(String),
    /// The coupled solve failed (contact, non-convergence, model).
    #[error(transparent)]
    Equilibrium(#[from] EquilibriumError),
}

/// One journal at the live state, with what the charts derive from it.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct LiveBearing {
    /// Support name (J1 …).
    pub name: String,
    /// Bearing centre z, m.
    pub z_m: f64,
    /// Radial clearance C, m.
    pub clearance_m: f64,
    /// Bearing length L_b, m.
    pub length_m: f64,
    /// ε (eq. 5).
    pub eccentricity: f64,
    /// φ, rad (eq. 5).
    pub attitude_rad: f64,
    /// γ, rad (eq. 5).
    pub inclination_rad: f64,
    /// α, rad (eq. 5).
    pub inclination_azimuth_rad: f64,
    /// q_r = (L_b / 2C) tan γ (eq. 6).
    pub q_r: f64,
    /// ξ = x/C of the journal centre.
    pub xi: f64,
    /// η = y/C (downward).
    pub eta: f64,
    /// k_x = (L_b/C) S_x (eq. 7 as in the coordinate rules).
    pub kx: f64,
    /// k_y = (L_b/C) S_y.
    pub ky: f64,
    /// Film force on the journal [F_x, F_y], N (eq. 11).
    pub force_n: [f64; 2],
    /// Film moments [M_φx, M_φy], N·m.
    pub moment_nm: [f64; 2],
    /// p_max, Pa.
    pub pressure_max_pa: f64,
    /// h_min, m.
    pub film_min_m: f64,
    /// Where h_min is: θ (deg, [0, 360)) and z* (eq. 8).
    pub film_min_at: [f64; 2],
    /// K (N/m), row-major (eq. 16).
    pub k: [[f64; 2]; 2],
    /// C (N·s/m), row-major (eq. 16).
    pub c: [[f64; 2]; 2],
    /// Pressure field, Pa, N_θ × N_z, entry `i·N_z + j` = p(θ_i, z*_j) (film solver layout).
    pub pressure_pa: Vec<f64>,
}

impl LiveBearing {
    /// A converged journal state `b` of the film bearing `fb`, with the page's derived
    /// quantities (centre and slopes in clearance units, where h_min is).
    pub fn new(b: &BearingState, fb: &Bearing) -> Self {
        let (c, l) = (fb.clearance_m, fb.length_m);
        let (xi, eta) = (
            b.eccentricity * b.attitude_rad.cos(),
            b.eccentricity * b.attitude_rad.sin(),
        );
        let t = b.inclination_rad.tan();
        let (s_x, s_y) = (
            t * b.inclination_azimuth_rad.cos(),
            t * b.inclination_azimuth_rad.sin(),
        );
        let min = JournalState::from_cartesian(xi, eta, s_x, s_y).min_film(fb);
        LiveBearing {
            name: b.name.clone(),
            z_m: b.z_m,
            clearance_m: c,
            length_m: l,
            eccentricity: b.eccentricity,
            attitude_rad: b.attitude_rad,
            inclination_rad: b.inclination_rad,
            inclination_azimuth_rad: b.inclination_azimuth_rad,
            q_r: b.q_r,
            xi,
            eta,
            kx: l / c * s_x,
            ky: l / c * s_y,
            force_n: b.force_n,
            moment_nm: b.moment_nm,
            pressure_max_pa: b.pressure_max_pa,
            film_min_m: b.film_min_m,
            film_min_at: [min.theta_rad.to_degrees(), min.z_star],
            k: b.k,
            c: b.c,
            pressure_pa: b.pressure_pa.clone().unwrap_or_default(),
        }
    }

    /// M_r = √(ε² + (λ q_r)²) of eq. 6 for any λ.
    pub fn m_r(&self, lambda: f64) -> f64 {
        crate::database::flexible_deformation_index(self.eccentricity, self.q_r, lambda)
    }

    /// T_r(K) = K_xx + K_yy (paper §3.1), N/m.
    pub fn trace_k(&self) -> f64 {
        self.k[0][0] + self.k[1][1]
    }
}

/// A converged live point as the worker returns it to the page.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct LiveState {
    /// End load F, N.
    pub load_n: f64,
    /// Speed Ω, rpm.
    pub speed_rpm: f64,
    /// Always true (failures are errors).
    pub converged: bool,
    /// Newton iterations.
    pub iterations: usize,
    /// r_rel of eq. 14.
    pub residual_rel: f64,
    /// ‖R_f‖ (N, N·m mixed).
    pub residual_abs: f64,
    /// Whether this solve started from the previous converged state.
    pub warm: bool,
    /// Cavitation model name.
    pub cavitation: String,
    /// Film grid [N_θ, N_z].
    pub grid: [usize; 2],
    /// Per journal.
    pub bearings: Vec<LiveBearing>,
    /// Shaft nodes: z (m).
    pub node_z_m: Vec<f64>,
    /// Static deflection x (m) per node.
    pub x_m: Vec<f64>,
    /// Static deflection y (m, downward) per node.
    pub y_m: Vec<f64>,
    /// Global balance [ΣF_x, ΣF_y, ΣM_xz, ΣM_yz] (N, N·m).
    pub balance: [f64; 4],
}

impl LiveState {
    /// Converts a converged equilibrium of `rig` (which holds the bearing geometry).
    pub fn from_equilibrium(
        rig: &Rig,
        s: &EquilibriumState,
        warm: bool,
        cavitation: &str,
        grid: Grid,
    ) -> LiveState {
        let bearings = s
            .bearings
            .iter()
            .zip(&rig.system.bearings)
            .map(|(b, fb)| LiveBearing::new(b, fb))
            .collect();
        LiveState {
            load_n: s.load_n,
            speed_rpm: s.speed_rpm,
            converged: s.converged,
            iterations: s.iterations,
            residual_rel: s.residual_rel,
            residual_abs: s.residual_abs,
            warm,
            cavitation: cavitation.to_string(),
            grid: [grid.n_theta, grid.n_z],
            bearings,
            node_z_m: s.deflection.iter().map(|d| d.z_m).collect(),
            x_m: s.deflection.iter().map(|d| d.x_m).collect(),
            y_m: s.deflection.iter().map(|d| d.y_m).collect(),
            balance: s.balance,
        }
    }
}

/// Checks a cavitation model name.
pub fn parse_cavitation(name: &str) -> Result<Cavitation, LiveError> {
    name.parse()
        .map_err(|e: crate::film::UnknownCavitation| LiveError::Invalid(e.to_string()))
}

/// Checks a live grid: one of [`LIVE_GRIDS`].
pub fn check_live_grid(n_theta: usize, n_z: usize) -> Result<Grid, LiveError> {
    if LIVE_GRIDS.contains(&(n_theta, n_z)) {
        Ok(Grid::new(n_theta, n_z))
    } else {
        Err(LiveError::Invalid(format!(
            "live grid {n_theta}×{n_z} is not one of {}",
            LIVE_GRIDS
                .iter()
                .map(|(a, b)| format!("{a}×{b}"))
                .collect::<Vec<_>>()
                .join(", ")
        )))
    }
}

/// The page's live coupled solve (runs in the Web Worker).
#[wasm_bindgen]
pub struct LiveSession {
    rig: Rig,
    films: HydrodynamicFilms,
    last: Option<EquilibriumState>,
    cavitation: String,
    grid: Grid,
    opts: PointOptions,
}

impl LiveSession {
    /// Plain-Rust constructor: the default rig with every journal on `cavitation` and the
    /// film grid `n_theta` × `n_z` (one of [`LIVE_GRIDS`]).
    pub fn create(cavitation: &str, n_theta: usize, n_z: usize) -> Result<Self, LiveError> {
        let cav = parse_cavitation(cavitation)?;
        let grid = check_live_grid(n_theta, n_z)?;
        let mut model = RotorModel::default_rig();
        for s in &mut model.supports {
            if let SupportKind::Journal(j) = &mut s.kind {
                j.cavitation = cav;
            }
        }
        let rig = Rig::new(model, Some(grid))?;
        let films = rig.films(3000.0)?;
        Ok(Self {
            rig,
            films,
            last: None,
            cavitation: cavitation.to_string(),
            grid,
            opts: PointOptions {
                pressure_field: true,
                ..PointOptions::default()
            },
        })
    }

    /// Rebuilds the rig if the cavitation model or the grid differs; returns whether it did
    /// (a rebuild forgets the warm start).
    pub fn reconfigure(
        &mut self,
        cavitation: &str,
        n_theta: usize,
        n_z: usize,
    ) -> Result<bool, LiveError> {
        if cavitation == self.cavitation && (n_theta, n_z) == (self.grid.n_theta, self.grid.n_z) {
            return Ok(false);
        }
        *self = Self::create(cavitation, n_theta, n_z)?;
        Ok(true)
    }

    /// Plain-Rust body of [`LiveSession::solve`]: the coupled point at `load_n` (N) and
    /// `speed_rpm`, warm-started from the last converged one. On failure the last converged
    /// state is kept (the next request warm-starts from it again).
    pub fn solve_point(&mut self, load_n: f64, speed_rpm: f64) -> Result<LiveState, LiveError> {
        if !(load_n.is_finite() && (0.0..=30.0).contains(&load_n)) {
            return Err(LiveError::Invalid(format!(
                "end load {load_n} N is outside 0–30 N"
            )));
        }
        if !(speed_rpm.is_finite() && (1000.0..=8000.0).contains(&speed_rpm)) {
            return Err(LiveError::Invalid(format!(
                "speed {speed_rpm} rpm is outside 1000–8000 rpm"
            )));
        }
        let warm = self.last.is_some();
        // Continuation from the last converged point: undamped Newton first (3 iterations
        // for a slider step), the damped start and a cold start as fall-backs.
        let s = self.rig.solve_continued(
            &mut self.films,
            load_n,
            speed_rpm,
            self.last.as_ref(),
            &self.opts,
        )?;
        let out = LiveState::from_equilibrium(&self.rig, &s, warm, &self.cavitation, self.grid);
        self.last = Some(s);
        Ok(out)
    }

    /// The rig being solved.
    pub fn rig(&self) -> &Rig {
        &self.rig
    }

    /// The last converged equilibrium (the warm start), e.g. for its database record
    /// (`StateRecord::from`).
    pub fn last_state(&self) -> Option<&EquilibriumState> {
        self.last.as_ref()
    }

    /// Whether a converged state is held for warm starts.
    pub fn has_warm_start(&self) -> bool {
        self.last.is_some()
    }
}

#[wasm_bindgen]
impl LiveSession {
    /// `new LiveSession(cavitation, nTheta, nZ)`: `cavitation` is `half-sommerfeld` or
    /// `reynolds`, the grid one of the live grids (36×9, 48×11, 60×13, 72×15).
    #[wasm_bindgen(constructor)]
    pub fn new(cavitation: &str, n_theta: u32, n_z: u32) -> Result<LiveSession, JsError> {
        Ok(Self::create(cavitation, n_theta as usize, n_z as usize)?)
    }

    /// Rebuilds for another cavitation model or grid; true if it did.
    #[wasm_bindgen(js_name = reconfigure)]
    pub fn reconfigure_js(
        &mut self,
        cavitation: &str,
        n_theta: u32,
        n_z: u32,
    ) -> Result<bool, JsError> {
        Ok(self.reconfigure(cavitation, n_theta as usize, n_z as usize)?)
    }

    /// Solves one coupled point: a [`LiveState`] object, or throws with the reason
    /// (film contact, not converged, out-of-range input).
    pub fn solve(&mut self, load_n: f64, speed_rpm: f64) -> Result<JsValue, JsError> {
        let s = self.solve_point(load_n, speed_rpm)?;
        Ok(serde_wasm_bindgen::to_value(&s)?)
    }
}

/// Panics on purpose: the page's browser test calls it in the worker to check that a Rust
/// panic becomes a banner and a fresh worker (console_error_panic_hook logs the message).
/// Exported to wasm only with the cargo feature `test-hooks` (the browser test's build), never
/// in the page's production build.
#[cfg(any(feature = "test-hooks", not(target_arch = "wasm32")))]
#[wasm_bindgen(js_name = debugPanic)]
pub fn debug_panic() {
    panic!("deliberate panic requested by the page's error-path test");
}
