//! Chart 6: participation bars per branch — for each measure (e.g. generalised
//! bearing-stiffness participation, bearing-location displacement participation) a panel of
//! grouped bars: one group per branch, one bar per series (e.g. low / high deformation).

use super::axes::{
    check_size, draw_mesh, format_sig, frame, header, no_data, palette, AutoRange, AxisSpec,
    ChartLayout, FrameOpts, Glyph, LegendItem, Pen, PixelRect, INK,
};
use super::{check_len, csv_field, csv_line, csv_num, HoverHit, PlotError, Style};
use plotters::coord::Shift;
use plotters::prelude::*;
use plotters::style::text_anchor::{HPos, VPos};
use serde::{Deserialize, Serialize};

/// One series of bars: a value per branch.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct BarSeries {
    /// Legend text, e.g. `"low deformation (F = 0 N)"`; series with the same label in
    /// different measures share colour and legend entry.
    pub label: String,
    /// One value per branch (non-finite: no bar).
    pub values: Vec<f64>,
}

/// One measure: a panel.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct ParticipationMeasure {
    /// Panel title, e.g. `"bearing-stiffness participation"`.
    pub title: String,
    /// Unit of the values, e.g. `"%"`.
    pub unit: String,
    /// The series.
    pub series: Vec<BarSeries>,
}

/// Participation bars.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct ParticipationData {
    /// Title.
    pub title: String,
    /// Branch names (the groups), e.g. `["FW", "BW", "H1", "H2"]`.
    pub branches: Vec<String>,
    /// The measures, one panel each, side by side.
    pub measures: Vec<ParticipationMeasure>,
    /// Logarithmic value axes (the measures span decades between branches).
    pub log_y: bool,
}

/// One drawn bar.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct BarHit {
    /// Measure (panel) index.
    pub measure: usize,
    /// Branch (group) index.
    pub branch: usize,
    /// Series index within the measure.
    pub series: usize,
    /// The bar, device px.
    pub rect: PixelRect,
}

/// Where the panels and bars are.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct ParticipationLayout {
    /// One layout per measure; x is the group coordinate (branch `i` centred at `i`).
    pub panels: Vec<ChartLayout>,
    /// Every drawn bar.
    pub bars: Vec<BarHit>,
}

impl ParticipationData {
    fn validate(&self) -> Result<(), PlotError> {
        for m in &self.measures {
            for s in &m.series {
                check_len(
                    || format!("values of '{}' in '{}'", s.label, m.title),
                    s.values.len(),
                    self.branches.len(),
                )?;
            }
        }
        Ok(())
    }

    fn series_labels(&self) -> Vec<String> {
        let mut out: Vec<String> = vec![];
        for m in &self.measures {
            for s in &m.series {
                if !out.contains(&s.label) {
                    out.push(s.label.clone());
                }
            }
        }
        out
    }

    /// The bar under the pointer (`series` = measure index, `index` = branch index).
    pub fn hover(&self, layout: &ParticipationLayout, px: f64, py: f64) -> Option<HoverHit> {
        let bar = layout.bars.iter().find(|b| {
            let r = b.rect;
            // Thin bars are hard to hit: accept a few px around them.
            px >= r.x0 as f64 - 1.0
                && px < r.x1 as f64 + 1.0
                && py >= r.y0 as f64 - 3.0
                && py < r.y1 as f64
        })?;
        let m = self.measures.get(bar.measure)?;
        let s = m.series.get(bar.series)?;
        let v = *s.values.get(bar.branch)?;
        Some(HoverHit {
            series: bar.measure,
            index: bar.branch,
            x: bar.branch as f64,
            y: v,
            pixel: (0.5 * (bar.rect.x0 + bar.rect.x1) as f64, bar.rect.y0 as f64),
            distance_px: 0.0,
            text: format!(
                "{}, {}: {} = {} {}",
                self.branches[bar.branch],
                s.label,
                m.title,
                format_sig(v, 4),
                m.unit
            )
            .trim_end()
            .to_string(),
        })
    }

    /// CSV: `measure,unit,branch,series,value`.
    pub fn to_csv(&self) -> String {
        let mut out = String::from("measure,unit,branch,series,value\n");
        for m in &self.measures {
            for s in &m.series {
                for (b, v) in self.branches.iter().zip(&s.values) {
                    csv_line(
                        &mut out,
                        &[
                            csv_field(&m.title),
                            csv_field(&m.unit),
                            csv_field(b),
                            csv_field(&s.label),
                            csv_num(*v),
                        ],
                    );
                }
            }
        }
        out
    }
}

