//! ROSS 2.x TOML → [`RotorModel`] (mapping and approximations: the module docs of
//! [`crate::ross`]).

use std::collections::BTreeMap;

use toml::{Table, Value};

use super::error::RossError;
use crate::rotor::element::{section_area, section_inertia};
use crate::rotor::{
    Disk, EndLoad, LinearSupport, Material, RotorModel, ShaftSegment, StructuralDamping, Support,
    SupportKind, TabulatedSupport,
};

/// A converted model and what was approximated or dropped on the way.
#[derive(Debug, Clone, PartialEq)]
pub struct Imported {
    /// The rotorlab model (validated).
    pub model: RotorModel,
    /// One line per approximation, naming the elements concerned.
    pub warnings: Vec<String>,
}

const BEARING_KEYS: [&str; 22] = [
    "n",
    "n_link",
    "kxx",
    "kxy",
    "kyx",
    "kyy",
    "cxx",
    "cxy",
    "cyx",
    "cyy",
    "kzz",
    "czz",
    "mxx",
    "mxy",
    "myx",
    "myy",
    "mzz",
    "frequency",
    "tag",
    "scale_factor",
    "color",
    "seal_leakage",
];
const SHAFT_KEYS: [&str; 16] = [
    "L",
    "idl",
    "odl",
    "idr",
    "odr",
    "n",
    "axial_force",
    "torque",
    "shear_effects",
    "rotary_inertia",
    "gyroscopic",
    "shear_method_calc",
    "tag",
    "alpha",
    "beta",
    "material",
];
const AMB_KEYS: [&str; 8] = [
    "kp_pid", "ki_pid", "kd_pid", "g0", "i0", "ag", "k_amp", "k_sense",
];

/// One `<Class>_<tag>` entry.
struct Entry<'a> {
    name: &'a str,
    class: &'a str,
    tag: String,
    t: &'a Table,
}

impl Entry<'_> {
    fn corrupt(&self, message: impl Into<String>) -> RossError {
        RossError::Corrupt {
            entry: self.name.to_string(),
            message: message.into(),
        }
    }

    fn unsupported(&self, reason: impl Into<String>) -> RossError {
        RossError::Unsupported {
            tag: self.tag.clone(),
            element: self.class.to_string(),
            reason: reason.into(),
        }
    }

    fn get(&self, key: &str) -> Option<&Value> {
        self.t.get(key)
    }

    fn num(&self, key: &str) -> Result<f64, RossError> {
        let v = self
            .get(key)
            .ok_or_else(|| self.corrupt(format!("missing `{key}`")))?;
        number(v).ok_or_else(|| self.corrupt(format!("`{key}` must be a finite number")))
    }

    fn num_or(&self, key: &str, default: f64) -> Result<f64, RossError> {
        match self.get(key) {
            None => Ok(default),
            Some(_) => self.num(key),
        }
    }

    fn node(&self, key: &str) -> Result<usize, RossError> {
        match self.get(key) {
            Some(Value::Integer(i)) if *i >= 0 => Ok(*i as usize),
            Some(_) => Err(self.corrupt(format!("`{key}` must be a node number ≥ 0"))),
            None => Err(self.corrupt(format!("missing `{key}`"))),
        }
    }

    fn flag(&self, key: &str) -> Result<bool, RossError> {
        match self.get(key) {
            None => Ok(true),
            Some(Value::Boolean(b)) => Ok(*b),
            Some(_) => Err(self.corrupt(format!("`{key}` must be true or false"))),
        }
    }

    /// A coefficient: an array of numbers or one number; absent → [0].
    fn series(&self, key: &str) -> Result<Vec<f64>, RossError> {
        match self.get(key) {
            None => Ok(vec![0.0]),
            Some(Value::Array(a)) if !a.is_empty() => a
                .iter()
                .map(|v| {
                    number(v)
                        .ok_or_else(|| self.corrupt(format!("`{key}` must hold finite numbers")))
                })
                .collect(),
            Some(v) => number(v).map(|x| vec![x]).ok_or_else(|| {
                self.corrupt(format!("`{key}` must be a number or an array of numbers"))
            }),
        }
    }

    fn check_keys(&self, known: &[&str]) -> Result<(), RossError> {
        let extra: Vec<&str> = self
            .t
            .keys()
            .map(String::as_str)
            .filter(|k| !known.contains(k))
            .collect();
        if extra.is_empty() {
            return Ok(());
        }
        if extra.iter().any(|k| AMB_KEYS.contains(k)) {
            return Err(self.unsupported(format!(
                "a magnetic bearing (controller data {}): its feedback dynamics has no linear-support equivalent in rotorlab",
                extra.join(", ")
            )));
        }
        Err(self.unsupported(format!(
            "unrecognised data {} (a bearing or element type rotorlab does not model)",
            extra.join(", ")
        )))
    }
}

