//! The angles between consecutive members at a node: its cells' corner angles.

use springgrid_geometry::{Cell, DVec3, Grid};

/// Each corner of `cell` as `(node, angle in degrees)` between the cell's two sides at that
/// node, in `[0°, 180°]`. A corner with a zero-length side has no angle and is left out.
/// The cell's nodes must be in range.
pub fn corner_angles<'a>(grid: &'a Grid, cell: &Cell) -> impl Iterator<Item = (u32, f64)> + 'a {
    let n = cell.len();
    let mut v = [0u32; 4];
    v[..n].copy_from_slice(cell.nodes());
    (0..n).filter_map(move |k| {
        let here = grid.nodes[v[k] as usize];
        let prev = grid.nodes[v[(k + n - 1) % n] as usize] - here;
        let next = grid.nodes[v[(k + 1) % n] as usize] - here;
        if prev == DVec3::ZERO || next == DVec3::ZERO {
            return None;
        }
        // atan2 of |a x b| and a . b keeps full precision near 0° and 180°.
        let angle = prev.cross(next).length().atan2(prev.dot(next)).to_degrees();
        Some((v[k], angle))
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn an_equilateral_triangle_has_three_sixty_degree_corners() {
        let h = 3f64.sqrt() / 2.0;
        let grid = Grid {
            nodes: vec![DVec3::ZERO, DVec3::X, DVec3::new(0.5, h, 0.0)],
            cells: vec![Cell::Tri([0, 1, 2])],
        };
        let angles: Vec<(u32, f64)> = corner_angles(&grid, &grid.cells[0]).collect();
        assert_eq!(angles.len(), 3);
        for (k, (v, a)) in angles.into_iter().enumerate() {
            assert_eq!(v, k as u32);
            assert!((a - 60.0).abs() < 1e-12, "{a}");
        }
    }

    #[test]
    fn a_corner_with_a_zero_side_has_no_angle() {
        let grid = Grid {
            nodes: vec![DVec3::ZERO, DVec3::ZERO, DVec3::Y],
            cells: vec![Cell::Tri([0, 1, 2])],
        };
        // Corners 0 and 1 have the zero side 0-1; corner 2 sees two equal sides.
        let angles: Vec<(u32, f64)> = corner_angles(&grid, &grid.cells[0]).collect();
        assert_eq!(angles, vec![(2, 0.0)]);
    }
}
