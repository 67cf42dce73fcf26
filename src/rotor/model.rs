//! The rotor model: materials, shaft, rigid disks, supports, end load, gravity and
//! structural damping, with its TOML file format (docs/model-format.md).
//!
//! [`RotorModel::from_toml_str`] parses and validates a file; every error names the key
//! (dotted path, 0-based array indices) and its line. Unknown keys, missing fields and
//! unphysical values are all errors. Models built in code are checked by
//! [`RotorModel::validate`] (same rules, without line numbers).

use std::collections::{BTreeMap, HashMap};
use std::ops::Range;

use serde::Deserialize;
use toml::Spanned;

use super::disk::annulus_inertia_of_mass;
use super::element::TimoshenkoElement;
use super::error::ModelError;
use super::support_table::TabulatedSupport;

/// The default rig, rigs/three-disk-four-support.toml (see docs/rig.md), embedded so that
/// the wasm build needs no file system.
pub const DEFAULT_RIG_TOML: &str = include_str!("../../rigs/three-disk-four-support.toml");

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

/// Cavitation treatment of a journal bearing's film (solved in `film`).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Cavitation {
    /// Negative pressures set to zero after the solve (the paper's choice).
    HalfSommerfeld,
    /// Reynolds (Swift–Stieber) condition: p ≥ 0 with ∂p/∂θ = 0 at film rupture.
    Reynolds,
}

