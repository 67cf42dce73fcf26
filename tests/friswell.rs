//! Textbook rotors (issue 15): Friswell, Penny, Garvey & Lees, *Dynamics of Rotating
//! Machines* (2010), examples 5.9.1, 5.9.2, 5.9.4 and 5.9.5, written here from the book's
//! stated data as rotorlab model files (not through the ROSS import), against ROSS 2.3's
//! results on the same data (tests/fixtures/ross/reference.json): natural frequencies and
//! log decrements at 0 and 4000 rpm, synchronous critical speeds and the unbalance response
//! of 5.9.5; plus Campbell diagrams and critical speeds on linear (and tabulated) supports,
//! pinned supports and Rayleigh damping. Tolerances: docs/validation.md.

use rotorlab::dynamics::{
    campbell, rpm_to_rad_s, unbalance_response, CampbellOptions, DynamicModel, Unbalance,
    WithSupportTables,
};
use rotorlab::limits::MAX_SUPPORT_STIFFNESS_RATIO;
use rotorlab::ross::import_ross;
use rotorlab::rotor::{modal_analysis, Assembly, ModalMethod, RotorModel};
use serde_json::Value;

const REFERENCE: &str = include_str!("fixtures/ross/reference.json");

/// The book's rotor: a 1.5 m steel shaft of 50 mm diameter in six elements, disks of 70 mm
/// width and 0.28 m / 0.35 m diameter (bore 50 mm) at 0.5 m and 1.0 m, identical bearings
/// at both ends.
fn book_rotor(bearing: &str) -> RotorModel {
    let src = format!(
        r#"
name = "Friswell et al. 2010, section 5.9"
[materials.steel]
E = 211e9
G = 81.2e9
rho = 7810
[[shaft.elements]]
length = 1.5
od = 0.05
material = "steel"
n = 6
[[disks]]
z = 0.5
od = 0.28
id = 0.05
width = 0.07
material = "steel"
[[disks]]
z = 1.0
od = 0.35
id = 0.05
width = 0.07
material = "steel"
[[supports]]
node = 0
{bearing}
[[supports]]
node = 6
{bearing}
"#
    );
    RotorModel::from_toml_str(&src).expect("book rotor")
}

fn example(name: &str) -> RotorModel {
    book_rotor(match name {
        "friswell_5_9_1" => "type = \"linear\"\nkxx = 1e6\nkyy = 1e6",
        "friswell_5_9_2" => "type = \"linear\"\nkxx = 1e6\nkyy = 0.8e6",
        "friswell_5_9_4" => "type = \"linear\"\nkxx = 1e6\nkyy = 1e6\nkxy = 0.5e6",
        "friswell_5_9_5" => "type = \"linear\"\nkxx = 1e6\nkyy = 1e6\ncxx = 3e3\ncyy = 3e3",
        other => panic!("{other}"),
    })
}

const EXAMPLES: [&str; 4] = [
    "friswell_5_9_1",
    "friswell_5_9_2",
    "friswell_5_9_4",
    "friswell_5_9_5",
];

fn reference(name: &str) -> Value {
    let all: Value = serde_json::from_str(REFERENCE).unwrap();
    all["fixtures"][name].clone()
}

fn floats(v: &Value) -> Vec<f64> {
    v.as_array()
        .unwrap()
        .iter()
        .map(|x| x.as_f64().unwrap())
        .collect()
}

#[test]
fn book_examples_frequencies_and_log_decrements_at_0_and_4000_rpm_match_within_a_tenth_of_a_percent(
) {
    for name in EXAMPLES {
        let asm = Assembly::new(&example(name)).unwrap();
        let r = reference(name);
        for (w, modes) in floats(&r["speeds_rad_s"])
            .into_iter()
            .zip(r["modes"].as_array().unwrap())
        {
            let ours: Vec<_> = modal_analysis(&asm, w, &[], ModalMethod::Full)
                .unwrap()
                .modes
                .into_iter()
                .filter(|m| !m.rigid_body)
                .collect();
            for (j, m) in modes.as_array().unwrap().iter().enumerate() {
                let wd = m["wd"].as_f64().unwrap();
                let f = ours[j].frequency_hz * std::f64::consts::TAU;
                let ld_ross = m["log_dec"].as_f64().unwrap();
                let ld = ours[j].log_dec.unwrap_or(0.0);
                println!(
                    "{name} {:.0} rpm mode {j}: ROSS {wd:.4} rad/s δ {ld_ross:.5}, rotorlab {f:.4} rad/s δ {ld:.5}",
                    w * 30.0 / std::f64::consts::PI
                );
                assert!((f - wd).abs() < 1e-3 * wd, "{name} mode {j} at {w} rad/s");
                assert!(
                    (ld - ld_ross).abs() < 1e-3 * ld_ross.abs().max(1e-2),
                    "{name} mode {j}: log dec {ld} vs {ld_ross}"
                );
            }
        }
    }
}

