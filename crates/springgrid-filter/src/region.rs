//! The kept region `R` of the parameter plane: the union of the outlines' insides (or the
//! whole plane when there is none) minus the union of the holes' insides; and the area of a
//! convex polygon inside it.
//!
//! Because validated loops never cross, any two loops are nested or disjoint. Keeping only
//! the outermost loop of each kind makes the outlines pairwise disjoint and the holes
//! pairwise disjoint, so
//!
//! `area(W ∩ R) = Σ_o area(W ∩ o) - Σ_(o,h) area(W ∩ (o ∩ h))`,
//!
//! where `o ∩ h` is the inner of the two when they are nested and empty otherwise (with no
//! outline, `area(W)` takes the place of the first sum). Every term is one convex-window clip.

use springgrid_geometry::DVec2;

use crate::clip::{Scratch, clipped_signed_area};
use crate::loop_buckets::LoopBuckets;
use crate::trim::{PreparedLoop, TrimKind, TrimLoop, twice_signed_area};

/// The kept region, ready for area and point queries.
#[derive(Debug)]
pub(crate) struct Region {
    loops: Vec<PreparedLoop>,
    /// One bucket grid per loop, to skip the clip where no loop edge is near.
    buckets: Vec<LoopBuckets>,
    period: Option<f64>,
    /// Whether the region starts from the whole plane (no outline).
    whole_plane: bool,
    /// `(loop, sign)`: add `sign * area(W ∩ loop)`.
    terms: Vec<(usize, f64)>,
}

impl Region {
    /// Builds the region from prepared, non-crossing loops.
    ///
    /// # Runtime
    /// `O(L² n)` for `L` loops of `n` points (one point-in-polygon test per pair), plus
    /// `O(n^1.5)` per loop for its bucket grid.
    pub fn new(loops: Vec<PreparedLoop>, period: Option<f64>) -> Self {
        let mut region = Self {
            buckets: loops.iter().map(LoopBuckets::new).collect(),
            loops,
            period,
            whole_plane: true,
            terms: Vec::new(),
        };
        let outermost = |kind: TrimKind| -> Vec<usize> {
            (0..region.loops.len())
                .filter(|&i| region.loops[i].kind == kind)
                .filter(|&i| {
                    !(0..region.loops.len())
                        .any(|j| j != i && region.loops[j].kind == kind && region.nested(i, j))
                })
                .collect()
        };
        let outlines = outermost(TrimKind::Outline);
        let holes = outermost(TrimKind::Hole);
        let mut terms = Vec::new();
        if outlines.is_empty() {
            terms.extend(holes.iter().map(|&h| (h, -1.0)));
        } else {
            for &o in &outlines {
                terms.push((o, 1.0));
                for &h in &holes {
                    if region.nested(h, o) {
                        terms.push((h, -1.0));
                    } else if region.nested(o, h) {
                        terms.push((o, -1.0));
                    }
                }
            }
        }
        region.whole_plane = outlines.is_empty();
        region.terms = terms;
        region
    }

    /// The shifts `k` (in periods) for which `[lo, hi] + k P` can overlap `[a, b]` in `u`.
    fn shifts(&self, lo: f64, hi: f64, a: f64, b: f64) -> std::ops::RangeInclusive<i64> {
        match self.period {
            None => 0..=0,
            // k P + lo <= b and k P + hi >= a.
            Some(p) => (((a - hi) / p).ceil() as i64)..=(((b - lo) / p).floor() as i64),
        }
    }

    /// Whether loop `inner` lies inside loop `outer` (or one of its periodic copies). Valid
    /// for non-crossing loops, where one point decides.
    fn nested(&self, inner: usize, outer: usize) -> bool {
        let (i, o) = (&self.loops[inner], &self.loops[outer]);
        let p = i.points[0];
        let period = self.period.unwrap_or(0.0);
        self.shifts(o.min.x, o.max.x, p.x, p.x)
            .any(|k| o.contains(p - DVec2::new(k as f64 * period, 0.0)))
    }

