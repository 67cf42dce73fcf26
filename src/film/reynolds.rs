//! Finite-difference discretisation and solution of the Reynolds equation (paper eqs. 9–10)
//! for an eccentric, inclined, moving journal, with half-Sommerfeld or Reynolds
//! (Swift–Stieber) cavitation.
//!
//! # Scaling
//! With H = h/C, z* = (z − z_c)/L_b and p = 6 μ (R/C)² P̂, eq. 9 becomes
//!
//! ∂/∂θ (H³ ∂P̂/∂θ) + (R/L_b)² ∂/∂z* (H³ ∂P̂/∂z*) = Ω ∂H/∂θ + 2 ∂H/∂t,
//!
//! (P̂ in 1/s, so Ω = 0 with a squeeze velocity is allowed). Boundary conditions (eq. 10):
//! P̂ = 0 at z* = ±½, periodic in θ, P̂ = 0 in the axial grooves.
//!
//! # Discretisation
//! Uniform grid θ_i = i Δθ (i = 0‥N_θ−1, periodic), z*_j = −½ + j Δz (j = 0‥N_z−1); the
//! unknowns are the N_θ (N_z − 2) interior nodes. Conservative five-point stencil with H³
//! evaluated exactly at the cell faces (θ_{i±½}, z_j) and (θ_i, z_{j±½}); the wedge term is
//! the face difference (H_{i+½} − H_{i−½})/Δθ, the squeeze term is taken at the node.
//! Second order in Δθ and Δz. The matrix A = −(operator)·Δθ² is a symmetric M-matrix.
//!
//! # Linear solver
//! A banded Cholesky factorisation, built once per film-thickness field and reused for
//! every right-hand side (velocity perturbations, tangent solves). The periodic θ closure
//! is kept inside the band by one of two orderings, whichever gives the narrower band:
//! * z fastest with θ interleaved as (0, N_θ−1, 1, N_θ−2, …): half-bandwidth 2 (N_z − 2);
//! * θ fastest (long bearings, N_θ < 2 (N_z − 2)): half-bandwidth N_θ.
//!
//! # Cavitation
//! * Half-Sommerfeld: one linear solve, negative pressures are truncated when forces,
//!   moments and p_max are evaluated (the paper).
//! * Reynolds / Swift–Stieber: the discrete linear complementarity problem
//!   A P − b = λ ≥ 0, P ≥ 0, λᵀP = 0 solved by the primal–dual active-set method
//!   (cavitated nodes held at P = 0; finite, monotone convergence for M-matrices).

use super::banded::BandCholesky;
use super::bearing::{Bearing, Cavitation};
use super::error::FilmError;
use super::geometry::{FilmMinimum, JournalState};
use std::f64::consts::{PI, TAU};

/// Largest number of active-set iterations of the Reynolds cavitation model.
pub const MAX_CAVITATION_ITERATIONS: usize = 200;

