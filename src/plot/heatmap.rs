//! Chart 1: the pressure field p(θ, z) of one bearing as a heat map with a colour bar and
//! the p_max / h_min markers, and its companion, the film thickness H(θ) at axial stations.

use super::axes::{
    check_size, draw_marker, draw_mesh, draw_polyline, frame, header, nearest, no_data, palette,
    pixel_runs, AutoRange, AxisSpec, ChartLayout, FrameOpts, Glyph, LegendItem, Pen, PixelRect,
    Shape, INK, WHITE_RGB,
};
use super::colormap::{rasterize_grid, viridis, RgbaImage};
use super::{
    check_increasing, check_len, csv_field, csv_line, csv_num, HoverHit, PlotError, Style,
};
use crate::plot::axes::format_sig;
use plotters::coord::Shift;
use plotters::prelude::*;
use serde::{Deserialize, Serialize};

/// A marked point of the field: its position and value.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct FieldMarker {
    /// Circumferential position θ, degrees from +x towards +y.
    pub theta_deg: f64,
    /// Axial position, in the units of the chart's z axis (ignored by the film chart).
    pub z: f64,
    /// The value there (p_max in the value unit; h_min in the film chart's H unit).
    pub value: f64,
    /// Legend text, e.g. `"h_min = 8.1 µm"`.
    pub label: String,
}

/// The pressure field of one bearing on its (θ, z) grid.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct PressureMapData {
    /// Chart title, e.g. `"J4 pressure field"`.
    pub title: String,
    /// Grid θ nodes in degrees, strictly increasing (typically 0…360).
    pub theta_deg: Vec<f64>,
    /// Grid axial nodes, strictly increasing (e.g. z in mm, or z* ∈ [−½, ½]).
    pub z: Vec<f64>,
    /// Symbol of the axial coordinate, e.g. `"z"` or `"z*"`.
    pub z_symbol: String,
    /// Unit of the axial coordinate, e.g. `"mm"` (empty for dimensionless).
    pub z_unit: String,
    /// Field values, row-major: `values[iz * theta_deg.len() + itheta]`. Non-finite values
    /// are shown grey.
    pub values: Vec<f64>,
    /// Symbol of the field, e.g. `"p"`.
    pub value_symbol: String,
    /// Unit of the field, e.g. `"MPa"`.
    pub value_unit: String,
    /// Where p_max is; `None`: the largest grid value is marked.
    pub p_max: Option<FieldMarker>,
    /// Where the minimum film thickness is (its `value` is shown in its label only).
    pub h_min: Option<FieldMarker>,
}

/// How the field itself is painted.
pub enum FieldPaint<'a> {
    /// One filled rectangle per grid node through plotters: works on any backend, fine for
    /// coarse grids (and what a bitmap backend would use).
    Cells,
    /// The caller paints the field: called once, after the background and before the axes
    /// and markers, with the plotting area in device px. The page fills an RGBA buffer
    /// ([`PressureMapData::rgba`]) of exactly that size and `putImageData`s it there; the
    /// SVG export ([`crate::plot::svg::pressure_map_svg`]) embeds it as a PNG.
    External(&'a mut dyn FnMut(PixelRect) -> Result<(), PlotError>),
}

fn axis_label(symbol: &str, unit: &str) -> String {
    if unit.is_empty() {
        symbol.to_string()
    } else {
        format!("{symbol} ({unit})")
    }
}

impl PressureMapData {
    fn validate(&self) -> Result<(), PlotError> {
        let (nt, nz) = (self.theta_deg.len(), self.z.len());
        check_len(
            || "pressure values (nθ × nz)".to_string(),
            self.values.len(),
            nt * nz,
        )?;
        check_increasing("theta_deg", &self.theta_deg)?;
        check_increasing("z", &self.z)
    }

    /// The colour-bar range: the finite min and max, widened when equal; `None` when
    /// no value is finite.
    pub fn color_range(&self) -> Option<(f64, f64)> {
        let (mut lo, mut hi) = (f64::INFINITY, f64::NEG_INFINITY);
        for &v in &self.values {
            if v.is_finite() {
                lo = lo.min(v);
                hi = hi.max(v);
            }
        }
        if lo > hi {
            return None;
        }
        if hi == lo {
            let d = if lo == 0.0 { 1.0 } else { lo.abs() * 0.05 };
            return Some((lo - d, hi + d));
        }
        Some((lo, hi))
    }

