//! Linearised film coefficients: the eight stiffness and damping coefficients of eq. 16 by
//! centred differences (as the paper), and the exact tangent (4 × 4 Jacobian of force and
//! moment with respect to displacement, slope and their rates) from the factorised
//! Reynolds matrix.

use super::bearing::Cavitation;
use super::error::FilmError;
use super::forces::{check_omega, integrate_field, FilmSolution};
use super::geometry::JournalState;
use super::reynolds::FilmSolver;
use serde::{Deserialize, Serialize};

/// Perturbation sizes of the centred differences (eq. 16), dimensionless.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct CoefficientOptions {
    /// Δx / C (and Δy / C). The paper's baseline: 1e-4.
    pub displacement_step: f64,
    /// Δẋ / (C |Ω|) (and Δẏ). The paper's baseline: 1e-4.
    pub velocity_step: f64,
}

impl Default for CoefficientOptions {
    fn default() -> Self {
        Self {
            displacement_step: 1e-4,
            velocity_step: 1e-4,
        }
    }
}

/// The eight linearised film coefficients of eq. 16 at one operating point, row-major
/// `[[xx, xy], [yx, yy]]`: K_ij = −∂F_i/∂x_j, C_ij = −∂F_i/∂ẋ_j.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct DynamicCoefficients {
    /// Stiffness K, N/m.
    pub k: [[f64; 2]; 2],
    /// Damping C, N·s/m.
    pub c: [[f64; 2]; 2],
    /// K C_r / W (C_r the radial clearance, W the load magnitude); `None` at zero load.
    pub k_dimensionless: Option<[[f64; 2]; 2]>,
    /// C |Ω| C_r / W; `None` at zero load.
    pub c_dimensionless: Option<[[f64; 2]; 2]>,
    /// Load magnitude W = |F| at the operating point, N.
    pub load_n: f64,
}

impl DynamicCoefficients {
    fn new(k: [[f64; 2]; 2], c: [[f64; 2]; 2], load: f64, clearance: f64, omega: f64) -> Self {
        let scale = |m: [[f64; 2]; 2], f: f64| m.map(|row| row.map(|v| v * f));
        let (k_dimensionless, c_dimensionless) = if load > 0.0 {
            (
                Some(scale(k, clearance / load)),
                Some(scale(c, clearance * omega.abs() / load)),
            )
        } else {
            (None, None)
        };
        Self {
            k,
            c,
            k_dimensionless,
            c_dimensionless,
            load_n: load,
        }
    }
}

/// Derivatives of the generalised force f = [F_x, F_y, M_φx, M_φy] (N, N, N·m, N·m) of one
/// bearing with respect to the journal state, exact for the discrete model (tangent of the
/// factorised system; cavitated set frozen).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct FilmJacobian {
    /// ∂f_i/∂d_j with d = [x (m), y (m), S_x, S_y]: units N/m, N, N·m/m, N·m.
    pub displacement: [[f64; 4]; 4],
    /// ∂f_i/∂v_j with v = [ẋ (m/s), ẏ (m/s), Ṡ_x (1/s), Ṡ_y (1/s)].
    pub velocity: [[f64; 4]; 4],
}

impl FilmJacobian {
    /// The 2 × 2 stiffness K_ij = −∂F_i/∂x_j (N/m), comparable with eq. 16.
    pub fn stiffness(&self) -> [[f64; 2]; 2] {
        let d = &self.displacement;
        [[-d[0][0], -d[0][1]], [-d[1][0], -d[1][1]]]
    }

    /// The 2 × 2 damping C_ij = −∂F_i/∂ẋ_j (N·s/m).
    pub fn damping(&self) -> [[f64; 2]; 2] {
        let v = &self.velocity;
        [[-v[0][0], -v[0][1]], [-v[1][0], -v[1][1]]]
    }

    /// The 4 × 4 stiffness −∂f/∂d reordered to the per-node DOF order q = [x, φx, y, φy]
    /// with generalised forces [F_x, M_φx, F_y, M_φy] (slopes stand for φx, φy).
    pub fn stiffness_dof_order(&self) -> [[f64; 4]; 4] {
        reorder(&self.displacement)
    }

