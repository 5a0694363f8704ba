//! Polylines in 3D and in the parameter plane: arc length, points at a length, closest points.
//! Boundary sides, trim curves and the sampled lines of the initial grid are all polylines.

use glam::{DVec2, DVec3};
use serde::{Deserialize, Serialize};

/// An open polyline of at least two points, with its cumulative arc length.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Polyline {
    points: Vec<DVec3>,
    /// `cumulative[i]` is the length from `points[0]` to `points[i]`.
    cumulative: Vec<f64>,
}

impl Polyline {
    /// A polyline through `points` (at least two).
    ///
    /// # Panics
    /// With fewer than two points; callers build sides from validated meshes.
    pub fn new(points: Vec<DVec3>) -> Self {
        assert!(points.len() >= 2, "a polyline needs two points");
        let mut cumulative = Vec::with_capacity(points.len());
        let mut s = 0.0;
        cumulative.push(0.0);
        for w in points.windows(2) {
            s += segment_length(w[0], w[1]);
            cumulative.push(s);
        }
        Self { points, cumulative }
    }

    /// The points, in order.
    pub fn points(&self) -> &[DVec3] {
        &self.points
    }

    /// `cumulative()[i]` is the arc length from the first point to point `i`: `#points`
    /// non-decreasing values starting at 0 (what [`Polyline::locate_length`] searches).
    pub fn cumulative(&self) -> &[f64] {
        &self.cumulative
    }

    /// Total length.
    pub fn length(&self) -> f64 {
        *self.cumulative.last().unwrap_or(&0.0)
    }

    /// The point at arc length `s` (clamped to `[0, length]`).
    pub fn point_at_length(&self, s: f64) -> DVec3 {
        let (seg, t) = self.locate_length(s);
        self.points[seg].lerp(self.points[seg + 1], t)
    }

    /// The point at the fraction `t` of the total length.
    pub fn point_at_fraction(&self, t: f64) -> DVec3 {
        self.point_at_length(t * self.length())
    }

    /// `count + 1` points splitting the polyline into `count` equal-length segments,
    /// both end points included.
    pub fn divide(&self, count: usize) -> Vec<DVec3> {
        (0..=count)
            .map(|i| self.point_at_fraction(i as f64 / count as f64))
            .collect()
    }

    /// Segment index and local parameter in `[0, 1]` of arc length `s` (clamped to
    /// `[0, length]`): the lookup every other point-at-length query uses.
    ///
    /// Never panics: a NaN `s` (or a polyline through non-finite points, whose length is NaN)
    /// gives segment 0 and a NaN or 0 parameter, which the callers' finite checks catch.
    pub fn locate_length(&self, s: f64) -> (usize, f64) {
        // `max`/`min` rather than `clamp`, which panics on a NaN bound.
        let s = s.min(self.length()).max(0.0);
        let seg = match self.cumulative.binary_search_by(|c| c.total_cmp(&s)) {
            Ok(i) => i.min(self.points.len() - 2),
            Err(i) => (i.max(1) - 1).min(self.points.len() - 2),
        };
        let len = self.cumulative[seg + 1] - self.cumulative[seg];
        let t = if len > 0.0 {
            (s - self.cumulative[seg]) / len
        } else {
            0.0
        };
        (seg, t.clamp(0.0, 1.0))
    }

    /// The closest point on the polyline to `p`, and its arc length. `O(points)`; see
    /// [`Polyline::closest_point_near`] for the warm-started walk used in relaxation.
    pub fn closest_point(&self, p: DVec3) -> (DVec3, f64) {
        let mut best = (self.points[0], 0.0, f64::INFINITY);
        for seg in 0..self.points.len() - 1 {
            let (q, t) = closest_on_segment(p, self.points[seg], self.points[seg + 1]);
            let d = q.distance_squared(p);
            if d < best.2 {
                let s =
                    self.cumulative[seg] + t * (self.cumulative[seg + 1] - self.cumulative[seg]);
                best = (q, s, d);
            }
        }
        (best.0, best.1)
    }

    /// Whether the polyline is closed: its last point is its first (a ring's loop, a trim).
    pub fn is_closed(&self) -> bool {
        self.points.len() > 2 && self.points[0] == self.points[self.points.len() - 1]
    }

    /// The closest point to `p` found by walking segment by segment from the one at arc
    /// length `hint`, while the distance decreases; a closed polyline is walked round its
    /// joint. Returns the point and its arc length.
    /// Cost: the number of segments walked, typically one or two per relaxation step.
    pub fn closest_point_near(&self, p: DVec3, hint: f64) -> (DVec3, f64) {
        let (mut seg, _) = self.locate_length(hint);
        let segments = self.points.len() - 1;
        let closed = self.is_closed();
        let eval = |seg: usize| {
            let (q, t) = closest_on_segment(p, self.points[seg], self.points[seg + 1]);
            (q, t, q.distance_squared(p))
        };
        let mut cur = eval(seg);
        // At most once round the loop.
        for _ in 0..segments {
            let next = if cur.1 >= 1.0 && (seg + 1 < segments || closed) {
                Some((seg + 1) % segments)
            } else if cur.1 <= 0.0 && (seg > 0 || closed) {
                Some((seg + segments - 1) % segments)
            } else {
                None
            };
            let Some(n) = next else { break };
            let cand = eval(n);
            if cand.2 < cur.2 {
                seg = n;
                cur = cand;
            } else {
                break;
            }
        }
        let s = self.cumulative[seg] + cur.1 * (self.cumulative[seg + 1] - self.cumulative[seg]);
        (cur.0, s)
    }
}

