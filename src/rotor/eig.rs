//! The quadratic eigenproblem of eq. 15 without forcing, (λ² M + λ C + K) φ = 0, solved
//! in state space with faer's dense non-symmetric eigen-decomposition.
//!
//! Formulation (docs/theory.md): with the Cholesky factor M = L Lᵀ and p = Lᵀ q the
//! problem becomes p̈ + C̃ ṗ + K̃ p = 0, C̃ = L⁻¹ C L⁻ᵀ, K̃ = L⁻¹ K L⁻ᵀ (mass-normalised, so
//! translations and rotations are on an equal footing). The state z = [p; ṗ/s] with the
//! frequency scale s = √‖K̃‖∞ gives the balanced first-order matrix
//!
//! A = [[0, s I], [−K̃/s, −C̃]],  A z = λ z,  z = [p; λ p/s],
//!
//! whose two off-diagonal blocks have comparable norms (without the scaling the small
//! eigenvalues of a stiff shaft lose several digits). Eigenvectors are returned in q-space:
//! φ = L⁻ᵀ p.
//!
//! Two methods: [`quadratic_eigen`] (exact, 2n × 2n) and [`quadratic_eigen_reduced`]
//! (modal truncation onto the lowest undamped modes of the symmetric part of K, then a
//! 2m × 2m solve — much faster for n ≈ 100, accurate for the low modes; see
//! docs/validation.md for its measured error).

use faer::linalg::triangular_solve::{
    solve_lower_triangular_in_place, solve_upper_triangular_in_place,
};
use faer::{Mat, Par};
use nalgebra::DMatrix;

use super::error::RotorError;

/// Complex number type shared by nalgebra and faer (num-complex).
pub type Complex64 = nalgebra::Complex<f64>;

/// Eigenvalues and (optionally) eigenvectors of (λ² M + λ C + K) φ = 0.
#[derive(Debug, Clone)]
pub struct QuadraticEigen {
    /// Eigenvalues λ (1/s); real systems give complex-conjugate pairs. 2n of them for the
    /// full solve, 2m for the reduced one.
    pub eigenvalues: Vec<Complex64>,
    /// Eigenvectors in q-space (n × count), column j belonging to eigenvalue j, normalised
    /// to unit Euclidean norm; `None` when not requested.
    pub vectors: Option<DMatrix<Complex64>>,
    /// Frequency scale s (rad/s) of the balanced state matrix: ≈ the highest natural
    /// frequency represented. Eigenvalues below ~1e-6 s are numerically zero.
    pub scale: f64,
}

/// The mass-normalised problem shared by both methods (faer matrices).
struct Normalised {
    /// Lower Cholesky factor L of M = L Lᵀ.
    l: Mat<f64>,
    k: Mat<f64>,
    c: Mat<f64>,
}

fn to_faer(a: &DMatrix<f64>) -> Mat<f64> {
    Mat::from_fn(a.nrows(), a.ncols(), |i, j| a[(i, j)])
}

fn normalise(
    m: &DMatrix<f64>,
    c: &DMatrix<f64>,
    k: &DMatrix<f64>,
) -> Result<Normalised, RotorError> {
    let n = m.nrows();
    for (what, a) in [("M", m), ("C", c), ("K", k)] {
        if a.nrows() != n || a.ncols() != n {
            return Err(RotorError::DimensionMismatch {
                what: format!("{what} (square, same size as M)"),
                expected: n,
                got: a.nrows().max(a.ncols()),
            });
        }
        if !a.iter().all(|v| v.is_finite()) {
            return Err(RotorError::InvalidArgument {
                name: what.into(),
                message: "contains non-finite entries".into(),
            });
        }
    }
    if n == 0 {
        return Err(RotorError::InvalidArgument {
            name: "M".into(),
            message: "empty system".into(),
        });
    }
    let llt = to_faer(m)
        .llt(faer::Side::Lower)
        .map_err(|_| RotorError::MassNotPositiveDefinite)?;
    let l = llt.L().to_owned();
    // Reject a numerically singular M (e.g. a massless node): tiny pivots.
    let (mut max, mut min) = (0.0f64, f64::INFINITY);
    for i in 0..n {
        let d = l[(i, i)].abs();
        max = max.max(d);
        min = min.min(d);
    }
    if min.is_nan() || min <= 1e-7 * max {
        return Err(RotorError::MassNotPositiveDefinite);
    }
    let sandwich = |a: &DMatrix<f64>| -> Mat<f64> {
        // L⁻¹ A L⁻ᵀ = (L⁻¹ (L⁻¹ A)ᵀ)ᵀ
        let mut x = to_faer(a);
        solve_lower_triangular_in_place(l.as_ref(), x.as_mut(), Par::Seq);
        let mut y = x.transpose().to_owned();
        solve_lower_triangular_in_place(l.as_ref(), y.as_mut(), Par::Seq);
        y.transpose().to_owned()
    };
    let kt = sandwich(k);
    let ct = sandwich(c);
    Ok(Normalised { l, k: kt, c: ct })
}

