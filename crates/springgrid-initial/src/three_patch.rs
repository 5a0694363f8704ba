//! The initial quad grid of a three-sided surface (paper 7.2, Figs. 20-21, done another way):
//! the triangle cut into three four-sided patches at its side midpoints and its centre, each
//! patch an `N x N` Coons grid in the LSCM plane. Every corner of every patch is convex
//! (a triangle corner, two right angles at a side's middle, a third of the turn at the
//! centre), so no cell degenerates and none clusters at a corner: the price is one interior
//! node of valence 3 at the centre. The paper's alternative, a corner taken as a degenerate
//! side, crowds the cells at that corner.

use std::collections::HashMap;

use springgrid_geometry::{Cell, DVec2, DVec3, Grid, SurfaceMesh};

use crate::initial_grid::{triangle_at_vertex, validate};
use crate::point_location::{PlanarLocator, surface_point};
use crate::side_curve::three_sides;
use crate::{InitialGridError, TriangleLattice};

/// Builds the three-patch quad grid with `n` cells along each half side on `mesh`
/// (parameterized by `uv`) whose boundary is cut at `corners` (three boundary vertices in
/// loop order). The result has the shape of a [`TriangleLattice`]: `lattice` holds
/// `(patch * (n + 1) + i, j)` per node.
///
/// # Runtime
/// `O(n²)` located points, each found by walking from the previous one of its patch row.
///
/// # Errors
/// [`InitialGridError::TooFewLines`] for `n < 1`; [`InitialGridError::TooManyNodes`] when
/// `3 (n + 1)²` exceeds [`crate::InitialGridOptions::MAX_NODES`] (checked before any
/// allocation); [`InitialGridError::UvCountMismatch`];
/// [`InitialGridError::NonFiniteParameterization`].
pub fn three_patch_grid(
    mesh: &SurfaceMesh,
    uv: &[DVec2],
    corners: [u32; 3],
    n: usize,
) -> Result<TriangleLattice, InitialGridError> {
    three_patch_grid_with_progress(mesh, uv, corners, n, &mut |_, _| true)
}

/// [`three_patch_grid`] reporting progress: `progress(rows_done, rows_total)` after each of
/// the `3 (n + 1)` patch rows; returning `false` stops with [`InitialGridError::Cancelled`].
///
/// # Errors
/// As [`three_patch_grid`], and [`InitialGridError::Cancelled`].
pub fn three_patch_grid_with_progress(
    mesh: &SurfaceMesh,
    uv: &[DVec2],
    corners: [u32; 3],
    n: usize,
    progress: &mut dyn FnMut(usize, usize) -> bool,
) -> Result<TriangleLattice, InitialGridError> {
    build(mesh, uv, corners, n, false, progress)
}

