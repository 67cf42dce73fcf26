//! Rigid disks: lumped mass, diametral and polar inertia at a node, with their gyroscopic
//! coupling (the disk part of M and G in eq. 15).

use nalgebra::Matrix4;

/// Mass m (kg), polar inertia I_p and diametral inertia I_d (kg·m²) of a uniform annular
/// disk of outer diameter `od`, inner diameter `id`, axial width `width` (m), density ρ:
/// m = ρ π (d_o² − d_i²) w / 4, I_p = m (d_o² + d_i²)/8, I_d = m [(d_o² + d_i²)/16 + w²/12].
pub fn annulus_inertia(rho: f64, od: f64, id: f64, width: f64) -> (f64, f64, f64) {
    let m = rho * std::f64::consts::PI * (od * od - id * id) * width / 4.0;
    let (ip, idia) = annulus_inertia_of_mass(m, od, id, width);
    (m, ip, idia)
}

/// Polar and diametral inertia (kg·m²) of a uniform annulus of given mass m (kg):
/// I_p = m (d_o² + d_i²)/8, I_d = m [(d_o² + d_i²)/16 + w²/12].
pub fn annulus_inertia_of_mass(m: f64, od: f64, id: f64, width: f64) -> (f64, f64) {
    let s = od * od + id * id;
    (m * s / 8.0, m * (s / 16.0 + width * width / 12.0))
}

/// 4×4 node block of a rigid disk's mass matrix in [x, φx, y, φy]: diag(m, I_d, m, I_d).
pub fn disk_mass(mass: f64, diametral_inertia: f64) -> Matrix4<f64> {
    Matrix4::from_diagonal(&nalgebra::Vector4::new(
        mass,
        diametral_inertia,
        mass,
        diametral_inertia,
    ))
}

/// 4×4 node block of a rigid disk's gyroscopic matrix in [x, φx, y, φy] (multiplied by Ω
/// in eq. 15): G[φx, φy] = +I_p, G[φy, φx] = −I_p. For spin Ω about +z this gives
/// I_d φ̈x + I_p Ω φ̇y = M_φx and I_d φ̈y − I_p Ω φ̇x = M_φy (docs/theory.md).
pub fn disk_gyroscopic(polar_inertia: f64) -> Matrix4<f64> {
    let mut g = Matrix4::zeros();
    g[(1, 3)] = polar_inertia;
    g[(3, 1)] = -polar_inertia;
    g
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn thin_solid_disk_inertia() {
        // Thin solid disk: I_p = m r²/2, I_d = m r²/4.
        let (m, ip, id) = annulus_inertia(7800.0, 0.2, 0.0, 1e-9);
        let r2 = 0.01;
        assert!((ip - m * r2 / 2.0).abs() < 1e-12 * ip);
        assert!((id - m * r2 / 4.0).abs() < 1e-9 * id);
    }
}
