//! Validation of trim loops: each loop simple, no two loops crossing or touching, and on a
//! periodic plane every loop shorter than the period in `u`.

use springgrid_geometry::DVec2;

use crate::error::FilterError;
use crate::trim::{PreparedLoop, TrimLoop};

/// Checks trim loops before [`crate::filter`] (which runs the same checks itself).
///
/// `period` is `Some(P)` when the parameter plane wraps in `u` with period `P`; then loops
/// are also checked against each other's copies shifted by `±P`.
///
/// # Runtime
/// `O(n log n + k)` for `n` loop edges in all, where `k` is the number of edge pairs whose
/// `u`-ranges overlap (a sweep along `u`); `O(n²)` in the worst case.
///
/// # Errors
/// The first problem found, checked in this order: [`FilterError::InvalidPeriod`];
/// per loop [`FilterError::TooFewPoints`], [`FilterError::NonFinitePoint`] or
/// [`FilterError::DegenerateLoop`] (fewer than three distinct points);
/// [`FilterError::ExtentExceedsPeriod`]; [`FilterError::SelfCrossing`] or
/// [`FilterError::LoopsCross`]; [`FilterError::DegenerateLoop`] (no area).
///
/// ```
/// use springgrid_filter::{DVec2, FilterError, TrimLoop, validate_trims};
/// let eight = TrimLoop::hole(vec![
///     DVec2::new(0.0, 0.0),
///     DVec2::new(1.0, 1.0),
///     DVec2::new(1.0, 0.0),
///     DVec2::new(0.0, 1.0),
/// ]);
/// let err = validate_trims(&[eight], None).unwrap_err();
/// assert!(matches!(err, FilterError::SelfCrossing { loop_index: 0, .. }));
/// ```
pub fn validate_trims(loops: &[TrimLoop], period: Option<f64>) -> Result<(), FilterError> {
    prepare_trims(loops, period).map(|_| ())
}

/// [`validate_trims`], returning the prepared loops.
pub(crate) fn prepare_trims(
    loops: &[TrimLoop],
    period: Option<f64>,
) -> Result<Vec<PreparedLoop>, FilterError> {
    if let Some(p) = period {
        if !(p.is_finite() && p > 0.0) {
            return Err(FilterError::InvalidPeriod { period: p });
        }
    }
    let prepared = loops
        .iter()
        .enumerate()
        .map(|(i, l)| PreparedLoop::new(i, l))
        .collect::<Result<Vec<_>, _>>()?;
    if let Some(p) = period {
        for l in &prepared {
            let extent = l.max.x - l.min.x;
            if extent >= p {
                return Err(FilterError::ExtentExceedsPeriod {
                    loop_index: l.index,
                    extent,
                    period: p,
                });
            }
        }
    }
    check_crossings(&prepared, period)?;
    for l in &prepared {
        l.check_area()?;
    }
    Ok(prepared)
}

/// One loop edge, possibly shifted by a whole number of periods.
struct Segment {
    a: DVec2,
    b: DVec2,
    lo: DVec2,
    hi: DVec2,
    /// Which loop (position in the prepared list).
    owner: usize,
    /// Edge index within the prepared loop.
    edge: usize,
    shift: i32,
}

