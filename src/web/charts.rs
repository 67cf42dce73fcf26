//! What the page's charts show, as plain plot data (src/plot types), built from the live
//! state ([`LiveState`]) and the database ([`LookupTable`]). No JavaScript here: the canvas
//! wiring is in `canvas.rs`; this part is tested natively and under node.

use serde::Serialize;

use super::live::{LiveBearing, LiveState};
use crate::database::{flexible_deformation_index, Database, DbError, LookupTable};
use crate::plot::{
    CampbellData, DiskSketch, FieldMarker, FilmStation, FilmThicknessData, JournalSketch,
    LineChartData, ModeShapeData, ParticipationData, PointMarker, PressureMapData, RotorSketchData,
    Series, SeriesKind, SketchPlanes, SupportSketch,
};
use crate::rotor::RotorModel;

/// Every chart of the page, by the id the page uses for its canvas.
pub const CHART_IDS: [&str; 11] = [
    "pressure",
    "film",
    "rotor",
    "mr",
    "k",
    "c",
    "trk",
    "ratio",
    "campbell",
    "modes",
    "participation",
];

/// The data of one chart.
#[derive(Debug, Clone, PartialEq)]
pub enum ChartData {
    /// 1a: the pressure heat map.
    Pressure(PressureMapData),
    /// 1b: the film thickness.
    Film(FilmThicknessData),
    /// 2: the rotor sketch.
    Rotor(RotorSketchData),
    /// 3, 4: line charts.
    Line(LineChartData),
    /// 5: the Campbell diagram.
    Campbell(CampbellData),
    /// 6: mode shapes.
    Modes(ModeShapeData),
    /// 7: participation bars.
    Participation(ParticipationData),
}

impl ChartData {
    /// The CSV of the data behind the chart.
    pub fn to_csv(&self) -> String {
        match self {
            ChartData::Pressure(d) => d.to_csv(),
            ChartData::Film(d) => d.to_csv(),
            ChartData::Rotor(d) => d.to_csv(),
            ChartData::Line(d) => d.to_csv(),
            ChartData::Campbell(d) => d.to_csv(),
            ChartData::Modes(d) => d.to_csv(),
            ChartData::Participation(d) => d.to_csv(),
        }
    }
}

pub use crate::view::DatabaseSummary;

/// Bootstrap samples of the λ_RMS CI in the page's database summary (the page shows λ_RMS;
/// fewer samples than the study's 1000 keep the page load quick).
const PAGE_BOOTSTRAP_SAMPLES: usize = 200;

/// Geometry of the default rig the sketch needs (from the model, not the solve).
#[derive(Debug, Clone, PartialEq)]
struct RigSketch {
    shaft_diameter_mm: f64,
    disks: Vec<DiskSketch>,
    supports: Vec<SupportSketch>,
}

impl RigSketch {
    fn new(model: &RotorModel) -> Self {
        let z = model.node_z();
        let rho = model.materials.first().map_or(7850.0, |m| m.rho);
        let disks = model
            .disks
            .iter()
            .map(|d| {
                // From the inertia of a thin solid disk, I_p = m d²/8 → d, and m = ρ π d²/4 w
                // → w (the model keeps only mass and inertias; for a disk with the shaft's
                // bore this overestimates d by (d_i/d)²/2, 0.5 % for the default rig).
                let dia = (8.0 * d.polar_inertia / d.mass).sqrt();
                let width = d.mass / (rho * std::f64::consts::PI * dia * dia / 4.0);
                DiskSketch {
                    label: d.name.clone(),
                    z_mm: z[d.node] * 1e3,
                    width_mm: width * 1e3,
                    diameter_mm: dia * 1e3,
                }
            })
            .collect();
        let supports = model
            .supports
            .iter()
            .map(|s| SupportSketch {
                label: s.name.clone(),
                z_mm: z[s.node] * 1e3,
            })
            .collect();
        // The shaft's diameter: the outer diameter covering the greatest length (journal
        // sleeves and collars are short).
        let mut by_od: Vec<(f64, f64)> = Vec::new();
        for seg in &model.segments {
            match by_od.iter_mut().find(|(od, _)| *od == seg.od) {
                Some((_, len)) => *len += seg.length,
                None => by_od.push((seg.od, seg.length)),
            }
        }
        let shaft = by_od
            .iter()
            .max_by(|a, b| a.1.total_cmp(&b.1))
            .map_or(0.0, |(od, _)| *od);
        RigSketch {
            shaft_diameter_mm: shaft * 1e3,
            disks,
            supports,
        }
    }
}

