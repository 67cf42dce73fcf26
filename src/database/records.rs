//! The stored records: one bearing at one operating state, one operating state.

/// Number of f64 scalars stored per (state, bearing).
pub const N_BEARING_SCALARS: usize = 16;

/// Names and units (ASCII) of the per-bearing f64 scalars, in [`BearingRecord::values`] order.
/// These are the names used in the file's field table and in error messages.
pub const BEARING_SCALARS: [(&str, &str); N_BEARING_SCALARS] = [
    ("k_xx", "N/m"),
    ("k_xy", "N/m"),
    ("k_yx", "N/m"),
    ("k_yy", "N/m"),
    ("c_xx", "N*s/m"),
    ("c_xy", "N*s/m"),
    ("c_yx", "N*s/m"),
    ("c_yy", "N*s/m"),
    ("eps", "1"),
    ("phi", "rad"),
    ("gamma", "rad"),
    ("alpha", "rad"),
    ("q_r", "1"),
    ("m_r", "1"),
    ("p_max", "Pa"),
    ("h_min", "m"),
];

/// Indices in [`BearingRecord::values`] of the angles that are interpolated as directions
/// (φ and α): see [`LookupTable`](super::LookupTable).
pub(crate) const ANGLE_SCALARS: [usize; 2] = [9, 11];

/// One bearing at one operating state. Units SI; axes and sign conventions as in the crate's
/// coordinate rules (y downward, eq. 5 angles, eq. 16 coefficients).
#[derive(Clone, Debug, PartialEq, serde::Serialize)]
pub struct BearingRecord {
    /// Stiffness K_ij = −∂F_i/∂x_j, row-major `k[i][j]`, i, j ∈ {x, y}, N/m (eq. 16).
    pub k: [[f64; 2]; 2],
    /// Damping C_ij = −∂F_i/∂ẋ_j, row-major, N·s/m (eq. 16).
    pub c: [[f64; 2]; 2],
    /// Eccentricity ratio ε = e/C (eq. 5).
    pub eccentricity: f64,
    /// Attitude angle φ = atan2(η, ξ), rad (eq. 5).
    pub attitude_rad: f64,
    /// Inclination angle γ, rad (eq. 5).
    pub inclination_rad: f64,
    /// Inclination azimuth α, rad (eq. 5).
    pub inclination_azimuth_rad: f64,
    /// Dimensionless inclination term q_r = (L_b / 2C) tan γ (eq. 6).
    pub q_r: f64,
    /// Flexible-deformation index M_r = √(ε² + (λ q_r)²) at the database's λ (eq. 6).
    pub m_r: f64,
    /// Peak film pressure, Pa.
    pub pressure_max_pa: f64,
    /// Minimum film thickness (tilted edges included), m.
    pub film_min_m: f64,
    /// Whether this bearing's entry is valid (equilibrium and coefficient extraction succeeded).
    /// Only meaningful in a converged state; see [`StateRecord::is_valid`].
    pub converged: bool,
}

impl BearingRecord {
    /// An unconverged placeholder: every value NaN, `converged == false`.
    pub fn unconverged() -> BearingRecord {
        BearingRecord::from_values([f64::NAN; N_BEARING_SCALARS], false)
    }

    /// The scalars in [`BEARING_SCALARS`] order.
    pub fn values(&self) -> [f64; N_BEARING_SCALARS] {
        let (k, c) = (&self.k, &self.c);
        [
            k[0][0],
            k[0][1],
            k[1][0],
            k[1][1],
            c[0][0],
            c[0][1],
            c[1][0],
            c[1][1],
            self.eccentricity,
            self.attitude_rad,
            self.inclination_rad,
            self.inclination_azimuth_rad,
            self.q_r,
            self.m_r,
            self.pressure_max_pa,
            self.film_min_m,
        ]
    }

    /// The record from scalars in [`BEARING_SCALARS`] order.
    pub fn from_values(v: [f64; N_BEARING_SCALARS], converged: bool) -> BearingRecord {
        BearingRecord {
            k: [[v[0], v[1]], [v[2], v[3]]],
            c: [[v[4], v[5]], [v[6], v[7]]],
            eccentricity: v[8],
            attitude_rad: v[9],
            inclination_rad: v[10],
            inclination_azimuth_rad: v[11],
            q_r: v[12],
            m_r: v[13],
            pressure_max_pa: v[14],
            film_min_m: v[15],
            converged,
        }
    }

    /// K as an nalgebra matrix (N/m).
    pub fn k_matrix(&self) -> nalgebra::Matrix2<f64> {
        let k = &self.k;
        nalgebra::Matrix2::new(k[0][0], k[0][1], k[1][0], k[1][1])
    }

    /// C as an nalgebra matrix (N·s/m).
    pub fn c_matrix(&self) -> nalgebra::Matrix2<f64> {
        let c = &self.c;
        nalgebra::Matrix2::new(c[0][0], c[0][1], c[1][0], c[1][1])
    }
}

/// One operating state (F_a, Ω_j): the coupled equilibrium's outcome and its four (n) bearings.
#[derive(Clone, Debug, PartialEq, serde::Serialize)]
pub struct StateRecord {
    /// Whether the coupled equilibrium converged (eq. 14 residual below tolerance).
    pub converged: bool,
    /// Newton iterations used.
    pub iterations: u32,
    /// Final relative equilibrium residual (eq. 14), dimensionless.
    pub residual: f64,
    /// One record per bearing, in the database's bearing order.
    pub bearings: Vec<BearingRecord>,
}

impl StateRecord {
    /// An unconverged placeholder with `n_bearings` NaN bearings, 0 iterations, NaN residual.
    pub fn unconverged(n_bearings: usize) -> StateRecord {
        StateRecord {
            converged: false,
            iterations: 0,
            residual: f64::NAN,
            bearings: vec![BearingRecord::unconverged(); n_bearings],
        }
    }

    /// Whether bearing `b`'s entry is a directly converged one: the state converged *and* the
    /// bearing's own flag is set. Only valid entries enter statistics; others are filled.
    pub fn is_valid(&self, b: usize) -> bool {
        self.converged && self.bearings.get(b).is_some_and(|r| r.converged)
    }
}
