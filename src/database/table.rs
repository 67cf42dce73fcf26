//! The data model of the database: its metadata, its axes and the owned cells of one
//! build (or shard), with the checks every construction path shares.

use super::error::{Axis, DbError};
use super::records::{StateRecord, BEARING_SCALARS};
use super::shard::Shard;

/// λ of eq. 6 used for the stored M_r unless the builder says otherwise (the paper's 1.5).
pub const DEFAULT_LAMBDA: f64 = 1.5;

/// What a database is about: rig, λ of the stored M_r, bearing names, free description.
#[derive(Clone, Debug, PartialEq, serde::Serialize)]
pub struct DatabaseMeta {
    /// [`rig_fingerprint`](super::rig_fingerprint) of the rig's canonical model text.
    pub fingerprint: u64,
    /// λ of eq. 6 used for the stored M_r (finite, > 0).
    pub lambda: f64,
    /// Bearing names (1–255 bytes each, distinct), e.g. `J1 … J4`.
    pub bearing_names: Vec<String>,
    /// Free text (builder version, Reynolds grid, tolerances …), < 16 MiB.
    pub description: String,
}

impl DatabaseMeta {
    /// Metadata with λ = [`DEFAULT_LAMBDA`] and an empty description.
    pub fn new(fingerprint: u64, bearing_names: Vec<String>) -> DatabaseMeta {
        DatabaseMeta {
            fingerprint,
            lambda: DEFAULT_LAMBDA,
            bearing_names,
            description: String::new(),
        }
    }

    pub(super) fn validate(&self) -> Result<(), DbError> {
        if crate::limits::check_lambda("λ", self.lambda).is_err() {
            return Err(DbError::BadLambda(self.lambda));
        }
        let bad = |what: String| Err(DbError::BadBearingNames { what });
        if self.bearing_names.is_empty() {
            return bad("no bearings".into());
        }
        check_bearing_count(self.bearing_names.len() as u64)?;
        let mut seen = std::collections::HashSet::with_capacity(self.bearing_names.len());
        for (b, name) in self.bearing_names.iter().enumerate() {
            if name.is_empty() || name.len() > crate::limits::MAX_NAME_BYTES {
                return bad(format!(
                    "name {b} must be 1–{} bytes",
                    crate::limits::MAX_NAME_BYTES
                ));
            }
            if !seen.insert(name.as_str()) {
                return bad(format!("`{name}` repeated"));
            }
        }
        if self.description.len() >= 1 << 24 {
            return Err(DbError::DescriptionTooLong {
                len: self.description.len(),
            });
        }
        Ok(())
    }
}

/// [`DbError::TooLarge`] beyond [`crate::limits::MAX_SUPPORTS`] bearings.
pub(crate) fn check_bearing_count(n: u64) -> Result<(), DbError> {
    crate::limits::check_count(
        "bearing count",
        u128::from(n),
        crate::limits::MAX_SUPPORTS,
        "",
    )
    .map_err(DbError::TooLarge)
}

/// [`DbError::TooLarge`] if an axis, the cells or the (cell, bearing) entries of a database
/// exceed docs/limits.md (checked before anything is allocated).
pub(crate) fn check_dimensions(
    n_loads: u64,
    n_speeds: u64,
    n_cells: u64,
    n_bearings: u64,
) -> Result<(), DbError> {
    use crate::limits::{check_count, MAX_AXIS_POINTS, MAX_CELLS, MAX_DB_ENTRIES};
    let hint = "split the build into several databases";
    check_bearing_count(n_bearings)?;
    check_count("load count", n_loads.into(), MAX_AXIS_POINTS, hint)
        .and_then(|()| check_count("speed count", n_speeds.into(), MAX_AXIS_POINTS, hint))
        .and_then(|()| {
            check_count(
                "cell count (loads × speeds)",
                n_cells.into(),
                MAX_CELLS,
                hint,
            )
        })
        .and_then(|()| {
            check_count(
                "entry count (cells × bearings)",
                u128::from(n_cells) * u128::from(n_bearings),
                MAX_DB_ENTRIES,
                hint,
            )
        })
        .map_err(DbError::TooLarge)
}

/// The load × speed coefficient database (or one shard of it).
///
/// Cells are indexed `(i_load, i_speed)`. A shard database holds only the cells its
/// [`Shard`] owns. Records are kept exactly as set or decoded (unconverged entries may hold
/// NaN); the fill rule is applied by [`LookupTable::new`](super::LookupTable::new), never
/// written back.
#[derive(Clone, Debug, PartialEq)]
pub struct Database {
    meta: DatabaseMeta,
    loads: Vec<f64>,
    speeds: Vec<f64>,
    shard: Shard,
    /// Owned cells, slot = i_load · n_columns + column position.
    states: Vec<StateRecord>,
}

