//! The fill rule for unconverged entries and the bilinear (F, Ω) lookup (paper §2.4 end).
//!
//! **Valid entries.** Entry (cell, bearing b) is valid when the cell's coupled equilibrium
//! converged and bearing b's own flag is set ([`StateRecord::is_valid`]). Only valid entries
//! carry physics; the others are filled, per bearing, solely so that lookups stay continuous:
//!
//! 1. *Along the load axis.* At each speed Ω_j, an invalid entry with valid entries of the
//!    same bearing at lower and at higher load is interpolated linearly in F between the
//!    nearest valid one on each side; with valid entries on one side only it copies the
//!    nearest one (constant extrapolation).
//! 2. *Along the speed axis.* Entries of speed columns without any valid entry of that
//!    bearing are then filled the same way along Ω at their load, from the columns that had
//!    at least one (all of whose entries step 1 has filled).
//! 3. A bearing with no valid entry at all cannot be filled: [`DbError::NoConvergedEntries`].
//!
//! Every stored scalar is filled and interpolated linearly, except the angles φ and α, which
//! are treated as directions: weights w_k give atan2(Σ w_k sin θ_k, Σ w_k cos θ_k), so that
//! values near ±π do not average through 0. The fill never changes a valid entry, never
//! changes any converged flag and is not written back to the [`Database`].
//!
//! **Lookup.** For F_a ≤ F ≤ F_a+1, Ω_j ≤ Ω ≤ Ω_j+1, s = (F − F_a)/(F_a+1 − F_a),
//! t = (Ω − Ω_j)/(Ω_j+1 − Ω_j), each value is (1−s)(1−t) v_aj + s(1−t) v_a+1,j +
//! (1−s)t v_a,j+1 + st v_a+1,j+1 over the filled table. Only corners with non-zero weight take
//! part, so that the value at a grid node is that node's value bit for bit and a node's flags
//! are its own. [`LookupTable::lookup`] rejects points outside the axes
//! ([`DbError::OutOfRange`]); [`LookupTable::lookup_clamped`] clamps each coordinate to its
//! axis and says so.

use super::error::{Axis, DbError};
use super::records::{BearingRecord, StateRecord, ANGLE_SCALARS, N_BEARING_SCALARS};
use super::table::Database;

/// A full database's values with the fill rule applied, ready for bilinear lookups.
#[derive(Clone, Debug)]
pub struct LookupTable {
    loads: Vec<f64>,
    speeds: Vec<f64>,
    bearing_names: Vec<String>,
    /// `[cell][bearing][scalar]`, cell = i_load · n_speeds + i_speed.
    values: Vec<f64>,
    /// `[cell][bearing]`: the entry is valid (not filled).
    valid: Vec<bool>,
}

/// The result of a lookup.
#[derive(Clone, Debug, PartialEq, serde::Serialize)]
pub struct Interpolated {
    /// The load used, N (after clamping).
    pub load: f64,
    /// The speed used, rpm (after clamping).
    pub speed_rpm: f64,
    /// Whether a coordinate was clamped to its axis ([`LookupTable::lookup_clamped`] only).
    pub clamped: bool,
    /// Whether any corner with non-zero weight had an invalid (filled) entry for any bearing.
    pub any_unconverged: bool,
    /// One interpolated record per bearing; its `converged` flag is true when every corner
    /// with non-zero weight was valid for that bearing.
    pub bearings: Vec<BearingRecord>,
}

impl Interpolated {
    /// Whether every bearing came from directly converged corners only.
    pub fn all_converged(&self) -> bool {
        !self.any_unconverged
    }
}

/// Bracketing interval and fraction for `x` on a sorted axis: (index, fraction) with
/// `axis[index] ≤ x ≤ axis[index + 1]`, or (0, 0) on a one-value axis.
fn bracket(axis: &[f64], x: f64) -> (usize, f64) {
    if axis.len() == 1 {
        return (0, 0.0);
    }
    let i = axis.partition_point(|&a| a <= x).clamp(1, axis.len() - 1) - 1;
    let t = (x - axis[i]) / (axis[i + 1] - axis[i]);
    (i, t.clamp(0.0, 1.0))
}

