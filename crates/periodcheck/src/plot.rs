//! A log-log plot of |T^nf_{2i}(eps) - T(eps)| / T0 against eps, one series per order,
//! with dashed reference lines of the expected slope 2i (Remark after Theorem Th:KAMUWV),
//! written as SVG by hand.

/// One series: the order 2i and the points (eps, |T^nf_{2i} - T| / T0) (non-positive values
/// are skipped).
pub struct Series {
    pub order: u32,
    pub points: Vec<(f64, f64)>,
}

const COLORS: [&str; 8] = [
    "#1f77b4", "#d62728", "#2ca02c", "#9467bd", "#ff7f0e", "#8c564b", "#e377c2", "#17becf",
];

fn esc(s: &str) -> String {
    s.replace('&', "&amp;")
        .replace('<', "&lt;")
        .replace('>', "&gt;")
}

/// The SVG document.
pub fn svg(series: &[Series], title: &str) -> String {
    let (w, h) = (640.0, 480.0);
    let (l, r, t, b) = (80.0, 130.0, 40.0, 60.0);
    let pts: Vec<(f64, f64)> = series
        .iter()
        .flat_map(|s| s.points.iter().copied())
        .filter(|&(x, y)| x > 0.0 && y > 0.0 && x.is_finite() && y.is_finite())
        .map(|(x, y)| (x.log10(), y.log10()))
        .collect();
    let mut out = format!(
        "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"{w}\" height=\"{h}\" viewBox=\"0 0 {w} {h}\" font-family=\"sans-serif\" font-size=\"12\">\n<rect width=\"{w}\" height=\"{h}\" fill=\"white\"/>\n"
    );
    out.push_str(&format!(
        "<text x=\"{}\" y=\"22\" text-anchor=\"middle\" font-size=\"14\">{}</text>\n",
        l + (w - l - r) / 2.0,
        esc(title)
    ));
    if pts.is_empty() {
        out.push_str("<text x=\"320\" y=\"240\" text-anchor=\"middle\">no positive differences to plot</text>\n</svg>\n");
        return out;
    }
    let (mut x0, mut x1) = pts
        .iter()
        .fold((f64::MAX, f64::MIN), |(a, b), p| (a.min(p.0), b.max(p.0)));
    let (mut y0, mut y1) = pts
        .iter()
        .fold((f64::MAX, f64::MIN), |(a, b), p| (a.min(p.1), b.max(p.1)));
    if x1 - x0 < 1e-9 {
        x0 -= 0.5;
        x1 += 0.5;
    }
    let padx = 0.05 * (x1 - x0);
    x0 -= padx;
    x1 += padx;
    y0 = y0.floor();
    y1 = y1.ceil();
    if y1 - y0 < 1.0 {
        y1 = y0 + 1.0;
    }
    let px = |x: f64| l + (x - x0) / (x1 - x0) * (w - l - r);
    let py = |y: f64| h - b - (y - y0) / (y1 - y0) * (h - t - b);
    // frame and ticks
    out.push_str(&format!(
        "<rect x=\"{l}\" y=\"{t}\" width=\"{}\" height=\"{}\" fill=\"none\" stroke=\"black\"/>\n",
        w - l - r,
        h - t - b
    ));
    let ystep = ((y1 - y0) / 8.0).ceil().max(1.0) as i64;
    let mut e = y0 as i64;
    while e as f64 <= y1 {
        let y = py(e as f64);
        out.push_str(&format!("<line x1=\"{l}\" y1=\"{y:.1}\" x2=\"{:.1}\" y2=\"{y:.1}\" stroke=\"#ddd\"/>\n<text x=\"{:.1}\" y=\"{:.1}\" text-anchor=\"end\">1e{e}</text>\n", w - r, l - 6.0, y + 4.0));
        e += ystep;
    }
    let mut xs: Vec<f64> = pts.iter().map(|p| p.0).collect();
    xs.sort_by(|a, b| a.total_cmp(b));
    xs.dedup_by(|a, b| (*a - *b).abs() < 1e-9);
    for &x in &xs {
        let xp = px(x);
        out.push_str(&format!("<line x1=\"{xp:.1}\" y1=\"{t}\" x2=\"{xp:.1}\" y2=\"{:.1}\" stroke=\"#eee\"/>\n<text x=\"{xp:.1}\" y=\"{:.1}\" text-anchor=\"middle\">{:.3e}</text>\n", h - b, h - b + 16.0, 10f64.powf(x)));
    }
    out.push_str(&format!(
        "<text x=\"{}\" y=\"{}\" text-anchor=\"middle\">eps (log scale)</text>\n",
        l + (w - l - r) / 2.0,
        h - 18.0
    ));
    out.push_str(&format!("<text x=\"18\" y=\"{}\" text-anchor=\"middle\" transform=\"rotate(-90 18 {})\">|T^nf_2i - T| / T0 (log scale)</text>\n", t + (h - t - b) / 2.0, t + (h - t - b) / 2.0));
    out.push_str(&format!(
        "<clipPath id=\"plot\"><rect x=\"{l}\" y=\"{t}\" width=\"{}\" height=\"{}\"/></clipPath>\n",
        w - l - r,
        h - t - b
    ));
    for (k, s) in series.iter().enumerate() {
        let c = COLORS[k % COLORS.len()];
        let p: Vec<(f64, f64)> = s
            .points
            .iter()
            .filter(|&&(x, y)| x > 0.0 && y > 0.0 && y.is_finite())
            .map(|&(x, y)| (x.log10(), y.log10()))
            .collect();
        if p.is_empty() {
            continue;
        }
        // reference slope 2i through the first point
        let (ax, ay) = p[0];
        let slope = s.order as f64;
        out.push_str(&format!(
            "<line x1=\"{:.1}\" y1=\"{:.1}\" x2=\"{:.1}\" y2=\"{:.1}\" stroke=\"{c}\" stroke-dasharray=\"5,4\" stroke-width=\"1\" clip-path=\"url(#plot)\"/>\n",
            px(x0), py(ay + slope * (x0 - ax)), px(x1), py(ay + slope * (x1 - ax))
        ));
        let path: Vec<String> = p
            .iter()
            .map(|&(x, y)| format!("{:.1},{:.1}", px(x), py(y)))
            .collect();
        out.push_str(&format!(
            "<polyline points=\"{}\" fill=\"none\" stroke=\"{c}\" stroke-width=\"2\"/>\n",
            path.join(" ")
        ));
        for &(x, y) in &p {
            out.push_str(&format!(
                "<circle cx=\"{:.1}\" cy=\"{:.1}\" r=\"3.5\" fill=\"{c}\"/>\n",
                px(x),
                py(y)
            ));
        }
        let ly = t + 14.0 + 34.0 * k as f64;
        out.push_str(&format!(
            "<line x1=\"{:.1}\" y1=\"{ly:.1}\" x2=\"{:.1}\" y2=\"{ly:.1}\" stroke=\"{c}\" stroke-width=\"2\"/><text x=\"{:.1}\" y=\"{:.1}\">2i = {}</text>\n<line x1=\"{:.1}\" y1=\"{:.1}\" x2=\"{:.1}\" y2=\"{:.1}\" stroke=\"{c}\" stroke-dasharray=\"5,4\"/><text x=\"{:.1}\" y=\"{:.1}\">slope {}</text>\n",
            w - r + 10.0, w - r + 34.0, w - r + 40.0, ly + 4.0, s.order,
            w - r + 10.0, ly + 16.0, w - r + 34.0, ly + 16.0, w - r + 40.0, ly + 20.0, s.order
        ));
    }
    out.push_str("</svg>\n");
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn writes_a_plot_with_a_series_per_order() {
        let s = vec![
            Series {
                order: 4,
                points: vec![(1e-4, 3e-7), (2e-4, 4.8e-6)],
            },
            Series {
                order: 6,
                points: vec![(1e-4, 3e-10), (2e-4, 2e-8), (4e-4, 0.0)],
            },
        ];
        let out = svg(&s, "test <plot>");
        assert!(out.starts_with("<svg"));
        assert_eq!(out.matches("<polyline").count(), 2);
        assert!(out.contains("slope 6"));
        assert!(out.contains("test &lt;plot&gt;"));
        assert!(svg(&[], "empty").contains("no positive"));
    }
}
