//! Tests of the wasm facade, run under node by `wasm-pack test --node -- --test web`.
//! Natively the same tests run as ordinary `#[test]`s through wasm-bindgen-test's macro.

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
