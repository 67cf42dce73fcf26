//! `rotorlab modal`: modal analysis of a rotor model at one speed with linear supports
//! (docs/cli.md).

use std::path::PathBuf;

use clap::Args;
use serde::Serialize;

use rotorlab::rotor::{modal_analysis, Assembly, ModalMethod, SupportCoefficients, Whirl};

/// Arguments of `rotorlab modal`.
#[derive(Args, Debug)]
pub struct ModalArgs {
    /// Rotor model file (TOML, docs/model-format.md).
    #[arg(long, value_name = "FILE.toml")]
    model: PathBuf,
    /// Spin speed (rpm).
    #[arg(long = "speed-rpm", value_name = "N", allow_negative_numbers = true)]
    speed_rpm: f64,
    /// Report only the K lowest modes (default: all).
    #[arg(long, value_name = "K")]
    modes: Option<usize>,
    /// Print JSON instead of a table.
    #[arg(long)]
    json: bool,
    /// Replace every journal-bearing support by an isotropic linear spring of this
    /// stiffness (N/m). Journal coefficients come from the coupled equilibrium, which this
    /// command does not solve; without this option a model with journals is an error.
    #[arg(long, value_name = "N_PER_M")]
    journal_stiffness: Option<f64>,
    /// Damping (N s/m) of the springs replacing the journals (with --journal-stiffness).
    #[arg(long, value_name = "NS_PER_M", default_value_t = 0.0)]
    journal_damping: f64,
    /// Use the reduced solve (modal truncation onto N undamped modes plus support
    /// residual vectors) instead of the exact full state-space solve.
    #[arg(long, value_name = "N")]
    reduced: Option<usize>,
}

#[derive(Serialize)]
struct ModeOut {
    frequency_hz: f64,
    damping_ratio: f64,
    log_dec: Option<f64>,
    whirl: Whirl,
    rigid_body: bool,
    natural_frequency_hz: f64,
    forward_fraction: f64,
}

#[derive(Serialize)]
struct Output {
    model: String,
    speed_rpm: f64,
    n_dof: usize,
    method: String,
    modes: Vec<ModeOut>,
}

/// Runs the subcommand; returns the process exit code.
pub fn run(args: ModalArgs) -> i32 {
    match run_inner(&args) {
        Ok(()) => 0,
        Err(msg) => {
            eprintln!("rotorlab modal: {msg}");
            2
        }
    }
}

fn run_inner(args: &ModalArgs) -> Result<(), String> {
    super::args::speed("speed-rpm", args.speed_rpm)?;
    let model = super::args::read_model(Some(args.model.as_path()))?;
    let asm = Assembly::new(&model).map_err(|e| e.to_string())?;
    let extra: Vec<SupportCoefficients> = match (asm.journals.is_empty(), args.journal_stiffness) {
        (true, _) => Vec::new(),
        (false, Some(k)) => {
            if !(k.is_finite()
                && k >= 0.0
                && args.journal_damping.is_finite()
                && args.journal_damping >= 0.0)
            {
                return Err(
                    "--journal-stiffness and --journal-damping must be finite and ≥ 0".into(),
                );
            }
            asm.journals
                .iter()
                .map(|j| SupportCoefficients::isotropic(j.node, k, args.journal_damping))
                .collect()
        }
        (false, None) => {
            let names: Vec<&str> = asm.journals.iter().map(|j| j.name.as_str()).collect();
            return Err(format!(
                "the model has journal-bearing supports ({}) whose oil-film coefficients come from the coupled equilibrium, which `modal` does not solve; pass --journal-stiffness N_PER_M (and optionally --journal-damping) to replace them by isotropic linear springs",
                names.join(", ")
            ));
        }
    };
    let method = match args.reduced {
        None => ModalMethod::Full,
        Some(0) => return Err("--reduced needs at least 1 basis mode".into()),
        Some(n) => ModalMethod::Reduced {
            n_basis: super::args::count("reduced", n, rotorlab::limits::MAX_MODES, "")?,
        },
    };
    let speed = rotorlab::units::rpm_to_rad_s(args.speed_rpm);
    let result = modal_analysis(&asm, speed, &extra, method).map_err(|e| match e {
        rotorlab::rotor::RotorError::SupportTooStiff { .. } => format!("--journal-stiffness: {e}"),
        e => e.to_string(),
    })?;
    let mut modes: Vec<ModeOut> = result
        .modes
        .iter()
        .map(|m| ModeOut {
            frequency_hz: m.frequency_hz,
            damping_ratio: m.damping_ratio,
            log_dec: m.log_dec,
            whirl: m.whirl,
            rigid_body: m.rigid_body,
            natural_frequency_hz: m.natural_frequency_hz,
            forward_fraction: m.forward_fraction,
        })
        .collect();
    if let Some(k) = args.modes {
        modes.truncate(k);
    }
    let out = Output {
        model: model.name.clone(),
        speed_rpm: args.speed_rpm,
        n_dof: asm.n_dof(),
        method: match method {
            ModalMethod::Full => "full".into(),
            ModalMethod::Reduced { n_basis } => format!("reduced({n_basis})"),
        },
        modes,
    };
    if args.json {
        println!(
            "{}",
            serde_json::to_string_pretty(&out).map_err(|e| e.to_string())?
        );
    } else {
        println!(
            "{} — {} DOF, {} rpm, {} solve",
            if out.model.is_empty() {
                "rotor"
            } else {
                &out.model
            },
            out.n_dof,
            out.speed_rpm,
            out.method
        );
        println!(
            "{:>4} {:>12} {:>12} {:>10} {:>9}  whirl",
            "mode", "f (Hz)", "zeta", "log dec", "rpm 1X"
        );
        for (i, m) in out.modes.iter().enumerate() {
            let whirl = if m.rigid_body {
                "rigid body".to_string()
            } else {
                format!("{:?}", m.whirl).to_lowercase()
            };
            println!(
                "{:>4} {:>12.4} {:>12.4e} {:>10} {:>9.0}  {whirl}",
                i + 1,
                m.frequency_hz,
                m.damping_ratio,
                m.log_dec.map_or("-".to_string(), |d| format!("{d:.4}")),
                m.frequency_hz * 60.0,
            );
        }
    }
    Ok(())
}