    /// Whether loop `l` (or a periodic copy) contains `p`.
    fn loop_contains(&self, l: &PreparedLoop, p: DVec2) -> bool {
        let period = self.period.unwrap_or(0.0);
        self.shifts(l.min.x, l.max.x, p.x, p.x)
            .any(|k| l.contains(p - DVec2::new(k as f64 * period, 0.0)))
    }

    /// Whether `p` lies in the kept region.
    pub fn contains(&self, p: DVec2) -> bool {
        let in_outline = self.whole_plane
            || self
                .loops
                .iter()
                .any(|l| l.kind == TrimKind::Outline && self.loop_contains(l, p));
        in_outline
            && !self
                .loops
                .iter()
                .any(|l| l.kind == TrimKind::Hole && self.loop_contains(l, p))
    }

    /// The loop nearest to `p` (by distance to its edges, periodic copies included) and that
    /// distance; `None` when there are no loops.
    pub fn nearest_loop(&self, p: DVec2) -> Option<(usize, f64)> {
        let period = self.period.unwrap_or(0.0);
        let ks: &[f64] = if self.period.is_some() {
            &[-1.0, 0.0, 1.0]
        } else {
            &[0.0]
        };
        let p = match self.period {
            Some(per) => DVec2::new(p.x.rem_euclid(per), p.y),
            None => p,
        };
        self.loops
            .iter()
            .map(|l| {
                let d = ks
                    .iter()
                    .map(|&k| l.distance(p + DVec2::new(k * period, 0.0)))
                    .fold(f64::INFINITY, f64::min);
                (l.index, d)
            })
            .min_by(|a, b| a.1.total_cmp(&b.1))
    }

    /// The point of the trim loops nearest to `p` (periodic copies included, returned in the
    /// copy nearest `p`); `p` itself when there are no loops.
    pub fn closest_point(&self, p: DVec2) -> DVec2 {
        let ks: &[f64] = if self.period.is_some() {
            &[-1.0, 0.0, 1.0]
        } else {
            &[0.0]
        };
        let period = self.period.unwrap_or(0.0);
        let mut best = (f64::INFINITY, p);
        for l in &self.loops {
            for &k in ks {
                let shift = DVec2::new(k * period, 0.0);
                let q = l.closest_point(p - shift) + shift;
                let d = p.distance_squared(q);
                if d < best.0 {
                    best = (d, q);
                }
            }
        }
        best.1
    }

    /// Area of `window ∩ R` for a convex counter-clockwise `window`, clamped to
    /// `[0, area(window)]` against rounding.
    ///
    /// # Runtime
    /// `O(#window × n)` for every loop of `n` points whose edges may pass through the
    /// window's bounding box (and each periodic copy that may); a bounding-box test and a
    /// bucket look-up per loop otherwise.
    pub fn inside_area(&self, window: &[DVec2], scratch: &mut Scratch) -> f64 {
        let full = 0.5 * twice_signed_area(window);
        if full <= 0.0 {
            return 0.0;
        }
        let (lo, hi) = window.iter().fold(
            (DVec2::splat(f64::INFINITY), DVec2::splat(f64::NEG_INFINITY)),
            |(lo, hi), &p| (lo.min(p), hi.max(p)),
        );
        let period = self.period.unwrap_or(0.0);
        let mut area = if self.whole_plane { full } else { 0.0 };
        let mut shifted = Vec::with_capacity(window.len());
        for &(t, sign) in &self.terms {
            let l = &self.loops[t];
            if lo.y > l.max.y || hi.y < l.min.y {
                continue;
            }
            for k in self.shifts(lo.x, hi.x, l.min.x, l.max.x) {
                let offset = DVec2::new(k as f64 * period, 0.0);
                match self.buckets[t].classify(lo + offset, hi + offset) {
                    Some(true) => area += sign * full,
                    Some(false) => {}
                    None => {
                        shifted.clear();
                        shifted.extend(window.iter().map(|&p| p + offset));
                        area += sign * l.sign * clipped_signed_area(&l.points, &shifted, scratch);
                    }
                }
            }
        }
        area.clamp(0.0, full)
    }
}

