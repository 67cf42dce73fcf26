//! A rotor model with journal supports, ready for coupled equilibria: assembly, condensation
//! onto the journals and one film solver per journal; and the per-bearing results of a
//! converged state (ε, φ, γ, α, q_r, M_r of eq. 6, forces, p_max, h_min, K and C).

use nalgebra::{DMatrix, DVector};
use serde::Serialize;

use super::error::EquilibriumError;
use super::films::HydrodynamicFilms;
use super::newton::{IterationRecord, NewtonOptions};
use super::system::{CoupledSystem, ShaftData};
use crate::film::{Bearing, Grid, JournalState};
use crate::rotor::{self, Assembly, Dof, RotorModel};
use crate::units::rpm_to_rad_s;

/// The weighting λ of M_r used unless told otherwise (eq. 6, the paper's 1.5).
pub const DEFAULT_LAMBDA: f64 = 1.5;

/// Options of a coupled solve beyond the Newton controls.
#[derive(Debug, Clone, PartialEq)]
pub struct PointOptions {
    /// Newton controls (eq. 14 tolerances, relaxation, iteration limit).
    pub newton: NewtonOptions,
    /// λ of eq. 6.
    pub lambda: f64,
    /// Extract the 8 dynamic coefficients (eq. 16) at the converged state.
    pub coefficients: bool,
    /// Keep the pressure field of every bearing.
    pub pressure_field: bool,
}

impl Default for PointOptions {
    fn default() -> Self {
        Self {
            newton: NewtonOptions::default(),
            lambda: DEFAULT_LAMBDA,
            coefficients: true,
            pressure_field: false,
        }
    }
}

/// A rig: the model, its assembly and the condensed coupled system.
#[derive(Debug, Clone)]
pub struct Rig {
    /// The rotor model.
    pub model: RotorModel,
    /// Its assembled matrices.
    pub assembly: Assembly,
    /// The shaft condensed onto the journals.
    pub system: CoupledSystem,
}

/// The film bearing of a model's journal support, on `grid`.
pub fn film_bearing(j: &rotor::JournalBearing, grid: Grid) -> Result<Bearing, EquilibriumError> {
    let mut b = Bearing::new(j.diameter, j.length, j.clearance, j.viscosity)?
        .with_grid(grid)
        .with_cavitation(j.cavitation);
    b.grooves.clone_from(&j.grooves);
    b.validate()?;
    Ok(b)
}

impl Rig {
    /// Builds the rig with the film grid `grid` (None: the film module's default grid).
    pub fn new(model: RotorModel, grid: Option<Grid>) -> Result<Self, EquilibriumError> {
        let assembly = Assembly::new(&model).map_err(|e| EquilibriumError::Model(e.to_string()))?;
        if assembly.journals.is_empty() {
            return Err(EquilibriumError::Model(
                "the model has no journal supports".into(),
            ));
        }
        // Constant linear supports carry load beside the journals (their K_b is part of
        // the condensed shaft); tabulated and pinned ones are not (yet) part of the
        // coupled equilibrium.
        if let Some(t) = assembly.tabulated.first() {
            return Err(EquilibriumError::Model(format!(
                "support `{}` is tabulated over speed: the coupled journal equilibrium takes constant linear supports only",
                t.name
            )));
        }
        if !assembly.pinned.is_empty() {
            return Err(EquilibriumError::Model(
                "pinned supports are not part of the coupled journal equilibrium; use a stiff linear support".into(),
            ));
        }
        let k_shaft = assembly.stiffness();
        let grid = grid.unwrap_or_default();
        let n = assembly.n_dof();
        let nj = assembly.journals.len();
        // Eq. 4 is linear in q: its matrix, column by column.
        let mut slope_map = DMatrix::zeros(2 * nj, n);
        let mut e = DVector::zeros(n);
        for c in 0..n {
            e[c] = 1.0;
            for (i, j) in assembly.journals.iter().enumerate() {
                let (sx, sy) = assembly
                    .centreline_slope(&e, j.node)
                    .map_err(|e| EquilibriumError::Model(e.to_string()))?;
                slope_map[(2 * i, c)] = sx;
                slope_map[(2 * i + 1, c)] = sy;
            }
            e[c] = 0.0;
        }
        let journal_dofs = assembly
            .journals
            .iter()
            .map(|j| [Dof::X, Dof::PhiX, Dof::Y, Dof::PhiY].map(|d| rotor::dof(j.node, d)))
            .collect();
        let bearings = assembly
            .journals
            .iter()
            .map(|j| film_bearing(&j.bearing, grid))
            .collect::<Result<Vec<_>, _>>()?;
        let system = CoupledSystem::new(
            ShaftData {
                k_s: &k_shaft,
                gravity: &assembly.f_g,
                end_load: &assembly.f_end_unit,
                journal_dofs,
                slope_map,
            },
            assembly.journals.iter().map(|j| j.name.clone()).collect(),
            bearings,
            assembly.journals.iter().map(|j| j.node).collect(),
        )?;
        Ok(Self {
            model,
            assembly,
            system,
        })
    }

