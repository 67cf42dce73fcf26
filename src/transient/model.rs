//! The reduced rotor of the transient: the Craig–Bampton model of the dynamics code (journal
//! and disk x, y retained) written as a perturbation r of the coupled static equilibrium q_s, and the
//! maps from r to what each journal film sees and back to the shaft loads.
//!
//! q = q_s + T r. Per journal i, the film input y_i = [x, y, S_x, S_y] = y_s,i + D_i r (D_i:
//! the rows of T at the journal's x and y, and the centreline-slope map of eq. 4 times T),
//! and the film reaction f_i = [F_x, F_y, M_φx, M_φy] loads the model through L_iᵀ, L_i the
//! rows of T at x, y, φx, φy of the journal node (the moments act on the section rotations,
//! as in the coupled equilibrium, src/equilibrium/newton.rs).

use nalgebra::{DMatrix, DVector};

use super::error::{invalid, TransientError};
use crate::dynamics::{DynamicModel, Unbalance};
use crate::equilibrium::{EquilibriumState, Rig};
use crate::film::{Bearing, JournalState};
use crate::rotor::{dof, Assembly, Complex64, Dof};

/// One unbalance in reduced coordinates: U Tᵀe_x, U Tᵀe_y and the angle β (rad).
pub(crate) type UnbalanceLoad = (DVector<f64>, DVector<f64>, f64);

/// Fixed-interface modes of the reduction unless told otherwise (the study's model uses 6–8;
/// with the residual vectors 8 give ≤ 2e-6 on the lowest 8 whirl frequencies).
pub const DEFAULT_MODES: usize = 8;

/// One journal of the transient: its bearing, static film input and the r-maps.
#[derive(Debug, Clone)]
pub struct TransientJournal {
    /// Support name (J1 …).
    pub name: String,
    /// Node index.
    pub node: usize,
    /// The film bearing (grid and cavitation of the rig).
    pub bearing: Bearing,
    /// Static film input y_s = [x (m), y (m), S_x, S_y].
    pub static_input: [f64; 4],
    /// Static film reaction [F_x, F_y, M_φx, M_φy] (N, N·m).
    pub static_reaction: [f64; 4],
    /// D (4 × m): ∂[x, y, S_x, S_y]/∂r.
    pub(crate) d: DMatrix<f64>,
    /// L (4 × m): rows of T at [x, y, φx, φy] of the node.
    pub(crate) l: DMatrix<f64>,
}

impl TransientJournal {
    /// The film state (dimensionless position, slopes and their rates) at r, ṙ.
    pub fn state(&self, r: &DVector<f64>, v: &DVector<f64>) -> JournalState {
        let y = &self.d * r;
        let yd = &self.d * v;
        let c = self.bearing.clearance_m;
        let s = self.static_input;
        JournalState {
            xi: (s[0] + y[0]) / c,
            eta: (s[1] + y[1]) / c,
            s_x: s[2] + y[2],
            s_y: s[3] + y[3],
            x_dot_m_s: yd[0],
            y_dot_m_s: yd[1],
            s_x_dot: yd[2],
            s_y_dot: yd[3],
        }
    }
}

/// A named output node (disk) of the transient: its static position and T rows.
#[derive(Debug, Clone)]
pub struct OutputNode {
    /// Name (D1 …).
    pub name: String,
    /// Node index.
    pub node: usize,
    /// Static [x, y], m.
    pub static_xy: [f64; 2],
    /// Rows of T at x and y (2 × m).
    pub(crate) rows: DMatrix<f64>,
}

/// The reduced model: M r̈ + (C₀ + Ω G) ṙ + K₀ r = Σ L_iᵀ W (f_i(y_i, ẏ_i) − f_i,s) + Tᵀ f_u(t).
#[derive(Debug, Clone)]
pub struct TransientModel {
    /// Reduced mass Tᵀ M T.
    pub mass: DMatrix<f64>,
    /// Reduced structural stiffness Tᵀ (K_s + K_b) T.
    pub stiffness: DMatrix<f64>,
    /// Reduced structural damping Tᵀ (C_s + C_b) T.
    pub damping: DMatrix<f64>,
    /// Reduced gyroscopic matrix Tᵀ G T (per rad/s).
    pub gyroscopic: DMatrix<f64>,
    /// The journals with films (empty for a rotor on linear supports).
    pub journals: Vec<TransientJournal>,
    /// The disks (orbit outputs).
    pub disks: Vec<OutputNode>,
    /// Rows of T at x and y of every node (2 n_nodes × m, interleaved x₀, y₀, x₁, …).
    pub(crate) node_xy: DMatrix<f64>,
    /// Whether the film moments load the section rotations (W = diag(1, 1, 1, 1) or
    /// diag(1, 1, 0, 0)); the static equilibrium was solved with the same choice.
    pub film_moments: bool,
    /// End load F of the static state, N.
    pub load_n: f64,
    /// Speed of the static state, rpm (the films run at it).
    pub speed_rpm: f64,
    /// Full-model DOF count (unbalance loads are given per node).
    n_full: usize,
    /// Full-model node count.
    n_nodes: usize,
}

