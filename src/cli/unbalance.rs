//! `rotorlab unbalance`: steady-state unbalance response (amplitude and phase versus speed)
//! at chosen nodes (docs/cli.md).

use clap::Args;
use serde::Serialize;

use super::dyn_common::{parse_range, DynArgs, Setup};
use rotorlab::dynamics::{unbalance_response, DynamicModel, Unbalance, UnbalanceResponse};

/// Arguments of `rotorlab unbalance`.
#[derive(Args, Debug)]
pub struct UnbalanceArgs {
    #[command(flatten)]
    common: DynArgs,
    /// End load F (N).
    #[arg(
        long = "load-n",
        value_name = "F",
        allow_negative_numbers = true,
        default_value_t = 0.0
    )]
    load_n: f64,
    /// Speeds START:STOP:COUNT (rpm).
    #[arg(long, value_name = "A:B:N", default_value = "1000:8000:141")]
    speeds: String,
    /// Unbalance NODE:U:PHASE — node index, U = m·e (kg·m), angular position (degrees);
    /// repeatable. Default: 1e-5 kg·m at 0° on every disk.
    #[arg(long = "unbalance", value_name = "NODE:U:DEG")]
    unbalances: Vec<String>,
    /// Nodes to report (comma-separated). Default: every journal and disk node.
    #[arg(long, value_name = "N,N,…", value_delimiter = ',')]
    nodes: Vec<usize>,
}

#[derive(Serialize)]
struct Output<'a> {
    model: String,
    source: String,
    method: String,
    load_n: f64,
    #[serde(flatten)]
    response: &'a UnbalanceResponse,
}

pub(super) fn parse_unbalance(s: &str) -> Result<Unbalance, String> {
    let bad = || format!("--unbalance must look like NODE:U:DEG (e.g. 12:1e-5:0), got `{s}`");
    let p: Vec<&str> = s.split(':').collect();
    if p.len() != 3 {
        return Err(bad());
    }
    Ok(Unbalance {
        node: p[0].trim().parse().map_err(|_| bad())?,
        mass_radius_kg_m: p[1].trim().parse().map_err(|_| bad())?,
        phase_deg: p[2].trim().parse().map_err(|_| bad())?,
    })
}

/// Runs the subcommand; returns the process exit code.
pub fn run(args: &UnbalanceArgs) -> i32 {
    match run_inner(args) {
        Ok(()) => 0,
        Err(msg) => {
            eprintln!("rotorlab unbalance: {msg}");
            2
        }
    }
}

fn run_inner(args: &UnbalanceArgs) -> Result<(), String> {
    let speeds = parse_range("speeds", &args.speeds)?;
    let mut setup = Setup::new(&args.common)?;
    // The forced response always uses the full model: the unbalance acts at interior (disk)
    // nodes, which the reduced basis represents only approximately, and it is one complex
    // solve per speed (no eigen-solve), so the reduction buys little.
    setup.model = DynamicModel::full(&setup.rig.assembly);
    setup.method = "full".into();
    let unbalances: Vec<Unbalance> = if args.unbalances.is_empty() {
        setup
            .rig
            .model
            .disks
            .iter()
            .map(|d| Unbalance {
                node: d.node,
                mass_radius_kg_m: 1e-5,
                phase_deg: 0.0,
            })
            .collect()
    } else {
        args.unbalances
            .iter()
            .map(|s| parse_unbalance(s))
            .collect::<Result<_, _>>()?
    };
    let nodes: Vec<usize> = if args.nodes.is_empty() {
        let mut v: Vec<usize> = setup
            .rig
            .assembly
            .journals
            .iter()
            .map(|j| j.node)
            .chain(setup.rig.model.disks.iter().map(|d| d.node))
            .collect();
        v.sort_unstable();
        v.dedup();
        v
    } else {
        args.nodes.clone()
    };
    let mut src = setup.source(args.load_n, !args.common.no_clamp)?;
    let r = unbalance_response(&setup.model, src.as_mut(), &speeds, &unbalances, &nodes)
        .map_err(|e| e.to_string())?;
    if args.common.json {
        let out = Output {
            model: setup.model_name.clone(),
            source: setup.source_name(&args.common),
            method: setup.method.clone(),
            load_n: args.load_n,
            response: &r,
        };
        println!(
            "{}",
            serde_json::to_string_pretty(&out).map_err(|e| e.to_string())?
        );
        return Ok(());
    }
    println!(
        "{} · {} · {} · F = {} N · unbalance {:?}",
        setup.model_name,
        setup.source_name(&args.common),
        setup.method,
        args.load_n,
        unbalances
    );
    for n in &r.nodes {
        let (i, peak) = n
            .major_m
            .iter()
            .enumerate()
            .max_by(|a, b| a.1.total_cmp(b.1))
            .map(|(i, v)| (i, *v))
            .unwrap_or((0, 0.0));
        println!(
            "node {:>3} (z = {:.3} m): peak orbit semi-axis {:.3e} m at {:.0} rpm",
            n.node, setup.rig.assembly.node_z[n.node], peak, r.speeds_rpm[i]
        );
    }
    Ok(())
}
