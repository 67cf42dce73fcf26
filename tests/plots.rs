#![cfg(not(target_arch = "wasm32"))]
//! Native tests of the plot layer: every chart renders to SVG for realistic data with the
//! expected titles, axis labels, legend entries and element counts; degenerate data gives
//! a typed error or a sensible chart, never a panic; the heat-map raster has the right size
//! and colour-map endpoints; hover mapping round-trips data → pixel → data.

mod plot_samples;

use base64::Engine;
use plot_samples as samples;
use rotorlab::plot::svg::{pressure_map_svg, render_svg, render_svg_oversampled};
use rotorlab::plot::*;

// ---------------------------------------------------------------------------------------
// A tiny SVG reader: the elements of a tag and their attributes, and the text contents.

struct Elem {
    attrs: Vec<(String, String)>,
}

impl Elem {
    fn get(&self, k: &str) -> Option<&str> {
        self.attrs
            .iter()
            .find(|(a, _)| a == k)
            .map(|(_, v)| v.as_str())
    }
    fn num(&self, k: &str) -> f64 {
        self.get(k).and_then(|v| v.parse().ok()).unwrap_or(f64::NAN)
    }
}

fn elems(svg: &str, tag: &str) -> Vec<Elem> {
    let open = format!("<{tag} ");
    let mut out = vec![];
    let mut rest = svg;
    while let Some(i) = rest.find(&open) {
        let after = &rest[i + open.len()..];
        let end = after.find('>').expect("unterminated tag");
        let body = &after[..end];
        let mut attrs = vec![];
        let mut s = body;
        while let Some(eq) = s.find("=\"") {
            let key = s[..eq].trim().trim_end_matches('/').to_string();
            let v0 = eq + 2;
            let v1 = s[v0..].find('"').expect("unterminated attribute") + v0;
            attrs.push((key, s[v0..v1].to_string()));
            s = &s[v1 + 1..];
        }
        out.push(Elem { attrs });
        rest = &after[end..];
    }
    out
}

fn texts(svg: &str) -> Vec<String> {
    let mut out = vec![];
    let mut rest = svg;
    while let Some(i) = rest.find("<text ") {
        let after = &rest[i..];
        let gt = after.find('>').unwrap();
        let close = after.find("</text>").unwrap();
        out.push(
            after[gt + 1..close]
                .replace("&lt;", "<")
                .replace("&gt;", ">")
                .replace("&amp;", "&")
                .trim()
                .to_string(),
        );
        rest = &after[close..];
    }
    out
}

fn count_text(svg: &str, s: &str) -> usize {
    texts(svg).iter().filter(|t| t.as_str() == s).count()
}

fn hex(c: (u8, u8, u8)) -> String {
    format!("#{:02X}{:02X}{:02X}", c.0, c.1, c.2)
}

/// Okabe–Ito palette as the charts use it.
const BLUE: (u8, u8, u8) = (0, 114, 178);
const VERMILLION: (u8, u8, u8) = (213, 94, 0);
const GREEN: (u8, u8, u8) = (0, 158, 115);
const PURPLE: (u8, u8, u8) = (204, 121, 167);

fn stroked(svg: &str, tag: &str, color: (u8, u8, u8)) -> usize {
    elems(svg, tag)
        .iter()
        .filter(|e| e.get("stroke") == Some(hex(color).as_str()))
        .count()
}

fn filled(svg: &str, tag: &str, color: (u8, u8, u8)) -> usize {
    elems(svg, tag)
        .iter()
        .filter(|e| e.get("fill") == Some(hex(color).as_str()))
        .count()
}

fn style() -> Style {
    Style::default()
}

// ---------------------------------------------------------------------------------------
// 3. Line chart

#[test]
fn line_chart_has_titles_labels_legend_and_one_line_per_series() {
    let data = samples::mr_chart(31);
    let (svg, layout) = render_svg(640, 400, |a| draw_line_chart(a, &data, &style())).unwrap();
    let t = texts(&svg);
    for s in [
        "M_r versus end load at 3000 rpm",
        "end load F (N)",
        "M_r (–)",
        "J1",
        "J2",
        "J3",
        "J4",
        "live point (F = 12.5 N)",
    ] {
        assert!(t.iter().any(|x| x == s), "missing text {s:?}");
    }
    // One data polyline + one legend sample per series.
    for c in [BLUE, VERMILLION, GREEN, PURPLE] {
        assert_eq!(stroked(&svg, "polyline", c), 2, "series colour {}", hex(c));
    }
    // The live point: a diamond (filled polygon in J4's colour) in the plot and the legend.
    assert_eq!(filled(&svg, "polygon", PURPLE), 2);
    // y from zero: the lowest tick is 0.
    assert_eq!(layout.y.lo, 0.0);
    assert!(layout.plot.width() > 400 && layout.plot.height() > 200);
}

