//! Section 2 of the report: branch-dependent modal consequences (§3.2, Figs. 13–15).

use std::fmt::Write as _;

use super::img;
use crate::dynamics;
use crate::study::modal::{label_rank, BranchSummary, ModalStudy};
use crate::study::paper;
use crate::study::Study;

/// The section: the modal part's text, or why it is missing.
pub(super) fn section(md: &mut String, s: &Study) {
    let _ = writeln!(md, "## 2. Branch-dependent modal consequences (§3.2)\n");
    let _ = writeln!(
        md,
        "### Figs. 13–15 — Campbell diagrams, mode shapes, participation\n"
    );
    match &s.modal {
        Some(m) => {
            let sums = campbell(md, m);
            branch_notes(md, m, s.database.ranges.1 .1);
            participation(md, m, &sums);
        }
        None => {
            let _ = writeln!(
                md,
                "**Not yet available.** These need the continuous branch tracking over load by \
                 cMAC (eq. 18) and the participation measures of `rotorlab::dynamics`, which \
                 was not run for this report. No number is given here rather than an \
                 unchecked one; the table below lists the paper's values with ours left open.\n"
            );
        }
    }
}

/// The method, Fig. 13 and the table of critical speeds per branch; returns the branch
/// summaries in label order.
fn campbell(md: &mut String, m: &ModalStudy) -> Vec<BranchSummary> {
    let (f0, f1) = (
        m.loads_n.first().copied().unwrap_or(f64::NAN),
        m.loads_n.last().copied().unwrap_or(f64::NAN),
    );
    let _ = writeln!(
        md,
        "Campbell sweeps over {}–{} rpm ({} speeds) at every end load of {f0}–{f1} N ({} \
         loads), with the journals' full non-symmetric K_oil, C_oil from live coupled \
         equilibria at each speed (`dynamics::LiveSource`, no interpolation) in a \
         Craig–Bampton model with {} fixed-interface modes \
         (`dynamics::DynamicModel`). Synchronous critical speeds by root finding on \
         f(Ω) − Ω/60; branches continued over the load by the largest mass-weighted cMAC \
         (eq. 18) against their preceding state; labels FW, BW, H1, H2 as defined in \
         docs/theory.md. \"Low\" and \"high deformation\" are F = {f0} N and {f1} N.\n",
        m.speeds_rpm.first().copied().unwrap_or(f64::NAN),
        m.speeds_rpm.last().copied().unwrap_or(f64::NAN),
        m.speeds_rpm.len(),
        m.loads_n.len(),
        crate::study::modal::CB_MODES
    );
    let _ = writeln!(
        md,
        "### Fig. 13 — Campbell diagrams at low and high deformation\n"
    );
    img(md, "fig13_campbell.svg", "Fig. 13: Campbell diagrams");
    let mut sums = m.summaries();
    sums.sort_by_key(|b| label_rank(&b.label));
    let paper_change = |l: &str| match l {
        "FW" => format!("{:+.5} %", paper::CRITICAL_CHANGE_PCT[0]),
        "BW" => format!("{:+.5} %", paper::CRITICAL_CHANGE_PCT[1]),
        "H1" => format!("{:+.5} %", paper::CRITICAL_CHANGE_PCT[2]),
        "H2" => format!("{:+.5} %", paper::CRITICAL_CHANGE_PCT[3]),
        _ => "—".into(),
    };
    let _ = writeln!(
        md,
        "| branch | critical speed at {f0} N (rpm) | at {f1} N (rpm) | change | paper | min adjacent cMAC | max cMAC to another branch |"
    );
    let _ = writeln!(md, "|---|---:|---:|---:|---:|---:|---:|");
    for b in &sums {
        let _ = writeln!(
            md,
            "| {} | {:.4} | {:.4} | {:+.5} % | {} | {:.6} | {:.2e} |",
            b.label,
            b.speed_rpm.0,
            b.speed_rpm.1,
            b.change_pct,
            paper_change(&b.label),
            b.min_adjacent_cmac,
            b.max_cmac_other
        );
    }
    sums
}

