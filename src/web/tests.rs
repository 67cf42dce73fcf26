//! Native tests of the page's plain-Rust parts (the wasm twins are in tests/web.rs).

use super::charts::{fmt3, Board, ChartData, CHART_IDS};
use super::live::{LiveSession, LiveState, LIVE_GRIDS};
use super::state::PageState;
use crate::database::{Database, DatabaseMeta, StateRecord};
use crate::equilibrium::{PointOptions, Rig};
use crate::film::Grid;

fn session() -> LiveSession {
    LiveSession::create("half-sommerfeld", 48, 11).expect("default session")
}

/// A 2 × 2 database (loads 0, 30 N × speeds 2000, 4000 rpm) from live solves.
fn small_database(s: &mut LiveSession) -> (Database, Vec<LiveState>) {
    let names = s.rig().system.names.clone();
    let mut db = Database::new(
        DatabaseMeta::new(1, names),
        vec![0.0, 30.0],
        vec![2000.0, 4000.0],
    )
    .unwrap();
    let mut states = Vec::new();
    for (j, w) in [2000.0, 4000.0].into_iter().enumerate() {
        for (i, f) in [0.0, 30.0].into_iter().enumerate() {
            let st = s.solve_point(f, w).unwrap();
            let record = StateRecord::from(s.last_state().unwrap());
            db.set_state(i, j, record).unwrap();
            states.push(st);
        }
    }
    (db, states)
}

#[test]
fn live_state_matches_the_rig_solve() {
    // The session's numbers are the equilibrium module's, converted without loss.
    let mut s = session();
    let live = s.solve_point(12.5, 3000.0).unwrap();
    let rig = Rig::new(
        crate::rotor::RotorModel::default_rig(),
        Some(Grid::new(48, 11)),
    )
    .unwrap();
    let mut films = rig.films(3000.0).unwrap();
    let opts = PointOptions {
        pressure_field: true,
        ..PointOptions::default()
    };
    let direct = rig.solve(&mut films, 12.5, 3000.0, None, &opts).unwrap();
    assert!(!live.warm);
    assert_eq!(live.bearings.len(), 4);
    assert_eq!(live.grid, [48, 11]);
    for (a, b) in live.bearings.iter().zip(&direct.bearings) {
        assert_eq!(a.eccentricity, b.eccentricity);
        assert_eq!(a.k, b.k);
        assert_eq!(a.pressure_pa.len(), 48 * 11);
        // ξ, η back to ε, φ exactly (up to rounding)
        assert!((a.xi.hypot(a.eta) - b.eccentricity).abs() < 1e-12);
        assert!((a.eta.atan2(a.xi) - b.attitude_rad).abs() < 1e-12);
        // k_x, k_y back to q_r = (L/2C) tan γ = ½ |(k_x, k_y)|
        assert!((0.5 * a.kx.hypot(a.ky) - b.q_r).abs() < 1e-12 * (1.0 + b.q_r));
        // h_min from the state's geometry equals the film solver's (same eq. 7 minimum)
        let h_geo = 1.0 - (a.xi + 0.5 * a.kx).hypot(a.eta + 0.5 * a.ky);
        let h_geo2 = 1.0 - (a.xi - 0.5 * a.kx).hypot(a.eta - 0.5 * a.ky);
        assert!((h_geo.min(h_geo2) * a.clearance_m - a.film_min_m).abs() < 1e-12);
    }
    assert_eq!(live.node_z_m.len(), direct.deflection.len());
}

#[test]
fn warm_start_and_reconfiguration() {
    let mut s = session();
    let a = s.solve_point(0.0, 3000.0).unwrap();
    let b = s.solve_point(25.0, 3000.0).unwrap();
    assert!(!a.warm && b.warm);
    // The end load pushes J4 deeper into its clearance and unloads J3 (docs/rig.md).
    assert!(b.bearings[3].eccentricity > 2.0 * a.bearings[3].eccentricity);
    assert!(b.bearings[2].eccentricity < a.bearings[2].eccentricity);
    // Same configuration: no rebuild, warm start kept.
    assert!(!s.reconfigure("half-sommerfeld", 48, 11).unwrap());
    assert!(s.has_warm_start());
    // Another grid or cavitation model: rebuilt, cold again.
    assert!(s.reconfigure("reynolds", 48, 11).unwrap());
    assert!(!s.has_warm_start());
    let c = s.solve_point(25.0, 3000.0).unwrap();
    assert!(!c.warm);
    assert_eq!(c.cavitation, "reynolds");
    assert!(s.reconfigure("reynolds", 36, 9).unwrap());
    assert_eq!(s.solve_point(25.0, 3000.0).unwrap().grid, [36, 9]);
}

