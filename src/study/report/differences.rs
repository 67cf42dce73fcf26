//! The report's "Differences and why": where the default rig departs from the paper and why.

use std::fmt::Write as _;

use super::fmt_pct;
use crate::study::journal_index;
use crate::study::paper;
use crate::study::support::trace_k;
use crate::study::Study;

/// The section.
pub(super) fn section(md: &mut String, s: &Study) {
    let _ = writeln!(md, "## Differences and why\n");
    rig(md, s);
    fig9(md, s);
    critical(md, s);
    database(md, s);
    modal(md, s);
}

/// The rig is not the paper's: its redistribution, and J1 at low speed.
fn rig(md: &mut String, s: &Study) {
    let nb = s.journals.len();
    let jn = |n: &str| journal_index(&s.journals, n);
    let (eps4, f_last) = jn("J4")
        .and_then(|b| {
            let last = s.coefficients.loads_n.len().checked_sub(1)?;
            Some((
                s.coefficients.at(last, b)?.eccentricity,
                s.coefficients.loads_n[last],
            ))
        })
        .unwrap_or((f64::NAN, f64::NAN));
    let _ = writeln!(
        md,
        "* **The rig is not the paper's.** The paper publishes neither shaft nor disk nor \
         bearing dimensions. rotorlab's default rig is \"{}\" ({}; docs/rig.md says how it was \
         chosen). On it J4 reaches ε = {eps4:.3} at {f_last} N and {:.0} rpm, and the \
         redistribution at that speed is: {}. {}\n",
        s.rig.0,
        s.rig.1.trim_end_matches('.'),
        s.coefficients.speed_rpm,
        (0..nb)
            .map(|b| format!(
                "{} T_r(K) {}, T_r(C) {}",
                s.journals[b],
                fmt_pct(s.trace_changes.tr_k_pct[b]),
                fmt_pct(s.trace_changes.tr_c_pct[b])
            ))
            .collect::<Vec<_>>()
            .join("; "),
        {
            let t = &s.trace_changes;
            let v = |n: &str| jn(n).and_then(|b| t.tr_k_pct[b]);
            match (v("J1"), v("J2"), v("J3"), v("J4")) {
                (Some(k1), Some(k2), Some(k3), Some(k4))
                    if k4 > 0.0
                        && k3 < 0.0
                        && k1 < 0.0
                        && k4.abs() > k3.abs()
                        && k3.abs() > k2.abs().max(k1.abs()) =>
                {
                    "The direction and the support ordering of the paper (J4 strengthens \
                     most, J3 weakens markedly, J1 and J2 change little) are reproduced; the \
                     magnitudes belong to the rig."
                        .to_string()
                }
                _ => "The support ordering differs from the paper's (see the table).".to_string(),
            }
        }
    );
    if let Some(j1) = jn("J1") {
        let rising: Vec<String> = s
            .fig8
            .iter()
            .filter(|c| c.change_pct(j1, |r| r.m_r).is_some_and(|p| p > 0.0))
            .map(|c| format!("{:.0}", c.speed_rpm))
            .collect();
        if !rising.is_empty() {
            let _ = writeln!(
                md,
                "* **J1 at low speed.** The paper has M_r of J1 decreasing with load; here it \
                 rises at {} rpm (Fig. 8 table) and falls at the other speeds shown.\n",
                rising.join(", ")
            );
        }
    }
}

/// Fig. 9's states: loads beyond the range, missed targets, K_xy's sign.
fn fig9(md: &mut String, s: &Study) {
    let _ = writeln!(
        md,
        "* **Fig. 9's states.** {} The qualitative picture (axial asymmetry, h_min at an \
         edge, a localised and much higher peak) is the paper's. {}\n",
        {
            let last = s.coefficients.loads_n.last().copied().unwrap_or(f64::NAN);
            let beyond: Vec<String> = s
                .fig9
                .iter()
                .filter(|c| c.reached && c.load_n > last)
                .map(|c| format!("M_r = {} at F = {:.1} N", c.target_m_r, c.load_n))
                .collect();
            let missed: Vec<String> = s
                .fig9
                .iter()
                .filter(|c| !c.reached)
                .map(|c| {
                    format!(
                        "M_r = {} (the largest converged load, {:.1} N, gives M_r = {:.3} with \
                         h_min = {:.2} µm; no equilibrium converged beyond it)",
                        c.target_m_r,
                        c.load_n,
                        c.bearing.m_r,
                        c.bearing.film_min_m * 1e6
                    )
                })
                .collect();
            let mut t = String::new();
            if !beyond.is_empty() {
                t.push_str(&format!(
                    "Loads beyond the database's range are needed for {}. ",
                    beyond.join(", ")
                ));
            }
            if !missed.is_empty() {
                t.push_str(&format!("Not reached: {}. ", missed.join("; ")));
            }
            if t.is_empty() {
                t.push_str("All targets were reached within the load range. ");
            }
            t
        },
        if s.kxy_sign_changes_j4_extended.is_empty() {
            let eps = s
                .fig9
                .last()
                .map(|c| c.bearing.eccentricity)
                .unwrap_or(f64::NAN);
            format!(
                "K_xy of J4 does not change sign here (the paper: near M_r = 0.96): on this rig \
                 M_r = 0.9 is mostly inclination (q_r, λ = {:.1}), J4's eccentricity is only \
                 ε = {eps:.2} there, and a short film's cross-coupled stiffness reverses at high \
                 eccentricity; K_xy of J4 falls towards the reversal over the Fig. 9 states ({}).",
                s.lambda,
                s.fig9_kxy_j4
                    .iter()
                    .map(|k| format!("{k:.3e}"))
                    .collect::<Vec<_>>()
                    .join(" → ")
            )
        } else {
            "K_xy of J4 changes sign at high M_r, as the paper reports near M_r = 0.96.".to_string()
        }
    );
}

