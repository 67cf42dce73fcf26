#![cfg(not(target_arch = "wasm32"))]
//! The quick study (`rotorlab study --quick`) on the default rig: the paper's qualitative
//! claims (tolerances in docs/validation.md, "Study").

use rotorlab::equilibrium::Rig;
use rotorlab::study::{self, report, support, Study, StudyOptions};
use std::sync::OnceLock;

fn quick() -> &'static Study {
    static S: OnceLock<Study> = OnceLock::new();
    S.get_or_init(|| {
        let rig = Rig::default_rig().unwrap();
        study::run(&rig, None, &StudyOptions::quick(), &mut |_| {}).unwrap()
    })
}

fn j(s: &Study, name: &str) -> usize {
    study::journal_index(&s.journals, name).unwrap()
}

#[test]
fn every_state_of_the_quick_grid_converges() {
    let s = quick();
    for c in s.fig8.iter().chain([&s.coefficients]) {
        assert_eq!(c.converged(), c.loads_n.len(), "{} rpm", c.speed_rpm);
    }
    assert_eq!(s.database.converged, s.database.states);
}

#[test]
fn j4_strengthens_while_j1_and_j3_weaken() {
    let s = quick();
    let col = &s.coefficients;
    assert_eq!(col.speed_rpm, 3000.0);
    let (j1, j2, j3, j4) = (j(s, "J1"), j(s, "J2"), j(s, "J3"), j(s, "J4"));
    let tk = |b| support::monotone(&col.series(b, support::trace_k), true, 0.0);
    let tk_down = |b| support::monotone(&col.series(b, support::trace_k), false, 0.0);
    let mr_up = |b| support::monotone(&col.series(b, |r| r.m_r), true, 0.0);
    let mr_down = |b| support::monotone(&col.series(b, |r| r.m_r), false, 0.0);
    // J4: the loaded end strengthens — stiffness trace and M_r rise at every load step.
    assert!(tk(j4) && mr_up(j4));
    let c = &s.trace_changes;
    assert!(c.tr_k_pct[j4].unwrap() > 100.0, "{:?}", c.tr_k_pct);
    assert!(c.tr_c_pct[j4].unwrap() > 0.0);
    assert!(c.m_r_pct[j4].unwrap() > 100.0, "M_r(J4) at least doubles");
    // J3 weakens markedly, J1 slightly; both monotonically.
    assert!(tk_down(j3) && mr_down(j3));
    assert!(tk_down(j1) && mr_down(j1));
    assert!(c.tr_k_pct[j3].unwrap() < -30.0);
    assert!(c.tr_k_pct[j1].unwrap() < 0.0);
    // The redistribution is non-uniform: J4's change dominates, J1's is the smallest.
    let abs = |b: usize| c.tr_k_pct[b].unwrap().abs();
    assert!(abs(j4) > abs(j3) && abs(j3) > abs(j2) && abs(j2) > abs(j1));
    // Fig. 8 at every quick speed: J4's M_r rises, J3's falls.
    for col in &s.fig8 {
        assert!(
            col.change_pct(j4, |r| r.m_r).unwrap() > 100.0,
            "{}",
            col.speed_rpm
        );
        assert!(
            col.change_pct(j3, |r| r.m_r).unwrap() < 0.0,
            "{}",
            col.speed_rpm
        );
    }
    // Near-symmetric start (docs/validation.md: J1/J4 and J2/J3 within 1 % at F = 0).
    let r0 = |b| col.at(0, b).unwrap().m_r;
    assert!((r0(j1) / r0(j4) - 1.0).abs() < 0.01 && (r0(j2) / r0(j3) - 1.0).abs() < 0.01);
}

