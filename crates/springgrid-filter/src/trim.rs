//! Trim loops: closed polygons in the parameter plane, and their prepared form (duplicates
//! dropped, bounding box and orientation known).

use serde::{Deserialize, Serialize};
use springgrid_geometry::{DVec2, tolerance};

use crate::error::FilterError;

/// What the inside of a trim loop means.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize, Deserialize)]
pub enum TrimKind {
    /// An internal boundary (paper section 7.3): the region inside is removed.
    Hole,
    /// An external boundary (paper section 7.4): only the region inside is kept.
    Outline,
}

/// A closed polygon in the surface's `(u, v)` parameter plane.
///
/// The last point joins the first; repeating the first point at the end is accepted. Either
/// orientation is fine. On a periodic plane the points are given unwrapped: `u` may go below
/// 0 or above the period, but the loop's `u`-extent must stay below the period.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct TrimLoop {
    /// Corner points, `#P` of them (`#P >= 3`).
    pub points: Vec<DVec2>,
    /// Whether the inside is removed or kept.
    pub kind: TrimKind,
}

impl TrimLoop {
    /// A loop whose inside is removed.
    pub fn hole(points: Vec<DVec2>) -> Self {
        Self {
            points,
            kind: TrimKind::Hole,
        }
    }

    /// A loop outside which everything is removed.
    pub fn outline(points: Vec<DVec2>) -> Self {
        Self {
            points,
            kind: TrimKind::Outline,
        }
    }
}

/// A trim loop checked point by point and made ready for area queries.
#[derive(Debug, Clone)]
pub(crate) struct PreparedLoop {
    /// Index of the loop in the caller's slice.
    pub index: usize,
    pub kind: TrimKind,
    /// Points without consecutive duplicates or a closing repeat (`>= 3`).
    pub points: Vec<DVec2>,
    /// For each point, its index in the caller's loop.
    pub original: Vec<usize>,
    pub min: DVec2,
    pub max: DVec2,
    /// `+1` for a counter-clockwise loop, `-1` for a clockwise one.
    pub sign: f64,
    /// Whether the enclosed area is below tolerance (see [`PreparedLoop::check_area`]).
    degenerate: bool,
}

/// Twice the signed area (shoelace) of a closed polygon; positive when counter-clockwise.
pub(crate) fn twice_signed_area(p: &[DVec2]) -> f64 {
    let n = p.len();
    let mut s = 0.0;
    for k in 0..n {
        s += p[k].perp_dot(p[(k + 1) % n]);
    }
    s
}

impl PreparedLoop {
    /// Checks a loop's points and drops consecutive coincident points (closer than
    /// [`tolerance::COINCIDENT_RELATIVE`] times the loop's bounding-box diagonal).
    /// Crossings and the enclosed area are not checked here (see [`crate::validate_trims`]
    /// and [`PreparedLoop::check_area`]).
    pub fn new(index: usize, trim: &TrimLoop) -> Result<Self, FilterError> {
        let raw = &trim.points;
        if raw.len() < 3 {
            return Err(FilterError::TooFewPoints {
                loop_index: index,
                points: raw.len(),
            });
        }
        if let Some(point_index) = raw.iter().position(|p| !p.is_finite()) {
            return Err(FilterError::NonFinitePoint {
                loop_index: index,
                point_index,
            });
        }
        let (min, max) = raw.iter().fold(
            (DVec2::splat(f64::INFINITY), DVec2::splat(f64::NEG_INFINITY)),
            |(lo, hi), &p| (lo.min(p), hi.max(p)),
        );
        let diagonal = (max - min).length();
        let coincident = tolerance::COINCIDENT_RELATIVE * diagonal;
        let mut points: Vec<DVec2> = Vec::with_capacity(raw.len());
        let mut original = Vec::with_capacity(raw.len());
        for (i, &p) in raw.iter().enumerate() {
            if points.last().is_none_or(|&q| q.distance(p) > coincident) {
                points.push(p);
                original.push(i);
            }
        }
        while points.len() > 1 && points[0].distance(*points.last().unwrap()) <= coincident {
            points.pop();
            original.pop();
        }
        if points.len() < 3 {
            return Err(FilterError::DegenerateLoop { loop_index: index });
        }
        let area2 = twice_signed_area(&points);
        Ok(Self {
            index,
            kind: trim.kind,
            points,
            original,
            min,
            max,
            sign: area2.signum(),
            degenerate: area2.abs()
                <= 2.0 * tolerance::DEGENERATE_AREA_RELATIVE * diagonal * diagonal,
        })
    }

