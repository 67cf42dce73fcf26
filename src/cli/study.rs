//! `rotorlab study`: the paper's §3 study on the default rig as a Markdown report with SVG
//! figures (docs/study/README.md).

use std::path::{Path, PathBuf};
use std::time::Instant;

use clap::Args;

use rotorlab::database::Database;
use rotorlab::equilibrium::Rig;
use rotorlab::study::{self, report, StudyOptions};

/// Arguments of `rotorlab study`.
#[derive(Args, Debug)]
pub struct StudyArgs {
    /// Output directory (README.md and the SVG figures are written there).
    #[arg(long, default_value = "docs/study")]
    out: PathBuf,
    /// Coarse grids (CI): 7 loads, 3 speeds, a 7 × 4 database, no recomputed film validation.
    #[arg(long)]
    quick: bool,
    /// Coefficient database of the default rig for λ_RMS, the converged fraction and the
    /// M_r ranges over speed. Default: www/data/default-rig.rldb if it exists (not with
    /// --quick); otherwise a database is built.
    #[arg(long, value_name = "FILE.rldb")]
    db: Option<PathBuf>,
    /// Machine description written into the report next to the run time.
    #[arg(long, default_value = "")]
    machine: String,
}

fn fail(msg: impl std::fmt::Display) -> i32 {
    eprintln!("error: {msg}");
    1
}

fn load_db(path: &Path, rig: &Rig) -> Result<Database, String> {
    let db = super::db::read_database(path)?;
    rotorlab::database::check_model(&db, &rig.model, false)
        .map_err(|e| format!("{}: {e}", path.display()))?;
    Ok(db)
}

/// Runs the subcommand; returns the exit code.
pub fn run(args: &StudyArgs) -> i32 {
    let t0 = Instant::now();
    let rig = match Rig::default_rig() {
        Ok(r) => r,
        Err(e) => return fail(e),
    };
    let opts = if args.quick {
        StudyOptions::quick()
    } else {
        StudyOptions::full()
    };
    let shipped = PathBuf::from("www/data/default-rig.rldb");
    let db_path = match &args.db {
        Some(p) => Some(p.clone()),
        None if !args.quick && shipped.exists() => Some(shipped),
        None => None,
    };
    let db = match &db_path {
        Some(p) => match load_db(p, &rig) {
            Ok(db) => Some((db, format!("`{}`", p.display()))),
            // An explicit --db must fit; the default file is skipped (and a database built)
            // when it does not.
            Err(e) if args.db.is_some() => return fail(e),
            Err(e) => {
                eprintln!("warning: {e}; building the database instead");
                None
            }
        },
        None => None,
    };
    let mut progress = |msg: &str| {
        eprintln!("[{:6.1} s] {msg}", t0.elapsed().as_secs_f64());
    };
    let result = study::run(
        &rig,
        db.as_ref().map(|(d, s)| (d, s.as_str())),
        &opts,
        &mut progress,
    );
    let st = match result {
        Ok(s) => s,
        Err(e) => return fail(e),
    };
    let elapsed = t0.elapsed().as_secs_f64();
    let mut command = String::from("rotorlab study");
    if args.quick {
        command.push_str(" --quick");
    }
    command.push_str(&format!(" --out {}", args.out.display()));
    if let Some(p) = &args.db {
        command.push_str(&format!(" --db {}", p.display()));
    }
    let info = report::RunInfo {
        command,
        elapsed_s: Some(elapsed),
        machine: args.machine.clone(),
    };
    let rep = match report::render(&st, &info) {
        Ok(r) => r,
        Err(e) => return fail(e),
    };
    if let Err(e) = std::fs::create_dir_all(&args.out) {
        return fail(format_args!("{}: {e}", args.out.display()));
    }
    for f in &rep.figures {
        let p = args.out.join(&f.file_name);
        if let Err(e) = std::fs::write(&p, &f.svg) {
            return fail(format_args!("{}: {e}", p.display()));
        }
    }
    let readme = args.out.join("README.md");
    if let Err(e) = std::fs::write(&readme, &rep.markdown) {
        return fail(format_args!("{}: {e}", readme.display()));
    }
    eprintln!(
        "wrote {} and {} figures in {:.1} s",
        readme.display(),
        rep.figures.len(),
        elapsed
    );
    0
}
