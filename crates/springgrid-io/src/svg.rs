//! An SVG picture of a grid, its cells coloured by regularity `q` or fluency `δ` (paper
//! section 8), with a colour legend and a caption of the headline numbers.

use std::fmt::{self, Write};

use springgrid_geometry::{DVec3, Grid};
use springgrid_quality::QualityReport;

use crate::colormap::{
    DELTA_BAD_DEGREES, LENGTH_BAD, PLANARITY_BAD, Q_BAD, Rgb, fluency_position, length_position,
    planarity_position, regularity_position, viridis,
};

/// What the cell colours show.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum ColourBy {
    /// Each cell's shape quality `q`, Eqs. (20-22): `q ≤ 0.5` dark purple, `q = 1` yellow.
    Regularity,
    /// Each cell's mean fluency `δ` over its vertices that have one, Eq. (27): `δ ≥ 10°` dark
    /// purple, `δ = 0°` yellow. Cells with no regular interior vertex are grey.
    Fluency,
    /// Each quad's planarity ([`springgrid_planar::quad_planarity`]: diagonal distance over
    /// mean diagonal): `≥ 1 %` dark purple, `0` (planar) yellow. Triangles are grey.
    Planarity,
    /// Each cell's mean member length against the grid's mean edge length: the mean
    /// yellow, `50 %` or more shorter or longer dark purple (uniform lengths, issue 15).
    Length,
}

/// How the 3D grid is projected onto the picture.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum View {
    /// Plan view: `x` to the right, `y` up, looking down the `z` axis.
    Top,
    /// A fixed axonometric view from the front right, above: azimuth 35° from the `-y`
    /// axis towards `+x`, elevation 30°, `z` up. Parallel projection, painter's order.
    Axonometric,
}

/// Options for [`grid_svg`].
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct SvgOptions {
    /// Picture width in pixels; the height follows from the grid's shape (at most 1.5 times
    /// the width for the drawing itself).
    ///
    /// Default value: [`SvgOptions::DEFAULT_WIDTH_PX`] (1200). Clamped to `200..=20000`.
    pub width_px: u32,
    /// What the cell colours show.
    ///
    /// Default value: [`ColourBy::Regularity`].
    pub colour_by: ColourBy,
    /// The projection.
    ///
    /// Default value: [`View::Axonometric`].
    pub view: View,
    /// A title printed above the drawing (and as the SVG `<title>`).
    ///
    /// Default value: `None`.
    pub title: Option<String>,
}

impl SvgOptions {
    /// Default picture width, pixels.
    pub const DEFAULT_WIDTH_PX: u32 = 1200;

    /// The default options.
    pub const DEFAULT: Self = Self {
        width_px: Self::DEFAULT_WIDTH_PX,
        colour_by: ColourBy::Regularity,
        view: View::Axonometric,
        title: None,
    };

    /// These options with picture width `width_px`.
    #[must_use]
    pub fn with_width_px(mut self, width_px: u32) -> Self {
        self.width_px = width_px;
        self
    }

    /// These options colouring by `colour_by`.
    #[must_use]
    pub fn with_colour_by(mut self, colour_by: ColourBy) -> Self {
        self.colour_by = colour_by;
        self
    }

    /// These options with projection `view`.
    #[must_use]
    pub fn with_view(mut self, view: View) -> Self {
        self.view = view;
        self
    }

    /// These options with a title.
    #[must_use]
    pub fn with_title(mut self, title: impl Into<String>) -> Self {
        self.title = Some(title.into());
        self
    }
}

impl Default for SvgOptions {
    fn default() -> Self {
        Self::DEFAULT
    }
}

const MIN_WIDTH_PX: u32 = 200;
const MAX_WIDTH_PX: u32 = 20_000;
/// Tallest drawing, as a multiple of the width.
const MAX_ASPECT: f64 = 1.5;
const EDGE_COLOUR: &str = "#222222";
const NO_VALUE: Rgb = Rgb::new(0xbb, 0xbb, 0xbb);
const GRADIENT_ID: &str = "springgrid-legend";

/// A parallel projection: screen right, screen down, and depth towards the viewer.
#[derive(Debug, Clone, Copy)]
struct Camera {
    right: DVec3,
    up: DVec3,
    towards_eye: DVec3,
}

