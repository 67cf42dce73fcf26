#![cfg(not(target_arch = "wasm32"))]
//! Validation of the rotordynamics module (issue 7): closed forms for a rigid rotor on
//! springs, whirl classification, critical speeds on the 1X line, branch tracking through a
//! crossing, the reduced model against the full one, participation and unbalance response.
//! Tolerances are justified in docs/validation.md, "Rotordynamics".

mod common;

use nalgebra::Matrix2;
use rotorlab::database::{BearingRecord, Database, DatabaseMeta, StateRecord};
use rotorlab::dynamics::{
    campbell, participation, rpm_to_rad_s, track_loads, unbalance_response, BranchOptions,
    CampbellOptions, CoefficientSource, DynamicModel, DynamicsError, FixedSource,
    JournalCoefficients, TableSource, TrackOptions, Unbalance,
};
use rotorlab::equilibrium::{PointOptions, Rig};
use rotorlab::rotor::{Assembly, RotorModel, SupportCoefficients, Whirl};

/// A short, nearly rigid shaft (E × 10⁴) with a central disk on two linear supports at its
/// ends (±a from the centre).
fn rigid_rotor(kx: f64, ky: f64, c: f64, disk_od: f64) -> RotorModel {
    let toml = format!(
        r#"
name = "rigid rotor"
gravity = false
[materials.stiff]
E = 2.11e15
nu = 0.3
rho = 7810
[[shaft.stations]]
z = 0.0
od = 0.05
material = "stiff"
n = 4
[[shaft.stations]]
z = 0.1
od = 0.05
material = "stiff"
n = 4
[[shaft.stations]]
z = 0.2
[[disks]]
name = "D"
z = 0.1
mass = 5.0
od = {disk_od}
[[supports]]
name = "S1"
z = 0.0
type = "linear"
kxx = {kx}
kyy = {ky}
cxx = {c}
cyy = {c}
[[supports]]
name = "S2"
z = 0.2
type = "linear"
kxx = {kx}
kyy = {ky}
cxx = {c}
cyy = {c}
[end_load]
z = 0.2
direction_deg = 90.0
magnitude = 0.0
"#
    );
    RotorModel::from_toml_str(&toml).expect("valid model")
}

/// Mass, diametral and polar inertia of the rigid rotor (shaft cylinder + thin disk).
fn rigid_inertia(disk_od: f64) -> (f64, f64, f64) {
    let (r, l, rho) = (0.025, 0.2, 7810.0);
    let ms = rho * std::f64::consts::PI * r * r * l;
    let md = 5.0;
    let m = ms + md;
    let id = ms * (3.0 * r * r + l * l) / 12.0 + md * disk_od * disk_od / 16.0;
    let ip = ms * r * r / 2.0 + md * disk_od * disk_od / 8.0;
    (m, id, ip)
}

fn no_journals() -> FixedSource {
    FixedSource {
        supports: Vec::new(),
    }
}

#[test]
fn rigid_rotor_matches_the_closed_form_with_gyroscopics() {
    let (k, a, od) = (1e6, 0.1, 0.3);
    let model = rigid_rotor(k, k, 0.0, od);
    let asm = Assembly::new(&model).unwrap();
    let (m, id, ip) = rigid_inertia(od);
    let full = DynamicModel::full(&asm);
    let cb = DynamicModel::craig_bampton(&asm, 6, &[]).unwrap();
    for rpm in [0.0, 3000.0, 12000.0] {
        let w = rpm_to_rad_s(rpm);
        // Cylindrical pair (gyroscopically uncoupled): ω² = 2k/m. Conical: I_d ω² ∓ I_p Ω ω
        // − 2 k a² = 0, FW with the + root of +I_pΩ, BW of −I_pΩ.
        let cyl = (2.0 * k / m).sqrt();
        let disc = ((ip * w).powi(2) + 8.0 * k * a * a * id).sqrt();
        let fw = (ip * w + disc) / (2.0 * id);
        let bw = (-ip * w + disc) / (2.0 * id);
        for model in [&full, &cb] {
            let modes = model.modes(w, &[], 4).unwrap();
            assert_eq!(modes.len(), 4);
            let tau = std::f64::consts::TAU;
            let mut got: Vec<(f64, Whirl)> = modes
                .iter()
                .map(|m| (m.frequency_hz * tau, m.whirl))
                .collect();
            got.sort_by(|a, b| a.0.total_cmp(&b.0));
            let mut want = [
                (cyl, None),
                (cyl, None),
                (fw, Some(Whirl::Forward)),
                (bw, Some(Whirl::Backward)),
            ];
            want.sort_by(|a, b| a.0.total_cmp(&b.0));
            for ((g, gw), (e, ew)) in got.iter().zip(&want) {
                assert!(
                    ((g - e) / e).abs() < 1e-5,
                    "{rpm} rpm: ω = {g} rad/s, closed form {e}"
                );
                if rpm > 0.0 {
                    if let Some(ew) = ew {
                        assert_eq!(gw, ew, "{rpm} rpm, ω = {g}");
                    }
                }
            }
        }
    }
}

