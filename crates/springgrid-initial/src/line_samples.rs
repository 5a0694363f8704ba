//! How many samples a line of the initial grid gets: Eq. (14)'s spacing `ε`, capped so that a
//! tiny `ρ` costs no more than a resolution that no longer changes the grid.

use springgrid_geometry::{DVec2, DVec3};

/// Samples per cell (per `1 / (m + 1)` of a line) above which the cap may apply: 64, over six
/// times the paper's densest spacing at `ρ = 0.1` on the shortest line (10 per cell).
pub(crate) const SAMPLES_PER_CELL: f64 = 64.0;

/// Samples per mean planar mesh edge the cap keeps: 16.
pub(crate) const SAMPLES_PER_PLANAR_EDGE: f64 = 16.0;

/// The most samples one line ever gets (4,194,304, about 100 MB of points while the line is
/// divided), whatever `m` and `ρ`.
pub(crate) const MAX_LINE_SAMPLES: usize = 1 << 22;

/// The number of segments a line of parameter-plane length `length` is sampled into:
/// Eq. (14)'s `⌈length / ε⌉`, at least `m + 1`, and at most the larger of
/// [`SAMPLES_PER_CELL`]` (m + 1)` and [`SAMPLES_PER_PLANAR_EDGE`] per mean planar edge
/// (`planar_edge`, called only when the cap may apply), never above [`MAX_LINE_SAMPLES`].
///
/// Why the cap does not change the grid measurably: each line's 3D image is piecewise
/// linear, bending only where it crosses a planar mesh edge (and where a blended line's
/// bounding sides bend); sampling it only cuts those bends, an error that shrinks with the
/// spacing, so samples far below the mesh's edge length add little. Measured on the patch
/// example meshed 200 x 100 at 2,000 and 8,000 nodes with `ρ = 10⁻³`: the capped nodes lie
/// within `3.1·10⁻⁵` of a grid edge of the uncapped ones (16 times as many samples), against
/// `2.3·10⁻⁴` for the default `ρ = 0.1`'s own spacing (`the_sample_cap_moves_no_node_measurably`
/// checks the same on a smaller patch). At the default `ρ` the cap applies only to lines over
/// 6.4 times the shortest one on a planar mesh coarser than `16 ε`.
pub(crate) fn line_sample_count(
    length: f64,
    eps: f64,
    m: usize,
    planar_edge: &mut dyn FnMut() -> f64,
) -> usize {
    let wanted = (length / eps).ceil();
    let per_cell = SAMPLES_PER_CELL * (m as f64 + 1.0);
    let count = if wanted <= per_cell {
        wanted
    } else {
        let per_edge = (SAMPLES_PER_PLANAR_EDGE * length / planar_edge()).ceil();
        // f64::min and max ignore a NaN operand: a degenerate plane still gets a count.
        wanted.min(per_cell.max(per_edge))
    };
    (count.min(MAX_LINE_SAMPLES as f64) as usize).max(m.saturating_add(1))
}

/// The mean edge length of the planar mesh `(uv, triangles)` (interior edges counted twice).
pub(crate) fn mean_planar_edge(uv: &[DVec2], triangles: &[[u32; 3]]) -> f64 {
    let sum: f64 = triangles
        .iter()
        .map(|t| {
            let [a, b, c] = t.map(|v| uv[v as usize]);
            a.distance(b) + b.distance(c) + c.distance(a)
        })
        .sum();
    sum / (3 * triangles.len().max(1)) as f64
}

/// A sampled line in 3D with its cumulative arc length, reused from line to line: the
/// samples of Eq. (14) before the line is divided into `m + 1`.
#[derive(Debug, Default)]
pub(crate) struct LineBuffer {
    points: Vec<DVec3>,
    cumulative: Vec<f64>,
}