fn inf_norm(a: &Mat<f64>) -> f64 {
    (0..a.nrows())
        .map(|i| (0..a.ncols()).map(|j| a[(i, j)].abs()).sum::<f64>())
        .fold(0.0, f64::max)
}

/// Eigen-solve of the balanced state matrix built from mass-normalised K̃, C̃ (size m);
/// returns eigenvalues, the p-part of the eigenvectors (re, im; m × 2m) if requested, and
/// the scale s.
#[allow(clippy::type_complexity)]
fn state_space(
    kt: &Mat<f64>,
    ct: &Mat<f64>,
    vectors: bool,
) -> Result<(Vec<Complex64>, Option<(Mat<f64>, Mat<f64>)>, f64), RotorError> {
    let n = kt.nrows();
    let norm = inf_norm(kt);
    let s = if norm > 0.0 { norm.sqrt() } else { 1.0 };
    let a = Mat::<f64>::from_fn(2 * n, 2 * n, |i, j| match (i < n, j < n) {
        (true, true) => 0.0,
        (true, false) => {
            if j - n == i {
                s
            } else {
                0.0
            }
        }
        (false, true) => -kt[(i - n, j)] / s,
        (false, false) => -ct[(i - n, j - n)],
    });
    if vectors {
        let evd = a
            .eigen()
            .map_err(|e| RotorError::EigenSolver(format!("{e:?}")))?;
        let sv = evd.S();
        let u = evd.U();
        let lambda: Vec<Complex64> = (0..2 * n).map(|i| sv[i]).collect();
        let re = Mat::from_fn(n, 2 * n, |i, j| u[(i, j)].re);
        let im = Mat::from_fn(n, 2 * n, |i, j| u[(i, j)].im);
        Ok((lambda, Some((re, im)), s))
    } else {
        let lambda = a
            .eigenvalues()
            .map_err(|e| RotorError::EigenSolver(format!("{e:?}")))?;
        Ok((lambda, None, s))
    }
}

/// Maps p-space vectors (re, im parts) to q-space, φ = L⁻ᵀ p, each column normalised to
/// unit Euclidean norm.
fn to_q_space(l: &Mat<f64>, mut re: Mat<f64>, mut im: Mat<f64>) -> DMatrix<Complex64> {
    solve_upper_triangular_in_place(l.transpose(), re.as_mut(), Par::Seq);
    solve_upper_triangular_in_place(l.transpose(), im.as_mut(), Par::Seq);
    let mut q = DMatrix::from_fn(re.nrows(), re.ncols(), |i, j| {
        Complex64::new(re[(i, j)], im[(i, j)])
    });
    for mut col in q.column_iter_mut() {
        let nrm = col.iter().map(|z| z.norm_sqr()).sum::<f64>().sqrt();
        if nrm > 0.0 {
            col /= Complex64::new(nrm, 0.0);
        }
    }
    q
}

/// Exact eigen-solve of (λ² M + λ C + K) φ = 0 (all 2n eigenvalues; eigenvectors in
/// q-space if `vectors`). M must be symmetric positive definite; C and K may be
/// non-symmetric (gyroscopics, cross-coupled bearings).
pub fn quadratic_eigen(
    m: &DMatrix<f64>,
    c: &DMatrix<f64>,
    k: &DMatrix<f64>,
    vectors: bool,
) -> Result<QuadraticEigen, RotorError> {
    let nm = normalise(m, c, k)?;
    let (lambda, p, scale) = state_space(&nm.k, &nm.c, vectors)?;
    Ok(QuadraticEigen {
        eigenvalues: lambda,
        vectors: p.map(|(re, im)| to_q_space(&nm.l, re, im)),
        scale,
    })
}

