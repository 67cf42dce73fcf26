//! Chart 2: the rotor sketch — the shaft's exaggerated static deflection in the x and/or y
//! plane with the disks as rectangles and the supports as bearing symbols, and below it one
//! small panel per journal with its centre (and inclined axis) in the clearance circle.

use super::axes::{
    check_size, draw_marker, draw_mesh, draw_polyline, format_sig, frame, header, nearest, no_data,
    palette, AutoRange, AxisSpec, ChartLayout, FrameOpts, Glyph, LegendItem, Pen, Shape, INK,
    MUTED,
};
use super::{
    check_increasing, check_len, csv_field, csv_line, csv_num, HoverHit, PlotError, Style,
};
use plotters::coord::Shift;
use plotters::prelude::*;
use plotters::style::text_anchor::{HPos, VPos};
use serde::{Deserialize, Serialize};

/// Which deflection planes to draw.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
pub enum SketchPlanes {
    /// The x–z plane (x horizontal-right in the cross-section, drawn upward).
    X,
    /// The y–z plane (y is downward, with gravity, and drawn downward).
    Y,
    /// Both, x above y.
    Both,
}

/// A disk drawn as a rectangle centred on the deflected shaft.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct DiskSketch {
    /// E.g. `"D1"`.
    pub label: String,
    /// Centre position z, mm.
    pub z_mm: f64,
    /// Axial width, mm.
    pub width_mm: f64,
    /// Outer diameter, mm.
    pub diameter_mm: f64,
}

/// A support (journal bearing) drawn as bearing shells around the undeflected axis.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct SupportSketch {
    /// E.g. `"J1"`.
    pub label: String,
    /// Bearing centre z, mm.
    pub z_mm: f64,
}

/// A journal's position in its clearance, in clearance units (paper eqs. 4–5, 7).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct JournalSketch {
    /// E.g. `"J1"`.
    pub label: String,
    /// ξ = x/C of the journal centre.
    pub xi: f64,
    /// η = y/C of the journal centre (positive downward).
    pub eta: f64,
    /// k_x = (L_b/C)·S_x: the journal axis runs from (ξ − k_x/2, η − k_y/2) at z* = −½ to
    /// (ξ + k_x/2, η + k_y/2) at z* = +½. Zero for an aligned journal.
    pub kx: f64,
    /// k_y = (L_b/C)·S_y.
    pub ky: f64,
}

/// The rotor sketch.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct RotorSketchData {
    /// Title.
    pub title: String,
    /// Shaft node positions z, mm, increasing.
    pub z_mm: Vec<f64>,
    /// Static deflection x at the nodes, µm.
    pub x_um: Vec<f64>,
    /// Static deflection y at the nodes, µm (positive downward).
    pub y_um: Vec<f64>,
    /// Shaft diameter, mm (drawn in proportion to the disks).
    pub shaft_diameter_mm: f64,
    /// Planes to draw.
    pub planes: SketchPlanes,
    /// Disks.
    pub disks: Vec<DiskSketch>,
    /// Supports.
    pub supports: Vec<SupportSketch>,
    /// Journal states, one small panel each.
    pub journals: Vec<JournalSketch>,
}

/// Where the panels of the sketch are.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct RotorSketchLayout {
    /// The x-plane deflection panel (z in mm, x in µm), if drawn.
    pub shaft_x: Option<ChartLayout>,
    /// The y-plane deflection panel (z in mm, y in µm, axis pointing down), if drawn.
    pub shaft_y: Option<ChartLayout>,
    /// One panel per journal (ξ, η in clearance units, η pointing down).
    pub journals: Vec<ChartLayout>,
}

const STEEL: RGBColor = RGBColor(176, 190, 204);
const STEEL_EDGE: RGBColor = RGBColor(70, 84, 98);
const SHAFT: RGBColor = RGBColor(150, 150, 150);
const SHELL: RGBColor = RGBColor(90, 90, 90);

impl RotorSketchData {
    fn validate(&self) -> Result<(), PlotError> {
        let n = self.z_mm.len();
        for (what, v) in [("x_um", &self.x_um), ("y_um", &self.y_um)] {
            check_len(|| what.to_string(), v.len(), n)?;
        }
        check_increasing("z_mm", &self.z_mm)
    }

    fn interp(&self, v: &[f64], z: f64) -> Option<f64> {
        let n = self.z_mm.len();
        if n == 0 {
            return None;
        }
        if n == 1 || z <= self.z_mm[0] {
            return Some(v[0]);
        }
        if z >= self.z_mm[n - 1] {
            return Some(v[n - 1]);
        }
        let k = self.z_mm.partition_point(|&x| x <= z).clamp(1, n - 1) - 1;
        let f = (z - self.z_mm[k]) / (self.z_mm[k + 1] - self.z_mm[k]);
        Some(v[k] + f * (v[k + 1] - v[k]))
    }

