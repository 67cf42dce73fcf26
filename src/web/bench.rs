//! Bench-only wasm exports: the bodies of the criterion benchmarks in benches/kernels.rs,
//! run inside wasm without argument marshalling, so that `scripts/bench-wasm` times the
//! same work as the native bench of the same name. Not part of the page API: the wasm build
//! has them only with the cargo feature `bench` (`scripts/build-wasm --features bench`, which
//! `scripts/bench-wasm` runs); native builds always compile them, so that clippy and the
//! native tests see every body. Each export is a shim over the plain `*_result` function.

use std::cell::RefCell;

use wasm_bindgen::prelude::*;

use crate::equilibrium::{
    EquilibriumError, EquilibriumState, HydrodynamicFilms, PointOptions, Rig,
};
use crate::film::{Bearing, FilmError, FilmSolver, JournalState};

/// benches/kernels.rs `film_solver`: Table 1 bearing, default grid, ε = 0.8, 3000 rpm.
struct FilmCase {
    solver: FilmSolver,
    state: JournalState,
    omega: f64,
}

/// benches/kernels.rs `equilibrium_point`: default rig at 3000 rpm, the 12 N warm start.
struct RigCase {
    rig: Rig,
    films: HydrodynamicFilms,
    near: EquilibriumState,
    opts: PointOptions,
}

thread_local! {
    static FILM: RefCell<Option<FilmCase>> = const { RefCell::new(None) };
    static RIG: RefCell<Option<RigCase>> = const { RefCell::new(None) };
}

fn with_film<T>(f: impl FnOnce(&mut FilmCase) -> T) -> T {
    FILM.with(|cell| {
        let mut slot = cell.borrow_mut();
        let case = slot.get_or_insert_with(|| {
            let bearing = Bearing::new(0.06, 0.066, 30e-6, 9e-3).expect("Table 1 bearing");
            FilmCase {
                solver: FilmSolver::new(&bearing).expect("film solver"),
                state: JournalState::from_polar(0.8, 0.7, 0.002f64.to_radians(), 1.2),
                omega: 3000.0 * std::f64::consts::TAU / 60.0,
            }
        });
        f(case)
    })
}

fn with_rig<T>(f: impl FnOnce(&mut RigCase) -> T) -> T {
    RIG.with(|cell| {
        let mut slot = cell.borrow_mut();
        let case = slot.get_or_insert_with(|| {
            let rig = Rig::default_rig().expect("default rig");
            let mut films = rig.films(3000.0).expect("films");
            let opts = PointOptions::default();
            let near = rig
                .solve(&mut films, 12.0, 3000.0, None, &opts)
                .expect("12 N state");
            RigCase {
                rig,
                films,
                near,
                opts,
            }
        });
        f(case)
    })
}

/// Plain-Rust body of [`bench_film_static_solve`].
pub fn film_static_solve_result() -> Result<f64, FilmError> {
    with_film(|c| Ok(c.solver.solve(&c.state, c.omega)?.load_capacity_n))
}

/// Plain-Rust body of [`bench_film_coefficients`].
pub fn film_coefficients_result() -> Result<f64, FilmError> {
    with_film(|c| Ok(c.solver.coefficients(&c.state, c.omega)?.1.k[0][0]))
}

/// Plain-Rust body of [`bench_film_jacobian`].
pub fn film_jacobian_result() -> Result<f64, FilmError> {
    with_film(|c| Ok(c.solver.jacobian(&c.state, c.omega)?.1.displacement[0][0]))
}

/// Plain-Rust body of [`bench_equilibrium_point`].
pub fn equilibrium_point_result(warm: bool) -> Result<u32, EquilibriumError> {
    with_rig(|c| {
        let start = warm.then_some(&c.near);
        let state = c.rig.solve(&mut c.films, 12.5, 3000.0, start, &c.opts)?;
        Ok(state.iterations as u32)
    })
}

