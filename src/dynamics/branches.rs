//! Branch tracking over a speed sweep by the mass-weighted cMAC of eq. 18.
//!
//! The lowest `n_branches` modes at the first speed start the branches. At each next speed
//! the candidates are the lowest `n_branches + extra_candidates` modes; the cMAC of every
//! (branch, candidate) pair against the branch's previous point is computed and the pairs are
//! assigned greedily, highest cMAC first, each branch and each candidate at most once
//! ([`assign_by_cmac`]) — so two close branches can never both take the same mode (they never
//! merge), and frequency proximity plays no part. A branch whose best remaining cMAC is below
//! `min_continuation_cmac` ends there (its mode left the candidate window).

use nalgebra::{DMatrix, DVector};
use serde::Serialize;

use super::critical::CriticalSpeed;
use super::error::{invalid, DynamicsError};
use super::mode::ModeSummary;
use super::model::{cmac_pre, mass_products, DynMode};
use crate::rotor::{Complex64, Whirl};

/// Options of the branch tracking.
#[derive(Debug, Clone, PartialEq)]
pub struct BranchOptions {
    /// Number of branches tracked (the lowest modes at the first speed).
    pub n_branches: usize,
    /// Extra candidate modes above the tracked count at each speed.
    pub extra_candidates: usize,
    /// A branch ends when its best match has a lower cMAC than this.
    pub min_continuation_cmac: f64,
}

impl Default for BranchOptions {
    fn default() -> Self {
        Self {
            n_branches: 8,
            extra_candidates: 4,
            min_continuation_cmac: 0.5,
        }
    }
}

impl BranchOptions {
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
    /// The mode.
    #[serde(flatten)]
    pub mode: ModeSummary,
    /// cMAC with the branch's previous point (`None` at the first point).
    pub cmac_prev: Option<f64>,
}

impl BranchPoint {
    fn new(speed_rpm: f64, m: DynMode, cmac_prev: Option<f64>) -> Self {
        let (eigenvalue, mode) = ModeSummary::split(m);
        Self {
            speed_rpm,
            eigenvalue,
            mode,
            cmac_prev,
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
            return c.mode.whirl;
        }
        let count = |w| self.points.iter().filter(|p| p.mode.whirl == w).count();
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

    /// The branch's points as (speed, mode), for the critical-speed search.
    pub fn modes(&self) -> Vec<(f64, &ModeSummary)> {
        self.points.iter().map(|p| (p.speed_rpm, &p.mode)).collect()
    }
}

/// Greedy one-to-one assignment by descending cMAC: `prev[i]` against `cand[j]`; returns
/// for each prev the chosen candidate index and its cMAC (None when nothing is left above
/// `min`).
pub(crate) fn assign_by_cmac(
    m: &DMatrix<f64>,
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

/// Branches continued speed by speed: [`Self::push`] the modes of each speed in order, then
/// [`Self::finish`].
#[derive(Debug, Clone)]
pub struct BranchTracker<'m> {
    mass: &'m DMatrix<f64>,
    opts: BranchOptions,
    branches: Vec<Branch>,
    /// Whether each branch is still continued (ended branches stay behind).
    alive: Vec<bool>,
    max_inter: f64,
}

impl<'m> BranchTracker<'m> {
    /// A tracker for modes mass-normalised against `mass` (the model's mass matrix).
    pub fn new(mass: &'m DMatrix<f64>, opts: &BranchOptions) -> Result<Self, DynamicsError> {
        if opts.n_branches == 0 {
            return Err(invalid("n_branches", "must be ≥ 1"));
        }
        Ok(Self {
            mass,
            opts: opts.clone(),
            branches: Vec::new(),
            alive: Vec::new(),
            max_inter: 0.0,
        })
    }

    /// The modes at the next speed `speed_rpm` (lowest first): they start the branches at
    /// the first speed and continue them after.
    pub fn push(&mut self, speed_rpm: f64, modes: Vec<DynMode>) -> Result<(), DynamicsError> {
        if self.branches.is_empty() {
            if modes.is_empty() {
                return Err(DynamicsError::NoModes { speed_rpm });
            }
            self.start(speed_rpm, modes);
        } else {
            self.continue_with(speed_rpm, modes);
        }
        self.update_inter_branch(speed_rpm);
        Ok(())
    }

    fn start(&mut self, speed_rpm: f64, modes: Vec<DynMode>) {
        for (rank, m) in modes.into_iter().take(self.opts.n_branches).enumerate() {
            self.branches.push(Branch {
                label: String::new(),
                rank,
                points: vec![BranchPoint::new(speed_rpm, m, None)],
                criticals: Vec::new(),
                min_adjacent_cmac: 1.0,
                max_cmac_other: 0.0,
            });
            self.alive.push(true);
        }
    }

    fn continue_with(&mut self, speed_rpm: f64, modes: Vec<DynMode>) {
        let live: Vec<usize> = (0..self.branches.len())
            .filter(|&b| self.alive[b])
            .collect();
        let prev: Vec<&DVector<Complex64>> = live
            .iter()
            .map(|&b| {
                &self.branches[b]
                    .points
                    .last()
                    .expect("non-empty")
                    .mode
                    .shape
            })
            .collect();
        let cand: Vec<&DVector<Complex64>> = modes.iter().map(|m| &m.shape).collect();
        let pick = assign_by_cmac(self.mass, &prev, &cand, self.opts.min_continuation_cmac);
        let mut modes: Vec<Option<DynMode>> = modes.into_iter().map(Some).collect();
        for (&b, p) in live.iter().zip(pick) {
            match p {
                Some((j, c)) => {
                    let m = modes[j].take().expect("assigned once");
                    let br = &mut self.branches[b];
                    br.points.push(BranchPoint::new(speed_rpm, m, Some(c)));
                    br.min_adjacent_cmac = br.min_adjacent_cmac.min(c);
                }
                None => self.alive[b] = false,
            }
        }
    }

