//! Transient charts: journal orbits in their clearance circles (one square panel per
//! journal), and the chart data of time traces, orbit spectra and run-up cascades — all
//! drawn by the line chart ([`super::draw_line_chart`]), so they share its axes, legend,
//! hover and CSV.

use super::axes::ChartLayout;
use super::csv::{csv_field, csv_line, csv_num};
use super::error::PlotError;
use super::lines::{draw_line_chart, LineChartData, PointMarker, Series, SeriesKind};
use super::style::Style;
use plotters::coord::Shift;
use plotters::prelude::*;
use serde::{Deserialize, Serialize};

/// One orbit in its clearance circle, in clearances (x/C, y/C; y down as in the model).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct OrbitPanel {
    /// Panel title, e.g. `"J4"`.
    pub label: String,
    /// x/C of the journal centre.
    pub x: Vec<f64>,
    /// y/C of the journal centre (down).
    pub y: Vec<f64>,
}

/// Orbits of several journals (or disks) with their clearance circles.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct OrbitData {
    /// Overall title, prefixed to every panel title.
    pub title: String,
    /// One panel per journal.
    pub panels: Vec<OrbitPanel>,
}

impl OrbitData {
    /// The line chart of panel `i`: the orbit, the static point (first sample) and the
    /// clearance circle (dashed); ordinate −y/C so that "down" is down.
    pub fn panel_chart(&self, i: usize) -> Option<LineChartData> {
        let p = self.panels.get(i)?;
        let circle = (0..=128)
            .map(|k| {
                let a = std::f64::consts::TAU * k as f64 / 128.0;
                (a.cos(), a.sin())
            })
            .collect();
        let orbit = p.x.iter().zip(&p.y).map(|(&x, &y)| (x, -y)).collect();
        let markers = match (p.x.first(), p.y.first()) {
            (Some(&x), Some(&y)) => vec![PointMarker {
                label: "start".into(),
                x,
                y: -y,
                series: None,
            }],
            _ => Vec::new(),
        };
        Some(LineChartData {
            title: format!("{} {}", self.title, p.label),
            x_label: "x/C".into(),
            y_label: "−y/C (up)".into(),
            series: vec![
                Series {
                    label: "orbit".into(),
                    points: orbit,
                    kind: SeriesKind::Line,
                },
                Series {
                    label: "clearance".into(),
                    points: circle,
                    kind: SeriesKind::Dashed,
                },
            ],
            markers,
            log_y: false,
            y_from_zero: false,
        })
    }

    /// CSV: `panel,x_over_c,y_over_c` (y down).
    pub fn to_csv(&self) -> String {
        let mut out = String::from("panel,x_over_c,y_over_c\n");
        for p in &self.panels {
            for (&x, &y) in p.x.iter().zip(&p.y) {
                csv_line(&mut out, &[csv_field(&p.label), csv_num(x), csv_num(y)]);
            }
        }
        out
    }
}

/// Draws the orbit panels in a near-square grid (2 × 2 for four journals); returns each
/// panel's layout. Give a square area for round circles.
pub fn draw_orbits<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    data: &OrbitData,
    style: &Style,
) -> Result<Vec<ChartLayout>, PlotError> {
    let n = data.panels.len();
    if n == 0 {
        return Err(PlotError::NoData("no orbit panels".into()));
    }
    let cols = (n as f64).sqrt().ceil() as usize;
    let rows = n.div_ceil(cols);
    let cells = area.split_evenly((rows, cols));
    let mut out = Vec::with_capacity(n);
    for (i, cell) in cells.iter().enumerate().take(n) {
        let chart = data.panel_chart(i).expect("panel exists");
        out.push(draw_line_chart(cell, &chart, style)?);
    }
    Ok(out)
}

/// A time-trace chart: `series` (label, values) against `time_s`, scaled by `scale`
/// (e.g. 1/C for clearances or 1e6 for µm).
pub fn time_trace_chart(
    title: &str,
    y_label: &str,
    time_s: &[f64],
    series: &[(&str, &[f64])],
    scale: f64,
) -> LineChartData {
    LineChartData {
        title: title.into(),
        x_label: "time (s)".into(),
        y_label: y_label.into(),
        series: series
            .iter()
            .map(|(label, v)| Series {
                label: (*label).into(),
                points: time_s
                    .iter()
                    .zip(v.iter())
                    .map(|(&t, &y)| (t, y * scale))
                    .collect(),
                kind: SeriesKind::Line,
            })
            .collect(),
        markers: Vec::new(),
        log_y: false,
        y_from_zero: false,
    }
}

