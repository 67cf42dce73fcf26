//! The Campbell diagram: whirl frequencies, damping ratio, log decrement and whirl direction
//! of the lowest modes over a speed sweep, continued from speed to speed by the mass-weighted
//! cMAC of eq. 18, with the synchronous critical speeds of every branch and the branch
//! labels FW, BW, H1, H2, … (docs/theory.md, "Branch labels").
//!
//! This is the one place that composes the parts: the sweep ([`super::sweep`]) gives the
//! coefficients and modes at each speed, the tracker ([`super::branches`]) continues the
//! branches, the root finding ([`super::critical`]) refines each branch's 1X crossings and
//! [`super::labels`] names the branches.

use serde::Serialize;

use super::branches::{Branch, BranchOptions, BranchTracker};
use super::critical::{branch_criticals, CriticalOptions, CriticalSpeed};
use super::error::DynamicsError;
use super::labels::branch_labels;
use super::model::DynamicModel;
use super::sources::{CoefficientSource, JournalCoefficients};
use super::sweep::{check_speeds, modes_at};

/// Options of a Campbell sweep.
#[derive(Debug, Clone, PartialEq)]
pub struct CampbellOptions {
    /// Branch tracking.
    pub branches: BranchOptions,
    /// Critical-speed root finding (fresh eigen-solves between grid speeds); `None`: no
    /// critical speeds (and every branch labelled M1, M2, …).
    pub critical: Option<CriticalOptions>,
}

impl Default for CampbellOptions {
    fn default() -> Self {
        Self {
            branches: BranchOptions::default(),
            critical: Some(CriticalOptions::default()),
        }
    }
}

/// A Campbell diagram with its tracked branches.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Campbell {
    /// The sweep's speeds, rpm.
    pub speeds_rpm: Vec<f64>,
    /// Tracked branches, in order of rank.
    pub branches: Vec<Branch>,
    /// Maximum cMAC between two different branches at the same speed.
    pub max_inter_branch_cmac: f64,
    /// Some coefficient lookup was clamped to the database's axes.
    pub any_clamped: bool,
    /// Some lookup used an unconverged (filled) database entry.
    pub any_unconverged: bool,
    /// The journal coefficients used at each speed.
    #[serde(skip)]
    pub coefficients: Vec<JournalCoefficients>,
}

impl Campbell {
    /// Every critical speed of every branch, sorted by speed.
    pub fn all_criticals(&self) -> Vec<&CriticalSpeed> {
        let mut v: Vec<&CriticalSpeed> = self.branches.iter().flat_map(|b| &b.criticals).collect();
        v.sort_by(|a, b| a.speed_rpm.total_cmp(&b.speed_rpm));
        v
    }

    /// The branch with this label.
    pub fn branch(&self, label: &str) -> Option<&Branch> {
        self.branches.iter().find(|b| b.label == label)
    }
}

/// The Campbell diagram of `model` over `speeds_rpm` (strictly increasing, rpm) with journal
/// coefficients from `source`; with `opts.critical` also the synchronous critical speeds of
/// every branch (fresh solves between grid speeds); then the branch labels.
pub fn campbell(
    model: &DynamicModel,
    source: &mut dyn CoefficientSource,
    speeds_rpm: &[f64],
    opts: &CampbellOptions,
) -> Result<Campbell, DynamicsError> {
    check_speeds(speeds_rpm)?;
    let mut tracker = BranchTracker::new(model.mass(), &opts.branches)?;
    let n_candidates = opts.branches.n_candidates();
    let mut coefficients = Vec::with_capacity(speeds_rpm.len());
    for &s in speeds_rpm {
        let (coef, modes) = modes_at(model, source, s, n_candidates)?;
        coefficients.push(coef);
        tracker.push(s, modes)?;
    }
    let (branches, max_inter) = tracker.finish();
    let mut out = Campbell {
        speeds_rpm: speeds_rpm.to_vec(),
        branches,
        max_inter_branch_cmac: max_inter,
        any_clamped: coefficients.iter().any(|c| c.clamped),
        any_unconverged: coefficients.iter().any(|c| c.unconverged),
        coefficients,
    };
    if let Some(copts) = &opts.critical {
        critical_speeds(model, source, &mut out, n_candidates, copts)?;
    }
    assign_labels(&mut out);
    Ok(out)
}

/// Finds and refines every 1X crossing of every branch of `c` (bracketed between adjacent
/// points of the branch, following the branch's mode among `n_candidates` modes), storing
/// them in [`Branch::criticals`].
pub fn critical_speeds(
    model: &DynamicModel,
    source: &mut dyn CoefficientSource,
    c: &mut Campbell,
    n_candidates: usize,
    opts: &CriticalOptions,
) -> Result<(), DynamicsError> {
    for bi in 0..c.branches.len() {
        let found = branch_criticals(
            model,
            source,
            bi,
            &c.branches[bi].modes(),
            n_candidates,
            opts,
        )?;
        c.branches[bi].criticals = found;
    }
    Ok(())
}

/// Labels the branches of `c` and their critical speeds ([`super::labels`]).
pub fn assign_labels(c: &mut Campbell) {
    let first: Vec<Option<(f64, f64)>> = c
        .branches
        .iter()
        .map(|b| {
            b.criticals
                .first()
                .map(|cr| (cr.speed_rpm, cr.mode.forward_fraction))
        })
        .collect();
    for (b, label) in c.branches.iter_mut().zip(branch_labels(&first)) {
        for cr in b.criticals.iter_mut() {
            cr.label = label.clone();
        }
        b.label = label;
    }
}