fn check_crossings(loops: &[PreparedLoop], period: Option<f64>) -> Result<(), FilterError> {
    let shifts: &[i32] = if period.is_some() { &[-1, 0, 1] } else { &[0] };
    let p = period.unwrap_or(0.0);
    let mut segments = Vec::new();
    for (owner, l) in loops.iter().enumerate() {
        let n = l.points.len();
        for &shift in shifts {
            let offset = DVec2::new(f64::from(shift) * p, 0.0);
            for edge in 0..n {
                let a = l.points[edge] + offset;
                let b = l.points[(edge + 1) % n] + offset;
                segments.push(Segment {
                    a,
                    b,
                    lo: a.min(b),
                    hi: a.max(b),
                    owner,
                    edge,
                    shift,
                });
            }
        }
    }
    segments.sort_unstable_by(|s, t| s.lo.x.total_cmp(&t.lo.x));
    for (i, s) in segments.iter().enumerate() {
        for t in &segments[i + 1..] {
            if t.lo.x > s.hi.x {
                break;
            }
            if t.lo.y > s.hi.y || s.lo.y > t.hi.y {
                continue;
            }
            if s.owner == t.owner {
                // A loop shorter than the period never meets its own shifted copy.
                if s.shift != t.shift {
                    continue;
                }
                let l = &loops[s.owner];
                let n = l.points.len();
                let hit = if (s.edge + 1) % n == t.edge {
                    doubles_back(s.a, s.b, t.b)
                } else if (t.edge + 1) % n == s.edge {
                    doubles_back(t.a, t.b, s.b)
                } else {
                    intersection(s.a, s.b, t.a, t.b)
                };
                if let Some(near) = hit {
                    let (e, f) = (s.edge.min(t.edge), s.edge.max(t.edge));
                    return Err(FilterError::SelfCrossing {
                        loop_index: l.index,
                        edges: (l.original[e], l.original[f]),
                        near: near - DVec2::new(f64::from(s.shift) * p, 0.0),
                    });
                }
            } else if s.shift == 0 || t.shift == 0 {
                if let Some(near) = intersection(s.a, s.b, t.a, t.b) {
                    let (first, second) = if s.owner < t.owner { (s, t) } else { (t, s) };
                    return Err(FilterError::LoopsCross {
                        first: loops[first.owner].index,
                        second: loops[second.owner].index,
                        near: near - DVec2::new(f64::from(first.shift) * p, 0.0),
                    });
                }
            }
        }
    }
    Ok(())
}

fn orient(a: DVec2, b: DVec2, c: DVec2) -> f64 {
    (b - a).perp_dot(c - a)
}

/// Adjacent edges `a-b` and `b-c` overlap when `c` turns straight back along `a-b`.
fn doubles_back(a: DVec2, b: DVec2, c: DVec2) -> Option<DVec2> {
    (orient(a, b, c) == 0.0 && (b - a).dot(c - b) < 0.0).then_some(b)
}

/// Whether `p` (known collinear with `a-b`) lies within the segment's box.
fn on_segment(a: DVec2, b: DVec2, p: DVec2) -> bool {
    p.cmpge(a.min(b)).all() && p.cmple(a.max(b)).all()
}

/// A point the closed segments `p1-p2` and `q1-q2` share, if they meet at all.
fn intersection(p1: DVec2, p2: DVec2, q1: DVec2, q2: DVec2) -> Option<DVec2> {
    let d1 = orient(q1, q2, p1);
    let d2 = orient(q1, q2, p2);
    let d3 = orient(p1, p2, q1);
    let d4 = orient(p1, p2, q2);
    if d1.signum() * d2.signum() < 0.0 && d3.signum() * d4.signum() < 0.0 {
        return Some(p1 + (p2 - p1) * (d1 / (d1 - d2)));
    }
    if d3 == 0.0 && on_segment(p1, p2, q1) {
        return Some(q1);
    }
    if d4 == 0.0 && on_segment(p1, p2, q2) {
        return Some(q2);
    }
    if d1 == 0.0 && on_segment(q1, q2, p1) {
        return Some(p1);
    }
    if d2 == 0.0 && on_segment(q1, q2, p2) {
        return Some(p2);
    }
    None
}

#[cfg(test)]
mod tests {
    use super::*;

    fn square(x0: f64, y0: f64, side: f64) -> Vec<DVec2> {
        vec![
            DVec2::new(x0, y0),
            DVec2::new(x0 + side, y0),
            DVec2::new(x0 + side, y0 + side),
            DVec2::new(x0, y0 + side),
        ]
    }

    #[test]
    fn figure_eight_is_named() {
        let eight = vec![
            DVec2::new(0.0, 0.0),
            DVec2::new(2.0, 0.0),
            DVec2::new(0.0, 2.0),
            DVec2::new(2.0, 2.0),
        ];
        let ok = TrimLoop::hole(square(10.0, 10.0, 1.0));
        let e = validate_trims(&[ok, TrimLoop::hole(eight)], None).unwrap_err();
        match &e {
            FilterError::SelfCrossing {
                loop_index, near, ..
            } => {
                assert_eq!(*loop_index, 1);
                assert!(near.distance(DVec2::new(1.0, 1.0)) < 1e-12);
            }
            other => panic!("{other:?}"),
        }
        let msg = e.to_string();
        assert!(
            msg.contains("trim loop 1 crosses itself near (1, 1)"),
            "{msg}"
        );
        assert!(
            msg.contains("edge from point 1 meets its edge from point 3"),
            "{msg}"
        );
    }

