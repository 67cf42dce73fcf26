//! Branch-dependent modal consequences (paper §3.2, Figs. 13–15) with `crate::dynamics`:
//! Campbell diagrams at low and high deformation, the synchronous branches continued over
//! the end load by cMAC (eq. 18), their critical-speed changes and support participation.
//!
//! Coefficients come from live coupled equilibria (`dynamics::LiveSource`), not from the
//! database: on the default rig the synchronous crossings lie above the database's
//! 1000–8000 rpm (see the report's discussion), where a database lookup would be clamped.

use serde::Serialize;

use super::StudyError;
use crate::dynamics::{
    self, campbell, track_loads, Campbell, CampbellOptions, CoefficientSource, DynamicModel,
    LiveSource, LoadTracking, TrackOptions,
};
use crate::equilibrium::{PointOptions, Rig};
use crate::plot::{
    BarSeries, CampbellData, ModeShapeData, ParticipationData, ParticipationMeasure,
};
use crate::view::dynamics as dplots;

/// Fixed-interface modes of the Craig–Bampton model (the dynamics module's reduced model,
/// checked against the full one there).
pub const CB_MODES: usize = 30;

/// The modal part of the study.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct ModalStudy {
    /// Speeds of the Campbell sweeps, rpm.
    pub speeds_rpm: Vec<f64>,
    /// End loads of the continuation, N.
    pub loads_n: Vec<f64>,
    /// Campbell diagram at the first load (low deformation).
    pub low: Campbell,
    /// Campbell diagram at the last load (high deformation).
    pub high: Campbell,
    /// The synchronous branches continued over the loads.
    pub tracking: LoadTracking,
    /// Fig. 13 charts (low, high).
    pub campbell_charts: (CampbellData, CampbellData),
    /// Fig. 14 chart: each branch at its first critical speed, low and high deformation.
    pub modes: ModeShapeData,
    /// Fig. 15 chart: participation of each tracked branch at the first and last load.
    pub participation: ParticipationData,
}

/// One branch's headline numbers.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct BranchSummary {
    /// FW, BW, H1, H2, …
    pub label: String,
    /// Critical speed at the first and at the last load where the branch exists, rpm.
    pub speed_rpm: (f64, f64),
    /// Relative change, %.
    pub change_pct: f64,
    /// Minimum cMAC between adjacent load states.
    pub min_adjacent_cmac: f64,
    /// Maximum cMAC with another branch at the same load.
    pub max_cmac_other: f64,
    /// Bearing-stiffness and bearing-location displacement participation at the first
    /// load, %.
    pub participation_low_pct: (f64, f64),
    /// The same at the last load, %.
    pub participation_high_pct: (f64, f64),
}

/// Sort key of branch labels: FW, BW, H1, H2, …, then anything else.
pub fn label_rank(label: &str) -> (usize, usize) {
    match label {
        "FW" => (0, 0),
        "BW" => (1, 0),
        l if l.starts_with('H') => (2, l[1..].parse().unwrap_or(usize::MAX)),
        _ => (3, 0),
    }
}

/// The paper's qualitative claims of §3.2 evaluated on FW, BW, H1, H2.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct ModalClaims {
    /// "the lowest synchronous branches (FW, BW) change less with load than the higher ones
    /// (H1, H2)": max(|ΔFW|, |ΔBW|) < min(|ΔH1|, |ΔH2|).
    pub lower_change_less: bool,
    /// Branches ordered by |critical-speed change|, largest first.
    pub sensitivity: Vec<String>,
    /// Branches ordered by bearing-stiffness participation (low deformation), largest first.
    pub stiffness: Vec<String>,
    /// Branches ordered by bearing-location displacement participation, largest first.
    pub displacement: Vec<String>,
    /// The sensitivity ordering equals the stiffness-participation ordering.
    pub follows_stiffness: bool,
    /// The sensitivity ordering equals the displacement-participation ordering.
    pub follows_displacement: bool,
    /// Within each close pair (FW/BW, H1/H2) the branch with the larger participation (both
    /// measures) has the larger change.
    pub pairs_follow_participation: bool,
    /// Largest |change| over smallest |change| among the four.
    pub spread: f64,
}

