#![cfg(target_arch = "wasm32")]
//! Tests of the rotordynamics wasm facade (`src/web_dynamics.rs`), run under node by
//! `wasm-pack test --node -- --test web_dynamics` (wasm only: the facade is not compiled
//! natively).

mod common;

use rotorlab::database::Database;
use rotorlab::plot::{CampbellData, ModeShapeData, ParticipationData};
use rotorlab::rotor::RotorModel;
use rotorlab::view::CriticalSummary;
use rotorlab::view::{CampbellView, Session};
use rotorlab::web_dynamics::DynamicsSession;
use wasm_bindgen_test::wasm_bindgen_test;

/// A small database for the default rig's J1–J4 (`common::spring_database`): springs that
/// grow with speed and (at J4) with load, so that several branches cross 1X in 1000–8000 rpm.
fn small_database() -> Vec<u8> {
    let names = (1..=4).map(|b| format!("J{b}")).collect();
    common::spring_database(names, &[0.0, 15.0, 30.0], &[1000.0, 4500.0, 8000.0]).to_bytes()
}

#[derive(serde::Deserialize)]
struct Reply {
    campbell: CampbellData,
    modes: ModeShapeData,
    participation: ParticipationData,
    critical_speeds: Vec<CriticalSummary>,
    elapsed_ms: f64,
}

#[wasm_bindgen_test]
fn campbell_matches_the_native_session() {
    let bytes = small_database();
    let mut s = DynamicsSession::new(&bytes).unwrap();
    let js = s.campbell(10.0, 1000.0, 8000.0, 71).unwrap();
    let r: Reply = serde_wasm_bindgen::from_value(js).unwrap();
    let native = Session::new(
        RotorModel::default_rig(),
        &Database::from_bytes(&bytes).unwrap(),
    )
    .unwrap()
    .campbell_view(10.0, 1000.0, 8000.0, 71)
    .unwrap();
    let want: CampbellView = native;
    assert_eq!(r.campbell, want.campbell);
    assert_eq!(r.modes, want.modes);
    assert_eq!(r.participation, want.participation);
    assert_eq!(r.critical_speeds, want.critical_speeds);
    assert!(r.elapsed_ms >= 0.0);
    // Critical speeds exist, are labelled, and lie on 1X.
    assert!(r.critical_speeds.len() >= 4);
    assert!(r.critical_speeds.iter().any(|c| c.label == "FW"));
    assert!(r.critical_speeds.iter().any(|c| c.label == "BW"));
    for c in &r.critical_speeds {
        let f1x = c.speed_rpm / 60.0;
        assert!(
            (c.freq_hz - f1x).abs() < 1e-6 * f1x,
            "{} {}",
            c.label,
            c.speed_rpm
        );
    }
    assert_eq!(r.campbell.branches.len(), 8);
    assert_eq!(r.modes.branches.len(), r.participation.branches.len());
}

#[wasm_bindgen_test]
fn bad_input_is_an_error_not_a_panic() {
    assert!(DynamicsSession::new(&[1, 2, 3]).is_err());
    let mut s = DynamicsSession::new(&small_database()).unwrap();
    assert!(s.campbell(10.0, 8000.0, 1000.0, 10).is_err());
    assert!(s.campbell(f64::NAN, 1000.0, 8000.0, 10).is_err());
    assert!(s.campbell(10.0, 1000.0, 8000.0, 0).is_err());
}
