//! Fig. 9: journal attitude, film thickness and pressure of one journal at prescribed values
//! of its flexible-deformation index M_r (eq. 6), found by root finding in the end load.

use serde::Serialize;

use super::StudyError;
use crate::equilibrium::{BearingState, EquilibriumState, HydrodynamicFilms, PointOptions, Rig};
use crate::film::JournalState;
use crate::plot::{DiskSketch, JournalSketch, RotorSketchData, SketchPlanes, SupportSketch};

/// One state of Fig. 9.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct FilmCase {
    /// Target M_r.
    pub target_m_r: f64,
    /// Whether a state with |M_r − target| ≤ the tolerance was found.
    pub reached: bool,
    /// End load of the state shown, N (the load found, or the largest load solved).
    pub load_n: f64,
    /// Speed, rpm.
    pub speed_rpm: f64,
    /// Journal index.
    pub journal: usize,
    /// The journal's state (with its pressure field), at `load_n`.
    pub bearing: BearingState,
    /// θ nodes of the pressure field, degrees.
    pub theta_deg: Vec<f64>,
    /// Axial nodes, z − z_c in mm.
    pub z_mm: Vec<f64>,
    /// H(θ) at z* = −½, 0, +½ (eq. 7), on `theta_deg`.
    pub film_stations: Vec<(f64, Vec<f64>)>,
    /// Equilibria solved for this case.
    pub evaluations: usize,
    /// The deflected shaft and all journal attitudes at this state (journal-attitude panel).
    pub sketch: RotorSketchData,
}

/// The rotor sketch of a coupled equilibrium: deflection (µm), disks (diameter from
/// I_p = m d²/8, as the default rig's thin disks; nominal 10 mm width), journals in clearance
/// units with their axes (k = L_b/C · S).
pub fn sketch_of(rig: &Rig, state: &EquilibriumState, title: &str) -> RotorSketchData {
    let asm = &rig.assembly;
    RotorSketchData {
        title: title.into(),
        z_mm: state.deflection.iter().map(|d| d.z_m * 1e3).collect(),
        x_um: state.deflection.iter().map(|d| d.x_m * 1e6).collect(),
        y_um: state.deflection.iter().map(|d| d.y_m * 1e6).collect(),
        shaft_diameter_mm: rig.model.segments.first().map_or(10.0, |s| s.od * 1e3),
        planes: SketchPlanes::Both,
        disks: rig
            .model
            .disks
            .iter()
            .map(|d| DiskSketch {
                label: d.name.clone(),
                z_mm: asm.node_z[d.node] * 1e3,
                width_mm: 10.0,
                diameter_mm: if d.mass > 0.0 {
                    (8.0 * d.polar_inertia / d.mass).sqrt() * 1e3
                } else {
                    20.0
                },
            })
            .collect(),
        supports: state
            .bearings
            .iter()
            .map(|b| SupportSketch {
                label: b.name.clone(),
                z_mm: b.z_m * 1e3,
            })
            .collect(),
        journals: state
            .bearings
            .iter()
            .zip(&rig.system.bearings)
            .map(|(b, fb)| {
                let k = fb.length_m / fb.clearance_m * b.inclination_rad.tan();
                JournalSketch {
                    label: b.name.clone(),
                    xi: b.eccentricity * b.attitude_rad.cos(),
                    eta: b.eccentricity * b.attitude_rad.sin(),
                    kx: k * b.inclination_azimuth_rad.cos(),
                    ky: k * b.inclination_azimuth_rad.sin(),
                }
            })
            .collect(),
    }
}

/// A bracket of the load search in [`find_m_r`]: M_r of `journal` minus `target` changes sign
/// between two states at `speed_rpm`.
struct Bracket {
    journal: usize,
    target: f64,
    speed_rpm: f64,
    tol: f64,
}

impl Bracket {
    /// Regula falsi (Illinois) in load between `lo` (M_r below target) and `hi` (at or
    /// above) to |ΔM_r| ≤ `tol`; `None` if 60 steps do not get there.
    fn refine(
        &self,
        rig: &Rig,
        films: &mut HydrodynamicFilms,
        mut lo: EquilibriumState,
        mut hi: EquilibriumState,
        opts: &PointOptions,
        evaluations: &mut usize,
    ) -> Result<Option<EquilibriumState>, StudyError> {
        let (journal, target, speed_rpm, tol) =
            (self.journal, self.target, self.speed_rpm, self.tol);
        let m = |s: &EquilibriumState| s.bearings[journal].m_r - target;
        let (mut glo, mut ghi) = (m(&lo), m(&hi));
        let mut side = 0i32;
        let mut best = if glo.abs() < ghi.abs() {
            lo.clone()
        } else {
            hi.clone()
        };
        for _ in 0..60 {
            if m(&best).abs() <= tol {
                break;
            }
            let (a, b) = (lo.load_n, hi.load_n);
            let f = (a * ghi - b * glo) / (ghi - glo);
            let f = if f > a && f < b { f } else { 0.5 * (a + b) };
            *evaluations += 1;
            let s = rig.solve(films, f, speed_rpm, Some(&lo), opts)?;
            let gs = m(&s);
            if gs.abs() < m(&best).abs() {
                best = s.clone();
            }
            if gs < 0.0 {
                lo = s;
                glo = gs;
                if side == -1 {
                    ghi *= 0.5;
                }
                side = -1;
            } else {
                hi = s;
                ghi = gs;
                if side == 1 {
                    glo *= 0.5;
                }
                side = 1;
            }
        }
        Ok((m(&best).abs() <= tol).then_some(best))
    }
}