/// Draws one panel of grouped bars per measure, with the value written above each bar.
pub fn draw_participation<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    data: &ParticipationData,
    style: &Style,
) -> Result<ParticipationLayout, PlotError> {
    let pen = Pen::new::<DB>(style)?;
    check_size(
        area,
        style,
        150.0 * data.measures.len().max(1) as f64,
        160.0,
    )?;
    data.validate()?;
    let labels = data.series_labels();
    let legend: Vec<LegendItem> = labels
        .iter()
        .enumerate()
        .map(|(i, l)| LegendItem::new(l.clone(), Glyph::Swatch(palette(i))))
        .collect();
    let hd = header(area, &pen, &data.title, &legend, true)?;
    let usable = |v: f64| v.is_finite() && (!data.log_y || v > 0.0);
    let any = data
        .measures
        .iter()
        .flat_map(|m| m.series.iter())
        .flat_map(|s| s.values.iter())
        .any(|&v| usable(v));
    if data.branches.is_empty() || !any {
        return Err(no_data(&hd, &pen, "no participation values".to_string()));
    }
    let nm = data.measures.len();
    let panels_area = hd.body.split_evenly((1, nm));
    let nb = data.branches.len();
    let mut out = ParticipationLayout {
        panels: vec![],
        bars: vec![],
    };
    for (mi, (m, panel)) in data.measures.iter().zip(panels_area.iter()).enumerate() {
        // Panel title above the chart.
        let (pw, _) = panel.dim_in_pixel();
        let (px0, py0) = panel.get_base_pixel();
        pen.draw_text(
            &hd.screen,
            &m.title,
            (px0 + pw as i32 / 2, py0),
            1.0,
            INK,
            HPos::Center,
            VPos::Top,
        )?;
        let (_, chart_area) = panel.split_vertically((pen.font_px(1.0) * 1.4).ceil() as u32);
        let vals = m
            .series
            .iter()
            .flat_map(|s| s.values.iter().copied())
            .filter(|&v| usable(v));
        let desc = if m.unit.is_empty() {
            "value".to_string()
        } else {
            format!("value ({})", m.unit)
        };
        let y_axis = match AxisSpec::auto(
            vals,
            &desc,
            AutoRange {
                log: data.log_y,
                include_zero: !data.log_y,
                pad: if data.log_y { 0.0 } else { 0.12 },
                ticks: 5,
                ..AutoRange::default()
            },
        ) {
            Ok(a) => a,
            Err(_) => AxisSpec::linear(0.0, 1.0, &desc, AutoRange::default()),
        };
        let mut x_axis = AxisSpec::fixed(-0.5, nb as f64 - 0.5, 1.0, "branch");
        x_axis.labels = (0..x_axis.ticks.len())
            .map(|i| data.branches.get(i).cloned().unwrap_or_default())
            .collect();
        let opts = FrameOpts {
            grid: true,
            ..FrameOpts::default()
        };
        let mut fr = frame(&chart_area, &pen, &x_axis, &y_axis, opts)?;
        draw_mesh(&mut fr, &pen, &x_axis, &y_axis, opts)?;
        let lay = fr.layout;
        let ns = m.series.len().max(1);
        let group_w = 0.8;
        let bar_w = group_w / ns as f64;
        let base = if data.log_y {
            y_axis.lo.min(y_axis.hi)
        } else {
            0.0
        };
        for (si, s) in m.series.iter().enumerate() {
            let color = palette(labels.iter().position(|l| *l == s.label).unwrap_or(si));
            for (bi, &v) in s.values.iter().enumerate() {
                if !usable(v) {
                    continue;
                }
                let xa = bi as f64 - group_w / 2.0 + si as f64 * bar_w;
                let xb = xa + bar_w;
                let (Some(a), Some(b)) = (lay.px(xa, v), lay.px(xb, base)) else {
                    continue;
                };
                let rect = PixelRect {
                    x0: a.0 + 1,
                    y0: a.1.min(b.1),
                    x1: (b.0 - 1).max(a.0 + 2),
                    y1: a.1.max(b.1) + 1,
                };
                hd.screen.draw(&Rectangle::new(
                    [(rect.x0, rect.y0), (rect.x1, rect.y1)],
                    color.filled(),
                ))?;
                // The value above the bar, with fewer digits if 3 do not fit; none if
                // even 2 do not (the hover readout has it).
                let room = (rect.x1 - rect.x0) as u32 + style.pxi(3.0) as u32;
                let mut text = format_sig(v, 3);
                if pen.measure(&hd.body, &text, 0.75)?.0 > room {
                    text = format_sig(v, 2);
                }
                if pen.measure(&hd.body, &text, 0.75)?.0 > room {
                    text.clear();
                }
                pen.draw_text(
                    &hd.screen,
                    &text,
                    ((rect.x0 + rect.x1) / 2, rect.y0 - style.pxi(2.0)),
                    0.75,
                    INK,
                    HPos::Center,
                    VPos::Bottom,
                )?;
                out.bars.push(BarHit {
                    measure: mi,
                    branch: bi,
                    series: si,
                    rect,
                });
            }
        }
        out.panels.push(lay);
    }
    Ok(out)
}