/// Checks an axis: non-empty, finite, strictly increasing, < 2^32 values.
pub(crate) fn validate_axis(axis: Axis, values: &[f64]) -> Result<(), DbError> {
    if values.is_empty() {
        return Err(DbError::EmptyAxis { axis });
    }
    if values.len() > u32::MAX as usize {
        return Err(DbError::BadCounts {
            what: format!("{axis} axis longer than 2^32 − 1"),
        });
    }
    for (index, &value) in values.iter().enumerate() {
        if !value.is_finite() {
            return Err(DbError::NonFiniteAxis { axis, index });
        }
        if index > 0 && value <= values[index - 1] {
            return Err(DbError::NonMonotonicAxis {
                axis,
                index,
                previous: values[index - 1],
                value,
            });
        }
    }
    Ok(())
}

impl Database {
    /// An empty full database (every cell unconverged) over `loads` (N) × `speeds` (rpm).
    ///
    /// Both axes must be non-empty, finite and strictly increasing; λ finite and positive;
    /// bearing names 1–255 bytes and distinct.
    pub fn new(meta: DatabaseMeta, loads: Vec<f64>, speeds: Vec<f64>) -> Result<Database, DbError> {
        Database::new_shard(meta, loads, speeds, Shard::FULL)
    }

    /// An empty shard: only the cells `shard` owns ([`Shard::owns`]); `shard.count` must not
    /// exceed the number of speeds.
    pub fn new_shard(
        meta: DatabaseMeta,
        loads: Vec<f64>,
        speeds: Vec<f64>,
        shard: Shard,
    ) -> Result<Database, DbError> {
        meta.validate()?;
        validate_axis(Axis::Load, &loads)?;
        validate_axis(Axis::Speed, &speeds)?;
        let shard = Shard::new(shard.index, shard.count)?;
        shard.check_grid(speeds.len())?;
        let n = loads.len() * shard.n_columns(speeds.len());
        check_dimensions(
            loads.len() as u64,
            speeds.len() as u64,
            n as u64,
            meta.bearing_names.len() as u64,
        )?;
        let states = vec![StateRecord::unconverged(meta.bearing_names.len()); n];
        Ok(Database {
            meta,
            loads,
            speeds,
            shard,
            states,
        })
    }

    /// Assembles a database from decoded parts (slots already in order, lengths checked).
    pub(crate) fn from_parts(
        meta: DatabaseMeta,
        loads: Vec<f64>,
        speeds: Vec<f64>,
        shard: Shard,
        states: Vec<StateRecord>,
    ) -> Database {
        Database {
            meta,
            loads,
            speeds,
            shard,
            states,
        }
    }

    /// Metadata.
    pub fn meta(&self) -> &DatabaseMeta {
        &self.meta
    }

    /// Replaces the free-text description (< 16 MiB).
    pub fn set_description(&mut self, description: String) -> Result<(), DbError> {
        if description.len() >= 1 << 24 {
            return Err(DbError::DescriptionTooLong {
                len: description.len(),
            });
        }
        self.meta.description = description;
        Ok(())
    }

    /// The load axis F_a, N.
    pub fn loads(&self) -> &[f64] {
        &self.loads
    }

    /// The speed axis Ω_j, rpm.
    pub fn speeds(&self) -> &[f64] {
        &self.speeds
    }

    /// The shard this database holds (`0/1` for a full database).
    pub fn shard(&self) -> Shard {
        self.shard
    }

    /// Number of loads.
    pub fn n_loads(&self) -> usize {
        self.loads.len()
    }

    /// Number of speeds.
    pub fn n_speeds(&self) -> usize {
        self.speeds.len()
    }

    /// Number of bearings.
    pub fn n_bearings(&self) -> usize {
        self.meta.bearing_names.len()
    }

    /// Number of cells held (all of them for a full database, the owned ones for a shard).
    pub fn n_cells(&self) -> usize {
        self.states.len()
    }

    fn n_columns(&self) -> usize {
        self.shard.n_columns(self.speeds.len())
    }

    /// Storage slot of a held cell (`None` outside the grid or not owned).
    pub(crate) fn slot(&self, i_load: usize, i_speed: usize) -> Option<usize> {
        if i_load >= self.loads.len() || i_speed >= self.speeds.len() {
            return None;
        }
        let p = self.shard.column_position(i_speed)?;
        Some(i_load * self.n_columns() + p)
    }