/// Campbell diagram and synchronous critical speeds of a model on linear supports.
fn criticals_rpm(model: &RotorModel, speeds_rpm: &[f64], full: bool) -> Vec<(f64, f64)> {
    let asm = Assembly::new(model).unwrap();
    let dm = if full {
        DynamicModel::full(&asm)
    } else {
        DynamicModel::craig_bampton(&asm, 8, &[]).unwrap()
    };
    let mut src = WithSupportTables::linear(&asm);
    let c = campbell(&dm, &mut src, speeds_rpm, &CampbellOptions::default()).unwrap();
    let mut out: Vec<(f64, f64)> = c
        .all_criticals()
        .iter()
        .map(|cr| (cr.speed_rpm, cr.residual_rel))
        .collect();
    out.sort_by(|a, b| a.0.total_cmp(&b.0));
    out
}

fn speeds(a: f64, b: f64, n: usize) -> Vec<f64> {
    (0..n)
        .map(|k| a + (b - a) * k as f64 / (n - 1) as f64)
        .collect()
}

#[test]
fn book_examples_critical_speeds_match_ross_and_lie_on_the_1x_line() {
    for name in EXAMPLES {
        let want = floats(&reference(name)["critical_speeds_rad_s"]);
        let got = criticals_rpm(&example(name), &speeds(10.0, 4500.0, 91), false);
        assert_eq!(got.len(), want.len(), "{name}: {got:?} vs {want:?}");
        for ((s, res), w) in got.iter().zip(&want) {
            let ours = rpm_to_rad_s(*s);
            println!(
                "{name}: critical ROSS {w:.4} rotorlab {ours:.4} rad/s, |f − Ω|/Ω = {res:.1e}"
            );
            assert!((ours - w).abs() < 1e-3 * w, "{name}: {ours} vs {w}");
            assert!(*res < 1e-6, "{name}: residual {res}");
        }
    }
}

#[test]
fn spring_supported_rotors_have_critical_speeds_on_the_1x_line_full_and_reduced() {
    let tab = import_ross(
        include_str!("fixtures/ross/tabulated_bearings.toml"),
        "tabulated",
    )
    .unwrap()
    .model;
    let ex = import_ross(include_str!("fixtures/ross/rotor_example.toml"), "ex")
        .unwrap()
        .model;
    let want_ex = floats(&reference("rotor_example")["critical_speeds_rad_s"]);
    for (model, full) in [(&ex, true), (&ex, false), (&tab, true), (&tab, false)] {
        let got = criticals_rpm(model, &speeds(0.0, 4770.0, 50), full);
        assert!(got.len() >= 4, "{got:?}");
        for (_, res) in &got {
            assert!(*res < 1e-6, "residual {res}");
        }
        if std::ptr::eq(model, &ex) {
            for ((s, _), w) in got.iter().zip(&want_ex) {
                assert!((rpm_to_rad_s(*s) - w).abs() < 1e-3 * w);
            }
        }
    }
}

#[test]
fn unbalance_response_of_example_5_9_5_matches_ross() {
    let r = reference("friswell_5_9_5");
    let u = &r["unbalance"];
    let model = example("friswell_5_9_5");
    let asm = Assembly::new(&model).unwrap();
    let dm = DynamicModel::full(&asm);
    let w = floats(&u["speeds_rad_s"]);
    let rpm: Vec<f64> = w.iter().map(|x| x * 30.0 / std::f64::consts::PI).collect();
    let unb = [Unbalance {
        node: 4,
        mass_radius_kg_m: u["magnitude_kg_m"].as_f64().unwrap(),
        phase_deg: 0.0,
    }];
    let mut src = WithSupportTables::linear(&asm);
    let resp = unbalance_response(&dm, &mut src, &rpm, &unb, &[2, 4]).unwrap();
    let mut worst = 0.0f64;
    for n in &resp.nodes {
        for (axis, ours) in [("x", &n.x_amp_m), ("y", &n.y_amp_m)] {
            let theirs = floats(&u["response"][format!("{}{axis}", n.node)]["amplitude_m"]);
            for (k, (a, b)) in ours.iter().zip(&theirs).enumerate() {
                let rel = (a - b).abs() / b;
                if k % 8 == 0 {
                    println!(
                        "node {} {axis} {:.0} rpm: ROSS {b:.4e} rotorlab {a:.4e} m ({rel:.1e})",
                        n.node, rpm[k]
                    );
                }
                worst = worst.max(rel);
            }
        }
    }
    println!("worst relative amplitude difference {worst:.2e}");
    assert!(worst < 5e-3, "{worst}");
}

