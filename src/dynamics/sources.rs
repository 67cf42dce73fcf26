//! Where the oil-film coefficients K_oil, C_oil of eqs. 15–17 come from at a given speed.
//!
//! Every source returns, for a speed, one [`SupportCoefficients`] per journal of the model
//! (in the model's journal order) holding the complete non-symmetric 2 × 2 K and C of
//! eq. 17 — never their traces or symmetric parts.

use nalgebra::Matrix2;

use super::error::{invalid, DynamicsError};
use crate::database::{Interpolated, LookupTable};
use crate::equilibrium::{EquilibriumState, HydrodynamicFilms, PointOptions, Rig};
use crate::rotor::{Assembly, SupportCoefficients};

/// The journal coefficients at one speed.
#[derive(Debug, Clone, PartialEq)]
pub struct JournalCoefficients {
    /// The speed they belong to, rpm (after clamping for a clamped table lookup).
    pub speed_rpm: f64,
    /// One entry per journal, model order: node, K (N/m), C (N·s/m) of eq. 17.
    pub supports: Vec<SupportCoefficients>,
    /// A coordinate was outside the database and clamped to its axis.
    pub clamped: bool,
    /// Some interpolation corner was an unconverged (filled) database entry.
    pub unconverged: bool,
}

/// A source of journal coefficients as a function of speed.
///
/// Closures `FnMut(f64) -> Result<JournalCoefficients, DynamicsError>` are sources too.
pub trait CoefficientSource {
    /// The coefficients at `speed_rpm` (rpm).
    fn at(&mut self, speed_rpm: f64) -> Result<JournalCoefficients, DynamicsError>;
}

impl<F> CoefficientSource for F
where
    F: FnMut(f64) -> Result<JournalCoefficients, DynamicsError>,
{
    fn at(&mut self, speed_rpm: f64) -> Result<JournalCoefficients, DynamicsError> {
        self(speed_rpm)
    }
}

/// Speed-independent coefficients (linear springs and dampers at the journals).
#[derive(Debug, Clone, PartialEq)]
pub struct FixedSource {
    /// The supports.
    pub supports: Vec<SupportCoefficients>,
}

impl FixedSource {
    /// Isotropic K = k I, C = c I at every journal of `asm`.
    pub fn isotropic(asm: &Assembly, k: f64, c: f64) -> Self {
        Self {
            supports: asm
                .journals
                .iter()
                .map(|j| SupportCoefficients::isotropic(j.node, k, c))
                .collect(),
        }
    }
}

impl CoefficientSource for FixedSource {
    fn at(&mut self, speed_rpm: f64) -> Result<JournalCoefficients, DynamicsError> {
        Ok(JournalCoefficients {
            speed_rpm,
            supports: self.supports.clone(),
            clamped: false,
            unconverged: false,
        })
    }
}

/// Bilinear database lookup at a fixed end load F (paper §2.4 end, §2.5).
///
/// Journals are matched to database bearings by name. Outside the grid the lookup either
/// fails ([`DynamicsError::Database`] with `OutOfRange`) or, with `clamp`, uses the nearest
/// axis value and sets [`JournalCoefficients::clamped`].
#[derive(Debug, Clone)]
pub struct TableSource<'a> {
    table: &'a LookupTable,
    /// End load F (N).
    pub load_n: f64,
    /// Clamp coordinates outside the grid (flagged) instead of failing.
    pub clamp: bool,
    nodes: Vec<usize>,
    bearing_index: Vec<usize>,
}

impl<'a> TableSource<'a> {
    /// A source for the journals of `asm` from `table` at end load `load_n` (N).
    pub fn new(
        table: &'a LookupTable,
        asm: &Assembly,
        load_n: f64,
        clamp: bool,
    ) -> Result<Self, DynamicsError> {
        if !load_n.is_finite() {
            return Err(invalid("load", format!("must be finite, got {load_n}")));
        }
        if asm.journals.is_empty() {
            return Err(invalid("model", "has no journal bearings"));
        }
        let names = table.bearing_names();
        let mut bearing_index = Vec::new();
        for j in &asm.journals {
            let b =
                names
                    .iter()
                    .position(|n| n == &j.name)
                    .ok_or_else(|| DynamicsError::Bearing {
                        name: j.name.clone(),
                        message: format!("not in the database (it has {})", names.join(", ")),
                    })?;
            bearing_index.push(b);
        }
        Ok(Self {
            table,
            load_n,
            clamp,
            nodes: asm.journals.iter().map(|j| j.node).collect(),
            bearing_index,
        })
    }

