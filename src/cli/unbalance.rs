//! `rotorlab unbalance`: steady-state unbalance response (amplitude and phase versus speed,
//! the Bode diagram) at chosen nodes, and the orbits at one speed; JSON, CSV and SVG
//! (docs/cli.md).

use clap::Args;
use serde::Serialize;

use super::dyn_common::{parse_speeds, DynArgs, Setup};
use std::path::PathBuf;

use rotorlab::dynamics::{
    orbit, rpm_to_rad_s, unbalance_response, DynamicModel, Orbit, Unbalance, UnbalanceResponse,
};
use rotorlab::plot::svg::render_svg;
use rotorlab::plot::{draw_line_chart, LineChartData, Series, SeriesKind, Style};
use rotorlab::rotor::Complex64;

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
    /// Speeds START:STOP:COUNT, in `--speed-unit` (default rpm).
    #[arg(long, value_name = "A:B:N", default_value = "1000:8000:141")]
    speeds: String,
    /// Unbalance NODE:U:PHASE — node index, U = m·e (kg·m), angular position (degrees);
    /// repeatable. Default: 1e-5 kg·m at 0° on every disk.
    #[arg(long = "unbalance", value_name = "NODE:U:DEG")]
    unbalances: Vec<String>,
    /// Nodes to report (comma-separated). Default: every journal and disk node.
    #[arg(long, value_name = "N,N,…", value_delimiter = ',')]
    nodes: Vec<usize>,
    /// Also the orbits (semi-axes, whirl sense, one revolution of points) at this speed,
    /// in `--speed-unit`.
    #[arg(long, value_name = "S")]
    orbit_speed: Option<f64>,
    /// Write the Bode table (one row per speed and node) as CSV to this file.
    #[arg(long, value_name = "FILE.csv")]
    csv: Option<PathBuf>,
    /// Write SVG plots into this directory: bode-amplitude.svg, bode-phase.svg and, with
    /// --orbit-speed, orbits.svg.
    #[arg(long, value_name = "DIR")]
    svg_dir: Option<PathBuf>,
}

#[derive(Serialize)]
struct Output<'a> {
    model: String,
    source: String,
    method: String,
    load_n: f64,
    #[serde(flatten)]
    response: &'a UnbalanceResponse,
    orbit_speed_rpm: Option<f64>,
    orbits: &'a [Orbit],
    /// Speeds (rpm) at which a support table was extrapolated.
    extrapolated_rpm: Vec<f64>,
}

/// The Bode table: speed (rpm, rad/s), node, |X|, arg X, |Y|, arg Y, orbit semi-axes.
fn bode_csv(r: &UnbalanceResponse) -> String {
    let mut s = String::from(
        "speed_rpm,speed_rad_s,node,x_amp_m,x_phase_deg,y_amp_m,y_phase_deg,major_m,minor_m\n",
    );
    for (k, &w) in r.speeds_rpm.iter().enumerate() {
        for n in &r.nodes {
            s.push_str(&format!(
                "{w},{},{},{:e},{},{:e},{},{:e},{:e}\n",
                rpm_to_rad_s(w),
                n.node,
                n.x_amp_m[k],
                n.x_phase_deg[k],
                n.y_amp_m[k],
                n.y_phase_deg[k],
                n.major_m[k],
                (n.forward_m[k] - n.backward_m[k]).abs()
            ));
        }
    }
    s
}

fn write_svg(dir: &std::path::Path, name: &str, data: &LineChartData) -> Result<(), String> {
    let (svg, _) = render_svg(900, 560, |area| {
        draw_line_chart(area, data, &Style::default())
    })
    .map_err(|e| format!("{name}: {e}"))?;
    let p = dir.join(name);
    std::fs::write(&p, svg).map_err(|e| format!("cannot write {}: {e}", p.display()))
}

