//! Where a database meets data from elsewhere: a file a user opens, and the rotor model it is
//! used with (docs/limits.md, "Identities").
//!
//! [`Database::from_bytes`] is the structural, bit-exact decoder (any finite value round-trips).
//! A database *from outside* goes through [`Database::read`], which also refuses converged
//! entries that no film can produce ([`Database::check_physical`]); a database used with a
//! model goes through [`check_model`]: the model's fingerprint and journal names must be the
//! database's.

use super::{Database, DbError};
use crate::rotor::RotorModel;

impl Database {
    /// Decodes a database file from outside (CLI `--db`, the page's file input): the
    /// structural decoder followed by [`Database::check_physical`].
    pub fn read(bytes: &[u8]) -> Result<Database, DbError> {
        let db = Database::from_bytes(bytes)?;
        db.check_physical()?;
        Ok(db)
    }

    /// [`DbError::Unphysical`] for the first converged entry (state and bearing converged)
    /// whose attitude or film is impossible: ε ∉ [0, 1), γ ∉ [0, π/2), M_r < 0, p_max < 0 or
    /// h_min ≤ 0. (Finiteness of every converged value is checked by the decoder.)
    pub fn check_physical(&self) -> Result<(), DbError> {
        for (i_load, i_speed, state) in self.cells() {
            for (bearing, r) in state.bearings.iter().enumerate() {
                if !state.is_valid(bearing) {
                    continue;
                }
                let rules: [(&str, f64, bool, &'static str); 5] = [
                    (
                        "eps",
                        r.eccentricity,
                        (0.0..1.0).contains(&r.eccentricity),
                        "in [0, 1)",
                    ),
                    (
                        "gamma",
                        r.inclination_rad,
                        (0.0..std::f64::consts::FRAC_PI_2).contains(&r.inclination_rad),
                        "in [0, π/2) rad",
                    ),
                    ("m_r", r.m_r, r.m_r >= 0.0, "≥ 0"),
                    (
                        "p_max",
                        r.pressure_max_pa,
                        r.pressure_max_pa >= 0.0,
                        "≥ 0 Pa",
                    ),
                    ("h_min", r.film_min_m, r.film_min_m > 0.0, "> 0 m"),
                ];
                if let Some((field, value, _, allowed)) = rules.into_iter().find(|r| !r.2) {
                    return Err(DbError::Unphysical {
                        field: field.to_string(),
                        value,
                        allowed,
                        i_load,
                        i_speed,
                        bearing,
                    });
                }
            }
        }
        Ok(())
    }
}

/// Checks that `db` can be used with `model`: its converged entries are physically possible
/// ([`Database::check_physical`]), the stored fingerprint is
/// [`super::build::model_fingerprint`] of the model ([`DbError::WrongRig`], skipped with
/// `ignore_fingerprint`) and the bearing names are the model's journal-support names in
/// order ([`DbError::BearingNamesDiffer`], never skipped: it decides which column feeds which
/// journal).
pub fn check_model(
    db: &Database,
    model: &RotorModel,
    ignore_fingerprint: bool,
) -> Result<(), DbError> {
    db.check_physical()?;
    let fingerprint = super::build::model_fingerprint(model);
    if !ignore_fingerprint && db.meta().fingerprint != fingerprint {
        return Err(DbError::WrongRig {
            database: db.meta().fingerprint,
            model: fingerprint,
        });
    }
    let journals: Vec<&str> = model
        .journals()
        .into_iter()
        .map(|(_, s, _)| s.name.as_str())
        .collect();
    if db.meta().bearing_names != journals {
        return Err(DbError::BearingNamesDiffer {
            database: db.meta().bearing_names.join(", "),
            model: journals.join(", "),
        });
    }
    Ok(())
}
