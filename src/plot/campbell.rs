//! Chart 4: the Campbell diagram — whirl-frequency branches against spin speed, coloured by
//! forward/backward whirl, the 1X (and other) excitation lines, critical speeds marked and
//! labelled in rpm, unstable points highlighted.

use super::axes::{
    check_size, draw_marker, draw_mesh, draw_polyline, format_sig, frame, header, nearest, no_data,
    palette, pixel_runs, AutoRange, AxisSpec, ChartLayout, FrameOpts, Glyph, LegendItem, Pen,
    Shape, INK, MUTED, WHITE_RGB,
};
use super::{check_len, csv_field, csv_line, csv_num, HoverHit, PlotError, Style};
use plotters::coord::Shift;
use plotters::prelude::*;
use plotters::style::text_anchor::{HPos, VPos};
use serde::{Deserialize, Serialize};

/// Whirl direction of a branch: the rotor's own classification (mixed: unclassified).
pub use crate::rotor::Whirl;

fn whirl_name(w: Whirl) -> &'static str {
    match w {
        Whirl::Forward => "FW",
        Whirl::Backward => "BW",
        Whirl::Mixed => "mixed",
    }
}

fn whirl_color(w: Whirl) -> RGBColor {
    match w {
        Whirl::Forward => palette(0),
        Whirl::Backward => palette(1),
        Whirl::Mixed => MUTED,
    }
}

/// One tracked branch: frequency against speed.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct CampbellBranch {
    /// Branch name written at its right end, e.g. `"H1"` (may be empty).
    pub label: String,
    /// Whirl direction (colour).
    pub whirl: Whirl,
    /// Spin speeds, rpm.
    pub speed_rpm: Vec<f64>,
    /// Damped natural frequencies, Hz (same length as `speed_rpm`).
    pub freq_hz: Vec<f64>,
    /// Per point: unstable (negative damping). Empty: all stable.
    #[serde(default)]
    pub unstable: Vec<bool>,
}

/// A synchronous critical speed: where a branch crosses an excitation line.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct CriticalSpeed {
    /// Name, e.g. `"FW"`; the chart appends the speed in rpm.
    pub label: String,
    /// Speed, rpm.
    pub speed_rpm: f64,
    /// Frequency there, Hz.
    pub freq_hz: f64,
}

/// A Campbell diagram.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct CampbellData {
    /// Title, e.g. `"Campbell diagram, F = 25 N"`.
    pub title: String,
    /// The branches.
    pub branches: Vec<CampbellBranch>,
    /// Excitation orders drawn as lines f = order · Ω/60 (usually `[1.0]`, the 1X line).
    pub excitation_orders: Vec<f64>,
    /// Critical speeds to mark.
    pub criticals: Vec<CriticalSpeed>,
    /// The current operating speed, rpm, drawn as a vertical line (the page's speed
    /// slider); `None`: no marker.
    #[serde(default)]
    pub current_speed_rpm: Option<f64>,
}

impl CampbellData {
    fn validate(&self) -> Result<(), PlotError> {
        for b in &self.branches {
            let n = b.speed_rpm.len();
            check_len(
                || format!("frequencies of branch '{}'", b.label),
                b.freq_hz.len(),
                n,
            )?;
            if !b.unstable.is_empty() {
                check_len(
                    || format!("unstable flags of branch '{}'", b.label),
                    b.unstable.len(),
                    n,
                )?;
            }
        }
        Ok(())
    }

    fn has_unstable(&self) -> bool {
        self.branches.iter().any(|b| b.unstable.iter().any(|&u| u))
    }