    /// The table.
    pub fn table(&self) -> &LookupTable {
        self.table
    }

    /// The raw interpolated record at a speed (all stored scalars, flags).
    pub fn lookup(&self, speed_rpm: f64) -> Result<Interpolated, DynamicsError> {
        Ok(if self.clamp {
            self.table.lookup_clamped(self.load_n, speed_rpm)?
        } else {
            self.table.lookup(self.load_n, speed_rpm)?
        })
    }
}

impl CoefficientSource for TableSource<'_> {
    fn at(&mut self, speed_rpm: f64) -> Result<JournalCoefficients, DynamicsError> {
        let r = self.lookup(speed_rpm)?;
        let supports = self
            .nodes
            .iter()
            .zip(&self.bearing_index)
            .map(|(&node, &b)| SupportCoefficients {
                node,
                k: r.bearings[b].k_matrix(),
                c: r.bearings[b].c_matrix(),
            })
            .collect();
        Ok(JournalCoefficients {
            speed_rpm: r.speed_rpm,
            supports,
            clamped: r.clamped,
            unconverged: r.any_unconverged,
        })
    }
}

/// Live coupled equilibria (paper §2.4) at a fixed end load, one per requested speed,
/// each warm-started from the solved state nearest in speed.
pub struct LiveSource<'a> {
    rig: &'a Rig,
    films: HydrodynamicFilms,
    /// End load F (N).
    pub load_n: f64,
    /// Options of each coupled solve (coefficients are always extracted).
    pub opts: PointOptions,
    states: Vec<EquilibriumState>,
}

impl<'a> LiveSource<'a> {
    /// A live source for `rig` at end load `load_n` (N).
    pub fn new(rig: &'a Rig, load_n: f64, opts: PointOptions) -> Result<Self, DynamicsError> {
        if !load_n.is_finite() {
            return Err(invalid("load", format!("must be finite, got {load_n}")));
        }
        let films = rig
            .films(1000.0)
            .map_err(|source| DynamicsError::Equilibrium {
                speed_rpm: 1000.0,
                source,
            })?;
        Ok(Self {
            rig,
            films,
            load_n,
            opts: PointOptions {
                coefficients: true,
                ..opts
            },
            states: Vec::new(),
        })
    }

    /// The states solved so far, in the order they were solved.
    pub fn states(&self) -> &[EquilibriumState] {
        &self.states
    }

    /// Seeds the warm start with a state solved elsewhere (e.g. the previous load's).
    pub fn seed(&mut self, state: EquilibriumState) {
        self.states.push(state);
    }
}

impl CoefficientSource for LiveSource<'_> {
    fn at(&mut self, speed_rpm: f64) -> Result<JournalCoefficients, DynamicsError> {
        // Warm start: the solved state nearest in speed at this load, else (seeds from
        // another load) the nearest in speed of any.
        let same_load = |st: &&EquilibriumState| {
            (st.load_n - self.load_n).abs() <= 1e-9 * (1.0 + self.load_n.abs())
        };
        let dist = |a: &&EquilibriumState, b: &&EquilibriumState| {
            (a.speed_rpm - speed_rpm)
                .abs()
                .total_cmp(&(b.speed_rpm - speed_rpm).abs())
        };
        let warm = self
            .states
            .iter()
            .filter(same_load)
            .min_by(dist)
            .or_else(|| self.states.iter().min_by(dist));
        let state = self
            .rig
            .solve(&mut self.films, self.load_n, speed_rpm, warm, &self.opts)
            .map_err(|source| DynamicsError::Equilibrium { speed_rpm, source })?;
        let supports = state
            .bearings
            .iter()
            .map(|b| SupportCoefficients {
                node: b.node,
                k: Matrix2::new(b.k[0][0], b.k[0][1], b.k[1][0], b.k[1][1]),
                c: Matrix2::new(b.c[0][0], b.c[0][1], b.c[1][0], b.c[1][1]),
            })
            .collect();
        self.states.push(state);
        Ok(JournalCoefficients {
            speed_rpm,
            supports,
            clamped: false,
            unconverged: false,
        })
    }
}