impl Camera {
    fn new(view: View) -> Self {
        match view {
            View::Top => Self {
                right: DVec3::X,
                up: DVec3::Y,
                towards_eye: DVec3::Z,
            },
            View::Axonometric => {
                let (azimuth, elevation) = (35f64.to_radians(), 30f64.to_radians());
                let e = DVec3::new(
                    elevation.cos() * azimuth.sin(),
                    -elevation.cos() * azimuth.cos(),
                    elevation.sin(),
                );
                let right = DVec3::Z.cross(e).normalize();
                Self {
                    right,
                    up: e.cross(right),
                    towards_eye: e,
                }
            }
        }
    }

    /// `(x right, y down, depth)`, model units.
    fn project(&self, p: DVec3) -> DVec3 {
        DVec3::new(p.dot(self.right), -p.dot(self.up), p.dot(self.towards_eye))
    }
}

/// Draws `grid` as an SVG document, cells coloured by `report` (which should be
/// [`springgrid_quality::evaluate`] of this grid).
///
/// The picture is `options.width_px` wide: a title (if any), the projected grid fitted inside
/// margins, a horizontal colour legend with tick labels, and a caption with the cell count,
/// mean `q` (Eq. 23), its `s` (Eq. 24), mean `δ` and the number of singular vertices. Cells are
/// filled polygons with thin dark edges, drawn far to near (painter's order by the mean depth of
/// their corners, ties by cell index). Coordinates are rounded to 0.1 px, so 20k cells make
/// roughly 1.5 MB.
///
/// Never panics: cells naming missing or non-finite nodes are left out, cells without a value
/// in `report` are grey, an empty grid gives a picture with a note, legend and caption. The
/// output is deterministic (same input, same bytes). Text is XML-escaped.
///
/// # Runtime
/// `O(C log C)` for `C` cells (the depth sort).
///
/// ```
/// use springgrid_geometry::{DVec3, NodeMatrix};
/// use springgrid_io::{SvgOptions, grid_svg};
/// use springgrid_quality::evaluate;
/// let positions = (0..9).map(|i| DVec3::new((i % 3) as f64, (i / 3) as f64, 0.0)).collect();
/// let grid = NodeMatrix { rows: 3, cols: 3, periodic: false, positions }.quad_grid();
/// let svg = grid_svg(&grid, &evaluate(&grid), &SvgOptions::DEFAULT);
/// assert_eq!(svg.matches("<polygon").count(), 4);
/// ```
pub fn grid_svg(grid: &Grid, report: &QualityReport, options: &SvgOptions) -> String {
    let width = f64::from(options.width_px.clamp(MIN_WIDTH_PX, MAX_WIDTH_PX));
    let font = (width / 70.0).clamp(10.0, 18.0);
    let margin = (width * 0.04).max(12.0);
    let camera = Camera::new(options.view);
    let projected: Vec<Option<DVec3>> = grid
        .nodes
        .iter()
        .map(|&p| p.is_finite().then(|| camera.project(p)))
        .collect();
    let corner = |v: u32| projected.get(v as usize).copied().flatten();

    // The drawable cells and their depths; bounds over their corners.
    let mut drawn: Vec<(f64, usize)> = Vec::with_capacity(grid.cells.len());
    let mut lo = DVec3::splat(f64::INFINITY);
    let mut hi = DVec3::splat(f64::NEG_INFINITY);
    let (mut edge_sum, mut edge_count) = (0.0, 0usize);
    for (c, cell) in grid.cells.iter().enumerate() {
        let v = cell.nodes();
        if v.iter().any(|&v| corner(v).is_none()) {
            continue;
        }
        let mut depth = 0.0;
        for k in 0..v.len() {
            let (p, q) = (
                corner(v[k]).unwrap_or_default(),
                corner(v[(k + 1) % v.len()]).unwrap_or_default(),
            );
            depth += p.z;
            lo = lo.min(p);
            hi = hi.max(p);
            edge_sum += p.truncate().distance(q.truncate());
            edge_count += 1;
        }
        drawn.push((depth / v.len() as f64, c));
    }
    drawn.sort_by(|a, b| a.0.total_cmp(&b.0).then(a.1.cmp(&b.1)));

    let available = width - 2.0 * margin;
    let extent = if drawn.is_empty() {
        DVec3::ZERO
    } else {
        hi - lo
    };
    let scale = {
        let s = (available / extent.x).min(available * MAX_ASPECT / extent.y);
        if s.is_finite() { s } else { 1.0 }
    };
    let title_height = if options.title.is_some() {
        font * 2.2
    } else {
        0.0
    };
    let top = margin + title_height;
    let draw_height = if drawn.is_empty() {
        font * 3.0
    } else {
        extent.y * scale
    };
    let x0 = margin + 0.5 * (available - extent.x * scale);
    let to_px = |p: DVec3| (x0 + (p.x - lo.x) * scale, top + (p.y - lo.y) * scale);

    // Colours, so the legend knows whether a grey swatch is needed.
    let colours: Vec<Option<Rgb>> = drawn
        .iter()
        .map(|&(_, c)| cell_colour(grid, report, options.colour_by, c))
        .collect();
    let any_grey = colours.iter().any(Option::is_none);

    let legend_top = top + draw_height + margin * 0.75;
    let bar_top = legend_top + font * 1.4;
    let bar_bottom = bar_top + font;
    let caption_base = bar_bottom + font * 3.1;
    let height = (caption_base + margin * 0.75).ceil();

    let mut svg = String::with_capacity(512 + 72 * drawn.len());
    let title = options.title.as_deref().unwrap_or("springgrid grid");
    open_svg(&mut svg, width, height, font, title);
    let _ = writeln!(
        svg,
        r##"<rect width="100%" height="100%" fill="#ffffff"/>"##
    );
    if let Some(t) = &options.title {
        let _ = writeln!(
            svg,
            r#"<text x="{}" y="{}" font-size="{}" font-weight="bold">{}</text>"#,
            Px(margin),
            Px(margin + font * 1.3),
            Px(font * 1.3),
            Escaped(t)
        );
    }

    // The cells.
    let stroke = if edge_count == 0 {
        0.5
    } else {
        (edge_sum / edge_count as f64 * scale * 0.05).clamp(0.2, 1.5)
    };
    let _ = writeln!(
        svg,
        r#"<g stroke="{EDGE_COLOUR}" stroke-width="{stroke:.2}" stroke-linejoin="round">"#
    );
    for (&(_, c), colour) in drawn.iter().zip(&colours) {
        svg.push_str("<polygon points=\"");
        for (k, &v) in grid.cells[c].nodes().iter().enumerate() {
            let (x, y) = to_px(corner(v).unwrap_or_default());
            let _ = write!(svg, "{}{},{}", if k == 0 { "" } else { " " }, Px(x), Px(y));
        }
        let _ = writeln!(svg, "\" fill=\"{}\"/>", colour.unwrap_or(NO_VALUE));
    }
    svg.push_str("</g>\n");
    if drawn.is_empty() {
        let _ = writeln!(
            svg,
            r##"<text x="{}" y="{}" text-anchor="middle" fill="#666666">(no cells to draw)</text>"##,
            Px(width / 2.0),
            Px(top + draw_height / 2.0 + font * 0.35)
        );
    }

    write_legend(
        &mut svg,
        options.colour_by,
        any_grey,
        margin,
        available,
        font,
        legend_top,
        bar_top,
    );

    let _ = writeln!(
        svg,
        r#"<text x="{}" y="{}">{}</text>"#,
        Px(margin),
        Px(caption_base),
        Escaped(&caption(report))
    );
    svg.push_str("</svg>\n");
    svg
}

