//! Steady runs and run-ups on a rig: the coupled static equilibrium at (F, Ω), the reduced
//! model around it, unbalance (and optionally a kick), a number of revolutions, and the
//! spectra of the last revolutions; a run-up is a sequence of such steady runs (a cascade).

use serde::Serialize;

use super::error::{invalid, TransientError};
use super::integrator::{Counters, IntegratorOptions, Kick, Simulation};
use super::model::{TransientModel, DEFAULT_MODES};
use super::spectrum::{orbit_spectrum, Spectrum};
use super::trace::Trace;
use crate::dynamics::Unbalance;
use crate::equilibrium::{EquilibriumState, PointOptions, Rig};

/// What to run at one operating point.
#[derive(Debug, Clone, PartialEq)]
pub struct RunOptions {
    /// End load F, N.
    pub load_n: f64,
    /// Unbalances (node, U = m·e, β); may be empty.
    pub unbalances: Vec<Unbalance>,
    /// Revolutions to integrate.
    pub revolutions: f64,
    /// The spectrum uses the last this many whole revolutions (clamped to the run).
    pub spectrum_revolutions: usize,
    /// Highest |order| of the spectra.
    pub max_order: f64,
    /// A kick at t = 0 (after the unbalance is switched on).
    pub kick: Option<Kick>,
    /// Fixed-interface modes of the reduction.
    pub n_modes: usize,
    /// Film moments load the section rotations (and the static state balances them).
    pub film_moments: bool,
    /// The time integration.
    pub integrator: IntegratorOptions,
}

impl Default for RunOptions {
    fn default() -> Self {
        Self {
            load_n: 0.0,
            unbalances: Vec::new(),
            revolutions: 40.0,
            spectrum_revolutions: 16,
            max_order: 2.0,
            kick: None,
            n_modes: DEFAULT_MODES,
            film_moments: true,
            integrator: IntegratorOptions::default(),
        }
    }
}

/// An unbalance U = `mass_radius_kg_m` on every disk, their angles spread evenly
/// (0°, 120°, 240° for three disks) — the default forcing of the CLI and the page.
pub fn disk_unbalances(disks: &[crate::rotor::Disk], mass_radius_kg_m: f64) -> Vec<Unbalance> {
    let n = disks.len().max(1) as f64;
    disks
        .iter()
        .enumerate()
        .map(|(k, d)| Unbalance {
            node: d.node,
            mass_radius_kg_m,
            phase_deg: 360.0 * k as f64 / n,
        })
        .collect()
}

/// The result of one steady run.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct SteadyRun {
    /// Speed, rpm.
    pub speed_rpm: f64,
    /// End load, N.
    pub load_n: f64,
    /// The static state the run started from.
    #[serde(skip)]
    pub equilibrium: EquilibriumState,
    /// Static eccentricity ratio of each journal.
    pub static_eccentricity: Vec<f64>,
    /// The recorded history (every step).
    pub trace: Trace,
    /// Full spectrum of each journal orbit over the last revolutions (journal order).
    pub journal_spectra: Vec<Spectrum>,
    /// Full spectrum of each disk orbit over the last revolutions (disk order).
    pub disk_spectra: Vec<Spectrum>,
    /// Smallest h_min/C of each journal over the whole run.
    pub h_min: Vec<f64>,
    /// Work done.
    pub counters: Counters,
}

impl SteadyRun {
    /// The dominant order over all journals (the largest peak of any journal spectrum).
    pub fn dominant_order(&self) -> Option<f64> {
        self.journal_spectra
            .iter()
            .filter_map(|s| s.dominant())
            .max_by(|a, b| a.amplitude_m.total_cmp(&b.amplitude_m))
            .map(|p| p.order)
    }
}

/// The coupled static equilibrium the transient starts from (film moments as `film_moments`),
/// warm-started from `warm` when given.
pub fn static_state(
    rig: &Rig,
    load_n: f64,
    speed_rpm: f64,
    film_moments: bool,
    warm: Option<&EquilibriumState>,
) -> Result<EquilibriumState, TransientError> {
    let mut films = rig
        .films(speed_rpm)
        .map_err(|source| TransientError::Equilibrium {
            speed_rpm,
            load_n,
            source,
        })?;
    let mut opts = PointOptions::default();
    opts.newton.film_moments = film_moments;
    rig.solve_continued(&mut films, load_n, speed_rpm, warm, &opts)
        .map_err(|source| TransientError::Equilibrium {
            speed_rpm,
            load_n,
            source,
        })
}

