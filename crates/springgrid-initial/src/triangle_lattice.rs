//! The initial grid of a three-sided surface for triangle patterns (paper 7.2, Figs. 20-21,
//! done another way): a triangular lattice of `N` divisions per side, whose three families of
//! lines run parallel to the three sides. Every interior node has six triangles and every
//! corner one, so nothing clusters at a corner (the paper's degenerate-edge grids do) and no
//! polylines need recombining.
//!
//! The sides are divided into `N` equal arc lengths; interior nodes sit where a transfinite
//! blend of the three sides puts them in the LSCM plane (explicit, `O(N²)`), and are mapped
//! back to 3D barycentrically; the relaxation that follows evens them out.

use springgrid_geometry::{Cell, DVec2, DVec3, Grid, Polyline, SurfaceMesh};

use crate::InitialGridError;
use crate::initial_grid::{triangle_at_vertex, validate};
use crate::point_location::{PlanarLocator, surface_point};
use crate::side_curve::three_sides;

/// A triangular lattice on a three-sided surface.
#[derive(Debug, Clone, PartialEq)]
pub struct TriangleLattice {
    /// The lattice triangles over its nodes, counter-clockwise like the mesh.
    pub grid: Grid,
    /// Per node, its lattice coordinates `(i, j)` (`i + j <= N`): `i` counts along side 0
    /// from corner 0, `j` along side 2 backwards from corner 0.
    pub lattice: Vec<(u32, u32)>,
    /// The three sides as 3D polylines, side `k` from corner `k` to corner `k + 1`.
    pub sides: [Polyline; 3],
    /// Per node, the side it lies on (a corner: the side it starts), or `None` inside.
    pub node_side: Vec<Option<u32>>,
    /// The three corner nodes.
    pub corners: [u32; 3],
    /// Lattice lines through interior nodes: triples `a v b` along each of the three
    /// directions, for the fairness springs.
    pub lines: Vec<[u32; 3]>,
}

/// Builds the lattice with `n` divisions per side on `mesh` (parameterized by `uv`) whose
/// boundary is cut at `corners` (three boundary vertices in loop order).
///
/// # Runtime
/// `O(N²)` blended points, each located by walking from the previous one of its lattice row.
///
/// # Errors
/// [`InitialGridError::TooFewLines`] for `n < 2`; [`InitialGridError::TooManyNodes`] when the
/// `(n + 1)(n + 2) / 2` nodes exceed [`crate::InitialGridOptions::MAX_NODES`] (checked before
/// any allocation); [`InitialGridError::UvCountMismatch`];
/// [`InitialGridError::NonFiniteParameterization`].
pub fn triangle_lattice(
    mesh: &SurfaceMesh,
    uv: &[DVec2],
    corners: [u32; 3],
    n: usize,
) -> Result<TriangleLattice, InitialGridError> {
    triangle_lattice_with_progress(mesh, uv, corners, n, &mut |_, _| true)
}

/// [`triangle_lattice`] reporting progress: `progress(rows_done, rows_total)` after each of
/// the `n + 1` lattice rows is located; returning `false` stops with
/// [`InitialGridError::Cancelled`].
///
/// # Errors
/// As [`triangle_lattice`], and [`InitialGridError::Cancelled`].
pub fn triangle_lattice_with_progress(
    mesh: &SurfaceMesh,
    uv: &[DVec2],
    corners: [u32; 3],
    n: usize,
    progress: &mut dyn FnMut(usize, usize) -> bool,
) -> Result<TriangleLattice, InitialGridError> {
    build(mesh, uv, corners, n, false, progress)
}

