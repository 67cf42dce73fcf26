//! Oil-film geometry of an eccentric, inclined journal (paper eqs. 7–8).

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

    #[test]
    fn inclination_thins_one_edge_and_thickens_the_other() {
        let (ki, alpha) = (0.4, 0.0);
        let edge_plus = film_thickness(alpha, 0.5, 0.0, 0.0, ki, alpha);
        let edge_minus = film_thickness(alpha, -0.5, 0.0, 0.0, ki, alpha);
        assert!((edge_plus - 0.8).abs() < 1e-15);
        assert!((edge_minus - 1.2).abs() < 1e-15);
    }
}
