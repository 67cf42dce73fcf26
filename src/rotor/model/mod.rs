//! The rotor model: materials, shaft, rigid disks, supports, end load, gravity and
//! structural damping, with its TOML file format (docs/model-format.md).
//!
//! [`RotorModel::from_toml_str`] parses and validates a file; every error names the key
//! (dotted path, 0-based array indices) and its line. Unknown keys, missing fields and
//! unphysical values are all errors. Models built in code are checked by
//! [`RotorModel::validate`] (same rules, without line numbers).
//!
//! The file is read in three steps, one module each: `schema` — the serde structures of
//! the TOML form with their spans, and the location of errors; `convert` — the model from
//! those structures (names, defaults, `node`/`z` resolution, disk masses and inertias);
//! `mesh` — the shaft segments from `shaft.elements` or `shaft.stations` and their nodes.
//! [`RotorModel::validate`] (module `validate`) then checks every physical rule once.
//!
//! A journal's cavitation model and grooves are the film's own types
//! ([`crate::film::Cavitation`], [`crate::film::Groove`], angles in radians).

mod convert;
mod mesh;
mod schema;
mod validate;

pub use crate::film::{Cavitation, Groove};

use std::collections::HashMap;

use super::element::TimoshenkoElement;
use super::error::ModelError;
use super::support_table::TabulatedSupport;
use schema::{serde_error, Ctx, RawModel};

/// The default rig, rigs/three-disk-four-support.toml (see docs/rig.md), embedded so that
/// the wasm build needs no file system.
pub const DEFAULT_RIG_TOML: &str = include_str!("../../../rigs/three-disk-four-support.toml");

/// Tolerance (m) within which a `z = …` position must match a shaft node.
pub const NODE_Z_TOLERANCE: f64 = 1e-6;

/// Gravitational acceleration g (m/s²), acting along +y (y points down).
pub const GRAVITY: f64 = 9.81;

/// An isotropic, linear-elastic material.
#[derive(Debug, Clone, PartialEq)]
pub struct Material {
    /// Name (the key under `[materials]`).
    pub name: String,
    /// Young's modulus E (Pa).
    pub e: f64,
    /// Shear modulus G (Pa).
    pub g: f64,
    /// Density ρ (kg/m³).
    pub rho: f64,
}

impl Material {
    /// Poisson's ratio ν = E/(2G) − 1.
    pub fn nu(&self) -> f64 {
        self.e / (2.0 * self.g) - 1.0
    }
}

/// A uniform shaft segment, meshed into `n` equal Timoshenko elements.
#[derive(Debug, Clone, PartialEq)]
pub struct ShaftSegment {
    /// Segment length (m).
    pub length: f64,
    /// Outer diameter (m).
    pub od: f64,
    /// Inner diameter (m), 0 for solid.
    pub id: f64,
    /// Index into [`RotorModel::materials`].
    pub material: usize,
    /// Number of equal elements (≥ 1).
    pub n: usize,
}

/// A rigid disk attached to a shaft node.
#[derive(Debug, Clone, PartialEq)]
pub struct Disk {
    /// Name (for reports).
    pub name: String,
    /// Node index (0-based).
    pub node: usize,
    /// Mass m (kg).
    pub mass: f64,
    /// Polar moment of inertia I_p about the shaft axis (kg·m²).
    pub polar_inertia: f64,
    /// Diametral moment of inertia I_d about a diameter through the disk centre (kg·m²).
    pub diametral_inertia: f64,
}

/// A linear support: force on the shaft F = −K [x, y]ᵀ − C [ẋ, ẏ]ᵀ at its node.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct LinearSupport {
    /// Stiffness [[kxx, kxy], [kyx, kyy]] (N/m); kij = −∂F_i/∂x_j as eq. 16.
    pub k: [[f64; 2]; 2],
    /// Damping [[cxx, cxy], [cyx, cyy]] (N·s/m); cij = −∂F_i/∂ẋ_j as eq. 16.
    pub c: [[f64; 2]; 2],
}

