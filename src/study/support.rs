//! Support redistribution (paper §3.1): coupled equilibria along the end load at fixed
//! speeds, and the quantities of Figs. 8, 10–12 computed from them — M_r, the
//! non-dimensional coefficients, the traces T_r(K) = K_xx + K_yy, T_r(C) = C_xx + C_yy and
//! their percentage changes.

use serde::Serialize;

use super::StudyError;
use crate::database::build::{self, BuildOptions};
use crate::database::{BearingRecord, Database, StateRecord};
use crate::equilibrium::{PointOptions, Rig};
use crate::film::Bearing;

/// The coupled equilibria of one speed along increasing end load.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct LoadColumn {
    /// Spin speed, rpm.
    pub speed_rpm: f64,
    /// End loads F, N (increasing).
    pub loads_n: Vec<f64>,
    /// One record per load (unconverged records for failed points).
    pub states: Vec<StateRecord>,
}

/// The builder options equivalent to the study's point options (same λ and Newton
/// controls, the rig's own film grid, the builder's default warm-start relaxation — the
/// shipped database's settings when the point options are the defaults).
pub fn build_options(opts: &PointOptions) -> BuildOptions {
    BuildOptions {
        grid: None,
        lambda: opts.lambda,
        newton: opts.newton,
        ..BuildOptions::default()
    }
}

/// Solves one speed column with the database builder's continuation
/// ([`crate::database::build::solve_column`]: warm start along increasing load, cold and
/// neighbour retries; failures become unconverged records).
pub fn solve_column(
    rig: &Rig,
    loads_n: &[f64],
    speed_rpm: f64,
    opts: &PointOptions,
) -> Result<LoadColumn, StudyError> {
    if loads_n.windows(2).any(|w| w[1] <= w[0]) {
        return Err(StudyError::Input("loads must be increasing".into()));
    }
    let states = build::solve_column(rig, loads_n, speed_rpm, &build_options(opts));
    Ok(LoadColumn {
        speed_rpm,
        loads_n: loads_n.to_vec(),
        states,
    })
}

/// The column of a database at speed index `j` (the stored records, not filled).
pub fn column_from_database(db: &Database, j: usize) -> Option<LoadColumn> {
    let speed_rpm = *db.speeds().get(j)?;
    let mut states = Vec::with_capacity(db.n_loads());
    for i in 0..db.n_loads() {
        states.push(db.state(i, j)?.clone());
    }
    Some(LoadColumn {
        speed_rpm,
        loads_n: db.loads().to_vec(),
        states,
    })
}

/// T_r(K) = K_xx + K_yy, N/m (paper §3.1).
pub fn trace_k(r: &BearingRecord) -> f64 {
    r.k[0][0] + r.k[1][1]
}

/// T_r(C) = C_xx + C_yy, N·s/m.
pub fn trace_c(r: &BearingRecord) -> f64 {
    r.c[0][0] + r.c[1][1]
}

/// Reference force of the non-dimensional coefficients, F₀ = μ Ω R L (R/C)² (N), so that
/// K̄ = K C / F₀ and C̄ = C Ω C / F₀. It depends on the bearing and the speed only, so at a
/// fixed speed the percentage change of a non-dimensional trace equals that of the
/// dimensional one.
pub fn reference_force(b: &Bearing, speed_rpm: f64) -> f64 {
    let omega = crate::units::rpm_to_rad_s(speed_rpm);
    let r = b.radius_m();
    let rc = r / b.clearance_m;
    b.viscosity_pa_s * omega * r * b.length_m * rc * rc
}

/// Non-dimensional K̄ and C̄ of a record (row-major as the record).
pub fn dimensionless(
    r: &BearingRecord,
    b: &Bearing,
    speed_rpm: f64,
) -> ([[f64; 2]; 2], [[f64; 2]; 2]) {
    let f0 = reference_force(b, speed_rpm);
    let omega = crate::units::rpm_to_rad_s(speed_rpm);
    let c = b.clearance_m;
    let mut kk = [[0.0; 2]; 2];
    let mut cc = [[0.0; 2]; 2];
    for i in 0..2 {
        for j in 0..2 {
            kk[i][j] = r.k[i][j] * c / f0;
            cc[i][j] = r.c[i][j] * omega * c / f0;
        }
    }
    (kk, cc)
}

impl LoadColumn {
    /// Number of states that converged.
    pub fn converged(&self) -> usize {
        self.states.iter().filter(|s| s.converged).count()
    }

    /// (F, value) of bearing `b` at every valid state.
    pub fn series(&self, b: usize, f: impl Fn(&BearingRecord) -> f64) -> Vec<(f64, f64)> {
        self.loads_n
            .iter()
            .zip(&self.states)
            .filter(|(_, s)| s.is_valid(b))
            .map(|(&l, s)| (l, f(&s.bearings[b])))
            .collect()
    }

    /// The record of bearing `b` at load index `i` if valid.
    pub fn at(&self, i: usize, b: usize) -> Option<&BearingRecord> {
        let s = self.states.get(i)?;
        s.is_valid(b).then(|| &s.bearings[b])
    }

    /// The record of bearing `b` at load `load_n` (exact grid value) if valid.
    pub fn at_load(&self, load_n: f64, b: usize) -> Option<&BearingRecord> {
        let i = self
            .loads_n
            .iter()
            .position(|&l| (l - load_n).abs() <= 1e-9 * (1.0 + load_n.abs()))?;
        self.at(i, b)
    }