    /// The cell `(i_load, i_speed)` of a held slot.
    pub(crate) fn cell_of_slot(&self, slot: usize) -> (usize, usize) {
        let nc = self.n_columns();
        (slot / nc, (slot % nc) * self.shard.count + self.shard.index)
    }

    /// The state of cell (`i_load`, `i_speed`), `None` outside the grid or not owned.
    pub fn state(&self, i_load: usize, i_speed: usize) -> Option<&StateRecord> {
        self.slot(i_load, i_speed).map(|s| &self.states[s])
    }

    /// Stores the solved state of cell (`i_load`, `i_speed`).
    ///
    /// Errors: [`DbError::CellOutOfRange`], [`DbError::NotOwned`] (shard),
    /// [`DbError::BearingCountMismatch`], and [`DbError::NonFinite`] if the state is converged
    /// and its residual, or any value of a converged bearing, is NaN or infinite (such a
    /// record could not be decoded again).
    pub fn set_state(
        &mut self,
        i_load: usize,
        i_speed: usize,
        state: StateRecord,
    ) -> Result<(), DbError> {
        if i_load >= self.loads.len() || i_speed >= self.speeds.len() {
            return Err(DbError::CellOutOfRange {
                i_load,
                i_speed,
                n_loads: self.loads.len(),
                n_speeds: self.speeds.len(),
            });
        }
        let slot = self
            .slot(i_load, i_speed)
            .ok_or_else(|| DbError::NotOwned {
                i_load,
                i_speed,
                shard: self.shard.to_string(),
            })?;
        if state.bearings.len() != self.n_bearings() {
            return Err(DbError::BearingCountMismatch {
                expected: self.n_bearings(),
                found: state.bearings.len(),
            });
        }
        check_finite(&state, i_load, i_speed)?;
        self.states[slot] = state;
        Ok(())
    }

    /// The held cells `(i_load, i_speed, state)` in storage order (load-major).
    pub fn cells(&self) -> impl Iterator<Item = (usize, usize, &StateRecord)> + '_ {
        self.states.iter().enumerate().map(|(s, st)| {
            let (i, j) = self.cell_of_slot(s);
            (i, j, st)
        })
    }

    /// The states in storage order (what the file stores), for the format and lookup code.
    pub(crate) fn states_slice(&self) -> &[StateRecord] {
        &self.states
    }

    /// Number of held states whose coupled equilibrium converged.
    pub fn converged_states(&self) -> usize {
        self.states.iter().filter(|s| s.converged).count()
    }

    /// Converged states / held states (a shard counts only its own cells).
    pub fn converged_fraction(&self) -> f64 {
        self.converged_states() as f64 / self.states.len() as f64
    }

    /// Number of valid (state converged and bearing converged) entries of bearing `b`.
    pub fn valid_entries(&self, b: usize) -> usize {
        self.states.iter().filter(|s| s.is_valid(b)).count()
    }

    /// The held part of this database that `shard` owns, as a shard database (this database
    /// must be full). Used to write shards and in tests; a builder normally starts from
    /// [`Database::new_shard`].
    pub fn extract_shard(&self, shard: Shard) -> Result<Database, DbError> {
        if !self.shard.is_full() {
            return Err(DbError::IncompleteDatabase {
                shard: self.shard.to_string(),
            });
        }
        let mut out = Database::new_shard(
            self.meta.clone(),
            self.loads.clone(),
            self.speeds.clone(),
            shard,
        )?;
        for (i, j) in shard.cells(self.n_loads(), self.n_speeds()) {
            let s = self.states[self.slot(i, j).expect("full database holds every cell")].clone();
            let slot = out.slot(i, j).expect("shard owns its cells");
            out.states[slot] = s;
        }
        Ok(out)
    }
}

/// [`DbError::NonFinite`] for the first non-finite value of a converged state.
pub(crate) fn check_finite(
    state: &StateRecord,
    i_load: usize,
    i_speed: usize,
) -> Result<(), DbError> {
    if !state.converged {
        return Ok(());
    }
    let err = |field: &str, bearing| DbError::NonFinite {
        field: field.to_string(),
        i_load,
        i_speed,
        bearing,
    };
    if !state.residual.is_finite() {
        return Err(err("residual", None));
    }
    for (b, r) in state.bearings.iter().enumerate() {
        if !r.converged {
            continue;
        }
        if let Some(f) = r.values().iter().position(|v| !v.is_finite()) {
            return Err(err(BEARING_SCALARS[f].0, Some(b)));
        }
    }
    Ok(())
}
