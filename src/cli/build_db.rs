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

use super::args::{parse_range, Quantity};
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

#[derive(Serialize)]
struct Summary {
    out: String,
    shard: String,
    loads: usize,
    speeds: usize,
    states: usize,
    converged_states: usize,
    converged_fraction: f64,
    /// Valid (state converged and bearing converged) entries over all bearings.
    valid_entries: usize,
    threads: usize,
    wall_s: f64,
    states_per_s: f64,
    bytes: usize,
}

fn build(args: &BuildDbArgs) -> Result<Option<Summary>, String> {
    let model = super::args::read_model(args.model.as_deref())?;
    if args.out.exists() {
        if args.skip_existing {
            let db = super::db::read_database(&args.out)?;
            rotorlab::database::check_model(&db, &model, false)
                .map_err(|e| format!("{}: {e}; remove it or use --force", args.out.display()))?;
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
    let loads = parse_range("loads", &args.loads, Quantity::Load, "0:30:31")?;
    let speeds = parse_range("speeds", &args.speeds, Quantity::Speed, "1000:8000:141")?;
    let lambda = super::args::lambda(args.lambda)?;
    if let Some(t) = args.threads {
        super::args::count("threads", t, rotorlab::limits::MAX_THREADS, "")?;
    }
    let shard: Shard = match &args.shard {
        Some(s) => s.parse().map_err(|e| format!("--shard: {e}"))?,
        None => Shard::FULL,
    };
    let grid = match args.grid.as_deref() {
        None => Default::default(),
        Some(g) => super::args::grid(g)?,
    };
    let rig = Rig::new(model, Some(grid)).map_err(|e| e.to_string())?;
    let opts = BuildOptions {
        grid: Some(grid),
        lambda,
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
        valid_entries: (0..db.n_bearings()).map(|b| db.valid_entries(b)).sum(),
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
                     converged {} ({:.2} %), {} valid bearing entries, {:.1} s wall on {} threads, \
                     {:.2} states/s",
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
                    s.valid_entries,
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
