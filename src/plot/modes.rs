//! Chart 5: mode shapes of several branches — one panel per branch, the x and y components
//! along the shaft for one or more states, support (and disk) positions marked.

use super::axes::{
    check_size, draw_mesh, draw_polyline, format_sig, frame, header, nearest, no_data, palette,
    pixel_runs, AutoRange, AxisSpec, ChartLayout, FrameOpts, Glyph, LegendItem, Pen, MUTED,
};
use super::{check_len, csv_field, csv_line, csv_num, HoverHit, PlotError, Style};
use plotters::coord::Shift;
use plotters::prelude::*;
use plotters::style::text_anchor::{HPos, VPos};
use serde::{Deserialize, Serialize};

/// A labelled position along the shaft (support or disk).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct ShaftMark {
    /// E.g. `"J1"` or `"D2"`.
    pub label: String,
    /// Axial position z, mm from the left shaft end.
    pub z_mm: f64,
}

/// One mode shape (one state of a branch): real x and y components at the shaft nodes,
/// normalised by the caller (e.g. largest component = 1).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct ModeShapeCurve {
    /// State label, e.g. `"F = 0 N"` (may be empty when there is one state).
    pub label: String,
    /// x component at each node of [`ModeShapeData::z_mm`].
    pub x: Vec<f64>,
    /// y component at each node.
    pub y: Vec<f64>,
}

/// One tracked branch with its mode shape(s).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct ModeBranch {
    /// Panel label, e.g. `"FW · 2884 rpm"`.
    pub label: String,
    /// One curve per state; the same states (labels) in every branch.
    pub shapes: Vec<ModeShapeCurve>,
}

/// Mode shapes of several branches.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct ModeShapeData {
    /// Title.
    pub title: String,
    /// Shaft node positions, mm, increasing.
    pub z_mm: Vec<f64>,
    /// Support positions.
    pub supports: Vec<ShaftMark>,
    /// Disk positions.
    pub disks: Vec<ShaftMark>,
    /// The branches, one panel each, top to bottom.
    pub branches: Vec<ModeBranch>,
}

/// Where each branch panel is.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct ModeShapeLayout {
    /// One layout per branch, in order.
    pub panels: Vec<ChartLayout>,
}

fn curve_style(state: usize, n_states: usize, y: bool) -> (RGBColor, bool) {
    if n_states <= 1 {
        (palette(if y { 1 } else { 0 }), y)
    } else {
        (palette(state), y)
    }
}

fn curve_name(comp: &str, state: &str) -> String {
    if state.is_empty() {
        comp.to_string()
    } else {
        format!("{comp} · {state}")
    }
}

impl ModeShapeData {
    fn validate(&self) -> Result<(), PlotError> {
        let n = self.z_mm.len();
        for b in &self.branches {
            for s in &b.shapes {
                for (comp, v) in [("x", &s.x), ("y", &s.y)] {
                    check_len(
                        || format!("{comp} of mode '{}' / '{}'", b.label, s.label),
                        v.len(),
                        n,
                    )?;
                }
            }
        }
        Ok(())
    }

    fn states(&self) -> Vec<String> {
        let mut out: Vec<String> = vec![];
        for b in &self.branches {
            for s in &b.shapes {
                if !out.contains(&s.label) {
                    out.push(s.label.clone());
                }
            }
        }
        out
    }

    /// Nearest mode-shape point in the panel under the pointer (`series` = branch index,
    /// `index` = node index).
    pub fn hover(&self, layout: &ModeShapeLayout, px: f64, py: f64) -> Option<HoverHit> {
        let (b, lay) = layout
            .panels
            .iter()
            .enumerate()
            .find(|(_, l)| l.plot.contains(px, py))?;
        let branch = self.branches.get(b)?;
        let z = &self.z_mm;
        let cands = branch.shapes.iter().enumerate().flat_map(|(k, s)| {
            let xs =
                s.x.iter()
                    .enumerate()
                    .map(move |(i, v)| (2 * k, i, z[i], *v));
            let ys =
                s.y.iter()
                    .enumerate()
                    .map(move |(i, v)| (2 * k + 1, i, z[i], *v));
            xs.chain(ys)
        });
        let near = nearest(lay, px, py, cands)?;
        let c = near.series;
        let shape = &branch.shapes[c / 2];
        let text = format!(
            "{}, {}: z = {} mm, {}",
            branch.label,
            curve_name(if c % 2 == 0 { "x" } else { "y" }, &shape.label),
            format_sig(near.x, 4),
            format_sig(near.y, 3)
        );
        Some(near.hit(b, text))
    }

