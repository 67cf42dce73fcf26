//! Bearing description: geometry, lubricant, cavitation model, supply grooves and the
//! Reynolds grid (paper §2.3).

use super::error::FilmError;
use serde::{Deserialize, Serialize};
use std::f64::consts::PI;

/// Cavitation treatment of the divergent film.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum Cavitation {
    /// Half-Sommerfeld (the paper): solve the Reynolds equation over the full film, then
    /// truncate negative pressures to zero. Not mass conserving.
    #[default]
    HalfSommerfeld,
    /// Reynolds / Swift–Stieber: p ≥ 0 with the complementarity condition
    /// (p = 0 where the Reynolds residual would ask for suction), solved as a discrete
    /// linear complementarity problem by a primal–dual active-set iteration.
    Reynolds,
}

impl Cavitation {
    /// The names of the models, as model files, the CLI, the page and serde spell them.
    pub const NAMES: [&'static str; 2] = ["half-sommerfeld", "reynolds"];

    /// The name of the model (one of [`Cavitation::NAMES`]).
    pub fn name(self) -> &'static str {
        match self {
            Self::HalfSommerfeld => Self::NAMES[0],
            Self::Reynolds => Self::NAMES[1],
        }
    }
}

/// A cavitation model name that is not one of [`Cavitation::NAMES`].
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
#[error("unknown cavitation model \"{0}\" (expected \"half-sommerfeld\" or \"reynolds\")")]
pub struct UnknownCavitation(pub String);

impl std::str::FromStr for Cavitation {
    type Err = UnknownCavitation;

    /// Parses `half-sommerfeld` or `reynolds` — the one parser of the names (model files,
    /// CLI, page).
    fn from_str(name: &str) -> Result<Self, Self::Err> {
        match name {
            "half-sommerfeld" => Ok(Self::HalfSommerfeld),
            "reynolds" => Ok(Self::Reynolds),
            _ => Err(UnknownCavitation(name.to_string())),
        }
    }
}

/// An axial supply groove over the full bearing length, where p = 0 (ambient supply
/// pressure neglected, as the paper). Angles in the bearing frame, measured like θ
/// (from +x towards +y).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Groove {
    /// Centre angle of the groove, rad.
    pub centre_rad: f64,
    /// Arc width of the groove, rad (0 < width < 2π). Grid nodes whose angular distance
    /// from the centre is at most width/2 are held at p = 0; a groove narrower than the
    /// grid spacing holds its nearest node.
    pub width_rad: f64,
}

/// Reynolds grid: N_θ circumferential nodes (periodic, θ_i = 2π i / N_θ) by N_z axial nodes
/// (both bearing ends included, z*_j = −½ + j/(N_z − 1)).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
pub struct Grid {
    /// Circumferential nodes N_θ: even (composite Simpson over the period), ≥ 12.
    pub n_theta: usize,
    /// Axial nodes N_z including the two ends: odd (composite Simpson), ≥ 5.
    pub n_z: usize,
}

impl Grid {
    /// The default production grid, 72 × 15, chosen by the mesh study of
    /// docs/validation.md: with half-Sommerfeld cavitation its eight coefficients lie within
    /// 0.8 % (of the largest coefficient) of the 2× refined grid at ε = 0.8 for
    /// 0.25 ≤ L/D ≤ 2.
    pub const DEFAULT: Grid = Grid {
        n_theta: 72,
        n_z: 15,
    };

    /// Largest band storage accepted (doubles), about 160 MB.
    pub const MAX_BAND_ENTRIES: usize = 20_000_000;

    /// A grid of `n_theta` × `n_z` nodes (validated by [`Grid::validate`]).
    pub fn new(n_theta: usize, n_z: usize) -> Self {
        Self { n_theta, n_z }
    }

    /// The grid refined by `factor` in both directions (N_θ·f, (N_z − 1)·f + 1 nodes).
    pub fn refined(&self, factor: usize) -> Self {
        Self {
            n_theta: self.n_theta * factor,
            n_z: self.n_z.saturating_sub(1) * factor + 1,
        }
    }