#[test]
fn whirl_classification_on_known_cases() {
    // Isotropic, spinning: the conical pair is circular, FW above BW, forward fraction 1/0.
    let model = rigid_rotor(1e6, 1e6, 0.0, 0.3);
    let asm = Assembly::new(&model).unwrap();
    let full = DynamicModel::full(&asm);
    // (The cylindrical pair is degenerate — √(2k/m) twice, gyroscopically uncoupled — so any
    // combination of its FW and BW circles is an eigenvector: only the conical pair has a
    // defined whirl.)
    let (m, _, _) = rigid_inertia(0.3);
    let f_cyl = (2.0e6 / m).sqrt() / std::f64::consts::TAU;
    let modes: Vec<_> = full
        .modes(rpm_to_rad_s(6000.0), &[], 4)
        .unwrap()
        .into_iter()
        .filter(|m| (m.frequency_hz - f_cyl).abs() > 0.01 * f_cyl)
        .collect();
    assert_eq!(modes.len(), 2);
    let fw: Vec<_> = modes.iter().filter(|m| m.whirl == Whirl::Forward).collect();
    let bw: Vec<_> = modes
        .iter()
        .filter(|m| m.whirl == Whirl::Backward)
        .collect();
    assert!(!fw.is_empty() && !bw.is_empty());
    let f_fw = fw.iter().map(|m| m.frequency_hz).fold(0.0, f64::max);
    let f_bw = bw
        .iter()
        .map(|m| m.frequency_hz)
        .fold(f64::INFINITY, f64::min);
    assert!(f_fw > f_bw);
    for m in &fw {
        assert!(m.forward_fraction > 1.0 - 1e-6, "{}", m.forward_fraction);
    }
    for m in &bw {
        assert!(m.forward_fraction < 1e-6, "{}", m.forward_fraction);
    }
    // Anisotropic and not spinning: every mode is planar (x or y only) — mixed, fraction ½.
    let model = rigid_rotor(1e6, 2e6, 0.0, 0.3);
    let asm = Assembly::new(&model).unwrap();
    let full = DynamicModel::full(&asm);
    for m in full.modes(0.0, &[], 4).unwrap() {
        assert_eq!(m.whirl, Whirl::Mixed);
        assert!((m.forward_fraction - 0.5).abs() < 1e-9);
    }
    // Anisotropic and spinning fast: the conical pair becomes elliptical FW and BW.
    let modes = full.modes(rpm_to_rad_s(20000.0), &[], 4).unwrap();
    let n_fw = modes.iter().filter(|m| m.whirl == Whirl::Forward).count();
    let n_bw = modes.iter().filter(|m| m.whirl == Whirl::Backward).count();
    assert!(
        n_fw >= 1 && n_bw >= 1,
        "{:?}",
        modes.iter().map(|m| m.whirl).collect::<Vec<_>>()
    );
}

