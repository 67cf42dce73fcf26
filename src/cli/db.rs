//! `rotorlab db-info` and `rotorlab merge-db`: inspect a coefficient database file and merge
//! the shard files of a sharded build (docs/cli.md).

use clap::Args;
use rotorlab::database::{
    merge, Database, DbError, LambdaRms, DEFAULT_BOOTSTRAP_SAMPLES, DEFAULT_BOOTSTRAP_SEED,
};
use serde::Serialize;
use std::path::{Path, PathBuf};

/// Arguments of `rotorlab db-info`.
#[derive(Args)]
pub struct DbInfoArgs {
    /// Database (or shard) file.
    file: PathBuf,
    /// Print JSON instead of text.
    #[arg(long)]
    json: bool,
    /// Bootstrap samples for the λ_RMS confidence interval.
    #[arg(long, default_value_t = DEFAULT_BOOTSTRAP_SAMPLES)]
    bootstrap: usize,
    /// Seed of the bootstrap's SplitMix64 stream.
    #[arg(long, default_value_t = DEFAULT_BOOTSTRAP_SEED)]
    seed: u64,
}

/// Arguments of `rotorlab merge-db`.
#[derive(Args)]
pub struct MergeDbArgs {
    /// Output database file.
    out: PathBuf,
    /// All shard files `0/n … (n−1)/n` of one build, in any order.
    #[arg(required = true)]
    shards: Vec<PathBuf>,
    /// Overwrite OUT if it exists.
    #[arg(long)]
    force: bool,
    /// Print JSON instead of text.
    #[arg(long)]
    json: bool,
}

/// Reads and decodes a database file; the error names the file.
pub(crate) fn read_database(path: &Path) -> Result<Database, String> {
    let bytes = read_bounded(path)?;
    Database::from_bytes(&bytes).map_err(|e| format!("{}: {e}", path.display()))
}

/// Reads a database file, refusing files larger than the largest database the limits allow
/// (docs/limits.md) before reading them into memory.
fn read_bounded(path: &Path) -> Result<Vec<u8>, String> {
    // Entries × (16 f64 + 1 flag) + cells × (f64 + u32 + flag) + header: 1 GiB is generous.
    const MAX_FILE_BYTES: u64 = 1 << 30;
    let len = std::fs::metadata(path)
        .map_err(|e| format!("{}: {e}", path.display()))?
        .len();
    if len > MAX_FILE_BYTES {
        return Err(format!(
            "{}: {len} bytes is larger than any database within docs/limits.md ({MAX_FILE_BYTES} bytes)",
            path.display()
        ));
    }
    std::fs::read(path).map_err(|e| format!("{}: {e}", path.display()))
}

/// Writes a database file atomically: to `<path>.tmp` in the same directory, flushed to
/// disk, then renamed over `path`, so that an interrupted write never leaves a partial file.
pub(crate) fn write_database(path: &Path, db: &Database) -> std::io::Result<()> {
    use std::io::Write;
    let mut tmp = path.as_os_str().to_owned();
    tmp.push(".tmp");
    let tmp = PathBuf::from(tmp);
    {
        let mut f = std::fs::File::create(&tmp)?;
        f.write_all(&db.to_bytes())?;
        f.sync_all()?;
    }
    std::fs::rename(&tmp, path)
}

#[derive(Serialize)]
struct AxisInfo {
    count: usize,
    min: f64,
    max: f64,
    /// The constant step if the axis is uniform (to 1e-9 relative), else null.
    step: Option<f64>,
    unit: &'static str,
}

fn axis_info(v: &[f64], unit: &'static str) -> AxisInfo {
    let (min, max) = (v[0], v[v.len() - 1]);
    let step = if v.len() > 1 {
        let h = (max - min) / (v.len() - 1) as f64;
        let uniform = v
            .windows(2)
            .all(|w| ((w[1] - w[0]) - h).abs() <= 1e-9 * h.abs().max(max.abs()));
        uniform.then_some(h)
    } else {
        None
    };
    AxisInfo {
        count: v.len(),
        min,
        max,
        step,
        unit,
    }
}