    /// Nearest branch point or critical speed (`series` = branch index, or
    /// `branches.len() + critical index`).
    pub fn hover(&self, layout: &ChartLayout, px: f64, py: f64) -> Option<HoverHit> {
        let nb = self.branches.len();
        let cands = self
            .branches
            .iter()
            .enumerate()
            .flat_map(|(s, b)| {
                b.speed_rpm
                    .iter()
                    .zip(&b.freq_hz)
                    .enumerate()
                    .map(move |(i, (x, y))| (s, i, *x, *y))
            })
            .chain(
                self.criticals
                    .iter()
                    .enumerate()
                    .map(|(k, c)| (nb + k, 0, c.speed_rpm, c.freq_hz)),
            );
        let near = nearest(layout, px, py, cands)?;
        let (s, i, x, y) = (near.series, near.index, near.x, near.y);
        let text = if s < nb {
            let b = &self.branches[s];
            let unstable = b.unstable.get(i).copied().unwrap_or(false);
            format!(
                "{}{} ({}): {} rpm, {} Hz{}",
                b.label,
                if b.label.is_empty() { "branch" } else { "" },
                whirl_name(b.whirl),
                format_sig(x, 5),
                format_sig(y, 4),
                if unstable { ", unstable" } else { "" }
            )
        } else {
            let c = &self.criticals[s - nb];
            format!(
                "critical speed {}: {} rpm, {} Hz",
                c.label,
                format_sig(x, 5),
                format_sig(y, 4)
            )
        };
        Some(near.hit(s, text))
    }

    /// CSV: `kind,label,whirl,speed_rpm,frequency_hz,unstable`; `kind` is `branch` or
    /// `critical`.
    pub fn to_csv(&self) -> String {
        let mut out = String::new();
        out.push_str("kind,label,whirl,speed_rpm,frequency_hz,unstable\n");
        for b in &self.branches {
            for (i, (x, y)) in b.speed_rpm.iter().zip(&b.freq_hz).enumerate() {
                let u = b.unstable.get(i).copied().unwrap_or(false);
                csv_line(
                    &mut out,
                    &[
                        "branch".to_string(),
                        csv_field(&b.label),
                        whirl_name(b.whirl).to_string(),
                        csv_num(*x),
                        csv_num(*y),
                        u.to_string(),
                    ],
                );
            }
        }
        for c in &self.criticals {
            csv_line(
                &mut out,
                &[
                    "critical".to_string(),
                    csv_field(&c.label),
                    String::new(),
                    csv_num(c.speed_rpm),
                    csv_num(c.freq_hz),
                    String::new(),
                ],
            );
        }
        out
    }
}

/// "1", "2", "0.5": an excitation order without trailing zeros.
fn order_name(o: f64) -> String {
    let s = format_sig(o, 3);
    if s.contains('.') && !s.contains('e') {
        s.trim_end_matches('0').trim_end_matches('.').to_string()
    } else {
        s
    }
}

const UNSTABLE: RGBColor = RGBColor(180, 0, 0);
/// The current-speed marker (Okabe–Ito bluish green).
const CURRENT: RGBColor = RGBColor(0, 158, 115);

/// Pushes sorted label positions apart so that neighbours are at least `gap` px apart.
pub(crate) fn declutter(mut ys: Vec<(usize, i32)>, gap: i32) -> Vec<(usize, i32)> {
    ys.sort_by_key(|p| p.1);
    for k in 1..ys.len() {
        if ys[k].1 - ys[k - 1].1 < gap {
            ys[k].1 = ys[k - 1].1 + gap;
        }
    }
    ys
}

