//! The coupled shaft–oil-film system of one rig: the condensed linear shaft, its journals and
//! the load patterns (gravity and the end load), with cold and warm starts.

use nalgebra::{DMatrix, DVector};

use super::condense::Condensation;
use super::error::EquilibriumError;
use super::films::HydrodynamicFilms;
use super::newton::{self, CondensedShaft, FilmReaction, NewtonOptions, NewtonOutcome};
use crate::film::Bearing;

/// Everything about the rig that does not change with load and speed.
#[derive(Debug, Clone)]
pub struct CoupledSystem {
    /// Journal names (J1 …).
    pub names: Vec<String>,
    /// Journal bearings, in the order of the journal nodes.
    pub bearings: Vec<Bearing>,
    /// Journal node indices.
    pub nodes: Vec<usize>,
    /// The shaft condensed onto the journal DOFs [x, φx, y, φy] of every journal node, with
    /// load patterns [gravity, unit end load].
    pub condensation: Condensation,
    /// Slope map on the journal DOFs: [S_x,i, S_y,i] = A u_b + S₀ s (eq. 4 with shear).
    pub a: DMatrix<f64>,
    /// Slope response to each load pattern (2 n_j × 2).
    pub s_patterns: DMatrix<f64>,
}

/// Input of [`CoupledSystem::new`]: the shaft's static data.
pub struct ShaftData<'a> {
    /// Shaft stiffness K_s plus the model's constant linear supports K_b (n × n).
    pub k_s: &'a DMatrix<f64>,
    /// Gravity load vector f_g (n), N.
    pub gravity: &'a DVector<f64>,
    /// Load vector of a unit end load (n).
    pub end_load: &'a DVector<f64>,
    /// Global DOF indices [x, φx, y, φy] of each journal node.
    pub journal_dofs: Vec<[usize; 4]>,
    /// Linear map q ↦ [S_x,i, S_y,i] for every journal (2 n_j × n): eq. 4.
    pub slope_map: DMatrix<f64>,
}

impl CoupledSystem {
    /// Condenses the shaft onto the journals.
    pub fn new(
        shaft: ShaftData<'_>,
        names: Vec<String>,
        bearings: Vec<Bearing>,
        nodes: Vec<usize>,
    ) -> Result<Self, EquilibriumError> {
        let nj = bearings.len();
        if names.len() != nj || nodes.len() != nj || shaft.journal_dofs.len() != nj {
            return Err(EquilibriumError::Model(
                "journal names, bearings and nodes differ in number".into(),
            ));
        }
        let n = shaft.k_s.nrows();
        let mut f = DMatrix::zeros(n, 2);
        f.set_column(0, shaft.gravity);
        f.set_column(1, shaft.end_load);
        let boundary: Vec<usize> = shaft.journal_dofs.iter().flatten().copied().collect();
        let condensation = Condensation::new(shaft.k_s, &f, &boundary)?;
        let (a, s_patterns) = condensation.project(&shaft.slope_map);
        Ok(Self {
            names,
            bearings,
            nodes,
            condensation,
            a,
            s_patterns,
        })
    }

    /// Number of journals.
    pub fn journals(&self) -> usize {
        self.bearings.len()
    }

    /// The load-pattern scales [gravity on (1) / off (0), end load F (N)].
    fn scales(gravity: bool, load_n: f64) -> [f64; 2] {
        [if gravity { 1.0 } else { 0.0 }, load_n]
    }

    /// The condensed shaft for end load `load_n` (N).
    pub fn shaft(&self, gravity: bool, load_n: f64) -> CondensedShaft {
        let s = Self::scales(gravity, load_n);
        let f_full = self.condensation.full_load(&s);
        CondensedShaft {
            k_c: self.condensation.k_c.clone(),
            f_c: self.condensation.load(&s),
            a: self.a.clone(),
            s0: &self.s_patterns * DVector::from_column_slice(&s),
            f_ext_norm: f_full.norm(),
        }
    }

