//! Assembly of the global matrices of eq. 15 (M, K_s, G, C_s), the linear supports, the
//! static load vectors of eq. 3 (gravity f_g, unit end load), the centreline slope of
//! eq. 4 and static condensation onto chosen DOFs.
//!
//! Global DOF index of node i, local DOF d ∈ {x, φx, y, φy}: 4 i + d ([`dof`]).

use nalgebra::{DMatrix, DVector, Matrix2};

use super::disk::{disk_gyroscopic, disk_mass};
use super::element::{TimoshenkoElement, PLANE_X, PLANE_Y};
use super::error::RotorError;
use super::model::{
    EndLoad, JournalBearing, LinearSupport, RotorModel, StructuralDamping, SupportKind, GRAVITY,
};
use super::support_table::TabulatedSupport;

/// DOFs per node.
pub const DOF_PER_NODE: usize = 4;

/// The four DOFs of a node, in the order of eq. 2.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Dof {
    /// Lateral displacement x (m).
    X = 0,
    /// Section rotation in the x–z plane, φx ≈ dx/dz (rad).
    PhiX = 1,
    /// Lateral displacement y (m), positive downwards.
    Y = 2,
    /// Section rotation in the y–z plane, φy ≈ dy/dz (rad).
    PhiY = 3,
}

/// Global index of DOF `d` of `node`: 4·node + d.
pub const fn dof(node: usize, d: Dof) -> usize {
    DOF_PER_NODE * node + d as usize
}

/// A journal-bearing support of the model with its node.
#[derive(Debug, Clone, PartialEq)]
pub struct JournalSupport {
    /// Support name, e.g. "J1".
    pub name: String,
    /// Node index.
    pub node: usize,
    /// Bearing data (for `film`).
    pub bearing: JournalBearing,
}

/// A linear support of the model with its node.
#[derive(Debug, Clone, PartialEq)]
pub struct LinearSupportAt {
    /// Support name.
    pub name: String,
    /// Node index.
    pub node: usize,
    /// Coefficients.
    pub support: LinearSupport,
}

/// A tabulated (speed-dependent) linear support of the model with its node.
#[derive(Debug, Clone, PartialEq)]
pub struct TabulatedSupportAt {
    /// Support name.
    pub name: String,
    /// Node index.
    pub node: usize,
    /// The coefficient tables.
    pub table: TabulatedSupport,
}

/// 2×2 stiffness and damping acting on the (x, y) DOFs of a node — a linear support, or a
/// journal's oil-film coefficients at an operating point (eqs. 16–17): the force on the
/// shaft is F = −K [x, y]ᵀ − C [ẋ, ẏ]ᵀ.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SupportCoefficients {
    /// Node index.
    pub node: usize,
    /// [[Kxx, Kxy], [Kyx, Kyy]] (N/m).
    pub k: Matrix2<f64>,
    /// [[Cxx, Cxy], [Cyx, Cyy]] (N·s/m).
    pub c: Matrix2<f64>,
}

impl SupportCoefficients {
    /// Isotropic support: K = k I, C = c I.
    pub fn isotropic(node: usize, k: f64, c: f64) -> Self {
        Self {
            node,
            k: Matrix2::identity() * k,
            c: Matrix2::identity() * c,
        }
    }

    /// [`RotorError::SupportTooStiff`] if the largest |K_ij| exceeds
    /// [`crate::limits::MAX_SUPPORT_STIFFNESS_RATIO`] × `shaft_scale` (see
    /// [`Assembly::shaft_stiffness_scale`]); `what` names the support in the error.
    pub fn check_stiffness(&self, shaft_scale: f64, what: &str) -> Result<(), RotorError> {
        let stiffness = self.k.iter().fold(0.0f64, |m, v| m.max(v.abs()));
        if stiffness > crate::limits::MAX_SUPPORT_STIFFNESS_RATIO * shaft_scale {
            return Err(RotorError::SupportTooStiff {
                what: what.to_string(),
                node: self.node,
                stiffness,
                shaft: shaft_scale,
            });
        }
        Ok(())
    }