    /// The 4 × 4 damping −∂f/∂v in the DOF order q = [x, φx, y, φy].
    pub fn damping_dof_order(&self) -> [[f64; 4]; 4] {
        reorder(&self.velocity)
    }
}

impl FilmJacobian {
    /// The eight coefficients of eq. 16 from this tangent, with the load of `base` (the
    /// solution at the same state) for the dimensionless forms.
    pub fn coefficients(
        &self,
        base: &FilmSolution,
        clearance_m: f64,
        omega_rad_s: f64,
    ) -> DynamicCoefficients {
        DynamicCoefficients::new(
            self.stiffness(),
            self.damping(),
            base.load_capacity_n,
            clearance_m,
            omega_rad_s,
        )
    }
}

/// How the eight dynamic coefficients of eq. 16 are obtained.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum CoefficientMethod {
    /// Centred differences with the paper's baseline steps (eq. 16 as written): four
    /// factorisations and nine solves.
    #[default]
    CentredDifferences,
    /// The exact tangent of the discrete model (one factorisation, eight right-hand sides):
    /// the limit of the centred differences as the steps go to zero; within 3e-4 of them
    /// for half-Sommerfeld films. Reynolds-model films use centred differences regardless
    /// (their tangent holds the cavitated set fixed and differs by up to ~0.2 %).
    Tangent,
}

/// Spin speed must be finite and non-zero (the coefficient steps and the dimensionless
/// damping scale with |Ω|).
fn check_nonzero_omega(omega_rad_s: f64) -> Result<(), FilmError> {
    check_omega(omega_rad_s)?;
    if omega_rad_s == 0.0 {
        return Err(FilmError::InvalidParameter {
            name: "omega_rad_s",
            value: omega_rad_s,
            reason: "must be non-zero for dimensionless coefficient steps",
        });
    }
    Ok(())
}

/// −J with rows/columns mapped from [x, y, S_x, S_y] to [x, φx, y, φy].
fn reorder(j: &[[f64; 4]; 4]) -> [[f64; 4]; 4] {
    const MAP: [usize; 4] = [0, 2, 1, 3];
    let mut out = [[0.0; 4]; 4];
    for (r, row) in out.iter_mut().enumerate() {
        for (c, v) in row.iter_mut().enumerate() {
            *v = -j[MAP[r]][MAP[c]];
        }
    }
    out
}

/// Which halves of a [`FilmJacobian`] a tangent evaluation computes.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(crate) enum TangentParts {
    /// ∂f/∂[x, y, S_x, S_y] only (the Newton matrix).
    Displacement,
    /// ∂f/∂[ẋ, ẏ, Ṡ_x, Ṡ_y] only.
    Velocity,
    /// Both.
    Both,
}

/// The state derivative a tangent solve differentiates along.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(super) enum Direction {
    /// ξ, η, S_x, S_y (per unit of the dimensionless quantity).
    Displacement(usize),
    /// ẋ, ẏ (per m/s), Ṡ_x, Ṡ_y (per 1/s).
    Velocity(usize),
}

impl FilmSolver {
    /// The eight coefficients of eq. 16 by centred differences with the paper's baseline
    /// steps (1e-4), plus the solution at the operating point.
    pub fn coefficients(
        &mut self,
        state: &JournalState,
        omega_rad_s: f64,
    ) -> Result<(FilmSolution, DynamicCoefficients), FilmError> {
        self.coefficients_with(state, omega_rad_s, &CoefficientOptions::default())
    }