/// Draws the Campbell diagram; returns its layout for [`CampbellData::hover`].
pub fn draw_campbell<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    data: &CampbellData,
    style: &Style,
) -> Result<ChartLayout, PlotError> {
    let pen = Pen::new::<DB>(style)?;
    check_size(area, style, 240.0, 160.0)?;
    data.validate()?;
    let mut legend = vec![];
    for w in [Whirl::Forward, Whirl::Backward, Whirl::Mixed] {
        if data.branches.iter().any(|b| b.whirl == w) {
            let name = match w {
                Whirl::Forward => "forward whirl (FW)",
                Whirl::Backward => "backward whirl (BW)",
                Whirl::Mixed => "unclassified",
            };
            legend.push(LegendItem::new(
                name,
                Glyph::Line {
                    color: whirl_color(w),
                    dashed: false,
                },
            ));
        }
    }
    for &o in &data.excitation_orders {
        legend.push(LegendItem::new(
            format!("{}X excitation", order_name(o)),
            Glyph::Line {
                color: INK,
                dashed: true,
            },
        ));
    }
    if !data.criticals.is_empty() {
        legend.push(LegendItem::new(
            "critical speed",
            Glyph::open_marker(Shape::Circle),
        ));
    }
    let current = data
        .current_speed_rpm
        .filter(|x| x.is_finite() && *x >= 0.0);
    if current.is_some() {
        legend.push(LegendItem::new(
            "current speed",
            Glyph::Line {
                color: CURRENT,
                dashed: true,
            },
        ));
    }
    if data.has_unstable() {
        legend.push(LegendItem::new(
            "unstable (ζ < 0)",
            Glyph::Marker {
                shape: Shape::Cross,
                fill: UNSTABLE,
                edge: UNSTABLE,
            },
        ));
    }
    let hd = header(area, &pen, &data.title, &legend, true)?;
    let finite = |x: f64, y: f64| x.is_finite() && y.is_finite();
    let pts: Vec<(f64, f64)> = data
        .branches
        .iter()
        .flat_map(|b| b.speed_rpm.iter().copied().zip(b.freq_hz.iter().copied()))
        .chain(data.criticals.iter().map(|c| (c.speed_rpm, c.freq_hz)))
        .filter(|p| finite(p.0, p.1))
        .collect();
    // The current speed stays inside the speed axis (it may lie outside the sweep).
    let x_extra: Vec<f64> = if pts.is_empty() {
        vec![]
    } else {
        current.into_iter().collect()
    };
    let (w, h) = hd.body.dim_in_pixel();
    let xt = ((w as f64 / style.scale - 120.0) / 80.0).clamp(2.0, 10.0) as usize;
    let yt = ((h as f64 / style.scale - 60.0) / 45.0).clamp(2.0, 8.0) as usize;
    let axes = AxisSpec::auto(
        pts.iter().map(|p| p.0).chain(x_extra.iter().copied()),
        "spin speed Ω (rpm)",
        AutoRange {
            pad: 0.0,
            ticks: xt,
            ..AutoRange::default()
        },
    )
    .and_then(|x| {
        AxisSpec::auto(
            pts.iter().map(|p| p.1),
            "whirl frequency (Hz)",
            AutoRange {
                include_zero: true,
                ticks: yt,
                ..AutoRange::default()
            },
        )
        .map(|y| (x, y))
    });
    let (x_axis, y_axis) = match axes {
        Ok(a) => a,
        Err(e) => return Err(no_data(&hd, &pen, e.to_string())),
    };
    let has_labels = data.branches.iter().any(|b| !b.label.is_empty());
    let mut label_w = 0;
    for b in &data.branches {
        label_w = label_w.max(pen.measure(&hd.body, &b.label, 0.9)?.0 as i32);
    }
    let opts = FrameOpts {
        right: if has_labels {
            12.0 + label_w as f64 / style.scale
        } else {
            14.0
        },
        ..FrameOpts::default()
    };
    let mut fr = frame(&hd.body, &pen, &x_axis, &y_axis, opts)?;
    draw_mesh(&mut fr, &pen, &x_axis, &y_axis, opts)?;
    let layout = fr.layout;
    let scr = &hd.screen;
    draw_excitations(scr, &layout, data, &x_axis, &y_axis, style)?;
    if let Some(x) = current {
        draw_current_speed(scr, &pen, &hd.body, &layout, x, &y_axis)?;
    }
    draw_branches(scr, &pen, &layout, data)?;
    draw_criticals(scr, &pen, &hd.body, &layout, data)?;
    Ok(layout)
}