#[test]
fn gaps_single_points_and_log_axis() {
    let mut data = samples::mr_chart(21);
    data.series[0].points[10].1 = f64::NAN; // splits J1 into two runs
    data.series[1].points.truncate(1); // J2: a single point → a marker
    let (svg, _) = render_svg(640, 400, |a| draw_line_chart(a, &data, &style())).unwrap();
    assert_eq!(stroked(&svg, "polyline", BLUE), 3, "two runs + legend");
    assert_eq!(stroked(&svg, "polyline", VERMILLION), 1, "legend only");
    assert!(
        filled(&svg, "circle", VERMILLION) >= 1,
        "single point drawn as a marker"
    );

    let data = samples::trk_chart();
    let (svg, layout) = render_svg(640, 400, |a| draw_line_chart(a, &data, &style())).unwrap();
    assert!(layout.y.log);
    let t = texts(&svg);
    assert!(layout.y.lo <= 2.66e6 && layout.y.hi >= 1.25e8 && layout.y.hi < 2.0e8);
    for tick in ["5e6", "1e7", "1e8"] {
        assert!(t.iter().any(|x| x == tick), "log tick {tick} in {t:?}");
    }
    // 31 points per series drawn as markers (one filled circle each) + the legend marker.
    assert_eq!(filled(&svg, "circle", PURPLE), 32);
}

#[test]
fn line_chart_hover_round_trips() {
    let data = samples::mr_chart(31);
    let (_, layout) = render_svg(640, 400, |a| draw_line_chart(a, &data, &style())).unwrap();
    for (s, i) in [(0usize, 0usize), (2, 10), (3, 30)] {
        let (x, y) = data.series[s].points[i];
        let (px, py) = layout.to_pixel(x, y).unwrap();
        let (bx, by) = layout.to_data(px, py).unwrap();
        assert!((bx - x).abs() < 1e-9 && (by - y).abs() < 1e-9);
        let hit = data.hover(&layout, px + 0.4, py - 0.4).unwrap();
        // Neighbouring series can be closer than a point spacing only where curves cross;
        // these points are on separated curves.
        assert_eq!((hit.series, hit.index), (s, i), "{}", hit.text);
        assert!(hit.distance_px < 1.0);
        assert!(hit.text.starts_with(&data.series[s].label));
    }
    // Outside the plotting area: nothing.
    assert!(data.hover(&layout, 1.0, 1.0).is_none());
    assert!(layout.to_data(1.0, 1.0).is_none());
}

#[test]
fn drawn_positions_match_the_layout() {
    // Critical-speed markers are circles: their centres in the SVG must map back to the
    // critical speed within one pixel's worth of data.
    let data = samples::campbell(57);
    let (svg, layout) = render_svg(720, 440, |a| draw_campbell(a, &data, &style())).unwrap();
    let white: Vec<Elem> = elems(&svg, "circle")
        .into_iter()
        .filter(|e| e.get("fill") == Some("#FFFFFF"))
        .collect();
    for c in &data.criticals {
        let (px, py) = layout.to_pixel(c.speed_rpm, c.freq_hz).unwrap();
        let found = white
            .iter()
            .find(|e| (e.num("cx") - px).abs() <= 1.0 && (e.num("cy") - py).abs() <= 1.0)
            .unwrap_or_else(|| panic!("no marker at {px},{py} for {}", c.label));
        let (x, y) = layout.to_data(found.num("cx"), found.num("cy")).unwrap();
        let tol_x = layout.x.units_per_pixel(c.speed_rpm).unwrap();
        let tol_y = layout.y.units_per_pixel(c.freq_hz).unwrap();
        assert!(
            (x - c.speed_rpm).abs() <= 1.0 * tol_x,
            "{x} vs {}",
            c.speed_rpm
        );
        assert!((y - c.freq_hz).abs() <= 1.0 * tol_y, "{y} vs {}", c.freq_hz);
    }
}

// ---------------------------------------------------------------------------------------
// 4. Campbell

#[test]
fn campbell_has_fw_bw_legend_1x_criticals_and_unstable_points() {
    let data = samples::campbell(57);
    assert_eq!(data.criticals.len(), 4, "every sample branch crosses 1X");
    let (svg, _) = render_svg(720, 440, |a| draw_campbell(a, &data, &style())).unwrap();
    let t = texts(&svg);
    for s in [
        "Campbell diagram, F = 25 N",
        "spin speed Ω (rpm)",
        "whirl frequency (Hz)",
        "forward whirl (FW)",
        "backward whirl (BW)",
        "1X excitation",
        "critical speed",
        "unstable (ζ < 0)",
        "FW",
        "BW",
        "H1",
        "H2",
    ] {
        assert!(t.iter().any(|x| x == s), "missing {s:?}");
    }
    for c in &data.criticals {
        let label = format!("{} {:.0} rpm", c.label, c.speed_rpm);
        assert_eq!(count_text(&svg, &label), 1, "critical label {label}");
    }
    // Two FW and two BW branches, one polyline each, plus one legend sample per class.
    assert_eq!(stroked(&svg, "polyline", BLUE), 3);
    assert_eq!(stroked(&svg, "polyline", VERMILLION), 3);
    // Critical markers: one white filled circle each + the legend one.
    let white = filled(&svg, "circle", (255, 255, 255));
    assert_eq!(white, data.criticals.len() + 1);
    // Unstable points: each cross is two strokes.
    let n_unstable: usize = data
        .branches
        .iter()
        .map(|b| b.unstable.iter().filter(|&&u| u).count())
        .sum();
    assert!(n_unstable > 0);
    assert_eq!(stroked(&svg, "polyline", (180, 0, 0)), 2 * (n_unstable + 1));
}

