//! Tests of the wasm facade, run under node by `wasm-pack test --node -- --test web`.
//! Under native `cargo test` the `wasm_bindgen_test` functions are not run: these tests run in wasm only.

use rotorlab::web;
use wasm_bindgen_test::wasm_bindgen_test;

#[wasm_bindgen_test]
fn version_is_the_crate_version() {
    assert_eq!(web::version(), env!("CARGO_PKG_VERSION"));
}

#[wasm_bindgen_test]
fn film_thickness_matches_eq7_in_degrees() {
    // θ = φ: the thinnest point of an aligned journal, H = 1 − ε.
    let h = web::film_thickness(40.0, 0.3, 0.7, 40.0, 0.0, 0.0);
    assert!((h - 0.3).abs() < 1e-12, "H = {h}");
}

#[wasm_bindgen_test]
fn min_film_thickness_includes_the_tilted_edge() {
    // ε = 0.5 along 0°, tilt ki = 0.6 in the same plane: the edge z* = +½ closes to
    // 1 − 0.5 − 0.3 = 0.2.
    let h = web::min_film_thickness(0.5, 0.0, 0.6, 0.0, 360);
    assert!((h - 0.2).abs() < 1e-12, "H_min = {h}");
}

/// The benches' case: Table 1 bearing, ε = 0.8, φ = 0.7 rad, γ = 0.002°, α = 1.2 rad, 3000 rpm.
const CASE: (f64, f64, f64, f64, f64, f64, f64, f64, f64) = (
    0.06,
    0.066,
    30e-6,
    9e-3,
    3000.0,
    0.8,
    40.107_045_659_157_63,
    0.002,
    68.754_935_415_698_8,
);

fn native_case() -> (
    rotorlab::film::FilmSolver,
    rotorlab::film::JournalState,
    f64,
) {
    use rotorlab::film::{Bearing, FilmSolver, JournalState};
    let bearing = Bearing::new(CASE.0, CASE.1, CASE.2, CASE.3).unwrap();
    let state = JournalState::from_polar(
        CASE.5,
        CASE.6.to_radians(),
        CASE.7.to_radians(),
        CASE.8.to_radians(),
    );
    let omega = CASE.4 * std::f64::consts::TAU / 60.0;
    (FilmSolver::new(&bearing).unwrap(), state, omega)
}

fn rel(a: f64, b: f64) -> f64 {
    (a - b).abs() / b.abs().max(1e-300)
}

#[wasm_bindgen_test]
fn solve_bearing_matches_the_native_solver() {
    let c = CASE;
    let r = web::solve_bearing_result(&web::BearingCase {
        d: c.0,
        l: c.1,
        c: c.2,
        mu: c.3,
        speed_rpm: c.4,
        eps: c.5,
        attitude_deg: c.6,
        tilt_deg: c.7,
        tilt_azimuth_deg: c.8,
        n_theta: 72,
        n_z: 15,
    })
    .unwrap();
    let (mut solver, state, omega) = native_case();
    let s = solver.solve(&state, omega).unwrap();
    // Same code, same inputs (the degree round trip perturbs angles by ~1 ulp): 1e-12.
    for i in 0..2 {
        assert!(rel(r.force[i], s.force_n[i]) < 1e-12, "{r:?} vs {s:?}");
    }
    assert!(rel(r.p_max, s.pressure_max_pa) < 1e-12);
    // Physics: h_min ≥ C(1 − ε) − tilt at the edge, and ≤ C(1 − ε) (tilt only thins).
    let tilt_edge = 0.5 * c.1 * c.7.to_radians().tan();
    assert!(r.h_min <= c.2 * (1.0 - c.5) + 1e-15, "h_min = {}", r.h_min);
    assert!(
        r.h_min >= c.2 * (1.0 - c.5) - tilt_edge - 1e-15,
        "h_min = {}",
        r.h_min
    );
    // The film pushes the journal back: F · e < 0.
    let phi = c.6.to_radians();
    assert!(r.force[0] * phi.cos() + r.force[1] * phi.sin() < 0.0);
}

