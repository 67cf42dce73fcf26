//! Chart 3: multi-series line chart — M_r versus load for J1–J4 with the live point marked,
//! and reused for K/C versus load, T_r(K_i) and the stiffness ratios; optional log-y.

use super::axes::{
    check_size, draw_marker, draw_mesh, draw_polyline, format_sig, frame, header, nearest, no_data,
    palette, pixel_runs, AutoRange, AxisSpec, ChartLayout, FrameOpts, Glyph, LegendItem, Pen,
    Shape, INK,
};
use super::{csv_field, csv_line, csv_num, HoverHit, PlotError, Style};
use plotters::coord::Shift;
use plotters::prelude::*;
use serde::{Deserialize, Serialize};

/// How a series is drawn.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
pub enum SeriesKind {
    /// A line through the points.
    #[default]
    Line,
    /// A line with a marker at each point.
    LineAndPoints,
    /// Markers only.
    Points,
    /// A dashed line (e.g. a reference or a second quantity of the same colour group).
    Dashed,
}

/// One labelled series of (x, y) points, drawn in order; non-finite points (and, on a log
/// axis, y ≤ 0) leave a gap.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Series {
    /// Legend text, e.g. `"J4"`.
    pub label: String,
    /// The points.
    pub points: Vec<(f64, f64)>,
    /// Line, line and points, points only or dashed.
    #[serde(default)]
    pub kind: SeriesKind,
}

/// A highlighted point, e.g. the live operating point.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct PointMarker {
    /// Legend text, e.g. `"live point (F = 12.5 N)"`; markers with the same label share one
    /// legend entry.
    pub label: String,
    /// Abscissa, data units.
    pub x: f64,
    /// Ordinate, data units.
    pub y: f64,
    /// The series whose colour the marker takes (`None`: black).
    pub series: Option<usize>,
}

/// A line chart.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct LineChartData {
    /// Title, e.g. `"M_r versus end load at 3000 rpm"`.
    pub title: String,
    /// Horizontal axis description with unit, e.g. `"end load F (N)"`.
    pub x_label: String,
    /// Vertical axis description with unit, e.g. `"M_r (–)"`.
    pub y_label: String,
    /// The series, coloured in order from a colour-blind-safe palette.
    pub series: Vec<Series>,
    /// Highlighted points drawn on top.
    pub markers: Vec<PointMarker>,
    /// Logarithmic vertical axis.
    pub log_y: bool,
    /// Include y = 0 in a linear vertical axis.
    pub y_from_zero: bool,
}

impl LineChartData {
    fn usable(&self, y: f64) -> bool {
        y.is_finite() && (!self.log_y || y > 0.0)
    }

    /// Nearest drawn point (series points first, then markers with `series` =
    /// `self.series.len() + marker index`).
    pub fn hover(&self, layout: &ChartLayout, px: f64, py: f64) -> Option<HoverHit> {
        let n = self.series.len();
        let cands = self
            .series
            .iter()
            .enumerate()
            .flat_map(|(s, ser)| {
                ser.points
                    .iter()
                    .enumerate()
                    .map(move |(i, &(x, y))| (s, i, x, y))
            })
            .chain(
                self.markers
                    .iter()
                    .enumerate()
                    .map(|(k, m)| (n + k, 0, m.x, m.y)),
            )
            .filter(|c| self.usable(c.3));
        let near = nearest(layout, px, py, cands)?;
        let s = near.series;
        let label = if s < n {
            &self.series[s].label
        } else {
            &self.markers[s - n].label
        };
        let text = format!(
            "{}: {} = {}, {} = {}",
            label,
            self.x_label,
            format_sig(near.x, 4),
            self.y_label,
            format_sig(near.y, 4)
        );
        Some(near.hit(s, text))
    }

    /// CSV: `kind,series,<x_label>,<y_label>`; `kind` is `series` or `marker`.
    pub fn to_csv(&self) -> String {
        let mut out = String::new();
        csv_line(
            &mut out,
            &[
                "kind".to_string(),
                "series".to_string(),
                csv_field(&self.x_label),
                csv_field(&self.y_label),
            ],
        );
        for s in &self.series {
            for &(x, y) in &s.points {
                csv_line(
                    &mut out,
                    &[
                        "series".to_string(),
                        csv_field(&s.label),
                        csv_num(x),
                        csv_num(y),
                    ],
                );
            }
        }
        for m in &self.markers {
            csv_line(
                &mut out,
                &[
                    "marker".to_string(),
                    csv_field(&m.label),
                    csv_num(m.x),
                    csv_num(m.y),
                ],
            );
        }
        out
    }
}

