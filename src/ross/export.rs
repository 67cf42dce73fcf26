//! [`RotorModel`] → ROSS 2.x TOML (`Rotor.load` reads it back).
//!
//! Each segment of n elements becomes n `ShaftElement`s of length L/n (Cowper shear,
//! rotary inertia and gyroscopic terms on, as rotorlab's element); Rayleigh damping becomes
//! every element's (α, β) and a loss factor η at f_ref the equivalent β = η/(2π f_ref)
//! (the same C_s, docs/model-format.md); disks keep m, I_d, I_p; linear supports become
//! `BearingElement`s with one-entry coefficient arrays, tabulated ones arrays over
//! `frequency` (rad/s). Pinned supports become 1e12 N/m bearings (ROSS has no rigid
//! support; warning); journal bearings cannot be exported (their coefficients come from
//! the coupled equilibrium); the end load is not part of a ROSS rotor (warning if ≠ 0).

use std::collections::BTreeSet;

use toml::{Table, Value};

use super::error::RossError;
use crate::rotor::{RotorModel, StructuralDamping, SupportKind};

/// Stiffness (N/m) standing for a pinned support in the exported ROSS file.
pub const PINNED_STIFFNESS: f64 = 1e12;

/// A ROSS file and what was approximated.
#[derive(Debug, Clone, PartialEq)]
pub struct Exported {
    /// The TOML text (ROSS `Rotor.save` layout).
    pub toml: String,
    /// One line per approximation.
    pub warnings: Vec<String>,
}

type Coeff2 = [[f64; 2]; 2];

fn floats(v: impl IntoIterator<Item = f64>) -> Value {
    Value::Array(v.into_iter().map(Value::Float).collect())
}

fn insert(t: &mut Table, k: &str, v: Value) {
    t.insert(k.to_string(), v);
}

/// A unique table name `<class>_<tag>` (tags may repeat in a rotorlab model).
fn unique(used: &mut BTreeSet<String>, class: &str, tag: &str) -> (String, String) {
    let mut t = tag.to_string();
    let mut k = 2;
    while used.contains(&format!("{class}_{t}")) {
        t = format!("{tag} ({k})");
        k += 1;
    }
    used.insert(format!("{class}_{t}"));
    (format!("{class}_{t}"), t)
}

fn bearing_table(
    node: usize,
    tag: &str,
    freq: Option<&[f64]>,
    k: &[Coeff2],
    c: &[Coeff2],
) -> Table {
    let mut t = Table::new();
    insert(&mut t, "n", Value::Integer(node as i64));
    let names = [["kxx", "kxy"], ["kyx", "kyy"]];
    let cnames = [["cxx", "cxy"], ["cyx", "cyy"]];
    for a in 0..2 {
        for b in 0..2 {
            insert(&mut t, names[a][b], floats(k.iter().map(|m| m[a][b])));
            insert(&mut t, cnames[a][b], floats(c.iter().map(|m| m[a][b])));
        }
    }
    let zeros = || floats(k.iter().map(|_| 0.0));
    for key in ["kzz", "czz", "mxx", "mxy", "myx", "myy", "mzz"] {
        insert(&mut t, key, zeros());
    }
    if let Some(f) = freq {
        insert(&mut t, "frequency", floats(f.iter().copied()));
    }
    insert(&mut t, "tag", Value::String(tag.into()));
    insert(&mut t, "scale_factor", Value::Integer(1));
    insert(&mut t, "color", Value::String("#355d7a".into()));
    t
}