    /// Nearest shaft node in a deflection panel, or the journal of the panel under the
    /// pointer. `series`: 0 = x panel, 1 = y panel, 2 + j = journal j.
    pub fn hover(&self, layout: &RotorSketchLayout, px: f64, py: f64) -> Option<HoverHit> {
        for (s, lay, vals, name) in [
            (0usize, layout.shaft_x, &self.x_um, "x"),
            (1, layout.shaft_y, &self.y_um, "y"),
        ] {
            let Some(lay) = lay else { continue };
            if !lay.plot.contains(px, py) {
                continue;
            }
            let cands = self
                .z_mm
                .iter()
                .zip(vals.iter())
                .enumerate()
                .map(|(i, (z, v))| (s, i, *z, *v));
            let near = nearest(&lay, px, py, cands)?;
            let text = format!(
                "z = {} mm: {} = {} µm",
                format_sig(near.x, 4),
                name,
                format_sig(near.y, 3)
            );
            return Some(near.hit(s, text));
        }
        for (j, (lay, jr)) in layout.journals.iter().zip(&self.journals).enumerate() {
            if !lay.plot.contains(px, py) {
                continue;
            }
            let pixel = lay.to_pixel(jr.xi, jr.eta)?;
            let eps = jr.xi.hypot(jr.eta);
            return Some(HoverHit {
                series: 2 + j,
                index: 0,
                x: jr.xi,
                y: jr.eta,
                pixel,
                distance_px: (pixel.0 - px).hypot(pixel.1 - py),
                text: format!(
                    "{}: ξ = {}, η = {}, ε = {}, k = ({}, {})",
                    jr.label,
                    format_sig(jr.xi, 3),
                    format_sig(jr.eta, 3),
                    format_sig(eps, 3),
                    format_sig(jr.kx, 3),
                    format_sig(jr.ky, 3)
                ),
            });
        }
        None
    }

    /// CSV: `kind,label,z_mm,x_um,y_um,xi,eta,kx,ky,width_mm,diameter_mm`; `kind` is
    /// `node`, `disk`, `support` or `journal`, unused fields empty.
    pub fn to_csv(&self) -> String {
        let mut out = String::from("kind,label,z_mm,x_um,y_um,xi,eta,kx,ky,width_mm,diameter_mm\n");
        // One row: kind, label, then the values of z_mm (0), x_um, y_um, xi, eta, kx, ky,
        // width_mm, diameter_mm (8); None: an empty field.
        let mut row = |kind: &str, label: &str, values: [Option<f64>; 9]| {
            let mut fields = vec![kind.to_string(), csv_field(label)];
            fields.extend(values.iter().map(|v| v.map_or_else(String::new, csv_num)));
            csv_line(&mut out, &fields);
        };
        let none = [None; 9];
        for (i, z) in self.z_mm.iter().enumerate() {
            let at = |v: &[f64]| Some(v.get(i).copied().unwrap_or(f64::NAN));
            let mut v = none;
            v[0] = Some(*z);
            v[1] = at(&self.x_um);
            v[2] = at(&self.y_um);
            v[8] = Some(self.shaft_diameter_mm);
            row("node", "", v);
        }
        for d in &self.disks {
            let mut v = none;
            v[0] = Some(d.z_mm);
            v[7] = Some(d.width_mm);
            v[8] = Some(d.diameter_mm);
            row("disk", &d.label, v);
        }
        for s in &self.supports {
            let mut v = none;
            v[0] = Some(s.z_mm);
            row("support", &s.label, v);
        }
        for j in &self.journals {
            let mut v = none;
            v[3..7].copy_from_slice(&[Some(j.xi), Some(j.eta), Some(j.kx), Some(j.ky)]);
            row("journal", &j.label, v);
        }
        out
    }
}

