//! The eigen-model of eq. 15: the full assembly, or a Craig–Bampton reduction with the
//! journal (and linear-support) x, y DOFs retained, and the modes at one speed.
//!
//! **Craig–Bampton** (docs/theory.md, "Rotordynamics"). Split the DOFs into the retained
//! boundary set b (x and y of every support node, where K_oil and C_oil act) and the
//! interior i. With K₀ = K_s + K_b (shaft plus the model's linear supports), the basis is
//!
//! T = [[I, 0], [Ψ, Φ]],  Ψ = −K₀,ii⁻¹ K₀,ib (constraint modes),
//! Φ = the `n_modes` lowest modes of (K₀,ii, M_ii) (fixed-interface modes),
//!
//! enriched by residual vectors R = K₀,ii⁻¹ (A_ii Ψ + A_ib) for A = M and A = G: the static
//! interior response to the inertia and gyroscopic loads of the constraint modes. Plain
//! Craig–Bampton converges slowly here (the gyroscopic coupling of the journal motion into
//! the spans is spread over many fixed-interface modes: 1e-5 relative needs ~40 of them on
//! the default rig); with R, 8 modes give ≤ 2e-6 on the lowest 8 whirl frequencies
//! (docs/validation.md). q = T r, r = [q_b; η]. M, K₀, C_s + C_b and G are projected once (Tᵀ A T). Because the
//! boundary block of T is the identity, the journal coefficients add to the reduced K and C
//! unchanged at the retained coordinates, so per speed only K_oil, C_oil and Ω G change and
//! each speed is one small eigen-solve. The cMAC of eq. 18 is exact in reduced coordinates:
//! φ = T r gives φ_aᴴ M φ_b = r_aᴴ (Tᵀ M T) r_b.

use nalgebra::{Cholesky, DMatrix, DVector, SymmetricEigen};

use super::error::{invalid, DynamicsError};
use crate::rotor::modal::{whirl_from_orbits, RIGID_BODY_TOLERANCE};
use crate::rotor::{dof, quadratic_eigen, Assembly, Complex64, Dof, SupportCoefficients, Whirl};

/// Which eigen-model.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum ModelKind {
    /// All n DOFs (2n × 2n state space).
    Full,
    /// Craig–Bampton: retained support x, y DOFs, `n_modes` fixed-interface modes and the
    /// inertia/gyroscopic residual vectors.
    CraigBampton {
        /// Number of fixed-interface modes.
        n_modes: usize,
    },
}

/// One oscillatory mode at one speed (eigenvalue λ = −ζω_n + iω_d, Im λ > 0).
#[derive(Debug, Clone, PartialEq)]
pub struct DynMode {
    /// Eigenvalue λ (1/s).
    pub eigenvalue: Complex64,
    /// Damped natural (whirl) frequency Im λ / 2π (Hz).
    pub frequency_hz: f64,
    /// Undamped natural frequency |λ| / 2π (Hz).
    pub natural_frequency_hz: f64,
    /// Damping ratio ζ = −Re λ / |λ| (negative: unstable).
    pub damping_ratio: f64,
    /// Logarithmic decrement δ = −2π Re λ / Im λ.
    pub log_dec: f64,
    /// Whirl direction from the orbit sense at every node.
    pub whirl: Whirl,
    /// Σ r_f² / Σ (r_f² + r_b²) over the nodes: 1 pure forward, 0 pure backward.
    pub forward_fraction: f64,
    /// Mode shape in the model's coordinates (q for the full model, r for Craig–Bampton),
    /// mass-normalised (φᴴ M φ = 1) with its largest translation real and positive.
    pub shape: DVector<Complex64>,
}

