//! Rig designer's check: how close a rig file comes to the paper's behaviour, with
//! rotorlab's own solvers (coupled equilibrium, real film K and C, full modal analysis).
//!
//! Run: `cargo run --release --example rig_check -- FILE.toml [--step RPM] [--no-grid]
//! [--no-campbell]`
//! (FILE `-` or absent: the default rig). docs/rig.md ("Checking a rig") explains the output.
//!
//! It prints five criteria, in the order of priority used to choose a rig:
//!
//! 1. **Synchronous critical speeds** in 1000–8000 rpm at F = 0 and F = 25 N: at each speed
//!    of a coarse scan (`--step`, default 250 rpm) the coupled equilibrium is solved (warm
//!    started from the previous speed), the journals' 8 coefficients (eq. 16) are assembled
//!    (eq. 17) and all modes of eq. 15 are computed (`ModalMethod::Full`). A critical speed is
//!    where a mode's damped frequency crosses the 1X line f = Ω/60: the number of oscillatory
//!    modes *above* the line drops by one. Modes that appear or vanish (over-damped film
//!    modes turning oscillatory) do so at f_d = 0, below the line, so they never fake a
//!    crossing. Each bracket is bisected to `BISECT_RPM`, then the crossing is interpolated
//!    linearly in the nearest mode's frequency. Per crossing: whirl (FW/BW from the orbit
//!    sense), damping ratio ζ and the bearing participation P_b = Re φᴴK_oil φ / Re φᴴK φ
//!    (share of the mode's potential energy in the films, symmetric part; the paper's
//!    "generalised bearing-stiffness participation", a diagnostic only). The paper: an FW/BW
//!    pair near 2884/2895 rpm that barely moves with load, then H1, H2 that move more.
//! 2. **Convergence** on F ∈ {0, 5, …, 30} N × Ω ∈ {1000, 2000, …, 8000} rpm (continuation
//!    in load from a cold F = 0 per speed, as the database builder does) plus cold solves
//!    at the four corners; Newton iterations, smallest h_min/C. `--no-grid` skips it.
//! 3. **Symmetry at F = 0** (3000 rpm): J1 vs J4 and J2 vs J3 in ε, M_r, film load and
//!    T_r(K) = K_xx + K_yy; the paper: nearly coincident (the check: 1 %).
//! 4. **M_r trend** at 3000 rpm over F = 0 → 25 N: the paper has J4 +266…+402 %, J1 and J3
//!    down, J2 about constant.
//! 5. **T_r(K) growth** at 3000 rpm (and 2884 rpm, the paper's Fig. 12 speed) over
//!    0 → 25 and 0 → 30 N: the paper has T_r(K4) ×47, T_r(K3) −64 %, T_r(K1) −16 %,
//!    T_r(K2) +16 %.

use std::time::Instant;

use nalgebra::{DMatrix, Matrix2};
use rotorlab::equilibrium::{EquilibriumState, HydrodynamicFilms, PointOptions, Rig};
use rotorlab::rotor::{
    self, modal_analysis, Complex64, Dof, ModalMethod, Mode, RotorModel, SupportCoefficients, Whirl,
};

/// Speed range of the paper's database (rpm).
const SPEED_MIN: f64 = 1000.0;
const SPEED_MAX: f64 = 8000.0;
/// Width (rpm) to which a crossing bracket is bisected before the linear interpolation.
const BISECT_RPM: f64 = 2.0;
/// Loads (N) of the Campbell check.
const CAMPBELL_LOADS: [f64; 2] = [0.0, 25.0];
/// Crossings of modes damped more than this do not count as critical speeds for criterion 1:
/// the amplification factor 1/(2ζ) is then below 1.7, there is no resonance to pass.
const ZETA_CRITICAL_MAX: f64 = 0.3;
/// A bracket's count change is a crossing only if the mode nearest the line is within this
/// (Hz) of it at both ends; otherwise a mode appeared or vanished there (reported, skipped).
const NEAR_LINE_HZ: f64 = 0.5;
/// Modes up to this damped frequency (Hz, twice the top speed's 1X) enter the stability
/// summary; the mesh's highest modes carry no damping at all (ζ = 0 without structural
/// damping) and say nothing about the films.
const STABILITY_MAX_HZ: f64 = 2.0 * SPEED_MAX / 60.0;

/// A rig with one film-solver set, solving along a path with warm starts.
struct Checker {
    rig: Rig,
    films: HydrodynamicFilms,
    opts: PointOptions,
}

