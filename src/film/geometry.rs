//! Oil-film geometry of an eccentric, inclined journal (paper eqs. 4–8) and the journal
//! state (position, inclination and their rates) that drives it.

use super::bearing::Bearing;
use super::error::FilmError;
use serde::{Deserialize, Serialize};

/// Dimensionless film thickness H = h/C of eq. 7:
///
/// H(θ, z*) = 1 − ε cos(θ − φ) − ki z* cos(θ − α)
///
/// * `theta` — circumferential coordinate θ in rad, measured from the +x axis towards +y;
/// * `z_star` — dimensionless axial coordinate z* ∈ [−½, ½] (eq. 8);
/// * `eps` — eccentricity ratio ε = e/C;
/// * `phi` — attitude angle φ of the eccentricity vector, rad;
/// * `ki` — dimensionless inclination coefficient ki = (L_b/C) tan γ (eq. 8);
/// * `alpha` — inclination azimuth α, rad.
pub fn film_thickness(theta: f64, z_star: f64, eps: f64, phi: f64, ki: f64, alpha: f64) -> f64 {
    1.0 - eps * (theta - phi).cos() - ki * z_star * (theta - alpha).cos()
}

/// The state of a journal relative to its bearing: centre displacement, centreline slopes
/// and (optionally) their rates for the squeeze term ∂h/∂t of eq. 9.
///
/// Cartesian components follow the shared conventions (x right, y down, θ from +x to +y):
/// ξ = x/C, η = y/C (eq. 5), S_x ≈ dx/dz, S_y ≈ dy/dz (eq. 4). The film is then
///
/// H(θ, z*) = 1 − (ξ + k S_x z*) cos θ − (η + k S_y z*) sin θ,  k = L_b / C,
///
/// which is eq. 7 with ε = √(ξ² + η²), φ = atan2(η, ξ), γ = atan √(S_x² + S_y²),
/// α = atan2(S_y, S_x) and ki = (L_b/C) tan γ (eqs. 5, 8).
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, Deserialize)]
pub struct JournalState {
    /// ξ = x/C, dimensionless horizontal displacement of the journal centre (at the bearing
    /// mid-plane z* = 0).
    pub xi: f64,
    /// η = y/C, dimensionless vertical (downward) displacement of the journal centre.
    pub eta: f64,
    /// Centreline slope S_x ≈ dx/dz in the x–z plane (rad, small-angle).
    pub s_x: f64,
    /// Centreline slope S_y ≈ dy/dz in the y–z plane (rad, small-angle).
    pub s_y: f64,
    /// Journal-centre velocity ẋ, m/s.
    #[serde(default)]
    pub x_dot_m_s: f64,
    /// Journal-centre velocity ẏ, m/s.
    #[serde(default)]
    pub y_dot_m_s: f64,
    /// Slope rate Ṡ_x, 1/s.
    #[serde(default)]
    pub s_x_dot: f64,
    /// Slope rate Ṡ_y, 1/s.
    #[serde(default)]
    pub s_y_dot: f64,
}

impl JournalState {
    /// A static journal from Cartesian components ξ = x/C, η = y/C and slopes S_x, S_y.
    pub fn from_cartesian(xi: f64, eta: f64, s_x: f64, s_y: f64) -> Self {
        Self {
            xi,
            eta,
            s_x,
            s_y,
            ..Self::default()
        }
    }

    /// A static journal from the paper's polar parameters (eqs. 5, 7): eccentricity ratio
    /// ε, attitude φ (rad), inclination γ (rad) and inclination azimuth α (rad), i.e.
    /// ξ = ε cos φ, η = ε sin φ, S_x = tan γ cos α, S_y = tan γ sin α.
    pub fn from_polar(eps: f64, phi: f64, gamma: f64, alpha: f64) -> Self {
        let t = gamma.tan();
        Self::from_cartesian(
            eps * phi.cos(),
            eps * phi.sin(),
            t * alpha.cos(),
            t * alpha.sin(),
        )
    }

    /// The same state with journal-centre velocities ẋ, ẏ (m/s).
    pub fn with_velocity(mut self, x_dot_m_s: f64, y_dot_m_s: f64) -> Self {
        self.x_dot_m_s = x_dot_m_s;
        self.y_dot_m_s = y_dot_m_s;
        self
    }

    /// The same state with slope rates Ṡ_x, Ṡ_y (1/s).
    pub fn with_tilt_rate(mut self, s_x_dot: f64, s_y_dot: f64) -> Self {
        self.s_x_dot = s_x_dot;
        self.s_y_dot = s_y_dot;
        self
    }

    /// Eccentricity ratio ε = √(ξ² + η²) (eq. 5).
    pub fn eccentricity(&self) -> f64 {
        self.xi.hypot(self.eta)
    }