fn number(v: &Value) -> Option<f64> {
    match v {
        Value::Integer(i) => Some(*i as f64),
        Value::Float(f) if f.is_finite() => Some(*f),
        _ => None,
    }
}

/// One ROSS shaft element after reading.
struct Shaft {
    n: usize,
    tag: String,
    length: f64,
    od: f64,
    id: f64,
    material: Material,
    alpha: f64,
    beta: f64,
}

fn read_material(e: &Entry<'_>) -> Result<Material, RossError> {
    let Some(Value::Table(m)) = e.get("material") else {
        return Err(e.corrupt("missing the `material` table"));
    };
    let me = Entry {
        name: e.name,
        class: e.class,
        tag: e.tag.clone(),
        t: m,
    };
    let name = match m.get("name") {
        Some(Value::String(s)) => s.clone(),
        _ => "material".to_string(),
    };
    let young = me.num("E")?;
    let g = match (m.get("G_s"), m.get("Poisson")) {
        (Some(_), _) => me.num("G_s")?,
        (None, Some(_)) => young / (2.0 * (1.0 + me.num("Poisson")?)),
        (None, None) => return Err(e.corrupt("material needs `G_s` or `Poisson`")),
    };
    Ok(Material {
        name,
        e: young,
        g,
        rho: me.num("rho")?,
    })
}

fn read_shaft(e: &Entry<'_>, warn: &mut Warnings) -> Result<Shaft, RossError> {
    e.check_keys(&SHAFT_KEYS)?;
    for (flag, what) in [
        ("shear_effects", "shear deformation"),
        ("rotary_inertia", "rotary inertia"),
        ("gyroscopic", "gyroscopic coupling"),
    ] {
        if !e.flag(flag)? {
            return Err(e.unsupported(format!(
                "`{flag} = false`: rotorlab's Timoshenko element always includes {what}"
            )));
        }
    }
    for key in ["axial_force", "torque"] {
        if e.num_or(key, 0.0)? != 0.0 {
            return Err(e.unsupported(format!(
                "`{key}` ≠ 0: axial load and torque (their geometric stiffness) are not modelled"
            )));
        }
    }
    match e.get("shear_method_calc") {
        None => {}
        Some(Value::String(s)) if s == "cowper" => {}
        Some(v) => warn.add(
            "shear coefficient by Cowper's formula instead of ROSS's",
            &format!("{} ({v})", e.tag),
        ),
    }
    let (idl, odl) = (e.num("idl")?, e.num("odl")?);
    let (idr, odr) = (e.num_or("idr", idl)?, e.num_or("odr", odl)?);
    if idl != idr || odl != odr {
        warn.add(
            "tapered elements replaced by uniform ones of the mean inner and outer diameters",
            &e.tag,
        );
    }
    Ok(Shaft {
        n: e.node("n")?,
        tag: e.tag.clone(),
        length: e.num("L")?,
        od: 0.5 * (odl + odr),
        id: 0.5 * (idl + idr),
        material: read_material(e)?,
        alpha: e.num_or("alpha", 0.0)?,
        beta: e.num_or("beta", 0.0)?,
    })
}

/// Warnings grouped by kind: one line per kind listing the elements.
#[derive(Default)]
struct Warnings(BTreeMap<String, Vec<String>>);

impl Warnings {
    fn add(&mut self, what: &str, tag: &str) {
        self.0
            .entry(what.to_string())
            .or_default()
            .push(tag.to_string());
    }

    fn lines(self) -> Vec<String> {
        self.0
            .into_iter()
            .map(|(what, tags)| format!("{what}: {}", tags.join(", ")))
            .collect()
    }
}

/// Interns materials by value; equal names with different values get a suffix.
fn material_index(materials: &mut Vec<Material>, m: &Material) -> usize {
    if let Some(i) = materials
        .iter()
        .position(|x| x.e == m.e && x.g == m.g && x.rho == m.rho && x.name.starts_with(&m.name))
    {
        return i;
    }
    let mut name = m.name.clone();
    let mut k = 2;
    while materials.iter().any(|x| x.name == name) {
        name = format!("{}-{k}", m.name);
        k += 1;
    }
    materials.push(Material { name, ..m.clone() });
    materials.len() - 1
}