/// A reusable Reynolds solver for one bearing: grid precomputations, the band matrix and
/// all work buffers, so that repeated solves do not allocate. `Send` and `Clone`: make one
/// per thread.
#[derive(Debug, Clone)]
pub struct FilmSolver {
    pub(super) bearing: Bearing,
    /// N_θ.
    pub(super) nt: usize,
    /// N_z (ends included).
    pub(super) nz: usize,
    /// Interior axial nodes N_z − 2.
    pub(super) m: usize,
    pub(super) d_theta: f64,
    pub(super) d_z: f64,
    /// (R/L)² (Δθ/Δz)²: weight of the axial fluxes after scaling by Δθ².
    pub(super) beta: f64,
    /// L_b / C.
    pub(super) k_tilt: f64,
    pub(super) cos_n: Vec<f64>,
    pub(super) sin_n: Vec<f64>,
    /// cos, sin at θ_{i+½}.
    pub(super) cos_h: Vec<f64>,
    pub(super) sin_h: Vec<f64>,
    /// z*_j, j = 0‥N_z−1.
    pub(super) z_n: Vec<f64>,
    /// z*_{j+½}, j = 0‥N_z−2.
    pub(super) z_h: Vec<f64>,
    /// Composite Simpson weights in z*.
    pub(super) w_z: Vec<f64>,
    /// θ nodes inside a groove (p = 0).
    pub(super) groove: Vec<bool>,
    /// Unknown number of interior node (i, jj), stored at i m + jj (jj = j − 1).
    pub(super) index: Vec<usize>,
    pub(super) band: BandCholesky,
    /// H and H³ at (θ_{i+½}, z_j) for interior j: i m + jj.
    pub(super) h_t: Vec<f64>,
    pub(super) h3_t: Vec<f64>,
    /// H and H³ at (θ_i, z_{j+½}), j = 0‥N_z−2: i (N_z − 1) + j.
    pub(super) h_z: Vec<f64>,
    pub(super) h3_z: Vec<f64>,
    /// Right-hand side / solution work vector, in unknown order.
    pub(super) work: Vec<f64>,
    /// P̂ at the interior nodes (i m + jj), untruncated (half-Sommerfeld keeps negatives).
    pub(super) p: Vec<f64>,
    /// Tangent solution work vector (interior node order).
    pub(super) dp: Vec<f64>,
    /// Two, four and eight right-hand sides / solutions of a multi-direction tangent solve.
    pub(super) work2: Vec<[f64; 2]>,
    pub(super) work4: Vec<[f64; 4]>,
    pub(super) work8: Vec<[f64; 8]>,
    /// Cavitated nodes of the Reynolds model (held at P = 0).
    pub(super) active: Vec<bool>,
    pub(super) active_next: Vec<bool>,
    /// The cavitated set the current factorisation was built with.
    pub(super) factor_active: Vec<bool>,
    /// Whether `band` holds the factor of the current film field and `factor_active`.
    pub(super) factor_valid: bool,
    /// Saved copies of `p` and `active` (base point of a coefficient extraction).
    pub(super) saved_p: Vec<f64>,
    pub(super) saved_active: Vec<bool>,
    /// Geometry of the last solve (for the pressure-field accessors).
    pub(super) last: Option<(JournalState, f64)>,
}

impl FilmSolver {
    /// Precomputes the grid of `bearing` (validated) and allocates all buffers.
    pub fn new(bearing: &Bearing) -> Result<Self, FilmError> {
        bearing.validate()?;
        let grid = bearing.grid;
        let (nt, nz) = (grid.n_theta, grid.n_z);
        let m = nz - 2;
        let d_theta = TAU / nt as f64;
        let d_z = 1.0 / (nz - 1) as f64;
        let r_over_l = bearing.radius_m() / bearing.length_m;
        let beta = (r_over_l * d_theta / d_z).powi(2);
        let theta = |i: f64| i * d_theta;
        let cos_n = (0..nt).map(|i| theta(i as f64).cos()).collect();
        let sin_n = (0..nt).map(|i| theta(i as f64).sin()).collect();
        let cos_h = (0..nt).map(|i| theta(i as f64 + 0.5).cos()).collect();
        let sin_h = (0..nt).map(|i| theta(i as f64 + 0.5).sin()).collect();
        let z_n = (0..nz).map(|j| -0.5 + j as f64 * d_z).collect();
        let z_h = (0..nz - 1).map(|j| -0.5 + (j as f64 + 0.5) * d_z).collect();
        let w_z = (0..nz)
            .map(|j| {
                let w = if j == 0 || j == nz - 1 {
                    1.0
                } else if j % 2 == 1 {
                    4.0
                } else {
                    2.0
                };
                d_z / 3.0 * w
            })
            .collect();

        let mut groove = vec![false; nt];
        for g in &bearing.grooves {
            let half = 0.5 * g.width_rad;
            let mut any = false;
            for (i, flag) in groove.iter_mut().enumerate() {
                let dist = wrap_angle(theta(i as f64) - g.centre_rad).abs();
                if dist <= half * (1.0 + 1e-12) {
                    *flag = true;
                    any = true;
                }
            }
            if !any {
                let nearest = (g.centre_rad.rem_euclid(TAU) / d_theta).round() as usize % nt;
                groove[nearest] = true;
            }
        }

        // Ordering: interleaved θ with z fastest, or θ fastest, whichever band is narrower.
        let mut index = vec![0usize; nt * m];
        let b = if 2 * m <= nt {
            for i in 0..nt {
                let pos = if i < nt - i { 2 * i } else { 2 * (nt - i) - 1 };
                for jj in 0..m {
                    index[i * m + jj] = pos * m + jj;
                }
            }
            2 * m
        } else {
            for i in 0..nt {
                for jj in 0..m {
                    index[i * m + jj] = jj * nt + i;
                }
            }
            nt
        };
        let n = nt * m;
        let band = BandCholesky::new(n, b);
        let padded = band.padded_len();
        Ok(Self {
            bearing: bearing.clone(),
            nt,
            nz,
            m,
            d_theta,
            d_z,
            beta,
            k_tilt: bearing.length_m / bearing.clearance_m,
            cos_n,
            sin_n,
            cos_h,
            sin_h,
            z_n,
            z_h,
            w_z,
            groove,
            index,
            band,
            h_t: vec![0.0; n],
            h3_t: vec![0.0; n],
            h_z: vec![0.0; nt * (nz - 1)],
            h3_z: vec![0.0; nt * (nz - 1)],
            work: vec![0.0; padded],
            p: vec![0.0; n],
            dp: vec![0.0; n],
            work2: vec![[0.0; 2]; n],
            work4: vec![[0.0; 4]; n],
            work8: vec![[0.0; 8]; n],
            active: vec![false; n],
            active_next: vec![false; n],
            factor_active: vec![false; n],
            factor_valid: false,
            saved_p: vec![0.0; n],
            saved_active: vec![false; n],
            last: None,
        })
    }

