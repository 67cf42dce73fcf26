//! The two-node Timoshenko shaft element (paper eqs. 1–2).
//!
//! Each node carries q = [x, φx, y, φy] (eq. 2): lateral displacements x, y (m) and
//! cross-section rotations φx ≈ dx/dz, φy ≈ dy/dz (rad). With both rotations defined as
//! positive slopes, the x–z and y–z planes have *identical* 4×4 plane matrices in the
//! plane DOFs [u₁, φ₁, u₂, φ₂]; the 8×8 element matrices scatter the plane matrix to
//! element DOFs [x₁, φx₁, y₁, φy₁, x₂, φx₂, y₂, φy₂].
//!
//! Interpolation: the "interdependent" Timoshenko shape functions (Friedman & Kosmatka,
//! 1993), exact for the static, load-free element, with shear parameter
//! Φ = 12 E I / (κ G A L²). Eq. 1 of the paper: M = E I dφ/dz, Q = κ G A (du/dz − φ);
//! with these shape functions the shear strain γ = du/dz − φ is constant along the element.
//! The closed-form matrices below are checked against Gauss quadrature of the shape
//! functions in the unit tests.

use nalgebra::{Matrix4, SMatrix};

/// 8×8 element matrix in the element DOF order [x₁, φx₁, y₁, φy₁, x₂, φx₂, y₂, φy₂].
pub type Matrix8 = SMatrix<f64, 8, 8>;

/// Element DOF indices (in the 8-DOF element vector) of the x–z plane, [x₁, φx₁, x₂, φx₂].
pub const PLANE_X: [usize; 4] = [0, 1, 4, 5];
/// Element DOF indices of the y–z plane, [y₁, φy₁, y₂, φy₂].
pub const PLANE_Y: [usize; 4] = [2, 3, 6, 7];

/// Cowper's shear coefficient κ of a hollow circular section (Cowper 1966):
///
/// κ = 6 (1 + ν)(1 + m²)² / [(7 + 6ν)(1 + m²)² + (20 + 12ν) m²],  m = d_i / d_o.
///
/// For a solid section (m = 0) this is 6(1 + ν)/(7 + 6ν) ≈ 0.886 for ν = 0.3; for a thin
/// tube (m → 1) it tends to 2(1 + ν)/(4 + 3ν).
pub fn cowper_kappa(nu: f64, od: f64, id: f64) -> f64 {
    let m = if od > 0.0 { id / od } else { 0.0 };
    let m2 = m * m;
    let a = (1.0 + m2) * (1.0 + m2);
    6.0 * (1.0 + nu) * a / ((7.0 + 6.0 * nu) * a + (20.0 + 12.0 * nu) * m2)
}

/// Cross-section area A = π (d_o² − d_i²)/4 (m²).
pub fn section_area(od: f64, id: f64) -> f64 {
    std::f64::consts::PI * (od * od - id * id) / 4.0
}

/// Diametral second moment of area I = π (d_o⁴ − d_i⁴)/64 (m⁴); the polar moment is 2I.
pub fn section_inertia(od: f64, id: f64) -> f64 {
    std::f64::consts::PI * (od.powi(4) - id.powi(4)) / 64.0
}

/// One uniform Timoshenko shaft element with its section and material data.
#[derive(Debug, Clone, PartialEq)]
pub struct TimoshenkoElement {
    /// Element length L (m).
    pub length: f64,
    /// Outer diameter d_o (m).
    pub od: f64,
    /// Inner diameter d_i (m), 0 for a solid shaft.
    pub id: f64,
    /// Young's modulus E (Pa).
    pub e: f64,
    /// Shear modulus G (Pa).
    pub g: f64,
    /// Density ρ (kg/m³).
    pub rho: f64,
    /// Cross-section area A (m²).
    pub area: f64,
    /// Diametral second moment of area I (m⁴).
    pub inertia: f64,
    /// Shear coefficient κ (Cowper, from ν = E/(2G) − 1).
    pub kappa: f64,
    /// Shear parameter Φ = 12 E I / (κ G A L²).
    pub phi: f64,
}

