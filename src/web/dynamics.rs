//! The `#[wasm_bindgen]` facade of the rotordynamics (contract: docs in the module
//! [`crate::view::session`]): a `DynamicsSession` on the default rig and a decoded
//! database; each `campbell` call is one speed sweep on the session's Craig–Bampton model.
//!
//! The plain-Rust bodies ([`DynamicsSession::create`], [`DynamicsSession::campbell_view`])
//! are compiled and tested natively; the exported methods only convert.

use serde::Serialize;
use wasm_bindgen::prelude::*;

use crate::dynamics::DynamicsError;
use crate::view::{CampbellView, Session};

/// A rotordynamics session of the page: the default rig, its reduced model (built once) and
/// the database.
#[wasm_bindgen]
pub struct DynamicsSession {
    inner: Session,
}

impl DynamicsSession {
    /// Plain-Rust body of the constructor: the default rig with the database `db_bytes`.
    pub fn create(db_bytes: &[u8]) -> Result<Self, DynamicsError> {
        Ok(Self {
            inner: Session::default_rig(db_bytes)?,
        })
    }

    /// Plain-Rust body of [`DynamicsSession::campbell`].
    pub fn campbell_view(
        &mut self,
        load_n: f64,
        speed_min_rpm: f64,
        speed_max_rpm: f64,
        n_speeds: u32,
    ) -> Result<CampbellView, DynamicsError> {
        self.inner
            .campbell_view(load_n, speed_min_rpm, speed_max_rpm, n_speeds as usize)
    }
}

#[wasm_bindgen]
impl DynamicsSession {
    /// The default rig with the database `db_bytes` (the `.rldb` file's bytes).
    #[wasm_bindgen(constructor)]
    pub fn new(db_bytes: &[u8]) -> Result<DynamicsSession, JsError> {
        Ok(Self::create(db_bytes)?)
    }

    /// The Campbell diagram at end load `load_n` (N) over `n_speeds` speeds from
    /// `speed_min_rpm` to `speed_max_rpm`: `{ campbell, modes, participation,
    /// critical_speeds: [{label, whirl, speed_rpm, freq_hz}] }`.
    pub fn campbell(
        &mut self,
        load_n: f64,
        speed_min_rpm: f64,
        speed_max_rpm: f64,
        n_speeds: u32,
    ) -> Result<JsValue, JsError> {
        let view = self.campbell_view(load_n, speed_min_rpm, speed_max_rpm, n_speeds)?;
        Ok(view.serialize(&serde_wasm_bindgen::Serializer::json_compatible())?)
    }
}