    /// CSV: `kind,branch,label,z_mm,x,y`; `kind` is `shape`, `support` or `disk`.
    pub fn to_csv(&self) -> String {
        let mut out = String::from("kind,branch,label,z_mm,x,y\n");
        for b in &self.branches {
            for s in &b.shapes {
                for (i, z) in self.z_mm.iter().enumerate() {
                    csv_line(
                        &mut out,
                        &[
                            "shape".to_string(),
                            csv_field(&b.label),
                            csv_field(&s.label),
                            csv_num(*z),
                            csv_num(s.x.get(i).copied().unwrap_or(f64::NAN)),
                            csv_num(s.y.get(i).copied().unwrap_or(f64::NAN)),
                        ],
                    );
                }
            }
        }
        for (kind, marks) in [("support", &self.supports), ("disk", &self.disks)] {
            for m in marks {
                csv_line(
                    &mut out,
                    &[
                        kind.to_string(),
                        String::new(),
                        csv_field(&m.label),
                        csv_num(m.z_mm),
                        String::new(),
                        String::new(),
                    ],
                );
            }
        }
        out
    }
}

/// Draws one panel per branch (x solid, y dashed; colours per state), supports as dashed
/// vertical lines labelled at the top of each panel, disks as light bands.
pub fn draw_mode_shapes<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    data: &ModeShapeData,
    style: &Style,
) -> Result<ModeShapeLayout, PlotError> {
    let pen = Pen::new::<DB>(style)?;
    check_size(area, style, 240.0, 160.0)?;
    data.validate()?;
    let states = data.states();
    let mut legend = vec![];
    for (k, st) in states.iter().enumerate() {
        for (comp, is_y) in [("x", false), ("y", true)] {
            let (color, dashed) = curve_style(k, states.len(), is_y);
            legend.push(LegendItem::new(
                curve_name(comp, st),
                Glyph::Line { color, dashed },
            ));
        }
    }
    let hd = header(area, &pen, &data.title, &legend, true)?;
    let zs = data
        .z_mm
        .iter()
        .copied()
        .chain(data.supports.iter().map(|m| m.z_mm));
    let x_axis = AxisSpec::auto(
        zs,
        "axial position z (mm)",
        AutoRange {
            pad: 0.0,
            ticks: ((hd.body.dim_in_pixel().0 as f64 / style.scale - 80.0) / 80.0).clamp(2.0, 10.0)
                as usize,
            ..AutoRange::default()
        },
    );
    let any_finite = data
        .branches
        .iter()
        .flat_map(|b| b.shapes.iter())
        .any(|s| s.x.iter().chain(&s.y).any(|v| v.is_finite()));
    let x_axis = match x_axis {
        Ok(a) if !data.branches.is_empty() && any_finite => a,
        Ok(_) => return Err(no_data(&hd, &pen, "no mode shapes".to_string())),
        Err(e) => return Err(no_data(&hd, &pen, e.to_string())),
    };
    let n = data.branches.len();
    let (bw, bh) = hd.body.dim_in_pixel();
    let x_area = (pen.font_px(1.0) * 2.0) as i32 + style.pxi(22.0);
    let panel_h = ((bh as i32 - x_area) / n as i32).max(1);
    let mut panels = vec![];
    let mut rest = hd.body.clone();
    for (b, branch) in data.branches.iter().enumerate() {
        let last = b + 1 == n;
        let (panel, below) = if last {
            (rest.clone(), rest.clone())
        } else {
            rest.split_vertically(panel_h as u32)
        };
        rest = below;
        let amp = branch
            .shapes
            .iter()
            .flat_map(|s| s.x.iter().chain(&s.y))
            .filter(|v| v.is_finite())
            .fold(0.0f64, |m, v| m.max(v.abs()));
        let amp = if amp > 0.0 { amp } else { 1.0 };
        let y_axis = AxisSpec::linear(
            -amp,
            amp,
            &branch.label,
            AutoRange {
                ticks: ((panel_h as f64 / style.scale) / 35.0).clamp(2.0, 4.0) as usize,
                pad: 0.08,
                snap: false,
                ..AutoRange::default()
            },
        );
        let opts = FrameOpts {
            x_labels: last,
            top: if b == 0 { 16.0 } else { 14.0 },
            ..FrameOpts::default()
        };
        let mut fr = frame(&panel, &pen, &x_axis, &y_axis, opts)?;
        let lay = fr.layout;
        // Disks: light bands behind everything.
        for d in &data.disks {
            if let Some(px) = lay.x.px_i32(d.z_mm) {
                hd.screen.draw(&Rectangle::new(
                    [
                        (px - style.pxi(3.0), lay.plot.y0),
                        (px + style.pxi(3.0), lay.plot.y1 - 1),
                    ],
                    RGBColor(235, 235, 235).filled(),
                ))?;
            }
        }
        draw_mesh(&mut fr, &pen, &x_axis, &y_axis, opts)?;
        if let (Some(a), Some(c)) = (lay.px(x_axis.lo, 0.0), lay.px(x_axis.hi, 0.0)) {
            draw_polyline(&hd.screen, vec![a, c], MUTED, 1, None)?;
        }
        draw_stations(&hd.screen, &pen, &lay, data, b == 0)?;
        for s in &branch.shapes {
            let k = states.iter().position(|l| *l == s.label).unwrap_or(0);
            for (vals, is_y) in [(&s.x, false), (&s.y, true)] {
                let (color, dashed) = curve_style(k, states.len(), is_y);
                let dash = dashed.then(|| (style.pxi(6.0), style.pxi(4.0)));
                let pts = data.z_mm.iter().copied().zip(vals.iter().copied());
                for run in pixel_runs(&lay, pts) {
                    draw_polyline(&hd.screen, run, color, style.stroke(2.0), dash)?;
                }
            }
        }
        panels.push(lay);
    }
    let _ = bw;
    Ok(ModeShapeLayout { panels })
}