/// A full-spectrum chart: amplitude (scaled by `scale`) against order (frequency / 1X) per
/// labelled spectrum; `peaks` (label, order, amplitude) are marked.
pub fn spectrum_chart(
    title: &str,
    y_label: &str,
    spectra: &[(&str, &[f64], &[f64])],
    peaks: &[(String, f64, f64)],
    scale: f64,
) -> LineChartData {
    LineChartData {
        title: title.into(),
        x_label: "frequency / running speed (order; < 0 backward)".into(),
        y_label: y_label.into(),
        series: spectra
            .iter()
            .map(|(label, orders, amp)| Series {
                label: (*label).into(),
                points: orders
                    .iter()
                    .zip(amp.iter())
                    .map(|(&o, &a)| (o, a * scale))
                    .collect(),
                kind: SeriesKind::Line,
            })
            .collect(),
        markers: peaks
            .iter()
            .map(|(label, o, a)| PointMarker {
                label: label.clone(),
                x: *o,
                y: a * scale,
                series: None,
            })
            .collect(),
        log_y: false,
        y_from_zero: true,
    }
}

/// A cascade (waterfall): each speed's spectrum drawn as a line whose baseline is its speed
/// and whose height is its amplitude, `rpm_per_unit` rpm per unit of amplitude.
pub fn cascade_chart(
    title: &str,
    rows: &[(f64, &[f64], &[f64])],
    rpm_per_unit: f64,
) -> LineChartData {
    let mut points = Vec::new();
    let mut base = Vec::new();
    for (speed, orders, amp) in rows {
        if !points.is_empty() {
            points.push((f64::NAN, f64::NAN));
            base.push((f64::NAN, f64::NAN));
        }
        points.extend(
            orders
                .iter()
                .zip(amp.iter())
                .map(|(&o, &a)| (o, speed + a * rpm_per_unit)),
        );
        if let (Some(&lo), Some(&hi)) = (orders.first(), orders.last()) {
            base.push((lo, *speed));
            base.push((hi, *speed));
        }
    }
    LineChartData {
        title: title.into(),
        x_label: "frequency / running speed (order; < 0 backward)".into(),
        y_label: "speed (rpm), spectra stacked".into(),
        series: vec![
            Series {
                label: "spectrum".into(),
                points,
                kind: SeriesKind::Line,
            },
            Series {
                label: "baseline".into(),
                points: base,
                kind: SeriesKind::Dashed,
            },
        ],
        markers: Vec::new(),
        log_y: false,
        y_from_zero: false,
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::plot::svg::render_svg;

    #[test]
    fn four_orbits_draw_as_four_panels_with_their_clearance_circles() {
        let panel = |k: usize| OrbitPanel {
            label: format!("J{k}"),
            x: (0..50).map(|i| 0.3 * (i as f64 * 0.2).cos()).collect(),
            y: (0..50)
                .map(|i| 0.5 + 0.3 * (i as f64 * 0.2).sin())
                .collect(),
        };
        let data = OrbitData {
            title: "orbit".into(),
            panels: (1..=4).map(panel).collect(),
        };
        let (svg, layouts) =
            render_svg(700, 700, |a| draw_orbits(a, &data, &Style::default())).unwrap();
        assert_eq!(layouts.len(), 4);
        assert!(svg.contains("J3"));
        // The clearance circle spans the axes: (1, 0) maps inside each panel's plot area.
        for l in &layouts {
            assert!(l.to_pixel(1.0, 0.0).is_some() && l.to_pixel(-1.0, 0.0).is_some());
        }
        assert_eq!(data.to_csv().lines().count(), 1 + 4 * 50);
        let err = render_svg(300, 300, |a| {
            draw_orbits(
                a,
                &OrbitData {
                    title: "x".into(),
                    panels: vec![],
                },
                &Style::default(),
            )
        });
        assert!(matches!(err, Err(PlotError::NoData(_))));
    }
}
