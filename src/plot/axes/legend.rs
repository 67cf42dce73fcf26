//! The chart header: background, title and the legend rows (wrapped to the width), and
//! the "no data" note.

use super::super::{PlotError, Style};
use super::style::{draw_marker, draw_polyline, Pen, Shape, INK, MUTED, WHITE_RGB};
use plotters::prelude::*;
use plotters::style::text_anchor::{HPos, VPos};

/// What a legend entry shows before its label.
#[derive(Debug, Clone, Copy)]
pub(crate) enum Glyph {
    Line {
        color: RGBColor,
        dashed: bool,
    },
    LineMarker {
        color: RGBColor,
        shape: Shape,
    },
    Marker {
        shape: Shape,
        fill: RGBColor,
        edge: RGBColor,
    },
    Swatch(RGBColor),
}

impl Glyph {
    /// A white marker with an ink edge (critical speeds, p_max, h_min).
    pub fn open_marker(shape: Shape) -> Glyph {
        Glyph::Marker {
            shape,
            fill: WHITE_RGB,
            edge: INK,
        }
    }
}

#[derive(Debug, Clone)]
pub(crate) struct LegendItem {
    pub label: String,
    pub glyph: Glyph,
}

impl LegendItem {
    pub fn new(label: impl Into<String>, glyph: Glyph) -> Self {
        LegendItem {
            label: label.into(),
            glyph,
        }
    }
}

pub(crate) struct Header<DB: DrawingBackend> {
    /// Absolute-coordinate view of the whole area.
    pub screen: DrawingArea<DB, plotters::coord::Shift>,
    /// What is left below the title and legend.
    pub body: DrawingArea<DB, plotters::coord::Shift>,
}

/// Fills the background (unless `fill` is false), draws the title and the legend rows and
/// returns the body area below them.
pub(crate) fn header<DB: DrawingBackend>(
    area: &DrawingArea<DB, plotters::coord::Shift>,
    pen: &Pen,
    title: &str,
    legend: &[LegendItem],
    fill: bool,
) -> Result<Header<DB>, PlotError> {
    let screen = area.use_screen_coord();
    if fill {
        area.fill(&WHITE)?;
    }
    let (w, _) = area.dim_in_pixel();
    let (ax, ay) = area.get_base_pixel();
    let s = pen.style;
    let mut y = ay + s.pxi(6.0);
    if !title.is_empty() {
        pen.draw_text(
            &screen,
            title,
            (ax + w as i32 / 2, y),
            1.2,
            INK,
            HPos::Center,
            VPos::Top,
        )?;
        y += pen.font_px(1.2).ceil() as i32 + s.pxi(6.0);
    }
    if !legend.is_empty() {
        let rows = legend_rows(area, pen, legend, w as i32 - s.pxi(16.0))?;
        let row_h = (pen.font_px(1.0) * 1.5).ceil() as i32;
        for row in rows {
            let total: i32 =
                row.iter().map(|(_, w)| *w).sum::<i32>() + s.pxi(14.0) * (row.len() as i32 - 1);
            let mut x = ax + (w as i32 - total) / 2;
            let cy = y + row_h / 2;
            for (item, iw) in row {
                draw_legend_item(&screen, pen, item, (x, cy))?;
                x += iw + s.pxi(14.0);
            }
            y += row_h;
        }
        y += s.pxi(2.0);
    }
    let used = (y - ay).max(0) as u32;
    let (_, body) = area.split_vertically(used);
    Ok(Header { screen, body })
}

fn glyph_width(style: &Style) -> i32 {
    style.pxi(22.0)
}

fn legend_rows<'l, DB: DrawingBackend>(
    area: &DrawingArea<DB, plotters::coord::Shift>,
    pen: &Pen,
    legend: &'l [LegendItem],
    max_w: i32,
) -> Result<Vec<Vec<(&'l LegendItem, i32)>>, PlotError> {
    let s = pen.style;
    let gap = s.pxi(14.0);
    let mut rows: Vec<Vec<(&LegendItem, i32)>> = vec![vec![]];
    let mut cur = 0;
    for item in legend {
        let (tw, _) = pen.measure(area, &item.label, 1.0)?;
        let iw = glyph_width(s) + s.pxi(5.0) + tw as i32;
        let row = rows.last_mut().expect("non-empty");
        if !row.is_empty() && cur + gap + iw > max_w {
            rows.push(vec![(item, iw)]);
            cur = iw;
        } else {
            if !row.is_empty() {
                cur += gap;
            }
            cur += iw;
            row.push((item, iw));
        }
    }
    Ok(rows)
}

fn draw_legend_item<DB: DrawingBackend>(
    screen: &DrawingArea<DB, plotters::coord::Shift>,
    pen: &Pen,
    item: &LegendItem,
    (x, cy): (i32, i32),
) -> Result<(), PlotError> {
    let s = pen.style;
    let gw = glyph_width(s);
    let lw = s.stroke(2.0);
    match item.glyph {
        Glyph::Line { color, dashed } => {
            let dash = dashed.then(|| (s.pxi(5.0), s.pxi(3.0)));
            draw_polyline(screen, vec![(x, cy), (x + gw, cy)], color, lw, dash)?;
        }
        Glyph::LineMarker { color, shape } => {
            draw_polyline(screen, vec![(x, cy), (x + gw, cy)], color, lw, None)?;
            draw_marker(screen, (x + gw / 2, cy), shape, s.pxi(3.5), color, color, 1)?;
        }
        Glyph::Marker { shape, fill, edge } => {
            draw_marker(
                screen,
                (x + gw / 2, cy),
                shape,
                s.pxi(5.0),
                fill,
                edge,
                s.stroke(1.2),
            )?;
        }
        Glyph::Swatch(color) => {
            let h = s.pxi(5.0);
            screen.draw(&Rectangle::new(
                [(x + s.pxi(3.0), cy - h), (x + gw - s.pxi(3.0), cy + h)],
                color.filled(),
            ))?;
        }
    }
    pen.draw_text(
        screen,
        &item.label,
        (x + gw + s.pxi(5.0), cy),
        1.0,
        INK,
        HPos::Left,
        VPos::Center,
    )
}

/// Draws the "no data" note in the middle of the body and returns the error to report.
pub(crate) fn no_data<DB: DrawingBackend>(
    header: &Header<DB>,
    pen: &Pen,
    why: String,
) -> PlotError {
    let (w, h) = header.body.dim_in_pixel();
    let (x0, y0) = header.body.get_base_pixel();
    let _ = pen.draw_text(
        &header.screen,
        "no data",
        (x0 + w as i32 / 2, y0 + h as i32 / 2),
        1.0,
        MUTED,
        HPos::Center,
        VPos::Center,
    );
    PlotError::NoData(why)
}