#[test]
fn campbell_hover_finds_criticals_and_branches() {
    let data = samples::campbell(57);
    let (_, layout) = render_svg(720, 440, |a| draw_campbell(a, &data, &style())).unwrap();
    let c = &data.criticals[2];
    let (px, py) = layout.to_pixel(c.speed_rpm, c.freq_hz).unwrap();
    let hit = data.hover(&layout, px, py).unwrap();
    assert!(hit.text.contains("rpm"));
    // Either the critical itself or a branch point under it: both lie within a pixel.
    assert!(hit.distance_px < 8.0, "{hit:?}");
    let b = &data.branches[3];
    let (px, py) = layout.to_pixel(b.speed_rpm[5], b.freq_hz[5]).unwrap();
    let hit = data.hover(&layout, px, py).unwrap();
    assert_eq!((hit.series, hit.index), (3, 5));
}

// ---------------------------------------------------------------------------------------
// 1. Pressure map and film thickness

#[test]
fn pressure_map_svg_embeds_the_raster_under_axes_and_markers() {
    let (p, _) = samples::field(73, 21, 0.7, 0.5);
    let (svg, layout) = pressure_map_svg(&p, 640, 340, &style(), 1).unwrap();
    let t = texts(&svg);
    let h_label = p.h_min.as_ref().unwrap().label.clone();
    for s in [
        p.title.as_str(),
        "θ (deg)",
        "z*",
        "p (MPa)",
        h_label.as_str(),
    ] {
        assert!(t.iter().any(|x| x.starts_with(s)), "missing {s:?} in {t:?}");
    }
    assert!(t.iter().any(|x| x.starts_with("p_max = ")), "p_max legend");
    for tick in ["0", "90", "180", "270", "360"] {
        assert!(t.iter().any(|x| x == tick));
    }
    let imgs = elems(&svg, "image");
    assert_eq!(imgs.len(), 1);
    let img = &imgs[0];
    assert_eq!(img.num("x") as i32, layout.plot.x0);
    assert_eq!(img.num("y") as i32, layout.plot.y0);
    assert_eq!(img.num("width") as u32, layout.plot.width());
    assert_eq!(img.num("height") as u32, layout.plot.height());
    // Painted before every text and marker: right after the background rectangle.
    let at_img = svg.find("<image").unwrap();
    assert!(at_img < svg.find("<text").unwrap());
    assert!(at_img < svg.find("<polygon").unwrap());
    // The PNG decodes to the plot size.
    let href = img.get("href").unwrap();
    let b64 = href.strip_prefix("data:image/png;base64,").unwrap();
    let png_bytes = base64::engine::general_purpose::STANDARD
        .decode(b64)
        .unwrap();
    let dec = png::Decoder::new(std::io::Cursor::new(png_bytes));
    let reader = dec.read_info().unwrap();
    let info = reader.info();
    assert_eq!(
        (info.width, info.height),
        (layout.plot.width(), layout.plot.height())
    );
    // Colour bar: between 8 and 128 viridis strips; the p_max triangle and h_min circle
    // are drawn in the plot and in the legend.
    let strips = elems(&svg, "rect").len();
    assert!(strips >= 9, "{strips} rects");
    assert_eq!(filled(&svg, "polygon", (255, 255, 255)), 2);
    assert_eq!(filled(&svg, "circle", (255, 255, 255)), 2);
}

#[test]
fn pressure_raster_size_endpoints_and_hover() {
    // A ramp in θ: value = θ. Leftmost column is the colour-map start, rightmost the end.
    let theta: Vec<f64> = (0..=36).map(|i| 10.0 * i as f64).collect();
    let z = vec![-0.5, 0.0, 0.5];
    let values: Vec<f64> = z.iter().flat_map(|_| theta.iter().copied()).collect();
    let data = PressureMapData {
        title: "ramp".into(),
        theta_deg: theta,
        z,
        z_symbol: "z*".into(),
        z_unit: String::new(),
        values,
        value_symbol: "p".into(),
        value_unit: "MPa".into(),
        p_max: None,
        h_min: None,
    };
    let img = data.rgba(600, 300).unwrap();
    assert_eq!(
        (img.width, img.height, img.data.len()),
        (600, 300, 600 * 300 * 4)
    );
    assert_eq!(img.pixel(0, 150).unwrap(), [0x44, 0x01, 0x54, 255]);
    assert_eq!(img.pixel(599, 0).unwrap(), [0xfd, 0xe7, 0x25, 255]);
    assert_eq!(viridis(0.0), [0x44, 0x01, 0x54]);
    assert_eq!(viridis(1.0), [0xfd, 0xe7, 0x25]);
    // Hover reads the interpolated value: θ itself.
    let (_, layout) = pressure_map_svg(&data, 640, 340, &style(), 1).unwrap();
    let (px, py) = layout.to_pixel(123.0, 0.1).unwrap();
    let hit = data.hover(&layout, px, py).unwrap();
    assert!((hit.x - 123.0).abs() < 1e-6);
    assert!(
        (data.value_at(hit.x, hit.y).unwrap() - 123.0).abs() < 1e-6,
        "{}",
        hit.text
    );
    assert!(hit.text.contains("p = 123"), "{}", hit.text);
    assert_eq!(hit.index, 12, "nearest θ node is 120°");
}

