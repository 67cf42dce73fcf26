//! Section 3 of the report, the headline numbers side by side with the paper's, and the
//! closing validation table.

use std::fmt::Write as _;

use super::{fmt_opt, fmt_pct, join_m_r};
use crate::study::journal_index;
use crate::study::paper;
use crate::study::support::trace_k;
use crate::study::Study;

/// The headline table: support traces, modal results, database statistics.
pub(super) fn section(md: &mut String, s: &Study) {
    let _ = writeln!(md, "## 3. Headline numbers side by side\n");
    let _ = writeln!(md, "| quantity | paper | rotorlab (default rig) |");
    let _ = writeln!(md, "|---|---:|---:|");
    support_rows(md, s);
    modal_rows(md, s);
    database_rows(md, s);
}

/// Rows of the trace changes, the first critical speed and the extended J4 column.
fn support_rows(md: &mut String, s: &Study) {
    let jn = |n: &str| journal_index(&s.journals, n);
    let tc = &s.trace_changes;
    let head = format!(
        ", {:.0} rpm, {}→{} N",
        tc.speed_rpm, tc.loads_n.0, tc.loads_n.1
    );
    for (n, at, (pk, pc)) in [
        (
            "J4",
            head.as_str(),
            (paper::TR_K_J4_PCT, paper::TR_C_J4_PCT),
        ),
        ("J3", "", (paper::TR_K_J3_PCT, paper::TR_C_J3_PCT)),
    ] {
        if let Some(b) = jn(n) {
            let _ = writeln!(
                md,
                "| T_r(K) change of {n}{at} | {pk:+.1} % | {} |",
                fmt_pct(tc.tr_k_pct[b])
            );
            let _ = writeln!(
                md,
                "| T_r(C) change of {n} | {pc:+.1} % | {} |",
                fmt_pct(tc.tr_c_pct[b])
            );
        }
    }
    for n in ["J1", "J2"] {
        if let Some(b) = jn(n) {
            let _ = writeln!(
                md,
                "| T_r(K), T_r(C) change of {n} | \"limited\" | {}, {} |",
                fmt_pct(tc.tr_k_pct[b]),
                fmt_pct(tc.tr_c_pct[b])
            );
        }
    }
    if let (Some(c), Some(col), Some(j4)) = (&s.critical, &s.fig12, jn("J4")) {
        let last = col.loads_n.len() - 1;
        let f = col
            .at(0, j4)
            .zip(col.at(last, j4))
            .map(|(a, z)| trace_k(z) / trace_k(a));
        let _ = writeln!(
            md,
            "| T_r(K4) growth at the first critical speed | ×{:.1} at {} rpm | ×{} at {:.1} rpm |",
            paper::FIG12_TR_K4_FACTOR,
            paper::FIG12_SPEED_RPM,
            fmt_opt(f, 2),
            c.speed_rpm
        );
    }
    if let (Some(col), Some(j4)) = (&s.j4_extended, jn("J4")) {
        let f = col.loads_n.last().copied().unwrap_or(f64::NAN);
        let _ = writeln!(
            md,
            "| T_r(K), T_r(C) change of J4, {:.0} rpm, 0→{f:.0} N (J4 into the thin film; M_r → {}) | — | {}, {} |",
            col.speed_rpm,
            fmt_opt(col.at(col.loads_n.len() - 1, j4).map(|r| r.m_r), 3),
            fmt_pct(col.change_pct(j4, trace_k)),
            fmt_pct(col.change_pct(j4, crate::study::support::trace_c))
        );
        let _ = writeln!(
            md,
            "| M_r of J4 where its K_xy changes sign | ≈ {} | {} |",
            paper::KXY_SIGN_REVERSAL_M_R,
            if s.kxy_sign_changes_j4_extended.is_empty() {
                "—".to_string()
            } else {
                join_m_r(&s.kxy_sign_changes_j4_extended)
            }
        );
    }
}

