//! Steady-state unbalance response of eq. 15: amplitude and phase versus speed at chosen
//! nodes.
//!
//! An unbalance U = m·e (kg·m) at node n with angular position β (measured like θ, from +x
//! towards +y, at t = 0) spinning with the shaft at Ω exerts F_x = U Ω² cos(Ωt + β),
//! F_y = U Ω² sin(Ωt + β): complex amplitudes F_x = U Ω² e^{iβ}, F_y = −i U Ω² e^{iβ} with
//! f(t) = Re(F e^{iΩt}). The response q(t) = Re(Q e^{iΩt}) solves
//! (K − Ω² M + iΩ (C + Ω G)) Q = F with the journal K_oil, C_oil at Ω. Reported per node:
//! |X|, arg X, |Y|, arg Y (x(t) = |X| cos(Ωt + arg X)) and the orbit's semi-major axis
//! r_f + r_b, r_f = |X + iY|/2, r_b = |X − iY|/2.

use nalgebra::DVector;
use serde::Serialize;

use super::error::{invalid, DynamicsError};
use super::model::DynamicModel;
use super::sources::CoefficientSource;
use super::sweep::{check_speeds, rpm_to_rad_s};
use crate::rotor::{dof, Complex64, Dof};

/// One unbalance.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Unbalance {
    /// Node index.
    pub node: usize,
    /// Mass × radius U = m e (kg·m).
    pub mass_radius_kg_m: f64,
    /// Angular position β at t = 0 (degrees, from +x towards +y).
    pub phase_deg: f64,
}

/// The response at one node over the speeds.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct NodeResponse {
    /// Node index.
    pub node: usize,
    /// Amplitude |X| (m) per speed.
    pub x_amp_m: Vec<f64>,
    /// Phase arg X (degrees, (−180, 180]) per speed.
    pub x_phase_deg: Vec<f64>,
    /// Amplitude |Y| (m) per speed.
    pub y_amp_m: Vec<f64>,
    /// Phase arg Y (degrees) per speed.
    pub y_phase_deg: Vec<f64>,
    /// Orbit semi-major axis r_f + r_b (m) per speed.
    pub major_m: Vec<f64>,
    /// Forward circular component r_f (m) per speed.
    pub forward_m: Vec<f64>,
    /// Backward circular component r_b (m) per speed.
    pub backward_m: Vec<f64>,
}

/// An unbalance response.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct UnbalanceResponse {
    /// Speeds, rpm.
    pub speeds_rpm: Vec<f64>,
    /// The unbalances.
    pub unbalances: Vec<Unbalance>,
    /// One entry per requested node.
    pub nodes: Vec<NodeResponse>,
    /// Some lookup was clamped to the database axes.
    pub any_clamped: bool,
    /// Some lookup used an unconverged (filled) entry.
    pub any_unconverged: bool,
}

/// The unbalance response of `model` at `speeds_rpm` (increasing) for `unbalances`, at
/// `nodes`, with journal coefficients from `source`.
pub fn unbalance_response(
    model: &DynamicModel,
    source: &mut dyn CoefficientSource,
    speeds_rpm: &[f64],
    unbalances: &[Unbalance],
    nodes: &[usize],
) -> Result<UnbalanceResponse, DynamicsError> {
    check_speeds(speeds_rpm)?;
    if unbalances.is_empty() {
        return Err(invalid("unbalances", "none given"));
    }
    let nn = model.n_nodes();
    for u in unbalances {
        if u.node >= nn || !u.mass_radius_kg_m.is_finite() || !u.phase_deg.is_finite() {
            return Err(invalid(
                "unbalance",
                format!("node {} (mesh 0..{nn}), U and β must be finite", u.node),
            ));
        }
    }
    if let Some(&bad) = nodes.iter().find(|&&n| n >= nn) {
        return Err(invalid("node", format!("{bad} beyond the mesh (0..{nn})")));
    }
    let mut out: Vec<NodeResponse> = nodes
        .iter()
        .map(|&node| NodeResponse {
            node,
            x_amp_m: Vec::new(),
            x_phase_deg: Vec::new(),
            y_amp_m: Vec::new(),
            y_phase_deg: Vec::new(),
            major_m: Vec::new(),
            forward_m: Vec::new(),
            backward_m: Vec::new(),
        })
        .collect();
    let (mut any_clamped, mut any_unconverged) = (false, false);
    let n_full = 4 * nn;
    let i = Complex64::new(0.0, 1.0);
    for &s in speeds_rpm {
        let w = rpm_to_rad_s(s);
        let coef = source.at(s)?;
        any_clamped |= coef.clamped;
        any_unconverged |= coef.unconverged;
        let mut f = DVector::from_element(n_full, Complex64::new(0.0, 0.0));
        for u in unbalances {
            let a = Complex64::from_polar(u.mass_radius_kg_m * w * w, u.phase_deg.to_radians());
            f[dof(u.node, Dof::X)] += a;
            f[dof(u.node, Dof::Y)] += -i * a;
        }
        let r = model.harmonic_response(w, &coef.supports, &model.project_load(&f)?)?;
        let xy = model.node_xy(&r);
        for o in out.iter_mut() {
            let (x, y) = xy[o.node];
            let rf = (x + i * y).norm() / 2.0;
            let rb = (x - i * y).norm() / 2.0;
            o.x_amp_m.push(x.norm());
            o.x_phase_deg.push(x.arg().to_degrees());
            o.y_amp_m.push(y.norm());
            o.y_phase_deg.push(y.arg().to_degrees());
            o.major_m.push(rf + rb);
            o.forward_m.push(rf);
            o.backward_m.push(rb);
        }
    }
    Ok(UnbalanceResponse {
        speeds_rpm: speeds_rpm.to_vec(),
        unbalances: unbalances.to_vec(),
        nodes: out,
        any_clamped,
        any_unconverged,
    })
}
