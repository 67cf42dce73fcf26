//! `rotorlab transient`: the nonlinear transient of the rotor on its Reynolds films at one
//! speed (journal orbits, time traces, spectrum) or a run-up cascade (docs/cli.md).

use std::io::IsTerminal;
use std::path::{Path, PathBuf};
use std::sync::atomic::{AtomicUsize, Ordering};

use clap::Args;
use indicatif::{ProgressBar, ProgressDrawTarget, ProgressStyle};
use rayon::prelude::*;
use serde::Serialize;

use super::dyn_common::parse_range;
use super::unbalance::parse_unbalance;
use rotorlab::equilibrium::Rig;
use rotorlab::film::Grid;
use rotorlab::plot::svg::render_svg;
use rotorlab::plot::{
    cascade_chart, draw_line_chart, draw_orbits, spectrum_chart, time_trace_chart, OrbitData,
    OrbitPanel, Style,
};
use rotorlab::rotor::RotorModel;
use rotorlab::transient::{
    disk_unbalances, steady_run, CascadeRow, IntegratorOptions, Kick, RunOptions, SteadyRun,
    DEFAULT_MODES,
};

/// Arguments of `rotorlab transient`.
#[derive(Args, Debug)]
pub struct TransientArgs {
    /// Rotor model file (TOML); default: the built-in default rig.
    #[arg(long, value_name = "FILE.toml")]
    model: Option<PathBuf>,
    /// End load F (N).
    #[arg(
        long = "load-n",
        value_name = "F",
        allow_negative_numbers = true,
        default_value_t = 0.0
    )]
    load_n: f64,
    /// Spin speed (rpm) of a single run.
    #[arg(long = "speed-rpm", value_name = "RPM", default_value_t = 3000.0)]
    speed_rpm: f64,
    /// Run-up: steady runs at START:STOP:COUNT rpm (a cascade); replaces --speed-rpm.
    #[arg(long = "run-up", value_name = "A:B:N")]
    run_up: Option<String>,
    /// Unbalance NODE:U:DEG — node, U = m·e (kg·m), angle (degrees); repeatable. Default:
    /// 2e-6 kg·m on every disk at 0°, 120°, 240°.
    #[arg(long = "unbalance", value_name = "NODE:U:DEG")]
    unbalances: Vec<String>,
    /// No unbalance at all (free motion after the kick).
    #[arg(long, conflicts_with = "unbalances")]
    no_unbalance: bool,
    /// Kick at t = 0: impulse (N·s) on every journal, in +x.
    #[arg(long, value_name = "N_S")]
    kick: Option<f64>,
    /// Revolutions per run.
    #[arg(long, value_name = "N", default_value_t = 40.0)]
    revolutions: f64,
    /// Revolutions at the end of a run used for the spectrum.
    #[arg(long = "spectrum-revs", value_name = "N", default_value_t = 16)]
    spectrum_revs: usize,
    /// Time steps per revolution (fixed step).
    #[arg(long = "steps-per-rev", value_name = "N", default_value_t = 64)]
    steps_per_rev: usize,
    /// HHT-α numerical damping, in [−1/3, 0] (0: trapezoidal rule).
    #[arg(long, allow_negative_numbers = true, default_value_t = 0.0)]
    alpha: f64,
    /// Reynolds grid NθxNz of every journal (default: 72x15; run-ups: 36x9).
    #[arg(long, value_name = "NTxNZ")]
    grid: Option<String>,
    /// Leave the film moments out (forces only, the paper's eq. 3).
    #[arg(long)]
    no_moments: bool,
    /// Fixed-interface modes of the Craig–Bampton reduction.
    #[arg(long = "cb-modes", value_name = "N", default_value_t = DEFAULT_MODES)]
    cb_modes: usize,
    /// Print JSON (summary, spectra; with a single speed also the trace).
    #[arg(long, conflicts_with = "csv")]
    json: bool,
    /// Print the time trace (single speed) or the cascade (run-up) as CSV.
    #[arg(long)]
    csv: bool,
    /// Write SVG charts into this directory (orbits, trace, spectrum; cascade for run-ups).
    #[arg(long = "svg-dir", value_name = "DIR")]
    svg_dir: Option<PathBuf>,
}