/// Several elements on the same n (a sleeve, an impeller hub): one section with the summed
/// area and second moment and stiffness-/mass-weighted material constants.
fn combine_layers(layers: &[Shaft]) -> Result<(f64, f64, Material), RossError> {
    let (mut a, mut i, mut ei, mut ga, mut rho_a) = (0.0, 0.0, 0.0, 0.0, 0.0);
    for l in layers {
        if (l.length - layers[0].length).abs() > 1e-12 * layers[0].length {
            return Err(RossError::Unsupported {
                tag: l.tag.clone(),
                element: "ShaftElement".into(),
                reason: format!(
                    "a layer of element {} with a different length ({} m, not {} m)",
                    l.n, l.length, layers[0].length
                ),
            });
        }
        let (al, il) = (section_area(l.od, l.id), section_inertia(l.od, l.id));
        a += al;
        i += il;
        ei += l.material.e * il;
        ga += l.material.g * al;
        rho_a += l.material.rho * al;
    }
    // Annulus with area a and second moment i: od² + id² = 16 i/a, od² − id² = 4 a/π.
    let (s, d) = (16.0 * i / a, 4.0 * a / std::f64::consts::PI);
    let od = (0.5 * (s + d)).sqrt();
    // A solid section leaves only rounding in s − d.
    let id = if s - d <= 1e-9 * s {
        0.0
    } else {
        (0.5 * (s - d)).sqrt()
    };
    let names: Vec<&str> = layers.iter().map(|l| l.material.name.as_str()).collect();
    let material = Material {
        name: format!("layered({})", names.join("+")),
        e: ei / i,
        g: ga / a,
        rho: rho_a / a,
    };
    Ok((od, id, material))
}

fn split_entries(root: &Table) -> Result<(Vec<Entry<'_>>, Option<String>), RossError> {
    let mut entries = Vec::new();
    let mut name = None;
    for (key, v) in root {
        match (key.as_str(), v) {
            ("ross_version", _) => {}
            ("parameters", Value::Table(p)) => {
                if let Some(Value::String(tag)) = p.get("tag") {
                    name = Some(tag.clone());
                }
            }
            (_, Value::Table(t)) => {
                let (class, rest) = key.split_once('_').unwrap_or((key.as_str(), ""));
                let tag = match t.get("tag") {
                    Some(Value::String(s)) => s.clone(),
                    _ => rest.to_string(),
                };
                entries.push(Entry {
                    name: key,
                    class,
                    tag,
                    t,
                });
            }
            _ => {
                return Err(RossError::Corrupt {
                    entry: key.clone(),
                    message: "expected an element table `<Class>_<tag>`".into(),
                })
            }
        }
    }
    Ok((entries, name))
}