/// An axial oil-supply groove: a circumferential band where the film pressure is ambient.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Groove {
    /// Centre angle (degrees, θ from +x towards +y), normalised to [0, 360).
    pub centre_deg: f64,
    /// Angular width (degrees), 0 < width < 360.
    pub width_deg: f64,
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
    /// Cavitation model.
    pub cavitation: Cavitation,
    /// Supply grooves (may be empty).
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
        let model = convert(raw, &mut ctx)?;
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

    /// Checks every physical rule of the format (see docs/model-format.md). Keys in the
    /// error are those of the TOML form (`shaft.elements[i]` for segments).
    pub fn validate(&self) -> Result<(), ModelError> {
        if self.materials.is_empty() {
            return Err(ModelError::new(
                "materials",
                "at least one material is required",
            ));
        }
        for m in &self.materials {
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
            non_negative(&key("rho"), m.rho)?;
        }
        if self.segments.is_empty() {
            return Err(ModelError::new(
                "shaft",
                "the shaft needs at least one element",
            ));
        }
        for (i, s) in self.segments.iter().enumerate() {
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
            if s.n == 0 || s.n > MAX_SUBDIVISION {
                return Err(ModelError::new(
                    key("n"),
                    format!("subdivision must be 1..={MAX_SUBDIVISION}, got {}", s.n),
                ));
            }
            if s.material >= self.materials.len() {
                return Err(ModelError::new(key("material"), "no such material"));
            }
        }
        let n_nodes = self.n_nodes();
        let check_node = |key: String, node: usize| {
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
        };
        for (i, d) in self.disks.iter().enumerate() {
            let key = |k: &str| format!("disks[{i}].{k}");
            check_node(key("node"), d.node)?;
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
        }
        for (i, s) in self.supports.iter().enumerate() {
            let key = |k: &str| format!("supports[{i}].{k}");
            check_node(key("node"), s.node)?;
            match &s.kind {
                SupportKind::Linear(l) => {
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
                }
                SupportKind::Tabulated(t) => t.validate(key)?,
                SupportKind::Pinned => {}
                SupportKind::Journal(j) => {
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
                    let mut total = 0.0;
                    for (g, gr) in j.grooves.iter().enumerate() {
                        let gk = format!("supports[{i}].grooves[{g}]");
                        finite(&gk, gr.centre_deg)?;
                        if !(gr.width_deg > 0.0 && gr.width_deg < 360.0) {
                            return Err(ModelError::new(
                                gk,
                                format!(
                                    "groove width must lie in (0, 360) degrees, got {}",
                                    gr.width_deg
                                ),
                            ));
                        }
                        total += gr.width_deg;
                    }
                    if total >= 360.0 {
                        return Err(ModelError::new(
                            key("grooves"),
                            format!("the grooves cover {total}° of the 360° circumference"),
                        ));
                    }
                }
            }
        }
        check_node("end_load.node".into(), self.end_load.node)?;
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

/// Largest allowed subdivision of one shaft entry.
pub const MAX_SUBDIVISION: usize = 10_000;

fn finite(key: &str, v: f64) -> Result<(), ModelError> {
    if v.is_finite() {
        Ok(())
    } else {
        Err(ModelError::new(
            key,
            format!("must be a finite number, got {v}"),
        ))
    }
}

fn positive(key: &str, v: f64) -> Result<(), ModelError> {
    if v.is_finite() && v > 0.0 {
        Ok(())
    } else {
        Err(ModelError::new(key, format!("must be positive, got {v}")))
    }
}

fn non_negative(key: &str, v: f64) -> Result<(), ModelError> {
    if v.is_finite() && v >= 0.0 {
        Ok(())
    } else {
        Err(ModelError::new(key, format!("must be ≥ 0, got {v}")))
    }
}

fn nearest_node(node_z: &[f64], z: f64) -> Option<(usize, f64)> {
    node_z
        .iter()
        .enumerate()
        .map(|(i, &zi)| (i, (zi - z).abs()))
        .min_by(|a, b| a.1.total_cmp(&b.1))
}

// ---------------------------------------------------------------------------------------
// The TOML layer: raw serde structures with spans, conversion and error location.
// ---------------------------------------------------------------------------------------

type S<T> = Spanned<T>;

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct RawModel {
    name: Option<String>,
    description: Option<String>,
    gravity: Option<bool>,
    materials: BTreeMap<String, S<RawMaterial>>,
    shaft: S<RawShaft>,
    #[serde(default)]
    disks: Vec<S<RawDisk>>,
    #[serde(default)]
    supports: Vec<S<RawSupport>>,
    end_load: Option<S<RawEndLoad>>,
    damping: Option<S<RawDamping>>,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct RawMaterial {
    #[serde(rename = "E")]
    e: S<f64>,
    #[serde(rename = "G")]
    g: Option<S<f64>>,
    nu: Option<S<f64>>,
    rho: S<f64>,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct RawShaft {
    elements: Option<Vec<S<RawElement>>>,
    stations: Option<Vec<S<RawStation>>>,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct RawElement {
    length: S<f64>,
    od: S<f64>,
    id: Option<S<f64>>,
    material: S<String>,
    n: Option<S<i64>>,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct RawStation {
    z: S<f64>,
    od: Option<S<f64>>,
    id: Option<S<f64>>,
    material: Option<S<String>>,
    n: Option<S<i64>>,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct RawDisk {
    name: Option<String>,
    node: Option<S<i64>>,
    z: Option<S<f64>>,
    mass: Option<S<f64>>,
    polar_inertia: Option<S<f64>>,
    diametral_inertia: Option<S<f64>>,
    od: Option<S<f64>>,
    id: Option<S<f64>>,
    width: Option<S<f64>>,
    material: Option<S<String>>,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct RawSupport {
    name: Option<String>,
    node: Option<S<i64>>,
    z: Option<S<f64>>,
    #[serde(rename = "type")]
    kind: S<String>,
    kxx: Option<S<RawCoef>>,
    kxy: Option<S<RawCoef>>,
    kyx: Option<S<RawCoef>>,
    kyy: Option<S<RawCoef>>,
    cxx: Option<S<RawCoef>>,
    cxy: Option<S<RawCoef>>,
    cyx: Option<S<RawCoef>>,
    cyy: Option<S<RawCoef>>,
    speeds: Option<S<Vec<f64>>>,
    diameter: Option<S<f64>>,
    length: Option<S<f64>>,
    clearance: Option<S<f64>>,
    viscosity: Option<S<f64>>,
    cavitation: Option<S<String>>,
    grooves: Option<S<Vec<S<Vec<f64>>>>>,
}

/// A linear-support coefficient: one number, or a table (one value per `speeds` entry).
#[derive(Deserialize)]
#[serde(untagged)]
enum RawCoef {
    One(f64),
    Table(Vec<f64>),
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct RawEndLoad {
    node: Option<S<i64>>,
    z: Option<S<f64>>,
    direction_deg: Option<S<f64>>,
    magnitude: Option<S<f64>>,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct RawDamping {
    alpha_m: Option<S<f64>>,
    beta_k: Option<S<f64>>,
    loss_factor: Option<S<f64>>,
    reference_hz: Option<S<f64>>,
}

/// Conversion context: the source and, per canonical key, the key as written and its span.
struct Ctx<'a> {
    src: &'a str,
    spans: HashMap<String, (String, Range<usize>)>,
}

impl Ctx<'_> {
    fn err(
        &self,
        key: impl Into<String>,
        span: Range<usize>,
        message: impl Into<String>,
    ) -> ModelError {
        let (line, column) = line_col(self.src, span.start);
        let message = message.into();
        let mut key = key.into();
        // A missing field is named in the key too: `disks[0]` + "missing field `mass`" →
        // `disks[0].mass` (the line is that of its table).
        if let Some(rest) = message.strip_prefix("missing field `") {
            if let Some(field) = rest.split('`').next() {
                key = if key.is_empty() {
                    field.to_string()
                } else {
                    format!("{key}.{field}")
                };
            }
        }
        ModelError {
            key,
            line: Some(line),
            column: Some(column),
            message,
        }
    }

    fn record<T>(&mut self, key: &str, v: &Spanned<T>) {
        self.spans
            .insert(key.to_string(), (key.to_string(), v.span()));
    }

    fn record_as<T>(&mut self, key: &str, shown: &str, v: &Spanned<T>) {
        self.spans
            .insert(key.to_string(), (shown.to_string(), v.span()));
    }

    /// Adds the line to a validation error, looking the key up, then its parents.
    fn locate(&self, mut e: ModelError) -> ModelError {
        let mut k = e.key.clone();
        loop {
            if let Some((shown, span)) = self.spans.get(&k) {
                let (line, column) = line_col(self.src, span.start);
                if k == e.key {
                    e.key = shown.clone();
                }
                e.line = Some(line);
                e.column = Some(column);
                return e;
            }
            match k.rfind(['.', '[']) {
                Some(p) => k.truncate(p),
                None => return e,
            }
        }
    }
}

/// A `type = "linear"` support: constant coefficients, or tables over `speeds` (rad/s)
/// where each coefficient is one number (constant) or one value per speed.
fn linear_support(
    ctx: &mut Ctx<'_>,
    prefix: &str,
    span: Range<usize>,
    keys: &[(&str, &Option<S<RawCoef>>); 8],
    speeds: &Option<S<Vec<f64>>>,
) -> Result<SupportKind, ModelError> {
    let key = |k: &str| format!("{prefix}.{k}");
    let n = speeds.as_ref().map(|s| s.get_ref().len());
    let mut cols: Vec<Vec<f64>> = Vec::with_capacity(8);
    for (k, o) in keys {
        match o {
            None => {
                ctx.spans.insert(key(k), (key(k), span.clone()));
                cols.push(vec![0.0; n.unwrap_or(1)]);
            }
            Some(x) => {
                ctx.record(&key(k), x);
                match (x.get_ref(), n) {
                    (RawCoef::One(v), n) => cols.push(vec![*v; n.unwrap_or(1)]),
                    (RawCoef::Table(_), None) => {
                        return Err(ctx.err(key(k), x.span(), format!("a table of `{k}` values needs `speeds` (rad/s), one value per speed")));
                    }
                    (RawCoef::Table(t), Some(n)) if t.len() != n => {
                        return Err(ctx.err(
                            key(k),
                            x.span(),
                            format!(
                                "{} values for {n} speeds: give one value per speed",
                                t.len()
                            ),
                        ));
                    }
                    (RawCoef::Table(t), Some(_)) => cols.push(t.clone()),
                }
            }
        }
    }
    let at = |j: usize, c: usize| {
        [
            [cols[c][j], cols[c + 1][j]],
            [cols[c + 2][j], cols[c + 3][j]],
        ]
    };
    Ok(match speeds {
        None => SupportKind::Linear(LinearSupport {
            k: at(0, 0),
            c: at(0, 4),
        }),
        Some(sp) => {
            ctx.record(&key("speeds"), sp);
            let n = sp.get_ref().len();
            SupportKind::Tabulated(TabulatedSupport {
                speeds_rad_s: sp.get_ref().clone(),
                k: (0..n).map(|j| at(j, 0)).collect(),
                c: (0..n).map(|j| at(j, 4)).collect(),
            })
        }
    })
}

fn line_col(src: &str, offset: usize) -> (usize, usize) {
    let offset = offset.min(src.len());
    let before = &src[..offset];
    let line = before.matches('\n').count() + 1;
    let col = before.rsplit('\n').next().map_or(0, |l| l.chars().count()) + 1;
    (line, col)
}

/// The table path (`supports[2]`, `materials.steel`, `shaft.elements[0]`, or "" for the
/// root) whose header precedes byte `offset` in `src`.
fn table_path_at(src: &str, offset: usize) -> String {
    let mut path = String::new();
    let mut counts: HashMap<String, usize> = HashMap::new();
    let mut pos = 0;
    for line in src.split_inclusive('\n') {
        if pos > offset {
            break;
        }
        let t = line.trim();
        if let Some(rest) = t.strip_prefix("[[") {
            if let Some(end) = rest.find("]]") {
                let name = rest[..end].trim().to_string();
                let c = counts.entry(name.clone()).or_insert(0);
                path = format!("{name}[{c}]");
                *c += 1;
            }
        } else if let Some(rest) = t.strip_prefix('[') {
            if let Some(end) = rest.find(']') {
                path = rest[..end].trim().to_string();
            }
        }
        pos += line.len();
    }
    path
}

fn serde_error(src: &str, e: &toml::de::Error) -> ModelError {
    let msg = e.message().trim().to_string();
    let span = e.span().unwrap_or(0..0);
    let (line, column) = line_col(src, span.start);
    let table = table_path_at(src, span.start);
    // Name the key: for unknown/missing fields it is in the message; otherwise the key
    // written at the start of the span's line.
    let field = backticked(&msg)
        .filter(|_| msg.contains("field"))
        .or_else(|| {
            let line_text = src[..span.start.min(src.len())]
                .rsplit('\n')
                .next()
                .unwrap_or("")
                .to_string()
                + src[span.start.min(src.len())..]
                    .split('\n')
                    .next()
                    .unwrap_or("");
            line_text
                .split_once('=')
                .map(|(k, _)| k.trim().trim_matches('"').to_string())
                .filter(|k| !k.is_empty() && !k.starts_with('['))
        });
    let key = match (table.is_empty(), field) {
        (true, Some(f)) => f,
        (false, Some(f)) => format!("{table}.{f}"),
        (_, None) => table,
    };
    ModelError {
        key,
        line: Some(line),
        column: Some(column),
        message: msg,
    }
}

fn backticked(msg: &str) -> Option<String> {
    let a = msg.find('`')?;
    let b = msg[a + 1..].find('`')?;
    Some(msg[a + 1..a + 1 + b].to_string())
}

fn resolve_material(
    ctx: &Ctx,
    names: &[String],
    key: &str,
    m: &S<String>,
) -> Result<usize, ModelError> {
    names.iter().position(|n| n == m.get_ref()).ok_or_else(|| {
        ctx.err(
            key,
            m.span(),
            format!(
                "unknown material \"{}\" (defined: {})",
                m.get_ref(),
                names.join(", ")
            ),
        )
    })
}

fn subdivision(ctx: &Ctx, key: &str, n: &Option<S<i64>>) -> Result<usize, ModelError> {
    match n {
        None => Ok(1),
        Some(v) => {
            let x = *v.get_ref();
            if x < 1 || x as usize > MAX_SUBDIVISION {
                Err(ctx.err(
                    key,
                    v.span(),
                    format!("subdivision must be 1..={MAX_SUBDIVISION}, got {x}"),
                ))
            } else {
                Ok(x as usize)
            }
        }
    }
}

/// Resolves `node = …` or `z = …` (exactly one, unless a default is allowed).
fn resolve_node(
    ctx: &Ctx,
    prefix: &str,
    table_span: Range<usize>,
    node: &Option<S<i64>>,
    z: &Option<S<f64>>,
    node_z: &[f64],
    default: Option<usize>,
) -> Result<usize, ModelError> {
    let last = node_z.len() - 1;
    match (node, z) {
        (Some(_), Some(zv)) => Err(ctx.err(
            format!("{prefix}.z"),
            zv.span(),
            "give either `node` or `z`, not both",
        )),
        (Some(n), None) => {
            let v = *n.get_ref();
            if v < 0 || v as usize > last {
                Err(ctx.err(
                    format!("{prefix}.node"),
                    n.span(),
                    format!("node {v} does not exist (the shaft has nodes 0..={last})"),
                ))
            } else {
                Ok(v as usize)
            }
        }
        (None, Some(zv)) => {
            let zz = *zv.get_ref();
            match nearest_node(node_z, zz) {
                Some((i, d)) if zz.is_finite() && d <= NODE_Z_TOLERANCE => Ok(i),
                Some((i, _)) => Err(ctx.err(
                    format!("{prefix}.z"),
                    zv.span(),
                    format!(
                        "no shaft node at z = {zz} m (nearest: node {i} at z = {} m); split the shaft so that a node falls there",
                        node_z[i]
                    ),
                )),
                None => unreachable!("a shaft has at least two nodes"),
            }
        }
        (None, None) => {
            default.ok_or_else(|| ctx.err(prefix, table_span, "missing field `node` (or `z`)"))
        }
    }
}

fn convert(raw: RawModel, ctx: &mut Ctx) -> Result<RotorModel, ModelError> {
    // Materials.
    let mut materials = Vec::new();
    for (name, m) in &raw.materials {
        let key = |k: &str| format!("materials.{name}.{k}");
        let span = m.span();
        let m = m.get_ref();
        ctx.record(&key("E"), &m.e);
        ctx.record(&key("rho"), &m.rho);
        let e = *m.e.get_ref();
        let g = match (&m.g, &m.nu) {
            (Some(g), None) => {
                ctx.record(&key("G"), g);
                ctx.record_as(&key("nu"), &key("G"), g);
                *g.get_ref()
            }
            (None, Some(nu)) => {
                ctx.record(&key("nu"), nu);
                ctx.record_as(&key("G"), &key("nu"), nu);
                let v = *nu.get_ref();
                if !(v > -1.0 && v < 0.5) {
                    return Err(ctx.err(
                        key("nu"),
                        nu.span(),
                        format!("Poisson's ratio must lie in (−1, 0.5), got {v}"),
                    ));
                }
                e / (2.0 * (1.0 + v))
            }
            (Some(_), Some(nu)) => {
                return Err(ctx.err(key("nu"), nu.span(), "give either `G` or `nu`, not both"))
            }
            (None, None) => {
                return Err(ctx.err(
                    format!("materials.{name}"),
                    span,
                    "missing field `G` or `nu`",
                ))
            }
        };
        materials.push(Material {
            name: name.clone(),
            e,
            g,
            rho: *m.rho.get_ref(),
        });
    }
    let names: Vec<String> = materials.iter().map(|m| m.name.clone()).collect();

    // Shaft.
    let shaft_span = raw.shaft.span();
    let shaft = raw.shaft.into_inner();
    let mut segments = Vec::new();
    match (&shaft.elements, &shaft.stations) {
        (Some(_), Some(st)) => {
            let span = st.first().map_or(shaft_span.clone(), |s| s.span());
            return Err(ctx.err(
                "shaft.stations",
                span,
                "give either `shaft.elements` or `shaft.stations`, not both",
            ));
        }
        (None, None) => {
            return Err(ctx.err(
                "shaft",
                shaft_span,
                "missing field `elements` (or `stations`)",
            ));
        }
        (Some(els), None) => {
            if els.is_empty() {
                return Err(ctx.err(
                    "shaft.elements",
                    shaft_span,
                    "the shaft needs at least one element",
                ));
            }
            for (i, el) in els.iter().enumerate() {
                let key = |k: &str| format!("shaft.elements[{i}].{k}");
                let el = el.get_ref();
                ctx.record(&key("length"), &el.length);
                ctx.record(&key("od"), &el.od);
                ctx.record(&key("material"), &el.material);
                if let Some(id) = &el.id {
                    ctx.record(&key("id"), id);
                } else {
                    ctx.record_as(&key("id"), &key("od"), &el.od);
                }
                if let Some(n) = &el.n {
                    ctx.record(&key("n"), n);
                }
                segments.push(ShaftSegment {
                    length: *el.length.get_ref(),
                    od: *el.od.get_ref(),
                    id: el.id.as_ref().map_or(0.0, |v| *v.get_ref()),
                    material: resolve_material(ctx, &names, &key("material"), &el.material)?,
                    n: subdivision(ctx, &key("n"), &el.n)?,
                });
            }
        }
        (None, Some(st)) => {
            if st.len() < 2 {
                return Err(ctx.err(
                    "shaft.stations",
                    shaft_span,
                    "the shaft needs at least two stations",
                ));
            }
            let z0 = &st[0].get_ref().z;
            if z0.get_ref().abs() > NODE_Z_TOLERANCE {
                return Err(ctx.err(
                    "shaft.stations[0].z",
                    z0.span(),
                    "the shaft starts at z = 0 (its left end)",
                ));
            }
            for (i, stn) in st.iter().enumerate() {
                let key = |k: &str| format!("shaft.stations[{i}].{k}");
                let s = stn.get_ref();
                if i + 1 == st.len() {
                    let extra = [
                        ("od", s.od.as_ref().map(|v| v.span())),
                        ("id", s.id.as_ref().map(|v| v.span())),
                        ("material", s.material.as_ref().map(|v| v.span())),
                        ("n", s.n.as_ref().map(|v| v.span())),
                    ];
                    if let Some((k, Some(span))) = extra.into_iter().find(|(_, sp)| sp.is_some()) {
                        return Err(ctx.err(
                            key(k),
                            span,
                            "the last station ends the shaft: it takes only `z`",
                        ));
                    }
                    break;
                }
                let next = st[i + 1].get_ref();
                let length = next.z.get_ref() - s.z.get_ref();
                let seg = format!("shaft.elements[{i}]");
                if length.is_nan() || length <= 0.0 {
                    return Err(ctx.err(
                        format!("shaft.stations[{}].z", i + 1),
                        next.z.span(),
                        format!(
                            "stations must be strictly increasing in z ({} after {})",
                            next.z.get_ref(),
                            s.z.get_ref()
                        ),
                    ));
                }
                let od = s.od.as_ref().ok_or_else(|| {
                    ctx.err(
                        format!("shaft.stations[{i}]"),
                        stn.span(),
                        "missing field `od`",
                    )
                })?;
                let mat = s.material.as_ref().ok_or_else(|| {
                    ctx.err(
                        format!("shaft.stations[{i}]"),
                        stn.span(),
                        "missing field `material`",
                    )
                })?;
                ctx.record_as(&format!("{seg}.length"), &key("z"), &s.z);
                ctx.record_as(&format!("{seg}.od"), &key("od"), od);
                match &s.id {
                    Some(id) => ctx.record_as(&format!("{seg}.id"), &key("id"), id),
                    None => ctx.record_as(&format!("{seg}.id"), &key("od"), od),
                }
                if let Some(n) = &s.n {
                    ctx.record_as(&format!("{seg}.n"), &key("n"), n);
                }
                segments.push(ShaftSegment {
                    length,
                    od: *od.get_ref(),
                    id: s.id.as_ref().map_or(0.0, |v| *v.get_ref()),
                    material: resolve_material(ctx, &names, &key("material"), mat)?,
                    n: subdivision(ctx, &key("n"), &s.n)?,
                });
            }
        }
    }

    // Mesh nodes, to resolve z positions (segment lengths are validated later; a
    // non-positive one only disturbs the z look-up, and is reported first below).
    for (i, s) in segments.iter().enumerate() {
        if !(s.length.is_finite() && s.length > 0.0) {
            let e = ModelError::new(
                format!("shaft.elements[{i}].length"),
                format!("must be positive, got {}", s.length),
            );
            return Err(ctx.locate(e));
        }
    }
    let proto = RotorModel {
        name: String::new(),
        description: String::new(),
        materials: materials.clone(),
        segments: segments.clone(),
        disks: vec![],
        supports: vec![],
        end_load: EndLoad {
            node: 0,
            direction_deg: 90.0,
            magnitude: 0.0,
        },
        gravity: true,
        damping: StructuralDamping::None,
    };
    let node_z = proto.node_z();

    // Disks.
    let mut disks = Vec::new();
    for (i, d) in raw.disks.iter().enumerate() {
        let prefix = format!("disks[{i}]");
        let key = |k: &str| format!("{prefix}.{k}");
        let span = d.span();
        let d = d.get_ref();
        let node = resolve_node(ctx, &prefix, span.clone(), &d.node, &d.z, &node_z, None)?;
        if let Some(n) = &d.node {
            ctx.record(&key("node"), n);
        } else if let Some(z) = &d.z {
            ctx.record_as(&key("node"), &key("z"), z);
        }
        let get = |o: &Option<S<f64>>| o.as_ref().map(|v| *v.get_ref());
        // Mass: explicit, or from geometry and material.
        let geometry_mass = d.width.is_some() && d.material.is_some();
        let mass = match (&d.mass, geometry_mass) {
            (Some(m), false) => {
                if d.material.is_some() {
                    let sp = d
                        .material
                        .as_ref()
                        .map(|v| v.span())
                        .unwrap_or(span.clone());
                    return Err(ctx.err(
                        key("material"),
                        sp,
                        "`material` (with `width`) computes the mass: give it or `mass`, not both",
                    ));
                }
                ctx.record(&key("mass"), m);
                *m.get_ref()
            }
            (Some(m), true) => {
                return Err(ctx.err(
                    key("mass"),
                    m.span(),
                    "`mass` conflicts with `width` + `material` (which compute the mass)",
                ));
            }
            (None, true) => {
                let mat = d.material.as_ref().expect("checked");
                let mi = resolve_material(ctx, &names, &key("material"), mat)?;
                let od = d.od.as_ref().ok_or_else(|| {
                    ctx.err(
                        prefix.clone(),
                        span.clone(),
                        "missing field `od` (needed with `width` and `material`)",
                    )
                })?;
                let idv = get(&d.id).unwrap_or(0.0);
                let w = *d.width.as_ref().expect("checked").get_ref();
                let odv = *od.get_ref();
                for (k, v, s) in [
                    ("od", odv, od.span()),
                    ("width", w, d.width.as_ref().expect("checked").span()),
                ] {
                    if !(v.is_finite() && v > 0.0) {
                        return Err(ctx.err(key(k), s, format!("must be positive, got {v}")));
                    }
                }
                if !(idv >= 0.0 && idv < odv) {
                    let s = d.id.as_ref().map_or(od.span(), |v| v.span());
                    return Err(ctx.err(
                        key("id"),
                        s,
                        format!("inner diameter must lie in [0, od), got {idv}"),
                    ));
                }
                ctx.record_as(
                    &key("mass"),
                    &key("width"),
                    d.width.as_ref().expect("checked"),
                );
                materials[mi].rho * std::f64::consts::PI * (odv * odv - idv * idv) * w / 4.0
            }
            (None, false) => {
                let (k, sp) = if d.width.is_some() {
                    ("material", span.clone())
                } else {
                    ("mass", span.clone())
                };
                return Err(ctx.err(
                    prefix.clone(),
                    sp,
                    format!("missing field `{k}` (give `mass`, or `width` + `material` with `od`)"),
                ));
            }
        };
        // Inertias: explicit, or from geometry.
        let (ip, idia) = match (&d.polar_inertia, &d.diametral_inertia) {
            (Some(ip), Some(id)) => {
                if let Some(od) = &d.od {
                    if !geometry_mass {
                        return Err(ctx.err(key("od"), od.span(), "`od` computes the inertias: give it or `polar_inertia` + `diametral_inertia`, not both"));
                    }
                }
                ctx.record(&key("polar_inertia"), ip);
                ctx.record(&key("diametral_inertia"), id);
                (*ip.get_ref(), *id.get_ref())
            }
            (Some(_), None) => {
                return Err(ctx.err(
                    prefix.clone(),
                    span.clone(),
                    "missing field `diametral_inertia` (given `polar_inertia`)",
                ))
            }
            (None, Some(_)) => {
                return Err(ctx.err(
                    prefix.clone(),
                    span.clone(),
                    "missing field `polar_inertia` (given `diametral_inertia`)",
                ))
            }
            (None, None) => {
                let od = d.od.as_ref().ok_or_else(|| ctx.err(prefix.clone(), span.clone(), "missing field `polar_inertia` and `diametral_inertia` (or `od` to compute them)"))?;
                let odv = *od.get_ref();
                let idv = get(&d.id).unwrap_or(0.0);
                let w = get(&d.width).unwrap_or(0.0);
                if !(odv.is_finite() && odv > 0.0) {
                    return Err(ctx.err(
                        key("od"),
                        od.span(),
                        format!("must be positive, got {odv}"),
                    ));
                }
                if !(idv >= 0.0 && idv < odv) {
                    let s = d.id.as_ref().map_or(od.span(), |v| v.span());
                    return Err(ctx.err(
                        key("id"),
                        s,
                        format!("inner diameter must lie in [0, od), got {idv}"),
                    ));
                }
                if !(w.is_finite() && w >= 0.0) {
                    let s = d.width.as_ref().map_or(od.span(), |v| v.span());
                    return Err(ctx.err(key("width"), s, format!("must be ≥ 0, got {w}")));
                }
                ctx.record_as(&key("polar_inertia"), &key("od"), od);
                ctx.record_as(&key("diametral_inertia"), &key("od"), od);
                annulus_inertia_of_mass(mass, odv, idv, w)
            }
        };
        disks.push(Disk {
            name: d.name.clone().unwrap_or_else(|| format!("D{}", i + 1)),
            node,
            mass,
            polar_inertia: ip,
            diametral_inertia: idia,
        });
    }

    // Supports.
    let mut supports = Vec::new();
    for (i, s) in raw.supports.iter().enumerate() {
        let prefix = format!("supports[{i}]");
        let key = |k: &str| format!("{prefix}.{k}");
        let span = s.span();
        let s = s.get_ref();
        let node = resolve_node(ctx, &prefix, span.clone(), &s.node, &s.z, &node_z, None)?;
        if let Some(n) = &s.node {
            ctx.record(&key("node"), n);
        } else if let Some(z) = &s.z {
            ctx.record_as(&key("node"), &key("z"), z);
        }
        let linear_keys: [(&str, &Option<S<RawCoef>>); 8] = [
            ("kxx", &s.kxx),
            ("kxy", &s.kxy),
            ("kyx", &s.kyx),
            ("kyy", &s.kyy),
            ("cxx", &s.cxx),
            ("cxy", &s.cxy),
            ("cyx", &s.cyx),
            ("cyy", &s.cyy),
        ];
        let journal_spans: [(&str, Option<Range<usize>>); 6] = [
            ("diameter", s.diameter.as_ref().map(|v| v.span())),
            ("length", s.length.as_ref().map(|v| v.span())),
            ("clearance", s.clearance.as_ref().map(|v| v.span())),
            ("viscosity", s.viscosity.as_ref().map(|v| v.span())),
            ("cavitation", s.cavitation.as_ref().map(|v| v.span())),
            ("grooves", s.grooves.as_ref().map(|v| v.span())),
        ];
        let kind = match s.kind.get_ref().as_str() {
            "linear" => {
                if let Some((k, Some(sp))) = journal_spans.iter().find(|(_, sp)| sp.is_some()) {
                    return Err(ctx.err(
                        key(k),
                        sp.clone(),
                        format!("`{k}` belongs to `type = \"journal\"`, not to a linear support"),
                    ));
                }
                linear_support(ctx, &prefix, span.clone(), &linear_keys, &s.speeds)?
            }
            "pinned" => {
                let stray = journal_spans
                    .iter()
                    .map(|(k, sp)| (*k, sp.clone()))
                    .chain(
                        linear_keys
                            .iter()
                            .map(|(k, o)| (*k, o.as_ref().map(|v| v.span()))),
                    )
                    .chain([("speeds", s.speeds.as_ref().map(|v| v.span()))])
                    .find(|(_, sp)| sp.is_some());
                if let Some((k, Some(sp))) = stray {
                    return Err(ctx.err(
                        key(k),
                        sp,
                        format!("`{k}` does not apply to a pinned (rigid) support"),
                    ));
                }
                SupportKind::Pinned
            }
            "journal" => {
                if let Some((k, Some(x))) = linear_keys.iter().find(|(_, o)| o.is_some()) {
                    return Err(ctx.err(key(k), x.span(), format!("`{k}` belongs to `type = \"linear\"`; a journal's coefficients come from the film solve")));
                }
                if let Some(sp) = &s.speeds {
                    return Err(ctx.err(
                        key("speeds"),
                        sp.span(),
                        "`speeds` belongs to a tabulated `type = \"linear\"` support",
                    ));
                }
                let req = |k: &str, o: &Option<S<f64>>| -> Result<f64, ModelError> {
                    o.as_ref().map(|v| *v.get_ref()).ok_or_else(|| {
                        ctx.err(
                            prefix.clone(),
                            span.clone(),
                            format!("missing field `{k}` (required for a journal bearing)"),
                        )
                    })
                };
                let diameter = req("diameter", &s.diameter)?;
                let length = req("length", &s.length)?;
                let clearance = req("clearance", &s.clearance)?;
                let viscosity = req("viscosity", &s.viscosity)?;
                for (k, o) in [
                    ("diameter", &s.diameter),
                    ("length", &s.length),
                    ("clearance", &s.clearance),
                    ("viscosity", &s.viscosity),
                ] {
                    ctx.record(&key(k), o.as_ref().expect("checked"));
                }
                let cavitation = match &s.cavitation {
                    None => Cavitation::HalfSommerfeld,
                    Some(c) => match c.get_ref().as_str() {
                        "half-sommerfeld" => Cavitation::HalfSommerfeld,
                        "reynolds" => Cavitation::Reynolds,
                        other => {
                            return Err(ctx.err(key("cavitation"), c.span(), format!("unknown cavitation model \"{other}\" (expected \"half-sommerfeld\" or \"reynolds\")")))
                        }
                    },
                };
                let mut grooves = Vec::new();
                if let Some(gs) = &s.grooves {
                    ctx.record(&key("grooves"), gs);
                    for (g, gr) in gs.get_ref().iter().enumerate() {
                        let gk = format!("{prefix}.grooves[{g}]");
                        ctx.record(&gk, gr);
                        let v = gr.get_ref();
                        if v.len() != 2 {
                            return Err(ctx.err(
                                gk,
                                gr.span(),
                                format!(
                                    "a groove is [centre_deg, width_deg], got {} numbers",
                                    v.len()
                                ),
                            ));
                        }
                        grooves.push(Groove {
                            centre_deg: if v[0].is_finite() {
                                v[0].rem_euclid(360.0)
                            } else {
                                v[0]
                            },
                            width_deg: v[1],
                        });
                    }
                }
                SupportKind::Journal(JournalBearing {
                    diameter,
                    length,
                    clearance,
                    viscosity,
                    cavitation,
                    grooves,
                })
            }
            other => {
                return Err(ctx.err(
                    key("type"),
                    s.kind.span(),
                    format!(
                        "unknown support type \"{other}\" (expected \"linear\", \"pinned\" or \"journal\")"
                    ),
                ));
            }
        };
        let default_name = match kind {
            SupportKind::Journal(_) => format!(
                "J{}",
                supports
                    .iter()
                    .filter(|s: &&Support| matches!(s.kind, SupportKind::Journal(_)))
                    .count()
                    + 1
            ),
            _ => format!("S{}", i + 1),
        };
        supports.push(Support {
            name: s.name.clone().unwrap_or(default_name),
            node,
            kind,
        });
    }

    // End load.
    let last = node_z.len() - 1;
    let end_load = match &raw.end_load {
        None => EndLoad {
            node: last,
            direction_deg: 90.0,
            magnitude: 0.0,
        },
        Some(el) => {
            let span = el.span();
            let el = el.get_ref();
            let node = resolve_node(ctx, "end_load", span, &el.node, &el.z, &node_z, Some(last))?;
            if let Some(n) = &el.node {
                ctx.record("end_load.node", n);
            }
            if let Some(v) = &el.direction_deg {
                ctx.record("end_load.direction_deg", v);
            }
            if let Some(v) = &el.magnitude {
                ctx.record("end_load.magnitude", v);
            }
            EndLoad {
                node,
                direction_deg: el.direction_deg.as_ref().map_or(90.0, |v| *v.get_ref()),
                magnitude: el.magnitude.as_ref().map_or(0.0, |v| *v.get_ref()),
            }
        }
    };

    // Damping.
    let damping = match &raw.damping {
        None => StructuralDamping::None,
        Some(d) => {
            let span = d.span();
            let d = d.get_ref();
            for (k, o) in [
                ("alpha_m", &d.alpha_m),
                ("beta_k", &d.beta_k),
                ("loss_factor", &d.loss_factor),
                ("reference_hz", &d.reference_hz),
            ] {
                if let Some(v) = o {
                    ctx.record(&format!("damping.{k}"), v);
                }
            }
            let rayleigh = d.alpha_m.is_some() || d.beta_k.is_some();
            match (rayleigh, &d.loss_factor) {
                (true, Some(lf)) => {
                    return Err(ctx.err(
                        "damping.loss_factor",
                        lf.span(),
                        "give Rayleigh (`alpha_m`, `beta_k`) or `loss_factor`, not both",
                    ));
                }
                (true, None) => {
                    if let Some(r) = &d.reference_hz {
                        return Err(ctx.err(
                            "damping.reference_hz",
                            r.span(),
                            "`reference_hz` belongs to `loss_factor`",
                        ));
                    }
                    StructuralDamping::Rayleigh {
                        alpha_m: d.alpha_m.as_ref().map_or(0.0, |v| *v.get_ref()),
                        beta_k: d.beta_k.as_ref().map_or(0.0, |v| *v.get_ref()),
                    }
                }
                (false, Some(lf)) => {
                    let r = d.reference_hz.as_ref().ok_or_else(|| {
                        ctx.err(
                            "damping",
                            span.clone(),
                            "missing field `reference_hz` (required with `loss_factor`)",
                        )
                    })?;
                    StructuralDamping::LossFactor {
                        eta: *lf.get_ref(),
                        reference_hz: *r.get_ref(),
                    }
                }
                (false, None) => {
                    if let Some(r) = &d.reference_hz {
                        return Err(ctx.err(
                            "damping.reference_hz",
                            r.span(),
                            "`reference_hz` belongs to `loss_factor`",
                        ));
                    }
                    StructuralDamping::None
                }
            }
        }
    };

    Ok(RotorModel {
        name: raw.name.unwrap_or_default(),
        description: raw.description.unwrap_or_default(),
        materials,
        segments,
        disks,
        supports,
        end_load,
        gravity: raw.gravity.unwrap_or(true),
        damping,
    })
}

#[cfg(test)]
mod tests {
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
