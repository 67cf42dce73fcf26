//! Appearance shared by all charts: device-pixel scale, font size and family.

use serde::{Deserialize, Serialize};

use super::error::PlotError;

/// Appearance shared by all charts.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Style {
    /// Device pixels per CSS pixel (the page passes `devicePixelRatio`; 1 for SVG). Font
    /// sizes, line widths, marker sizes and margins are multiplied by it.
    pub scale: f64,
    /// Base font size in CSS px (tick labels, legend); titles are 1.2× this.
    pub font_size: f64,
    /// CSS font family. Natively this family name is bound to the embedded DejaVu Sans.
    pub font_family: String,
}

impl Default for Style {
    fn default() -> Self {
        Style {
            scale: 1.0,
            font_size: 13.0,
            font_family: "sans-serif".to_string(),
        }
    }
}

impl Style {
    /// The default style at a device-pixel ratio (`window.devicePixelRatio` in the page).
    pub fn with_scale(scale: f64) -> Self {
        Style {
            scale,
            ..Style::default()
        }
    }

    pub(crate) fn validate(&self) -> Result<(), PlotError> {
        if !(self.scale.is_finite() && self.scale > 0.0 && self.scale <= 16.0) {
            return Err(PlotError::InvalidStyle(format!(
                "scale must be in (0, 16], got {}",
                self.scale
            )));
        }
        if !(self.font_size.is_finite() && self.font_size >= 4.0 && self.font_size <= 72.0) {
            return Err(PlotError::InvalidStyle(format!(
                "font_size must be in [4, 72] CSS px, got {}",
                self.font_size
            )));
        }
        if self.font_family.trim().is_empty() {
            return Err(PlotError::InvalidStyle("font_family is empty".to_string()));
        }
        Ok(())
    }

    /// A length in CSS px converted to device px.
    pub(crate) fn px(&self, css: f64) -> f64 {
        css * self.scale
    }

    /// A length in CSS px converted to whole device px (at least 1).
    pub(crate) fn pxi(&self, css: f64) -> i32 {
        (css * self.scale).round().max(1.0) as i32
    }

    /// A line width in CSS px converted to a whole stroke width in device px (at least 1).
    pub(crate) fn stroke(&self, css: f64) -> u32 {
        (css * self.scale).round().max(1.0) as u32
    }
}