#[test]
fn pressure_cells_mode_draws_one_rect_per_node() {
    let (p, _) = samples::field(13, 5, 0.6, 0.0);
    let (svg_cells, _) = render_svg(500, 300, |a| {
        draw_pressure_map(a, &p, &style(), FieldPaint::Cells)
    })
    .unwrap();
    let (svg_ext, _) = render_svg(500, 300, |a| {
        draw_pressure_map(a, &p, &style(), FieldPaint::External(&mut |_| Ok(())))
    })
    .unwrap();
    let diff = elems(&svg_cells, "rect").len() - elems(&svg_ext, "rect").len();
    assert_eq!(diff, 13 * 5);
}

#[test]
fn film_thickness_chart() {
    let (_, f) = samples::field(73, 21, 0.7, 0.5);
    let (svg, layout) = render_svg(640, 300, |a| draw_film_thickness(a, &f, &style())).unwrap();
    for s in [
        "J4 film thickness",
        "H = h/C (–)",
        "θ (deg)",
        "z* = -0.5",
        "z* = +0.0",
        "z* = +0.5",
    ] {
        assert_eq!(count_text(&svg, s), 1, "{s}");
    }
    for c in [BLUE, VERMILLION, GREEN] {
        assert_eq!(stroked(&svg, "polyline", c), 2);
    }
    assert_eq!(layout.y.lo, 0.0, "H axis starts at zero");
    let m = f.h_min.as_ref().unwrap();
    let (px, py) = layout.to_pixel(m.theta_deg, m.value).unwrap();
    let hit = f.hover(&layout, px, py).unwrap();
    assert!((hit.y - m.value).abs() < 0.02, "{}", hit.text);
}

// ---------------------------------------------------------------------------------------
// 2. Rotor sketch

#[test]
fn rotor_sketch_draws_disks_bearings_and_journal_panels() {
    let data = samples::rotor(61);
    let (svg, layout) = render_svg(760, 560, |a| draw_rotor_sketch(a, &data, &style())).unwrap();
    let steel = filled(&svg, "rect", (176, 190, 204));
    assert_eq!(steel, 3 * 2 + 1, "3 disks in 2 planes + legend");
    let shells = filled(&svg, "rect", (90, 90, 90));
    assert_eq!(
        shells,
        4 * 2 * 2 + 1,
        "2 shells × 4 supports × 2 planes + legend"
    );
    assert_eq!(layout.journals.len(), 4);
    assert!(layout.shaft_x.is_some() && layout.shaft_y.is_some());
    for s in [
        "J1  ε = 0.39",
        "J4  ε = 0.84",
        "x (µm)",
        "y (µm, down +)",
        "ξ",
        "η",
    ] {
        assert!(texts(&svg).iter().any(|t| t == s), "missing {s}");
    }
    // The y plane points down: larger y is lower on screen.
    let ly = layout.shaft_y.unwrap();
    assert!(ly.to_pixel(0.0, 10.0).unwrap().1 > ly.to_pixel(0.0, 0.0).unwrap().1);
    // Journal panels are square and η points down too.
    for j in &layout.journals {
        assert!((j.plot.width() as i32 - j.plot.height() as i32).abs() <= 2);
        assert!(j.to_pixel(0.0, 0.5).unwrap().1 > j.to_pixel(0.0, 0.0).unwrap().1);
    }
    // Hover on J4's centre names J4.
    let j4 = &data.journals[3];
    let (px, py) = layout.journals[3].to_pixel(j4.xi, j4.eta).unwrap();
    let hit = data.hover(&layout, px, py).unwrap();
    assert_eq!(hit.series, 2 + 3);
    assert!(hit.text.starts_with("J4"));
    // Hover on the shaft in the y plane gives the nearest node.
    let (px, py) = ly.to_pixel(data.z_mm[30], data.y_um[30]).unwrap();
    let hit = data.hover(&layout, px, py).unwrap();
    assert_eq!((hit.series, hit.index), (1, 30));
}

// ---------------------------------------------------------------------------------------
// 5. Mode shapes

