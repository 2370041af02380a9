//! The figure model: what is drawn, in the figure's units (SVG pixels), independent of the
//! output format.

/// An sRGB colour.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Color {
    pub r: u8,
    pub g: u8,
    pub b: u8,
}

impl Color {
    pub const BLACK: Color = Color::rgb(0, 0, 0);
    pub const WHITE: Color = Color::rgb(255, 255, 255);

    pub const fn rgb(r: u8, g: u8, b: u8) -> Color {
        Color { r, g, b }
    }

    /// From `0xRRGGBB`.
    pub const fn hex(v: u32) -> Color {
        Color::rgb((v >> 16) as u8, (v >> 8) as u8, v as u8)
    }

    /// `#rrggbb`.
    pub fn css(self) -> String {
        format!("#{:02x}{:02x}{:02x}", self.r, self.g, self.b)
    }
}

/// The series colours, in order (a series without its own colour takes the one of its
/// position in the panel).
pub const PALETTE: [Color; 10] = [
    Color::hex(0x1f77b4),
    Color::hex(0xd62728),
    Color::hex(0x2ca02c),
    Color::hex(0x9467bd),
    Color::hex(0xff7f0e),
    Color::hex(0x8c564b),
    Color::hex(0xe377c2),
    Color::hex(0x17becf),
    Color::hex(0x7f7f7f),
    Color::hex(0xbcbd22),
];

/// The `i`-th palette colour (cycling).
pub fn palette(i: usize) -> Color {
    PALETTE[i % PALETTE.len()]
}

/// A rectangle: left, top, width, height.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Rect {
    pub x: f64,
    pub y: f64,
    pub w: f64,
    pub h: f64,
}

impl Rect {
    pub fn new(x: f64, y: f64, w: f64, h: f64) -> Rect {
        Rect { x, y, w, h }
    }
}

/// How data values map onto an axis.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum Scale {
    #[default]
    Linear,
    /// Positions are log10 of the values; values <= 0 are not drawn.
    Log10,
}

/// The extent of an axis.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub enum Range {
    /// The drawn points' extent, padded by 5% on each side (on the axis' scale).
    #[default]
    Data,
    /// Log10 axes: the drawn points' extent widened to whole decades (at least one). On a
    /// linear axis the same as `Data`.
    Decades,
    /// From `lo` to `hi` in data units (ignored unless `lo < hi`, both finite and, on a log10
    /// axis, positive).
    Fixed(f64, f64),
}

/// Where an axis has ticks.
#[derive(Clone, Debug, Default, PartialEq)]
pub enum Ticks {
    /// Linear: 1-2-5 steps, at most 6 intervals; log10: whole decades labelled `1e<n>`, at most
    /// about 8.
    #[default]
    Auto,
    /// At these values (data units), with these labels; those outside the range are left out.
    At(Vec<(f64, String)>),
}

/// One axis.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Axis {
    pub label: String,
    pub scale: Scale,
    pub range: Range,
    pub ticks: Ticks,
    /// Grid lines across the plot area at the ticks, in this colour, instead of tick marks.
    pub grid: Option<Color>,
}

impl Axis {
    pub fn linear(label: &str) -> Axis {
        Axis {
            label: label.into(),
            ..Axis::default()
        }
    }

    pub fn log10(label: &str) -> Axis {
        Axis {
            label: label.into(),
            scale: Scale::Log10,
            ..Axis::default()
        }
    }

    /// A fixed range (data units).
    pub fn range(self, lo: f64, hi: f64) -> Axis {
        Axis {
            range: Range::Fixed(lo, hi),
            ..self
        }
    }

    /// A fixed range if one is given, else from the data.
    pub fn range_or_data(self, r: Option<(f64, f64)>) -> Axis {
        Axis {
            range: r.map_or(Range::Data, |(lo, hi)| Range::Fixed(lo, hi)),
            ..self
        }
    }

    /// See [`Range::Decades`].
    pub fn decades(self) -> Axis {
        Axis {
            range: Range::Decades,
            ..self
        }
    }

    /// Ticks at these values with these labels.
    pub fn ticks_at(self, ticks: Vec<(f64, String)>) -> Axis {
        Axis {
            ticks: Ticks::At(ticks),
            ..self
        }
    }

    /// Grid lines instead of tick marks.
    pub fn grid(self, c: Color) -> Axis {
        Axis {
            grid: Some(c),
            ..self
        }
    }
}

/// A line style.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Stroke {
    pub color: Color,
    pub width: f64,
    /// Dash and gap lengths; `None`: solid.
    pub dash: Option<(f64, f64)>,
}

