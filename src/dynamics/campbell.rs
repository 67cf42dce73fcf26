//! The Campbell diagram: whirl frequencies, damping ratio, log decrement and whirl direction
//! of the lowest modes over a speed sweep, continued from speed to speed by the mass-weighted
//! cMAC of eq. 18, with the synchronous critical speeds of every branch and the branch
//! labels FW, BW, H1, H2, … (docs/theory.md, "Branch labels").
//!
//! **Tracking.** The lowest `n_branches` modes at the first speed start the branches. At each
//! next speed the candidates are the lowest `n_branches + extra_candidates` modes; the cMAC
//! of every (branch, candidate) pair against the branch's previous point is computed and the
//! pairs are assigned greedily, highest cMAC first, each branch and each candidate at most
//! once — so two close branches can never both take the same mode (they never merge), and
//! frequency proximity plays no part. A branch whose best remaining cMAC is below
//! `min_continuation_cmac` ends there (its mode left the candidate window).

use nalgebra::DVector;
use serde::Serialize;

use super::critical::{critical_speeds, CriticalSpeed};
use super::model::{cmac_pre, mass_products, DynMode, DynamicModel};
use super::sources::{CoefficientSource, JournalCoefficients};
use super::{invalid, rpm_to_rad_s, DynamicsError};
use crate::rotor::{Complex64, Whirl};

/// Options of a Campbell sweep.
#[derive(Debug, Clone, PartialEq)]
pub struct CampbellOptions {
    /// Number of branches tracked (the lowest modes at the first speed).
    pub n_branches: usize,
    /// Extra candidate modes above the tracked count at each speed.
    pub extra_candidates: usize,
    /// A branch ends when its best match has a lower cMAC than this.
    pub min_continuation_cmac: f64,
    /// Relative tolerance of the critical-speed root finding (on the speed).
    pub critical_rel_tol: f64,
    /// Iteration cap of one critical-speed refinement.
    pub max_refine_iterations: usize,
    /// Find critical speeds (fresh eigen-solves between grid speeds).
    pub critical_speeds: bool,
}

impl Default for CampbellOptions {
    fn default() -> Self {
        Self {
            n_branches: 8,
            extra_candidates: 4,
            min_continuation_cmac: 0.5,
            critical_rel_tol: 1e-9,
            max_refine_iterations: 60,
            critical_speeds: true,
        }
    }
}

impl CampbellOptions {
    /// How many modes to compute per speed.
    pub fn n_candidates(&self) -> usize {
        self.n_branches + self.extra_candidates
    }
}

/// One point of a branch.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct BranchPoint {
    /// Spin speed, rpm.
    pub speed_rpm: f64,
    /// Eigenvalue [Re λ, Im λ] (1/s).
    pub eigenvalue: [f64; 2],
    /// Whirl frequency Im λ / 2π (Hz).
    pub frequency_hz: f64,
    /// Damping ratio ζ.
    pub damping_ratio: f64,
    /// Logarithmic decrement δ.
    pub log_dec: f64,
    /// Whirl direction.
    pub whirl: Whirl,
    /// Forward share of the orbit radii (1 FW, 0 BW).
    pub forward_fraction: f64,
    /// cMAC with the branch's previous point (`None` at the first point).
    pub cmac_prev: Option<f64>,
    /// Mode shape in model coordinates (mass-normalised).
    #[serde(skip)]
    pub shape: DVector<Complex64>,
}

impl BranchPoint {
    fn new(speed_rpm: f64, m: DynMode, cmac_prev: Option<f64>) -> Self {
        Self {
            speed_rpm,
            eigenvalue: [m.eigenvalue.re, m.eigenvalue.im],
            frequency_hz: m.frequency_hz,
            damping_ratio: m.damping_ratio,
            log_dec: m.log_dec,
            whirl: m.whirl,
            forward_fraction: m.forward_fraction,
            cmac_prev,
            shape: m.shape,
        }
    }
}

/// One tracked branch.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Branch {
    /// Label: FW, BW, H1, H2, … for branches crossing 1X, M1, M2, … otherwise.
    pub label: String,
    /// Rank of the branch's mode at the first speed (0 = lowest).
    pub rank: usize,
    /// The points, in speed order (a branch may end early).
    pub points: Vec<BranchPoint>,
    /// Synchronous critical speeds (crossings with 1X), in speed order.
    pub criticals: Vec<CriticalSpeed>,
    /// Minimum cMAC between adjacent points (1 for a one-point branch).
    pub min_adjacent_cmac: f64,
    /// Maximum cMAC with any other branch at the same speed.
    pub max_cmac_other: f64,
}