/// The lattice, its points located by walking or (`global`, the tests' reference) each by a
/// global search.
fn build(
    mesh: &SurfaceMesh,
    uv: &[DVec2],
    corners: [u32; 3],
    n: usize,
    global: bool,
    progress: &mut dyn FnMut(usize, usize) -> bool,
) -> Result<TriangleLattice, InitialGridError> {
    if n < 2 {
        return Err(InitialGridError::TooFewLines { n, m: n });
    }
    validate(
        (n, n),
        n.checked_add(1)
            .and_then(|a| a.checked_mul(n.checked_add(2)?))
            .map(|c| c / 2),
        None,
        (uv.len(), mesh.positions().len()),
        uv.iter().map(|p| p.is_finite()),
    )?;
    let sides = three_sides(mesh, uv, corners);
    let d = [0, 1, 2].map(|k| sides[k].divide(n));

    // Lattice (i, j) with i + j <= n: corner 0 at (0, 0), corner 1 at (n, 0), corner 2 at
    // (0, n). Side 0 is j = 0 (i up), side 1 is i + j = n (j up), side 2 is i = 0 (j down).
    let mut id = vec![vec![u32::MAX; n + 1]; n + 1];
    let mut lattice = Vec::new();
    for j in 0..=n {
        for i in 0..=n - j {
            id[i][j] = lattice.len() as u32;
            lattice.push((i as u32, j as u32));
        }
    }
    let count = lattice.len();
    let mut q = vec![DVec2::ZERO; count];
    let mut xyz = vec![DVec3::ZERO; count];
    let mut fixed = vec![false; count];
    let mut node_side = vec![None; count];
    let mut set = |i: usize, j: usize, side: u32, (p, u): (DVec3, DVec2)| {
        let v = id[i][j] as usize;
        q[v] = u;
        xyz[v] = p;
        fixed[v] = true;
        node_side[v].get_or_insert(side);
    };
    for t in 0..=n {
        set(t, 0, 0, d[0][t]);
        set(n - t, t, 1, d[1][t]);
        set(0, n - t, 2, d[2][t]);
    }
    // Inside, a transfinite blend of the three sides: the corners' barycentric interpolation
    // plus each side's bow from its chord, weighted to vanish on the other two sides.
    // Side k runs from corner k to k + 1; node (i, j) has barycentric (1 - a - b, a, b).
    let corner = [
        q[id[0][0] as usize],
        q[id[n][0] as usize],
        q[id[0][n] as usize],
    ];
    for (v, &(i, j)) in lattice.iter().enumerate() {
        if fixed[v] {
            continue;
        }
        let (a, b) = (i as f64 / n as f64, j as f64 / n as f64);
        let w = [1.0 - a - b, a, b];
        let mut p = corner[0] * w[0] + corner[1] * w[1] + corner[2] * w[2];
        for k in 0..3 {
            let (wk, wk1) = (w[k], w[(k + 1) % 3]);
            if wk + wk1 <= 0.0 {
                continue;
            }
            let t = wk1 / (wk + wk1);
            let bow = sides[k].uv_at(t) - corner[k].lerp(corner[(k + 1) % 3], t);
            p += bow * (1.0 - w[(k + 2) % 3]);
        }
        q[v] = p;
    }
    // Row by row (the lattice's order), each point walking from the previous one; each row
    // from the start of the row before.
    let locator = PlanarLocator::for_mesh(mesh, uv);
    let mut row_start = triangle_at_vertex(mesh, corners[0]);
    let mut walk = locator.walker(row_start);
    for v in 0..count {
        let j = lattice[v].1 as usize;
        if lattice[v].0 == 0 {
            walk.restart(row_start);
        }
        if !fixed[v] {
            let loc = if global {
                locator.locate(q[v])
            } else {
                walk.locate(q[v])
            };
            if lattice[v].0 == 1 {
                row_start = loc.triangle;
            }
            xyz[v] = surface_point(mesh, loc.triangle as usize, loc.barycentric);
        }
        let row_done = v + 1 == count || lattice[v + 1].1 as usize != j;
        if row_done && !progress(j + 1, n + 1) {
            return Err(InitialGridError::Cancelled);
        }
    }
    // Cells, oriented like the plane map (which LSCM keeps counter-clockwise).
    let mut cells = Vec::with_capacity(n * n);
    let ccw = |a: u32, b: u32, c: u32| {
        let (a, b, c) = (q[a as usize], q[b as usize], q[c as usize]);
        (b - a).perp_dot(c - a) > 0.0
    };
    let flip = !ccw(id[0][0], id[1][0], id[0][1]);
    let mut push = |a: u32, b: u32, c: u32| {
        cells.push(if flip {
            Cell::Tri([a, c, b])
        } else {
            Cell::Tri([a, b, c])
        });
    };
    for j in 0..n {
        for i in 0..n - j {
            push(id[i][j], id[i + 1][j], id[i][j + 1]);
            if i + j + 1 < n {
                push(id[i + 1][j], id[i + 1][j + 1], id[i][j + 1]);
            }
        }
    }
    let mut lines = Vec::new();
    for (v, &(i, j)) in lattice.iter().enumerate() {
        let (i, j) = (i as usize, j as usize);
        if node_side[v].is_some() {
            continue;
        }
        let v = v as u32;
        lines.push([id[i - 1][j], v, id[i + 1][j]]);
        lines.push([id[i][j - 1], v, id[i][j + 1]]);
        lines.push([id[i + 1][j - 1], v, id[i - 1][j + 1]]);
    }
    Ok(TriangleLattice {
        grid: Grid { nodes: xyz, cells },
        lattice,
        sides: sides.map(|s| s.xyz),
        node_side,
        corners: [id[0][0], id[n][0], id[0][n]],
        lines,
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::InitialGridOptions;

    /// A flat equilateral triangle of side 10 meshed 12 per side, parameterized by x, y.
    fn triangle() -> (SurfaceMesh, Vec<DVec2>, [u32; 3]) {
        let n = 12usize;
        let (a, b, c) = (
            DVec2::new(0.0, 0.0),
            DVec2::new(10.0, 0.0),
            DVec2::new(5.0, 5.0 * 3f64.sqrt()),
        );
        let mut idx = vec![vec![0u32; n + 1]; n + 1];
        let mut p = Vec::new();
        for j in 0..=n {
            for i in 0..=n - j {
                idx[i][j] = p.len() as u32;
                let q = a + (b - a) * (i as f64 / n as f64) + (c - a) * (j as f64 / n as f64);
                p.push(DVec3::new(q.x, q.y, 0.0));
            }
        }
        let mut t = Vec::new();
        for j in 0..n {
            for i in 0..n - j {
                t.push([idx[i][j], idx[i + 1][j], idx[i][j + 1]]);
                if i + j + 1 < n {
                    t.push([idx[i + 1][j], idx[i + 1][j + 1], idx[i][j + 1]]);
                }
            }
        }
        let uv = p.iter().map(|q| q.truncate()).collect();
        let mesh = SurfaceMesh::new(p, t).unwrap();
        (mesh, uv, [idx[0][0], idx[n][0], idx[0][n]])
    }

    #[test]
    fn an_equilateral_triangle_gives_the_equilateral_lattice() {
        let (mesh, uv, corners) = triangle();
        let l = triangle_lattice(&mesh, &uv, corners, 5).unwrap();
        assert_eq!(l.grid.nodes.len(), 21);
        assert_eq!(l.grid.cells.len(), 25);
        l.grid.check_invariants().unwrap();
        // Every edge is 2 long: the lattice is exactly equilateral.
        for (a, b) in l.grid.edges() {
            let d = l.grid.nodes[a as usize].distance(l.grid.nodes[b as usize]);
            assert!((d - 2.0).abs() < 1e-6, "{a}-{b}: {d}");
        }
        // Counter-clockwise like the mesh (+z).
        for c in &l.grid.cells {
            let v = c.nodes();
            let [a, b, c] = [v[0], v[1], v[2]].map(|i| l.grid.nodes[i as usize]);
            assert!((b - a).cross(c - a).z > 0.0);
        }
        assert_eq!(l.node_side.iter().filter(|s| s.is_some()).count(), 15);
        // Three lines through each of the 6 interior nodes.
        assert_eq!(l.lines.len(), 18);
        assert_eq!(
            l.grid.nodes[l.corners[1] as usize],
            DVec3::new(10.0, 0.0, 0.0)
        );
    }

    #[test]
    fn too_few_divisions() {
        let (mesh, uv, corners) = triangle();
        assert!(matches!(
            triangle_lattice(&mesh, &uv, corners, 1),
            Err(InitialGridError::TooFewLines { .. })
        ));
    }

    #[test]
    fn the_walk_gives_the_global_search_lattice() {
        let (mesh, uv, corners) = triangle();
        // A curved parameterization, so the blend's bows matter.
        let uv: Vec<DVec2> = uv
            .iter()
            .map(|p| DVec2::new(p.x + 0.02 * p.y * p.y, p.y - 0.03 * p.x * (10.0 - p.x)))
            .collect();
        for n in [2, 5, 17] {
            let walked = triangle_lattice(&mesh, &uv, corners, n).unwrap();
            let searched = build(&mesh, &uv, corners, n, true, &mut |_, _| true).unwrap();
            assert_eq!(walked.lattice, searched.lattice);
            for (p, q) in walked.grid.nodes.iter().zip(&searched.grid.nodes) {
                assert!(p.distance(*q) < 1e-9 * 10.0, "{p} vs {q}");
            }
        }
    }

    #[test]
    fn huge_counts_progress_and_cancellation() {
        let (mesh, uv, corners) = triangle();
        let limit = InitialGridOptions::MAX_NODES;
        for n in [usize::MAX, usize::MAX - 1, usize::MAX / 2, 1 << 40, 1 << 13] {
            assert_eq!(
                triangle_lattice(&mesh, &uv, corners, n).unwrap_err(),
                InitialGridError::TooManyNodes { n, m: n, limit },
                "{n}"
            );
        }
        let mut calls = Vec::new();
        triangle_lattice_with_progress(&mesh, &uv, corners, 5, &mut |done, total| {
            calls.push((done, total));
            true
        })
        .unwrap();
        assert_eq!(calls, (1..=6).map(|j| (j, 6)).collect::<Vec<_>>());
        let e = triangle_lattice_with_progress(&mesh, &uv, corners, 5, &mut |d, _| d < 2);
        assert_eq!(e.unwrap_err(), InitialGridError::Cancelled);
    }
}