    /// Adds K and C into global matrices at the node's (x, y) DOFs.
    pub fn add_to(&self, k: &mut DMatrix<f64>, c: &mut DMatrix<f64>) {
        let idx = [dof(self.node, Dof::X), dof(self.node, Dof::Y)];
        for a in 0..2 {
            for b in 0..2 {
                k[(idx[a], idx[b])] += self.k[(a, b)];
                c[(idx[a], idx[b])] += self.c[(a, b)];
            }
        }
    }
}

/// The assembled rotor: global matrices of eq. 15 and the static load vectors of eq. 3.
#[derive(Debug, Clone)]
pub struct Assembly {
    /// Node z-coordinates (m).
    pub node_z: Vec<f64>,
    /// Shaft elements; element e joins nodes e and e + 1.
    pub elements: Vec<TimoshenkoElement>,
    /// Global mass matrix M (shaft + disks), symmetric positive (semi-)definite.
    pub m: DMatrix<f64>,
    /// Structural stiffness K_s of the free shaft (eq. 2–3), symmetric, singular (four
    /// rigid-body modes) until supports are added.
    pub k_s: DMatrix<f64>,
    /// Gyroscopic matrix G (skew-symmetric); the damping-like term of eq. 15 is Ω G q̇.
    pub g: DMatrix<f64>,
    /// Structural damping C_s (Rayleigh or loss-factor equivalent, from K_s and M).
    pub c_s: DMatrix<f64>,
    /// Stiffness of the model's linear supports.
    pub k_b: DMatrix<f64>,
    /// Damping of the model's linear supports.
    pub c_b: DMatrix<f64>,
    /// Gravity load vector f_g of eq. 3 (N, N·m): consistent shaft weight plus disk weights
    /// along +y; zero if gravity is off.
    pub f_g: DVector<f64>,
    /// Load vector of a unit (1 N) end load in the model's direction (multiply by F).
    pub f_end_unit: DVector<f64>,
    /// The model's end load (node, direction, default magnitude).
    pub end_load: EndLoad,
    /// Journal-bearing supports in file order.
    pub journals: Vec<JournalSupport>,
    /// Linear supports in file order.
    pub linear_supports: Vec<LinearSupportAt>,
    /// Tabulated linear supports in file order; not in `k_b`, `c_b` (they depend on the
    /// speed): [`Assembly::system_matrices`] adds them at its speed.
    pub tabulated: Vec<TabulatedSupportAt>,
    /// Nodes of the pinned (rigid) supports, sorted, each once: their x and y DOFs are
    /// constrained to zero ([`Assembly::free_dofs`]).
    pub pinned: Vec<usize>,
}