/// Runs the subcommand; returns the process exit code.
pub fn run(args: &TransientArgs) -> i32 {
    match run_inner(args) {
        Ok(()) => 0,
        Err(msg) => {
            eprintln!("rotorlab transient: {msg}");
            2
        }
    }
}

fn bar(len: u64, unit: &str) -> ProgressBar {
    let bar = if std::io::stderr().is_terminal() {
        ProgressBar::with_draw_target(Some(len), ProgressDrawTarget::stderr())
    } else {
        ProgressBar::hidden()
    };
    bar.set_style(
        ProgressStyle::with_template(&format!(
            "{{bar:40}} {{pos}}/{{len}} {unit}  elapsed {{elapsed}}  ETA {{eta}}"
        ))
        .expect("valid template"),
    );
    bar
}

fn options(args: &TransientArgs, rig: &Rig) -> Result<RunOptions, String> {
    let unbalances = if args.no_unbalance {
        Vec::new()
    } else if args.unbalances.is_empty() {
        disk_unbalances(&rig.model.disks, 2e-6)
    } else {
        args.unbalances
            .iter()
            .map(|s| parse_unbalance(s))
            .collect::<Result<_, _>>()?
    };
    if !(args.revolutions > 0.0 && args.revolutions.is_finite()) {
        return Err("--revolutions must be positive".into());
    }
    Ok(RunOptions {
        load_n: args.load_n,
        unbalances,
        revolutions: args.revolutions,
        spectrum_revolutions: args.spectrum_revs.max(1),
        max_order: 2.0,
        kick: args.kick.map(|p| Kick {
            impulse_n_s: p,
            direction_deg: 0.0,
            node: None,
        }),
        n_modes: args.cb_modes,
        film_moments: !args.no_moments,
        integrator: IntegratorOptions {
            steps_per_revolution: args.steps_per_rev,
            alpha: args.alpha,
            ..IntegratorOptions::default()
        },
    })
}

fn run_inner(args: &TransientArgs) -> Result<(), String> {
    let model = match &args.model {
        Some(p) => {
            let src = std::fs::read_to_string(p)
                .map_err(|e| format!("cannot read {}: {e}", p.display()))?;
            RotorModel::from_toml_str(&src).map_err(|e| format!("{}: {e}", p.display()))?
        }
        None => RotorModel::default_rig(),
    };
    let default_grid = if args.run_up.is_some() {
        Grid::new(36, 9)
    } else {
        Grid::DEFAULT
    };
    let grid = match args.grid.as_deref() {
        None => default_grid,
        Some(g) => Grid::parse(g).ok_or("--grid must look like 72x15")?,
    };
    let rig = Rig::new(model, Some(grid)).map_err(|e| e.to_string())?;
    let opts = options(args, &rig)?;
    match &args.run_up {
        None => single(args, &rig, &opts, grid),
        Some(spec) => cascade(args, &rig, &opts, &parse_range("run-up", spec)?, grid),
    }
}

#[derive(Serialize)]
struct Summary<'a> {
    speed_rpm: f64,
    load_n: f64,
    grid: String,
    steps_per_revolution: usize,
    revolutions: f64,
    film_moments: bool,
    static_eccentricity: &'a [f64],
    h_min: &'a [f64],
    journals: Vec<JournalSummary>,
    counters: rotorlab::transient::Counters,
}

#[derive(Serialize)]
struct JournalSummary {
    name: String,
    orbit_radius_over_c: f64,
    dominant_order: Option<f64>,
    peaks: Vec<rotorlab::transient::Peak>,
}

