//! Rendering charts to SVG strings (tests, the `study` report). Any target; natively the
//! embedded font measures text.

use super::heatmap::{draw_pressure_map, FieldPaint, PressureMapData};
use super::{ChartLayout, PixelRect, PlotError, Style};
use base64::Engine;
use plotters::coord::Shift;
use plotters::prelude::*;

/// Renders one chart into an SVG document of `width × height` px; returns the document and
/// whatever the draw function returned (its layout).
///
/// ```no_run
/// # use rotorlab::plot::{svg::render_svg, draw_line_chart, LineChartData, Style};
/// # fn f(data: &LineChartData) -> Result<(), rotorlab::plot::PlotError> {
/// let (svg, _layout) = render_svg(800, 500, |area| draw_line_chart(area, data, &Style::default()))?;
/// # Ok(()) }
/// ```
pub fn render_svg<T, F>(width: u32, height: u32, draw: F) -> Result<(String, T), PlotError>
where
    F: FnOnce(&DrawingArea<SVGBackend<'_>, Shift>) -> Result<T, PlotError>,
{
    if width == 0 || height == 0 || width > 20_000 || height > 20_000 {
        return Err(PlotError::InvalidData(format!(
            "SVG size {width}×{height} px"
        )));
    }
    let mut buf = String::new();
    let out = {
        let root = SVGBackend::with_string(&mut buf, (width, height)).into_drawing_area();
        let out = draw(&root)?;
        root.present()?;
        out
    };
    Ok((buf, out))
}

/// Renders a chart `oversample` times larger (style scale × `oversample`) into an SVG whose
/// `width`/`height` are the requested size and whose viewBox is the large one. plotters
/// draws on whole pixels, so a viewer that scales the drawing down places every vertex at
/// 1/`oversample` px: lines come out smooth instead of stair-stepped. Use 4 for reports.
/// The returned layout is in viewBox units (`oversample` × px).
pub fn render_svg_oversampled<T, F>(
    width: u32,
    height: u32,
    oversample: u32,
    style: &Style,
    draw: F,
) -> Result<(String, T), PlotError>
where
    F: FnOnce(&DrawingArea<SVGBackend<'_>, Shift>, &Style) -> Result<T, PlotError>,
{
    if !(1..=8).contains(&oversample) {
        return Err(PlotError::InvalidStyle(format!(
            "oversample must be 1…8, got {oversample}"
        )));
    }
    let big = Style {
        scale: style.scale * oversample as f64,
        ..style.clone()
    };
    let (w, h) = (width * oversample, height * oversample);
    let (svg, out) = render_svg(w, h, |area| draw(area, &big))?;
    Ok((set_display_size(&svg, (w, h), (width, height)), out))
}

/// Rewrites the root element's width/height (the viewBox stays).
fn set_display_size(svg: &str, (w, h): (u32, u32), (dw, dh): (u32, u32)) -> String {
    let from = format!("<svg width=\"{w}\" height=\"{h}\"");
    let to = format!("<svg width=\"{dw}\" height=\"{dh}\"");
    svg.replacen(&from, &to, 1)
}

/// Renders the pressure map with its field embedded as a PNG `<image>` (bilinear, one
/// image pixel per display px), placed right after the background so that the axes and
/// markers are drawn over it. `oversample` as in [`render_svg_oversampled`] (1: plain).
pub fn pressure_map_svg(
    data: &PressureMapData,
    width: u32,
    height: u32,
    style: &Style,
    oversample: u32,
) -> Result<(String, ChartLayout), PlotError> {
    let mut rect: Option<PixelRect> = None;
    let (svg, layout) = render_svg_oversampled(width, height, oversample, style, |area, st| {
        let mut record = |r: PixelRect| {
            rect = Some(r);
            Ok(())
        };
        draw_pressure_map(area, data, st, FieldPaint::External(&mut record))
    })?;
    let Some(r) = rect else {
        return Ok((svg, layout));
    };
    let img = data.rgba(
        r.width().div_ceil(oversample).max(1),
        r.height().div_ceil(oversample).max(1),
    )?;
    let png = img.to_png()?;
    let b64 = base64::engine::general_purpose::STANDARD.encode(png);
    let element = format!(
        "<image x=\"{}\" y=\"{}\" width=\"{}\" height=\"{}\" preserveAspectRatio=\"none\" \
         href=\"data:image/png;base64,{}\"/>\n",
        r.x0,
        r.y0,
        r.width(),
        r.height(),
        b64
    );
    Ok((insert_after_background(&svg, &element), layout))
}

/// Inserts `element` after the first `<rect …/>` (the background fill) or, failing that,
/// after the opening `<svg …>` tag.
fn insert_after_background(svg: &str, element: &str) -> String {
    let pos = svg
        .find("<rect")
        .and_then(|i| svg[i..].find("/>").map(|j| i + j + 2))
        .or_else(|| {
            svg.find("<svg")
                .and_then(|i| svg[i..].find('>').map(|j| i + j + 1))
        });
    match pos {
        Some(p) => {
            let mut out = String::with_capacity(svg.len() + element.len() + 1);
            out.push_str(&svg[..p]);
            out.push('\n');
            out.push_str(element);
            out.push_str(&svg[p..]);
            out
        }
        None => svg.to_string(),
    }
}