/// The area of `polygon ∩ R`, where `R` is the region the trim loops keep: the union of the
/// [`TrimKind::Outline`] loops' insides (the whole plane when there is none) minus the union
/// of the [`TrimKind::Hole`] loops' insides.
///
/// `polygon` is convex, `#V >= 3` points in either orientation (a degenerate polygon has area
/// 0). `trims` should have passed [`crate::validate_trims`]: loops that fail its per-loop
/// checks are ignored here, and crossing loops give a meaningless area. `period` is as in
/// [`crate::filter`]: `Some(P)` sums the overlaps of every copy `polygon + (k P, 0)`.
///
/// # Runtime
/// `O(L² n + L n^1.5)` to prepare the loops, then `O(#V × n)` per loop of `n` points whose
/// edges may pass through the polygon's bounding box. [`crate::filter`] prepares the loops
/// once for the whole grid.
///
/// ```
/// use springgrid_filter::{DVec2, TrimLoop, inside_area};
/// let square = [DVec2::ZERO, DVec2::X, DVec2::ONE, DVec2::Y];
/// // A hole covering the left 30% of the square.
/// let hole = TrimLoop::hole(vec![
///     DVec2::new(-5.0, -5.0),
///     DVec2::new(0.3, -5.0),
///     DVec2::new(0.3, 5.0),
///     DVec2::new(-5.0, 5.0),
/// ]);
/// assert!((inside_area(&square, &[hole], None) - 0.7).abs() < 1e-12);
/// ```
pub fn inside_area(polygon: &[DVec2], trims: &[TrimLoop], period: Option<f64>) -> f64 {
    if polygon.len() < 3 || polygon.iter().any(|p| !p.is_finite()) {
        return 0.0;
    }
    let period = period.filter(|p| p.is_finite() && *p > 0.0);
    let loops = trims
        .iter()
        .enumerate()
        .filter_map(|(i, l)| PreparedLoop::new(i, l).ok())
        .filter(|l| l.check_area().is_ok())
        .collect();
    let region = Region::new(loops, period);
    let mut window = polygon.to_vec();
    if twice_signed_area(&window) < 0.0 {
        window.reverse();
    }
    region.inside_area(&window, &mut Scratch::default())
}

#[cfg(test)]
mod tests {
    use super::*;
    use proptest::prelude::*;
    use proptest::test_runner::RngSeed;

    const SEED: u64 = 0x7219_f11e;

    fn rect(x0: f64, y0: f64, x1: f64, y1: f64) -> Vec<DVec2> {
        vec![
            DVec2::new(x0, y0),
            DVec2::new(x1, y0),
            DVec2::new(x1, y1),
            DVec2::new(x0, y1),
        ]
    }

    fn reversed(mut p: Vec<DVec2>) -> Vec<DVec2> {
        p.reverse();
        p
    }

    fn close(a: f64, b: f64) {
        assert!((a - b).abs() < 1e-12, "{a} != {b}");
    }

    #[test]
    fn unit_square_against_a_half_plane_like_loop() {
        let square = rect(0.0, 0.0, 1.0, 1.0);
        // A big loop whose one edge crosses the square diagonally: the line x + y = 1.2.
        let big = vec![
            DVec2::new(-10.0, -10.0),
            DVec2::new(11.2, -10.0),
            DVec2::new(-10.0, 11.2),
        ];
        // Below the line: 1 - the corner triangle of legs 0.8, area 0.32.
        close(
            inside_area(&square, &[TrimLoop::outline(big.clone())], None),
            0.68,
        );
        close(inside_area(&square, &[TrimLoop::hole(big)], None), 0.32);
        let left = rect(-10.0, -10.0, 0.3, 10.0);
        close(
            inside_area(&square, &[TrimLoop::hole(left.clone())], None),
            0.7,
        );
        close(inside_area(&square, &[TrimLoop::outline(left)], None), 0.3);
        // No loops at all: everything is kept.
        close(inside_area(&square, &[], None), 1.0);
    }