/// One synchronous crossing.
#[derive(Debug, Clone)]
struct Crossing {
    rpm: f64,
    whirl: Whirl,
    forward_fraction: f64,
    zeta: f64,
    p_bearing: f64,
    /// +1: a mode crossed the line downwards with rising speed (the usual case).
    sense: i32,
}

/// The result of one Campbell scan.
struct Campbell {
    crossings: Vec<Crossing>,
    /// Count changes without a mode at the line (rpm).
    spurious: Vec<f64>,
    /// Least damping ratio of the oscillatory modes below `STABILITY_MAX_HZ` over the scan,
    /// and its speed and frequency.
    zeta_min: (f64, f64, f64),
    /// Lowest scanned speed with a mode of negative damping (rpm).
    unstable_from: Option<f64>,
}

/// Modal data at one speed.
struct SpeedPoint {
    rpm: f64,
    state: EquilibriumState,
    modes: Vec<Mode>,
    k_oil: DMatrix<f64>,
    k_total: DMatrix<f64>,
}

impl Checker {
    fn solve(
        &mut self,
        load: f64,
        rpm: f64,
        warm: Option<&EquilibriumState>,
    ) -> Result<EquilibriumState, String> {
        self.rig
            .solve(&mut self.films, load, rpm, warm, &self.opts)
            .map_err(|e| e.to_string())
    }

    /// The journals' coefficients of a state as modal-analysis supports (eq. 17).
    fn supports(&self, s: &EquilibriumState) -> Vec<SupportCoefficients> {
        s.bearings
            .iter()
            .map(|b| SupportCoefficients {
                node: b.node,
                k: Matrix2::new(b.k[0][0], b.k[0][1], b.k[1][0], b.k[1][1]),
                c: Matrix2::new(b.c[0][0], b.c[0][1], b.c[1][0], b.c[1][1]),
            })
            .collect()
    }

    fn point(
        &mut self,
        load: f64,
        rpm: f64,
        warm: Option<&EquilibriumState>,
    ) -> Result<SpeedPoint, String> {
        let state = self.solve(load, rpm, warm)?;
        let sup = self.supports(&state);
        let omega = rpm * std::f64::consts::TAU / 60.0;
        let modal = modal_analysis(&self.rig.assembly, omega, &sup, ModalMethod::Full)
            .map_err(|e| e.to_string())?;
        let n = self.rig.assembly.n_dof();
        let mut k_oil = DMatrix::zeros(n, n);
        for s in &sup {
            let d = [rotor::dof(s.node, Dof::X), rotor::dof(s.node, Dof::Y)];
            for i in 0..2 {
                for j in 0..2 {
                    // Symmetric part: the potential-energy share of a non-symmetric film.
                    k_oil[(d[i], d[j])] += 0.5 * (s.k[(i, j)] + s.k[(j, i)]);
                }
            }
        }
        let k_total = &self.rig.assembly.k_s + &self.rig.assembly.k_b + &k_oil;
        Ok(SpeedPoint {
            rpm,
            state,
            modes: modal.modes,
            k_oil,
            k_total,
        })
    }
}

/// Oscillatory, non-rigid modes.
fn oscillatory(p: &SpeedPoint) -> impl Iterator<Item = &Mode> {
    p.modes
        .iter()
        .filter(|m| !m.rigid_body && m.frequency_hz > 0.0)
}

/// Number of oscillatory modes whose damped frequency lies above the 1X line.
fn above(p: &SpeedPoint) -> i32 {
    let f1x = p.rpm / 60.0;
    oscillatory(p).filter(|m| m.frequency_hz > f1x).count() as i32
}

/// The oscillatory mode nearest the 1X line.
fn nearest(p: &SpeedPoint) -> Option<&Mode> {
    let f1x = p.rpm / 60.0;
    oscillatory(p).min_by(|a, b| {
        (a.frequency_hz - f1x)
            .abs()
            .total_cmp(&(b.frequency_hz - f1x).abs())
    })
}

fn quad(phi: &nalgebra::DVector<Complex64>, k: &DMatrix<f64>) -> f64 {
    let kc = k.map(|v| Complex64::new(v, 0.0));
    (phi.adjoint() * kc * phi)[(0, 0)].re
}