/// T of a dynamic model as a real matrix (n × m), column by column.
fn basis(model: &DynamicModel) -> DMatrix<f64> {
    let m = model.size();
    let mut cols = Vec::with_capacity(m);
    for j in 0..m {
        let mut e = DVector::from_element(m, Complex64::new(0.0, 0.0));
        e[j] = Complex64::new(1.0, 0.0);
        cols.push(model.expand(&e).map(|z| z.re));
    }
    DMatrix::from_columns(&cols)
}

fn rows(t: &DMatrix<f64>, idx: &[usize]) -> DMatrix<f64> {
    DMatrix::from_fn(idx.len(), t.ncols(), |r, c| t[(idx[r], c)])
}

impl TransientModel {
    /// The reduced model of `rig` around its coupled equilibrium `state` (solved with
    /// `film_moments` as the transient will use it), `n_modes` fixed-interface modes.
    pub fn on_films(
        rig: &Rig,
        state: &EquilibriumState,
        n_modes: usize,
        film_moments: bool,
    ) -> Result<Self, TransientError> {
        let asm = &rig.assembly;
        let nj = rig.system.journals();
        if state.journal_dofs.len() != 4 * nj || state.bearings.len() != nj {
            return Err(invalid("equilibrium state", "does not belong to this rig"));
        }
        let (mut out, t) = Self::reduced(asm, n_modes, &rig.model.disks)?;
        let u_b = DVector::from_column_slice(&state.journal_dofs);
        let gravity = rig.model.gravity;
        let q_s = rig.system.deflection(gravity, state.load_n, &u_b);
        let inputs = rig.system.journal_inputs(gravity, state.load_n, &u_b);
        for d in out.disks.iter_mut() {
            d.static_xy = [q_s[dof(d.node, Dof::X)], q_s[dof(d.node, Dof::Y)]];
        }
        for (i, b) in state.bearings.iter().enumerate() {
            let node = rig.system.nodes[i];
            let slope = slope_rows(asm, node)? * &t;
            let xy = rows(&t, &[dof(node, Dof::X), dof(node, Dof::Y)]);
            let mut d = DMatrix::zeros(4, t.ncols());
            d.rows_mut(0, 2).copy_from(&xy);
            d.rows_mut(2, 2).copy_from(&slope);
            let l = rows(
                &t,
                &[Dof::X, Dof::Y, Dof::PhiX, Dof::PhiY].map(|q| dof(node, q)),
            );
            out.journals.push(TransientJournal {
                name: b.name.clone(),
                node,
                bearing: rig.system.bearings[i].clone(),
                static_input: inputs[i],
                static_reaction: [b.force_n[0], b.force_n[1], b.moment_nm[0], b.moment_nm[1]],
                d,
                l,
            });
        }
        out.film_moments = film_moments;
        out.load_n = state.load_n;
        out.speed_rpm = state.speed_rpm;
        Ok(out)
    }

    /// The reduced model of a rotor on its linear supports only (no films, q_s = 0: the
    /// motion about the undeflected shaft; gravity is a constant load and left out).
    pub fn linear(asm: &Assembly, n_modes: usize) -> Result<Self, TransientError> {
        if !asm.journals.is_empty() {
            return Err(invalid(
                "model",
                "has journal bearings: use TransientModel::on_films",
            ));
        }
        Ok(Self::reduced(asm, n_modes, &[])?.0)
    }

