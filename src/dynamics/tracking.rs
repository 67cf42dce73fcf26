//! Continuation of the synchronous branches over the end load F (paper §2.5, §3.2).
//!
//! At each load of the (increasing) list a Campbell sweep gives every synchronous critical
//! speed with its mode shape. The branches are started from the critical speeds at the first
//! (lowest) load, labelled as in [`super::labels`]; at every following load
//! each branch takes the critical-speed mode with the largest cMAC (eq. 18) against its own
//! preceding state, one-to-one and greedily by descending cMAC, so neighbouring branches (FW
//! and BW near the same speed) are never interpreted as one. Critical speeds that no branch
//! takes (a crossing appearing at high load) are listed per load as unmatched.

use nalgebra::DVector;
use serde::Serialize;

use super::branches::assign_by_cmac;
use super::campbell::{campbell, CampbellOptions};
use super::error::{invalid, DynamicsError};
use super::mode::ModeSummary;
use super::model::{cmac_mass, DynamicModel};
use super::participation::{participation, Participation};
use super::sources::CoefficientSource;
use crate::rotor::Complex64;

/// Options of a load continuation.
#[derive(Debug, Clone, PartialEq)]
pub struct TrackOptions {
    /// The Campbell sweep at each load.
    pub campbell: CampbellOptions,
    /// A branch is lost at a load when its best candidate's cMAC is below this.
    pub min_cmac: f64,
}

impl Default for TrackOptions {
    fn default() -> Self {
        Self {
            campbell: CampbellOptions::default(),
            min_cmac: 0.5,
        }
    }
}

/// A tracked branch at one load.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct TrackPoint {
    /// End load F, N.
    pub load_n: f64,
    /// Critical speed, rpm.
    pub speed_rpm: f64,
    /// The mode at the critical speed.
    #[serde(flatten)]
    pub mode: ModeSummary,
    /// cMAC with the branch's preceding state (None at the first load).
    pub cmac_prev: Option<f64>,
    /// Support participation at the critical speed.
    pub participation: Participation,
}

/// One branch continued over the loads.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct TrackedBranch {
    /// FW, BW, H1, … (from the first load).
    pub label: String,
    /// One entry per load; `None` where the branch was lost (no crossing matched).
    pub points: Vec<Option<TrackPoint>>,
    /// Minimum cMAC between adjacent states.
    pub min_adjacent_cmac: f64,
    /// Maximum cMAC with another tracked branch at the same load.
    pub max_cmac_other: f64,
    /// Critical-speed change from the first to the last load where the branch exists, %.
    pub change_percent: Option<f64>,
}

/// A load continuation.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct LoadTracking {
    /// The loads, N.
    pub loads_n: Vec<f64>,
    /// The tracked branches.
    pub branches: Vec<TrackedBranch>,
    /// Maximum cMAC between two tracked branches at the same load.
    pub max_inter_branch_cmac: f64,
    /// Per load: critical speeds (rpm) that no tracked branch took.
    pub unmatched_rpm: Vec<Vec<f64>>,
    /// Some lookup was clamped; some used an unconverged entry.
    pub any_clamped: bool,
    /// Some lookup used an unconverged (filled) database entry.
    pub any_unconverged: bool,
}

/// Makes the coefficient source for one end load.
pub type SourceFactory<'s> =
    dyn FnMut(f64) -> Result<Box<dyn CoefficientSource + 's>, DynamicsError> + 's;

