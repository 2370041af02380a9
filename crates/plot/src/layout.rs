//! From a [`Figure`] to a list of drawing primitives in figure units: ranges, ticks, the
//! data-to-page mapping, every text's place. Both writers draw the same list.

use crate::figure::{
    Anchor, Axis, Color, Curve, Figure, Legend, Panel, Range, Rect, RuleAt, Scale, Stroke, Ticks,
};

/// Text of a primitive: baseline at `y`; `vertical`: rotated by -90 degrees about (x, y)
/// (reading upwards).
#[derive(Clone, Debug, PartialEq)]
pub struct Label {
    pub x: f64,
    pub y: f64,
    pub size: f64,
    pub anchor: Anchor,
    pub color: Color,
    pub vertical: bool,
    pub text: String,
}

/// One drawing primitive.
#[derive(Clone, Debug, PartialEq)]
pub enum Item {
    /// Filled and/or stroked (width 1) rectangle.
    Rect {
        r: Rect,
        fill: Option<Color>,
        stroke: Option<Color>,
    },
    /// A straight line; `clip`: index into [`Scene::clips`].
    Line {
        a: (f64, f64),
        b: (f64, f64),
        stroke: Stroke,
        clip: Option<usize>,
    },
    Polyline {
        points: Vec<(f64, f64)>,
        stroke: Stroke,
    },
    Circle {
        c: (f64, f64),
        r: f64,
        fill: Color,
    },
    Text(Label),
}

/// What is drawn, in order, on a white page.
#[derive(Clone, Debug, PartialEq)]
pub struct Scene {
    pub width: f64,
    pub height: f64,
    pub clips: Vec<Rect>,
    pub items: Vec<Item>,
    pub panels: Vec<PanelBox>,
}

/// Where a panel's primitives are in [`Scene::items`] and what its axes span: the SVG
/// writer groups them and writes the ranges as attributes (for the tests and any reader of
/// the file).
#[derive(Clone, Debug, PartialEq)]
pub struct PanelBox {
    pub items: std::ops::Range<usize>,
    pub area: Rect,
    /// The extents on the axes' scales (log10 of the values on log axes).
    pub x: (f64, f64),
    pub y: (f64, f64),
    pub x_scale: Scale,
    pub y_scale: Scale,
}

const SOLID_BLACK: Stroke = Stroke {
    color: Color::BLACK,
    width: 1.0,
    dash: None,
};
/// Labels of vertical rules.
const RULE_LABEL: Color = Color::hex(0x555555);

/// A value on the axis' scale (log10 on log axes); `None` if it cannot be drawn.
fn axis_value(scale: Scale, v: f64) -> Option<f64> {
    match scale {
        _ if !v.is_finite() => None,
        Scale::Linear => Some(v),
        Scale::Log10 if v > 0.0 => Some(v.log10()),
        Scale::Log10 => None,
    }
}

/// The drawable points of a series, on the axes' scales.
fn drawable(p: &Panel, s: &Curve) -> Vec<(f64, f64)> {
    s.points
        .iter()
        .filter_map(|&(x, y)| Some((axis_value(p.x.scale, x)?, axis_value(p.y.scale, y)?)))
        .collect()
}

/// The extent of an axis, on its scale, from the drawn values `vals`.
fn extent(a: &Axis, vals: &[f64]) -> (f64, f64) {
    if let Range::Fixed(lo, hi) = a.range {
        if let (Some(l), Some(h)) = (axis_value(a.scale, lo), axis_value(a.scale, hi)) {
            if l < h {
                return (l, h);
            }
        }
    }
    let (mut lo, mut hi) = (f64::INFINITY, f64::NEG_INFINITY);
    for &v in vals {
        lo = lo.min(v);
        hi = hi.max(v);
    }
    if !lo.is_finite() {
        return (0.0, 1.0);
    }
    match (a.scale, a.range) {
        (Scale::Log10, Range::Decades) => {
            let (lo, hi) = (lo.floor(), hi.ceil());
            (lo, if hi - lo < 1.0 { lo + 1.0 } else { hi })
        }
        (Scale::Log10, _) => {
            let (lo, hi) = if hi - lo < 1e-9 {
                (lo - 0.5, hi + 0.5)
            } else {
                (lo, hi)
            };
            let pad = 0.05 * (hi - lo);
            (lo - pad, hi + pad)
        }
        (Scale::Linear, _) => {
            if hi - lo <= 1e-300 {
                let d = if lo == 0.0 { 1.0 } else { lo.abs() * 0.1 };
                return (lo - d, hi + d);
            }
            let pad = 0.05 * (hi - lo);
            (lo - pad, hi + pad)
        }
    }
}