#[test]
fn pinned_supports_are_the_limit_of_stiff_springs_and_need_no_penalty() {
    let pinned = book_rotor("type = \"pinned\"");
    let a = Assembly::new(&pinned).unwrap();
    // The stiffest spring a model may hold (rotorlab::limits::MAX_SUPPORT_STIFFNESS_RATIO
    // times the shaft's lateral stiffness scale, docs/limits.md): 1e12 N/m is refused on this
    // shaft, ~1e11 N/m is allowed.
    let k = MAX_SUPPORT_STIFFNESS_RATIO * a.shaft_stiffness_scale();
    let stiff = book_rotor(&format!("type = \"linear\"\nkxx = {k:e}\nkyy = {k:e}"));
    let b = Assembly::new(&stiff).unwrap();
    assert!(Assembly::new(&book_rotor("type = \"linear\"\nkxx = 1e12\nkyy = 1e12")).is_err());
    assert_eq!(a.free_dofs().len(), a.n_dof() - 4);
    let fa = modal_analysis(&a, 0.0, &[], ModalMethod::Full)
        .unwrap()
        .modes;
    let fb = modal_analysis(&b, 0.0, &[], ModalMethod::Full)
        .unwrap()
        .modes;
    for j in 0..6 {
        let (x, y) = (fa[j].frequency_hz, fb[j].frequency_hz);
        assert!((x - y).abs() < 1e-4 * x, "mode {j}: {x} vs {y}");
        assert!(!fa[j].rigid_body);
    }
    // The Campbell and critical speeds work on pinned models, full and reduced alike.
    let full = criticals_rpm(&pinned, &speeds(10.0, 4500.0, 46), true);
    let red = criticals_rpm(&pinned, &speeds(10.0, 4500.0, 46), false);
    assert_eq!(full.len(), red.len());
    // With both supports pinned no boundary DOF is retained: the reduced model is the 8
    // lowest fixed-interface modes alone (no residual vectors), measured 7.7e-5 off on the
    // second pair.
    for (p, q) in full.iter().zip(&red) {
        assert!((p.0 - q.0).abs() < 2e-4 * p.0, "{p:?} vs {q:?}");
        assert!(p.1 < 1e-6 && q.1 < 1e-6);
    }
}

#[test]
fn a_simply_supported_uniform_shaft_approaches_the_euler_bernoulli_frequency() {
    // 1.5 m, 50 mm steel shaft on pinned ends, 30 elements: f₁ = (π/L)² √(EI/ρA) / 2π.
    let m = RotorModel::from_toml_str(
        r#"
[materials.steel]
E = 211e9
G = 81.2e9
rho = 7810
[[shaft.elements]]
length = 1.5
od = 0.05
material = "steel"
n = 30
[[supports]]
node = 0
type = "pinned"
[[supports]]
node = 30
type = "pinned"
"#,
    )
    .unwrap();
    let asm = Assembly::new(&m).unwrap();
    let modes = modal_analysis(&asm, 0.0, &[], ModalMethod::Full)
        .unwrap()
        .modes;
    let (e, rho, d, l): (f64, f64, f64, f64) = (211e9, 7810.0, 0.05, 1.5);
    let ei = e * std::f64::consts::PI * d.powi(4) / 64.0;
    let ra = rho * std::f64::consts::PI * d * d / 4.0;
    let f1 = (std::f64::consts::PI / l).powi(2) * (ei / ra).sqrt() / std::f64::consts::TAU;
    // Shear and rotary inertia lower the Timoshenko value slightly (≈ 0.1 % here).
    let rel = (modes[0].frequency_hz - f1) / f1;
    assert!(
        rel < 0.0 && rel > -3e-3,
        "{} vs {f1}: {rel:.2e}",
        modes[0].frequency_hz
    );
}

#[test]
fn rayleigh_damping_gives_the_proportional_damping_ratio() {
    // Pinned, undamped supports, Ω = 0: C = α M + β K is proportional, ζ = α/(2ω) + βω/2.
    let mut m = book_rotor("type = \"pinned\"");
    let (alpha, beta) = (2.0, 1e-5);
    m.damping = rotorlab::rotor::StructuralDamping::Rayleigh {
        alpha_m: alpha,
        beta_k: beta,
    };
    let asm = Assembly::new(&m).unwrap();
    for md in modal_analysis(&asm, 0.0, &[], ModalMethod::Full)
        .unwrap()
        .modes
        .iter()
        .take(6)
    {
        let w = md.natural_frequency_hz * std::f64::consts::TAU;
        let want = alpha / (2.0 * w) + beta * w / 2.0;
        assert!(
            (md.damping_ratio - want).abs() < 1e-9 + 1e-6 * want,
            "{} vs {want}",
            md.damping_ratio
        );
    }
}