#[test]
fn fig9_states_hit_their_targets_and_thin_the_film() {
    let s = quick();
    let opts = StudyOptions::quick();
    assert_eq!(s.fig9.len(), 3);
    assert!(
        s.fig9[0].reached && s.fig9[1].reached,
        "M_r 0.3 and 0.6 are reachable"
    );
    let mut last_h = f64::INFINITY;
    let mut last_p = 0.0;
    for c in &s.fig9 {
        if c.reached {
            assert!((c.bearing.m_r - c.target_m_r).abs() <= opts.fig9_tol);
        } else {
            // Beyond the last converged load the tilted film touches: the shown state is the
            // closest to contact that converges.
            assert!(c.bearing.m_r < c.target_m_r);
            assert!(c.bearing.film_min_m < 0.05 * s.bearings[c.journal].clearance_m);
        }
        assert!(c.bearing.film_min_m < last_h && c.bearing.pressure_max_pa > last_p);
        last_h = c.bearing.film_min_m;
        last_p = c.bearing.pressure_max_pa;
        // H of eq. 7 at the stations is positive and its minimum is h_min/C (the stations
        // include the bearing edges, where a tilted journal's minimum lies; the θ grid
        // misses the exact minimum by at most ε(1 − cos(Δθ/2)) + ki/2 (1 − cos(Δθ/2)).
        let b = &s.bearings[c.journal];
        let hmin = c
            .film_stations
            .iter()
            .flat_map(|(_, h)| h.iter().copied())
            .fold(f64::INFINITY, f64::min);
        let dtheta = (c.theta_deg[1] - c.theta_deg[0]).to_radians();
        let ki = b.length_m / b.clearance_m * c.bearing.inclination_rad.tan();
        let slack = (c.bearing.eccentricity + 0.5 * ki) * (1.0 - (0.5 * dtheta).cos());
        let exact = c.bearing.film_min_m / b.clearance_m;
        assert!(
            hmin >= exact - 1e-12 && hmin <= exact + slack + 1e-12,
            "{hmin} vs {exact}"
        );
    }
    // The inclination share of M_r grows with M_r (eccentricity-dominated → coupled).
    let share = |c: &study::FilmCase| (s.lambda * c.bearing.q_r) / c.bearing.m_r;
    assert!(share(&s.fig9[0]) < share(&s.fig9[1]) && share(&s.fig9[1]) < share(&s.fig9[2]));
    // K_xy of J4 falls with M_r towards the sign reversal the paper reports near M_r = 0.96.
    // On the default rig M_r = 0.9 is mostly inclination and J4's ε stays ≈ 0.49, below the
    // eccentricity at which a short film's K_xy reverses (candidate D, at ε ≈ 0.7, showed the
    // reversal); any reversal the extended J4 column finds lies between the first and last
    // state.
    let k = &s.fig9_kxy_j4;
    assert!(k[0] > k[1] && k[1] > k[2], "{k:?}");
    for m in &s.kxy_sign_changes_j4_extended {
        assert!(
            *m > s.fig9[0].bearing.m_r && *m < s.fig9[2].bearing.m_r,
            "{m}"
        );
    }
}

#[test]
fn first_critical_speed_is_on_the_1x_line() {
    let s = quick();
    let c = s
        .critical
        .as_ref()
        .expect("a synchronous crossing in 1000–16000 rpm");
    assert!(c.residual_rel < 1e-6, "{}", c.residual_rel);
    assert!((c.freq_hz - c.speed_rpm / 60.0).abs() < 1e-6 * c.freq_hz);
    let col = s.fig12.as_ref().unwrap();
    assert_eq!(col.speed_rpm, c.speed_rpm);
    // At the critical speed too, J4's trace rises with load and J3's falls.
    let (j3, j4) = (j(s, "J3"), j(s, "J4"));
    assert!(col.change_pct(j4, support::trace_k).unwrap() > 100.0);
    assert!(col.change_pct(j3, support::trace_k).unwrap() < 0.0);
}

#[test]
fn lambda_rms_lies_inside_its_bootstrap_interval() {
    let s = quick();
    let l = s.database.lambda.as_ref().unwrap();
    assert!(l.lambda.is_finite() && l.ci_low < l.lambda && l.lambda < l.ci_high);
    assert_eq!(l.n_states, s.database.converged);
    assert!(s.database.max_inclination_deg > 0.0);
}

