//! Options shared by `rotorlab campbell`, `track` and `unbalance` (docs/cli.md): the model,
//! the coefficient source (database file or live equilibria), the eigen-model, speed ranges.

use std::path::PathBuf;

use clap::Args;

use rotorlab::database::LookupTable;
use rotorlab::dynamics::{
    linspace, BranchOptions, CampbellOptions, CoefficientSource, DynamicModel, LiveSource,
    TableSource,
};
use rotorlab::equilibrium::{PointOptions, Rig};
use rotorlab::rotor::RotorModel;
use rotorlab::view::SESSION_CB_MODES;

/// Model, source and solver options.
#[derive(Args, Debug, Clone)]
pub struct DynArgs {
    /// Rotor model file (TOML); default: the built-in default rig.
    #[arg(long, value_name = "FILE.toml")]
    pub model: Option<PathBuf>,
    /// Coefficient database (.rldb) of this rig; without it every speed is a live coupled
    /// equilibrium (slow: ~10 ms per speed, warm-started along speed).
    #[arg(long, value_name = "FILE.rldb")]
    pub db: Option<PathBuf>,
    /// Refuse points outside the database grid instead of clamping them (clamped points are
    /// always flagged in the output).
    #[arg(long)]
    pub no_clamp: bool,
    /// Solve the full model instead of the Craig–Bampton reduction.
    #[arg(long)]
    pub full: bool,
    /// Fixed-interface modes of the Craig–Bampton reduction.
    #[arg(long, value_name = "N", default_value_t = SESSION_CB_MODES)]
    pub cb_modes: usize,
    /// Branches tracked (the lowest modes at the first speed).
    #[arg(long, value_name = "N", default_value_t = 8)]
    pub branches: usize,
    /// Print JSON instead of a table.
    #[arg(long)]
    pub json: bool,
}

/// Parses START:STOP:COUNT into COUNT equally spaced values.
pub fn parse_range(what: &str, spec: &str) -> Result<Vec<f64>, String> {
    let bad =
        || format!("--{what} must look like START:STOP:COUNT (e.g. 1000:8000:141), got `{spec}`");
    let parts: Vec<&str> = spec.split(':').collect();
    if parts.len() != 3 {
        return Err(bad());
    }
    let a: f64 = parts[0].trim().parse().map_err(|_| bad())?;
    let b: f64 = parts[1].trim().parse().map_err(|_| bad())?;
    let n: usize = parts[2].trim().parse().map_err(|_| bad())?;
    linspace(a, b, n).map_err(|e| format!("--{what}: {e}"))
}

/// Everything a dynamic command needs.
pub struct Setup {
    /// Model name (or file).
    pub model_name: String,
    /// The rig (assembly + films for live equilibria).
    pub rig: Rig,
    /// The eigen-model.
    pub model: DynamicModel,
    /// The database, if given.
    pub table: Option<LookupTable>,
    /// Campbell options.
    pub options: CampbellOptions,
    /// "full" or "craig-bampton (N modes, M coordinates)".
    pub method: String,
}

impl Setup {
    /// Reads the model and database and builds the eigen-model.
    pub fn new(a: &DynArgs) -> Result<Self, String> {
        let (model_name, rotor) = match &a.model {
            Some(p) => {
                let src = std::fs::read_to_string(p)
                    .map_err(|e| format!("cannot read {}: {e}", p.display()))?;
                let m =
                    RotorModel::from_toml_str(&src).map_err(|e| format!("{}: {e}", p.display()))?;
                (p.display().to_string(), m)
            }
            None => ("default rig".to_string(), RotorModel::default_rig()),
        };
        let rig = Rig::new(rotor, None).map_err(|e| e.to_string())?;
        let table = match &a.db {
            Some(p) => Some(
                crate::cli::db::read_database(p)?
                    .lookup_table()
                    .map_err(|e| format!("{}: {e}", p.display()))?,
            ),
            None => None,
        };
        let (model, method) = if a.full {
            (DynamicModel::full(&rig.assembly), "full".to_string())
        } else {
            let m = DynamicModel::craig_bampton(&rig.assembly, a.cb_modes, &[])
                .map_err(|e| e.to_string())?;
            let s = format!(
                "craig-bampton ({} modes, {} coordinates)",
                a.cb_modes,
                m.size()
            );
            (m, s)
        };
        Ok(Self {
            model_name,
            rig,
            model,
            table,
            options: CampbellOptions {
                branches: BranchOptions {
                    n_branches: a.branches.max(1),
                    ..BranchOptions::default()
                },
                ..CampbellOptions::default()
            },
            method,
        })
    }

    /// The coefficient source at end load `load_n`.
    pub fn source(
        &self,
        load_n: f64,
        clamp: bool,
    ) -> Result<Box<dyn CoefficientSource + '_>, String> {
        Ok(match &self.table {
            Some(t) => Box::new(
                TableSource::new(t, &self.rig.assembly, load_n, clamp)
                    .map_err(|e| e.to_string())?,
            ),
            None => Box::new(
                LiveSource::new(&self.rig, load_n, PointOptions::default())
                    .map_err(|e| e.to_string())?,
            ),
        })
    }

    /// "database FILE" or "live equilibrium".
    pub fn source_name(&self, a: &DynArgs) -> String {
        match &a.db {
            Some(p) => format!("database {}", p.display()),
            None => "live equilibrium".into(),
        }
    }
}
