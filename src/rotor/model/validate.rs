//! The physical rules of a model (docs/model-format.md), each checked in one place. Keys are
//! those of the TOML form (`shaft.elements[i]` for segments); the file reader adds the line.

use super::super::error::ModelError;
use super::{
    Disk, JournalBearing, LinearSupport, Material, RotorModel, ShaftSegment, StructuralDamping,
    SupportKind, MAX_SUBDIVISION,
};

impl RotorModel {
    /// Checks every physical rule of the format (see docs/model-format.md). Keys in the
    /// error are those of the TOML form (`shaft.elements[i]` for segments).
    pub fn validate(&self) -> Result<(), ModelError> {
        crate::rotor::limits::check_model_limits(self)?;
        if self.materials.is_empty() {
            return Err(ModelError::new(
                "materials",
                "at least one material is required",
            ));
        }
        self.materials.iter().try_for_each(validate_material)?;
        if self.segments.is_empty() {
            return Err(ModelError::new(
                "shaft",
                "the shaft needs at least one element",
            ));
        }
        for (i, s) in self.segments.iter().enumerate() {
            validate_segment(i, s, self.materials.len())?;
        }
        let n_nodes = self.n_nodes();
        for (i, d) in self.disks.iter().enumerate() {
            check_node(&format!("disks[{i}].node"), d.node, n_nodes)?;
            validate_disk(i, d)?;
        }
        for (i, s) in self.supports.iter().enumerate() {
            check_node(&format!("supports[{i}].node"), s.node, n_nodes)?;
            match &s.kind {
                SupportKind::Linear(l) => validate_linear(i, l)?,
                SupportKind::Tabulated(t) => t.validate(|k| format!("supports[{i}].{k}"))?,
                SupportKind::Pinned => {}
                SupportKind::Journal(j) => validate_journal(i, j)?,
            }
        }
        check_node("end_load.node", self.end_load.node, n_nodes)?;
        finite("end_load.direction_deg", self.end_load.direction_deg)?;
        finite("end_load.magnitude", self.end_load.magnitude)?;
        match self.damping {
            StructuralDamping::None => {}
            StructuralDamping::Rayleigh { alpha_m, beta_k } => {
                non_negative("damping.alpha_m", alpha_m)?;
                non_negative("damping.beta_k", beta_k)?;
            }
            StructuralDamping::LossFactor { eta, reference_hz } => {
                non_negative("damping.loss_factor", eta)?;
                positive("damping.reference_hz", reference_hz)?;
            }
        }
        Ok(())
    }
}

fn validate_material(m: &Material) -> Result<(), ModelError> {
    let key = |k: &str| format!("materials.{}.{k}", m.name);
    positive(&key("E"), m.e)?;
    positive(&key("G"), m.g)?;
    let nu = m.nu();
    if !(nu > -1.0 && nu < 0.5) {
        return Err(ModelError::new(
            key("nu"),
            format!("Poisson's ratio ν = E/(2G) − 1 = {nu} must lie in (−1, 0.5)"),
        ));
    }
    non_negative(&key("rho"), m.rho)
}

fn validate_segment(i: usize, s: &ShaftSegment, n_materials: usize) -> Result<(), ModelError> {
    let key = |k: &str| format!("shaft.elements[{i}].{k}");
    positive(&key("length"), s.length)?;
    positive(&key("od"), s.od)?;
    non_negative(&key("id"), s.id)?;
    if s.id >= s.od {
        return Err(ModelError::new(
            key("id"),
            format!(
                "inner diameter {} m must be smaller than od = {} m",
                s.id, s.od
            ),
        ));
    }
    subdivision(&key("n"), s.n as i64)?;
    if s.material >= n_materials {
        return Err(ModelError::new(key("material"), "no such material"));
    }
    Ok(())
}