/// bode-amplitude.svg (log |X|, |Y|), bode-phase.svg and orbits.svg.
fn plots(
    dir: &std::path::Path,
    r: &UnbalanceResponse,
    orbits: &[Orbit],
    at: Option<f64>,
) -> Result<(), String> {
    std::fs::create_dir_all(dir).map_err(|e| format!("cannot create {}: {e}", dir.display()))?;
    let per_node = |amplitude: bool| {
        let mut out = Vec::new();
        for n in &r.nodes {
            let (x, y) = if amplitude {
                (&n.x_amp_m, &n.y_amp_m)
            } else {
                (&n.x_phase_deg, &n.y_phase_deg)
            };
            for (axis, v, kind) in [("x", x, SeriesKind::Line), ("y", y, SeriesKind::Dashed)] {
                out.push(Series {
                    label: format!("node {} {axis}", n.node),
                    points: r
                        .speeds_rpm
                        .iter()
                        .copied()
                        .zip(v.iter().copied())
                        .collect(),
                    kind,
                });
            }
        }
        out
    };
    let amp = LineChartData {
        title: "unbalance response: amplitude".into(),
        x_label: "speed (rpm)".into(),
        y_label: "amplitude (m)".into(),
        series: per_node(true),
        markers: Vec::new(),
        log_y: true,
        y_from_zero: false,
    };
    write_svg(dir, "bode-amplitude.svg", &amp)?;
    let phase = LineChartData {
        title: "unbalance response: phase".into(),
        y_label: "phase (degrees)".into(),
        series: per_node(false),
        log_y: false,
        ..amp
    };
    write_svg(dir, "bode-phase.svg", &phase)?;
    if let Some(at) = at {
        let data = LineChartData {
            title: format!("orbits at {at:.0} rpm"),
            x_label: "x (m)".into(),
            y_label: "y (m, down)".into(),
            series: orbits
                .iter()
                .map(|o| Series {
                    label: format!("node {} ({:?})", o.node, o.whirl).to_lowercase(),
                    points: o
                        .points
                        .iter()
                        .copied()
                        .chain(o.points.first().copied())
                        .collect(),
                    kind: SeriesKind::Line,
                })
                .collect(),
            markers: Vec::new(),
            log_y: false,
            y_from_zero: false,
        };
        write_svg(dir, "orbits.svg", &data)?;
    }
    Ok(())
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
    let speeds = parse_speeds(&args.common, &args.speeds)?;
    let mut setup = Setup::new(&args.common)?;
    // The forced response always uses the full model: the unbalance acts at interior (disk)
    // nodes, which the reduced basis represents only approximately, and it is one complex
    // solve per speed (no eigen-solve), so the reduction buys little.
    setup.model = DynamicModel::full(&setup.asm);
    setup.method = "full".into();
    let unbalances: Vec<Unbalance> = if args.unbalances.is_empty() {
        setup
            .rotor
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
            .rotor
            .supports
            .iter()
            .map(|s| s.node)
            .chain(setup.rotor.disks.iter().map(|d| d.node))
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
    let orbit_rpm = args.orbit_speed.map(|s| args.common.speed_unit.to_rpm(s));
    let orbits: Vec<Orbit> = match orbit_rpm {
        None => Vec::new(),
        Some(s) => {
            let one = unbalance_response(&setup.model, src.as_mut(), &[s], &unbalances, &nodes)
                .map_err(|e| format!("--orbit-speed: {e}"))?;
            one.nodes
                .iter()
                .map(|n| {
                    let c = |a: f64, p: f64| Complex64::from_polar(a, p.to_radians());
                    orbit(
                        n.node,
                        c(n.x_amp_m[0], n.x_phase_deg[0]),
                        c(n.y_amp_m[0], n.y_phase_deg[0]),
                        72,
                    )
                })
                .collect()
        }
    };
    let extrapolated =
        super::dyn_common::extrapolated_rpm(&setup.asm, speeds.iter().copied().chain(orbit_rpm));
    if let Some(p) = &args.csv {
        std::fs::write(p, bode_csv(&r))
            .map_err(|e| format!("cannot write {}: {e}", p.display()))?;
    }
    if let Some(d) = &args.svg_dir {
        plots(d, &r, &orbits, orbit_rpm)?;
    }
    if args.common.json {
        let out = Output {
            model: setup.model_name.clone(),
            source: setup.source_name(&args.common),
            method: setup.method.clone(),
            load_n: args.load_n,
            response: &r,
            orbit_speed_rpm: orbit_rpm,
            orbits: &orbits,
            extrapolated_rpm: extrapolated,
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
            n.node, setup.asm.node_z[n.node], peak, r.speeds_rpm[i]
        );
    }
    for o in &orbits {
        println!(
            "orbit node {:>3} at {:.0} rpm: semi-axes {:.3e} / {:.3e} m, major axis at {:.1}°, {:?} whirl",
            o.node,
            orbit_rpm.unwrap_or(0.0),
            o.major_m,
            o.minor_m,
            o.major_angle_deg,
            o.whirl
        );
    }
    if !extrapolated.is_empty() {
        println!(
            "note: support tables extrapolated beyond their speeds at {} speeds",
            extrapolated.len()
        );
    }
    Ok(())
}