fn run_cli(args: &[&str]) -> Value {
    let out = std::process::Command::new(env!("CARGO_BIN_EXE_rotorlab"))
        .args(args)
        .output()
        .unwrap();
    assert!(
        out.status.success(),
        "{args:?}: {}",
        String::from_utf8_lossy(&out.stderr)
    );
    serde_json::from_slice(&out.stdout).unwrap()
}

#[test]
fn the_cli_gives_campbell_unbalance_bode_orbits_and_flags_extrapolation_on_linear_models() {
    let dir = std::env::temp_dir().join(format!("rotorlab-linear-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let ex = dir.join("rotor_example.toml");
    let ex_s = ex.to_str().unwrap();
    let imported = import_ross(include_str!("fixtures/ross/rotor_example.toml"), "ex").unwrap();
    std::fs::write(&ex, imported.model.to_toml_string()).unwrap();
    let c = run_cli(&[
        "campbell",
        "--model",
        ex_s,
        "--speeds",
        "0:500:50",
        "--speed-unit",
        "rad/s",
        "--json",
    ]);
    assert_eq!(c["source"], "linear supports");
    let got = floats(&c["critical_speeds_rad_s"]);
    let want = floats(&reference("rotor_example")["critical_speeds_rad_s"]);
    assert_eq!(got.len(), want.len(), "{got:?}");
    for (g, w) in got.iter().zip(&want) {
        assert!((g - w).abs() < 1e-3 * w, "{g} vs {w}");
    }
    assert!(c["extrapolated_rpm"].as_array().unwrap().is_empty());
    // Unbalance: Bode CSV, SVG plots, orbits at 2500 rpm.
    let csv = dir.join("bode.csv");
    let svg = dir.join("svg");
    let u = run_cli(&[
        "unbalance",
        "--model",
        ex_s,
        "--speeds",
        "100:4000:40",
        "--unbalance",
        "2:1e-4:0",
        "--nodes",
        "2,4",
        "--orbit-speed",
        "2500",
        "--csv",
        csv.to_str().unwrap(),
        "--svg-dir",
        svg.to_str().unwrap(),
        "--json",
    ]);
    let orbits = u["orbits"].as_array().unwrap();
    assert_eq!(orbits.len(), 2);
    for o in orbits {
        assert!(o["major_m"].as_f64().unwrap() >= o["minor_m"].as_f64().unwrap());
        assert_eq!(o["points"].as_array().unwrap().len(), 72);
        assert!(o["whirl"] == "Forward" || o["whirl"] == "Backward");
    }
    let table = std::fs::read_to_string(&csv).unwrap();
    assert!(table.starts_with("speed_rpm,speed_rad_s,node,x_amp_m"));
    assert_eq!(table.lines().count(), 1 + 40 * 2);
    for f in ["bode-amplitude.svg", "bode-phase.svg", "orbits.svg"] {
        let s = std::fs::read_to_string(svg.join(f)).unwrap();
        assert!(s.starts_with("<svg") && s.contains("node 2"), "{f}");
    }
    // A table model beyond its speeds: flagged.
    let tab = dir.join("tab.toml");
    let t = import_ross(include_str!("fixtures/ross/tabulated_bearings.toml"), "t").unwrap();
    std::fs::write(&tab, t.model.to_toml_string()).unwrap();
    let c = run_cli(&[
        "campbell",
        "--model",
        tab.to_str().unwrap(),
        "--speeds",
        "0:600:13",
        "--speed-unit",
        "rad/s",
        "--json",
    ]);
    let ex_rpm = floats(&c["extrapolated_rpm"]);
    assert!(
        !ex_rpm.is_empty() && ex_rpm.iter().all(|&s| rpm_to_rad_s(s) > 500.0),
        "{ex_rpm:?}"
    );
    std::fs::remove_dir_all(&dir).ok();
}

#[test]
fn the_transient_refuses_a_tabulated_support_instead_of_dropping_it() {
    let t = import_ross(include_str!("fixtures/ross/tabulated_bearings.toml"), "t").unwrap();
    let asm = Assembly::new(&t.model).unwrap();
    let Err(e) = rotorlab::transient::TransientModel::linear(&asm, 8) else {
        panic!("a tabulated support must be refused");
    };
    assert!(e.to_string().contains("tabulated over speed"), "{e}");
    // Constant and pinned supports are taken.
    let pinned = book_rotor("type = \"pinned\"");
    assert!(
        rotorlab::transient::TransientModel::linear(&Assembly::new(&pinned).unwrap(), 8).is_ok()
    );
}