#[test]
fn bad_requests_are_errors_and_keep_the_warm_start() {
    let mut s = session();
    s.solve_point(10.0, 3000.0).unwrap();
    for (f, w) in [
        (-1.0, 3000.0),
        (31.0, 3000.0),
        (10.0, 500.0),
        (f64::NAN, 3000.0),
    ] {
        let e = s.solve_point(f, w).unwrap_err();
        assert!(e.to_string().contains("outside"), "{e}");
    }
    assert!(s.has_warm_start());
    assert!(LiveSession::create("gumbel", 48, 11).is_err());
    assert!(LiveSession::create("half-sommerfeld", 50, 11).is_err());
    assert!(s.reconfigure("half-sommerfeld", 7, 7).is_err());
}

#[test]
fn every_live_grid_solves() {
    for (nt, nz) in LIVE_GRIDS {
        let mut s = LiveSession::create("half-sommerfeld", nt, nz).unwrap();
        let st = s.solve_point(12.5, 3000.0).unwrap();
        assert_eq!(st.bearings[0].pressure_pa.len(), nt * nz);
    }
}

#[test]
fn pressure_map_is_the_solver_field_transposed_and_closed() {
    let mut s = session();
    let live = s.solve_point(20.0, 3000.0).unwrap();
    let mut board = Board::new();
    assert!(
        board.chart("pressure").is_none(),
        "nothing before a live state"
    );
    board.set_live(live.clone());
    board.bearing = 3;
    let p = board.pressure_map().unwrap();
    let b = &live.bearings[3];
    let (nt, nz) = (48, 11);
    assert_eq!(p.theta_deg.len(), nt + 1);
    assert_eq!(p.theta_deg[nt], 360.0);
    assert_eq!(p.z.len(), nz);
    assert!((p.z[0] + b.length_m * 500.0).abs() < 1e-12);
    let scale = if p.value_unit == "MPa" { 1e-6 } else { 1e-3 };
    for j in 0..nz {
        for i in 0..=nt {
            assert_eq!(
                p.values[j * (nt + 1) + i],
                b.pressure_pa[(i % nt) * nz + j] * scale
            );
        }
    }
    // The map's maximum is the solver's p_max on the grid (the solver may refine it
    // between nodes, never below the grid maximum).
    let grid_max = p.values.iter().cloned().fold(0.0, f64::max) / scale;
    assert!(grid_max <= b.pressure_max_pa * (1.0 + 1e-12) && grid_max > 0.9 * b.pressure_max_pa);
}

#[test]
fn film_thickness_curves_reach_h_min() {
    let mut s = session();
    let mut board = Board::new();
    board.set_live(s.solve_point(25.0, 2000.0).unwrap());
    for b in 0..4 {
        board.bearing = b;
        let f = board.film_thickness().unwrap();
        let h_min = f.h_min.as_ref().unwrap().value;
        let lowest = f
            .stations
            .iter()
            .flat_map(|s| s.h.iter().cloned())
            .fold(f64::INFINITY, f64::min);
        // 181 samples over 360°: the sampled minimum lies within the curvature error
        // C·|a|·(1 − cos 1°) ≈ 45 µm · 1.5e-4 of the exact one, and never below it.
        assert!(lowest >= h_min - 1e-9, "{lowest} < {h_min}");
        assert!(lowest - h_min < 0.01, "{lowest} vs {h_min} µm");
    }
}