#[test]
fn report_links_every_figure_and_marks_missing_parts() {
    let s = quick();
    let rep = report::render(s, &report::RunInfo::default()).unwrap();
    assert!(rep.figures.len() >= 10);
    for f in &rep.figures {
        assert!(f.svg.starts_with("<svg"), "{}", f.file_name);
        assert!(
            rep.markdown.contains(&format!("]({})", f.file_name)),
            "{} not linked",
            f.file_name
        );
    }
    for section in [
        "Fig. 8",
        "Fig. 9",
        "Figs. 10–11",
        "Fig. 12",
        "Figs. 13–15",
        "Headline numbers",
        "Differences",
        "Validation",
    ] {
        assert!(rep.markdown.contains(section), "{section}");
    }
    assert!(!rep.markdown.contains("NaN"));
}

#[test]
fn quick_columns_match_the_shipped_database() {
    // Same builder, same options, another load grid: the continuation path differs, the
    // converged states must agree to the equilibrium tolerance (docs/validation.md, "Study").
    let s = quick();
    let bytes = std::fs::read("www/data/default-rig.rldb").unwrap();
    let db = rotorlab::database::Database::from_bytes(&bytes).unwrap();
    // (No fingerprint check: the fingerprint hashes the model's description text too, and a
    // wording change of the description alone must not fail this physical comparison.)
    let mut worst = 0.0f64;
    for col in &s.fig8 {
        let Some(j) = db.speeds().iter().position(|&v| v == col.speed_rpm) else {
            continue;
        };
        let shipped = support::column_from_database(&db, j).unwrap();
        for (i, &f) in col.loads_n.iter().enumerate() {
            for b in 0..s.journals.len() {
                let (a, z) = (col.at(i, b).unwrap(), shipped.at_load(f, b).unwrap());
                for (q, x, y) in [
                    ("T_r(K)", support::trace_k(a), support::trace_k(z)),
                    ("T_r(C)", support::trace_c(a), support::trace_c(z)),
                    ("M_r", a.m_r, z.m_r),
                ] {
                    let e = (x - y).abs() / y.abs();
                    if e > worst {
                        worst = e;
                        println!("{q} {} rpm F {f} J{}: {e:.2e}", col.speed_rpm, b + 1);
                    }
                }
            }
        }
    }
    println!("largest relative difference to the shipped database: {worst:.2e}");
    // Both converge only to eq. 14's r_rel ≤ 1e-5, relative to the total external load
    // (≈ 40 N): at a journal carrying ≈ 2 N that allows ≈ 2e-4 relative in its reaction, ε
    // and coefficients (measured 2.0e-6 against the current file, 3.3e-4 against one built
    // with an earlier solver version); 2e-3 stays far below a different rig's O(1).
    assert!(worst < 2e-3, "{worst}");
}

