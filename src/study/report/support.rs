//! Section 1 of the report: support redistribution under end load (§3.1, Figs. 8–12).

use std::fmt::Write as _;

use super::{fmt_opt, fmt_pct, img, join_m_r, sci};
use crate::study::journal_index;
use crate::study::paper;
use crate::study::support::trace_k;
use crate::study::Study;

/// Fig. 8: M_r of every journal against the end load, at each speed, and the database's
/// M_r ranges over speed.
pub(super) fn fig8(md: &mut String, s: &Study) {
    let nb = s.journals.len();
    let _ = writeln!(md, "## 1. Support redistribution under end load (§3.1)\n");
    let _ = writeln!(md, "### Fig. 8 — M_r versus end load at several speeds\n");
    img(
        md,
        "fig08_mr_vs_load.svg",
        "Fig. 8: M_r of J1–J4 versus end load",
    );
    let _ = write!(md, "| speed (rpm) | F (N) |");
    for n in &s.journals {
        let _ = write!(md, " M_r {n} |");
    }
    let _ = writeln!(md);
    let _ = writeln!(md, "|---:|---:|{}", "---:|".repeat(nb));
    for c in &s.fig8 {
        let last = c.loads_n.len() - 1;
        for i in [0, last] {
            let _ = write!(md, "| {:.0} | {:.0} |", c.speed_rpm, c.loads_n[i]);
            for b in 0..nb {
                let _ = write!(md, " {} |", fmt_opt(c.at(i, b).map(|r| r.m_r), 4));
            }
            let _ = writeln!(md);
        }
    }
    let _ = writeln!(md);
    let _ = write!(md, "Change of M_r from the first to the last load:");
    for c in &s.fig8 {
        let _ = write!(md, " {:.0} rpm:", c.speed_rpm);
        for (b, n) in s.journals.iter().enumerate() {
            let _ = write!(md, " {n} {}", fmt_pct(c.change_pct(b, |r| r.m_r)));
        }
        let _ = write!(md, ";");
    }
    let _ = writeln!(md, "\n");
    if let Some(r) = &s.database.m_r_ranges {
        let _ = writeln!(
            md,
            "Over the {} speeds of the database (0 → {} N): M_r(J4) rises by {:.1}–{:.1} % \
             (paper: {:.1}–{:.1} %); at {} N, M_r(J4)/M_r(J1) = {:.2}–{:.2} (paper {:.2}–{:.2}) \
             and M_r(J4)/M_r(J3) = {:.2}–{:.2} (paper {:.2}–{:.2}).\n",
            r.n_speeds,
            r.load_n,
            r.j4_increase_pct.0,
            r.j4_increase_pct.1,
            paper::M_R_J4_INCREASE_PCT.0,
            paper::M_R_J4_INCREASE_PCT.1,
            r.load_n,
            r.ratio_j4_j1.0,
            r.ratio_j4_j1.1,
            paper::M_R_RATIO_J4_J1_25N.0,
            paper::M_R_RATIO_J4_J1_25N.1,
            r.ratio_j4_j3.0,
            r.ratio_j4_j3.1,
            paper::M_R_RATIO_J4_J3_25N.0,
            paper::M_R_RATIO_J4_J3_25N.1,
        );
    }
}

/// Fig. 9: the film and pressure of J4 at the target M_r values.
pub(super) fn fig9(md: &mut String, s: &Study) {
    let _ = writeln!(
        md,
        "### Fig. 9 — film and pressure of J4 at M_r ≈ 0.3, 0.6, 0.9\n"
    );
    let _ = writeln!(
        md,
        "Each state is found by root finding in the end load (continuation from F = 0, then \
         regula falsi on M_r(J4) − target) at {:.0} rpm. (The paper does not state the load or speed \
         of its Fig. 9 states.)\n",
        s.fig9.first().map_or(f64::NAN, |c| c.speed_rpm)
    );
    let _ = writeln!(
        md,
        "| target M_r | found | F (N) | M_r | ε | γ (°) | q_r | h_min (µm) | p_max (MPa) | K_xy (N/m) |"
    );
    let _ = writeln!(md, "|---:|:---:|---:|---:|---:|---:|---:|---:|---:|---:|");
    for (c, kxy) in s.fig9.iter().zip(&s.fig9_kxy_j4) {
        let b = &c.bearing;
        let _ = writeln!(
            md,
            "| {:.1} | {} | {:.2} | {:.4} | {:.4} | {:.5} | {:.4} | {:.2} | {:.3} | {} |",
            c.target_m_r,
            if c.reached {
                "yes"
            } else {
                "no (largest converged load)"
            },
            c.load_n,
            b.m_r,
            b.eccentricity,
            b.inclination_rad.to_degrees(),
            b.q_r,
            b.film_min_m * 1e6,
            b.pressure_max_pa / 1e6,
            sci(*kxy)
        );
    }
    let _ = writeln!(md);
    for c in &s.fig9 {
        let tag = format!("{:02.0}", c.target_m_r * 10.0);
        if c.bearing.pressure_pa.is_some() {
            img(
                md,
                &format!("fig09_mr{tag}_attitude.svg"),
                &format!("Fig. 9: journal attitudes at M_r(J4) ≈ {}", c.target_m_r),
            );
            img(
                md,
                &format!("fig09_mr{tag}_pressure.svg"),
                &format!("Fig. 9: J4 pressure at M_r ≈ {}", c.target_m_r),
            );
            img(
                md,
                &format!("fig09_mr{tag}_film.svg"),
                &format!("Fig. 9: J4 film thickness at M_r ≈ {}", c.target_m_r),
            );
        }
    }
    let _ = writeln!(
        md,
        "As in the paper, the nearly parallel journal at small M_r has an axially almost \
         uniform film; as M_r grows the inclination term makes the film axially asymmetric, \
         h_min falls and moves to a bearing edge, and the pressure peak grows and localises.\n"
    );
}

