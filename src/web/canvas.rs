//! The page's charts on HTML canvases (main thread only: plotters measures text through the
//! DOM). [`Charts`] wraps a [`Board`] (the chart data) and remembers, per canvas, what was
//! drawn and where, for hover readouts and the CSV download.

use std::collections::HashMap;

use plotters::prelude::*;
use plotters_canvas::CanvasBackend;
use wasm_bindgen::prelude::*;
use wasm_bindgen::JsCast;
use web_sys::{CanvasRenderingContext2d, HtmlCanvasElement};

use super::charts::{Board, ChartData};
use super::live::LiveState;
use crate::plot::{
    draw_campbell, draw_film_thickness, draw_line_chart, draw_mode_shapes, draw_participation,
    draw_pressure_map, draw_rotor_sketch, CampbellData, ChartLayout, FieldPaint, HoverHit,
    ModeShapeData, ModeShapeLayout, ParticipationData, ParticipationLayout, PlotError,
    RotorSketchLayout, Style,
};

/// Where a drawn chart's panels are (device px).
#[derive(Debug, Clone)]
enum Layout {
    Chart(ChartLayout),
    Rotor(RotorSketchLayout),
    Modes(ModeShapeLayout),
    Participation(ParticipationLayout),
}

/// One drawn chart: its data, layout and the device-pixel ratio it was drawn at.
#[derive(Debug, Clone)]
struct Drawn {
    data: ChartData,
    layout: Layout,
    scale: f64,
}

/// How close (CSS px) the pointer must be to a datum for a readout.
const HOVER_CSS_PX: f64 = 14.0;

fn js_err(v: JsValue) -> PlotError {
    PlotError::Backend(format!("{v:?}"))
}

/// plotters' canvas backend with text measured by the canvas itself (`measureText`).
///
/// plotters measures text in wasm by appending a styled `<span>` to the document and reading
/// its size: that forces a page layout per label (tens of ms per redraw) and sets an inline
/// `style` attribute, which the page's Content-Security-Policy (`style-src 'self'`) blocks —
/// the spans were then measured in the body font. `measureText` on the chart's own 2D
/// context needs neither.
struct Canvas2d {
    inner: CanvasBackend,
    ctx: CanvasRenderingContext2d,
}

type CanvasErr = <CanvasBackend as DrawingBackend>::ErrorType;
type DrawResult<T> = Result<T, plotters_backend::DrawingErrorKind<CanvasErr>>;

impl DrawingBackend for Canvas2d {
    type ErrorType = CanvasErr;

    fn get_size(&self) -> (u32, u32) {
        self.inner.get_size()
    }

    fn ensure_prepared(&mut self) -> DrawResult<()> {
        self.inner.ensure_prepared()
    }

    fn present(&mut self) -> DrawResult<()> {
        self.inner.present()
    }

    fn draw_pixel(
        &mut self,
        point: plotters_backend::BackendCoord,
        color: plotters_backend::BackendColor,
    ) -> DrawResult<()> {
        self.inner.draw_pixel(point, color)
    }

    fn draw_line<S: plotters_backend::BackendStyle>(
        &mut self,
        from: plotters_backend::BackendCoord,
        to: plotters_backend::BackendCoord,
        style: &S,
    ) -> DrawResult<()> {
        self.inner.draw_line(from, to, style)
    }

    fn draw_rect<S: plotters_backend::BackendStyle>(
        &mut self,
        upper_left: plotters_backend::BackendCoord,
        bottom_right: plotters_backend::BackendCoord,
        style: &S,
        fill: bool,
    ) -> DrawResult<()> {
        self.inner.draw_rect(upper_left, bottom_right, style, fill)
    }

    fn draw_path<
        S: plotters_backend::BackendStyle,
        I: IntoIterator<Item = plotters_backend::BackendCoord>,
    >(
        &mut self,
        path: I,
        style: &S,
    ) -> DrawResult<()> {
        self.inner.draw_path(path, style)
    }

