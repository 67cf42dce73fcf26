//! Linear supports whose eight coefficients are tables over spin speed (a bearing or seal
//! characterised at a few speeds, as ROSS stores them), interpolated linearly.
//!
//! Between table speeds Ω_j ≤ Ω ≤ Ω_{j+1} every coefficient is
//! a(Ω) = a_j + (a_{j+1} − a_j) (Ω − Ω_j)/(Ω_{j+1} − Ω_j); outside the table the end segment
//! is continued (linear extrapolation) and the result is flagged `extrapolated`, as the
//! database lookup flags clamped points. A one-entry table is constant (never flagged).

use super::error::ModelError;

/// A 2 × 2 coefficient matrix [[a_xx, a_xy], [a_yx, a_yy]].
pub type Coeff2 = [[f64; 2]; 2];

/// A linear support with coefficient tables over speed: F = −K(Ω) [x, y]ᵀ − C(Ω) [ẋ, ẏ]ᵀ.
#[derive(Debug, Clone, PartialEq)]
pub struct TabulatedSupport {
    /// Table speeds Ω_j (rad/s), strictly increasing, at least one.
    pub speeds_rad_s: Vec<f64>,
    /// Stiffness at each table speed (N/m), kij = −∂F_i/∂x_j.
    pub k: Vec<Coeff2>,
    /// Damping at each table speed (N·s/m).
    pub c: Vec<Coeff2>,
}

/// The coefficients of a tabulated support at one speed.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct TableValue {
    /// Stiffness (N/m).
    pub k: Coeff2,
    /// Damping (N·s/m).
    pub c: Coeff2,
    /// The speed lies outside the table and the end segment was extrapolated.
    pub extrapolated: bool,
}

fn lerp(a: &Coeff2, b: &Coeff2, t: f64) -> Coeff2 {
    let mut out = [[0.0; 2]; 2];
    for i in 0..2 {
        for j in 0..2 {
            out[i][j] = a[i][j] + (b[i][j] - a[i][j]) * t;
        }
    }
    out
}

impl TabulatedSupport {
    /// Number of table speeds.
    pub fn len(&self) -> usize {
        self.speeds_rad_s.len()
    }

    /// Whether the table is empty (never for a validated model).
    pub fn is_empty(&self) -> bool {
        self.speeds_rad_s.is_empty()
    }

    /// Whether `speed_rad_s` lies outside [Ω_first, Ω_last] (for tables of ≥ 2 entries).
    pub fn outside(&self, speed_rad_s: f64) -> bool {
        let s = &self.speeds_rad_s;
        s.len() >= 2 && (speed_rad_s < s[0] || speed_rad_s > s[s.len() - 1])
    }

    /// K and C at `speed_rad_s` (rad/s): linear interpolation, linear extrapolation (flagged)
    /// outside the table.
    pub fn at(&self, speed_rad_s: f64) -> TableValue {
        let s = &self.speeds_rad_s;
        if s.len() < 2 {
            return TableValue {
                k: self.k[0],
                c: self.c[0],
                extrapolated: false,
            };
        }
        // Segment j: the last with s[j] ≤ Ω (clamped to the end segments).
        let j = s
            .partition_point(|&v| v <= speed_rad_s)
            .saturating_sub(1)
            .min(s.len() - 2);
        let t = (speed_rad_s - s[j]) / (s[j + 1] - s[j]);
        TableValue {
            k: lerp(&self.k[j], &self.k[j + 1], t),
            c: lerp(&self.c[j], &self.c[j + 1], t),
            extrapolated: self.outside(speed_rad_s),
        }
    }

