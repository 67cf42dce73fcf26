//! The database builder core: coupled equilibria (paper §2.4, eqs. 12–14) over a load × speed
//! grid, one speed column at a time with continuation along the load axis.
//!
//! Pure and serial (no threads, no clock), so that it also runs in wasm; the native CLI
//! `rotorlab build-db` runs [`solve_column`] on a thread pool over the speed columns.
//!
//! Per column Ω_j the builder solves the loads in increasing order, each warm-started from the
//! last converged load of the column (continuation, full Newton steps by default, see
//! [`BuildOptions::warm_relaxation`]). A point that fails is retried cold (the
//! equilibrium solver's own single-bearing seeds); points that still fail are retried, after
//! the forward pass, from the nearest converged neighbour above them, descending, so that one
//! recovered point can seed the next one down. A point that fails every attempt becomes an
//! unconverged record ([`StateRecord::converged`] false, values NaN). A converged record never
//! holds a non-finite value: a bearing whose outputs are not all finite is flagged
//! unconverged. The result of a column depends only on the rig, the column's loads and speed
//! and the options, so a sharded or multi-threaded build is bit-for-bit the serial one.

use std::borrow::Cow;

use super::{BearingRecord, Database, DatabaseMeta, DbError, Shard, StateRecord};
use crate::equilibrium::{
    BearingState, EquilibriumError, EquilibriumState, HydrodynamicFilms, NewtonOptions,
    PointOptions, Relaxation, Rig,
};
use crate::film::{CoefficientMethod, Grid};
use crate::rotor::RotorModel;

/// Options of a database build.
#[derive(Debug, Clone, PartialEq)]
pub struct BuildOptions {
    /// Reynolds grid of every journal. `None`: the grid the rig was built with. `Some(g)`
    /// different from the rig's grid: the builder solves on the rig rebuilt with `g`.
    pub grid: Option<Grid>,
    /// λ of eq. 6 for the stored M_r (finite, > 0; the paper's 1.5).
    pub lambda: f64,
    /// Newton controls of every coupled solve (eq. 14 tolerances, relaxation, limit).
    pub newton: NewtonOptions,
    /// Step relaxation of a solve warm-started from a neighbouring converged state. Default:
    /// full Newton steps ([`Relaxation::fixed`]`(1.0)`) — from a state one grid step away
    /// Newton converges in 2–3 iterations instead of the 5 that the damped start
    /// (`newton.relaxation`, the paper's 0.4 growing) takes. A warm solve that fails is
    /// retried from the same start with `newton.relaxation` before anything else. `None`:
    /// `newton.relaxation` for warm solves too.
    pub warm_relaxation: Option<Relaxation>,
    /// How the stored K and C are obtained. Default: the paper's centred differences of
    /// eq. 16 (the database is built offline, so the exact-tangent shortcut that the live
    /// solve uses — within 3e-4 of eq. 16, docs/validation.md — is not needed here).
    pub coefficient_method: CoefficientMethod,
}

impl Default for BuildOptions {
    /// The rig's own grid, λ = [`super::DEFAULT_LAMBDA`], default Newton options, full Newton
    /// steps from warm starts.
    fn default() -> Self {
        Self {
            grid: None,
            lambda: super::DEFAULT_LAMBDA,
            newton: NewtonOptions::default(),
            warm_relaxation: Some(Relaxation::fixed(1.0)),
            coefficient_method: CoefficientMethod::CentredDifferences,
        }
    }
}

impl BuildOptions {
    fn point_options(&self, relaxation: Option<Relaxation>) -> PointOptions {
        PointOptions {
            newton: NewtonOptions {
                relaxation: relaxation.unwrap_or(self.newton.relaxation),
                ..self.newton
            },
            lambda: self.lambda,
            coefficients: true,
            pressure_field: false,
        }
    }

    /// The free-text description a build with these options writes into the database: crate
    /// version, film grid, λ and the Newton tolerances (no time stamp, so that rebuilding or
    /// sharding gives identical files).
    pub fn description(&self, rig: &Rig) -> String {
        let g = self.grid.unwrap_or_else(|| rig_grid(rig));
        let n = &self.newton;
        format!(
            "rotorlab {} build-db; film grid {}x{}; lambda {}; newton tol_rel {:e}, tol_abs {:e}, \
             tol_closure {:e}, max_iterations {}, relaxation {}/{}/{}, film_moments {}; \
             continuation along load (warm relaxation {}), cold and neighbour retries",
            crate::VERSION,
            g.n_theta,
            g.n_z,
            self.lambda,
            n.tol_rel,
            n.tol_abs,
            n.tol_closure,
            n.max_iterations,
            n.relaxation.initial,
            n.relaxation.max,
            n.relaxation.growth,
            n.film_moments,
            self.warm_relaxation
                .map_or("as cold".to_string(), |r| format!(
                    "{}/{}/{}",
                    r.initial, r.max, r.growth
                ))
        )
    }
}