/// Reads a ROSS 2.x rotor file (`Rotor.save`) into a rotorlab model named `default_name`
/// (unless the file's `[parameters]` has a `tag`).
pub fn import_ross(src: &str, default_name: &str) -> Result<Imported, RossError> {
    let root: Table = toml::from_str(src).map_err(|e| RossError::Syntax {
        message: e.to_string().trim().to_string(),
    })?;
    if !root.contains_key("ross_version") && !root.contains_key("parameters") {
        return Err(RossError::Corrupt {
            entry: "file".into(),
            message: "no `ross_version` or `[parameters]`: not a rotor saved by ROSS".into(),
        });
    }
    let (entries, name) = split_entries(&root)?;
    let mut warn = Warnings::default();
    let mut shafts = Vec::new();
    let mut others = Vec::new();
    for e in &entries {
        match e.class {
            "ShaftElement" => shafts.push(read_shaft(e, &mut warn)?),
            "DiskElement" | "BearingElement" | "SealElement" | "PointMass" => others.push(e),
            "MagneticBearingElement" => {
                return Err(e.unsupported(
                    "a magnetic bearing: its feedback dynamics has no linear-support equivalent in rotorlab",
                ))
            }
            other => {
                return Err(e.unsupported(format!(
                    "ROSS element class `{other}` has no rotorlab counterpart (rotorlab models shafts, disks, point masses and linear bearings/seals)"
                )))
            }
        }
    }
    if shafts.is_empty() {
        return Err(RossError::Corrupt {
            entry: "file".into(),
            message: "no ShaftElement".into(),
        });
    }
    shafts.sort_by_key(|s| s.n);
    let mut materials = Vec::new();
    let mut segments = Vec::new();
    let mut groups: Vec<Vec<Shaft>> = Vec::new();
    for s in shafts {
        match groups.last_mut() {
            Some(g) if g[0].n == s.n => g.push(s),
            _ => groups.push(vec![s]),
        }
    }
    for (k, g) in groups.iter().enumerate() {
        if g[0].n != k {
            return Err(RossError::Unsupported {
                tag: g[0].tag.clone(),
                element: "ShaftElement".into(),
                reason: format!(
                    "element numbers jump from {} to {}: a second (e.g. coaxial) shaft; rotorlab models one shaft",
                    k as i64 - 1,
                    g[0].n
                ),
            });
        }
        let (od, id, material) = if g.len() == 1 {
            (g[0].od, g[0].id, g[0].material.clone())
        } else {
            let tags: Vec<&str> = g.iter().map(|s| s.tag.as_str()).collect();
            warn.add(
                "layered elements combined into one equivalent section (sum of A and I; EI-, GA- and ρA-weighted material)",
                &tags.join(" + "),
            );
            combine_layers(g)?
        };
        segments.push(ShaftSegment {
            length: g[0].length,
            od,
            id,
            material: material_index(&mut materials, &material),
            n: 1,
        });
    }
    // Materials by name, as a model file lists them (so that writing the model and reading
    // it back is the identity).
    let mut order: Vec<usize> = (0..materials.len()).collect();
    order.sort_by(|&a, &b| materials[a].name.cmp(&materials[b].name));
    let mut rank = vec![0; materials.len()];
    for (r, &i) in order.iter().enumerate() {
        rank[i] = r;
    }
    for s in &mut segments {
        s.material = rank[s.material];
    }
    let materials: Vec<Material> = order.iter().map(|&i| materials[i].clone()).collect();
    let damping = shaft_damping(&groups, &mut warn, &others)?;
    let n_nodes = segments.len() + 1;
    let mut disks = Vec::new();
    let mut supports = Vec::new();
    for e in others {
        let node = e.node("n")?;
        if node >= n_nodes {
            return Err(e.unsupported(format!(
                "node {node} is not on the shaft (nodes 0..={}): support-structure nodes are not modelled",
                n_nodes - 1
            )));
        }
        match e.class {
            "DiskElement" => {
                e.check_keys(&["n", "m", "Id", "Ip", "tag", "scale_factor", "color"])?;
                disks.push(Disk {
                    name: e.tag.clone(),
                    node,
                    mass: e.num("m")?,
                    polar_inertia: e.num("Ip")?,
                    diametral_inertia: e.num("Id")?,
                });
            }
            "PointMass" => disks.push(point_mass(e, node, &mut warn)?),
            _ => supports.push(Support {
                name: e.tag.clone(),
                node,
                kind: bearing(e, &mut warn)?,
            }),
        }
    }
    let model = RotorModel {
        name: name.unwrap_or_else(|| default_name.to_string()),
        description: "imported from ROSS".into(),
        materials,
        segments,
        disks,
        supports,
        end_load: EndLoad {
            node: n_nodes - 1,
            direction_deg: 90.0,
            magnitude: 0.0,
        },
        gravity: true,
        damping,
    };
    model.validate()?;
    Ok(Imported {
        model,
        warnings: warn.lines(),
    })
}