    /// Checks the table: equal lengths, at least one entry, strictly increasing finite
    /// speeds ≥ 0, finite coefficients, direct stiffness and damping ≥ 0. `key` maps a field
    /// name to the key shown in the error (e.g. `supports[2].kxx`).
    pub fn validate(&self, key: impl Fn(&str) -> String) -> Result<(), ModelError> {
        let n = self.speeds_rad_s.len();
        if n == 0 {
            return Err(ModelError::new(
                key("speeds"),
                "the table needs at least one speed",
            ));
        }
        for (name, len) in [("kxx", self.k.len()), ("cxx", self.c.len())] {
            if len != n {
                return Err(ModelError::new(
                    key(name),
                    format!("{len} table entries for {n} speeds: every coefficient table needs one value per speed"),
                ));
            }
        }
        for (j, &v) in self.speeds_rad_s.iter().enumerate() {
            if !(v.is_finite() && v >= 0.0) {
                return Err(ModelError::new(
                    key("speeds"),
                    format!("speed {j} must be finite and ≥ 0 rad/s, got {v}"),
                ));
            }
            if j > 0 && v <= self.speeds_rad_s[j - 1] {
                return Err(ModelError::new(
                    key("speeds"),
                    format!(
                        "speeds must increase strictly: {} then {v} rad/s",
                        self.speeds_rad_s[j - 1]
                    ),
                ));
            }
        }
        let names = [["kxx", "kxy"], ["kyx", "kyy"]];
        let cnames = [["cxx", "cxy"], ["cyx", "cyy"]];
        for (table, names) in [(&self.k, names), (&self.c, cnames)] {
            for (j, m) in table.iter().enumerate() {
                for a in 0..2 {
                    for b in 0..2 {
                        let v = m[a][b];
                        if !v.is_finite() || (a == b && v < 0.0) {
                            return Err(ModelError::new(
                                key(names[a][b]),
                                format!(
                                    "entry {j} must be a finite number{}, got {v}",
                                    if a == b { " ≥ 0" } else { "" }
                                ),
                            ));
                        }
                    }
                }
            }
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn diag(a: f64) -> Coeff2 {
        [[a, 0.1 * a], [-0.1 * a, 2.0 * a]]
    }

    fn table() -> TabulatedSupport {
        TabulatedSupport {
            speeds_rad_s: vec![0.0, 100.0, 300.0],
            k: vec![diag(1e6), diag(2e6), diag(6e6)],
            c: vec![diag(10.0), diag(20.0), diag(20.0)],
        }
    }

    #[test]
    fn interpolates_linearly_between_and_at_table_speeds() {
        let t = table();
        for (s, k) in [
            (0.0, 1e6),
            (50.0, 1.5e6),
            (100.0, 2e6),
            (200.0, 4e6),
            (300.0, 6e6),
        ] {
            let v = t.at(s);
            assert!((v.k[0][0] - k).abs() < 1e-6 * k, "{s}: {:?}", v.k);
            assert!((v.k[1][1] - 2.0 * k).abs() < 1e-6 * k);
            assert!((v.k[1][0] + 0.1 * k).abs() < 1e-6 * k);
            assert!(!v.extrapolated);
        }
        assert!((t.at(200.0).c[0][0] - 20.0).abs() < 1e-12);
    }

    #[test]
    fn extrapolates_the_end_segments_and_flags_it() {
        let t = table();
        let hi = t.at(400.0);
        assert!(hi.extrapolated);
        assert!((hi.k[0][0] - 8e6).abs() < 1e-3);
        let lo = t.at(-50.0);
        assert!(lo.extrapolated);
        assert!((lo.k[0][0] - 0.5e6).abs() < 1e-3);
    }

    #[test]
    fn a_single_entry_is_constant_and_never_extrapolated() {
        let t = TabulatedSupport {
            speeds_rad_s: vec![10.0],
            k: vec![diag(1e6)],
            c: vec![diag(1.0)],
        };
        let v = t.at(1e4);
        assert_eq!(v.k, diag(1e6));
        assert!(!v.extrapolated);
    }

    #[test]
    fn validation_names_the_bad_field() {
        let mut t = table();
        t.speeds_rad_s[2] = 50.0;
        let e = t.validate(|k| format!("s.{k}")).unwrap_err();
        assert_eq!(e.key, "s.speeds");
        let mut t = table();
        t.k[1][1][1] = -1.0;
        assert_eq!(t.validate(|k| format!("s.{k}")).unwrap_err().key, "s.kyy");
        let mut t = table();
        t.c.pop();
        assert_eq!(t.validate(|k| format!("s.{k}")).unwrap_err().key, "s.cxx");
    }
}