#[test]
fn a_crossing_pair_is_tracked_without_swapping() {
    // Anisotropic supports: two planar cylindrical modes (x at √(2kx/m), y at √(2ky/m),
    // exactly speed-independent) and the conical FW, which rises from below both to above
    // both (I_p/I_d = 2 here). Translation and tilt are uncoupled by symmetry, so the branches
    // cross exactly; ordering by frequency would swap them at each crossing.
    let (kx, ky, od) = (1e6, 1.5e6, 0.6);
    let model = rigid_rotor(kx, ky, 0.0, od);
    let asm = Assembly::new(&model).unwrap();
    let (m, _, _) = rigid_inertia(od);
    let tau = std::f64::consts::TAU;
    let fx = (2.0 * kx / m).sqrt() / tau;
    let fy = (2.0 * ky / m).sqrt() / tau;
    let speeds: Vec<f64> = (0..80).map(|i| 100.0 + 50.0 * i as f64).collect();
    for model in [
        DynamicModel::full(&asm),
        DynamicModel::craig_bampton(&asm, 6, &[]).unwrap(),
    ] {
        let opts = CampbellOptions {
            branches: BranchOptions {
                n_branches: 4,
                extra_candidates: 2,
                ..BranchOptions::default()
            },
            ..CampbellOptions::default()
        };
        let c = campbell(&model, &mut no_journals(), &speeds, &opts).unwrap();
        assert_eq!(c.branches.len(), 4);
        for b in &c.branches {
            assert_eq!(b.points.len(), speeds.len(), "branch {} ended", b.rank);
        }
        // The cylindrical branches: at fx and fy all along (to 1e-4: the shaft is not perfectly
        // rigid, its even bending shape feels the gyroscopic moments at the 1e-6 level).
        for f in [fx, fy] {
            let br = c
                .branches
                .iter()
                .find(|b| (b.points[0].mode.frequency_hz - f).abs() < 1e-6 * f)
                .expect("cylindrical branch");
            for p in &br.points {
                assert!(
                    (p.mode.frequency_hz - f).abs() < 1e-4 * f,
                    "cylindrical branch left {f} Hz: {} Hz at {} rpm",
                    p.mode.frequency_hz,
                    p.speed_rpm
                );
            }
        }
        // The conical FW: starts below fx, ends above fy, strictly increasing.
        let fw = c
            .branches
            .iter()
            .find(|b| b.points.last().unwrap().mode.frequency_hz > fy)
            .expect("a branch ends above fy");
        assert!(fw.points[0].mode.frequency_hz < fx);
        for w in fw.points.windows(2) {
            assert!(w[1].mode.frequency_hz > w[0].mode.frequency_hz);
        }
        assert!(fw.min_adjacent_cmac > 0.99, "{}", fw.min_adjacent_cmac);
        // The FW branch stays (nearly) orthogonal to the cylindrical ones at every speed: a
        // swap would give cMAC ≈ 1; at the crossings the near-degenerate pair mixes at the
        // 1e-4–1e-3 level (the shaft's small even-mode gyroscopic coupling over a vanishing
        // frequency gap), hence 1e-2.
        for br in c.branches.iter().filter(|b| b.rank != fw.rank) {
            let cyl = (br.points[0].mode.frequency_hz - fx).abs() < 1e-4 * fx
                || (br.points[0].mode.frequency_hz - fy).abs() < 1e-4 * fy;
            if cyl {
                for (p, q) in fw.points.iter().zip(&br.points) {
                    let cm =
                        rotorlab::dynamics::cmac_mass(model.mass(), &p.mode.shape, &q.mode.shape);
                    assert!(cm < 1e-2, "cMAC {cm} at {} rpm", p.speed_rpm);
                }
            }
        }
    }
}

/// The default rig with every journal an isotropic spring of `k` (N/m) and damper `c`.
fn default_rig_springs(k: f64, c: f64) -> (Assembly, FixedSource) {
    let asm = Assembly::new(&RotorModel::default_rig()).unwrap();
    let src = FixedSource::isotropic(&asm, k, c);
    (asm, src)
}

fn sweep(a: f64, b: f64, n: usize) -> Vec<f64> {
    rotorlab::dynamics::linspace(a, b, n).unwrap()
}

/// The page's Craig–Bampton model of `asm`.
fn session_model(asm: &Assembly) -> DynamicModel {
    DynamicModel::craig_bampton(asm, rotorlab::view::SESSION_CB_MODES, &[]).unwrap()
}