/// Figs. 10–11: non-dimensional K and C against M_r, the trace changes and K_xy's sign.
pub(super) fn figs10_11(md: &mut String, s: &Study) {
    let tc = &s.trace_changes;
    let _ = writeln!(
        md,
        "### Figs. 10–11 — non-dimensional K and C versus M_r at {:.0} rpm\n",
        tc.speed_rpm
    );
    let _ = writeln!(
        md,
        "K̄_ij = K_ij C / F₀ and C̄_ij = C_ij Ω C / F₀ with F₀ = μ Ω R L (R/C)² (fixed at a \
         given speed, so the percentage changes equal those of the dimensional traces). Each \
         panel plots one journal against its own M_r.\n"
    );
    img(
        md,
        "fig10_stiffness_vs_mr.svg",
        "Fig. 10: non-dimensional stiffness versus M_r",
    );
    img(
        md,
        "fig11_damping_vs_mr.svg",
        "Fig. 11: non-dimensional damping versus M_r",
    );
    let _ = writeln!(
        md,
        "Percentage change of the traces from F = {} to {} N at {:.0} rpm:\n",
        tc.loads_n.0, tc.loads_n.1, tc.speed_rpm
    );
    let _ = writeln!(
        md,
        "| journal | T_r(K) ours | T_r(K) paper | T_r(C) ours | T_r(C) paper | M_r ours |"
    );
    let _ = writeln!(md, "|---|---:|---:|---:|---:|---:|");
    for (b, n) in s.journals.iter().enumerate() {
        let (pk, pc) = match n.as_str() {
            "J4" => (
                format!("{:+.1} %", paper::TR_K_J4_PCT),
                format!("{:+.1} %", paper::TR_C_J4_PCT),
            ),
            "J3" => (
                format!("{:+.1} %", paper::TR_K_J3_PCT),
                format!("{:+.1} %", paper::TR_C_J3_PCT),
            ),
            _ => ("\"limited\"".into(), "\"limited\"".into()),
        };
        let _ = writeln!(
            md,
            "| {n} | {} | {pk} | {} | {pc} | {} |",
            fmt_pct(tc.tr_k_pct[b]),
            fmt_pct(tc.tr_c_pct[b]),
            fmt_pct(tc.m_r_pct[b])
        );
    }
    let _ = writeln!(md);
    if let Some(col) = &s.j4_extended {
        let _ = writeln!(
            md,
            "J4 is also shown over F = 0–{:.0} N (the largest Fig. 9 load), so that its M_r \
             spans the range of the paper's Figs. 10–11; {}. Along it J4's \
             K_xy changes sign at M_r = {} (paper: near M_r = {}).\n",
            col.loads_n.last().copied().unwrap_or(f64::NAN),
            if col.converged() == col.loads_n.len() {
                "every state converged".to_string()
            } else {
                format!(
                    "{} of {} states converged",
                    col.converged(),
                    col.loads_n.len()
                )
            },
            if s.kxy_sign_changes_j4_extended.is_empty() {
                "— (no sign change)".to_string()
            } else {
                join_m_r(&s.kxy_sign_changes_j4_extended)
            },
            paper::KXY_SIGN_REVERSAL_M_R
        );
        img(
            md,
            "fig10_11_j4_extended.svg",
            "Figs. 10–11: J4 over the extended load range",
        );
    }
    let _ = writeln!(
        md,
        "K_xy of J4 changes sign along the {:.0} rpm column (0–30 N) at M_r = {} (paper: near \
         M_r = {}). K_xy of J4 at the Fig. 9 states: {}.\n",
        tc.speed_rpm,
        if s.kxy_sign_changes_j4.is_empty() {
            "— (no sign change within the load range)".to_string()
        } else {
            join_m_r(&s.kxy_sign_changes_j4)
        },
        paper::KXY_SIGN_REVERSAL_M_R,
        s.fig9
            .iter()
            .zip(&s.fig9_kxy_j4)
            .map(|(c, k)| format!("{} at M_r {:.3}", sci(*k), c.bearing.m_r))
            .collect::<Vec<_>>()
            .join(", ")
    );
}

