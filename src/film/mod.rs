//! One hydrodynamic journal bearing: film geometry (eqs. 7–8), the finite-length Reynolds
//! equation (eqs. 9–10), forces and moments (eq. 11) and the dynamic coefficients (eq. 16).

pub mod geometry;

pub use geometry::film_thickness;
