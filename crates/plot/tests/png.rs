//! The PNG writer end to end: a small figure, decoded by the independent reader of
//! `common`, has the expected size and colours where its parts are.

mod common;
use common::decode;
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
    // background inside and outside the plot area
    assert_eq!(at(&img, 145.0, 102.0), WHITE);
    assert_eq!(at(&img, 190.0, 140.0), WHITE);
    // the frame: sharp, 2 pixels wide on the left edge at page x = 40
    assert_eq!(img.pixel(79, 120), BLACK);
    assert_eq!(img.pixel(80, 120), BLACK);
    assert_eq!(img.pixel(78, 120), WHITE);
    assert_eq!(img.pixel(81, 120), WHITE);
    // the grey dashed rule at x = 2.5 (page 75): grey on some rows, white on others
    let col: Vec<[u8; 3]> = (62..238).map(|y| img.pixel(150, y)).collect();
    assert!(col.contains(&[0x88, 0x88, 0x88]), "dashes");
    assert!(col.iter().filter(|p| **p == WHITE).count() > 40, "gaps");
    // the title: black pixels above the plot area (baseline at page y 18), none in the
    // white band between it and the frame (right of the y tick labels)
    let ink = |y0: usize, y1: usize| {
        (y0..y1)
            .flat_map(|y| (80..img.width).map(move |x| (x, y)))
            .filter(|&(x, y)| img.pixel(x, y) == BLACK)
            .count()
    };
    assert!(ink(10, 37) > 150, "title ink: {}", ink(10, 37));
    assert_eq!(ink(0, 10), 0, "nothing above the title");
    assert_eq!(ink(40, 58), 0, "nothing between title and frame");
    // a title twice as long has about twice the ink
    let long = decode(&small("Test TitleTest Title").png());
    let ink_long = (10..37)
        .flat_map(|y| (0..long.width).map(move |x| (x, y)))
        .filter(|&(x, y)| long.pixel(x, y) == BLACK)
        .count();
    assert!(ink_long > 3 * ink(10, 37) / 2, "{ink_long}");
}

#[test]
fn the_same_figure_gives_the_same_bytes() {
    assert_eq!(small("a").png(), small("a").png());
    assert_ne!(small("a").png(), small("b").png());
}

#[test]
fn non_ascii_text_is_spelled_out_in_png_and_kept_in_svg() {
    let greek = small("Δ ε — λ");
    assert_eq!(greek.png(), small("Delta eps - lambda").png());
    assert_ne!(greek.png(), small("? ? ? ?").png());
    assert!(greek.svg().contains(">Δ ε — λ</text>"));
}

#[test]
fn scale_one_is_half_the_size() {
    let img = decode(&small("t").png_at(1));
    assert_eq!((img.width, img.height), (200, 150));
    assert_eq!(img.pixel(145, 75), RED);
}

#[test]
fn a_multi_panel_figure_is_small_on_disk() {
    let p = |k: f64| Panel {
        title: format!("panel {k}"),
        x: Axis::linear("t"),
        y: Axis::linear("sin"),
        series: vec![Curve::line(
            "sin",
            (0..1500)
                .map(|i| (i as f64, (k * i as f64 / 100.0).sin()))
                .collect(),
            0.8,
        )],
        ..Panel::default()
    };
    let f = Figure::grid("four panels", vec![p(1.0), p(2.0), p(3.0), p(4.0)], 2);
    let png = f.png();
    let img = decode(&png);
    assert_eq!((img.width, img.height), (1840, 1260));
    // 7 MB of pixels, mostly white
    assert!(png.len() < 250_000, "{} bytes", png.len());
}
