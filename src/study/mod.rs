//! The paper's study (§3) on a rig: support redistribution under end load (Figs. 8–12) and
//! its modal consequences (Figs. 13–15), with the paper's headline numbers side by side.
//!
//! Pure Rust (no files, no clock, no threads): [`run`] computes a [`Study`] — plain data, so
//! tests can assert on it — and [`report::render`] turns it into Markdown plus SVG figures
//! drawn by the same plot functions as the page. The `rotorlab study` CLI writes them.
//!
//! * [`support`] — load columns of coupled equilibria, traces T_r(K), T_r(C), M_r (§3.1);
//! * [`film_states`] — Fig. 9's states at prescribed M_r of J4 (root finding in load);
//! * [`critical`] — the first synchronous critical speed (Fig. 12's speed);
//! * [`modal`] — Figs. 13–15 with `crate::dynamics` (Campbell, branch continuation over
//!   load by cMAC, participation);
//! * [`validation`] — the literature comparisons;
//! * [`paper`] — the paper's published numbers (reference text only).

pub mod critical;
pub mod film_states;
pub mod modal;
pub mod paper;
pub mod report;
pub mod support;
pub mod validation;

use serde::Serialize;

use crate::database::{Database, DbError};
use crate::equilibrium::{EquilibriumError, PointOptions, Rig};
use crate::film::FilmError;
use crate::units::linspace;

pub use critical::{first_synchronous_critical, FirstCritical};
pub use film_states::{find_m_r, FilmCase};
pub use support::{LoadColumn, TraceChanges};
pub use validation::ValidationRow;

pub use crate::view::database::{DatabaseSummary, MrRanges};