/// Draws the rotor sketch: deflection panel(s) on top (deflection in µm against z in mm,
/// hence exaggerated; disks and shaft drawn in proportion to each other), journal panels
/// below. Returns the panel layouts for [`RotorSketchData::hover`].
pub fn draw_rotor_sketch<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    data: &RotorSketchData,
    style: &Style,
) -> Result<RotorSketchLayout, PlotError> {
    let pen = Pen::new::<DB>(style)?;
    check_size(area, style, 320.0, 260.0)?;
    data.validate()?;
    let legend = vec![
        LegendItem::new(
            "shaft (deflection exaggerated)",
            Glyph::Line {
                color: SHAFT,
                dashed: false,
            },
        ),
        LegendItem::new("disk", Glyph::Swatch(STEEL)),
        LegendItem::new("bearing", Glyph::Swatch(SHELL)),
        LegendItem::new(
            "journal centre / axis in clearance",
            Glyph::LineMarker {
                color: palette(0),
                shape: Shape::Circle,
            },
        ),
    ];
    let hd = header(area, &pen, &data.title, &legend, true)?;
    let finite_any = data.x_um.iter().chain(&data.y_um).any(|v| v.is_finite());
    if data.z_mm.is_empty() || !finite_any {
        return Err(no_data(&hd, &pen, "no shaft deflection".to_string()));
    }
    let (bw, bh) = hd.body.dim_in_pixel();
    let nj = data.journals.len();
    let journal_h = if nj == 0 {
        0
    } else {
        ((bw as f64 / nj as f64).min(bh as f64 * 0.45)).min(style.px(210.0)) as i32
    };
    let (shaft_area, journal_area) = hd
        .body
        .split_vertically((bh as i32 - journal_h).max(1) as u32);
    let planes: Vec<(bool, &Vec<f64>)> = match data.planes {
        SketchPlanes::X => vec![(false, &data.x_um)],
        SketchPlanes::Y => vec![(true, &data.y_um)],
        SketchPlanes::Both => vec![(false, &data.x_um), (true, &data.y_um)],
    };
    let shaft_areas = shaft_area.split_evenly((planes.len(), 1));
    let mut out = RotorSketchLayout {
        shaft_x: None,
        shaft_y: None,
        journals: vec![],
    };
    let z_lo = data
        .z_mm
        .iter()
        .copied()
        .chain(data.disks.iter().map(|d| d.z_mm - d.width_mm / 2.0))
        .chain(data.supports.iter().map(|s| s.z_mm))
        .filter(|v| v.is_finite())
        .fold(f64::INFINITY, f64::min);
    let z_hi = data
        .z_mm
        .iter()
        .copied()
        .chain(data.disks.iter().map(|d| d.z_mm + d.width_mm / 2.0))
        .chain(data.supports.iter().map(|s| s.z_mm))
        .filter(|v| v.is_finite())
        .fold(f64::NEG_INFINITY, f64::max);
    let n_planes = planes.len();
    for (k, ((is_y, vals), parea)) in planes.iter().zip(shaft_areas.iter()).enumerate() {
        let last = k + 1 == n_planes;
        let lay = shaft_panel(
            parea,
            &pen,
            data,
            *is_y,
            vals,
            (z_lo, z_hi),
            last,
            &hd.screen,
        )?;
        if *is_y {
            out.shaft_y = Some(lay);
        } else {
            out.shaft_x = Some(lay);
        }
    }
    if nj > 0 {
        let cells = journal_area.split_evenly((1, nj));
        for (j, (cell, jr)) in cells.iter().zip(&data.journals).enumerate() {
            out.journals
                .push(journal_panel(cell, &pen, jr, j, &hd.screen)?);
        }
    }
    Ok(out)
}