/// Plain-Rust body of [`bench_equilibrium_point_continued`].
pub fn equilibrium_point_continued_result() -> Result<u32, EquilibriumError> {
    with_rig(|c| {
        let state = c
            .rig
            .solve_continued(&mut c.films, 12.5, 3000.0, Some(&c.near), &c.opts)?;
        Ok(state.iterations as u32)
    })
}

/// `film_static_solve_72x15`: one static solve; returns the load capacity, N.
#[wasm_bindgen(js_name = benchFilmStaticSolve)]
pub fn bench_film_static_solve() -> Result<f64, JsError> {
    Ok(film_static_solve_result()?)
}

/// `film_coefficients_8_72x15`: the 8 coefficients by centred differences; returns K_xx.
#[wasm_bindgen(js_name = benchFilmCoefficients)]
pub fn bench_film_coefficients() -> Result<f64, JsError> {
    Ok(film_coefficients_result()?)
}

/// `film_jacobian_4x4_72x15`: solve + exact 4 × 4 tangents; returns ∂F_x/∂x.
#[wasm_bindgen(js_name = benchFilmJacobian)]
pub fn bench_film_jacobian() -> Result<f64, JsError> {
    Ok(film_jacobian_result()?)
}

/// `equilibrium_point_cold` (`warm = false`) and `equilibrium_point_warm`: one coupled FSI
/// point of the default rig at 12.5 N, 3000 rpm, with the 8 coefficients of every bearing;
/// returns the Newton iterations.
#[wasm_bindgen(js_name = benchEquilibriumPoint)]
pub fn bench_equilibrium_point(warm: bool) -> Result<u32, JsError> {
    Ok(equilibrium_point_result(warm)?)
}

/// `equilibrium_point_continued`: the continuation step of the page's sliders and the
/// database builder ([`crate::equilibrium::Rig::solve_continued`]) from the 12 N state to
/// 12.5 N at 3000 rpm; returns the Newton iterations.
#[wasm_bindgen(js_name = benchEquilibriumPointContinued)]
pub fn bench_equilibrium_point_continued() -> Result<u32, JsError> {
    Ok(equilibrium_point_continued_result()?)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::web::{bearing_coefficients_result, solve_bearing_result, BearingCase};

    /// The bench case through the page's facade (angles in degrees there).
    fn facade_case() -> BearingCase {
        BearingCase {
            d: 0.06,
            l: 0.066,
            c: 30e-6,
            mu: 9e-3,
            speed_rpm: 3000.0,
            eps: 0.8,
            attitude_deg: 0.7f64.to_degrees(),
            tilt_deg: 0.002,
            tilt_azimuth_deg: 1.2f64.to_degrees(),
            n_theta: 72,
            n_z: 15,
        }
    }

    #[test]
    fn film_bench_bodies_compute_what_the_page_facade_computes() {
        let close = |a: f64, b: f64| (a - b).abs() <= 1e-9 * b.abs();
        let w = film_static_solve_result().unwrap();
        let page = solve_bearing_result(&facade_case()).unwrap();
        assert!(
            close(w, page.load_capacity),
            "{w} vs {}",
            page.load_capacity
        );
        let kxx = film_coefficients_result().unwrap();
        let page = bearing_coefficients_result(&facade_case()).unwrap();
        assert!(close(kxx, page.k[0][0]), "{kxx} vs {}", page.k[0][0]);
        // ∂F_x/∂x of the exact tangents is K_xx (up to sign and the difference step).
        let dfx = film_jacobian_result().unwrap();
        assert!(
            (dfx.abs() - kxx.abs()).abs() <= 0.05 * kxx.abs(),
            "{dfx} vs {kxx}"
        );
    }

    #[test]
    fn equilibrium_bench_bodies_converge_and_warm_starts_help() {
        let cold = equilibrium_point_result(false).unwrap();
        let warm = equilibrium_point_result(true).unwrap();
        let continued = equilibrium_point_continued_result().unwrap();
        assert!(cold >= 1 && warm >= 1 && continued >= 1);
        assert!(warm <= cold, "warm {warm} vs cold {cold} Newton iterations");
        assert!(continued <= cold, "continued {continued} vs cold {cold}");
    }
}