    #[test]
    fn triangle_hole_in_a_square() {
        let square = rect(0.0, 0.0, 2.0, 2.0);
        let tri = vec![
            DVec2::new(0.5, 0.5),
            DVec2::new(1.5, 0.5),
            DVec2::new(1.0, 1.5),
        ];
        close(
            inside_area(&square, &[TrimLoop::hole(tri.clone())], None),
            3.5,
        );
        close(inside_area(&square, &[TrimLoop::outline(tri)], None), 0.5);
    }

    #[test]
    fn square_outline_with_a_square_hole() {
        let trims = [
            TrimLoop::outline(rect(0.0, 0.0, 4.0, 4.0)),
            TrimLoop::hole(rect(1.0, 1.0, 2.0, 2.0)),
        ];
        // Window holding the whole hole: 2.5² - 1.
        close(inside_area(&rect(0.5, 0.5, 3.0, 3.0), &trims, None), 5.25);
        // Window overlapping the outline's corner and the hole's corner: 1.5² - 0.5².
        close(inside_area(&rect(-1.0, -1.0, 1.5, 1.5), &trims, None), 2.0);
        // A window wholly in the hole keeps nothing; one wholly outside the outline neither.
        close(inside_area(&rect(1.2, 1.2, 1.8, 1.8), &trims, None), 0.0);
        close(inside_area(&rect(5.0, 5.0, 6.0, 6.0), &trims, None), 0.0);
        // A hole in a hole changes nothing; an outline inside the hole is removed with it
        // (R = union of outlines minus union of holes).
        let mut more = trims.to_vec();
        more.push(TrimLoop::hole(rect(1.4, 1.4, 1.6, 1.6)));
        more.push(TrimLoop::outline(rect(1.1, 1.1, 1.3, 1.3)));
        close(inside_area(&rect(0.5, 0.5, 3.0, 3.0), &more, None), 5.25);
    }

    #[test]
    fn concave_l_shaped_trim() {
        let l = vec![
            DVec2::new(0.0, 0.0),
            DVec2::new(2.0, 0.0),
            DVec2::new(2.0, 1.0),
            DVec2::new(1.0, 1.0),
            DVec2::new(1.0, 2.0),
            DVec2::new(0.0, 2.0),
        ];
        let window = rect(0.5, 0.5, 1.5, 1.5);
        // The window minus the L's notch [1, 1.5]².
        close(
            inside_area(&window, &[TrimLoop::outline(l.clone())], None),
            0.75,
        );
        close(inside_area(&window, &[TrimLoop::hole(l)], None), 0.25);
    }

    #[test]
    fn orientation_does_not_matter() {
        let l = vec![
            DVec2::new(0.0, 0.0),
            DVec2::new(2.0, 0.0),
            DVec2::new(2.0, 1.0),
            DVec2::new(1.0, 1.0),
            DVec2::new(1.0, 2.0),
            DVec2::new(0.0, 2.0),
        ];
        let hole = rect(0.2, 0.2, 0.6, 0.6);
        let window = rect(0.1, 0.1, 1.4, 1.6);
        let ccw = inside_area(
            &window,
            &[TrimLoop::outline(l.clone()), TrimLoop::hole(hole.clone())],
            None,
        );
        let cw = inside_area(
            &reversed(window.clone()),
            &[
                TrimLoop::outline(reversed(l)),
                TrimLoop::hole(reversed(hole)),
            ],
            None,
        );
        close(ccw, cw);
        // The window, 1.3 x 1.5, less the L's notch 0.4 x 0.6, less the hole 0.4 x 0.4.
        close(ccw, 1.3 * 1.5 - 0.4 * 0.6 - 0.16);
    }

