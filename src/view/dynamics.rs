//! The chart data of the dynamic results ([`crate::dynamics`] → [`crate::plot`]): the
//! Campbell diagram, mode shapes at the critical speeds, participation bars and the list of
//! critical speeds, as the page and the study report show them.

use nalgebra::DVector;
use serde::{Deserialize, Serialize};

use crate::dynamics::{participation, Campbell, CriticalSpeed, DynamicModel, DynamicsError};
use crate::plot::{
    BarSeries, CampbellBranch, CampbellData, CriticalSpeed as PlotCritical, ModeBranch,
    ModeShapeCurve, ModeShapeData, ParticipationData, ParticipationMeasure, ShaftMark,
};
use crate::rotor::{Assembly, Complex64, RotorModel, SupportCoefficients, Whirl};

/// A critical speed as the page lists it.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct CriticalSummary {
    /// Branch label (FW, BW, H1, …).
    pub label: String,
    /// Whirl at the crossing ("forward", "backward" or "mixed" in JSON).
    pub whirl: Whirl,
    /// Critical speed, rpm.
    pub speed_rpm: f64,
    /// Frequency there, Hz.
    pub freq_hz: f64,
}

/// Every critical speed of the diagram, sorted by speed.
pub fn critical_summaries(c: &Campbell) -> Vec<CriticalSummary> {
    c.all_criticals()
        .into_iter()
        .map(|cr| CriticalSummary {
            label: cr.label.clone(),
            whirl: cr.mode.whirl,
            speed_rpm: cr.speed_rpm,
            freq_hz: cr.mode.frequency_hz,
        })
        .collect()
}

/// The Campbell chart: every branch, the 1X line, every critical speed.
pub fn campbell_data(c: &Campbell, title: &str) -> CampbellData {
    CampbellData {
        title: title.into(),
        branches: c
            .branches
            .iter()
            .map(|b| CampbellBranch {
                label: b.label.clone(),
                whirl: b.whirl(),
                speed_rpm: b.points.iter().map(|p| p.speed_rpm).collect(),
                freq_hz: b.points.iter().map(|p| p.mode.frequency_hz).collect(),
                unstable: b
                    .points
                    .iter()
                    .map(|p| p.mode.damping_ratio < 0.0)
                    .collect(),
            })
            .collect(),
        excitation_orders: vec![1.0],
        criticals: c
            .all_criticals()
            .into_iter()
            .map(|cr| PlotCritical {
                label: cr.label.clone(),
                speed_rpm: cr.speed_rpm,
                freq_hz: cr.mode.frequency_hz,
            })
            .collect(),
        current_speed_rpm: None,
    }
}

/// Number of branches shown when none crosses 1X.
pub const FALLBACK_BRANCHES: usize = 4;

/// A state shown in the mode-shape and participation charts.
struct Shown<'a> {
    label: String,
    speed_rpm: f64,
    shape: &'a DVector<Complex64>,
    supports: &'a [SupportCoefficients],
}

/// The states the charts show: the first critical speed of each crossing branch, in order
/// of speed; if no branch crosses 1X, the [`FALLBACK_BRANCHES`] lowest branches at the
/// first speed.
fn shown_states(c: &Campbell) -> Vec<Shown<'_>> {
    let mut v: Vec<&CriticalSpeed> = c
        .branches
        .iter()
        .filter_map(|b| b.criticals.first())
        .collect();
    v.sort_by(|a, b| a.speed_rpm.total_cmp(&b.speed_rpm));
    if !v.is_empty() {
        return v
            .into_iter()
            .map(|cr| Shown {
                label: cr.label.clone(),
                speed_rpm: cr.speed_rpm,
                shape: &cr.mode.shape,
                supports: &cr.coefficients.supports,
            })
            .collect();
    }
    let Some(coef) = c.coefficients.first() else {
        return Vec::new();
    };
    c.branches
        .iter()
        .take(FALLBACK_BRANCHES)
        .filter_map(|b| {
            let p = b.points.first()?;
            Some(Shown {
                label: b.label.clone(),
                speed_rpm: p.speed_rpm,
                shape: &p.mode.shape,
                supports: &coef.supports,
            })
        })
        .collect()
}