/// One curve (a data series): a polyline through its points, markers at them, or both. Points that
/// are not finite (or not positive on a log10 axis) are left out; y values outside the y
/// range are drawn on its edge (so that they stay visible), x values are not moved.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Curve {
    /// For [`Legend::Inside`]; an empty label takes its place in the legend but shows nothing.
    pub label: String,
    pub points: Vec<(f64, f64)>,
    /// `None`: the palette colour of the series' position in its panel.
    pub color: Option<Color>,
    /// Width of the polyline; `None`: no line.
    pub line: Option<f64>,
    /// Radius of round markers at the points; `None`: no markers.
    pub markers: Option<f64>,
}

impl Curve {
    /// A polyline of this width.
    pub fn line(label: &str, points: Vec<(f64, f64)>, width: f64) -> Curve {
        Curve {
            label: label.into(),
            points,
            line: Some(width),
            ..Curve::default()
        }
    }

    /// Dots of this radius.
    pub fn dots(label: &str, points: Vec<(f64, f64)>, radius: f64) -> Curve {
        Curve {
            label: label.into(),
            points,
            markers: Some(radius),
            ..Curve::default()
        }
    }

    /// Also dots of this radius.
    pub fn with_markers(self, radius: f64) -> Curve {
        Curve {
            markers: Some(radius),
            ..self
        }
    }

    pub fn with_color(self, c: Color) -> Curve {
        Curve {
            color: Some(c),
            ..self
        }
    }
}

/// Where a straight reference line runs.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum RuleAt {
    /// Vertical, at this x (data units); left out if outside the x range.
    Vertical(f64),
    /// Through this point (data units) with this slope in axis units (on log10 axes: the
    /// exponent of a power law), across the whole plot area and clipped to it.
    Slope { through: (f64, f64), slope: f64 },
}

/// A reference line, drawn under the series.
#[derive(Clone, Debug, PartialEq)]
pub struct Rule {
    pub at: RuleAt,
    pub stroke: Stroke,
    /// Written next to the top of a vertical rule.
    pub label: String,
}

/// Grey, dashed.
const RULE_GREY: Color = Color::hex(0x888888);

impl Rule {
    /// A grey dashed vertical line with a label at its top.
    pub fn vertical(x: f64, label: &str) -> Rule {
        Rule {
            at: RuleAt::Vertical(x),
            stroke: Stroke {
                color: RULE_GREY,
                width: 1.0,
                dash: Some((4.0, 3.0)),
            },
            label: label.into(),
        }
    }

    /// A dashed line of this slope through `through`, in colour `c`.
    pub fn slope(through: (f64, f64), slope: f64, c: Color) -> Rule {
        Rule {
            at: RuleAt::Slope { through, slope },
            stroke: Stroke {
                color: c,
                width: 1.0,
                dash: Some((5.0, 4.0)),
            },
            label: String::new(),
        }
    }
}

/// One legend entry outside the plot area: a line sample and a label.
#[derive(Clone, Debug, PartialEq)]
pub struct Key {
    pub label: String,
    pub stroke: Stroke,
}

/// The legend of a panel.
#[derive(Clone, Debug, Default, PartialEq)]
pub enum Legend {
    /// The series' labels in their colours, one a row, at the top left inside the plot area.
    #[default]
    Inside,
    /// These entries, one a row, right of the plot area (in the figure's right margin).
    Right(Vec<Key>),
}

/// One panel: a plot area with its axes, title, reference lines, series and legend.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Panel {
    /// The plot area (inside the axes), in figure units; set by [`Figure::grid`].
    pub area: Rect,
    pub title: String,
    pub x: Axis,
    pub y: Axis,
    pub series: Vec<Curve>,
    pub rules: Vec<Rule>,
    pub legend: Legend,
}

/// Where text is anchored horizontally.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum Anchor {
    Start,
    #[default]
    Middle,
    End,
}

/// Free text on the figure (captions, notes): baseline at `y`.
#[derive(Clone, Debug, PartialEq)]
pub struct Text {
    pub x: f64,
    pub y: f64,
    pub size: f64,
    pub anchor: Anchor,
    pub color: Color,
    pub text: String,
}

/// Font sizes and the distances of the texts around a plot area (figure units). The
/// default is the look of the multi-panel figures of `kamnf simulate` and `kamnf stability`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Theme {
    pub title_size: f64,
    /// Baseline of the panel title above the plot area.
    pub title_gap: f64,
    pub label_size: f64,
    /// Baseline of the x label below the plot area.
    pub xlabel_gap: f64,
    /// The (rotated) y label's baseline left of the plot area.
    pub ylabel_gap: f64,
    pub tick_size: f64,
    /// Tick marks point outwards by this much.
    pub tick_length: f64,
    /// Baseline of the x tick labels below the plot area.
    pub tick_gap: f64,
    pub legend_size: f64,
}