/// The eigen-model: reduced (or full) M, K₀, C₀, G and the map back to q.
#[derive(Debug, Clone)]
pub struct DynamicModel {
    kind: ModelKind,
    n_nodes: usize,
    n_full: usize,
    /// q = T r (None: identity, full model).
    t: Option<DMatrix<f64>>,
    /// Rows of T for x and y of every node, interleaved [x₀, y₀, x₁, y₁, …] (2 n_nodes × m).
    xy: Option<DMatrix<f64>>,
    m: DMatrix<f64>,
    k: DMatrix<f64>,
    c: DMatrix<f64>,
    g: DMatrix<f64>,
    /// Model coordinate of (node, x) and (node, y) for each retained node.
    retained: Vec<(usize, usize, usize)>,
    /// Diagonal entries (M_xx, M_yy) of the full consistent mass matrix at every node (kg).
    node_mass: Vec<(f64, f64)>,
    /// Pinned nodes (x = y = 0, eliminated): support coefficients there act on no motion.
    pinned: Vec<usize>,
}

fn node_mass(asm: &Assembly) -> Vec<(f64, f64)> {
    (0..asm.n_nodes())
        .map(|nd| {
            (
                asm.m[(dof(nd, Dof::X), dof(nd, Dof::X))],
                asm.m[(dof(nd, Dof::Y), dof(nd, Dof::Y))],
            )
        })
        .collect()
}

fn solve_err(what: &str) -> DynamicsError {
    invalid("model", format!("{what} is singular"))
}

impl DynamicModel {
    /// The full model (every DOF of the assembly; the x, y of pinned supports eliminated).
    pub fn full(asm: &Assembly) -> Self {
        let n = asm.n_dof();
        if asm.pinned.is_empty() {
            let retained = (0..asm.n_nodes())
                .map(|nd| (nd, dof(nd, Dof::X), dof(nd, Dof::Y)))
                .collect();
            return Self {
                kind: ModelKind::Full,
                n_nodes: asm.n_nodes(),
                n_full: n,
                t: None,
                xy: None,
                m: asm.m.clone(),
                k: asm.stiffness(),
                c: asm.damping(),
                g: asm.g.clone(),
                retained,
                node_mass: node_mass(asm),
                pinned: Vec::new(),
            };
        }
        let free = asm.free_dofs();
        let t = DMatrix::from_fn(n, free.len(), |d, q| if free[q] == d { 1.0 } else { 0.0 });
        let position = |d: usize| free.binary_search(&d).ok();
        let retained = (0..asm.n_nodes())
            .filter_map(|nd| Some((nd, position(dof(nd, Dof::X))?, position(dof(nd, Dof::Y))?)))
            .collect();
        Self::projected(asm, ModelKind::Full, t, retained)
    }

    /// A model q = T r with the projected matrices.
    fn projected(
        asm: &Assembly,
        kind: ModelKind,
        t: DMatrix<f64>,
        retained: Vec<(usize, usize, usize)>,
    ) -> Self {
        let project = |a: &DMatrix<f64>| t.transpose() * a * &t;
        let m = project(&asm.m);
        let m = (&m + m.transpose()) * 0.5;
        let xy = DMatrix::from_fn(2 * asm.n_nodes(), t.ncols(), |p, q| {
            let d = if p % 2 == 0 { Dof::X } else { Dof::Y };
            t[(dof(p / 2, d), q)]
        });
        Self {
            kind,
            n_nodes: asm.n_nodes(),
            n_full: asm.n_dof(),
            k: project(&asm.stiffness()),
            c: project(&asm.damping()),
            g: project(&asm.g),
            m,
            xy: Some(xy),
            t: Some(t),
            retained,
            node_mass: node_mass(asm),
            pinned: asm.pinned.clone(),
        }
    }

