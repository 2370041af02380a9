//! The figure of the period check: a log-log plot of |T^nf_{2i}(eps) - T(eps)| / T0 against
//! eps, one series per order, with dashed reference lines of the expected slope 2i (Remark
//! after Theorem Th:KAMUWV). Drawn by `kamnf-plot` (SVG or PNG).

use kamnf_plot::{palette, Axis, Color, Figure, Key, Legend, Panel, Rect, Rule, Stroke, Theme};

/// The measured errors of one truncated normal form: the order 2i and the points (eps, |T^nf_{2i} - T| / T0) (non-positive values
/// are skipped).
pub struct Measured {
    pub order: u32,
    pub points: Vec<(f64, f64)>,
}

const WIDTH: f64 = 640.0;
const HEIGHT: f64 = 480.0;
/// The plot area: margins left 80, right 130 (the legend), top 40, bottom 60.
const AREA: Rect = Rect {
    x: 80.0,
    y: 40.0,
    w: 430.0,
    h: 380.0,
};

/// Larger type than the multi-panel figures: one panel on the page.
const THEME: Theme = Theme {
    title_size: 14.0,
    title_gap: 18.0,
    label_size: 12.0,
    xlabel_gap: 42.0,
    ylabel_gap: 62.0,
    tick_size: 12.0,
    tick_length: 4.0,
    tick_gap: 16.0,
    legend_size: 12.0,
};

fn positive(p: &(f64, f64)) -> bool {
    p.0 > 0.0 && p.1 > 0.0 && p.0.is_finite() && p.1.is_finite()
}

/// An eps tick: three significant digits at most, trailing zeros dropped (1e-4, 1.6e-3,
/// 1.25e-4), set as 1.6×10⁻³ by kamnf-plot.
fn tick(x: f64) -> String {
    let s = format!("{x:.2e}");
    match s.split_once('e') {
        Some((m, e)) => {
            let m = m.trim_end_matches('0').trim_end_matches('.');
            format!("{m}e{e}")
        }
        None => s,
    }
}

/// The figure.
pub fn figure(series: &[Measured], title: &str) -> Figure {
    let mut f = Figure::new(WIDTH, HEIGHT);
    f.theme = THEME;
    let mut xs: Vec<f64> = series
        .iter()
        .flat_map(|s| s.points.iter())
        .filter(|p| positive(p))
        .map(|p| p.0)
        .collect();
    if xs.is_empty() {
        let mid = AREA.x + AREA.w / 2.0;
        return f
            .text(mid, 22.0, 14.0, kamnf_plot::Anchor::Middle, title)
            .text(
                WIDTH / 2.0,
                HEIGHT / 2.0,
                12.0,
                kamnf_plot::Anchor::Middle,
                "no positive differences to plot",
            );
    }
    // a tick at every eps
    xs.sort_by(|a, b| a.total_cmp(b));
    xs.dedup_by(|a, b| (a.log10() - b.log10()).abs() < 1e-9);
    let ticks = xs.iter().map(|&x| (x, tick(x))).collect();
    let mut p = Panel {
        area: AREA,
        title: title.into(),
        x: Axis::log10("eps (log scale)")
            .ticks_at(ticks)
            .grid(Color::hex(0xeeeeee)),
        y: Axis::log10("|T^nf_2i - T| / T_0 (log scale)")
            .decades()
            .grid(Color::hex(0xdddddd)),
        ..Panel::default()
    };
    let mut keys = Vec::new();
    for (k, s) in series.iter().enumerate() {
        let c = palette(k);
        let pts: Vec<(f64, f64)> = s.points.iter().copied().filter(positive).collect();
        let Some(&first) = pts.first() else { continue };
        let rule = Rule::slope(first, s.order as f64, c);
        keys.push(Key {
            label: format!("2i = {}", s.order),
            stroke: Stroke {
                color: c,
                width: 2.0,
                dash: None,
            },
        });
        keys.push(Key {
            label: format!("slope {}", s.order),
            stroke: rule.stroke,
        });
        p.rules.push(rule);
        p.series.push(
            kamnf_plot::Curve::line(&format!("2i = {}", s.order), pts, 2.0)
                .with_markers(3.5)
                .with_color(c),
        );
    }
    p.legend = Legend::Right(keys);
    f.panels.push(p);
    f
}

#[cfg(test)]
mod tests {
    use super::*;

    fn two() -> Vec<Measured> {
        vec![
            Measured {
                order: 4,
                points: vec![(1e-4, 3e-7), (2e-4, 4.8e-6)],
            },
            Measured {
                order: 6,
                points: vec![(1e-4, 3e-10), (2e-4, 2e-8), (4e-4, 0.0)],
            },
        ]
    }

    fn svg(s: &[Measured], title: &str) -> String {
        figure(s, title).svg()
    }

    #[test]
    fn writes_a_plot_with_a_series_per_order() {
        let out = svg(&two(), "test <plot>");
        assert!(out.starts_with("<svg"));
        assert_eq!(out.matches("<polyline").count(), 2);
        assert_eq!(out.matches("<circle").count(), 4, "the zero is skipped");
        assert_eq!(out.matches("stroke-dasharray=\"5 4\"").count(), 4);
        assert!(out.contains("slope 6"));
        assert!(out.contains("test &lt;plot&gt;"));
        // decades from 1e-10 to 1e-5 (10 with a superscript), a tick at every eps (4e-4 has
        // no positive difference)
        assert!(out.contains(">−10</tspan>") && out.contains(">−5</tspan>"));
        assert!(out.contains("<tspan>2×10</tspan>"), "{out}");
        let f = figure(&two(), "t");
        let want = vec![(1e-4, "1e-4".to_string()), (2e-4, "2e-4".to_string())];
        assert_eq!(f.panels[0].x.ticks, kamnf_plot::Ticks::At(want));
        assert_eq!(
            (tick(1.6e-3), tick(1.25e-4), tick(3e-4)),
            ("1.6e-3".into(), "1.25e-4".into(), "3e-4".into())
        );
        assert!(svg(&[], "empty").contains("no positive"));
    }

    #[test]
    fn the_reference_line_has_the_slope_of_its_order() {
        let f = figure(&two(), "t");
        let r = &f.panels[0].rules;
        assert_eq!(r.len(), 2);
        assert_eq!(
            r[1].at,
            kamnf_plot::RuleAt::Slope {
                through: (1e-4, 3e-10),
                slope: 6.0
            }
        );
    }
}