/// Continues the synchronous branches of `model` over `loads_n` (strictly increasing, N),
/// with a Campbell sweep over `speeds_rpm` at each load and coefficients from
/// `make_source(load)`.
pub fn track_loads(
    model: &DynamicModel,
    make_source: &mut SourceFactory<'_>,
    loads_n: &[f64],
    speeds_rpm: &[f64],
    opts: &TrackOptions,
) -> Result<LoadTracking, DynamicsError> {
    if loads_n.is_empty() {
        return Err(invalid("loads", "empty"));
    }
    for (i, &f) in loads_n.iter().enumerate() {
        if !f.is_finite() || (i > 0 && f <= loads_n[i - 1]) {
            return Err(invalid("loads", "must be finite and strictly increasing"));
        }
    }
    let copts = CampbellOptions {
        critical: Some(opts.campbell.critical.clone().unwrap_or_default()),
        ..opts.campbell.clone()
    };
    let mut branches: Vec<TrackedBranch> = Vec::new();
    let mut unmatched_rpm = Vec::with_capacity(loads_n.len());
    let mut max_inter = 0.0f64;
    let (mut any_clamped, mut any_unconverged) = (false, false);
    for (k, &load) in loads_n.iter().enumerate() {
        let mut source = make_source(load)?;
        let c = campbell(model, source.as_mut(), speeds_rpm, &copts)?;
        any_clamped |= c.any_clamped;
        any_unconverged |= c.any_unconverged;
        let crits = c.all_criticals();
        let mut points: Vec<Option<TrackPoint>> = crits
            .iter()
            .map(|cr| {
                Ok(Some(TrackPoint {
                    load_n: load,
                    speed_rpm: cr.speed_rpm,
                    mode: cr.mode.clone(),
                    cmac_prev: None,
                    participation: participation(model, &cr.mode.shape, &cr.coefficients.supports)?,
                }))
            })
            .collect::<Result<_, DynamicsError>>()?;
        if k == 0 {
            for (cr, p) in crits.iter().zip(points.iter_mut()) {
                branches.push(TrackedBranch {
                    label: cr.label.clone(),
                    points: vec![p.take()],
                    min_adjacent_cmac: 1.0,
                    max_cmac_other: 0.0,
                    change_percent: None,
                });
            }
            unmatched_rpm.push(Vec::new());
        } else {
            let live: Vec<usize> = (0..branches.len())
                .filter(|&b| branches[b].points.iter().any(Option::is_some))
                .collect();
            let prev: Vec<&DVector<Complex64>> = live
                .iter()
                .map(|&b| {
                    &branches[b]
                        .points
                        .iter()
                        .rev()
                        .flatten()
                        .next()
                        .expect("live")
                        .mode
                        .shape
                })
                .collect();
            let cand: Vec<&DVector<Complex64>> = crits.iter().map(|c| &c.mode.shape).collect();
            let pick = assign_by_cmac(model.mass(), &prev, &cand, opts.min_cmac);
            let mut chosen: Vec<Option<TrackPoint>> = vec![None; branches.len()];
            for (&b, p) in live.iter().zip(pick) {
                if let Some((j, c)) = p {
                    let mut tp = points[j].take().expect("assigned once");
                    tp.cmac_prev = Some(c);
                    branches[b].min_adjacent_cmac = branches[b].min_adjacent_cmac.min(c);
                    chosen[b] = Some(tp);
                }
            }
            for (b, tp) in chosen.into_iter().enumerate() {
                branches[b].points.push(tp);
            }
            unmatched_rpm.push(
                points
                    .iter()
                    .zip(&crits)
                    .filter(|(p, _)| p.is_some())
                    .map(|(_, c)| c.speed_rpm)
                    .collect(),
            );
        }
        // Inter-branch cMAC at this load.
        let here: Vec<(usize, &DVector<Complex64>)> = branches
            .iter()
            .enumerate()
            .filter_map(|(b, br)| br.points[k].as_ref().map(|p| (b, &p.mode.shape)))
            .collect();
        let mut other = vec![0.0f64; branches.len()];
        for (x, &(a, sa)) in here.iter().enumerate() {
            for &(b, sb) in &here[x + 1..] {
                let c = cmac_mass(model.mass(), sa, sb);
                max_inter = max_inter.max(c);
                other[a] = other[a].max(c);
                other[b] = other[b].max(c);
            }
        }
        for (br, o) in branches.iter_mut().zip(other) {
            br.max_cmac_other = br.max_cmac_other.max(o);
        }
    }
    for br in branches.iter_mut() {
        let first = br.points.iter().flatten().next().map(|p| p.speed_rpm);
        let last = br.points.iter().rev().flatten().next().map(|p| p.speed_rpm);
        br.change_percent = match (first, last) {
            (Some(a), Some(b)) => Some(100.0 * (b - a) / a),
            _ => None,
        };
    }
    Ok(LoadTracking {
        loads_n: loads_n.to_vec(),
        branches,
        max_inter_branch_cmac: max_inter,
        unmatched_rpm,
        any_clamped,
        any_unconverged,
    })
}