    /// The Craig–Bampton model retaining x, y at every journal and linear-support node and
    /// at `extra_nodes`, with `n_modes` fixed-interface modes (clamped to the interior size)
    /// and the residual vectors of the module docs.
    pub fn craig_bampton(
        asm: &Assembly,
        n_modes: usize,
        extra_nodes: &[usize],
    ) -> Result<Self, DynamicsError> {
        let n = asm.n_dof();
        let mut nodes: Vec<usize> = asm
            .journals
            .iter()
            .map(|j| j.node)
            .chain(asm.linear_supports.iter().map(|s| s.node))
            .chain(asm.tabulated.iter().map(|s| s.node))
            .chain(extra_nodes.iter().copied())
            .filter(|nd| asm.pinned.binary_search(nd).is_err())
            .collect();
        nodes.sort_unstable();
        nodes.dedup();
        if let Some(&bad) = nodes.iter().find(|&&nd| nd >= asm.n_nodes()) {
            return Err(invalid("node", format!("{bad} beyond the mesh")));
        }
        if nodes.len() + asm.pinned.len() < 2 {
            return Err(invalid(
                "model",
                "Craig–Bampton needs at least two support nodes",
            ));
        }
        let b: Vec<usize> = nodes
            .iter()
            .flat_map(|&nd| [dof(nd, Dof::X), dof(nd, Dof::Y)])
            .collect();
        // Pinned DOFs are in neither set: they are zero.
        let mut is_b = vec![true; n];
        asm.free_dofs().iter().for_each(|&d| is_b[d] = false);
        b.iter().for_each(|&d| is_b[d] = true);
        let i: Vec<usize> = (0..n).filter(|&d| !is_b[d]).collect();
        let (nb, ni) = (b.len(), i.len());
        let k0 = asm.stiffness();
        let sub = |a: &DMatrix<f64>, r: &[usize], c: &[usize]| {
            DMatrix::from_fn(r.len(), c.len(), |p, q| a[(r[p], c[q])])
        };
        let k_ii = sub(&k0, &i, &i);
        let k_ib = sub(&k0, &i, &b);
        let m_ii = sub(&asm.m, &i, &i);
        let chol_k = Cholesky::new(k_ii.clone()).ok_or_else(|| solve_err("K_ii"))?;
        let psi = -chol_k.solve(&k_ib);
        // Fixed-interface modes: M_ii = L Lᵀ, L⁻¹ K_ii L⁻ᵀ v = ω² v, Φ = L⁻ᵀ v.
        let chol_m = Cholesky::new(m_ii).ok_or_else(|| solve_err("M_ii"))?;
        let l = chol_m.l();
        let linv_k = l
            .solve_lower_triangular(&k_ii)
            .ok_or_else(|| solve_err("M_ii"))?;
        let a = l
            .solve_lower_triangular(&linv_k.transpose())
            .ok_or_else(|| solve_err("M_ii"))?;
        let a = (&a + a.transpose()) * 0.5;
        let eig = SymmetricEigen::new(a);
        let mut order: Vec<usize> = (0..ni).collect();
        order.sort_by(|&p, &q| eig.eigenvalues[p].total_cmp(&eig.eigenvalues[q]));
        let nm = n_modes.min(ni);
        let v = DMatrix::from_fn(ni, nm, |p, q| eig.eigenvectors[(p, order[q])]);
        let phi = l
            .transpose()
            .solve_upper_triangular(&v)
            .ok_or_else(|| solve_err("M_ii"))?;
        // Residual vectors: the static interior response K_ii⁻¹ (A_ii Ψ + A_ib) to the inertia
        // (A = M) and gyroscopic (A = G) loads of the constraint modes, M_ii-orthogonalised
        // against Φ and each other (twice, modified Gram–Schmidt); dependent ones dropped.
        let m_ii_full = sub(&asm.m, &i, &i);
        let loads = [
            &m_ii_full * &psi + sub(&asm.m, &i, &b),
            sub(&asm.g, &i, &i) * &psi + sub(&asm.g, &i, &b),
        ];
        let mut cols: Vec<DVector<f64>> = (0..nm).map(|q| phi.column(q).into_owned()).collect();
        for ld in loads {
            let r = chol_k.solve(&ld);
            for q in 0..r.ncols() {
                let mut v = r.column(q).into_owned();
                let n0 = (v.transpose() * &m_ii_full * &v)[(0, 0)].sqrt();
                if n0 == 0.0 {
                    continue;
                }
                for _ in 0..2 {
                    for w in &cols {
                        let d = (w.transpose() * &m_ii_full * &v)[(0, 0)];
                        let ww = (w.transpose() * &m_ii_full * w)[(0, 0)];
                        v -= w * (d / ww);
                    }
                }
                let nv = (v.transpose() * &m_ii_full * &v)[(0, 0)].sqrt();
                if nv > 1e-8 * n0 {
                    cols.push(v / nv);
                }
            }
        }
        let n_vec = cols.len();
        let phi = DMatrix::from_fn(ni, n_vec, |p, q| cols[q][p]);
        let m_r = nb + n_vec;
        let mut t = DMatrix::zeros(n, m_r);
        for (p, &d) in b.iter().enumerate() {
            t[(d, p)] = 1.0;
        }
        for (p, &d) in i.iter().enumerate() {
            for q in 0..nb {
                t[(d, q)] = psi[(p, q)];
            }
            for q in 0..n_vec {
                t[(d, nb + q)] = phi[(p, q)];
            }
        }
        let retained = nodes
            .iter()
            .enumerate()
            .map(|(p, &nd)| (nd, 2 * p, 2 * p + 1))
            .collect();
        Ok(Self::projected(
            asm,
            ModelKind::CraigBampton { n_modes: nm },
            t,
            retained,
        ))
    }