/// The default rig on isotropic 3e5 N/m, 300 N s/m springs: its assembly, model, the
/// springs and the Campbell diagram over 1000–8000 rpm on 141 speeds.
fn springs_campbell() -> (
    Assembly,
    DynamicModel,
    FixedSource,
    rotorlab::dynamics::Campbell,
) {
    let (asm, mut src) = default_rig_springs(3e5, 300.0);
    let model = session_model(&asm);
    let c = campbell(
        &model,
        &mut src,
        &sweep(1000.0, 8000.0, 141),
        &CampbellOptions::default(),
    )
    .unwrap();
    (asm, model, src, c)
}

/// Checks every reported critical speed by a fresh solve: the mode most similar to the
/// reported one has f = Ω/60 to 1e-6.
fn check_criticals(
    model: &DynamicModel,
    src: &mut dyn CoefficientSource,
    c: &rotorlab::dynamics::Campbell,
) -> usize {
    let mut n = 0;
    for cr in c.all_criticals() {
        let co = src.at(cr.speed_rpm).unwrap();
        let modes = model
            .modes(rpm_to_rad_s(cr.speed_rpm), &co.supports, 12)
            .unwrap();
        let best = modes
            .iter()
            .max_by(|a, b| {
                rotorlab::dynamics::cmac_mass(model.mass(), &cr.mode.shape, &a.shape).total_cmp(
                    &rotorlab::dynamics::cmac_mass(model.mass(), &cr.mode.shape, &b.shape),
                )
            })
            .unwrap();
        let f1x = cr.speed_rpm / 60.0;
        let rel = (best.frequency_hz - f1x).abs() / f1x;
        assert!(
            rel < 1e-6,
            "{} at {} rpm: f = {} Hz, 1X = {f1x} Hz",
            cr.label,
            cr.speed_rpm,
            best.frequency_hz
        );
        n += 1;
    }
    n
}

#[test]
fn critical_speeds_lie_on_the_1x_line() {
    let (asm, model, mut src, c) = springs_campbell();
    let n = check_criticals(&model, &mut src, &c);
    assert!(n >= 4, "only {n} critical speeds");
    // The labels: FW and BW exist, the rest H1, H2, … in speed order.
    let fw = c.branch("FW").expect("FW");
    let bw = c.branch("BW").expect("BW");
    assert!(fw.criticals[0].mode.forward_fraction >= 0.5);
    assert!(bw.criticals[0].mode.forward_fraction < 0.5);
    let h: Vec<f64> = (1..)
        .map_while(|i| c.branch(&format!("H{i}")))
        .map(|b| b.criticals[0].speed_rpm)
        .collect();
    assert!(h.windows(2).all(|w| w[0] < w[1]));

    // Speed-dependent coefficients (K rises 40 % over the range): Brent needs several fresh
    // solves per crossing; still on the 1X line.
    let nodes: Vec<usize> = asm.journals.iter().map(|j| j.node).collect();
    let mut varying = move |rpm: f64| -> Result<JournalCoefficients, DynamicsError> {
        let k = 3e5 * (1.0 + rpm / 20000.0);
        Ok(JournalCoefficients {
            speed_rpm: rpm,
            supports: nodes
                .iter()
                .map(|&n| SupportCoefficients {
                    node: n,
                    k: Matrix2::new(k, 0.2 * k, -0.2 * k, 1.3 * k),
                    c: Matrix2::new(300.0, 0.0, 0.0, 350.0),
                })
                .collect(),
            clamped: false,
            unconverged: false,
        })
    };
    let c = campbell(
        &model,
        &mut varying,
        &sweep(1000.0, 8000.0, 71),
        &CampbellOptions::default(),
    )
    .unwrap();
    let n = check_criticals(&model, &mut varying, &c);
    assert!(n >= 2, "only {n} critical speeds");
    for cr in c.all_criticals() {
        assert!(cr.evaluations >= 3, "{}", cr.evaluations);
    }
}