/// Where the first synchronous critical speed lies and how damped the films are there.
fn critical(md: &mut String, s: &Study) {
    let nb = s.journals.len();
    if let (Some(c), Some(col)) = (&s.critical, &s.fig12) {
        let omega = c.freq_hz * std::f64::consts::TAU;
        // C ω / K of every journal at the first load and the critical frequency.
        let ratios: Vec<String> = (0..nb)
            .filter_map(|b| {
                let r = col.at(0, b)?;
                Some(format!(
                    "{} {:.1}",
                    s.journals[b],
                    crate::study::support::trace_c(r) * omega / trace_k(r)
                ))
            })
            .collect();
        let outside = c.speed_rpm > s.database.ranges.1 .1;
        if outside {
            let _ = writeln!(
                md,
                "* **No synchronous critical speed lies in the database's speed range on this \
                 rig.** At the shaft's bending frequencies the films are strongly damped \
                 (T_r(C) ω / T_r(K) at {:.1} Hz, F = {} N: {}), so the journals act almost as \
                 pinned supports; the first crossing is at {:.1} Hz ({:.0} rpm). The paper's \
                 FW/BW pair is at ≈ 48 Hz (2884 rpm). Fig. 12 is evaluated at our first \
                 crossing, above the database's speed range, with live equilibria.\n",
                c.freq_hz,
                col.loads_n[0],
                ratios.join(", "),
                c.freq_hz,
                c.speed_rpm,
            );
        } else {
            let _ = writeln!(
                md,
                "* **The first synchronous critical speed** is {:.1} rpm ({:?} whirl) against \
                 the paper's {} rpm (FW); Fig. 12 is evaluated there. Film damping relative to \
                 stiffness there, T_r(C) ω / T_r(K) at F = {} N: {}.\n",
                c.speed_rpm,
                c.whirl,
                paper::FIG12_SPEED_RPM,
                col.loads_n[0],
                ratios.join(", ")
            );
        }
    }
}

/// λ_RMS and the converged fraction as statistics of a database.
fn database(md: &mut String, s: &Study) {
    let d = &s.database;
    let _ = writeln!(
        md,
        "* **λ_RMS and the converged fraction** are statistics of a database and depend on its \
         rig and grid: the paper's 301 × 701 grid over a rig whose J4 reaches thin films had \
         {:.2} % failures; here {} of {} states of {}–{} N × {}–{} rpm converge. λ_RMS = \
         √(Σε²/Σq_r²) balances eccentricity against the inclination term; the largest \
         inclination over the database is {:.4}° (paper {}°).\n",
        100.0 - 100.0 * paper::CONVERGED.0 as f64 / paper::CONVERGED.1 as f64,
        d.converged,
        d.states,
        d.ranges.0 .0,
        d.ranges.0 .1,
        d.ranges.1 .0,
        d.ranges.1 .1,
        d.max_inclination_deg,
        paper::MAX_INCLINATION_DEG
    );
}

/// The modal sensitivities against the paper's claims.
fn modal(md: &mut String, s: &Study) {
    match s.modal.as_ref().and_then(|m| m.claims()) {
        None => {
            let _ = writeln!(
                md,
                "* **The modal tables** (Figs. 13–15) are open: the dynamics part was not run.\n"
            );
        }
        Some(c) => {
            let both = c.lower_change_less && c.follows_stiffness && c.follows_displacement;
            let why = if both {
                let m = s.modal.as_ref().expect("claims come from the modal part");
                let pk = |l: &str| {
                    m.branch(l)
                        .map(|b| b.participation_low_pct.0)
                        .unwrap_or(f64::NAN)
                };
                format!(
                    "Why: at the low pair's shape the bearings sit almost at the mode's nodes \
                     (bearing-stiffness participation FW {:.2} %, BW {:.3} %), so even J4's \
                     tenfold stiffening and J3's softening barely reach it, while H1 ({:.1} %) \
                     and H2 ({:.2} %) move the journals and follow the redistributed films; the \
                     global mode shapes are preserved throughout (cMAC ≈ 1), the \
                     paper's conclusion that participation, not the size of the local stiffness \
                     change, decides a branch's response.",
                    pk("FW"),
                    pk("BW"),
                    pk("H1"),
                    pk("H2")
                )
            } else {
                "A plausible reason, not verified here: the end load stiffens J4 and softens J3 \
                 at once, so a branch's net shift depends on how its participation splits \
                 between them rather than on its total, and on strongly damped films a \
                 stiffness participation says only part of the story."
                    .to_string()
            };
            let _ = writeln!(
                md,
                "* **Modal sensitivities.** The paper's claim that the lowest branches change \
                 least {} here (|Δ| order {}), and the sensitivity ordering {} the participation \
                 ordering across all four branches (participation order {}); {}. The changes \
                 differ by a factor {:.0} between branches (the paper: about 400). {}\n",
                if c.lower_change_less {
                    "holds"
                } else {
                    "does not hold"
                },
                c.sensitivity.join(" > "),
                if c.follows_stiffness && c.follows_displacement {
                    "follows"
                } else {
                    "does not follow"
                },
                c.stiffness.join(" > "),
                if c.pairs_follow_participation {
                    "within each close pair (FW/BW, H1/H2) the branch with the larger \
                     participation changes more"
                } else {
                    "not even within the close pairs FW/BW and H1/H2"
                },
                c.spread,
                why
            );
        }
    }
}
