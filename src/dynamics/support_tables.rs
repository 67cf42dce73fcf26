//! Speed-dependent linear supports in the dynamic analyses: a [`CoefficientSource`] that
//! adds the model's tabulated supports ([`crate::rotor::TabulatedSupport`], interpolated
//! linearly over speed) to the journal coefficients of another source, and records the
//! speeds at which a table had to be extrapolated (flagged in every output, as clamped
//! database lookups are).
//!
//! Constant linear supports are already in the eigen-model's K₀, C₀; pinned supports are
//! eliminated from it. A model without journals uses [`WithSupportTables::linear`]: the
//! inner source is empty, and the whole analysis (Campbell, critical speeds, unbalance)
//! runs on the linear supports alone.

use super::error::DynamicsError;
use super::sources::{CoefficientSource, FixedSource, JournalCoefficients};
use crate::rotor::{Assembly, TabulatedSupportAt};
use crate::units::rpm_to_rad_s;

/// Journal coefficients from `inner` plus the tabulated supports at each speed.
pub struct WithSupportTables<'a, S> {
    inner: S,
    tables: &'a [TabulatedSupportAt],
    extrapolated_rpm: Vec<f64>,
}

impl<'a> WithSupportTables<'a, FixedSource> {
    /// The tabulated supports of `asm` alone (a model without journals).
    pub fn linear(asm: &'a Assembly) -> Self {
        Self::new(
            FixedSource {
                supports: Vec::new(),
            },
            asm,
        )
    }
}

impl<'a, S: CoefficientSource> WithSupportTables<'a, S> {
    /// `inner`'s journal coefficients plus the tabulated supports of `asm`.
    pub fn new(inner: S, asm: &'a Assembly) -> Self {
        Self {
            inner,
            tables: &asm.tabulated,
            extrapolated_rpm: Vec::new(),
        }
    }

    /// Speeds (rpm) asked so far that lie outside some support table, ascending, each once.
    pub fn extrapolated_rpm(&self) -> &[f64] {
        &self.extrapolated_rpm
    }

    /// The inner source.
    pub fn inner(&self) -> &S {
        &self.inner
    }
}

impl<S: CoefficientSource> CoefficientSource for WithSupportTables<'_, S> {
    fn at(&mut self, speed_rpm: f64) -> Result<JournalCoefficients, DynamicsError> {
        let mut coef = self.inner.at(speed_rpm)?;
        let w = rpm_to_rad_s(coef.speed_rpm);
        let mut outside = false;
        for t in self.tables {
            let v = t.table.at(w);
            outside |= v.extrapolated;
            coef.supports.push(crate::rotor::SupportCoefficients {
                node: t.node,
                k: nalgebra::Matrix2::new(v.k[0][0], v.k[0][1], v.k[1][0], v.k[1][1]),
                c: nalgebra::Matrix2::new(v.c[0][0], v.c[0][1], v.c[1][0], v.c[1][1]),
            });
        }
        if outside {
            if let Err(p) = self
                .extrapolated_rpm
                .binary_search_by(|x| x.total_cmp(&speed_rpm))
            {
                self.extrapolated_rpm.insert(p, speed_rpm);
            }
        }
        Ok(coef)
    }
}
