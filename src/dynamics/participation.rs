//! Support participation of a mode (docs/theory.md, "Support participation"): diagnostic
//! projections of a mass-normalised mode onto the bearing locations (paper §2.5 end, Fig. 15).
//! The eigenvalue problem itself always uses the complete non-symmetric K_oil, C_oil.
//!
//! With φ mass-normalised (φᴴ M φ = 1) and φ_i = [x_i, y_i] the mode at journal i:
//!
//! * generalised bearing-stiffness participation
//!   P_K = Σ_i Re(φ_iᴴ K_i φ_i) / Re(φᴴ K φ), K = K_s + K_b + Σ_i K_i — the share of the
//!   mode's generalised stiffness (twice its peak strain energy) carried by the oil films.
//!   Re keeps the symmetric part of K_i, the part that stores energy; the skew
//!   cross-coupling is circulatory and stores none. (Not divided by |λ|²: with gyroscopics
//!   φᴴ K φ = ω² + ω φᴴ(−iΩG)φ differs from ω², so that ratio would not be a share.)
//! * bearing-location displacement participation
//!   P_d = Σ_i (m_x,i |x_i|² + m_y,i |y_i|²) — the share of the unit modal mass
//!   (kinetic-energy norm) at the journal nodes, m_x,i, m_y,i being the diagonal entries of the
//!   consistent mass matrix at journal i's x and y DOFs.
//!
//! Both are fractions (× 100 for %), reported per bearing and summed.

use nalgebra::DVector;
use serde::Serialize;

use super::error::DynamicsError;
use super::model::DynamicModel;
use crate::rotor::{Complex64, SupportCoefficients};

/// Participation of the supports in one mode (fractions, not %).
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Participation {
    /// Generalised bearing-stiffness participation P_K, summed over the journals.
    pub stiffness: f64,
    /// P_K of each journal (support order).
    pub stiffness_per_bearing: Vec<f64>,
    /// Bearing-location displacement participation P_d, summed over the journals.
    pub displacement: f64,
    /// P_d of each journal.
    pub displacement_per_bearing: Vec<f64>,
}

/// The participation of mode `shape` (model coordinates; normalised here to φᴴ M φ = 1) in
/// the journal supports `supports` (the coefficients the mode was computed with).
pub fn participation(
    model: &DynamicModel,
    shape: &DVector<Complex64>,
    supports: &[SupportCoefficients],
) -> Result<Participation, DynamicsError> {
    let m = model.mass();
    let mc = m * shape.map(|z| z.re);
    let ms = m * shape.map(|z| z.im);
    let mm: f64 = shape
        .iter()
        .enumerate()
        .map(|(i, z)| z.re * mc[i] + z.im * ms[i])
        .sum();
    let (k, _) = model.system(0.0, supports)?;
    let kc = &k * shape.map(|z| z.re);
    let ks = &k * shape.map(|z| z.im);
    // Re(φᴴ K φ) = Re φᵀ K Re φ + Im φᵀ K Im φ.
    let kk: f64 = shape
        .iter()
        .enumerate()
        .map(|(i, z)| z.re * kc[i] + z.im * ks[i])
        .sum();
    if !(mm > 0.0 && kk > 0.0) {
        return Err(super::error::invalid(
            "mode",
            "zero shape or generalised stiffness",
        ));
    }
    let mut kp = Vec::with_capacity(supports.len());
    let mut dp = Vec::with_capacity(supports.len());
    for s in supports {
        let (ix, iy) = model.retained_xy(s.node)?;
        let v = [shape[ix], shape[iy]];
        let mut e = Complex64::new(0.0, 0.0);
        for a in 0..2 {
            for b in 0..2 {
                e += v[a].conj() * s.k[(a, b)] * v[b];
            }
        }
        kp.push(e.re / kk);
        let (mx, my) = model
            .node_mass(s.node)
            .ok_or(DynamicsError::NotRetained { node: s.node })?;
        dp.push((mx * v[0].norm_sqr() + my * v[1].norm_sqr()) / mm);
    }
    Ok(Participation {
        stiffness: kp.iter().sum(),
        stiffness_per_bearing: kp,
        displacement: dp.iter().sum(),
        displacement_per_bearing: dp,
    })
}
