//! Hand-written SVG plots (no plotting crate): panels of line or dot series on linear axes.

use std::fmt::Write;

/// How a series is drawn.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Style {
    Line,
    Dots,
}

/// One data series.
#[derive(Clone, Debug)]
pub struct Series {
    pub label: String,
    pub points: Vec<(f64, f64)>,
    pub style: Style,
}

/// One panel: axes, series, and labelled vertical reference lines (e.g. sqrt C1, sqrt C2).
#[derive(Clone, Debug, Default)]
pub struct Panel {
    pub title: String,
    pub xlabel: String,
    pub ylabel: String,
    pub series: Vec<Series>,
    /// Fixed ranges; `None`: from the data.
    pub xrange: Option<(f64, f64)>,
    pub yrange: Option<(f64, f64)>,
    pub vlines: Vec<(f64, String)>,
}

const COLORS: [&str; 8] = [
    "#1f77b4", "#d62728", "#2ca02c", "#9467bd", "#ff7f0e", "#8c564b", "#17becf", "#7f7f7f",
];
const W: f64 = 460.0;
const H: f64 = 300.0;
const ML: f64 = 70.0;
const MR: f64 = 15.0;
const MT: f64 = 30.0;
const MB: f64 = 45.0;

fn esc(s: &str) -> String {
    s.replace('&', "&amp;")
        .replace('<', "&lt;")
        .replace('>', "&gt;")
}

fn range(vals: impl Iterator<Item = f64>) -> (f64, f64) {
    let (mut lo, mut hi) = (f64::INFINITY, f64::NEG_INFINITY);
    for v in vals.filter(|v| v.is_finite()) {
        lo = lo.min(v);
        hi = hi.max(v);
    }
    if !lo.is_finite() {
        return (0.0, 1.0);
    }
    if hi - lo <= 1e-300 {
        let d = if lo == 0.0 { 1.0 } else { lo.abs() * 0.1 };
        return (lo - d, hi + d);
    }
    let pad = 0.05 * (hi - lo);
    (lo - pad, hi + pad)
}

/// "Nice" tick positions covering [lo, hi].
fn ticks(lo: f64, hi: f64) -> Vec<f64> {
    let span = hi - lo;
    let raw = span / 5.0;
    let mag = 10f64.powf(raw.log10().floor());
    let step = [1.0, 2.0, 5.0, 10.0]
        .iter()
        .map(|m| m * mag)
        .find(|s| span / s <= 6.0)
        .unwrap_or(10.0 * mag);
    let mut t = (lo / step).ceil() * step;
    let mut out = Vec::new();
    while t <= hi + 1e-9 * step {
        out.push(if t.abs() < 1e-12 * step { 0.0 } else { t });
        t += step;
    }
    out
}

fn fmt_tick(v: f64) -> String {
    if v == 0.0 {
        "0".into()
    } else if v.abs() >= 1e4 || v.abs() < 1e-3 {
        format!("{v:.1e}")
    } else {
        let s = format!("{v:.4}");
        s.trim_end_matches('0').trim_end_matches('.').to_string()
    }
}