#[allow(clippy::too_many_arguments)]
fn shaft_panel<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    pen: &Pen,
    data: &RotorSketchData,
    is_y: bool,
    vals: &[f64],
    (z_lo, z_hi): (f64, f64),
    x_labels: bool,
    screen: &DrawingArea<DB, Shift>,
) -> Result<ChartLayout, PlotError> {
    let style = pen.style;
    let (w, h) = area.dim_in_pixel();
    let name = if is_y { "y (µm, down +)" } else { "x (µm)" };
    // First pass with a provisional range to learn the plot size.
    let amp = vals
        .iter()
        .filter(|v| v.is_finite())
        .fold(0.0f64, |m, v| m.max(v.abs()));
    let amp = if amp > 0.0 { amp } else { 1.0 };
    let x_axis = AxisSpec::auto(
        [z_lo, z_hi],
        "axial position z (mm)",
        AutoRange {
            pad: 0.02,
            snap: false,
            ticks: ((w as f64 / style.scale - 80.0) / 80.0).clamp(2.0, 10.0) as usize,
            ..AutoRange::default()
        },
    )?;
    let opts = FrameOpts {
        grid: false,
        x_labels,
        ..FrameOpts::default()
    };
    let provisional = AxisSpec::linear(-amp, amp, name, AutoRange::default());
    let probe = frame(area, pen, &x_axis, &provisional, opts)?;
    let plot = probe.layout.plot;
    drop(probe);
    let half_h = plot.height() as f64 / 2.0;
    let span_mm = (x_axis.hi - x_axis.lo).abs().max(1e-9);
    let px_per_mm = plot.width() as f64 / span_mm;
    let max_r = data
        .disks
        .iter()
        .map(|d| d.diameter_mm / 2.0)
        .chain([data.shaft_diameter_mm / 2.0])
        .filter(|v| v.is_finite() && *v > 0.0)
        .fold(0.0f64, f64::max);
    // Geometric scale for radii: true scale if it fits, else squeezed to 35 % of the half height.
    let g = if max_r > 0.0 {
        px_per_mm.min(0.35 * half_h / max_r)
    } else {
        px_per_mm
    };
    let disk_half = max_r * g;
    let avail = (half_h - disk_half - style.px(4.0)).max(half_h * 0.2);
    let range = amp * half_h / avail;
    let y_axis = AxisSpec::linear(
        -range,
        range,
        name,
        AutoRange {
            pad: 0.0,
            snap: false,
            reversed: is_y,
            ticks: ((h as f64 / style.scale) / 40.0).clamp(2.0, 5.0) as usize,
            ..AutoRange::default()
        },
    );
    let mut fr = frame(area, pen, &x_axis, &y_axis, opts)?;
    draw_mesh(&mut fr, pen, &x_axis, &y_axis, opts)?;
    let lay = fr.layout;
    let Some((_, y0)) = lay.px(x_axis.lo, 0.0) else {
        return Ok(lay);
    };
    // Undeflected axis.
    draw_polyline(
        screen,
        vec![(lay.plot.x0, y0), (lay.plot.x1 - 1, y0)],
        MUTED,
        1,
        Some((style.pxi(8.0), style.pxi(3.0))),
    )?;
    let shaft_r_px = (data.shaft_diameter_mm / 2.0 * g).max(style.px(1.5));
    // The shaft: a thick line along the deflected centreline, then the centreline itself.
    let pts: Vec<(i32, i32)> = data
        .z_mm
        .iter()
        .zip(vals)
        .filter_map(|(z, v)| lay.px(*z, *v))
        .collect();
    draw_polyline(
        screen,
        pts.clone(),
        SHAFT,
        (2.0 * shaft_r_px).round().max(2.0) as u32,
        None,
    )?;
    draw_polyline(screen, pts, INK, style.stroke(1.0), None)?;
    // Bearing shells around the undeflected axis.
    for s in &data.supports {
        let Some(xp) = lay.x.px_i32(s.z_mm) else {
            continue;
        };
        let gap = style.px(3.0);
        let (sw, sh) = (style.pxi(7.0), style.pxi(6.0));
        let top = (y0 as f64 - shaft_r_px - gap) as i32;
        let bot = (y0 as f64 + shaft_r_px + gap) as i32;
        screen.draw(&Rectangle::new(
            [(xp - sw, top - sh), (xp + sw, top)],
            SHELL.filled(),
        ))?;
        screen.draw(&Rectangle::new(
            [(xp - sw, bot), (xp + sw, bot + sh)],
            SHELL.filled(),
        ))?;
        pen.draw_text(
            screen,
            &s.label,
            (xp, lay.plot.y1 - style.pxi(3.0)),
            0.85,
            INK,
            HPos::Center,
            VPos::Bottom,
        )?;
    }
    draw_disks(screen, pen, &lay, data, vals, (px_per_mm, g))?;
    Ok(lay)
}

/// The disks, centred on the deflected line: `px_per_mm` along the axis, `g` px per mm of
/// radius (see [`shaft_panel`]).
fn draw_disks<DB: DrawingBackend>(
    screen: &DrawingArea<DB, Shift>,
    pen: &Pen,
    lay: &ChartLayout,
    data: &RotorSketchData,
    vals: &[f64],
    (px_per_mm, g): (f64, f64),
) -> Result<(), PlotError> {
    let style = pen.style;
    for d in &data.disks {
        let Some(v) = data.interp(vals, d.z_mm) else {
            continue;
        };
        let Some((xc, yc)) = lay.px(d.z_mm, v) else {
            continue;
        };
        let hw = ((d.width_mm * px_per_mm) / 2.0).max(style.px(2.0)) as i32;
        let hh = (d.diameter_mm / 2.0 * g).max(style.px(4.0)) as i32;
        screen.draw(&Rectangle::new(
            [(xc - hw, yc - hh), (xc + hw, yc + hh)],
            STEEL.filled(),
        ))?;
        screen.draw(&Rectangle::new(
            [(xc - hw, yc - hh), (xc + hw, yc + hh)],
            ShapeStyle {
                color: STEEL_EDGE.to_rgba(),
                filled: false,
                stroke_width: style.stroke(1.0),
            },
        ))?;
        pen.draw_text(
            screen,
            &d.label,
            (xc, yc - hh - style.pxi(2.0)),
            0.85,
            INK,
            HPos::Center,
            VPos::Bottom,
        )?;
    }
    Ok(())
}

