//! Writes a [`RotorModel`] back as a model file (docs/model-format.md): the inverse of
//! [`RotorModel::from_toml_str`] on every model it accepts, so that
//! `from_toml_str(&m.to_toml_string())` reproduces `m` exactly (numbers are written in
//! their shortest round-trip form). Used by `rotorlab import-ross --out`.

use toml::{Table, Value};

use super::model::{RotorModel, StructuralDamping, SupportKind};
use super::support_table::Coeff2;

const K_KEYS: [[&str; 2]; 2] = [["kxx", "kxy"], ["kyx", "kyy"]];
const C_KEYS: [[&str; 2]; 2] = [["cxx", "cxy"], ["cyx", "cyy"]];

fn table(entries: impl IntoIterator<Item = (&'static str, Value)>) -> Table {
    entries
        .into_iter()
        .map(|(k, v)| (k.to_string(), v))
        .collect()
}

fn put_matrix(t: &mut Table, keys: &[[&str; 2]; 2], m: &Coeff2) {
    for a in 0..2 {
        for b in 0..2 {
            t.insert(keys[a][b].into(), Value::Float(m[a][b]));
        }
    }
}

fn put_tables(t: &mut Table, keys: &[[&str; 2]; 2], ms: &[Coeff2]) {
    for a in 0..2 {
        for b in 0..2 {
            let col = ms.iter().map(|m| Value::Float(m[a][b])).collect();
            t.insert(keys[a][b].into(), Value::Array(col));
        }
    }
}

fn node(n: usize) -> Value {
    Value::Integer(n as i64)
}

impl RotorModel {
    /// The model as a TOML model file (docs/model-format.md).
    pub fn to_toml_string(&self) -> String {
        let mut root = Table::new();
        root.insert("name".into(), Value::String(self.name.clone()));
        root.insert(
            "description".into(),
            Value::String(self.description.clone()),
        );
        root.insert("gravity".into(), Value::Boolean(self.gravity));
        let materials: Table = self
            .materials
            .iter()
            .map(|m| {
                let t = table([
                    ("E", Value::Float(m.e)),
                    ("G", Value::Float(m.g)),
                    ("rho", Value::Float(m.rho)),
                ]);
                (m.name.clone(), Value::Table(t))
            })
            .collect();
        root.insert("materials".into(), Value::Table(materials));
        let elements = self
            .segments
            .iter()
            .map(|s| {
                Value::Table(table([
                    ("length", Value::Float(s.length)),
                    ("od", Value::Float(s.od)),
                    ("id", Value::Float(s.id)),
                    (
                        "material",
                        Value::String(self.materials[s.material].name.clone()),
                    ),
                    ("n", Value::Integer(s.n as i64)),
                ]))
            })
            .collect();
        root.insert(
            "shaft".into(),
            Value::Table(table([("elements", Value::Array(elements))])),
        );
        let disks: Vec<Value> = self
            .disks
            .iter()
            .map(|d| {
                Value::Table(table([
                    ("name", Value::String(d.name.clone())),
                    ("node", node(d.node)),
                    ("mass", Value::Float(d.mass)),
                    ("polar_inertia", Value::Float(d.polar_inertia)),
                    ("diametral_inertia", Value::Float(d.diametral_inertia)),
                ]))
            })
            .collect();
        if !disks.is_empty() {
            root.insert("disks".into(), Value::Array(disks));
        }
        let supports: Vec<Value> = self.supports.iter().map(support_table).collect();
        if !supports.is_empty() {
            root.insert("supports".into(), Value::Array(supports));
        }
        root.insert(
            "end_load".into(),
            Value::Table(table([
                ("node", node(self.end_load.node)),
                ("direction_deg", Value::Float(self.end_load.direction_deg)),
                ("magnitude", Value::Float(self.end_load.magnitude)),
            ])),
        );
        match self.damping {
            StructuralDamping::None => {}
            StructuralDamping::Rayleigh { alpha_m, beta_k } => {
                root.insert(
                    "damping".into(),
                    Value::Table(table([
                        ("alpha_m", Value::Float(alpha_m)),
                        ("beta_k", Value::Float(beta_k)),
                    ])),
                );
            }
            StructuralDamping::LossFactor { eta, reference_hz } => {
                root.insert(
                    "damping".into(),
                    Value::Table(table([
                        ("loss_factor", Value::Float(eta)),
                        ("reference_hz", Value::Float(reference_hz)),
                    ])),
                );
            }
        }
        toml::to_string(&root).expect("a TOML table always serialises")
    }
}

fn support_table(s: &super::model::Support) -> Value {
    let mut t = table([
        ("name", Value::String(s.name.clone())),
        ("node", node(s.node)),
    ]);
    let kind = match &s.kind {
        SupportKind::Linear(l) => {
            put_matrix(&mut t, &K_KEYS, &l.k);
            put_matrix(&mut t, &C_KEYS, &l.c);
            "linear"
        }
        SupportKind::Tabulated(tab) => {
            let speeds = tab.speeds_rad_s.iter().map(|&v| Value::Float(v)).collect();
            t.insert("speeds".into(), Value::Array(speeds));
            put_tables(&mut t, &K_KEYS, &tab.k);
            put_tables(&mut t, &C_KEYS, &tab.c);
            "linear"
        }
        SupportKind::Pinned => "pinned",
        SupportKind::Journal(j) => {
            t.insert("diameter".into(), Value::Float(j.diameter));
            t.insert("length".into(), Value::Float(j.length));
            t.insert("clearance".into(), Value::Float(j.clearance));
            t.insert("viscosity".into(), Value::Float(j.viscosity));
            t.insert(
                "cavitation".into(),
                Value::String(j.cavitation.name().into()),
            );
            let grooves = j
                .grooves
                .iter()
                .map(|g| {
                    Value::Array(vec![
                        Value::Float(degrees_of(g.centre_rad)),
                        Value::Float(degrees_of(g.width_rad)),
                    ])
                })
                .collect();
            t.insert("grooves".into(), Value::Array(grooves));
            "journal"
        }
    };
    t.insert("type".into(), Value::String(kind.into()));
    Value::Table(t)
}

/// An angle in rad as the degrees the model file holds, chosen (within a few ULPs of
/// `rad.to_degrees()`) so that the reader's `to_radians` gives `rad` back exactly.
fn degrees_of(rad: f64) -> f64 {
    let d = rad.to_degrees();
    // Neighbouring floats of the same sign are neighbouring bit patterns.
    [0i64, 1, -1, 2, -2]
        .into_iter()
        .map(|ulps| f64::from_bits(d.to_bits().wrapping_add_signed(ulps)))
        .find(|c| c.to_radians() == rad)
        .unwrap_or(d)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_shipped_rig_survives_writing_and_reading_back() {
        for src in [
            crate::rotor::DEFAULT_RIG_TOML,
            include_str!("../../rigs/rig-a.toml"),
            include_str!("../../rigs/candidate-c.toml"),
        ] {
            let m = RotorModel::from_toml_str(src).unwrap();
            let back = RotorModel::from_toml_str(&m.to_toml_string()).unwrap();
            assert_eq!(back, m);
        }
    }

    #[test]
    fn tabulated_and_pinned_supports_survive_writing_and_reading_back() {
        let src = r#"
[materials.steel]
E = 211e9
G = 81.2e9
rho = 7810
[[shaft.elements]]
length = 1.0
od = 0.05
material = "steel"
n = 4
[[supports]]
node = 0
type = "pinned"
[[supports]]
node = 4
type = "linear"
speeds = [0.0, 100.0, 250.0]
kxx = [1e6, 1.1e6, 1.3e6]
kyy = 8e5
kxy = [0.0, 1e4, 3e4]
cxx = 100.0
[damping]
loss_factor = 0.01
reference_hz = 50.0
"#;
        let m = RotorModel::from_toml_str(src).unwrap();
        assert!(matches!(m.supports[0].kind, SupportKind::Pinned));
        let SupportKind::Tabulated(t) = &m.supports[1].kind else {
            panic!("tabulated")
        };
        assert_eq!(t.k[2][0][0], 1.3e6);
        assert_eq!(t.k[1][1][1], 8e5);
        let back = RotorModel::from_toml_str(&m.to_toml_string()).unwrap();
        assert_eq!(back, m);
    }
}
