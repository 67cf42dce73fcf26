//! Command-line interface: one subcommand per analysis; each prints JSON with `--json`.

use clap::{Parser, Subcommand};

mod bearing;

#[derive(Parser)]
#[command(
    name = "rotorlab",
    version,
    about = "Flexible multi-support journal-bearing rotor"
)]
struct Cli {
    #[command(subcommand)]
    command: Command,
}

#[derive(Subcommand)]
enum Command {
    /// Print the version and the build's capabilities.
    Info,
    /// One journal bearing: film force, moments, p_max, h_min and the 8 coefficients.
    Bearing(bearing::BearingArgs),
}

/// Runs the CLI and returns the process exit code.
pub fn run() -> i32 {
    let cli = Cli::parse();
    match cli.command {
        Command::Info => {
            println!("rotorlab {}", rotorlab::VERSION);
            0
        }
        Command::Bearing(args) => bearing::run(&args),
    }
}