    /// Inter-branch cMAC among the branches that have a point at `speed_rpm`.
    fn update_inter_branch(&mut self, speed_rpm: f64) {
        let branches = &mut self.branches;
        let here: Vec<usize> = (0..branches.len())
            .filter(|&b| {
                branches[b]
                    .points
                    .last()
                    .is_some_and(|p| p.speed_rpm == speed_rpm)
            })
            .collect();
        let shapes: Vec<&DVector<Complex64>> = here
            .iter()
            .map(|&b| &branches[b].points.last().expect("point").mode.shape)
            .collect();
        let ms = mass_products(self.mass, &shapes);
        let mut other = vec![0.0f64; here.len()];
        for x in 0..here.len() {
            for y in x + 1..here.len() {
                let c = cmac_pre(shapes[x], &ms[x], shapes[y], &ms[y]);
                self.max_inter = self.max_inter.max(c);
                other[x] = other[x].max(c);
                other[y] = other[y].max(c);
            }
        }
        for (&b, o) in here.iter().zip(other) {
            branches[b].max_cmac_other = branches[b].max_cmac_other.max(o);
        }
    }

    /// The branches (unlabelled, without critical speeds) and the largest cMAC between two
    /// different branches at the same speed.
    pub fn finish(self) -> (Vec<Branch>, f64) {
        (self.branches, self.max_inter)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use nalgebra::DMatrix;

    fn unit(n: usize, i: usize) -> DVector<Complex64> {
        DVector::from_fn(n, |k, _| {
            Complex64::new(if k == i { 1.0 } else { 0.0 }, 0.0)
        })
    }

    fn mode(f: f64, shape: DVector<Complex64>) -> DynMode {
        DynMode {
            eigenvalue: Complex64::new(-0.1, std::f64::consts::TAU * f),
            frequency_hz: f,
            natural_frequency_hz: f,
            damping_ratio: 0.01,
            log_dec: 0.06,
            whirl: Whirl::Forward,
            forward_fraction: 1.0,
            shape,
        }
    }

    #[test]
    fn assignment_is_one_to_one_by_descending_cmac() {
        let m = DMatrix::identity(3, 3);
        let (a, b) = (unit(3, 0), unit(3, 1));
        // Candidate 0 resembles both a little, candidate 1 is b, candidate 2 is a.
        let mix = DVector::from_fn(3, |k, _| Complex64::new([0.6, 0.6, 0.5][k], 0.0));
        let (c1, c2) = (unit(3, 1), unit(3, 0));
        let pick = assign_by_cmac(&m, &[&a, &b], &[&mix, &c1, &c2], 0.5);
        assert_eq!(pick, vec![Some((2, 1.0)), Some((1, 1.0))]);
        // Nothing above the threshold: no assignment.
        let c = unit(3, 2);
        assert_eq!(assign_by_cmac(&m, &[&a], &[&c], 0.5), vec![None]);
    }

    #[test]
    fn branches_follow_shapes_not_frequency_order() {
        let m = DMatrix::identity(2, 2);
        let mut t = BranchTracker::new(&m, &BranchOptions::default()).unwrap();
        t.push(1000.0, vec![mode(10.0, unit(2, 0)), mode(20.0, unit(2, 1))])
            .unwrap();
        // The frequencies cross: the shapes say which branch is which.
        t.push(2000.0, vec![mode(14.0, unit(2, 1)), mode(16.0, unit(2, 0))])
            .unwrap();
        let (b, max_inter) = t.finish();
        assert_eq!(b.len(), 2);
        let f =
            |k: usize| -> Vec<f64> { b[k].points.iter().map(|p| p.mode.frequency_hz).collect() };
        assert_eq!(f(0), vec![10.0, 16.0]);
        assert_eq!(f(1), vec![20.0, 14.0]);
        assert_eq!(b[0].points[1].cmac_prev, Some(1.0));
        assert_eq!(b[0].min_adjacent_cmac, 1.0);
        assert_eq!(max_inter, 0.0);
    }

    #[test]
    fn a_branch_whose_mode_leaves_the_window_ends() {
        let m = DMatrix::identity(3, 3);
        let opts = BranchOptions {
            n_branches: 2,
            ..BranchOptions::default()
        };
        let mut t = BranchTracker::new(&m, &opts).unwrap();
        t.push(1000.0, vec![mode(10.0, unit(3, 0)), mode(20.0, unit(3, 1))])
            .unwrap();
        t.push(2000.0, vec![mode(10.0, unit(3, 0)), mode(30.0, unit(3, 2))])
            .unwrap();
        let (b, _) = t.finish();
        assert_eq!(b[0].points.len(), 2);
        assert_eq!(b[1].points.len(), 1);
    }

    #[test]
    fn no_branches_or_no_modes_is_an_error() {
        let m = DMatrix::identity(2, 2);
        let none = BranchOptions {
            n_branches: 0,
            ..BranchOptions::default()
        };
        assert!(BranchTracker::new(&m, &none).is_err());
        let mut t = BranchTracker::new(&m, &BranchOptions::default()).unwrap();
        assert!(matches!(
            t.push(1000.0, Vec::new()),
            Err(DynamicsError::NoModes { .. })
        ));
    }
}
