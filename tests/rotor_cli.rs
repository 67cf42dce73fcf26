#![cfg(not(target_arch = "wasm32"))]
//! `rotorlab modal` end to end (docs/cli.md).

use rotorlab::rotor::{modal_analysis, Assembly, ModalMethod, RotorModel, SupportCoefficients};

fn rotorlab(args: &[&str]) -> std::process::Output {
    std::process::Command::new(env!("CARGO_BIN_EXE_rotorlab"))
        .args(args)
        .output()
        .expect("runs the binary")
}

fn temp_file(tag: &str, contents: &str) -> std::path::PathBuf {
    let p = std::env::temp_dir().join(format!("rotorlab-modal-{tag}-{}.toml", std::process::id()));
    std::fs::write(&p, contents).unwrap();
    p
}

const RIG: &str = concat!(
    env!("CARGO_MANIFEST_DIR"),
    "/rigs/three-disk-four-support.toml"
);

#[test]
fn modal_json_on_the_default_rig_matches_the_library() {
    let out = rotorlab(&[
        "modal",
        "--model",
        RIG,
        "--speed-rpm",
        "3000",
        "--journal-stiffness",
        "3e6",
        "--journal-damping",
        "300",
        "--modes",
        "6",
        "--json",
    ]);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let v: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    let modes = v["modes"].as_array().unwrap();
    assert_eq!(modes.len(), 6);
    for m in modes {
        let w = m["whirl"].as_str().unwrap();
        assert!(["forward", "backward", "mixed"].contains(&w), "{w}");
        assert_eq!(m["rigid_body"], false);
        let zeta = m["damping_ratio"].as_f64().unwrap();
        let f = m["frequency_hz"].as_f64().unwrap();
        let ld = m["log_dec"].as_f64().unwrap();
        // δ = 2π ζ / √(1 − ζ²)
        assert!(
            (ld - 2.0 * std::f64::consts::PI * zeta / (1.0 - zeta * zeta).sqrt()).abs()
                < 1e-9 * ld.abs().max(1e-9)
        );
        assert!(f > 50.0);
    }
    for pair in modes.windows(2) {
        assert!(
            pair[0]["natural_frequency_hz"].as_f64() <= pair[1]["natural_frequency_hz"].as_f64()
        );
    }
    // At speed the first pair is a backward/forward pair of the same mode.
    assert_eq!(modes[0]["whirl"], "backward");
    assert_eq!(modes[1]["whirl"], "forward");
    let asm = Assembly::new(&RotorModel::default_rig()).unwrap();
    let extra: Vec<_> = asm
        .journals
        .iter()
        .map(|j| SupportCoefficients::isotropic(j.node, 3e6, 300.0))
        .collect();
    let lib = modal_analysis(
        &asm,
        100.0 * std::f64::consts::PI,
        &extra,
        ModalMethod::Full,
    )
    .unwrap();
    let f0 = modes[0]["frequency_hz"].as_f64().unwrap();
    assert!((f0 / lib.modes[0].frequency_hz - 1.0).abs() < 1e-12);
}

#[test]
fn modal_refuses_journals_without_a_substitute() {
    let out = rotorlab(&["modal", "--model", RIG, "--speed-rpm", "3000", "--json"]);
    assert_eq!(out.status.code(), Some(2));
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(
        err.contains("--journal-stiffness") && err.contains("J4"),
        "{err}"
    );
}

#[test]
fn modal_reports_rigid_body_modes_of_a_free_shaft() {
    let p = temp_file(
        "free",
        "[materials.steel]\nE = 2.1e11\nnu = 0.3\nrho = 7800\n[[shaft.elements]]\nlength = 1.0\nod = 0.03\nmaterial = \"steel\"\nn = 10\n",
    );
    let out = rotorlab(&[
        "modal",
        "--model",
        p.to_str().unwrap(),
        "--speed-rpm",
        "0",
        "--modes",
        "6",
        "--json",
    ]);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let v: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    let modes = v["modes"].as_array().unwrap();
    let rigid: Vec<bool> = modes
        .iter()
        .map(|m| m["rigid_body"].as_bool().unwrap())
        .collect();
    assert_eq!(rigid, [true, true, true, true, false, false]);
    assert_eq!(modes[0]["frequency_hz"], 0.0);
    std::fs::remove_file(p).ok();
}

#[test]
fn modal_reports_model_errors_with_key_and_line() {
    let p = temp_file(
        "bad",
        "[materials.steel]\nE = 2.1e11\nnu = 0.3\nrho = 7800\n[[shaft.elements]]\nlength = 1.0\nod = 0.03\nmaterial = \"steel\"\nn = 10\n[[supports]]\nnode = 11\ntype = \"linear\"\n",
    );
    let out = rotorlab(&["modal", "--model", p.to_str().unwrap(), "--speed-rpm", "0"]);
    assert_eq!(out.status.code(), Some(2));
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(
        err.contains("line 11") && err.contains("supports[0].node"),
        "{err}"
    );
    std::fs::remove_file(p).ok();
}