    /// [`FilterError::DegenerateLoop`] when the loop encloses (next to) no area: fewer than
    /// [`tolerance::DEGENERATE_AREA_RELATIVE`] times its squared bounding-box diagonal.
    /// Checked after crossings, since a symmetric figure-eight also has zero signed area.
    pub fn check_area(&self) -> Result<(), FilterError> {
        if self.degenerate {
            Err(FilterError::DegenerateLoop {
                loop_index: self.index,
            })
        } else {
            Ok(())
        }
    }

    /// Whether `p` lies inside the polygon (crossing number; a point exactly on an edge may
    /// go either way).
    pub fn contains(&self, p: DVec2) -> bool {
        if p.x < self.min.x || p.x > self.max.x || p.y < self.min.y || p.y > self.max.y {
            return false;
        }
        let n = self.points.len();
        let mut inside = false;
        let mut a = self.points[n - 1];
        for &b in &self.points {
            if (a.y > p.y) != (b.y > p.y) {
                let x = a.x + (p.y - a.y) / (b.y - a.y) * (b.x - a.x);
                if x > p.x {
                    inside = !inside;
                }
            }
            a = b;
        }
        inside
    }

    /// Distance from `p` to the polygon's edges.
    pub fn distance(&self, p: DVec2) -> f64 {
        p.distance(self.closest_point(p))
    }

    /// The point of the loop's edges nearest to `p`. `O(n)`.
    pub fn closest_point(&self, p: DVec2) -> DVec2 {
        let n = self.points.len();
        let mut best = (f64::INFINITY, p);
        for k in 0..n {
            let (a, b) = (self.points[k], self.points[(k + 1) % n]);
            let ab = b - a;
            let t = ((p - a).dot(ab) / ab.length_squared()).clamp(0.0, 1.0);
            let q = a + ab * t;
            let d = p.distance_squared(q);
            if d < best.0 {
                best = (d, q);
            }
        }
        best.1
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn closing_repeat_and_duplicates_are_dropped() {
        let pts = vec![
            DVec2::new(0.0, 0.0),
            DVec2::new(1.0, 0.0),
            DVec2::new(1.0, 0.0),
            DVec2::new(1.0, 1.0),
            DVec2::new(0.0, 0.0),
        ];
        let l = PreparedLoop::new(0, &TrimLoop::hole(pts)).unwrap();
        assert_eq!(l.points.len(), 3);
        assert_eq!(l.original, vec![0, 1, 3]);
        assert_eq!(l.sign, 1.0);
        assert!(l.contains(DVec2::new(0.7, 0.2)));
        assert!(!l.contains(DVec2::new(0.2, 0.7)));
        assert!((l.distance(DVec2::new(2.0, 0.5)) - 1.0).abs() < 1e-15);
    }

    #[test]
    fn collinear_loop_is_degenerate() {
        let pts = vec![
            DVec2::new(0.0, 0.0),
            DVec2::new(1.0, 1.0),
            DVec2::new(2.0, 2.0),
        ];
        assert_eq!(
            PreparedLoop::new(4, &TrimLoop::outline(pts))
                .unwrap()
                .check_area()
                .unwrap_err(),
            FilterError::DegenerateLoop { loop_index: 4 }
        );
    }
}
