//! `rotorlab build-db`: the load × speed coefficient database of a rig (docs/cli.md), the
//! speed columns solved in parallel on a rayon pool, each column by continuation along the
//! load axis (`rotorlab::database::build`).

use std::io::IsTerminal;
use std::path::PathBuf;
use std::time::Instant;

use clap::Args;
use indicatif::{ProgressBar, ProgressDrawTarget, ProgressStyle};
use rayon::prelude::*;
use serde::Serialize;

use rotorlab::database::build::{
    empty_database, solve_column_with_progress, store_column, BuildOptions,
};
use rotorlab::database::{Shard, StateRecord};
use rotorlab::equilibrium::Rig;
use rotorlab::film::Grid;
use rotorlab::rotor::RotorModel;
use rotorlab::units::linspace;

use super::db::write_database;

/// Arguments of `rotorlab build-db`.
#[derive(Args, Debug)]
pub struct BuildDbArgs {
    /// Rotor model file (TOML, docs/model-format.md); the default rig without it.
    #[arg(long, value_name = "FILE.toml")]
    model: Option<PathBuf>,
    /// End loads F (N) as START:STOP:COUNT, evenly spaced, both ends included.
    #[arg(long, value_name = "START:STOP:COUNT", allow_hyphen_values = true)]
    loads: String,
    /// Speeds (rpm) as START:STOP:COUNT, evenly spaced, both ends included.
    #[arg(long, value_name = "START:STOP:COUNT")]
    speeds: String,
    /// Output database file (written atomically: complete or absent).
    #[arg(long, value_name = "FILE")]
    out: PathBuf,
    /// Worker threads (default: all cores).
    #[arg(long, value_name = "N")]
    threads: Option<usize>,
    /// Reynolds grid NθxNz of every journal (default: the film module's production grid).
    #[arg(long, value_name = "NTHETAxNZ")]
    grid: Option<String>,
    /// Build only shard I/N (0-based): the speed columns j with j mod N = I.
    #[arg(long, value_name = "I/N")]
    shard: Option<String>,
    /// Weighting λ of the stored M_r (eq. 6).
    #[arg(long, default_value_t = rotorlab::database::DEFAULT_LAMBDA)]
    lambda: f64,
    /// Overwrite OUT if it exists.
    #[arg(long)]
    force: bool,
    /// Exit successfully without building if OUT already exists and decodes (re-running an
    /// interrupted array job then only builds the missing shards).
    #[arg(long)]
    skip_existing: bool,
    /// Print the summary as JSON.
    #[arg(long)]
    json: bool,
}

/// Parses `START:STOP:COUNT` into an evenly spaced axis.
fn parse_axis(what: &str, spec: &str) -> Result<Vec<f64>, String> {
    let bad = || format!("--{what} must look like START:STOP:COUNT (e.g. 0:30:31), got `{spec}`");
    let parts: Vec<&str> = spec.split(':').map(str::trim).collect();
    let [a, b, n] = parts.as_slice() else {
        return Err(bad());
    };
    let start: f64 = a.parse().map_err(|_| bad())?;
    let stop: f64 = b.parse().map_err(|_| bad())?;
    let count: usize = n.parse().map_err(|_| bad())?;
    if !(start.is_finite() && stop.is_finite()) || count == 0 {
        return Err(bad());
    }
    if count > 1 && stop <= start {
        return Err(format!("--{what}: STOP must exceed START when COUNT > 1"));
    }
    Ok(linspace(start, stop, count))
}

#[derive(Serialize)]
struct Summary {
    out: String,
    shard: String,
    loads: usize,
    speeds: usize,
    states: usize,
    converged_states: usize,
    converged_fraction: f64,
    threads: usize,
    wall_s: f64,
    states_per_s: f64,
    bytes: usize,
}

