//! `rotorlab export-ross MODEL.toml --out ROTOR.toml`: a rotorlab model as a ROSS 2.x rotor
//! file (`ross.Rotor.load`), docs/cli.md.

use std::path::PathBuf;

use clap::Args;

use rotorlab::ross::export_ross;
use rotorlab::rotor::RotorModel;

/// Arguments of `rotorlab export-ross`.
#[derive(Args, Debug)]
pub struct ExportRossArgs {
    /// The rotorlab model file (docs/model-format.md).
    #[arg(value_name = "MODEL.toml")]
    input: PathBuf,
    /// Where to write the ROSS file (default: standard output).
    #[arg(long, value_name = "ROTOR.toml")]
    out: Option<PathBuf>,
}

/// Runs the subcommand; returns the process exit code.
pub fn run(args: &ExportRossArgs) -> i32 {
    match run_inner(args) {
        Ok(()) => 0,
        Err(msg) => {
            eprintln!("rotorlab export-ross: {msg}");
            2
        }
    }
}

fn run_inner(args: &ExportRossArgs) -> Result<(), String> {
    let src = std::fs::read_to_string(&args.input)
        .map_err(|e| format!("cannot read {}: {e}", args.input.display()))?;
    let model =
        RotorModel::from_toml_str(&src).map_err(|e| format!("{}: {e}", args.input.display()))?;
    let exported = export_ross(&model).map_err(|e| format!("{}: {e}", args.input.display()))?;
    for w in &exported.warnings {
        eprintln!("rotorlab export-ross: warning: {w}");
    }
    match &args.out {
        Some(p) => std::fs::write(p, &exported.toml)
            .map_err(|e| format!("cannot write {}: {e}", p.display())),
        None => {
            print!("{}", exported.toml);
            Ok(())
        }
    }
}
