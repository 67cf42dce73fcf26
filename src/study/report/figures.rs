//! The report's SVG figures (Figs. 8–15), drawn with the page's plot functions.

use super::{Figure, OVERSAMPLE};
use crate::plot::svg::{pressure_map_svg, render_svg_oversampled};
use crate::plot::{
    draw_campbell, draw_film_thickness, draw_line_chart, draw_mode_shapes, draw_participation,
    draw_rotor_sketch, FieldMarker, FilmStation, FilmThicknessData, LineChartData, PressureMapData,
    Series, SeriesKind, Style,
};
use crate::study::journal_index;
use crate::study::modal::ModalStudy;
use crate::study::support::{dimensionless, trace_k, LoadColumn};
use crate::study::{Study, StudyError};

/// Nests already rendered SVG documents (each `width × height` px), `cols` per row, into one
/// SVG as `<svg x y>` elements. (The plot layer positions text in absolute device pixels, so
/// charts are not drawn into split sub-areas of one drawing area.)
fn compose(width: u32, height: u32, cols: usize, svgs: &[String]) -> String {
    let cols = cols.max(1);
    let rows = svgs.len().div_ceil(cols);
    let (tw, th) = (width * cols as u32, height * rows as u32);
    let mut out = format!(
        "<svg width=\"{tw}\" height=\"{th}\" viewBox=\"0 0 {tw} {th}\" xmlns=\"http://www.w3.org/2000/svg\">\n"
    );
    for (k, svg) in svgs.iter().enumerate() {
        let (x, y) = ((k % cols) as u32 * width, (k / cols) as u32 * height);
        out.push_str(&svg.replacen("<svg ", &format!("<svg x=\"{x}\" y=\"{y}\" "), 1));
        out.push('\n');
    }
    out.push_str("</svg>\n");
    out
}

/// A grid of line charts (`cols` per row, each `width × height` px) in one SVG.
fn panels_svg(
    width: u32,
    height: u32,
    cols: usize,
    charts: &[LineChartData],
) -> Result<String, StudyError> {
    let style = Style::default();
    let mut svgs = Vec::with_capacity(charts.len());
    for chart in charts {
        let (svg, _) = render_svg_oversampled(width, height, OVERSAMPLE, &style, |area, st| {
            match draw_line_chart(area, chart, st) {
                Ok(_) | Err(crate::plot::PlotError::NoData(_)) => Ok(()),
                Err(e) => Err(e),
            }
        })?;
        svgs.push(svg);
    }
    Ok(compose(width, height, cols, &svgs))
}

pub(super) fn modal_figures(m: &ModalStudy) -> Result<Vec<Figure>, StudyError> {
    let style = Style::default();
    let mut camp = Vec::new();
    for data in [&m.campbell_charts.0, &m.campbell_charts.1] {
        let (svg, _) = render_svg_oversampled(600, 460, OVERSAMPLE, &style, |a, st| {
            draw_campbell(a, data, st)
        })?;
        camp.push(svg);
    }
    let n_panels = m.modes.branches.len().max(1) as u32;
    let (modes, _) =
        render_svg_oversampled(900, 150 + 170 * n_panels, OVERSAMPLE, &style, |a, st| {
            draw_mode_shapes(a, &m.modes, st)
        })?;
    let (part, _) = render_svg_oversampled(900, 420, OVERSAMPLE, &style, |a, st| {
        draw_participation(a, &m.participation, st)
    })?;
    Ok(vec![
        Figure {
            file_name: "fig13_campbell.svg".into(),
            svg: compose(600, 460, 2, &camp),
        },
        Figure {
            file_name: "fig14_mode_shapes.svg".into(),
            svg: modes,
        },
        Figure {
            file_name: "fig15_participation.svg".into(),
            svg: part,
        },
    ])
}

fn line(title: &str, x: &str, y: &str, series: Vec<Series>, log_y: bool) -> LineChartData {
    LineChartData {
        title: title.into(),
        x_label: x.into(),
        y_label: y.into(),
        series,
        markers: vec![],
        log_y,
        y_from_zero: false,
    }
}