    /// Attitude angle φ = atan2(η, ξ), rad (eq. 5); 0 for a concentric journal.
    pub fn attitude(&self) -> f64 {
        self.eta.atan2(self.xi)
    }

    /// Inclination angle γ = atan √(S_x² + S_y²), rad (eq. 5).
    pub fn inclination(&self) -> f64 {
        self.s_x.hypot(self.s_y).atan()
    }

    /// Inclination azimuth α = atan2(S_y, S_x), rad (eq. 5); 0 for an aligned journal.
    pub fn inclination_azimuth(&self) -> f64 {
        self.s_y.atan2(self.s_x)
    }

    /// Dimensionless inclination coefficient ki = (L_b/C) tan γ (eq. 8).
    pub fn ki(&self, bearing: &Bearing) -> f64 {
        bearing.length_m / bearing.clearance_m * self.s_x.hypot(self.s_y)
    }

    /// Dimensionless film H(θ, z*) (eq. 7) at circumferential angle θ (rad) and
    /// z* ∈ [−½, ½] (eq. 8).
    pub fn film(&self, bearing: &Bearing, theta: f64, z_star: f64) -> f64 {
        let k = bearing.length_m / bearing.clearance_m;
        1.0 - (self.xi + k * self.s_x * z_star) * theta.cos()
            - (self.eta + k * self.s_y * z_star) * theta.sin()
    }

    /// ∂H/∂t (1/s) at (θ, z*): the squeeze term of eq. 9,
    /// −(ẋ/C + (L_b/C) Ṡ_x z*) cos θ − (ẏ/C + (L_b/C) Ṡ_y z*) sin θ.
    pub fn film_rate(&self, bearing: &Bearing, theta: f64, z_star: f64) -> f64 {
        let c = bearing.clearance_m;
        let k = bearing.length_m / c;
        -(self.x_dot_m_s / c + k * self.s_x_dot * z_star) * theta.cos()
            - (self.y_dot_m_s / c + k * self.s_y_dot * z_star) * theta.sin()
    }

    /// The exact minimum of H over the whole bearing surface, tilted edges included.
    ///
    /// At each z* the film is 1 − |a(z*)| cos(θ − θ_a) with a(z*) = (ξ + k S_x z*,
    /// η + k S_y z*); |a| is convex in z*, so the minimum lies on an edge z* = ±½ (or, for an
    /// aligned journal, everywhere along the line θ = φ, reported at z* = 0).
    pub fn min_film(&self, bearing: &Bearing) -> FilmMinimum {
        let k = bearing.length_m / bearing.clearance_m;
        let edge = |z: f64| (self.xi + k * self.s_x * z, self.eta + k * self.s_y * z);
        let (z_star, (ax, ay)) = if self.s_x == 0.0 && self.s_y == 0.0 {
            (0.0, (self.xi, self.eta))
        } else {
            let (p, m) = (edge(0.5), edge(-0.5));
            if p.0.hypot(p.1) >= m.0.hypot(m.1) {
                (0.5, p)
            } else {
                (-0.5, m)
            }
        };
        FilmMinimum {
            h_min: 1.0 - ax.hypot(ay),
            theta_rad: angle_in_period(ay.atan2(ax)),
            z_star,
        }
    }

    /// Checks that the state is finite, ε < 1 and the film positive everywhere.
    pub fn validate(&self, bearing: &Bearing) -> Result<FilmMinimum, FilmError> {
        let fields = [
            ("xi", self.xi),
            ("eta", self.eta),
            ("s_x", self.s_x),
            ("s_y", self.s_y),
            ("x_dot_m_s", self.x_dot_m_s),
            ("y_dot_m_s", self.y_dot_m_s),
            ("s_x_dot", self.s_x_dot),
            ("s_y_dot", self.s_y_dot),
        ];
        for (name, value) in fields {
            if !value.is_finite() {
                return Err(FilmError::NonFiniteState { name, value });
            }
        }
        let eps = self.eccentricity();
        if eps >= 1.0 {
            return Err(FilmError::EccentricityTooLarge { eps });
        }
        let min = self.min_film(bearing);
        if min.h_min.is_nan() || min.h_min <= 0.0 {
            return Err(FilmError::FilmContact {
                h_min: min.h_min,
                theta_rad: min.theta_rad,
                z_m: min.z_star * bearing.length_m,
            });
        }
        Ok(min)
    }
}

/// `a` wrapped to [0, 2π) (`rem_euclid` alone can round up to exactly 2π).
pub(crate) fn angle_in_period(a: f64) -> f64 {
    let t = a.rem_euclid(std::f64::consts::TAU);
    if t >= std::f64::consts::TAU {
        0.0
    } else {
        t
    }
}