/// A plain cylindrical hydrodynamic journal bearing (solved by `film`, eqs. 7–11).
#[derive(Debug, Clone, PartialEq)]
pub struct JournalBearing {
    /// Journal diameter D (m).
    pub diameter: f64,
    /// Bearing length L_b (m).
    pub length: f64,
    /// Radial clearance C (m).
    pub clearance: f64,
    /// Dynamic viscosity μ (Pa·s).
    pub viscosity: f64,
    /// Cavitation model (`cavitation = "half-sommerfeld" | "reynolds"`).
    pub cavitation: Cavitation,
    /// Supply grooves (may be empty); the file gives `[centre_deg, width_deg]`, the model
    /// holds radians, centre normalised to [0, 2π).
    pub grooves: Vec<Groove>,
}

/// What a support is.
#[derive(Debug, Clone, PartialEq)]
pub enum SupportKind {
    /// Given stiffness and damping.
    Linear(LinearSupport),
    /// Stiffness and damping as tables over spin speed, interpolated linearly
    /// ([`TabulatedSupport`]).
    Tabulated(TabulatedSupport),
    /// A rigid (pinned) support: x = y = 0 at the node, rotations free. The analyses
    /// eliminate the two DOFs exactly (no penalty spring).
    Pinned,
    /// A hydrodynamic journal bearing; its coefficients come from the film solve at the
    /// coupled equilibrium.
    Journal(JournalBearing),
}

/// A support at a shaft node.
#[derive(Debug, Clone, PartialEq)]
pub struct Support {
    /// Name, e.g. "J1".
    pub name: String,
    /// Node index (0-based).
    pub node: usize,
    /// Linear spring/damper or journal bearing.
    pub kind: SupportKind,
}

/// The end load F of the paper: a force of given direction at one node.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct EndLoad {
    /// Node index (0-based); by default the rightmost node.
    pub node: usize,
    /// Direction angle (degrees) from +x towards +y; 90° (the default) is +y (down).
    pub direction_deg: f64,
    /// Magnitude F (N) used by default; analyses may override it.
    pub magnitude: f64,
}

impl EndLoad {
    /// Unit direction (cos a, sin a) in the x–y plane.
    pub fn direction(&self) -> (f64, f64) {
        let a = self.direction_deg.to_radians();
        (a.cos(), a.sin())
    }
}

/// Structural (shaft) damping C_s of eq. 15.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum StructuralDamping {
    /// No structural damping.
    None,
    /// Rayleigh damping C_s = α_M M + β_K K_s.
    Rayleigh {
        /// α_M (1/s).
        alpha_m: f64,
        /// β_K (s).
        beta_k: f64,
    },
    /// Loss factor η, as the viscous equivalent at a reference frequency:
    /// C_s = η/(2π f_ref) K_s (a mode at f_ref gets ζ = η/2).
    LossFactor {
        /// Loss factor η (–).
        eta: f64,
        /// Reference frequency f_ref (Hz).
        reference_hz: f64,
    },
}

/// A complete rotor model (validated when parsed).
#[derive(Debug, Clone, PartialEq)]
pub struct RotorModel {
    /// Short name.
    pub name: String,
    /// Free text.
    pub description: String,
    /// Materials (referenced by index).
    pub materials: Vec<Material>,
    /// Shaft segments from the left end (z = 0) to the right.
    pub segments: Vec<ShaftSegment>,
    /// Rigid disks.
    pub disks: Vec<Disk>,
    /// Supports (linear or journal).
    pub supports: Vec<Support>,
    /// End load.
    pub end_load: EndLoad,
    /// Whether gravity (g = 9.81 m/s² along +y) acts.
    pub gravity: bool,
    /// Structural damping.
    pub damping: StructuralDamping,
}

impl RotorModel {
    /// Parses and validates a model from TOML (format: docs/model-format.md).
    pub fn from_toml_str(src: &str) -> Result<Self, ModelError> {
        let raw: RawModel = toml::from_str(src).map_err(|e| serde_error(src, &e))?;
        let mut ctx = Ctx {
            src,
            spans: HashMap::new(),
        };
        let model = convert::convert(raw, &mut ctx)?;
        model.validate().map_err(|e| ctx.locate(e))?;
        Ok(model)
    }

