//! The rasteriser of the PNG writer: anti-aliased lines (area coverage of a box filter),
//! dashes, round markers, and text in the built-in bitmap font, on an RGB canvas.

use crate::figure::{Anchor, Color, Rect, Stroke};
use crate::font;
use crate::layout::{Item, Label, Scene};

/// An RGB image, row by row.
pub struct Canvas {
    pub width: usize,
    pub height: usize,
    pub rgb: Vec<u8>,
}

impl Canvas {
    fn new(width: usize, height: usize) -> Canvas {
        Canvas {
            width,
            height,
            rgb: vec![255; width * height * 3],
        }
    }

    /// The colour at pixel (x, y).
    pub fn pixel(&self, x: usize, y: usize) -> Color {
        let i = 3 * (y * self.width + x);
        Color::rgb(self.rgb[i], self.rgb[i + 1], self.rgb[i + 2])
    }

    fn set(&mut self, x: i64, y: i64, c: Color) {
        if x >= 0 && y >= 0 && (x as usize) < self.width && (y as usize) < self.height {
            let i = 3 * (y as usize * self.width + x as usize);
            self.rgb[i..i + 3].copy_from_slice(&[c.r, c.g, c.b]);
        }
    }

    fn blend(&mut self, x: usize, y: usize, c: Color, a: f32) {
        let i = 3 * (y * self.width + x);
        for (k, v) in [c.r, c.g, c.b].into_iter().enumerate() {
            let d = self.rgb[i + k] as f32;
            self.rgb[i + k] = (d + (v as f32 - d) * a).round() as u8;
        }
    }
}

/// Pixel bounds (half-open) in which a shape may draw.
#[derive(Clone, Copy)]
struct Bounds {
    x0: i64,
    y0: i64,
    x1: i64,
    y1: i64,
}

impl Bounds {
    fn of(r: Rect) -> Bounds {
        Bounds {
            x0: r.x.round() as i64,
            y0: r.y.round() as i64,
            x1: (r.x + r.w).round() as i64,
            y1: (r.y + r.h).round() as i64,
        }
    }

    fn meet(self, o: Bounds) -> Bounds {
        Bounds {
            x0: self.x0.max(o.x0),
            y0: self.y0.max(o.y0),
            x1: self.x1.min(o.x1),
            y1: self.y1.min(o.y1),
        }
    }
}

/// Coverage of one shape, accumulated by maximum (so that the segments of a polyline or
/// the dashes of a line do not darken where they overlap), then blended once.
struct Mask {
    b: Bounds,
    cov: Vec<f32>,
}

/// Length of the overlap of [c - 0.5, c + 0.5] with [-h, h].
fn overlap(c: f64, h: f64) -> f64 {
    ((c + 0.5).min(h) - (c - 0.5).max(-h)).clamp(0.0, 1.0)
}

impl Mask {
    fn new(b: Bounds) -> Mask {
        let (w, h) = ((b.x1 - b.x0).max(0), (b.y1 - b.y0).max(0));
        Mask {
            b,
            cov: vec![0.0; (w * h) as usize],
        }
    }

    /// Calls `f(px, py)` at the centres of the pixels of `bx` (meeting the mask) and keeps
    /// the largest coverage.
    fn fill(&mut self, bx: Bounds, f: impl Fn(f64, f64) -> f64) {
        let bx = bx.meet(self.b);
        let w = self.b.x1 - self.b.x0;
        for y in bx.y0..bx.y1 {
            for x in bx.x0..bx.x1 {
                let c = f(x as f64 + 0.5, y as f64 + 0.5) as f32;
                if c > 0.0 {
                    let i = ((y - self.b.y0) * w + (x - self.b.x0)) as usize;
                    if c > self.cov[i] {
                        self.cov[i] = c;
                    }
                }
            }
        }
    }

    fn around(a: (f64, f64), b: (f64, f64), m: f64) -> Bounds {
        Bounds {
            x0: (a.0.min(b.0) - m).floor() as i64,
            y0: (a.1.min(b.1) - m).floor() as i64,
            x1: (a.0.max(b.0) + m).ceil() as i64 + 1,
            y1: (a.1.max(b.1) + m).ceil() as i64 + 1,
        }
    }

