//! The SVG writer: one element per primitive, Unicode text kept as it is.

use crate::figure::{Anchor, Rect, Stroke};
use crate::layout::{Item, Scene};
use std::fmt::Write;

fn esc(s: &str) -> String {
    s.replace('&', "&amp;")
        .replace('<', "&lt;")
        .replace('>', "&gt;")
}

/// A coordinate to 0.1 unit, without a trailing `.0`.
fn n(v: f64) -> String {
    let s = format!("{v:.1}");
    let s = s.strip_suffix(".0").unwrap_or(&s);
    if s == "-0" {
        "0".into()
    } else {
        s.into()
    }
}

fn rect_attrs(r: &Rect) -> String {
    format!(
        r#"x="{}" y="{}" width="{}" height="{}""#,
        n(r.x),
        n(r.y),
        n(r.w),
        n(r.h)
    )
}

fn stroke_attrs(s: &Stroke) -> String {
    let mut a = format!(r#"stroke="{}""#, s.color.css());
    if s.width != 1.0 {
        let _ = write!(a, r#" stroke-width="{}""#, n(s.width));
    }
    if let Some((d, g)) = s.dash {
        let _ = write!(a, r#" stroke-dasharray="{} {}""#, n(d), n(g));
    }
    a
}

/// The room a horizontal label has on a page of width `w` (4 units from each edge), if its
/// estimated width needs more.
fn overflow(l: &crate::layout::Label, w: f64) -> Option<f64> {
    let room = match l.anchor {
        Anchor::Start => w - l.x - 4.0,
        Anchor::Middle => 2.0 * l.x.min(w - l.x) - 8.0,
        Anchor::End => l.x - 4.0,
    };
    (crate::layout::text_width(&l.text, l.size) > room && room > 0.0).then_some(room)
}

/// The document.
pub fn write(s: &Scene) -> String {
    let (w, h) = (n(s.width), n(s.height));
    let mut out = format!(
        "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"{w}\" height=\"{h}\" viewBox=\"0 0 {w} {h}\" font-family=\"sans-serif\">\n"
    );
    if !s.clips.is_empty() {
        out.push_str("<defs>\n");
        for (i, r) in s.clips.iter().enumerate() {
            let _ = writeln!(
                out,
                r#"<clipPath id="clip{i}"><rect {}/></clipPath>"#,
                rect_attrs(r)
            );
        }
        out.push_str("</defs>\n");
    }
    for it in &s.items {
        let _ = match it {
            Item::Rect { r, fill, stroke } => writeln!(
                out,
                r#"<rect {} fill="{}"{}/>"#,
                rect_attrs(r),
                fill.map_or("none".into(), |c| c.css()),
                stroke.map_or(String::new(), |c| format!(r#" stroke="{}""#, c.css()))
            ),
            Item::Line { a, b, stroke, clip } => writeln!(
                out,
                r#"<line x1="{}" y1="{}" x2="{}" y2="{}" {}{}/>"#,
                n(a.0),
                n(a.1),
                n(b.0),
                n(b.1),
                stroke_attrs(stroke),
                clip.map_or(String::new(), |i| format!(r#" clip-path="url(#clip{i})""#))
            ),
            Item::Polyline { points, stroke } => {
                let p: Vec<String> = points
                    .iter()
                    .map(|q| format!("{},{}", n(q.0), n(q.1)))
                    .collect();
                writeln!(
                    out,
                    r#"<polyline fill="none" {} points="{}"/>"#,
                    stroke_attrs(stroke),
                    p.join(" ")
                )
            }
            Item::Circle { c, r, fill } => writeln!(
                out,
                r#"<circle cx="{}" cy="{}" r="{}" fill="{}"/>"#,
                n(c.0),
                n(c.1),
                n(*r),
                fill.css()
            ),
            Item::Text(l) => {
                let room = if l.vertical {
                    None
                } else {
                    overflow(l, s.width)
                };
                // too long for the page (the raster writer draws it smaller): a smaller size,
                // with a margin for fonts wider than the estimate, and the length itself for
                // the renderers that honour textLength
                let size = room.map_or(l.size, |r| {
                    l.size * 0.9 * r / crate::layout::text_width(&l.text, l.size)
                });
                let mut a = format!(r#"x="{}" y="{}" font-size="{}""#, n(l.x), n(l.y), n(size));
                match l.anchor {
                    Anchor::Start => {}
                    Anchor::Middle => a.push_str(r#" text-anchor="middle""#),
                    Anchor::End => a.push_str(r#" text-anchor="end""#),
                }
                if l.color != crate::Color::BLACK {
                    let _ = write!(a, r#" fill="{}""#, l.color.css());
                }
                if l.vertical {
                    let _ = write!(a, r#" transform="rotate(-90 {} {})""#, n(l.x), n(l.y));
                } else if let Some(room) = room {
                    let _ = write!(
                        a,
                        r#" textLength="{}" lengthAdjust="spacingAndGlyphs""#,
                        n(room)
                    );
                }
                writeln!(out, "<text {a}>{}</text>", esc(&l.text))
            }
        };
    }
    out.push_str("</svg>\n");
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn numbers_are_short() {
        assert_eq!(n(80.0), "80");
        assert_eq!(n(356.6666), "356.7");
        assert_eq!(n(-0.04), "0");
        assert_eq!(n(0.8), "0.8");
    }
}