    /// The largest finite grid value and its position.
    pub fn grid_max(&self) -> Option<FieldMarker> {
        let nt = self.theta_deg.len();
        let (i, v) = self
            .values
            .iter()
            .enumerate()
            .filter(|(_, v)| v.is_finite())
            .max_by(|a, b| a.1.total_cmp(b.1))?;
        Some(FieldMarker {
            theta_deg: self.theta_deg[i % nt],
            z: self.z[i / nt],
            value: *v,
            label: format!(
                "{}_max = {} {}",
                self.value_symbol,
                format_sig(*v, 3),
                self.value_unit
            )
            .trim_end()
            .to_string(),
        })
    }

    fn p_max_marker(&self) -> Option<FieldMarker> {
        self.p_max.clone().or_else(|| self.grid_max())
    }

    /// The field rasterised for a plotting area of `width × height` px (as given to
    /// [`FieldPaint::External`]): θ from the first to the last node left to right, z from
    /// the last node (top) to the first (bottom), bilinear, viridis over [`color_range`].
    ///
    /// [`color_range`]: PressureMapData::color_range
    pub fn rgba(&self, width: u32, height: u32) -> Result<RgbaImage, PlotError> {
        self.validate()?;
        let range = self
            .color_range()
            .ok_or_else(|| PlotError::NoData("no finite pressure values".to_string()))?;
        let (t0, t1) = (
            self.theta_deg[0],
            *self.theta_deg.last().expect("validated"),
        );
        let (z0, z1) = (self.z[0], *self.z.last().expect("validated"));
        rasterize_grid(
            &self.theta_deg,
            &self.z,
            &self.values,
            (t0, t1),
            (z1, z0),
            width,
            height,
            range,
        )
    }

    /// Bilinear value at (θ, z) inside the grid.
    pub fn value_at(&self, theta_deg: f64, z: f64) -> Option<f64> {
        self.validate().ok()?;
        let img_t = locate(&self.theta_deg, theta_deg)?;
        let img_z = locate(&self.z, z)?;
        let nt = self.theta_deg.len();
        let at = |iz: usize, it: usize| self.values[iz * nt + it];
        let (it, ft, it1) = img_t;
        let (iz, fz, iz1) = img_z;
        let a = at(iz, it) + ft * (at(iz, it1) - at(iz, it));
        let b = at(iz1, it) + ft * (at(iz1, it1) - at(iz1, it));
        let v = a + fz * (b - a);
        v.is_finite().then_some(v)
    }

    /// Readout under the pointer: the interpolated value at the hovered (θ, z); `series`
    /// is the nearest z node, `index` the nearest θ node.
    pub fn hover(&self, layout: &ChartLayout, px: f64, py: f64) -> Option<HoverHit> {
        let (t, z) = layout.to_data(px, py)?;
        let v = self.value_at(t, z)?;
        let it = nearest_index(&self.theta_deg, t);
        let iz = nearest_index(&self.z, z);
        Some(HoverHit {
            series: iz,
            index: it,
            x: t,
            y: z,
            pixel: (px, py),
            distance_px: 0.0,
            text: format!(
                "θ = {:.1}°, {} = {} {}: {} = {} {}",
                t,
                self.z_symbol,
                format_sig(z, 3),
                self.z_unit,
                self.value_symbol,
                format_sig(v, 4),
                self.value_unit
            ),
        })
    }

    /// The grid as CSV: `theta (deg),<z>,<value>` one row per node.
    pub fn to_csv(&self) -> String {
        let mut out = String::new();
        csv_line(
            &mut out,
            &[
                "theta (deg)".to_string(),
                csv_field(&axis_label(&self.z_symbol, &self.z_unit)),
                csv_field(&axis_label(&self.value_symbol, &self.value_unit)),
            ],
        );
        let nt = self.theta_deg.len();
        for (iz, z) in self.z.iter().enumerate() {
            for (it, t) in self.theta_deg.iter().enumerate() {
                let v = self.values.get(iz * nt + it).copied().unwrap_or(f64::NAN);
                csv_line(&mut out, &[csv_num(*t), csv_num(*z), csv_num(v)]);
            }
        }
        out
    }
}

fn locate(nodes: &[f64], v: f64) -> Option<(usize, f64, usize)> {
    let n = nodes.len();
    if n == 0 || !v.is_finite() || v < nodes[0] - 1e-9 || v > nodes[n - 1] + 1e-9 {
        return None;
    }
    if n == 1 {
        return Some((0, 0.0, 0));
    }
    let k = nodes.partition_point(|&x| x <= v).clamp(1, n - 1) - 1;
    let f = ((v - nodes[k]) / (nodes[k + 1] - nodes[k])).clamp(0.0, 1.0);
    Some((k, f, k + 1))
}