fn err(e: dynamics::DynamicsError) -> StudyError {
    StudyError::Dynamics(e.to_string())
}

/// Runs the modal part: Campbell at the first and last of `loads_n` over `speeds_rpm`, and
/// the load continuation of every synchronous branch.
pub fn modal_study(
    rig: &Rig,
    loads_n: &[f64],
    speeds_rpm: &[f64],
    opts: &PointOptions,
    progress: &mut dyn FnMut(&str),
) -> Result<ModalStudy, StudyError> {
    let (Some(&f_lo), Some(&f_hi)) = (loads_n.first(), loads_n.last()) else {
        return Err(StudyError::Input("no loads for the modal study".into()));
    };
    let model = DynamicModel::craig_bampton(&rig.assembly, CB_MODES, &[]).map_err(err)?;
    let copts = CampbellOptions::default();
    let sweep = |load: f64| -> Result<Campbell, StudyError> {
        let mut src = LiveSource::new(rig, load, opts.clone()).map_err(err)?;
        campbell(&model, &mut src, speeds_rpm, &copts).map_err(err)
    };
    progress(&format!("Fig. 13: Campbell at F = {f_lo} N"));
    let low = sweep(f_lo)?;
    progress(&format!("Fig. 13: Campbell at F = {f_hi} N"));
    let high = sweep(f_hi)?;
    progress(&format!(
        "Figs. 14–15: branch continuation over {} loads",
        loads_n.len()
    ));
    let topts = TrackOptions {
        campbell: copts.clone(),
        ..TrackOptions::default()
    };
    let mut make = |load: f64| -> Result<Box<dyn CoefficientSource + '_>, dynamics::DynamicsError> {
        Ok(Box::new(LiveSource::new(rig, load, opts.clone())?))
    };
    let tracking = track_loads(&model, &mut make, loads_n, speeds_rpm, &topts).map_err(err)?;
    let (lo_s, hi_s) = (format!("F = {f_lo} N"), format!("F = {f_hi} N"));
    let campbell_charts = (
        dplots::campbell_data(&low, &format!("Campbell diagram, {lo_s} (low deformation)")),
        dplots::campbell_data(
            &high,
            &format!("Campbell diagram, {hi_s} (high deformation)"),
        ),
    );
    let mut modes = dplots::mode_shape_data(
        &model,
        &rig.assembly,
        &rig.model,
        &low,
        "Mode shapes of the synchronous branches at their critical speeds",
        &lo_s,
    );
    let high_modes = dplots::mode_shape_data(&model, &rig.assembly, &rig.model, &high, "", &hi_s);
    let key = |l: &str| l.split(" · ").next().unwrap_or("").to_string();
    for b in &mut modes.branches {
        if let Some(h) = high_modes
            .branches
            .iter()
            .find(|h| key(&h.label) == key(&b.label))
        {
            b.shapes.extend(h.shapes.iter().cloned());
        }
    }
    let mut out = ModalStudy {
        speeds_rpm: speeds_rpm.to_vec(),
        loads_n: loads_n.to_vec(),
        low,
        high,
        tracking,
        campbell_charts,
        modes,
        participation: ParticipationData {
            title: String::new(),
            branches: vec![],
            measures: vec![],
            log_y: true,
        },
    };
    out.participation = out.participation_chart(&lo_s, &hi_s);
    Ok(out)
}

impl ModalStudy {
    /// Participation bars of the tracked branches (in label order FW, BW, H1, H2, …).
    fn participation_chart(&self, lo: &str, hi: &str) -> ParticipationData {
        let mut sums = self.summaries();
        sums.sort_by_key(|b| label_rank(&b.label));
        let series = |f: &dyn Fn(&BranchSummary) -> f64, label: &str| BarSeries {
            label: label.into(),
            values: sums.iter().map(f).collect(),
        };
        ParticipationData {
            title: "Support participation of the synchronous branches".into(),
            branches: sums.iter().map(|b| b.label.clone()).collect(),
            measures: vec![
                ParticipationMeasure {
                    title: "bearing-stiffness participation".into(),
                    unit: "%".into(),
                    series: vec![
                        series(&|b| b.participation_low_pct.0, lo),
                        series(&|b| b.participation_high_pct.0, hi),
                    ],
                },
                ParticipationMeasure {
                    title: "bearing-location displacement participation".into(),
                    unit: "%".into(),
                    series: vec![
                        series(&|b| b.participation_low_pct.1, lo),
                        series(&|b| b.participation_high_pct.1, hi),
                    ],
                },
            ],
            log_y: true,
        }
    }