#[wasm_bindgen_test]
fn bearing_coefficients_match_the_native_solver() {
    let c = CASE;
    let r = web::bearing_coefficients_result(&web::BearingCase {
        d: c.0,
        l: c.1,
        c: c.2,
        mu: c.3,
        speed_rpm: c.4,
        eps: c.5,
        attitude_deg: c.6,
        tilt_deg: c.7,
        tilt_azimuth_deg: c.8,
        n_theta: 72,
        n_z: 15,
    })
    .unwrap();
    let (mut solver, state, omega) = native_case();
    let (_, k) = solver.coefficients(&state, omega).unwrap();
    for i in 0..2 {
        for j in 0..2 {
            assert!(rel(r.k[i][j], k.k[i][j]) < 1e-9, "{r:?} vs {k:?}");
            assert!(rel(r.c[i][j], k.c[i][j]) < 1e-9, "{r:?} vs {k:?}");
        }
    }
    // Direct damping is positive for a plain bearing.
    assert!(r.c[0][0] > 0.0 && r.c[1][1] > 0.0);
}

#[wasm_bindgen_test]
fn bad_bearing_input_is_an_error_not_a_panic() {
    let c = CASE;
    // ε = 1: contact.
    assert!(web::solve_bearing_result(&web::BearingCase {
        d: c.0,
        l: c.1,
        c: c.2,
        mu: c.3,
        speed_rpm: c.4,
        eps: 1.0,
        attitude_deg: c.6,
        tilt_deg: c.7,
        tilt_azimuth_deg: c.8,
        n_theta: 72,
        n_z: 15
    })
    .is_err());
    // Negative clearance and a 1 × 1 grid.
    assert!(web::solve_bearing_result(&web::BearingCase {
        d: c.0,
        l: c.1,
        c: -1.0,
        mu: c.3,
        speed_rpm: c.4,
        eps: c.5,
        attitude_deg: c.6,
        tilt_deg: c.7,
        tilt_azimuth_deg: c.8,
        n_theta: 72,
        n_z: 15
    })
    .is_err());
    assert!(web::bearing_coefficients_result(&web::BearingCase {
        d: c.0,
        l: c.1,
        c: c.2,
        mu: c.3,
        speed_rpm: c.4,
        eps: c.5,
        attitude_deg: c.6,
        tilt_deg: c.7,
        tilt_azimuth_deg: c.8,
        n_theta: 1,
        n_z: 1
    })
    .is_err());
}

#[wasm_bindgen_test]
fn modal_default_rig_matches_the_native_analysis() {
    use rotorlab::rotor::{modal_analysis, Assembly, ModalMethod, RotorModel, SupportCoefficients};
    let asm = Assembly::new(&RotorModel::default_rig()).unwrap();
    let extra: Vec<_> = asm
        .journals
        .iter()
        .map(|j| SupportCoefficients::isotropic(j.node, 3e6, 300.0))
        .collect();
    let speed = 3000.0 * std::f64::consts::PI / 30.0;
    let full = modal_analysis(&asm, speed, &extra, ModalMethod::Full).unwrap();
    let web_full = web::modal_default_rig_result(3000.0, 3e6, 300.0, None).unwrap();
    assert_eq!(web_full.len(), web::MODES_RETURNED);
    for (w, m) in web_full.iter().zip(&full.modes) {
        assert!(
            rel(w.frequency_hz, m.frequency_hz) < 1e-9,
            "{w:?} vs {}",
            m.frequency_hz
        );
        assert_eq!(w.whirl, m.whirl);
    }
    // Sorted, positive, and split by gyroscopics into forward/backward pairs.
    assert!(web_full[0].frequency_hz > 0.0);
    assert!(web_full
        .windows(2)
        .all(|p| p[0].natural_frequency_hz <= p[1].natural_frequency_hz));
    // The reduced solve (30 basis modes) reproduces the lowest four within 0.5 %: on the
    // default rig (candidate E) the truncation converges slowly — measured 0.34 % for the
    // first pair at n_b = 30 (0.1 % on candidate D; docs/validation.md, "Rotor finite
    // elements") — because the heavy disks on the Ø9 mm shaft couple the low modes
    // gyroscopically to the mesh's highest ones.
    let red = web::modal_default_rig_result(3000.0, 3e6, 300.0, Some(30)).unwrap();
    for (r, f) in red.iter().zip(&web_full).take(4) {
        assert!(rel(r.frequency_hz, f.frequency_hz) < 5e-3, "{r:?} vs {f:?}");
    }
    // Errors: zero basis, negative stiffness.
    assert!(web::modal_default_rig_result(3000.0, 3e6, 300.0, Some(0)).is_err());
    assert!(web::modal_default_rig_result(3000.0, -1.0, 300.0, None).is_err());
}

