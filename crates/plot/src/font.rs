//! The one font of every figure: DejaVu Sans, embedded (from the `dejavu` crate), so that the
//! PNG's text is the same on every machine and needs no font installed. The layout measures
//! texts by its advance widths (ttf-parser); resvg draws them with it (rustybuzz shaping).

use std::collections::HashMap;
use std::sync::OnceLock;

/// The family name the SVG asks for (with `sans-serif` after it for other viewers).
pub const FAMILY: &str = "DejaVu Sans";

/// The font file (TrueType).
pub fn data() -> &'static [u8] {
    dejavu::sans::regular()
}

/// Advance widths in em of the characters met so far, and the em of a missing glyph.
struct Metrics {
    advances: HashMap<char, f64>,
    fallback: f64,
}

fn metrics() -> &'static Metrics {
    static M: OnceLock<Metrics> = OnceLock::new();
    M.get_or_init(|| {
        let mut m = Metrics {
            advances: HashMap::new(),
            fallback: 0.6,
        };
        let Ok(face) = ttf_parser::Face::parse(data(), 0) else {
            return m;
        };
        let em = face.units_per_em() as f64;
        // every character the font maps: the table is read once
        if let Some(cmap) = face.tables().cmap {
            for sub in cmap.subtables.into_iter().filter(|s| s.is_unicode()) {
                sub.codepoints(|cp| {
                    let Some(c) = char::from_u32(cp) else { return };
                    if let Some(w) = sub.glyph_index(cp).and_then(|g| face.glyph_hor_advance(g)) {
                        m.advances.insert(c, w as f64 / em);
                    }
                });
            }
        }
        m.fallback = m.advances.get(&'0').copied().unwrap_or(0.6);
        m
    })
}

/// Whether the font has a glyph for `c`.
pub fn has_glyph(c: char) -> bool {
    metrics().advances.contains_key(&c)
}

/// The advance width of `s` at font size `size` (no kerning: within a percent of the shaped
/// width for the texts of the figures).
pub fn width(s: &str, size: f64) -> f64 {
    let m = metrics();
    s.chars()
        .map(|c| m.advances.get(&c).copied().unwrap_or(m.fallback))
        .sum::<f64>()
        * size
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn widths_are_the_fonts() {
        // DejaVu Sans: '0' to '9' are 0.636 em (1303/2048), a space 0.318 em
        assert!(
            (width("0", 10.0) - 6.362).abs() < 0.01,
            "{}",
            width("0", 10.0)
        );
        assert!((width("00", 10.0) - 2.0 * width("0", 10.0)).abs() < 1e-12);
        assert!(width("i", 10.0) < width("m", 10.0) / 2.0);
        for c in ['μ', 'ε', 'λ', 'ω', 'Δ', '−', '×', '√', 'ν'] {
            assert!(has_glyph(c), "{c}");
        }
        assert_eq!(width("", 12.0), 0.0);
    }
}