#[test]
fn database_charts_follow_the_database_and_mark_the_live_point() {
    let mut s = session();
    let (db, states) = small_database(&mut s);
    let mut board = Board::new();
    let summary = board.load_database(&db.to_bytes()).unwrap();
    assert_eq!((summary.ranges.0, summary.grid.0), ((0.0, 30.0), 2));
    assert_eq!(summary.converged_fraction(), 1.0);
    let (se, sq) = states
        .iter()
        .flat_map(|s| &s.bearings)
        .fold((0.0, 0.0), |(a, b), x| {
            (a + x.eccentricity.powi(2), b + x.q_r.powi(2))
        });
    let lr = summary.lambda.as_ref().unwrap().lambda;
    assert!((lr - (se / sq).sqrt()).abs() < 1e-12 * lr, "{lr}");
    // live point exactly on a database node: the curves pass through the marker
    board.set_live(states[1].clone()); // F = 30 N, 2000 rpm
    board.lambda = 3.0;
    let mr = board.mr_chart();
    assert_eq!(mr.series.len(), 4);
    for (b, series) in mr.series.iter().enumerate() {
        let lb = &states[1].bearings[b];
        let expect = lb.eccentricity.hypot(3.0 * lb.q_r);
        assert_eq!(series.points[1], (30.0, expect));
        assert_eq!(mr.markers[b].y, expect);
    }
    let trk = board.trace_chart();
    assert!(trk.log_y);
    let ratio = board.ratio_chart();
    let b4 = &states[1].bearings;
    let r42 = b4[3].trace_k() / b4[1].trace_k();
    assert!((ratio.series[0].points[1].1 - r42).abs() < 1e-12 * r42);
    assert!((ratio.markers[0].y - r42).abs() < 1e-12 * r42);
    let k = board.coefficient_chart(false);
    assert_eq!(k.series.len(), 4);
    assert!((k.series[1].points[1].1 - b4[3].k[0][1] * 1e-6).abs() < 1e-9);
    // at 3000 rpm (between the nodes) the curves are the bilinear mean of the two columns
    let mut mid = states[1].clone();
    mid.speed_rpm = 3000.0;
    board.set_live(mid);
    let c = board.coefficient_chart(true);
    let want = 0.5 * (states[1].bearings[3].c[1][1] + states[3].bearings[3].c[1][1]) * 1e-3;
    assert!((c.series[3].points[1].1 - want).abs() < 1e-9 * want.abs());
    // every chart id except the dynamics ones has data; CSV non-empty
    for id in CHART_IDS {
        let d = board.chart(id);
        if ["campbell", "modes", "participation"].contains(&id) {
            assert!(d.is_none());
        } else {
            let d = d.unwrap_or_else(|| panic!("{id}"));
            assert!(d.to_csv().lines().count() > 2, "{id}");
            if id == "rotor" {
                assert!(matches!(d, ChartData::Rotor(_)));
            }
        }
    }
    let keys: Vec<String> = board.readouts().into_iter().map(|r| r.key).collect();
    for k in ["eps", "m_r", "p_max", "h_min", "ratio_J4_J2", "ratio_J4_J3"] {
        assert!(keys.iter().any(|x| x == k), "{k} in {keys:?}");
    }
}

#[test]
fn corrupt_database_is_an_error_and_keeps_the_previous_table() {
    let mut s = session();
    let (db, states) = small_database(&mut s);
    let mut board = Board::new();
    let mut bytes = db.to_bytes();
    board.load_database(&bytes).unwrap();
    let n = bytes.len();
    bytes[n / 2] ^= 0xff;
    assert!(board.load_database(&bytes).is_err());
    assert!(board.load_database(b"not a database").is_err());
    assert!(board.load_database(&[]).is_err());
    assert!(board.has_database());
    board.set_live(states[0].clone());
    assert_eq!(board.mr_chart().series[0].points.len(), 2);
    // without a database the charts have only the live markers
    let mut empty = Board::new();
    empty.set_live(states[0].clone());
    let mr = empty.mr_chart();
    assert!(mr.series.iter().all(|s| s.points.is_empty()));
    assert_eq!(mr.markers.len(), 4);
}

#[test]
fn the_url_state_round_trips_and_rejects_bad_values() {
    let d = PageState::default();
    let p = PageState::parse_query("");
    assert_eq!(p.state, d);
    assert!(p.notices.is_empty());
    let s = PageState {
        load_n: 25.0,
        speed_rpm: 6150.0,
        lambda: 2.5,
        bearing: "J2".into(),
        cavitation: "reynolds".into(),
        grid: [72, 15],
    };
    let back = PageState::parse_query(&format!("?{}", s.to_query()));
    assert_eq!(back.state, s);
    assert!(back.notices.is_empty());
    let bad = PageState::parse_query("F=31&rpm=abc&lambda=0&bearing=J9&cav=x&grid=72x16&foo=1&F");
    assert_eq!(bad.state, d);
    assert_eq!(bad.notices.len(), 8, "{:?}", bad.notices);
    // escapes, a lone % and multi-byte text never panic
    let e = PageState::parse_query("bearing=J%32&F=1%&rpm=%E2%82%AC&lambda=%zz");
    assert_eq!(e.state.bearing, "J2");
    assert_eq!(e.notices.len(), 3);
    assert_eq!(PageState::parse_query("F=7.5").state.load_n, 7.5);
}

#[test]
fn three_significant_digits() {
    assert_eq!(fmt3(0.0), "0");
    assert_eq!(fmt3(12.345), "12.3");
    assert_eq!(fmt3(0.012345), "0.0123");
    assert_eq!(fmt3(1234.5), "1234");
    assert_eq!(fmt3(f64::NAN), "–");
}