    /// The default three-disk, four-support rig (rigs/three-disk-four-support.toml).
    pub fn default_rig() -> Self {
        // The embedded file is part of the build and parsed by a unit test.
        Self::from_toml_str(DEFAULT_RIG_TOML).expect("the embedded default rig is valid")
    }

    /// Number of shaft nodes.
    pub fn n_nodes(&self) -> usize {
        1 + self.segments.iter().map(|s| s.n).sum::<usize>()
    }

    /// Node z-coordinates (m), from 0 at the left end.
    pub fn node_z(&self) -> Vec<f64> {
        let mut z = Vec::with_capacity(self.n_nodes());
        let mut z0 = 0.0;
        z.push(0.0);
        for s in &self.segments {
            for k in 1..=s.n {
                z.push(z0 + s.length * k as f64 / s.n as f64);
            }
            z0 += s.length;
        }
        z
    }

    /// Total shaft length (m).
    pub fn shaft_length(&self) -> f64 {
        self.segments.iter().map(|s| s.length).sum()
    }

    /// The shaft elements from left to right (element e joins nodes e and e + 1).
    pub fn elements(&self) -> Vec<TimoshenkoElement> {
        let mut out = Vec::with_capacity(self.n_nodes() - 1);
        for s in &self.segments {
            let m = &self.materials[s.material];
            for _ in 0..s.n {
                out.push(TimoshenkoElement::new(
                    s.length / s.n as f64,
                    s.od,
                    s.id,
                    m.e,
                    m.g,
                    m.rho,
                ));
            }
        }
        out
    }

    /// Index of the node at z (within [`NODE_Z_TOLERANCE`]), if any.
    pub fn node_at(&self, z: f64) -> Option<usize> {
        nearest_node(&self.node_z(), z).and_then(|(i, d)| (d <= NODE_Z_TOLERANCE).then_some(i))
    }

    /// Total mass: shaft plus disks (kg).
    pub fn total_mass(&self) -> f64 {
        let shaft: f64 = self.elements().iter().map(|e| e.mass_total()).sum();
        shaft + self.disks.iter().map(|d| d.mass).sum::<f64>()
    }

    /// The journal-bearing supports, in file order: (support index, support, bearing).
    pub fn journals(&self) -> Vec<(usize, &Support, &JournalBearing)> {
        self.supports
            .iter()
            .enumerate()
            .filter_map(|(i, s)| match &s.kind {
                SupportKind::Journal(j) => Some((i, s, j)),
                _ => None,
            })
            .collect()
    }
}

/// Largest allowed subdivision of one shaft entry.
pub const MAX_SUBDIVISION: usize = 10_000;

/// The node nearest to z and its distance (m).
fn nearest_node(node_z: &[f64], z: f64) -> Option<(usize, f64)> {
    node_z
        .iter()
        .enumerate()
        .map(|(i, &zi)| (i, (zi - z).abs()))
        .min_by(|a, b| a.1.total_cmp(&b.1))
}

#[cfg(test)]
mod tests {
    use super::schema::{line_col, table_path_at};
    use super::*;

    const SMALL: &str = r#"
name = "two-bearing test"

[materials.steel]
E = 211e9
nu = 0.3
rho = 7810

[[shaft.elements]]
length = 0.5
od = 0.02
material = "steel"
n = 5

[[disks]]
z = 0.2
mass = 1.0
polar_inertia = 1e-3
diametral_inertia = 6e-4

[[supports]]
node = 0
type = "linear"
kxx = 1e6
kyy = 1e6

[[supports]]
z = 0.5
type = "journal"
diameter = 0.02
length = 0.01
clearance = 50e-6
viscosity = 0.0035
grooves = [[90.0, 20.0]]
"#;

