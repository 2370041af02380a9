//! The SVG writer: one element per primitive, each panel's in a `<g class="panel">` that
//! names its plot area and axis ranges; texts set by [`crate::text`] (sub- and superscripts
//! as `<tspan>`s with their own size and baseline) in DejaVu Sans, the font the layout
//! measured and the PNG renderer embeds.

use crate::figure::{Anchor, Rect, Stroke};
use crate::layout::{Item, Scene};
use std::fmt::Write;

/// XML text and attribute values: markup characters escaped, characters XML cannot carry
/// (controls other than tab and newline) left out.
fn esc(s: &str) -> String {
    s.chars()
        .filter(|&c| c == '\t' || c == '\n' || !c.is_control())
        .collect::<String>()
        .replace('&', "&amp;")
        .replace('<', "&lt;")
        .replace('>', "&gt;")
        .replace('"', "&quot;")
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

/// A value of an axis range: enough digits to read it back.
fn range_value(v: f64) -> String {
    format!("{v}")
}

/// The `<g>` that opens a panel.
fn panel_open(p: &crate::layout::PanelBox) -> String {
    let scale = |s: crate::figure::Scale| match s {
        crate::figure::Scale::Linear => "linear",
        crate::figure::Scale::Log10 => "log10",
    };
    format!(
        "<g class=\"panel\" data-area=\"{} {} {} {}\" data-x-range=\"{} {}\" data-x-scale=\"{}\" data-y-range=\"{} {}\" data-y-scale=\"{}\">\n",
        n(p.area.x),
        n(p.area.y),
        n(p.area.w),
        n(p.area.h),
        range_value(p.x.0),
        range_value(p.x.1),
        scale(p.x_scale),
        range_value(p.y.0),
        range_value(p.y.1),
        scale(p.y_scale),
    )
}

/// The content of a `<text>` of font size `size`: the label's runs, plain when there is
/// one plain run, else one `<tspan>` a run with its size and its offsets (`dx` where a
/// stacked script or the text after a stack starts, `dy` to its baseline).
fn text_content(text: &str, size: f64) -> String {
    let runs = crate::text::parse(text);
    if runs.iter().all(|r| r.place == crate::text::Place::Base) {
        return esc(text_plain(&runs).as_str());
    }
    let (placed, _) = crate::text::place(&runs, size);
    let mut out = String::new();
    let (mut x, mut y) = (0.0, 0.0);
    for (p, r) in placed.iter().zip(&runs) {
        let mut a = String::new();
        let dx = p.x - x;
        if dx.abs() > 0.05 {
            let _ = write!(a, r#" dx="{}""#, n(dx));
        }
        if (p.shift - y).abs() > 0.005 {
            let _ = write!(a, r#" dy="{}""#, n2(p.shift - y));
        }
        if (p.size - size).abs() > 0.005 {
            let _ = write!(a, r#" font-size="{}""#, n2(p.size));
        }
        let _ = write!(out, "<tspan{a}>{}</tspan>", esc(&r.text));
        x = p.x + crate::font::width(&r.text, p.size);
        y = p.shift;
    }
    out
}

fn text_plain(runs: &[crate::text::Run]) -> String {
    runs.iter().map(|r| r.text.as_str()).collect()
}

/// A length to 0.01 unit (the baseline shifts and script sizes), without trailing zeros.
fn n2(v: f64) -> String {
    let s = format!("{v:.2}");
    let s = s.trim_end_matches('0').trim_end_matches('.');
    if s == "-0" {
        "0".into()
    } else {
        s.into()
    }
}

/// The document.
pub fn write(s: &Scene) -> String {
    let (w, h) = (n(s.width), n(s.height));
    let mut out = format!(
        "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"{w}\" height=\"{h}\" viewBox=\"0 0 {w} {h}\" font-family=\"{}, sans-serif\">\n",
        crate::font::FAMILY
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
    for (k, it) in s.items.iter().enumerate() {
        for p in s
            .panels
            .iter()
            .filter(|p| p.items.start == k && !p.items.is_empty())
        {
            out.push_str(&panel_open(p));
        }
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
                    r#"<polyline fill="none" stroke-linejoin="round" {} points="{}"/>"#,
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
                // too long for the page: set smaller, to fit the room left
                let size = if l.vertical {
                    l.size
                } else {
                    overflow(l, s.width).map_or(l.size, |r| {
                        l.size * r / crate::layout::text_width(&l.text, l.size)
                    })
                };
                let mut a = format!(r#"x="{}" y="{}" font-size="{}""#, n(l.x), n(l.y), n2(size));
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
                }
                writeln!(out, "<text {a}>{}</text>", text_content(&l.text, size))
            }
        };
        for _ in s
            .panels
            .iter()
            .filter(|p| p.items.end == k + 1 && !p.items.is_empty())
        {
            out.push_str("</g>\n");
        }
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
        assert_eq!(n2(8.4), "8.4");
        assert_eq!(n2(-3.8), "-3.8");
        assert_eq!(n2(7.0), "7");
    }

    #[test]
    fn scripts_are_tspans_and_plain_text_is_plain() {
        assert_eq!(text_content("D4", 10.0), "D4");
        assert_eq!(
            text_content("a <b> & \"c\"\u{1}", 10.0),
            "a &lt;b&gt; &amp; &quot;c&quot;"
        );
        let t = text_content("P_e", 10.0);
        assert_eq!(
            t,
            r#"<tspan>P</tspan><tspan dy="2.2" font-size="7">e</tspan>"#
        );
        let t = text_content("T^nf_2i - T", 10.0);
        // the superscript up, the subscript back under it and down, the rest back on the
        // baseline after the wider script
        assert_eq!(t.matches("<tspan").count(), 4, "{t}");
        assert!(t.contains(r#"dy="-3.8" font-size="7">nf<"#), "{t}");
        assert!(t.contains(r#"dy="6" font-size="7">2i<"#), "{t}");
        assert!(t.contains(r#"dy="-2.2">"#), "{t}");
    }
}