    #[test]
    fn periodic_copies_are_summed() {
        // A hole straddling u = 0 on a ring of period 10, given unwrapped from -1 to 1.
        let hole = [TrimLoop::hole(rect(-1.0, 0.0, 1.0, 1.0))];
        close(
            inside_area(&rect(9.0, 0.0, 10.0, 1.0), &hole, Some(10.0)),
            0.0,
        );
        close(
            inside_area(&rect(8.5, 0.0, 9.5, 1.0), &hole, Some(10.0)),
            0.5,
        );
        close(inside_area(&rect(8.5, 0.0, 9.5, 1.0), &hole, None), 1.0);
        // A window straddling the cut, against a hole given on the far side.
        let far = [TrimLoop::hole(rect(9.0, 0.0, 10.5, 1.0))];
        close(
            inside_area(&rect(-0.25, 0.0, 0.25, 1.0), &far, Some(10.0)),
            0.0,
        );
        close(
            inside_area(&rect(0.0, 0.0, 1.0, 1.0), &far, Some(10.0)),
            0.5,
        );
    }

    /// A star-shaped (so simple, possibly concave) loop around `centre`.
    fn star(centre: DVec2, radii: &[f64]) -> Vec<DVec2> {
        let n = radii.len();
        radii
            .iter()
            .enumerate()
            .map(|(k, &r)| {
                let t = std::f64::consts::TAU * k as f64 / n as f64;
                centre + r * DVec2::new(t.cos(), t.sin())
            })
            .collect()
    }

    /// A convex polygon: points on an ellipse at sorted angles.
    fn convex(centre: DVec2, rx: f64, ry: f64, angles: &[f64]) -> Vec<DVec2> {
        let mut a = angles.to_vec();
        a.sort_by(f64::total_cmp);
        a.dedup_by(|x, y| (*x - *y).abs() < 1e-3);
        a.iter()
            .map(|&t| centre + DVec2::new(rx * t.cos(), ry * t.sin()))
            .collect()
    }

    proptest! {
        #![proptest_config(ProptestConfig {
            cases: 256,
            rng_seed: RngSeed::Fixed(SEED),
            ..ProptestConfig::default()
        })]

        #[test]
        fn inside_area_is_bounded_and_complementary(
            cx in -1.0f64..1.0, cy in -1.0f64..1.0,
            rx in 0.2f64..2.0, ry in 0.2f64..2.0,
            angles in proptest::collection::vec(0.0f64..std::f64::consts::TAU, 3..9),
            sx in -1.5f64..1.5, sy in -1.5f64..1.5,
            radii in proptest::collection::vec(0.1f64..2.0, 3..40),
        ) {
            let window = convex(DVec2::new(cx, cy), rx, ry, &angles);
            prop_assume!(window.len() >= 3 && twice_signed_area(&window) > 1e-6);
            let full = 0.5 * twice_signed_area(&window);
            let centre = DVec2::new(sx, sy);
            let lp = star(centre, &radii);
            let hole = inside_area(&window, &[TrimLoop::hole(lp.clone())], None);
            let outline = inside_area(&window, &[TrimLoop::outline(lp.clone())], None);
            let eps = 1e-12 * (1.0 + full);
            prop_assert!(hole >= 0.0 && hole <= full + eps, "{hole} vs {full}");
            prop_assert!(outline >= 0.0 && outline <= full + eps, "{outline} vs {full}");
            prop_assert!((hole + outline - full).abs() <= 1e-9 * (1.0 + full));
            // Independent answer: the star is the disjoint union of its fan triangles
            // (centre, p_k, p_k+1), each convex, so the overlap is the sum of convex-convex
            // clips with the roles of window and subject swapped.
            let mut s = Scratch::default();
            let n = lp.len();
            let fan: f64 = (0..n)
                .map(|k| clipped_signed_area(&window, &[centre, lp[k], lp[(k + 1) % n]], &mut s))
                .sum();
            prop_assert!((fan - outline).abs() <= 1e-9 * (1.0 + full), "{fan} vs {outline}");
        }
    }
}
