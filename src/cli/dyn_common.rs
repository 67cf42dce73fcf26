//! Options shared by `rotorlab campbell`, `track` and `unbalance` (docs/cli.md): the model,
//! the coefficient source (database file or live equilibria for journal models; the linear
//! supports alone for models without journals), the eigen-model, speed ranges and their
//! unit.

use std::path::PathBuf;

use clap::{Args, ValueEnum};

use rotorlab::database::{check_model, LookupTable};
use rotorlab::dynamics::{
    rpm_to_rad_s, BranchOptions, CampbellOptions, CoefficientSource, DynamicModel, LiveSource,
    TableSource, WithSupportTables,
};
use rotorlab::equilibrium::{PointOptions, Rig};
use rotorlab::limits::MAX_MODES;
use rotorlab::rotor::{Assembly, RotorModel};
use rotorlab::view::SESSION_CB_MODES;

/// Unit of `--speeds`.
#[derive(ValueEnum, Debug, Clone, Copy, PartialEq, Eq)]
pub enum SpeedUnit {
    /// Revolutions per minute.
    Rpm,
    /// Radians per second.
    #[value(name = "rad/s")]
    RadS,
}

impl SpeedUnit {
    /// A speed in this unit → rpm.
    pub fn to_rpm(self, v: f64) -> f64 {
        match self {
            Self::Rpm => v,
            Self::RadS => v * 60.0 / std::f64::consts::TAU,
        }
    }
}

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
    /// Unit of the `--speeds` range: rpm or rad/s (outputs give rpm, and rad/s beside it).
    #[arg(long, value_name = "UNIT", value_enum, default_value = "rpm")]
    pub speed_unit: SpeedUnit,
    /// Use a --db whose rig fingerprint differs from the model's (for experts: e.g. a model
    /// file edited in a way that does not change the bearings). Bearing names must still match.
    #[arg(long)]
    pub ignore_fingerprint: bool,
    /// Print JSON instead of a table.
    #[arg(long)]
    pub json: bool,
}

/// Parses `--loads`/`--speeds` START:STOP:COUNT into COUNT equally spaced values, checked
/// before allocation (see [`super::args::parse_range`]).
pub fn parse_range(what: &str, spec: &str) -> Result<Vec<f64>, String> {
    use super::args::Quantity;
    match what {
        "loads" => super::args::parse_range(what, spec, Quantity::Load, "0:30:31"),
        _ => super::args::parse_range(what, spec, Quantity::Speed, "1000:8000:141"),
    }
}

/// `--speeds` START:STOP:COUNT in `--speed-unit`, as rpm; the ends are checked against
/// the speed limit again in rpm (a rad/s value is 60/2π times smaller).
pub fn parse_speeds(a: &DynArgs, spec: &str) -> Result<Vec<f64>, String> {
    let rpm: Vec<f64> = parse_range("speeds", spec)?
        .into_iter()
        .map(|v| a.speed_unit.to_rpm(v))
        .collect();
    for end in [rpm.first(), rpm.last()].into_iter().flatten() {
        super::args::speed("speeds (in rpm)", *end)?;
    }
    Ok(rpm)
}

/// The speeds (rpm) at which some tabulated support of `asm` is extrapolated.
pub fn extrapolated_rpm(asm: &Assembly, speeds_rpm: impl IntoIterator<Item = f64>) -> Vec<f64> {
    speeds_rpm
        .into_iter()
        .filter(|&s| asm.tabulated_at(rpm_to_rad_s(s)).1)
        .collect()
}

/// Everything a dynamic command needs.
pub struct Setup {
    /// Model name (or file).
    pub model_name: String,
    /// The rotor model.
    pub rotor: RotorModel,
    /// Its assembly.
    pub asm: Assembly,
    /// The journal rig (assembly + films for live equilibria); `None` for a model without
    /// journal bearings, whose supports are all linear (constant, tabulated or pinned).
    pub rig: Option<Rig>,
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
        let rotor = super::args::read_model(a.model.as_deref())?;
        let model_name = a
            .model
            .as_ref()
            .map_or("default rig".to_string(), |p| p.display().to_string());
        let hint = "the default is enough for the lowest modes";
        super::args::count("cb-modes", a.cb_modes, MAX_MODES, hint)?;
        super::args::count("branches", a.branches, MAX_MODES, hint)?;
        let asm = Assembly::new(&rotor).map_err(|e| e.to_string())?;
        let rig = if asm.journals.is_empty() {
            if a.db.is_some() {
                return Err("--db: the model has no journal bearings (its linear supports need no coefficient database)".into());
            }
            None
        } else {
            Some(Rig::new(rotor.clone(), None).map_err(|e| e.to_string())?)
        };
        let table = match &a.db {
            Some(p) => {
                let db = crate::cli::db::read_database(p)?;
                check_model(&db, &rotor, a.ignore_fingerprint)
                    .map_err(|e| format!("{}: {e}", p.display()))?;
                Some(
                    db.lookup_table()
                        .map_err(|e| format!("{}: {e}", p.display()))?,
                )
            }
            None => None,
        };
        let (model, method) = if a.full {
            (DynamicModel::full(&asm), "full".to_string())
        } else {
            let m =
                DynamicModel::craig_bampton(&asm, a.cb_modes, &[]).map_err(|e| e.to_string())?;
            let s = format!(
                "craig-bampton ({} modes, {} coordinates)",
                a.cb_modes,
                m.size()
            );
            (m, s)
        };
        Ok(Self {
            model_name,
            rotor,
            asm,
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
        let load_n = super::args::load("load-n", load_n)?;
        let Some(rig) = &self.rig else {
            return Ok(Box::new(WithSupportTables::linear(&self.asm)));
        };
        Ok(match &self.table {
            Some(t) => Box::new(
                TableSource::new(t, &rig.assembly, load_n, clamp).map_err(|e| e.to_string())?,
            ),
            None => Box::new(
                LiveSource::new(rig, load_n, PointOptions::default()).map_err(|e| e.to_string())?,
            ),
        })
    }

    /// "database FILE", "live equilibrium" or "linear supports".
    pub fn source_name(&self, a: &DynArgs) -> String {
        match (&self.rig, &a.db) {
            (None, _) => "linear supports".into(),
            (Some(_), Some(p)) => format!("database {}", p.display()),
            (Some(_), None) => "live equilibrium".into(),
        }
    }
}