fn journal_panel<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    pen: &Pen,
    jr: &JournalSketch,
    j: usize,
    screen: &DrawingArea<DB, Shift>,
) -> Result<ChartLayout, PlotError> {
    let style = pen.style;
    let eps = jr.xi.hypot(jr.eta);
    let title = format!("{}  ε = {}", jr.label, format_sig(eps, 2));
    let (w, _) = area.dim_in_pixel();
    let (ax, ay) = area.get_base_pixel();
    pen.draw_text(
        screen,
        &title,
        (ax + w as i32 / 2, ay + style.pxi(2.0)),
        0.9,
        INK,
        HPos::Center,
        VPos::Top,
    )?;
    let (_, rest) = area.split_vertically((pen.font_px(0.9) * 1.3 + style.px(2.0)) as u32);
    // Reach: the circle, plus the journal axis ends if the journal sits outside it.
    let reach = [
        1.0,
        (jr.xi - jr.kx / 2.0).abs(),
        (jr.xi + jr.kx / 2.0).abs(),
        (jr.eta - jr.ky / 2.0).abs(),
        (jr.eta + jr.ky / 2.0).abs(),
    ]
    .into_iter()
    .filter(|v| v.is_finite())
    .fold(1.0f64, f64::max)
    .min(5.0)
        * 1.15;
    let step = if reach > 2.5 { 2.0 } else { 1.0 };
    let x_axis = AxisSpec::fixed(-reach, reach, step, "ξ");
    // η points down: its largest value is at the bottom (p0).
    let y_axis = AxisSpec::fixed(reach, -reach, step, "η");
    let opts = FrameOpts {
        grid: false,
        right: 6.0,
        top: 2.0,
        ..FrameOpts::default()
    };
    // Keep the plotting area square: build once, then trim the longer side and rebuild.
    let probe = frame(&rest, pen, &x_axis, &y_axis, opts)?.layout.plot;
    let (pw, ph) = (probe.width(), probe.height());
    let side = pw.min(ph);
    let (dw, dh) = (pw - side, ph - side);
    let cell = rest.margin(0, dh, dw / 2, dw - dw / 2);
    let mut fr = frame(&cell, pen, &x_axis, &y_axis, opts)?;
    draw_mesh(&mut fr, pen, &x_axis, &y_axis, opts)?;
    let lay = fr.layout;
    // Cross-hair and clearance circle.
    for (a, b) in [((-1.0, 0.0), (1.0, 0.0)), ((0.0, -1.0), (0.0, 1.0))] {
        if let (Some(p), Some(q)) = (lay.px(a.0, a.1), lay.px(b.0, b.1)) {
            draw_polyline(screen, vec![p, q], RGBColor(210, 210, 210), 1, None)?;
        }
    }
    let circle: Vec<(i32, i32)> = (0..=96)
        .filter_map(|k| {
            let t = k as f64 / 96.0 * std::f64::consts::TAU;
            lay.px(t.cos(), t.sin())
        })
        .collect();
    draw_polyline(screen, circle, INK, style.stroke(1.5), None)?;
    let color = palette(j);
    if !(jr.xi.is_finite() && jr.eta.is_finite()) {
        return Ok(lay);
    }
    if jr.kx.is_finite() && jr.ky.is_finite() && (jr.kx != 0.0 || jr.ky != 0.0) {
        let a = lay.px(jr.xi - jr.kx / 2.0, jr.eta - jr.ky / 2.0);
        let b = lay.px(jr.xi + jr.kx / 2.0, jr.eta + jr.ky / 2.0);
        if let (Some(a), Some(b)) = (a, b) {
            draw_polyline(screen, vec![a, b], color, style.stroke(2.0), None)?;
            draw_marker(screen, b, Shape::Square, style.pxi(2.0), color, color, 1)?;
        }
    }
    if let Some(p) = lay.px(jr.xi, jr.eta) {
        draw_marker(
            screen,
            p,
            Shape::Circle,
            style.pxi(4.0),
            color,
            INK,
            style.stroke(1.0),
        )?;
    }
    Ok(lay)
}