pub(super) fn fig8(study: &Study) -> Result<Figure, StudyError> {
    let charts: Vec<LineChartData> = study
        .journals
        .iter()
        .enumerate()
        .map(|(b, name)| {
            let series = study
                .fig8
                .iter()
                .map(|c| Series {
                    label: format!("{:.0} rpm", c.speed_rpm),
                    points: c.series(b, |r| r.m_r),
                    kind: SeriesKind::LineAndPoints,
                })
                .collect();
            line(
                &format!("{name}: M_r versus end load"),
                "end load F (N)",
                &format!("M_r (λ = {})", study.lambda),
                series,
                false,
            )
        })
        .collect();
    Ok(Figure {
        file_name: "fig08_mr_vs_load.svg".into(),
        svg: panels_svg(500, 350, 2, &charts)?,
    })
}

pub(super) fn coefficient_figure(study: &Study, damping: bool) -> Result<Figure, StudyError> {
    let col = &study.coefficients;
    let sym = if damping { "C̄" } else { "K̄" };
    let charts: Vec<LineChartData> = study
        .journals
        .iter()
        .enumerate()
        .map(|(b, name)| {
            let series = coefficient_series(
                col,
                b,
                &study.bearings[b],
                damping,
                SeriesKind::LineAndPoints,
            );
            line(
                &format!("{name} at {:.0} rpm", col.speed_rpm),
                "M_r",
                &format!("{sym}_ij"),
                series,
                false,
            )
        })
        .collect();
    Ok(Figure {
        file_name: if damping {
            "fig11_damping_vs_mr.svg".into()
        } else {
            "fig10_stiffness_vs_mr.svg".into()
        },
        svg: panels_svg(500, 350, 2, &charts)?,
    })
}

/// The four dimensionless coefficients K̄_ij (C̄_ij if `damping`) of journal `b`, whose film
/// is `bearing`, against M_r along the load column `col` (Figs. 10–11): one series per ij.
fn coefficient_series(
    col: &LoadColumn,
    b: usize,
    bearing: &crate::film::Bearing,
    damping: bool,
    kind: SeriesKind,
) -> Vec<Series> {
    let sym = if damping { "C̄" } else { "K̄" };
    ["xx", "xy", "yx", "yy"]
        .iter()
        .enumerate()
        .map(|(k, n)| Series {
            label: format!("{sym}_{n}"),
            points: (0..col.loads_n.len())
                .filter_map(|i| col.at(i, b))
                .map(|r| {
                    let (kk, cc) = dimensionless(r, bearing, col.speed_rpm);
                    let m = if damping { cc } else { kk };
                    (r.m_r, m[k / 2][k % 2])
                })
                .collect(),
            kind,
        })
        .collect()
}

pub(super) fn fig9(study: &Study) -> Result<Vec<Figure>, StudyError> {
    let mut out = Vec::new();
    let style = Style::default();
    for case in &study.fig9 {
        let tag = format!("{:02.0}", case.target_m_r * 10.0);
        let b = &case.bearing;
        let Some(p) = &b.pressure_pa else { continue };
        let (nt, nz) = (case.theta_deg.len(), case.z_mm.len());
        // Solver layout: p[iθ · N_z + iz]; the chart's: values[iz · N_θ + iθ].
        let mut values = vec![0.0; nt * nz];
        for it in 0..nt {
            for iz in 0..nz {
                values[iz * nt + it] = p[it * nz + iz] / 1e6;
            }
        }
        let l_mm = case.z_mm[nz - 1] - case.z_mm[0];
        let h_min_theta = {
            // θ and z of the minimum of H over the stations' grid.
            let mut best = (f64::INFINITY, 0.0, 0.0);
            for (zs, h) in &case.film_stations {
                for (t, v) in case.theta_deg.iter().zip(h) {
                    if *v < best.0 {
                        best = (*v, *t, *zs);
                    }
                }
            }
            best
        };
        let title = format!(
            "{} pressure, M_r = {:.3} (F = {:.1} N, {:.0} rpm)",
            study.journals[case.journal], b.m_r, case.load_n, case.speed_rpm
        );
        let data = PressureMapData {
            title,
            theta_deg: case.theta_deg.clone(),
            z: case.z_mm.clone(),
            z_symbol: "z − z_c".into(),
            z_unit: "mm".into(),
            values,
            value_symbol: "p".into(),
            value_unit: "MPa".into(),
            p_max: None,
            h_min: Some(FieldMarker {
                theta_deg: h_min_theta.1,
                z: h_min_theta.2 * l_mm,
                value: b.film_min_m * 1e6,
                label: format!("h_min = {:.2} µm", b.film_min_m * 1e6),
            }),
        };
        let (svg, _) = pressure_map_svg(&data, 640, 420, &style, OVERSAMPLE)?;
        out.push(Figure {
            file_name: format!("fig09_mr{tag}_pressure.svg"),
            svg,
        });
        let film = FilmThicknessData {
            title: format!(
                "{} film thickness, M_r = {:.3}",
                study.journals[case.journal], b.m_r
            ),
            theta_deg: case.theta_deg.clone(),
            h_label: "H = h/C".into(),
            stations: case
                .film_stations
                .iter()
                .map(|(zs, h)| FilmStation {
                    label: format!("z* = {zs:+.1}"),
                    h: h.clone(),
                })
                .collect(),
            h_min: Some(FieldMarker {
                theta_deg: h_min_theta.1,
                z: h_min_theta.2,
                value: h_min_theta.0,
                label: format!("H_min = {:.3}", h_min_theta.0),
            }),
        };
        let (svg, _) = render_svg_oversampled(640, 360, OVERSAMPLE, &style, |a, st| {
            draw_film_thickness(a, &film, st)
        })?;
        out.push(Figure {
            file_name: format!("fig09_mr{tag}_film.svg"),
            svg,
        });
        let (svg, _) = render_svg_oversampled(900, 520, OVERSAMPLE, &style, |a, st| {
            draw_rotor_sketch(a, &case.sketch, st)
        })?;
        out.push(Figure {
            file_name: format!("fig09_mr{tag}_attitude.svg"),
            svg,
        });
    }
    Ok(out)
}