/// Signed plane amplitudes of a complex mode for plotting: in each plane the amplitude
/// |u| with the sign of cos(arg u − arg u_ref), u_ref the plane's largest component; both
/// planes scaled together so the largest is 1.
pub fn real_shape(xy: &[(Complex64, Complex64)]) -> (Vec<f64>, Vec<f64>) {
    let plane = |sel: &dyn Fn(&(Complex64, Complex64)) -> Complex64| -> Vec<f64> {
        let r = xy
            .iter()
            .map(sel)
            .max_by(|a, b| a.norm().total_cmp(&b.norm()))
            .unwrap_or(Complex64::new(0.0, 0.0));
        let ph = if r.norm() > 0.0 { r.arg() } else { 0.0 };
        xy.iter()
            .map(|p| {
                let u = sel(p);
                u.norm() * (u.arg() - ph).cos().signum()
            })
            .collect()
    };
    let x = plane(&|p| p.0);
    let y = plane(&|p| p.1);
    let max = x.iter().chain(&y).fold(0.0f64, |m, v| m.max(v.abs()));
    let s = if max > 0.0 { 1.0 / max } else { 1.0 };
    (
        x.iter().map(|v| v * s).collect(),
        y.iter().map(|v| v * s).collect(),
    )
}

/// Mode shapes at the first critical speed of each crossing branch (see `shown_states`),
/// one panel per branch.
pub fn mode_shape_data(
    model: &DynamicModel,
    asm: &Assembly,
    rotor: &RotorModel,
    c: &Campbell,
    title: &str,
    state_label: &str,
) -> ModeShapeData {
    ModeShapeData {
        title: title.into(),
        z_mm: asm.node_z.iter().map(|z| z * 1e3).collect(),
        supports: asm
            .journals
            .iter()
            .map(|j| (j.name.clone(), j.node))
            .chain(asm.linear_supports.iter().map(|s| (s.name.clone(), s.node)))
            .map(|(label, node)| ShaftMark {
                label,
                z_mm: asm.node_z[node] * 1e3,
            })
            .collect(),
        disks: rotor
            .disks
            .iter()
            .map(|d| ShaftMark {
                label: d.name.clone(),
                z_mm: asm.node_z[d.node] * 1e3,
            })
            .collect(),
        branches: shown_states(c)
            .into_iter()
            .map(|st| {
                let (x, y) = real_shape(&model.node_xy(st.shape));
                ModeBranch {
                    label: format!("{} · {:.0} rpm", st.label, st.speed_rpm),
                    shapes: vec![ModeShapeCurve {
                        label: state_label.into(),
                        x,
                        y,
                    }],
                }
            })
            .collect(),
    }
}

/// Participation bars (%) at the same states as [`mode_shape_data`].
pub fn participation_data(
    model: &DynamicModel,
    c: &Campbell,
    title: &str,
    series_label: &str,
) -> Result<ParticipationData, DynamicsError> {
    let crits = shown_states(c);
    let mut pk = Vec::new();
    let mut pd = Vec::new();
    for st in &crits {
        let p = participation(model, st.shape, st.supports)?;
        pk.push(100.0 * p.stiffness);
        pd.push(100.0 * p.displacement);
    }
    Ok(ParticipationData {
        title: title.into(),
        branches: crits.iter().map(|c| c.label.clone()).collect(),
        measures: vec![
            ParticipationMeasure {
                title: "bearing-stiffness participation".into(),
                unit: "%".into(),
                series: vec![BarSeries {
                    label: series_label.into(),
                    values: pk,
                }],
            },
            ParticipationMeasure {
                title: "bearing-location displacement participation".into(),
                unit: "%".into(),
                series: vec![BarSeries {
                    label: series_label.into(),
                    values: pd,
                }],
            },
        ],
        log_y: true,
    })
}
