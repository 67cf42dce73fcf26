//! Command-line interface: one subcommand per analysis; each prints JSON with `--json`.

use clap::{Parser, Subcommand};

mod args;
mod bearing;
mod build_db;
mod campbell;
mod db;
mod dyn_common;
mod equilibrium;
mod export_ross;
mod import_ross;
mod modal;
mod study;
mod track;
mod transient;
mod unbalance;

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
    /// Print a coefficient database's grid, converged fraction and λ_RMS with its CI.
    DbInfo(db::DbInfoArgs),
    /// Build the load × speed coefficient database of a rig (or one shard of it).
    BuildDb(build_db::BuildDbArgs),
    /// Merge the shard files of a sharded database build.
    MergeDb(db::MergeDbArgs),
    /// Modal analysis at one speed with linear supports (docs/cli.md).
    Modal(modal::ModalArgs),
    /// Coupled shaft–oil-film equilibrium of all journals at one load and speed.
    Equilibrium(equilibrium::EquilibriumArgs),
    /// One journal bearing: film force, moments, p_max, h_min and the 8 coefficients.
    Bearing(bearing::BearingArgs),
    /// Campbell diagram at one end load: cMAC-tracked branches, critical speeds (docs/cli.md).
    Campbell(campbell::CampbellArgs),
    /// Synchronous branches continued over the end load: critical speeds, cMAC, participation.
    Track(track::TrackArgs),
    /// Unbalance response: amplitude and phase versus speed at chosen nodes.
    Unbalance(unbalance::UnbalanceArgs),
    /// Nonlinear transient on the Reynolds films: journal orbits, spectrum, run-up cascade.
    Transient(transient::TransientArgs),
    /// The paper's §3 study on the default rig: Markdown report with SVG figures.
    Study(study::StudyArgs),
    /// Convert a rotor saved by ROSS 2.x (`Rotor.save`) into a rotorlab model file.
    ImportRoss(import_ross::ImportRossArgs),
    /// Write a rotorlab model as a ROSS 2.x rotor file (`ross.Rotor.load`).
    ExportRoss(export_ross::ExportRossArgs),
}

/// Runs the CLI and returns the process exit code.
pub fn run() -> i32 {
    let cli = Cli::parse();
    match cli.command {
        Command::Info => {
            println!("rotorlab {}", rotorlab::VERSION);
            0
        }
        Command::DbInfo(args) => db::db_info(&args),
        Command::MergeDb(args) => db::merge_db(&args),
        Command::BuildDb(args) => build_db::run(&args),
        Command::Modal(args) => modal::run(args),
        Command::Bearing(args) => bearing::run(&args),
        Command::Equilibrium(args) => equilibrium::run(&args),
        Command::Campbell(args) => campbell::run(&args),
        Command::Track(args) => track::run(&args),
        Command::Unbalance(args) => unbalance::run(&args),
        Command::Study(args) => study::run(&args),
        Command::ImportRoss(args) => import_ross::run(&args),
        Command::ExportRoss(args) => export_ross::run(&args),
        Command::Transient(args) => transient::run(&args),
    }
}
