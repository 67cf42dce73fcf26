//! Rig designer's check: how close a rig file comes to the paper's behaviour, with
//! rotorlab's own solvers (coupled equilibrium, real film K and C, full modal analysis).
//!
//! Run: `cargo run --release --example rig_check -- FILE.toml [--step RPM] [--no-grid]
//! [--no-campbell]`
//! (FILE `-` or absent: the default rig). docs/rig.md ("Checking a rig") explains the output.
//!
//! It prints five criteria, in the order of priority used to choose a rig:
//!
//! 1. **Synchronous critical speeds** in 1000–8000 rpm at F = 0 and F = 25 N, with the
//!    library's search (`rotorlab::dynamics::campbell` on the full model, coefficients from
//!    live coupled equilibria warm-started along speed): a Campbell sweep on a coarse scan
//!    (`--step`, default 250 rpm) of the lowest `N_BRANCHES` modes of eq. 15 with the
//!    journals' 8 coefficients (eqs. 16–17), branches continued by cMAC (eq. 18), each 1X
//!    crossing f = Ω/60 refined by Brent's method with fresh solves (docs/theory.md). Per
//!    crossing: branch label, whirl (FW/BW from the orbit sense), damping ratio ζ and the
//!    generalised bearing-stiffness participation P_b (share of the mode's generalised
//!    stiffness in the films, symmetric part; a diagnostic only). The paper: an FW/BW pair
//!    near 2884/2895 rpm that barely moves with load, then H1, H2 that move more.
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

use rotorlab::dynamics::{
    campbell, participation, rpm_to_rad_s, BranchOptions, Campbell, CampbellOptions,
    CoefficientSource, DynamicModel, DynamicsError, LiveSource,
};
use rotorlab::equilibrium::{EquilibriumState, HydrodynamicFilms, PointOptions, Rig};
use rotorlab::rotor::{RotorModel, Whirl};

/// Speed range of the paper's database (rpm).
const SPEED_MIN: f64 = 1000.0;
const SPEED_MAX: f64 = 8000.0;
/// Loads (N) of the Campbell check.
const CAMPBELL_LOADS: [f64; 2] = [0.0, 25.0];
/// Branches tracked in the Campbell check (the lowest modes at the first speed).
const N_BRANCHES: usize = 16;
/// Crossings of modes damped more than this do not count as critical speeds for criterion 1:
/// the amplification factor 1/(2ζ) is then below 1.7, there is no resonance to pass.
const ZETA_CRITICAL_MAX: f64 = 0.3;
/// Modes up to this damped frequency (Hz, twice the top speed's 1X) enter the stability
/// summary; the mesh's highest modes carry no damping at all (ζ = 0 without structural
/// damping) and say nothing about the films.
const STABILITY_MAX_HZ: f64 = 2.0 * SPEED_MAX / 60.0;

/// A rig with one film-solver set, solving along a path with warm starts.
struct Checker {
    rig: Rig,
    films: HydrodynamicFilms,
    opts: PointOptions,
    /// The full eigen-model of the rig.
    model: DynamicModel,
}

/// One synchronous crossing.
#[derive(Debug, Clone)]
struct Crossing {
    label: String,
    rpm: f64,
    whirl: Whirl,
    forward_fraction: f64,
    zeta: f64,
    p_bearing: f64,
    /// +1: the mode crossed the line downwards with rising speed (the usual case).
    sense: i32,
}

/// The result of one Campbell scan.
struct Scan {
    crossings: Vec<Crossing>,
    /// Least damping ratio of the tracked modes below `STABILITY_MAX_HZ` over the scan, and
    /// its speed and frequency.
    zeta_min: (f64, f64, f64),
    /// Lowest scanned speed with a mode of negative damping (rpm).
    unstable_from: Option<f64>,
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

    /// The library's Campbell diagram at end load `load` over the scan speeds.
    fn campbell(&self, load: f64, speeds: &[f64]) -> Result<Campbell, DynamicsError> {
        let mut src = LiveSource::new(&self.rig, load, self.opts.clone())?;
        let opts = CampbellOptions {
            branches: BranchOptions {
                n_branches: N_BRANCHES,
                ..BranchOptions::default()
            },
            ..CampbellOptions::default()
        };
        campbell(&self.model, &mut src, speeds, &opts)
    }
}

/// The scan speeds: `SPEED_MIN` to `SPEED_MAX` in steps of `step` rpm (the last one shorter).
fn scan_speeds(step: f64) -> Vec<f64> {
    let n = ((SPEED_MAX - SPEED_MIN) / step).ceil() as usize;
    (0..=n)
        .map(|i| (SPEED_MIN + i as f64 * step).min(SPEED_MAX))
        .collect::<Vec<_>>()
        .windows(2)
        .map(|w| w[0])
        .chain([SPEED_MAX])
        .collect()
}

