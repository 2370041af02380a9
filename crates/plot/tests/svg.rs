//! The SVG writer: well-formed, escaped, and the parts of the model in it.

mod common;
use kamnf_plot::{Axis, Curve, Figure, Legend, Panel, Rule};

fn panel() -> Panel {
    Panel {
        title: "r <t>".into(),
        x: Axis::linear("t"),
        y: Axis::linear("r"),
        series: vec![Curve::line(
            "a & b",
            vec![(0.0, 1.0), (1.0, 2.0), (2.0, f64::NAN)],
            0.8,
        )],
        rules: vec![Rule::vertical(1.0, "C1"), Rule::vertical(7.0, "outside")],
        ..Panel::default()
    }
}

#[test]
fn a_figure_is_well_formed_svg() {
    let s = Figure::grid("test", vec![panel(), panel()], 2).svg();
    assert!(s.starts_with("<svg") && s.ends_with("</svg>\n"));
    assert!(s.contains(r#"width="920" height="330""#));
    assert!(s.contains("a &amp; b") && s.contains("r &lt;t&gt;"));
    assert_eq!(s.matches("<polyline").count(), 2);
    assert!(!s.contains("NaN"));
    // the rule inside the range is drawn and labelled, the one outside is not
    assert_eq!(s.matches(">C1</text>").count(), 2);
    assert!(!s.contains("outside"));
    // every element on its own line, opened and closed
    for l in s.lines().skip(1) {
        assert!(l.starts_with('<') && l.ends_with('>'), "{l}");
    }
    assert_eq!(s.matches("<text").count(), s.matches("</text>").count());
}

#[test]
fn log_axes_and_the_right_legend() {
    let p = Panel {
        area: kamnf_plot::Rect::new(80.0, 40.0, 430.0, 380.0),
        x: Axis::log10("eps"),
        y: Axis::log10("err").decades(),
        series: vec![Curve::line("", vec![(1e-4, 1e-12), (1e-3, 1e-4)], 2.0)],
        rules: vec![Rule::slope((1e-4, 1e-12), 8.0, kamnf_plot::palette(0))],
        legend: Legend::Right(vec![kamnf_plot::Key {
            label: "2i = 8".into(),
            stroke: kamnf_plot::Stroke {
                color: kamnf_plot::palette(0),
                width: 2.0,
                dash: None,
            },
        }]),
        ..Panel::default()
    };
    let mut f = Figure::new(640.0, 480.0);
    f.panels.push(p);
    let s = f.svg();
    // decades 1e-12..1e-4, every one labelled (8 intervals), as 10 with a superscript
    for e in -12..=-4 {
        let sup = format!(r#"font-size="7">−{}</tspan></text>"#, -e);
        assert!(s.contains(&sup), "1e{e}");
    }
    // 9 on y, 2 (1e-4, 1e-3) on x
    assert_eq!(s.matches(">10</tspan>").count(), 9 + 2, "{s}");
    // the ranges, written on the panel: the data padded by 5% on x, whole decades on y
    let ps = common::panels(&s);
    assert_eq!(ps.len(), 1);
    assert_eq!(
        (ps[0].x_scale.as_str(), ps[0].y_scale.as_str()),
        ("log10", "log10")
    );
    assert!(
        (ps[0].x.0 - -4.05).abs() < 1e-12 && (ps[0].x.1 - -2.95).abs() < 1e-12,
        "{:?}",
        ps[0]
    );
    assert_eq!(ps[0].y, (-12.0, -4.0));
    assert_eq!(ps[0].area, [80.0, 40.0, 430.0, 380.0]);
    // the reference line is clipped to the plot area
    assert!(s.contains(r#"<clipPath id="clip0"><rect x="80" y="40" width="430" height="380"/>"#));
    assert!(s.contains(r#"clip-path="url(#clip0)""#));
    // the legend entry right of the plot area (x = 510 + 10)
    assert!(s.contains(
        r##"<line x1="520" y1="54" x2="544" y2="54" stroke="#1f77b4" stroke-width="2"/>"##
    ));
    assert!(s.contains(r#"<text x="550" y="58" font-size="10">2i = 8</text>"#));
}

#[test]
fn the_inside_legend_avoids_the_data() {
    // data in the top left corner: the legend goes to the top right
    let p = Panel {
        series: vec![Curve::line(
            "label",
            (0..100)
                .map(|i| (i as f64, if i < 30 { 10.0 } else { 0.0 }))
                .collect(),
            0.8,
        )],
        ..Panel::default()
    };
    let s = Figure::grid("", vec![p], 1).svg();
    assert!(
        s.contains(r##"text-anchor="end" fill="#1f77b4">label</text>"##),
        "{s}"
    );
}

/// A title too long for the page is set smaller, to fit it (by the font's own widths); a
/// short one is left alone.
#[test]
fn text_that_would_leave_the_page_is_squeezed_in() {
    let long = "x".repeat(400);
    let s = Figure::grid(&long, vec![panel(), panel()], 2).svg();
    let line = s.lines().find(|l| l.contains(&long)).expect("the title");
    let size: f64 = line
        .split("font-size=\"")
        .nth(1)
        .and_then(|r| r.split('"').next())
        .unwrap()
        .parse()
        .unwrap();
    let w = kamnf_plot::text::width(&long, size);
    assert!(
        size < 14.0 && w <= 920.0 - 8.0 && w > 900.0,
        "{size} {w}: {line}"
    );
    let short = Figure::grid("test", vec![panel(), panel()], 2).svg();
    assert!(
        short.contains(r#"font-size="14" text-anchor="middle">test</text>"#),
        "{short}"
    );
}

#[test]
fn the_same_figure_gives_the_same_svg() {
    let f = || Figure::grid("T^nf_2i, eps", vec![panel(), panel()], 2).svg();
    assert_eq!(f(), f());
}