/// Bisects the bracket (a, b) in which the count of modes above the line changes.
fn bisect(
    ck: &mut Checker,
    load: f64,
    a: &SpeedPoint,
    b: &SpeedPoint,
    out: &mut Campbell,
) -> Result<(), String> {
    let (na, nb) = (above(a), above(b));
    if na == nb {
        return Ok(());
    }
    if b.rpm - a.rpm > BISECT_RPM {
        let mid = 0.5 * (a.rpm + b.rpm);
        let m = ck.point(load, mid, Some(&a.state))?;
        bisect(ck, load, a, &m, out)?;
        bisect(ck, load, &m, b, out)?;
        return Ok(());
    }
    // Interpolate g = f − Ω/60 of the mode nearest the line at both ends.
    let (ma, mb) = match (nearest(a), nearest(b)) {
        (Some(x), Some(y)) => (x, y),
        _ => return Err("no oscillatory mode near the 1X line".into()),
    };
    let ga = ma.frequency_hz - a.rpm / 60.0;
    let gb = mb.frequency_hz - b.rpm / 60.0;
    if ga.abs() > NEAR_LINE_HZ || gb.abs() > NEAR_LINE_HZ {
        out.spurious.push(0.5 * (a.rpm + b.rpm));
        return Ok(());
    }
    let t = if (ga - gb).abs() > 0.0 {
        (ga / (ga - gb)).clamp(0.0, 1.0)
    } else {
        0.5
    };
    let p_b = quad(&ma.shape, &a.k_oil) / quad(&ma.shape, &a.k_total);
    for _ in 0..(na - nb).abs() {
        out.crossings.push(Crossing {
            rpm: a.rpm + t * (b.rpm - a.rpm),
            whirl: ma.whirl,
            forward_fraction: ma.forward_fraction,
            zeta: ma.damping_ratio,
            p_bearing: p_b,
            sense: (na - nb).signum(),
        });
    }
    Ok(())
}

fn campbell(ck: &mut Checker, load: f64, step: f64) -> Result<Campbell, String> {
    let mut out = Campbell {
        crossings: Vec::new(),
        spurious: Vec::new(),
        zeta_min: (f64::INFINITY, 0.0, 0.0),
        unstable_from: None,
    };
    let mut prev: Option<SpeedPoint> = None;
    let n = ((SPEED_MAX - SPEED_MIN) / step).ceil() as usize;
    for i in 0..=n {
        let rpm = (SPEED_MIN + i as f64 * step).min(SPEED_MAX);
        let p = ck.point(load, rpm, prev.as_ref().map(|p| &p.state))?;
        for m in oscillatory(&p).filter(|m| m.frequency_hz <= STABILITY_MAX_HZ) {
            if m.damping_ratio < 0.0 && out.unstable_from.is_none() {
                out.unstable_from = Some(rpm);
            }
            if m.damping_ratio < out.zeta_min.0 {
                out.zeta_min = (m.damping_ratio, rpm, m.frequency_hz);
            }
        }
        if let Some(a) = &prev {
            bisect(ck, load, a, &p, &mut out)?;
        }
        prev = Some(p);
    }
    Ok(out)
}

fn whirl_name(w: Whirl) -> &'static str {
    match w {
        Whirl::Forward => "FW",
        Whirl::Backward => "BW",
        Whirl::Mixed => "mixed",
    }
}

fn trace(s: &EquilibriumState, i: usize) -> f64 {
    s.bearings[i].k[0][0] + s.bearings[i].k[1][1]
}

fn load_of(s: &EquilibriumState, i: usize) -> f64 {
    s.bearings[i].force_n[0].hypot(s.bearings[i].force_n[1])
}

fn rel(a: f64, b: f64) -> f64 {
    (a - b).abs() / a.abs().max(b.abs())
}

fn pct(a: f64, b: f64) -> String {
    format!("{:+.1} %", 100.0 * (b / a - 1.0))
}

fn verdict(ok: bool) -> &'static str {
    if ok {
        "PASS"
    } else {
        "FAIL"
    }
}

/// Load sweep 0, 5, …, 30 N at `rpm` with warm starts; None where it failed.
fn load_sweep(ck: &mut Checker, rpm: f64) -> Vec<(f64, Result<EquilibriumState, String>)> {
    let mut warm: Option<EquilibriumState> = None;
    let mut out = Vec::new();
    for step in 0..=6 {
        let f = 5.0 * step as f64;
        let r = ck.solve(f, rpm, warm.as_ref());
        if let Ok(s) = &r {
            warm = Some(s.clone());
        }
        out.push((f, r));
    }
    out
}