fn shaft_damping(
    groups: &[Vec<Shaft>],
    warn: &mut Warnings,
    others: &[&Entry<'_>],
) -> Result<StructuralDamping, RossError> {
    let first = &groups[0][0];
    for s in groups.iter().flatten() {
        if s.alpha != first.alpha || s.beta != first.beta {
            return Err(RossError::Unsupported {
                tag: s.tag.clone(),
                element: "ShaftElement".into(),
                reason: format!(
                    "proportional damping (α, β) = ({}, {}) differs from `{}`'s ({}, {}): rotorlab has one Rayleigh damping for the whole shaft",
                    s.alpha, s.beta, first.tag, first.alpha, first.beta
                ),
            });
        }
    }
    if first.alpha == 0.0 && first.beta == 0.0 {
        return Ok(StructuralDamping::None);
    }
    if first.alpha != 0.0
        && others
            .iter()
            .any(|e| e.class == "DiskElement" || e.class == "PointMass")
    {
        warn.add(
            "α of the shaft elements' damping applied to the whole mass matrix, disks included (ROSS: the shaft elements only)",
            "all shaft elements",
        );
    }
    Ok(StructuralDamping::Rayleigh {
        alpha_m: first.alpha,
        beta_k: first.beta,
    })
}

fn point_mass(e: &Entry<'_>, node: usize, warn: &mut Warnings) -> Result<Disk, RossError> {
    e.check_keys(&["n", "m", "mx", "my", "mz", "tag", "scale_factor", "color"])?;
    let m = e.num_or("m", 0.0)?;
    let mx = e.num_or("mx", m)?;
    let my = e.num_or("my", m)?;
    if mx != my {
        return Err(e.unsupported(format!(
            "anisotropic point mass (mx = {mx}, my = {my} kg): rotorlab's masses are isotropic"
        )));
    }
    if e.num_or("mz", mx)? != mx {
        warn.add(
            "axial mass mz of point masses dropped (lateral model)",
            &e.tag,
        );
    }
    Ok(Disk {
        name: e.tag.clone(),
        node,
        mass: mx,
        polar_inertia: 0.0,
        diametral_inertia: 0.0,
    })
}

fn bearing(e: &Entry<'_>, warn: &mut Warnings) -> Result<SupportKind, RossError> {
    e.check_keys(&BEARING_KEYS)?;
    if let Some(v) = e.get("n_link") {
        if number(v).is_some() {
            return Err(e.unsupported(
                "it links the shaft to another node (`n_link`: a support structure or a second shaft); rotorlab supports act between shaft and ground",
            ));
        }
    }
    for key in ["mxx", "mxy", "myx", "myy"] {
        if e.series(key)?.iter().any(|&v| v != 0.0) {
            return Err(e.unsupported(format!(
                "added-mass coefficient `{key}` ≠ 0: rotorlab supports carry stiffness and damping only"
            )));
        }
    }
    for key in ["kzz", "czz", "mzz"] {
        if e.series(key)?.iter().any(|&v| v != 0.0) {
            warn.add(
                "axial coefficients kzz, czz, mzz dropped (lateral model)",
                &e.tag,
            );
            break;
        }
    }
    let keys = ["kxx", "kxy", "kyx", "kyy", "cxx", "cxy", "cyx", "cyy"];
    let cols: Vec<Vec<f64>> = keys.iter().map(|k| e.series(k)).collect::<Result<_, _>>()?;
    let freq = match e.get("frequency") {
        None => None,
        Some(_) => Some(e.series("frequency")?),
    };
    let n = cols.iter().map(Vec::len).max().unwrap_or(1);
    let at = |c: &[Vec<f64>], j: usize| {
        let v = |i: usize| if c[i].len() == 1 { c[i][0] } else { c[i][j] };
        ([[v(0), v(1)], [v(2), v(3)]], [[v(4), v(5)], [v(6), v(7)]])
    };
    for (k, c) in keys.iter().zip(&cols) {
        if c.len() != 1 && c.len() != n {
            return Err(e.corrupt(format!("`{k}` has {} values, others {n}", c.len())));
        }
    }
    let freq = match freq {
        None if n > 1 => {
            return Err(e.corrupt(format!(
                "coefficient arrays of {n} values but no `frequency`"
            )))
        }
        Some(f) if f.len() > 1 || n > 1 => f,
        _ => {
            let (k, c) = at(&cols, 0);
            return Ok(SupportKind::Linear(LinearSupport { k, c }));
        }
    };
    if freq.len() != n && n != 1 {
        return Err(e.corrupt(format!(
            "{} frequencies but {n} coefficient values",
            freq.len()
        )));
    }
    // Sort by frequency (ROSS accepts any order).
    let mut order: Vec<usize> = (0..freq.len()).collect();
    order.sort_by(|&a, &b| freq[a].total_cmp(&freq[b]));
    let (mut k, mut c) = (Vec::new(), Vec::new());
    for &j in &order {
        let (kj, cj) = at(&cols, j);
        k.push(kj);
        c.push(cj);
    }
    if freq.len() >= 3 {
        warn.add(
            "coefficient tables interpolated linearly between their frequencies (ROSS fits a spline)",
            &e.tag,
        );
    }
    Ok(SupportKind::Tabulated(TabulatedSupport {
        speeds_rad_s: order.iter().map(|&j| freq[j]).collect(),
        k,
        c,
    }))
}
