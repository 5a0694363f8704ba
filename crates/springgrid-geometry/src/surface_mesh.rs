//! The triangle mesh that stands for the architect's surface (paper section 5.1, "surface
//! discretization"), validated once on construction.

use std::fmt;

use glam::DVec3;
use serde::{Deserialize, Serialize};

use crate::tolerance;

/// What is wrong with a surface mesh, and how to fix it.
#[derive(Debug, Clone, PartialEq)]
pub enum SurfaceError {
    /// The mesh has no vertices or no triangles.
    Empty,
    /// A coordinate is NaN or infinite.
    NonFiniteCoordinate { vertex: usize },
    /// A triangle names a vertex that does not exist.
    IndexOutOfRange {
        triangle: usize,
        vertex: u32,
        vertex_count: usize,
    },
    /// A triangle names the same vertex twice.
    RepeatedVertex { triangle: usize },
    /// A triangle has (almost) zero area.
    DegenerateTriangle { triangle: usize, area: f64 },
    /// An edge is shared by more than two triangles.
    NonManifoldEdge { a: u32, b: u32, triangles: usize },
    /// Two triangles traverse their shared edge in the same direction.
    InconsistentOrientation { a: u32, b: u32 },
    /// A vertex where two boundary loops touch (a "bow tie").
    NonManifoldVertex { vertex: u32 },
    /// The triangles fall apart into several pieces.
    SeveralComponents { count: usize },
    /// The mesh is closed: it has no boundary loop at all.
    NoBoundary,
}

impl fmt::Display for SurfaceError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Self::Empty => write!(f, "the surface mesh is empty: give at least one triangle"),
            Self::NonFiniteCoordinate { vertex } => write!(
                f,
                "vertex {vertex} has a NaN or infinite coordinate: fix or remove that vertex"
            ),
            Self::IndexOutOfRange {
                triangle,
                vertex,
                vertex_count,
            } => write!(
                f,
                "triangle {triangle} names vertex {vertex}, but the mesh has only {vertex_count} vertices"
            ),
            Self::RepeatedVertex { triangle } => write!(
                f,
                "triangle {triangle} names the same vertex twice: remove it or weld the mesh again"
            ),
            Self::DegenerateTriangle { triangle, area } => write!(
                f,
                "triangle {triangle} is degenerate (area {area:.3e}): remesh the surface or collapse that sliver"
            ),
            Self::NonManifoldEdge { a, b, triangles } => write!(
                f,
                "the edge between vertices {a} and {b} is non-manifold (shared by {triangles} triangles): \
                 a surface edge may belong to at most two triangles"
            ),
            Self::InconsistentOrientation { a, b } => write!(
                f,
                "the triangles on either side of the edge {a}-{b} are oriented inconsistently: unify the mesh normals"
            ),
            Self::NonManifoldVertex { vertex } => write!(
                f,
                "vertex {vertex} is non-manifold (two boundary loops touch there): split or weld the mesh there"
            ),
            Self::SeveralComponents { count } => write!(
                f,
                "the surface mesh has {count} separate components: give one connected surface at a time"
            ),
            Self::NoBoundary => write!(
                f,
                "the surface mesh is closed (it has no boundary loop): a grid shell needs an open surface"
            ),
        }
    }
}

impl std::error::Error for SurfaceError {}

/// A validated, consistently oriented, connected triangle mesh with at least one boundary loop.
///
/// Shapes: `positions` is `#V` points in model units (metres in the examples), `triangles` is
/// `#F` index triples into it. Construction costs `O(F log F)`.
#[derive(Debug, Clone, Serialize, Deserialize)]
pub struct SurfaceMesh {
    positions: Vec<DVec3>,
    triangles: Vec<[u32; 3]>,
    /// For each triangle and each of its edges `(t[k], t[k+1])`, the neighbouring triangle, or
    /// `u32::MAX` on the boundary.
    neighbours: Vec<[u32; 3]>,
    /// Boundary loops, each oriented as its triangles (counter-clockwise seen from the normal).
    boundary_loops: Vec<Vec<u32>>,
    mean_edge: f64,
}

/// Sentinel for "no neighbour" in [`SurfaceMesh::neighbours`].
pub const NO_NEIGHBOUR: u32 = u32::MAX;

