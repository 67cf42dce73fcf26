//! The rotor: model files, Timoshenko shaft elements, rigid disks, supports, assembly of the
//! global matrices and modal analysis (paper §2.2 and the structural part of eq. 15).
//!
//! Conventions (docs/theory.md): x right, y down, z along the shaft from its left end, spin
//! Ω > 0 about +z; per node q = [x, φx, y, φy] with φx ≈ dx/dz, φy ≈ dy/dz (eq. 2).
//!
//! * [`model`] — the model and its TOML format (docs/model-format.md);
//! * [`element`] — the Timoshenko element (eqs. 1–2), [`disk`] — rigid disks;
//! * [`assembly`] — global M, K_s, G, C_s, supports, load vectors, eq. 4 slopes,
//!   static condensation;
//! * [`support_table`] — linear supports tabulated over speed;
//! * [`eig`] — the state-space quadratic eigen-solve (faer), [`modal`] — modes, whirl,
//!   cMAC (eq. 18).

pub mod assembly;
pub mod disk;
pub mod eig;
pub mod element;
pub mod error;
mod limits;
pub mod modal;
pub mod model;
pub mod support_table;
mod write;

pub use assembly::{
    dof, solve_static, Assembly, Condensation, Dof, JournalSupport, LinearSupportAt,
    SupportCoefficients, TabulatedSupportAt, DOF_PER_NODE,
};
pub use eig::{quadratic_eigen, quadratic_eigen_reduced, Complex64, QuadraticEigen};
pub use element::TimoshenkoElement;
pub use error::{ModelError, RotorError};
pub use modal::{cmac, modal_analysis, ModalAnalysis, ModalMethod, Mode, Whirl};
pub use model::{
    Cavitation, Disk, EndLoad, Groove, JournalBearing, LinearSupport, Material, RotorModel,
    ShaftSegment, StructuralDamping, Support, SupportKind, DEFAULT_RIG_TOML, GRAVITY,
};
pub use support_table::{TableValue, TabulatedSupport};