impl Branch {
    /// Whirl of the branch: at its first critical speed, otherwise the most frequent one.
    pub fn whirl(&self) -> Whirl {
        if let Some(c) = self.criticals.first() {
            return c.whirl;
        }
        let count = |w| self.points.iter().filter(|p| p.whirl == w).count();
        let (f, b, m) = (
            count(Whirl::Forward),
            count(Whirl::Backward),
            count(Whirl::Mixed),
        );
        if f >= b && f >= m {
            Whirl::Forward
        } else if b >= m {
            Whirl::Backward
        } else {
            Whirl::Mixed
        }
    }
}

/// A Campbell diagram with its tracked branches.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Campbell {
    /// The sweep's speeds, rpm.
    pub speeds_rpm: Vec<f64>,
    /// Tracked branches, in order of rank.
    pub branches: Vec<Branch>,
    /// Maximum cMAC between two different branches at the same speed.
    pub max_inter_branch_cmac: f64,
    /// Some coefficient lookup was clamped to the database's axes.
    pub any_clamped: bool,
    /// Some lookup used an unconverged (filled) database entry.
    pub any_unconverged: bool,
    /// The journal coefficients used at each speed.
    #[serde(skip)]
    pub coefficients: Vec<JournalCoefficients>,
}

impl Campbell {
    /// Every critical speed of every branch, sorted by speed.
    pub fn all_criticals(&self) -> Vec<&CriticalSpeed> {
        let mut v: Vec<&CriticalSpeed> = self.branches.iter().flat_map(|b| &b.criticals).collect();
        v.sort_by(|a, b| a.speed_rpm.total_cmp(&b.speed_rpm));
        v
    }

    /// The branch with this label.
    pub fn branch(&self, label: &str) -> Option<&Branch> {
        self.branches.iter().find(|b| b.label == label)
    }
}

/// Greedy one-to-one assignment by descending cMAC: `prev[i]` against `cand[j]`; returns
/// for each prev the chosen candidate index and its cMAC (None when nothing is left above
/// `min`).
pub(crate) fn assign_by_cmac(
    m: &nalgebra::DMatrix<f64>,
    prev: &[&DVector<Complex64>],
    cand: &[&DVector<Complex64>],
    min: f64,
) -> Vec<Option<(usize, f64)>> {
    let mut pairs: Vec<(f64, usize, usize)> = Vec::with_capacity(prev.len() * cand.len());
    let ma = mass_products(m, prev);
    let mb = mass_products(m, cand);
    for (i, a) in prev.iter().enumerate() {
        for (j, b) in cand.iter().enumerate() {
            pairs.push((cmac_pre(a, &ma[i], b, &mb[j]), i, j));
        }
    }
    pairs.sort_by(|a, b| b.0.total_cmp(&a.0).then(a.1.cmp(&b.1)).then(a.2.cmp(&b.2)));
    let mut out = vec![None; prev.len()];
    let mut taken = vec![false; cand.len()];
    for (c, i, j) in pairs {
        if c < min {
            break;
        }
        if out[i].is_none() && !taken[j] {
            out[i] = Some((j, c));
            taken[j] = true;
        }
    }
    out
}

/// Checks a speed list: non-empty, finite, ≥ 0 (a standing rotor on linear supports is
/// fine; journal sources reject Ω = 0 themselves), strictly increasing.
pub(crate) fn check_speeds(speeds_rpm: &[f64]) -> Result<(), DynamicsError> {
    if speeds_rpm.is_empty() {
        return Err(invalid("speeds", "empty"));
    }
    for (i, &s) in speeds_rpm.iter().enumerate() {
        if !(s.is_finite() && s >= 0.0) {
            return Err(invalid("speeds", format!("{s} rpm is not finite and ≥ 0")));
        }
        if i > 0 && s <= speeds_rpm[i - 1] {
            return Err(invalid("speeds", "must be strictly increasing"));
        }
    }
    Ok(())
}

