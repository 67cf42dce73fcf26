//! `rotorlab equilibrium`: the coupled shaft–oil-film equilibrium of all journals at one end
//! load and speed (docs/cli.md).

use std::path::PathBuf;

use clap::Args;
use serde::Serialize;

use rotorlab::equilibrium::{
    BearingState, NewtonOptions, NodeDeflection, PointOptions, Relaxation, Rig, DEFAULT_LAMBDA,
};

/// Arguments of `rotorlab equilibrium`.
#[derive(Args, Debug)]
pub struct EquilibriumArgs {
    /// Rotor model file (TOML, docs/model-format.md); the default rig without it.
    #[arg(long, value_name = "FILE.toml")]
    model: Option<PathBuf>,
    /// End load F (N), in the model's end-load direction.
    #[arg(long = "load-n", value_name = "F", allow_negative_numbers = true)]
    load_n: f64,
    /// Spin speed (rpm).
    #[arg(long = "speed-rpm", value_name = "N")]
    speed_rpm: f64,
    /// Weighting λ of the flexible-deformation index M_r (eq. 6).
    #[arg(long, default_value_t = DEFAULT_LAMBDA)]
    lambda: f64,
    /// Reynolds grid NθxNz of every journal (default: the film module's production grid).
    #[arg(long, value_name = "NTHETAxNZ")]
    grid: Option<String>,
    /// Relaxation factor of every Newton step, fixed (the paper's 0.4); without it the step
    /// starts at 0.4 and grows after successful steps.
    #[arg(long, value_name = "OMEGA")]
    fixed_relaxation: Option<f64>,
    /// Let the film moments act on the journal rotations (the paper's eq. 3 uses forces only).
    #[arg(long)]
    film_moments: bool,
    /// Print JSON instead of a table.
    #[arg(long)]
    json: bool,
}

#[derive(Serialize)]
struct BearingOut {
    name: String,
    z_m: f64,
    eccentricity: f64,
    attitude_deg: f64,
    inclination_deg: f64,
    inclination_azimuth_deg: f64,
    q_r: f64,
    m_r: f64,
    force_n: [f64; 2],
    moment_nm: [f64; 2],
    pressure_max_pa: f64,
    film_min_m: f64,
    k: [[f64; 2]; 2],
    c: [[f64; 2]; 2],
}

/// The JSON form of a [`BearingState`]: its names, angles in degrees.
impl From<&BearingState> for BearingOut {
    fn from(b: &BearingState) -> Self {
        BearingOut {
            name: b.name.clone(),
            z_m: b.z_m,
            eccentricity: b.eccentricity,
            attitude_deg: b.attitude_rad.to_degrees(),
            inclination_deg: b.inclination_rad.to_degrees(),
            inclination_azimuth_deg: b.inclination_azimuth_rad.to_degrees(),
            q_r: b.q_r,
            m_r: b.m_r,
            force_n: b.force_n,
            moment_nm: b.moment_nm,
            pressure_max_pa: b.pressure_max_pa,
            film_min_m: b.film_min_m,
            k: b.k,
            c: b.c,
        }
    }
}

#[derive(Serialize)]
struct DeflectionOut {
    z_m: f64,
    x_m: f64,
    y_m: f64,
    slope_x: f64,
    slope_y: f64,
}

impl From<&NodeDeflection> for DeflectionOut {
    fn from(d: &NodeDeflection) -> Self {
        DeflectionOut {
            z_m: d.z_m,
            x_m: d.x_m,
            y_m: d.y_m,
            slope_x: d.s_x,
            slope_y: d.s_y,
        }
    }
}

#[derive(Serialize)]
struct Output {
    model: String,
    load_n: f64,
    speed_rpm: f64,
    lambda: f64,
    converged: bool,
    iterations: usize,
    residual_rel: f64,
    residual_abs: f64,
    balance: [f64; 4],
    bearings: Vec<BearingOut>,
    deflection: Vec<DeflectionOut>,
}

fn fail(msg: impl std::fmt::Display) -> i32 {
    eprintln!("error: {msg}");
    1
}

/// Runs the subcommand; returns the exit code.
pub fn run(args: &EquilibriumArgs) -> i32 {
    let checked = (|| -> Result<_, String> {
        let model = super::args::read_model(args.model.as_deref())?;
        let grid = args.grid.as_deref().map(super::args::grid).transpose()?;
        super::args::lambda(args.lambda)?;
        super::args::load("load-n", args.load_n)?;
        super::args::speed("speed-rpm", args.speed_rpm)?;
        Ok((model, grid))
    })();
    let (model, grid) = match checked {
        Ok(x) => x,
        Err(e) => return fail(e),
    };
    let name = model.name.clone();
    let rig = match Rig::new(model, grid) {
        Ok(r) => r,
        Err(e) => return fail(e),
    };
    let mut newton = NewtonOptions {
        film_moments: args.film_moments,
        ..NewtonOptions::default()
    };
    if let Some(w) = args.fixed_relaxation {
        if !(w > 0.0 && w <= 1.0) {
            return fail("--fixed-relaxation must lie in (0, 1]");
        }
        newton.relaxation = Relaxation::fixed(w);
    }
    let opts = PointOptions {
        newton,
        lambda: args.lambda,
        ..PointOptions::default()
    };
    let mut films = match rig.films(args.speed_rpm) {
        Ok(f) => f,
        Err(e) => return fail(e),
    };
    let state = match rig.solve(&mut films, args.load_n, args.speed_rpm, None, &opts) {
        Ok(s) => s,
        Err(e) => return fail(e),
    };
    let out = Output {
        model: name,
        load_n: state.load_n,
        speed_rpm: state.speed_rpm,
        lambda: args.lambda,
        converged: state.converged,
        iterations: state.iterations,
        residual_rel: state.residual_rel,
        residual_abs: state.residual_abs,
        balance: state.balance,
        bearings: state.bearings.iter().map(BearingOut::from).collect(),
        deflection: state.deflection.iter().map(DeflectionOut::from).collect(),
    };
    if args.json {
        match serde_json::to_string_pretty(&out) {
            Ok(s) => println!("{s}"),
            Err(e) => return fail(e),
        }
    } else {
        println!(
            "{}: F = {} N, {} rpm — converged in {} iterations, r_rel = {:.2e}",
            out.model, out.load_n, out.speed_rpm, out.iterations, out.residual_rel
        );
        println!(
            "{:>4} {:>8} {:>9} {:>10} {:>8} {:>9} {:>11} {:>10} {:>11}",
            "", "ε", "φ (°)", "γ (°)", "α (°)", "M_r", "|F| (N)", "p_max MPa", "h_min µm"
        );
        for b in &out.bearings {
            println!(
                "{:>4} {:>8.4} {:>9.2} {:>10.5} {:>8.1} {:>9.4} {:>11.3} {:>10.3} {:>11.3}",
                b.name,
                b.eccentricity,
                b.attitude_deg,
                b.inclination_deg,
                b.inclination_azimuth_deg,
                b.m_r,
                b.force_n[0].hypot(b.force_n[1]),
                b.pressure_max_pa / 1e6,
                b.film_min_m * 1e6
            );
        }
    }
    0
}