    /// Parses `NTHETAxNZ`, e.g. `72x17`.
    pub fn parse(text: &str) -> Option<Self> {
        let (a, b) = text.split_once(['x', 'X'])?;
        Some(Self::new(a.trim().parse().ok()?, b.trim().parse().ok()?))
    }

    /// Checks parity and size limits.
    pub fn validate(&self) -> Result<(), FilmError> {
        let err = |reason| FilmError::InvalidGrid {
            n_theta: self.n_theta,
            n_z: self.n_z,
            reason,
        };
        if self.n_theta < 12 {
            return Err(err("N_theta must be at least 12"));
        }
        if self.n_theta % 2 != 0 {
            return Err(err("N_theta must be even (periodic composite Simpson)"));
        }
        if self.n_z < 5 {
            return Err(err("N_z must be at least 5 (both ends included)"));
        }
        if self.n_z % 2 == 0 {
            return Err(err("N_z must be odd (composite Simpson)"));
        }
        let m = self.n_z - 2;
        let band = (2 * m).min(self.n_theta);
        let entries = (self.n_theta as u128) * (m as u128) * (band as u128 + 1);
        if entries > Self::MAX_BAND_ENTRIES as u128 {
            return Err(err("grid too large for the banded solver"));
        }
        Ok(())
    }
}

impl Default for Grid {
    fn default() -> Self {
        Self::DEFAULT
    }
}

/// One plain (circular, rigid) journal bearing with an incompressible isoviscous film.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Bearing {
    /// Journal diameter D = 2R, m.
    pub diameter_m: f64,
    /// Bearing length L_b, m.
    pub length_m: f64,
    /// Radial clearance C, m.
    pub clearance_m: f64,
    /// Dynamic viscosity μ, Pa·s.
    pub viscosity_pa_s: f64,
    /// Cavitation model.
    #[serde(default)]
    pub cavitation: Cavitation,
    /// Axial supply grooves (p = 0), none by default.
    #[serde(default)]
    pub grooves: Vec<Groove>,
    /// Reynolds grid.
    #[serde(default)]
    pub grid: Grid,
}

impl Bearing {
    /// A half-Sommerfeld bearing without grooves on the default grid, validated.
    pub fn new(
        diameter_m: f64,
        length_m: f64,
        clearance_m: f64,
        viscosity_pa_s: f64,
    ) -> Result<Self, FilmError> {
        let bearing = Self {
            diameter_m,
            length_m,
            clearance_m,
            viscosity_pa_s,
            cavitation: Cavitation::default(),
            grooves: Vec::new(),
            grid: Grid::default(),
        };
        bearing.validate()?;
        Ok(bearing)
    }

    /// The same bearing on another grid.
    pub fn with_grid(mut self, grid: Grid) -> Self {
        self.grid = grid;
        self
    }

    /// The same bearing with another cavitation model.
    pub fn with_cavitation(mut self, cavitation: Cavitation) -> Self {
        self.cavitation = cavitation;
        self
    }

    /// The same bearing with one more axial groove (angles in rad).
    pub fn with_groove(mut self, centre_rad: f64, width_rad: f64) -> Self {
        self.grooves.push(Groove {
            centre_rad,
            width_rad,
        });
        self
    }

    /// Journal radius R = D/2, m.
    pub fn radius_m(&self) -> f64 {
        0.5 * self.diameter_m
    }

