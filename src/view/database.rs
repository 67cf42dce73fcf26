//! The one summary of a coefficient database: what the page's status line and the study
//! report say about it — its grid, converged states, λ_RMS with its cluster-bootstrap CI
//! and the largest inclination; the study adds the M_r ranges of paper §3.1.

use serde::Serialize;

use crate::database::{Database, LambdaRms, DEFAULT_BOOTSTRAP_SEED};

/// What a database says (grid, convergence, λ_RMS, largest inclination).
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct DatabaseSummary {
    /// Where it came from (e.g. the shipped file's path, or "built for this report").
    pub source: String,
    /// The builder's description.
    pub description: String,
    /// Bearing names.
    pub bearings: Vec<String>,
    /// Loads × speeds.
    pub grid: (usize, usize),
    /// Load range, N, and speed range, rpm.
    pub ranges: ((f64, f64), (f64, f64)),
    /// Converged states.
    pub converged: usize,
    /// All states.
    pub states: usize,
    /// λ of the stored M_r.
    pub stored_lambda: f64,
    /// λ_RMS = √(Σ ε² / Σ q_r²) over the valid entries (the λ for which both terms of M_r
    /// weigh the same over the database) with its bootstrap CI; `None` if undefined (e.g. no
    /// inclination at all).
    pub lambda: Option<LambdaRms>,
    /// Largest centreline inclination over the valid entries, degrees.
    pub max_inclination_deg: f64,
    /// M_r(J4) increase over 0 → 25 N at every speed of the database that has both ends,
    /// (min, max) %, and the M_r ratios J4/J1, J4/J3 at 25 N (min, max); filled by the study.
    pub m_r_ranges: Option<MrRanges>,
}

/// Ranges over the speeds of a database (paper §3.1's "266.5 %–402.2 %" etc.).
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct MrRanges {
    /// Load of the comparison, N (25).
    pub load_n: f64,
    /// M_r(J4) change 0 → load, (min, max) %.
    pub j4_increase_pct: (f64, f64),
    /// M_r(J4)/M_r(J1) at the load, (min, max).
    pub ratio_j4_j1: (f64, f64),
    /// M_r(J4)/M_r(J3) at the load, (min, max).
    pub ratio_j4_j3: (f64, f64),
    /// Speeds that had both states.
    pub n_speeds: usize,
}

impl DatabaseSummary {
    /// The summary of `db` from `source`, λ_RMS with `bootstrap_samples` samples of the
    /// fixed seed; without the M_r ranges.
    pub fn new(db: &Database, source: &str, bootstrap_samples: usize) -> Self {
        let lambda = db
            .lambda_rms(bootstrap_samples, DEFAULT_BOOTSTRAP_SEED)
            .ok();
        let mut max_gamma = 0.0f64;
        for (_, _, s) in db.cells() {
            for (b, r) in s.bearings.iter().enumerate() {
                if s.is_valid(b) {
                    max_gamma = max_gamma.max(r.inclination_rad);
                }
            }
        }
        let (l, s) = (db.loads(), db.speeds());
        Self {
            source: source.to_string(),
            description: db.meta().description.clone(),
            bearings: db.meta().bearing_names.clone(),
            grid: (db.n_loads(), db.n_speeds()),
            ranges: ((l[0], l[l.len() - 1]), (s[0], s[s.len() - 1])),
            converged: db.converged_states(),
            states: db.n_cells(),
            stored_lambda: db.meta().lambda,
            lambda,
            max_inclination_deg: max_gamma.to_degrees(),
            m_r_ranges: None,
        }
    }

    /// Converged states / all states.
    pub fn converged_fraction(&self) -> f64 {
        self.converged as f64 / self.states as f64
    }
}