    /// The bearing this solver was built for.
    pub fn bearing(&self) -> &Bearing {
        &self.bearing
    }

    /// Number of unknowns N_θ (N_z − 2) and the half-bandwidth of the Reynolds matrix.
    pub fn system_size(&self) -> (usize, usize) {
        (self.band.order(), self.band_width())
    }

    fn band_width(&self) -> usize {
        if 2 * self.m <= self.nt {
            2 * self.m
        } else {
            self.nt
        }
    }

    /// The circumferential grid angles θ_i, rad.
    pub fn theta_nodes(&self) -> Vec<f64> {
        (0..self.nt).map(|i| i as f64 * self.d_theta).collect()
    }

    /// The axial grid positions z − z_c (m, from the bearing centre, both ends included).
    pub fn z_nodes_m(&self) -> Vec<f64> {
        self.z_n.iter().map(|z| z * self.bearing.length_m).collect()
    }

    /// Scale from P̂ (1/s) to pressure, 6 μ (R/C)² (Pa·s).
    pub(super) fn pressure_scale(&self) -> f64 {
        let rc = self.bearing.radius_m() / self.bearing.clearance_m;
        6.0 * self.bearing.viscosity_pa_s * rc * rc
    }

    /// The pressure field of the last solve, Pa, as N_θ × N_z values in row-major order:
    /// entry `i * N_z + j` is p(θ_i, z_j) with θ_i = 2π i/N_θ and z_j running from the
    /// z* = −½ end (j = 0) to the z* = +½ end (j = N_z − 1); both ends are 0. Negative
    /// half-Sommerfeld pressures are truncated. Empty before the first successful solve.
    pub fn pressure_field_pa(&self) -> Vec<f64> {
        if self.last.is_none() {
            return Vec::new();
        }
        let scale = self.pressure_scale();
        let mut out = vec![0.0; self.nt * self.nz];
        for i in 0..self.nt {
            for jj in 0..self.m {
                out[i * self.nz + jj + 1] = scale * self.p[i * self.m + jj].max(0.0);
            }
        }
        out
    }

    #[inline]
    pub(super) fn is_dirichlet(&self, node: usize) -> bool {
        self.groove[node / self.m] || self.active[node]
    }

