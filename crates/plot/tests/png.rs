//! The PNG end to end: figures rendered by resvg, decoded by the png crate, have the SVG's
//! size, the expected colours where their parts are, ink in every panel the SVG names,
//! anti-aliased edges and set text (scripts above and below the baseline).

mod common;
use common::{decode, panels};
use kamnf_plot::{Axis, Color, Curve, Figure, Panel, Rect, Rule};

const RED: [u8; 3] = [255, 0, 0];
const BLUE: [u8; 3] = [0, 0, 255];
const WHITE: [u8; 3] = [255, 255, 255];
const BLACK: [u8; 3] = [0, 0, 0];

/// 200 x 150 units, plot area (40, 30) to (180, 120), data 0..10 on both axes.
fn small(title: &str) -> Figure {
    let mut f = Figure::new(200.0, 150.0);
    f.panels.push(Panel {
        area: Rect::new(40.0, 30.0, 140.0, 90.0),
        title: title.into(),
        x: Axis::linear("x").range(0.0, 10.0),
        y: Axis::linear("y").range(0.0, 10.0),
        series: vec![
            Curve::line("", vec![(0.0, 5.0), (10.0, 5.0)], 2.0).with_color(Color::rgb(255, 0, 0)),
            Curve::dots("", vec![(5.0, 8.0)], 4.0).with_color(Color::rgb(0, 0, 255)),
        ],
        rules: vec![Rule::vertical(2.5, "")],
        ..Panel::default()
    });
    f
}

/// Pixels of the PNG at 2 pixels per unit of the figure point (x, y).
fn at(img: &common::Image, x: f64, y: f64) -> [u8; 3] {
    img.pixel((2.0 * x) as usize, (2.0 * y) as usize)
}

#[test]
fn a_small_figure_decodes_to_the_expected_pixels() {
    let png = small("Test Title").png();
    let img = decode(&png);
    assert_eq!((img.width, img.height), (400, 300));
    // the red line at y = 5: page y = 30 + 45 = 75, 4 pixels wide
    for x in [50.0, 110.0, 145.0, 175.0] {
        assert_eq!(at(&img, x, 75.0), RED, "line at x = {x}");
        assert_eq!(at(&img, x, 74.0), RED, "line at x = {x}");
        assert_eq!(at(&img, x, 72.0), WHITE, "above the line at x = {x}");
    }
    // the blue marker at (5, 8): page (110, 48), radius 8 pixels
    assert_eq!(at(&img, 110.0, 48.0), BLUE);
    assert_eq!(at(&img, 112.0, 46.5), BLUE);
    assert_eq!(at(&img, 116.0, 48.0), WHITE);
    // ... with an anti-aliased rim: pixels between blue and white
    let rim = (200..240)
        .map(|x| img.pixel(x, 101))
        .filter(|p| *p != BLUE && *p != WHITE)
        .count();
    assert!(rim >= 2, "{rim}");
    // background inside and outside the plot area
    assert_eq!(at(&img, 145.0, 102.0), WHITE);
    assert_eq!(at(&img, 190.0, 140.0), WHITE);
    // the frame: 2 pixels wide on the left edge at page x = 40
    assert_eq!(img.pixel(79, 120), BLACK);
    assert_eq!(img.pixel(80, 120), BLACK);
    assert_eq!(img.pixel(77, 120), WHITE);
    assert_eq!(img.pixel(82, 120), WHITE);
    // the grey dashed rule at x = 2.5 (page 75): grey on some rows, white on others
    let col: Vec<[u8; 3]> = (62..238).map(|y| img.pixel(150, y)).collect();
    assert!(col.contains(&[0x88, 0x88, 0x88]), "dashes");
    assert!(col.iter().filter(|p| **p == WHITE).count() > 40, "gaps");
    // the title: dark pixels above the plot area (baseline at page y 18), none in the
    // white band between it and the frame (right of the y tick labels)
    let title = img.dark(80, 10, img.width, 38);
    assert!(title > 150, "title ink: {title}");
    assert_eq!(img.ink(80, 0, img.width, 8), 0, "nothing above the title");
    assert_eq!(
        img.ink(80, 42, img.width, 58),
        0,
        "nothing between title and frame"
    );
    // anti-aliased text: grey pixels as well as dark ones
    let grey = img.ink(80, 10, img.width, 38) - title;
    assert!(grey > title / 4, "{grey} grey, {title} dark");
    // a title twice as long has about twice the ink
    let long = decode(&small("Test TitleTest Title").png());
    let ink_long = long.dark(0, 10, long.width, 38);
    assert!(ink_long > 3 * title / 2, "{ink_long}");
}