/// Lost branches, new intersections and the onset of whirl instability.
fn branch_notes(md: &mut String, m: &ModalStudy, db_max_rpm: f64) {
    let (f0, f1) = load_range(m);
    let lost: Vec<&str> = m
        .tracking
        .branches
        .iter()
        .filter(|b| b.points.iter().any(Option::is_none))
        .map(|b| b.label.as_str())
        .collect();
    let unmatched: Vec<String> = m
        .tracking
        .loads_n
        .iter()
        .zip(&m.tracking.unmatched_rpm)
        .filter(|(_, u)| !u.is_empty())
        .map(|(f, u)| {
            format!(
                "{f} N: {}",
                u.iter()
                    .map(|v| format!("{v:.1}"))
                    .collect::<Vec<_>>()
                    .join(", ")
            )
        })
        .collect();
    let _ = writeln!(
        md,
        "\nMaximum inter-branch cMAC over all loads: {:.2e} (paper {}). {}{}\n",
        m.tracking.max_inter_branch_cmac,
        paper::MAX_INTER_BRANCH_CMAC,
        if lost.is_empty() {
            "Every branch was continued through every load. ".to_string()
        } else {
            format!("Branches lost at some load: {}. ", lost.join(", "))
        },
        if unmatched.is_empty() {
            format!(
                "No additional synchronous intersection appears at high load in this speed \
                 range (the paper reports one at {} rpm).",
                paper::EXTRA_INTERSECTION_RPM
            )
        } else {
            format!(
                "Crossings no branch took (new intersections): {} (paper: one at {} rpm).",
                unmatched.join("; "),
                paper::EXTRA_INTERSECTION_RPM
            )
        }
    );
    let onset = |c: &dynamics::Campbell| match ModalStudy::instability_onset(c) {
        Some((s, l, f)) => format!(
            "from {s:.0} rpm ({l}, {f:.1} Hz = {:.2} × Ω/60)",
            f / (s / 60.0)
        ),
        None => "nowhere in the range".to_string(),
    };
    let _ = writeln!(
        md,
        "Not in the paper: as the speed rises a branch loses its damping and becomes \
         unstable (sub-synchronous oil whirl; the ratio to 1X is given) — on the speed grid \
         at F = {f0} N {}, at F = {f1} N {}. {}\n",
        onset(&m.low),
        onset(&m.high),
        match [&m.low, &m.high]
            .iter()
            .filter_map(|c| ModalStudy::instability_onset(c))
            .map(|o| o.0)
            .reduce(f64::min)
        {
            Some(s) if s > db_max_rpm => format!(
                "Up to the database's {db_max_rpm:.0} rpm every tracked mode is stable at both loads."
            ),
            Some(_) => format!(
                "Whirl instability thus starts inside the database's speed range (≤ {db_max_rpm:.0} rpm)."
            ),
            None => String::new(),
        }
    );
}

/// Figs. 14–15 and the participation table.
fn participation(md: &mut String, m: &ModalStudy, sums: &[BranchSummary]) {
    let (f0, f1) = load_range(m);
    let _ = writeln!(
        md,
        "### Fig. 14 — mode shapes of the synchronous branches\n"
    );
    img(md, "fig14_mode_shapes.svg", "Fig. 14: mode shapes");
    let _ = writeln!(md, "### Fig. 15 — support participation\n");
    img(md, "fig15_participation.svg", "Fig. 15: participation");
    let fw = sums.iter().find(|b| b.label == "FW").cloned();
    let _ = writeln!(
        md,
        "| branch | stiffness participation at {f0} N | at {f1} N | displacement participation at {f0} N | at {f1} N | ratios to FW (stiffness, displacement, at {f0} N) | \\|change\\| |"
    );
    let _ = writeln!(md, "|---|---:|---:|---:|---:|---:|---:|");
    for b in sums {
        let ratio = fw.as_ref().map_or("—".to_string(), |f| {
            format!(
                "×{:.2}, ×{:.2}",
                b.participation_low_pct.0 / f.participation_low_pct.0,
                b.participation_low_pct.1 / f.participation_low_pct.1
            )
        });
        let _ = writeln!(
            md,
            "| {} | {:.4} % | {:.4} % | {:.4} % | {:.4} % | {ratio} | {:.5} % |",
            b.label,
            b.participation_low_pct.0,
            b.participation_high_pct.0,
            b.participation_low_pct.1,
            b.participation_high_pct.1,
            b.change_pct.abs()
        );
    }
    let _ = writeln!(
        md,
        "\nPaper (low deformation): H2 reaches {} % and {} %, ×{} and ×{} the FW values.\n",
        paper::H2_PARTICIPATION_PCT.0,
        paper::H2_PARTICIPATION_PCT.1,
        paper::H2_OVER_FW_PARTICIPATION.0,
        paper::H2_OVER_FW_PARTICIPATION.1
    );
}

/// The first and last load of the modal part ("low" and "high deformation"), N.
fn load_range(m: &ModalStudy) -> (f64, f64) {
    (
        m.loads_n.first().copied().unwrap_or(f64::NAN),
        m.loads_n.last().copied().unwrap_or(f64::NAN),
    )
}