    /// Validates the state and evaluates H, H³ at all cell faces. Invalidates the factor.
    pub(super) fn set_geometry(&mut self, s: &JournalState) -> Result<FilmMinimum, FilmError> {
        let min = s.validate(&self.bearing)?;
        let (nt, nz, m, k) = (self.nt, self.nz, self.m, self.k_tilt);
        for i in 0..nt {
            let (c, sn) = (self.cos_h[i], self.sin_h[i]);
            for jj in 0..m {
                let z = self.z_n[jj + 1];
                let h = 1.0 - (s.xi + k * s.s_x * z) * c - (s.eta + k * s.s_y * z) * sn;
                self.h_t[i * m + jj] = h;
                self.h3_t[i * m + jj] = h * h * h;
            }
            let (c, sn) = (self.cos_n[i], self.sin_n[i]);
            for j in 0..nz - 1 {
                let z = self.z_h[j];
                let h = 1.0 - (s.xi + k * s.s_x * z) * c - (s.eta + k * s.s_y * z) * sn;
                self.h_z[i * (nz - 1) + j] = h;
                self.h3_z[i * (nz - 1) + j] = h * h * h;
            }
        }
        self.factor_valid = false;
        Ok(min)
    }

    /// Face coefficients (east, west, north, south) of interior node (i, jj).
    #[inline]
    pub(super) fn faces(&self, i: usize, jj: usize) -> [f64; 4] {
        let (nt, nz, m) = (self.nt, self.nz, self.m);
        let im1 = if i == 0 { nt - 1 } else { i - 1 };
        [
            self.h3_t[i * m + jj],
            self.h3_t[im1 * m + jj],
            self.beta * self.h3_z[i * (nz - 1) + jj + 1],
            self.beta * self.h3_z[i * (nz - 1) + jj],
        ]
    }

    /// Assembles and factorises the matrix for the current film field and cavitated set.
    pub(super) fn factor(&mut self) -> Result<(), FilmError> {
        self.assemble();
        self.band.factor()?;
        self.factor_active.copy_from_slice(&self.active);
        self.factor_valid = true;
        Ok(())
    }

    /// Assembles the matrix of the current film field and cavitated set into `band`.
    fn assemble(&mut self) {
        let (nt, m) = (self.nt, self.m);
        self.band.clear();
        for i in 0..nt {
            let ip1 = if i + 1 == nt { 0 } else { i + 1 };
            for jj in 0..m {
                let node = i * m + jj;
                let k = self.index[node];
                if self.is_dirichlet(node) {
                    self.band.add_diagonal(k, 1.0);
                    continue;
                }
                let [east, west, north, south] = self.faces(i, jj);
                self.band.add_diagonal(k, east + west + north + south);
                let e = ip1 * m + jj;
                if !self.is_dirichlet(e) {
                    self.band.add_off_diagonal(k, self.index[e], -east);
                }
                if jj + 1 < m && !self.is_dirichlet(node + 1) {
                    self.band.add_off_diagonal(k, self.index[node + 1], -north);
                }
            }
        }
    }

    /// Unconstrained right-hand side b of node (i, jj): −Δθ² (Ω ∂H/∂θ + 2 ∂H/∂t).
    #[inline]
    pub(super) fn rhs_at(&self, s: &JournalState, omega: f64, i: usize, jj: usize) -> f64 {
        let m = self.m;
        let im1 = if i == 0 { self.nt - 1 } else { i - 1 };
        let wedge = omega * self.d_theta * (self.h_t[i * m + jj] - self.h_t[im1 * m + jj]);
        let c = self.bearing.clearance_m;
        let z = self.z_n[jj + 1];
        let h_dot = -(s.x_dot_m_s / c + self.k_tilt * s.s_x_dot * z) * self.cos_n[i]
            - (s.y_dot_m_s / c + self.k_tilt * s.s_y_dot * z) * self.sin_n[i];
        -(wedge + 2.0 * self.d_theta * self.d_theta * h_dot)
    }

    /// One linear solve with the current factor: fills `p`.
    pub(super) fn solve_linear(&mut self, s: &JournalState, omega: f64) {
        let (nt, m) = (self.nt, self.m);
        for i in 0..nt {
            for jj in 0..m {
                let node = i * m + jj;
                let value = if self.is_dirichlet(node) {
                    0.0
                } else {
                    self.rhs_at(s, omega, i, jj)
                };
                self.work[self.index[node]] = value;
            }
        }
        self.band.solve_in_place(&mut self.work);
        for node in 0..nt * m {
            self.p[node] = self.work[self.index[node]];
        }
    }

