//! Static condensation of the linear shaft onto the journal DOFs, with load patterns (built on
//! the rotor module's `Condensation`).
//!
//! The shaft is linear (small strain, eq. 3), so every interior DOF follows from the journal
//! DOFs u_b and the external loads. With the DOFs split into journal ("b") and interior ("i")
//! sets, and K_ii positive definite (the shaft with its journal sections held is fully
//! constrained),
//!
//!   q = P u_b + Σ_k s_k g_k,   P = [I; −K_ii⁻¹ K_ib],   g_k = [0; K_ii⁻¹ f_i,k],
//!
//! where s_k scales load pattern k (gravity, unit end load). The condensed stiffness and loads
//! are K_c = Pᵀ K P = K_bb − K_bi K_ii⁻¹ K_ib and f_c,k = Pᵀ f_k. K_c of a shaft whose only
//! supports are the oil films is singular (rigid-body modes); the film Jacobian makes the
//! Newton matrix regular.

use nalgebra::{DMatrix, DVector};

use super::error::EquilibriumError;

/// A linear shaft condensed onto `boundary` DOFs, with its load patterns.
#[derive(Debug, Clone)]
pub struct Condensation {
    /// Global DOF index of each condensed DOF, in the order of u_b.
    pub boundary: Vec<usize>,
    /// Condensed stiffness K_c (N/m, N/rad, N·m/rad mixed as the DOFs are).
    pub k_c: DMatrix<f64>,
    /// Condensed load patterns f_c,k = Pᵀ f_k, one column per pattern.
    pub f_c: DMatrix<f64>,
    /// Recovery map P (n × n_b): q = P u_b + G s.
    pub p: DMatrix<f64>,
    /// Interior response to each load pattern with u_b = 0 (n × n_patterns).
    pub g: DMatrix<f64>,
    /// The uncondensed load patterns (n × n_patterns), kept for residual norms and checks.
    pub f: DMatrix<f64>,
}

impl Condensation {
    /// Condenses `k` (n × n, symmetric) with load patterns `f` (n × m) onto `boundary`, on top
    /// of the rotor's static condensation ([`crate::rotor::Condensation`]): P and G are its
    /// expansions of unit journal displacements and of each load pattern.
    pub fn new(
        k: &DMatrix<f64>,
        f: &DMatrix<f64>,
        boundary: &[usize],
    ) -> Result<Self, EquilibriumError> {
        let n = k.nrows();
        if f.nrows() != n {
            return Err(EquilibriumError::Model(format!(
                "stiffness has {n} rows and loads have {}",
                f.nrows()
            )));
        }
        let model = |e: crate::rotor::RotorError| EquilibriumError::Model(e.to_string());
        let rc = crate::rotor::Condensation::new(k, boundary).map_err(model)?;
        let (nb, m) = (boundary.len(), f.ncols());
        let mut p = DMatrix::zeros(n, nb);
        let mut unit = DVector::zeros(nb);
        let no_load = DVector::zeros(n);
        for c in 0..nb {
            unit[c] = 1.0;
            p.set_column(c, &rc.expand(&unit, &no_load).map_err(model)?);
            unit[c] = 0.0;
        }
        let mut g = DMatrix::zeros(n, m);
        let mut f_c = DMatrix::zeros(nb, m);
        let zero_b = DVector::zeros(nb);
        for c in 0..m {
            let f_k = f.column(c).into_owned();
            g.set_column(c, &rc.expand(&zero_b, &f_k).map_err(model)?);
            f_c.set_column(c, &rc.condense_load(&f_k).map_err(model)?);
        }
        let k_c = 0.5 * (&rc.k_c + rc.k_c.transpose()); // symmetric up to round-off
        Ok(Self {
            boundary: boundary.to_vec(),
            k_c,
            f_c,
            p,
            g,
            f: f.clone(),
        })
    }

    /// Number of condensed DOFs.
    pub fn n_boundary(&self) -> usize {
        self.boundary.len()
    }

    /// Condensed load for pattern scales `s` (one per load pattern).
    pub fn load(&self, s: &[f64]) -> DVector<f64> {
        &self.f_c * DVector::from_column_slice(s)
    }

    /// Full uncondensed load vector for pattern scales `s`.
    pub fn full_load(&self, s: &[f64]) -> DVector<f64> {
        &self.f * DVector::from_column_slice(s)
    }

    /// Recovers the full DOF vector q from u_b and the pattern scales.
    pub fn recover(&self, u_b: &DVector<f64>, s: &[f64]) -> DVector<f64> {
        &self.p * u_b + &self.g * DVector::from_column_slice(s)
    }

    /// Maps a linear functional on q (rows of `t`, n columns) to u_b: returns (T P, T G) so
    /// that T q = (T P) u_b + (T G) s.
    pub fn project(&self, t: &DMatrix<f64>) -> (DMatrix<f64>, DMatrix<f64>) {
        (t * &self.p, t * &self.g)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A chain of springs 0–1–2–3 (unit stiffness) with ground springs at 0 and 3.
    fn chain() -> DMatrix<f64> {
        let mut k = DMatrix::zeros(4, 4);
        for e in 0..3 {
            k[(e, e)] += 1.0;
            k[(e + 1, e + 1)] += 1.0;
            k[(e, e + 1)] -= 1.0;
            k[(e + 1, e)] -= 1.0;
        }
        k
    }

    #[test]
    fn condensed_chain_is_the_series_spring() {
        // Condense onto the ends: the three unit springs in series act as k = 1/3.
        let k = chain();
        let f = DMatrix::from_column_slice(4, 1, &[0.0, 1.0, 0.0, 0.0]);
        let c = Condensation::new(&k, &f, &[0, 3]).unwrap();
        assert!((c.k_c[(0, 0)] - 1.0 / 3.0).abs() < 1e-14);
        assert!((c.k_c[(0, 1)] + 1.0 / 3.0).abs() < 1e-14);
        // A unit force at node 1 is shared 2/3 : 1/3 by the held ends.
        assert!((c.f_c[(0, 0)] - 2.0 / 3.0).abs() < 1e-14);
        assert!((c.f_c[(1, 0)] - 1.0 / 3.0).abs() < 1e-14);
    }

    #[test]
    fn recovery_satisfies_the_interior_equations() {
        let mut k = chain();
        k[(0, 0)] += 2.0; // ground the chain so the full system is solvable
        k[(3, 3)] += 0.5;
        let f = DMatrix::from_column_slice(4, 2, &[0.3, 1.0, -0.2, 0.0, 0.0, 0.0, 1.0, 0.4]);
        let c = Condensation::new(&k, &f, &[0, 3]).unwrap();
        let s = [1.5, -0.7];
        let u_b = c.k_c.clone().lu().solve(&c.load(&s)).unwrap();
        let q = c.recover(&u_b, &s);
        let residual = &k * &q - c.full_load(&s);
        assert!(residual.norm() < 1e-12, "{residual}");
    }

    #[test]
    fn bad_boundary_is_an_error() {
        let k = chain();
        let f = DMatrix::zeros(4, 1);
        assert!(Condensation::new(&k, &f, &[0, 0]).is_err());
        assert!(Condensation::new(&k, &f, &[7]).is_err());
    }
}