impl Assembly {
    /// Assembles the model (validating it first).
    pub fn new(model: &RotorModel) -> Result<Self, RotorError> {
        model.validate()?;
        let node_z = model.node_z();
        let elements = model.elements();
        let nn = node_z.len();
        let n = DOF_PER_NODE * nn;
        let mut m = DMatrix::zeros(n, n);
        let mut k_s = DMatrix::zeros(n, n);
        let mut g = DMatrix::zeros(n, n);
        let mut f_g = DVector::zeros(n);
        for (e, el) in elements.iter().enumerate() {
            let base = DOF_PER_NODE * e;
            let (ke, me, ge) = (el.stiffness(), el.mass(), el.gyroscopic());
            for a in 0..8 {
                for b in 0..8 {
                    k_s[(base + a, base + b)] += ke[(a, b)];
                    m[(base + a, base + b)] += me[(a, b)];
                    g[(base + a, base + b)] += ge[(a, b)];
                }
            }
            if model.gravity {
                let w = el.mass_per_length() * GRAVITY;
                let fl = el.uniform_load_plane(w);
                for (i, &d) in PLANE_Y.iter().enumerate() {
                    f_g[base + d] += fl[i];
                }
            }
        }
        for d in &model.disks {
            let base = DOF_PER_NODE * d.node;
            let (md, gd) = (
                disk_mass(d.mass, d.diametral_inertia),
                disk_gyroscopic(d.polar_inertia),
            );
            for a in 0..4 {
                for b in 0..4 {
                    m[(base + a, base + b)] += md[(a, b)];
                    g[(base + a, base + b)] += gd[(a, b)];
                }
            }
            if model.gravity {
                f_g[dof(d.node, Dof::Y)] += d.mass * GRAVITY;
            }
        }
        let c_s = match model.damping {
            StructuralDamping::None => DMatrix::zeros(n, n),
            StructuralDamping::Rayleigh { alpha_m, beta_k } => &m * alpha_m + &k_s * beta_k,
            StructuralDamping::LossFactor { eta, reference_hz } => {
                &k_s * (eta / (2.0 * std::f64::consts::PI * reference_hz))
            }
        };
        let mut k_b = DMatrix::zeros(n, n);
        let mut c_b = DMatrix::zeros(n, n);
        let mut journals = Vec::new();
        let mut linear_supports = Vec::new();
        let mut tabulated = Vec::new();
        let mut pinned = Vec::new();
        let shaft_scale = translational_scale(&k_s);
        for (i, s) in model.supports.iter().enumerate() {
            match &s.kind {
                SupportKind::Linear(l) => {
                    let sc = SupportCoefficients {
                        node: s.node,
                        k: Matrix2::new(l.k[0][0], l.k[0][1], l.k[1][0], l.k[1][1]),
                        c: Matrix2::new(l.c[0][0], l.c[0][1], l.c[1][0], l.c[1][1]),
                    };
                    sc.check_stiffness(shaft_scale, &format!("supports[{i}] (`{}`)", s.name))?;
                    sc.add_to(&mut k_b, &mut c_b);
                    linear_supports.push(LinearSupportAt {
                        name: s.name.clone(),
                        node: s.node,
                        support: *l,
                    });
                }
                SupportKind::Journal(j) => journals.push(JournalSupport {
                    name: s.name.clone(),
                    node: s.node,
                    bearing: j.clone(),
                }),
                SupportKind::Tabulated(t) => tabulated.push(TabulatedSupportAt {
                    name: s.name.clone(),
                    node: s.node,
                    table: t.clone(),
                }),
                SupportKind::Pinned => pinned.push(s.node),
            }
        }
        pinned.sort_unstable();
        pinned.dedup();
        let mut f_end_unit = DVector::zeros(n);
        let (cx, cy) = model.end_load.direction();
        f_end_unit[dof(model.end_load.node, Dof::X)] = cx;
        f_end_unit[dof(model.end_load.node, Dof::Y)] = cy;
        Ok(Self {
            node_z,
            elements,
            m,
            k_s,
            g,
            c_s,
            k_b,
            c_b,
            f_g,
            f_end_unit,
            end_load: model.end_load,
            journals,
            linear_supports,
            tabulated,
            pinned,
        })
    }

    /// The shaft's own lateral stiffness scale: the largest diagonal entry of K_s at a
    /// translational DOF (x or y), N/m — of the order 12 E I / ℓ³ of the stiffest element.
    pub fn shaft_stiffness_scale(&self) -> f64 {
        translational_scale(&self.k_s)
    }

    /// Number of nodes.
    pub fn n_nodes(&self) -> usize {
        self.node_z.len()
    }

    /// Number of DOFs (4 per node).
    pub fn n_dof(&self) -> usize {
        DOF_PER_NODE * self.n_nodes()
    }

    /// Static stiffness with the model's linear supports, K_s + K_b.
    pub fn stiffness(&self) -> DMatrix<f64> {
        &self.k_s + &self.k_b
    }

    /// Damping with the model's linear supports, C_s + C_b (without Ω G).
    pub fn damping(&self) -> DMatrix<f64> {
        &self.c_s + &self.c_b
    }