fn glyph_of(kind: SeriesKind, color: RGBColor) -> Glyph {
    match kind {
        SeriesKind::Line => Glyph::Line {
            color,
            dashed: false,
        },
        SeriesKind::Dashed => Glyph::Line {
            color,
            dashed: true,
        },
        SeriesKind::LineAndPoints => Glyph::LineMarker {
            color,
            shape: Shape::Circle,
        },
        SeriesKind::Points => Glyph::Marker {
            shape: Shape::Circle,
            fill: color,
            edge: color,
        },
    }
}

const MARKER_EDGE: RGBColor = RGBColor(0, 0, 0);

/// Draws the line chart; returns its layout for [`LineChartData::hover`]. A series with a
/// single usable point is drawn as a marker. No usable point at all gives
/// [`PlotError::NoData`] (after drawing the title and a "no data" note).
pub fn draw_line_chart<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    data: &LineChartData,
    style: &Style,
) -> Result<ChartLayout, PlotError> {
    let pen = Pen::new::<DB>(style)?;
    check_size(area, style, 200.0, 140.0)?;
    let mut legend: Vec<LegendItem> = data
        .series
        .iter()
        .enumerate()
        .map(|(i, s)| LegendItem::new(s.label.clone(), glyph_of(s.kind, palette(i))))
        .collect();
    let mut seen = Vec::new();
    for m in &data.markers {
        if !seen.contains(&m.label) {
            seen.push(m.label.clone());
            let fill = m.series.map(palette).unwrap_or(INK);
            legend.push(LegendItem::new(
                m.label.clone(),
                Glyph::Marker {
                    shape: Shape::Diamond,
                    fill,
                    edge: MARKER_EDGE,
                },
            ));
        }
    }
    let hd = header(area, &pen, &data.title, &legend, true)?;
    let pts = || {
        data.series
            .iter()
            .flat_map(|s| s.points.iter().copied())
            .chain(data.markers.iter().map(|m| (m.x, m.y)))
            .filter(|p| p.0.is_finite() && data.usable(p.1))
    };
    let (w, h) = hd.body.dim_in_pixel();
    let xt = ((w as f64 / style.scale - 80.0) / 80.0).clamp(2.0, 10.0) as usize;
    let yt = ((h as f64 / style.scale - 60.0) / 45.0).clamp(2.0, 8.0) as usize;
    let axes = AxisSpec::auto(
        pts().map(|p| p.0),
        &data.x_label,
        AutoRange {
            pad: 0.0,
            ticks: xt,
            ..AutoRange::default()
        },
    )
    .and_then(|x| {
        AxisSpec::auto(
            pts().map(|p| p.1),
            &data.y_label,
            AutoRange {
                log: data.log_y,
                include_zero: data.y_from_zero && !data.log_y,
                ticks: yt,
                pad: if data.log_y { 0.0 } else { 0.04 },
                ..AutoRange::default()
            },
        )
        .map(|y| (x, y))
    });
    let (x_axis, y_axis) = match axes {
        Ok(a) => a,
        Err(e) => return Err(no_data(&hd, &pen, e.to_string())),
    };
    let opts = FrameOpts::default();
    let mut fr = frame(&hd.body, &pen, &x_axis, &y_axis, opts)?;
    draw_mesh(&mut fr, &pen, &x_axis, &y_axis, opts)?;
    let layout = fr.layout;
    let lw = style.stroke(2.0);
    for (i, s) in data.series.iter().enumerate() {
        let color = palette(i);
        let usable = s.points.iter().map(|&(x, y)| {
            if data.usable(y) {
                (x, y)
            } else {
                (f64::NAN, f64::NAN)
            }
        });
        let runs = pixel_runs(&layout, usable);
        let dash = (s.kind == SeriesKind::Dashed).then(|| (style.pxi(6.0), style.pxi(4.0)));
        for run in &runs {
            if s.kind != SeriesKind::Points && run.len() > 1 {
                draw_polyline(&hd.screen, run.clone(), color, lw, dash)?;
            }
            if matches!(s.kind, SeriesKind::Points | SeriesKind::LineAndPoints) || run.len() == 1 {
                for &p in run {
                    draw_marker(
                        &hd.screen,
                        p,
                        Shape::Circle,
                        style.pxi(3.0),
                        color,
                        color,
                        1,
                    )?;
                }
            }
        }
    }
    for m in &data.markers {
        if !data.usable(m.y) {
            continue;
        }
        if let Some(p) = layout.px(m.x, m.y) {
            let fill = m.series.map(palette).unwrap_or(INK);
            draw_marker(
                &hd.screen,
                p,
                Shape::Diamond,
                style.pxi(6.0),
                fill,
                MARKER_EDGE,
                style.stroke(1.5),
            )?;
        }
    }
    Ok(layout)
}
