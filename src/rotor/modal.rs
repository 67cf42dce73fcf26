//! Modal analysis of eq. 15 at a given spin speed with linear supports: complex
//! eigenvalues and eigenvectors, natural frequency, damping ratio, logarithmic decrement,
//! whirl direction and rigid-body flags; the mass-weighted cMAC of eq. 18.

use nalgebra::{DMatrix, DVector};
use serde::{Deserialize, Serialize};

use super::assembly::{dof, Assembly, Dof, SupportCoefficients};
use super::eig::{quadratic_eigen, quadratic_eigen_reduced, Complex64, QuadraticEigen};
use super::error::RotorError;

/// Eigenvalues with |λ| below this fraction of the state-space frequency scale
/// ([`QuadraticEigen::scale`]) are rigid-body (zero) modes. The zero eigenvalues of a free
/// rotor are defective (Jordan blocks), so they come out of the solver as ≈ s·√ε_mach
/// ≈ 1e-8 s; 1e-6 s leaves a factor 100 above that and stays far below any elastic mode
/// (s is of the order of the highest mesh frequency, ~1e5–1e6 rad/s, so the limit is
/// ~0.1–1 rad/s).
pub const RIGID_BODY_TOLERANCE: f64 = 1e-6;

/// Nodes whose orbit amplitude is below this fraction of the largest one are ignored when
/// classifying the whirl (near nodal points the orbit sense is noise).
pub const WHIRL_AMPLITUDE_FLOOR: f64 = 1e-3;

/// An orbit counts as forward (backward) when (r_f² − r_b²)/(r_f² + r_b²) exceeds this
/// (falls below its negative); flatter orbits are planar and make the mode "mixed".
pub const WHIRL_PLANAR_TOLERANCE: f64 = 1e-4;

/// Whirl direction of a mode relative to the spin (+z, from +x towards +y).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum Whirl {
    /// Every node orbits in the sense of rotation.
    Forward,
    /// Every node orbits against the sense of rotation.
    Backward,
    /// Senses differ along the shaft, or the orbits are planar (no sense at all, e.g.
    /// rigid-body and non-oscillatory modes, or any mode of a non-spinning anisotropic rotor).
    Mixed,
}

/// One mode: an eigenvalue λ = −ζω_n + iω_d with Im λ ≥ 0 (its conjugate is implied).
#[derive(Debug, Clone)]
pub struct Mode {
    /// Eigenvalue λ (1/s).
    pub eigenvalue: Complex64,
    /// Damped natural frequency Im λ / 2π (Hz); 0 for rigid-body and non-oscillatory modes.
    pub frequency_hz: f64,
    /// Undamped natural frequency |λ| / 2π (Hz): the sort key; equal to `frequency_hz` to
    /// O(ζ²) for lightly damped modes.
    pub natural_frequency_hz: f64,
    /// Damping ratio ζ = −Re λ / |λ| (negative: unstable); 0 for rigid-body modes.
    pub damping_ratio: f64,
    /// Logarithmic decrement δ = −2π Re λ / Im λ; `None` for non-oscillatory modes.
    pub log_dec: Option<f64>,
    /// Whirl direction from the orbit sense at the nodes.
    pub whirl: Whirl,
    /// Share of forward whirl, Σ r_f² / Σ (r_f² + r_b²) over the nodes, where r_f and r_b
    /// are the radii of the forward and backward circular components of each node's orbit:
    /// 1 pure forward, 0 pure backward, ½ planar.
    pub forward_fraction: f64,
    /// A rigid-body (zero-frequency) mode of an unsupported or under-supported rotor.
    pub rigid_body: bool,
    /// Mode shape φ in q-space (n_dof complex amplitudes, unit norm, largest translation
    /// real and positive), for cMAC (eq. 18) and plotting.
    pub shape: DVector<Complex64>,
}

/// Solver choice.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum ModalMethod {
    /// Exact dense solve of the 2n state space (all 2n eigenvalues).
    Full,
    /// Modal truncation onto the `n_basis` lowest undamped modes plus one residual-flexibility
    /// vector per support DOF (x, y of every support node), then a 2m state-space solve;
    /// accurate for the modes well below the basis' top frequency.
    Reduced {
        /// Number of undamped basis modes.
        n_basis: usize,
    },
}

/// Modal analysis result.
#[derive(Debug, Clone)]
pub struct ModalAnalysis {
    /// Spin speed Ω (rad/s).
    pub speed_rad_s: f64,
    /// Modes sorted by natural frequency |λ|/2π (rigid-body modes first), then by damped
    /// frequency.
    pub modes: Vec<Mode>,
    /// Frequency scale of the state-space solve (rad/s).
    pub scale: f64,
}