/// Continuation in load from `0` in steps of `step_n` (halved on failure down to
/// `step_n / 64`) up to `max_load_n` until M_r of `journal` reaches `target`, then
/// regula falsi (Illinois) in load to |ΔM_r| ≤ `tol`. Returns the case (with
/// `reached == false` and the last solved state when the target lies beyond what
/// converges) and the last continuation state for the next, larger target.
#[allow(clippy::too_many_arguments)]
pub fn find_m_r(
    rig: &Rig,
    journal: usize,
    speed_rpm: f64,
    target: f64,
    start: Option<EquilibriumState>,
    step_n: f64,
    max_load_n: f64,
    tol: f64,
    opts: &PointOptions,
) -> Result<(FilmCase, Option<EquilibriumState>), StudyError> {
    if journal >= rig.system.journals() {
        return Err(StudyError::Input(format!("no journal {journal}")));
    }
    let mut films = rig.films(speed_rpm)?;
    let mut evaluations = 0;
    let mut lo = match start {
        Some(s) => s,
        None => {
            evaluations += 1;
            rig.solve(&mut films, 0.0, speed_rpm, None, opts)?
        }
    };
    let m = |s: &EquilibriumState| s.bearings[journal].m_r - target;
    let mut hi: Option<EquilibriumState> = None;
    let mut step = step_n;
    while m(&lo) < 0.0 && hi.is_none() {
        let f = (lo.load_n + step).min(max_load_n);
        if f <= lo.load_n {
            break;
        }
        evaluations += 1;
        match rig.solve(&mut films, f, speed_rpm, Some(&lo), opts) {
            Ok(s) if m(&s) >= 0.0 => hi = Some(s),
            Ok(s) => lo = s,
            Err(_) => {
                step *= 0.5;
                if step < step_n / 64.0 {
                    break;
                }
            }
        }
    }
    let continuation = lo.clone();
    let found = match hi {
        None if m(&lo).abs() <= tol => Some(lo.clone()),
        None => None,
        Some(hi) => {
            let bracket = Bracket {
                journal,
                target,
                speed_rpm,
                tol,
            };
            bracket.refine(rig, &mut films, lo, hi, opts, &mut evaluations)?
        }
    };
    let reached = found.is_some();
    let shown = found.unwrap_or_else(|| continuation.clone());
    // Re-solve the shown state with its pressure field.
    let field_opts = PointOptions {
        pressure_field: true,
        ..opts.clone()
    };
    evaluations += 1;
    let shown = rig.solve(
        &mut films,
        shown.load_n,
        speed_rpm,
        Some(&shown),
        &field_opts,
    )?;
    let bearing = shown.bearings[journal].clone();
    let (theta_deg, z_mm, film_stations) = film_grid(&mut films, journal, &bearing);
    let sketch = sketch_of(
        rig,
        &shown,
        &format!(
            "Journal attitudes at M_r(J4) = {:.3} (F = {:.1} N, {speed_rpm:.0} rpm)",
            bearing.m_r, shown.load_n
        ),
    );
    Ok((
        FilmCase {
            sketch,
            target_m_r: target,
            reached,
            load_n: shown.load_n,
            speed_rpm,
            journal,
            bearing,
            theta_deg,
            z_mm,
            film_stations,
            evaluations,
        },
        Some(continuation),
    ))
}

/// The solver's θ (degrees) and z (mm) nodes of `journal`, and H(θ) of eq. 7 at
/// z* = −½, 0, +½ for the journal's `bearing` state.
#[allow(clippy::type_complexity)]
fn film_grid(
    films: &mut HydrodynamicFilms,
    journal: usize,
    bearing: &BearingState,
) -> (Vec<f64>, Vec<f64>, Vec<(f64, Vec<f64>)>) {
    let solver = films.solver(journal);
    let theta_deg: Vec<f64> = solver
        .theta_nodes()
        .iter()
        .map(|t| t.to_degrees())
        .collect();
    let z_mm: Vec<f64> = solver.z_nodes_m().iter().map(|z| z * 1e3).collect();
    let b = films.bearing(journal).clone();
    let js = JournalState::from_polar(
        bearing.eccentricity,
        bearing.attitude_rad,
        bearing.inclination_rad,
        bearing.inclination_azimuth_rad,
    );
    let film_stations = [-0.5, 0.0, 0.5]
        .iter()
        .map(|&zs| {
            let h = theta_deg
                .iter()
                .map(|t| js.film(&b, t.to_radians(), zs))
                .collect();
            (zs, h)
        })
        .collect();
    (theta_deg, z_mm, film_stations)
}