    /// Solves for the pressure of the current geometry; `warm` keeps the cavitated set of
    /// the previous solve as the starting guess (Reynolds model). Returns the number of
    /// linear solves performed.
    pub(super) fn solve_pressure(
        &mut self,
        s: &JournalState,
        omega: f64,
        warm: bool,
    ) -> Result<usize, FilmError> {
        if self.bearing.cavitation == Cavitation::HalfSommerfeld || !warm {
            self.active.fill(false);
        }
        for iteration in 1..=MAX_CAVITATION_ITERATIONS {
            if !self.factor_valid || self.active != self.factor_active {
                self.factor()?;
            }
            self.solve_linear(s, omega);
            if self.bearing.cavitation == Cavitation::HalfSommerfeld
                || !self.update_active(s, omega)
            {
                return Ok(iteration);
            }
        }
        Err(FilmError::CavitationNotConverged {
            iterations: MAX_CAVITATION_ITERATIONS,
        })
    }

    /// Primal–dual active-set update; returns whether the cavitated set changed.
    fn update_active(&mut self, s: &JournalState, omega: f64) -> bool {
        let (nt, m) = (self.nt, self.m);
        let p_scale = self.p.iter().fold(0.0f64, |a, &v| a.max(v.abs()));
        let mut changed = false;
        for i in 0..nt {
            let ip1 = if i + 1 == nt { 0 } else { i + 1 };
            let im1 = if i == 0 { nt - 1 } else { i - 1 };
            for jj in 0..m {
                let node = i * m + jj;
                let next = if self.groove[i] {
                    false
                } else if self.active[node] {
                    // Multiplier λ = (A P − b) of the unconstrained row, with P_node = 0.
                    let [east, west, north, south] = self.faces(i, jj);
                    let mut flux = east * self.p[ip1 * m + jj] + west * self.p[im1 * m + jj];
                    if jj + 1 < m {
                        flux += north * self.p[node + 1];
                    }
                    if jj > 0 {
                        flux += south * self.p[node - 1];
                    }
                    let b = self.rhs_at(s, omega, i, jj);
                    let lambda = -flux - b;
                    lambda >= -1e-12 * (b.abs() + flux.abs())
                } else {
                    self.p[node] < -1e-13 * p_scale
                };
                self.active_next[node] = next;
                changed |= next != self.active[node];
            }
        }
        if changed {
            std::mem::swap(&mut self.active, &mut self.active_next);
        }
        changed
    }

    /// Whether interior node `node` carries (positive) film pressure in the last solution:
    /// the nodes that enter the forces and their derivatives.
    #[inline]
    pub(super) fn carries_pressure(&self, node: usize) -> bool {
        !self.is_dirichlet(node) && self.p[node] > 0.0
    }

    /// Records the state of the last successful solve.
    pub(super) fn set_last(&mut self, s: &JournalState, omega: f64) {
        self.last = Some((*s, omega));
    }
}

