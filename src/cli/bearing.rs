//! `rotorlab bearing`: one journal bearing at a given journal position, or at the
//! equilibrium position for a given load (documented in docs/cli.md).

use clap::Args;
use rotorlab::film::{Bearing, Cavitation, FilmSolver, Grid, JournalState};
use serde::Serialize;

/// Arguments of `rotorlab bearing`.
#[derive(Args, Debug)]
pub struct BearingArgs {
    /// Journal diameter D, m.
    #[arg(long)]
    diameter_m: f64,
    /// Bearing length L, m.
    #[arg(long)]
    length_m: f64,
    /// Radial clearance C, m.
    #[arg(long)]
    clearance_m: f64,
    /// Dynamic viscosity μ, Pa·s.
    #[arg(long)]
    viscosity_pa_s: f64,
    /// Spin speed, rev/min (positive: rotation about +z).
    #[arg(long)]
    speed_rpm: f64,
    /// Eccentricity ratio ε (with --attitude-deg).
    #[arg(long, requires = "attitude_deg", conflicts_with_all = ["load_n", "load_angle_deg"])]
    eps: Option<f64>,
    /// Attitude φ of the eccentricity, degrees from +x towards +y (y down).
    #[arg(long, requires = "eps", allow_hyphen_values = true)]
    attitude_deg: Option<f64>,
    /// Load magnitude W carried by the film, N: solve the equilibrium position instead.
    #[arg(long, requires = "load_angle_deg")]
    load_n: Option<f64>,
    /// Direction of the load W, degrees from +x towards +y (90 = gravity).
    #[arg(long, requires = "load_n", allow_hyphen_values = true)]
    load_angle_deg: Option<f64>,
    /// Journal inclination γ, degrees.
    #[arg(long, default_value_t = 0.0, allow_hyphen_values = true)]
    tilt_deg: f64,
    /// Inclination azimuth α, degrees from +x towards +y.
    #[arg(long, default_value_t = 0.0, allow_hyphen_values = true)]
    tilt_azimuth_deg: f64,
    /// Reynolds grid NTHETAxNZ (N_θ even ≥ 12, N_z odd ≥ 5); default 72x15.
    #[arg(long)]
    grid: Option<String>,
    /// Cavitation model.
    #[arg(long, default_value = "half-sommerfeld", value_parser = ["half-sommerfeld", "reynolds"])]
    cavitation: String,
    /// Axial groove CENTRE_DEG:WIDTH_DEG (p = 0 there); repeatable.
    #[arg(long, allow_hyphen_values = true)]
    groove: Vec<String>,
    /// Print JSON.
    #[arg(long)]
    json: bool,
}

#[derive(Serialize)]
struct Output {
    eccentricity: f64,
    attitude_deg: f64,
    tilt_deg: f64,
    tilt_azimuth_deg: f64,
    sommerfeld: Option<f64>,
    force_n: [f64; 2],
    moment_nm: [f64; 2],
    load_n: f64,
    attitude_angle_deg: Option<f64>,
    pressure_max_pa: f64,
    pressure_max_theta_deg: f64,
    pressure_max_z_m: f64,
    film_min_m: f64,
    film_min_theta_deg: f64,
    film_min_z_m: f64,
    k: [[f64; 2]; 2],
    c: [[f64; 2]; 2],
    k_dimensionless: Option<[[f64; 2]; 2]>,
    c_dimensionless: Option<[[f64; 2]; 2]>,
    grid: String,
    cavitation: String,
    equilibrium_iterations: Option<usize>,
}

/// Runs the subcommand; returns the process exit code.
pub fn run(args: &BearingArgs) -> i32 {
    match compute(args) {
        Ok(out) => {
            if args.json {
                match serde_json::to_string_pretty(&out) {
                    Ok(text) => println!("{text}"),
                    Err(e) => {
                        eprintln!("error: {e}");
                        return 1;
                    }
                }
            } else {
                print_text(&out);
            }
            0
        }
        Err(message) => {
            eprintln!("error: {message}");
            1
        }
    }
}