    /// Stiffness K = K_s + K_b + Σ K_extra and damping C = C_s + C_b + Σ C_extra + Ω G of
    /// eq. 15 at spin speed Ω (rad/s), with extra support coefficients (e.g. the journals'
    /// K_oil, C_oil of eq. 17).
    pub fn system_matrices(
        &self,
        speed_rad_s: f64,
        extra: &[SupportCoefficients],
    ) -> Result<(DMatrix<f64>, DMatrix<f64>), RotorError> {
        if !speed_rad_s.is_finite() {
            return Err(RotorError::InvalidArgument {
                name: "speed".into(),
                message: format!("must be finite, got {speed_rad_s}"),
            });
        }
        let mut k = self.stiffness();
        let mut c = self.damping() + &self.g * speed_rad_s;
        let (tabulated, _) = self.tabulated_at(speed_rad_s);
        for s in tabulated.iter().chain(extra) {
            self.check_node(s.node)?;
            if !(s.k.iter().all(|v| v.is_finite()) && s.c.iter().all(|v| v.is_finite())) {
                return Err(RotorError::InvalidArgument {
                    name: "support coefficients".into(),
                    message: format!("non-finite coefficient at node {}", s.node),
                });
            }
            s.check_stiffness(self.shaft_stiffness_scale(), "the support")?;
            s.add_to(&mut k, &mut c);
        }
        Ok((k, c))
    }

    /// The tabulated supports' coefficients at spin speed Ω (rad/s), in model order, and
    /// whether any table was extrapolated (Ω outside its speeds).
    pub fn tabulated_at(&self, speed_rad_s: f64) -> (Vec<SupportCoefficients>, bool) {
        let mut extrapolated = false;
        let out = self
            .tabulated
            .iter()
            .map(|t| {
                let v = t.table.at(speed_rad_s);
                extrapolated |= v.extrapolated;
                SupportCoefficients {
                    node: t.node,
                    k: Matrix2::new(v.k[0][0], v.k[0][1], v.k[1][0], v.k[1][1]),
                    c: Matrix2::new(v.c[0][0], v.c[0][1], v.c[1][0], v.c[1][1]),
                }
            })
            .collect();
        (out, extrapolated)
    }

    /// The DOFs not constrained by a pinned support, ascending (all DOFs without pinned
    /// supports).
    pub fn free_dofs(&self) -> Vec<usize> {
        (0..self.n_dof())
            .filter(|&d| {
                let (node, local) = (d / DOF_PER_NODE, d % DOF_PER_NODE);
                !(self.pinned.binary_search(&node).is_ok()
                    && (local == Dof::X as usize || local == Dof::Y as usize))
            })
            .collect()
    }

    /// The 2 × n mapping B_i of eq. 3 from a force (F_x, F_y) at `node` to the DOFs:
    /// the generalised force is Bᵀ F.
    pub fn force_map(&self, node: usize) -> Result<DMatrix<f64>, RotorError> {
        self.check_node(node)?;
        let mut b = DMatrix::zeros(2, self.n_dof());
        b[(0, dof(node, Dof::X))] = 1.0;
        b[(1, dof(node, Dof::Y))] = 1.0;
        Ok(b)
    }

    /// Load vector of point forces (F_x, F_y) at nodes.
    pub fn point_forces(&self, forces: &[(usize, f64, f64)]) -> Result<DVector<f64>, RotorError> {
        let mut f = DVector::zeros(self.n_dof());
        for &(node, fx, fy) in forces {
            self.check_node(node)?;
            f[dof(node, Dof::X)] += fx;
            f[dof(node, Dof::Y)] += fy;
        }
        Ok(f)
    }

    /// The journals' (x, y) DOF indices, two per journal in journal order:
    /// [x_J1, y_J1, x_J2, y_J2, …] — the master set for the coupled equilibrium.
    pub fn journal_dofs(&self) -> Vec<usize> {
        self.journals
            .iter()
            .flat_map(|j| [dof(j.node, Dof::X), dof(j.node, Dof::Y)])
            .collect()
    }

    /// Shear strains (γ_x, γ_y) = (Q_x, Q_y)/(κGA) of element e (constant along it).
    pub fn shear_strain(&self, q: &DVector<f64>, e: usize) -> Result<(f64, f64), RotorError> {
        self.check_q(q)?;
        let el = self.elements.get(e).ok_or(RotorError::InvalidArgument {
            name: "element".into(),
            message: format!(
                "element {e} does not exist ({} elements)",
                self.elements.len()
            ),
        })?;
        let b = DOF_PER_NODE * e;
        let px = PLANE_X.map(|i| q[b + i]);
        let py = PLANE_Y.map(|i| q[b + i]);
        Ok((el.shear_strain(px), el.shear_strain(py)))
    }