fn panel_svg(out: &mut String, p: &Panel, ox: f64, oy: f64) {
    let (x0, x1) = p
        .xrange
        .unwrap_or_else(|| range(p.series.iter().flat_map(|s| s.points.iter().map(|q| q.0))));
    let (y0, y1) = p
        .yrange
        .unwrap_or_else(|| range(p.series.iter().flat_map(|s| s.points.iter().map(|q| q.1))));
    let (pw, ph) = (W - ML - MR, H - MT - MB);
    let sx = |x: f64| ox + ML + (x - x0) / (x1 - x0) * pw;
    let sy = |y: f64| oy + MT + (1.0 - (y.clamp(y0, y1) - y0) / (y1 - y0)) * ph;
    let _ = writeln!(
        out,
        r##"<rect x="{:.1}" y="{:.1}" width="{pw:.1}" height="{ph:.1}" fill="none" stroke="#000"/>"##,
        ox + ML,
        oy + MT
    );
    let _ = writeln!(
        out,
        r#"<text x="{:.1}" y="{:.1}" font-size="13" text-anchor="middle">{}</text>"#,
        ox + ML + pw / 2.0,
        oy + 18.0,
        esc(&p.title)
    );
    for t in ticks(x0, x1) {
        let _ = writeln!(
            out,
            r##"<line x1="{0:.1}" y1="{1:.1}" x2="{0:.1}" y2="{2:.1}" stroke="#000"/><text x="{0:.1}" y="{3:.1}" font-size="10" text-anchor="middle">{4}</text>"##,
            sx(t),
            oy + MT + ph,
            oy + MT + ph + 4.0,
            oy + MT + ph + 15.0,
            fmt_tick(t)
        );
    }
    for t in ticks(y0, y1) {
        let _ = writeln!(
            out,
            r##"<line x1="{0:.1}" y1="{1:.1}" x2="{2:.1}" y2="{1:.1}" stroke="#000"/><text x="{3:.1}" y="{4:.1}" font-size="10" text-anchor="end">{5}</text>"##,
            ox + ML - 4.0,
            sy(t),
            ox + ML,
            ox + ML - 6.0,
            sy(t) + 3.5,
            fmt_tick(t)
        );
    }
    let _ = writeln!(
        out,
        r#"<text x="{:.1}" y="{:.1}" font-size="12" text-anchor="middle">{}</text>"#,
        ox + ML + pw / 2.0,
        oy + H - 8.0,
        esc(&p.xlabel)
    );
    let _ = writeln!(
        out,
        r#"<text x="{0:.1}" y="{1:.1}" font-size="12" text-anchor="middle" transform="rotate(-90 {0:.1} {1:.1})">{2}</text>"#,
        ox + 14.0,
        oy + MT + ph / 2.0,
        esc(&p.ylabel)
    );
    for (x, label) in &p.vlines {
        if *x < x0 || *x > x1 {
            continue;
        }
        let _ = writeln!(
            out,
            r##"<line x1="{0:.1}" y1="{1:.1}" x2="{0:.1}" y2="{2:.1}" stroke="#888" stroke-dasharray="4 3"/><text x="{3:.1}" y="{4:.1}" font-size="10" fill="#555">{5}</text>"##,
            sx(*x),
            oy + MT,
            oy + MT + ph,
            sx(*x) + 3.0,
            oy + MT + 11.0,
            esc(label)
        );
    }
    for (i, s) in p.series.iter().enumerate() {
        let c = COLORS[i % COLORS.len()];
        let pts = s
            .points
            .iter()
            .filter(|q| q.0.is_finite() && q.1.is_finite());
        match s.style {
            Style::Line => {
                let d: Vec<String> = pts
                    .map(|q| format!("{:.1},{:.1}", sx(q.0), sy(q.1)))
                    .collect();
                let _ = writeln!(
                    out,
                    r#"<polyline fill="none" stroke="{c}" stroke-width="0.8" points="{}"/>"#,
                    d.join(" ")
                );
            }
            Style::Dots => {
                for q in pts {
                    let _ = writeln!(
                        out,
                        r#"<circle cx="{:.1}" cy="{:.1}" r="1.6" fill="{c}"/>"#,
                        sx(q.0),
                        sy(q.1)
                    );
                }
            }
        }
        let _ = writeln!(
            out,
            r#"<text x="{:.1}" y="{:.1}" font-size="10" fill="{c}">{}</text>"#,
            ox + ML + 6.0,
            oy + MT + 13.0 + 12.0 * i as f64,
            esc(&s.label)
        );
    }
}

/// A figure of panels in a grid with `cols` columns, a caption on top.
pub fn figure(caption: &str, panels: &[Panel], cols: usize) -> String {
    let cols = cols.max(1);
    let rows = panels.len().div_ceil(cols);
    let (fw, fh) = (W * cols as f64, H * rows as f64 + 30.0);
    let mut out = format!(
        r#"<svg xmlns="http://www.w3.org/2000/svg" width="{fw}" height="{fh}" viewBox="0 0 {fw} {fh}" font-family="sans-serif">
<rect width="100%" height="100%" fill="white"/>
<text x="{:.1}" y="20" font-size="14" text-anchor="middle">{}</text>
"#,
        fw / 2.0,
        esc(caption)
    );
    for (i, p) in panels.iter().enumerate() {
        panel_svg(
            &mut out,
            p,
            W * (i % cols) as f64,
            30.0 + H * (i / cols) as f64,
        );
    }
    out.push_str("</svg>\n");
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_figure_is_well_formed_svg() {
        let p = Panel {
            title: "r <t>".into(),
            xlabel: "t".into(),
            ylabel: "r".into(),
            series: vec![Series {
                label: "a & b".into(),
                points: vec![(0.0, 1.0), (1.0, 2.0), (2.0, f64::NAN)],
                style: Style::Line,
            }],
            vlines: vec![(1.0, "C1".into())],
            ..Default::default()
        };
        let s = figure("test", &[p.clone(), p], 2);
        assert!(s.starts_with("<svg") && s.ends_with("</svg>\n"));
        assert!(s.contains("a &amp; b") && s.contains("r &lt;t&gt;"));
        assert_eq!(s.matches("<polyline").count(), 2);
        assert!(!s.contains("NaN"));
    }

    #[test]
    fn ticks_are_nice() {
        assert_eq!(
            ticks(0.0, 1.0),
            vec![0.0, 0.2, 0.4, 0.6000000000000001, 0.8, 1.0]
        );
        assert!(ticks(-2e-6, 5e-6).len() >= 3);
    }
}
