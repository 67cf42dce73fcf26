//! The chart frame: a plotters chart whose plotting area and mapping match our
//! [`ChartLayout`], its mesh (axes, ticks, labels, grid), and the minimum-size check.

use super::super::{PlotError, Style};
use super::layout::{AxisMap, ChartLayout, PixelRect};
use super::style::{Pen, GRID, INK};
use super::ticks::{AxisSpec, Coord};
use plotters::prelude::*;

/// Options for one chart frame.
#[derive(Debug, Clone, Copy)]
pub(crate) struct FrameOpts {
    pub grid: bool,
    /// Extra space at the right of the plotting area, CSS px.
    pub right: f64,
    /// Extra space at the top of the plotting area, CSS px.
    pub top: f64,
    /// Draw the x tick labels and description.
    pub x_labels: bool,
}

impl Default for FrameOpts {
    fn default() -> Self {
        FrameOpts {
            grid: true,
            right: 14.0,
            top: 6.0,
            x_labels: true,
        }
    }
}

/// A plotters chart whose plotting area and mapping match the returned [`ChartLayout`].
pub(crate) struct Frame<'a, DB: DrawingBackend> {
    pub chart: ChartContext<'a, DB, Coord>,
    pub layout: ChartLayout,
}

/// Builds a chart in `area` for the two axes (nothing is drawn yet; call [`draw_mesh`]).
pub(crate) fn frame<'a, DB: DrawingBackend>(
    area: &'a DrawingArea<DB, plotters::coord::Shift>,
    pen: &Pen,
    x: &AxisSpec,
    y: &AxisSpec,
    opts: FrameOpts,
) -> Result<Frame<'a, DB>, PlotError> {
    let s = pen.style;
    let tick = s.pxi(4.0);
    let font_h = pen.font_px(1.0).ceil() as i32;
    let mut max_lw = 0;
    for l in &y.labels {
        max_lw = max_lw.max(pen.measure(area, l, 1.0)?.0 as i32);
    }
    let y_desc_h = if y.desc.is_empty() {
        0
    } else {
        font_h + s.pxi(6.0)
    };
    let y_area = 2 * tick + max_lw + s.pxi(4.0) + y_desc_h;
    let x_area = if opts.x_labels {
        2 * tick
            + font_h
            + s.pxi(4.0)
            + if x.desc.is_empty() {
                0
            } else {
                font_h + s.pxi(6.0)
            }
    } else {
        tick
    };
    let (w, h) = area.dim_in_pixel();
    let right = s.pxi(opts.right);
    let top = s.pxi(opts.top);
    if (w as i32) < y_area + right + s.pxi(20.0) || (h as i32) < x_area + top + s.pxi(20.0) {
        return Err(PlotError::AreaTooSmall {
            width: w,
            height: h,
            min_width: (y_area + right + s.pxi(20.0)) as u32,
            min_height: (x_area + top + s.pxi(20.0)) as u32,
        });
    }
    let chart = ChartBuilder::on(area)
        .margin_top(top as u32)
        .margin_right(right as u32)
        .x_label_area_size(x_area as u32)
        .y_label_area_size(y_area as u32)
        .build_cartesian_2d(x.coord(), y.coord())?;
    let (xr, yr) = chart.plotting_area().get_pixel_range();
    let plot = PixelRect {
        x0: xr.start,
        y0: yr.start,
        x1: xr.end,
        y1: yr.end,
    };
    let layout = ChartLayout {
        plot,
        x: AxisMap {
            lo: x.lo,
            hi: x.hi,
            log: x.log,
            p0: plot.x0,
            p1: plot.x1 - 1,
        },
        y: AxisMap {
            lo: y.lo,
            hi: y.hi,
            log: y.log,
            p0: plot.y1 - 1,
            p1: plot.y0,
        },
    };
    Ok(Frame { chart, layout })
}

/// Draws axes, ticks, tick labels, descriptions and (optionally) grid lines.
pub(crate) fn draw_mesh<DB: DrawingBackend>(
    fr: &mut Frame<'_, DB>,
    pen: &Pen,
    x: &AxisSpec,
    y: &AxisSpec,
    opts: FrameOpts,
) -> Result<(), PlotError> {
    let s = pen.style;
    let fx = |v: &f64| x.label_of(*v);
    let fy = |v: &f64| y.label_of(*v);
    let axis_style = ShapeStyle {
        color: INK.to_rgba(),
        filled: false,
        stroke_width: s.stroke(1.0),
    };
    let grid_style = ShapeStyle {
        color: if opts.grid {
            GRID.to_rgba()
        } else {
            TRANSPARENT
        },
        filled: false,
        stroke_width: s.stroke(1.0),
    };
    let label_style = pen.text(1.0, INK);
    let no_label = |_: &f64| String::new();
    let mut mesh = fr.chart.configure_mesh();
    mesh.x_labels(x.ticks.len().max(1))
        .y_labels(y.ticks.len().max(1))
        .y_label_formatter(&fy)
        .y_desc(y.desc.clone())
        .label_style(label_style.clone())
        .axis_desc_style(label_style)
        .bold_line_style(grid_style)
        .light_line_style(TRANSPARENT)
        .axis_style(axis_style)
        .set_all_tick_mark_size(s.pxi(4.0));
    if opts.x_labels {
        mesh.x_label_formatter(&fx).x_desc(x.desc.clone());
    } else {
        mesh.x_label_formatter(&no_label);
    }
    if !opts.grid {
        mesh.disable_mesh();
    }
    mesh.draw()?;
    // Close the box: top and right edges.
    let p = fr.layout.plot;
    let screen = fr.chart.plotting_area().use_screen_coord();
    screen.draw(&PathElement::new(
        vec![(p.x0, p.y0), (p.x1 - 1, p.y0), (p.x1 - 1, p.y1 - 1)],
        ShapeStyle {
            color: INK.mix(0.35),
            filled: false,
            stroke_width: s.stroke(1.0),
        },
    ))?;
    Ok(())
}

/// Minimum sizes every chart needs, in CSS px.
pub(crate) fn check_size<DB: DrawingBackend>(
    area: &DrawingArea<DB, plotters::coord::Shift>,
    style: &Style,
    min_w_css: f64,
    min_h_css: f64,
) -> Result<(), PlotError> {
    let (w, h) = area.dim_in_pixel();
    let (mw, mh) = (
        style.px(min_w_css).ceil() as u32,
        style.px(min_h_css).ceil() as u32,
    );
    if w < mw || h < mh {
        return Err(PlotError::AreaTooSmall {
            width: w,
            height: h,
            min_width: mw,
            min_height: mh,
        });
    }
    Ok(())
}