/// The film grid of the rig's first journal (all journals of a [`Rig`] share one grid).
fn rig_grid(rig: &Rig) -> Grid {
    rig.system
        .bearings
        .first()
        .map_or_else(Grid::default, |b| b.grid)
}

/// The rig on `opts.grid` (borrowed when it already is on that grid).
fn rig_on_grid<'a>(rig: &'a Rig, opts: &BuildOptions) -> Result<Cow<'a, Rig>, EquilibriumError> {
    match opts.grid {
        Some(g) if rig.system.bearings.iter().any(|b| b.grid != g) => {
            Ok(Cow::Owned(Rig::new(rig.model.clone(), Some(g))?))
        }
        _ => Ok(Cow::Borrowed(rig)),
    }
}

/// [`super::rig_fingerprint`] of a rotor model: FNV-1a-64 of its canonical text, which is the
/// `Debug` rendering of the parsed model (every value at full f64 precision, independent of
/// the comments and formatting of the file it came from).
pub fn model_fingerprint(model: &RotorModel) -> u64 {
    super::rig_fingerprint(&format!("{model:?}"))
}

/// The empty database (every cell unconverged) a build of `rig` writes into: fingerprint of
/// the rig's model, λ and description from `opts`, the rig's journal names.
pub fn empty_database(
    rig: &Rig,
    loads: &[f64],
    speeds: &[f64],
    shard: Shard,
    opts: &BuildOptions,
) -> Result<Database, DbError> {
    let mut meta = DatabaseMeta::new(model_fingerprint(&rig.model), rig.system.names.clone());
    meta.lambda = opts.lambda;
    meta.description = opts.description(rig);
    Database::new_shard(meta, loads.to_vec(), speeds.to_vec(), shard)
}

/// The database record of one journal of a converged coupled equilibrium (same names, the
/// one conversion). A bearing with any non-finite output is flagged unconverged (values kept).
impl From<&BearingState> for BearingRecord {
    fn from(b: &BearingState) -> Self {
        let mut r = BearingRecord {
            k: b.k,
            c: b.c,
            eccentricity: b.eccentricity,
            attitude_rad: b.attitude_rad,
            inclination_rad: b.inclination_rad,
            inclination_azimuth_rad: b.inclination_azimuth_rad,
            q_r: b.q_r,
            m_r: b.m_r,
            pressure_max_pa: b.pressure_max_pa,
            film_min_m: b.film_min_m,
            converged: true,
        };
        r.converged = r.values().iter().all(|v| v.is_finite());
        r
    }
}

/// The database record of a converged coupled equilibrium (M_r at the λ it was solved with).
/// A bearing with any non-finite output is flagged unconverged (values kept); a non-finite
/// residual makes the whole state unconverged.
impl From<&EquilibriumState> for StateRecord {
    fn from(state: &EquilibriumState) -> Self {
        StateRecord {
            converged: state.converged && state.residual_rel.is_finite(),
            iterations: u32::try_from(state.iterations).unwrap_or(u32::MAX),
            residual: state.residual_rel,
            bearings: state.bearings.iter().map(BearingRecord::from).collect(),
        }
    }
}

/// The record of a point that failed every attempt: NaN values, the iterations and residual of
/// the last attempt when the solver reported them.
fn failed_record(n_bearings: usize, last: Option<&EquilibriumError>) -> StateRecord {
    let mut r = StateRecord::unconverged(n_bearings);
    if let Some(EquilibriumError::NotConverged {
        iterations,
        residual_rel,
        ..
    }) = last
    {
        r.iterations = u32::try_from(*iterations).unwrap_or(u32::MAX);
        r.residual = *residual_rel;
    }
    r
}

/// One speed column: the coupled equilibria at `loads` (N, in the model's end-load direction;
/// any order, solved in increasing order) and `speed_rpm`, one [`StateRecord`] per load in the
/// order given. See the module documentation for continuation and recovery. Never panics and
/// never fails as a whole: a rig that cannot be set up at this speed gives a column of
/// unconverged records.
pub fn solve_column(
    rig: &Rig,
    loads: &[f64],
    speed_rpm: f64,
    opts: &BuildOptions,
) -> Vec<StateRecord> {
    solve_column_with_progress(rig, loads, speed_rpm, opts, &mut |_| {})
}