/// The excitation lines f = order · Ω/60, clipped to the frequency range.
fn draw_excitations<DB: DrawingBackend>(
    scr: &DrawingArea<DB, Shift>,
    layout: &ChartLayout,
    data: &CampbellData,
    x_axis: &AxisSpec,
    y_axis: &AxisSpec,
    style: &Style,
) -> Result<(), PlotError> {
    let (x_lo, x_hi) = (x_axis.lo.min(x_axis.hi), x_axis.lo.max(x_axis.hi));
    let y_hi = y_axis.lo.max(y_axis.hi);
    for &o in &data.excitation_orders {
        if !(o.is_finite() && o > 0.0) {
            continue;
        }
        let f = |rpm: f64| o * rpm / 60.0;
        let start = x_lo.max(0.0);
        let end = x_hi.min(y_hi * 60.0 / o);
        if end > start {
            if let (Some(a), Some(b)) = (layout.px(start, f(start)), layout.px(end, f(end))) {
                draw_polyline(
                    scr,
                    vec![a, b],
                    INK,
                    style.stroke(1.2),
                    Some((style.pxi(6.0), style.pxi(4.0))),
                )?;
            }
        }
    }

    Ok(())
}

/// The current speed: a vertical line over the whole frequency range, labelled at the top.
fn draw_current_speed<DB: DrawingBackend>(
    scr: &DrawingArea<DB, Shift>,
    pen: &Pen,
    body: &DrawingArea<DB, Shift>,
    layout: &ChartLayout,
    x: f64,
    y_axis: &AxisSpec,
) -> Result<(), PlotError> {
    let style = pen.style;
    let (y_lo, y_hi) = (y_axis.lo.min(y_axis.hi), y_axis.lo.max(y_axis.hi));
    if let (Some(a), Some(b)) = (layout.px(x, y_lo), layout.px(x, y_hi)) {
        draw_polyline(
            scr,
            vec![a, b],
            CURRENT,
            style.stroke(1.5),
            Some((style.pxi(3.0), style.pxi(3.0))),
        )?;
        let text = format!("now {x:.0} rpm");
        let (tw, _) = pen.measure(body, &text, 0.85)?;
        let right = b.0 + style.pxi(4.0) + tw as i32 <= layout.plot.x1;
        pen.draw_text(
            scr,
            &text,
            (
                if right {
                    b.0 + style.pxi(4.0)
                } else {
                    b.0 - style.pxi(4.0)
                },
                b.1 + style.pxi(2.0),
            ),
            0.85,
            CURRENT,
            if right { HPos::Left } else { HPos::Right },
            VPos::Top,
        )?;
    }
    Ok(())
}

/// The branches (single points as dots), their unstable points and their names at the
/// right end, pushed apart vertically.
fn draw_branches<DB: DrawingBackend>(
    scr: &DrawingArea<DB, Shift>,
    pen: &Pen,
    layout: &ChartLayout,
    data: &CampbellData,
) -> Result<(), PlotError> {
    let style = pen.style;
    let lw = style.stroke(2.0);
    let mut ends = vec![];
    for (k, b) in data.branches.iter().enumerate() {
        let runs = pixel_runs(
            layout,
            b.speed_rpm.iter().copied().zip(b.freq_hz.iter().copied()),
        );
        for run in &runs {
            if run.len() == 1 {
                draw_marker(
                    scr,
                    run[0],
                    Shape::Circle,
                    style.pxi(2.5),
                    whirl_color(b.whirl),
                    whirl_color(b.whirl),
                    1,
                )?;
            } else {
                draw_polyline(scr, run.clone(), whirl_color(b.whirl), lw, None)?;
            }
        }
        if let Some(last) = runs.last().and_then(|r| r.last()) {
            if !b.label.is_empty() {
                ends.push((k, last.1, last.0));
            }
        }
    }
    // Unstable points.
    for b in &data.branches {
        for (i, (&x, &y)) in b.speed_rpm.iter().zip(&b.freq_hz).enumerate() {
            if b.unstable.get(i).copied().unwrap_or(false) {
                if let Some(p) = layout.px(x, y) {
                    draw_marker(
                        scr,
                        p,
                        Shape::Cross,
                        style.pxi(3.5),
                        UNSTABLE,
                        UNSTABLE,
                        style.stroke(1.5),
                    )?;
                }
            }
        }
    }
    // Branch names at the right end, pushed apart vertically.
    let gap = pen.font_px(0.9).ceil() as i32 + style.pxi(1.0);
    let placed = declutter(ends.iter().map(|e| (e.0, e.1)).collect(), gap);
    for (k, y) in placed {
        let x = ends
            .iter()
            .find(|e| e.0 == k)
            .map(|e| e.2)
            .unwrap_or(layout.plot.x1);
        pen.draw_text(
            scr,
            &data.branches[k].label,
            (x + style.pxi(4.0), y),
            0.9,
            whirl_color(data.branches[k].whirl),
            HPos::Left,
            VPos::Center,
        )?;
    }
    Ok(())
}