    /// The eight coefficients of eq. 16 by centred differences with the given steps.
    ///
    /// Velocity perturbations (Δẋ = δ_v C |Ω|) change only the right-hand side and reuse
    /// the factorisation of the operating point; displacement perturbations (Δx = δ_x C)
    /// refactorise. Four factorisations and nine solves in all for half-Sommerfeld. After
    /// the call the solver's pressure field is that of the operating point.
    pub fn coefficients_with(
        &mut self,
        state: &JournalState,
        omega_rad_s: f64,
        options: &CoefficientOptions,
    ) -> Result<(FilmSolution, DynamicCoefficients), FilmError> {
        check_nonzero_omega(omega_rad_s)?;
        for (name, value) in [
            ("displacement_step", options.displacement_step),
            ("velocity_step", options.velocity_step),
        ] {
            if !(value.is_finite() && value > 0.0 && value < 0.1) {
                return Err(FilmError::InvalidParameter {
                    name,
                    value,
                    reason: "must lie in (0, 0.1)",
                });
            }
        }
        let c_r = self.bearing.clearance_m;
        let base = self.solve(state, omega_rad_s)?;
        self.saved_p.copy_from_slice(&self.p);
        self.saved_active.copy_from_slice(&self.active);

        // Velocity perturbations: same film field, same factor.
        let dv = options.velocity_step * c_r * omega_rad_s.abs();
        let mut c = [[0.0; 2]; 2];
        for j in 0..2 {
            let mut f = [[0.0; 4]; 2];
            for (side, sign) in [1.0, -1.0].into_iter().enumerate() {
                let mut s = *state;
                if j == 0 {
                    s.x_dot_m_s += sign * dv;
                } else {
                    s.y_dot_m_s += sign * dv;
                }
                self.active.copy_from_slice(&self.saved_active);
                self.solve_pressure(&s, omega_rad_s, true)?;
                f[side] = self.generalised_force();
            }
            for (i, row) in c.iter_mut().enumerate() {
                row[j] = -(f[0][i] - f[1][i]) / (2.0 * dv);
            }
        }

        // Displacement perturbations: new film fields.
        let dx = options.displacement_step;
        let mut k = [[0.0; 2]; 2];
        for j in 0..2 {
            let mut f = [[0.0; 4]; 2];
            for (side, sign) in [1.0, -1.0].into_iter().enumerate() {
                let mut s = *state;
                if j == 0 {
                    s.xi += sign * dx;
                } else {
                    s.eta += sign * dx;
                }
                self.set_geometry(&s)?;
                self.active.copy_from_slice(&self.saved_active);
                self.solve_pressure(&s, omega_rad_s, true)?;
                f[side] = self.generalised_force();
            }
            for (i, row) in k.iter_mut().enumerate() {
                row[j] = -(f[0][i] - f[1][i]) / (2.0 * dx * c_r);
            }
        }
        // Leave the operating point's field behind (the factor is stale).
        self.p.copy_from_slice(&self.saved_p);
        self.active.copy_from_slice(&self.saved_active);
        self.factor_valid = false;
        self.set_last(state, omega_rad_s);
        let all = k.iter().chain(c.iter()).flatten();
        if all.into_iter().any(|v| !v.is_finite()) {
            return Err(FilmError::NonFiniteResult {
                what: "dynamic coefficients",
            });
        }
        Ok((
            base,
            DynamicCoefficients::new(k, c, base.load_capacity_n, c_r, omega_rad_s),
        ))
    }

    /// The eight coefficients of eq. 16 by the chosen method (see [`CoefficientMethod`]).
    pub fn coefficients_by(
        &mut self,
        state: &JournalState,
        omega_rad_s: f64,
        method: CoefficientMethod,
    ) -> Result<(FilmSolution, DynamicCoefficients), FilmError> {
        match method {
            CoefficientMethod::CentredDifferences => self.coefficients(state, omega_rad_s),
            // The frozen-cavitated-set tangent of the Reynolds model differs from centred
            // differences by up to ~0.2 % where the steps move the cavitation boundary
            // (docs/validation.md): eq. 16 as written there.
            CoefficientMethod::Tangent if self.bearing.cavitation == Cavitation::Reynolds => {
                self.coefficients(state, omega_rad_s)
            }
            CoefficientMethod::Tangent => self.coefficients_from_tangent(state, omega_rad_s),
        }
    }

    /// The eight coefficients K_ij = −∂F_i/∂x_j, C_ij = −∂F_i/∂ẋ_j (eq. 16) taken from the
    /// exact tangent of the discrete model ([`FilmSolver::jacobian`]: one factorisation,
    /// eight right-hand sides) instead of centred differences. They agree with eq. 16's
    /// centred differences (baseline steps) to well within the paper's 0.2 % (see
    /// docs/validation.md); for the Reynolds cavitation model the tangent holds the
    /// cavitated set fixed.
    pub fn coefficients_from_tangent(
        &mut self,
        state: &JournalState,
        omega_rad_s: f64,
    ) -> Result<(FilmSolution, DynamicCoefficients), FilmError> {
        check_nonzero_omega(omega_rad_s)?;
        let (base, jac) = self.jacobian(state, omega_rad_s)?;
        Ok((
            base,
            jac.coefficients(&base, self.bearing.clearance_m, omega_rad_s),
        ))
    }