    /// Which model this is.
    pub fn kind(&self) -> ModelKind {
        self.kind
    }

    /// Number of model coordinates (n for the full model, retained + modes for CB).
    pub fn size(&self) -> usize {
        self.m.nrows()
    }

    /// Number of nodes of the underlying assembly.
    pub fn n_nodes(&self) -> usize {
        self.n_nodes
    }

    /// The (reduced) mass matrix, the weight of eq. 18 in model coordinates.
    pub fn mass(&self) -> &DMatrix<f64> {
        &self.m
    }

    /// Diagonal translational masses (M_xx, M_yy) of the full consistent mass at `node` (kg).
    pub fn node_mass(&self, node: usize) -> Option<(f64, f64)> {
        self.node_mass.get(node).copied()
    }

    /// Model coordinates (x, y) of a retained node.
    pub fn retained_xy(&self, node: usize) -> Result<(usize, usize), DynamicsError> {
        self.retained
            .iter()
            .find(|r| r.0 == node)
            .map(|r| (r.1, r.2))
            .ok_or(DynamicsError::NotRetained { node })
    }

    /// K = K₀ + Σ K_oil and C = C₀ + Ω G + Σ C_oil of eq. 15 in model coordinates.
    pub fn system(
        &self,
        speed_rad_s: f64,
        supports: &[SupportCoefficients],
    ) -> Result<(DMatrix<f64>, DMatrix<f64>), DynamicsError> {
        if !speed_rad_s.is_finite() {
            return Err(invalid(
                "speed",
                format!("must be finite, got {speed_rad_s}"),
            ));
        }
        let mut k = self.k.clone();
        let mut c = &self.c + &self.g * speed_rad_s;
        for s in supports {
            if !(s.k.iter().all(|v| v.is_finite()) && s.c.iter().all(|v| v.is_finite())) {
                return Err(invalid(
                    "support coefficients",
                    format!("non-finite coefficient at node {}", s.node),
                ));
            }
            if self.pinned.binary_search(&s.node).is_ok() {
                continue;
            }
            let (ix, iy) = self.retained_xy(s.node)?;
            let idx = [ix, iy];
            for a in 0..2 {
                for b in 0..2 {
                    k[(idx[a], idx[b])] += s.k[(a, b)];
                    c[(idx[a], idx[b])] += s.c[(a, b)];
                }
            }
        }
        Ok((k, c))
    }