    /// A segment of width `w`; `round`: round caps, else flat caps `ext` beyond the ends.
    fn segment(&mut self, a: (f64, f64), b: (f64, f64), w: f64, round: bool, ext: f64) {
        let h = w / 2.0;
        let (dx, dy) = (b.0 - a.0, b.1 - a.1);
        let len = (dx * dx + dy * dy).sqrt();
        let bx = Mask::around(a, b, h + ext + 1.0);
        if len < 1e-9 {
            if round {
                self.fill(bx, |px, py| {
                    overlap(((px - a.0).powi(2) + (py - a.1).powi(2)).sqrt(), h)
                });
            }
            return;
        }
        let (ux, uy) = (dx / len, dy / len);
        self.fill(bx, |px, py| {
            let (rx, ry) = (px - a.0, py - a.1);
            let u = rx * ux + ry * uy;
            let v = rx * uy - ry * ux;
            if round {
                let uc = u.clamp(0.0, len);
                let d = ((u - uc).powi(2) + v * v).sqrt();
                overlap(d, h)
            } else {
                overlap(v, h) * overlap(u - len / 2.0, len / 2.0 + ext)
            }
        });
    }

    fn disc(&mut self, c: (f64, f64), r: f64) {
        let bx = Mask::around(c, c, r + 1.0);
        self.fill(bx, |px, py| {
            let d = ((px - c.0).powi(2) + (py - c.1).powi(2)).sqrt();
            (r + 0.5 - d).clamp(0.0, 1.0)
        });
    }

    fn paint(&self, cv: &mut Canvas, c: Color) {
        let w = self.b.x1 - self.b.x0;
        for y in self.b.y0..self.b.y1 {
            for x in self.b.x0..self.b.x1 {
                let a = self.cov[((y - self.b.y0) * w + (x - self.b.x0)) as usize];
                if a > 0.0 {
                    cv.blend(x as usize, y as usize, c, a.min(1.0));
                }
            }
        }
    }
}

/// Moves the centre line of a horizontal or vertical line of `w` pixels onto the pixel grid,
/// so that it is sharp: odd widths on pixel centres, even ones on pixel edges.
fn snap(v: f64, w: f64) -> f64 {
    if (w.round() as i64) % 2 == 1 {
        v.floor() + 0.5
    } else {
        v.round()
    }
}

/// A straight line (flat caps `ext` beyond the ends), dashed or not.
fn line(m: &mut Mask, a: (f64, f64), b: (f64, f64), w: f64, dash: Option<(f64, f64)>, ext: f64) {
    let (mut a, mut b) = (a, b);
    if a.1 == b.1 {
        a.1 = snap(a.1, w);
        b.1 = a.1;
    } else if a.0 == b.0 {
        a.0 = snap(a.0, w);
        b.0 = a.0;
    }
    match dash {
        None => m.segment(a, b, w, false, ext),
        Some((on, off)) => {
            let len = ((b.0 - a.0).powi(2) + (b.1 - a.1).powi(2)).sqrt();
            if len < 1e-9 || on <= 0.0 {
                return;
            }
            let at = |t: f64| (a.0 + (b.0 - a.0) * t / len, a.1 + (b.1 - a.1) * t / len);
            let mut t = 0.0;
            while t < len {
                m.segment(at(t), at((t + on).min(len)), w, false, 0.0);
                t += on + off.max(0.0);
            }
        }
    }
}

/// The integer scale of the font for text of `size` units at `s` pixels per unit: the 7
/// rows above the baseline are then about 0.7 of the size, like a sans-serif's capitals.
fn font_scale(size: f64, s: f64) -> usize {
    ((size * s / 10.0).round() as usize).max(1)
}

/// Width in pixels of ASCII text at scale `k`, `bold`: every glyph one pixel wider.
fn text_width(t: &str, k: usize, bold: bool) -> usize {
    font::width(t) * k + if bold { t.chars().count() } else { 0 }
}