    /// The exact tangent at the state of the last successful solve, from the factorisation
    /// still held (no refactorisation), with the requested `parts` (the others zero):
    /// `None` if the solver's last solve was not of `state` at `omega_rad_s` or its factor
    /// is no longer that state's.
    pub(crate) fn jacobian_of_last_solve(
        &mut self,
        state: &JournalState,
        omega_rad_s: f64,
        parts: TangentParts,
    ) -> Result<Option<FilmJacobian>, FilmError> {
        if !self.factor_valid || self.last != Some((*state, omega_rad_s)) {
            return Ok(None);
        }
        self.tangent_at_base(omega_rad_s, parts).map(Some)
    }

    /// The exact tangent of the discrete model at `state`: one factorisation and eight
    /// back-substitutions (A dP = ∂b − ∂A P for displacements and slopes, A dP = ∂b for
    /// their rates), integrated over the pressurised nodes.
    pub fn jacobian(
        &mut self,
        state: &JournalState,
        omega_rad_s: f64,
    ) -> Result<(FilmSolution, FilmJacobian), FilmError> {
        let base = self.solve(state, omega_rad_s)?;
        Ok((base, self.tangent_at_base(omega_rad_s, TangentParts::Both)?))
    }

    /// The 4 × 4 tangents at the state just solved (valid factor).
    fn tangent_at_base(
        &mut self,
        omega_rad_s: f64,
        parts: TangentParts,
    ) -> Result<FilmJacobian, FilmError> {
        let c_r = self.bearing.clearance_m;
        let mut jac = FilmJacobian {
            displacement: [[0.0; 4]; 4],
            velocity: [[0.0; 4]; 4],
        };
        let all = [
            Direction::Displacement(0),
            Direction::Displacement(1),
            Direction::Displacement(2),
            Direction::Displacement(3),
            Direction::Velocity(0),
            Direction::Velocity(1),
            Direction::Velocity(2),
            Direction::Velocity(3),
        ];
        let dirs = match parts {
            TangentParts::Displacement => &all[..4],
            TangentParts::Velocity => &all[4..],
            TangentParts::Both => &all[..],
        };
        let cols = self.tangent_columns(omega_rad_s, dirs);
        for (col, dir) in cols.iter().zip(dirs) {
            match *dir {
                Direction::Displacement(q) => {
                    let unit = if q < 2 { 1.0 / c_r } else { 1.0 };
                    for (row, v) in jac.displacement.iter_mut().zip(col) {
                        row[q] = v * unit;
                    }
                }
                Direction::Velocity(q) => {
                    for (row, v) in jac.velocity.iter_mut().zip(col) {
                        row[q] = *v;
                    }
                }
            }
        }
        let all = jac.displacement.iter().chain(jac.velocity.iter()).flatten();
        if all.into_iter().any(|v| !v.is_finite()) {
            return Err(FilmError::NonFiniteResult {
                what: "film Jacobian",
            });
        }
        Ok(jac)
    }

    /// d[F_x, F_y, M_φx, M_φy] along up to eight state directions at once, using the
    /// current factor (call right after a solve of the state to differentiate at). The
    /// back-substitution runs over 2, 4 or 8 right-hand sides, whichever fits `dirs`.
    pub(super) fn tangent_columns(&mut self, omega: f64, dirs: &[Direction]) -> [[f64; 4]; 8] {
        macro_rules! with_buffer {
            ($field:ident) => {{
                let mut buf = std::mem::take(&mut self.$field);
                let out = self.tangent_into(omega, dirs, &mut buf);
                self.$field = buf;
                out
            }};
        }
        match dirs.len() {
            0..=2 => with_buffer!(work2),
            3..=4 => with_buffer!(work4),
            _ => with_buffer!(work8),
        }
    }

