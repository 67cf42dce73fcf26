//! Bench-only wasm exports: the bodies of the criterion benchmarks in benches/kernels.rs,
//! run inside wasm without argument marshalling, so that `scripts/bench-wasm` times the
//! same work as the native bench of the same name (wasm32 only; not part of the page API).

use std::cell::RefCell;

use wasm_bindgen::prelude::*;

use crate::equilibrium::{EquilibriumState, HydrodynamicFilms, PointOptions, Rig};
use crate::film::{Bearing, FilmSolver, JournalState};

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

/// `film_static_solve_72x15`: one static solve; returns the load capacity, N.
#[wasm_bindgen(js_name = benchFilmStaticSolve)]
pub fn bench_film_static_solve() -> Result<f64, JsError> {
    with_film(|c| Ok(c.solver.solve(&c.state, c.omega)?.load_capacity_n))
}

/// `film_coefficients_8_72x15`: the 8 coefficients by centred differences; returns K_xx.
#[wasm_bindgen(js_name = benchFilmCoefficients)]
pub fn bench_film_coefficients() -> Result<f64, JsError> {
    with_film(|c| Ok(c.solver.coefficients(&c.state, c.omega)?.1.k[0][0]))
}

/// `film_jacobian_4x4_72x15`: solve + exact 4 × 4 tangents; returns ∂F_x/∂x.
#[wasm_bindgen(js_name = benchFilmJacobian)]
pub fn bench_film_jacobian() -> Result<f64, JsError> {
    with_film(|c| Ok(c.solver.jacobian(&c.state, c.omega)?.1.displacement[0][0]))
}

/// `equilibrium_point_cold` (`warm = false`) and `equilibrium_point_warm`: one coupled FSI
/// point of the default rig at 12.5 N, 3000 rpm, with the 8 coefficients of every bearing;
/// returns the Newton iterations.
#[wasm_bindgen(js_name = benchEquilibriumPoint)]
pub fn bench_equilibrium_point(warm: bool) -> Result<u32, JsError> {
    with_rig(|c| {
        let start = warm.then_some(&c.near);
        let state = c
            .rig
            .solve(&mut c.films, 12.5, 3000.0, start, &c.opts)
            .map_err(|e| JsError::new(&e.to_string()))?;
        Ok(state.iterations as u32)
    })
}