fn nearest_index(nodes: &[f64], v: f64) -> usize {
    nodes
        .iter()
        .enumerate()
        .min_by(|a, b| (a.1 - v).abs().total_cmp(&(b.1 - v).abs()))
        .map(|(i, _)| i)
        .unwrap_or(0)
}

fn theta_axis(t0: f64, t1: f64, plot_w_css: f64) -> AxisSpec {
    let span = t1 - t0;
    let step = if span >= 180.0 {
        if plot_w_css >= 420.0 {
            45.0
        } else {
            90.0
        }
    } else {
        super::axes::nice_step(span, 6)
    };
    AxisSpec::fixed(t0, t1, step, "θ (deg)")
}

/// Draws the pressure heat map: θ horizontally, z vertically, the colour bar at the right,
/// p_max (white triangle) and h_min (white circle) marked and listed in the legend.
/// Returns the layout of the field's plotting area (for [`PressureMapData::hover`]).
pub fn draw_pressure_map<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    data: &PressureMapData,
    style: &Style,
    paint: FieldPaint<'_>,
) -> Result<ChartLayout, PlotError> {
    let pen = Pen::new::<DB>(style)?;
    check_size(area, style, 220.0, 160.0)?;
    data.validate()?;
    let p_max = data.p_max_marker();
    let mut legend = vec![];
    if let Some(m) = &p_max {
        legend.push(LegendItem::new(
            m.label.clone(),
            Glyph::open_marker(Shape::Triangle),
        ));
    }
    if let Some(m) = &data.h_min {
        legend.push(LegendItem::new(
            m.label.clone(),
            Glyph::open_marker(Shape::Circle),
        ));
    }
    let hd = header(area, &pen, &data.title, &legend, true)?;
    let range = match data.color_range() {
        Some(r) if !data.theta_deg.is_empty() && !data.z.is_empty() => r,
        _ => return Err(no_data(&hd, &pen, "no finite pressure values".to_string())),
    };
    let value_desc = axis_label(&data.value_symbol, &data.value_unit);
    let bar_axis = AxisSpec::linear(
        range.0,
        range.1,
        &value_desc,
        AutoRange {
            pad: 0.0,
            snap: false,
            ticks: 5,
            ..AutoRange::default()
        },
    );
    // Split off the colour bar: its label area plus the bar itself.
    let mut bar_label_w = 0;
    for l in &bar_axis.labels {
        bar_label_w = bar_label_w.max(pen.measure(&hd.body, l, 1.0)?.0 as i32);
    }
    let bar_w = style.pxi(14.0);
    let bar_area_w = style.pxi(8.0)
        + bar_label_w
        + 2 * style.pxi(4.0)
        + style.pxi(4.0)
        + pen.font_px(1.0).ceil() as i32
        + style.pxi(6.0)
        + bar_w
        + style.pxi(10.0);
    let (bw, _) = hd.body.dim_in_pixel();
    let (main, bar) = hd
        .body
        .split_horizontally((bw as i32 - bar_area_w).max(1) as u32);

    let (t0, t1) = (
        data.theta_deg[0],
        *data.theta_deg.last().expect("non-empty"),
    );
    let (z0, z1) = (data.z[0], *data.z.last().expect("non-empty"));
    let x_axis = theta_axis(
        if t1 > t0 { t0 } else { t0 - 1.0 },
        if t1 > t0 { t1 } else { t0 + 1.0 },
        main.dim_in_pixel().0 as f64 / style.scale,
    );
    let z_desc = axis_label(&data.z_symbol, &data.z_unit);
    let y_axis = AxisSpec::linear(
        z0,
        z1,
        &z_desc,
        AutoRange {
            pad: 0.0,
            snap: false,
            ticks: 5,
            ..AutoRange::default()
        },
    );
    let opts = FrameOpts {
        grid: false,
        right: 8.0,
        ..FrameOpts::default()
    };
    let mut fr = frame(&main, &pen, &x_axis, &y_axis, opts)?;
    let layout = fr.layout;

    match paint {
        FieldPaint::External(cb) => cb(layout.plot)?,
        FieldPaint::Cells => paint_cells(&hd.screen, data, &layout, range)?,
    }
    draw_mesh(&mut fr, &pen, &x_axis, &y_axis, opts)?;

    // Colour bar: a chart with only a value axis.
    let mut bar_x = AxisSpec::fixed(0.0, 1.0, 1.0, "");
    bar_x.ticks.clear();
    bar_x.labels.clear();
    let bar_opts = FrameOpts {
        grid: false,
        right: 10.0,
        x_labels: false,
        ..FrameOpts::default()
    };
    // Align the bar's plotting area with the field's (frame() puts `top` above it and one
    // tick length below it when there are no x labels).
    let (_, by0) = bar.get_base_pixel();
    let by1 = by0 + bar.dim_in_pixel().1 as i32;
    let top_m = (layout.plot.y0 - by0 - style.pxi(bar_opts.top)).max(0);
    let bot_m = (by1 - layout.plot.y1 - style.pxi(4.0)).max(0);
    let bar = bar.margin(top_m as u32, bot_m as u32, 0, 0);
    let mut bfr = frame(&bar, &pen, &bar_x, &bar_axis, bar_opts)?;
    let bl = bfr.layout;
    let n = (bl.plot.height() as i32 / style.pxi(2.0)).clamp(8, 128);
    for k in 0..n {
        let ya = bl.plot.y1 - (k * bl.plot.height() as i32) / n;
        let yb = bl.plot.y1 - ((k + 1) * bl.plot.height() as i32) / n;
        let t = (k as f64 + 0.5) / n as f64;
        let [r, g, b] = viridis(t);
        // Overlap the next strip a little so that anti-aliasing leaves no seams.
        let ya = if k == 0 { ya } else { ya + style.pxi(1.0) };
        hd.screen.draw(&Rectangle::new(
            [(bl.plot.x0, yb), (bl.plot.x1, ya)],
            RGBColor(r, g, b).filled(),
        ))?;
    }
    draw_mesh(&mut bfr, &pen, &bar_x, &bar_axis, bar_opts)?;

    // Markers on top.
    let r = style.pxi(5.0);
    let sw = style.stroke(1.5);
    if let Some(m) = &p_max {
        if let Some(p) = layout.px(m.theta_deg, m.z) {
            draw_marker(&hd.screen, p, Shape::Triangle, r, WHITE_RGB, INK, sw)?;
        }
    }
    if let Some(m) = &data.h_min {
        if let Some(p) = layout.px(m.theta_deg, m.z) {
            draw_marker(&hd.screen, p, Shape::Circle, r, WHITE_RGB, INK, sw)?;
        }
    }
    Ok(layout)
}