impl TimoshenkoElement {
    /// Builds the element from its geometry and material. The caller (model validation)
    /// guarantees L > 0, d_o > d_i ≥ 0, E, G > 0, ρ ≥ 0.
    pub fn new(length: f64, od: f64, id: f64, e: f64, g: f64, rho: f64) -> Self {
        let area = section_area(od, id);
        let inertia = section_inertia(od, id);
        let nu = e / (2.0 * g) - 1.0;
        let kappa = cowper_kappa(nu, od, id);
        let phi = 12.0 * e * inertia / (kappa * g * area * length * length);
        Self {
            length,
            od,
            id,
            e,
            g,
            rho,
            area,
            inertia,
            kappa,
            phi,
        }
    }

    /// Shear stiffness κ G A (N).
    pub fn shear_rigidity(&self) -> f64 {
        self.kappa * self.g * self.area
    }

    /// Mass per unit length ρA (kg/m).
    pub fn mass_per_length(&self) -> f64 {
        self.rho * self.area
    }

    /// Total element mass ρ A L (kg).
    pub fn mass_total(&self) -> f64 {
        self.rho * self.area * self.length
    }

    /// Plane stiffness matrix (eq. 2) in [u₁, φ₁, u₂, φ₂]:
    ///
    /// K = E I / (L³ (1 + Φ)) · [[12, 6L, −12, 6L], [6L, (4 + Φ)L², −6L, (2 − Φ)L²],
    /// [−12, −6L, 12, −6L], [6L, (2 − Φ)L², −6L, (4 + Φ)L²]]  (N/m, N, N·m).
    pub fn stiffness_plane(&self) -> Matrix4<f64> {
        let l = self.length;
        let p = self.phi;
        let c = self.e * self.inertia / (l * l * l * (1.0 + p));
        let l2 = l * l;
        Matrix4::new(
            12.0,
            6.0 * l,
            -12.0,
            6.0 * l,
            6.0 * l,
            (4.0 + p) * l2,
            -6.0 * l,
            (2.0 - p) * l2,
            -12.0,
            -6.0 * l,
            12.0,
            -6.0 * l,
            6.0 * l,
            (2.0 - p) * l2,
            -6.0 * l,
            (4.0 + p) * l2,
        ) * c
    }

    /// Consistent translational mass ∫ ρA N_uᵀ N_u dz of one plane, [u₁, φ₁, u₂, φ₂] (kg).
    pub fn translational_mass_plane(&self) -> Matrix4<f64> {
        let l = self.length;
        let p = self.phi;
        let p2 = p * p;
        let c = self.rho * self.area * l / ((1.0 + p) * (1.0 + p));
        let m11 = 13.0 / 35.0 + 7.0 * p / 10.0 + p2 / 3.0;
        let m12 = (11.0 / 210.0 + 11.0 * p / 120.0 + p2 / 24.0) * l;
        let m13 = 9.0 / 70.0 + 3.0 * p / 10.0 + p2 / 6.0;
        let m14 = -(13.0 / 420.0 + 3.0 * p / 40.0 + p2 / 24.0) * l;
        let m22 = (1.0 / 105.0 + p / 60.0 + p2 / 120.0) * l * l;
        let m24 = -(1.0 / 140.0 + p / 60.0 + p2 / 120.0) * l * l;
        Matrix4::new(
            m11, m12, m13, m14, //
            m12, m22, -m14, m24, //
            m13, -m14, m11, -m12, //
            m14, m24, -m12, m22,
        ) * c
    }

