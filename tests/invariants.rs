//! The invariant checker every integration test calls after the pipeline.

use springgrid::geometry::{Polyline, SurfaceIndex, tolerance};
use springgrid::{GridResult, SurfaceMesh};

/// Checks what must hold of every generated grid: structure, every node on the surface,
/// boundary nodes on their own side, corners on the corners, no flipped cell against the
/// surface normal, and one valence inside.
pub fn check(mesh: &SurfaceMesh, r: &GridResult) {
    check_without_valence(mesh, r);
    assert_eq!(r.quality.singular_vertices, 0, "singular interior vertices");
}

/// [`check`] without the valence condition: a trimmed grid's cut corners leave irregular
/// vertices next to the trim, and three quad patches meet at a valence-3 centre.
pub fn check_without_valence(mesh: &SurfaceMesh, r: &GridResult) {
    r.grid.check_invariants().unwrap();
    let l = r.quality.edge_length_mean.unwrap();
    let tol = tolerance::ON_SURFACE_RELATIVE * l;
    let index = SurfaceIndex::new(mesh);
    for (i, p) in r.grid.nodes.iter().enumerate() {
        let d = index.closest_point_exact(*p).distance_squared.sqrt();
        assert!(d <= tol, "node {i} is {d} off the surface");
    }
    for (i, c) in r.constraints.node_curve.iter().enumerate() {
        if let Some(c) = c {
            let curve: &Polyline = &r.curves[*c as usize];
            let (q, _) = curve.closest_point(r.grid.nodes[i]);
            assert!(
                q.distance(r.grid.nodes[i]) <= tol,
                "boundary node {i} at {:?} is off its curve {c}",
                r.matrix_node[i]
            );
        }
    }
    // Every grid boundary node is held on a curve.
    for (i, b) in r.grid.boundary_nodes().into_iter().enumerate() {
        assert!(
            !b || r.constraints.node_curve[i].is_some(),
            "boundary node {i} is free"
        );
    }
    for p in &r.constraints.points {
        assert!(
            r.grid.nodes[p.node as usize].distance(p.target) <= 1e-9,
            "node {} is off its point",
            p.node
        );
    }
    assert_eq!(flipped_cells(mesh, &index, &r.grid), 0, "flipped cells");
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

/// Mean δ of the Sun Valley's plain mapping grid with `cols` nodes around and the mean edge
/// length `l`, in the more fluent of its two triangle patterns: the paper's Table 3 reference.
pub fn sun_valley_mapping_delta(cols: usize, l: f64) -> f64 {
    [springgrid::Pattern::M3, springgrid::Pattern::M4]
        .map(|p| {
            let g = springgrid::Example::SunValley.mapping_grid(p, cols, l);
            springgrid::quality::evaluate(&g).delta_mean.unwrap()
        })
        .into_iter()
        .fold(f64::INFINITY, f64::min)
}