    /// The default three-disk four-support rig on the default film grid.
    pub fn default_rig() -> Result<Self, EquilibriumError> {
        Self::new(RotorModel::default_rig(), None)
    }

    /// Film solvers for this rig at `speed_rpm` (one set per thread).
    pub fn films(&self, speed_rpm: f64) -> Result<HydrodynamicFilms, EquilibriumError> {
        HydrodynamicFilms::new(&self.system.bearings, rpm_to_rad_s(speed_rpm))
    }

    /// Continuation step: the coupled equilibrium at (`load_n`, `speed_rpm`) starting from a
    /// neighbouring converged state `warm`, as slider moves and database sweeps need it.
    ///
    /// From a nearby state the full Newton step is already inside the region of quadratic
    /// convergence, so the first attempt takes undamped steps (2–3 iterations instead of the
    /// 5 of the paper's 0.4-relaxed start); if it fails (film contact, divergence, or no
    /// convergence within 10 iterations), the same start is retried with `opts.newton.relaxation`, then a cold start. All attempts stop
    /// on the same eq. 14 criteria, so the state is the same equilibrium. With `warm = None`
    /// this is [`Rig::solve`].
    pub fn solve_continued(
        &self,
        films: &mut HydrodynamicFilms,
        load_n: f64,
        speed_rpm: f64,
        warm: Option<&EquilibriumState>,
        opts: &PointOptions,
    ) -> Result<EquilibriumState, EquilibriumError> {
        let Some(w) = warm else {
            return self.solve(films, load_n, speed_rpm, None, opts);
        };
        let mut full = opts.clone();
        full.newton.relaxation = super::Relaxation::fixed(1.0);
        // From a neighbouring state undamped Newton converges in 2–4 iterations; one that has
        // not after 10 is not going to, so give up early and take the damped start.
        full.newton.max_iterations = opts.newton.max_iterations.min(10);
        if let Ok(s) = self.solve(films, load_n, speed_rpm, Some(w), &full) {
            return Ok(s);
        }
        match self.solve(films, load_n, speed_rpm, Some(w), opts) {
            Ok(s) => Ok(s),
            Err(_) => self.solve(films, load_n, speed_rpm, None, opts),
        }
    }

    /// The coupled equilibrium at end load `load_n` (N) and `speed_rpm`, from `warm` (a
    /// previous state of this rig) or cold. `films` must come from [`Rig::films`]; its speed
    /// is set to `speed_rpm`.
    pub fn solve(
        &self,
        films: &mut HydrodynamicFilms,
        load_n: f64,
        speed_rpm: f64,
        warm: Option<&EquilibriumState>,
        opts: &PointOptions,
    ) -> Result<EquilibriumState, EquilibriumError> {
        if !(load_n.is_finite() && speed_rpm.is_finite() && speed_rpm > 0.0) {
            return Err(EquilibriumError::Model(format!(
                "load {load_n} N and speed {speed_rpm} rpm must be finite, speed positive"
            )));
        }
        crate::limits::check_lambda("λ", opts.lambda)
            .map_err(|e| EquilibriumError::Model(e.to_string()))?;
        films.omega_rad_s = rpm_to_rad_s(speed_rpm);
        let gravity = self.model.gravity;
        let warm_u = warm.map(|w| DVector::from_column_slice(&w.journal_dofs));
        let out = self
            .system
            .solve(films, gravity, load_n, warm_u.as_ref(), &opts.newton)?;
        let inputs = self.system.journal_inputs(gravity, load_n, &out.u_b);
        let mut bearings = Vec::with_capacity(inputs.len());
        for (i, u) in inputs.iter().enumerate() {
            let state = films.state(i, *u);
            let b = films.bearing(i).clone();
            // Both reuse the last Newton evaluation of this state where they can.
            let (sol, k, c) = if opts.coefficients {
                let (sol, co) = films.coefficients(i, &state)?;
                (sol, co.k, co.c)
            } else {
                (films.solve_at(i, &state)?, [[0.0; 2]; 2], [[0.0; 2]; 2])
            };
            let pressure = opts
                .pressure_field
                .then(|| films.solver(i).pressure_field_pa());
            bearings.push(BearingState::new(
                &self.system.names[i],
                self.system.nodes[i],
                self.assembly.node_z[self.system.nodes[i]],
                &b,
                &state,
                &sol,
                k,
                c,
                opts.lambda,
                pressure,
            ));
        }
        let q = self.system.deflection(gravity, load_n, &out.u_b);
        let deflection = (0..self.assembly.n_nodes())
            .map(|node| {
                let (s_x, s_y) = self
                    .assembly
                    .centreline_slope(&q, node)
                    .unwrap_or((0.0, 0.0));
                NodeDeflection {
                    z_m: self.assembly.node_z[node],
                    x_m: q[rotor::dof(node, Dof::X)],
                    y_m: q[rotor::dof(node, Dof::Y)],
                    phi_x: q[rotor::dof(node, Dof::PhiX)],
                    phi_y: q[rotor::dof(node, Dof::PhiY)],
                    s_x,
                    s_y,
                }
            })
            .collect();
        let balance = self.system.global_balance(
            gravity,
            load_n,
            &out.reactions,
            &self.assembly.node_z,
            opts.newton.film_moments,
            rotor::DOF_PER_NODE,
        );
        Ok(EquilibriumState {
            load_n,
            speed_rpm,
            converged: true,
            iterations: out.history.len(),
            residual_rel: out.residual_rel,
            residual_abs: out.residual_abs,
            history: out.history,
            journal_dofs: out.u_b.as_slice().to_vec(),
            bearings,
            deflection,
            balance,
        })
    }
}