/// Criterion 1 at one load: the critical speeds and the stability summary of the scan.
fn scan(ck: &Checker, load: f64, step: f64) -> Result<Scan, String> {
    let c = ck
        .campbell(load, &scan_speeds(step))
        .map_err(|e| e.to_string())?;
    let mut crossings = Vec::new();
    for cr in c.all_criticals() {
        let p = participation(&ck.model, &cr.mode.shape, &cr.coefficients.supports)
            .map_err(|e| e.to_string())?;
        // The branch's grid point left of the crossing: above the line for a downward one.
        let downward = c.branches[cr.branch]
            .points
            .iter()
            .take_while(|q| q.speed_rpm <= cr.speed_rpm)
            .last()
            .is_some_and(|q| q.mode.frequency_hz > q.speed_rpm / 60.0);
        crossings.push(Crossing {
            label: cr.label.clone(),
            rpm: cr.speed_rpm,
            whirl: cr.mode.whirl,
            forward_fraction: cr.mode.forward_fraction,
            zeta: cr.mode.damping_ratio,
            p_bearing: p.stiffness,
            sense: if downward { 1 } else { -1 },
        });
    }
    let mut out = Scan {
        crossings,
        zeta_min: (f64::INFINITY, 0.0, 0.0),
        unstable_from: None,
    };
    for q in c.branches.iter().flat_map(|b| &b.points) {
        let (z, f) = (q.mode.damping_ratio, q.mode.frequency_hz);
        if f > STABILITY_MAX_HZ {
            continue;
        }
        if z < 0.0 && out.unstable_from.is_none_or(|r| q.speed_rpm < r) {
            out.unstable_from = Some(q.speed_rpm);
        }
        if z < out.zeta_min.0 {
            out.zeta_min = (z, q.speed_rpm, f);
        }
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

/// Command-line options.
struct Options {
    file: Option<String>,
    step: f64,
    grid: bool,
    campbell: bool,
}

/// Parses the command line; `None` after printing the usage.
fn parse_args() -> Option<Options> {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let mut o = Options {
        file: None,
        step: 250.0,
        grid: true,
        campbell: true,
    };
    let mut it = args.iter();
    while let Some(a) = it.next() {
        match a.as_str() {
            "--step" => {
                o.step = it
                    .next()
                    .and_then(|s| s.parse().ok())
                    .filter(|s: &f64| *s > 0.0)
                    .unwrap_or_else(|| fail("--step needs a positive number (rpm)"))
            }
            "--no-grid" => o.grid = false,
            "--no-campbell" => o.campbell = false,
            "-h" | "--help" => {
                println!("usage: rig_check [FILE.toml|-] [--step RPM] [--no-grid] [--no-campbell]");
                return None;
            }
            _ if o.file.is_none() => o.file = Some(a.clone()),
            _ => fail(&format!("unexpected argument {a}")),
        }
    }
    Some(o)
}

fn read_model(file: Option<&str>) -> RotorModel {
    match file {
        None | Some("-") => RotorModel::default_rig(),
        Some(p) => {
            let text = std::fs::read_to_string(p).unwrap_or_else(|e| fail(&format!("{p}: {e}")));
            RotorModel::from_toml_str(&text).unwrap_or_else(|e| fail(&format!("{p}: {e}")))
        }
    }
}

fn main() {
    let Some(o) = parse_args() else {
        return;
    };
    let model = read_model(o.file.as_deref());
    let t0 = Instant::now();
    println!(
        "rig: {} ({})",
        model.name,
        o.file.as_deref().unwrap_or("default")
    );
    println!(
        "  shaft {:.3} m, total mass {:.2} kg, {} nodes",
        model.shaft_length(),
        model.total_mass(),
        model.n_nodes()
    );
    let rig = Rig::new(model, None).unwrap_or_else(|e| fail(&e.to_string()));
    let films = rig.films(3000.0).unwrap_or_else(|e| fail(&e.to_string()));
    let model = DynamicModel::full(&rig.assembly);
    let mut ck = Checker {
        rig,
        films,
        opts: PointOptions::default(),
        model,
    };
    if o.campbell {
        check_critical_speeds(&ck, o.step);
    } else {
        println!("\n[1] synchronous critical speeds: skipped (--no-campbell)");
    }
    check_convergence(&mut ck, o.grid);
    check_load_trends(&mut ck);
    println!("\ntotal {:.1} s", t0.elapsed().as_secs_f64());
}

fn print_scan(f: f64, c: &Scan) {
    print!("    F = {f:4.1} N:");
    if c.crossings.is_empty() {
        print!(" none");
    }
    println!();
    for x in &c.crossings {
        println!(
            "      {:7.1} rpm  {:<3} {:5} (fwd {:.2})  zeta {:.3}  P_b {:.2e}{}{}",
            x.rpm,
            x.label,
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
    println!(
        "      least damped tracked mode over the scan: zeta {:.4} at {:.0} rpm ({:.1} Hz){}",
        c.zeta_min.0,
        c.zeta_min.1,
        c.zeta_min.2,
        if c.zeta_min.0 < 0.0 { "  UNSTABLE" } else { "" }
    );
    if let Some(r) = c.unstable_from {
        println!("      first scanned speed with a negatively damped mode: {r:.0} rpm");
    }
}

/// The modes below 250 Hz at 3000 rpm, F = 0, with their bearing participation.
fn print_modes_at_3000(ck: &Checker) -> Result<(), DynamicsError> {
    let mut src = LiveSource::new(&ck.rig, 0.0, ck.opts.clone())?;
    let coef = src.at(3000.0)?;
    let modes = ck
        .model
        .modes(rpm_to_rad_s(3000.0), &coef.supports, usize::MAX)?;
    print!("    modes below 250 Hz at 3000 rpm, F = 0 (Hz, zeta, whirl, P_b):");
    for m in modes.iter().filter(|m| m.frequency_hz < 250.0) {
        let p = participation(&ck.model, &m.shape, &coef.supports)?;
        print!(
            " {:.1} ({:.2} {} {:.1e})",
            m.frequency_hz,
            m.damping_ratio,
            whirl_name(m.whirl),
            p.stiffness
        );
    }
    println!();
    Ok(())
}

/// Criterion 1: synchronous critical speeds at the Campbell loads.
fn check_critical_speeds(ck: &Checker, step: f64) {
    println!("\n[1] synchronous critical speeds in {SPEED_MIN}-{SPEED_MAX} rpm (real film K, C; scan step {step} rpm)");
    println!("    paper: FW/BW 2884/2895 rpm (load-insensitive), then H1, H2 (more load-sensitive); target: first pair 2500-3500 rpm and one more branch");
    let mut all: Vec<Vec<Crossing>> = Vec::new();
    for &f in &CAMPBELL_LOADS {
        match scan(ck, f, step) {
            Ok(c) => {
                print_scan(f, &c);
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
    if let Err(e) = print_modes_at_3000(ck) {
        println!("    modes at 3000 rpm, F = 0: failed: {e}");
    }
    if all.len() == 2 && !all[0].is_empty() && all[0].len() == all[1].len() {
        print!("    shift 0 -> 25 N per counted crossing:");
        for (a, b) in all[0].iter().zip(&all[1]) {
            print!(" {:+.3} %", 100.0 * (b.rpm / a.rpm - 1.0));
        }
        println!();
    }
    let c1 = all.iter().all(|c| c.len() >= 3);
    let first_ok = all.iter().all(|c| {
        c.first()
            .is_some_and(|x| (2500.0..=3500.0).contains(&x.rpm))
    });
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

/// Criterion 2: cold solves at the corners and the continuation grid.
fn check_convergence(ck: &mut Checker, grid: bool) {
    println!("\n[2] convergence, F 0-30 N x 1000-8000 rpm");
    let nj = ck.rig.assembly.journals.len();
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
            for (_, r) in load_sweep(ck, rpm) {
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
}

/// Criteria 3–5 on the load sweep at 3000 rpm (and 2884 rpm for criterion 5).
fn check_load_trends(ck: &mut Checker) {
    let names: Vec<String> = ck
        .rig
        .assembly
        .journals
        .iter()
        .map(|j| j.name.clone())
        .collect();
    let nj = names.len();
    let sweep = load_sweep(ck, 3000.0);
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

    check_trace_growth(ck, &names, at(0.0), at(25.0), at(30.0));
}

/// Criterion 5: T_r(K) growth over the load.
fn check_trace_growth(
    ck: &mut Checker,
    names: &[String],
    s0: Option<&EquilibriumState>,
    s25: Option<&EquilibriumState>,
    s30: Option<&EquilibriumState>,
) {
    let nj = names.len();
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
    if let (Some(s0), Some(s25)) = (s0, s25) {
        report5("3000 rpm, 0->25 N", s0, s25);
    }
    if let (Some(s0), Some(s30)) = (s0, s30) {
        report5("3000 rpm, 0->30 N", s0, s30);
    }
    let paper_speed = load_sweep(ck, 2884.0);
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
}

fn fail(msg: &str) -> ! {
    eprintln!("rig_check: {msg}");
    std::process::exit(2)
}