#[test]
fn neighbouring_fw_and_bw_branches_stay_distinct() {
    // Isotropic 3e5 N/m: the first FW and BW branches run within ~0.2 % of each other.
    let (_, model, _, c) = springs_campbell();
    let fw = c.branch("FW").unwrap();
    let bw = c.branch("BW").unwrap();
    let gap =
        (fw.criticals[0].speed_rpm - bw.criticals[0].speed_rpm).abs() / fw.criticals[0].speed_rpm;
    assert!(gap < 0.01, "FW/BW gap {gap}");
    assert!(fw.min_adjacent_cmac > 0.99 && bw.min_adjacent_cmac > 0.99);
    for (p, q) in fw.points.iter().zip(&bw.points) {
        let cm = rotorlab::dynamics::cmac_mass(model.mass(), &p.mode.shape, &q.mode.shape);
        assert!(cm < 0.1, "FW/BW cMAC {cm} at {} rpm", p.speed_rpm);
    }
}

/// Solves the default rig at a few (load, speed) cells and stores them in a database.
fn physical_database(rig: &Rig, loads: &[f64], speeds: &[f64]) -> Database {
    let names = rig
        .assembly
        .journals
        .iter()
        .map(|j| j.name.clone())
        .collect();
    let mut db =
        Database::new(DatabaseMeta::new(0, names), loads.to_vec(), speeds.to_vec()).unwrap();
    let mut films = rig.films(speeds[0]).unwrap();
    for (i, &f) in loads.iter().enumerate() {
        let mut warm = None;
        for (j, &s) in speeds.iter().enumerate() {
            let st = rig
                .solve(&mut films, f, s, warm.as_ref(), &PointOptions::default())
                .unwrap();
            let bearings = st
                .bearings
                .iter()
                .map(|b| {
                    let mut v = [0.0; 16];
                    v[..4].copy_from_slice(&[b.k[0][0], b.k[0][1], b.k[1][0], b.k[1][1]]);
                    v[4..8].copy_from_slice(&[b.c[0][0], b.c[0][1], b.c[1][0], b.c[1][1]]);
                    v[8] = b.eccentricity;
                    BearingRecord::from_values(v, true)
                })
                .collect();
            db.set_state(
                i,
                j,
                StateRecord {
                    converged: true,
                    iterations: st.iterations as u32,
                    residual: st.residual_rel,
                    bearings,
                },
            )
            .unwrap();
            warm = Some(st);
        }
    }
    db
}

#[test]
fn reduced_model_tracks_the_full_one_within_0_01_percent() {
    let rig = Rig::default_rig().unwrap();
    let db = physical_database(&rig, &[0.0, 30.0], &[1000.0, 4500.0, 8000.0]);
    let table = db.lookup_table().unwrap();
    let asm = &rig.assembly;
    let full = DynamicModel::full(asm);
    let cb = session_model(asm);
    let speeds = sweep(1000.0, 8000.0, 15);
    let opts = CampbellOptions::default();
    for load in [0.0, 30.0] {
        let mut s1 = TableSource::new(&table, asm, load, false).unwrap();
        let mut s2 = TableSource::new(&table, asm, load, false).unwrap();
        let a = campbell(&full, &mut s1, &speeds, &opts).unwrap();
        let b = campbell(&cb, &mut s2, &speeds, &opts).unwrap();
        assert_eq!(a.branches.len(), b.branches.len());
        for (ba, bb) in a.branches.iter().zip(&b.branches) {
            assert_eq!(ba.points.len(), bb.points.len());
            for (p, q) in ba.points.iter().zip(&bb.points) {
                let rel = (p.mode.frequency_hz - q.mode.frequency_hz).abs() / p.mode.frequency_hz;
                assert!(
                    rel < 1e-4,
                    "F = {load}: {} Hz vs {} Hz",
                    p.mode.frequency_hz,
                    q.mode.frequency_hz
                );
                assert!(
                    (p.mode.damping_ratio - q.mode.damping_ratio).abs()
                        < 1e-3 * p.mode.damping_ratio.abs().max(1e-2)
                );
            }
        }
    }
    // The same with springs where branches cross 1X: the critical speeds agree too.
    let (asm2, mut src) = default_rig_springs(3e5, 300.0);
    let full = DynamicModel::full(&asm2);
    let cb = session_model(&asm2);
    let speeds = sweep(3500.0, 8000.0, 10);
    let a = campbell(&full, &mut src, &speeds, &opts).unwrap();
    let b = campbell(&cb, &mut src, &speeds, &opts).unwrap();
    let (ca, cbb) = (a.all_criticals(), b.all_criticals());
    assert_eq!(ca.len(), cbb.len());
    assert!(!ca.is_empty());
    for (x, y) in ca.iter().zip(&cbb) {
        assert!((x.speed_rpm - y.speed_rpm).abs() / x.speed_rpm < 1e-4);
        assert_eq!(x.label, y.label);
    }
}