/// Scalars per table entry: the record's scalars, then (cos, sin) of each angle in
/// [`ANGLE_SCALARS`] order (precomputed so that a lookup needs no sin/cos).
const ES: usize = N_BEARING_SCALARS + 2 * ANGLE_SCALARS.len();
const NS: usize = N_BEARING_SCALARS;

/// A table entry from a record's scalars.
fn entry(values: &[f64; NS]) -> [f64; ES] {
    let mut e = [0.0; ES];
    e[..NS].copy_from_slice(values);
    for (a, &k) in ANGLE_SCALARS.iter().enumerate() {
        e[NS + 2 * a] = values[k].cos();
        e[NS + 2 * a + 1] = values[k].sin();
    }
    e
}

/// Weighted combination of table entries (`parts`: weight, entry of length [`ES`]) into `out`:
/// linear for every scalar, as directions for the angles, atan2(Σ w sin θ, Σ w cos θ).
/// `out` has length [`NS`] (scalars only) or [`ES`] (a new table entry).
fn combine(parts: &[(f64, &[f64])], out: &mut [f64]) {
    if let [(_, only)] = parts {
        out.copy_from_slice(&only[..out.len()]);
        return;
    }
    for (k, o) in out.iter_mut().enumerate().take(NS) {
        *o = parts.iter().map(|(w, v)| w * v[k]).sum();
    }
    for (a, &k) in ANGLE_SCALARS.iter().enumerate() {
        let (c, s) = parts.iter().fold((0.0, 0.0), |(c, s), (w, v)| {
            (c + w * v[NS + 2 * a], s + w * v[NS + 2 * a + 1])
        });
        out[k] = s.atan2(c);
        if out.len() == ES {
            let r = c.hypot(s);
            let (cn, sn) = if r > 0.0 { (c / r, s / r) } else { (1.0, 0.0) };
            out[NS + 2 * a] = cn;
            out[NS + 2 * a + 1] = sn;
        }
    }
}

impl LookupTable {
    /// Builds the table from a full database, applying the fill rule (module docs).
    ///
    /// Errors: [`DbError::IncompleteDatabase`] for a shard, [`DbError::NoConvergedEntries`]
    /// if some bearing has no valid entry.
    pub fn new(db: &Database) -> Result<LookupTable, DbError> {
        if !db.shard().is_full() {
            return Err(DbError::IncompleteDatabase {
                shard: db.shard().to_string(),
            });
        }
        let (nl, nsp, nb) = (db.n_loads(), db.n_speeds(), db.n_bearings());
        let states: &[StateRecord] = db.states_slice();
        let mut values = vec![0.0; nl * nsp * nb * ES];
        let mut valid = vec![false; nl * nsp * nb];
        for (cell, s) in states.iter().enumerate() {
            for (b, r) in s.bearings.iter().enumerate() {
                valid[cell * nb + b] = s.is_valid(b);
                values[(cell * nb + b) * ES..][..ES].copy_from_slice(&entry(&r.values()));
            }
        }
        let mut table = LookupTable {
            loads: db.loads().to_vec(),
            speeds: db.speeds().to_vec(),
            bearing_names: db.meta().bearing_names.clone(),
            values,
            valid,
        };
        for b in 0..nb {
            table.fill_bearing(b)?;
        }
        Ok(table)
    }

    fn at(&self, i: usize, j: usize, b: usize) -> usize {
        (i * self.speeds.len() + j) * self.bearing_names.len() + b
    }

