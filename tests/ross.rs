//! ROSS import and export (issue 15): natural frequencies of ROSS rotors through the import
//! path against ROSS 2.3's own results (tests/fixtures/ross/reference.json, written by
//! tests/fixtures/ross/generate.py), import → export → import identity, and typed errors
//! for corrupt and unsupported files.

use rotorlab::ross::{export_ross, import_ross, RossError};
use rotorlab::rotor::{modal_analysis, Assembly, ModalMethod, RotorModel, SupportKind};
use serde_json::Value;

const REFERENCE: &str = include_str!("fixtures/ross/reference.json");
const ROTOR_EXAMPLE: &str = include_str!("fixtures/ross/rotor_example.toml");
const TABULATED: &str = include_str!("fixtures/ross/tabulated_bearings.toml");
const COMPRESSOR: &str = include_str!("fixtures/ross/compressor_example.toml");
const COAX: &str = include_str!("fixtures/ross/coaxrotor_example.toml");
const AMB: &str = include_str!("fixtures/ross/rotor_amb_example.toml");

fn fixture(name: &str) -> &'static str {
    match name {
        "rotor_example" => ROTOR_EXAMPLE,
        "tabulated_bearings" => TABULATED,
        "friswell_5_9_1" => include_str!("fixtures/ross/friswell_5_9_1.toml"),
        "friswell_5_9_2" => include_str!("fixtures/ross/friswell_5_9_2.toml"),
        "friswell_5_9_4" => include_str!("fixtures/ross/friswell_5_9_4.toml"),
        "friswell_5_9_5" => include_str!("fixtures/ross/friswell_5_9_5.toml"),
        "compressor_example" => COMPRESSOR,
        other => panic!("no fixture {other}"),
    }
}

fn reference(name: &str) -> Value {
    let all: Value = serde_json::from_str(REFERENCE).expect("reference.json");
    all["fixtures"][name].clone()
}

/// Largest relative error of rotorlab's lowest lateral modes (damped frequency) and the
/// largest absolute log-decrement difference, against ROSS at every reference speed.
fn compare_with_ross(name: &str) -> (f64, f64) {
    let model = import_ross(fixture(name), name).expect("import").model;
    let asm = Assembly::new(&model).expect("assembly");
    let r = reference(name);
    let (mut worst_f, mut worst_ld) = (0.0f64, 0.0f64);
    for (w, modes) in r["speeds_rad_s"]
        .as_array()
        .unwrap()
        .iter()
        .zip(r["modes"].as_array().unwrap())
    {
        let w = w.as_f64().unwrap();
        let ours: Vec<_> = modal_analysis(&asm, w, &[], ModalMethod::Full)
            .expect("modal")
            .modes
            .into_iter()
            .filter(|m| !m.rigid_body)
            .collect();
        for (j, m) in modes.as_array().unwrap().iter().enumerate() {
            let wd = m["wd"].as_f64().unwrap();
            let f = ours[j].frequency_hz * std::f64::consts::TAU;
            let rel = (f - wd).abs() / wd;
            let ld = (ours[j].log_dec.unwrap_or(0.0) - m["log_dec"].as_f64().unwrap()).abs();
            println!("{name} Ω = {w:.1} rad/s mode {j}: ROSS {wd:.4} rotorlab {f:.4} rad/s ({rel:.2e}), Δδ = {ld:.1e}");
            worst_f = worst_f.max(rel);
            worst_ld = worst_ld.max(ld);
        }
    }
    (worst_f, worst_ld)
}

#[test]
fn rotor_example_frequencies_match_ross_within_a_tenth_of_a_percent() {
    let (f, ld) = compare_with_ross("rotor_example");
    assert!(f < 1e-3, "worst relative frequency error {f:.2e}");
    assert!(ld < 1e-3, "log decrement {ld:.2e}");
}

#[test]
fn speed_dependent_bearing_tables_match_ross_within_a_tenth_of_a_percent() {
    let (f, ld) = compare_with_ross("tabulated_bearings");
    assert!(f < 1e-3, "worst relative frequency error {f:.2e}");
    assert!(ld < 1e-3, "log decrement {ld:.2e}");
}

#[test]
fn friswell_examples_match_ross_at_0_and_4000_rpm_within_a_tenth_of_a_percent() {
    for name in [
        "friswell_5_9_1",
        "friswell_5_9_2",
        "friswell_5_9_4",
        "friswell_5_9_5",
    ] {
        let (f, ld) = compare_with_ross(name);
        assert!(f < 1e-3, "{name}: worst relative frequency error {f:.2e}");
        assert!(ld < 1e-3, "{name}: log decrement {ld:.2e}");
    }
}

