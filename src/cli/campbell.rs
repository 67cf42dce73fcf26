//! `rotorlab campbell`: the Campbell diagram at one end load with cMAC-tracked branches and
//! the synchronous critical speeds (docs/cli.md).

use clap::Args;
use serde::Serialize;

use super::dyn_common::{extrapolated_rpm, parse_speeds, DynArgs, Setup};
use rotorlab::dynamics::{campbell, participation, Participation};
use rotorlab::rotor::Whirl;

/// Arguments of `rotorlab campbell`.
#[derive(Args, Debug)]
pub struct CampbellArgs {
    #[command(flatten)]
    common: DynArgs,
    /// End load F (N); journal models only (default 0).
    #[arg(
        long = "load-n",
        value_name = "F",
        allow_negative_numbers = true,
        default_value_t = 0.0
    )]
    load_n: f64,
    /// Speeds START:STOP:COUNT, in `--speed-unit` (default rpm).
    #[arg(long, value_name = "A:B:N", default_value = "1000:8000:141")]
    speeds: String,
}

#[derive(Serialize)]
struct BranchOut {
    label: String,
    rank: usize,
    whirl: Whirl,
    min_adjacent_cmac: f64,
    max_cmac_other: f64,
    speed_rpm: Vec<f64>,
    frequency_hz: Vec<f64>,
    damping_ratio: Vec<f64>,
    log_dec: Vec<f64>,
    whirl_per_point: Vec<Whirl>,
    critical_speeds_rpm: Vec<f64>,
}

#[derive(Serialize)]
struct CriticalOut {
    label: String,
    speed_rpm: f64,
    frequency_hz: f64,
    whirl: Whirl,
    forward_fraction: f64,
    damping_ratio: f64,
    log_dec: f64,
    residual_rel: f64,
    participation: Participation,
}

#[derive(Serialize)]
struct Output {
    model: String,
    source: String,
    method: String,
    load_n: f64,
    branches: Vec<BranchOut>,
    critical_speeds_rpm: Vec<f64>,
    critical_speeds_rad_s: Vec<f64>,
    critical_speeds: Vec<CriticalOut>,
    max_inter_branch_cmac: f64,
    /// Speeds (rpm) of the sweep and critical speeds at which a support table was
    /// extrapolated.
    extrapolated_rpm: Vec<f64>,
    any_clamped: bool,
    any_unconverged: bool,
}

/// Runs the subcommand; returns the process exit code.
pub fn run(args: &CampbellArgs) -> i32 {
    match run_inner(args) {
        Ok(()) => 0,
        Err(msg) => {
            eprintln!("rotorlab campbell: {msg}");
            2
        }
    }
}

fn run_inner(args: &CampbellArgs) -> Result<(), String> {
    let speeds = parse_speeds(&args.common, &args.speeds)?;
    let setup = Setup::new(&args.common)?;
    let mut src = setup.source(args.load_n, !args.common.no_clamp)?;
    let c =
        campbell(&setup.model, src.as_mut(), &speeds, &setup.options).map_err(|e| e.to_string())?;
    let mut criticals = Vec::new();
    for cr in c.all_criticals() {
        criticals.push(CriticalOut {
            label: cr.label.clone(),
            speed_rpm: cr.speed_rpm,
            frequency_hz: cr.mode.frequency_hz,
            whirl: cr.mode.whirl,
            forward_fraction: cr.mode.forward_fraction,
            damping_ratio: cr.mode.damping_ratio,
            log_dec: cr.mode.log_dec,
            residual_rel: cr.residual_rel,
            participation: participation(&setup.model, &cr.mode.shape, &cr.coefficients.supports)
                .map_err(|e| e.to_string())?,
        });
    }
    let out = Output {
        model: setup.model_name.clone(),
        source: setup.source_name(&args.common),
        method: setup.method.clone(),
        load_n: args.load_n,
        branches: c
            .branches
            .iter()
            .map(|b| BranchOut {
                label: b.label.clone(),
                rank: b.rank,
                whirl: b.whirl(),
                min_adjacent_cmac: b.min_adjacent_cmac,
                max_cmac_other: b.max_cmac_other,
                speed_rpm: b.points.iter().map(|p| p.speed_rpm).collect(),
                frequency_hz: b.points.iter().map(|p| p.mode.frequency_hz).collect(),
                damping_ratio: b.points.iter().map(|p| p.mode.damping_ratio).collect(),
                log_dec: b.points.iter().map(|p| p.mode.log_dec).collect(),
                whirl_per_point: b.points.iter().map(|p| p.mode.whirl).collect(),
                critical_speeds_rpm: b.criticals.iter().map(|c| c.speed_rpm).collect(),
            })
            .collect(),
        critical_speeds_rpm: criticals.iter().map(|c| c.speed_rpm).collect(),
        critical_speeds_rad_s: criticals
            .iter()
            .map(|c| rotorlab::dynamics::rpm_to_rad_s(c.speed_rpm))
            .collect(),
        extrapolated_rpm: extrapolated_rpm(
            &setup.asm,
            speeds
                .iter()
                .copied()
                .chain(criticals.iter().map(|c| c.speed_rpm)),
        ),
        critical_speeds: criticals,
        max_inter_branch_cmac: c.max_inter_branch_cmac,
        any_clamped: c.any_clamped,
        any_unconverged: c.any_unconverged,
    };
    if args.common.json {
        println!(
            "{}",
            serde_json::to_string_pretty(&out).map_err(|e| e.to_string())?
        );
        return Ok(());
    }
    println!(
        "{} · {} · {} · F = {} N · {} speeds {}–{} rpm",
        out.model,
        out.source,
        out.method,
        out.load_n,
        speeds.len(),
        speeds[0],
        speeds[speeds.len() - 1]
    );
    println!(
        "branch  whirl     f(first) Hz  f(last) Hz  ζ(first)   min cMAC   critical speeds (rpm)"
    );
    for b in &out.branches {
        let n = b.frequency_hz.len() - 1;
        println!(
            "{:<7} {:<9} {:>11.3} {:>11.3} {:>9.4} {:>10.6}   {}",
            b.label,
            format!("{:?}", b.whirl).to_lowercase(),
            b.frequency_hz[0],
            b.frequency_hz[n],
            b.damping_ratio[0],
            b.min_adjacent_cmac,
            b.critical_speeds_rpm
                .iter()
                .map(|s| format!("{s:.3} ({:.3} rad/s)", rotorlab::dynamics::rpm_to_rad_s(*s)))
                .collect::<Vec<_>>()
                .join(", ")
        );
    }
    if out.critical_speeds.is_empty() {
        println!("no branch crosses 1X in this speed range");
    }
    println!("max inter-branch cMAC {:.4}", out.max_inter_branch_cmac);
    if out.any_clamped {
        println!("note: some lookups were clamped to the database grid");
    }
    if !out.extrapolated_rpm.is_empty() {
        println!(
            "note: support tables extrapolated beyond their speeds at {} of the speeds",
            out.extrapolated_rpm.len()
        );
    }
    if out.any_unconverged {
        println!("note: some lookups used unconverged (filled) database entries");
    }
    Ok(())
}
