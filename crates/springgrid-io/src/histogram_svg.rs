//! A small SVG bar chart of a histogram (the schedule's member lengths).

use std::fmt::Write;

use crate::svg::{Escaped, Px, open_svg};

const WIDTH: f64 = 640.0;
const HEIGHT: f64 = 360.0;
const FONT: f64 = 13.0;

/// A bar chart of `counts` in equal bins spanning `[lo, hi]`, 640 x 360 px: one bar per bin,
/// the count above each non-empty bar, the range's ends and middle on the axis (three
/// decimals, followed by `unit`) and `title` above. Deterministic; text XML-escaped. No bins
/// give an empty chart with a note.
///
/// ```
/// let svg = springgrid_io::histogram_svg(&[2, 5, 1], 1.0, 1.6, "member lengths", "m");
/// assert_eq!(svg.matches("<rect class=\"bar\"").count(), 3);
/// assert!(svg.contains(">1.600 m<"));
/// ```
pub fn histogram_svg(counts: &[usize], lo: f64, hi: f64, title: &str, unit: &str) -> String {
    let (left, right, top, bottom) = (48.0, 16.0, 40.0, 44.0);
    let plot_w = WIDTH - left - right;
    let plot_h = HEIGHT - top - bottom;
    let base = top + plot_h;
    let peak = counts.iter().copied().max().unwrap_or(0).max(1) as f64;
    let mut svg = String::with_capacity(512 + 160 * counts.len());
    open_svg(&mut svg, WIDTH, HEIGHT, FONT, title);
    let _ = writeln!(
        svg,
        r##"<rect width="100%" height="100%" fill="#ffffff"/><text x="{x}" y="{y}" font-size="{f}">{t}</text>"##,
        x = Px(left),
        y = Px(top * 0.6),
        f = Px(FONT * 1.2),
        t = Escaped(title)
    );
    if counts.is_empty() {
        let _ = writeln!(
            svg,
            r#"<text x="{x}" y="{y}">no members</text>"#,
            x = Px(left),
            y = Px(top + plot_h / 2.0)
        );
    }
    let bar_w = plot_w / counts.len().max(1) as f64;
    for (k, &c) in counts.iter().enumerate() {
        let h = plot_h * c as f64 / peak;
        let x = left + k as f64 * bar_w;
        let _ = writeln!(
            svg,
            r##"<rect class="bar" x="{x}" y="{y}" width="{w}" height="{h}" fill="#3b6ea8" stroke="#ffffff" stroke-width="0.5"/>"##,
            x = Px(x),
            y = Px(base - h),
            w = Px(bar_w),
            h = Px(h)
        );
        if c > 0 {
            let _ = writeln!(
                svg,
                r#"<text x="{x}" y="{y}" text-anchor="middle" font-size="{f}">{c}</text>"#,
                x = Px(x + bar_w / 2.0),
                y = Px(base - h - 3.0),
                f = Px(FONT * 0.8)
            );
        }
    }
    let _ = writeln!(
        svg,
        r##"<line x1="{l}" y1="{b}" x2="{r}" y2="{b}" stroke="#000000"/><line x1="{l}" y1="{t}" x2="{l}" y2="{b}" stroke="#000000"/>"##,
        l = Px(left),
        r = Px(left + plot_w),
        t = Px(top),
        b = Px(base)
    );
    let _ = writeln!(
        svg,
        r#"<text x="{x}" y="{y}" text-anchor="end">{peak}</text>"#,
        x = Px(left - 4.0),
        y = Px(top + FONT * 0.4),
        peak = peak as usize
    );
    if !counts.is_empty() {
        for (frac, anchor) in [(0.0, "start"), (0.5, "middle"), (1.0, "end")] {
            let value = lo + frac * (hi - lo);
            let _ = writeln!(
                svg,
                r#"<text x="{x}" y="{y}" text-anchor="{anchor}">{value:.3} {u}</text>"#,
                x = Px(left + frac * plot_w),
                y = Px(base + FONT * 1.4),
                u = Escaped(unit)
            );
        }
    }
    svg.push_str("</svg>\n");
    svg
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_tallest_bar_fills_the_plot() {
        let svg = histogram_svg(&[1, 4, 0, 2], 0.0, 1.0, "t <&>", "m");
        // Plot height 360 - 40 - 44 = 276 for the count 4, half of it for 2.
        assert!(svg.contains(r#"height="276""#), "{svg}");
        assert!(svg.contains(r#"height="138""#), "{svg}");
        assert!(svg.contains("t &lt;&amp;&gt;"));
        // Three labels above the non-empty bars.
        assert_eq!(svg.matches(r#"text-anchor="middle" font-size"#).count(), 3);
    }

    #[test]
    fn no_bins_say_so() {
        let svg = histogram_svg(&[], 0.0, 0.0, "empty", "m");
        assert!(svg.contains("no members"));
        assert!(svg.ends_with("</svg>\n"));
    }
}