impl SurfaceMesh {
    /// Validates and builds a surface mesh.
    ///
    /// # Errors
    /// Every variant of [`SurfaceError`]; the first problem found is reported.
    pub fn new(positions: Vec<DVec3>, triangles: Vec<[u32; 3]>) -> Result<Self, SurfaceError> {
        if positions.is_empty() || triangles.is_empty() {
            return Err(SurfaceError::Empty);
        }
        if let Some(vertex) = positions.iter().position(|p| !p.is_finite()) {
            return Err(SurfaceError::NonFiniteCoordinate { vertex });
        }
        let vertex_count = positions.len();
        for (t, tri) in triangles.iter().enumerate() {
            for &v in tri {
                if v as usize >= vertex_count {
                    return Err(SurfaceError::IndexOutOfRange {
                        triangle: t,
                        vertex: v,
                        vertex_count,
                    });
                }
            }
            if tri[0] == tri[1] || tri[1] == tri[2] || tri[0] == tri[2] {
                return Err(SurfaceError::RepeatedVertex { triangle: t });
            }
        }
        // Lengths and areas on the points scaled by a power of two (exact) that brings the
        // largest coordinate near 1: a squared length underflows below about 1e-154 and
        // overflows above 1e154, so a mesh at 1e-90 had zero-area triangles and one at 1e200
        // infinite ones. The check is relative, so the scale does not change its answer.
        let factor = unit_factor(&positions);
        let at = |v: u32| positions[v as usize] * factor;
        let mut edge_sum = 0.0;
        for tri in &triangles {
            for k in 0..3 {
                edge_sum += at(tri[k]).distance(at(tri[(k + 1) % 3]));
            }
        }
        let mean_edge_scaled = edge_sum / (3 * triangles.len()) as f64;
        let mean_edge = mean_edge_scaled / factor;
        let min_area = tolerance::DEGENERATE_AREA_RELATIVE * mean_edge_scaled * mean_edge_scaled;
        for (t, tri) in triangles.iter().enumerate() {
            let area = triangle_area(at(tri[0]), at(tri[1]), at(tri[2]));
            if area.is_nan() || area <= min_area {
                return Err(SurfaceError::DegenerateTriangle {
                    triangle: t,
                    area: area / factor / factor,
                });
            }
        }
        let neighbours = build_neighbours(&triangles)?;
        let components = count_components(&neighbours);
        if components > 1 {
            return Err(SurfaceError::SeveralComponents { count: components });
        }
        let boundary_loops = build_boundary_loops(&triangles, &neighbours, vertex_count)?;
        if boundary_loops.is_empty() {
            return Err(SurfaceError::NoBoundary);
        }
        Ok(Self {
            positions,
            triangles,
            neighbours,
            boundary_loops,
            mean_edge,
        })
    }

    /// Vertex positions, `#V` points.
    pub fn positions(&self) -> &[DVec3] {
        &self.positions
    }

    /// Triangles, `#F` counter-clockwise index triples.
    pub fn triangles(&self) -> &[[u32; 3]] {
        &self.triangles
    }

    /// Per triangle, the neighbour across edge `(t[k], t[k+1])` or [`NO_NEIGHBOUR`].
    pub fn neighbours(&self) -> &[[u32; 3]] {
        &self.neighbours
    }

    /// The boundary loops, each a closed chain of vertex indices (first vertex not repeated),
    /// counter-clockwise around the surface seen from its normal side; longest first.
    pub fn boundary_loops(&self) -> &[Vec<u32>] {
        &self.boundary_loops
    }

    /// Length of boundary loop `k` of [`SurfaceMesh::boundary_loops`], closed (model units).
    pub fn loop_length(&self, k: usize) -> f64 {
        let l = &self.boundary_loops[k];
        (0..l.len())
            .map(|i| {
                self.positions[l[i] as usize]
                    .distance(self.positions[l[(i + 1) % l.len()] as usize])
            })
            .sum()
    }

    /// Mean edge length of the triangles (each interior edge counted twice).
    pub fn mean_edge(&self) -> f64 {
        self.mean_edge
    }

    /// The three corner points of triangle `t`.
    pub fn triangle_points(&self, t: usize) -> [DVec3; 3] {
        let [a, b, c] = self.triangles[t];
        [
            self.positions[a as usize],
            self.positions[b as usize],
            self.positions[c as usize],
        ]
    }

    /// Total area of the surface.
    pub fn area(&self) -> f64 {
        (0..self.triangles.len())
            .map(|t| {
                let [a, b, c] = self.triangle_points(t);
                triangle_area(a, b, c)
            })
            .sum()
    }