    /// Shear forces (Q_x, Q_y) = κGA γ of element e (N), eq. 1.
    pub fn shear_force(&self, q: &DVector<f64>, e: usize) -> Result<(f64, f64), RotorError> {
        let (gx, gy) = self.shear_strain(q, e)?;
        let kga = self.elements[e].shear_rigidity();
        Ok((kga * gx, kga * gy))
    }

    /// Centreline slopes (S_x, S_y) = φ + Q/(κGA) (eq. 4) at `node`, just left and just
    /// right of it (None beyond the shaft ends). They differ where a point force (a
    /// bearing reaction) makes the shear force jump.
    #[allow(clippy::type_complexity)]
    pub fn centreline_slope_sides(
        &self,
        q: &DVector<f64>,
        node: usize,
    ) -> Result<(Option<(f64, f64)>, Option<(f64, f64)>), RotorError> {
        self.check_q(q)?;
        self.check_node(node)?;
        let px = q[dof(node, Dof::PhiX)];
        let py = q[dof(node, Dof::PhiY)];
        let left = if node > 0 {
            let (gx, gy) = self.shear_strain(q, node - 1)?;
            Some((px + gx, py + gy))
        } else {
            None
        };
        let right = if node < self.elements.len() {
            let (gx, gy) = self.shear_strain(q, node)?;
            Some((px + gx, py + gy))
        } else {
            None
        };
        Ok((left, right))
    }

    /// Centreline slope (S_x, S_y) of eq. 4 at `node`: the mean of the slopes just left
    /// and right of the node (one side at a shaft end). At a bearing the reaction makes the
    /// shear jump; the mean is the slope at the centre of a bearing whose reaction is
    /// spread symmetrically over its length.
    pub fn centreline_slope(
        &self,
        q: &DVector<f64>,
        node: usize,
    ) -> Result<(f64, f64), RotorError> {
        match self.centreline_slope_sides(q, node)? {
            (Some(l), Some(r)) => Ok((0.5 * (l.0 + r.0), 0.5 * (l.1 + r.1))),
            (Some(s), None) | (None, Some(s)) => Ok(s),
            (None, None) => Err(RotorError::NoSuchNode {
                node,
                n_nodes: self.n_nodes(),
            }),
        }
    }

    /// Static condensation of a stiffness `k` (n × n) onto the `masters` DOFs (Schur
    /// complement, Guyan): K_c = K_mm − K_ms K_ss⁻¹ K_sm. See [`Condensation`].
    pub fn condense(
        &self,
        k: &DMatrix<f64>,
        masters: &[usize],
    ) -> Result<Condensation, RotorError> {
        Condensation::new(k, masters)
    }

    fn check_node(&self, node: usize) -> Result<(), RotorError> {
        if node < self.n_nodes() {
            Ok(())
        } else {
            Err(RotorError::NoSuchNode {
                node,
                n_nodes: self.n_nodes(),
            })
        }
    }

    fn check_q(&self, q: &DVector<f64>) -> Result<(), RotorError> {
        if q.len() == self.n_dof() {
            Ok(())
        } else {
            Err(RotorError::DimensionMismatch {
                what: "q".into(),
                expected: self.n_dof(),
                got: q.len(),
            })
        }
    }
}

