//! Welding coincident points into shared vertices, so a triangle soup (STL) gets a topology.

use std::collections::HashMap;

use springgrid_geometry::{DVec3, tolerance};

/// The welding distance for `points`: [`tolerance::COINCIDENT_RELATIVE`] times the diagonal
/// of their bounding box (non-finite points ignored), model units. 0 when there are fewer than
/// two distinct finite points.
pub fn weld_tolerance(points: &[DVec3]) -> f64 {
    let (lo, hi) = finite_bounds(points);
    if lo.cmpgt(hi).any() {
        return 0.0;
    }
    let diagonal = lo.distance(hi);
    if diagonal.is_finite() {
        tolerance::COINCIDENT_RELATIVE * diagonal
    } else {
        0.0
    }
}

/// Merges points that are bitwise equal (`0.0` and `-0.0` count as equal) or closer than
/// `tolerance` (model units; 0 or less welds only exact copies).
///
/// Returns the distinct points, in the order each first appears, and for every input point
/// the index of the point it became. A point within `tolerance` of several earlier distinct
/// points joins the lowest-numbered one; welding does not chain (every merged point lies
/// within `tolerance` of its representative). Non-finite points are welded only to exact
/// copies. Deterministic.
///
/// # Runtime
/// `O(n)` expected (hashing), plus 27 neighbour-cell lookups per distinct point when
/// `tolerance > 0`.
///
/// ```
/// use springgrid_geometry::DVec3;
/// use springgrid_io::weld_points;
/// let p = [DVec3::ZERO, DVec3::X, DVec3::new(1.0 + 1e-12, 0.0, 0.0), DVec3::new(-0.0, 0.0, 0.0)];
/// let (unique, map) = weld_points(&p, 1e-9);
/// assert_eq!(unique.len(), 2);
/// assert_eq!(map, vec![0, 1, 1, 0]);
/// ```
pub fn weld_points(points: &[DVec3], tolerance: f64) -> (Vec<DVec3>, Vec<u32>) {
    let mut exact: HashMap<[u64; 3], u32> = HashMap::with_capacity(points.len() / 4);
    let mut unique: Vec<DVec3> = Vec::new();
    let mut map = Vec::with_capacity(points.len());
    let use_cells = tolerance > 0.0 && tolerance.is_finite();
    let (lo, _) = finite_bounds(points);
    let mut cells: HashMap<[i64; 3], Vec<u32>> = HashMap::new();
    let cell_of = |p: DVec3| {
        // Relative to the lower bound, so far-from-origin meshes do not saturate the keys.
        let c = ((p - lo) / tolerance).floor();
        [c.x as i64, c.y as i64, c.z as i64]
    };
    for &p in points {
        // Adding 0.0 turns -0.0 into +0.0, so the two zeros hash alike.
        let q = p + DVec3::ZERO;
        let key = [q.x.to_bits(), q.y.to_bits(), q.z.to_bits()];
        if let Some(&i) = exact.get(&key) {
            map.push(i);
            continue;
        }
        let mut found = None;
        if use_cells && q.is_finite() {
            let c = cell_of(q);
            for dx in -1..=1i64 {
                for dy in -1..=1i64 {
                    for dz in -1..=1i64 {
                        let n = [
                            c[0].saturating_add(dx),
                            c[1].saturating_add(dy),
                            c[2].saturating_add(dz),
                        ];
                        for &i in cells.get(&n).into_iter().flatten() {
                            if unique[i as usize].distance(q) <= tolerance
                                && found.is_none_or(|f| i < f)
                            {
                                found = Some(i);
                            }
                        }
                    }
                }
            }
        }
        let i = match found {
            Some(i) => i,
            None => {
                let i = unique.len() as u32;
                unique.push(q);
                if use_cells && q.is_finite() {
                    cells.entry(cell_of(q)).or_default().push(i);
                }
                i
            }
        };
        exact.insert(key, i);
        map.push(i);
    }
    (unique, map)
}

fn finite_bounds(points: &[DVec3]) -> (DVec3, DVec3) {
    let mut lo = DVec3::splat(f64::INFINITY);
    let mut hi = DVec3::splat(f64::NEG_INFINITY);
    for p in points.iter().filter(|p| p.is_finite()) {
        lo = lo.min(*p);
        hi = hi.max(*p);
    }
    (lo, hi)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn exact_copies_weld_without_tolerance() {
        let p = [
            DVec3::X,
            DVec3::Y,
            DVec3::X,
            DVec3::new(0.0, -0.0, 0.0),
            DVec3::ZERO,
        ];
        let (u, m) = weld_points(&p, 0.0);
        assert_eq!(u, vec![DVec3::X, DVec3::Y, DVec3::ZERO]);
        assert_eq!(m, vec![0, 1, 0, 2, 2]);
    }

    #[test]
    fn near_copies_weld_within_tolerance_only() {
        let p = [
            DVec3::ZERO,
            DVec3::new(1e-10, 0.0, 0.0),
            DVec3::new(1e-8, 0.0, 0.0),
            DVec3::X,
        ];
        let tol = weld_tolerance(&p);
        assert!((tol - 1e-9).abs() < 1e-24);
        let (u, m) = weld_points(&p, tol);
        assert_eq!(u.len(), 3);
        assert_eq!(m, vec![0, 0, 1, 2]);
    }

    #[test]
    fn no_chaining_and_nan_kept_apart() {
        // 0 -- 0.6 -- 1.2 with tolerance 1: the third point is 1.2 from the first
        // representative, so it stays apart even though it is 0.6 from the second point.
        let p = [
            DVec3::ZERO,
            DVec3::new(0.6, 0.0, 0.0),
            DVec3::new(1.2, 0.0, 0.0),
        ];
        let (u, m) = weld_points(&p, 1.0);
        assert_eq!(m, vec![0, 0, 1]);
        assert_eq!(u.len(), 2);
        let p = [DVec3::NAN, DVec3::ZERO, DVec3::NAN];
        let (u, m) = weld_points(&p, 1.0);
        assert_eq!(u.len(), 2);
        assert_eq!(m, vec![0, 1, 0]);
        assert_eq!(weld_tolerance(&[DVec3::NAN]), 0.0);
    }
}
