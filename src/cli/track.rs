//! `rotorlab track`: continuation of the synchronous branches over the end load by cMAC
//! (docs/cli.md): per branch the critical speed at each load, the cMAC values and the
//! support participation.

use clap::Args;
use serde::Serialize;

use super::dyn_common::{parse_range, parse_speeds, DynArgs, Setup};
use rotorlab::dynamics::{
    track_loads, CoefficientSource, DynamicsError, LoadTracking, TrackOptions,
};

/// Arguments of `rotorlab track`.
#[derive(Args, Debug)]
pub struct TrackArgs {
    #[command(flatten)]
    common: DynArgs,
    /// End loads START:STOP:COUNT (N).
    #[arg(long, value_name = "A:B:N", default_value = "0:30:31")]
    loads: String,
    /// Speeds of the Campbell sweep at each load, START:STOP:COUNT, in `--speed-unit`.
    #[arg(long, value_name = "A:B:N", default_value = "1000:8000:71")]
    speeds: String,
}

#[derive(Serialize)]
struct Output<'a> {
    model: String,
    source: String,
    method: String,
    #[serde(flatten)]
    tracking: &'a LoadTracking,
}

/// Runs the subcommand; returns the process exit code.
pub fn run(args: &TrackArgs) -> i32 {
    match run_inner(args) {
        Ok(()) => 0,
        Err(msg) => {
            eprintln!("rotorlab track: {msg}");
            2
        }
    }
}

fn run_inner(args: &TrackArgs) -> Result<(), String> {
    let loads = parse_range("loads", &args.loads)?;
    let speeds = parse_speeds(&args.common, &args.speeds)?;
    let setup = Setup::new(&args.common)?;
    let clamp = !args.common.no_clamp;
    let opts = TrackOptions {
        campbell: setup.options.clone(),
        ..TrackOptions::default()
    };
    let mut make = |f: f64| -> Result<Box<dyn CoefficientSource + '_>, DynamicsError> {
        setup
            .source(f, clamp)
            .map_err(|message| DynamicsError::InvalidArgument {
                name: "source".into(),
                message,
            })
    };
    let t =
        track_loads(&setup.model, &mut make, &loads, &speeds, &opts).map_err(|e| e.to_string())?;
    if args.common.json {
        let out = Output {
            model: setup.model_name.clone(),
            source: setup.source_name(&args.common),
            method: setup.method.clone(),
            tracking: &t,
        };
        println!(
            "{}",
            serde_json::to_string_pretty(&out).map_err(|e| e.to_string())?
        );
        return Ok(());
    }
    println!(
        "{} · {} · {} · {} loads {}–{} N",
        setup.model_name,
        setup.source_name(&args.common),
        setup.method,
        loads.len(),
        loads[0],
        loads[loads.len() - 1]
    );
    if t.branches.is_empty() {
        println!("no branch crosses 1X at the first load in this speed range");
    }
    println!(
        "branch  first (rpm)     last (rpm)      change %     min cMAC   P_K first %  P_d first %"
    );
    for b in &t.branches {
        let first = b.points.iter().flatten().next();
        let last = b.points.iter().rev().flatten().next();
        println!(
            "{:<7} {:>13.4} {:>13.4} {:>12.5} {:>12.6} {:>12.5} {:>12.6}",
            b.label,
            first.map_or(f64::NAN, |p| p.speed_rpm),
            last.map_or(f64::NAN, |p| p.speed_rpm),
            b.change_percent.unwrap_or(f64::NAN),
            b.min_adjacent_cmac,
            first.map_or(f64::NAN, |p| 100.0 * p.participation.stiffness),
            first.map_or(f64::NAN, |p| 100.0 * p.participation.displacement),
        );
    }
    println!("max inter-branch cMAC {:.4}", t.max_inter_branch_cmac);
    Ok(())
}