#[test]
fn mode_shapes_one_panel_per_branch_with_supports() {
    let data = samples::modes(61);
    let (svg, layout) = render_svg(720, 640, |a| draw_mode_shapes(a, &data, &style())).unwrap();
    assert_eq!(layout.panels.len(), 4);
    for b in &data.branches {
        assert_eq!(count_text(&svg, &b.label), 1, "panel label {}", b.label);
    }
    for s in ["x · F = 0 N", "y · F = 0 N", "x · F = 25 N", "y · F = 25 N"] {
        assert_eq!(count_text(&svg, s), 1, "legend {s}");
    }
    // Support labels on every panel.
    assert_eq!(count_text(&svg, "J1"), 4);
    // x components are solid polylines through all 61 nodes, one per panel and state; the
    // dashed y components are drawn as many short dashes.
    let long = |c: (u8, u8, u8)| {
        elems(&svg, "polyline")
            .iter()
            .filter(|e| e.get("stroke") == Some(hex(c).as_str()))
            .filter(|e| e.get("points").unwrap().split(' ').count() >= 61)
            .count()
    };
    assert_eq!(long(BLUE), 4);
    assert_eq!(long(VERMILLION), 4);
    assert!(
        stroked(&svg, "polyline", BLUE) > 4 + 40,
        "dashes of the y component"
    );
    // Panels stack downward without overlap.
    for w in layout.panels.windows(2) {
        assert!(w[0].plot.y1 <= w[1].plot.y0);
    }
    let (px, py) = layout.panels[2]
        .to_pixel(data.z_mm[15], data.branches[2].shapes[0].x[15])
        .unwrap();
    let hit = data.hover(&layout, px, py).unwrap();
    assert_eq!((hit.series, hit.index), (2, 15), "{}", hit.text);
}

// ---------------------------------------------------------------------------------------
// 6. Participation

#[test]
fn participation_grouped_bars_with_values() {
    let data = samples::participation();
    let (svg, layout) = render_svg(760, 380, |a| draw_participation(a, &data, &style())).unwrap();
    assert_eq!(layout.panels.len(), 2);
    assert_eq!(layout.bars.len(), 2 * 4 * 2);
    assert_eq!(filled(&svg, "rect", BLUE), 8 + 1);
    assert_eq!(filled(&svg, "rect", VERMILLION), 8 + 1);
    for s in [
        "bearing-stiffness participation",
        "bearing-location displacement participation",
        "low deformation",
        "high deformation",
        "1.45",
        "0.057",
        "FW",
        "H2",
    ] {
        assert!(texts(&svg).iter().any(|t| t == s), "missing {s}");
    }
    // Value labels shorten to fit narrow bars: 3 significant digits when there is room.
    let (wide, _) = render_svg(1400, 380, |a| draw_participation(a, &data, &style())).unwrap();
    assert!(texts(&wide).iter().any(|t| t == "0.0568"));
    // Bars grow with the value: H2's bar is taller than FW's in the same series.
    let h = |b: usize| {
        layout
            .bars
            .iter()
            .find(|x| x.measure == 0 && x.series == 0 && x.branch == b)
            .unwrap()
            .rect
            .height()
    };
    assert!(h(3) > h(2) && h(2) > h(0));
    let bar = layout.bars[5].clone();
    let hit = data
        .hover(
            &layout,
            (bar.rect.x0 + bar.rect.x1) as f64 / 2.0,
            bar.rect.y1 as f64 - 1.0,
        )
        .unwrap();
    assert_eq!((hit.series, hit.index), (bar.measure, bar.branch));
}

// ---------------------------------------------------------------------------------------
// Degenerate data: typed errors or sensible charts, never a panic.

#[test]
fn degenerate_line_data() {
    let empty = LineChartData {
        title: "empty".into(),
        x_label: "x".into(),
        y_label: "y".into(),
        series: vec![],
        markers: vec![],
        log_y: false,
        y_from_zero: false,
    };
    let err = render_svg(400, 300, |a| draw_line_chart(a, &empty, &style())).unwrap_err();
    assert!(matches!(err, PlotError::NoData(_)), "{err}");

    let mut nan = samples::mr_chart(5);
    for s in &mut nan.series {
        for p in &mut s.points {
            p.1 = f64::NAN;
        }
    }
    nan.markers.clear();
    assert!(matches!(
        render_svg(400, 300, |a| draw_line_chart(a, &nan, &style())),
        Err(PlotError::NoData(_))
    ));

    // Log axis with only non-positive values: nothing to draw.
    let mut neg = samples::mr_chart(5);
    neg.log_y = true;
    neg.markers.clear();
    for s in &mut neg.series {
        for p in &mut s.points {
            p.1 = -p.1;
        }
    }
    assert!(matches!(
        render_svg(400, 300, |a| draw_line_chart(a, &neg, &style())),
        Err(PlotError::NoData(_))
    ));

    // Zero range and a single point: a chart, with the range widened around the value.
    let flat = LineChartData {
        series: vec![Series {
            label: "flat".into(),
            points: vec![(1.0, 2.0), (1.0, 2.0)],
            kind: SeriesKind::Line,
        }],
        ..empty.clone()
    };
    let (_, lay) = render_svg(400, 300, |a| draw_line_chart(a, &flat, &style())).unwrap();
    assert!(lay.x.lo < 1.0 && lay.x.hi > 1.0 && lay.y.lo < 2.0 && lay.y.hi > 2.0);
    let single = LineChartData {
        series: vec![Series {
            label: "one".into(),
            points: vec![(0.0, 0.0)],
            kind: SeriesKind::Line,
        }],
        ..empty.clone()
    };
    let (svg, _) = render_svg(400, 300, |a| draw_line_chart(a, &single, &style())).unwrap();
    assert!(filled(&svg, "circle", BLUE) >= 1);

    // Too small an area and a bad style are typed errors.
    let data = samples::mr_chart(5);
    assert!(matches!(
        render_svg(60, 40, |a| draw_line_chart(a, &data, &style())),
        Err(PlotError::AreaTooSmall { .. })
    ));
    for bad in [0.0, f64::NAN, -1.0] {
        let s = Style {
            scale: bad,
            ..Style::default()
        };
        assert!(matches!(
            render_svg(400, 300, |a| draw_line_chart(a, &data, &s)),
            Err(PlotError::InvalidStyle(_))
        ));
    }
    assert!(render_svg(0, 300, |a| draw_line_chart(a, &data, &style())).is_err());
}

