//! The invariant checker every integration test calls after the pipeline.

use springgrid::geometry::{Polyline, SurfaceIndex, tolerance};
use springgrid::{GridResult, SurfaceMesh};

/// Checks what must hold of every generated grid: structure, every node on the surface,
/// boundary nodes on their own side, corners on the corners, no flipped cell against the
/// surface normal, and one valence inside.
pub fn check(mesh: &SurfaceMesh, r: &GridResult) {
    r.grid.check_invariants().unwrap();
    let l = r.quality.edge_length_mean.unwrap();
    let tol = tolerance::ON_SURFACE_RELATIVE * l;
    let index = SurfaceIndex::new(mesh);
    for (i, p) in r.grid.nodes.iter().enumerate() {
        let d = index.closest_point_exact(*p).distance_squared.sqrt();
        assert!(d <= tol, "node {i} is {d} off the surface");
    }
    let (rows, cols) = (r.initial.nodes.rows as u32, r.initial.nodes.cols as u32);
    let side_of = |(row, col): (u32, u32)| -> Option<&Polyline> {
        if row == 0 {
            Some(&r.initial.sides[0])
        } else if row == rows - 1 {
            Some(&r.initial.sides[2])
        } else if col == 0 {
            Some(&r.initial.sides[3])
        } else if col == cols - 1 {
            Some(&r.initial.sides[1])
        } else {
            None
        }
    };
    for (i, &rc) in r.matrix_node.iter().enumerate() {
        if let Some(side) = side_of(rc) {
            let (q, _) = side.closest_point(r.grid.nodes[i]);
            assert!(
                q.distance(r.grid.nodes[i]) <= tol,
                "boundary node {i} at {rc:?} is off its side"
            );
        }
        let corner = (rc.0 == 0 || rc.0 == rows - 1) && (rc.1 == 0 || rc.1 == cols - 1);
        if corner {
            let want = r.initial.nodes.at(rc.0 as usize, rc.1 as usize);
            assert!(
                r.grid.nodes[i].distance(want) <= 1e-12,
                "corner node {i} moved"
            );
        }
    }
    assert_eq!(flipped_cells(mesh, &index, &r.grid), 0, "flipped cells");
    assert_eq!(r.quality.singular_vertices, 0, "singular interior vertices");
}

/// Cells whose normal points against the surface's (a fold or an overlap): for a quad, either
/// of its two triangles.
pub fn flipped_cells(mesh: &SurfaceMesh, index: &SurfaceIndex, grid: &springgrid::Grid) -> usize {
    let mut flipped = 0;
    for cell in &grid.cells {
        let v = cell.nodes();
        let p: Vec<_> = v.iter().map(|&k| grid.nodes[k as usize]).collect();
        let centre = p.iter().copied().sum::<springgrid::DVec3>() / p.len() as f64;
        let hit = index.closest_point_exact(centre);
        let [a, b, c] = mesh.triangle_points(hit.triangle as usize);
        let surface_normal = (b - a).cross(c - a);
        let n = p.len();
        let bad = (0..n).step_by(2).any(|k| {
            let (x, y, z) = (p[k], p[(k + 1) % n], p[(k + 2) % n]);
            (y - x).cross(z - x).dot(surface_normal) <= 0.0
        });
        flipped += usize::from(bad);
    }
    flipped
}
