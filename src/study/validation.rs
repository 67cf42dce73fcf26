//! The report's validation section: the literature comparisons of docs/validation.md. The
//! film-solver comparisons are recomputed here with the public film API (they are cheap);
//! the rotor comparisons are quoted from the tests that assert them.

use serde::Serialize;

use super::StudyError;
use crate::film::reference::{long_bearing_force_rt, short_bearing_xy};
use crate::film::{Bearing, FilmSolver, Grid, JournalState};

/// One comparison with a reference.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct ValidationRow {
    /// What is compared.
    pub case: String,
    /// The reference (publication or closed form).
    pub reference: String,
    /// The reference value (text, with unit).
    pub reference_value: String,
    /// rotorlab's value (text, with unit).
    pub ours: String,
    /// The deviation (text).
    pub error: String,
    /// Whether the value was computed for this report (`false`: quoted from the test named
    /// in `reference`, see docs/validation.md).
    pub recomputed: bool,
}

const RPM3000: f64 = crate::units::rpm_to_rad_s(3000.0);

fn max_rel(a: &[[f64; 2]; 2], b: &[[f64; 2]; 2]) -> f64 {
    let scale = b.iter().flatten().fold(0.0f64, |m, v| m.max(v.abs()));
    a.iter()
        .flatten()
        .zip(b.iter().flatten())
        .fold(0.0f64, |m, (x, y)| m.max((x - y).abs()))
        / scale
}

/// The paper's Table 1 (maximum pressure under inclination; D 60 mm, L/D 1.1, C 30 µm,
/// μ 9 mPa·s, 3000 rpm) at the ε = 0.82, α = φ + 30° of docs/validation.md, grid 144 × 41.
fn table1(rows: &mut Vec<ValidationRow>) -> Result<(), StudyError> {
    let paper = [33.4, 39.5, 62.9, 371.3];
    let sun_gui = [31.2, 38.0, 62.2, 409.8];
    let lv = [33.0, 39.4, 64.4, 414.8];
    let b = Bearing::new(0.06, 1.1 * 0.06, 30e-6, 9e-3)?.with_grid(Grid::new(144, 41));
    let mut solver = FilmSolver::new(&b)?;
    let phi = 0.6;
    for (k, gamma_deg) in [0.0f64, 0.004, 0.007, 0.010].into_iter().enumerate() {
        let state = JournalState::from_polar(
            0.82,
            phi,
            gamma_deg.to_radians(),
            phi + std::f64::consts::PI / 6.0,
        );
        let p = solver.solve(&state, RPM3000)?.pressure_max_pa / 1e6;
        rows.push(ValidationRow {
            case: format!("p_max at γ = {gamma_deg:.3}° (paper Table 1, ε = 0.82, α = φ + 30°)"),
            reference: "paper Table 1 (present study); Sun and Gui (2004); Lv et al. (2018)".into(),
            reference_value: format!("{} / {} / {} MPa", paper[k], sun_gui[k], lv[k]),
            ours: format!("{p:.1} MPa"),
            error: format!(
                "{:+.1} % / {:+.1} % / {:+.1} %",
                100.0 * (p - paper[k]) / paper[k],
                100.0 * (p - sun_gui[k]) / sun_gui[k],
                100.0 * (p - lv[k]) / lv[k]
            ),
            recomputed: true,
        });
    }
    Ok(())
}

/// Ocvirk short bearing, ε = 0.5, L/D = 0.05 (grid 288 × 9), and the Richardson
/// extrapolation with L/D = 0.1 that removes the O((L/D)²) model error.
fn ocvirk(rows: &mut Vec<ValidationRow>) -> Result<(), StudyError> {
    let (eps, phi) = (0.5, 0.7);
    let state = JournalState::from_polar(eps, phi, 0.0, 0.0);
    let run = |ld: f64| -> Result<_, StudyError> {
        let b = Bearing::new(0.05, 0.05 * ld, 50e-6, 0.01)?.with_grid(Grid::new(288, 9));
        let (_, co) = FilmSolver::new(&b)?.coefficients(&state, RPM3000)?;
        Ok((b, co))
    };
    let (b1, c1) = run(0.05)?;
    let (_, c2) = run(0.1)?;
    let r = short_bearing_xy(&b1, eps, phi, RPM3000);
    let ex = |a: &[[f64; 2]; 2], b: &[[f64; 2]; 2]| {
        let mut o = [[0.0; 2]; 2];
        for i in 0..2 {
            for j in 0..2 {
                o[i][j] = (4.0 * a[i][j] - b[i][j] / 8.0) / 3.0;
            }
        }
        o
    };
    for (name, ours, ext, refm) in [
        ("K", &c1.k, ex(&c1.k, &c2.k), &r.k),
        ("C", &c1.c, ex(&c1.c, &c2.c), &r.c),
    ] {
        rows.push(ValidationRow {
            case: format!("all four {name}_ij, short bearing L/D = 0.05, ε = 0.5"),
            reference: "Ocvirk short-bearing closed form (src/film/reference.rs)".into(),
            reference_value: "closed form".into(),
            ours: "grid 288 × 9".into(),
            error: format!(
                "largest deviation {:.2} % of the largest {name}_ij; Richardson in (L/D)²: {:.3} %",
                100.0 * max_rel(ours, refm),
                100.0 * max_rel(&ext, refm)
            ),
            recomputed: true,
        });
    }
    Ok(())
}