/// `|b - a|` without overflow or underflow in the squares: a segment 1e200 long is 1e200,
/// not infinity (whose differences then made a NaN length), and one 1e-170 long is not 0.
fn segment_length(a: DVec3, b: DVec3) -> f64 {
    let d = b - a;
    let m = d.abs().max_element();
    if m > 0.0 && m.is_finite() {
        m * (d / m).length()
    } else {
        // 0, infinite or NaN, as `length` would say.
        d.length()
    }
}

/// Closest point on segment `ab` to `p`, and its parameter in `[0, 1]`.
pub fn closest_on_segment(p: DVec3, a: DVec3, b: DVec3) -> (DVec3, f64) {
    let ab = b - a;
    let len2 = ab.length_squared();
    if len2 == 0.0 {
        return (a, 0.0);
    }
    let t = ((p - a).dot(ab) / len2).clamp(0.0, 1.0);
    (a + ab * t, t)
}

/// `count + 1` points evenly spaced on the straight segment `ab` in the parameter plane.
pub fn divide_segment_2d(a: DVec2, b: DVec2, count: usize) -> Vec<DVec2> {
    (0..=count)
        .map(|i| a.lerp(b, i as f64 / count as f64))
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_walk_goes_round_a_closed_loop() {
        // A unit square loop from (0,0) round to (0,0); a point just below the start, on the
        // last side's far end, is reached from a hint on the first side.
        let sq = Polyline::new(vec![
            DVec3::ZERO,
            DVec3::X,
            DVec3::new(1.0, 1.0, 0.0),
            DVec3::Y,
            DVec3::ZERO,
        ]);
        assert!(sq.is_closed());
        let (q, s) = sq.closest_point_near(DVec3::new(-0.1, 0.3, 0.0), 0.2);
        assert!(q.distance(DVec3::new(0.0, 0.3, 0.0)) < 1e-12, "{q}");
        assert!((s - 3.7).abs() < 1e-12, "{s}");
        let open = Polyline::new(vec![DVec3::ZERO, DVec3::X, DVec3::new(1.0, 1.0, 0.0)]);
        assert!(!open.is_closed());
        let (q, _) = open.closest_point_near(DVec3::new(0.3, -0.1, 0.0), 1.5);
        assert!(q.distance(DVec3::new(0.3, 0.0, 0.0)) < 1e-12, "{q}");
        // An open polyline's ends do not join.
        let (q, s) = open.closest_point_near(DVec3::new(-0.5, -0.1, 0.0), 0.2);
        assert_eq!((q, s), (DVec3::ZERO, 0.0));
    }

    /// The fuzz find (springgrid-fuzz): the pipeline on a patch at 1e156 panicked in
    /// `locate_length` ("min > max, or either was NaN"): a side through points whose squared
    /// distances overflowed had a NaN length, a bound of `clamp`.
    #[test]
    fn test_polyline_fuzz_1_no_panic_on_huge_or_nan_points() {
        for s in [1e200, 1e-170, 1e300] {
            let pl = Polyline::new(vec![
                DVec3::ZERO,
                DVec3::X * 3.0 * s,
                DVec3::new(3.0, 4.0, 0.0) * s,
            ]);
            assert!(
                (pl.length() / (7.0 * s) - 1.0).abs() < 1e-12,
                "{s:e}: {}",
                pl.length()
            );
            let d = pl.divide(7);
            assert!((d[3] / s).distance(DVec3::X * 3.0) <= 1e-12, "{s:e}");
        }
        let nan = Polyline::new(vec![DVec3::ZERO, DVec3::NAN, DVec3::X]);
        assert!(nan.length().is_nan());
        let d = nan.divide(4);
        assert_eq!(d.len(), 5);
        let (seg, _) = nan.locate_length(f64::NAN);
        assert_eq!(seg, 0);
        let inf = Polyline::new(vec![DVec3::ZERO, DVec3::X * f64::INFINITY, DVec3::X]);
        let _ = inf.divide(3);
        let _ = inf.point_at_length(f64::NAN);
    }

    #[test]
    fn lengths_and_division() {
        let pl = Polyline::new(vec![
            DVec3::ZERO,
            DVec3::new(3.0, 0.0, 0.0),
            DVec3::new(3.0, 4.0, 0.0),
        ]);
        assert_eq!(pl.length(), 7.0);
        assert_eq!(pl.point_at_length(5.0), DVec3::new(3.0, 2.0, 0.0));
        let d = pl.divide(7);
        assert_eq!(d.len(), 8);
        assert!(d[4].distance(DVec3::new(3.0, 1.0, 0.0)) < 1e-12);
        assert_eq!(pl.point_at_length(-1.0), DVec3::ZERO);
        assert_eq!(pl.point_at_length(99.0), DVec3::new(3.0, 4.0, 0.0));
    }

    #[test]
    fn closest_walk_agrees_with_scan() {
        let pts: Vec<DVec3> = (0..50)
            .map(|i| {
                let a = i as f64 * 0.1;
                DVec3::new(a.cos() * 5.0, a.sin() * 5.0, 0.0)
            })
            .collect();
        let pl = Polyline::new(pts);
        for k in 0..40 {
            let a = k as f64 * 0.11 + 0.05;
            let p = DVec3::new(a.cos() * 5.5, a.sin() * 5.5, 0.3);
            let (q0, s0) = pl.closest_point(p);
            let (q1, s1) = pl.closest_point_near(p, (s0 - 0.8).max(0.0));
            assert!(q0.distance(q1) < 1e-9, "{k}: {q0} vs {q1}");
            assert!((s0 - s1).abs() < 1e-9);
        }
    }
}
