//! The `#[wasm_bindgen]` facade of the rotordynamics (contract: docs in the module
//! [`crate::view::session`]): a `DynamicsSession` on the default rig and a decoded
//! database; each `campbell` call is one speed sweep on the session's Craig–Bampton model.

use wasm_bindgen::prelude::*;

use crate::view::{CampbellView, Session};

/// A rotordynamics session of the page: the default rig, its reduced model (built once) and
/// the database.
#[wasm_bindgen]
pub struct DynamicsSession {
    inner: Session,
}

/// What `campbell` returns: the view plus the time it took.
#[derive(serde::Serialize)]
struct CampbellReply<'a> {
    #[serde(flatten)]
    view: &'a CampbellView,
    elapsed_ms: f64,
}

#[wasm_bindgen]
impl DynamicsSession {
    /// The default rig with the database `db_bytes` (the `.rldb` file's bytes).
    #[wasm_bindgen(constructor)]
    pub fn new(db_bytes: &[u8]) -> Result<DynamicsSession, JsError> {
        let inner = Session::default_rig(db_bytes).map_err(|e| JsError::new(&e.to_string()))?;
        Ok(DynamicsSession { inner })
    }

    /// The Campbell diagram at end load `load_n` (N) over `n_speeds` speeds from
    /// `speed_min_rpm` to `speed_max_rpm`: `{ campbell, modes, participation,
    /// critical_speeds: [{label, whirl, speed_rpm, freq_hz}], elapsed_ms }`.
    pub fn campbell(
        &mut self,
        load_n: f64,
        speed_min_rpm: f64,
        speed_max_rpm: f64,
        n_speeds: u32,
    ) -> Result<JsValue, JsError> {
        let t0 = js_sys::Date::now();
        let view = self
            .inner
            .campbell_view(load_n, speed_min_rpm, speed_max_rpm, n_speeds as usize)
            .map_err(|e| JsError::new(&e.to_string()))?;
        let reply = CampbellReply {
            view: &view,
            elapsed_ms: js_sys::Date::now() - t0,
        };
        reply
            .serialize(&serde_wasm_bindgen::Serializer::json_compatible())
            .map_err(|e| JsError::new(&e.to_string()))
    }
}

use serde::Serialize;