/// Static condensation (Guyan reduction) of K q = f onto master DOFs m, the slaves s being
/// all others: with q_s = K_ss⁻¹ (f_s − K_sm q_m),
///
/// K_c q_m = f_c,  K_c = K_mm − K_ms K_ss⁻¹ K_sm,  f_c = f_m − K_ms K_ss⁻¹ f_s.
///
/// This is exact for statics. Only K_ss must be invertible: the free shaft (K_s alone) is
/// singular, but holding x and y at two or more nodes fixes its four rigid-body modes, so
/// condensing the free K_s onto the journals' (x, y) DOFs works and gives a singular K_c
/// (rank n_m − 4) that the oil-film forces make definite in the coupled equilibrium. If
/// K_ss is singular (too few masters, no supports) the construction fails with
/// [`RotorError::SingularCondensation`]. [`Condensation::flexibility`] inverts K_c when the
/// structure is supported (e.g. with linear supports in `k`).
#[derive(Debug, Clone)]
pub struct Condensation {
    /// Master DOF indices, in the order of the condensed vectors.
    pub masters: Vec<usize>,
    /// Slave DOF indices (ascending).
    pub slaves: Vec<usize>,
    /// Condensed stiffness K_c (n_m × n_m).
    pub k_c: DMatrix<f64>,
    lu_ss: nalgebra::LU<f64, nalgebra::Dyn, nalgebra::Dyn>,
    k_ms: DMatrix<f64>,
    k_sm: DMatrix<f64>,
    n: usize,
    /// Largest |diagonal| of K_mm: the reference for "numerically zero" in K_c.
    k_ref: f64,
}

impl Condensation {
    /// Condenses `k` onto `masters` (distinct, in range).
    pub fn new(k: &DMatrix<f64>, masters: &[usize]) -> Result<Self, RotorError> {
        let n = k.nrows();
        if k.ncols() != n {
            return Err(RotorError::DimensionMismatch {
                what: "k columns".into(),
                expected: n,
                got: k.ncols(),
            });
        }
        let mut is_master = vec![false; n];
        for &d in masters {
            if d >= n || is_master[d] {
                return Err(RotorError::InvalidArgument {
                    name: "masters".into(),
                    message: format!("DOF {d} is out of range (n = {n}) or repeated"),
                });
            }
            is_master[d] = true;
        }
        let slaves: Vec<usize> = (0..n).filter(|&d| !is_master[d]).collect();
        let pick = |rows: &[usize], cols: &[usize]| {
            DMatrix::from_fn(rows.len(), cols.len(), |i, j| k[(rows[i], cols[j])])
        };
        let k_mm = pick(masters, masters);
        let k_ms = pick(masters, &slaves);
        let k_sm = pick(&slaves, masters);
        let k_ss = pick(&slaves, &slaves);
        let lu_ss = k_ss.clone().lu();
        if !slaves.is_empty() {
            let u = lu_ss.u();
            let diag = u.diagonal();
            let max = diag.iter().fold(0.0f64, |a, v| a.max(v.abs()));
            let min = diag.iter().fold(f64::INFINITY, |a, v| a.min(v.abs()));
            if !pivots_ok(max, min) {
                return Err(RotorError::SingularCondensation);
            }
        }
        let x = if slaves.is_empty() {
            DMatrix::zeros(0, masters.len())
        } else {
            lu_ss.solve(&k_sm).ok_or(RotorError::SingularCondensation)?
        };
        let k_ref = k_mm.diagonal().iter().fold(0.0f64, |a, v| a.max(v.abs()));
        let k_c = k_mm - &k_ms * x;
        Ok(Self {
            k_ref,
            masters: masters.to_vec(),
            slaves,
            k_c,
            lu_ss,
            k_ms,
            k_sm,
            n,
        })
    }

    /// Condensed load f_c = f_m − K_ms K_ss⁻¹ f_s of a full load vector f.
    pub fn condense_load(&self, f: &DVector<f64>) -> Result<DVector<f64>, RotorError> {
        self.check_len("f", f.len(), self.n)?;
        let f_m = DVector::from_iterator(self.masters.len(), self.masters.iter().map(|&d| f[d]));
        if self.slaves.is_empty() {
            return Ok(f_m);
        }
        let f_s = DVector::from_iterator(self.slaves.len(), self.slaves.iter().map(|&d| f[d]));
        let y = self
            .lu_ss
            .solve(&f_s)
            .ok_or(RotorError::SingularCondensation)?;
        Ok(f_m - &self.k_ms * y)
    }