/// Why the study could not be run.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum StudyError {
    /// Bad options.
    #[error("input: {0}")]
    Input(String),
    /// A coupled equilibrium needed for a figure failed.
    #[error("equilibrium: {0}")]
    Equilibrium(#[from] EquilibriumError),
    /// A film solve of the validation section failed.
    #[error("film: {0}")]
    Film(#[from] FilmError),
    /// The database.
    #[error("database: {0}")]
    Database(#[from] DbError),
    /// Modal analysis.
    #[error("dynamics: {0}")]
    Dynamics(String),
    /// Drawing a figure.
    #[error("plot: {0}")]
    Plot(#[from] crate::plot::PlotError),
}

/// What to compute.
#[derive(Debug, Clone, PartialEq)]
pub struct StudyOptions {
    /// Quick (coarse) run: fewer loads, speeds and search points.
    pub quick: bool,
    /// End loads of every load column, N (increasing; the paper's 0–30 N).
    pub loads_n: Vec<f64>,
    /// Speeds of Fig. 8, rpm.
    pub fig8_speeds_rpm: Vec<f64>,
    /// Speed of Figs. 10–11 and the T_r table, rpm (the paper's 3000).
    pub coefficient_speed_rpm: f64,
    /// Target M_r of J4 for Fig. 9 (the paper's 0.3, 0.6, 0.9).
    pub fig9_targets: Vec<f64>,
    /// Speed of Fig. 9, rpm.
    pub fig9_speed_rpm: f64,
    /// Load step of Fig. 9's continuation, N.
    pub fig9_step_n: f64,
    /// Largest end load tried for Fig. 9, N.
    pub fig9_max_load_n: f64,
    /// Tolerance on M_r of Fig. 9's root finding.
    pub fig9_tol: f64,
    /// Speed range of the first-critical-speed search, rpm.
    pub critical_range_rpm: (f64, f64),
    /// Grid speeds of that search (bracketing), then refined.
    pub critical_grid: usize,
    /// Grid of the database built when none is given: loads (N) and speeds (rpm).
    pub database_grid: (Vec<f64>, Vec<f64>),
    /// Bootstrap samples of λ_RMS (the paper's 1000).
    pub bootstrap_samples: usize,
    /// Recompute the film comparisons of the validation section.
    pub validation_film: bool,
    /// Equilibrium options (λ of M_r, Newton controls).
    pub point: PointOptions,
    /// Loads of the modal branch continuation (Figs. 13–15), N; empty: no modal part.
    pub modal_loads_n: Vec<f64>,
    /// Speeds of every Campbell sweep of the modal part, rpm.
    pub modal_speeds_rpm: Vec<f64>,
}

impl StudyOptions {
    /// The full study: loads 0:30:31, Fig. 8 at 1000, 3000, 5000, 8000 rpm, database grid
    /// 0:30:31 × 1000:8000:71 (the shipped database's), 1000 bootstrap samples.
    pub fn full() -> Self {
        StudyOptions {
            quick: false,
            loads_n: linspace(0.0, 30.0, 31),
            fig8_speeds_rpm: vec![1000.0, 3000.0, 5000.0, 8000.0],
            coefficient_speed_rpm: 3000.0,
            fig9_targets: vec![0.3, 0.6, 0.9],
            fig9_speed_rpm: 3000.0,
            fig9_step_n: 5.0,
            fig9_max_load_n: 400.0,
            fig9_tol: 1e-4,
            critical_range_rpm: (1000.0, 16000.0),
            critical_grid: 61,
            database_grid: (linspace(0.0, 30.0, 31), linspace(1000.0, 8000.0, 71)),
            bootstrap_samples: 1000,
            validation_film: true,
            point: PointOptions::default(),
            modal_loads_n: linspace(0.0, 30.0, 31),
            modal_speeds_rpm: linspace(1000.0, 8000.0, 71),
        }
    }

    /// The quick study for CI: loads 0:30:7, Fig. 8 at 1000, 3000, 8000 rpm, a 7 × 4
    /// database, coarser searches, no recomputed film validation.
    pub fn quick() -> Self {
        StudyOptions {
            quick: true,
            loads_n: linspace(0.0, 30.0, 7),
            fig8_speeds_rpm: vec![1000.0, 3000.0, 8000.0],
            fig9_step_n: 20.0,
            fig9_tol: 1e-3,
            critical_grid: 31,
            database_grid: (linspace(0.0, 30.0, 7), linspace(1000.0, 8000.0, 4)),
            bootstrap_samples: 200,
            validation_film: false,
            modal_loads_n: linspace(0.0, 30.0, 7),
            modal_speeds_rpm: linspace(1000.0, 8000.0, 15),
            ..Self::full()
        }
    }
}

/// Everything the report shows.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Study {
    /// Whether this is the quick variant.
    pub quick: bool,
    /// The rig's name and description (from its model file).
    pub rig: (String, String),
    /// Journal names.
    pub journals: Vec<String>,
    /// λ of M_r.
    pub lambda: f64,
    /// The journals' film bearings (for the non-dimensional coefficients).
    pub bearings: Vec<crate::film::Bearing>,
    /// Fig. 8: one column per speed.
    pub fig8: Vec<LoadColumn>,
    /// Figs. 10–11 and the T_r table: the column at the coefficient speed.
    pub coefficients: LoadColumn,
    /// T_r changes at the coefficient speed (first → last load).
    pub trace_changes: TraceChanges,
    /// M_r of J4 at which J4's K_xy changes sign along the coefficient column.
    pub kxy_sign_changes_j4: Vec<f64>,
    /// Fig. 9.
    pub fig9: Vec<FilmCase>,
    /// K_xy of J4 at each Fig. 9 state (N/m), to follow the sign beyond the load range.
    pub fig9_kxy_j4: Vec<f64>,
    /// Figs. 10–11 for J4 over an extended load range (0 to the largest Fig. 9 load), at the
    /// coefficient speed, so that J4's M_r spans the paper's range.
    pub j4_extended: Option<LoadColumn>,
    /// M_r of J4 at which J4's K_xy changes sign along the extended column.
    pub kxy_sign_changes_j4_extended: Vec<f64>,
    /// The first synchronous critical speed at the first load.
    pub critical: Option<FirstCritical>,
    /// Fig. 12: the column at the first critical speed.
    pub fig12: Option<LoadColumn>,
    /// Database statistics.
    pub database: DatabaseSummary,
    /// Figs. 13–15 (None when not requested).
    pub modal: Option<modal::ModalStudy>,
    /// Validation rows.
    pub validation: Vec<ValidationRow>,
    /// Coupled equilibria solved in total (without the database).
    pub equilibria_solved: usize,
}

/// Index of the journal named `name`.
pub fn journal_index(journals: &[String], name: &str) -> Option<usize> {
    journals.iter().position(|j| j == name)
}

/// Database statistics; `m_r_load_n` is the load of the M_r ranges (25 N in the paper).
pub fn summarize_database(
    db: &Database,
    source: &str,
    bootstrap_samples: usize,
    m_r_load_n: f64,
) -> DatabaseSummary {
    let names = &db.meta().bearing_names;
    let m_r_ranges = (|| {
        let (j1, j3, j4) = (
            journal_index(names, "J1")?,
            journal_index(names, "J3")?,
            journal_index(names, "J4")?,
        );
        let mut inc = Vec::new();
        let mut r41 = Vec::new();
        let mut r43 = Vec::new();
        for j in 0..db.n_speeds() {
            let col = support::column_from_database(db, j)?;
            let (Some(a), Some(b1), Some(b3), Some(b4)) = (
                col.at_load(0.0, j4),
                col.at_load(m_r_load_n, j1),
                col.at_load(m_r_load_n, j3),
                col.at_load(m_r_load_n, j4),
            ) else {
                continue;
            };
            inc.push(100.0 * (b4.m_r - a.m_r) / a.m_r);
            r41.push(b4.m_r / b1.m_r);
            r43.push(b4.m_r / b3.m_r);
        }
        let range = |v: &[f64]| {
            (
                v.iter().copied().fold(f64::INFINITY, f64::min),
                v.iter().copied().fold(f64::NEG_INFINITY, f64::max),
            )
        };
        (!inc.is_empty()).then(|| MrRanges {
            load_n: m_r_load_n,
            j4_increase_pct: range(&inc),
            ratio_j4_j1: range(&r41),
            ratio_j4_j3: range(&r43),
            n_speeds: inc.len(),
        })
    })();
    DatabaseSummary {
        m_r_ranges,
        ..DatabaseSummary::new(db, source, bootstrap_samples)
    }
}

/// Builds a database of `rig` on `loads × speeds` with the database builder
/// ([`crate::database::build::build_database`]), reporting every finished speed column.
pub fn build_database(
    rig: &Rig,
    loads_n: &[f64],
    speeds_rpm: &[f64],
    opts: &PointOptions,
    progress: &mut dyn FnMut(&str),
) -> Result<Database, StudyError> {
    let mut done = 0usize;
    let per_column = loads_n.len().max(1);
    let n_states = per_column * speeds_rpm.len();
    let db = crate::database::build::build_database(
        rig,
        loads_n,
        speeds_rpm,
        crate::database::Shard::FULL,
        &support::build_options(opts),
        &mut |n| {
            done += n;
            if done % per_column == 0 {
                progress(&format!("database: {done} of {n_states} states"));
            }
        },
    )?;
    Ok(db)
}

/// M_r of journal `j` at which its K_xy changes sign along the load column `col`.
fn kxy_sign_changes(col: &LoadColumn, j: usize) -> Vec<f64> {
    let pts: Vec<(f64, f64)> = (0..col.loads_n.len())
        .filter_map(|i| col.at(i, j).map(|r| (r.m_r, r.k[0][1])))
        .collect();
    support::sign_changes(&pts)
}

/// Fig. 9's states, each target continued from the previous one, and K_xy of J4 at each.
fn fig9_states(
    rig: &Rig,
    j4: usize,
    opts: &StudyOptions,
    progress: &mut dyn FnMut(&str),
    solved: &mut usize,
) -> Result<(Vec<FilmCase>, Vec<f64>), StudyError> {
    let p = &opts.point;
    let mut fig9 = Vec::new();
    let mut fig9_kxy_j4 = Vec::new();
    let mut cont = None;
    for &t in &opts.fig9_targets {
        progress(&format!("Fig. 9: J4 at M_r = {t}"));
        let (case, next) = find_m_r(
            rig,
            j4,
            opts.fig9_speed_rpm,
            t,
            cont.take(),
            opts.fig9_step_n,
            opts.fig9_max_load_n,
            opts.fig9_tol,
            p,
        )?;
        *solved += case.evaluations;
        fig9_kxy_j4.push(case.bearing.k[0][1]);
        cont = next;
        fig9.push(case);
    }
    Ok((fig9, fig9_kxy_j4))
}

/// Figs. 10–11 for J4 up to the largest Fig. 9 load at the coefficient speed, when that
/// exceeds the load range, and the M_r of J4 at which its K_xy changes sign along it.
fn j4_extension(
    rig: &Rig,
    j4: usize,
    fig9: &[FilmCase],
    opts: &StudyOptions,
    progress: &mut dyn FnMut(&str),
    solved: &mut usize,
) -> Result<(Option<LoadColumn>, Vec<f64>), StudyError> {
    let p = &opts.point;
    let f_ext = fig9
        .iter()
        .filter(|c| c.speed_rpm == opts.coefficient_speed_rpm)
        .map(|c| c.load_n)
        .fold(f64::NAN, f64::max);
    let last_load = opts.loads_n.last().copied().unwrap_or(0.0);
    let j4_extended = if f_ext > last_load {
        progress(&format!("Figs. 10–11: J4 up to F = {f_ext:.1} N"));
        let n = opts.loads_n.len().max(2);
        let loads = linspace(opts.loads_n[0], f_ext, 2 * n);
        let c = support::solve_column(rig, &loads, opts.coefficient_speed_rpm, p)?;
        *solved += c.loads_n.len();
        Some(c)
    } else {
        None
    };
    let kxy_sign_changes_j4_extended = j4_extended
        .as_ref()
        .map(|c| kxy_sign_changes(c, j4))
        .unwrap_or_default();
    Ok((j4_extended, kxy_sign_changes_j4_extended))
}

/// The database statistics: of the given database, or of one built on
/// `opts.database_grid`.
fn database_summary(
    rig: &Rig,
    database: Option<(&Database, &str)>,
    opts: &StudyOptions,
    progress: &mut dyn FnMut(&str),
    solved: &mut usize,
) -> Result<DatabaseSummary, StudyError> {
    let p = &opts.point;
    Ok(match database {
        Some((db, source)) => summarize_database(db, source, opts.bootstrap_samples, 25.0),
        None => {
            let (l, s) = &opts.database_grid;
            let db = build_database(rig, l, s, p, progress)?;
            *solved += db.n_cells();
            summarize_database(
                &db,
                &format!(
                    "built for this report ({} loads × {} speeds)",
                    l.len(),
                    s.len()
                ),
                opts.bootstrap_samples,
                25.0,
            )
        }
    })
}

/// Runs the study on `rig`. `database`: a database of this rig (with a description of its
/// source) for λ_RMS, the converged fraction and the M_r ranges over speed; without one, a
/// database on `opts.database_grid` is built. `progress` receives one line per step.
pub fn run(
    rig: &Rig,
    database: Option<(&Database, &str)>,
    opts: &StudyOptions,
    progress: &mut dyn FnMut(&str),
) -> Result<Study, StudyError> {
    let names = rig.system.names.clone();
    let j4 = journal_index(&names, "J4")
        .ok_or_else(|| StudyError::Input("the rig has no journal named J4".into()))?;
    let mut solved = 0usize;
    let p = &opts.point;

    let mut fig8 = Vec::new();
    for &s in &opts.fig8_speeds_rpm {
        progress(&format!("Fig. 8: load column at {s} rpm"));
        let col = support::solve_column(rig, &opts.loads_n, s, p)?;
        solved += col.loads_n.len();
        fig8.push(col);
    }
    let coefficients = match fig8
        .iter()
        .find(|c| c.speed_rpm == opts.coefficient_speed_rpm)
    {
        Some(c) => c.clone(),
        None => {
            progress("Figs. 10–11: load column");
            let c = support::solve_column(rig, &opts.loads_n, opts.coefficient_speed_rpm, p)?;
            solved += c.loads_n.len();
            c
        }
    };
    let trace_changes = TraceChanges::of(&coefficients);
    let kxy_sign_changes_j4 = kxy_sign_changes(&coefficients, j4);

    let (fig9, fig9_kxy_j4) = fig9_states(rig, j4, opts, progress, &mut solved)?;
    let (j4_extended, kxy_sign_changes_j4_extended) =
        j4_extension(rig, j4, &fig9, opts, progress, &mut solved)?;

    progress("Fig. 12: first synchronous critical speed");
    let f0 = opts.loads_n.first().copied().unwrap_or(0.0);
    let critical = first_synchronous_critical(
        rig,
        f0,
        opts.critical_range_rpm,
        opts.critical_grid,
        1e-9,
        p,
    )?;
    if let Some(c) = &critical {
        solved += c.evaluations;
    }
    let fig12 = match &critical {
        Some(c) => {
            progress(&format!("Fig. 12: load column at {:.1} rpm", c.speed_rpm));
            let col = support::solve_column(rig, &opts.loads_n, c.speed_rpm, p)?;
            solved += col.loads_n.len();
            Some(col)
        }
        None => None,
    };

    let database = database_summary(rig, database, opts, progress, &mut solved)?;

    let modal = if opts.modal_loads_n.is_empty() {
        None
    } else {
        let m = modal::modal_study(
            rig,
            &opts.modal_loads_n,
            &opts.modal_speeds_rpm,
            p,
            progress,
        )?;
        solved += opts.modal_speeds_rpm.len() * (opts.modal_loads_n.len() + 2);
        Some(m)
    };

    progress("validation");
    let validation = validation::validation_rows(opts.validation_film)?;

    Ok(Study {
        quick: opts.quick,
        rig: (rig.model.name.clone(), rig.model.description.clone()),
        journals: names,
        lambda: p.lambda,
        bearings: rig.system.bearings.clone(),
        fig8,
        coefficients,
        trace_changes,
        kxy_sign_changes_j4,
        fig9,
        fig9_kxy_j4,
        j4_extended,
        kxy_sign_changes_j4_extended,
        critical,
        fig12,
        database,
        modal,
        validation,
        equilibria_solved: solved,
    })
}
