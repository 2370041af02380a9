//! The PNG: the figure's own SVG ([`crate::svg`]) rendered by resvg (usvg's tree, tiny-skia's
//! anti-aliased rasteriser, rustybuzz's text shaping) with the embedded DejaVu Sans as the
//! only font, then encoded by the png crate as 8-bit RGB. The same bytes on every run and
//! machine: no system font is looked up.

use resvg::tiny_skia::{Pixmap, Transform};
use resvg::usvg::{self, fontdb};
use std::sync::{Arc, OnceLock};

/// The font database of the PNG: DejaVu Sans alone, also as every generic family, so that
/// whatever family a text asks for it is drawn in the font the layout measured.
fn fonts() -> Arc<fontdb::Database> {
    static DB: OnceLock<Arc<fontdb::Database>> = OnceLock::new();
    DB.get_or_init(|| {
        let mut db = fontdb::Database::new();
        db.load_font_source(fontdb::Source::Binary(Arc::new(crate::font::data())));
        db.set_sans_serif_family(crate::font::FAMILY);
        db.set_serif_family(crate::font::FAMILY);
        db.set_monospace_family(crate::font::FAMILY);
        Arc::new(db)
    })
    .clone()
}

/// What can go wrong turning an SVG into pixels (never with the writer's own documents;
/// the errors are kept for a caller that renders other SVG).
#[derive(Debug, thiserror::Error)]
pub enum RenderError {
    #[error("the SVG does not parse: {0}")]
    Svg(String),
    #[error("a {0} x {1} image is empty or too large")]
    Size(u32, u32),
    #[error("PNG encoding failed: {0}")]
    Encode(String),
}

/// Pixels of `svg` at `scale` pixels per unit, on white: (width, height, RGB rows).
pub fn rasterise(svg: &str, scale: f32) -> Result<(u32, u32, Vec<u8>), RenderError> {
    let opt = usvg::Options {
        font_family: crate::font::FAMILY.into(),
        fontdb: fonts(),
        ..usvg::Options::default()
    };
    let tree = usvg::Tree::from_str(svg, &opt).map_err(|e| RenderError::Svg(e.to_string()))?;
    let size = tree.size();
    let w = (size.width() * scale).round().max(1.0) as u32;
    let h = (size.height() * scale).round().max(1.0) as u32;
    let mut pm = Pixmap::new(w, h).ok_or(RenderError::Size(w, h))?;
    pm.fill(resvg::tiny_skia::Color::WHITE);
    resvg::render(&tree, Transform::from_scale(scale, scale), &mut pm.as_mut());
    // opaque everywhere (a white page under everything): premultiplied RGBA is RGB
    let rgb = pm
        .data()
        .chunks_exact(4)
        .flat_map(|p| [p[0], p[1], p[2]])
        .collect();
    Ok((w, h, rgb))
}

/// 8-bit RGB rows as a PNG file: the png crate's best compression and adaptive filters
/// (per row the filter that compresses best).
pub fn encode(width: u32, height: u32, rgb: &[u8]) -> Result<Vec<u8>, RenderError> {
    let mut out = Vec::new();
    {
        let mut e = png::Encoder::new(&mut out, width, height);
        e.set_color(png::ColorType::Rgb);
        e.set_depth(png::BitDepth::Eight);
        e.set_compression(png::Compression::Best);
        e.set_adaptive_filter(png::AdaptiveFilterType::Adaptive);
        let mut w = e
            .write_header()
            .map_err(|e| RenderError::Encode(e.to_string()))?;
        w.write_image_data(rgb)
            .map_err(|e| RenderError::Encode(e.to_string()))?;
        w.finish().map_err(|e| RenderError::Encode(e.to_string()))?;
    }
    Ok(out)
}

/// `svg` as a PNG at `scale` pixels per unit.
pub fn render(svg: &str, scale: f32) -> Result<Vec<u8>, RenderError> {
    let (w, h, rgb) = rasterise(svg, scale)?;
    encode(w, h, &rgb)
}