#[test]
fn degenerate_field_data() {
    let (mut p, mut f) = samples::field(9, 3, 0.5, 0.0);
    // Constant field: the colour range is widened and the raster is the middle colour.
    p.values.iter_mut().for_each(|v| *v = 0.25);
    let (lo, hi) = p.color_range().unwrap();
    assert!(lo < 0.25 && hi > 0.25);
    let img = p.rgba(20, 10).unwrap();
    assert_eq!(&img.pixel(5, 5).unwrap()[..3], &viridis(128.0 / 255.0));
    assert!(pressure_map_svg(&p, 500, 300, &style(), 1).is_ok());
    // A NaN node paints grey but still draws.
    p.values[4] = f64::NAN;
    assert!(pressure_map_svg(&p, 500, 300, &style(), 1).is_ok());
    // All NaN: no data.
    p.values.iter_mut().for_each(|v| *v = f64::NAN);
    assert!(matches!(
        pressure_map_svg(&p, 500, 300, &style(), 1),
        Err(PlotError::NoData(_))
    ));
    // Shape and monotonicity errors.
    let (mut q, _) = samples::field(9, 3, 0.5, 0.0);
    q.values.pop();
    assert!(matches!(
        pressure_map_svg(&q, 500, 300, &style(), 1),
        Err(PlotError::Shape { .. })
    ));
    let (mut q, _) = samples::field(9, 3, 0.5, 0.0);
    q.theta_deg.swap(2, 3);
    assert!(matches!(
        pressure_map_svg(&q, 500, 300, &style(), 1),
        Err(PlotError::InvalidData(_))
    ));
    assert!(matches!(q.rgba(10, 10), Err(PlotError::InvalidData(_))));
    // Film: mismatched station, empty stations.
    f.stations[0].h.pop();
    assert!(matches!(
        render_svg(400, 300, |a| draw_film_thickness(a, &f, &style())),
        Err(PlotError::Shape { .. })
    ));
    f.stations.clear();
    f.h_min = None;
    assert!(matches!(
        render_svg(400, 300, |a| draw_film_thickness(a, &f, &style())),
        Err(PlotError::NoData(_))
    ));
}

#[test]
fn campbell_marks_the_current_speed() {
    let mut c = samples::campbell(57);
    let plain = render_svg(760, 460, |a| draw_campbell(a, &c, &style()))
        .unwrap()
        .0;
    assert!(!plain.contains("current speed") && !plain.contains("now "));
    c.current_speed_rpm = Some(4321.0);
    let marked = render_svg(760, 460, |a| draw_campbell(a, &c, &style()))
        .unwrap()
        .0;
    assert!(marked.contains("current speed"), "legend entry");
    assert!(marked.contains("now 4321 rpm"), "label");
    // Outside the sweep the speed axis grows to show it; a non-finite speed draws nothing.
    c.current_speed_rpm = Some(1.0e5);
    let far = render_svg(760, 460, |a| draw_campbell(a, &c, &style()))
        .unwrap()
        .0;
    assert!(far.contains("now 100000 rpm"));
    c.current_speed_rpm = Some(f64::NAN);
    let nan = render_svg(760, 460, |a| draw_campbell(a, &c, &style()))
        .unwrap()
        .0;
    assert_eq!(nan, plain);
}