/// Text in the bitmap font. Text that would run off the page is drawn one scale smaller
/// (and bold, to keep it prominent), down to scale 1, then moved inside the page.
fn text(cv: &mut Canvas, l: &Label, s: f64) {
    let t = font::ascii(&l.text);
    let room = if l.vertical { cv.height } else { cv.width } as f64;
    let anchor = |w: f64| match l.anchor {
        Anchor::Start => 0.0,
        Anchor::Middle => w / 2.0,
        Anchor::End => w,
    };
    // along the text, from where it is anchored (upwards for vertical text)
    let along = if l.vertical {
        cv.height as f64 - l.y * s
    } else {
        l.x * s
    };
    let fits = |k: usize, bold: bool| {
        let w = text_width(&t, k, bold) as f64;
        let start = along - anchor(w);
        start >= 0.0 && start + w <= room
    };
    let (mut k, mut bold) = (font_scale(l.size, s), false);
    while k > 1 && !fits(k, false) {
        k -= 1;
        bold = true;
    }
    bold &= fits(k, true);
    let w = text_width(&t, k, bold) as f64;
    let mut start = (along - anchor(w)).round();
    if w < room {
        start = start.clamp(0.0, room - w);
    }
    let (bx, by) = ((l.x * s).round() as i64, (l.y * s).round() as i64);
    let (k, extra) = (k as i64, bold as i64);
    let mut u = start as i64; // along the text, in pixels from the page's left (bottom)
    for c in t.chars() {
        let Some(g) = font::glyph(c) else { continue };
        for (r, bits) in g.rows.iter().enumerate() {
            for j in 0..5 {
                if bits & (0x10 >> j) == 0 {
                    continue;
                }
                let du = (j - g.left) as i64 * k;
                let dv = (r as i64 - font::ASCENT as i64) * k;
                for a in 0..k + extra {
                    for b in 0..k {
                        if l.vertical {
                            // reading upwards: along the text is up the page
                            let y = cv.height as i64 - 1 - (u + du + a);
                            cv.set(bx + dv + b, y, l.color);
                        } else {
                            cv.set(u + du + a, by + dv + b, l.color);
                        }
                    }
                }
            }
        }
        u += (g.width as i64 + 1) * k + extra;
    }
}

fn stroke_mask(cv: &Canvas, a: (f64, f64), b: (f64, f64), st: &Stroke, s: f64) -> Mask {
    let m = st.width * s / 2.0 + 2.0;
    Mask::new(Mask::around(a, b, m).meet(Bounds {
        x0: 0,
        y0: 0,
        x1: cv.width as i64,
        y1: cv.height as i64,
    }))
}