#[derive(Serialize)]
struct BearingInfo {
    name: String,
    valid_entries: usize,
    /// Largest γ over valid entries, degrees (null if none).
    max_gamma_deg: Option<f64>,
    /// Largest ε over valid entries (null if none).
    max_eps: Option<f64>,
}

#[derive(Serialize)]
struct DbInfo {
    file: String,
    bytes: usize,
    format_version: u32,
    fingerprint: String,
    description: String,
    shard: String,
    bearings: Vec<BearingInfo>,
    loads: AxisInfo,
    speeds: AxisInfo,
    states: usize,
    converged_states: usize,
    converged_fraction: f64,
    lambda_m_r: f64,
    lambda_rms: Option<LambdaRms>,
    lambda_rms_error: Option<String>,
    /// The first physically impossible converged entry (`Database::check_physical`), if any:
    /// such a database is refused where it meets a model.
    impossible_entry: Option<String>,
}

fn info(path: &Path, args: &DbInfoArgs) -> Result<DbInfo, String> {
    super::args::count(
        "bootstrap",
        args.bootstrap,
        rotorlab::limits::MAX_BOOTSTRAP_SAMPLES,
        "beyond ~10 000 samples the 95 % percentiles no longer move",
    )?;
    let bytes = read_bounded(path)?;
    let db = Database::from_bytes(&bytes).map_err(|e| format!("{}: {e}", path.display()))?;
    let max_over = |b: usize, f: &dyn Fn(&rotorlab::database::BearingRecord) -> f64| {
        db.cells()
            .filter(|(_, _, s)| s.is_valid(b))
            .map(|(_, _, s)| f(&s.bearings[b]))
            .reduce(f64::max)
    };
    let bearings = db
        .meta()
        .bearing_names
        .iter()
        .enumerate()
        .map(|(b, name)| BearingInfo {
            name: name.clone(),
            valid_entries: db.valid_entries(b),
            max_gamma_deg: max_over(b, &|r| r.inclination_rad.to_degrees()),
            max_eps: max_over(b, &|r| r.eccentricity),
        })
        .collect();
    let (lambda_rms, lambda_rms_error) = match db.lambda_rms(args.bootstrap, args.seed) {
        Ok(l) => (Some(l), None),
        Err(e) => (None, Some(e.to_string())),
    };
    Ok(DbInfo {
        file: path.display().to_string(),
        bytes: bytes.len(),
        format_version: rotorlab::database::FORMAT_VERSION,
        fingerprint: format!("{:016x}", db.meta().fingerprint),
        description: db.meta().description.clone(),
        shard: db.shard().to_string(),
        bearings,
        loads: axis_info(db.loads(), "N"),
        speeds: axis_info(db.speeds(), "rpm"),
        states: db.n_cells(),
        converged_states: db.converged_states(),
        converged_fraction: db.converged_fraction(),
        lambda_m_r: db.meta().lambda,
        lambda_rms,
        lambda_rms_error,
        impossible_entry: db.check_physical().err().map(|e| e.to_string()),
    })
}

fn axis_text(a: &AxisInfo) -> String {
    let step = a
        .step
        .map_or(", non-uniform".to_string(), |h| format!(", step {h}"));
    format!("{} values, {} … {} {}{step}", a.count, a.min, a.max, a.unit)
}