#[test]
fn degenerate_campbell_modes_bars_rotor() {
    let mut c = samples::campbell(9);
    c.branches[0].freq_hz.pop();
    assert!(matches!(
        render_svg(500, 300, |a| draw_campbell(a, &c, &style())),
        Err(PlotError::Shape { .. })
    ));
    let empty = CampbellData {
        title: "none".into(),
        branches: vec![],
        excitation_orders: vec![1.0],
        criticals: vec![],
        current_speed_rpm: Some(3000.0),
    };
    assert!(matches!(
        render_svg(500, 300, |a| draw_campbell(a, &empty, &style())),
        Err(PlotError::NoData(_))
    ));
    // One branch of one point, no criticals: a chart.
    let one = CampbellData {
        branches: vec![CampbellBranch {
            label: "FW".into(),
            whirl: Whirl::Forward,
            speed_rpm: vec![3000.0],
            freq_hz: vec![48.0],
            unstable: vec![],
        }],
        ..empty.clone()
    };
    assert!(render_svg(500, 300, |a| draw_campbell(a, &one, &style())).is_ok());

    let mut m = samples::modes(11);
    m.branches[1].shapes[0].y.pop();
    assert!(matches!(
        render_svg(500, 400, |a| draw_mode_shapes(a, &m, &style())),
        Err(PlotError::Shape { .. })
    ));
    m.branches.clear();
    assert!(matches!(
        render_svg(500, 400, |a| draw_mode_shapes(a, &m, &style())),
        Err(PlotError::NoData(_))
    ));
    // A zero mode (all zeros) still draws.
    let mut z = samples::modes(11);
    for b in &mut z.branches {
        for s in &mut b.shapes {
            s.x.iter_mut().for_each(|v| *v = 0.0);
            s.y.iter_mut().for_each(|v| *v = 0.0);
        }
    }
    assert!(render_svg(500, 400, |a| draw_mode_shapes(a, &z, &style())).is_ok());

    let mut p = samples::participation();
    p.measures[0].series[0].values[0] = 0.0; // log axis: no bar for a zero
    p.measures[1].series[1].values[2] = f64::NAN;
    let (_, lay) = render_svg(760, 380, |a| draw_participation(a, &p, &style())).unwrap();
    assert_eq!(lay.bars.len(), 16 - 2);
    p.measures[0].series[0].values.pop();
    assert!(matches!(
        render_svg(760, 380, |a| draw_participation(a, &p, &style())),
        Err(PlotError::Shape { .. })
    ));

    let mut r = samples::rotor(5);
    r.journals[0].xi = f64::NAN;
    assert!(render_svg(600, 460, |a| draw_rotor_sketch(a, &r, &style())).is_ok());
    r.y_um.pop();
    assert!(matches!(
        render_svg(600, 460, |a| draw_rotor_sketch(a, &r, &style())),
        Err(PlotError::Shape { .. })
    ));
    let r0 = RotorSketchData {
        z_mm: vec![],
        x_um: vec![],
        y_um: vec![],
        ..samples::rotor(5)
    };
    assert!(matches!(
        render_svg(600, 460, |a| draw_rotor_sketch(a, &r0, &style())),
        Err(PlotError::NoData(_))
    ));
}

// ---------------------------------------------------------------------------------------
// HiDPI, CSV

#[test]
fn hidpi_scales_layout_and_fonts() {
    let data = samples::mr_chart(11);
    let (svg1, l1) = render_svg(600, 400, |a| {
        draw_line_chart(a, &data, &Style::with_scale(1.0))
    })
    .unwrap();
    let (svg2, l2) = render_svg(1200, 800, |a| {
        draw_line_chart(a, &data, &Style::with_scale(2.0))
    })
    .unwrap();
    // The plotting area scales by 2 within rounding (margins are whole pixels).
    for (a, b) in [
        (l1.plot.x0, l2.plot.x0),
        (l1.plot.y0, l2.plot.y0),
        (l1.plot.x1, l2.plot.x1),
        (l1.plot.y1, l2.plot.y1),
    ] {
        assert!((2 * a - b).abs() <= 4, "{a} vs {b}");
    }
    // SVG font sizes are the CSS sizes: 13 px ticks at scale 1, 26 px at scale 2.
    let sizes = |svg: &str| -> Vec<f64> {
        elems(svg, "text")
            .iter()
            .map(|e| e.num("font-size"))
            .collect()
    };
    let (s1, s2) = (sizes(&svg1), sizes(&svg2));
    assert!(s1.iter().any(|&s| (s - 13.0).abs() < 1e-6), "{s1:?}");
    assert!(s2.iter().any(|&s| (s - 26.0).abs() < 1e-6), "{s2:?}");
    assert_eq!(s1.len(), s2.len(), "same text elements at both scales");
    // Line widths double.
    let w = |svg: &str| -> f64 {
        elems(svg, "polyline")
            .iter()
            .filter(|e| e.get("stroke") == Some(hex(BLUE).as_str()))
            .map(|e| e.num("stroke-width"))
            .fold(0.0, f64::max)
    };
    assert_eq!(w(&svg2), 2.0 * w(&svg1));
}

#[test]
fn csv_exports_hold_the_data() {
    let d = samples::mr_chart(7);
    let csv = d.to_csv();
    let lines: Vec<&str> = csv.lines().collect();
    assert_eq!(lines[0], "kind,series,end load F (N),M_r (–)");
    assert_eq!(lines.len(), 1 + 4 * 7 + 1);
    assert_eq!(lines[1], "series,J1,0,0.22");
    assert!(lines
        .last()
        .unwrap()
        .starts_with("marker,live point (F = 12.5 N),12.5,"));

    let (p, f) = samples::field(5, 3, 0.5, 0.0);
    let csv = p.to_csv();
    assert_eq!(csv.lines().count(), 1 + 5 * 3);
    assert!(csv.starts_with("theta (deg),z*,p (MPa)\n0,-0.5,"));
    assert_eq!(f.to_csv().lines().count(), 1 + 3 * 5);

    let c = samples::campbell(9);
    let csv = c.to_csv();
    assert_eq!(csv.lines().count(), 1 + 4 * 9 + c.criticals.len());
    assert!(csv.contains("\nbranch,FW,FW,1000,47.6,false\n"));
    assert!(csv.contains("\ncritical,BW,,"));

    let m = samples::modes(5);
    assert_eq!(m.to_csv().lines().count(), 1 + 4 * 2 * 5 + 4 + 3);
    let b = samples::participation();
    let csv = b.to_csv();
    assert_eq!(csv.lines().count(), 1 + 2 * 2 * 4);
    assert!(csv.contains("bearing-stiffness participation,%,H2,low deformation,1.449"));
    let r = samples::rotor(5);
    assert_eq!(r.to_csv().lines().count(), 1 + 5 + 3 + 4 + 4);

    // Labels with commas or quotes are quoted.
    let mut q = samples::mr_chart(2);
    q.series[0].label = "J1, \"inner\"".into();
    assert!(q.to_csv().contains("series,\"J1, \"\"inner\"\"\",0,"));
    // NaN becomes an empty field.
    q.series[0].points[0].1 = f64::NAN;
    assert!(q.to_csv().contains("series,\"J1, \"\"inner\"\"\",0,\n"));
}