    /// A cold start: the shaft on journals held at their bearing centres gives each journal
    /// its load and slope; each bearing then finds its own equilibrium position for that load
    /// (single-bearing Newton), which seeds the coupled iteration.
    pub fn cold_start(
        &self,
        shaft: &CondensedShaft,
        films: &mut HydrodynamicFilms,
    ) -> Result<DVector<f64>, EquilibriumError> {
        let nj = self.journals();
        let nb = 4 * nj;
        let rot: Vec<usize> = (0..nj).flat_map(|i| [4 * i + 1, 4 * i + 3]).collect();
        let k_rr = DMatrix::from_fn(rot.len(), rot.len(), |r, c| shaft.k_c[(rot[r], rot[c])]);
        let f_r = DVector::from_fn(rot.len(), |r, _| shaft.f_c[rot[r]]);
        let u_r = k_rr.lu().solve(&f_r).ok_or_else(|| {
            EquilibriumError::Model("the shaft cannot carry moments with its journals held".into())
        })?;
        let mut u = DVector::zeros(nb);
        for (k, &d) in rot.iter().enumerate() {
            u[d] = u_r[k];
        }
        // The film must supply f_film = K_c u − f_c at the held translations; the load it
        // carries is W = −f_film.
        let need = &shaft.k_c * &u - &shaft.f_c;
        let slopes = &shaft.a * &u + &shaft.s0;
        let omega = films.omega_rad_s;
        for i in 0..nj {
            let w = [-need[4 * i], -need[4 * i + 2]];
            let c = films.bearing(i).clearance_m;
            let eq = films
                .solver(i)
                .equilibrium(w, slopes[2 * i], slopes[2 * i + 1], omega)?;
            u[4 * i] = eq.state.xi * c;
            u[4 * i + 2] = eq.state.eta * c;
        }
        Ok(u)
    }

    /// Solves the coupled equilibrium at end load `load_n` (N) and spin `omega_rad_s`, from
    /// `warm` (a previous u_b) or a cold start.
    pub fn solve(
        &self,
        films: &mut HydrodynamicFilms,
        gravity: bool,
        load_n: f64,
        warm: Option<&DVector<f64>>,
        opts: &NewtonOptions,
    ) -> Result<NewtonOutcome, EquilibriumError> {
        let shaft = self.shaft(gravity, load_n);
        let mut opts = *opts;
        // A kept Newton matrix pays off near a previous state only (NewtonOptions docs).
        opts.reuse_jacobian &= warm.is_some();
        let u0 = match warm {
            Some(u) if u.len() == 4 * self.journals() => u.clone(),
            Some(_) => {
                return Err(EquilibriumError::Model(
                    "warm start has the wrong number of journal DOFs".into(),
                ))
            }
            None => self.cold_start(&shaft, films)?,
        };
        newton::solve(&shaft, films, u0, &opts)
    }

    /// Full DOF vector q (the deflected shaft) of a solution.
    pub fn deflection(&self, gravity: bool, load_n: f64, u_b: &DVector<f64>) -> DVector<f64> {
        self.condensation
            .recover(u_b, &Self::scales(gravity, load_n))
    }

    /// Film inputs [x, y, S_x, S_y] of every journal at `u_b`.
    pub fn journal_inputs(&self, gravity: bool, load_n: f64, u_b: &DVector<f64>) -> Vec<[f64; 4]> {
        newton::journal_inputs(&self.shaft(gravity, load_n), u_b, self.journals())
    }

    /// Global balance of a solution: the residual force and moment of all external loads and
    /// film reactions on the free shaft, relative to the total external load, per plane:
    /// [ΣF_x, ΣF_y, ΣM_x-plane, ΣM_y-plane] with moments about z = 0 from `z_nodes` (m).
    pub fn global_balance(
        &self,
        gravity: bool,
        load_n: f64,
        reactions: &[FilmReaction],
        z_nodes: &[f64],
        film_moments: bool,
        dofs_per_node: usize,
    ) -> [f64; 4] {
        let f = self.condensation.full_load(&Self::scales(gravity, load_n));
        let mut sum = [0.0; 4];
        for (node, &z) in z_nodes.iter().enumerate() {
            let d = dofs_per_node * node;
            sum[0] += f[d];
            sum[1] += f[d + 2];
            sum[2] += z * f[d] + f[d + 1];
            sum[3] += z * f[d + 2] + f[d + 3];
        }
        for (i, r) in reactions.iter().enumerate() {
            let z = z_nodes[self.nodes[i]];
            sum[0] += r.force[0];
            sum[1] += r.force[1];
            sum[2] += z * r.force[0];
            sum[3] += z * r.force[1];
            if film_moments {
                sum[2] += r.moment[0];
                sum[3] += r.moment[1];
            }
        }
        sum
    }
}