#[test]
fn synchronous_branches_keep_their_identity_and_respond_branch_dependently() {
    let s = quick();
    let m = s.modal.as_ref().expect("modal part in the quick study");
    let sums = m.summaries();
    let get = |l: &str| {
        sums.iter()
            .find(|b| b.label == l)
            .unwrap_or_else(|| panic!("no branch {l}"))
    };
    // The four synchronous branches of the paper exist and are continued through every load.
    for l in ["FW", "BW", "H1", "H2"] {
        let b = get(l);
        let tb = m.tracking.branches.iter().find(|t| t.label == l).unwrap();
        assert!(tb.points.iter().all(Option::is_some), "{l} lost");
        // Mode shapes are preserved along the load (paper: "highly consistent"), and the
        // branches stay distinct (paper: max inter-branch cMAC 0.0885).
        assert!(b.min_adjacent_cmac > 0.99, "{l}: {}", b.min_adjacent_cmac);
        // A local stiffness change of several hundred per cent (T_r(K4) ×10 over 0–30 N)
        // moves every critical speed by a few per cent at most (H1, with 16 % bearing
        // participation: +2.6 %), the lowest pair by less than 0.1 % (below).
        assert!(b.change_pct.abs() < 5.0, "{l}: {}", b.change_pct);
    }
    assert!(m.tracking.max_inter_branch_cmac < 0.0885);
    assert!(get("FW").speed_rpm.0 < get("H1").speed_rpm.0);
    let c = m.claims().unwrap();
    // Branch dependence: the most sensitive branch changes > 10 × more than the least.
    assert!(c.spread > 10.0, "{}", c.spread);
    // The paper's claims of §3.2: the lowest synchronous branches (FW, BW) change less with
    // the end load than the higher ones (H1, H2) …
    assert!(c.lower_change_less, "{c:?}");
    for l in ["FW", "BW"] {
        assert!(get(l).change_pct.abs() < 0.1, "{l}: {}", get(l).change_pct);
    }
    // … and the sensitivity ordering follows the ordering of both participation measures
    // (bearing stiffness and bearing-location displacement), branch by branch.
    assert!(c.follows_stiffness && c.follows_displacement, "{c:?}");
    assert!(c.pairs_follow_participation, "{c:?}");
    // Every reported critical speed lies on the 1X line (the rotordynamics criterion for critical speeds).
    for cr in m
        .low
        .all_criticals()
        .into_iter()
        .chain(m.high.all_criticals())
    {
        assert!(
            (cr.mode.frequency_hz - cr.speed_rpm / 60.0).abs() < 1e-6 * cr.mode.frequency_hz,
            "{} at {} rpm",
            cr.label,
            cr.speed_rpm
        );
    }
}

/// Compares `actual` with the committed file `tests/snapshots/<name>` byte for byte; with
/// `ROTORLAB_UPDATE_SNAPSHOTS=1` in the environment it writes `actual` there instead (then
/// review the diff with `git diff tests/snapshots` and commit it).
fn assert_snapshot(name: &str, actual: &str) {
    let path = std::path::Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("tests/snapshots")
        .join(name);
    if std::env::var_os("ROTORLAB_UPDATE_SNAPSHOTS").is_some_and(|v| v == "1") {
        std::fs::create_dir_all(path.parent().unwrap()).unwrap();
        std::fs::write(&path, actual).unwrap();
        return;
    }
    let expected = std::fs::read_to_string(&path).unwrap_or_else(|e| {
        panic!(
            "{}: {e} (create it with ROTORLAB_UPDATE_SNAPSHOTS=1 cargo test --test study)",
            path.display()
        )
    });
    if expected != actual {
        let line = expected
            .lines()
            .zip(actual.lines())
            .position(|(a, b)| a != b)
            .unwrap_or(expected.lines().count().min(actual.lines().count()));
        panic!(
            "{} differs from the generated text first at line {}:\n  committed: {:?}\n  generated: {:?}\n\
             (if the change is intended: ROTORLAB_UPDATE_SNAPSHOTS=1 cargo test --test study, \
             then review git diff tests/snapshots)",
            path.display(),
            line + 1,
            expected.lines().nth(line),
            actual.lines().nth(line)
        );
    }
}

#[test]
fn quick_report_matches_its_committed_snapshot() {
    // The Markdown and the figures of the quick study, byte for byte. The study is pure and
    // single-threaded and RunInfo carries no wall time here, so the text is deterministic;
    // the figures are recorded by size and CRC-32 (tests/snapshots/quick-report-figures.txt)
    // rather than as 1 MB of SVG.
    let s = quick();
    let info = report::RunInfo {
        command: "rotorlab study --quick".into(),
        elapsed_s: None,
        machine: String::new(),
    };
    let rep = report::render(s, &info).unwrap();
    assert_snapshot("quick-report.md", &rep.markdown);
    let mut figures = String::new();
    for f in &rep.figures {
        figures.push_str(&format!(
            "{} {} bytes crc32 {:08x}\n",
            f.file_name,
            f.svg.len(),
            crc32fast::hash(f.svg.as_bytes())
        ));
    }
    assert_snapshot("quick-report-figures.txt", &figures);
}
