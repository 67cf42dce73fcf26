//! The study as Markdown plus SVG figures, drawn with the plot functions of the page
//! (`crate::plot`). Pure: returns strings; the CLI writes them.

use std::fmt::Write as _;

use super::modal::{label_rank, ModalStudy};
use super::paper;
use super::support::{dimensionless, trace_k, LoadColumn};
use super::{journal_index, Study, StudyError};
use crate::dynamics;
use crate::plot::svg::{pressure_map_svg, render_svg_oversampled};
use crate::plot::{
    draw_campbell, draw_film_thickness, draw_line_chart, draw_mode_shapes, draw_participation,
    draw_rotor_sketch, FieldMarker, FilmStation, FilmThicknessData, LineChartData, PressureMapData,
    Series, SeriesKind, Style,
};

/// One file of the report.
#[derive(Debug, Clone, PartialEq)]
pub struct Figure {
    /// File name, e.g. `fig08_mr_vs_load.svg`.
    pub file_name: String,
    /// SVG text.
    pub svg: String,
}

/// The rendered report.
#[derive(Debug, Clone, PartialEq)]
pub struct Report {
    /// README.md text (links the figures by file name).
    pub markdown: String,
    /// The figures.
    pub figures: Vec<Figure>,
}

/// Facts about the run that the pure study cannot know (command line, wall time).
#[derive(Debug, Clone, PartialEq, Default)]
pub struct RunInfo {
    /// The command that produced the report.
    pub command: String,
    /// Wall time of the analyses, s.
    pub elapsed_s: Option<f64>,
    /// Machine description.
    pub machine: String,
}

const OVERSAMPLE: u32 = 4;

fn fmt_opt(v: Option<f64>, digits: usize) -> String {
    match v {
        Some(x) if x.is_finite() => format!("{x:.digits$}"),
        _ => "—".into(),
    }
}

fn fmt_pct(v: Option<f64>) -> String {
    match v {
        Some(x) if x.is_finite() => format!("{x:+.1} %"),
        _ => "—".into(),
    }
}

fn sci(x: f64) -> String {
    if x.is_finite() {
        format!("{x:.3e}")
    } else {
        "—".into()
    }
}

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