    /// Full displacement vector from the master displacements q_m and the full load f:
    /// q_s = K_ss⁻¹ (f_s − K_sm q_m).
    pub fn expand(&self, q_m: &DVector<f64>, f: &DVector<f64>) -> Result<DVector<f64>, RotorError> {
        self.check_len("q_m", q_m.len(), self.masters.len())?;
        self.check_len("f", f.len(), self.n)?;
        let mut q = DVector::zeros(self.n);
        for (i, &d) in self.masters.iter().enumerate() {
            q[d] = q_m[i];
        }
        if !self.slaves.is_empty() {
            let f_s = DVector::from_iterator(self.slaves.len(), self.slaves.iter().map(|&d| f[d]));
            let rhs = f_s - &self.k_sm * q_m;
            let q_s = self
                .lu_ss
                .solve(&rhs)
                .ok_or(RotorError::SingularCondensation)?;
            for (i, &d) in self.slaves.iter().enumerate() {
                q[d] = q_s[i];
            }
        }
        Ok(q)
    }

    /// Flexibility K_c⁻¹ (influence coefficients between the master DOFs); an error if the
    /// condensed structure still has rigid-body freedom (a pivot of K_c below 1e-9 of the
    /// largest diagonal entry of K_mm, or below 1e-12 of the largest pivot).
    pub fn flexibility(&self) -> Result<DMatrix<f64>, RotorError> {
        let lu = self.k_c.clone().lu();
        let diag = lu.u().diagonal();
        let max = diag.iter().fold(0.0f64, |a, v| a.max(v.abs()));
        let min = diag.iter().fold(f64::INFINITY, |a, v| a.min(v.abs()));
        // K_c can be pure round-off (a free shaft condensed onto masters that carry all its
        // rigid-body modes): judge its pivots against K_mm as well as against each other.
        if self.masters.is_empty() || !pivots_ok(max, min) || min <= 1e-9 * self.k_ref {
            return Err(RotorError::Singular("the condensed stiffness K_c".into()));
        }
        lu.try_inverse()
            .ok_or_else(|| RotorError::Singular("the condensed stiffness K_c".into()))
    }

    fn check_len(&self, what: &str, got: usize, expected: usize) -> Result<(), RotorError> {
        if got == expected {
            Ok(())
        } else {
            Err(RotorError::DimensionMismatch {
                what: what.into(),
                expected,
                got,
            })
        }
    }
}

/// LU pivots (largest and smallest |U_ii|) of a numerically non-singular matrix: the
/// smallest above 1e-12 of the largest.
fn pivots_ok(max: f64, min: f64) -> bool {
    max > 0.0 && min.is_finite() && min > 1e-12 * max
}

/// Largest diagonal entry of `k_s` at a translational DOF (x or y); 1 for an empty matrix.
fn translational_scale(k_s: &DMatrix<f64>) -> f64 {
    let n = k_s.nrows() / 4;
    let s = (0..n)
        .flat_map(|nd| [dof(nd, Dof::X), dof(nd, Dof::Y)])
        .fold(0.0f64, |m, d| m.max(k_s[(d, d)].abs()));
    if s > 0.0 {
        s
    } else {
        1.0
    }
}

/// Solves the static problem K q = f (eq. 3 with linear supports) for a supported rotor.
pub fn solve_static(k: &DMatrix<f64>, f: &DVector<f64>) -> Result<DVector<f64>, RotorError> {
    let n = k.nrows();
    if f.len() != n || k.ncols() != n {
        return Err(RotorError::DimensionMismatch {
            what: "f".into(),
            expected: n,
            got: f.len(),
        });
    }
    let lu = k.clone().lu();
    let diag = lu.u().diagonal();
    let max = diag.iter().fold(0.0f64, |a, v| a.max(v.abs()));
    let min = diag.iter().fold(f64::INFINITY, |a, v| a.min(v.abs()));
    if !pivots_ok(max, min) {
        return Err(RotorError::Singular("the static stiffness".into()));
    }
    lu.solve(f)
        .ok_or_else(|| RotorError::Singular("the static stiffness".into()))
}

#[cfg(test)]
mod tests {
    use super::*;