    /// The oscillatory modes at spin speed Ω (rad/s) with journal coefficients `supports`,
    /// sorted by undamped natural frequency, at most `max_modes` of them (rigid-body and
    /// non-oscillatory eigenvalues are left out).
    pub fn modes(
        &self,
        speed_rad_s: f64,
        supports: &[SupportCoefficients],
        max_modes: usize,
    ) -> Result<Vec<DynMode>, DynamicsError> {
        let (k, c) = self.system(speed_rad_s, supports)?;
        // Eigenvalues of the state space only; the vectors of the (few) wanted modes by
        // inverse iteration on the n × n quadratic pencil — cheaper than all 2n vectors.
        let eig = quadratic_eigen(&self.m, &c, &k, false)?;
        let tol = RIGID_BODY_TOLERANCE * eig.scale;
        let mut lambdas: Vec<Complex64> = eig
            .eigenvalues
            .iter()
            .copied()
            .filter(|l| l.im > 0.0 && l.norm() > tol && l.re.is_finite())
            .collect();
        lambdas.sort_by(|a, b| a.norm().total_cmp(&b.norm()));
        lambdas.truncate(max_modes);
        lambdas
            .into_iter()
            .map(|l| Ok(self.make_mode(l, self.pencil_vector(&k, &c, l)?)))
            .collect()
    }

    /// The eigenvector of (λ² M + λ C + K) φ = 0 for a known eigenvalue λ: two steps of
    /// inverse iteration with the shift λ (1 + 1e-12 i) from a fixed start vector.
    fn pencil_vector(
        &self,
        k: &DMatrix<f64>,
        c: &DMatrix<f64>,
        lambda: Complex64,
    ) -> Result<DVector<Complex64>, DynamicsError> {
        let n = self.size();
        let s = lambda * Complex64::new(1.0, 1e-12);
        let s2 = s * s;
        let a = DMatrix::from_fn(n, n, |i, j| s2 * self.m[(i, j)] + s * c[(i, j)] + k[(i, j)]);
        let lu = a.lu();
        let mut v = DVector::from_fn(n, |i, _| Complex64::new(1.0 + 0.1 * i as f64, 0.3));
        for _ in 0..2 {
            v = lu
                .solve(&v)
                .ok_or_else(|| invalid("eigenvector", "singular shifted pencil"))?;
            let nrm = v.iter().map(|z| z.norm_sqr()).sum::<f64>().sqrt();
            if !(nrm.is_finite() && nrm > 0.0) {
                return Err(invalid("eigenvector", "inverse iteration failed"));
            }
            v /= Complex64::new(nrm, 0.0);
        }
        Ok(v)
    }

    fn make_mode(&self, lambda: Complex64, mut shape: DVector<Complex64>) -> DynMode {
        // Phase: largest translation real and positive; then φᴴ M φ = 1.
        let xy = self.node_xy(&shape);
        let best = xy
            .iter()
            .flat_map(|&(x, y)| [x, y])
            .max_by(|a, b| a.norm().total_cmp(&b.norm()))
            .unwrap_or(Complex64::new(1.0, 0.0));
        if best.norm() > 0.0 {
            shape /= best / best.norm();
        }
        let mm = quad_form(&self.m, &shape, &shape).re;
        if mm > 0.0 {
            shape /= Complex64::new(mm.sqrt(), 0.0);
        }
        // The whirl sense is invariant to the complex scaling: reuse the first expansion.
        let (whirl, forward_fraction) = whirl_from_orbits(&xy);
        let tau = std::f64::consts::TAU;
        DynMode {
            eigenvalue: lambda,
            frequency_hz: lambda.im / tau,
            natural_frequency_hz: lambda.norm() / tau,
            damping_ratio: -lambda.re / lambda.norm(),
            log_dec: -tau * lambda.re / lambda.im,
            whirl,
            forward_fraction,
            shape,
        }
    }

    /// (x, y) amplitudes of a model-coordinate vector at every node.
    pub fn node_xy(&self, r: &DVector<Complex64>) -> Vec<(Complex64, Complex64)> {
        match &self.xy {
            None => (0..self.n_nodes)
                .map(|nd| (r[dof(nd, Dof::X)], r[dof(nd, Dof::Y)]))
                .collect(),
            Some(xy) => {
                let v = real_times(xy, r);
                (0..self.n_nodes)
                    .map(|nd| (v[2 * nd], v[2 * nd + 1]))
                    .collect()
            }
        }
    }

