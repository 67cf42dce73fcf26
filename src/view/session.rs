//! The page's dynamics session on one rig and one database: the Craig–Bampton model is
//! built once, then each Campbell request at a new end load is a speed sweep of small
//! eigen-solves, returned as the page's charts (what the page's `DynamicsSession` calls;
//! pure Rust so that native tests and benches can run it).

use serde::{Deserialize, Serialize};

use super::dynamics::{
    campbell_data, critical_summaries, mode_shape_data, participation_data, CriticalSummary,
};
use crate::database::{Database, LookupTable};
use crate::dynamics::{
    campbell, linspace, Campbell, CampbellOptions, DynamicModel, DynamicsError, TableSource,
};
use crate::plot::{CampbellData, ModeShapeData, ParticipationData};
use crate::rotor::{Assembly, RotorModel};

/// Fixed-interface modes of the session's Craig–Bampton model (28 coordinates with the
/// journal x, y DOFs and the residual vectors). This keeps the lowest 8 whirl frequencies of
/// the default rig within ~2e-5 relative of the full model (docs/validation.md,
/// "Rotordynamics").
pub const SESSION_CB_MODES: usize = 6;

/// What one Campbell request returns (the plot types of [`crate::plot`]).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct CampbellView {
    /// The Campbell chart.
    pub campbell: CampbellData,
    /// Mode shapes at the critical speeds (or of the lowest branches if none cross 1X).
    pub modes: ModeShapeData,
    /// Participation bars at the same states.
    pub participation: ParticipationData,
    /// The critical speeds, sorted by speed.
    pub critical_speeds: Vec<CriticalSummary>,
}

/// A rig, its reduced model and a database lookup table.
#[derive(Debug, Clone)]
pub struct Session {
    /// The rotor model.
    pub rotor: RotorModel,
    /// Its assembly.
    pub assembly: Assembly,
    /// The eigen-model (Craig–Bampton).
    pub model: DynamicModel,
    /// The database, filled for lookups.
    pub table: LookupTable,
    /// Options of every sweep.
    pub options: CampbellOptions,
}

impl Session {
    /// A session on `rotor` with `db` (its bearing names must match the journals').
    pub fn new(rotor: RotorModel, db: &Database) -> Result<Self, DynamicsError> {
        let assembly = Assembly::new(&rotor)?;
        let table = db.lookup_table()?;
        let model = DynamicModel::craig_bampton(&assembly, SESSION_CB_MODES, &[])?;
        // Fail early on a database of another rig.
        TableSource::new(&table, &assembly, table.loads()[0], true)?;
        Ok(Self {
            rotor,
            assembly,
            model,
            table,
            options: CampbellOptions::default(),
        })
    }

    /// The default rig with a database decoded from its binary form.
    pub fn default_rig(db_bytes: &[u8]) -> Result<Self, DynamicsError> {
        Self::new(RotorModel::default_rig(), &Database::from_bytes(db_bytes)?)
    }

    /// The Campbell diagram at end load `load_n` (N) over `n_speeds` equally spaced speeds
    /// from `speed_min_rpm` to `speed_max_rpm` (coordinates outside the database are clamped
    /// and flagged).
    pub fn campbell(
        &self,
        load_n: f64,
        speed_min_rpm: f64,
        speed_max_rpm: f64,
        n_speeds: usize,
    ) -> Result<Campbell, DynamicsError> {
        let speeds = linspace(speed_min_rpm, speed_max_rpm, n_speeds)?;
        let mut src = TableSource::new(&self.table, &self.assembly, load_n, true)?;
        campbell(&self.model, &mut src, &speeds, &self.options)
    }

    /// [`Self::campbell`] converted to the page's charts.
    pub fn campbell_view(
        &self,
        load_n: f64,
        speed_min_rpm: f64,
        speed_max_rpm: f64,
        n_speeds: usize,
    ) -> Result<CampbellView, DynamicsError> {
        let c = self.campbell(load_n, speed_min_rpm, speed_max_rpm, n_speeds)?;
        let state = format!("F = {load_n} N");
        Ok(CampbellView {
            campbell: campbell_data(&c, &format!("Campbell diagram, {state}")),
            modes: mode_shape_data(
                &self.model,
                &self.assembly,
                &self.rotor,
                &c,
                &format!("Mode shapes, {state}"),
                &state,
            ),
            participation: participation_data(
                &self.model,
                &c,
                &format!("Support participation, {state}"),
                &state,
            )?,
            critical_speeds: critical_summaries(&c),
        })
    }
}