#[test]
fn rotor_example_imports_as_six_elements_two_disks_two_bearings() {
    let imp = import_ross(ROTOR_EXAMPLE, "rotor_example").unwrap();
    let m = &imp.model;
    assert!(imp.warnings.is_empty(), "{:?}", imp.warnings);
    assert_eq!(m.segments.len(), 6);
    assert_eq!(m.n_nodes(), 7);
    assert_eq!(m.disks.len(), 2);
    assert_eq!(m.disks[0].node, 2);
    assert!((m.disks[0].mass - 32.58972765304033).abs() < 1e-12);
    assert_eq!(m.supports.len(), 2);
    let SupportKind::Linear(l) = &m.supports[1].kind else {
        panic!("a constant bearing is a linear support")
    };
    assert_eq!(l.k, [[1e6, 0.0], [0.0, 8e5]]);
    assert_eq!(m.supports[1].node, 6);
    assert_eq!(m.materials.len(), 1);
}

#[test]
fn import_then_export_then_import_is_the_identity() {
    for name in [
        "rotor_example",
        "tabulated_bearings",
        "friswell_5_9_4",
        "friswell_5_9_5",
        "compressor_example",
    ] {
        let first = import_ross(fixture(name), name).unwrap().model;
        let exported = export_ross(&first).unwrap();
        let second = import_ross(&exported.toml, "other name").unwrap().model;
        assert_eq!(second, first, "{name}");
        // And through rotorlab's own model file.
        let reread = RotorModel::from_toml_str(&first.to_toml_string()).unwrap();
        assert_eq!(reread, first, "{name} (model file)");
    }
}

#[test]
fn compressor_example_imports_with_layered_sections_and_seal_tables_flagged() {
    let imp = import_ross(COMPRESSOR, "compressor").unwrap();
    assert_eq!(imp.model.n_nodes(), 56);
    assert_eq!(imp.model.disks.len(), 7);
    assert_eq!(imp.model.supports.len(), 14);
    let tables = imp
        .model
        .supports
        .iter()
        .filter(|s| matches!(s.kind, SupportKind::Tabulated(_)))
        .count();
    assert_eq!(tables, 14, "bearings and seals are tables over frequency");
    let w = imp.warnings.join("\n");
    assert!(w.contains("layered elements"), "{w}");
    assert!(w.contains("interpolated linearly"), "{w}");
}

fn unsupported_tag(r: Result<rotorlab::ross::Imported, RossError>) -> (String, String) {
    match r {
        Err(RossError::Unsupported { tag, reason, .. }) => (tag, reason),
        other => panic!("expected Unsupported, got {other:?}"),
    }
}

#[test]
fn magnetic_bearings_are_refused_naming_the_bearing() {
    let (tag, reason) = unsupported_tag(import_ross(AMB, "amb"));
    assert!(tag.starts_with("Magnetic Bearing"), "{tag}");
    assert!(reason.contains("magnetic bearing"), "{reason}");
}

#[test]
fn coaxial_rotors_are_refused_naming_the_element() {
    let (tag, reason) = unsupported_tag(import_ross(COAX, "coax"));
    assert!(!tag.is_empty());
    assert!(
        reason.contains("second") || reason.contains("links"),
        "{reason}"
    );
}

#[test]
fn unsupported_element_data_give_typed_errors_naming_the_tag() {
    let cases = [
        // Euler–Bernoulli element.
        (
            ROTOR_EXAMPLE.replacen("shear_effects = true", "shear_effects = false", 1),
            "Shaft Element 0",
            "shear_effects",
        ),
        // Added mass in a bearing.
        (
            ROTOR_EXAMPLE.replacen("mxx = [ 0,]", "mxx = [ 3.0,]", 1),
            "Bearing 0",
            "added-mass",
        ),
        // Axial force (geometric stiffness).
        (
            ROTOR_EXAMPLE.replacen("axial_force = 0", "axial_force = 1000.0", 1),
            "Shaft Element 0",
            "axial",
        ),
        // A tilting-pad bearing (a ROSS class rotorlab lacks).
        (
            ROTOR_EXAMPLE.replace(
                "[\"BearingElement_Bearing 1\"]",
                "[\"TiltingPad_Bearing 1\"]",
            ),
            "Bearing 1",
            "TiltingPad",
        ),
        // A bearing linked to a support-structure node.
        (
            ROTOR_EXAMPLE.replacen("n = 6\nscale_factor", "n = 6\nn_link = 7\nscale_factor", 1),
            "Bearing 1",
            "n_link",
        ),
    ];
    for (src, want_tag, want) in cases {
        let (tag, reason) = unsupported_tag(import_ross(&src, "x"));
        assert_eq!(tag, want_tag);
        assert!(reason.contains(want), "{reason}");
    }
}

