//! `rotorlab import-ross ROTOR.toml --out MODEL.toml`: a rotor saved by ROSS 2.x
//! (`Rotor.save`) as a rotorlab model file (docs/cli.md, docs/model-format.md "ROSS files").

use std::path::PathBuf;

use clap::Args;

use rotorlab::ross::import_ross;

/// Arguments of `rotorlab import-ross`.
#[derive(Args, Debug)]
pub struct ImportRossArgs {
    /// The ROSS rotor file (TOML written by `ross.Rotor.save`).
    #[arg(value_name = "ROTOR.toml")]
    input: PathBuf,
    /// Where to write the rotorlab model (default: standard output).
    #[arg(long, value_name = "MODEL.toml")]
    out: Option<PathBuf>,
}

/// Runs the subcommand; returns the process exit code.
pub fn run(args: &ImportRossArgs) -> i32 {
    match run_inner(args) {
        Ok(()) => 0,
        Err(msg) => {
            eprintln!("rotorlab import-ross: {msg}");
            2
        }
    }
}

fn run_inner(args: &ImportRossArgs) -> Result<(), String> {
    let src = std::fs::read_to_string(&args.input)
        .map_err(|e| format!("cannot read {}: {e}", args.input.display()))?;
    let stem = args
        .input
        .file_stem()
        .map_or("rotor".into(), |s| s.to_string_lossy().into_owned());
    let imported =
        import_ross(&src, &stem).map_err(|e| format!("{}: {e}", args.input.display()))?;
    let mut text = format!(
        "# Imported by rotorlab import-ross from {}\n",
        args.input.display()
    );
    for w in &imported.warnings {
        eprintln!("rotorlab import-ross: warning: {w}");
        text.push_str(&format!("# approximation: {w}\n"));
    }
    text.push('\n');
    text.push_str(&imported.model.to_toml_string());
    match &args.out {
        Some(p) => {
            std::fs::write(p, text).map_err(|e| format!("cannot write {}: {e}", p.display()))
        }
        None => {
            print!("{text}");
            Ok(())
        }
    }
}