/// The page's chart state: database table, live state, user choices, dynamics results.
#[derive(Debug, Clone)]
pub struct Board {
    table: Option<LookupTable>,
    db_lambda: f64,
    live: Option<LiveState>,
    /// λ of eq. 6 for the M_r chart.
    pub lambda: f64,
    /// The bearing shown in detail (index).
    pub bearing: usize,
    sketch: RigSketch,
    bearing_names: Vec<String>,
    /// Campbell, mode shapes, participation from `DynamicsSession` (when available).
    pub dynamics: Option<(CampbellData, ModeShapeData, ParticipationData)>,
}

impl Default for Board {
    fn default() -> Self {
        Self::new()
    }
}

/// Pressure in a readable unit: (scale from Pa, unit).
fn pressure_unit(p_max: f64) -> (f64, &'static str) {
    if p_max >= 1e6 {
        (1e-6, "MPa")
    } else {
        (1e-3, "kPa")
    }
}

/// `v` with 3 significant digits (no exponent for the page's ranges).
pub fn fmt3(v: f64) -> String {
    if !v.is_finite() {
        return "–".into();
    }
    if v == 0.0 {
        return "0".into();
    }
    let decimals = (2 - v.abs().log10().floor() as i32).clamp(0, 12) as usize;
    format!("{v:.decimals$}")
}

impl Board {
    /// An empty board for the default rig.
    pub fn new() -> Self {
        let model = RotorModel::default_rig();
        Board {
            table: None,
            db_lambda: crate::database::DEFAULT_LAMBDA,
            live: None,
            lambda: crate::equilibrium::DEFAULT_LAMBDA,
            bearing: model.journals().len().saturating_sub(1),
            bearing_names: model
                .journals()
                .iter()
                .map(|(_, s, _)| s.name.clone())
                .collect(),
            sketch: RigSketch::new(&model),
            dynamics: None,
        }
    }

    /// Decodes a database file (`data/default-rig.rldb`) and builds its lookup table.
    /// On error the previous table (if any) is kept.
    pub fn load_database(&mut self, bytes: &[u8]) -> Result<DatabaseSummary, DbError> {
        let db = Database::read(bytes)?;
        let table = db.lookup_table()?;
        let summary = DatabaseSummary::new(&db, "data/default-rig.rldb", PAGE_BOOTSTRAP_SAMPLES);
        self.db_lambda = db.meta().lambda;
        self.table = Some(table);
        Ok(summary)
    }

    /// Whether a database is loaded.
    pub fn has_database(&self) -> bool {
        self.table.is_some()
    }

    /// λ of the M_r stored in the database.
    pub fn database_lambda(&self) -> f64 {
        self.db_lambda
    }

    /// Sets the live state.
    pub fn set_live(&mut self, s: LiveState) {
        self.live = Some(s);
    }

    /// The live state.
    pub fn live(&self) -> Option<&LiveState> {
        self.live.as_ref()
    }

    /// Bearing names of the rig.
    pub fn bearing_names(&self) -> &[String] {
        &self.bearing_names
    }

    fn live_bearing(&self) -> Option<&LiveBearing> {
        self.live.as_ref()?.bearings.get(self.bearing)
    }

    /// The data of chart `id` ([`CHART_IDS`]); `None` when there is nothing to show yet
    /// (no live state, or no dynamics result for charts 5–7).
    pub fn chart(&self, id: &str) -> Option<ChartData> {
        self.live.as_ref()?;
        Some(match id {
            "pressure" => ChartData::Pressure(self.pressure_map()?),
            "film" => ChartData::Film(self.film_thickness()?),
            "rotor" => ChartData::Rotor(self.rotor_sketch()?),
            "mr" => ChartData::Line(self.mr_chart()),
            "k" => ChartData::Line(self.coefficient_chart(false)),
            "c" => ChartData::Line(self.coefficient_chart(true)),
            "trk" => ChartData::Line(self.trace_chart()),
            "ratio" => ChartData::Line(self.ratio_chart()),
            "campbell" => {
                // The Campbell sweep belongs to the load; the live speed is marked on it.
                let mut c = self.dynamics.as_ref()?.0.clone();
                c.current_speed_rpm = self.live.as_ref().map(|l| l.speed_rpm);
                ChartData::Campbell(c)
            }
            "modes" => ChartData::Modes(self.dynamics.as_ref()?.1.clone()),
            "participation" => ChartData::Participation(self.dynamics.as_ref()?.2.clone()),
            _ => return None,
        })
    }

