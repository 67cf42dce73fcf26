//! Full (two-sided) spectra of orbits over whole revolutions, in multiples of the running
//! speed (1X), with their peaks; and the synchronous (1X) harmonic of a coordinate.
//!
//! The orbit z(t) = x(t) + i y(t) of N equally spaced samples over K whole revolutions is
//! windowed (Hann, w_n = ½ − ½ cos(2πn/N)) after removing its mean, and evaluated at the
//! orders ν = k/(2K) (half-bin spacing, −ν_max ≤ ν ≤ ν_max):
//!
//! Z(ν) = Σ w_n z_n e^{−i 2π ν n/N·K} / Σ w_n,
//!
//! so a circular whirl z = A e^{i ν₀ Ω t} (ν₀ > 0 forward, < 0 backward) shows as a peak of
//! height A at ν₀. Peaks are local maxima refined by a parabola through the three highest
//! samples (order and height).

use serde::Serialize;
use std::f64::consts::TAU;

/// One spectral peak.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Peak {
    /// Frequency as a multiple of the running speed (negative: backward whirl).
    pub order: f64,
    /// Frequency, Hz (signed like `order`).
    pub frequency_hz: f64,
    /// Circular whirl amplitude at that frequency, m.
    pub amplitude_m: f64,
}

/// A full spectrum of one orbit.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Spectrum {
    /// Orders ν (frequency / 1X), increasing.
    pub orders: Vec<f64>,
    /// |Z(ν)|, m.
    pub amplitude_m: Vec<f64>,
    /// Peaks above 2 % of the largest, by decreasing amplitude (at most 8).
    pub peaks: Vec<Peak>,
}

impl Spectrum {
    /// The largest peak (None for a motionless orbit).
    pub fn dominant(&self) -> Option<Peak> {
        self.peaks.first().copied()
    }
}

/// The full spectrum of the orbit (x, y) sampled `per_rev` times per revolution over whole
/// revolutions (the last `per_rev·K` samples are used, K = len / per_rev), up to ±`max_order`,
/// at running speed `speed_rpm`.
pub fn orbit_spectrum(
    x: &[f64],
    y: &[f64],
    per_rev: usize,
    max_order: f64,
    speed_rpm: f64,
) -> Spectrum {
    let revs = x.len().min(y.len()) / per_rev.max(1);
    let n = revs * per_rev;
    if n < 2 || max_order.is_nan() || max_order <= 0.0 {
        return Spectrum {
            orders: Vec::new(),
            amplitude_m: Vec::new(),
            peaks: Vec::new(),
        };
    }
    let (x, y) = (&x[x.len() - n..], &y[y.len() - n..]);
    let mx = x.iter().sum::<f64>() / n as f64;
    let my = y.iter().sum::<f64>() / n as f64;
    let w: Vec<f64> = (0..n)
        .map(|k| 0.5 - 0.5 * (TAU * k as f64 / n as f64).cos())
        .collect();
    let wsum: f64 = w.iter().sum();
    let kmax = (max_order * 2.0 * revs as f64).floor() as i64;
    let mut orders = Vec::with_capacity((2 * kmax + 1) as usize);
    let mut amplitude = Vec::with_capacity(orders.capacity());
    for k in -kmax..=kmax {
        let nu = k as f64 / (2.0 * revs as f64);
        // Phase per sample: 2π ν / per_rev.
        let step = TAU * nu / per_rev as f64;
        let (cs, sn) = (step.cos(), step.sin());
        let (mut c, mut s) = (1.0f64, 0.0f64);
        let (mut re, mut im) = (0.0, 0.0);
        for i in 0..n {
            let (zr, zi) = (w[i] * (x[i] - mx), w[i] * (y[i] - my));
            // z e^{−iφ} with e^{−iφ} = c − i s.
            re += zr * c + zi * s;
            im += zi * c - zr * s;
            let c2 = c * cs - s * sn;
            s = s * cs + c * sn;
            c = c2;
        }
        orders.push(nu);
        amplitude.push(re.hypot(im) / wsum);
    }
    let peaks = find_peaks(&orders, &amplitude, speed_rpm / 60.0);
    Spectrum {
        orders,
        amplitude_m: amplitude,
        peaks,
    }
}

