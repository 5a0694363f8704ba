//! After the final relaxation: a flat triangle on a trim, its base on the trim curve and its
//! apex a free interior node pressed against the curve, is shaved off. The apex becomes a
//! node of the trim, its fan of triangles meets the curve as the other boundary nodes' fans
//! do, and the grid is relaxed again (by the caller).
//!
//! Where the trim passes close to an interior node, filtering (Eq. 19) keeps the triangle
//! between that node and the trim, and the relaxation, which holds the trim nodes on the
//! curve, can only flatten it: seeded random trims on the patch and the Sun Valley
//! (`trim_sweep` example) left such a triangle at q 0.33 on one of 32 triangle grids. The
//! apex of such a triangle is usually an irregular vertex (four triangles instead of six);
//! shaved, it becomes a boundary node with three, which is what a straight boundary wants.

use springgrid_geometry::{Cell, Grid};

use crate::cleanup::{EdgeCounts, edge_key};

/// What [`flat_trim_triangles`] needs to know of a node.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum NodeHold {
    /// Free: only on the surface.
    Free,
    /// Held on curve `c`; `trim` when the curve is a trim's.
    Curve { c: u32, trim: bool },
    /// Held on a point (a corner, an anchor).
    Point,
}

/// The triangles to shave off `grid`: each `(cell, apex, curve)` a triangle of `grid` whose
/// q (`cell_q`) is below `min_q`, with one edge on the boundary between two nodes of the same
/// trim curve and its third node `apex` free, interior (every edge at it shared by two cells)
/// and in triangles only. At most one triangle per apex, and no two sharing a node, so each
/// shave leaves a manifold grid; the worst first.
///
/// # Panics
/// If `cell_q` or `hold` are shorter than the grid's cells or nodes.
pub fn flat_trim_triangles(
    grid: &Grid,
    cell_q: &[f64],
    hold: &[NodeHold],
    min_q: f64,
) -> Vec<(usize, u32, u32)> {
    let counts = EdgeCounts::new(grid.cells.iter());
    let n = grid.nodes.len();
    // Per node: whether every cell at it is a triangle, and whether it touches the boundary.
    let mut only_tris = vec![true; n];
    let mut on_boundary = vec![false; n];
    for cell in &grid.cells {
        let v = cell.nodes();
        for k in 0..v.len() {
            let (a, b) = (v[k], v[(k + 1) % v.len()]);
            if counts.get(edge_key(a, b)) == 1 {
                on_boundary[a as usize] = true;
                on_boundary[b as usize] = true;
            }
            if matches!(cell, Cell::Quad(_)) {
                only_tris[a as usize] = false;
            }
        }
    }
    let mut found: Vec<(f64, usize, u32, u32)> = Vec::new();
    for (k, cell) in grid.cells.iter().enumerate() {
        let Cell::Tri(t) = cell else { continue };
        if cell_q[k] >= min_q {
            continue;
        }
        for j in 0..3 {
            let (a, b, apex) = (t[j], t[(j + 1) % 3], t[(j + 2) % 3]);
            let (NodeHold::Curve { c, trim: true }, NodeHold::Curve { c: c2, .. }) =
                (hold[a as usize], hold[b as usize])
            else {
                continue;
            };
            if c == c2
                && counts.get(edge_key(a, b)) == 1
                && hold[apex as usize] == NodeHold::Free
                && !on_boundary[apex as usize]
                && only_tris[apex as usize]
            {
                found.push((cell_q[k], k, apex, c));
            }
        }
    }
    found.sort_by(|x, y| x.0.total_cmp(&y.0).then(x.1.cmp(&y.1)));
    let mut used = vec![false; n];
    let mut out = Vec::new();
    for (_, k, apex, c) in found {
        let v = grid.cells[k].nodes();
        if v.iter().any(|&x| used[x as usize]) {
            continue;
        }
        v.iter().for_each(|&x| used[x as usize] = true);
        out.push((k, apex, c));
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;
    use springgrid_geometry::DVec3;

    /// A strip of triangles along a trim (curve 3, the nodes 6, 0, 1, 7 on it) with the free
    /// node 2 pressed down onto the trim between 0 and 1: the triangle 0-1-2 is flat, and
    /// node 2 is interior (its fan 0-1-5-4-3 closes).
    fn strip() -> (Grid, Vec<NodeHold>) {
        let nodes = vec![
            DVec3::new(0.0, 0.0, 0.0),  // 0 trim
            DVec3::new(2.0, 0.0, 0.0),  // 1 trim
            DVec3::new(1.0, 0.1, 0.0),  // 2 apex, nearly on the trim
            DVec3::new(-1.0, 1.0, 0.0), // 3
            DVec3::new(1.0, 1.5, 0.0),  // 4
            DVec3::new(3.0, 1.0, 0.0),  // 5
            DVec3::new(-1.0, 0.0, 0.0), // 6 trim
            DVec3::new(3.0, 0.0, 0.0),  // 7 trim
        ];
        let cells = vec![
            Cell::Tri([0, 1, 2]), // the flat one
            Cell::Tri([0, 2, 3]),
            Cell::Tri([2, 4, 3]),
            Cell::Tri([2, 5, 4]),
            Cell::Tri([1, 5, 2]),
            Cell::Tri([6, 0, 3]),
            Cell::Tri([1, 7, 5]),
        ];
        let trim = NodeHold::Curve { c: 3, trim: true };
        let hold = vec![
            trim,
            trim,
            NodeHold::Free,
            NodeHold::Free,
            NodeHold::Free,
            NodeHold::Free,
            trim,
            trim,
        ];
        (Grid { nodes, cells }, hold)
    }

    #[test]
    fn the_flat_triangle_on_the_trim_is_found_with_its_apex() {
        let (g, hold) = strip();
        let q = [0.2, 0.9, 0.9, 0.9, 0.9, 0.9, 0.9];
        assert_eq!(flat_trim_triangles(&g, &q, &hold, 0.5), vec![(0, 2, 3)]);
        // Above the threshold, or with the base on a side rather than a trim, nothing.
        assert!(flat_trim_triangles(&g, &q, &hold, 0.1).is_empty());
        let mut side = hold.clone();
        side[0] = NodeHold::Curve { c: 3, trim: false };
        side[1] = side[0];
        assert!(flat_trim_triangles(&g, &q, &side, 0.5).is_empty());
    }

    #[test]
    fn an_apex_that_is_held_or_on_the_boundary_is_left() {
        let (g, mut hold) = strip();
        let q = [0.2, 0.9, 0.9, 0.9, 0.9, 0.9, 0.9];
        hold[2] = NodeHold::Point;
        assert!(flat_trim_triangles(&g, &q, &hold, 0.5).is_empty());
        // Without the cell 2-4-3 the apex is on the boundary: shaving would pinch the grid.
        let (mut g, hold) = strip();
        g.cells.remove(2);
        let q = [0.2, 0.9, 0.9, 0.9, 0.9, 0.9];
        assert!(flat_trim_triangles(&g, &q, &hold, 0.5).is_empty());
    }

    #[test]
    fn an_apex_among_quads_is_left() {
        let (mut g, hold) = strip();
        g.cells.splice(2..4, [Cell::Quad([2, 5, 4, 3])]);
        let q = [0.2, 0.9, 0.9, 0.9, 0.9, 0.9];
        assert!(flat_trim_triangles(&g, &q, &hold, 0.5).is_empty());
    }
}