/// The fill of cell `c`, or `None` when the report has no value for it.
fn cell_colour(grid: &Grid, report: &QualityReport, by: ColourBy, c: usize) -> Option<Rgb> {
    match by {
        ColourBy::Regularity => report
            .cell_q
            .get(c)
            .copied()
            .filter(|q| q.is_finite())
            .map(|q| viridis(regularity_position(q))),
        ColourBy::Fluency => {
            let (mut sum, mut n) = (0.0, 0usize);
            for &v in grid.cells.get(c)?.nodes() {
                let delta = report
                    .vertex_fluency
                    .get(v as usize)
                    .copied()
                    .flatten()
                    .map(|f| f.delta);
                if let Some(d) = delta.filter(|d| d.is_finite()) {
                    sum += d;
                    n += 1;
                }
            }
            (n > 0).then(|| viridis(fluency_position(sum / n as f64)))
        }
        ColourBy::Planarity => match *grid.cells.get(c)? {
            springgrid_geometry::Cell::Quad(q) => {
                let p = springgrid_planar::quad_planarity(q.map(|i| grid.nodes[i as usize]));
                Some(viridis(planarity_position(p)))
            }
            springgrid_geometry::Cell::Tri(_) => None,
        },
        ColourBy::Length => {
            let mean = report.edge_length_mean.filter(|m| *m > 0.0)?;
            let v = grid.cells.get(c)?.nodes();
            let sum: f64 = (0..v.len())
                .map(|k| {
                    grid.nodes[v[k] as usize].distance(grid.nodes[v[(k + 1) % v.len()] as usize])
                })
                .sum();
            let ratio = sum / v.len() as f64 / mean;
            ratio.is_finite().then(|| viridis(length_position(ratio)))
        }
    }
}