/// The exported wrappers themselves (JsValue exists only in wasm).
#[cfg(target_arch = "wasm32")]
#[wasm_bindgen_test]
fn js_wrappers_return_objects_and_throw() {
    let c = CASE;
    let case = web::BearingCase {
        d: c.0,
        l: c.1,
        c: c.2,
        mu: c.3,
        speed_rpm: c.4,
        eps: c.5,
        attitude_deg: c.6,
        tilt_deg: c.7,
        tilt_azimuth_deg: c.8,
        n_theta: 72,
        n_z: 15,
    };
    // The JavaScript object the page would pass.
    let js = |eps: f64| {
        let o = js_sys::Object::new();
        for (k, v) in [
            ("d", c.0),
            ("l", c.1),
            ("c", c.2),
            ("mu", c.3),
            ("speed_rpm", c.4),
            ("eps", eps),
            ("attitude_deg", c.6),
            ("tilt_deg", c.7),
            ("tilt_azimuth_deg", c.8),
            ("n_theta", 72.0),
            ("n_z", 15.0),
        ] {
            js_sys::Reflect::set(&o, &k.into(), &v.into()).unwrap();
        }
        o
    };
    let v = web::solve_bearing(js(c.5).into()).unwrap();
    let p_max = js_sys::Reflect::get(&v, &"p_max".into())
        .unwrap()
        .as_f64()
        .unwrap();
    let native = web::solve_bearing_result(&case).unwrap();
    assert_eq!(p_max, native.p_max);
    let k = web::bearing_coefficients(js(c.5).into()).unwrap();
    let kxx = js_sys::Reflect::get(&js_sys::Reflect::get(&k, &"k".into()).unwrap(), &0.into())
        .and_then(|row| js_sys::Reflect::get(&row, &0.into()))
        .unwrap()
        .as_f64()
        .unwrap();
    assert_eq!(
        kxx,
        web::bearing_coefficients_result(&case).unwrap().k[0][0]
    );
    // Bad film input, a missing field and a misspelled one (= missing) all throw.
    assert!(web::solve_bearing(js(1.0).into()).is_err());
    let missing = js(c.5);
    js_sys::Reflect::delete_property(&missing, &"n_z".into()).unwrap();
    assert!(web::solve_bearing(missing.into()).is_err());
    let misspelled = js(c.5);
    js_sys::Reflect::delete_property(&misspelled, &"l".into()).unwrap();
    js_sys::Reflect::set(&misspelled, &"length".into(), &c.1.into()).unwrap();
    assert!(web::bearing_coefficients(misspelled.into()).is_err());
    let modes = web::modal_default_rig(3000.0, 3e6, 300.0, Some(30)).unwrap();
    let arr = js_sys::Array::from(&modes);
    assert_eq!(arr.length() as usize, web::MODES_RETURNED);
    let whirl = js_sys::Reflect::get(&arr.get(0), &"whirl".into()).unwrap();
    assert!(["forward", "backward", "mixed"].contains(&whirl.as_string().unwrap().as_str()));
}

// ---------------------------------------------------------------------------------------
// The page: LiveSession (worker), Charts (main thread, without drawing: no DOM under node),
// the URL state.

#[cfg(target_arch = "wasm32")]
fn get(v: &wasm_bindgen::JsValue, key: &str) -> wasm_bindgen::JsValue {
    js_sys::Reflect::get(v, &key.into()).unwrap()
}

/// The live session in wasm gives the native equilibrium's numbers (same code, same
/// floating point: the tolerance only absorbs libm differences of wasm's sin/cos/atan2).
#[wasm_bindgen_test]
fn live_session_matches_the_native_equilibrium() {
    use rotorlab::equilibrium::{PointOptions, Rig};
    let mut s = web::LiveSession::create("half-sommerfeld", 48, 11).unwrap();
    let live = s.solve_point(12.5, 3000.0).unwrap();
    let rig = Rig::new(
        rotorlab::rotor::RotorModel::default_rig(),
        Some(rotorlab::film::Grid::new(48, 11)),
    )
    .unwrap();
    let mut films = rig.films(3000.0).unwrap();
    let direct = rig
        .solve(&mut films, 12.5, 3000.0, None, &PointOptions::default())
        .unwrap();
    for (a, b) in live.bearings.iter().zip(&direct.bearings) {
        assert!(rel(a.eccentricity, b.eccentricity) < 1e-9);
        assert!(rel(a.trace_k(), b.k[0][0] + b.k[1][1]) < 1e-9);
    }
    // state updates: warm start, the load moves J4 deeper into its clearance
    let heavy = s.solve_point(25.0, 3000.0).unwrap();
    assert!(heavy.warm);
    assert!(heavy.bearings[3].eccentricity > live.bearings[3].eccentricity);
}