    #[test]
    fn doubling_back_is_a_self_crossing() {
        let spike = vec![
            DVec2::new(0.0, 0.0),
            DVec2::new(2.0, 0.0),
            DVec2::new(2.0, 2.0),
            DVec2::new(1.0, 1.0),
            DVec2::new(2.0, 2.0),
            DVec2::new(0.0, 2.0),
        ];
        assert!(matches!(
            validate_trims(&[TrimLoop::hole(spike)], None),
            Err(FilterError::SelfCrossing { .. })
        ));
    }

    #[test]
    fn crossing_loops_are_named() {
        let a = TrimLoop::hole(square(0.0, 0.0, 2.0));
        let b = TrimLoop::outline(square(1.0, 1.0, 2.0));
        let e = validate_trims(&[a.clone(), b], None).unwrap_err();
        assert!(
            matches!(
                e,
                FilterError::LoopsCross {
                    first: 0,
                    second: 1,
                    ..
                }
            ),
            "{e:?}"
        );
        let msg = e.to_string();
        assert!(msg.contains("trim loops 0 and 1 cross or touch"), "{msg}");
        // Nested and disjoint loops are fine.
        let inner = TrimLoop::hole(square(0.5, 0.5, 1.0));
        let far = TrimLoop::hole(square(5.0, 0.0, 1.0));
        validate_trims(&[a, inner, far], None).unwrap();
    }

    #[test]
    fn too_few_points_and_nan_are_named() {
        let e = validate_trims(
            &[TrimLoop::hole(vec![DVec2::ZERO, DVec2::X, DVec2::ZERO])],
            None,
        )
        .unwrap_err();
        assert_eq!(e, FilterError::DegenerateLoop { loop_index: 0 });
        assert!(e.to_string().contains("encloses no area"));
        let e = validate_trims(&[TrimLoop::hole(vec![DVec2::ZERO, DVec2::X])], None).unwrap_err();
        assert_eq!(
            e,
            FilterError::TooFewPoints {
                loop_index: 0,
                points: 2
            }
        );
        assert!(
            e.to_string()
                .contains("trim loop 0 has 2 point(s) but a loop needs at least 3"),
            "{e}"
        );
        let mut pts = square(0.0, 0.0, 1.0);
        pts[2].y = f64::NAN;
        let e = validate_trims(&[TrimLoop::outline(pts)], None).unwrap_err();
        assert_eq!(
            e,
            FilterError::NonFinitePoint {
                loop_index: 0,
                point_index: 2
            }
        );
        assert!(
            e.to_string()
                .contains("point 2 of trim loop 0 is not finite"),
            "{e}"
        );
    }

    #[test]
    fn period_extent_and_wrapped_crossing() {
        let wide = TrimLoop::hole(square(-1.0, 0.0, 4.0));
        let e = validate_trims(std::slice::from_ref(&wide), Some(4.0)).unwrap_err();
        assert_eq!(
            e,
            FilterError::ExtentExceedsPeriod {
                loop_index: 0,
                extent: 4.0,
                period: 4.0
            }
        );
        assert!(
            e.to_string()
                .contains("trim loop 0 spans 4 in u, at least the period 4"),
            "{e}"
        );
        validate_trims(std::slice::from_ref(&wide), Some(4.5)).unwrap();
        validate_trims(std::slice::from_ref(&wide), None).unwrap();
        // Disjoint in the plane, but on a ring of period 10 the second is the first's
        // neighbour shifted by one period, and they overlap.
        let a = TrimLoop::hole(square(-0.5, 0.0, 1.0));
        let b = TrimLoop::hole(square(9.0, 0.2, 1.0));
        validate_trims(&[a.clone(), b.clone()], None).unwrap();
        let e = validate_trims(&[a, b], Some(10.0)).unwrap_err();
        assert!(matches!(e, FilterError::LoopsCross { .. }), "{e:?}");
        let e = validate_trims(&[], Some(f64::NAN)).unwrap_err();
        assert!(e.to_string().contains("not a finite positive number"));
    }
}