/// Fig. 12: the traces and the support-stiffness ratios at the first critical speed.
pub(super) fn fig12(md: &mut String, s: &Study) {
    let jn = |n: &str| journal_index(&s.journals, n);
    let _ = writeln!(md, "### Fig. 12 — T_r(K_i) and the support-stiffness ratios at the first synchronous critical speed\n");
    match (&s.critical, &s.fig12) {
        (Some(c), Some(col)) => {
            let _ = writeln!(
                md,
                "First synchronous critical speed at F = {} N: the lowest speed at which a mode \
                 of eq. 15 — with the journals' full K_oil, C_oil from the coupled equilibrium \
                 at each trial speed — crosses the 1X line from above (a Campbell sweep with \
                 live equilibria, branches followed by cMAC, Brent root finding; {} \
                 evaluations): **{:.1} rpm** ({:.2} Hz, {:?} whirl, ζ = {:.3}; \
                 |f − Ω/60|/(Ω/60) = {:.1e}; {} oscillatory modes run below 1X there without \
                 crossing it). The paper's is {} rpm; ours lies {} the database's speed range; \
                 the column is solved with live equilibria.\n",
                c.load_n,
                c.evaluations,
                c.speed_rpm,
                c.freq_hz,
                c.whirl,
                c.damping_ratio,
                c.residual_rel,
                c.sub_synchronous_below,
                paper::FIG12_SPEED_RPM,
                if c.speed_rpm > s.database.ranges.1 .1 || c.speed_rpm < s.database.ranges.1 .0 {
                    "outside"
                } else {
                    "inside"
                }
            );
            img(
                md,
                "fig12_trace_and_ratios.svg",
                "Fig. 12: T_r(K_i) and ratios",
            );
            let last = col.loads_n.len() - 1;
            let _ = writeln!(
                md,
                "| journal | T_r(K) at {} N (N/m) | at {} N (N/m) | change ours | change paper |",
                col.loads_n[0], col.loads_n[last]
            );
            let _ = writeln!(md, "|---|---:|---:|---:|---:|");
            for (b, n) in s.journals.iter().enumerate() {
                let a = col.at(0, b).map(trace_k);
                let z = col.at(last, b).map(trace_k);
                let paper_change = match n.as_str() {
                    "J1" => format!("{:+.1} %", paper::FIG12_TR_K_PCT[0]),
                    "J2" => format!("{:+.1} %", paper::FIG12_TR_K_PCT[1]),
                    "J3" => format!("{:+.1} %", paper::FIG12_TR_K_PCT[2]),
                    "J4" => format!(
                        "×{:.1} ({:.2e} → {:.2e})",
                        paper::FIG12_TR_K4_FACTOR,
                        paper::FIG12_TR_K4.0,
                        paper::FIG12_TR_K4.1
                    ),
                    _ => "—".into(),
                };
                let ours = match (a, z) {
                    (Some(a), Some(z)) if n == "J4" => format!("×{:.2}", z / a),
                    (Some(a), Some(z)) => format!("{:+.1} %", 100.0 * (z - a) / a),
                    _ => "—".into(),
                };
                let _ = writeln!(
                    md,
                    "| {n} | {} | {} | {ours} | {paper_change} |",
                    a.map_or("—".into(), sci),
                    z.map_or("—".into(), sci)
                );
            }
            let _ = writeln!(md);
            if let (Some(j2), Some(j3), Some(j4)) = (jn("J2"), jn("J3"), jn("J4")) {
                let r = |i: usize, o: usize| Some(trace_k(col.at(i, j4)?) / trace_k(col.at(i, o)?));
                let _ = writeln!(
                    md,
                    "T_r(K4)/T_r(K2): {} → {} (paper {} → {}); T_r(K4)/T_r(K3): {} → {} (paper → {}).\n",
                    fmt_opt(r(0, j2), 3),
                    fmt_opt(r(last, j2), 3),
                    paper::FIG12_RATIOS.0,
                    paper::FIG12_RATIOS.1,
                    fmt_opt(r(0, j3), 3),
                    fmt_opt(r(last, j3), 3),
                    paper::FIG12_RATIOS.2
                );
            }
        }
        _ => {
            let _ = writeln!(
                md,
                "No synchronous crossing of the lowest mode was found in the search range, so \
                 Fig. 12 is not drawn.\n"
            );
        }
    }
}