fn summary<'a>(run: &'a SteadyRun, opts: &RunOptions, grid: Grid) -> Summary<'a> {
    let per_rev = opts.integrator.steps_per_revolution;
    let n = opts.spectrum_revolutions * per_rev;
    Summary {
        speed_rpm: run.speed_rpm,
        load_n: run.load_n,
        grid: format!("{}x{}", grid.n_theta, grid.n_z),
        steps_per_revolution: per_rev,
        revolutions: opts.revolutions,
        film_moments: opts.film_moments,
        static_eccentricity: &run.static_eccentricity,
        h_min: &run.h_min,
        journals: run
            .trace
            .journals
            .iter()
            .zip(&run.journal_spectra)
            .map(|(j, s)| JournalSummary {
                name: j.name.clone(),
                orbit_radius_over_c: rotorlab::transient::orbit_radius(&j.x_m, &j.y_m, n)
                    / j.clearance_m,
                dominant_order: s.dominant().map(|p| p.order),
                peaks: s.peaks.clone(),
            })
            .collect(),
        counters: run.counters,
    }
}

fn single(args: &TransientArgs, rig: &Rig, opts: &RunOptions, grid: Grid) -> Result<(), String> {
    let steps = (opts.revolutions * opts.integrator.steps_per_revolution as f64) as u64;
    let pb = bar(steps, "steps");
    let t0 = std::time::Instant::now();
    let run = steady_run(rig, args.speed_rpm, opts, None, &mut |f| {
        pb.set_position((f * steps as f64) as u64);
        true
    })
    .map_err(|e| e.to_string())?;
    pb.finish_and_clear();
    let wall = t0.elapsed().as_secs_f64();
    if let Some(dir) = &args.svg_dir {
        write_single_svgs(dir, &run, opts)?;
    }
    let s = summary(&run, opts, grid);
    if args.json {
        #[derive(Serialize)]
        struct Out<'a> {
            #[serde(flatten)]
            summary: Summary<'a>,
            spectra: &'a [rotorlab::transient::Spectrum],
            trace: &'a rotorlab::transient::Trace,
        }
        let out = Out {
            summary: s,
            spectra: &run.journal_spectra,
            trace: &run.trace,
        };
        println!(
            "{}",
            serde_json::to_string(&out).map_err(|e| e.to_string())?
        );
        return Ok(());
    }
    if args.csv {
        print!("{}", trace_csv(&run));
        return Ok(());
    }
    println!(
        "{:.0} rpm · F = {} N · grid {}x{} · {} steps/rev · {} revolutions · {:.1} rev/s wall",
        run.speed_rpm,
        run.load_n,
        grid.n_theta,
        grid.n_z,
        opts.integrator.steps_per_revolution,
        opts.revolutions,
        opts.revolutions / wall
    );
    for j in &s.journals {
        let peaks: Vec<String> = j
            .peaks
            .iter()
            .take(3)
            .map(|p| format!("{:+.3}X {:.2e} m", p.order, p.amplitude_m))
            .collect();
        println!(
            "{}: orbit radius {:.3} C, peaks {}",
            j.name,
            j.orbit_radius_over_c,
            peaks.join(", ")
        );
    }
    println!("h_min/C over the run: {:?}", run.h_min);
    Ok(())
}

fn trace_csv(run: &SteadyRun) -> String {
    let mut out = String::from("time_s");
    for j in &run.trace.journals {
        out.push_str(&format!(",{0}_x_m,{0}_y_m,{0}_h_min_over_c", j.name));
    }
    for d in &run.trace.disks {
        out.push_str(&format!(",{0}_x_m,{0}_y_m", d.name));
    }
    out.push('\n');
    for (k, t) in run.trace.time_s.iter().enumerate() {
        out.push_str(&format!("{t}"));
        for j in &run.trace.journals {
            out.push_str(&format!(",{},{},{}", j.x_m[k], j.y_m[k], j.h_min[k]));
        }
        for d in &run.trace.disks {
            out.push_str(&format!(",{},{}", d.x_m[k], d.y_m[k]));
        }
        out.push('\n');
    }
    out
}