fn paint_cells<DB: DrawingBackend>(
    screen: &DrawingArea<DB, Shift>,
    data: &PressureMapData,
    layout: &ChartLayout,
    (lo, hi): (f64, f64),
) -> Result<(), PlotError> {
    let edges = |nodes: &[f64]| -> Vec<f64> {
        let n = nodes.len();
        let mut e = Vec::with_capacity(n + 1);
        e.push(nodes[0]);
        for w in nodes.windows(2) {
            e.push(0.5 * (w[0] + w[1]));
        }
        e.push(nodes[n - 1]);
        e
    };
    let te = edges(&data.theta_deg);
    let ze = edges(&data.z);
    let nt = data.theta_deg.len();
    for iz in 0..data.z.len() {
        for it in 0..nt {
            let v = data.values[iz * nt + it];
            let [r, g, b] = viridis(if v.is_finite() {
                (v - lo) / (hi - lo)
            } else {
                f64::NAN
            });
            let (Some(a), Some(c)) = (layout.px(te[it], ze[iz + 1]), layout.px(te[it + 1], ze[iz]))
            else {
                continue;
            };
            screen.draw(&Rectangle::new(
                [(a.0, a.1), (c.0 + 1, c.1 + 1)],
                RGBColor(r, g, b).filled(),
            ))?;
        }
    }
    Ok(())
}

// ---------------------------------------------------------------------------------------

/// Film thickness along θ at one axial station.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct FilmStation {
    /// Legend text, e.g. `"z* = −0.5"`.
    pub label: String,
    /// H at each θ node of [`FilmThicknessData::theta_deg`].
    pub h: Vec<f64>,
}

/// The film-thickness companion plot H(θ) at chosen axial stations.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct FilmThicknessData {
    /// Chart title.
    pub title: String,
    /// θ nodes in degrees, increasing.
    pub theta_deg: Vec<f64>,
    /// Vertical axis description, e.g. `"H = h/C (–)"` or `"h (µm)"`.
    pub h_label: String,
    /// One curve per station.
    pub stations: Vec<FilmStation>,
    /// The minimum film thickness, marked at (θ, value); its `z` is not used here.
    pub h_min: Option<FieldMarker>,
}