/// Location and value of the thinnest film.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct FilmMinimum {
    /// Minimum dimensionless film H = h/C.
    pub h_min: f64,
    /// Its circumferential position θ ∈ [0, 2π), rad.
    pub theta_rad: f64,
    /// Its axial position z* ∈ [−½, ½] (eq. 8).
    pub z_star: f64,
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn concentric_aligned_journal_has_unit_film() {
        assert_eq!(film_thickness(1.3, 0.2, 0.0, 0.0, 0.0, 0.0), 1.0);
    }

    #[test]
    fn thinnest_film_lies_along_the_eccentricity() {
        let phi = 0.7;
        let h = film_thickness(phi, 0.0, 0.6, phi, 0.0, 0.0);
        assert!((h - 0.4).abs() < 1e-15);
        let h_opposite = film_thickness(phi + std::f64::consts::PI, 0.0, 0.6, phi, 0.0, 0.0);
        assert!((h_opposite - 1.6).abs() < 1e-15);
    }

    fn bearing() -> Bearing {
        Bearing::new(0.06, 0.066, 30e-6, 9e-3).unwrap()
    }

    #[test]
    fn cartesian_state_reproduces_eq7() {
        let b = bearing();
        let (eps, phi, gamma, alpha) = (0.55, 1.1, 2.0e-4, -0.4);
        let s = JournalState::from_polar(eps, phi, gamma, alpha);
        assert!((s.eccentricity() - eps).abs() < 1e-15);
        assert!((s.attitude() - phi).abs() < 1e-15);
        assert!((s.inclination() - gamma).abs() < 1e-15);
        assert!((s.inclination_azimuth() - alpha).abs() < 1e-14);
        let ki = s.ki(&b);
        assert!((ki - b.length_m / b.clearance_m * gamma.tan()).abs() < 1e-12);
        for (theta, z) in [(0.3, -0.5), (2.0, 0.1), (5.5, 0.5)] {
            let eq7 = film_thickness(theta, z, eps, phi, ki, alpha);
            assert!((s.film(&b, theta, z) - eq7).abs() < 1e-14);
        }
    }

    #[test]
    fn min_film_is_exact_and_includes_tilted_edges() {
        let b = bearing();
        let s = JournalState::from_polar(0.6, 0.8, 1.0e-4, 2.0);
        let min = s.min_film(&b);
        // Brute force over a fine grid cannot go below the analytic minimum.
        let mut brute = f64::INFINITY;
        for i in 0..3600 {
            let theta = i as f64 * std::f64::consts::TAU / 3600.0;
            for j in 0..=20 {
                brute = brute.min(s.film(&b, theta, -0.5 + j as f64 / 20.0));
            }
        }
        assert!(min.h_min <= brute + 1e-15);
        assert!(brute - min.h_min < 1e-5, "{brute} vs {}", min.h_min);
        assert!((s.film(&b, min.theta_rad, min.z_star) - min.h_min).abs() < 1e-14);
        assert_eq!(min.z_star.abs(), 0.5);
    }

    #[test]
    fn bad_states_are_typed_errors() {
        let b = bearing();
        let s = JournalState::from_cartesian(0.8, 0.6, 0.0, 0.0);
        assert!(matches!(
            s.validate(&b),
            Err(FilmError::EccentricityTooLarge { .. })
        ));
        // ε = 0.7 but the tilted edge closes: 0.7 + ½·(L/C)·S = 0.7 + 0.55 > 1.
        let s = JournalState::from_cartesian(0.7, 0.0, 5.0e-4, 0.0);
        assert!(matches!(s.validate(&b), Err(FilmError::FilmContact { .. })));
        let s = JournalState::from_cartesian(f64::NAN, 0.0, 0.0, 0.0);
        assert!(matches!(
            s.validate(&b),
            Err(FilmError::NonFiniteState { .. })
        ));
        let s = JournalState::from_cartesian(0.3, 0.0, 0.0, 0.0).with_velocity(f64::INFINITY, 0.0);
        assert!(s.validate(&b).is_err());
        assert!(JournalState::from_cartesian(0.3, 0.2, 1e-4, 0.0)
            .validate(&b)
            .is_ok());
    }

    #[test]
    fn inclination_thins_one_edge_and_thickens_the_other() {
        let (ki, alpha) = (0.4, 0.0);
        let edge_plus = film_thickness(alpha, 0.5, 0.0, 0.0, ki, alpha);
        let edge_minus = film_thickness(alpha, -0.5, 0.0, 0.0, ki, alpha);
        assert!((edge_plus - 0.8).abs() < 1e-15);
        assert!((edge_minus - 1.2).abs() < 1e-15);
    }
}