impl LineBuffer {
    /// Empties the buffer and starts a line at `p` that will hold `count + 1` points.
    pub(crate) fn start(&mut self, p: DVec3, count: usize) {
        self.points.clear();
        self.cumulative.clear();
        self.points.reserve(count + 1);
        self.cumulative.reserve(count + 1);
        self.points.push(p);
        self.cumulative.push(0.0);
    }

    /// Appends the next sample.
    pub(crate) fn push(&mut self, p: DVec3) {
        let (last, s) = (
            self.points[self.points.len() - 1],
            self.cumulative[self.points.len() - 1],
        );
        self.points.push(p);
        self.cumulative.push(s + last.distance(p));
    }

    /// Calls `out(i, point)` for the `count + 1` points dividing the line into `count` equal
    /// arc lengths, ends included: [`springgrid_geometry::Polyline::divide`] of the samples,
    /// bit for bit, by one pass along them.
    pub(crate) fn divide(&self, count: usize, mut out: impl FnMut(usize, DVec3)) {
        let cum = &self.cumulative;
        let length = cum[cum.len() - 1];
        let last = cum.len() - 2;
        let mut seg = 0;
        for i in 0..=count {
            let s = (i as f64 / count as f64 * length).clamp(0.0, length);
            // Polyline::locate_length's segment: the last one starting at or before s (of
            // equal cumulative lengths, a zero-length segment's, either gives the same point).
            while seg < last && cum[seg + 1] <= s {
                seg += 1;
            }
            let len = cum[seg + 1] - cum[seg];
            let t = if len > 0.0 { (s - cum[seg]) / len } else { 0.0 };
            out(
                i,
                self.points[seg].lerp(self.points[seg + 1], t.clamp(0.0, 1.0)),
            );
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use springgrid_geometry::Polyline;

    #[test]
    fn the_buffer_divides_like_a_polyline() {
        let pts: Vec<DVec3> = (0..300)
            .map(|k| {
                let a = k as f64 * 0.021;
                // A repeated point now and then: zero-length segments.
                let a = if k % 37 == 5 { a - 0.021 } else { a };
                DVec3::new(a.cos() * (1.0 + a), a.sin(), 0.3 * a * a)
            })
            .collect();
        let mut buf = LineBuffer::default();
        buf.start(DVec3::X * 9.0, 1);
        buf.start(pts[0], pts.len());
        for &p in &pts[1..] {
            buf.push(p);
        }
        for count in [1, 2, 7, 73, 299, 1000] {
            let want = Polyline::new(pts.clone()).divide(count);
            let mut got = vec![DVec3::NAN; count + 1];
            buf.divide(count, |i, p| got[i] = p);
            // The same points up to rounding (Polyline's lookup clamps its parameter).
            for (g, w) in got.iter().zip(&want) {
                assert!(
                    (*g - *w).length() < 1e-12 * (1.0 + w.length()),
                    "{count}: {g} vs {w}"
                );
            }
        }
    }

    #[test]
    fn the_count_is_eq_14_below_the_cap_and_bounded_above_it() {
        let mut never = || -> f64 { panic!("the cap is not needed here") };
        // Eq. (14): 10 per cell at rho = 0.1 on a line as long as the shortest.
        assert_eq!(line_sample_count(1.0, 0.1 / 21.0, 20, &mut never), 210);
        assert_eq!(line_sample_count(1.0, 0.5, 20, &mut never), 21);
        // A tiny rho: the larger of 64 per cell and 16 per planar edge.
        assert_eq!(line_sample_count(1.0, 1e-300, 20, &mut || 0.1), 64 * 21);
        assert_eq!(
            line_sample_count(1.0, 1e-300, 20, &mut || 1.0 / 1024.0),
            16_384
        );
        assert_eq!(
            line_sample_count(1.0, 1e-300, 20, &mut || 1e-300),
            MAX_LINE_SAMPLES
        );
        assert_eq!(
            line_sample_count(1.0, 1e-300, 20, &mut || f64::NAN),
            64 * 21
        );
        assert_eq!(line_sample_count(f64::NAN, 0.1, 20, &mut || 0.1), 64 * 21);
    }
}
