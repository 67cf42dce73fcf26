//! ROSS rotor files: import into rotorlab's model and export back (issue 15).
//!
//! ROSS (ross-rotordynamics 2.x, `Rotor.save`) writes one TOML table per element, named
//! `<Class>_<tag>`: `ShaftElement_…` (L, idl, odl, idr, odr, n, flags, per-element
//! proportional damping α, β, and a `.material` sub-table with rho, E, G_s),
//! `DiskElement_…` (n, m, Id, Ip), `BearingElement_…` / `SealElement_…` (n, optional
//! n_link, kxx…cyy, kzz, czz, mxx…mzz as arrays over `frequency`, rad/s), `PointMass_…`
//! (n, m, mx, my, mz), plus `ross_version` and `[parameters]`.
//!
//! **Mapping** (docs/model-format.md, "ROSS files"). ROSS models 6 DOF per node; rotorlab
//! the 4 lateral ones, so axial and torsional data (kzz, czz, mzz of supports, mz of point
//! masses) are dropped with a warning — the lateral dynamics do not depend on them in
//! ROSS's linear model. Element n joins nodes n and n + 1; node numbers are kept. Shaft
//! element → one uniform segment (n = 1); disk → disk; point mass → a disk of that mass
//! with zero inertia; bearing or seal → a linear support, tabulated over speed when it has
//! more than one frequency. Uniform per-element (α, β) → Rayleigh damping.
//!
//! **Approximations, each with a warning:** tapered elements → the mean diameters; layered
//! elements (several on the same n) → one equivalent section (A, I, EA-, EI-, ρA- and
//! GA-weighted material); tables of ≥ 3 frequencies are interpolated linearly (ROSS fits
//! a spline); a shear coefficient other than Cowper's; α ≠ 0 with disks (rotorlab's α_M
//! multiplies the whole mass matrix, ROSS's the shaft elements only).
//!
//! **Errors** ([`RossError::Unsupported`], naming the element tag): magnetic bearings
//! (controller keys), other element classes (tilting pads, couplings, gears …), bearings
//! linking two nodes (`n_link`: support structures, coaxial shafts), gaps in the element
//! numbers (a second shaft), nodes off the shaft, added-mass coefficients, anisotropic point
//! masses, elements without shear, rotary inertia or gyroscopic terms, axial force or
//! torque, per-element damping that differs between elements.

mod error;
mod export;
mod import;

pub use error::RossError;
pub use export::{export_ross, Exported};
pub use import::{import_ross, Imported};