    /// Chart 1a: p(θ, z) of the selected bearing, z in mm from the bearing centre; the grid
    /// is closed at θ = 360° (a copy of θ = 0) so that the map spans the full circle.
    pub fn pressure_map(&self) -> Option<PressureMapData> {
        let live = self.live.as_ref()?;
        let b = self.live_bearing()?;
        let [nt, nz] = live.grid;
        if b.pressure_pa.len() != nt * nz {
            return None;
        }
        let (scale, unit) = pressure_unit(b.pressure_max_pa);
        let theta_deg: Vec<f64> = (0..=nt).map(|i| 360.0 * i as f64 / nt as f64).collect();
        let z: Vec<f64> = (0..nz)
            .map(|j| (-0.5 + j as f64 / (nz - 1) as f64) * b.length_m * 1e3)
            .collect();
        let mut values = Vec::with_capacity((nt + 1) * nz);
        for j in 0..nz {
            for i in 0..=nt {
                values.push(b.pressure_pa[(i % nt) * nz + j] * scale);
            }
        }
        let h_um = b.film_min_m * 1e6;
        Some(PressureMapData {
            title: format!("{} pressure field p(θ, z)", b.name),
            theta_deg,
            z,
            z_symbol: "z".into(),
            z_unit: "mm".into(),
            values,
            value_symbol: "p".into(),
            value_unit: unit.into(),
            p_max: None,
            h_min: Some(FieldMarker {
                theta_deg: b.film_min_at[0],
                z: b.film_min_at[1] * b.length_m * 1e3,
                value: h_um,
                label: format!("h_min = {} µm", fmt3(h_um)),
            }),
        })
    }

    /// Chart 1b: h(θ) in µm of the selected bearing at z* = −½, 0, +½ (eq. 7), h_min marked.
    pub fn film_thickness(&self) -> Option<FilmThicknessData> {
        let b = self.live_bearing()?;
        let n = 181;
        let theta_deg: Vec<f64> = (0..n).map(|i| 360.0 * i as f64 / (n - 1) as f64).collect();
        let c_um = b.clearance_m * 1e6;
        let stations = [-0.5, 0.0, 0.5]
            .iter()
            .map(|&zs| FilmStation {
                label: format!("z* = {zs:+.1}").replace("+0.0", "0"),
                h: theta_deg
                    .iter()
                    .map(|t| {
                        let t = t.to_radians();
                        c_um * (1.0 - (b.xi + b.kx * zs) * t.cos() - (b.eta + b.ky * zs) * t.sin())
                    })
                    .collect(),
            })
            .collect();
        let h_um = b.film_min_m * 1e6;
        Some(FilmThicknessData {
            title: format!("{} film thickness h(θ)", b.name),
            theta_deg,
            h_label: "h (µm)".into(),
            stations,
            h_min: Some(FieldMarker {
                theta_deg: b.film_min_at[0],
                z: b.film_min_at[1],
                value: h_um,
                label: format!("h_min = {} µm", fmt3(h_um)),
            }),
        })
    }

    /// Chart 2: the deflected shaft (µm) with disks and supports, journals in their
    /// clearance circles.
    pub fn rotor_sketch(&self) -> Option<RotorSketchData> {
        let live = self.live.as_ref()?;
        Some(RotorSketchData {
            title: format!(
                "Static deflection at F = {} N, {} rpm",
                fmt3(live.load_n),
                live.speed_rpm.round()
            ),
            z_mm: live.node_z_m.iter().map(|z| z * 1e3).collect(),
            x_um: live.x_m.iter().map(|x| x * 1e6).collect(),
            y_um: live.y_m.iter().map(|y| y * 1e6).collect(),
            shaft_diameter_mm: self.sketch.shaft_diameter_mm,
            planes: SketchPlanes::Both,
            disks: self.sketch.disks.clone(),
            supports: self.sketch.supports.clone(),
            journals: live
                .bearings
                .iter()
                .map(|b| JournalSketch {
                    label: b.name.clone(),
                    xi: b.xi,
                    eta: b.eta,
                    kx: b.kx,
                    ky: b.ky,
                })
                .collect(),
        })
    }

    /// The database column at the current speed: (load, per-bearing records), clamped to
    /// the database's speed range.
    fn column(&self) -> Vec<(f64, Vec<crate::database::BearingRecord>)> {
        let (Some(t), Some(speed)) = (self.table.as_ref(), self.live.as_ref().map(|l| l.speed_rpm))
        else {
            return Vec::new();
        };
        t.loads()
            .iter()
            .filter_map(|&f| t.lookup_clamped(f, speed).ok().map(|r| (f, r.bearings)))
            .collect()
    }

    fn speed_text(&self) -> String {
        self.live.as_ref().map_or(String::new(), |l| {
            format!(" at {} rpm", l.speed_rpm.round())
        })
    }