    /// Per tracked branch with a state at the first and at the last load.
    pub fn summaries(&self) -> Vec<BranchSummary> {
        self.tracking
            .branches
            .iter()
            .filter_map(|b| {
                let first = b.points.iter().flatten().next()?;
                let last = b.points.iter().rev().flatten().next()?;
                Some(BranchSummary {
                    label: b.label.clone(),
                    speed_rpm: (first.speed_rpm, last.speed_rpm),
                    change_pct: b.change_percent?,
                    min_adjacent_cmac: b.min_adjacent_cmac,
                    max_cmac_other: b.max_cmac_other,
                    participation_low_pct: (
                        100.0 * first.participation.stiffness,
                        100.0 * first.participation.displacement,
                    ),
                    participation_high_pct: (
                        100.0 * last.participation.stiffness,
                        100.0 * last.participation.displacement,
                    ),
                })
            })
            .collect()
    }

    /// The paper's two qualitative modal claims, evaluated on these branches.
    pub fn claims(&self) -> Option<ModalClaims> {
        let sums = self.summaries();
        let get = |l: &str| sums.iter().find(|b| b.label == l);
        let (fw, bw, h1, h2) = (get("FW")?, get("BW")?, get("H1")?, get("H2")?);
        let order = |f: &dyn Fn(&BranchSummary) -> f64| {
            let mut v: Vec<&BranchSummary> = vec![fw, bw, h1, h2];
            v.sort_by(|a, b| f(b).total_cmp(&f(a)));
            v.iter().map(|b| b.label.clone()).collect::<Vec<_>>()
        };
        let sensitivity = order(&|b| b.change_pct.abs());
        let stiffness = order(&|b| b.participation_low_pct.0);
        let displacement = order(&|b| b.participation_low_pct.1);
        let more = |a: &BranchSummary, b: &BranchSummary, p: &dyn Fn(&BranchSummary) -> f64| {
            (a.change_pct.abs() > b.change_pct.abs()) == (p(a) > p(b))
        };
        let pk = |b: &BranchSummary| b.participation_low_pct.0;
        let pd = |b: &BranchSummary| b.participation_low_pct.1;
        Some(ModalClaims {
            lower_change_less: fw.change_pct.abs().max(bw.change_pct.abs())
                < h1.change_pct.abs().min(h2.change_pct.abs()),
            follows_stiffness: sensitivity == stiffness,
            follows_displacement: sensitivity == displacement,
            pairs_follow_participation: more(fw, bw, &pk)
                && more(h2, h1, &pk)
                && more(fw, bw, &pd)
                && more(h2, h1, &pd),
            sensitivity,
            stiffness,
            displacement,
            spread: {
                let a: Vec<f64> = [fw, bw, h1, h2]
                    .iter()
                    .map(|b| b.change_pct.abs())
                    .collect();
                a.iter().copied().fold(0.0, f64::max)
                    / a.iter().copied().fold(f64::INFINITY, f64::min)
            },
        })
    }

    /// The lowest grid speed at which a branch of `c` is unstable (ζ < 0), with its label and
    /// frequency there.
    pub fn instability_onset(c: &Campbell) -> Option<(f64, String, f64)> {
        c.branches
            .iter()
            .flat_map(|b| {
                b.points
                    .iter()
                    .filter(|p| p.mode.damping_ratio < 0.0)
                    .map(move |p| (p.speed_rpm, b.label.clone(), p.mode.frequency_hz))
            })
            .min_by(|a, b| a.0.total_cmp(&b.0))
    }

    /// The summary of the branch labelled `label`.
    pub fn branch(&self, label: &str) -> Option<BranchSummary> {
        self.summaries().into_iter().find(|b| b.label == label)
    }
}