    /// Percentage change of `f` of bearing `b` from the first to the last load; `None` when
    /// either end did not converge or the first value is zero.
    pub fn change_pct(&self, b: usize, f: impl Fn(&BearingRecord) -> f64) -> Option<f64> {
        let first = self.at(0, b)?;
        let last = self.at(self.loads_n.len().checked_sub(1)?, b)?;
        pct(f(first), f(last))
    }

    /// Percentage change of `f` of bearing `b` between two loads on the grid.
    pub fn change_pct_between(
        &self,
        b: usize,
        from_n: f64,
        to_n: f64,
        f: impl Fn(&BearingRecord) -> f64,
    ) -> Option<f64> {
        pct(f(self.at_load(from_n, b)?), f(self.at_load(to_n, b)?))
    }
}

/// 100 (b − a)/a; `None` when a is zero or either is not finite.
pub fn pct(a: f64, b: f64) -> Option<f64> {
    (a != 0.0 && a.is_finite() && b.is_finite()).then(|| 100.0 * (b - a) / a)
}

/// Whether the values of `series` rise (`rising`) or fall from end to end and never move
/// the other way by more than `slack` (relative to the end-to-end change).
pub fn monotone(series: &[(f64, f64)], rising: bool, slack: f64) -> bool {
    if series.len() < 2 {
        return false;
    }
    let s = if rising { 1.0 } else { -1.0 };
    let total = s * (series[series.len() - 1].1 - series[0].1);
    if total <= 0.0 {
        return false;
    }
    series
        .windows(2)
        .all(|w| s * (w[1].1 - w[0].1) >= -slack * total)
}

/// Support-redistribution summary of one column (percentage changes from the first to the
/// last load for each bearing).
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct TraceChanges {
    /// Speed, rpm.
    pub speed_rpm: f64,
    /// Load range, N.
    pub loads_n: (f64, f64),
    /// Change of T_r(K) per bearing, %.
    pub tr_k_pct: Vec<Option<f64>>,
    /// Change of T_r(C) per bearing, %.
    pub tr_c_pct: Vec<Option<f64>>,
    /// Change of M_r per bearing, %.
    pub m_r_pct: Vec<Option<f64>>,
    /// T_r(K) per bearing at the first and the last load, N/m.
    pub tr_k_ends: Vec<Option<(f64, f64)>>,
}

impl TraceChanges {
    /// From a column.
    pub fn of(col: &LoadColumn) -> Self {
        let nb = col.states.first().map_or(0, |s| s.bearings.len());
        let last = col.loads_n.len().saturating_sub(1);
        TraceChanges {
            speed_rpm: col.speed_rpm,
            loads_n: (
                col.loads_n.first().copied().unwrap_or(f64::NAN),
                col.loads_n.last().copied().unwrap_or(f64::NAN),
            ),
            tr_k_pct: (0..nb).map(|b| col.change_pct(b, trace_k)).collect(),
            tr_c_pct: (0..nb).map(|b| col.change_pct(b, trace_c)).collect(),
            m_r_pct: (0..nb).map(|b| col.change_pct(b, |r| r.m_r)).collect(),
            tr_k_ends: (0..nb)
                .map(|b| Some((trace_k(col.at(0, b)?), trace_k(col.at(last, b)?))))
                .collect(),
        }
    }
}

/// Where a coefficient series changes sign: the abscissae (linear interpolation) of every
/// sign change of y along the series.
pub fn sign_changes(series: &[(f64, f64)]) -> Vec<f64> {
    series
        .windows(2)
        .filter(|w| w[0].1 != 0.0 && w[0].1.signum() != w[1].1.signum())
        .map(|w| {
            let (x0, y0) = w[0];
            let (x1, y1) = w[1];
            x0 + (x1 - x0) * y0 / (y0 - y1)
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn percentages_monotonicity_and_sign_changes() {
        assert_eq!(pct(2.0, 3.0), Some(50.0));
        assert_eq!(pct(0.0, 3.0), None);
        let up = [(0.0, 1.0), (1.0, 2.0), (2.0, 1.95), (3.0, 4.0)];
        assert!(monotone(&up, true, 0.05));
        assert!(!monotone(&up, true, 0.01));
        assert!(!monotone(&up, false, 1.0));
        let s = sign_changes(&[(0.0, 1.0), (1.0, -1.0), (2.0, -2.0), (4.0, 2.0)]);
        assert_eq!(s.len(), 2);
        assert!((s[0] - 0.5).abs() < 1e-15 && (s[1] - 3.0).abs() < 1e-15);
    }

    #[test]
    fn reference_force_scales_the_coefficients() {
        let b = Bearing::new(0.025, 0.025, 45e-6, 0.01).unwrap();
        let f0 = reference_force(&b, 3000.0);
        // μ Ω R L (R/C)² by hand: 0.01 · 314.159 · 0.0125 · 0.025 · (0.0125/45e-6)².
        let by_hand = 0.01 * 314.159_265_358_979_3 * 0.0125 * 0.025 * (0.0125f64 / 45e-6).powi(2);
        assert!((f0 - by_hand).abs() < 1e-12 * by_hand);
        let mut r = BearingRecord::unconverged();
        r.k = [[f0 / 45e-6, 0.0], [0.0, 2.0 * f0 / 45e-6]];
        r.c = [[f0 / (45e-6 * 314.159_265_358_979_3), 0.0], [0.0, 0.0]];
        let (k, c) = dimensionless(&r, &b, 3000.0);
        assert!((k[0][0] - 1.0).abs() < 1e-12 && (k[1][1] - 2.0).abs() < 1e-12);
        assert!((c[0][0] - 1.0).abs() < 1e-12);
    }
}