/// "Nice" tick positions covering [lo, hi]: steps of 1, 2 or 5 times a power of ten.
pub fn nice_ticks(lo: f64, hi: f64) -> Vec<f64> {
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

/// A linear tick label: plain decimals, scientific below 1e-3 or from 1e4 (set as 4×10⁻⁶ by
/// [`crate::text`]).
pub fn tick_label(v: f64) -> String {
    if v == 0.0 {
        "0".into()
    } else if v.abs() >= 1e4 || v.abs() < 1e-3 {
        // one decimal of mantissa, none when it is 0: 4e-6, 1.5e4
        format!("{v:.1e}").replace(".0e", "e")
    } else {
        let s = format!("{v:.4}");
        s.trim_end_matches('0').trim_end_matches('.').to_string()
    }
}

/// Ticks of an axis with extent (lo, hi) on its scale: (position on the scale, label).
fn ticks(a: &Axis, lo: f64, hi: f64) -> Vec<(f64, String)> {
    match (&a.ticks, a.scale) {
        (Ticks::At(v), _) => v
            .iter()
            .filter_map(|(t, l)| Some((axis_value(a.scale, *t)?, l.clone())))
            .filter(|(t, _)| *t >= lo - 1e-9 && *t <= hi + 1e-9)
            .collect(),
        (Ticks::Auto, Scale::Linear) => nice_ticks(lo, hi)
            .into_iter()
            .map(|t| (t, tick_label(t)))
            .collect(),
        (Ticks::Auto, Scale::Log10) => {
            let step = ((hi - lo) / 8.0).ceil().max(1.0) as i64;
            let mut e = (lo - 1e-9).ceil() as i64;
            let mut out = Vec::new();
            while e as f64 <= hi + 1e-9 {
                out.push((e as f64, format!("1e{e}")));
                e += step;
            }
            out
        }
    }
}

fn label(x: f64, y: f64, size: f64, anchor: Anchor, color: Color, text: &str) -> Item {
    Item::Text(Label {
        x,
        y,
        size,
        anchor,
        color,
        vertical: false,
        text: text.into(),
    })
}

/// The width of a label as it is set (see [`crate::text`]), by the embedded font's advances.
pub(crate) fn text_width(s: &str, size: f64) -> f64 {
    crate::text::width(s, size)
}

/// How much of a series lies in `b`: its points, and (for a polyline) the points every
/// unit along its segments.
fn hits(b: Rect, q: &[(f64, f64)], line: bool) -> usize {
    let inside = |p: (f64, f64)| p.0 >= b.x && p.0 <= b.x + b.w && p.1 >= b.y && p.1 <= b.y + b.h;
    let mut n = q.iter().filter(|p| inside(**p)).count();
    if line {
        for s in q.windows(2) {
            let (a, c) = (s[0], s[1]);
            let len = (c.0 - a.0).abs().max((c.1 - a.1).abs());
            let k = (len.ceil() as usize).min(10_000);
            n += (1..k)
                .filter(|&j| {
                    let t = j as f64 / k as f64;
                    inside((a.0 + (c.0 - a.0) * t, a.1 + (c.1 - a.1) * t))
                })
                .count();
        }
    }
    n
}

/// The primitives of one panel; its axes' extents.
fn panel(
    f: &Figure,
    p: &Panel,
    clips: &mut Vec<Rect>,
    out: &mut Vec<Item>,
) -> ((f64, f64), (f64, f64)) {
    let th = &f.theme;
    let r = p.area;
    let pts: Vec<Vec<(f64, f64)>> = p.series.iter().map(|s| drawable(p, s)).collect();
    let xs: Vec<f64> = pts.iter().flatten().map(|q| q.0).collect();
    let ys: Vec<f64> = pts.iter().flatten().map(|q| q.1).collect();
    let (x0, x1) = extent(&p.x, &xs);
    let (y0, y1) = extent(&p.y, &ys);
    let sx = |x: f64| r.x + (x - x0) / (x1 - x0) * r.w;
    let sy = |y: f64| r.y + (1.0 - (y - y0) / (y1 - y0)) * r.h;
    let (bottom, right) = (r.y + r.h, r.x + r.w);
    let xt = ticks(&p.x, x0, x1);
    let yt = ticks(&p.y, y0, y1);
    // grid lines under the frame
    if let Some(c) = p.y.grid {
        for (t, _) in &yt {
            out.push(Item::Line {
                a: (r.x, sy(*t)),
                b: (right, sy(*t)),
                stroke: Stroke {
                    color: c,
                    ..SOLID_BLACK
                },
                clip: None,
            });
        }
    }
    if let Some(c) = p.x.grid {
        for (t, _) in &xt {
            out.push(Item::Line {
                a: (sx(*t), r.y),
                b: (sx(*t), bottom),
                stroke: Stroke {
                    color: c,
                    ..SOLID_BLACK
                },
                clip: None,
            });
        }
    }
    out.push(Item::Rect {
        r,
        fill: None,
        stroke: Some(Color::BLACK),
    });
    // x tick labels that would run into the previous one are left out (the tick stays)
    let mut free_from = f64::NEG_INFINITY;
    for (t, l) in &xt {
        let x = sx(*t);
        if p.x.grid.is_none() {
            out.push(Item::Line {
                a: (x, bottom),
                b: (x, bottom + th.tick_length),
                stroke: SOLID_BLACK,
                clip: None,
            });
        }
        let half = text_width(l, th.tick_size) / 2.0;
        if x - half >= free_from {
            free_from = x + half + th.tick_size / 2.0;
            out.push(label(
                x,
                bottom + th.tick_gap,
                th.tick_size,
                Anchor::Middle,
                Color::BLACK,
                l,
            ));
        }
    }
    for (t, l) in &yt {
        let y = sy(*t);
        if p.y.grid.is_none() {
            out.push(Item::Line {
                a: (r.x - th.tick_length, y),
                b: (r.x, y),
                stroke: SOLID_BLACK,
                clip: None,
            });
        }
        out.push(label(
            r.x - th.tick_length - 2.0,
            y + 0.35 * th.tick_size,
            th.tick_size,
            Anchor::End,
            Color::BLACK,
            l,
        ));
    }
    let cx = r.x + r.w / 2.0;
    out.push(label(
        cx,
        r.y - th.title_gap,
        th.title_size,
        Anchor::Middle,
        Color::BLACK,
        &p.title,
    ));
    out.push(label(
        cx,
        bottom + th.xlabel_gap,
        th.label_size,
        Anchor::Middle,
        Color::BLACK,
        &p.x.label,
    ));
    out.push(Item::Text(Label {
        x: r.x - th.ylabel_gap,
        y: r.y + r.h / 2.0,
        size: th.label_size,
        anchor: Anchor::Middle,
        color: Color::BLACK,
        vertical: true,
        text: p.y.label.clone(),
    }));
    let mut clip = None;
    for rule in &p.rules {
        match rule.at {
            RuleAt::Vertical(x) => {
                let Some(x) = axis_value(p.x.scale, x).filter(|x| *x >= x0 && *x <= x1) else {
                    continue;
                };
                out.push(Item::Line {
                    a: (sx(x), r.y),
                    b: (sx(x), bottom),
                    stroke: rule.stroke,
                    clip: None,
                });
                out.push(label(
                    sx(x) + 3.0,
                    r.y + 11.0,
                    th.tick_size,
                    Anchor::Start,
                    RULE_LABEL,
                    &rule.label,
                ));
            }
            RuleAt::Slope { through, slope } => {
                let (Some(ax), Some(ay)) = (
                    axis_value(p.x.scale, through.0),
                    axis_value(p.y.scale, through.1),
                ) else {
                    continue;
                };
                let id = *clip.get_or_insert_with(|| {
                    clips.push(r);
                    clips.len() - 1
                });
                out.push(Item::Line {
                    a: (sx(x0), sy(ay + slope * (x0 - ax))),
                    b: (sx(x1), sy(ay + slope * (x1 - ax))),
                    stroke: rule.stroke,
                    clip: Some(id),
                });
            }
        }
    }
    let mut drawn = Vec::new(); // (colour, page points, has a line)
    for (i, (s, q)) in p.series.iter().zip(&pts).enumerate() {
        let c = s.color.unwrap_or_else(|| crate::figure::palette(i));
        let page: Vec<(f64, f64)> = q
            .iter()
            .map(|&(x, y)| (sx(x), sy(y.clamp(y0, y1))))
            .collect();
        if let Some(w) = s.line {
            if !page.is_empty() {
                out.push(Item::Polyline {
                    points: page.clone(),
                    stroke: Stroke {
                        color: c,
                        width: w,
                        dash: None,
                    },
                });
            }
        }
        if let Some(rad) = s.markers {
            for &c0 in &page {
                out.push(Item::Circle {
                    c: c0,
                    r: rad,
                    fill: c,
                });
            }
        }
        drawn.push((c, page, s.line.is_some()));
    }
    if p.legend == Legend::Inside {
        let labels: Vec<&str> = p.series.iter().map(|s| s.label.as_str()).collect();
        let size = th.legend_size;
        let row = size + 2.0;
        // the legend box, by the embedded font's widths
        let w = labels
            .iter()
            .map(|l| text_width(l, size))
            .fold(0.0, f64::max)
            + 12.0;
        let h = row * labels.len() as f64 + 6.0;
        // (top, left): top left, top right, bottom left, bottom right
        let corners = [(true, true), (true, false), (false, true), (false, false)];
        let box_at = |(t, l): (bool, bool)| {
            Rect::new(
                if l { r.x } else { right - w },
                if t { r.y } else { bottom - h },
                w,
                h,
            )
        };
        let ink = |b: Rect| -> usize { drawn.iter().map(|(_, q, l)| hits(b, q, *l)).sum() };
        // the corner with the least data under it, the top left on a tie
        let (t, l) = corners
            .into_iter()
            .min_by_key(|&c| ink(box_at(c)))
            .unwrap_or((true, true));
        let first = if t {
            r.y + size + 3.0
        } else {
            bottom - 4.0 - row * (labels.len() as f64 - 1.0)
        };
        for (i, ((c, _, _), lab)) in drawn.iter().zip(&labels).enumerate() {
            let (x, a) = if l {
                (r.x + 6.0, Anchor::Start)
            } else {
                (right - 6.0, Anchor::End)
            };
            out.push(label(x, first + row * i as f64, size, a, *c, lab));
        }
    }
    if let Legend::Right(keys) = &p.legend {
        legend_right(th, r, keys, out);
    }
    ((x0, x1), (y0, y1))
}

/// The entries of [`Legend::Right`], one a row, right of the plot area.
fn legend_right(
    th: &crate::figure::Theme,
    r: Rect,
    keys: &[crate::figure::Key],
    out: &mut Vec<Item>,
) {
    let right = r.x + r.w;
    for (j, k) in keys.iter().enumerate() {
        let ly = r.y + 14.0 + (th.legend_size + 5.0) * j as f64;
        out.push(Item::Line {
            a: (right + 10.0, ly),
            b: (right + 34.0, ly),
            stroke: k.stroke,
            clip: None,
        });
        out.push(label(
            right + 40.0,
            ly + 4.0,
            th.legend_size,
            Anchor::Start,
            Color::BLACK,
            &k.label,
        ));
    }
}

/// Every primitive of the figure, in drawing order; texts that are empty are left out.
pub fn layout(f: &Figure) -> Scene {
    let mut items = vec![Item::Rect {
        r: Rect::new(0.0, 0.0, f.width, f.height),
        fill: Some(Color::WHITE),
        stroke: None,
    }];
    let mut clips = Vec::new();
    let mut panels = Vec::new();
    for p in &f.panels {
        let mut own = Vec::new();
        let (x, y) = panel(f, p, &mut clips, &mut own);
        // empty texts are left out
        own.retain(|i| !matches!(i, Item::Text(l) if l.text.is_empty()));
        let start = items.len();
        items.extend(own);
        panels.push(PanelBox {
            items: start..items.len(),
            area: p.area,
            x,
            y,
            x_scale: p.x.scale,
            y_scale: p.y.scale,
        });
    }
    for t in &f.texts {
        if !t.text.is_empty() {
            items.push(label(t.x, t.y, t.size, t.anchor, t.color, &t.text));
        }
    }
    Scene {
        width: f.width,
        height: f.height,
        clips,
        items,
        panels,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn ticks_are_nice() {
        assert_eq!(
            nice_ticks(0.0, 1.0),
            vec![0.0, 0.2, 0.4, 0.6000000000000001, 0.8, 1.0]
        );
        assert!(nice_ticks(-2e-6, 5e-6).len() >= 3);
        assert_eq!(tick_label(0.6000000000000001), "0.6");
        assert_eq!(tick_label(-5e-4), "-5e-4");
        assert_eq!(tick_label(2.5e-6), "2.5e-6");
        assert_eq!(tick_label(15000.0), "1.5e4");
    }

    #[test]
    fn decades_cover_the_data_in_whole_powers_of_ten() {
        let a = Axis::log10("y").decades();
        assert_eq!(extent(&a, &[-12.6, -1.2]), (-13.0, -1.0));
        assert_eq!(extent(&a, &[-3.0]), (-3.0, -2.0));
        let t = ticks(&a, -13.0, -1.0);
        // 12 decades: every second one
        assert_eq!(t.first().unwrap().1, "1e-13");
        assert_eq!(t.len(), 7);
        assert_eq!(t.last().unwrap().1, "1e-1");
    }

    #[test]
    fn log_axes_drop_values_that_are_not_positive() {
        let p = Panel {
            x: Axis::log10("x"),
            y: Axis::linear("y"),
            series: vec![Curve::line(
                "",
                vec![
                    (0.0, 1.0),
                    (1e-3, 2.0),
                    (-1.0, 3.0),
                    (1e-2, f64::NAN),
                    (1e-1, 4.0),
                ],
                1.0,
            )],
            ..Panel::default()
        };
        assert_eq!(drawable(&p, &p.series[0]), vec![(-3.0, 2.0), (-1.0, 4.0)]);
    }

    #[test]
    fn crowded_x_tick_labels_are_thinned() {
        let mut f = Figure::new(300.0, 200.0);
        let ticks: Vec<(f64, String)> = (0..20).map(|i| (i as f64, format!("{i}.000"))).collect();
        f.panels.push(Panel {
            area: Rect::new(40.0, 20.0, 200.0, 140.0),
            x: Axis::linear("").range(0.0, 19.0).ticks_at(ticks),
            ..Panel::default()
        });
        let sc = layout(&f);
        let marks = sc
            .items
            .iter()
            .filter(|i| matches!(i, Item::Line { a, b, .. } if a.0 == b.0 && b.1 > 160.0))
            .count();
        let labels: Vec<&Label> = sc
            .items
            .iter()
            .filter_map(|i| match i {
                Item::Text(l) if l.text.ends_with(".000") => Some(l),
                _ => None,
            })
            .collect();
        assert_eq!(marks, 20, "every tick keeps its mark");
        assert!(labels.len() >= 5 && labels.len() < 20, "{}", labels.len());
        // kept labels do not overlap
        for w in labels.windows(2) {
            let (a, b) = (w[0], w[1]);
            let gap =
                (b.x - text_width(&b.text, 10.0) / 2.0) - (a.x + text_width(&a.text, 10.0) / 2.0);
            assert!(gap > 0.0, "{} {} {gap}", a.text, b.text);
        }
    }

    #[test]
    fn y_values_outside_a_fixed_range_are_drawn_on_its_edge() {
        let mut f = Figure::new(100.0, 100.0);
        f.panels.push(Panel {
            area: Rect::new(10.0, 10.0, 80.0, 80.0),
            y: Axis::linear("").range(0.0, 1.0),
            series: vec![Curve::dots("", vec![(0.0, 5.0), (1.0, -5.0)], 1.0)],
            ..Panel::default()
        });
        let c: Vec<(f64, f64)> = layout(&f)
            .items
            .iter()
            .filter_map(|i| match i {
                Item::Circle { c, .. } => Some(*c),
                _ => None,
            })
            .collect();
        let want = [
            (10.0 + 80.0 * 0.05 / 1.1, 10.0),
            (90.0 - 80.0 * 0.05 / 1.1, 90.0),
        ];
        assert_eq!(c.len(), 2);
        for (got, want) in c.iter().zip(want) {
            assert!(
                (got.0 - want.0).abs() < 1e-9 && (got.1 - want.1).abs() < 1e-9,
                "{c:?}"
            );
        }
    }
}