#[test]
fn the_same_figure_gives_the_same_bytes() {
    assert_eq!(small("a").png(), small("a").png());
    assert_ne!(small("a").png(), small("b").png());
}

#[test]
fn greek_and_scripts_are_drawn() {
    // the ASCII names are the letters: the same SVG, the same pixels
    let greek = small("Δ ε − λ");
    assert_eq!(greek.png(), small("Delta eps - lambda").png());
    assert!(greek.svg().contains(">Δ ε − λ</text>"));
    // every glyph is drawn: not the blank of a missing glyph
    let img = decode(&greek.png());
    assert!(img.dark(80, 10, img.width, 40) > 100);
    // scripts: T^nf_2i has ink above and below the band of a plain T at the same place
    let rows = |t: &str| -> Vec<usize> {
        let img = decode(&small(t).png());
        (0..56).map(|y| img.ink(80, y, img.width, y + 1)).collect()
    };
    let (plain, set) = (rows("T"), rows("T^nf_2i"));
    let band = |r: &[usize]| {
        let first = r.iter().position(|&n| n > 0).unwrap();
        let last = r.iter().rposition(|&n| n > 0).unwrap();
        (first, last)
    };
    let ((p0, p1), (s0, s1)) = (band(&plain), band(&set));
    assert!(
        s0 <= p0 && s1 > p1 + 3,
        "T rows {p0}..{p1}, T^nf_2i rows {s0}..{s1}"
    );
}

#[test]
fn scale_one_is_half_the_size() {
    let img = decode(&small("t").png_at(1));
    assert_eq!((img.width, img.height), (200, 150));
    assert_eq!(img.pixel(145, 75), RED);
}

fn four_panels() -> Figure {
    let p = |k: f64| Panel {
        title: format!("panel {k}, omega = {k}"),
        x: Axis::linear("t"),
        y: Axis::linear("sin(omega t)"),
        series: vec![Curve::line(
            "sin",
            (0..1500)
                .map(|i| (i as f64, (k * i as f64 / 100.0).sin()))
                .collect(),
            0.8,
        )],
        ..Panel::default()
    };
    Figure::grid("four panels", vec![p(1.0), p(2.0), p(3.0), p(4.0)], 2)
}

#[test]
fn a_multi_panel_figure_is_small_on_disk_and_every_panel_is_drawn() {
    let f = four_panels();
    let png = f.png();
    let img = decode(&png);
    assert_eq!((img.width, img.height), (1840, 1260));
    // 7 MB of pixels, mostly white
    assert!(png.len() < 250_000, "{} bytes", png.len());
    let svg = f.svg();
    let ps = panels(&svg);
    assert_eq!(ps.len(), 4);
    for p in &ps {
        // the ranges of the data, padded by 5%: t from 0 to 1499, sin within [-1, 1]
        assert!(
            (p.x.0 - -74.95).abs() < 1e-9 && (p.x.1 - 1573.95).abs() < 1e-9,
            "{p:?}"
        );
        assert!(
            p.y.0 > -1.11 && p.y.0 < -1.09 && p.y.1 > 1.09 && p.y.1 < 1.11,
            "{p:?}"
        );
        assert_eq!(
            (p.x_scale.as_str(), p.y_scale.as_str()),
            ("linear", "linear")
        );
        // the curve's ink inside the plot area (2 pixels a unit, inside the frame)
        let [x, y, w, h] = p.area.map(|v| (2.0 * v) as usize);
        let ink = img.ink(x + 4, y + 4, x + w - 4, y + h - 4);
        assert!(ink > 2000, "{p:?}: {ink}");
    }
}

#[test]
fn an_empty_page_renders() {
    let img = decode(&Figure::new(0.0, 0.0).png());
    assert_eq!((img.width, img.height), (1, 1));
    let img = decode(&Figure::new(10.0, 10.0).png());
    assert_eq!(img.ink(0, 0, 20, 20), 0);
}
