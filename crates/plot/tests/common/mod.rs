//! Reading the outputs back: PNGs decoded by the png crate, the panels of the SVG by their
//! `<g class="panel">` attributes.

#![allow(dead_code)] // not every test file uses every reader

/// A decoded 8-bit RGB image.
pub struct Image {
    pub width: usize,
    pub height: usize,
    pub rgb: Vec<u8>,
}

impl Image {
    pub fn pixel(&self, x: usize, y: usize) -> [u8; 3] {
        let i = 3 * (y * self.width + x);
        [self.rgb[i], self.rgb[i + 1], self.rgb[i + 2]]
    }

    /// Pixels in the rectangle [x0, x1) x [y0, y1) (pixel units) that are not white.
    pub fn ink(&self, x0: usize, y0: usize, x1: usize, y1: usize) -> usize {
        (y0..y1.min(self.height))
            .flat_map(|y| (x0..x1.min(self.width)).map(move |x| (x, y)))
            .filter(|&(x, y)| self.pixel(x, y) != [255, 255, 255])
            .count()
    }

    /// Pixels in the rectangle darker than mid-grey.
    pub fn dark(&self, x0: usize, y0: usize, x1: usize, y1: usize) -> usize {
        (y0..y1.min(self.height))
            .flat_map(|y| (x0..x1.min(self.width)).map(move |x| (x, y)))
            .filter(|&(x, y)| self.pixel(x, y).iter().all(|&c| c < 128))
            .count()
    }
}

/// Decodes a PNG with the png crate; it must be 8-bit RGB.
pub fn decode(bytes: &[u8]) -> Image {
    let d = png::Decoder::new(std::io::Cursor::new(bytes));
    let mut r = d.read_info().expect("a PNG header");
    let mut buf = vec![0; r.output_buffer_size()];
    let info = r.next_frame(&mut buf).expect("the image data");
    assert_eq!(info.color_type, png::ColorType::Rgb);
    assert_eq!(info.bit_depth, png::BitDepth::Eight);
    buf.truncate(info.buffer_size());
    Image {
        width: info.width as usize,
        height: info.height as usize,
        rgb: buf,
    }
}

/// A panel as the SVG describes it.
#[derive(Debug, PartialEq)]
pub struct SvgPanel {
    pub area: [f64; 4],
    pub x: (f64, f64),
    pub y: (f64, f64),
    pub x_scale: String,
    pub y_scale: String,
}

fn attr<'a>(line: &'a str, name: &str) -> &'a str {
    let key = format!(" {name}=\"");
    let i = line
        .find(&key)
        .unwrap_or_else(|| panic!("no {name} in {line}"))
        + key.len();
    let j = line[i..].find('"').unwrap() + i;
    &line[i..j]
}

fn nums(s: &str) -> Vec<f64> {
    s.split(' ').map(|v| v.parse().unwrap()).collect()
}

/// The panels of an SVG written by kamnf-plot, in order.
pub fn panels(svg: &str) -> Vec<SvgPanel> {
    svg.lines()
        .filter(|l| l.starts_with("<g class=\"panel\""))
        .map(|l| {
            let a = nums(attr(l, "data-area"));
            let (x, y) = (nums(attr(l, "data-x-range")), nums(attr(l, "data-y-range")));
            SvgPanel {
                area: [a[0], a[1], a[2], a[3]],
                x: (x[0], x[1]),
                y: (y[0], y[1]),
                x_scale: attr(l, "data-x-scale").into(),
                y_scale: attr(l, "data-y-scale").into(),
            }
        })
        .collect()
}