/// The three patches, their points located by walking or (`global`, the tests' reference)
/// each by a global search.
fn build(
    mesh: &SurfaceMesh,
    uv: &[DVec2],
    corners: [u32; 3],
    n: usize,
    global: bool,
    progress: &mut dyn FnMut(usize, usize) -> bool,
) -> Result<TriangleLattice, InitialGridError> {
    if n < 1 {
        return Err(InitialGridError::TooFewLines { n, m: n });
    }
    validate(
        (n, n),
        n.checked_add(1)
            .and_then(|a| a.checked_mul(a))
            .and_then(|a| a.checked_mul(3)),
        None,
        (uv.len(), mesh.positions().len()),
        uv.iter().map(|p| p.is_finite()),
    )?;
    let sides = three_sides(mesh, uv, corners);
    // The point of side k at fraction f of its 3D length, in 3D and in the plane.
    let on_side = |k: usize, f: f64| sides[k].at_fraction(f);
    let locator = PlanarLocator::for_mesh(mesh, uv);
    // Each point walks on from the previous one located.
    let mut walk = locator.walker(triangle_at_vertex(mesh, corners[0]));
    let mut lift = |q: DVec2| -> DVec3 {
        let loc = if global {
            locator.locate(q)
        } else {
            walk.locate(q)
        };
        surface_point(mesh, loc.triangle as usize, loc.barycentric)
    };
    let corner_uv = [0, 1, 2].map(|k| on_side(k, 0.0).1);
    let mid = [0, 1, 2].map(|k| on_side(k, 0.5).1);
    let centre = (mid[0] + mid[1] + mid[2]) / 3.0;

    // Patch k at corner k: bottom along side k from the corner to its middle, left along side
    // k - 1 backwards from the corner to that side's middle, the other two straight in the
    // plane to the centre. Boundary nodes are exact side points; the rest Coons-blended.
    let mut nodes: Vec<DVec3> = Vec::new();
    let mut lattice: Vec<(u32, u32)> = Vec::new();
    let mut node_side: Vec<Option<u32>> = Vec::new();
    let mut plane: Vec<DVec2> = Vec::new();
    let mut merge: HashMap<(i64, i64), u32> = HashMap::new();
    let scale = (corner_uv[1] - corner_uv[0])
        .length()
        .max((corner_uv[2] - corner_uv[0]).length());
    let key = |q: DVec2| {
        let r = 1e-7 * scale;
        ((q.x / r).round() as i64, (q.y / r).round() as i64)
    };
    let mut ids = vec![vec![vec![0u32; n + 1]; n + 1]; 3];
    for k in 0..3 {
        let prev = (k + 2) % 3;
        let bottom = |s: f64| on_side(k, 0.5 * s);
        let left = |t: f64| on_side(prev, 1.0 - 0.5 * t);
        let (p00, p10, p01, p11) = (corner_uv[k], mid[k], mid[prev], centre);
        let top = |s: f64| p01.lerp(p11, s);
        let right = |t: f64| p10.lerp(p11, t);
        for j in 0..=n {
            for i in 0..=n {
                let (s, t) = (i as f64 / n as f64, j as f64 / n as f64);
                let (p, q, side) = if j == 0 {
                    let (p, q) = bottom(s);
                    (Some(p), q, Some(k as u32))
                } else if i == 0 {
                    let (p, q) = left(t);
                    (Some(p), q, Some(prev as u32))
                } else if i == n && j == n {
                    (None, centre, None)
                } else if i == n {
                    // Shared with the next patch's top: the same arithmetic, the same point.
                    (None, right(t), None)
                } else if j == n {
                    (None, top(s), None)
                } else {
                    let q =
                        bottom(s).1 * (1.0 - t) + top(s) * t + left(t).1 * (1.0 - s) + right(t) * s
                            - (p00 * (1.0 - s) * (1.0 - t)
                                + p10 * s * (1.0 - t)
                                + p01 * (1.0 - s) * t
                                + p11 * s * t);
                    (None, q, None)
                };
                let id = *merge.entry(key(q)).or_insert_with(|| {
                    nodes.push(p.unwrap_or_else(|| lift(q)));
                    plane.push(q);
                    lattice.push(((k * (n + 1) + i) as u32, j as u32));
                    node_side.push(side);
                    (nodes.len() - 1) as u32
                });
                ids[k][i][j] = id;
            }
            if !progress(k * (n + 1) + j + 1, 3 * (n + 1)) {
                return Err(InitialGridError::Cancelled);
            }
        }
    }
    let mut cells = Vec::with_capacity(3 * n * n);
    let mut lines = Vec::new();
    for id in &ids {
        let q = |i: usize, j: usize| plane[id[i][j] as usize];
        let flip = (q(1, 0) - q(0, 0)).perp_dot(q(0, 1) - q(0, 0)) < 0.0;
        for j in 0..n {
            for i in 0..n {
                let c = [id[i][j], id[i + 1][j], id[i + 1][j + 1], id[i][j + 1]];
                cells.push(Cell::Quad(if flip { [c[0], c[3], c[2], c[1]] } else { c }));
            }
        }
        for j in 1..n {
            for i in 1..n {
                lines.push([id[i - 1][j], id[i][j], id[i + 1][j]]);
                lines.push([id[i][j - 1], id[i][j], id[i][j + 1]]);
            }
        }
    }
    Ok(TriangleLattice {
        grid: Grid { nodes, cells },
        lattice,
        sides: sides.map(|s| s.xyz),
        node_side,
        corners: [ids[0][0][0], ids[1][0][0], ids[2][0][0]],
        lines,
    })
}