impl FilmThicknessData {
    fn validate(&self) -> Result<(), PlotError> {
        for s in &self.stations {
            check_len(
                || format!("film thickness of station '{}'", s.label),
                s.h.len(),
                self.theta_deg.len(),
            )?;
        }
        Ok(())
    }

    /// Nearest curve point to the pointer (`series` = station index).
    pub fn hover(&self, layout: &ChartLayout, px: f64, py: f64) -> Option<HoverHit> {
        let cands = self.stations.iter().enumerate().flat_map(|(s, st)| {
            st.h.iter()
                .zip(&self.theta_deg)
                .enumerate()
                .map(move |(i, (h, t))| (s, i, *t, *h))
        });
        let near = nearest(layout, px, py, cands)?;
        let text = format!(
            "{}: θ = {:.1}°, {} = {}",
            self.stations[near.series].label,
            near.x,
            self.h_label,
            format_sig(near.y, 4)
        );
        Some(near.hit(near.series, text))
    }

    /// CSV: `station,theta (deg),<h_label>`.
    pub fn to_csv(&self) -> String {
        let mut out = String::new();
        csv_line(
            &mut out,
            &[
                "station".to_string(),
                "theta (deg)".to_string(),
                csv_field(&self.h_label),
            ],
        );
        for st in &self.stations {
            for (t, h) in self.theta_deg.iter().zip(&st.h) {
                csv_line(&mut out, &[csv_field(&st.label), csv_num(*t), csv_num(*h)]);
            }
        }
        out
    }
}

/// Draws H(θ) for each station (one colour each) with the h_min marker; the vertical axis
/// starts at zero so that a thin film reads as close to contact.
pub fn draw_film_thickness<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    data: &FilmThicknessData,
    style: &Style,
) -> Result<ChartLayout, PlotError> {
    let pen = Pen::new::<DB>(style)?;
    check_size(area, style, 200.0, 140.0)?;
    data.validate()?;
    let mut legend: Vec<LegendItem> = data
        .stations
        .iter()
        .enumerate()
        .map(|(i, s)| {
            LegendItem::new(
                s.label.clone(),
                Glyph::Line {
                    color: palette(i),
                    dashed: false,
                },
            )
        })
        .collect();
    if let Some(m) = &data.h_min {
        legend.push(LegendItem::new(
            m.label.clone(),
            Glyph::open_marker(Shape::Circle),
        ));
    }
    let hd = header(area, &pen, &data.title, &legend, true)?;
    let ys = data
        .stations
        .iter()
        .flat_map(|s| s.h.iter().copied())
        .chain(data.h_min.iter().map(|m| m.value));
    let y_axis = match AxisSpec::auto(
        ys,
        &data.h_label,
        AutoRange {
            include_zero: true,
            ..AutoRange::default()
        },
    ) {
        Ok(a) => a,
        Err(e) => return Err(no_data(&hd, &pen, e.to_string())),
    };
    let tmin = data
        .theta_deg
        .iter()
        .copied()
        .filter(|v| v.is_finite())
        .fold(f64::INFINITY, f64::min);
    let tmax = data
        .theta_deg
        .iter()
        .copied()
        .filter(|v| v.is_finite())
        .fold(f64::NEG_INFINITY, f64::max);
    let (t0, t1) = if tmax > tmin {
        (tmin, tmax)
    } else {
        (tmin - 1.0, tmin + 1.0)
    };
    let x_axis = theta_axis(t0, t1, hd.body.dim_in_pixel().0 as f64 / style.scale);
    let opts = FrameOpts::default();
    let mut fr = frame(&hd.body, &pen, &x_axis, &y_axis, opts)?;
    draw_mesh(&mut fr, &pen, &x_axis, &y_axis, opts)?;
    let layout = fr.layout;
    for (i, st) in data.stations.iter().enumerate() {
        let runs = pixel_runs(
            &layout,
            data.theta_deg.iter().copied().zip(st.h.iter().copied()),
        );
        for run in runs {
            if run.len() == 1 {
                draw_marker(
                    &hd.screen,
                    run[0],
                    Shape::Circle,
                    style.pxi(3.0),
                    palette(i),
                    palette(i),
                    1,
                )?;
            } else {
                draw_polyline(&hd.screen, run, palette(i), style.stroke(2.0), None)?;
            }
        }
    }
    if let Some(m) = &data.h_min {
        if let Some(p) = layout.px(m.theta_deg, m.value) {
            draw_marker(
                &hd.screen,
                p,
                Shape::Circle,
                style.pxi(5.0),
                WHITE_RGB,
                INK,
                style.stroke(1.5),
            )?;
        }
    }
    Ok(layout)
}