/// Critical speeds: marker and a label placed in the first free row above it.
fn draw_criticals<DB: DrawingBackend>(
    scr: &DrawingArea<DB, Shift>,
    pen: &Pen,
    body: &DrawingArea<DB, Shift>,
    layout: &ChartLayout,
    data: &CampbellData,
) -> Result<(), PlotError> {
    let style = pen.style;
    let finite = |x: f64, y: f64| x.is_finite() && y.is_finite();
    let mut boxes: Vec<(i32, i32, i32, i32)> = vec![];
    let mut crit: Vec<&CriticalSpeed> = data
        .criticals
        .iter()
        .filter(|c| finite(c.speed_rpm, c.freq_hz))
        .collect();
    crit.sort_by(|a, b| a.speed_rpm.total_cmp(&b.speed_rpm));
    let fh = pen.font_px(0.9).ceil() as i32;
    for c in crit {
        let Some(p) = layout.px(c.speed_rpm, c.freq_hz) else {
            continue;
        };
        draw_marker(
            scr,
            p,
            Shape::Circle,
            style.pxi(4.5),
            WHITE_RGB,
            INK,
            style.stroke(1.5),
        )?;
        let text = format!(
            "{}{}{:.0} rpm",
            c.label,
            if c.label.is_empty() { "" } else { " " },
            c.speed_rpm
        );
        let (tw, _) = pen.measure(body, &text, 0.9)?;
        let tw = tw as i32;
        let mut x0 = p.0 - tw / 2;
        x0 = x0.clamp(
            layout.plot.x0 + 2,
            (layout.plot.x1 - tw - 2).max(layout.plot.x0 + 2),
        );
        let mut row = 0;
        let (bx0, bx1) = (x0 - 2, x0 + tw + 2);
        let y_for = |row: i32| p.1 - style.pxi(7.0) - row * (fh + style.pxi(2.0));
        while row < 12 {
            let yb = y_for(row);
            let ya = yb - fh;
            let clash = boxes
                .iter()
                .any(|&(a0, a1, b0, b1)| a0 < bx1 && bx0 < a1 && b0 < yb && ya < b1);
            if !clash && ya >= layout.plot.y0 {
                break;
            }
            row += 1;
        }
        if y_for(row) - fh < layout.plot.y0 {
            // No room above: put it below the marker.
            row = -2;
        }
        let yb = y_for(row);
        boxes.push((bx0, bx1, yb - fh, yb));
        scr.draw(&Rectangle::new(
            [(bx0, yb - fh), (bx1, yb + 1)],
            WHITE.mix(0.8).filled(),
        ))?;
        if row > 0 {
            draw_polyline(
                scr,
                vec![(p.0, p.1 - style.pxi(5.0)), (p.0.clamp(bx0, bx1), yb)],
                MUTED,
                1,
                None,
            )?;
        }
        pen.draw_text(scr, &text, (x0, yb), 0.9, INK, HPos::Left, VPos::Bottom)?;
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::declutter;

    #[test]
    fn declutter_keeps_order_and_gap() {
        let out = declutter(vec![(0, 100), (1, 102), (2, 50), (3, 104)], 10);
        let ys: Vec<i32> = out.iter().map(|p| p.1).collect();
        assert_eq!(ys, [50, 100, 110, 120]);
    }
}