    /// Sum of the triangle angles at each vertex, `#V` radians (`2π` at a flat interior
    /// vertex, `π` at a straight boundary point, `π/2` at a square corner).
    pub fn angle_sums(&self) -> Vec<f64> {
        let mut sums = vec![0.0; self.positions.len()];
        for tri in &self.triangles {
            for k in 0..3 {
                let p = self.positions[tri[k] as usize];
                let a = self.positions[tri[(k + 1) % 3] as usize] - p;
                let b = self.positions[tri[(k + 2) % 3] as usize] - p;
                sums[tri[k] as usize] += a.angle_between(b);
            }
        }
        sums
    }

    /// Axis-aligned bounds `(min, max)` of the vertices.
    pub fn bounds(&self) -> (DVec3, DVec3) {
        let mut lo = DVec3::splat(f64::INFINITY);
        let mut hi = DVec3::splat(f64::NEG_INFINITY);
        for &p in &self.positions {
            lo = lo.min(p);
            hi = hi.max(p);
        }
        (lo, hi)
    }
}

/// The power of two that brings the largest finite coordinate of `points` into `[1, 2)`
/// (1 for none).
fn unit_factor(points: &[DVec3]) -> f64 {
    crate::largest_exponent(points).map_or(1.0, |e| crate::power_of_two(-e))
}

/// Area of the triangle `abc`.
pub fn triangle_area(a: DVec3, b: DVec3, c: DVec3) -> f64 {
    0.5 * (b - a).cross(c - a).length()
}

fn build_neighbours(triangles: &[[u32; 3]]) -> Result<Vec<[u32; 3]>, SurfaceError> {
    // Half-edges sorted by their undirected key: equal keys are the sides of one edge.
    let mut half: Vec<(u64, u32, u8, bool)> = Vec::with_capacity(triangles.len() * 3);
    for (t, tri) in triangles.iter().enumerate() {
        for k in 0..3 {
            let (a, b) = (tri[k], tri[(k + 1) % 3]);
            let (lo, hi, forward) = if a < b { (a, b, true) } else { (b, a, false) };
            half.push((((lo as u64) << 32) | hi as u64, t as u32, k as u8, forward));
        }
    }
    half.sort_unstable_by_key(|h| h.0);
    let mut neighbours = vec![[NO_NEIGHBOUR; 3]; triangles.len()];
    let mut i = 0;
    while i < half.len() {
        let mut j = i + 1;
        while j < half.len() && half[j].0 == half[i].0 {
            j += 1;
        }
        let (a, b) = ((half[i].0 >> 32) as u32, half[i].0 as u32);
        match j - i {
            1 => {}
            2 => {
                if half[i].3 == half[i + 1].3 {
                    return Err(SurfaceError::InconsistentOrientation { a, b });
                }
                let (t0, k0) = (half[i].1, half[i].2);
                let (t1, k1) = (half[i + 1].1, half[i + 1].2);
                neighbours[t0 as usize][k0 as usize] = t1;
                neighbours[t1 as usize][k1 as usize] = t0;
            }
            n => return Err(SurfaceError::NonManifoldEdge { a, b, triangles: n }),
        }
        i = j;
    }
    Ok(neighbours)
}

fn count_components(neighbours: &[[u32; 3]]) -> usize {
    let mut seen = vec![false; neighbours.len()];
    let mut count = 0;
    let mut stack = Vec::new();
    for start in 0..neighbours.len() {
        if seen[start] {
            continue;
        }
        count += 1;
        seen[start] = true;
        stack.push(start);
        while let Some(t) = stack.pop() {
            for &n in &neighbours[t] {
                if n != NO_NEIGHBOUR && !seen[n as usize] {
                    seen[n as usize] = true;
                    stack.push(n as usize);
                }
            }
        }
    }
    count
}