pub(super) fn j4_extended_figure(
    study: &Study,
    col: &LoadColumn,
) -> Result<Option<Figure>, StudyError> {
    let Some(b) = journal_index(&study.journals, "J4") else {
        return Ok(None);
    };
    let charts: Vec<LineChartData> = [false, true]
        .iter()
        .map(|&damping| {
            let sym = if damping { "C̄" } else { "K̄" };
            let series = coefficient_series(col, b, &study.bearings[b], damping, SeriesKind::Line);
            line(
                &format!(
                    "J4, F = 0–{:.0} N, {:.0} rpm",
                    col.loads_n.last().copied().unwrap_or(f64::NAN),
                    col.speed_rpm
                ),
                "M_r",
                &format!("{sym}_ij"),
                series,
                false,
            )
        })
        .collect();
    Ok(Some(Figure {
        file_name: "fig10_11_j4_extended.svg".into(),
        svg: panels_svg(550, 380, 2, &charts)?,
    }))
}

pub(super) fn fig12(study: &Study, col: &LoadColumn) -> Result<Figure, StudyError> {
    let traces: Vec<Series> = study
        .journals
        .iter()
        .enumerate()
        .map(|(b, n)| Series {
            label: format!("T_r(K) {n}"),
            points: col.series(b, trace_k),
            kind: SeriesKind::LineAndPoints,
        })
        .collect();
    let (j2, j3, j4) = (
        journal_index(&study.journals, "J2"),
        journal_index(&study.journals, "J3"),
        journal_index(&study.journals, "J4"),
    );
    let mut ratios = Vec::new();
    if let (Some(j2), Some(j3), Some(j4)) = (j2, j3, j4) {
        for (other, name) in [(j2, "J2"), (j3, "J3")] {
            let pts = col
                .loads_n
                .iter()
                .enumerate()
                .filter_map(|(i, &f)| {
                    Some((f, trace_k(col.at(i, j4)?) / trace_k(col.at(i, other)?)))
                })
                .collect();
            ratios.push(Series {
                label: format!("T_r(K4)/T_r(K{})", &name[1..]),
                points: pts,
                kind: SeriesKind::LineAndPoints,
            });
        }
    }
    let charts = [
        line(
            &format!("(a) T_r(K_i) at {:.1} rpm", col.speed_rpm),
            "end load F (N)",
            "T_r(K) (N/m)",
            traces,
            true,
        ),
        line(
            "(b) support-stiffness ratios",
            "end load F (N)",
            "ratio (–)",
            ratios,
            false,
        ),
    ];
    Ok(Figure {
        file_name: "fig12_trace_and_ratios.svg".into(),
        svg: panels_svg(550, 420, 2, &charts)?,
    })
}