fn build(args: &BuildDbArgs) -> Result<Option<Summary>, String> {
    if args.out.exists() {
        if args.skip_existing {
            super::db::read_database(&args.out)?;
            eprintln!("{} exists and decodes; skipped", args.out.display());
            return Ok(None);
        }
        if !args.force {
            return Err(format!(
                "{} exists (use --force to overwrite, --skip-existing to keep it)",
                args.out.display()
            ));
        }
    }
    let loads = parse_axis("loads", &args.loads)?;
    let speeds = parse_axis("speeds", &args.speeds)?;
    let shard: Shard = match &args.shard {
        Some(s) => s.parse().map_err(|e| format!("--shard: {e}"))?,
        None => Shard::FULL,
    };
    let model = match &args.model {
        Some(path) => {
            let text =
                std::fs::read_to_string(path).map_err(|e| format!("{}: {e}", path.display()))?;
            RotorModel::from_toml_str(&text).map_err(|e| format!("{}: {e}", path.display()))?
        }
        None => RotorModel::default_rig(),
    };
    let grid = match args.grid.as_deref() {
        None => Grid::default(),
        Some(g) => Grid::parse(g).ok_or("--grid must look like 72x15")?,
    };
    let rig = Rig::new(model, Some(grid)).map_err(|e| e.to_string())?;
    let opts = BuildOptions {
        grid: Some(grid),
        lambda: args.lambda,
        ..BuildOptions::default()
    };
    let mut db = empty_database(&rig, &loads, &speeds, shard, &opts).map_err(|e| e.to_string())?;
    let threads = args.threads.unwrap_or_else(rayon::current_num_threads);
    if threads == 0 {
        return Err("--threads must be at least 1".into());
    }
    let pool = rayon::ThreadPoolBuilder::new()
        .num_threads(threads)
        .build()
        .map_err(|e| e.to_string())?;

    let columns: Vec<usize> = shard.speed_columns(speeds.len()).collect();
    let n_states = columns.len() * loads.len();
    let bar = if std::io::stderr().is_terminal() {
        ProgressBar::with_draw_target(Some(n_states as u64), ProgressDrawTarget::stderr())
    } else {
        ProgressBar::hidden()
    };
    bar.set_style(
        ProgressStyle::with_template(
            "{bar:40} {pos}/{len} states  {per_sec}  elapsed {elapsed}  ETA {eta}",
        )
        .expect("valid template"),
    );
    let t0 = Instant::now();
    let solved: Vec<(usize, Vec<StateRecord>)> = pool.install(|| {
        columns
            .par_iter()
            .with_max_len(1)
            .map(|&j| {
                let mut tick = |n: usize| bar.inc(n as u64);
                (
                    j,
                    solve_column_with_progress(&rig, &loads, speeds[j], &opts, &mut tick),
                )
            })
            .collect()
    });
    let wall_s = t0.elapsed().as_secs_f64();
    bar.finish_and_clear();
    for (j, column) in solved {
        store_column(&mut db, j, column).map_err(|e| e.to_string())?;
    }
    write_database(&args.out, &db).map_err(|e| format!("{}: {e}", args.out.display()))?;
    Ok(Some(Summary {
        out: args.out.display().to_string(),
        shard: shard.to_string(),
        loads: loads.len(),
        speeds: speeds.len(),
        states: db.n_cells(),
        converged_states: db.converged_states(),
        converged_fraction: db.converged_fraction(),
        threads,
        wall_s,
        states_per_s: db.n_cells() as f64 / wall_s,
        bytes: db.to_bytes().len(),
    }))
}

/// Runs the subcommand; returns the exit code.
pub fn run(args: &BuildDbArgs) -> i32 {
    match build(args) {
        Ok(None) => 0,
        Ok(Some(s)) => {
            if args.json {
                println!(
                    "{}",
                    serde_json::to_string_pretty(&s).expect("serialisable")
                );
            } else {
                println!(
                    "built {} (shard {}, {} bytes): {} states ({} loads × {} speeds{}), \
                     converged {} ({:.2} %), {:.1} s wall on {} threads, {:.2} states/s",
                    s.out,
                    s.shard,
                    s.bytes,
                    s.states,
                    s.loads,
                    s.speeds,
                    if s.shard == "0/1" {
                        String::new()
                    } else {
                        " in the full grid".into()
                    },
                    s.converged_states,
                    100.0 * s.converged_fraction,
                    s.wall_s,
                    s.threads,
                    s.states_per_s
                );
            }
            0
        }
        Err(e) => {
            eprintln!("error: {e}");
            1
        }
    }
}