/// The Campbell diagram of `model` over `speeds_rpm` (strictly increasing, rpm) with journal
/// coefficients from `source`; with `opts.critical_speeds` also the synchronous critical
/// speeds of every branch (fresh solves between grid speeds) and the branch labels.
pub fn campbell(
    model: &DynamicModel,
    source: &mut dyn CoefficientSource,
    speeds_rpm: &[f64],
    opts: &CampbellOptions,
) -> Result<Campbell, DynamicsError> {
    check_speeds(speeds_rpm)?;
    if opts.n_branches == 0 {
        return Err(invalid("n_branches", "must be ≥ 1"));
    }
    let mut coefficients = Vec::with_capacity(speeds_rpm.len());
    let mut branches: Vec<Branch> = Vec::new();
    // Index of each branch's last point's speed (branches that ended stay behind).
    let mut alive: Vec<bool> = Vec::new();
    let mut max_inter = 0.0f64;
    for (k, &s) in speeds_rpm.iter().enumerate() {
        let coef = source.at(s)?;
        let modes = model.modes(rpm_to_rad_s(s), &coef.supports, opts.n_candidates())?;
        coefficients.push(coef);
        if k == 0 {
            if modes.is_empty() {
                return Err(DynamicsError::NoModes { speed_rpm: s });
            }
            for (rank, m) in modes.into_iter().take(opts.n_branches).enumerate() {
                branches.push(Branch {
                    label: String::new(),
                    rank,
                    points: vec![BranchPoint::new(s, m, None)],
                    criticals: Vec::new(),
                    min_adjacent_cmac: 1.0,
                    max_cmac_other: 0.0,
                });
                alive.push(true);
            }
        } else {
            let live: Vec<usize> = (0..branches.len()).filter(|&b| alive[b]).collect();
            let prev: Vec<&DVector<Complex64>> = live
                .iter()
                .map(|&b| &branches[b].points.last().expect("non-empty").shape)
                .collect();
            let cand: Vec<&DVector<Complex64>> = modes.iter().map(|m| &m.shape).collect();
            let pick = assign_by_cmac(model.mass(), &prev, &cand, opts.min_continuation_cmac);
            let mut modes: Vec<Option<DynMode>> = modes.into_iter().map(Some).collect();
            for (&b, p) in live.iter().zip(pick) {
                match p {
                    Some((j, c)) => {
                        let m = modes[j].take().expect("assigned once");
                        branches[b].points.push(BranchPoint::new(s, m, Some(c)));
                        branches[b].min_adjacent_cmac = branches[b].min_adjacent_cmac.min(c);
                    }
                    None => alive[b] = false,
                }
            }
        }
        // Inter-branch cMAC at this speed.
        let here: Vec<usize> = (0..branches.len())
            .filter(|&b| branches[b].points.last().is_some_and(|p| p.speed_rpm == s))
            .collect();
        let shapes: Vec<&DVector<Complex64>> = here
            .iter()
            .map(|&b| &branches[b].points.last().expect("point").shape)
            .collect();
        let ms = mass_products(model.mass(), &shapes);
        let mut other = vec![0.0f64; here.len()];
        for x in 0..here.len() {
            for y in x + 1..here.len() {
                let c = cmac_pre(shapes[x], &ms[x], shapes[y], &ms[y]);
                max_inter = max_inter.max(c);
                other[x] = other[x].max(c);
                other[y] = other[y].max(c);
            }
        }
        for (&b, o) in here.iter().zip(other) {
            branches[b].max_cmac_other = branches[b].max_cmac_other.max(o);
        }
    }
    let any_clamped = coefficients.iter().any(|c| c.clamped);
    let any_unconverged = coefficients.iter().any(|c| c.unconverged);
    let mut out = Campbell {
        speeds_rpm: speeds_rpm.to_vec(),
        branches,
        max_inter_branch_cmac: max_inter,
        any_clamped,
        any_unconverged,
        coefficients,
    };
    if opts.critical_speeds {
        critical_speeds(model, source, &mut out, opts)?;
    }
    assign_labels(&mut out);
    Ok(out)
}

/// Branch labels (docs/theory.md): among the branches that cross 1X, ordered by their first
/// critical speed, the first forward-dominant one (forward fraction ≥ ½ at its crossing) is
/// FW, the first backward-dominant one BW, and the remaining crossing branches are H1, H2, …
/// in order of their first critical speed; branches without a crossing are M1, M2, … in
/// order of rank.
pub fn assign_labels(c: &mut Campbell) {
    let mut crossing: Vec<usize> = (0..c.branches.len())
        .filter(|&b| !c.branches[b].criticals.is_empty())
        .collect();
    crossing.sort_by(|&a, &b| {
        c.branches[a].criticals[0]
            .speed_rpm
            .total_cmp(&c.branches[b].criticals[0].speed_rpm)
    });
    let fw = crossing
        .iter()
        .copied()
        .find(|&b| c.branches[b].criticals[0].forward_fraction >= 0.5);
    let bw = crossing
        .iter()
        .copied()
        .find(|&b| c.branches[b].criticals[0].forward_fraction < 0.5);
    let mut h = 0;
    for &b in &crossing {
        let label = if Some(b) == fw {
            "FW".to_string()
        } else if Some(b) == bw {
            "BW".to_string()
        } else {
            h += 1;
            format!("H{h}")
        };
        c.branches[b].label = label;
    }
    let mut m = 0;
    for b in c.branches.iter_mut().filter(|b| b.criticals.is_empty()) {
        m += 1;
        b.label = format!("M{m}");
    }
    for b in c.branches.iter_mut() {
        let label = b.label.clone();
        for cr in b.criticals.iter_mut() {
            cr.label = label.clone();
        }
    }
}