/// The M2 diagrid of a quad lattice (the three patches of [`three_patch_grid`]): its edges
/// are the quads' diagonals. A quad mesh of a disk is two-coloured by its edges; one class
/// (`keep_corner_class`: the class of the three corners, else the other one) is kept and
/// every other node is left out. Each left-out interior node becomes the cell of its
/// neighbours (a diamond for four, a triangle for the centre's three); a left-out outline
/// node's half-diamond is the triangle of its three neighbours, the outline edge joining its
/// two outline neighbours; a corner of the left-out class stays and closes its quarter
/// diamond with its two neighbours. Across the patch seams the diagonals run on unbroken, so
/// no seam shows and no corner is flat: the three corners keep their own angle, the centre
/// is the only singular node. Lines run along the diagonals through every kept interior node
/// with four quads. `lattice`, `node_side` and `corners` are carried over to the kept nodes.
///
/// # Runtime
/// `O(cells)`.
pub fn diagrid(quads: &TriangleLattice, keep_corner_class: bool) -> TriangleLattice {
    let count = quads.grid.nodes.len();
    // Per node, its wedges: (the next node, the previous node, the opposite node) of every
    // quad at it, counter-clockwise with the quad.
    let mut wedges: Vec<Vec<[u32; 3]>> = vec![Vec::new(); count];
    for c in &quads.grid.cells {
        if let Cell::Quad(q) = c {
            for k in 0..4 {
                wedges[q[k] as usize].push([q[(k + 1) % 4], q[(k + 3) % 4], q[(k + 2) % 4]]);
            }
        }
    }
    // Two-colour the nodes by their edges, from the first corner.
    let mut colour = vec![u8::MAX; count];
    let mut stack = vec![quads.corners[0]];
    colour[quads.corners[0] as usize] = 0;
    while let Some(v) = stack.pop() {
        for w in &wedges[v as usize] {
            for &u in &w[..2] {
                if colour[u as usize] == u8::MAX {
                    colour[u as usize] = 1 - colour[v as usize];
                    stack.push(u);
                }
            }
        }
    }
    let kept_colour = if keep_corner_class {
        colour[quads.corners[0] as usize]
    } else {
        1 - colour[quads.corners[0] as usize]
    };
    let is_corner = |v: u32| quads.corners.contains(&v);
    let keep = |v: u32| colour[v as usize] == kept_colour || is_corner(v);
    let boundary = quads.grid.boundary_nodes();
    // The wedges of a node chained counter-clockwise: each starts where the one before ends
    // (an outline node's chain starts at the wedge no other one ends at).
    let chain = |v: usize| -> Vec<[u32; 3]> {
        let w = &wedges[v];
        let first = w
            .iter()
            .position(|a| !w.iter().any(|b| b[1] == a[0]))
            .unwrap_or(0);
        let mut out = Vec::with_capacity(w.len());
        let mut at = w.get(first).copied();
        while let Some(a) = at {
            out.push(a);
            if out.len() == w.len() {
                break;
            }
            at = w.iter().find(|b| b[0] == a[1]).copied();
        }
        out
    };
    let mut new_index = vec![u32::MAX; count];
    let mut nodes = Vec::new();
    let mut lattice = Vec::new();
    let mut node_side = Vec::new();
    for v in 0..count {
        if keep(v as u32) {
            new_index[v] = nodes.len() as u32;
            nodes.push(quads.grid.nodes[v]);
            lattice.push(quads.lattice[v]);
            node_side.push(quads.node_side[v]);
        }
    }
    let id = |v: u32| new_index[v as usize];
    let mut cells = Vec::new();
    let mut lines = Vec::new();
    for v in 0..count {
        let ring = chain(v);
        if ring.is_empty() {
            continue;
        }
        if colour[v] != kept_colour {
            // The neighbours in turn: each wedge's next node, and an outline chain's end.
            let mut around: Vec<u32> = ring.iter().map(|w| id(w[0])).collect();
            if boundary[v] {
                around.push(id(ring[ring.len() - 1][1]));
            }
            if is_corner(v as u32) {
                // A kept corner of the left-out class: its quarter diamond.
                if let [a, b] = around[..] {
                    cells.push(Cell::Tri([id(v as u32), a, b]));
                }
                continue;
            }
            match around[..] {
                [a, b, c] => cells.push(Cell::Tri([a, b, c])),
                [a, b, c, d] => cells.push(Cell::Quad([a, b, c, d])),
                // Not in three patches; any other count is fanned into triangles.
                _ => {
                    for k in 1..around.len().saturating_sub(1) {
                        cells.push(Cell::Tri([around[0], around[k], around[k + 1]]));
                    }
                }
            }
        } else if !boundary[v] && ring.len() == 4 {
            let o: Vec<u32> = ring.iter().map(|w| id(w[2])).collect();
            lines.push([o[0], id(v as u32), o[2]]);
            lines.push([o[1], id(v as u32), o[3]]);
        }
    }
    TriangleLattice {
        grid: Grid { nodes, cells },
        lattice,
        sides: quads.sides.clone(),
        node_side,
        corners: quads.corners.map(id),
        lines,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_flat_triangle_splits_into_three_patches() {
        // An equilateral triangle of side 12 meshed 12 per side, parameterized by x, y.
        let (mesh, corners) = flat_triangle();
        let uv: Vec<DVec2> = mesh.positions().iter().map(|q| q.truncate()).collect();
        let g = three_patch_grid(&mesh, &uv, corners, 3).unwrap();
        // 3 patches of 3 x 3 quads; nodes: 3 * 16 minus the shared ones (3 curves of 4 nodes
        // each counted twice, the centre three times): 48 - 3 * 4 - ... = 37.
        assert_eq!(g.grid.cells.len(), 27);
        assert_eq!(g.grid.nodes.len(), 3 * 16 - 3 * 4 + 1);
        g.grid.check_invariants().unwrap();
        for c in &g.grid.cells {
            let v = c.nodes();
            let [p0, p1, p2] = [v[0], v[1], v[2]].map(|i| g.grid.nodes[i as usize]);
            assert!((p1 - p0).cross(p2 - p0).z > 0.0, "cells turn with the mesh");
        }
        // One interior node with three cells (the centre), all others four.
        let mut count = vec![0; g.grid.nodes.len()];
        for c in &g.grid.cells {
            for &v in c.nodes() {
                count[v as usize] += 1;
            }
        }
        let boundary = g.grid.boundary_nodes();
        let interior: Vec<usize> = (0..count.len())
            .filter(|&v| !boundary[v])
            .map(|v| count[v])
            .collect();
        assert_eq!(interior.iter().filter(|&&c| c == 3).count(), 1);
        assert!(interior.iter().all(|&c| c == 3 || c == 4));
        // The corners stay exact; 18 boundary nodes, each on its side.
        assert_eq!(
            g.grid.nodes[g.corners[1] as usize],
            DVec3::new(12.0, 0.0, 0.0)
        );
        assert_eq!(g.node_side.iter().filter(|s| s.is_some()).count(), 18);
    }

    #[test]
    fn the_diagrid_of_the_patches_covers_the_triangle_with_diamonds() {
        let (mesh, corners) = flat_triangle();
        let uv: Vec<DVec2> = mesh.positions().iter().map(|q| q.truncate()).collect();
        let area = |g: &Grid, c: &Cell| {
            let v = c.nodes();
            let p = |k: usize| g.nodes[v[k] as usize];
            (1..v.len() - 1)
                .map(|k| 0.5 * (p(k) - p(0)).cross(p(k + 1) - p(0)).z)
                .sum::<f64>()
        };
        let triangle = 36.0 * 3f64.sqrt();
        for n in 1..=6 {
            let quads = three_patch_grid(&mesh, &uv, corners, n).unwrap();
            for keep_corner_class in [false, true] {
                let what = format!("n {n}, keep the corners' class {keep_corner_class}");
                let g = diagrid(&quads, keep_corner_class);
                g.grid.check_invariants().unwrap();
                // Every cell turns with the mesh and together they cover the triangle once.
                assert!(
                    g.grid.cells.iter().all(|c| area(&g.grid, c) > 0.0),
                    "{what}"
                );
                let total: f64 = g.grid.cells.iter().map(|c| area(&g.grid, c)).sum();
                assert!(
                    (total - triangle).abs() < 1e-9 * triangle,
                    "{what}: {total}"
                );
                // Every outline node is on a side, the corners are kept and exact.
                let boundary = g.grid.boundary_nodes();
                for (v, &b) in boundary.iter().enumerate() {
                    assert!(!b || g.node_side[v].is_some(), "{what}: node {v}");
                }
                for k in 0..3 {
                    assert_eq!(
                        g.grid.nodes[g.corners[k] as usize],
                        quads.grid.nodes[quads.corners[k] as usize]
                    );
                }
                // Interior nodes are diagrid nodes of four cells, but for the centre when
                // it is kept (three); each has its two lines.
                let mut cells_at = vec![0; g.grid.nodes.len()];
                for c in &g.grid.cells {
                    for &v in c.nodes() {
                        cells_at[v as usize] += 1;
                    }
                }
                let interior: Vec<usize> = (0..cells_at.len()).filter(|&v| !boundary[v]).collect();
                let odd = interior.iter().filter(|&&v| cells_at[v] != 4).count();
                assert_eq!(odd, usize::from(keep_corner_class), "{what}");
                assert_eq!(g.lines.len(), 2 * (interior.len() - odd), "{what}");
                // Inside, diamonds; the left-out centre leaves one triangle of three.
                let inner_triangles = g
                    .grid
                    .cells
                    .iter()
                    .filter(|c| c.len() == 3 && c.nodes().iter().all(|&v| !boundary[v as usize]))
                    .count();
                assert_eq!(
                    inner_triangles,
                    usize::from(!keep_corner_class && n > 1),
                    "{what}"
                );
            }
        }
    }

    /// The flat equilateral triangle of side 12 meshed 12 per side, and its corners.
    fn flat_triangle() -> (SurfaceMesh, [u32; 3]) {
        let m = 12usize;
        let (a, b, c) = (
            DVec2::new(0.0, 0.0),
            DVec2::new(12.0, 0.0),
            DVec2::new(6.0, 6.0 * 3f64.sqrt()),
        );
        let mut idx = vec![vec![0u32; m + 1]; m + 1];
        let mut p = Vec::new();
        for j in 0..=m {
            for i in 0..=m - j {
                idx[i][j] = p.len() as u32;
                let q = a + (b - a) * (i as f64 / m as f64) + (c - a) * (j as f64 / m as f64);
                p.push(DVec3::new(q.x, q.y, 0.0));
            }
        }
        let mut t = Vec::new();
        for j in 0..m {
            for i in 0..m - j {
                t.push([idx[i][j], idx[i + 1][j], idx[i][j + 1]]);
                if i + j + 1 < m {
                    t.push([idx[i + 1][j], idx[i + 1][j + 1], idx[i][j + 1]]);
                }
            }
        }
        (
            SurfaceMesh::new(p, t).unwrap(),
            [idx[0][0], idx[m][0], idx[0][m]],
        )
    }

    /// [`flat_triangle`] with a curved parameterization so the Coons blend's bows matter.
    fn curved_triangle() -> (SurfaceMesh, Vec<DVec2>, [u32; 3]) {
        let (mesh, corners) = flat_triangle();
        let uv = mesh
            .positions()
            .iter()
            .map(|q| DVec2::new(q.x + 0.02 * q.y * q.y, q.y - 0.03 * q.x * (12.0 - q.x)))
            .collect();
        (mesh, uv, corners)
    }

    #[test]
    fn the_walk_gives_the_global_search_patches() {
        let (mesh, uv, corners) = curved_triangle();
        for n in [1, 3, 8] {
            let walked = three_patch_grid(&mesh, &uv, corners, n).unwrap();
            let searched = build(&mesh, &uv, corners, n, true, &mut |_, _| true).unwrap();
            assert_eq!(walked.lattice, searched.lattice);
            for (p, q) in walked.grid.nodes.iter().zip(&searched.grid.nodes) {
                assert!(p.distance(*q) < 1e-9 * 12.0, "{p} vs {q}");
            }
        }
    }

    #[test]
    fn huge_counts_progress_and_cancellation() {
        let (mesh, uv, corners) = curved_triangle();
        let limit = crate::InitialGridOptions::MAX_NODES;
        for n in [usize::MAX, usize::MAX / 2, usize::MAX / 3, 1 << 32, 1 << 12] {
            assert_eq!(
                three_patch_grid(&mesh, &uv, corners, n).unwrap_err(),
                InitialGridError::TooManyNodes { n, m: n, limit },
                "{n}"
            );
        }
        let mut calls = Vec::new();
        three_patch_grid_with_progress(&mesh, &uv, corners, 3, &mut |done, total| {
            calls.push((done, total));
            true
        })
        .unwrap();
        assert_eq!(calls, (1..=12).map(|j| (j, 12)).collect::<Vec<_>>());
        let e = three_patch_grid_with_progress(&mesh, &uv, corners, 3, &mut |d, _| d < 7);
        assert_eq!(e.unwrap_err(), InitialGridError::Cancelled);
    }
}