fn compute(args: &BearingArgs) -> Result<Output, String> {
    use super::args as cli;
    let grid = match &args.grid {
        Some(text) => cli::grid(text)?,
        None => Grid::default(),
    };
    let cavitation: Cavitation = args.cavitation.parse().map_err(|e| format!("{e}"))?;
    let mut bearing = Bearing::new(
        args.diameter_m,
        args.length_m,
        args.clearance_m,
        args.viscosity_pa_s,
    )
    .map_err(|e| e.to_string())?
    .with_grid(grid)
    .with_cavitation(cavitation);
    for (centre, width) in cli::grooves(&args.groove)? {
        bearing = bearing.with_groove(centre.to_radians(), width.to_radians());
    }
    cli::speed("speed-rpm", args.speed_rpm)?;
    if !(args.tilt_deg.is_finite() && args.tilt_deg.abs() < 90.0) {
        return Err(format!(
            "--tilt-deg = {} is outside the allowed range (-90, 90)",
            rotorlab::limits::show(args.tilt_deg)
        ));
    }
    cli::angle("tilt-azimuth-deg", args.tilt_azimuth_deg)?;
    if let Some(eps) = args.eps {
        rotorlab::limits::check_eccentricity("--eps", eps).map_err(|e| e.to_string())?;
    }
    if let Some(a) = args.attitude_deg {
        cli::angle("attitude-deg", a)?;
    }
    if let Some(w) = args.load_n {
        cli::load("load-n", w)?;
    }
    if let Some(a) = args.load_angle_deg {
        cli::angle("load-angle-deg", a)?;
    }
    let omega = rotorlab::units::rpm_to_rad_s(args.speed_rpm);
    let mut solver = FilmSolver::new(&bearing).map_err(|e| e.to_string())?;
    let gamma = args.tilt_deg.to_radians();
    let alpha = args.tilt_azimuth_deg.to_radians();
    let tilt = JournalState::from_polar(0.0, 0.0, gamma, alpha);

    let (state, iterations) = match (
        args.eps,
        args.attitude_deg,
        args.load_n,
        args.load_angle_deg,
    ) {
        (Some(eps), Some(phi), None, None) => (
            JournalState::from_polar(eps, phi.to_radians(), gamma, alpha),
            None,
        ),
        (None, None, Some(w), Some(beta)) => {
            let b = beta.to_radians();
            let eq = solver
                .equilibrium([w * b.cos(), w * b.sin()], tilt.s_x, tilt.s_y, omega)
                .map_err(|e| e.to_string())?;
            (eq.state, Some(eq.iterations))
        }
        _ => {
            return Err(
                "give either --eps and --attitude-deg, or --load-n and --load-angle-deg".into(),
            )
        }
    };
    let (sol, co) = solver
        .coefficients(&state, omega)
        .map_err(|e| e.to_string())?;
    Ok(Output {
        eccentricity: sol.eccentricity,
        attitude_deg: sol.attitude_rad.to_degrees(),
        tilt_deg: sol.inclination_rad.to_degrees(),
        tilt_azimuth_deg: sol.inclination_azimuth_rad.to_degrees(),
        sommerfeld: sol.sommerfeld,
        force_n: sol.force_n,
        moment_nm: sol.moment_nm,
        load_n: sol.load_capacity_n,
        attitude_angle_deg: sol.attitude_angle_rad.map(f64::to_degrees),
        pressure_max_pa: sol.pressure_max_pa,
        pressure_max_theta_deg: sol.pressure_max_theta_rad.to_degrees(),
        pressure_max_z_m: sol.pressure_max_z_m,
        film_min_m: sol.film_min_m,
        film_min_theta_deg: sol.film_min_theta_rad.to_degrees(),
        film_min_z_m: sol.film_min_z_m,
        k: co.k,
        c: co.c,
        k_dimensionless: co.k_dimensionless,
        c_dimensionless: co.c_dimensionless,
        grid: format!("{}x{}", grid.n_theta, grid.n_z),
        cavitation: args.cavitation.clone(),
        equilibrium_iterations: iterations,
    })
}

fn print_text(o: &Output) {
    println!(
        "eccentricity {:.6}, attitude {:.3} deg, tilt {:.5} deg at {:.2} deg",
        o.eccentricity, o.attitude_deg, o.tilt_deg, o.tilt_azimuth_deg
    );
    println!(
        "force [{:.6e}, {:.6e}] N (|F| = {:.6e} N), moment [{:.6e}, {:.6e}] N m",
        o.force_n[0], o.force_n[1], o.load_n, o.moment_nm[0], o.moment_nm[1]
    );
    if let (Some(s), Some(psi)) = (o.sommerfeld, o.attitude_angle_deg) {
        println!(
            "Sommerfeld number {}, attitude angle to the load {psi:.3} deg",
            rotorlab::limits::Show(s)
        );
    }
    println!(
        "p_max {:.6e} Pa at theta {:.2} deg, z {:.5} m; h_min {:.6e} m at theta {:.2} deg, z {:.5} m",
        o.pressure_max_pa,
        o.pressure_max_theta_deg,
        o.pressure_max_z_m,
        o.film_min_m,
        o.film_min_theta_deg,
        o.film_min_z_m
    );
    println!(
        "K [N/m]   [[{:.6e}, {:.6e}], [{:.6e}, {:.6e}]]",
        o.k[0][0], o.k[0][1], o.k[1][0], o.k[1][1]
    );
    println!(
        "C [N s/m] [[{:.6e}, {:.6e}], [{:.6e}, {:.6e}]]",
        o.c[0][0], o.c[0][1], o.c[1][0], o.c[1][1]
    );
    if let (Some(k), Some(c)) = (o.k_dimensionless, o.c_dimensionless) {
        println!(
            "K C/W     [[{:.5}, {:.5}], [{:.5}, {:.5}]]",
            k[0][0], k[0][1], k[1][0], k[1][1]
        );
        println!(
            "C w C/W   [[{:.5}, {:.5}], [{:.5}, {:.5}]]",
            c[0][0], c[0][1], c[1][0], c[1][1]
        );
    }
    if let Some(n) = o.equilibrium_iterations {
        println!("equilibrium: {n} Newton iterations");
    }
}