#[cfg(target_arch = "wasm32")]
#[wasm_bindgen_test]
fn live_session_js_api_and_errors() {
    let mut s = web::LiveSession::new("half-sommerfeld", 36, 9).unwrap();
    let v = s.solve(10.0, 3000.0).unwrap();
    assert_eq!(get(&v, "converged").as_bool(), Some(true));
    let bearings = js_sys::Array::from(&get(&v, "bearings"));
    assert_eq!(bearings.length(), 4);
    let p = js_sys::Array::from(&get(&bearings.get(3), "pressure_pa"));
    assert_eq!(p.length(), 36 * 9);
    // errors come back as exceptions, and the session keeps working
    assert!(s.solve(40.0, 3000.0).is_err());
    assert!(s.solve(10.0, f64::NAN).is_err());
    assert!(web::LiveSession::new("none", 36, 9).is_err());
    assert!(web::LiveSession::new("reynolds", 37, 9).is_err());
    assert!(s.reconfigure_js("reynolds", 36, 9).unwrap());
    assert!(!s.reconfigure_js("reynolds", 36, 9).unwrap());
    let again = s.solve(10.0, 3000.0).unwrap();
    assert_eq!(
        get(&again, "cavitation").as_string().as_deref(),
        Some("reynolds")
    );

    // The worker's object goes through Charts.setLive unchanged (serde both ways).
    let mut charts = web::Charts::new();
    charts.set_live(again).unwrap();
    assert_eq!(charts.board().live().unwrap().grid, [36, 9]);
    assert!(charts
        .set_live(wasm_bindgen::JsValue::from_str("junk"))
        .is_err());
    assert!(charts.set_options(2.0, "J2").is_ok());
    assert_eq!(charts.board().bearing, 1);
    assert!(charts.set_options(2.0, "J7").is_err());
    assert!(charts.set_options(-1.0, "J2").is_err());
    let r = js_sys::Array::from(&charts.readouts().unwrap());
    assert!(r.length() >= 12);
    assert!(charts.csv("mr").is_empty(), "nothing drawn yet");
}

#[cfg(target_arch = "wasm32")]
#[wasm_bindgen_test]
fn charts_decode_the_database_and_reject_corrupt_files() {
    use rotorlab::database::{Database, DatabaseMeta, StateRecord};
    let mut s = web::LiveSession::create("half-sommerfeld", 36, 9).unwrap();
    let names = s.rig().system.names.clone();
    let mut db = Database::new(DatabaseMeta::new(7, names), vec![0.0, 30.0], vec![3000.0]).unwrap();
    s.solve_point(0.0, 3000.0).unwrap();
    db.set_state(0, 0, StateRecord::from(s.last_state().unwrap()))
        .unwrap();
    let b = s.solve_point(30.0, 3000.0).unwrap();
    db.set_state(1, 0, StateRecord::from(s.last_state().unwrap()))
        .unwrap();
    let bytes = db.to_bytes();
    let mut charts = web::Charts::new();
    assert!(!charts.has_database());
    let summary = charts.load_database(&bytes).unwrap();
    assert_eq!(get(&summary, "converged_fraction").as_f64(), Some(1.0));
    assert!(charts.has_database());
    let mut bad = bytes.clone();
    bad[bytes.len() - 3] ^= 0x55;
    assert!(charts.load_database(&bad).is_err());
    assert!(charts.load_database(&bytes[..bytes.len() / 2]).is_err());
    assert!(charts.has_database(), "a bad file keeps the previous table");
    charts.board_mut().set_live(b.clone());
    let mr = charts.board().mr_chart();
    assert_eq!(mr.series[3].points.len(), 2);
    assert!(rel(mr.series[3].points[1].1, b.bearings[3].m_r(1.5)) < 1e-12);
}

#[cfg(target_arch = "wasm32")]
#[wasm_bindgen_test]
fn url_state_is_validated() {
    let v = web::state::parse_query("?F=99&rpm=4000&bearing=J1").unwrap();
    let st = get(&v, "state");
    assert_eq!(get(&st, "load_n").as_f64(), Some(12.5));
    assert_eq!(get(&st, "speed_rpm").as_f64(), Some(4000.0));
    assert_eq!(get(&st, "bearing").as_string().as_deref(), Some("J1"));
    assert_eq!(js_sys::Array::from(&get(&v, "notices")).length(), 1);
    let q = web::state::state_query(st).unwrap();
    assert!(q.starts_with("F=12.5&rpm=4000&"), "{q}");
    let grids = js_sys::Array::from(&web::state::live_grids().unwrap());
    assert_eq!(grids.length() as usize, web::LIVE_GRIDS.len());
}