/// The scene at `scale` pixels per unit.
pub fn render(sc: &Scene, scale: u32) -> Canvas {
    let s = scale as f64;
    let mut cv = Canvas::new(
        (sc.width * s).round() as usize,
        (sc.height * s).round() as usize,
    );
    let page = Bounds {
        x0: 0,
        y0: 0,
        x1: cv.width as i64,
        y1: cv.height as i64,
    };
    let px = |p: (f64, f64)| (p.0 * s, p.1 * s);
    for it in &sc.items {
        match it {
            Item::Rect { r, fill, stroke } => {
                let pr = Rect::new(r.x * s, r.y * s, r.w * s, r.h * s);
                if let Some(c) = fill {
                    let b = Bounds::of(pr).meet(page);
                    for y in b.y0..b.y1 {
                        for x in b.x0..b.x1 {
                            cv.set(x, y, *c);
                        }
                    }
                }
                if let Some(c) = stroke {
                    let w = s;
                    let (x0, y0, x1, y1) = (pr.x, pr.y, pr.x + pr.w, pr.y + pr.h);
                    let (x0, x1) = (snap(x0, w), snap(x1, w));
                    let (y0, y1) = (snap(y0, w), snap(y1, w));
                    let mut m = Mask::new(Mask::around((x0, y0), (x1, y1), w + 2.0).meet(page));
                    for (a, b) in [
                        ((x0, y0), (x1, y0)),
                        ((x1, y0), (x1, y1)),
                        ((x1, y1), (x0, y1)),
                        ((x0, y1), (x0, y0)),
                    ] {
                        line(&mut m, a, b, w, None, w / 2.0);
                    }
                    m.paint(&mut cv, *c);
                }
            }
            Item::Line { a, b, stroke, clip } => {
                let (a, b) = (px(*a), px(*b));
                let mut m = stroke_mask(&cv, a, b, stroke, s);
                if let Some(i) = clip {
                    let r = sc.clips[*i];
                    m = Mask::new(m.b.meet(Bounds::of(Rect::new(
                        r.x * s,
                        r.y * s,
                        r.w * s,
                        r.h * s,
                    ))));
                }
                line(&mut m, a, b, stroke.width * s, stroke.dash, 0.0);
                m.paint(&mut cv, stroke.color);
            }
            Item::Polyline { points, stroke } => {
                let p: Vec<(f64, f64)> = points.iter().map(|q| px(*q)).collect();
                let (mut lo, mut hi) = (p[0], p[0]);
                for q in &p {
                    lo = (lo.0.min(q.0), lo.1.min(q.1));
                    hi = (hi.0.max(q.0), hi.1.max(q.1));
                }
                let w = stroke.width * s;
                let mut m = Mask::new(Mask::around(lo, hi, w / 2.0 + 2.0).meet(page));
                if p.len() == 1 {
                    m.segment(p[0], p[0], w, true, 0.0);
                }
                for q in p.windows(2) {
                    m.segment(q[0], q[1], w, true, 0.0);
                }
                m.paint(&mut cv, stroke.color);
            }
            Item::Circle { c, r, fill } => {
                let c = px(*c);
                let mut m = Mask::new(Mask::around(c, c, r * s + 2.0).meet(page));
                m.disc(c, r * s);
                m.paint(&mut cv, *fill);
            }
            Item::Text(l) => text(&mut cv, l, s),
        }
    }
    cv
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn coverage_of_a_box() {
        assert_eq!(overlap(0.0, 0.5), 1.0);
        assert_eq!(overlap(0.5, 0.5), 0.5);
        assert_eq!(overlap(2.0, 0.5), 0.0);
        assert!((overlap(0.0, 0.25) - 0.5).abs() < 1e-12);
    }

    #[test]
    fn lines_on_the_grid_are_sharp() {
        assert_eq!(snap(80.0, 1.0), 80.5);
        assert_eq!(snap(80.3, 2.0), 80.0);
        let mut cv = Canvas::new(10, 10);
        let mut m = Mask::new(Bounds {
            x0: 0,
            y0: 0,
            x1: 10,
            y1: 10,
        });
        line(&mut m, (1.0, 4.0), (9.0, 4.0), 1.0, None, 0.0);
        m.paint(&mut cv, Color::BLACK);
        // one row of full black between x = 1 and 9, nothing above or below
        assert!((1..9).all(|x| cv.pixel(x, 4) == Color::BLACK));
        assert!((0..10).all(|x| cv.pixel(x, 3) == Color::WHITE && cv.pixel(x, 5) == Color::WHITE));
        assert_eq!(cv.pixel(0, 4), Color::WHITE);
        assert_eq!(cv.pixel(9, 4), Color::WHITE);
    }

    #[test]
    fn text_is_drawn_at_its_baseline() {
        let mut cv = Canvas::new(40, 20);
        let l = Label {
            x: 2.0,
            y: 10.0,
            size: 10.0,
            anchor: Anchor::Start,
            color: Color::BLACK,
            vertical: false,
            text: "T".into(),
        };
        text(&mut cv, &l, 1.0);
        // 'T': top bar on row 3 (baseline 10 - 7), stem in column 2 + 2 down to row 9
        assert!((2..7).all(|x| cv.pixel(x, 3) == Color::BLACK));
        assert!((3..10).all(|y| cv.pixel(4, y) == Color::BLACK));
        assert_eq!(cv.pixel(4, 10), Color::WHITE);
        assert_eq!(cv.pixel(2, 4), Color::WHITE);
    }
}
