//! kamnf's figures: panels of line and dot series on linear or log10 axes, with titles,
//! labels, legends and reference lines ([`figure`]), laid out once ([`layout`], texts
//! measured by the embedded DejaVu Sans of [`font`] and set with sub- and superscripts and
//! Greek letters by [`text`]), written as SVG ([`svg`]) and, for PNG, that SVG rendered by
//! resvg and encoded by the png crate ([`png`]). Both outputs are the same bytes on every run.
//!
//! ```
//! use kamnf_plot::{Axis, Curve, Figure, Panel};
//! let p = Panel {
//!     title: "r(t)".into(),
//!     x: Axis::linear("t"),
//!     y: Axis::linear("r").range(0.0, 1.0),
//!     series: vec![Curve::line("k = 1", vec![(0.0, 0.1), (1.0, 0.5), (2.0, 0.3)], 0.8)],
//!     ..Panel::default()
//! };
//! let f = Figure::grid("one panel", vec![p], 1);
//! assert!(f.svg().starts_with("<svg"));
//! let png = f.png();
//! assert_eq!(&png[..8], b"\x89PNG\r\n\x1a\n");
//! ```

pub mod figure;
pub mod font;
pub mod layout;
pub mod png;
pub mod svg;
pub mod text;

pub use figure::{
    palette, Anchor, Axis, Color, Curve, Figure, Key, Legend, Panel, Range, Rect, Rule, RuleAt,
    Scale, Stroke, Text, Theme, Ticks,
};

/// PNG pixels per figure unit (the PNG is twice the SVG's nominal size, for legible text).
pub const PNG_SCALE: u32 = 2;

/// What can go wrong saving a figure.
#[derive(Debug, thiserror::Error)]
pub enum Error {
    /// A file name that ends in neither `.svg` nor `.png`.
    #[error("{}: unknown plot format (the file name must end in .svg or .png)", .0.display())]
    UnknownFormat(std::path::PathBuf),
    /// The PNG could not be rendered (an internal error: the writer's own SVG renders).
    #[error("cannot draw the PNG: {0}")]
    Render(#[from] png::RenderError),
    #[error("cannot write {}: {source}", path.display())]
    Write {
        path: std::path::PathBuf,
        source: std::io::Error,
    },
}

/// For callers that carry messages (the command line): the message.
impl From<Error> for String {
    fn from(e: Error) -> String {
        e.to_string()
    }
}

/// The image file formats, chosen by the extension of the file name.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum ImageFormat {
    Svg,
    Png,
}

impl ImageFormat {
    /// `.svg` or `.png` (any case); anything else is an error naming the file.
    pub fn of(path: &std::path::Path) -> Result<ImageFormat, Error> {
        let ext = path
            .extension()
            .and_then(|e| e.to_str())
            .map(|e| e.to_ascii_lowercase());
        match ext.as_deref() {
            Some("svg") => Ok(ImageFormat::Svg),
            Some("png") => Ok(ImageFormat::Png),
            _ => Err(Error::UnknownFormat(path.to_path_buf())),
        }
    }

    /// The extension, without the dot.
    pub fn ext(self) -> &'static str {
        match self {
            ImageFormat::Svg => "svg",
            ImageFormat::Png => "png",
        }
    }
}

/// Writes `f` as `dir/stem.svg` and `dir/stem.png`; the paths written, in that order.
pub fn save_both(f: &Figure, dir: &std::path::Path, stem: &str) -> Result<Vec<String>, Error> {
    let mut out = Vec::new();
    for fmt in [ImageFormat::Svg, ImageFormat::Png] {
        let p = dir.join(format!("{stem}.{}", fmt.ext()));
        f.save(&p)?;
        out.push(p.display().to_string());
    }
    Ok(out)
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::path::Path;

    #[test]
    fn the_extension_chooses_the_format() {
        assert_eq!(
            ImageFormat::of(Path::new("a/b.svg")).unwrap(),
            ImageFormat::Svg
        );
        assert_eq!(
            ImageFormat::of(Path::new("b.PNG")).unwrap(),
            ImageFormat::Png
        );
        for bad in ["b.pdf", "b", "svg", "b.svg.gz"] {
            let e = ImageFormat::of(Path::new(bad)).unwrap_err();
            assert!(matches!(&e, Error::UnknownFormat(p) if p == Path::new(bad)));
            let e = e.to_string();
            assert!(e.starts_with(bad) && e.contains(".svg or .png"), "{e}");
            assert_eq!(e.lines().count(), 1);
        }
    }
}