/// Rows of the critical-speed changes, cMAC and participation (open without a modal part).
fn modal_rows(md: &mut String, s: &Study) {
    let pending = "not yet available".to_string();
    let sums = s.modal.as_ref().map(|m| m.summaries()).unwrap_or_default();
    let get = |l: &str| sums.iter().find(|b| b.label == l);
    let labels = ["FW", "BW", "H1", "H2"];
    for (k, l) in labels.iter().enumerate() {
        let ours = get(l).map_or(pending.clone(), |b| {
            format!(
                "{:+.5} % ({:.1} → {:.1} rpm)",
                b.change_pct, b.speed_rpm.0, b.speed_rpm.1
            )
        });
        let _ = writeln!(
            md,
            "| {l} critical-speed change, low → high deformation | {:+.5} % | {ours} |",
            paper::CRITICAL_CHANGE_PCT[k]
        );
    }
    let cm = match (get("FW"), get("BW")) {
        (Some(f), Some(b)) => format!("{:.6}, {:.6}", f.min_adjacent_cmac, b.min_adjacent_cmac),
        _ => pending.clone(),
    };
    let _ = writeln!(
        md,
        "| min adjacent cMAC (FW, BW) | {}, {} | {cm} |",
        paper::MIN_ADJACENT_CMAC.0,
        paper::MIN_ADJACENT_CMAC.1
    );
    let inter = s.modal.as_ref().map_or(pending.clone(), |m| {
        format!("{:.2e}", m.tracking.max_inter_branch_cmac)
    });
    let _ = writeln!(
        md,
        "| max inter-branch cMAC | {} | {inter} |",
        paper::MAX_INTER_BRANCH_CMAC
    );
    let part = match (get("H2"), get("FW")) {
        (Some(h), Some(f)) => format!(
            "{:.4} %, {:.4} % (×{:.1}, ×{:.1} FW)",
            h.participation_low_pct.0,
            h.participation_low_pct.1,
            h.participation_low_pct.0 / f.participation_low_pct.0,
            h.participation_low_pct.1 / f.participation_low_pct.1
        ),
        _ => pending.clone(),
    };
    let _ = writeln!(
        md,
        "| H2 participation (stiffness, displacement), low deformation | {} %, {} % (×{}, ×{} FW) | {part} |",
        paper::H2_PARTICIPATION_PCT.0,
        paper::H2_PARTICIPATION_PCT.1,
        paper::H2_OVER_FW_PARTICIPATION.0,
        paper::H2_OVER_FW_PARTICIPATION.1
    );
    if let Some(c) = s.modal.as_ref().and_then(|m| m.claims()) {
        let yn = |b: bool| if b { "yes" } else { "**no**" };
        let _ = writeln!(
            md,
            "| FW, BW change less than H1, H2 | yes | {} |",
            yn(c.lower_change_less)
        );
        let _ = writeln!(
            md,
            "| sensitivity ordering = participation ordering | yes | {} (sensitivity {}; stiffness participation {}) |",
            yn(c.follows_stiffness && c.follows_displacement),
            c.sensitivity.join(" > "),
            c.stiffness.join(" > ")
        );
    }
}

/// Rows of λ_RMS, the converged fraction and the inclination, and the database's source.
fn database_rows(md: &mut String, s: &Study) {
    let d = &s.database;
    let _ = writeln!(
        md,
        "| λ_RMS (95 % cluster-bootstrap CI) | {} ({}–{}) | {} |",
        paper::LAMBDA_RMS.0,
        paper::LAMBDA_RMS.1,
        paper::LAMBDA_RMS.2,
        match &d.lambda {
            Some(l) => format!(
                "{:.4} ({:.4}–{:.4}), {} samples",
                l.lambda, l.ci_low, l.ci_high, l.n_samples
            ),
            None => "—".into(),
        }
    );
    let _ = writeln!(
        md,
        "| converged fraction | {:.2} % ({} of {}) | {:.2} % ({} of {}) |",
        100.0 * paper::CONVERGED.0 as f64 / paper::CONVERGED.1 as f64,
        paper::CONVERGED.0,
        paper::CONVERGED.1,
        100.0 * d.converged as f64 / d.states as f64,
        d.converged,
        d.states
    );
    let _ = writeln!(
        md,
        "| largest journal inclination over the database | {}° | {:.5}° |",
        paper::MAX_INCLINATION_DEG,
        d.max_inclination_deg
    );
    let _ = writeln!(md);
    let _ = writeln!(
        md,
        "Database: {} — {} loads × {} speeds, F {}–{} N, {}–{} rpm.\n",
        d.source, d.grid.0, d.grid.1, d.ranges.0 .0, d.ranges.0 .1, d.ranges.1 .0, d.ranges.1 .1
    );
}

/// The literature comparisons.
pub(super) fn validation(md: &mut String, s: &Study) {
    let _ = writeln!(md, "## Validation against the literature\n");
    let _ = writeln!(
        md,
        "Rows marked \"recomputed\" were computed for this report with the film solver's \
         public API; the others are measured by the named tests and recorded, with their \
         tolerances, in docs/validation.md.\n"
    );
    let _ = writeln!(
        md,
        "| case | reference | reference value | rotorlab | deviation | source |"
    );
    let _ = writeln!(md, "|---|---|---:|---:|---|---|");
    for r in &s.validation {
        let _ = writeln!(
            md,
            "| {} | {} | {} | {} | {} | {} |",
            r.case,
            r.reference,
            r.reference_value,
            r.ours,
            r.error,
            if r.recomputed { "recomputed" } else { "quoted" }
        );
    }
    let _ = writeln!(md);
}
