//! Tests of the rotordynamics wasm facade (`src/web/dynamics.rs`): the plain-Rust bodies
//! natively (`cargo test --test web_dynamics`), the exported methods in wasm under node
//! (`wasm-pack test --node -- --test web_dynamics`).

mod common;

use rotorlab::database::Database;
use rotorlab::plot::{CampbellData, ModeShapeData, ParticipationData};
use rotorlab::rotor::RotorModel;
use rotorlab::view::CriticalSummary;
use rotorlab::view::{CampbellView, Session};
use rotorlab::web::DynamicsSession;
#[cfg(target_arch = "wasm32")]
use wasm_bindgen_test::wasm_bindgen_test;

/// A small database for the default rig's J1–J4 (`common::spring_database`): springs that
/// grow with speed and (at J4) with load, so that several branches cross 1X in 1000–8000 rpm.
fn small_database() -> Vec<u8> {
    let names = (1..=4).map(|b| format!("J{b}")).collect();
    common::spring_database(names, &[0.0, 15.0, 30.0], &[1000.0, 4500.0, 8000.0]).to_bytes()
}

/// The Campbell view of the reference session (the core, not the facade) on `bytes`.
fn native_view(bytes: &[u8]) -> CampbellView {
    Session::new(
        RotorModel::default_rig(),
        &Database::from_bytes(bytes).unwrap(),
    )
    .unwrap()
    .campbell_view(10.0, 1000.0, 8000.0, 71)
    .unwrap()
}

/// What `campbell` returns, as the page reads it.
#[derive(serde::Deserialize)]
struct Reply {
    campbell: CampbellData,
    modes: ModeShapeData,
    participation: ParticipationData,
    critical_speeds: Vec<CriticalSummary>,
}

/// The reply's properties both the native and the wasm test check: it equals the core's
/// view field for field, critical speeds exist, are labelled and lie on 1X.
fn check_reply(r: Reply, want: CampbellView) {
    assert_eq!(r.campbell, want.campbell);
    assert_eq!(r.modes, want.modes);
    assert_eq!(r.participation, want.participation);
    assert_eq!(r.critical_speeds, want.critical_speeds);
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

#[cfg(target_arch = "wasm32")]
#[wasm_bindgen_test]
fn campbell_matches_the_native_session() {
    let bytes = small_database();
    let mut s = DynamicsSession::new(&bytes).unwrap();
    let js = s.campbell(10.0, 1000.0, 8000.0, 71).unwrap();
    check_reply(
        serde_wasm_bindgen::from_value(js).unwrap(),
        native_view(&bytes),
    );
}

#[cfg(target_arch = "wasm32")]
#[wasm_bindgen_test]
fn bad_input_is_an_error_not_a_panic() {
    assert!(DynamicsSession::new(&[1, 2, 3]).is_err());
    let mut s = DynamicsSession::new(&small_database()).unwrap();
    assert!(s.campbell(10.0, 8000.0, 1000.0, 10).is_err());
    assert!(s.campbell(f64::NAN, 1000.0, 8000.0, 10).is_err());
    assert!(s.campbell(10.0, 1000.0, 8000.0, 0).is_err());
}

/// The plain-Rust body natively, through the same JSON the page reads (serde_json stands in
/// for serde-wasm-bindgen's json-compatible serializer).
#[cfg(not(target_arch = "wasm32"))]
#[test]
fn the_plain_campbell_body_matches_the_native_session() {
    let bytes = small_database();
    let mut s = DynamicsSession::create(&bytes).unwrap();
    let view = s.campbell_view(10.0, 1000.0, 8000.0, 71).unwrap();
    let json = serde_json::to_value(&view).unwrap();
    let keys: Vec<&str> = json
        .as_object()
        .unwrap()
        .keys()
        .map(String::as_str)
        .collect();
    assert_eq!(keys.len(), 4, "{keys:?}");
    check_reply(serde_json::from_value(json).unwrap(), native_view(&bytes));
}

#[cfg(not(target_arch = "wasm32"))]
#[test]
fn the_plain_bodies_reject_bad_input_with_an_error() {
    assert!(DynamicsSession::create(&[1, 2, 3]).is_err());
    let mut s = DynamicsSession::create(&small_database()).unwrap();
    assert!(s.campbell_view(10.0, 8000.0, 1000.0, 10).is_err());
    assert!(s.campbell_view(f64::NAN, 1000.0, 8000.0, 10).is_err());
    assert!(s.campbell_view(10.0, 1000.0, 8000.0, 0).is_err());
}