/// Modal analysis of the assembled rotor at spin speed Ω (rad/s) with the model's linear
/// supports plus `extra` support coefficients (e.g. journal K_oil, C_oil of eq. 17).
pub fn modal_analysis(
    asm: &Assembly,
    speed_rad_s: f64,
    extra: &[SupportCoefficients],
    method: ModalMethod,
) -> Result<ModalAnalysis, RotorError> {
    let (k, c) = asm.system_matrices(speed_rad_s, extra)?;
    // Pinned supports: solve on the free DOFs, then put the zero x, y back into the shapes.
    let free = asm.free_dofs();
    let pinned = free.len() < asm.n_dof();
    let sub =
        |a: &DMatrix<f64>| DMatrix::from_fn(free.len(), free.len(), |p, q| a[(free[p], free[q])]);
    let (m, c, k) = if pinned {
        (sub(&asm.m), sub(&c), sub(&k))
    } else {
        (asm.m.clone(), c, k)
    };
    let mut eig = match method {
        ModalMethod::Full => quadratic_eigen(&m, &c, &k, true)?,
        ModalMethod::Reduced { n_basis } => {
            if n_basis == 0 {
                return Err(RotorError::InvalidArgument {
                    name: "n_basis".into(),
                    message: "must be ≥ 1".into(),
                });
            }
            // Enrich the basis at every support: there the damping and the cross-coupled
            // stiffness act.
            let mut nodes: Vec<usize> = asm
                .linear_supports
                .iter()
                .map(|s| s.node)
                .chain(asm.tabulated.iter().map(|s| s.node))
                .chain(extra.iter().map(|s| s.node))
                .collect();
            nodes.sort_unstable();
            nodes.dedup();
            let dofs: Vec<usize> = nodes
                .iter()
                .flat_map(|&nd| [dof(nd, Dof::X), dof(nd, Dof::Y)])
                .filter_map(|d| free.binary_search(&d).ok())
                .collect();
            quadratic_eigen_reduced(&m, &c, &k, n_basis, &dofs, true)?
        }
    };
    if pinned {
        if let Some(v) = eig.vectors.take() {
            let mut full = DMatrix::zeros(asm.n_dof(), v.ncols());
            for (p, &d) in free.iter().enumerate() {
                full.row_mut(d).copy_from(&v.row(p));
            }
            eig.vectors = Some(full);
        }
    }
    Ok(ModalAnalysis {
        speed_rad_s,
        scale: eig.scale,
        modes: modes_from_eigen(&eig, asm.n_nodes())?,
    })
}

/// Builds the mode list from an eigen-solution with vectors (one mode per conjugate pair,
/// one per real eigenvalue; the 2z near-zero eigenvalues become z rigid-body modes).
pub fn modes_from_eigen(eig: &QuadraticEigen, n_nodes: usize) -> Result<Vec<Mode>, RotorError> {
    let vectors = eig.vectors.as_ref().ok_or(RotorError::InvalidArgument {
        name: "eig".into(),
        message: "modal analysis needs eigenvectors".into(),
    })?;
    let tol = RIGID_BODY_TOLERANCE * eig.scale;
    let mut rigid: Vec<usize> = Vec::new();
    let mut modes = Vec::new();
    for (j, &lambda) in eig.eigenvalues.iter().enumerate() {
        if !(lambda.re.is_finite() && lambda.im.is_finite()) {
            return Err(RotorError::EigenSolver("non-finite eigenvalue".into()));
        }
        if lambda.norm() <= tol {
            rigid.push(j);
            continue;
        }
        if lambda.im < 0.0 {
            continue;
        }
        modes.push(make_mode(
            lambda,
            vectors.column(j).into_owned(),
            n_nodes,
            false,
        ));
    }
    // Zero eigenvalues pair up (a rigid DOF contributes λ = 0 twice): keep half of them,
    // those with the largest imaginary part (one of each ±iε pair).
    rigid.sort_by(|&a, &b| eig.eigenvalues[b].im.total_cmp(&eig.eigenvalues[a].im));
    for &j in rigid.iter().take(rigid.len().div_ceil(2)) {
        modes.push(make_mode(
            eig.eigenvalues[j],
            vectors.column(j).into_owned(),
            n_nodes,
            true,
        ));
    }
    modes.sort_by(|a, b| {
        (!a.rigid_body)
            .cmp(&!b.rigid_body)
            .then(a.natural_frequency_hz.total_cmp(&b.natural_frequency_hz))
            .then(a.frequency_hz.total_cmp(&b.frequency_hz))
    });
    Ok(modes)
}

fn make_mode(
    lambda: Complex64,
    mut shape: DVector<Complex64>,
    n_nodes: usize,
    rigid: bool,
) -> Mode {
    normalise_shape(&mut shape, n_nodes);
    let (whirl, forward_fraction) = if lambda.im > 0.0 && !rigid {
        whirl_of(&shape, n_nodes)
    } else {
        (Whirl::Mixed, 0.5)
    };
    let (frequency_hz, damping_ratio, log_dec) = if rigid {
        (0.0, 0.0, Some(0.0))
    } else if lambda.im > 0.0 {
        (
            crate::units::rad_s_to_hz(lambda.im),
            -lambda.re / lambda.norm(),
            Some(-2.0 * std::f64::consts::PI * lambda.re / lambda.im),
        )
    } else {
        (0.0, -lambda.re / lambda.norm(), None)
    };
    Mode {
        eigenvalue: lambda,
        frequency_hz,
        natural_frequency_hz: if rigid {
            0.0
        } else {
            crate::units::rad_s_to_hz(lambda.norm())
        },
        damping_ratio,
        log_dec,
        whirl,
        forward_fraction,
        rigid_body: rigid,
        shape,
    }
}