/// [`solve_column`], calling `progress(1)` after each point of the forward pass (once per
/// load).
pub fn solve_column_with_progress(
    rig: &Rig,
    loads: &[f64],
    speed_rpm: f64,
    opts: &BuildOptions,
    progress: &mut dyn FnMut(usize),
) -> Vec<StateRecord> {
    let n_bearings = rig.system.names.len();
    let rig = match rig_on_grid(rig, opts) {
        Ok(r) => r,
        Err(_) => {
            progress(loads.len());
            return vec![StateRecord::unconverged(n_bearings); loads.len()];
        }
    };
    let mut films = match rig.films(speed_rpm) {
        Ok(f) => f,
        Err(_) => {
            progress(loads.len());
            return vec![StateRecord::unconverged(n_bearings); loads.len()];
        }
    };
    films.coefficient_method = opts.coefficient_method;
    let popts = opts.point_options(None);
    let popts_warm = opts.point_options(opts.warm_relaxation);
    // Solve order: increasing load (stable for equal loads).
    let mut order: Vec<usize> = (0..loads.len()).collect();
    order.sort_by(|&a, &b| loads[a].total_cmp(&loads[b]));

    let mut solved: Vec<Option<EquilibriumState>> = vec![None; loads.len()];
    let mut last_error: Vec<Option<EquilibriumError>> = vec![None; loads.len()];
    // One solve; a failure or a non-finite residual is an error.
    let solve = |films: &mut HydrodynamicFilms,
                 k: usize,
                 warm: Option<&EquilibriumState>,
                 p: &PointOptions|
     -> Result<EquilibriumState, EquilibriumError> {
        rig.solve(films, loads[k], speed_rpm, warm, p)
            .and_then(|s| {
                if StateRecord::from(&s).converged {
                    Ok(s)
                } else {
                    Err(EquilibriumError::Model("non-finite residual".into()))
                }
            })
    };
    // From a warm start: full steps, then the damped relaxation (cold: damped only).
    let attempt = |films: &mut HydrodynamicFilms,
                   k: usize,
                   warm: Option<&EquilibriumState>|
     -> Result<EquilibriumState, EquilibriumError> {
        match warm {
            Some(_) if popts_warm != popts => {
                solve(films, k, warm, &popts_warm).or_else(|_| solve(films, k, warm, &popts))
            }
            _ => solve(films, k, warm, &popts),
        }
    };

    // Forward pass: continuation from the last converged load, then cold.
    let mut previous: Option<usize> = None;
    for &k in &order {
        let warm = previous.and_then(|p| solved[p].as_ref());
        let mut result = attempt(&mut films, k, warm);
        if result.is_err() && warm.is_some() {
            result = attempt(&mut films, k, None);
        }
        match result {
            Ok(s) => {
                solved[k] = Some(s);
                previous = Some(k);
            }
            Err(e) => last_error[k] = Some(e),
        }
        progress(1);
    }

    // Recovery pass, descending: from the nearest converged neighbour above (the one below
    // was the forward pass's warm start).
    for pos in (0..order.len()).rev() {
        let k = order[pos];
        if solved[k].is_some() {
            continue;
        }
        let above = order[pos + 1..]
            .iter()
            .copied()
            .find(|&m| solved[m].is_some());
        if let Some(m) = above {
            let warm = solved[m].clone();
            match attempt(&mut films, k, warm.as_ref()) {
                Ok(s) => solved[k] = Some(s),
                Err(e) => last_error[k] = Some(e),
            }
        }
    }

    solved
        .iter()
        .zip(&last_error)
        .map(|(s, e)| match s {
            Some(s) => StateRecord::from(s),
            None => failed_record(n_bearings, e.as_ref()),
        })
        .collect()
}

/// Builds the (shard of the) database of `rig` over `loads` (N) × `speeds` (rpm), serially,
/// column by column ([`solve_column`]). `progress(n)` is called with the number of states just
/// finished (one per point). Errors: the axes, shard or λ are invalid ([`Database::new_shard`]).
pub fn build_database(
    rig: &Rig,
    loads: &[f64],
    speeds: &[f64],
    shard: Shard,
    opts: &BuildOptions,
    progress: &mut dyn FnMut(usize),
) -> Result<Database, DbError> {
    let mut db = empty_database(rig, loads, speeds, shard, opts)?;
    let rig = rig_on_grid(rig, opts).map_err(|e| DbError::BadCounts {
        what: format!("the rig cannot be built on the requested grid: {e}"),
    })?;
    for j in shard.speed_columns(speeds.len()) {
        let column = solve_column_with_progress(&rig, loads, speeds[j], opts, progress);
        store_column(&mut db, j, column)?;
    }
    Ok(db)
}

/// Stores a solved column (from [`solve_column`] over the database's loads) as speed column
/// `i_speed`.
pub fn store_column(
    db: &mut Database,
    i_speed: usize,
    column: Vec<StateRecord>,
) -> Result<(), DbError> {
    for (i, state) in column.into_iter().enumerate() {
        db.set_state(i, i_speed, state)?;
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn fingerprint_ignores_file_formatting() {
        let text = std::fs::read_to_string(concat!(
            env!("CARGO_MANIFEST_DIR"),
            "/rigs/three-disk-four-support.toml"
        ))
        .unwrap();
        let a = RotorModel::from_toml_str(&text).unwrap();
        let reformatted = format!("# a comment\n\n{}", text.replace(" = ", "="));
        let a2 = RotorModel::from_toml_str(&reformatted).unwrap();
        assert_eq!(model_fingerprint(&a), model_fingerprint(&a2));
        assert_eq!(
            model_fingerprint(&a),
            model_fingerprint(&RotorModel::default_rig())
        );
        let mut b = a.clone();
        b.gravity = !b.gravity;
        assert_ne!(model_fingerprint(&a), model_fingerprint(&b));
    }
}
