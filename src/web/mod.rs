//! The thin `#[wasm_bindgen]` facade: the only module that knows about JavaScript.
//!
//! Everything here converts arguments, calls the pure-Rust core and converts results back.
//! Every `#[wasm_bindgen]` export of the crate lives under this module, and each is a shim
//! over a plain-Rust function that native clippy and the native tests see.
//!
//! Cargo features select what the wasm build exports beyond the page's API (native builds
//! always compile both, so that their bodies are linted and tested):
//!
//! * `bench` — [`bench`], the criterion bench bodies for `scripts/bench-wasm`;
//! * `test-hooks` — [`live::debug_panic`], the browser test's deliberate panic
//!   (`scripts/test` builds the browser test's wasm with it; `scripts/build-site` and
//!   `scripts/demo` do not).

use wasm_bindgen::prelude::*;

#[cfg(any(feature = "bench", not(target_arch = "wasm32")))]
pub mod bench;
pub mod canvas;
pub mod charts;
pub mod dynamics;
pub mod live;
pub mod state;
#[cfg(test)]
mod tests;

pub use canvas::Charts;
pub use charts::{Board, ChartData, DatabaseSummary, Readout, CHART_IDS};
pub use dynamics::DynamicsSession;
pub use live::{LiveBearing, LiveError, LiveSession, LiveState, LIVE_GRIDS};
pub use state::{PageState, ParsedState};

/// Installs the panic hook so that a Rust panic shows up in the browser console with its
/// message (the page turns it into a banner).
#[wasm_bindgen(start)]
pub fn start() {
    static ONCE: std::sync::Once = std::sync::Once::new();
    ONCE.call_once(|| {
        std::panic::set_hook(Box::new(|info| {
            console_error_panic_hook::hook(info);
            let text = info.to_string();
            LAST_PANIC.with(|p| {
                if let Ok(mut p) = p.try_borrow_mut() {
                    *p = Some(text);
                }
            });
        }));
    });
}

thread_local! {
    /// The message of the last Rust panic, for the page's banner ([`last_panic`]).
    static LAST_PANIC: std::cell::RefCell<Option<String>> = const { std::cell::RefCell::new(None) };
}