/// Writes `model` as a ROSS 2.x rotor file.
pub fn export_ross(model: &RotorModel) -> Result<Exported, RossError> {
    model.validate()?;
    let mut warnings = Vec::new();
    let mut root = Table::new();
    insert(&mut root, "ross_version", Value::String("2.3.0".into()));
    let mut params = Table::new();
    if !model.name.is_empty() {
        insert(&mut params, "tag", Value::String(model.name.clone()));
    }
    insert(&mut root, "parameters", Value::Table(params));
    let (alpha, beta) = match model.damping {
        StructuralDamping::None => (0.0, 0.0),
        StructuralDamping::Rayleigh { alpha_m, beta_k } => {
            if alpha_m != 0.0 && !model.disks.is_empty() {
                warnings.push("α_M exported as the shaft elements' α: ROSS does not apply it to the disks' mass".to_string());
            }
            (alpha_m, beta_k)
        }
        StructuralDamping::LossFactor { eta, reference_hz } => {
            (0.0, eta / (std::f64::consts::TAU * reference_hz))
        }
    };
    let mut used = BTreeSet::new();
    let mut index = 0usize;
    for s in &model.segments {
        let m = &model.materials[s.material];
        for _ in 0..s.n {
            let (key, tag) = unique(&mut used, "ShaftElement", &format!("Shaft Element {index}"));
            let mut t = Table::new();
            insert(&mut t, "L", Value::Float(s.length / s.n as f64));
            for k in ["idl", "idr"] {
                insert(&mut t, k, Value::Float(s.id));
            }
            for k in ["odl", "odr"] {
                insert(&mut t, k, Value::Float(s.od));
            }
            insert(&mut t, "n", Value::Integer(index as i64));
            insert(&mut t, "axial_force", Value::Integer(0));
            insert(&mut t, "torque", Value::Integer(0));
            for k in ["shear_effects", "rotary_inertia", "gyroscopic"] {
                insert(&mut t, k, Value::Boolean(true));
            }
            insert(&mut t, "shear_method_calc", Value::String("cowper".into()));
            insert(&mut t, "tag", Value::String(tag));
            insert(&mut t, "alpha", Value::Float(alpha));
            insert(&mut t, "beta", Value::Float(beta));
            let mut mat = Table::new();
            insert(&mut mat, "name", Value::String(m.name.clone()));
            insert(&mut mat, "rho", Value::Float(m.rho));
            insert(&mut mat, "E", Value::Float(m.e));
            insert(&mut mat, "G_s", Value::Float(m.g));
            insert(&mut mat, "color", Value::String("#525252".into()));
            insert(&mut t, "material", Value::Table(mat));
            insert(&mut root, &key, Value::Table(t));
            index += 1;
        }
    }
    for d in &model.disks {
        let (key, tag) = unique(&mut used, "DiskElement", &d.name);
        let mut t = Table::new();
        insert(&mut t, "n", Value::Integer(d.node as i64));
        insert(&mut t, "m", Value::Float(d.mass));
        insert(&mut t, "Id", Value::Float(d.diametral_inertia));
        insert(&mut t, "Ip", Value::Float(d.polar_inertia));
        insert(&mut t, "tag", Value::String(tag));
        insert(&mut t, "scale_factor", Value::Float(1.0));
        insert(&mut t, "color", Value::String("Firebrick".into()));
        insert(&mut root, &key, Value::Table(t));
    }
    for s in &model.supports {
        let (key, tag) = unique(&mut used, "BearingElement", &s.name);
        let t = match &s.kind {
            SupportKind::Linear(l) => bearing_table(s.node, &tag, None, &[l.k], &[l.c]),
            SupportKind::Tabulated(tab) => {
                bearing_table(s.node, &tag, Some(tab.speeds_rad_s.as_slice()), &tab.k, &tab.c)
            }
            SupportKind::Pinned => {
                warnings.push(format!(
                    "pinned support `{}` exported as a {PINNED_STIFFNESS:e} N/m bearing (ROSS has no rigid support)",
                    s.name
                ));
                let k = [[PINNED_STIFFNESS, 0.0], [0.0, PINNED_STIFFNESS]];
                bearing_table(s.node, &tag, None, &[k], &[[[0.0; 2]; 2]])
            }
            SupportKind::Journal(_) => {
                return Err(RossError::NotExportable {
                    name: s.name.clone(),
                    reason: "a hydrodynamic journal bearing's coefficients come from rotorlab's coupled equilibrium; replace it by a linear or tabulated support first".into(),
                })
            }
        };
        insert(&mut root, &key, Value::Table(t));
    }
    if model.end_load.magnitude != 0.0 {
        warnings.push(format!(
            "the end load ({} N at node {}) is not part of a ROSS rotor and was left out",
            model.end_load.magnitude, model.end_load.node
        ));
    }
    let mut toml = String::from(
        "# Written by rotorlab export-ross: a ROSS 2.x rotor file (ross.Rotor.load).\n\n",
    );
    toml.push_str(&toml::to_string(&root).expect("a TOML table always serialises"));
    Ok(Exported { toml, warnings })
}