#[test]
fn the_default_live_grid_agrees_with_the_database_grid() {
    // 48 × 11 (live default) against 72 × 15 (database) at the corners and inside the
    // operating range. Measured on the default rig (candidate E): M_r within 0.17 %, T_r(K)
    // within 1.3 %, p_max within 2.3 %. p_max is the least accurate: the peak is sampled on
    // coarser θ and z grids, and at 30 N, 1000 rpm J4 runs at ε 0.65 tilted by 0.13°, so its
    // pressure peaks at the bearing edge, where 11 axial stations resolve it worst.
    let points = [
        (0.0, 3000.0),
        (25.0, 3000.0),
        (30.0, 1000.0),
        (30.0, 8000.0),
        (0.0, 1000.0),
        (15.0, 5000.0),
    ];
    for (f, w) in points {
        let a = session().solve_point(f, w).unwrap();
        let b = LiveSession::create("half-sommerfeld", 72, 15)
            .unwrap()
            .solve_point(f, w)
            .unwrap();
        for (x, y) in a.bearings.iter().zip(&b.bearings) {
            let rel = |p: f64, q: f64| (p / q - 1.0).abs();
            let at = format!("{f} N {w} rpm {}", x.name);
            let (m, k, p) = (
                rel(x.m_r(1.5), y.m_r(1.5)),
                rel(x.trace_k(), y.trace_k()),
                rel(x.pressure_max_pa, y.pressure_max_pa),
            );
            println!("{at}: M_r {m:.2e}, T_r(K) {k:.2e}, p_max {p:.2e}");
            assert!(m < 5e-3, "{at}: M_r {m}");
            assert!(k < 0.02, "{at}: T_r(K) {k}");
            assert!(p < 0.04, "{at}: p_max {p}");
        }
    }
}

#[test]
fn the_sketch_uses_the_shaft_and_disk_sizes_of_the_default_rig() {
    // Default rig: Ø9 mm shaft with Ø25 mm journal sleeves; D1 Ø100 mm, 1.05 kg (9 mm bore,
    // 17.3 mm wide).
    let mut board = Board::new();
    board.set_live(session().solve_point(10.0, 3000.0).unwrap());
    let r = board.rotor_sketch().unwrap();
    assert_eq!(r.shaft_diameter_mm, 9.0);
    let d1 = &r.disks[0];
    assert!((d1.diameter_mm - 100.0).abs() < 1.0, "{}", d1.diameter_mm);
    assert!(d1.width_mm > 15.0 && d1.width_mm < 20.0, "{}", d1.width_mm);
    assert_eq!(r.supports.len(), 4);
    assert_eq!(r.journals.len(), 4);
}

#[test]
fn the_campbell_chart_marks_the_live_speed() {
    use crate::plot::{CampbellBranch, CampbellData, ModeShapeData, ParticipationData, Whirl};
    let mut board = Board::new();
    board.set_live(session().solve_point(10.0, 4200.0).unwrap());
    assert!(board.chart("campbell").is_none(), "no dynamics result yet");
    let campbell = CampbellData {
        title: "Campbell".into(),
        branches: vec![CampbellBranch {
            label: "FW".into(),
            whirl: Whirl::Forward,
            speed_rpm: vec![1000.0, 8000.0],
            freq_hz: vec![50.0, 51.0],
            unstable: vec![],
        }],
        excitation_orders: vec![1.0],
        criticals: vec![],
        current_speed_rpm: None,
    };
    let modes = ModeShapeData {
        title: String::new(),
        z_mm: vec![],
        supports: vec![],
        disks: vec![],
        branches: vec![],
    };
    let part = ParticipationData {
        title: String::new(),
        branches: vec![],
        measures: vec![],
        log_y: true,
    };
    board.dynamics = Some((campbell, modes, part));
    let Some(ChartData::Campbell(c)) = board.chart("campbell") else {
        panic!("campbell chart");
    };
    assert_eq!(c.current_speed_rpm, Some(4200.0));
    // The stored sweep is untouched: the marker follows the live state only.
    assert_eq!(board.dynamics.as_ref().unwrap().0.current_speed_rpm, None);
    board.set_live(session().solve_point(10.0, 2500.0).unwrap());
    let Some(ChartData::Campbell(c)) = board.chart("campbell") else {
        panic!("campbell chart");
    };
    assert_eq!(c.current_speed_rpm, Some(2500.0));
}
