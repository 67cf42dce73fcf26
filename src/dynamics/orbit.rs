//! The synchronous orbit of a node from its complex response amplitudes (X, Y), with
//! x(t) = Re(X e^{iΩt}), y(t) = Re(Y e^{iΩt}) as in [`super::unbalance`].
//!
//! With z = x + i y = F e^{iΩt} + B e^{−iΩt}, F = (X + iY)/2 (forward circle, the sense of
//! rotation, +x towards +y) and B = conj(X − iY)/2 (backward circle): the orbit is an
//! ellipse with semi-major axis |F| + |B|, semi-minor axis ||F| − |B||, major axis at the
//! angle (arg F + arg B)/2 from +x, whirling forward when |F| > |B|, backward when |F| < |B|
//! and straight-line (no whirl) when they are equal.

use serde::Serialize;

use crate::rotor::Complex64;

/// Whirl sense of a synchronous orbit.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
pub enum OrbitWhirl {
    /// In the sense of rotation.
    Forward,
    /// Against it.
    Backward,
    /// A straight line (|F| = |B| to 1e-9 of the major axis), or no motion.
    Straight,
}

/// One node's orbit.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Orbit {
    /// Node index.
    pub node: usize,
    /// Semi-major axis (m).
    pub major_m: f64,
    /// Semi-minor axis (m).
    pub minor_m: f64,
    /// Angle of the major axis from +x towards +y (degrees, (−90, 90]).
    pub major_angle_deg: f64,
    /// Whirl sense.
    pub whirl: OrbitWhirl,
    /// One revolution, `n` points (x, y) in m, from Ωt = 0.
    pub points: Vec<(f64, f64)>,
}

/// The orbit of `node` from (X, Y), sampled at `n` points per revolution.
pub fn orbit(node: usize, x: Complex64, y: Complex64, n: usize) -> Orbit {
    let i = Complex64::new(0.0, 1.0);
    let f = (x + i * y) / 2.0;
    let b = (x - i * y).conj() / 2.0;
    let (rf, rb) = (f.norm(), b.norm());
    let major = rf + rb;
    let whirl = if (rf - rb).abs() <= 1e-9 * major || major == 0.0 {
        OrbitWhirl::Straight
    } else if rf > rb {
        OrbitWhirl::Forward
    } else {
        OrbitWhirl::Backward
    };
    let mut angle = (0.5 * (f.arg() + b.arg())).to_degrees();
    while angle > 90.0 {
        angle -= 180.0;
    }
    while angle <= -90.0 {
        angle += 180.0;
    }
    let points = (0..n)
        .map(|k| {
            let e = Complex64::from_polar(1.0, std::f64::consts::TAU * k as f64 / n as f64);
            ((x * e).re, (y * e).re)
        })
        .collect();
    Orbit {
        node,
        major_m: major,
        minor_m: (rf - rb).abs(),
        major_angle_deg: angle,
        whirl,
        points,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn c(re: f64, im: f64) -> Complex64 {
        Complex64::new(re, im)
    }

    #[test]
    fn a_forward_circle_has_equal_axes_and_whirls_forward() {
        // x = r cos Ωt, y = r sin Ωt: X = r, Y = −i r.
        let o = orbit(3, c(2e-5, 0.0), c(0.0, -2e-5), 8);
        assert!((o.major_m - 2e-5).abs() < 1e-18 && (o.minor_m - 2e-5).abs() < 1e-18);
        assert_eq!(o.whirl, OrbitWhirl::Forward);
        assert!((o.points[2].1 - 2e-5).abs() < 1e-18, "quarter turn at +y");
    }

    #[test]
    fn an_ellipse_backward_with_its_major_axis_along_y() {
        // x = a cos Ωt, y = −b sin Ωt (backward), a < b: X = a, Y = i b.
        let o = orbit(0, c(1.0, 0.0), c(0.0, 3.0), 360);
        assert_eq!(o.whirl, OrbitWhirl::Backward);
        assert!((o.major_m - 3.0).abs() < 1e-12 && (o.minor_m - 1.0).abs() < 1e-12);
        assert!(
            (o.major_angle_deg.abs() - 90.0).abs() < 1e-9,
            "{}",
            o.major_angle_deg
        );
        let rmax = o.points.iter().map(|p| p.0.hypot(p.1)).fold(0.0, f64::max);
        assert!((rmax - 3.0).abs() < 1e-9);
    }

    #[test]
    fn a_straight_line_orbit_does_not_whirl() {
        // x = y = cos Ωt: a line at 45°.
        let o = orbit(0, c(1.0, 0.0), c(1.0, 0.0), 16);
        assert_eq!(o.whirl, OrbitWhirl::Straight);
        assert!(o.minor_m < 1e-12);
        assert!((o.major_m - 2f64.sqrt()).abs() < 1e-12);
        assert!((o.major_angle_deg - 45.0).abs() < 1e-9);
    }
}