#[test]
fn corrupt_files_give_typed_errors() {
    assert!(matches!(
        import_ross("this is = = not toml", "x"),
        Err(RossError::Syntax { .. })
    ));
    assert!(matches!(
        import_ross(rotorlab::rotor::DEFAULT_RIG_TOML, "x"),
        Err(RossError::Corrupt { .. })
    ));
    assert!(matches!(
        import_ross("ross_version = \"2.3.0\"\n[parameters]\n", "x"),
        Err(RossError::Corrupt { .. })
    ));
    match import_ross(&ROTOR_EXAMPLE.replacen("L = 0.25\n", "", 1), "x") {
        Err(RossError::Corrupt { entry, message }) => {
            assert!(entry.starts_with("ShaftElement_"), "{entry}");
            assert!(message.contains("`L`"), "{message}");
        }
        other => panic!("{other:?}"),
    }
    match import_ross(
        &ROTOR_EXAMPLE.replacen("m = 32.58972765304033", "m = \"heavy\"", 1),
        "x",
    ) {
        Err(RossError::Corrupt { entry, .. }) => assert!(entry.contains("Disk 0"), "{entry}"),
        other => panic!("{other:?}"),
    }
    // A disk that is not a rigid body is rejected by the model's own rules.
    assert!(matches!(
        import_ross(
            &ROTOR_EXAMPLE.replacen("Ip = 0.32956362089137037", "Ip = 3.0", 1),
            "x"
        ),
        Err(RossError::Invalid(_))
    ));
}

#[test]
fn truncated_files_never_panic() {
    let bytes = ROTOR_EXAMPLE.as_bytes();
    for cut in (0..bytes.len()).step_by(11) {
        if let Ok(s) = std::str::from_utf8(&bytes[..cut]) {
            let _ = import_ross(s, "cut");
        }
    }
}

#[test]
fn journal_bearings_cannot_be_exported_and_pinned_supports_warn() {
    let rig = RotorModel::default_rig();
    assert!(matches!(
        export_ross(&rig),
        Err(RossError::NotExportable { .. })
    ));
    let mut m = import_ross(ROTOR_EXAMPLE, "r").unwrap().model;
    m.supports[0].kind = SupportKind::Pinned;
    let e = export_ross(&m).unwrap();
    assert!(e.warnings.iter().any(|w| w.contains("pinned")));
}

#[test]
fn the_cli_converts_both_ways() {
    let dir = std::env::temp_dir().join(format!("rotorlab-ross-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let ross_in = dir.join("rotor_example.toml");
    std::fs::write(&ross_in, ROTOR_EXAMPLE).unwrap();
    let model_out = dir.join("model.toml");
    let bin = env!("CARGO_BIN_EXE_rotorlab");
    let st = std::process::Command::new(bin)
        .args(["import-ross", ross_in.to_str().unwrap(), "--out"])
        .arg(&model_out)
        .status()
        .unwrap();
    assert!(st.success());
    let model = RotorModel::from_toml_str(&std::fs::read_to_string(&model_out).unwrap()).unwrap();
    assert_eq!(
        model,
        import_ross(ROTOR_EXAMPLE, "rotor_example").unwrap().model
    );
    let ross_out = dir.join("back.toml");
    let st = std::process::Command::new(bin)
        .args(["export-ross", model_out.to_str().unwrap(), "--out"])
        .arg(&ross_out)
        .status()
        .unwrap();
    assert!(st.success());
    let again = import_ross(&std::fs::read_to_string(&ross_out).unwrap(), "x").unwrap();
    assert_eq!(again.model, model);
    let bad = std::process::Command::new(bin)
        .args(["import-ross", "tests/fixtures/ross/rotor_amb_example.toml"])
        .output()
        .unwrap();
    assert_eq!(bad.status.code(), Some(2));
    let msg = String::from_utf8_lossy(&bad.stderr);
    assert!(msg.contains("Magnetic Bearing 0"), "{msg}");
    std::fs::remove_dir_all(&dir).ok();
}
