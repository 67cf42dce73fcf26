//! Realistic-looking synthetic data for the plot tests and benchmarks (shared by
//! tests/plots.rs and benches/kernels.rs via `#[path]`). Shapes follow the paper's figures
//! (Figs. 8–15) qualitatively; none of these numbers is a physics result.
#![allow(dead_code)]

use rotorlab::plot::*;
use std::f64::consts::PI;

/// Short-bearing-like pressure of an eccentric, inclined journal on an nθ × nz grid
/// (θ 0…360°, z* −½…½), in MPa, half-Sommerfeld (negative pressures clipped to 0); and the
/// film H = 1 − ε cos(θ − φ) − k z* cos(θ − α) of eq. 7 on the same grid.
pub fn field(n_theta: usize, n_z: usize, eps: f64, k: f64) -> (PressureMapData, FilmThicknessData) {
    let phi = 50f64.to_radians();
    let alpha = 60f64.to_radians();
    let theta: Vec<f64> = (0..n_theta)
        .map(|i| 360.0 * i as f64 / (n_theta - 1) as f64)
        .collect();
    let z: Vec<f64> = (0..n_z)
        .map(|j| -0.5 + j as f64 / (n_z - 1) as f64)
        .collect();
    let h = |t: f64, zs: f64| {
        let tr = t.to_radians();
        1.0 - eps * (tr - phi).cos() - k * zs * (tr - alpha).cos()
    };
    let mut values = Vec::with_capacity(n_theta * n_z);
    for &zs in &z {
        for &t in &theta {
            let tr = t.to_radians();
            let hh = h(t, zs);
            let p = 3.0 * (0.25 - zs * zs) * eps * (tr - phi).sin() / hh.powi(3);
            values.push(p.max(0.0));
        }
    }
    let mut hmin = (f64::INFINITY, 0.0, 0.0);
    for &zs in &z {
        for &t in &theta {
            let v = h(t, zs);
            if v < hmin.0 {
                hmin = (v, t, zs);
            }
        }
    }
    let marker = FieldMarker {
        theta_deg: hmin.1,
        z: hmin.2,
        value: hmin.0,
        label: format!("H_min = {:.3}", hmin.0),
    };
    let pressure = PressureMapData {
        title: format!("J4 pressure field (ε = {eps}, k = {k})"),
        theta_deg: theta.clone(),
        z: z.clone(),
        z_symbol: "z*".to_string(),
        z_unit: String::new(),
        values,
        value_symbol: "p".to_string(),
        value_unit: "MPa".to_string(),
        p_max: None,
        h_min: Some(marker.clone()),
    };
    let stations = [-0.5, 0.0, 0.5]
        .iter()
        .map(|&zs| FilmStation {
            label: format!("z* = {zs:+.1}"),
            h: theta.iter().map(|&t| h(t, zs)).collect(),
        })
        .collect();
    let film = FilmThicknessData {
        title: "J4 film thickness".to_string(),
        theta_deg: theta,
        h_label: "H = h/C (–)".to_string(),
        stations,
        h_min: Some(marker),
    };
    (pressure, film)
}