    /// Consistent rotary mass ∫ ρI N_φᵀ N_φ dz of one plane, [u₁, φ₁, u₂, φ₂] (kg).
    pub fn rotary_mass_plane(&self) -> Matrix4<f64> {
        let l = self.length;
        let p = self.phi;
        let p2 = p * p;
        let c = self.rho * self.inertia / ((1.0 + p) * (1.0 + p) * l);
        let r11 = 6.0 / 5.0;
        let r12 = (1.0 / 10.0 - p / 2.0) * l;
        let r22 = (2.0 / 15.0 + p / 6.0 + p2 / 3.0) * l * l;
        let r24 = (-1.0 / 30.0 - p / 6.0 + p2 / 6.0) * l * l;
        Matrix4::new(
            r11, r12, -r11, r12, //
            r12, r22, -r12, r24, //
            -r11, -r12, r11, -r12, //
            r12, r24, -r12, r22,
        ) * c
    }

    /// 8×8 stiffness K_e (both planes).
    pub fn stiffness(&self) -> Matrix8 {
        let kp = self.stiffness_plane();
        let mut k = Matrix8::zeros();
        scatter_plane(&mut k, &kp, &PLANE_X, &PLANE_X);
        scatter_plane(&mut k, &kp, &PLANE_Y, &PLANE_Y);
        k
    }

    /// 8×8 consistent mass M_e = translational + rotary (both planes).
    pub fn mass(&self) -> Matrix8 {
        let mp = self.translational_mass_plane() + self.rotary_mass_plane();
        let mut m = Matrix8::zeros();
        scatter_plane(&mut m, &mp, &PLANE_X, &PLANE_X);
        scatter_plane(&mut m, &mp, &PLANE_Y, &PLANE_Y);
        m
    }

    /// 8×8 gyroscopic matrix G_e (the term Ω G q̇ of eq. 15), skew-symmetric:
    /// with the polar inertia per length ρ I_p = 2ρI and R = ∫ N_φᵀ N_φ dz,
    /// G[x-plane, y-plane] = +2ρI R and G[y-plane, x-plane] = −2ρI R, i.e. the φx equation
    /// contains +ρI_p Ω φ̇y and the φy equation −ρI_p Ω φ̇x (see docs/theory.md).
    pub fn gyroscopic(&self) -> Matrix8 {
        let r2 = self.rotary_mass_plane() * 2.0;
        let mut g = Matrix8::zeros();
        scatter_plane(&mut g, &r2, &PLANE_X, &PLANE_Y);
        scatter_plane(&mut g, &(-r2), &PLANE_Y, &PLANE_X);
        g
    }

    /// Consistent nodal load of a uniform distributed lateral load w (N/m) in one plane,
    /// [u₁, φ₁, u₂, φ₂] = [wL/2, wL²/12, wL/2, −wL²/12] (the same for the Timoshenko
    /// interpolation as for Euler–Bernoulli).
    pub fn uniform_load_plane(&self, w: f64) -> [f64; 4] {
        let l = self.length;
        [
            w * l / 2.0,
            w * l * l / 12.0,
            w * l / 2.0,
            -w * l * l / 12.0,
        ]
    }

    /// Shear strain γ = du/dz − φ of the element (constant along it) from its plane DOFs
    /// [u₁, φ₁, u₂, φ₂]: γ = Φ/(1 + Φ) · [(u₂ − u₁)/L − (φ₁ + φ₂)/2]. The shear force is
    /// Q = κ G A γ (eq. 1).
    pub fn shear_strain(&self, q_plane: [f64; 4]) -> f64 {
        let [u1, f1, u2, f2] = q_plane;
        self.phi / (1.0 + self.phi) * ((u2 - u1) / self.length - 0.5 * (f1 + f2))
    }