    fn tangent_into<const R: usize>(
        &mut self,
        omega: f64,
        dirs: &[Direction],
        work: &mut [[f64; R]],
    ) -> [[f64; 4]; 8] {
        debug_assert!(self.factor_valid && dirs.len() <= R);
        let (nt, nz, m, k) = (self.nt, self.nz, self.m, self.k_tilt);
        let c_r = self.bearing.clearance_m;
        let dt2 = self.d_theta * self.d_theta;
        let g = |q: usize, c: f64, sn: f64, z: f64| match q {
            0 => -c,
            1 => -sn,
            2 => -k * z * c,
            _ => -k * z * sn,
        };
        for i in 0..nt {
            let im1 = if i == 0 { nt - 1 } else { i - 1 };
            let ip1 = if i + 1 == nt { 0 } else { i + 1 };
            for jj in 0..m {
                let node = i * m + jj;
                let row = &mut work[self.index[node]];
                *row = [0.0; R];
                if self.groove[i] || self.active[node] {
                    continue;
                }
                let z = self.z_n[jj + 1];
                let he = self.h_t[node];
                let hw = self.h_t[im1 * m + jj];
                let hn = self.h_z[i * (nz - 1) + jj + 1];
                let hs = self.h_z[i * (nz - 1) + jj];
                let pc = self.p[node];
                let pe = self.p[ip1 * m + jj];
                let pw = self.p[im1 * m + jj];
                let pn = if jj + 1 < m { self.p[node + 1] } else { 0.0 };
                let ps = if jj > 0 { self.p[node - 1] } else { 0.0 };
                for (r, dir) in dirs.iter().enumerate() {
                    row[r] = match *dir {
                        Direction::Velocity(q) => {
                            let unit = if q < 2 { 1.0 / c_r } else { 1.0 };
                            -2.0 * dt2 * unit * g(q, self.cos_n[i], self.sin_n[i], z)
                        }
                        Direction::Displacement(q) => {
                            let ge = g(q, self.cos_h[i], self.sin_h[i], z);
                            let gw = g(q, self.cos_h[im1], self.sin_h[im1], z);
                            let gn = g(q, self.cos_n[i], self.sin_n[i], self.z_h[jj + 1]);
                            let gs = g(q, self.cos_n[i], self.sin_n[i], self.z_h[jj]);
                            let da_p = 3.0
                                * (he * he * ge * (pc - pe)
                                    + hw * hw * gw * (pc - pw)
                                    + self.beta
                                        * (hn * hn * gn * (pc - pn) + hs * hs * gs * (pc - ps)));
                            let db = -omega * self.d_theta * (ge - gw);
                            db - da_p
                        }
                    };
                }
            }
        }
        self.band.solve_multi_in_place(work);
        let mut out = [[0.0; 4]; 8];
        for (r, col) in out.iter_mut().enumerate().take(dirs.len()) {
            for node in 0..nt * m {
                self.dp[node] = work[self.index[node]][r];
            }
            *col = integrate_field(self, &self.p, Some(&self.dp));
        }
        out
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::film::{Bearing, Cavitation};

    /// Largest relative difference between tangent and centred-difference coefficients,
    /// per coefficient, relative to the largest entry of the same 2 × 2 matrix (cross and
    /// direct terms differ by an order of magnitude at small ε, so an entry-wise relative
    /// measure would compare round-off of the small ones).
    fn worst(a: &DynamicCoefficients, b: &DynamicCoefficients) -> f64 {
        let rel = |x: &[[f64; 2]; 2], y: &[[f64; 2]; 2]| {
            let scale = y.iter().flatten().fold(0.0f64, |m, v| m.max(v.abs()));
            x.iter()
                .flatten()
                .zip(y.iter().flatten())
                .fold(0.0f64, |m, (p, q)| m.max((p - q).abs() / scale))
        };
        rel(&a.k, &b.k).max(rel(&a.c, &b.c))
    }

    #[test]
    fn tangent_coefficients_match_centred_differences_to_the_papers_tolerance() {
        // The paper accepts coefficients whose step-size sensitivity is ≤ 0.2 %; the tangent
        // is the zero-step limit of the centred differences, so it must agree to that too.
        // Measured worst case (half-Sommerfeld, with and without a groove): 3.0e-4 at
        // ε = 0.05, where the cavitation boundary cuts most cells; ≤ 1e-6 for ε ≥ 0.4.
        let omega = crate::units::rpm_to_rad_s(3000.0);
        let table1 = Bearing::new(0.06, 0.066, 30e-6, 9e-3).unwrap();
        let grooved = table1
            .clone()
            .with_groove(90f64.to_radians(), 20f64.to_radians());
        let states = [
            (0.05, 1.4, 0.0, 0.0),
            (0.15, 1.2, 0.002, 1.0),
            (0.4, 0.9, 0.0, 0.0),
            (0.8, 0.7, 0.002, 1.2),
            (0.9, 0.5, 0.004, 2.0),
        ];
        let mut overall = 0.0f64;
        for bearing in [table1.clone(), grooved] {
            let mut solver = FilmSolver::new(&bearing).unwrap();
            for &(eps, phi, tilt_deg, azimuth) in &states {
                let state = JournalState::from_polar(eps, phi, f64::to_radians(tilt_deg), azimuth);
                let (_, cd) = solver.coefficients(&state, omega).unwrap();
                let (sol, tan) = solver
                    .coefficients_by(&state, omega, CoefficientMethod::Tangent)
                    .unwrap();
                let d = worst(&tan, &cd);
                overall = overall.max(d);
                assert!(d < 2e-3, "ε = {eps}, tilt {tilt_deg}°: {d:.3e}");
                assert!(d > 0.0, "the two methods are computed independently");
                assert_eq!(tan.load_n, sol.load_capacity_n);
                // The solver is left at the operating point either way.
                assert_eq!(solver.pressure_field_pa(), {
                    solver.solve(&state, omega).unwrap();
                    solver.pressure_field_pa()
                });
            }
        }
        assert!(overall < 5e-4, "worst {overall:.3e}");
        // Reynolds cavitation: the method falls back to eq. 16's centred differences.
        let reynolds = table1.with_cavitation(Cavitation::Reynolds);
        let mut solver = FilmSolver::new(&reynolds).unwrap();
        let state = JournalState::from_polar(0.4, 0.9, 0.0, 0.0);
        let (_, cd) = solver.coefficients(&state, omega).unwrap();
        let (_, by) = solver
            .coefficients_by(&state, omega, CoefficientMethod::Tangent)
            .unwrap();
        assert_eq!(cd, by);
    }

    #[test]
    fn tangent_of_the_last_solve_reuses_the_factor_only_for_that_state() {
        let omega = 300.0;
        let bearing = Bearing::new(0.06, 0.066, 30e-6, 9e-3).unwrap();
        let mut solver = FilmSolver::new(&bearing).unwrap();
        let a = JournalState::from_polar(0.5, 1.0, 2e-5, 0.3);
        let b = JournalState::from_polar(0.5, 1.1, 2e-5, 0.3);
        let (_, full) = solver.jacobian(&a, omega).unwrap();
        solver.solve(&a, omega).unwrap();
        let both = TangentParts::Both;
        let reused = solver
            .jacobian_of_last_solve(&a, omega, both)
            .unwrap()
            .unwrap();
        assert_eq!(reused, full);
        // Either half alone (4 right-hand sides) is the same numbers, the other half zero.
        let d = solver
            .jacobian_of_last_solve(&a, omega, TangentParts::Displacement)
            .unwrap()
            .unwrap();
        let v = solver
            .jacobian_of_last_solve(&a, omega, TangentParts::Velocity)
            .unwrap()
            .unwrap();
        for r in 0..4 {
            for c in 0..4 {
                let (x, y) = (full.displacement[r][c], full.velocity[r][c]);
                assert!((d.displacement[r][c] - x).abs() <= 1e-12 * x.abs());
                assert!((v.velocity[r][c] - y).abs() <= 1e-12 * y.abs());
                assert_eq!((d.velocity[r][c], v.displacement[r][c]), (0.0, 0.0));
            }
        }
        assert!(solver
            .jacobian_of_last_solve(&b, omega, both)
            .unwrap()
            .is_none());
        assert!(solver
            .jacobian_of_last_solve(&a, -omega, both)
            .unwrap()
            .is_none());
        solver.coefficients(&a, omega).unwrap(); // leaves a stale factor behind
        assert!(solver
            .jacobian_of_last_solve(&a, omega, both)
            .unwrap()
            .is_none());
    }
}
