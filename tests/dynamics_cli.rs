#![cfg(not(target_arch = "wasm32"))]
//! `rotorlab campbell`, `track` and `unbalance` on the shipped database (docs/cli.md).

use std::process::Command;

const DB: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/www/data/default-rig.rldb");

fn run(args: &[&str]) -> serde_json::Value {
    let out = Command::new(env!("CARGO_BIN_EXE_rotorlab"))
        .args(args)
        .output()
        .expect("run rotorlab");
    assert!(
        out.status.success(),
        "{args:?}: {}",
        String::from_utf8_lossy(&out.stderr)
    );
    serde_json::from_slice(&out.stdout).expect("JSON")
}

#[test]
fn campbell_json_has_branches_and_critical_speeds() {
    // Past the database's 8000 rpm the coefficients are clamped (flagged).
    let v = run(&[
        "campbell",
        "--db",
        DB,
        "--load-n",
        "25",
        "--speeds",
        "1000:14000:105",
        "--json",
    ]);
    let branches = v["branches"].as_array().unwrap();
    assert_eq!(branches.len(), 8);
    for b in branches {
        let f = b["frequency_hz"].as_array().unwrap();
        assert_eq!(f.len(), 105);
        // 125 rpm steps. On the default rig the four oil-whirl branches (near 0.5X, close to
        // each other) run into the first bending pair near 51 Hz from ≈ 6000 rpm (oil whip)
        // and veer there: between steps they keep cMAC ≥ 0.92 (measured 0.919–0.999), the
        // synchronous branches ≥ 0.96 (at 250 rpm steps the veering drops them to 0.78–0.90).
        let cmac = b["min_adjacent_cmac"].as_f64().unwrap();
        let label = b["label"].as_str().unwrap();
        if ["FW", "BW", "H1", "H2"].contains(&label) {
            assert!(cmac > 0.95, "{label}: {cmac}");
        } else {
            assert!(cmac > 0.9, "{label}: {cmac}");
        }
    }
    assert_eq!(v["any_clamped"], true);
    let crit = v["critical_speeds"].as_array().unwrap();
    assert!(crit.len() >= 2);
    for c in crit {
        let s = c["speed_rpm"].as_f64().unwrap();
        let f = c["frequency_hz"].as_f64().unwrap();
        assert!((f - s / 60.0).abs() < 1e-6 * f);
    }
    let labels: Vec<&str> = crit.iter().map(|c| c["label"].as_str().unwrap()).collect();
    assert!(
        labels.contains(&"FW") && labels.contains(&"BW"),
        "{labels:?}"
    );
    assert_eq!(
        v["critical_speeds_rpm"].as_array().unwrap().len(),
        crit.len()
    );
}

#[test]
fn track_and_unbalance_json() {
    let v = run(&[
        "track",
        "--db",
        DB,
        "--loads",
        "0:30:7",
        "--speeds",
        "1000:8000:29",
        "--json",
    ]);
    let branches = v["branches"].as_array().unwrap();
    assert!(!branches.is_empty());
    for b in branches {
        let pts = b["points"].as_array().unwrap();
        assert_eq!(pts.len(), 7);
        // 5 N steps: H1, the branch with the most bearing participation (16 %), changes its
        // shape most between loads (cMAC 0.994 measured; 0.978 at 10 N steps, 0.9998 at 1 N).
        assert!(b["min_adjacent_cmac"].as_f64().unwrap() > 0.99);
        let p0 = &pts[0];
        assert!(p0["participation"]["stiffness"].as_f64().unwrap() > 0.0);
    }
    assert!(v["max_inter_branch_cmac"].as_f64().unwrap() < 0.5);
    let u = run(&[
        "unbalance",
        "--db",
        DB,
        "--load-n",
        "10",
        "--speeds",
        "1000:8000:8",
        "--unbalance",
        "13:1e-5:0",
        "--nodes",
        "13,25",
        "--json",
    ]);
    let nodes = u["nodes"].as_array().unwrap();
    assert_eq!(nodes.len(), 2);
    for n in nodes {
        let amp = n["major_m"].as_array().unwrap();
        assert_eq!(amp.len(), 8);
        assert!(amp.iter().all(|a| a.as_f64().unwrap() > 0.0));
    }
}
