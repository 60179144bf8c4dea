//! The pictures' typeface: DejaVu Sans (`scene/fonts/DejaVuSans.ttf`, free
//! under the Bitstream Vera licence, `scene/fonts/LICENSE`), embedded in the
//! runner and registered with plotters' `ab_glyph` renderer under [`FAMILY`],
//! so that text looks the same on every machine (no system font lookup).

use std::sync::Once;

use plotters::style::FontStyle;

/// The family name the pictures ask plotters for.
pub const FAMILY: &str = "sans-serif";

static FONT: &[u8] = include_bytes!("../fonts/DejaVuSans.ttf");

/// Registers the embedded font (once; later calls do nothing). Every
/// picture calls this before drawing text.
pub fn register() {
    static ONCE: Once = Once::new();
    ONCE.call_once(|| {
        // the embedded file is a valid TrueType font (tested below)
        let _ = plotters::style::register_font(FAMILY, FontStyle::Normal, FONT);
    });
}

#[cfg(test)]
mod tests {
    use super::*;
    use plotters::style::{FontDesc, IntoFont};

    #[test]
    fn the_embedded_font_lays_text_out() {
        assert!(plotters::style::register_font("check", FontStyle::Normal, FONT).is_ok());
        register();
        let font: FontDesc = (FAMILY, 20.0).into_font();
        let (w, h) = font.box_size("t = 10.0 ns").unwrap();
        // about half an em a character, an em = 20 / 1.24 px high
        assert!((60..=140).contains(&w), "{w}");
        assert!((12..=22).contains(&h), "{h}");
    }
}