/// Reduced eigen-solve by modal truncation: the basis is the `n_basis` lowest undamped
/// modes of (K_sym, M), K_sym = (K + Kᵀ)/2, enriched by one residual-flexibility vector per
/// DOF in `enrich_dofs` (the static response to a unit force at that DOF carried by the
/// truncated modes, Σ_{j>m} φ_j φ_jᵀ e_d / ω_j²; put the supports' x and y there, where
/// damping and cross-coupling act). C and K are projected onto the basis (Galerkin) and the
/// 2m × 2m state-space problem is solved, m = n_basis + (independent) enrichment vectors.
/// The low modes converge quickly with n_basis (docs/validation.md); the top few reduced
/// eigenvalues are basis artefacts. [`QuadraticEigen::scale`] is the full problem's scale
/// so that rigid-body detection is the same as for [`quadratic_eigen`].
pub fn quadratic_eigen_reduced(
    m: &DMatrix<f64>,
    c: &DMatrix<f64>,
    k: &DMatrix<f64>,
    n_basis: usize,
    enrich_dofs: &[usize],
    vectors: bool,
) -> Result<QuadraticEigen, RotorError> {
    let nm = normalise(m, c, k)?;
    let n = m.nrows();
    if let Some(&d) = enrich_dofs.iter().find(|&&d| d >= n) {
        return Err(RotorError::InvalidArgument {
            name: "enrich_dofs".into(),
            message: format!("DOF {d} out of range (n = {n})"),
        });
    }
    let nb = n_basis.clamp(1, n);
    let ksym = Mat::<f64>::from_fn(n, n, |i, j| 0.5 * (nm.k[(i, j)] + nm.k[(j, i)]));
    let evd = ksym
        .self_adjoint_eigen(faer::Side::Lower)
        .map_err(|e| RotorError::EigenSolver(format!("{e:?}")))?;
    let sv = evd.S();
    let u = evd.U();
    let mut order: Vec<usize> = (0..n).collect();
    order.sort_by(|&a, &b| sv[a].total_cmp(&sv[b]));
    let lambda_max = sv[order[n - 1]].abs().max(f64::MIN_POSITIVE);
    // Residual vectors: p-space loads b_d = L⁻¹ e_d, responses through the truncated modes.
    let mut cols: Vec<Vec<f64>> = (0..nb)
        .map(|j| (0..n).map(|i| u[(i, order[j])]).collect())
        .collect();
    if nb < n && !enrich_dofs.is_empty() {
        let mut b = Mat::<f64>::from_fn(n, enrich_dofs.len(), |i, j| {
            if i == enrich_dofs[j] {
                1.0
            } else {
                0.0
            }
        });
        solve_lower_triangular_in_place(nm.l.as_ref(), b.as_mut(), Par::Seq);
        let rest = Mat::<f64>::from_fn(n, n - nb, |i, j| u[(i, order[nb + j])]);
        let mut coef = rest.transpose() * &b;
        for j in 0..n - nb {
            let lam = sv[order[nb + j]];
            let inv = if lam > 1e-12 * lambda_max {
                1.0 / lam
            } else {
                0.0
            };
            for d in 0..enrich_dofs.len() {
                coef[(j, d)] *= inv;
            }
        }
        let r = &rest * &coef;
        for d in 0..enrich_dofs.len() {
            let mut v: Vec<f64> = (0..n).map(|i| r[(i, d)]).collect();
            let norm0 = v.iter().map(|x| x * x).sum::<f64>().sqrt();
            if norm0 == 0.0 {
                continue;
            }
            // Modified Gram–Schmidt (twice) against the basis so far.
            for _ in 0..2 {
                for w in &cols {
                    let dot: f64 = w.iter().zip(&v).map(|(a, b)| a * b).sum();
                    v.iter_mut().zip(w).for_each(|(x, wi)| *x -= dot * wi);
                }
            }
            let norm = v.iter().map(|x| x * x).sum::<f64>().sqrt();
            if norm > 1e-8 * norm0 {
                v.iter_mut().for_each(|x| *x /= norm);
                cols.push(v);
            }
        }
    }
    let w = Mat::<f64>::from_fn(n, cols.len(), |i, j| cols[j][i]);
    let kr = w.transpose() * &nm.k * &w;
    let cr = w.transpose() * &nm.c * &w;
    let (lambda, y, _) = state_space(&kr, &cr, vectors)?;
    let norm = inf_norm(&nm.k);
    let scale = if norm > 0.0 { norm.sqrt() } else { 1.0 };
    let vectors = y.map(|(yre, yim)| to_q_space(&nm.l, &w * &yre, &w * &yim));
    Ok(QuadraticEigen {
        eigenvalues: lambda,
        vectors,
        scale,
    })
}