/// Gümbel long bearing (half-Sommerfeld), ε = 0.6, L/D = 8 and 16.
fn gumbel(rows: &mut Vec<ValidationRow>) -> Result<(), StudyError> {
    let eps = 0.6;
    let state = JournalState::from_polar(eps, 0.0, 0.0, 0.0);
    let mut out = Vec::new();
    for ld in [8.0, 16.0] {
        let nz = (16.0 * ld) as usize + 1;
        let b = Bearing::new(0.05, 0.05 * ld, 50e-6, 0.01)?.with_grid(Grid::new(96, nz));
        let sol = FilmSolver::new(&b)?.solve(&state, RPM3000)?;
        let f = long_bearing_force_rt(&b, eps, RPM3000);
        out.push((ld, sol.force_n, f));
    }
    let w = |f: [f64; 2]| f[0].hypot(f[1]);
    for (ld, f, r) in &out {
        rows.push(ValidationRow {
            case: format!("load capacity, L/D = {ld}, ε = 0.6"),
            reference: "Gümbel long-bearing closed form (no end leakage)".into(),
            reference_value: format!("{:.1} N", w(*r)),
            ours: format!("{:.1} N", w(*f)),
            error: format!(
                "{:.2} % deficit (end leakage, ∝ D/L)",
                100.0 * (1.0 - w(*f) / w(*r))
            ),
            recomputed: true,
        });
    }
    let (_, f8, _) = out[0];
    let (_, f16, r16) = out[1];
    let ext = [
        2.0 * f16[0] / 16.0 - f8[0] / 8.0,
        2.0 * f16[1] / 16.0 - f8[1] / 8.0,
    ];
    let refu = [r16[0] / 16.0, r16[1] / 16.0];
    rows.push(ValidationRow {
        case: "load per unit length, Richardson 2 F(16)/16 − F(8)/8".into(),
        reference: "Gümbel long-bearing closed form".into(),
        reference_value: format!("{:.1} N per L/D", w(refu)),
        ours: format!("{:.1} N per L/D", w(ext)),
        error: format!("{:.2} %", 100.0 * (w(ext) - w(refu)).abs() / w(refu)),
        recomputed: true,
    });
    Ok(())
}

/// Rotor comparisons with exact solutions, as measured by tests/rotor_validation.rs and
/// recorded in docs/validation.md (not recomputed here).
fn rotor_quoted(rows: &mut Vec<ValidationRow>) {
    let q = |case: &str, reference: &str, error: &str| ValidationRow {
        case: case.into(),
        reference: format!("{reference} (tests/rotor_validation.rs)"),
        reference_value: "exact".into(),
        ours: "FE".into(),
        error: error.into(),
        recomputed: false,
    };
    rows.push(q(
        "pinned–pinned Timoshenko beam at rest, L/D = 10, 40 elements, modes 1–3",
        "Timoshenko frequency equation",
        "+4.5e-6, +6.7e-5, +3.0e-4 (relative)",
    ));
    rows.push(q(
        "same beam spinning at 5000 rad/s, FW/BW modes 1–3",
        "Timoshenko frequency equation with gyroscopic term",
        "FW 5.3e-6 / 7.2e-5 / 3.2e-4, BW 4.9e-6 / 6.7e-5 / 3.0e-4",
    ));
    rows.push(q(
        "rigid rotor on two isotropic springs: bounce and FW/BW tilt, Ω = 0 and 1000 rad/s",
        "closed form",
        "≤ 2.2e-6 (relative)",
    ));
    rows.push(q(
        "overhung disk on a massless cantilever, Ω = 0, 200, 1000 rad/s",
        "closed form with Timoshenko tip flexibility",
        "≤ 2e-15 (relative)",
    ));
    rows.push(q(
        "free–free shaft, first elastic pair",
        "Euler–Bernoulli 4.730² √(EI/ρA)/L²",
        "0.99762 × EB (shear and rotary inertia, L/D = 33)",
    ));
}

/// All rows; `film` = recompute the film comparisons (≈ 1 s), else only quote the rotor rows.
pub fn validation_rows(film: bool) -> Result<Vec<ValidationRow>, StudyError> {
    let mut rows = Vec::new();
    if film {
        table1(&mut rows)?;
        ocvirk(&mut rows)?;
        gumbel(&mut rows)?;
    }
    rotor_quoted(&mut rows);
    Ok(rows)
}