    /// One series per bearing over the database column at the live speed, `value` of each
    /// record against the load, and the live state's point on each (`live`).
    fn per_bearing(
        &self,
        value: impl Fn(&crate::database::BearingRecord) -> f64,
        live: impl Fn(&LiveBearing) -> f64,
    ) -> (Vec<Series>, Vec<PointMarker>) {
        let col = self.column();
        let series = self
            .bearing_names
            .iter()
            .enumerate()
            .map(|(b, name)| Series {
                label: name.clone(),
                points: col
                    .iter()
                    .map(|(f, r)| (*f, r.get(b).map_or(f64::NAN, &value)))
                    .collect(),
                kind: SeriesKind::Line,
            })
            .collect();
        let markers = self.live.as_ref().map_or(Vec::new(), |l| {
            l.bearings
                .iter()
                .enumerate()
                .map(|(b, lb)| PointMarker {
                    label: "live point".into(),
                    x: l.load_n,
                    y: live(lb),
                    series: Some(b),
                })
                .collect()
        });
        (series, markers)
    }

    /// Chart 3: M_r(λ) versus load for every bearing from the database at the live speed,
    /// M_r recomputed for the chosen λ from the stored ε and q_r; the live points marked.
    pub fn mr_chart(&self) -> LineChartData {
        let lambda = self.lambda;
        let (series, markers) = self.per_bearing(
            |r| flexible_deformation_index(r.eccentricity, r.q_r, lambda),
            |lb| lb.m_r(lambda),
        );
        LineChartData {
            title: format!(
                "M_r (λ = {}) versus end load{}",
                fmt3(lambda),
                self.speed_text()
            ),
            x_label: "end load F (N)".into(),
            y_label: "M_r (–)".into(),
            series,
            markers,
            log_y: false,
            y_from_zero: true,
        }
    }

    /// Chart 4a/4b: K_ij (MN/m) or C_ij (kN·s/m) of the selected bearing versus load.
    pub fn coefficient_chart(&self, damping: bool) -> LineChartData {
        let col = self.column();
        let b = self.bearing;
        let (scale, sym, unit) = if damping {
            (1e-3, "C", "kN·s/m")
        } else {
            (1e-6, "K", "MN/m")
        };
        let pick = |k: &[[f64; 2]; 2], c: &[[f64; 2]; 2], i: usize, j: usize| {
            if damping {
                c[i][j]
            } else {
                k[i][j]
            }
        };
        let ij = [(0, 0, "xx"), (0, 1, "xy"), (1, 0, "yx"), (1, 1, "yy")];
        let series = ij
            .iter()
            .map(|&(i, j, s)| Series {
                label: format!("{sym}_{s}"),
                points: col
                    .iter()
                    .map(|(f, r)| {
                        (
                            *f,
                            r.get(b)
                                .map_or(f64::NAN, |r| pick(&r.k, &r.c, i, j) * scale),
                        )
                    })
                    .collect(),
                kind: if i == j {
                    SeriesKind::Line
                } else {
                    SeriesKind::Dashed
                },
            })
            .collect();
        let markers = self.live.as_ref().map_or(Vec::new(), |l| {
            l.bearings.get(b).map_or(Vec::new(), |lb| {
                ij.iter()
                    .enumerate()
                    .map(|(n, &(i, j, _))| PointMarker {
                        label: "live point".into(),
                        x: l.load_n,
                        y: pick(&lb.k, &lb.c, i, j) * scale,
                        series: Some(n),
                    })
                    .collect()
            })
        });
        let name = self.bearing_names.get(b).cloned().unwrap_or_default();
        LineChartData {
            title: format!(
                "{name} {} coefficients{}",
                if damping { "damping" } else { "stiffness" },
                self.speed_text()
            ),
            x_label: "end load F (N)".into(),
            y_label: format!("{sym}_ij ({unit})"),
            series,
            markers,
            log_y: false,
            y_from_zero: true,
        }
    }

    /// Chart 4c: T_r(K_i) = K_xx + K_yy (MN/m, log axis) of every bearing versus load.
    pub fn trace_chart(&self) -> LineChartData {
        let (series, markers) =
            self.per_bearing(|r| (r.k[0][0] + r.k[1][1]) * 1e-6, |lb| lb.trace_k() * 1e-6);
        LineChartData {
            title: format!("Support stiffness T_r(K_i){}", self.speed_text()),
            x_label: "end load F (N)".into(),
            y_label: "T_r(K) = K_xx + K_yy (MN/m)".into(),
            series,
            markers,
            log_y: true,
            y_from_zero: false,
        }
    }