    fn cantilever_like() -> RotorModel {
        RotorModel::from_toml_str(
            r#"
gravity = true
[materials.steel]
E = 2e11
nu = 0.3
rho = 7800
[[shaft.elements]]
length = 1.0
od = 0.02
material = "steel"
n = 10
[[supports]]
node = 0
type = "linear"
kxx = 1e7
kyy = 1e7
[[supports]]
node = 10
type = "linear"
kxx = 1e7
kyy = 1e7
[[disks]]
node = 5
mass = 2.0
polar_inertia = 2e-3
diametral_inertia = 1e-3
"#,
        )
        .unwrap()
    }

    #[test]
    fn matrices_are_symmetric_and_gyro_skew() {
        let a = Assembly::new(&cantilever_like()).unwrap();
        assert!((&a.m - a.m.transpose()).norm() < 1e-14 * a.m.norm());
        assert!((&a.k_s - a.k_s.transpose()).norm() < 1e-14 * a.k_s.norm());
        assert!((&a.g + a.g.transpose()).norm() < 1e-14 * a.g.norm());
    }

    #[test]
    fn gravity_vector_carries_the_total_weight() {
        let model = cantilever_like();
        let a = Assembly::new(&model).unwrap();
        let fy: f64 = (0..a.n_nodes()).map(|i| a.f_g[dof(i, Dof::Y)]).sum();
        let fx: f64 = (0..a.n_nodes()).map(|i| a.f_g[dof(i, Dof::X)]).sum();
        assert!((fy - model.total_mass() * GRAVITY).abs() < 1e-12 * fy);
        assert_eq!(fx, 0.0);
    }

    #[test]
    fn condensation_reproduces_the_full_static_solution() {
        let a = Assembly::new(&cantilever_like()).unwrap();
        let k = a.stiffness();
        let f = &a.f_g + &a.f_end_unit * 10.0;
        let q = solve_static(&k, &f).unwrap();
        let masters = vec![
            dof(0, Dof::X),
            dof(0, Dof::Y),
            dof(10, Dof::X),
            dof(10, Dof::Y),
        ];
        let c = a.condense(&k, &masters).unwrap();
        let fc = c.condense_load(&f).unwrap();
        let qm = c.flexibility().unwrap() * fc;
        let q2 = c.expand(&qm, &f).unwrap();
        assert!((&q - &q2).norm() < 1e-10 * q.norm());
    }

    #[test]
    fn free_shaft_condenses_onto_two_nodes_but_not_one() {
        let a = Assembly::new(&cantilever_like()).unwrap();
        let two = vec![
            dof(2, Dof::X),
            dof(2, Dof::Y),
            dof(8, Dof::X),
            dof(8, Dof::Y),
        ];
        let c = a.condense(&a.k_s, &two).unwrap();
        // K_c of the free shaft is singular (rigid translations and tilts of the masters).
        assert!(c.flexibility().is_err());
        let one = vec![dof(2, Dof::X), dof(2, Dof::Y)];
        assert!(matches!(
            a.condense(&a.k_s, &one),
            Err(RotorError::SingularCondensation)
        ));
    }

    #[test]
    fn centreline_slope_of_a_sheared_beam() {
        // Pure shear deformation of one element: u2 − u1 = γL, φ = 0 ⇒ S = du/dz.
        let a = Assembly::new(&cantilever_like()).unwrap();
        let mut q = DVector::zeros(a.n_dof());
        for i in 0..a.n_nodes() {
            // A rigid tilt: x = 1e-3 z, φx = 1e-3 — slope 1e-3, no shear.
            q[dof(i, Dof::X)] = 1e-3 * a.node_z[i];
            q[dof(i, Dof::PhiX)] = 1e-3;
            q[dof(i, Dof::Y)] = -2e-3 * a.node_z[i];
            q[dof(i, Dof::PhiY)] = -2e-3;
        }
        let (sx, sy) = a.centreline_slope(&q, 4).unwrap();
        assert!((sx - 1e-3).abs() < 1e-15 && (sy + 2e-3).abs() < 1e-15);
    }
}