    /// The full q-space vector of a model-coordinate vector, q = T r.
    pub fn expand(&self, r: &DVector<Complex64>) -> DVector<Complex64> {
        match &self.t {
            None => r.clone(),
            Some(t) => real_times(t, r),
        }
    }

    /// Projects a q-space load onto model coordinates, f_r = Tᵀ f.
    pub fn project_load(
        &self,
        f: &DVector<Complex64>,
    ) -> Result<DVector<Complex64>, DynamicsError> {
        if f.len() != self.n_full {
            return Err(invalid(
                "load vector",
                format!("{} entries, expected {}", f.len(), self.n_full),
            ));
        }
        Ok(match &self.t {
            None => f.clone(),
            Some(t) => real_times(&t.transpose(), f),
        })
    }

    /// Steady-state harmonic response at spin Ω (rad/s) to a synchronous load f e^{iΩt}
    /// in model coordinates: (K − Ω² M + iΩ C) r = f_r, with K, C of [`Self::system`].
    pub fn harmonic_response(
        &self,
        speed_rad_s: f64,
        supports: &[SupportCoefficients],
        f_r: &DVector<Complex64>,
    ) -> Result<DVector<Complex64>, DynamicsError> {
        let (k, c) = self.system(speed_rad_s, supports)?;
        let w = speed_rad_s;
        let n = self.size();
        let a = DMatrix::from_fn(n, n, |i, j| {
            Complex64::new(k[(i, j)] - w * w * self.m[(i, j)], w * c[(i, j)])
        });
        a.lu()
            .solve(f_r)
            .ok_or_else(|| invalid("dynamic stiffness", "singular at this speed"))
    }
}

/// A real matrix times a complex vector.
fn real_times(a: &DMatrix<f64>, v: &DVector<Complex64>) -> DVector<Complex64> {
    let re = a * v.map(|z| z.re);
    let im = a * v.map(|z| z.im);
    DVector::from_fn(a.nrows(), |i, _| Complex64::new(re[i], im[i]))
}

/// aᴴ M b for a real M.
fn quad_form(m: &DMatrix<f64>, a: &DVector<Complex64>, b: &DVector<Complex64>) -> Complex64 {
    let mb = real_times(m, b);
    a.iter().zip(mb.iter()).map(|(x, y)| x.conj() * y).sum()
}

/// M v for each v (real M, complex v): the products [`cmac_pre`] reuses.
pub(crate) fn mass_products(
    m: &DMatrix<f64>,
    vs: &[&DVector<Complex64>],
) -> Vec<DVector<Complex64>> {
    vs.iter().map(|v| real_times(m, v)).collect()
}

/// eq. 18 from precomputed products ma = M a, mb = M b.
pub(crate) fn cmac_pre(
    a: &DVector<Complex64>,
    ma: &DVector<Complex64>,
    b: &DVector<Complex64>,
    mb: &DVector<Complex64>,
) -> f64 {
    let dot = |x: &DVector<Complex64>, y: &DVector<Complex64>| -> Complex64 {
        x.iter().zip(y.iter()).map(|(p, q)| p.conj() * q).sum()
    };
    let aa = dot(a, ma).re;
    let bb = dot(b, mb).re;
    if aa > 0.0 && bb > 0.0 {
        (dot(a, mb).norm_sqr() / (aa * bb)).min(1.0)
    } else {
        0.0
    }
}

/// The mass-weighted cMAC of eq. 18, |φ_aᴴ M φ_b|² / ((φ_aᴴ M φ_a)(φ_bᴴ M φ_b)), in
/// whatever coordinates `m` belongs to (0 if either vector is zero).
pub fn cmac_mass(m: &DMatrix<f64>, a: &DVector<Complex64>, b: &DVector<Complex64>) -> f64 {
    let ab = quad_form(m, a, b);
    let aa = quad_form(m, a, a).re;
    let bb = quad_form(m, b, b).re;
    if aa > 0.0 && bb > 0.0 {
        (ab.norm_sqr() / (aa * bb)).min(1.0)
    } else {
        0.0
    }
}