impl Default for Theme {
    fn default() -> Theme {
        Theme {
            title_size: 13.0,
            title_gap: 12.0,
            label_size: 12.0,
            xlabel_gap: 37.0,
            ylabel_gap: 56.0,
            tick_size: 10.0,
            tick_length: 4.0,
            tick_gap: 15.0,
            legend_size: 10.0,
        }
    }
}

/// A whole figure: a white page of `width` x `height` with panels and free text.
#[derive(Clone, Debug, PartialEq)]
pub struct Figure {
    pub width: f64,
    pub height: f64,
    pub theme: Theme,
    pub panels: Vec<Panel>,
    pub texts: Vec<Text>,
}

/// Panel cells of [`Figure::grid`]: size, and the plot area's margins inside a cell.
const CELL_WIDTH: f64 = 460.0;
const CELL_HEIGHT: f64 = 300.0;
const CELL_MARGINS: (f64, f64, f64, f64) = (70.0, 15.0, 30.0, 45.0); // left, right, top, bottom
/// The band above the cells that holds the caption.
const CAPTION_BAND: f64 = 30.0;

impl Figure {
    /// An empty page.
    pub fn new(width: f64, height: f64) -> Figure {
        Figure {
            width,
            height,
            theme: Theme::default(),
            panels: Vec::new(),
            texts: Vec::new(),
        }
    }

    /// Panels in a grid of `cols` columns of 460 x 300 cells, in reading order, under a
    /// caption (size 14, centred).
    pub fn grid(caption: &str, panels: Vec<Panel>, cols: usize) -> Figure {
        let cols = cols.max(1);
        let rows = panels.len().div_ceil(cols);
        let mut f = Figure::new(
            CELL_WIDTH * cols as f64,
            CELL_HEIGHT * rows as f64 + CAPTION_BAND,
        );
        let (ml, mr, mt, mb) = CELL_MARGINS;
        f.panels = panels
            .into_iter()
            .enumerate()
            .map(|(i, p)| {
                let (ox, oy) = (
                    CELL_WIDTH * (i % cols) as f64,
                    CAPTION_BAND + CELL_HEIGHT * (i / cols) as f64,
                );
                Panel {
                    area: Rect::new(
                        ox + ml,
                        oy + mt,
                        CELL_WIDTH - ml - mr,
                        CELL_HEIGHT - mt - mb,
                    ),
                    ..p
                }
            })
            .collect();
        f.texts.push(Text {
            x: f.width / 2.0,
            y: 20.0,
            size: 14.0,
            anchor: Anchor::Middle,
            color: Color::BLACK,
            text: caption.into(),
        });
        f
    }

    /// Adds free text.
    pub fn text(mut self, x: f64, y: f64, size: f64, anchor: Anchor, text: &str) -> Figure {
        self.texts.push(Text {
            x,
            y,
            size,
            anchor,
            color: Color::BLACK,
            text: text.into(),
        });
        self
    }

    /// The SVG document.
    pub fn svg(&self) -> String {
        crate::svg::write(&crate::layout::layout(self))
    }

    /// The PNG file at twice the figure's size ([`crate::PNG_SCALE`] pixels per unit); empty
    /// if rendering failed (it does not for the writer's own SVG: [`Figure::try_png`] and
    /// [`Figure::save`] say why).
    pub fn png(&self) -> Vec<u8> {
        self.png_at(crate::PNG_SCALE)
    }

    /// The PNG file at `scale` pixels per figure unit (1 to 8); empty if rendering failed.
    pub fn png_at(&self, scale: u32) -> Vec<u8> {
        self.try_png_at(scale).unwrap_or_default()
    }

    /// [`Figure::png`], or why it could not be rendered.
    pub fn try_png(&self) -> Result<Vec<u8>, crate::Error> {
        self.try_png_at(crate::PNG_SCALE)
    }

    /// The SVG rendered by resvg at `scale` pixels per unit (1 to 8), with the embedded font.
    pub fn try_png_at(&self, scale: u32) -> Result<Vec<u8>, crate::Error> {
        let drawable = |v: f64| v.is_finite() && v > 0.0;
        if !(drawable(self.width) && drawable(self.height)) {
            // no page (an SVG of size 0 has nothing to render): one white pixel
            return Ok(crate::png::encode(1, 1, &[255, 255, 255])?);
        }
        Ok(crate::png::render(&self.svg(), scale.clamp(1, 8) as f32)?)
    }

    /// Writes the figure to `path` as SVG or PNG, by the extension (`.svg`, `.png`).
    pub fn save(&self, path: &std::path::Path) -> Result<(), crate::Error> {
        let bytes = match crate::ImageFormat::of(path)? {
            crate::ImageFormat::Svg => self.svg().into_bytes(),
            crate::ImageFormat::Png => self.try_png()?,
        };
        std::fs::write(path, bytes).map_err(|source| crate::Error::Write {
            path: path.to_path_buf(),
            source,
        })
    }
}