#[test]
fn table_source_clamps_and_flags_or_refuses() {
    let rig = Rig::default_rig().unwrap();
    let db = physical_database(&rig, &[0.0, 10.0], &[2000.0, 3000.0]);
    let table = db.lookup_table().unwrap();
    let asm = &rig.assembly;
    let mut strict = TableSource::new(&table, asm, 5.0, false).unwrap();
    assert!(matches!(strict.at(1500.0), Err(DynamicsError::Database(_))));
    let mut clamped = TableSource::new(&table, asm, 50.0, true).unwrap();
    let co = clamped.at(1500.0).unwrap();
    assert!(co.clamped);
    let exact = TableSource::new(&table, asm, 10.0, false)
        .unwrap()
        .at(2000.0)
        .unwrap();
    assert_eq!(co.supports, exact.supports);
    // The full non-symmetric matrices pass through unchanged.
    let rec = table.lookup(10.0, 2000.0).unwrap();
    for (s, b) in exact.supports.iter().zip(&rec.bearings) {
        assert_eq!(s.k, b.k_matrix());
        assert_eq!(s.c, b.c_matrix());
        assert!(s.k[(0, 1)] != s.k[(1, 0)]);
    }
}

#[test]
fn rigid_rotor_participation_and_unbalance_closed_forms() {
    let (k, c, od) = (1e6, 200.0, 0.3);
    let model = rigid_rotor(k, k, c, od);
    let asm = Assembly::new(&model).unwrap();
    let (m, _, _) = rigid_inertia(od);
    let full = DynamicModel::full(&asm);
    // Participation: on a rigid shaft every mode's stiffness sits in the supports (P_K = 1
    // up to the shaft's compliance and the damping in |λ|²); supports as "journal" inputs.
    let supports: Vec<SupportCoefficients> = asm
        .linear_supports
        .iter()
        .map(|s| SupportCoefficients::isotropic(s.node, k, c))
        .collect();
    let undamped = DynamicModel::full(&Assembly::new(&rigid_rotor(0.0, 0.0, 0.0, od)).unwrap());
    let modes = undamped.modes(rpm_to_rad_s(3000.0), &supports, 4).unwrap();
    for md in &modes {
        let p = participation(&undamped, &md.shape, &supports).unwrap();
        assert!((p.stiffness - 1.0).abs() < 1e-4, "P_K = {}", p.stiffness);
        assert!(p.displacement > 0.0 && p.displacement < 1.0);
    }
    // Unbalance at the disk: the cylindrical mode alone responds (tilt is not excited), so
    // |X| = U Ω² / |2k − m Ω² + iΩ 2c| and |Y| = |X|, Y = −i X (forward circular orbit).
    let disk = model.disks[0].node;
    let u = 1e-4;
    let speeds = sweep(1000.0, 9000.0, 9);
    let r = unbalance_response(
        &full,
        &mut no_journals(),
        &speeds,
        &[Unbalance {
            node: disk,
            mass_radius_kg_m: u,
            phase_deg: 30.0,
        }],
        &[disk],
    )
    .unwrap();
    for (i, &s) in speeds.iter().enumerate() {
        let w = rpm_to_rad_s(s);
        let den = rotorlab::rotor::Complex64::new(2.0 * k - m * w * w, 2.0 * c * w);
        let x = rotorlab::rotor::Complex64::from_polar(u * w * w, 30f64.to_radians()) / den;
        let n = &r.nodes[0];
        assert!(
            (n.x_amp_m[i] - x.norm()).abs() < 1e-5 * x.norm(),
            "{} vs {}",
            n.x_amp_m[i],
            x.norm()
        );
        assert!((n.y_amp_m[i] - x.norm()).abs() < 1e-5 * x.norm());
        let dphi = (n.x_phase_deg[i] - x.arg().to_degrees() + 540.0) % 360.0 - 180.0;
        assert!(
            dphi.abs() < 1e-3,
            "phase {} vs {}",
            n.x_phase_deg[i],
            x.arg().to_degrees()
        );
        assert!(n.backward_m[i] < 1e-6 * n.forward_m[i]);
    }
}