    /// Shape functions at ξ = z/L ∈ [0, 1]: (N_u, N_φ), each over [u₁, φ₁, u₂, φ₂], so that
    /// u(ξ) = N_u · q and φ(ξ) = N_φ · q.
    pub fn shape_functions(&self, xi: f64) -> ([f64; 4], [f64; 4]) {
        let l = self.length;
        let p = self.phi;
        let d = 1.0 + p;
        let x2 = xi * xi;
        let x3 = x2 * xi;
        let nu = [
            (1.0 - 3.0 * x2 + 2.0 * x3 + p * (1.0 - xi)) / d,
            l * (xi - 2.0 * x2 + x3 + 0.5 * p * (xi - x2)) / d,
            (3.0 * x2 - 2.0 * x3 + p * xi) / d,
            l * (-x2 + x3 - 0.5 * p * (xi - x2)) / d,
        ];
        let nphi = [
            6.0 * (x2 - xi) / (d * l),
            (1.0 - 4.0 * xi + 3.0 * x2 + p * (1.0 - xi)) / d,
            6.0 * (xi - x2) / (d * l),
            (-2.0 * xi + 3.0 * x2 + p * xi) / d,
        ];
        (nu, nphi)
    }

    /// Derivatives d/dz of the shape functions at ξ: (dN_u/dz, dN_φ/dz).
    pub fn shape_function_derivatives(&self, xi: f64) -> ([f64; 4], [f64; 4]) {
        let l = self.length;
        let p = self.phi;
        let d = 1.0 + p;
        let x2 = xi * xi;
        // d/dz = (1/L) d/dξ
        let dnu = [
            (-6.0 * xi + 6.0 * x2 - p) / (d * l),
            (1.0 - 4.0 * xi + 3.0 * x2 + 0.5 * p * (1.0 - 2.0 * xi)) / d,
            (6.0 * xi - 6.0 * x2 + p) / (d * l),
            (-2.0 * xi + 3.0 * x2 - 0.5 * p * (1.0 - 2.0 * xi)) / d,
        ];
        let dnphi = [
            6.0 * (2.0 * xi - 1.0) / (d * l * l),
            (-4.0 + 6.0 * xi - p) / (d * l),
            6.0 * (1.0 - 2.0 * xi) / (d * l * l),
            (-2.0 + 6.0 * xi + p) / (d * l),
        ];
        (dnu, dnphi)
    }
}

