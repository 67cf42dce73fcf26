//! The page's whole state in its URL query (shareable links), validated on load: an invalid
//! or out-of-range value falls back to its default and produces a notice for the banner.

use serde::{Deserialize, Serialize};
use wasm_bindgen::prelude::*;

use super::live::{CAVITATION_MODELS, DEFAULT_LIVE_GRID, LIVE_GRIDS};

/// The controls of the page.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct PageState {
    /// End load F, N (0–30).
    pub load_n: f64,
    /// Speed Ω, rpm (1000–8000).
    pub speed_rpm: f64,
    /// λ of eq. 6 for the M_r chart (0.1–10).
    pub lambda: f64,
    /// The bearing shown in detail (J1 … J4).
    pub bearing: String,
    /// Cavitation model (`half-sommerfeld` or `reynolds`).
    pub cavitation: String,
    /// Live grid [N_θ, N_z].
    pub grid: [usize; 2],
}

/// Allowed ranges.
pub const LOAD_RANGE: (f64, f64) = (0.0, 30.0);
/// Speed range, rpm.
pub const SPEED_RANGE: (f64, f64) = (1000.0, 8000.0);
/// λ range.
pub const LAMBDA_RANGE: (f64, f64) = (0.1, 10.0);
/// Bearings of the default rig.
pub const BEARINGS: [&str; 4] = ["J1", "J2", "J3", "J4"];

impl Default for PageState {
    fn default() -> Self {
        PageState {
            load_n: 12.5,
            speed_rpm: 3000.0,
            lambda: crate::equilibrium::DEFAULT_LAMBDA,
            bearing: "J4".into(),
            cavitation: CAVITATION_MODELS[0].into(),
            grid: [DEFAULT_LIVE_GRID.0, DEFAULT_LIVE_GRID.1],
        }
    }
}

/// A parsed query: the state and one notice per rejected value.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct ParsedState {
    /// The validated state.
    pub state: PageState,
    /// Human-readable notices (empty when everything was valid).
    pub notices: Vec<String>,
}

fn decode(s: &str) -> String {
    // Enough for our own values: '+' as space and %XX escapes.
    let bytes = s.as_bytes();
    let mut out = Vec::with_capacity(bytes.len());
    let mut i = 0;
    while i < bytes.len() {
        match bytes[i] {
            b'+' => out.push(b' '),
            b'%' if i + 2 < bytes.len() => {
                let hex = std::str::from_utf8(&bytes[i + 1..i + 3]).ok();
                match hex.and_then(|h| u8::from_str_radix(h, 16).ok()) {
                    Some(v) => {
                        out.push(v);
                        i += 2;
                    }
                    None => out.push(b'%'),
                }
            }
            c => out.push(c),
        }
        i += 1;
    }
    String::from_utf8_lossy(&out).into_owned()
}

fn number(key: &str, raw: &str, range: (f64, f64), notices: &mut Vec<String>) -> Option<f64> {
    match raw.trim().parse::<f64>() {
        Ok(v) if v.is_finite() && v >= range.0 && v <= range.1 => Some(v),
        _ => {
            notices.push(format!(
                "URL value {key}={raw} is not a number in {}–{}; using the default",
                range.0, range.1
            ));
            None
        }
    }
}

impl PageState {
    /// Parses a query string (with or without the leading `?`). Unknown keys are ignored
    /// with a notice; invalid values keep their defaults with a notice.
    pub fn parse_query(query: &str) -> ParsedState {
        let mut state = PageState::default();
        let mut notices = Vec::new();
        let query = query.strip_prefix('?').unwrap_or(query);
        for pair in query.split('&').filter(|p| !p.is_empty()) {
            let (k, v) = pair.split_once('=').unwrap_or((pair, ""));
            let (k, v) = (decode(k), decode(v));
            match k.as_str() {
                "F" => {
                    if let Some(x) = number("F", &v, LOAD_RANGE, &mut notices) {
                        state.load_n = x;
                    }
                }
                "rpm" => {
                    if let Some(x) = number("rpm", &v, SPEED_RANGE, &mut notices) {
                        state.speed_rpm = x;
                    }
                }
                "lambda" => {
                    if let Some(x) = number("lambda", &v, LAMBDA_RANGE, &mut notices) {
                        state.lambda = x;
                    }
                }
                "bearing" => {
                    if BEARINGS.contains(&v.as_str()) {
                        state.bearing = v;
                    } else {
                        notices.push(format!(
                            "URL value bearing={v} is not one of J1–J4; using J4"
                        ));
                    }
                }
                "cav" => {
                    if CAVITATION_MODELS.contains(&v.as_str()) {
                        state.cavitation = v;
                    } else {
                        notices.push(format!(
                            "URL value cav={v} is not half-sommerfeld or reynolds; using half-sommerfeld"
                        ));
                    }
                }
                "grid" => match crate::film::Grid::parse(&v) {
                    Some(g) if LIVE_GRIDS.contains(&(g.n_theta, g.n_z)) => {
                        state.grid = [g.n_theta, g.n_z];
                    }
                    _ => notices.push(format!(
                        "URL value grid={v} is not one of the live grids; using {}x{}",
                        DEFAULT_LIVE_GRID.0, DEFAULT_LIVE_GRID.1
                    )),
                },
                other => notices.push(format!("URL key `{other}` is not known; ignored")),
            }
        }
        ParsedState { state, notices }
    }

    /// The query string (without `?`) that [`PageState::parse_query`] reads back.
    pub fn to_query(&self) -> String {
        format!(
            "F={}&rpm={}&lambda={}&bearing={}&cav={}&grid={}x{}",
            self.load_n,
            self.speed_rpm,
            self.lambda,
            self.bearing,
            self.cavitation,
            self.grid[0],
            self.grid[1]
        )
    }
}

/// `parseQuery(location.search)` → `{state, notices}`.
#[wasm_bindgen(js_name = parseQuery)]
pub fn parse_query(query: &str) -> Result<JsValue, JsError> {
    Ok(serde_wasm_bindgen::to_value(&PageState::parse_query(
        query,
    ))?)
}

/// `stateQuery(state)` → the query string for `history.replaceState`; throws on a state
/// that would not validate.
#[wasm_bindgen(js_name = stateQuery)]
pub fn state_query(state: JsValue) -> Result<String, JsError> {
    let s: PageState = serde_wasm_bindgen::from_value(state)?;
    let q = s.to_query();
    let back = PageState::parse_query(&q);
    if !back.notices.is_empty() {
        return Err(JsError::new(&back.notices.join("; ")));
    }
    Ok(q)
}

/// The live grids as `[[nθ, nz], …]`, for the grid control.
#[wasm_bindgen(js_name = liveGrids)]
pub fn live_grids() -> Result<JsValue, JsError> {
    Ok(serde_wasm_bindgen::to_value(&LIVE_GRIDS)?)
}