/// The message of the last Rust panic in this module instance, if any. A panic aborts the
/// call with a `WebAssembly.RuntimeError` ("unreachable"); the page then asks this for the
/// real message before it discards the instance.
#[wasm_bindgen(js_name = lastPanic)]
pub fn last_panic() -> Option<String> {
    LAST_PANIC.with(|p| p.try_borrow().ok().and_then(|p| p.clone()))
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

// ---------------------------------------------------------------------------------------
// Film (one bearing) and rotor (modal analysis) entry points. Each exported function is a
// thin wrapper around a plain-Rust function of the same name plus `_result`, which the
// native tests and benches can call (a `JsValue` cannot be built outside wasm).

use crate::film::JournalState;
use crate::film::{Bearing, DynamicCoefficients, FilmError, FilmSolution, FilmSolver, Grid};
use crate::rotor::{Assembly, ModalMethod, RotorError, RotorModel, SupportCoefficients, Whirl};
use serde::{Deserialize, Serialize};
use std::cell::RefCell;

thread_local! {
    /// The last film solver, reused while the bearing (geometry, oil, grid) is unchanged so
    /// that repeated calls from a slider do not reallocate the Reynolds system.
    static FILM_SOLVER: RefCell<Option<FilmSolver>> = const { RefCell::new(None) };
    /// The default rig's assembly, built on first use (it does not depend on the inputs).
    static DEFAULT_RIG: RefCell<Option<Assembly>> = const { RefCell::new(None) };
}

/// Runs `f` with a solver for `bearing`, reusing the cached one if its bearing is equal.
fn with_film_solver<T>(
    bearing: Bearing,
    f: impl FnOnce(&mut FilmSolver) -> Result<T, FilmError>,
) -> Result<T, FilmError> {
    FILM_SOLVER.with(|cell| {
        let mut slot = cell.borrow_mut();
        if slot.as_ref().is_none_or(|s| s.bearing() != &bearing) {
            *slot = Some(FilmSolver::new(&bearing)?);
        }
        f(slot.as_mut().expect("solver set above"))
    })
}

/// One bearing case as the page passes it: the bearing of diameter `d` (m), length `l` (m),
/// radial clearance `c` (m), viscosity `mu` (Pa·s) on an `n_theta` × `n_z` grid
/// (half-Sommerfeld), spinning at `speed_rpm`, with the static journal state of eq. 5 from ε,
/// attitude φ, inclination γ and its azimuth α (degrees). From JavaScript an object with
/// these field names (`{d, l, c, mu, speed_rpm, eps, attitude_deg, tilt_deg,
/// tilt_azimuth_deg, n_theta, n_z}`); every field is required, so a misspelled one is an
/// error (other keys are not read).
#[derive(Debug, Clone, Copy, PartialEq, Deserialize)]
pub struct BearingCase {
    /// Journal diameter D (m).
    pub d: f64,
    /// Bearing length L_b (m).
    pub l: f64,
    /// Radial clearance C (m).
    pub c: f64,
    /// Viscosity μ (Pa·s).
    pub mu: f64,
    /// Spin speed (rpm).
    pub speed_rpm: f64,
    /// Eccentricity ratio ε.
    pub eps: f64,
    /// Attitude φ (degrees).
    pub attitude_deg: f64,
    /// Inclination γ (degrees).
    pub tilt_deg: f64,
    /// Inclination azimuth α (degrees).
    pub tilt_azimuth_deg: f64,
    /// Circumferential grid nodes N_θ.
    pub n_theta: u32,
    /// Axial grid nodes N_z.
    pub n_z: u32,
}

impl BearingCase {
    /// The film bearing, the journal state and the spin in rad/s.
    fn resolve(&self) -> Result<(Bearing, JournalState, f64), FilmError> {
        let grid = Grid::new(self.n_theta as usize, self.n_z as usize);
        let bearing = Bearing::new(self.d, self.l, self.c, self.mu)?.with_grid(grid);
        bearing.validate()?;
        let state = JournalState::from_polar(
            self.eps,
            self.attitude_deg.to_radians(),
            self.tilt_deg.to_radians(),
            self.tilt_azimuth_deg.to_radians(),
        );
        Ok((bearing, state, crate::units::rpm_to_rad_s(self.speed_rpm)))
    }
}

/// What `solveBearing` returns to the page (SI units; angles in degrees).
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct BearingResult {
    /// Oil-film force on the journal [F_x, F_y] (N), eq. 11.
    pub force: [f64; 2],
    /// Generalised moments [M_φx, M_φy] about the bearing centre (N·m), eq. 11.
    pub moment: [f64; 2],
    /// Peak film pressure (Pa).
    pub p_max: f64,
    /// Minimum film thickness h_min (m), tilted edges included.
    pub h_min: f64,
    /// |F| (N).
    pub load_capacity: f64,
}

impl From<&FilmSolution> for BearingResult {
    fn from(s: &FilmSolution) -> Self {
        Self {
            force: s.force_n,
            moment: s.moment_nm,
            p_max: s.pressure_max_pa,
            h_min: s.film_min_m,
            load_capacity: s.load_capacity_n,
        }
    }
}

/// Plain-Rust body of [`solve_bearing`].
pub fn solve_bearing_result(case: &BearingCase) -> Result<BearingResult, FilmError> {
    let (bearing, state, omega) = case.resolve()?;
    with_film_solver(bearing, |s| s.solve(&state, omega).map(|r| (&r).into()))
}

/// Static Reynolds solve of one bearing (eqs. 7–11) given a [`BearingCase`] object:
/// `{force, moment, p_max, h_min, load_capacity}`. Bad input (a missing field, an invalid
/// film) throws an `Error` with the reason.
#[wasm_bindgen(js_name = solveBearing)]
pub fn solve_bearing(case: JsValue) -> Result<JsValue, JsError> {
    let case: BearingCase = serde_wasm_bindgen::from_value(case)?;
    Ok(serde_wasm_bindgen::to_value(&solve_bearing_result(&case)?)?)
}

/// What `bearingCoefficients` returns: eq. 16 coefficients, row-major 2 × 2.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct CoefficientsResult {
    /// [[Kxx, Kxy], [Kyx, Kyy]] (N/m).
    pub k: [[f64; 2]; 2],
    /// [[Cxx, Cxy], [Cyx, Cyy]] (N·s/m).
    pub c: [[f64; 2]; 2],
    /// |F| at the operating point (N).
    pub load: f64,
}