fn main() {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let mut file: Option<String> = None;
    let mut step = 250.0;
    let mut grid = true;
    let mut campbell_on = true;
    let mut it = args.iter();
    while let Some(a) = it.next() {
        match a.as_str() {
            "--step" => {
                step = it
                    .next()
                    .and_then(|s| s.parse().ok())
                    .filter(|s: &f64| *s > 0.0)
                    .unwrap_or_else(|| fail("--step needs a positive number (rpm)"))
            }
            "--no-grid" => grid = false,
            "--no-campbell" => campbell_on = false,
            "-h" | "--help" => {
                println!("usage: rig_check [FILE.toml|-] [--step RPM] [--no-grid] [--no-campbell]");
                return;
            }
            _ if file.is_none() => file = Some(a.clone()),
            _ => fail(&format!("unexpected argument {a}")),
        }
    }
    let model = match file.as_deref() {
        None | Some("-") => RotorModel::default_rig(),
        Some(p) => {
            let text = std::fs::read_to_string(p).unwrap_or_else(|e| fail(&format!("{p}: {e}")));
            RotorModel::from_toml_str(&text).unwrap_or_else(|e| fail(&format!("{p}: {e}")))
        }
    };
    let t0 = Instant::now();
    println!(
        "rig: {} ({})",
        model.name,
        file.as_deref().unwrap_or("default")
    );
    println!(
        "  shaft {:.3} m, total mass {:.2} kg, {} nodes",
        model.shaft_length(),
        model.total_mass(),
        model.n_nodes()
    );
    let rig = Rig::new(model, None).unwrap_or_else(|e| fail(&e.to_string()));
    let films = rig.films(3000.0).unwrap_or_else(|e| fail(&e.to_string()));
    let mut ck = Checker {
        rig,
        films,
        opts: PointOptions::default(),
    };
    let names: Vec<String> = ck
        .rig
        .assembly
        .journals
        .iter()
        .map(|j| j.name.clone())
        .collect();
    let nj = names.len();

    // 1. Synchronous critical speeds.
    println!("\n[1] synchronous critical speeds in {SPEED_MIN}-{SPEED_MAX} rpm (real film K, C; scan step {step} rpm)");
    println!("    paper: FW/BW 2884/2895 rpm (load-insensitive), then H1, H2 (more load-sensitive); target: first pair 2500-3500 rpm and one more branch");
    let mut all: Vec<Vec<Crossing>> = Vec::new();
    for &f in CAMPBELL_LOADS.iter().filter(|_| campbell_on) {
        match campbell(&mut ck, f, step) {
            Ok(c) => {
                print!("    F = {f:4.1} N:");
                if c.crossings.is_empty() {
                    print!(" none");
                }
                println!();
                for x in &c.crossings {
                    println!(
                        "      {:7.1} rpm  {:5} (fwd {:.2})  zeta {:.3}  P_b {:.2e}{}{}",
                        x.rpm,
                        whirl_name(x.whirl),
                        x.forward_fraction,
                        x.zeta,
                        x.p_bearing,
                        if x.sense < 0 {
                            "  (crossing upwards)"
                        } else {
                            ""
                        },
                        if x.zeta >= ZETA_CRITICAL_MAX {
                            "  (heavily damped: not counted)"
                        } else {
                            ""
                        }
                    );
                }
                if !c.spurious.is_empty() {
                    println!(
                        "      (count changes without a mode at the line, skipped: {:?} rpm)",
                        c.spurious.iter().map(|r| r.round()).collect::<Vec<_>>()
                    );
                }
                println!(
                    "      least damped mode over the scan: zeta {:.4} at {:.0} rpm ({:.1} Hz){}",
                    c.zeta_min.0,
                    c.zeta_min.1,
                    c.zeta_min.2,
                    if c.zeta_min.0 < 0.0 { "  UNSTABLE" } else { "" }
                );
                if let Some(r) = c.unstable_from {
                    println!("      first scanned speed with a negatively damped mode: {r:.0} rpm");
                }
                all.push(
                    c.crossings
                        .into_iter()
                        .filter(|x| x.zeta < ZETA_CRITICAL_MAX)
                        .collect(),
                );
            }
            Err(e) => {
                println!("    F = {f:4.1} N: failed: {e}");
                all.push(Vec::new());
            }
        }
    }
    match ck.point(0.0, 3000.0, None) {
        Ok(p) => {
            print!("    modes below 250 Hz at 3000 rpm, F = 0 (Hz, zeta, whirl, P_b):");
            for m in oscillatory(&p).filter(|m| m.frequency_hz < 250.0) {
                let p_b = quad(&m.shape, &p.k_oil) / quad(&m.shape, &p.k_total);
                print!(
                    " {:.1} ({:.2} {} {:.1e})",
                    m.frequency_hz,
                    m.damping_ratio,
                    whirl_name(m.whirl),
                    p_b
                );
            }
            println!();
        }
        Err(e) => println!("    modes at 3000 rpm, F = 0: failed: {e}"),
    }
    if all.len() == 2 && !all[0].is_empty() && all[0].len() == all[1].len() {
        print!("    shift 0 -> 25 N per counted crossing:");
        for (a, b) in all[0].iter().zip(&all[1]) {
            print!(" {:+.3} %", 100.0 * (b.rpm / a.rpm - 1.0));
        }
        println!();
    }
    if !campbell_on {
        println!("    => skipped (--no-campbell)");
    }
    let c1 = campbell_on && all.iter().all(|c| c.len() >= 3);
    let first_ok = all.iter().all(|c| {
        c.first()
            .is_some_and(|x| (2500.0..=3500.0).contains(&x.rpm))
    });
    if campbell_on {
        println!(
        "    => {} (>= 3 counted crossings, zeta < {ZETA_CRITICAL_MAX}, at both loads: a pair and one more branch){}",
        verdict(c1),
        if first_ok {
            "; first crossing in 2500-3500 rpm"
        } else {
            "; first crossing outside 2500-3500 rpm"
        }
    );
    }

    // 2. Convergence grid.
    println!("\n[2] convergence, F 0-30 N x 1000-8000 rpm");
    let mut c2 = true;
    for &(f, rpm) in &[(0.0, 1000.0), (30.0, 1000.0), (0.0, 8000.0), (30.0, 8000.0)] {
        match ck.solve(f, rpm, None) {
            Ok(s) => {
                let hmin = s
                    .bearings
                    .iter()
                    .zip(&ck.rig.assembly.journals)
                    .map(|(b, j)| b.film_min_m / j.bearing.clearance)
                    .fold(f64::INFINITY, f64::min);
                println!(
                    "    cold F = {f:4.1} N, {rpm:6.0} rpm: {:2} it, h_min/C {:.3}, eps(J4) {:.3}",
                    s.iterations,
                    hmin,
                    s.bearings[nj - 1].eccentricity
                );
            }
            Err(e) => {
                c2 = false;
                println!("    cold F = {f:4.1} N, {rpm:6.0} rpm: FAILED {e}");
            }
        }
    }
    if grid {
        println!("    continuation in load (Newton iterations per point; X = failed):");
        print!("      rpm \\ F  ");
        for step in 0..=6 {
            print!("{:>4}", 5 * step);
        }
        println!("   h_min/C   eps_max");
        for i in 0..8 {
            let rpm = 1000.0 + 1000.0 * i as f64;
            print!("      {rpm:6.0}    ");
            let mut hmin = f64::INFINITY;
            let mut emax = 0.0f64;
            for (_, r) in load_sweep(&mut ck, rpm) {
                match r {
                    Ok(s) => {
                        print!("{:>4}", s.iterations);
                        for (b, j) in s.bearings.iter().zip(&ck.rig.assembly.journals) {
                            hmin = hmin.min(b.film_min_m / j.bearing.clearance);
                            emax = emax.max(b.eccentricity);
                        }
                    }
                    Err(_) => {
                        c2 = false;
                        print!("{:>4}", "X");
                    }
                }
            }
            println!("   {hmin:.4}    {emax:.3}");
        }
    }
    println!("    => {}", verdict(c2));

    // 3.–5. Load sweep at 3000 rpm.
    let sweep = load_sweep(&mut ck, 3000.0);
    let ok: Vec<(f64, &EquilibriumState)> = sweep
        .iter()
        .filter_map(|(f, r)| r.as_ref().ok().map(|s| (*f, s)))
        .collect();
    let at = |f: f64| ok.iter().find(|(g, _)| *g == f).map(|(_, s)| *s);
    println!("\n    3000 rpm load sweep (eps, M_r, T_r(K) = Kxx+Kyy in N/m, film load W in N):");
    for (f, s) in &ok {
        print!("      F {f:4.1}:");
        for (i, b) in s.bearings.iter().enumerate() {
            print!(
                " {} e {:.3} Mr {:.3} Tr {:.2e} W {:5.1} |",
                b.name,
                b.eccentricity,
                b.m_r,
                trace(s, i),
                load_of(s, i)
            );
        }
        println!();
    }
    for (f, r) in &sweep {
        if let Err(e) = r {
            println!("      F {f:4.1}: failed: {e}");
        }
    }

    println!("\n[3] symmetry at F = 0, 3000 rpm (J1 vs J4, J2 vs J3; paper: nearly coincident; check 1 %)");
    match at(0.0) {
        Some(s) if nj == 4 => {
            let mut worst = 0.0f64;
            for (a, b) in [(0, 3), (1, 2)] {
                let d = [
                    rel(s.bearings[a].eccentricity, s.bearings[b].eccentricity),
                    rel(s.bearings[a].m_r, s.bearings[b].m_r),
                    rel(load_of(s, a), load_of(s, b)),
                    rel(trace(s, a), trace(s, b)),
                ];
                println!(
                    "    {} vs {}: eps {:.2} %, M_r {:.2} %, W {:.2} %, T_r(K) {:.2} %",
                    names[a],
                    names[b],
                    100.0 * d[0],
                    100.0 * d[1],
                    100.0 * d[2],
                    100.0 * d[3]
                );
                worst = d.iter().fold(worst, |m, v| m.max(*v));
            }
            println!(
                "    => {} (largest {:.2} %)",
                verdict(worst <= 0.01),
                100.0 * worst
            );
        }
        _ => println!("    => FAIL (no F = 0 state or not four journals)"),
    }

    println!(
        "\n[4] M_r at 3000 rpm, F 0 -> 25 N (paper: J4 +266...+402 %, J1 and J3 down, J2 ~ const)"
    );
    match (at(0.0), at(25.0)) {
        (Some(s0), Some(s25)) if nj == 4 => {
            for (i, name) in names.iter().enumerate() {
                println!(
                    "    {}: {:.4} -> {:.4} ({})",
                    name,
                    s0.bearings[i].m_r,
                    s25.bearings[i].m_r,
                    pct(s0.bearings[i].m_r, s25.bearings[i].m_r)
                );
            }
            let m = |s: &EquilibriumState, i: usize| s.bearings[i].m_r;
            println!(
                "    ratios at 25 N: J4/J1 {:.2} (paper 4.19-6.02), J4/J3 {:.2} (paper 1.76-2.33)",
                m(s25, 3) / m(s25, 0),
                m(s25, 3) / m(s25, 2)
            );
            let c4 = m(s25, 3) >= 2.0 * m(s0, 3) && m(s25, 0) < m(s0, 0) && m(s25, 2) < m(s0, 2);
            println!(
                "    => {} (J4 at least doubles, J1 and J3 decrease)",
                verdict(c4)
            );
        }
        _ => println!("    => FAIL (missing states)"),
    }

    println!(
        "\n[5] T_r(K) growth (paper at 2884 rpm over 0-25 N: J4 x47, J3 -64 %, J1 -16 %, J2 +16 %)"
    );
    let report5 = |label: &str, s0: &EquilibriumState, s1: &EquilibriumState| {
        print!("    {label}:");
        for (i, name) in names.iter().enumerate() {
            print!(
                " {} x{:.2} ({:.2e} -> {:.2e})",
                name,
                trace(s1, i) / trace(s0, i),
                trace(s0, i),
                trace(s1, i)
            );
        }
        println!();
    };
    if let (Some(s0), Some(s25)) = (at(0.0), at(25.0)) {
        report5("3000 rpm, 0->25 N", s0, s25);
    }
    if let (Some(s0), Some(s30)) = (at(0.0), at(30.0)) {
        report5("3000 rpm, 0->30 N", s0, s30);
    }
    let paper_speed = load_sweep(&mut ck, 2884.0);
    if let (Ok(s0), Ok(s25)) = (&paper_speed[0].1, &paper_speed[5].1) {
        report5("2884 rpm, 0->25 N", s0, s25);
        if nj == 4 {
            println!(
                "    2884 rpm, 25 N: T_r(K4)/T_r(K2) {:.2}, T_r(K4)/T_r(K3) {:.2} (paper 5.56, 17.82; at 0 N {:.3}, paper 0.137)",
                trace(s25, 3) / trace(s25, 1),
                trace(s25, 3) / trace(s25, 2),
                trace(s0, 3) / trace(s0, 1)
            );
        }
    }
    println!("\ntotal {:.1} s", t0.elapsed().as_secs_f64());
}

fn fail(msg: &str) -> ! {
    eprintln!("rig_check: {msg}");
    std::process::exit(2)
}
