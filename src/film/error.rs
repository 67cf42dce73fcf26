//! Typed errors of the film solver: bad input is reported, never a panic or a NaN.

/// Everything that can go wrong in a film solve, a coefficient extraction or a
/// single-bearing equilibrium.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum FilmError {
    /// A bearing or solver parameter is not finite or outside its admissible range.
    #[error("invalid parameter {name} = {}: {reason}", crate::limits::show(*.value))]
    InvalidParameter {
        /// Parameter name (with its unit).
        name: &'static str,
        /// The offending value.
        value: f64,
        /// What is required of it.
        reason: &'static str,
    },
    /// The Reynolds grid cannot be used (too small, wrong parity or too large).
    #[error("invalid grid {n_theta}x{n_z}: {reason}")]
    InvalidGrid {
        /// Circumferential nodes N_θ.
        n_theta: usize,
        /// Axial nodes N_z (both bearing ends included).
        n_z: usize,
        /// What is required of it.
        reason: &'static str,
    },
    /// A journal-state component is NaN or infinite.
    #[error("journal state component {name} = {value} is not finite")]
    NonFiniteState {
        /// Component name.
        name: &'static str,
        /// The offending value.
        value: f64,
    },
    /// The eccentricity ratio ε = e/C is 1 or more: the journal touches the bearing.
    #[error("eccentricity ratio {eps} must be below 1 (journal contact)")]
    EccentricityTooLarge {
        /// ε = √(ξ² + η²).
        eps: f64,
    },
    /// The film thickness vanishes somewhere on the bearing surface (tilted edges included).
    #[error(
        "film contact: minimum H = h/C = {h_min} at theta = {theta_rad} rad, z - z_c = {z_m} m"
    )]
    FilmContact {
        /// Minimum dimensionless film H = h/C (≤ 0).
        h_min: f64,
        /// Circumferential position of the minimum, rad.
        theta_rad: f64,
        /// Axial position of the minimum relative to the bearing centre, m.
        z_m: f64,
    },
    /// The banded Cholesky factorisation met a non-positive pivot (should not happen for a
    /// valid film; reported rather than producing NaN).
    #[error("Reynolds matrix is not positive definite (pivot {pivot} at unknown {index})")]
    NotPositiveDefinite {
        /// Unknown index of the failing pivot.
        index: usize,
        /// The pivot value.
        pivot: f64,
    },
    /// The Swift–Stieber (Reynolds) active-set iteration did not settle.
    #[error("Reynolds cavitation active set did not converge in {iterations} iterations")]
    CavitationNotConverged {
        /// Iterations performed.
        iterations: usize,
    },
    /// A result (force, pressure) overflowed to a non-finite value, e.g. for an extremely
    /// thin film.
    #[error("non-finite result in {what}")]
    NonFiniteResult {
        /// Which quantity.
        what: &'static str,
    },
    /// The single-bearing equilibrium Newton iteration did not converge.
    #[error(
        "single-bearing equilibrium did not converge after {iterations} iterations \
         (relative residual {residual})"
    )]
    EquilibriumNotConverged {
        /// Newton iterations performed.
        iterations: usize,
        /// Last relative force residual |F + W| / |W|.
        residual: f64,
    },
}