/// Wraps an angle to (−π, π].
pub(crate) fn wrap_angle(a: f64) -> f64 {
    let w = (a + PI).rem_euclid(TAU) - PI;
    if w <= -PI {
        w + TAU
    } else {
        w
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::film::bearing::Grid;

    fn solver(grid: Grid) -> FilmSolver {
        let b = Bearing::new(0.05, 0.025, 50e-6, 0.01)
            .unwrap()
            .with_grid(grid);
        FilmSolver::new(&b).unwrap()
    }

    #[test]
    fn both_orderings_give_the_same_pressure() {
        // 12 θ nodes and 11 interior z nodes: θ fastest (band 12 < 22); 48 θ nodes:
        // interleaved. Compare at common nodes via the 48-node solver restricted ×4.
        let s = JournalState::from_cartesian(0.4, 0.3, 1e-4, -2e-4);
        let mut a = solver(Grid::new(12, 13));
        let mut b = solver(Grid::new(12, 13));
        assert_eq!(a.system_size(), (12 * 11, 12));
        // Force the other ordering on `b` by rebuilding its index and band.
        let (nt, m) = (b.nt, b.m);
        for i in 0..nt {
            let pos = if i < nt - i { 2 * i } else { 2 * (nt - i) - 1 };
            for jj in 0..m {
                b.index[i * m + jj] = pos * m + jj;
            }
        }
        b.band = BandCholesky::new(nt * m, 2 * m);
        b.work = vec![0.0; b.band.padded_len()];
        for sv in [&mut a, &mut b] {
            sv.set_geometry(&s).unwrap();
            sv.solve_pressure(&s, 100.0, false).unwrap();
        }
        for (x, y) in a.p.iter().zip(&b.p) {
            assert!((x - y).abs() <= 1e-12 * (1.0 + x.abs()), "{x} {y}");
        }
    }

    #[test]
    fn discrete_solution_satisfies_the_stencil() {
        let s = JournalState::from_cartesian(0.5, -0.2, 0.0, 1e-4);
        let mut sv = solver(Grid::new(36, 9));
        sv.set_geometry(&s).unwrap();
        sv.solve_pressure(&s, 50.0, false).unwrap();
        let (nt, m) = (sv.nt, sv.m);
        let mut max_res: f64 = 0.0;
        for i in 0..nt {
            let ip1 = (i + 1) % nt;
            let im1 = (i + nt - 1) % nt;
            for jj in 0..m {
                let [e, w, n, so] = sv.faces(i, jj);
                let pc = sv.p[i * m + jj];
                let pn = if jj + 1 < m {
                    sv.p[i * m + jj + 1]
                } else {
                    0.0
                };
                let ps = if jj > 0 { sv.p[i * m + jj - 1] } else { 0.0 };
                let ap = (e + w + n + so) * pc
                    - e * sv.p[ip1 * m + jj]
                    - w * sv.p[im1 * m + jj]
                    - n * pn
                    - so * ps;
                max_res = max_res.max((ap - sv.rhs_at(&s, 50.0, i, jj)).abs());
            }
        }
        assert!(max_res < 1e-12, "residual {max_res}");
    }

    #[test]
    fn swift_stieber_solution_satisfies_complementarity() {
        let b = Bearing::new(0.05, 0.04, 50e-6, 0.01)
            .unwrap()
            .with_grid(Grid::new(48, 11))
            .with_cavitation(Cavitation::Reynolds)
            .with_groove(0.3, 0.2);
        let mut sv = FilmSolver::new(&b).unwrap();
        let s = JournalState::from_cartesian(0.5, 0.4, 1e-4, 0.0).with_velocity(1e-3, 0.0);
        let omega = 200.0;
        sv.set_geometry(&s).unwrap();
        let iterations = sv.solve_pressure(&s, omega, false).unwrap();
        assert!(iterations > 1);
        let (nt, m) = (sv.nt, sv.m);
        let pmax = sv.p.iter().fold(0.0f64, |a, &v| a.max(v));
        let (mut active, mut free) = (0, 0);
        for i in 0..nt {
            let ip1 = (i + 1) % nt;
            let im1 = (i + nt - 1) % nt;
            for jj in 0..m {
                let node = i * m + jj;
                if sv.groove[i] {
                    assert_eq!(sv.p[node], 0.0);
                    continue;
                }
                let [e, w, n, so] = sv.faces(i, jj);
                let pn = if jj + 1 < m { sv.p[node + 1] } else { 0.0 };
                let ps = if jj > 0 { sv.p[node - 1] } else { 0.0 };
                let ap = (e + w + n + so) * sv.p[node]
                    - e * sv.p[ip1 * m + jj]
                    - w * sv.p[im1 * m + jj]
                    - n * pn
                    - so * ps;
                let lambda = ap - sv.rhs_at(&s, omega, i, jj);
                let scale = (e + w + n + so) * pmax;
                assert!(sv.p[node] >= -1e-12 * pmax, "P < 0");
                assert!(lambda >= -1e-10 * scale, "λ = {lambda} < 0");
                assert!((sv.p[node] * lambda).abs() <= 1e-10 * pmax * scale);
                if sv.active[node] {
                    active += 1;
                } else {
                    free += 1;
                }
            }
        }
        assert!(active > 0 && free > 0);
    }

    #[test]
    fn solver_is_send_and_clone() {
        fn assert_send<T: Send + Clone>() {}
        assert_send::<FilmSolver>();
    }

    #[test]
    fn wrap_angle_range() {
        assert!((wrap_angle(3.0 * PI) - PI).abs() < 1e-12);
        assert!((wrap_angle(-PI) - PI).abs() < 1e-12);
        assert!((wrap_angle(0.1 - TAU) - 0.1).abs() < 1e-12);
    }
}