/// The supports (dashed vertical lines, labelled above the panel) and, on the first panel,
/// the disk labels.
fn draw_stations<DB: DrawingBackend>(
    screen: &DrawingArea<DB, Shift>,
    pen: &Pen,
    lay: &ChartLayout,
    data: &ModeShapeData,
    first: bool,
) -> Result<(), PlotError> {
    let style = pen.style;
    for s in &data.supports {
        if let Some(px) = lay.x.px_i32(s.z_mm) {
            draw_polyline(
                screen,
                vec![(px, lay.plot.y0), (px, lay.plot.y1 - 1)],
                MUTED,
                style.stroke(1.0),
                Some((style.pxi(3.0), style.pxi(3.0))),
            )?;
            pen.draw_text(
                screen,
                &s.label,
                (px, lay.plot.y0 - style.pxi(2.0)),
                0.8,
                MUTED,
                HPos::Center,
                VPos::Bottom,
            )?;
        }
    }
    if first {
        for d in &data.disks {
            if let Some(px) = lay.x.px_i32(d.z_mm) {
                pen.draw_text(
                    screen,
                    &d.label,
                    (px, lay.plot.y0 - style.pxi(2.0)),
                    0.8,
                    RGBColor(150, 150, 150),
                    HPos::Center,
                    VPos::Bottom,
                )?;
            }
        }
    }
    Ok(())
}