    fn draw_circle<S: plotters_backend::BackendStyle>(
        &mut self,
        center: plotters_backend::BackendCoord,
        radius: u32,
        style: &S,
        fill: bool,
    ) -> DrawResult<()> {
        self.inner.draw_circle(center, radius, style, fill)
    }

    fn fill_polygon<
        S: plotters_backend::BackendStyle,
        I: IntoIterator<Item = plotters_backend::BackendCoord>,
    >(
        &mut self,
        vert: I,
        style: &S,
    ) -> DrawResult<()> {
        self.inner.fill_polygon(vert, style)
    }

    fn draw_text<TStyle: plotters_backend::BackendTextStyle>(
        &mut self,
        text: &str,
        style: &TStyle,
        pos: plotters_backend::BackendCoord,
    ) -> DrawResult<()> {
        self.inner.draw_text(text, style, pos)
    }

    fn estimate_text_size<TStyle: plotters_backend::BackendTextStyle>(
        &self,
        text: &str,
        style: &TStyle,
    ) -> DrawResult<(u32, u32)> {
        let size = style.size();
        self.ctx.set_font(&format!(
            "{} {}px {}",
            style.style().as_str(),
            size,
            style.family().as_str()
        ));
        let width = self
            .ctx
            .measure_text(text)
            .map(|m| m.width())
            .unwrap_or(0.6 * size * text.chars().count() as f64);
        // The span plotters measured had the "normal" line height, about 1.2 em.
        Ok((width.ceil() as u32, (1.2 * size).ceil() as u32))
    }

    fn blit_bitmap(
        &mut self,
        pos: plotters_backend::BackendCoord,
        size: (u32, u32),
        src: &[u8],
    ) -> DrawResult<()> {
        self.inner.blit_bitmap(pos, size, src)
    }
}

/// Draws `data` on `canvas` (its backing store already sized in device px) at `style`.
fn draw_on(
    canvas: &HtmlCanvasElement,
    data: &ChartData,
    style: &Style,
) -> Result<Layout, PlotError> {
    let inner = CanvasBackend::with_canvas_object(canvas.clone())
        .ok_or_else(|| PlotError::Backend("no 2d context on the canvas".into()))?;
    let ctx: CanvasRenderingContext2d = canvas
        .get_context("2d")
        .map_err(js_err)?
        .ok_or_else(|| PlotError::Backend("no 2d context".into()))?
        .dyn_into()
        .map_err(|_| PlotError::Backend("not a 2d context".into()))?;
    let root = Canvas2d {
        inner,
        ctx: ctx.clone(),
    }
    .into_drawing_area();
    let layout = match data {
        ChartData::Pressure(d) => {
            let mut paint = |rect: crate::plot::PixelRect| -> Result<(), PlotError> {
                let img = d.rgba(rect.width(), rect.height())?;
                let id = web_sys::ImageData::new_with_u8_clamped_array_and_sh(
                    wasm_bindgen::Clamped(&img.data),
                    img.width,
                    img.height,
                )
                .map_err(js_err)?;
                ctx.put_image_data(&id, rect.x0 as f64, rect.y0 as f64)
                    .map_err(js_err)?;
                Ok(())
            };
            Layout::Chart(draw_pressure_map(
                &root,
                d,
                style,
                FieldPaint::External(&mut paint),
            )?)
        }
        ChartData::Film(d) => Layout::Chart(draw_film_thickness(&root, d, style)?),
        ChartData::Rotor(d) => Layout::Rotor(draw_rotor_sketch(&root, d, style)?),
        ChartData::Line(d) => Layout::Chart(draw_line_chart(&root, d, style)?),
        ChartData::Campbell(d) => Layout::Chart(draw_campbell(&root, d, style)?),
        ChartData::Modes(d) => Layout::Modes(draw_mode_shapes(&root, d, style)?),
        ChartData::Participation(d) => Layout::Participation(draw_participation(&root, d, style)?),
    };
    root.present()?;
    Ok(layout)
}