impl From<&DynamicCoefficients> for CoefficientsResult {
    fn from(d: &DynamicCoefficients) -> Self {
        Self {
            k: d.k,
            c: d.c,
            load: d.load_n,
        }
    }
}

/// Plain-Rust body of [`bearing_coefficients`].
pub fn bearing_coefficients_result(case: &BearingCase) -> Result<CoefficientsResult, FilmError> {
    let (bearing, state, omega) = case.resolve()?;
    with_film_solver(bearing, |s| {
        s.coefficients(&state, omega).map(|(_, k)| (&k).into())
    })
}

/// Stiffness and damping coefficients of one bearing (eq. 16, centred differences):
/// `{k: [[..],[..]], c: [[..],[..]], load}`. Same [`BearingCase`] object as `solveBearing`.
#[wasm_bindgen(js_name = bearingCoefficients)]
pub fn bearing_coefficients(case: JsValue) -> Result<JsValue, JsError> {
    let case: BearingCase = serde_wasm_bindgen::from_value(case)?;
    Ok(serde_wasm_bindgen::to_value(&bearing_coefficients_result(
        &case,
    )?)?)
}

/// Modes returned by `modalDefaultRig` (the lowest ones; the page shows a few).
pub const MODES_RETURNED: usize = 12;

/// One mode as the page sees it.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct ModeResult {
    /// Damped natural frequency (Hz).
    pub frequency_hz: f64,
    /// Undamped natural frequency |λ|/2π (Hz).
    pub natural_frequency_hz: f64,
    /// Damping ratio ζ.
    pub damping_ratio: f64,
    /// "forward", "backward" or "mixed".
    pub whirl: Whirl,
}

/// Plain-Rust body of [`modal_default_rig`].
pub fn modal_default_rig_result(
    speed_rpm: f64,
    journal_stiffness: f64,
    journal_damping: f64,
    reduced_basis: Option<u32>,
) -> Result<Vec<ModeResult>, RotorError> {
    for (name, v) in [
        ("journal_stiffness", journal_stiffness),
        ("journal_damping", journal_damping),
        ("speed_rpm", speed_rpm),
    ] {
        if !v.is_finite() || (name != "speed_rpm" && v < 0.0) {
            return Err(RotorError::InvalidArgument {
                name: name.into(),
                message: format!("{v} must be finite and (for K, C) non-negative"),
            });
        }
    }
    let method = match reduced_basis {
        None => ModalMethod::Full,
        Some(n) => ModalMethod::Reduced {
            n_basis: n as usize,
        },
    };
    DEFAULT_RIG.with(|cell| {
        let mut slot = cell.borrow_mut();
        if slot.is_none() {
            *slot = Some(Assembly::new(&RotorModel::default_rig())?);
        }
        let asm = slot.as_ref().expect("assembly set above");
        let extra: Vec<SupportCoefficients> = asm
            .journals
            .iter()
            .map(|j| SupportCoefficients::isotropic(j.node, journal_stiffness, journal_damping))
            .collect();
        let speed = crate::units::rpm_to_rad_s(speed_rpm);
        let modal = crate::rotor::modal_analysis(asm, speed, &extra, method)?;
        Ok(modal
            .modes
            .iter()
            .take(MODES_RETURNED)
            .map(|m| ModeResult {
                frequency_hz: m.frequency_hz,
                natural_frequency_hz: m.natural_frequency_hz,
                damping_ratio: m.damping_ratio,
                whirl: m.whirl,
            })
            .collect())
    })
}

/// Modal analysis of the default rig (112 DOF) with its four journals replaced by isotropic
/// springs `journal_stiffness` (N/m) and dampers `journal_damping` (N·s/m) at `speed_rpm`:
/// the lowest modes as `[{frequency_hz, natural_frequency_hz, damping_ratio, whirl}]`.
/// `reduced_basis` = n uses modal truncation onto n undamped modes; omitted → full solve.
#[wasm_bindgen(js_name = modalDefaultRig)]
pub fn modal_default_rig(
    speed_rpm: f64,
    journal_stiffness: f64,
    journal_damping: f64,
    reduced_basis: Option<u32>,
) -> Result<JsValue, JsError> {
    let r = modal_default_rig_result(speed_rpm, journal_stiffness, journal_damping, reduced_basis)?;
    Ok(serde_wasm_bindgen::to_value(&r)?)
}