fn write_legend(
    svg: &mut String,
    by: ColourBy,
    any_grey: bool,
    x: f64,
    available: f64,
    font: f64,
    legend_top: f64,
    bar_top: f64,
) {
    let bar_width = (available * 0.45).max(240.0).min(available);
    let label = match by {
        ColourBy::Regularity => "cell regularity q (Eqs. 20-22): 1 is an ideal cell",
        ColourBy::Fluency => "cell fluency: mean δ of its vertices (Eq. 27), degrees; 0 is ideal",
        ColourBy::Planarity => {
            "quad planarity: diagonal distance over mean diagonal, %; 0 is planar"
        }
        ColourBy::Length => "cell's mean member length off the grid's mean edge, %; 0 is the mean",
    };
    let _ = writeln!(svg, r#"<g id="legend">"#);
    let _ = writeln!(
        svg,
        r#"<text x="{}" y="{}">{}</text>"#,
        Px(x),
        Px(legend_top + font),
        Escaped(label)
    );
    let _ = write!(
        svg,
        r#"<defs><linearGradient id="{GRADIENT_ID}" x1="0" y1="0" x2="1" y2="0">"#
    );
    for k in 0..=10 {
        let t = f64::from(k) / 10.0;
        let _ = write!(
            svg,
            r#"<stop offset="{t:.1}" stop-color="{}"/>"#,
            viridis(t)
        );
    }
    let _ = writeln!(svg, "</linearGradient></defs>");
    let _ = writeln!(
        svg,
        r#"<rect x="{}" y="{}" width="{}" height="{}" fill="url(#{GRADIENT_ID})" stroke="{EDGE_COLOUR}" stroke-width="0.5"/>"#,
        Px(x),
        Px(bar_top),
        Px(bar_width),
        Px(font)
    );
    // Ticks: position on the bar (0 bad, 1 good) and label.
    let ticks: Vec<(f64, String)> = match by {
        ColourBy::Regularity => (0..=5)
            .map(|k| {
                let q = Q_BAD + 0.1 * f64::from(k);
                let label = if k == 0 {
                    format!("≤{q:.1}")
                } else {
                    format!("{q:.1}")
                };
                (regularity_position(q), label)
            })
            .collect(),
        ColourBy::Fluency => (0..=5)
            .map(|k| {
                let d = DELTA_BAD_DEGREES - 2.0 * f64::from(k);
                let label = if k == 0 {
                    format!("≥{d:.0}°")
                } else {
                    format!("{d:.0}°")
                };
                (fluency_position(d), label)
            })
            .collect(),
        ColourBy::Planarity => (0..=5)
            .map(|k| {
                let p = PLANARITY_BAD * (1.0 - 0.2 * f64::from(k));
                let label = if k == 0 {
                    format!("≥{:.1}", 100.0 * p)
                } else {
                    format!("{:.1}", 100.0 * p)
                };
                (planarity_position(p), label)
            })
            .collect(),
        ColourBy::Length => (0..=5)
            .map(|k| {
                let d = LENGTH_BAD * (1.0 - 0.2 * f64::from(k));
                let label = if k == 0 {
                    format!("≥{:.0}", 100.0 * d)
                } else {
                    format!("{:.0}", 100.0 * d)
                };
                (length_position(1.0 + d), label)
            })
            .collect(),
    };
    let bar_bottom = bar_top + font;
    for (t, label) in ticks {
        let tx = x + t * bar_width;
        let _ = writeln!(
            svg,
            r#"<line x1="{tx}" y1="{}" x2="{tx}" y2="{}" stroke="{EDGE_COLOUR}" stroke-width="0.8"/><text x="{tx}" y="{}" text-anchor="middle">{}</text>"#,
            Px(bar_bottom),
            Px(bar_bottom + font * 0.35),
            Px(bar_bottom + font * 1.35),
            Escaped(&label),
            tx = Px(tx)
        );
    }
    if any_grey {
        let sx = x + bar_width + font * 1.5;
        let what = match by {
            ColourBy::Regularity => "no q",
            ColourBy::Fluency => "no δ (no regular interior vertex)",
            ColourBy::Planarity => "triangle (planar)",
            ColourBy::Length => "no length",
        };
        let _ = writeln!(
            svg,
            r#"<rect x="{}" y="{}" width="{f}" height="{f}" fill="{NO_VALUE}" stroke="{EDGE_COLOUR}" stroke-width="0.5"/><text x="{}" y="{}">{}</text>"#,
            Px(sx),
            Px(bar_top),
            Px(sx + font * 1.4),
            Px(bar_top + font * 0.85),
            Escaped(what),
            f = Px(font)
        );
    }
    let _ = writeln!(svg, "</g>");
}

/// The headline numbers: cells, mean q, s, mean δ, singular vertices.
fn caption(r: &QualityReport) -> String {
    let opt = |x: Option<f64>, digits: usize| {
        x.map_or_else(|| "–".to_owned(), |v| format!("{v:.digits$}"))
    };
    format!(
        "{} cells ({} tri, {} quad) · mean q {} · s {} · mean δ {} · {} singular vertices",
        r.cell_count,
        r.triangle_count,
        r.quad_count,
        opt(r.q_mean, 4),
        opt(r.q_std, 4),
        r.delta_mean
            .map_or_else(|| "–".to_owned(), |d| format!("{d:.2}°")),
        r.singular_vertices
    )
}

/// Writes the XML declaration, the opening `<svg>` of a `width` x `height` px picture with
/// `font` px sans-serif text, and its (escaped) `<title>`: the head every picture here shares.
pub(crate) fn open_svg(svg: &mut String, width: f64, height: f64, font: f64, title: &str) {
    let _ = writeln!(svg, r#"<?xml version="1.0" encoding="UTF-8"?>"#);
    let _ = writeln!(
        svg,
        r#"<svg xmlns="http://www.w3.org/2000/svg" width="{w}" height="{h}" viewBox="0 0 {w} {h}" font-family="sans-serif" font-size="{f}">"#,
        w = Px(width),
        h = Px(height),
        f = Px(font)
    );
    let _ = writeln!(svg, "<title>{}</title>", Escaped(title));
}

/// A pixel coordinate rounded to 0.1 px, printed without a trailing `.0`.
#[derive(Debug, Clone, Copy)]
pub(crate) struct Px(pub(crate) f64);

impl fmt::Display for Px {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let tenths = (self.0 * 10.0).round();
        // Non-finite input (only from absurd coordinates) prints as 0 rather than NaN.
        let tenths = if tenths.is_finite() { tenths as i64 } else { 0 };
        let sign = if tenths < 0 { "-" } else { "" };
        let a = tenths.unsigned_abs();
        match a % 10 {
            0 => write!(f, "{sign}{}", a / 10),
            d => write!(f, "{sign}{}.{d}", a / 10),
        }
    }
}

/// Text escaped for XML content and attributes; control characters XML forbids become spaces.
#[derive(Debug, Clone, Copy)]
pub(crate) struct Escaped<'a>(pub(crate) &'a str);

impl fmt::Display for Escaped<'_> {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        for c in self.0.chars() {
            match c {
                '&' => f.write_str("&amp;")?,
                '<' => f.write_str("&lt;")?,
                '>' => f.write_str("&gt;")?,
                '"' => f.write_str("&quot;")?,
                '\'' => f.write_str("&apos;")?,
                c if c.is_control() && !matches!(c, '\t' | '\n' | '\r') => f.write_char(' ')?,
                c => f.write_char(c)?,
            }
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests;