    /// Fills bearing `b`'s invalid entries (module docs, steps 1–3).
    fn fill_bearing(&mut self, b: usize) -> Result<(), DbError> {
        let (nl, nsp) = (self.loads.len(), self.speeds.len());
        // Speed columns with at least one valid entry (entirely filled by step 1).
        let full_col: Vec<bool> = (0..nsp)
            .map(|j| (0..nl).any(|i| self.valid[self.at(i, j, b)]))
            .collect();
        let mut buf = [0.0; ES];
        // Step 1: along the load axis, per speed column.
        for j in (0..nsp).filter(|&j| full_col[j]) {
            let valid_i: Vec<usize> = (0..nl).filter(|&i| self.valid[self.at(i, j, b)]).collect();
            for i in 0..nl {
                if self.valid[self.at(i, j, b)] {
                    continue;
                }
                let k = valid_i.partition_point(|&v| v < i);
                let lo = k.checked_sub(1).map(|k| valid_i[k]);
                let hi = valid_i.get(k).copied();
                self.fill_from(Axis::Load, i, lo, hi, |a| self.at(a, j, b), &mut buf);
                let dst = self.at(i, j, b) * ES;
                self.values[dst..dst + ES].copy_from_slice(&buf);
            }
        }
        // Step 2: along the speed axis, per load row, from the columns step 1 filled.
        let full_cols: Vec<usize> = (0..nsp).filter(|&j| full_col[j]).collect();
        if full_cols.is_empty() {
            return Err(DbError::NoConvergedEntries {
                bearing: b,
                name: self.bearing_names[b].clone(),
            });
        }
        for j in (0..nsp).filter(|&j| !full_col[j]) {
            let k = full_cols.partition_point(|&v| v < j);
            let lo = k.checked_sub(1).map(|k| full_cols[k]);
            let hi = full_cols.get(k).copied();
            for i in 0..nl {
                self.fill_from(Axis::Speed, j, lo, hi, |c| self.at(i, c, b), &mut buf);
                let dst = self.at(i, j, b) * ES;
                self.values[dst..dst + ES].copy_from_slice(&buf);
            }
        }
        Ok(())
    }

    /// One 1-D fill at position `p` of `axis` from neighbours `lo` < p < `hi` (at least one
    /// present) along `axis`; `index_of` maps an axis position to an entry index.
    fn fill_from(
        &self,
        axis: Axis,
        p: usize,
        lo: Option<usize>,
        hi: Option<usize>,
        index_of: impl Fn(usize) -> usize,
        out: &mut [f64; ES],
    ) {
        let axis = match axis {
            Axis::Load => &self.loads,
            Axis::Speed => &self.speeds,
        };
        let v = |a: usize| &self.values[index_of(a) * ES..][..ES];
        match (lo, hi) {
            (Some(lo), Some(hi)) => {
                let t = (axis[p] - axis[lo]) / (axis[hi] - axis[lo]);
                combine(&[(1.0 - t, v(lo)), (t, v(hi))], out);
            }
            (Some(n), None) | (None, Some(n)) => out.copy_from_slice(v(n)),
            (None, None) => unreachable!("fill_from needs a neighbour"),
        }
    }

    /// The load axis, N.
    pub fn loads(&self) -> &[f64] {
        &self.loads
    }

    /// The speed axis, rpm.
    pub fn speeds(&self) -> &[f64] {
        &self.speeds
    }

    /// The bearing names.
    pub fn bearing_names(&self) -> &[String] {
        &self.bearing_names
    }

    /// The filled record of bearing `b` at node (`i_load`, `i_speed`); its `converged` flag
    /// says whether the entry is valid. `None` outside the grid.
    pub fn node(&self, i_load: usize, i_speed: usize, b: usize) -> Option<BearingRecord> {
        if i_load >= self.loads.len()
            || i_speed >= self.speeds.len()
            || b >= self.bearing_names.len()
        {
            return None;
        }
        let e = self.at(i_load, i_speed, b);
        let mut v = [0.0; NS];
        v.copy_from_slice(&self.values[e * ES..][..NS]);
        Some(BearingRecord::from_values(v, self.valid[e]))
    }

    /// Bilinear lookup at load `load` (N) and speed `speed_rpm` (rpm); errors outside the axes
    /// ([`DbError::OutOfRange`]) or for non-finite coordinates.
    pub fn lookup(&self, load: f64, speed_rpm: f64) -> Result<Interpolated, DbError> {
        for (axis, x, grid) in [
            (Axis::Load, load, &self.loads),
            (Axis::Speed, speed_rpm, &self.speeds),
        ] {
            if !x.is_finite() {
                return Err(DbError::NonFiniteQuery { axis, value: x });
            }
            let (min, max) = (grid[0], grid[grid.len() - 1]);
            if x < min || x > max {
                return Err(DbError::OutOfRange {
                    axis,
                    value: x,
                    min,
                    max,
                });
            }
        }
        Ok(self.interpolate(load, speed_rpm, false))
    }