    #[test]
    fn parses_a_small_model() {
        let m = RotorModel::from_toml_str(SMALL).unwrap();
        assert_eq!(m.n_nodes(), 6);
        assert_eq!(m.disks[0].node, 2);
        assert_eq!(m.supports[1].node, 5);
        assert_eq!(m.supports[1].name, "J1");
        assert_eq!(m.end_load.node, 5);
        assert!(m.gravity);
        assert!((m.materials[0].nu() - 0.3).abs() < 1e-12);
        match &m.supports[1].kind {
            SupportKind::Journal(j) => {
                assert_eq!(j.cavitation, Cavitation::HalfSommerfeld);
                assert_eq!(j.grooves.len(), 1);
            }
            _ => panic!("expected a journal"),
        }
    }

    #[test]
    fn default_rig_parses() {
        let m = RotorModel::default_rig();
        assert_eq!(m.disks.len(), 3);
        assert_eq!(m.journals().len(), 4);
    }

    #[test]
    fn disk_from_geometry_and_damping_variants() {
        let src = SMALL.replace(
            "mass = 1.0\npolar_inertia = 1e-3\ndiametral_inertia = 6e-4\n",
            "od = 0.1\nid = 0.02\nwidth = 0.02\nmaterial = \"steel\"\n",
        ) + "[damping]\nloss_factor = 0.002\nreference_hz = 50.0\n";
        let m = RotorModel::from_toml_str(&src).unwrap();
        let d = &m.disks[0];
        let mass = 7810.0 * std::f64::consts::PI * (0.01 - 0.0004) * 0.02 / 4.0;
        assert!((d.mass - mass).abs() < 1e-12 * mass);
        assert!((d.polar_inertia - mass * 0.0104 / 8.0).abs() < 1e-12 * d.polar_inertia);
        assert!(
            (d.diametral_inertia - mass * (0.0104 / 16.0 + 0.0004 / 12.0)).abs()
                < 1e-12 * d.diametral_inertia
        );
        assert_eq!(
            m.damping,
            StructuralDamping::LossFactor {
                eta: 0.002,
                reference_hz: 50.0
            }
        );
        let both = SMALL.to_string() + "[damping]\nbeta_k = 1e-5\nloss_factor = 0.002\n";
        let e = RotorModel::from_toml_str(&both).unwrap_err();
        assert_eq!(e.key, "damping.loss_factor");
    }

    #[test]
    fn stations_become_segments() {
        let src = r#"
[materials.steel]
E = 211e9
G = 81e9
rho = 7810
[[shaft.stations]]
z = 0.0
od = 0.02
material = "steel"
n = 2
[[shaft.stations]]
z = 0.1
od = 0.01
id = 0.004
material = "steel"
[[shaft.stations]]
z = 0.3
"#;
        let m = RotorModel::from_toml_str(src).unwrap();
        assert_eq!(m.segments.len(), 2);
        assert!((m.segments[1].length - 0.2).abs() < 1e-15);
        assert_eq!(m.node_z().len(), 4);
        assert!((m.materials[0].g - 81e9).abs() < 1.0);
        let bad = src.replace("z = 0.3", "z = 0.3\nod = 0.01");
        let e = RotorModel::from_toml_str(&bad).unwrap_err();
        assert_eq!(e.key, "shaft.stations[2].od");
        let bad = src.replace("z = 0.3", "z = 0.05");
        let e = RotorModel::from_toml_str(&bad).unwrap_err();
        assert_eq!(e.key, "shaft.stations[2].z");
        let bad = src.replace("id = 0.004", "id = 0.02");
        let e = RotorModel::from_toml_str(&bad).unwrap_err();
        assert_eq!((e.key.as_str(), e.line), ("shaft.stations[1].id", Some(14)));
    }

    #[test]
    fn table_path_counts_arrays_of_tables() {
        let src = "[a]\nx=1\n[[b]]\ny=1\n[[b]]\nz=2\n";
        assert_eq!(table_path_at(src, src.find("z=").unwrap()), "b[1]");
        assert_eq!(table_path_at(src, src.find("x=").unwrap()), "a");
        assert_eq!(line_col(src, src.find("z=").unwrap()), (6, 1));
    }
}