    /// Checks that every parameter is finite and positive and the grid usable.
    pub fn validate(&self) -> Result<(), FilmError> {
        let positive = |name: &'static str, value: f64| {
            if value.is_finite() && value > 0.0 {
                Ok(())
            } else {
                Err(FilmError::InvalidParameter {
                    name,
                    value,
                    reason: "must be finite and positive",
                })
            }
        };
        positive("diameter_m", self.diameter_m)?;
        positive("length_m", self.length_m)?;
        positive("clearance_m", self.clearance_m)?;
        positive("viscosity_pa_s", self.viscosity_pa_s)?;
        if self.clearance_m >= 0.5 * self.diameter_m {
            return Err(FilmError::InvalidParameter {
                name: "clearance_m",
                value: self.clearance_m,
                reason: "must be smaller than the journal radius",
            });
        }
        // Conditioning of the Reynolds matrix: its θ and z couplings scale as 1 and (D/L)²;
        // outside [0.01, 100] one swamps the other in double precision (a diameter of 1e10 m
        // with L = 15 mm made the matrix numerically indefinite).
        let ld = self.length_m / self.diameter_m;
        if !(1e-2..=1e2).contains(&ld) {
            return Err(FilmError::InvalidParameter {
                name: "length_m / diameter_m",
                value: ld,
                reason: "must lie in [0.01, 100] (plain journal bearings have L/D of 0.2 to 2)",
            });
        }
        if self.clearance_m < 1e-6 * self.radius_m() {
            return Err(FilmError::InvalidParameter {
                name: "clearance_m / radius",
                value: self.clearance_m / self.radius_m(),
                reason: "must be at least 1e-6 (journal bearings have C/R of about 1e-3)",
            });
        }
        for groove in &self.grooves {
            if !groove.centre_rad.is_finite() {
                return Err(FilmError::InvalidParameter {
                    name: "groove centre_rad",
                    value: groove.centre_rad,
                    reason: "must be finite",
                });
            }
            if !(groove.width_rad.is_finite()
                && groove.width_rad > 0.0
                && groove.width_rad < 2.0 * PI)
            {
                return Err(FilmError::InvalidParameter {
                    name: "groove width_rad",
                    value: groove.width_rad,
                    reason: "must lie in (0, 2π)",
                });
            }
        }
        let total: f64 = self.grooves.iter().map(|g| g.width_rad).sum();
        if total >= 2.0 * PI {
            return Err(FilmError::InvalidParameter {
                name: "grooves (total width_rad)",
                value: total,
                reason:
                    "must stay below 2π: grooves covering the whole circumference leave no film",
            });
        }
        self.grid.validate()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn grid_parses_and_validates() {
        assert_eq!(Grid::parse("72x17"), Some(Grid::new(72, 17)));
        assert_eq!(Grid::parse("72"), None);
        assert!(Grid::new(72, 17).validate().is_ok());
        assert!(Grid::new(71, 17).validate().is_err());
        assert!(Grid::new(72, 16).validate().is_err());
        assert!(Grid::new(8, 17).validate().is_err());
        assert!(Grid::new(72, 3).validate().is_err());
        assert!(Grid::new(100_000, 10_001).validate().is_err());
        assert_eq!(Grid::new(72, 17).refined(2), Grid::new(144, 33));
    }

    #[test]
    fn bearing_rejects_bad_geometry() {
        assert!(Bearing::new(0.06, 0.066, 30e-6, 9e-3).is_ok());
        for bad in [0.0, -1.0, f64::NAN, f64::INFINITY] {
            assert!(Bearing::new(bad, 0.066, 30e-6, 9e-3).is_err());
            assert!(Bearing::new(0.06, bad, 30e-6, 9e-3).is_err());
            assert!(Bearing::new(0.06, 0.066, bad, 9e-3).is_err());
            assert!(Bearing::new(0.06, 0.066, 30e-6, bad).is_err());
        }
        assert!(Bearing::new(0.06, 0.066, 0.04, 9e-3).is_err());
        let grooved = Bearing::new(0.06, 0.066, 30e-6, 9e-3)
            .unwrap()
            .with_groove(0.0, 0.0);
        assert!(grooved.validate().is_err());
        assert_eq!("reynolds".parse(), Ok(Cavitation::Reynolds));
        assert_eq!(
            "gumbel".parse::<Cavitation>(),
            Err(UnknownCavitation("gumbel".into()))
        );
        for name in Cavitation::NAMES {
            assert_eq!(name.parse::<Cavitation>().unwrap().name(), name);
        }
    }
}