    /// Bilinear lookup with each coordinate clamped to its axis (`clamped` set if it was);
    /// errors only for non-finite coordinates.
    pub fn lookup_clamped(&self, load: f64, speed_rpm: f64) -> Result<Interpolated, DbError> {
        let mut clamped = false;
        let mut c = |axis, x: f64, grid: &[f64]| {
            if !x.is_finite() {
                return Err(DbError::NonFiniteQuery { axis, value: x });
            }
            let y = x.clamp(grid[0], grid[grid.len() - 1]);
            clamped |= y != x;
            Ok(y)
        };
        let f = c(Axis::Load, load, &self.loads)?;
        let w = c(Axis::Speed, speed_rpm, &self.speeds)?;
        Ok(self.interpolate(f, w, clamped))
    }

    fn interpolate(&self, load: f64, speed_rpm: f64, clamped: bool) -> Interpolated {
        let (i, s) = bracket(&self.loads, load);
        let (j, t) = bracket(&self.speeds, speed_rpm);
        let mut corners: [(usize, usize, f64); 4] = [(0, 0, 0.0); 4];
        let mut n = 0;
        for (di, wi) in [(0, 1.0 - s), (1, s)] {
            for (dj, wj) in [(0, 1.0 - t), (1, t)] {
                let w = wi * wj;
                if w != 0.0 {
                    corners[n] = (i + di, j + dj, w);
                    n += 1;
                }
            }
        }
        let corners = &corners[..n];
        let mut any_unconverged = false;
        let bearings = (0..self.bearing_names.len())
            .map(|b| {
                let mut parts: [(f64, &[f64]); 4] = [(0.0, &[]); 4];
                for (p, &(ci, cj, w)) in parts.iter_mut().zip(corners) {
                    *p = (w, &self.values[self.at(ci, cj, b) * ES..][..ES]);
                }
                let parts = &parts[..corners.len()];
                let ok = corners
                    .iter()
                    .all(|&(ci, cj, _)| self.valid[self.at(ci, cj, b)]);
                any_unconverged |= !ok;
                let mut v = [0.0; NS];
                combine(parts, &mut v);
                BearingRecord::from_values(v, ok)
            })
            .collect();
        Interpolated {
            load,
            speed_rpm,
            clamped,
            any_unconverged,
            bearings,
        }
    }
}

impl Database {
    /// Builds the lookup table (applies the fill rule); the database must be full.
    pub fn lookup_table(&self) -> Result<LookupTable, DbError> {
        LookupTable::new(self)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn bracket_finds_the_interval() {
        let a = [0.0, 1.0, 3.0];
        assert_eq!(bracket(&a, 0.0), (0, 0.0));
        assert_eq!(bracket(&a, 0.5), (0, 0.5));
        assert_eq!(bracket(&a, 1.0), (1, 0.0));
        assert_eq!(bracket(&a, 2.0), (1, 0.5));
        assert_eq!(bracket(&a, 3.0), (1, 1.0));
        assert_eq!(bracket(&[5.0], 5.0), (0, 0.0));
    }

    #[test]
    fn angles_combine_as_directions() {
        let pi = std::f64::consts::PI;
        let a = [0.0; NS];
        let mut b = [0.0; NS];
        let mut c = [0.0; NS];
        b[9] = pi - 0.1;
        c[9] = -pi + 0.1;
        b[0] = 2.0;
        c[0] = 4.0;
        let (ea, eb, ec) = (entry(&a), entry(&b), entry(&c));
        let mut out = [0.0; NS];
        combine(&[(0.5, &eb), (0.5, &ec)], &mut out);
        assert!((out[9].abs() - pi).abs() < 1e-12, "{}", out[9]);
        assert_eq!(out[0], 3.0);
        // A new entry carries its own unit direction.
        let mut e = [0.0; ES];
        combine(&[(0.25, &eb), (0.75, &ec)], &mut e);
        let want = entry(&std::array::from_fn(|k| e[k]));
        for k in NS..ES {
            assert!((e[k] - want[k]).abs() < 1e-15);
        }
        combine(&[(1.0, &ea)], &mut out);
        assert_eq!(out, a);
    }
}