fn print_info(i: &DbInfo) {
    println!(
        "file             {} ({} bytes, format {})",
        i.file, i.bytes, i.format_version
    );
    println!("rig fingerprint  {}", i.fingerprint);
    if !i.description.is_empty() {
        println!("description      {}", i.description);
    }
    if i.shard != "0/1" {
        println!(
            "shard            {} (statistics over this shard's cells only)",
            i.shard
        );
    }
    println!("loads            {}", axis_text(&i.loads));
    println!("speeds           {}", axis_text(&i.speeds));
    println!(
        "states           {}, converged {} ({:.2} %)",
        i.states,
        i.converged_states,
        100.0 * i.converged_fraction
    );
    for b in &i.bearings {
        let g = b
            .max_gamma_deg
            .map_or("-".to_string(), |g| format!("{g:.5}°"));
        let e = b.max_eps.map_or("-".to_string(), |e| format!("{e:.4}"));
        println!(
            "bearing {:<8} valid entries {}, max ε {e}, max γ {g}",
            b.name, b.valid_entries
        );
    }
    println!("λ for M_r        {}", rotorlab::limits::Show(i.lambda_m_r));
    if let Some(e) = &i.impossible_entry {
        println!("warning          {e}; commands that use it with a model refuse it");
    }
    match (&i.lambda_rms, &i.lambda_rms_error) {
        (Some(l), _) => println!(
            "λ_RMS            {:.4} (95 % CI {:.4}–{:.4}; {}-sample cluster bootstrap over {} states, {} pairs, seed {:#x})",
            l.lambda, l.ci_low, l.ci_high, l.n_samples, l.n_states, l.n_pairs, l.seed
        ),
        (None, Some(e)) => println!("λ_RMS            {e}"),
        (None, None) => {}
    }
}

/// `rotorlab db-info FILE [--json] [--bootstrap N] [--seed S]`.
pub fn db_info(args: &DbInfoArgs) -> i32 {
    match info(&args.file, args) {
        Ok(i) => {
            if args.json {
                println!(
                    "{}",
                    serde_json::to_string_pretty(&i).expect("serialisable")
                );
            } else {
                print_info(&i);
            }
            0
        }
        Err(e) => {
            eprintln!("error: {e}");
            1
        }
    }
}

#[derive(Serialize)]
struct MergeInfo {
    out: String,
    shards: usize,
    bytes: usize,
    states: usize,
    converged_states: usize,
    converged_fraction: f64,
}

fn merge_files(args: &MergeDbArgs) -> Result<MergeInfo, String> {
    if args.out.exists() && !args.force {
        return Err(format!(
            "{} exists (use --force to overwrite)",
            args.out.display()
        ));
    }
    let shards = args
        .shards
        .iter()
        .map(|p| read_database(p))
        .collect::<Result<Vec<_>, _>>()?;
    let db = merge(&shards).map_err(|e: DbError| match &e {
        DbError::ShardMismatch { first, other, .. } => {
            let name = |k: &usize| {
                shards
                    .iter()
                    .position(|s| s.shard().index == *k)
                    .map_or(String::from("?"), |p| args.shards[p].display().to_string())
            };
            format!("{e} ({} vs {})", name(first), name(other))
        }
        _ => e.to_string(),
    })?;
    write_database(&args.out, &db).map_err(|e| format!("{}: {e}", args.out.display()))?;
    Ok(MergeInfo {
        out: args.out.display().to_string(),
        shards: shards.len(),
        bytes: db.to_bytes().len(),
        states: db.n_cells(),
        converged_states: db.converged_states(),
        converged_fraction: db.converged_fraction(),
    })
}

/// `rotorlab merge-db OUT SHARD... [--force] [--json]`.
pub fn merge_db(args: &MergeDbArgs) -> i32 {
    match merge_files(args) {
        Ok(m) => {
            if args.json {
                println!(
                    "{}",
                    serde_json::to_string_pretty(&m).expect("serialisable")
                );
            } else {
                println!(
                    "merged {} shards into {} ({} bytes): {} states, converged {} ({:.2} %)",
                    m.shards,
                    m.out,
                    m.bytes,
                    m.states,
                    m.converged_states,
                    100.0 * m.converged_fraction
                );
            }
            0
        }
        Err(e) => {
            eprintln!("error: {e}");
            1
        }
    }
}