fn find_peaks(orders: &[f64], a: &[f64], f1x_hz: f64) -> Vec<Peak> {
    let top = a.iter().fold(0.0f64, |m, &v| m.max(v));
    if top.is_nan() || top <= 0.0 {
        return Vec::new();
    }
    let mut peaks = Vec::new();
    for k in 1..a.len().saturating_sub(1) {
        if a[k] >= a[k - 1] && a[k] > a[k + 1] && a[k] >= 0.02 * top {
            let (p, q, r) = (a[k - 1], a[k], a[k + 1]);
            let denom = p - 2.0 * q + r;
            let d = if denom < 0.0 {
                (0.5 * (p - r) / denom).clamp(-0.5, 0.5)
            } else {
                0.0
            };
            let order = orders[k] + d * (orders[k + 1] - orders[k]);
            peaks.push(Peak {
                order,
                frequency_hz: order * f1x_hz,
                amplitude_m: q - 0.25 * (p - r) * d,
            });
        }
    }
    peaks.sort_by(|a, b| b.amplitude_m.total_cmp(&a.amplitude_m));
    peaks.truncate(8);
    peaks
}

/// The synchronous harmonic X of a coordinate sampled `per_rev` times per revolution over
/// its last whole revolutions (at least two): x(t) ≈ mean + |X| cos(Ωt + arg X), where
/// `omega_t0` is the spin angle Ω t of the first sample used. Hann-weighted,
/// X = 2 Σ w_n x_n e^{−iΩt_n} / Σ w_n, which is exact for the 1X component over whole
/// revolutions (the window's transform vanishes at 0 and 2X there) and suppresses leakage
/// from other frequencies (a decaying free transient) by the window's side lobes.
/// Returns (|X|, arg X in rad).
pub fn synchronous_harmonic(x: &[f64], per_rev: usize, omega_t0: f64) -> (f64, f64) {
    let revs = x.len() / per_rev.max(1);
    let n = revs * per_rev;
    if n == 0 {
        return (0.0, 0.0);
    }
    let x = &x[x.len() - n..];
    let (mut re, mut im, mut wsum) = (0.0, 0.0, 0.0);
    for (i, v) in x.iter().enumerate() {
        let w = 0.5 - 0.5 * (TAU * i as f64 / n as f64).cos();
        let ph = omega_t0 + TAU * i as f64 / per_rev as f64;
        re += w * v * ph.cos();
        im -= w * v * ph.sin();
        wsum += w;
    }
    let (re, im) = (2.0 * re / wsum, 2.0 * im / wsum);
    (re.hypot(im), im.atan2(re))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_circular_whirl_shows_at_its_order_with_its_radius() {
        let per_rev = 64;
        let revs = 16;
        let (a, nu) = (2e-6, 0.43);
        let (mut x, mut y) = (Vec::new(), Vec::new());
        for i in 0..per_rev * revs {
            let ph = TAU * nu * i as f64 / per_rev as f64;
            x.push(1e-5 + a * ph.cos() + 1e-7 * (TAU * i as f64 / per_rev as f64).cos());
            y.push(a * ph.sin());
        }
        let s = orbit_spectrum(&x, &y, per_rev, 3.0, 6000.0);
        let p = s.dominant().unwrap();
        // Parabolic refinement on the Hann main lobe: order to 0.2 bin (1/K), height to 3 %.
        assert!((p.order - nu).abs() < 0.2 / revs as f64, "{p:?}");
        assert!((p.amplitude_m - a).abs() < 0.03 * a, "{p:?}");
        assert!((p.frequency_hz - nu * 100.0).abs() < 0.1);
    }

    #[test]
    fn the_synchronous_harmonic_recovers_amplitude_and_phase() {
        let per_rev = 48;
        let x: Vec<f64> = (0..per_rev * 5)
            .map(|i| 3.0 + 2.0 * (TAU * i as f64 / per_rev as f64 + 0.7).cos())
            .collect();
        let (amp, ph) = synchronous_harmonic(&x, per_rev, 0.0);
        assert!((amp - 2.0).abs() < 1e-12 && (ph - 0.7).abs() < 1e-12);
    }
}