/// A steady run at `speed_rpm`: static state (warm-started from `warm`), reduced model,
/// `opts.revolutions` revolutions, spectra of the last `opts.spectrum_revolutions`.
/// `progress(fraction)` may stop the run early by returning `false`.
pub fn steady_run(
    rig: &Rig,
    speed_rpm: f64,
    opts: &RunOptions,
    warm: Option<&EquilibriumState>,
    progress: &mut dyn FnMut(f64) -> bool,
) -> Result<SteadyRun, TransientError> {
    if !(opts.revolutions.is_finite() && opts.revolutions > 0.0) {
        return Err(invalid(
            "revolutions",
            format!("{} must be > 0", opts.revolutions),
        ));
    }
    let eq = static_state(rig, opts.load_n, speed_rpm, opts.film_moments, warm)?;
    let model = TransientModel::on_films(rig, &eq, opts.n_modes, opts.film_moments)?;
    let mut sim = Simulation::new(model, speed_rpm, &opts.unbalances, opts.integrator)?;
    if let Some(k) = &opts.kick {
        sim.kick(k)?;
    }
    sim.advance(opts.revolutions, progress)?;
    Ok(summarise(&sim, eq, opts))
}

fn summarise(sim: &Simulation, equilibrium: EquilibriumState, opts: &RunOptions) -> SteadyRun {
    let per_rev = opts.integrator.steps_per_revolution;
    let trace = sim.trace().clone();
    let keep = opts.spectrum_revolutions.max(1) * per_rev;
    let speed = trace.speed_rpm;
    let spectrum = |x: &[f64], y: &[f64]| {
        let s = x.len().saturating_sub(keep);
        orbit_spectrum(&x[s..], &y[s..], per_rev, opts.max_order, speed)
    };
    SteadyRun {
        speed_rpm: speed,
        load_n: opts.load_n,
        static_eccentricity: equilibrium
            .bearings
            .iter()
            .map(|b| b.eccentricity)
            .collect(),
        equilibrium,
        journal_spectra: trace
            .journals
            .iter()
            .map(|j| spectrum(&j.x_m, &j.y_m))
            .collect(),
        disk_spectra: trace
            .disks
            .iter()
            .map(|d| spectrum(&d.x_m, &d.y_m))
            .collect(),
        h_min: trace
            .journals
            .iter()
            .map(|j| j.h_min.iter().fold(f64::INFINITY, |m, &h| m.min(h)))
            .collect(),
        counters: sim.counters(),
        trace,
    }
}

/// One speed of a run-up cascade.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct CascadeRow {
    /// Speed, rpm.
    pub speed_rpm: f64,
    /// Per journal: the full spectrum of the last revolutions.
    pub spectra: Vec<Spectrum>,
    /// Smallest h_min/C of each journal.
    pub h_min: Vec<f64>,
    /// Largest orbit radius |z − mean| of each journal over the last revolutions, m.
    pub orbit_radius_m: Vec<f64>,
}

impl CascadeRow {
    /// The row of a steady run (its trace is dropped).
    pub fn of(run: &SteadyRun, spectrum_samples: usize) -> Self {
        Self {
            speed_rpm: run.speed_rpm,
            spectra: run.journal_spectra.clone(),
            h_min: run.h_min.clone(),
            orbit_radius_m: run
                .trace
                .journals
                .iter()
                .map(|j| orbit_radius(&j.x_m, &j.y_m, spectrum_samples))
                .collect(),
        }
    }
}

/// Largest distance from the mean centre over the last `n` samples, m.
pub fn orbit_radius(x: &[f64], y: &[f64], n: usize) -> f64 {
    let s = x.len().saturating_sub(n);
    let (x, y) = (&x[s..], &y[s..]);
    if x.is_empty() {
        return 0.0;
    }
    let mx = x.iter().sum::<f64>() / x.len() as f64;
    let my = y.iter().sum::<f64>() / y.len() as f64;
    x.iter()
        .zip(y)
        .map(|(a, b)| (a - mx).hypot(b - my))
        .fold(0.0, f64::max)
}

/// A run-up as a sequence of steady runs at `speeds_rpm`, each from its own static state
/// (warm-started from the previous speed's). `progress(done, total)` after each speed.
pub fn run_up(
    rig: &Rig,
    speeds_rpm: &[f64],
    opts: &RunOptions,
    progress: &mut dyn FnMut(usize, usize),
) -> Result<Vec<CascadeRow>, TransientError> {
    if speeds_rpm.is_empty() {
        return Err(invalid("speeds", "none given"));
    }
    let samples = opts.spectrum_revolutions.max(1) * opts.integrator.steps_per_revolution;
    let mut rows = Vec::with_capacity(speeds_rpm.len());
    let mut warm: Option<EquilibriumState> = None;
    for (k, &s) in speeds_rpm.iter().enumerate() {
        let run = steady_run(rig, s, opts, warm.as_ref(), &mut |_| true)?;
        rows.push(CascadeRow::of(&run, samples));
        warm = Some(run.equilibrium);
        progress(k + 1, speeds_rpm.len());
    }
    Ok(rows)
}