/// Adds a 4×4 plane matrix into an 8×8 element matrix at the given row/column DOFs.
fn scatter_plane(target: &mut Matrix8, plane: &Matrix4<f64>, rows: &[usize; 4], cols: &[usize; 4]) {
    for (a, &r) in rows.iter().enumerate() {
        for (b, &c) in cols.iter().enumerate() {
            target[(r, c)] += plane[(a, b)];
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn steel_element(length: f64, od: f64, id: f64) -> TimoshenkoElement {
        let e = 211e9;
        let nu = 0.3;
        TimoshenkoElement::new(length, od, id, e, e / (2.0 * (1.0 + nu)), 7810.0)
    }

    /// 5-point Gauss–Legendre on [0, 1] (exact to degree 9; the integrands here are ≤ 6).
    fn gauss5() -> [(f64, f64); 5] {
        let x = [
            0.0,
            -0.538_469_310_105_683_1,
            0.538_469_310_105_683_1,
            -0.906_179_845_938_664,
            0.906_179_845_938_664,
        ];
        let w = [
            0.568_888_888_888_888_9,
            0.478_628_670_499_366_5,
            0.478_628_670_499_366_5,
            0.236_926_885_056_189_1,
            0.236_926_885_056_189_1,
        ];
        let mut out = [(0.0, 0.0); 5];
        for i in 0..5 {
            out[i] = (0.5 * (x[i] + 1.0), 0.5 * w[i]);
        }
        out
    }

    fn rel_diff(a: &Matrix4<f64>, b: &Matrix4<f64>) -> f64 {
        (a - b).norm() / b.norm()
    }

    #[test]
    fn closed_form_matrices_match_quadrature_of_the_shape_functions() {
        // A stubby hollow element (Φ ≈ 1) makes every Φ term matter.
        let el = steel_element(0.01, 0.03, 0.012);
        assert!(el.phi > 0.5, "Φ = {}", el.phi);
        let l = el.length;
        let mut k = Matrix4::zeros();
        let mut mt = Matrix4::zeros();
        let mut mr = Matrix4::zeros();
        for (xi, w) in gauss5() {
            let (nu, nphi) = el.shape_functions(xi);
            let (dnu, dnphi) = el.shape_function_derivatives(xi);
            for a in 0..4 {
                for b in 0..4 {
                    let bend = el.e * el.inertia * dnphi[a] * dnphi[b];
                    let shear = el.shear_rigidity() * (dnu[a] - nphi[a]) * (dnu[b] - nphi[b]);
                    k[(a, b)] += w * l * (bend + shear);
                    mt[(a, b)] += w * l * el.rho * el.area * nu[a] * nu[b];
                    mr[(a, b)] += w * l * el.rho * el.inertia * nphi[a] * nphi[b];
                }
            }
        }
        assert!(rel_diff(&el.stiffness_plane(), &k) < 1e-13);
        assert!(rel_diff(&el.translational_mass_plane(), &mt) < 1e-13);
        assert!(rel_diff(&el.rotary_mass_plane(), &mr) < 1e-13);
    }

    #[test]
    fn shape_functions_interpolate_the_nodal_values() {
        let el = steel_element(0.05, 0.02, 0.0);
        let (nu0, nphi0) = el.shape_functions(0.0);
        let (nu1, nphi1) = el.shape_functions(1.0);
        assert!((nu0[0] - 1.0).abs() < 1e-15 && nu0[1].abs() < 1e-15 && nu0[2].abs() < 1e-15);
        assert!((nu1[2] - 1.0).abs() < 1e-15 && nu1[3].abs() < 1e-15 && nu1[0].abs() < 1e-15);
        assert!((nphi0[1] - 1.0).abs() < 1e-15 && nphi0[3].abs() < 1e-15);
        assert!((nphi1[3] - 1.0).abs() < 1e-15 && nphi1[1].abs() < 1e-15);
    }

    #[test]
    fn shear_strain_is_constant_along_the_element() {
        let el = steel_element(0.02, 0.03, 0.0);
        let q = [1e-4, 2e-3, -3e-4, 5e-3];
        let gamma = el.shear_strain(q);
        for xi in [0.0, 0.3, 0.7, 1.0] {
            let (_, nphi) = el.shape_functions(xi);
            let (dnu, _) = el.shape_function_derivatives(xi);
            let g: f64 = (0..4).map(|i| (dnu[i] - nphi[i]) * q[i]).sum();
            assert!((g - gamma).abs() < 1e-12 * gamma.abs().max(1e-12), "ξ={xi}");
        }
    }

    #[test]
    fn rigid_motions_cost_no_strain_energy() {
        let el = steel_element(0.05, 0.02, 0.005);
        let k = el.stiffness_plane();
        let l = el.length;
        let translation = nalgebra::Vector4::new(1.0, 0.0, 1.0, 0.0);
        let rotation = nalgebra::Vector4::new(0.0, 1.0, l, 1.0);
        assert!((k * translation).norm() < 1e-6 * k.norm());
        assert!((k * rotation).norm() < 1e-6 * k.norm());
    }

    #[test]
    fn cowper_limits() {
        assert!((cowper_kappa(0.3, 1.0, 0.0) - 6.0 * 1.3 / 8.8).abs() < 1e-15);
        let thin = cowper_kappa(0.3, 1.0, 0.999_999);
        assert!((thin - 2.0 * 1.3 / 4.9).abs() < 1e-6);
    }

    #[test]
    fn gyroscopic_matrix_is_skew_with_the_documented_sign() {
        let el = steel_element(0.05, 0.02, 0.0);
        let g = el.gyroscopic();
        assert!((g + g.transpose()).norm() < 1e-20);
        // φx row, φy column of node 1: +2ρI ∫ N_φ2 N_φ2 dz > 0.
        assert!(g[(1, 3)] > 0.0 && g[(3, 1)] < 0.0);
    }
}
