//! Fonts for native rendering.
//!
//! In wasm plotters measures text with the browser (DOM), so no font is embedded there.
//! Natively plotters' `ab_glyph` backend needs the font bytes: DejaVu Sans
//! (assets/fonts/DejaVuSans.ttf, Bitstream Vera licence, see assets/fonts/LICENSE-DejaVu.txt)
//! is embedded in the native build only and bound to the style's font-family name on first
//! use. SVG output still names the CSS family, so viewers render with their own sans-serif.

#[cfg(not(target_arch = "wasm32"))]
mod native {
    use plotters::style::FontStyle;
    use std::collections::HashSet;
    use std::sync::Mutex;

    static DEJAVU_SANS: &[u8] = include_bytes!("../../assets/fonts/DejaVuSans.ttf");
    static REGISTERED: Mutex<Option<HashSet<String>>> = Mutex::new(None);

    pub fn ensure(family: &str) {
        let mut guard = match REGISTERED.lock() {
            Ok(g) => g,
            Err(poisoned) => poisoned.into_inner(),
        };
        let set = guard.get_or_insert_with(HashSet::new);
        if set.contains(family) {
            return;
        }
        // A font that fails to parse would make text drawing fail with a typed backend
        // error later; the embedded file is known-good (tested), so nothing to do here.
        if plotters::style::register_font(family, FontStyle::Normal, DEJAVU_SANS).is_ok() {
            set.insert(family.to_string());
        }
    }
}

/// Makes sure text in `family` can be measured (natively: binds it to DejaVu Sans).
#[cfg(not(target_arch = "wasm32"))]
pub(crate) fn ensure(family: &str) {
    native::ensure(family);
}

/// In wasm the browser measures and renders text: nothing to register.
#[cfg(target_arch = "wasm32")]
pub(crate) fn ensure(_family: &str) {}
