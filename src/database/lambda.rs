//! The flexible-deformation index M_r (eq. 6) and λ_RMS, the global RMS balance of its two
//! terms over the directly converged database states, with a cluster-bootstrap CI.
//!
//! Definition (also in `docs/database-format.md`). Over the set P of valid (state, bearing)
//! pairs — the state's coupled equilibrium converged and the bearing's entry converged —
//!
//! RMS(ε) = √(Σ_P ε² / |P|),  RMS(q_r) = √(Σ_P q_r² / |P|),
//! λ_RMS = RMS(ε) / RMS(q_r) = √(Σ_P ε² / Σ_P q_r²),
//!
//! the λ for which the two terms of M_r, ε and λ q_r, have equal RMS over the database.
//!
//! Confidence interval: the pairs of one operating state are correlated (one coupled
//! solution), so the resampling unit is the state (a *cluster*). Each bootstrap sample draws
//! as many clusters as there are, uniformly with replacement, from a [`SplitMix64`] stream
//! seeded with `seed`, and recomputes λ from the drawn clusters' sums. The 95 % CI is the
//! 2.5 % and 97.5 % percentiles of the sample λs, by linear interpolation between order
//! statistics (Hyndman–Fan type 7: position h = (n − 1) p in the sorted samples).

use super::DbError;

/// Bootstrap samples used by `db-info` (the paper's 1000).
pub const DEFAULT_BOOTSTRAP_SAMPLES: usize = 1000;

/// Seed of the bootstrap stream used by `db-info`.
pub const DEFAULT_BOOTSTRAP_SEED: u64 = 0x0526_5545_4445_4201;

/// The dimensionless inclination term q_r = (L_b / 2C) tan γ of eq. 6.
///
/// `l_b` bearing length, m; `clearance` radial clearance C, m; `gamma` inclination angle, rad.
pub fn inclination_term(l_b: f64, clearance: f64, gamma: f64) -> f64 {
    l_b / (2.0 * clearance) * gamma.tan()
}

/// The flexible-deformation index M_r = √(ε² + (λ q_r)²) of eq. 6.
pub fn flexible_deformation_index(eps: f64, q_r: f64, lambda: f64) -> f64 {
    eps.hypot(lambda * q_r)
}

/// One cluster's (operating state's) sums over its valid bearings.
#[derive(Clone, Copy, Debug, Default, PartialEq, serde::Serialize)]
pub struct ClusterSums {
    /// Σ ε² over the state's valid bearings.
    pub sum_eps2: f64,
    /// Σ q_r² over the state's valid bearings.
    pub sum_qr2: f64,
    /// Number of valid bearings.
    pub n_pairs: usize,
}

/// λ_RMS with its cluster-bootstrap percentile CI.
#[derive(Clone, Debug, PartialEq, serde::Serialize)]
pub struct LambdaRms {
    /// λ_RMS = √(Σ ε² / Σ q_r²) over all valid pairs.
    pub lambda: f64,
    /// 2.5 % percentile of the bootstrap λs.
    pub ci_low: f64,
    /// 97.5 % percentile of the bootstrap λs.
    pub ci_high: f64,
    /// Clusters (converged states with ≥ 1 valid bearing).
    pub n_states: usize,
    /// Valid (state, bearing) pairs.
    pub n_pairs: usize,
    /// Bootstrap samples.
    pub n_samples: usize,
    /// Seed of the bootstrap stream.
    pub seed: u64,
}

/// λ_RMS = √(Σ ε² / Σ q_r²) over the clusters; [`DbError::DegenerateLambda`] if there is no
/// pair or Σ q_r² is zero (or a sum is not finite).
pub fn lambda_rms(clusters: &[ClusterSums]) -> Result<f64, DbError> {
    let (a, b, n) = clusters.iter().fold((0.0, 0.0, 0usize), |(a, b, n), c| {
        (a + c.sum_eps2, b + c.sum_qr2, n + c.n_pairs)
    });
    if n == 0 {
        return Err(DbError::DegenerateLambda {
            what: "no converged (state, bearing) pair".into(),
        });
    }
    if !(b > 0.0 && b.is_finite() && a.is_finite()) {
        return Err(DbError::DegenerateLambda {
            what: format!("Σ ε² = {a}, Σ q_r² = {b}"),
        });
    }
    Ok((a / b).sqrt())
}

/// λ_RMS and its `n_samples`-sample cluster-bootstrap 95 % percentile CI (module docs).
///
/// A bootstrap sample whose drawn clusters all have q_r = 0 gives λ = +∞ (sorted last). Fails
/// like [`lambda_rms`], with [`DbError::BadCounts`] if `n_samples` is 0, or with
/// [`DbError::TooLarge`] above [`crate::limits::MAX_BOOTSTRAP_SAMPLES`] (before allocating).
pub fn lambda_rms_bootstrap(
    clusters: &[ClusterSums],
    n_samples: usize,
    seed: u64,
) -> Result<LambdaRms, DbError> {
    if n_samples == 0 {
        return Err(DbError::BadCounts {
            what: "the bootstrap needs at least one sample".into(),
        });
    }
    crate::limits::check_count(
        "bootstrap samples",
        n_samples as u128,
        crate::limits::MAX_BOOTSTRAP_SAMPLES,
        "beyond ~10 000 samples the 95 % percentiles no longer move",
    )
    .map_err(DbError::TooLarge)?;
    let lambda = lambda_rms(clusters)?;
    let n = clusters.len();
    let mut rng = SplitMix64::new(seed);
    let mut samples: Vec<f64> = (0..n_samples)
        .map(|_| {
            let (mut a, mut b) = (0.0, 0.0);
            for _ in 0..n {
                let c = &clusters[rng.below(n as u64) as usize];
                a += c.sum_eps2;
                b += c.sum_qr2;
            }
            if b > 0.0 {
                (a / b).sqrt()
            } else {
                f64::INFINITY
            }
        })
        .collect();
    samples.sort_by(f64::total_cmp);
    Ok(LambdaRms {
        lambda,
        ci_low: percentile(&samples, 0.025),
        ci_high: percentile(&samples, 0.975),
        n_states: n,
        n_pairs: clusters.iter().map(|c| c.n_pairs).sum(),
        n_samples,
        seed,
    })
}

