//! The planarity of a quad: the distance between its two diagonals over their mean length
//! (the measure of the architectural-geometry literature on PQ meshes; 0 for a planar quad).

use springgrid_geometry::{Cell, DVec3, Grid, closest_on_segment};

/// Planarity of the quad `a b c d`: the distance between the lines `ac` and `bd` over
/// `(|ac| + |bd|) / 2`. Dimensionless, 0 for a planar quad, 0.001 is 1 mm per metre of
/// diagonal. Diagonals that are parallel (a degenerate quad) are measured by the distance of
/// `b` from the line `ac`; a quad whose diagonals both vanish has planarity 0.
///
/// ```
/// use springgrid_planar::quad_planarity;
/// use springgrid_geometry::DVec3;
/// let flat = quad_planarity([DVec3::ZERO, DVec3::X, DVec3::new(1.0, 1.0, 0.0), DVec3::Y]);
/// assert_eq!(flat, 0.0);
/// // Lift one corner of the unit square by h: the diagonals are h / 2 apart and √2 long
/// // on average (to first order).
/// let h = 1e-3;
/// let t = quad_planarity([DVec3::ZERO, DVec3::X, DVec3::new(1.0, 1.0, h), DVec3::Y]);
/// assert!((t - h / 2.0 / 2f64.sqrt()).abs() < 1e-8);
/// ```
pub fn quad_planarity([a, b, c, d]: [DVec3; 4]) -> f64 {
    let (d1, d2) = (c - a, d - b);
    let mean = 0.5 * (d1.length() + d2.length());
    if mean <= 0.0 || !mean.is_finite() {
        return 0.0;
    }
    let n = d1.cross(d2);
    let len = n.length();
    let gap = if len > springgrid_geometry::tolerance::COINCIDENT_RELATIVE * mean * mean {
        ((b - a).dot(n) / len).abs()
    } else {
        let (q, _) = closest_on_segment(b, a, c);
        q.distance(b)
    };
    gap / mean
}

/// The largest planarity of `quads` (indices into `nodes`), 0 for none. Cost: `O(Q)`.
pub(crate) fn max_quad_planarity(quads: &[[u32; 4]], nodes: &[DVec3]) -> f64 {
    quads
        .iter()
        .map(|q| quad_planarity(q.map(|i| nodes[i as usize])))
        .fold(0.0f64, f64::max)
}

/// Per cell of `grid`, its planarity ([`quad_planarity`]) for a quad, `None` for a
/// triangle (always planar). `#C` long. Cost: `O(C)`.
pub fn cell_planarity(grid: &Grid) -> Vec<Option<f64>> {
    grid.cells
        .iter()
        .map(|c| match *c {
            Cell::Quad(q) => Some(quad_planarity(q.map(|i| grid.nodes[i as usize]))),
            Cell::Tri(_) => None,
        })
        .collect()
}

/// Mean and maximum of the quads' planarity.
#[derive(Debug, Clone, Copy, Default, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct PlanaritySummary {
    /// Number of quads measured.
    pub quads: usize,
    /// Mean planarity (0 with no quads).
    pub mean: f64,
    /// Largest planarity (0 with no quads).
    pub max: f64,
}

impl PlanaritySummary {
    /// The summary of per-cell values as [`cell_planarity`] gives them.
    pub fn of(cells: &[Option<f64>]) -> Self {
        let (mut sum, mut max, mut quads) = (0.0, 0.0f64, 0usize);
        for p in cells.iter().flatten() {
            sum += p;
            max = max.max(*p);
            quads += 1;
        }
        Self {
            quads,
            mean: if quads > 0 { sum / quads as f64 } else { 0.0 },
            max,
        }
    }

    /// The summary of `grid`'s quads.
    pub fn of_grid(grid: &Grid) -> Self {
        Self::of(&cell_planarity(grid))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_lifted_corner_matches_hand_arithmetic() {
        // Square of side 2 with corner c lifted by h: the diagonal ac runs from 0 to
        // (2, 2, h), bd from (2, 0, 0) to (0, 2, 0). Their common normal is
        // n = (2, 2, h) x (-2, 2, 0) = (-2h, 2h, 8); the gap is |(b - a) . n| / |n|
        // = 4h / sqrt(8h² + 64). Mean diagonal (sqrt(8 + h²) + sqrt(8)) / 2.
        let h = 0.3;
        let p = [
            DVec3::ZERO,
            DVec3::new(2.0, 0.0, 0.0),
            DVec3::new(2.0, 2.0, h),
            DVec3::new(0.0, 2.0, 0.0),
        ];
        let gap = 4.0 * h / (8.0 * h * h + 64.0f64).sqrt();
        let mean = 0.5 * ((8.0 + h * h).sqrt() + 8f64.sqrt());
        assert!((quad_planarity(p) - gap / mean).abs() < 1e-14);
        // Scale-free and independent of the corner order's start.
        let scaled = p.map(|x| 7.0 * x + DVec3::new(1.0, -2.0, 3.0));
        assert!((quad_planarity(scaled) - gap / mean).abs() < 1e-13);
        let rolled = [p[1], p[2], p[3], p[0]];
        assert!((quad_planarity(rolled) - gap / mean).abs() < 1e-13);
    }

    #[test]
    fn degenerate_quads_do_not_make_nan() {
        assert_eq!(quad_planarity([DVec3::ZERO; 4]), 0.0);
        // Collinear corners: parallel diagonals, all on one line.
        let line = [0.0, 1.0, 2.0, 3.0].map(|x| DVec3::new(x, 0.0, 0.0));
        assert_eq!(quad_planarity(line), 0.0);
    }

    #[test]
    fn the_summary_skips_triangles() {
        let s = PlanaritySummary::of(&[Some(0.1), None, Some(0.3)]);
        assert_eq!(s.quads, 2);
        assert!((s.mean - 0.2).abs() < 1e-15 && s.max == 0.3);
        assert_eq!(PlanaritySummary::of(&[None]), PlanaritySummary::default());
    }
}