fn write_svg(path: &Path, svg: &str) -> Result<(), String> {
    std::fs::write(path, svg).map_err(|e| format!("cannot write {}: {e}", path.display()))
}

fn write_single_svgs(dir: &Path, run: &SteadyRun, opts: &RunOptions) -> Result<(), String> {
    std::fs::create_dir_all(dir).map_err(|e| format!("cannot create {}: {e}", dir.display()))?;
    let style = Style::default();
    let n = opts.spectrum_revolutions * opts.integrator.steps_per_revolution;
    let tail = run.trace.tail(run.trace.len().saturating_sub(n));
    let orbits = OrbitData {
        title: format!("orbit at {:.0} rpm:", run.speed_rpm),
        panels: tail
            .journals
            .iter()
            .map(|j| OrbitPanel {
                label: j.name.clone(),
                x: j.x_m.iter().map(|v| v / j.clearance_m).collect(),
                y: j.y_m.iter().map(|v| v / j.clearance_m).collect(),
            })
            .collect(),
    };
    let (svg, _) =
        render_svg(900, 900, |a| draw_orbits(a, &orbits, &style)).map_err(|e| e.to_string())?;
    write_svg(&dir.join("orbits.svg"), &svg)?;
    let series: Vec<(&str, &[f64])> = run
        .trace
        .journals
        .iter()
        .map(|j| (j.name.as_str(), j.y_m.as_slice()))
        .collect();
    let trace = time_trace_chart(
        &format!("journal y at {:.0} rpm", run.speed_rpm),
        "y (µm, down)",
        &run.trace.time_s,
        &series,
        1e6,
    );
    let (svg, _) =
        render_svg(900, 500, |a| draw_line_chart(a, &trace, &style)).map_err(|e| e.to_string())?;
    write_svg(&dir.join("trace.svg"), &svg)?;
    let spectra: Vec<(&str, &[f64], &[f64])> = run
        .trace
        .journals
        .iter()
        .zip(&run.journal_spectra)
        .map(|(j, s)| {
            (
                j.name.as_str(),
                s.orders.as_slice(),
                s.amplitude_m.as_slice(),
            )
        })
        .collect();
    let peaks: Vec<(String, f64, f64)> = run
        .journal_spectra
        .iter()
        .flat_map(|s| s.peaks.iter().take(2))
        .map(|p| (format!("peak ({:+.2}X)", p.order), p.order, p.amplitude_m))
        .collect();
    let chart = spectrum_chart(
        &format!(
            "orbit spectrum, last {} revolutions",
            opts.spectrum_revolutions
        ),
        "whirl amplitude (µm)",
        &spectra,
        &peaks,
        1e6,
    );
    let (svg, _) =
        render_svg(900, 500, |a| draw_line_chart(a, &chart, &style)).map_err(|e| e.to_string())?;
    write_svg(&dir.join("spectrum.svg"), &svg)
}