/// Type-7 percentile of sorted, non-empty `x`.
fn percentile(x: &[f64], p: f64) -> f64 {
    let h = (x.len() - 1) as f64 * p;
    let lo = h.floor() as usize;
    let hi = (lo + 1).min(x.len() - 1);
    let w = h - lo as f64;
    if w == 0.0 || x[hi] == x[lo] {
        x[lo]
    } else {
        x[lo] + w * (x[hi] - x[lo])
    }
}

/// SplitMix64 (Steele, Lea & Flood 2014): a tiny deterministic 64-bit generator, identical on
/// every platform; ample for bootstrap resampling.
#[derive(Clone, Debug)]
pub struct SplitMix64 {
    state: u64,
}

impl SplitMix64 {
    /// A generator seeded with `seed`.
    pub fn new(seed: u64) -> SplitMix64 {
        SplitMix64 { state: seed }
    }

    /// The next 64 random bits.
    pub fn next_u64(&mut self) -> u64 {
        self.state = self.state.wrapping_add(0x9e37_79b9_7f4a_7c15);
        let mut z = self.state;
        z = (z ^ (z >> 30)).wrapping_mul(0xbf58_476d_1ce4_e5b9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94d0_49bb_1331_11eb);
        z ^ (z >> 31)
    }

    /// A draw from 0..n (n ≥ 1) by multiply-shift, ⌊r · n / 2^64⌋ (bias < n / 2^64).
    pub fn below(&mut self, n: u64) -> u64 {
        ((u128::from(self.next_u64()) * u128::from(n)) >> 64) as u64
    }

    /// A uniform draw from [0, 1) with 53 random bits.
    pub fn next_f64(&mut self) -> f64 {
        (self.next_u64() >> 11) as f64 * (1.0 / (1u64 << 53) as f64)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn splitmix64_reference_sequence() {
        // First outputs for seed 1234567 of the reference C implementation (Vigna,
        // prng.di.unimi.it/splitmix64.c).
        let mut r = SplitMix64::new(1_234_567);
        assert_eq!(r.next_u64(), 6_457_827_717_110_365_317);
        assert_eq!(r.next_u64(), 3_203_168_211_198_807_973);
        assert_eq!(r.next_u64(), 9_817_491_932_198_370_423);
    }

    #[test]
    fn below_stays_in_range() {
        let mut r = SplitMix64::new(9);
        let mut counts = [0usize; 5];
        for _ in 0..50_000 {
            counts[r.below(5) as usize] += 1;
        }
        // Each bin expects 10 000 with σ ≈ 89; 5σ bounds.
        assert!(
            counts.iter().all(|&c| (9_550..=10_450).contains(&c)),
            "{counts:?}"
        );
    }

    #[test]
    fn m_r_and_q_r_follow_eq_6() {
        assert!((flexible_deformation_index(0.3, 0.2, 2.0) - 0.5).abs() < 1e-15);
        let q = inclination_term(0.01, 50e-6, 1e-3);
        assert!((q - 100.0 * 1e-3f64.tan()).abs() < 1e-15);
    }

    #[test]
    fn percentile_type_7() {
        let x = [1.0, 2.0, 3.0, 4.0, 5.0];
        assert_eq!(percentile(&x, 0.0), 1.0);
        assert_eq!(percentile(&x, 1.0), 5.0);
        assert_eq!(percentile(&x, 0.5), 3.0);
        assert!((percentile(&x, 0.1) - 1.4).abs() < 1e-15);
    }

    #[test]
    fn lambda_by_hand() {
        // ε² sums 9 + 16 = 25, q_r² sums 1 + 3 = 4: λ = 2.5.
        let c = [
            ClusterSums {
                sum_eps2: 9.0,
                sum_qr2: 1.0,
                n_pairs: 2,
            },
            ClusterSums {
                sum_eps2: 16.0,
                sum_qr2: 3.0,
                n_pairs: 1,
            },
        ];
        assert_eq!(lambda_rms(&c).unwrap(), 2.5);
        assert!(matches!(
            lambda_rms(&[]),
            Err(DbError::DegenerateLambda { .. })
        ));
        let zero = [ClusterSums {
            sum_eps2: 1.0,
            sum_qr2: 0.0,
            n_pairs: 1,
        }];
        assert!(matches!(
            lambda_rms(&zero),
            Err(DbError::DegenerateLambda { .. })
        ));
    }
}