fn hover_of(d: &Drawn, px: f64, py: f64) -> Option<HoverHit> {
    match (&d.data, &d.layout) {
        (ChartData::Pressure(x), Layout::Chart(l)) => x.hover(l, px, py),
        (ChartData::Film(x), Layout::Chart(l)) => x.hover(l, px, py),
        (ChartData::Line(x), Layout::Chart(l)) => x.hover(l, px, py),
        (ChartData::Campbell(x), Layout::Chart(l)) => x.hover(l, px, py),
        (ChartData::Rotor(x), Layout::Rotor(l)) => x.hover(l, px, py),
        (ChartData::Modes(x), Layout::Modes(l)) => x.hover(l, px, py),
        (ChartData::Participation(x), Layout::Participation(l)) => x.hover(l, px, py),
        _ => None,
    }
}

/// What `loadDatabase` hands the page: the part of the [`crate::view::DatabaseSummary`] it
/// shows. (The whole summary also carries the bootstrap seed, a u64 beyond JavaScript's safe
/// integers, which serde-wasm-bindgen rightly refuses.)
#[derive(serde::Serialize)]
struct LoadedDatabase {
    /// Loads × speeds.
    grid: (usize, usize),
    /// Converged states.
    converged: usize,
    /// All states.
    states: usize,
    /// λ_RMS with its bootstrap CI, if defined.
    lambda: Option<LambdaCi>,
}

/// λ_RMS and its CI, for the page's status line.
#[derive(serde::Serialize)]
struct LambdaCi {
    lambda: f64,
    ci_low: f64,
    ci_high: f64,
}

impl From<&crate::view::DatabaseSummary> for LoadedDatabase {
    fn from(s: &crate::view::DatabaseSummary) -> Self {
        LoadedDatabase {
            grid: s.grid,
            converged: s.converged,
            states: s.states,
            lambda: s.lambda.as_ref().map(|l| LambdaCi {
                lambda: l.lambda,
                ci_low: l.ci_low,
                ci_high: l.ci_high,
            }),
        }
    }
}

/// The page's charts (main thread).
#[wasm_bindgen]
pub struct Charts {
    board: Board,
    drawn: HashMap<String, Drawn>,
}

impl Default for Charts {
    fn default() -> Self {
        Self::new()
    }
}

impl Charts {
    /// The chart data (for tests and the native side).
    pub fn board(&self) -> &Board {
        &self.board
    }

    /// Mutable chart data.
    pub fn board_mut(&mut self) -> &mut Board {
        &mut self.board
    }
}

#[wasm_bindgen]
impl Charts {
    /// An empty chart board for the default rig.
    #[wasm_bindgen(constructor)]
    pub fn new() -> Charts {
        Charts {
            board: Board::new(),
            drawn: HashMap::new(),
        }
    }

    /// Decodes the database file; returns its summary (`{grid, converged, states, lambda:
    /// {lambda, ci_low, ci_high} | null}`) or throws (missing/corrupt file: the page shows a
    /// banner and keeps drawing the live charts).
    #[wasm_bindgen(js_name = loadDatabase)]
    pub fn load_database(&mut self, bytes: &[u8]) -> Result<JsValue, JsError> {
        let s = self.board.load_database(bytes)?;
        Ok(serde_wasm_bindgen::to_value(&LoadedDatabase::from(&s))?)
    }

    /// Whether a database is loaded.
    #[wasm_bindgen(js_name = hasDatabase)]
    pub fn has_database(&self) -> bool {
        self.board.has_database()
    }

    /// Sets the live state returned by the worker's `LiveSession.solve`.
    #[wasm_bindgen(js_name = setLive)]
    pub fn set_live(&mut self, state: JsValue) -> Result<(), JsError> {
        let s: LiveState = serde_wasm_bindgen::from_value(state)?;
        self.board.set_live(s);
        Ok(())
    }

