//! rotorlab — a flexible multi-support journal-bearing rotor, from the Reynolds equation
//! to Campbell diagrams, built to run in the browser.
//!
//! The physics core (everything except [`view`], [`plot`], [`study`] and [`web`]) is pure
//! Rust with no wasm or JavaScript dependency, knows nothing of charts or the browser and is
//! tested natively. Module map, one module per physical idea:
//!
//! * [`film`] — oil-film geometry, the finite-length Reynolds solve, forces, moments and the
//!   eight dynamic coefficients of one journal bearing (paper §2.3, eqs. 7–11, 16).
//! * [`database`] — the offline load × speed coefficient database: binary format, bilinear
//!   lookup with the fill rule, λ_RMS, shards (paper §2.4 end, §2.6 end).
//! * [`equilibrium`] — the coupled shaft–oil-film equilibrium of all journals, M_r and the
//!   converged coefficients (paper §2.4, eqs. 3–6, 12–14).
//! * [`rotor`] — rotor model files, Timoshenko shaft elements, assembly and modal analysis
//!   (paper §2.2, eqs. 1–2, 15).
//! * [`ross`] — import and export of ROSS (ross-rotordynamics 2.x) rotor files.
//! * [`dynamics`] — Campbell diagrams, synchronous critical speeds, cMAC branch tracking over
//!   speed and end load, support participation and unbalance response on the database or on
//!   live equilibria (paper §2.5, §3.2, eqs. 15–18).
//! * [`view`] — the presentation layer: the chart data the page and the study both use
//!   (Campbell, mode shapes, participation, database summary) and the page's dynamics
//!   session.
//! * [`plot`] — the charts of the page and the study report, generic over plotters'
//!   drawing backends (SVG natively, an HTML canvas in the page).
//! * [`study`] — the paper's §3 study on a rig: data for Figs. 8–15 and the Markdown
//!   report with SVG figures (`rotorlab study`).
//! * [`limits`] — input limits and the shared checks of user-given numbers (docs/limits.md).
//! * [`transient`] — the nonlinear transient of the rotor on its Reynolds films: journal
//!   orbits, oil whirl limit cycles, spectra and run-up cascades.
//! * [`web`] — the thin `#[wasm_bindgen]` facade used by the page in `www/`.
//!
//! Symbols follow the paper: ε eccentricity ratio, φ attitude angle, γ inclination angle,
//! α inclination azimuth, M_r flexible-deformation index.

pub mod database;
pub mod dynamics;
pub mod equilibrium;
pub mod film;
pub mod limits;
pub mod plot;
pub mod ross;
pub mod rotor;
pub mod study;
pub mod transient;
pub mod units;
pub mod view;
pub mod web;

/// The crate version, as built.
pub const VERSION: &str = env!("CARGO_PKG_VERSION");