fn build_boundary_loops(
    triangles: &[[u32; 3]],
    neighbours: &[[u32; 3]],
    vertex_count: usize,
) -> Result<Vec<Vec<u32>>, SurfaceError> {
    let mut next = vec![u32::MAX; vertex_count];
    let mut boundary_edges = 0usize;
    for (t, tri) in triangles.iter().enumerate() {
        for k in 0..3 {
            if neighbours[t][k] == NO_NEIGHBOUR {
                let (a, b) = (tri[k], tri[(k + 1) % 3]);
                if next[a as usize] != u32::MAX {
                    return Err(SurfaceError::NonManifoldVertex { vertex: a });
                }
                next[a as usize] = b;
                boundary_edges += 1;
            }
        }
    }
    let mut visited = vec![false; vertex_count];
    let mut loops = Vec::new();
    let mut walked = 0usize;
    for start in 0..vertex_count {
        if next[start] == u32::MAX || visited[start] {
            continue;
        }
        let mut lp = Vec::new();
        let mut v = start as u32;
        while !visited[v as usize] {
            visited[v as usize] = true;
            lp.push(v);
            v = next[v as usize];
            if v == u32::MAX {
                return Err(SurfaceError::NonManifoldVertex {
                    vertex: *lp.last().unwrap_or(&0),
                });
            }
        }
        if v as usize != start {
            return Err(SurfaceError::NonManifoldVertex { vertex: v });
        }
        walked += lp.len();
        loops.push(lp);
    }
    debug_assert_eq!(walked, boundary_edges);
    loops.sort_by_key(|l| std::cmp::Reverse(l.len()));
    Ok(loops)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn square(n: usize) -> (Vec<DVec3>, Vec<[u32; 3]>) {
        let mut p = Vec::new();
        for j in 0..=n {
            for i in 0..=n {
                p.push(DVec3::new(i as f64, j as f64, 0.0));
            }
        }
        let mut t = Vec::new();
        let w = (n + 1) as u32;
        for j in 0..n as u32 {
            for i in 0..n as u32 {
                let a = j * w + i;
                t.push([a, a + 1, a + w + 1]);
                t.push([a, a + w + 1, a + w]);
            }
        }
        (p, t)
    }

    #[test]
    fn validation_is_the_same_at_any_scale() {
        let quad = |s: f64| {
            let p = vec![
                DVec3::new(0.0, 0.0, 0.0),
                DVec3::new(s, 0.0, 0.0),
                DVec3::new(s, s, 0.0),
                DVec3::new(0.0, s, 0.0),
            ];
            SurfaceMesh::new(p, vec![[0, 1, 2], [0, 2, 3]])
        };
        for s in [1e-300, 1e-150, 1e-77, 1.0, 1e150, 1e250] {
            assert!(quad(s).is_ok(), "{s}: {:?}", quad(s).err());
        }
        // A sliver is degenerate at every scale.
        for s in [1e-150, 1.0, 1e250] {
            let p = vec![
                DVec3::new(0.0, 0.0, 0.0),
                DVec3::new(s, 0.0, 0.0),
                DVec3::new(0.5 * s, 1e-14 * s, 0.0),
            ];
            let e = SurfaceMesh::new(p, vec![[0, 1, 2]]).unwrap_err();
            assert!(
                matches!(e, SurfaceError::DegenerateTriangle { .. }),
                "{s}: {e}"
            );
        }
    }

    #[test]
    fn square_has_one_ccw_loop() {
        let (p, t) = square(4);
        let m = SurfaceMesh::new(p, t).unwrap();
        assert_eq!(m.boundary_loops().len(), 1);
        assert_eq!(m.boundary_loops()[0].len(), 16);
        // Counter-clockwise: signed area of the loop in the plane is positive.
        let lp = &m.boundary_loops()[0];
        let mut area = 0.0;
        for k in 0..lp.len() {
            let a = m.positions()[lp[k] as usize];
            let b = m.positions()[lp[(k + 1) % lp.len()] as usize];
            area += a.x * b.y - b.x * a.y;
        }
        assert!((area * 0.5 - 16.0).abs() < 1e-12);
        assert!((m.area() - 16.0).abs() < 1e-12);
    }

    #[test]
    fn rejects_nan() {
        let (mut p, t) = square(2);
        p[3].y = f64::NAN;
        assert_eq!(
            SurfaceMesh::new(p, t).unwrap_err(),
            SurfaceError::NonFiniteCoordinate { vertex: 3 }
        );
    }

    #[test]
    fn rejects_out_of_range_and_repeated() {
        let (p, mut t) = square(2);
        t[1][2] = 99;
        assert!(matches!(
            SurfaceMesh::new(p.clone(), t),
            Err(SurfaceError::IndexOutOfRange {
                triangle: 1,
                vertex: 99,
                ..
            })
        ));
        let (_, mut t) = square(2);
        t[0] = [0, 0, 1];
        assert_eq!(
            SurfaceMesh::new(p, t).unwrap_err(),
            SurfaceError::RepeatedVertex { triangle: 0 }
        );
    }

    #[test]
    fn rejects_degenerate() {
        let (mut p, t) = square(2);
        // Collapse vertex 4 (centre) onto the segment 0-8 diagonal makes triangles 0 and 1 slivers.
        p[1] = DVec3::new(0.5, 0.0, 0.0);
        p[4] = DVec3::new(0.5, 0.0, 0.0);
        let err = SurfaceMesh::new(p, t).unwrap_err();
        assert!(
            matches!(err, SurfaceError::DegenerateTriangle { .. }),
            "{err}"
        );
    }

    /// The fuzz find (springgrid-fuzz): a mesh at 1e-90 was refused as degenerate (its
    /// squared lengths underflowed to 0) and one at 1e300 as "area NaN". The check is
    /// relative, so both now pass as at unit size, and a sliver is refused at every scale.
    #[test]
    fn test_surface_fuzz_1_degeneracy_is_scale_free() {
        let (p, t) = square(3);
        let unit = SurfaceMesh::new(p.clone(), t.clone()).unwrap();
        for s in [1e-90, 1e-150, 1e-300, 1e200, 1e300] {
            let m = SurfaceMesh::new(p.iter().map(|&q| q * s).collect(), t.clone())
                .unwrap_or_else(|e| panic!("scale {s:e}: {e}"));
            assert!(
                (m.mean_edge() / s / unit.mean_edge() - 1.0).abs() < 1e-12,
                "{s:e}"
            );
        }
        let (mut p, t) = square(2);
        p[1] = DVec3::new(0.5, 0.0, 0.0);
        p[4] = DVec3::new(0.5, 0.0, 0.0);
        for s in [1e-90, 1e300] {
            let err = SurfaceMesh::new(p.iter().map(|&q| q * s).collect(), t.clone());
            assert!(
                matches!(err, Err(SurfaceError::DegenerateTriangle { .. })),
                "{s:e}: {err:?}"
            );
        }
    }

    #[test]
    fn rejects_non_manifold_edge() {
        let (mut p, mut t) = square(1);
        p.push(DVec3::new(0.5, 0.5, 1.0));
        t.push([0, 4, 3]);
        let err = SurfaceMesh::new(p, t).unwrap_err();
        assert!(
            matches!(err, SurfaceError::NonManifoldEdge { triangles: 3, .. }),
            "{err}"
        );
    }

    #[test]
    fn rejects_flipped_triangle() {
        let (p, mut t) = square(2);
        t[3].swap(1, 2);
        assert!(matches!(
            SurfaceMesh::new(p, t),
            Err(SurfaceError::InconsistentOrientation { .. })
        ));
    }

    #[test]
    fn rejects_two_components() {
        let (mut p, mut t) = square(1);
        let off = p.len() as u32;
        for q in p.clone() {
            p.push(q + DVec3::new(5.0, 0.0, 0.0));
        }
        for tri in t.clone() {
            t.push([tri[0] + off, tri[1] + off, tri[2] + off]);
        }
        assert_eq!(
            SurfaceMesh::new(p, t).unwrap_err(),
            SurfaceError::SeveralComponents { count: 2 }
        );
    }

    #[test]
    fn rejects_closed_mesh() {
        let p = vec![DVec3::ZERO, DVec3::X, DVec3::Y, DVec3::Z];
        let t = vec![[0, 2, 1], [0, 1, 3], [1, 2, 3], [0, 3, 2]];
        assert_eq!(
            SurfaceMesh::new(p, t).unwrap_err(),
            SurfaceError::NoBoundary
        );
    }

    #[test]
    fn rejects_bow_tie() {
        // 3 x 3 squares with the centre square and the top-right square removed: the two
        // squares beside them touch only at vertex 10, where the boundary passes twice.
        let (p, t) = square(3);
        let t: Vec<[u32; 3]> = t
            .into_iter()
            .enumerate()
            .filter(|(k, _)| ![8, 9, 16, 17].contains(k))
            .map(|(_, t)| t)
            .collect();
        assert_eq!(
            SurfaceMesh::new(p, t).unwrap_err(),
            SurfaceError::NonManifoldVertex { vertex: 10 }
        );
    }

    #[test]
    fn angle_sums_of_a_square() {
        let (p, t) = square(3);
        let m = SurfaceMesh::new(p, t).unwrap();
        let s = m.angle_sums();
        assert!((s[0] - std::f64::consts::FRAC_PI_2).abs() < 1e-12);
        assert!((s[1] - std::f64::consts::PI).abs() < 1e-12);
        assert!((s[5] - std::f64::consts::TAU).abs() < 1e-12);
    }
}