    /// λ for the M_r chart and the bearing shown in detail (by name, e.g. "J4").
    #[wasm_bindgen(js_name = setOptions)]
    pub fn set_options(&mut self, lambda: f64, bearing: &str) -> Result<(), JsError> {
        if !(lambda.is_finite() && lambda > 0.0) {
            return Err(JsError::new(&format!("λ = {lambda} must be positive")));
        }
        let b = self
            .board
            .bearing_names()
            .iter()
            .position(|n| n == bearing)
            .ok_or_else(|| JsError::new(&format!("unknown bearing {bearing}")))?;
        self.board.lambda = lambda;
        self.board.bearing = b;
        Ok(())
    }

    /// Sets the dynamics result of `DynamicsSession.campbell` (`{campbell, modes,
    /// participation, …}`) for charts 5–7.
    #[wasm_bindgen(js_name = setDynamics)]
    pub fn set_dynamics(&mut self, result: JsValue) -> Result<(), JsError> {
        #[derive(serde::Deserialize)]
        struct Dyn {
            campbell: CampbellData,
            modes: ModeShapeData,
            participation: ParticipationData,
        }
        let d: Dyn = serde_wasm_bindgen::from_value(result)?;
        self.board.dynamics = Some((d.campbell, d.modes, d.participation));
        Ok(())
    }

    /// Draws chart `id` on `canvas`, sizing its backing store to its CSS size × `dpr`.
    /// Returns false when there is nothing to draw yet (no live state); throws on a
    /// drawing error.
    pub fn draw(&mut self, id: &str, canvas: HtmlCanvasElement, dpr: f64) -> Result<bool, JsError> {
        let Some(data) = self.board.chart(id) else {
            return Ok(false);
        };
        let scale = if dpr.is_finite() && dpr > 0.0 {
            dpr.min(4.0)
        } else {
            1.0
        };
        let (w, h) = (canvas.client_width().max(1), canvas.client_height().max(1));
        let (pw, ph) = (
            (f64::from(w) * scale).round() as u32,
            (f64::from(h) * scale).round() as u32,
        );
        if canvas.width() != pw || canvas.height() != ph {
            canvas.set_width(pw);
            canvas.set_height(ph);
        }
        let style = Style::with_scale(scale);
        let layout = match draw_on(&canvas, &data, &style) {
            Ok(layout) => layout,
            // The chart has been cleared and says "no data": drawn, but nothing to hover.
            Err(PlotError::NoData(_)) => {
                self.drawn.remove(id);
                return Ok(true);
            }
            Err(e) => return Err(e.into()),
        };
        self.drawn.insert(
            id.to_string(),
            Drawn {
                data,
                layout,
                scale,
            },
        );
        Ok(true)
    }

    /// The readout under the pointer at CSS offset (`x`, `y`) of chart `id`, if a datum is
    /// close enough (the heat map always answers inside its plotting area).
    pub fn hover(&self, id: &str, x: f64, y: f64) -> Option<String> {
        let d = self.drawn.get(id)?;
        let hit = hover_of(d, x * d.scale, y * d.scale)?;
        (hit.distance_px <= HOVER_CSS_PX * d.scale).then_some(hit.text)
    }

    /// The CSV of the data last drawn on chart `id` (empty if not drawn).
    pub fn csv(&self, id: &str) -> String {
        self.drawn
            .get(id)
            .map_or(String::new(), |d| d.data.to_csv())
    }

    /// Readouts of the live state for the selected bearing and the whole rig:
    /// `{load_n, speed_rpm, iterations, residual_rel, warm, bearing: {...}}` or null.
    pub fn readouts(&self) -> Result<JsValue, JsError> {
        Ok(serde_wasm_bindgen::to_value(&self.board.readouts())?)
    }
}