/// One journal at a converged state.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct BearingState {
    /// Support name (J1 …).
    pub name: String,
    /// Node index.
    pub node: usize,
    /// Axial position, m.
    pub z_m: f64,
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
    /// M_r = √(ε² + (λ q_r)²) (eq. 6).
    pub m_r: f64,
    /// Film force on the journal [F_x, F_y], N.
    pub force_n: [f64; 2],
    /// Film generalised moments [M_φx, M_φy], N·m.
    pub moment_nm: [f64; 2],
    /// p_max, Pa.
    pub pressure_max_pa: f64,
    /// h_min, m.
    pub film_min_m: f64,
    /// K (N/m), row-major [[xx, xy], [yx, yy]] (eq. 16); zeros if not requested.
    pub k: [[f64; 2]; 2],
    /// C (N·s/m), row-major; zeros if not requested.
    pub c: [[f64; 2]; 2],
    /// Pressure field (Pa) on request, layout of `FilmSolver::pressure_field_pa`.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub pressure_pa: Option<Vec<f64>>,
}

impl BearingState {
    #[allow(clippy::too_many_arguments)]
    fn new(
        name: &str,
        node: usize,
        z_m: f64,
        bearing: &Bearing,
        state: &JournalState,
        sol: &crate::film::FilmSolution,
        k: [[f64; 2]; 2],
        c: [[f64; 2]; 2],
        lambda: f64,
        pressure_pa: Option<Vec<f64>>,
    ) -> Self {
        let gamma = state.inclination();
        let q_r = bearing.length_m / (2.0 * bearing.clearance_m) * gamma.tan();
        let eps = state.eccentricity();
        Self {
            name: name.to_string(),
            node,
            z_m,
            eccentricity: eps,
            attitude_rad: state.attitude(),
            inclination_rad: gamma,
            inclination_azimuth_rad: state.inclination_azimuth(),
            q_r,
            m_r: (eps * eps + (lambda * q_r).powi(2)).sqrt(),
            force_n: sol.force_n,
            moment_nm: sol.moment_nm,
            pressure_max_pa: sol.pressure_max_pa,
            film_min_m: sol.film_min_m,
            k,
            c,
            pressure_pa,
        }
    }
}

/// Deflection of one shaft node.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct NodeDeflection {
    /// z, m.
    pub z_m: f64,
    /// x, m.
    pub x_m: f64,
    /// y, m (down).
    pub y_m: f64,
    /// Section rotation φx, rad.
    pub phi_x: f64,
    /// Section rotation φy, rad.
    pub phi_y: f64,
    /// Centreline slope S_x (eq. 4).
    pub s_x: f64,
    /// Centreline slope S_y (eq. 4).
    pub s_y: f64,
}

/// A converged coupled equilibrium.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct EquilibriumState {
    /// End load F, N.
    pub load_n: f64,
    /// Speed, rpm.
    pub speed_rpm: f64,
    /// Always true for a returned state (failures are errors).
    pub converged: bool,
    /// Newton iterations.
    pub iterations: usize,
    /// r_rel of eq. 14.
    pub residual_rel: f64,
    /// ‖R_f‖.
    pub residual_abs: f64,
    /// Iteration history.
    pub history: Vec<IterationRecord>,
    /// The journal DOFs u_b (warm-start data).
    pub journal_dofs: Vec<f64>,
    /// Per journal.
    pub bearings: Vec<BearingState>,
    /// The deflected shaft.
    pub deflection: Vec<NodeDeflection>,
    /// Global balance [ΣF_x, ΣF_y, ΣM_xz, ΣM_yz] of loads and film reactions (N, N·m).
    pub balance: [f64; 4],
}