/// Scales the shape so that its largest translation (x or y) is real and positive, and the
/// vector keeps unit norm.
fn normalise_shape(shape: &mut DVector<Complex64>, n_nodes: usize) {
    let mut best = Complex64::new(0.0, 0.0);
    for i in 0..n_nodes {
        for d in [Dof::X, Dof::Y] {
            let v = shape[dof(i, d)];
            if v.norm() > best.norm() {
                best = v;
            }
        }
    }
    if best.norm() > 0.0 {
        let phase = best / best.norm();
        *shape /= phase;
    }
    let nrm = shape.iter().map(|z| z.norm_sqr()).sum::<f64>().sqrt();
    if nrm > 0.0 {
        *shape /= Complex64::new(nrm, 0.0);
    }
}

/// Whirl from the orbit of every node of a mode shape (see [`whirl_from_orbits`]).
fn whirl_of(shape: &DVector<Complex64>, n_nodes: usize) -> (Whirl, f64) {
    let xy: Vec<(Complex64, Complex64)> = (0..n_nodes)
        .map(|n| (shape[dof(n, Dof::X)], shape[dof(n, Dof::Y)]))
        .collect();
    whirl_from_orbits(&xy)
}

/// Whirl sense and forward fraction from node orbits (X, Y): x = Re(X e^{iωt}),
/// y = Re(Y e^{iωt}) decompose into a forward circle of radius r_f = |X + iY|/2 and a
/// backward one r_b = |X − iY|/2. Nodes below [`WHIRL_AMPLITUDE_FLOOR`] of the largest orbit
/// are ignored; a node is planar within [`WHIRL_PLANAR_TOLERANCE`]. Shared by the modal
/// analysis here and the reduced models of `crate::dynamics`.
pub fn whirl_from_orbits(xy: &[(Complex64, Complex64)]) -> (Whirl, f64) {
    let i = Complex64::new(0.0, 1.0);
    let radii: Vec<(f64, f64)> = xy
        .iter()
        .map(|&(x, y)| ((x + i * y).norm_sqr() / 4.0, (x - i * y).norm_sqr() / 4.0))
        .collect();
    let max = radii.iter().map(|(f, b)| f + b).fold(0.0, f64::max);
    let (sf, sb) = radii
        .iter()
        .fold((0.0, 0.0), |(a, b), (f, bb)| (a + f, b + bb));
    let fraction = if sf + sb > 0.0 { sf / (sf + sb) } else { 0.5 };
    let floor = WHIRL_AMPLITUDE_FLOOR * WHIRL_AMPLITUDE_FLOOR * max;
    let (mut fw, mut bw, mut planar) = (0, 0, 0);
    for &(f, b) in &radii {
        if f + b <= floor {
            continue;
        }
        let sense = (f - b) / (f + b);
        if sense > WHIRL_PLANAR_TOLERANCE {
            fw += 1;
        } else if sense < -WHIRL_PLANAR_TOLERANCE {
            bw += 1;
        } else {
            planar += 1;
        }
    }
    let whirl = match (fw > 0, bw > 0, planar > 0) {
        (true, false, false) => Whirl::Forward,
        (false, true, false) => Whirl::Backward,
        _ => Whirl::Mixed,
    };
    (whirl, fraction)
}

/// Mass-weighted complex modal assurance criterion of eq. 18:
/// cMAC(φ_a, φ_b) = |φ_aᴴ M φ_b|² / ((φ_aᴴ M φ_a)(φ_bᴴ M φ_b)) ∈ [0, 1].
pub fn cmac(
    phi_a: &DVector<Complex64>,
    phi_b: &DVector<Complex64>,
    m: &DMatrix<f64>,
) -> Result<f64, RotorError> {
    let n = m.nrows();
    if phi_a.len() != n || phi_b.len() != n || m.ncols() != n {
        return Err(RotorError::DimensionMismatch {
            what: "cMAC vectors".into(),
            expected: n,
            got: phi_a.len().min(phi_b.len()),
        });
    }
    let mc = m.map(|v| Complex64::new(v, 0.0));
    let ab = (phi_a.adjoint() * &mc * phi_b)[(0, 0)];
    let aa = (phi_a.adjoint() * &mc * phi_a)[(0, 0)].re;
    let bb = (phi_b.adjoint() * &mc * phi_b)[(0, 0)].re;
    if !(aa > 0.0 && bb > 0.0) {
        return Err(RotorError::InvalidArgument {
            name: "cMAC vectors".into(),
            message: "zero vector".into(),
        });
    }
    Ok(ab.norm_sqr() / (aa * bb))
}