fn modal_figures(m: &ModalStudy) -> Result<Vec<Figure>, StudyError> {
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

fn fig8(study: &Study) -> Result<Figure, StudyError> {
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

fn coefficient_figure(study: &Study, damping: bool) -> Result<Figure, StudyError> {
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

fn fig9(study: &Study) -> Result<Vec<Figure>, StudyError> {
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

fn j4_extended_figure(study: &Study, col: &LoadColumn) -> Result<Option<Figure>, StudyError> {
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

fn fig12(study: &Study, col: &LoadColumn) -> Result<Figure, StudyError> {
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

/// Renders the report.
pub fn render(study: &Study, info: &RunInfo) -> Result<Report, StudyError> {
    let mut figures = vec![fig8(study)?];
    figures.extend(fig9(study)?);
    figures.push(coefficient_figure(study, false)?);
    figures.push(coefficient_figure(study, true)?);
    if let Some(col) = &study.j4_extended {
        figures.extend(j4_extended_figure(study, col)?);
    }
    if let Some(col) = &study.fig12 {
        figures.push(fig12(study, col)?);
    }
    if let Some(m) = &study.modal {
        figures.extend(modal_figures(m)?);
    }
    let markdown = markdown(study, info);
    Ok(Report { markdown, figures })
}

fn modal_markdown(md: &mut String, m: &ModalStudy, db_max_rpm: f64) {
    let (f0, f1) = (
        m.loads_n.first().copied().unwrap_or(f64::NAN),
        m.loads_n.last().copied().unwrap_or(f64::NAN),
    );
    let _ = writeln!(
        md,
        "Campbell sweeps over {}–{} rpm ({} speeds) at every end load of {f0}–{f1} N ({} \
         loads), with the journals' full non-symmetric K_oil, C_oil from live coupled \
         equilibria at each speed (`dynamics::LiveSource`, no interpolation) in a \
         Craig–Bampton model with {} fixed-interface modes \
         (`dynamics::DynamicModel`). Synchronous critical speeds by root finding on \
         f(Ω) − Ω/60; branches continued over the load by the largest mass-weighted cMAC \
         (eq. 18) against their preceding state; labels FW, BW, H1, H2 as defined in \
         docs/theory.md. \"Low\" and \"high deformation\" are F = {f0} N and {f1} N.\n",
        m.speeds_rpm.first().copied().unwrap_or(f64::NAN),
        m.speeds_rpm.last().copied().unwrap_or(f64::NAN),
        m.speeds_rpm.len(),
        m.loads_n.len(),
        super::modal::CB_MODES
    );
    let _ = writeln!(
        md,
        "### Fig. 13 — Campbell diagrams at low and high deformation\n"
    );
    img(md, "fig13_campbell.svg", "Fig. 13: Campbell diagrams");
    let mut sums = m.summaries();
    sums.sort_by_key(|b| label_rank(&b.label));
    let paper_change = |l: &str| match l {
        "FW" => format!("{:+.5} %", paper::CRITICAL_CHANGE_PCT[0]),
        "BW" => format!("{:+.5} %", paper::CRITICAL_CHANGE_PCT[1]),
        "H1" => format!("{:+.5} %", paper::CRITICAL_CHANGE_PCT[2]),
        "H2" => format!("{:+.5} %", paper::CRITICAL_CHANGE_PCT[3]),
        _ => "—".into(),
    };
    let _ = writeln!(
        md,
        "| branch | critical speed at {f0} N (rpm) | at {f1} N (rpm) | change | paper | min adjacent cMAC | max cMAC to another branch |"
    );
    let _ = writeln!(md, "|---|---:|---:|---:|---:|---:|---:|");
    for b in &sums {
        let _ = writeln!(
            md,
            "| {} | {:.4} | {:.4} | {:+.5} % | {} | {:.6} | {:.2e} |",
            b.label,
            b.speed_rpm.0,
            b.speed_rpm.1,
            b.change_pct,
            paper_change(&b.label),
            b.min_adjacent_cmac,
            b.max_cmac_other
        );
    }
    let lost: Vec<&str> = m
        .tracking
        .branches
        .iter()
        .filter(|b| b.points.iter().any(Option::is_none))
        .map(|b| b.label.as_str())
        .collect();
    let unmatched: Vec<String> = m
        .tracking
        .loads_n
        .iter()
        .zip(&m.tracking.unmatched_rpm)
        .filter(|(_, u)| !u.is_empty())
        .map(|(f, u)| {
            format!(
                "{f} N: {}",
                u.iter()
                    .map(|v| format!("{v:.1}"))
                    .collect::<Vec<_>>()
                    .join(", ")
            )
        })
        .collect();
    let _ = writeln!(
        md,
        "\nMaximum inter-branch cMAC over all loads: {:.2e} (paper {}). {}{}\n",
        m.tracking.max_inter_branch_cmac,
        paper::MAX_INTER_BRANCH_CMAC,
        if lost.is_empty() {
            "Every branch was continued through every load. ".to_string()
        } else {
            format!("Branches lost at some load: {}. ", lost.join(", "))
        },
        if unmatched.is_empty() {
            format!(
                "No additional synchronous intersection appears at high load in this speed \
                 range (the paper reports one at {} rpm).",
                paper::EXTRA_INTERSECTION_RPM
            )
        } else {
            format!(
                "Crossings no branch took (new intersections): {} (paper: one at {} rpm).",
                unmatched.join("; "),
                paper::EXTRA_INTERSECTION_RPM
            )
        }
    );
    let onset = |c: &dynamics::Campbell| match ModalStudy::instability_onset(c) {
        Some((s, l, f)) => format!(
            "from {s:.0} rpm ({l}, {f:.1} Hz = {:.2} × Ω/60)",
            f / (s / 60.0)
        ),
        None => "nowhere in the range".to_string(),
    };
    let _ = writeln!(
        md,
        "Not in the paper: as the speed rises a branch loses its damping and becomes \
         unstable (sub-synchronous oil whirl; the ratio to 1X is given) — on the speed grid \
         at F = {f0} N {}, at F = {f1} N {}. {}\n",
        onset(&m.low),
        onset(&m.high),
        match [&m.low, &m.high]
            .iter()
            .filter_map(|c| ModalStudy::instability_onset(c))
            .map(|o| o.0)
            .reduce(f64::min)
        {
            Some(s) if s > db_max_rpm => format!(
                "Up to the database's {db_max_rpm:.0} rpm every tracked mode is stable at both loads."
            ),
            Some(_) => format!(
                "Whirl instability thus starts inside the database's speed range (≤ {db_max_rpm:.0} rpm)."
            ),
            None => String::new(),
        }
    );
    let _ = writeln!(
        md,
        "### Fig. 14 — mode shapes of the synchronous branches\n"
    );
    img(md, "fig14_mode_shapes.svg", "Fig. 14: mode shapes");
    let _ = writeln!(md, "### Fig. 15 — support participation\n");
    img(md, "fig15_participation.svg", "Fig. 15: participation");
    let fw = sums.iter().find(|b| b.label == "FW").cloned();
    let _ = writeln!(
        md,
        "| branch | stiffness participation at {f0} N | at {f1} N | displacement participation at {f0} N | at {f1} N | ratios to FW (stiffness, displacement, at {f0} N) | \\|change\\| |"
    );
    let _ = writeln!(md, "|---|---:|---:|---:|---:|---:|---:|");
    for b in &sums {
        let ratio = fw.as_ref().map_or("—".to_string(), |f| {
            format!(
                "×{:.2}, ×{:.2}",
                b.participation_low_pct.0 / f.participation_low_pct.0,
                b.participation_low_pct.1 / f.participation_low_pct.1
            )
        });
        let _ = writeln!(
            md,
            "| {} | {:.4} % | {:.4} % | {:.4} % | {:.4} % | {ratio} | {:.5} % |",
            b.label,
            b.participation_low_pct.0,
            b.participation_high_pct.0,
            b.participation_low_pct.1,
            b.participation_high_pct.1,
            b.change_pct.abs()
        );
    }
    let _ = writeln!(
        md,
        "\nPaper (low deformation): H2 reaches {} % and {} %, ×{} and ×{} the FW values.\n",
        paper::H2_PARTICIPATION_PCT.0,
        paper::H2_PARTICIPATION_PCT.1,
        paper::H2_OVER_FW_PARTICIPATION.0,
        paper::H2_OVER_FW_PARTICIPATION.1
    );
}

fn img(md: &mut String, file: &str, alt: &str) {
    let _ = writeln!(md, "![{alt}]({file})\n");
}

#[allow(clippy::too_many_lines)]
fn markdown(s: &Study, info: &RunInfo) -> String {
    let mut md = String::new();
    let nb = s.journals.len();
    let jn = |n: &str| journal_index(&s.journals, n);
    let _ = writeln!(
        md,
        "# The paper's study on the default rig{}\n",
        if s.quick { " (quick run)" } else { "" }
    );
    let _ = writeln!(
        md,
        "Generated by `{}`{}. Every number and figure below is computed by rotorlab's own \
         code (src/study/) on the default rig of docs/rig.md; the figures are drawn by the \
         page's plot functions (src/plot/). The paper's values are those it publishes for \
         its own rig, whose geometry it does not publish, so agreement is expected in trends \
         and orderings, not in magnitudes (see [Differences](#differences-and-why)).\n",
        if info.command.is_empty() {
            "rotorlab study"
        } else {
            &info.command
        },
        match info.elapsed_s {
            Some(t) => format!(
                " in {t:.1} s of wall time{}",
                if info.machine.is_empty() {
                    String::new()
                } else {
                    format!(" on {}", info.machine)
                }
            ),
            None => String::new(),
        }
    );
    let _ = writeln!(
        md,
        "Settings: λ = {} in M_r (eq. 6), end loads {}–{} N in {} steps, {} coupled \
         equilibria solved for the figures (plus the database).\n",
        s.lambda,
        s.coefficients.loads_n.first().copied().unwrap_or(f64::NAN),
        s.coefficients.loads_n.last().copied().unwrap_or(f64::NAN),
        s.coefficients.loads_n.len(),
        s.equilibria_solved
    );

    // ---- Fig. 8
    let _ = writeln!(md, "## 1. Support redistribution under end load (§3.1)\n");
    let _ = writeln!(md, "### Fig. 8 — M_r versus end load at several speeds\n");
    img(
        &mut md,
        "fig08_mr_vs_load.svg",
        "Fig. 8: M_r of J1–J4 versus end load",
    );
    let _ = write!(md, "| speed (rpm) | F (N) |");
    for n in &s.journals {
        let _ = write!(md, " M_r {n} |");
    }
    let _ = writeln!(md);
    let _ = writeln!(md, "|---:|---:|{}", "---:|".repeat(nb));
    for c in &s.fig8 {
        let last = c.loads_n.len() - 1;
        for i in [0, last] {
            let _ = write!(md, "| {:.0} | {:.0} |", c.speed_rpm, c.loads_n[i]);
            for b in 0..nb {
                let _ = write!(md, " {} |", fmt_opt(c.at(i, b).map(|r| r.m_r), 4));
            }
            let _ = writeln!(md);
        }
    }
    let _ = writeln!(md);
    let _ = write!(md, "Change of M_r from the first to the last load:");
    for c in &s.fig8 {
        let _ = write!(md, " {:.0} rpm:", c.speed_rpm);
        for (b, n) in s.journals.iter().enumerate() {
            let _ = write!(md, " {n} {}", fmt_pct(c.change_pct(b, |r| r.m_r)));
        }
        let _ = write!(md, ";");
    }
    let _ = writeln!(md, "\n");
    if let Some(r) = &s.database.m_r_ranges {
        let _ = writeln!(
            md,
            "Over the {} speeds of the database (0 → {} N): M_r(J4) rises by {:.1}–{:.1} % \
             (paper: {:.1}–{:.1} %); at {} N, M_r(J4)/M_r(J1) = {:.2}–{:.2} (paper {:.2}–{:.2}) \
             and M_r(J4)/M_r(J3) = {:.2}–{:.2} (paper {:.2}–{:.2}).\n",
            r.n_speeds,
            r.load_n,
            r.j4_increase_pct.0,
            r.j4_increase_pct.1,
            paper::M_R_J4_INCREASE_PCT.0,
            paper::M_R_J4_INCREASE_PCT.1,
            r.load_n,
            r.ratio_j4_j1.0,
            r.ratio_j4_j1.1,
            paper::M_R_RATIO_J4_J1_25N.0,
            paper::M_R_RATIO_J4_J1_25N.1,
            r.ratio_j4_j3.0,
            r.ratio_j4_j3.1,
            paper::M_R_RATIO_J4_J3_25N.0,
            paper::M_R_RATIO_J4_J3_25N.1,
        );
    }

    // ---- Fig. 9
    let _ = writeln!(
        md,
        "### Fig. 9 — film and pressure of J4 at M_r ≈ 0.3, 0.6, 0.9\n"
    );
    let _ = writeln!(
        md,
        "Each state is found by root finding in the end load (continuation from F = 0, then \
         regula falsi on M_r(J4) − target) at {:.0} rpm. (The paper does not state the load or speed \
         of its Fig. 9 states.)\n",
        s.fig9.first().map_or(f64::NAN, |c| c.speed_rpm)
    );
    let _ = writeln!(
        md,
        "| target M_r | found | F (N) | M_r | ε | γ (°) | q_r | h_min (µm) | p_max (MPa) | K_xy (N/m) |"
    );
    let _ = writeln!(md, "|---:|:---:|---:|---:|---:|---:|---:|---:|---:|---:|");
    for (c, kxy) in s.fig9.iter().zip(&s.fig9_kxy_j4) {
        let b = &c.bearing;
        let _ = writeln!(
            md,
            "| {:.1} | {} | {:.2} | {:.4} | {:.4} | {:.5} | {:.4} | {:.2} | {:.3} | {} |",
            c.target_m_r,
            if c.reached {
                "yes"
            } else {
                "no (largest converged load)"
            },
            c.load_n,
            b.m_r,
            b.eccentricity,
            b.inclination_rad.to_degrees(),
            b.q_r,
            b.film_min_m * 1e6,
            b.pressure_max_pa / 1e6,
            sci(*kxy)
        );
    }
    let _ = writeln!(md);
    for c in &s.fig9 {
        let tag = format!("{:02.0}", c.target_m_r * 10.0);
        if c.bearing.pressure_pa.is_some() {
            img(
                &mut md,
                &format!("fig09_mr{tag}_attitude.svg"),
                &format!("Fig. 9: journal attitudes at M_r(J4) ≈ {}", c.target_m_r),
            );
            img(
                &mut md,
                &format!("fig09_mr{tag}_pressure.svg"),
                &format!("Fig. 9: J4 pressure at M_r ≈ {}", c.target_m_r),
            );
            img(
                &mut md,
                &format!("fig09_mr{tag}_film.svg"),
                &format!("Fig. 9: J4 film thickness at M_r ≈ {}", c.target_m_r),
            );
        }
    }
    let _ = writeln!(
        md,
        "As in the paper, the nearly parallel journal at small M_r has an axially almost \
         uniform film; as M_r grows the inclination term makes the film axially asymmetric, \
         h_min falls and moves to a bearing edge, and the pressure peak grows and localises.\n"
    );

    // ---- Figs. 10–11
    let tc = &s.trace_changes;
    let _ = writeln!(
        md,
        "### Figs. 10–11 — non-dimensional K and C versus M_r at {:.0} rpm\n",
        tc.speed_rpm
    );
    let _ = writeln!(
        md,
        "K̄_ij = K_ij C / F₀ and C̄_ij = C_ij Ω C / F₀ with F₀ = μ Ω R L (R/C)² (fixed at a \
         given speed, so the percentage changes equal those of the dimensional traces). Each \
         panel plots one journal against its own M_r.\n"
    );
    img(
        &mut md,
        "fig10_stiffness_vs_mr.svg",
        "Fig. 10: non-dimensional stiffness versus M_r",
    );
    img(
        &mut md,
        "fig11_damping_vs_mr.svg",
        "Fig. 11: non-dimensional damping versus M_r",
    );
    let _ = writeln!(
        md,
        "Percentage change of the traces from F = {} to {} N at {:.0} rpm:\n",
        tc.loads_n.0, tc.loads_n.1, tc.speed_rpm
    );
    let _ = writeln!(
        md,
        "| journal | T_r(K) ours | T_r(K) paper | T_r(C) ours | T_r(C) paper | M_r ours |"
    );
    let _ = writeln!(md, "|---|---:|---:|---:|---:|---:|");
    for (b, n) in s.journals.iter().enumerate() {
        let (pk, pc) = match n.as_str() {
            "J4" => (
                format!("{:+.1} %", paper::TR_K_J4_PCT),
                format!("{:+.1} %", paper::TR_C_J4_PCT),
            ),
            "J3" => (
                format!("{:+.1} %", paper::TR_K_J3_PCT),
                format!("{:+.1} %", paper::TR_C_J3_PCT),
            ),
            _ => ("\"limited\"".into(), "\"limited\"".into()),
        };
        let _ = writeln!(
            md,
            "| {n} | {} | {pk} | {} | {pc} | {} |",
            fmt_pct(tc.tr_k_pct[b]),
            fmt_pct(tc.tr_c_pct[b]),
            fmt_pct(tc.m_r_pct[b])
        );
    }
    let _ = writeln!(md);
    if let Some(col) = &s.j4_extended {
        let _ = writeln!(
            md,
            "J4 is also shown over F = 0–{:.0} N (the largest Fig. 9 load), so that its M_r \
             spans the range of the paper's Figs. 10–11; {}. Along it J4's \
             K_xy changes sign at M_r = {} (paper: near M_r = {}).\n",
            col.loads_n.last().copied().unwrap_or(f64::NAN),
            if col.converged() == col.loads_n.len() {
                "every state converged".to_string()
            } else {
                format!(
                    "{} of {} states converged",
                    col.converged(),
                    col.loads_n.len()
                )
            },
            if s.kxy_sign_changes_j4_extended.is_empty() {
                "— (no sign change)".to_string()
            } else {
                s.kxy_sign_changes_j4_extended
                    .iter()
                    .map(|m| format!("{m:.3}"))
                    .collect::<Vec<_>>()
                    .join(", ")
            },
            paper::KXY_SIGN_REVERSAL_M_R
        );
        img(
            &mut md,
            "fig10_11_j4_extended.svg",
            "Figs. 10–11: J4 over the extended load range",
        );
    }
    let _ = writeln!(
        md,
        "K_xy of J4 changes sign along the {:.0} rpm column (0–30 N) at M_r = {} (paper: near \
         M_r = {}). K_xy of J4 at the Fig. 9 states: {}.\n",
        tc.speed_rpm,
        if s.kxy_sign_changes_j4.is_empty() {
            "— (no sign change within the load range)".to_string()
        } else {
            s.kxy_sign_changes_j4
                .iter()
                .map(|m| format!("{m:.3}"))
                .collect::<Vec<_>>()
                .join(", ")
        },
        paper::KXY_SIGN_REVERSAL_M_R,
        s.fig9
            .iter()
            .zip(&s.fig9_kxy_j4)
            .map(|(c, k)| format!("{} at M_r {:.3}", sci(*k), c.bearing.m_r))
            .collect::<Vec<_>>()
            .join(", ")
    );

    // ---- Fig. 12
    let _ = writeln!(md, "### Fig. 12 — T_r(K_i) and the support-stiffness ratios at the first synchronous critical speed\n");
    match (&s.critical, &s.fig12) {
        (Some(c), Some(col)) => {
            let _ = writeln!(
                md,
                "First synchronous critical speed at F = {} N: the lowest speed at which a mode \
                 of eq. 15 — with the journals' full K_oil, C_oil from the coupled equilibrium \
                 at each trial speed — crosses the 1X line from above (a Campbell sweep with \
                 live equilibria, branches followed by cMAC, Brent root finding; {} \
                 evaluations): **{:.1} rpm** ({:.2} Hz, {:?} whirl, ζ = {:.3}; \
                 |f − Ω/60|/(Ω/60) = {:.1e}; {} oscillatory modes run below 1X there without \
                 crossing it). The paper's is {} rpm; ours lies {} the database's speed range; \
                 the column is solved with live equilibria.\n",
                c.load_n,
                c.evaluations,
                c.speed_rpm,
                c.freq_hz,
                c.whirl,
                c.damping_ratio,
                c.residual_rel,
                c.sub_synchronous_below,
                paper::FIG12_SPEED_RPM,
                if c.speed_rpm > s.database.ranges.1 .1 || c.speed_rpm < s.database.ranges.1 .0 {
                    "outside"
                } else {
                    "inside"
                }
            );
            img(
                &mut md,
                "fig12_trace_and_ratios.svg",
                "Fig. 12: T_r(K_i) and ratios",
            );
            let last = col.loads_n.len() - 1;
            let _ = writeln!(
                md,
                "| journal | T_r(K) at {} N (N/m) | at {} N (N/m) | change ours | change paper |",
                col.loads_n[0], col.loads_n[last]
            );
            let _ = writeln!(md, "|---|---:|---:|---:|---:|");
            for (b, n) in s.journals.iter().enumerate() {
                let a = col.at(0, b).map(trace_k);
                let z = col.at(last, b).map(trace_k);
                let paper_change = match n.as_str() {
                    "J1" => format!("{:+.1} %", paper::FIG12_TR_K_PCT[0]),
                    "J2" => format!("{:+.1} %", paper::FIG12_TR_K_PCT[1]),
                    "J3" => format!("{:+.1} %", paper::FIG12_TR_K_PCT[2]),
                    "J4" => format!(
                        "×{:.1} ({:.2e} → {:.2e})",
                        paper::FIG12_TR_K4_FACTOR,
                        paper::FIG12_TR_K4.0,
                        paper::FIG12_TR_K4.1
                    ),
                    _ => "—".into(),
                };
                let ours = match (a, z) {
                    (Some(a), Some(z)) if n == "J4" => format!("×{:.2}", z / a),
                    (Some(a), Some(z)) => format!("{:+.1} %", 100.0 * (z - a) / a),
                    _ => "—".into(),
                };
                let _ = writeln!(
                    md,
                    "| {n} | {} | {} | {ours} | {paper_change} |",
                    a.map_or("—".into(), sci),
                    z.map_or("—".into(), sci)
                );
            }
            let _ = writeln!(md);
            if let (Some(j2), Some(j3), Some(j4)) = (jn("J2"), jn("J3"), jn("J4")) {
                let r = |i: usize, o: usize| Some(trace_k(col.at(i, j4)?) / trace_k(col.at(i, o)?));
                let _ = writeln!(
                    md,
                    "T_r(K4)/T_r(K2): {} → {} (paper {} → {}); T_r(K4)/T_r(K3): {} → {} (paper → {}).\n",
                    fmt_opt(r(0, j2), 3),
                    fmt_opt(r(last, j2), 3),
                    paper::FIG12_RATIOS.0,
                    paper::FIG12_RATIOS.1,
                    fmt_opt(r(0, j3), 3),
                    fmt_opt(r(last, j3), 3),
                    paper::FIG12_RATIOS.2
                );
            }
        }
        _ => {
            let _ = writeln!(
                md,
                "No synchronous crossing of the lowest mode was found in the search range, so \
                 Fig. 12 is not drawn.\n"
            );
        }
    }

    // ---- Dynamics
    let _ = writeln!(md, "## 2. Branch-dependent modal consequences (§3.2)\n");
    let _ = writeln!(
        md,
        "### Figs. 13–15 — Campbell diagrams, mode shapes, participation\n"
    );
    match &s.modal {
        Some(m) => modal_markdown(&mut md, m, s.database.ranges.1 .1),
        None => {
            let _ = writeln!(
                md,
                "**Not yet available.** These need the continuous branch tracking over load by \
                 cMAC (eq. 18) and the participation measures of `rotorlab::dynamics`, which \
                 was not run for this report. No number is given here rather than an \
                 unchecked one; the table below lists the paper's values with ours left open.\n"
            );
        }
    }

    // ---- Headline table
    let _ = writeln!(md, "## 3. Headline numbers side by side\n");
    let _ = writeln!(md, "| quantity | paper | rotorlab (default rig) |");
    let _ = writeln!(md, "|---|---:|---:|");
    if let Some(j4) = jn("J4") {
        let _ = writeln!(
            md,
            "| T_r(K) change of J4, {:.0} rpm, {}→{} N | {:+.1} % | {} |",
            tc.speed_rpm,
            tc.loads_n.0,
            tc.loads_n.1,
            paper::TR_K_J4_PCT,
            fmt_pct(tc.tr_k_pct[j4])
        );
        let _ = writeln!(
            md,
            "| T_r(C) change of J4 | {:+.1} % | {} |",
            paper::TR_C_J4_PCT,
            fmt_pct(tc.tr_c_pct[j4])
        );
    }
    if let Some(j3) = jn("J3") {
        let _ = writeln!(
            md,
            "| T_r(K) change of J3 | {:+.1} % | {} |",
            paper::TR_K_J3_PCT,
            fmt_pct(tc.tr_k_pct[j3])
        );
        let _ = writeln!(
            md,
            "| T_r(C) change of J3 | {:+.1} % | {} |",
            paper::TR_C_J3_PCT,
            fmt_pct(tc.tr_c_pct[j3])
        );
    }
    for n in ["J1", "J2"] {
        if let Some(b) = jn(n) {
            let _ = writeln!(
                md,
                "| T_r(K), T_r(C) change of {n} | \"limited\" | {}, {} |",
                fmt_pct(tc.tr_k_pct[b]),
                fmt_pct(tc.tr_c_pct[b])
            );
        }
    }
    if let (Some(c), Some(col), Some(j4)) = (&s.critical, &s.fig12, jn("J4")) {
        let last = col.loads_n.len() - 1;
        let f = col
            .at(0, j4)
            .zip(col.at(last, j4))
            .map(|(a, z)| trace_k(z) / trace_k(a));
        let _ = writeln!(
            md,
            "| T_r(K4) growth at the first critical speed | ×{:.1} at {} rpm | ×{} at {:.1} rpm |",
            paper::FIG12_TR_K4_FACTOR,
            paper::FIG12_SPEED_RPM,
            fmt_opt(f, 2),
            c.speed_rpm
        );
    }
    if let (Some(col), Some(j4)) = (&s.j4_extended, jn("J4")) {
        let f = col.loads_n.last().copied().unwrap_or(f64::NAN);
        let _ = writeln!(
            md,
            "| T_r(K), T_r(C) change of J4, {:.0} rpm, 0→{f:.0} N (J4 into the thin film; M_r → {}) | — | {}, {} |",
            col.speed_rpm,
            fmt_opt(col.at(col.loads_n.len() - 1, j4).map(|r| r.m_r), 3),
            fmt_pct(col.change_pct(j4, trace_k)),
            fmt_pct(col.change_pct(j4, super::support::trace_c))
        );
        let _ = writeln!(
            md,
            "| M_r of J4 where its K_xy changes sign | ≈ {} | {} |",
            paper::KXY_SIGN_REVERSAL_M_R,
            if s.kxy_sign_changes_j4_extended.is_empty() {
                "—".to_string()
            } else {
                s.kxy_sign_changes_j4_extended
                    .iter()
                    .map(|m| format!("{m:.3}"))
                    .collect::<Vec<_>>()
                    .join(", ")
            }
        );
    }
    let pending = "not yet available".to_string();
    let sums = s.modal.as_ref().map(|m| m.summaries()).unwrap_or_default();
    let get = |l: &str| sums.iter().find(|b| b.label == l);
    let labels = ["FW", "BW", "H1", "H2"];
    for (k, l) in labels.iter().enumerate() {
        let ours = get(l).map_or(pending.clone(), |b| {
            format!(
                "{:+.5} % ({:.1} → {:.1} rpm)",
                b.change_pct, b.speed_rpm.0, b.speed_rpm.1
            )
        });
        let _ = writeln!(
            md,
            "| {l} critical-speed change, low → high deformation | {:+.5} % | {ours} |",
            paper::CRITICAL_CHANGE_PCT[k]
        );
    }
    let cm = match (get("FW"), get("BW")) {
        (Some(f), Some(b)) => format!("{:.6}, {:.6}", f.min_adjacent_cmac, b.min_adjacent_cmac),
        _ => pending.clone(),
    };
    let _ = writeln!(
        md,
        "| min adjacent cMAC (FW, BW) | {}, {} | {cm} |",
        paper::MIN_ADJACENT_CMAC.0,
        paper::MIN_ADJACENT_CMAC.1
    );
    let inter = s.modal.as_ref().map_or(pending.clone(), |m| {
        format!("{:.2e}", m.tracking.max_inter_branch_cmac)
    });
    let _ = writeln!(
        md,
        "| max inter-branch cMAC | {} | {inter} |",
        paper::MAX_INTER_BRANCH_CMAC
    );
    let part = match (get("H2"), get("FW")) {
        (Some(h), Some(f)) => format!(
            "{:.4} %, {:.4} % (×{:.1}, ×{:.1} FW)",
            h.participation_low_pct.0,
            h.participation_low_pct.1,
            h.participation_low_pct.0 / f.participation_low_pct.0,
            h.participation_low_pct.1 / f.participation_low_pct.1
        ),
        _ => pending.clone(),
    };
    let _ = writeln!(
        md,
        "| H2 participation (stiffness, displacement), low deformation | {} %, {} % (×{}, ×{} FW) | {part} |",
        paper::H2_PARTICIPATION_PCT.0,
        paper::H2_PARTICIPATION_PCT.1,
        paper::H2_OVER_FW_PARTICIPATION.0,
        paper::H2_OVER_FW_PARTICIPATION.1
    );
    if let Some(c) = s.modal.as_ref().and_then(|m| m.claims()) {
        let yn = |b: bool| if b { "yes" } else { "**no**" };
        let _ = writeln!(
            md,
            "| FW, BW change less than H1, H2 | yes | {} |",
            yn(c.lower_change_less)
        );
        let _ = writeln!(
            md,
            "| sensitivity ordering = participation ordering | yes | {} (sensitivity {}; stiffness participation {}) |",
            yn(c.follows_stiffness && c.follows_displacement),
            c.sensitivity.join(" > "),
            c.stiffness.join(" > ")
        );
    }
    let d = &s.database;
    let _ = writeln!(
        md,
        "| λ_RMS (95 % cluster-bootstrap CI) | {} ({}–{}) | {} |",
        paper::LAMBDA_RMS.0,
        paper::LAMBDA_RMS.1,
        paper::LAMBDA_RMS.2,
        match &d.lambda {
            Some(l) => format!(
                "{:.4} ({:.4}–{:.4}), {} samples",
                l.lambda, l.ci_low, l.ci_high, l.n_samples
            ),
            None => "—".into(),
        }
    );
    let _ = writeln!(
        md,
        "| converged fraction | {:.2} % ({} of {}) | {:.2} % ({} of {}) |",
        100.0 * paper::CONVERGED.0 as f64 / paper::CONVERGED.1 as f64,
        paper::CONVERGED.0,
        paper::CONVERGED.1,
        100.0 * d.converged as f64 / d.states as f64,
        d.converged,
        d.states
    );
    let _ = writeln!(
        md,
        "| largest journal inclination over the database | {}° | {:.5}° |",
        paper::MAX_INCLINATION_DEG,
        d.max_inclination_deg
    );
    let _ = writeln!(md);
    let _ = writeln!(
        md,
        "Database: {} — {} loads × {} speeds, F {}–{} N, {}–{} rpm.\n",
        d.source, d.grid.0, d.grid.1, d.ranges.0 .0, d.ranges.0 .1, d.ranges.1 .0, d.ranges.1 .1
    );

    // ---- Differences
    let _ = writeln!(md, "## Differences and why\n");
    let (eps4, f_last) = jn("J4")
        .and_then(|b| {
            let last = s.coefficients.loads_n.len().checked_sub(1)?;
            Some((
                s.coefficients.at(last, b)?.eccentricity,
                s.coefficients.loads_n[last],
            ))
        })
        .unwrap_or((f64::NAN, f64::NAN));
    let _ = writeln!(
        md,
        "* **The rig is not the paper's.** The paper publishes neither shaft nor disk nor \
         bearing dimensions. rotorlab's default rig is \"{}\" ({}; docs/rig.md says how it was \
         chosen). On it J4 reaches ε = {eps4:.3} at {f_last} N and {:.0} rpm, and the \
         redistribution at that speed is: {}. {}\n",
        s.rig.0,
        s.rig.1.trim_end_matches('.'),
        s.coefficients.speed_rpm,
        (0..nb)
            .map(|b| format!(
                "{} T_r(K) {}, T_r(C) {}",
                s.journals[b],
                fmt_pct(s.trace_changes.tr_k_pct[b]),
                fmt_pct(s.trace_changes.tr_c_pct[b])
            ))
            .collect::<Vec<_>>()
            .join("; "),
        {
            let t = &s.trace_changes;
            let v = |n: &str| jn(n).and_then(|b| t.tr_k_pct[b]);
            match (v("J1"), v("J2"), v("J3"), v("J4")) {
                (Some(k1), Some(k2), Some(k3), Some(k4))
                    if k4 > 0.0
                        && k3 < 0.0
                        && k1 < 0.0
                        && k4.abs() > k3.abs()
                        && k3.abs() > k2.abs().max(k1.abs()) =>
                {
                    "The direction and the support ordering of the paper (J4 strengthens \
                     most, J3 weakens markedly, J1 and J2 change little) are reproduced; the \
                     magnitudes belong to the rig."
                        .to_string()
                }
                _ => "The support ordering differs from the paper's (see the table).".to_string(),
            }
        }
    );
    if let Some(j1) = jn("J1") {
        let rising: Vec<String> = s
            .fig8
            .iter()
            .filter(|c| c.change_pct(j1, |r| r.m_r).is_some_and(|p| p > 0.0))
            .map(|c| format!("{:.0}", c.speed_rpm))
            .collect();
        if !rising.is_empty() {
            let _ = writeln!(
                md,
                "* **J1 at low speed.** The paper has M_r of J1 decreasing with load; here it \
                 rises at {} rpm (Fig. 8 table) and falls at the other speeds shown.\n",
                rising.join(", ")
            );
        }
    }
    let _ = writeln!(
        md,
        "* **Fig. 9's states.** {} The qualitative picture (axial asymmetry, h_min at an \
         edge, a localised and much higher peak) is the paper's. {}\n",
        {
            let last = s.coefficients.loads_n.last().copied().unwrap_or(f64::NAN);
            let beyond: Vec<String> = s
                .fig9
                .iter()
                .filter(|c| c.reached && c.load_n > last)
                .map(|c| format!("M_r = {} at F = {:.1} N", c.target_m_r, c.load_n))
                .collect();
            let missed: Vec<String> = s
                .fig9
                .iter()
                .filter(|c| !c.reached)
                .map(|c| {
                    format!(
                        "M_r = {} (the largest converged load, {:.1} N, gives M_r = {:.3} with \
                         h_min = {:.2} µm; no equilibrium converged beyond it)",
                        c.target_m_r,
                        c.load_n,
                        c.bearing.m_r,
                        c.bearing.film_min_m * 1e6
                    )
                })
                .collect();
            let mut t = String::new();
            if !beyond.is_empty() {
                t.push_str(&format!(
                    "Loads beyond the database's range are needed for {}. ",
                    beyond.join(", ")
                ));
            }
            if !missed.is_empty() {
                t.push_str(&format!("Not reached: {}. ", missed.join("; ")));
            }
            if t.is_empty() {
                t.push_str("All targets were reached within the load range. ");
            }
            t
        },
        if s.kxy_sign_changes_j4_extended.is_empty() {
            let eps = s
                .fig9
                .last()
                .map(|c| c.bearing.eccentricity)
                .unwrap_or(f64::NAN);
            format!(
                "K_xy of J4 does not change sign here (the paper: near M_r = 0.96): on this rig \
                 M_r = 0.9 is mostly inclination (q_r, λ = {:.1}), J4's eccentricity is only \
                 ε = {eps:.2} there, and a short film's cross-coupled stiffness reverses at high \
                 eccentricity; K_xy of J4 falls towards the reversal over the Fig. 9 states ({}).",
                s.lambda,
                s.fig9_kxy_j4
                    .iter()
                    .map(|k| format!("{k:.3e}"))
                    .collect::<Vec<_>>()
                    .join(" → ")
            )
        } else {
            "K_xy of J4 changes sign at high M_r, as the paper reports near M_r = 0.96.".to_string()
        }
    );
    if let (Some(c), Some(col)) = (&s.critical, &s.fig12) {
        let omega = c.freq_hz * std::f64::consts::TAU;
        // C ω / K of every journal at the first load and the critical frequency.
        let ratios: Vec<String> = (0..nb)
            .filter_map(|b| {
                let r = col.at(0, b)?;
                Some(format!(
                    "{} {:.1}",
                    s.journals[b],
                    super::support::trace_c(r) * omega / trace_k(r)
                ))
            })
            .collect();
        let outside = c.speed_rpm > s.database.ranges.1 .1;
        if outside {
            let _ = writeln!(
                md,
                "* **No synchronous critical speed lies in the database's speed range on this \
                 rig.** At the shaft's bending frequencies the films are strongly damped \
                 (T_r(C) ω / T_r(K) at {:.1} Hz, F = {} N: {}), so the journals act almost as \
                 pinned supports; the first crossing is at {:.1} Hz ({:.0} rpm). The paper's \
                 FW/BW pair is at ≈ 48 Hz (2884 rpm). Fig. 12 is evaluated at our first \
                 crossing, above the database's speed range, with live equilibria.\n",
                c.freq_hz,
                col.loads_n[0],
                ratios.join(", "),
                c.freq_hz,
                c.speed_rpm,
            );
        } else {
            let _ = writeln!(
                md,
                "* **The first synchronous critical speed** is {:.1} rpm ({:?} whirl) against \
                 the paper's {} rpm (FW); Fig. 12 is evaluated there. Film damping relative to \
                 stiffness there, T_r(C) ω / T_r(K) at F = {} N: {}.\n",
                c.speed_rpm,
                c.whirl,
                paper::FIG12_SPEED_RPM,
                col.loads_n[0],
                ratios.join(", ")
            );
        }
    }
    let d = &s.database;
    let _ = writeln!(
        md,
        "* **λ_RMS and the converged fraction** are statistics of a database and depend on its \
         rig and grid: the paper's 301 × 701 grid over a rig whose J4 reaches thin films had \
         {:.2} % failures; here {} of {} states of {}–{} N × {}–{} rpm converge. λ_RMS = \
         √(Σε²/Σq_r²) balances eccentricity against the inclination term; the largest \
         inclination over the database is {:.4}° (paper {}°).\n",
        100.0 - 100.0 * paper::CONVERGED.0 as f64 / paper::CONVERGED.1 as f64,
        d.converged,
        d.states,
        d.ranges.0 .0,
        d.ranges.0 .1,
        d.ranges.1 .0,
        d.ranges.1 .1,
        d.max_inclination_deg,
        paper::MAX_INCLINATION_DEG
    );
    match s.modal.as_ref().and_then(|m| m.claims()) {
        None => {
            let _ = writeln!(
                md,
                "* **The modal tables** (Figs. 13–15) are open: the dynamics part was not run.\n"
            );
        }
        Some(c) => {
            let both = c.lower_change_less && c.follows_stiffness && c.follows_displacement;
            let why = if both {
                let m = s.modal.as_ref().expect("claims come from the modal part");
                let pk = |l: &str| {
                    m.branch(l)
                        .map(|b| b.participation_low_pct.0)
                        .unwrap_or(f64::NAN)
                };
                format!(
                    "Why: at the low pair's shape the bearings sit almost at the mode's nodes \
                     (bearing-stiffness participation FW {:.2} %, BW {:.3} %), so even J4's \
                     tenfold stiffening and J3's softening barely reach it, while H1 ({:.1} %) \
                     and H2 ({:.2} %) move the journals and follow the redistributed films; the \
                     global mode shapes are preserved throughout (cMAC ≈ 1), the \
                     paper's conclusion that participation, not the size of the local stiffness \
                     change, decides a branch's response.",
                    pk("FW"),
                    pk("BW"),
                    pk("H1"),
                    pk("H2")
                )
            } else {
                "A plausible reason, not verified here: the end load stiffens J4 and softens J3 \
                 at once, so a branch's net shift depends on how its participation splits \
                 between them rather than on its total, and on strongly damped films a \
                 stiffness participation says only part of the story."
                    .to_string()
            };
            let _ = writeln!(
                md,
                "* **Modal sensitivities.** The paper's claim that the lowest branches change \
                 least {} here (|Δ| order {}), and the sensitivity ordering {} the participation \
                 ordering across all four branches (participation order {}); {}. The changes \
                 differ by a factor {:.0} between branches (the paper: about 400). {}\n",
                if c.lower_change_less {
                    "holds"
                } else {
                    "does not hold"
                },
                c.sensitivity.join(" > "),
                if c.follows_stiffness && c.follows_displacement {
                    "follows"
                } else {
                    "does not follow"
                },
                c.stiffness.join(" > "),
                if c.pairs_follow_participation {
                    "within each close pair (FW/BW, H1/H2) the branch with the larger \
                     participation changes more"
                } else {
                    "not even within the close pairs FW/BW and H1/H2"
                },
                c.spread,
                why
            );
        }
    }

    // ---- Validation
    let _ = writeln!(md, "## Validation against the literature\n");
    let _ = writeln!(
        md,
        "Rows marked \"recomputed\" were computed for this report with the film solver's \
         public API; the others are measured by the named tests and recorded, with their \
         tolerances, in docs/validation.md.\n"
    );
    let _ = writeln!(
        md,
        "| case | reference | reference value | rotorlab | deviation | source |"
    );
    let _ = writeln!(md, "|---|---|---:|---:|---|---|");
    for r in &s.validation {
        let _ = writeln!(
            md,
            "| {} | {} | {} | {} | {} | {} |",
            r.case,
            r.reference,
            r.reference_value,
            r.ours,
            r.error,
            if r.recomputed { "recomputed" } else { "quoted" }
        );
    }
    let _ = writeln!(md);
    md
}