// ---------------------------------------------------------------------------------------
// Sample SVGs for looking at (target/plots/).

#[test]
fn oversampled_svg_keeps_display_size_and_smooths_coordinates() {
    let data = samples::mr_chart(31);
    let (svg, layout) =
        render_svg_oversampled(600, 400, 4, &style(), |a, st| draw_line_chart(a, &data, st))
            .unwrap();
    assert!(svg.starts_with("<svg width=\"600\" height=\"400\" viewBox=\"0 0 2400 1600\""));
    // The layout is in viewBox units: about 4× the 1:1 layout.
    let (_, l1) = render_svg(600, 400, |a| draw_line_chart(a, &data, &style())).unwrap();
    assert!((layout.plot.x1 - 4 * l1.plot.x1).abs() <= 16);
    // Font sizes are 4× in viewBox units, i.e. the same on screen.
    assert!(elems(&svg, "text")
        .iter()
        .any(|e| (e.num("font-size") - 52.0).abs() < 1e-6));
    // The heat map: the PNG has display resolution, the <image> covers the plot in viewBox units.
    let (p, _) = samples::field(37, 11, 0.6, 0.3);
    let (svg, lay) = pressure_map_svg(&p, 600, 300, &style(), 4).unwrap();
    let img = &elems(&svg, "image")[0];
    assert_eq!(img.num("width") as u32, lay.plot.width());
    let b64 = img
        .get("href")
        .unwrap()
        .strip_prefix("data:image/png;base64,")
        .unwrap();
    let bytes = base64::engine::general_purpose::STANDARD
        .decode(b64)
        .unwrap();
    let reader = png::Decoder::new(std::io::Cursor::new(bytes))
        .read_info()
        .unwrap();
    assert_eq!(reader.info().width, lay.plot.width().div_ceil(4));
    assert!(matches!(
        render_svg_oversampled(600, 400, 0, &style(), |a, st| draw_line_chart(a, &data, st)),
        Err(PlotError::InvalidStyle(_))
    ));
}

// ---------------------------------------------------------------------------------------
// Sample SVGs for looking at (target/plots/).

#[test]
fn write_sample_svgs() {
    let dir = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("target/plots");
    std::fs::create_dir_all(&dir).unwrap();
    let s = style();
    let write = |name: &str, svg: String| {
        assert!(svg.starts_with("<svg") && svg.trim_end().ends_with("</svg>"));
        std::fs::write(dir.join(name), svg).unwrap();
    };
    // As the report renders them: oversampled ×4.
    let k = 4;
    let (p, f) = samples::field(73, 21, 0.7, 0.5);
    write(
        "pressure.svg",
        pressure_map_svg(&p, 720, 360, &s, k).unwrap().0,
    );
    write(
        "film.svg",
        render_svg_oversampled(720, 300, k, &s, |a, st| draw_film_thickness(a, &f, st))
            .unwrap()
            .0,
    );
    write(
        "mr.svg",
        render_svg_oversampled(720, 420, k, &s, |a, st| {
            draw_line_chart(a, &samples::mr_chart(31), st)
        })
        .unwrap()
        .0,
    );
    write(
        "trk.svg",
        render_svg_oversampled(720, 420, k, &s, |a, st| {
            draw_line_chart(a, &samples::trk_chart(), st)
        })
        .unwrap()
        .0,
    );
    write(
        "campbell.svg",
        render_svg_oversampled(760, 460, k, &s, |a, st| {
            draw_campbell(a, &samples::campbell(57), st)
        })
        .unwrap()
        .0,
    );
    write(
        "modes.svg",
        render_svg_oversampled(760, 680, k, &s, |a, st| {
            draw_mode_shapes(a, &samples::modes(61), st)
        })
        .unwrap()
        .0,
    );
    write(
        "participation.svg",
        render_svg_oversampled(800, 400, k, &s, |a, st| {
            draw_participation(a, &samples::participation(), st)
        })
        .unwrap()
        .0,
    );
    write(
        "rotor.svg",
        render_svg_oversampled(800, 600, k, &s, |a, st| {
            draw_rotor_sketch(a, &samples::rotor(61), st)
        })
        .unwrap()
        .0,
    );
    // As a dpr-1 canvas would show them (1:1 pixels).
    write(
        "mr_1x.svg",
        render_svg(720, 420, |a| draw_line_chart(a, &samples::mr_chart(31), &s))
            .unwrap()
            .0,
    );
    write(
        "pressure_1x.svg",
        pressure_map_svg(&p, 720, 360, &s, 1).unwrap().0,
    );
}