fn cascade(
    args: &TransientArgs,
    rig: &Rig,
    opts: &RunOptions,
    speeds: &[f64],
    grid: Grid,
) -> Result<(), String> {
    let pb = bar(speeds.len() as u64, "speeds");
    let done = AtomicUsize::new(0);
    let samples = opts.spectrum_revolutions * opts.integrator.steps_per_revolution;
    let t0 = std::time::Instant::now();
    // Independent steady runs, one per speed, in parallel (each from its own cold start).
    let rows: Vec<Result<CascadeRow, String>> = speeds
        .par_iter()
        .with_max_len(1)
        .map(|&s| {
            let row = steady_run(rig, s, opts, None, &mut |_| true)
                .map(|run| CascadeRow::of(&run, samples))
                .map_err(|e| format!("{s} rpm: {e}"));
            pb.set_position(done.fetch_add(1, Ordering::Relaxed) as u64 + 1);
            row
        })
        .collect();
    pb.finish_and_clear();
    let wall = t0.elapsed().as_secs_f64();
    let rows: Vec<CascadeRow> = rows.into_iter().collect::<Result<_, _>>()?;
    if let Some(dir) = &args.svg_dir {
        std::fs::create_dir_all(dir)
            .map_err(|e| format!("cannot create {}: {e}", dir.display()))?;
        // The journal with the largest orbit anywhere in the run-up.
        let j = (0..rows[0].spectra.len())
            .max_by(|&a, &b| {
                let m = |k: usize| rows.iter().map(|r| r.orbit_radius_m[k]).fold(0.0, f64::max);
                m(a).total_cmp(&m(b))
            })
            .unwrap_or(0);
        let top = rows
            .iter()
            .flat_map(|r| r.spectra[j].amplitude_m.iter().copied())
            .fold(0.0f64, f64::max);
        let step = if speeds.len() > 1 {
            (speeds[speeds.len() - 1] - speeds[0]) / (speeds.len() - 1) as f64
        } else {
            100.0
        };
        let data: Vec<(f64, &[f64], &[f64])> = rows
            .iter()
            .map(|r| {
                (
                    r.speed_rpm,
                    r.spectra[j].orders.as_slice(),
                    r.spectra[j].amplitude_m.as_slice(),
                )
            })
            .collect();
        let name = &rig.system.names[j];
        let chart = cascade_chart(
            &format!("run-up cascade, {name}, F = {} N", opts.load_n),
            &data,
            if top > 0.0 { 4.0 * step / top } else { 1.0 },
        );
        let (svg, _) = render_svg(900, 900, |a| draw_line_chart(a, &chart, &Style::default()))
            .map_err(|e| e.to_string())?;
        write_svg(&dir.join("cascade.svg"), &svg)?;
    }
    if args.json {
        #[derive(Serialize)]
        struct Out<'a> {
            load_n: f64,
            grid: String,
            revolutions: f64,
            wall_s: f64,
            rows: &'a [CascadeRow],
        }
        let out = Out {
            load_n: opts.load_n,
            grid: format!("{}x{}", grid.n_theta, grid.n_z),
            revolutions: opts.revolutions,
            wall_s: wall,
            rows: &rows,
        };
        println!(
            "{}",
            serde_json::to_string(&out).map_err(|e| e.to_string())?
        );
        return Ok(());
    }
    if args.csv {
        println!("speed_rpm,journal,order,amplitude_m");
        for r in &rows {
            for (k, s) in r.spectra.iter().enumerate() {
                for (o, a) in s.orders.iter().zip(&s.amplitude_m) {
                    println!("{},{},{o},{a}", r.speed_rpm, rig.system.names[k]);
                }
            }
        }
        return Ok(());
    }
    println!(
        "run-up {}–{} rpm, {} speeds · F = {} N · grid {}x{} · {:.1} s wall",
        speeds[0],
        speeds[speeds.len() - 1],
        speeds.len(),
        opts.load_n,
        grid.n_theta,
        grid.n_z,
        wall
    );
    for r in &rows {
        let dom: Vec<String> = r
            .spectra
            .iter()
            .map(|s| match s.dominant() {
                Some(p) => format!("{:+.2}X", p.order),
                None => "–".into(),
            })
            .collect();
        let radius: Vec<String> = r
            .orbit_radius_m
            .iter()
            .zip(&rig.system.bearings)
            .map(|(m, b)| format!("{:.3}", m / b.clearance_m))
            .collect();
        println!(
            "{:>7.0} rpm  dominant {}  orbit/C {}",
            r.speed_rpm,
            dom.join(" "),
            radius.join(" ")
        );
    }
    Ok(())
}
