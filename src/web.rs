//! The thin `#[wasm_bindgen]` facade: the only module that knows about JavaScript.
//!
//! Everything here converts arguments, calls the pure-Rust core and converts results back.

use wasm_bindgen::prelude::*;

/// Installs the panic hook so that a Rust panic shows up in the browser console with its
/// message (the page turns it into a banner).
#[wasm_bindgen(start)]
pub fn start() {
    console_error_panic_hook::set_once();
}

/// The crate version.
#[wasm_bindgen]
pub fn version() -> String {
    crate::VERSION.to_string()
}

/// Dimensionless film thickness H(θ, z*) of eq. 7 (angles in degrees here, for the page).
#[wasm_bindgen(js_name = filmThickness)]
pub fn film_thickness(
    theta_deg: f64,
    z_star: f64,
    eps: f64,
    phi_deg: f64,
    ki: f64,
    alpha_deg: f64,
) -> f64 {
    crate::film::film_thickness(
        theta_deg.to_radians(),
        z_star,
        eps,
        phi_deg.to_radians(),
        ki,
        alpha_deg.to_radians(),
    )
}

/// Minimum of H around the mid-plane and both bearing edges, sampled at `n` angles: what
/// the foundation page shows as a first computed value.
#[wasm_bindgen(js_name = minFilmThickness)]
pub fn min_film_thickness(eps: f64, phi_deg: f64, ki: f64, alpha_deg: f64, n: u32) -> f64 {
    let n = n.max(1);
    let mut h_min = f64::INFINITY;
    for z_star in [-0.5, 0.0, 0.5] {
        for i in 0..n {
            let theta = 360.0 * f64::from(i) / f64::from(n);
            h_min = h_min.min(film_thickness(theta, z_star, eps, phi_deg, ki, alpha_deg));
        }
    }
    h_min
}