fn validate_disk(i: usize, d: &Disk) -> Result<(), ModelError> {
    let key = |k: &str| format!("disks[{i}].{k}");
    non_negative(&key("mass"), d.mass)?;
    non_negative(&key("polar_inertia"), d.polar_inertia)?;
    non_negative(&key("diametral_inertia"), d.diametral_inertia)?;
    if d.polar_inertia > 2.0 * d.diametral_inertia * (1.0 + 1e-9) {
        return Err(ModelError::new(
            key("polar_inertia"),
            format!(
                "a rigid body has I_p ≤ 2 I_d (perpendicular-axis theorem); got I_p = {} > 2 × {}",
                d.polar_inertia, d.diametral_inertia
            ),
        ));
    }
    Ok(())
}

fn validate_linear(i: usize, l: &LinearSupport) -> Result<(), ModelError> {
    let key = |k: &str| format!("supports[{i}].{k}");
    let names = [["kxx", "kxy"], ["kyx", "kyy"]];
    let cnames = [["cxx", "cxy"], ["cyx", "cyy"]];
    for a in 0..2 {
        for b in 0..2 {
            finite(&key(names[a][b]), l.k[a][b])?;
            finite(&key(cnames[a][b]), l.c[a][b])?;
        }
        non_negative(&key(names[a][a]), l.k[a][a])?;
        non_negative(&key(cnames[a][a]), l.c[a][a])?;
    }
    Ok(())
}

fn validate_journal(i: usize, j: &JournalBearing) -> Result<(), ModelError> {
    let key = |k: &str| format!("supports[{i}].{k}");
    positive(&key("diameter"), j.diameter)?;
    positive(&key("length"), j.length)?;
    positive(&key("clearance"), j.clearance)?;
    positive(&key("viscosity"), j.viscosity)?;
    if j.clearance >= 0.5 * j.diameter {
        return Err(ModelError::new(
            key("clearance"),
            format!(
                "radial clearance {} m must be smaller than the journal radius {} m",
                j.clearance,
                0.5 * j.diameter
            ),
        ));
    }
    // The file gives groove angles in degrees: the messages do too.
    let mut total = 0.0;
    for (g, gr) in j.grooves.iter().enumerate() {
        let gk = format!("supports[{i}].grooves[{g}]");
        finite(&gk, gr.centre_rad.to_degrees())?;
        let width_deg = gr.width_rad.to_degrees();
        if !(width_deg > 0.0 && width_deg < 360.0) {
            return Err(ModelError::new(
                gk,
                format!("groove width must lie in (0, 360) degrees, got {width_deg}"),
            ));
        }
        total += width_deg;
    }
    if total >= 360.0 {
        return Err(ModelError::new(
            key("grooves"),
            format!("the grooves cover {total}° of the 360° circumference"),
        ));
    }
    Ok(())
}

/// A node index below `n_nodes`.
pub(super) fn check_node(key: &str, node: usize, n_nodes: usize) -> Result<(), ModelError> {
    if node >= n_nodes {
        Err(ModelError::new(
            key,
            format!(
                "node {node} does not exist (the shaft has nodes 0..={})",
                n_nodes - 1
            ),
        ))
    } else {
        Ok(())
    }
}

/// A shaft entry's subdivision: 1..=[`MAX_SUBDIVISION`].
pub(super) fn subdivision(key: &str, n: i64) -> Result<usize, ModelError> {
    if n < 1 || n as usize > MAX_SUBDIVISION {
        Err(ModelError::new(
            key,
            format!("subdivision must be 1..={MAX_SUBDIVISION}, got {n}"),
        ))
    } else {
        Ok(n as usize)
    }
}

pub(super) fn finite(key: &str, v: f64) -> Result<(), ModelError> {
    if v.is_finite() {
        Ok(())
    } else {
        Err(ModelError::new(
            key,
            format!("must be a finite number, got {v}"),
        ))
    }
}

pub(super) fn positive(key: &str, v: f64) -> Result<(), ModelError> {
    if v.is_finite() && v > 0.0 {
        Ok(())
    } else {
        Err(ModelError::new(key, format!("must be positive, got {v}")))
    }
}

pub(super) fn non_negative(key: &str, v: f64) -> Result<(), ModelError> {
    if v.is_finite() && v >= 0.0 {
        Ok(())
    } else {
        Err(ModelError::new(key, format!("must be ≥ 0, got {v}")))
    }
}