#[test]
fn load_tracking_follows_each_branch_by_cmac() {
    // A synthetic database: isotropic-ish journal springs whose stiffness grows with load at
    // J4 only (the paper's loaded-end strengthening), mild speed dependence.
    let asm = Assembly::new(&RotorModel::default_rig()).unwrap();
    let names: Vec<String> = asm.journals.iter().map(|j| j.name.clone()).collect();
    let loads: Vec<f64> = (0..4).map(|i| 10.0 * i as f64).collect();
    let speeds = sweep(1000.0, 8000.0, 8);
    let db = common::spring_database(names, &loads, &speeds);
    let table = db.lookup_table().unwrap();
    let model = session_model(&asm);
    let mut make = |f: f64| -> Result<Box<dyn CoefficientSource + '_>, DynamicsError> {
        Ok(Box::new(TableSource::new(&table, &asm, f, false)?))
    };
    let t = track_loads(
        &model,
        &mut make,
        &loads,
        &sweep(1000.0, 8000.0, 71),
        &TrackOptions::default(),
    )
    .unwrap();
    assert!(t.branches.len() >= 4);
    let fw = t.branches.iter().find(|b| b.label == "FW").unwrap();
    let bw = t.branches.iter().find(|b| b.label == "BW").unwrap();
    for b in [fw, bw] {
        assert!(b.points.iter().all(Option::is_some), "{} lost", b.label);
        assert!(
            b.min_adjacent_cmac > 0.95,
            "{}: {}",
            b.label,
            b.min_adjacent_cmac
        );
        // Each tracked state is the one at its load: f = Ω/60 there.
        for p in b.points.iter().flatten() {
            assert!((p.mode.frequency_hz - p.speed_rpm / 60.0).abs() < 1e-6 * p.mode.frequency_hz);
        }
    }
    assert!(t.max_inter_branch_cmac < 0.95);
    // Stiffening J4 raises the critical speeds of the four synchronous branches of the paper.
    // Rayleigh's monotonicity (a stiffer support never lowers a natural frequency) holds for
    // undamped, non-gyroscopic systems only: with the springs' 300 N s/m damping and the
    // gyroscopic coupling a weakly coupled high branch may move slightly down — on the default
    // rig H5 by −0.049 % (−0.031 % with the skew part of the springs removed) — so the others
    // are only bounded.
    for b in &t.branches {
        if let Some(ch) = b.change_percent {
            if ["FW", "BW", "H1", "H2"].contains(&b.label.as_str()) {
                assert!(ch > 0.0, "{}: {ch} %", b.label);
            } else {
                assert!(ch > -0.1, "{}: {ch} %", b.label);
            }
        }
    }
}

#[test]
fn live_source_agrees_with_the_database_at_a_grid_node() {
    let rig = Rig::default_rig().unwrap();
    let db = physical_database(&rig, &[0.0, 10.0], &[2000.0, 3000.0]);
    let table = db.lookup_table().unwrap();
    let mut live =
        rotorlab::dynamics::LiveSource::new(&rig, 10.0, PointOptions::default()).unwrap();
    // Solved along speed (warm-started from 2500 rpm for 3000 rpm).
    live.at(2500.0).unwrap();
    let a = live.at(3000.0).unwrap();
    assert_eq!(live.states().len(), 2);
    let b = TableSource::new(&table, &rig.assembly, 10.0, false)
        .unwrap()
        .at(3000.0)
        .unwrap();
    // Both are converged equilibria (eq. 14, r_rel < 1e-5) from different starts: their
    // coefficients agree to the Newton tolerance, far inside 1e-3.
    for (x, y) in a.supports.iter().zip(&b.supports) {
        assert_eq!(x.node, y.node);
        let scale = y.k.abs().max();
        assert!((x.k - y.k).abs().max() < 1e-3 * scale, "{} vs {}", x.k, y.k);
        let scale = y.c.abs().max();
        assert!((x.c - y.c).abs().max() < 1e-3 * scale);
    }
}