/// M_r versus end load for J1–J4 (Fig. 8 trend: J4 strengthens, J1 and J3 weaken, J2
/// flat), with the live point on J4.
pub fn mr_chart(n: usize) -> LineChartData {
    let loads: Vec<f64> = (0..n).map(|i| 30.0 * i as f64 / (n - 1) as f64).collect();
    type Curve = (&'static str, fn(f64) -> f64);
    let curves: [Curve; 4] = [
        ("J1", |f| 0.22 - 0.004 * f),
        ("J2", |f| 0.31 + 0.0004 * f),
        ("J3", |f| 0.30 - 0.003 * f + 0.00005 * f * f),
        ("J4", |f| 0.21 + 0.028 * f + 0.0002 * f * f),
    ];
    LineChartData {
        title: "M_r versus end load at 3000 rpm".to_string(),
        x_label: "end load F (N)".to_string(),
        y_label: "M_r (–)".to_string(),
        series: curves
            .iter()
            .map(|(l, f)| Series {
                label: l.to_string(),
                points: loads.iter().map(|&x| (x, f(x))).collect(),
                kind: SeriesKind::Line,
            })
            .collect(),
        markers: vec![PointMarker {
            label: "live point (F = 12.5 N)".to_string(),
            x: 12.5,
            y: 0.21 + 0.028 * 12.5 + 0.0002 * 12.5 * 12.5,
            series: Some(3),
        }],
        log_y: false,
        y_from_zero: true,
    }
}

/// T_r(K_i) versus load on a log axis (Fig. 12a trend: J4 grows ~47×).
pub fn trk_chart() -> LineChartData {
    let loads: Vec<f64> = (0..=30).map(|i| i as f64).collect();
    let growth = [(-0.161, "J1"), (0.159, "J2"), (-0.638, "J3")];
    let mut series: Vec<Series> = growth
        .iter()
        .map(|&(g, l)| Series {
            label: l.to_string(),
            points: loads
                .iter()
                .map(|&f| (f, 2.0e7 * (1.0 + g * f / 30.0)))
                .collect(),
            kind: SeriesKind::LineAndPoints,
        })
        .collect();
    series.push(Series {
        label: "J4".to_string(),
        points: loads
            .iter()
            .map(|&f| (f, 2.66e6 * (47.0f64).powf(f / 30.0)))
            .collect(),
        kind: SeriesKind::LineAndPoints,
    });
    LineChartData {
        title: "Direct-stiffness trace T_r(K_i) at 2884 rpm".to_string(),
        x_label: "end load F (N)".to_string(),
        y_label: "T_r(K) (N/m)".to_string(),
        series,
        markers: vec![],
        log_y: true,
        y_from_zero: false,
    }
}

fn crossing(speeds: &[f64], freqs: &[f64]) -> Option<(f64, f64)> {
    for k in 1..speeds.len() {
        let g0 = freqs[k - 1] - speeds[k - 1] / 60.0;
        let g1 = freqs[k] - speeds[k] / 60.0;
        if g0 * g1 <= 0.0 && g0 != g1 {
            let t = g0 / (g0 - g1);
            let s = speeds[k - 1] + t * (speeds[k] - speeds[k - 1]);
            return Some((s, s / 60.0));
        }
    }
    None
}

/// Four branches with gyroscopic splitting, criticals where they cross 1X, and an
/// unstable tail on H2 (Fig. 13 style).
pub fn campbell(n: usize) -> CampbellData {
    let speeds: Vec<f64> = (0..n)
        .map(|i| 1000.0 + 7000.0 * i as f64 / (n - 1) as f64)
        .collect();
    let defs = [
        ("FW", Whirl::Forward, 47.6, 0.00012),
        ("BW", Whirl::Backward, 48.5, -0.00010),
        ("H1", Whirl::Forward, 96.0, 0.0009),
        ("H2", Whirl::Backward, 99.0, -0.0011),
    ];
    let mut branches = vec![];
    let mut criticals = vec![];
    for (label, whirl, f0, slope) in defs {
        let freq: Vec<f64> = speeds.iter().map(|&s| f0 + slope * (s - 1000.0)).collect();
        let unstable = if label == "H2" {
            speeds.iter().map(|&s| s > 7200.0).collect()
        } else {
            vec![]
        };
        if let Some((s, f)) = crossing(&speeds, &freq) {
            criticals.push(CriticalSpeed {
                label: label.to_string(),
                speed_rpm: s,
                freq_hz: f,
            });
        }
        branches.push(CampbellBranch {
            label: label.to_string(),
            whirl,
            speed_rpm: speeds.clone(),
            freq_hz: freq,
            unstable,
        });
    }
    CampbellData {
        title: "Campbell diagram, F = 25 N".to_string(),
        branches,
        excitation_orders: vec![1.0],
        criticals,
        current_speed_rpm: None,
    }
}

pub fn shaft_z(n: usize) -> Vec<f64> {
    (0..n).map(|i| 600.0 * i as f64 / (n - 1) as f64).collect()
}

pub fn supports() -> Vec<(String, f64)> {
    vec![
        ("J1".to_string(), 40.0),
        ("J2".to_string(), 220.0),
        ("J3".to_string(), 400.0),
        ("J4".to_string(), 560.0),
    ]
}

/// Four branches × two states, x and y components along a 600 mm shaft (Fig. 14 style).
pub fn modes(n: usize) -> ModeShapeData {
    let z = shaft_z(n);
    let branch = |label: &str, m: f64, phase: f64, tilt: f64| ModeBranch {
        label: label.to_string(),
        shapes: ["F = 0 N", "F = 25 N"]
            .iter()
            .enumerate()
            .map(|(s, st)| {
                let d = 1.0 - 0.04 * s as f64;
                ModeShapeCurve {
                    label: st.to_string(),
                    x: z.iter()
                        .map(|&zz| d * (m * PI * zz / 600.0 + phase).sin())
                        .collect(),
                    y: z.iter()
                        .map(|&zz| tilt * d * (m * PI * zz / 600.0 + phase).cos())
                        .collect(),
                }
            })
            .collect(),
    };
    ModeShapeData {
        title: "Mode shapes of the synchronous branches".to_string(),
        z_mm: z.clone(),
        supports: supports()
            .into_iter()
            .map(|(label, z_mm)| ShaftMark { label, z_mm })
            .collect(),
        disks: [("D1", 130.0), ("D2", 310.0), ("D3", 480.0)]
            .iter()
            .map(|&(l, z_mm)| ShaftMark {
                label: l.to_string(),
                z_mm,
            })
            .collect(),
        branches: vec![
            branch("FW 2884 rpm", 1.0, 0.0, 0.3),
            branch("BW 2895 rpm", 1.0, 0.2, -0.3),
            branch("H1 5760 rpm", 2.0, 0.0, 0.5),
            branch("H2 5940 rpm", 3.0, 0.1, -0.5),
        ],
    }
}

/// Two measures × two states for FW, BW, H1, H2 (Fig. 15 style, H2 ≈ 23× FW).
pub fn participation() -> ParticipationData {
    ParticipationData {
        title: "Support participation per branch".to_string(),
        branches: ["FW", "BW", "H1", "H2"]
            .iter()
            .map(|s| s.to_string())
            .collect(),
        measures: vec![
            ParticipationMeasure {
                title: "bearing-stiffness participation".to_string(),
                unit: "%".to_string(),
                series: vec![
                    BarSeries {
                        label: "low deformation".to_string(),
                        values: vec![0.0614, 0.0598, 0.412, 1.449],
                    },
                    BarSeries {
                        label: "high deformation".to_string(),
                        values: vec![0.0620, 0.0601, 0.431, 1.502],
                    },
                ],
            },
            ParticipationMeasure {
                title: "bearing-location displacement participation".to_string(),
                unit: "%".to_string(),
                series: vec![
                    BarSeries {
                        label: "low deformation".to_string(),
                        values: vec![0.00257, 0.00249, 0.0171, 0.0568],
                    },
                    BarSeries {
                        label: "high deformation".to_string(),
                        values: vec![0.00259, 0.00251, 0.0176, 0.0589],
                    },
                ],
            },
        ],
        log_y: true,
    }
}

/// A statically deflected shaft sagging under its weight and an end load on the right.
pub fn rotor(n: usize) -> RotorSketchData {
    let z = shaft_z(n);
    let y_um: Vec<f64> = z
        .iter()
        .map(|&zz| {
            6.0 * (PI * zz / 180.0).sin().abs() + 18.0 * ((zz - 560.0) / 40.0).max(0.0).powi(2)
        })
        .collect();
    let x_um: Vec<f64> = z.iter().map(|&zz| 1.5 * (PI * zz / 300.0).sin()).collect();
    RotorSketchData {
        title: "Rotor: static deflection and journal positions".to_string(),
        z_mm: z,
        x_um,
        y_um,
        shaft_diameter_mm: 20.0,
        planes: SketchPlanes::Both,
        disks: [("D1", 130.0), ("D2", 310.0), ("D3", 480.0)]
            .iter()
            .map(|&(l, z_mm)| DiskSketch {
                label: l.to_string(),
                z_mm,
                width_mm: 20.0,
                diameter_mm: 80.0,
            })
            .collect(),
        supports: supports()
            .into_iter()
            .map(|(label, z_mm)| SupportSketch { label, z_mm })
            .collect(),
        journals: vec![
            JournalSketch {
                label: "J1".into(),
                xi: 0.18,
                eta: 0.35,
                kx: 0.02,
                ky: -0.15,
            },
            JournalSketch {
                label: "J2".into(),
                xi: 0.25,
                eta: 0.45,
                kx: 0.0,
                ky: 0.05,
            },
            JournalSketch {
                label: "J3".into(),
                xi: 0.20,
                eta: 0.38,
                kx: -0.03,
                ky: 0.2,
            },
            JournalSketch {
                label: "J4".into(),
                xi: 0.30,
                eta: 0.78,
                kx: 0.05,
                ky: 0.55,
            },
        ],
    }
}