    /// The ratio pairs of chart 4d: (numerator, denominator) bearing indices, J4/J2, J4/J3.
    fn ratio_pairs(&self) -> Vec<(usize, usize)> {
        if self.bearing_names.len() >= 4 {
            vec![(3, 1), (3, 2)]
        } else {
            Vec::new()
        }
    }

    /// Chart 4d: T_r(K4)/T_r(K2) and T_r(K4)/T_r(K3) versus load.
    pub fn ratio_chart(&self) -> LineChartData {
        let col = self.column();
        let pairs = self.ratio_pairs();
        let name = |i: usize| self.bearing_names[i].replace('J', "K");
        let series = pairs
            .iter()
            .map(|&(a, b)| Series {
                label: format!("T_r({})/T_r({})", name(a), name(b)),
                points: col
                    .iter()
                    .map(|(f, r)| {
                        let tr = |i: usize| r.get(i).map_or(f64::NAN, |r| r.k[0][0] + r.k[1][1]);
                        (*f, tr(a) / tr(b))
                    })
                    .collect(),
                kind: SeriesKind::Line,
            })
            .collect();
        let markers = self.live.as_ref().map_or(Vec::new(), |l| {
            pairs
                .iter()
                .enumerate()
                .filter(|_| l.bearings.len() >= 4)
                .map(|(n, &(a, b))| PointMarker {
                    label: "live point".into(),
                    x: l.load_n,
                    y: l.bearings[a].trace_k() / l.bearings[b].trace_k(),
                    series: Some(n),
                })
                .collect()
        });
        LineChartData {
            title: format!("Stiffness redistribution{}", self.speed_text()),
            x_label: "end load F (N)".into(),
            y_label: "ratio (–)".into(),
            series,
            markers,
            log_y: false,
            y_from_zero: true,
        }
    }
}

/// One line of the readout panel: a stable key (for tests), a label and a formatted value.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Readout {
    /// Stable key, e.g. `"eps"`.
    pub key: String,
    /// Label with symbol and unit.
    pub label: String,
    /// Formatted value.
    pub value: String,
}

impl Board {
    /// The readout panel for the live state (empty before the first solve).
    pub fn readouts(&self) -> Vec<Readout> {
        let (Some(l), Some(b)) = (self.live.as_ref(), self.live_bearing()) else {
            return Vec::new();
        };
        let r = |key: &str, label: String, value: String| Readout {
            key: key.into(),
            label,
            value,
        };
        let (scale, unit) = pressure_unit(b.pressure_max_pa);
        let mut out = vec![
            r("load", "end load F".into(), format!("{} N", fmt3(l.load_n))),
            r(
                "speed",
                "speed Ω".into(),
                format!("{} rpm", l.speed_rpm.round()),
            ),
            r(
                "iterations",
                "Newton iterations".into(),
                format!(
                    "{}{}",
                    l.iterations,
                    if l.warm { " (warm start)" } else { "" }
                ),
            ),
            r(
                "residual",
                "residual r_rel (eq. 14)".into(),
                format!("{:.2e}", l.residual_rel),
            ),
            r(
                "grid",
                "live grid".into(),
                format!("{}×{}, {}", l.grid[0], l.grid[1], l.cavitation),
            ),
            r(
                "eps",
                format!("{} ε", b.name),
                format!("{:.4}", b.eccentricity),
            ),
            r(
                "phi",
                format!("{} attitude φ", b.name),
                format!("{:.1}°", b.attitude_rad.to_degrees()),
            ),
            r(
                "gamma",
                format!("{} inclination γ", b.name),
                format!("{} mrad", fmt3(b.inclination_rad * 1e3)),
            ),
            r("q_r", format!("{} q_r", b.name), format!("{:.4}", b.q_r)),
            r(
                "m_r",
                format!("{} M_r (λ = {})", b.name, fmt3(self.lambda)),
                format!("{:.4}", b.m_r(self.lambda)),
            ),
            r(
                "p_max",
                format!("{} p_max", b.name),
                format!("{} {unit}", fmt3(b.pressure_max_pa * scale)),
            ),
            r(
                "h_min",
                format!("{} h_min", b.name),
                format!("{} µm", fmt3(b.film_min_m * 1e6)),
            ),
        ];
        for (a, d) in self.ratio_pairs() {
            if let (Some(x), Some(y)) = (l.bearings.get(a), l.bearings.get(d)) {
                out.push(r(
                    &format!("ratio_{}_{}", x.name, y.name),
                    format!("T_r(K{})/T_r(K{})", a + 1, d + 1),
                    format!("{:.3}", x.trace_k() / y.trace_k()),
                ));
            }
        }
        out
    }
}