    fn reduced(
        asm: &Assembly,
        n_modes: usize,
        disks: &[crate::rotor::Disk],
    ) -> Result<(Self, DMatrix<f64>), TransientError> {
        // Speed-dependent (tabulated) supports would need their coefficients at every step
        // of a run-up; refused rather than silently dropped.
        if let Some(s) = asm.tabulated.first() {
            return Err(invalid(
                "model",
                format!(
                    "support `{}` is tabulated over speed; the transient takes constant linear, \
                     pinned and journal supports only",
                    s.name
                ),
            ));
        }
        // The disks are retained too: the unbalance acts there and their orbits are outputs.
        let disk_nodes: Vec<usize> = disks.iter().map(|d| d.node).collect();
        let model = DynamicModel::craig_bampton(asm, n_modes, &disk_nodes)?;
        let t = basis(&model);
        let (k0, c0) = model.system(0.0, &[])?;
        let (_, c1) = model.system(1.0, &[])?;
        let nn = asm.n_nodes();
        let xy_idx: Vec<usize> = (0..nn)
            .flat_map(|nd| [dof(nd, Dof::X), dof(nd, Dof::Y)])
            .collect();
        let disks = disks
            .iter()
            .map(|d| OutputNode {
                name: d.name.clone(),
                node: d.node,
                static_xy: [0.0; 2],
                rows: rows(&t, &[dof(d.node, Dof::X), dof(d.node, Dof::Y)]),
            })
            .collect();
        let out = Self {
            mass: model.mass().clone(),
            gyroscopic: &c1 - &c0,
            stiffness: k0,
            damping: c0,
            journals: Vec::new(),
            disks,
            node_xy: rows(&t, &xy_idx),
            film_moments: false,
            load_n: 0.0,
            speed_rpm: 0.0,
            n_full: asm.n_dof(),
            n_nodes: nn,
        };
        Ok((out, t))
    }

    /// Number of reduced coordinates m.
    pub fn size(&self) -> usize {
        self.mass.nrows()
    }

    /// Number of shaft nodes.
    pub fn n_nodes(&self) -> usize {
        self.n_nodes
    }

    /// [x, y] perturbation (m) of `node` at r.
    pub fn node_displacement(&self, r: &DVector<f64>, node: usize) -> [f64; 2] {
        let rx = self.node_xy.row(2 * node);
        let ry = self.node_xy.row(2 * node + 1);
        [rx.dot(&r.transpose()), ry.dot(&r.transpose())]
    }

    /// Largest |x|, |y| perturbation over all nodes (m) of a coordinate increment.
    pub(crate) fn max_displacement(&self, dr: &DVector<f64>) -> f64 {
        (&self.node_xy * dr).amax()
    }

    /// Mechanical energy of the reduced structure, ½ ṙᵀ M ṙ + ½ rᵀ K₀ r (J).
    pub fn energy(&self, r: &DVector<f64>, v: &DVector<f64>) -> f64 {
        0.5 * (v.dot(&(&self.mass * v)) + r.dot(&(&self.stiffness * r)))
    }

    /// The reduced load vectors of the unbalances: per unbalance (Tᵀ e_x, Tᵀ e_y) scaled by
    /// U, and the phase β (rad). Checked against the mesh.
    pub(crate) fn unbalance_loads(
        &self,
        unbalances: &[Unbalance],
    ) -> Result<Vec<UnbalanceLoad>, TransientError> {
        unbalances
            .iter()
            .map(|u| {
                if u.node >= self.n_nodes
                    || !(u.mass_radius_kg_m.is_finite() && u.phase_deg.is_finite())
                {
                    return Err(invalid(
                        "unbalance",
                        format!(
                            "node {} (mesh 0..{}), U and β must be finite",
                            u.node, self.n_nodes
                        ),
                    ));
                }
                let fx = self.node_xy.row(2 * u.node).transpose() * u.mass_radius_kg_m;
                let fy = self.node_xy.row(2 * u.node + 1).transpose() * u.mass_radius_kg_m;
                Ok((fx, fy, u.phase_deg.to_radians()))
            })
            .collect()
    }

    /// Full DOF count of the underlying assembly.
    pub fn n_full(&self) -> usize {
        self.n_full
    }
}

/// The 2 × n map q ↦ [S_x, S_y] at `node` (eq. 4 with shear), column by column.
fn slope_rows(asm: &Assembly, node: usize) -> Result<DMatrix<f64>, TransientError> {
    let n = asm.n_dof();
    let mut s = DMatrix::zeros(2, n);
    let mut e = DVector::zeros(n);
    for c in 0..n {
        e[c] = 1.0;
        let (sx, sy) = asm
            .centreline_slope(&e, node)
            .map_err(|err| invalid("journal node", err.to_string()))?;
        s[(0, c)] = sx;
        s[(1, c)] = sy;
        e[c] = 0.0;
    }
    Ok(s)
}
