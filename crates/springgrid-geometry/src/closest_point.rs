//! Closest points on the surface mesh: a bounding-volume hierarchy over its triangles,
//! queried with a warm start from the triangle a node was nearest to in the previous step.
//! This is the surface constraint spring's other end (paper Eq. 9); it is never brute force.

use glam::DVec3;

use crate::surface_mesh::SurfaceMesh;

/// Closest point on triangle `abc` to `p` and its barycentric coordinates (Ericson,
/// *Real-Time Collision Detection*, 5.1.5).
#[inline(always)]
pub fn closest_on_triangle(p: DVec3, a: DVec3, b: DVec3, c: DVec3) -> (DVec3, [f64; 3]) {
    let ab = b - a;
    let ac = c - a;
    let ap = p - a;
    let d1 = ab.dot(ap);
    let d2 = ac.dot(ap);
    if d1 <= 0.0 && d2 <= 0.0 {
        return (a, [1.0, 0.0, 0.0]);
    }
    let bp = p - b;
    let d3 = ab.dot(bp);
    let d4 = ac.dot(bp);
    if d3 >= 0.0 && d4 <= d3 {
        return (b, [0.0, 1.0, 0.0]);
    }
    let vc = d1 * d4 - d3 * d2;
    if vc <= 0.0 && d1 >= 0.0 && d3 <= 0.0 {
        let v = d1 / (d1 - d3);
        return (a + ab * v, [1.0 - v, v, 0.0]);
    }
    let cp = p - c;
    let d5 = ab.dot(cp);
    let d6 = ac.dot(cp);
    if d6 >= 0.0 && d5 <= d6 {
        return (c, [0.0, 0.0, 1.0]);
    }
    let vb = d5 * d2 - d1 * d6;
    if vb <= 0.0 && d2 >= 0.0 && d6 <= 0.0 {
        let w = d2 / (d2 - d6);
        return (a + ac * w, [1.0 - w, 0.0, w]);
    }
    let va = d3 * d6 - d5 * d4;
    if va <= 0.0 && (d4 - d3) >= 0.0 && (d5 - d6) >= 0.0 {
        let w = (d4 - d3) / ((d4 - d3) + (d5 - d6));
        return (b + (c - b) * w, [0.0, 1.0 - w, w]);
    }
    let denom = 1.0 / (va + vb + vc);
    let v = vb * denom;
    let w = vc * denom;
    (a + ab * v + ac * w, [1.0 - v - w, v, w])
}

/// Result of a closest-point query on the surface mesh.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SurfacePoint {
    /// The closest point.
    pub point: DVec3,
    /// The triangle it lies on.
    pub triangle: u32,
    /// Its barycentric coordinates in that triangle.
    pub barycentric: [f64; 3],
    /// Squared distance from the query point.
    pub distance_squared: f64,
}

#[derive(Debug, Clone, Copy)]
struct Node {
    lo: DVec3,
    hi: DVec3,
    /// Leaf: `start..start+count` into `order`; inner: `start` is the right child, left is next.
    start: u32,
    count: u32,
}

/// A bounding-volume hierarchy over the triangles of a [`SurfaceMesh`] for closest points.
///
/// Build: `O(F log F)`. Query: `O(log F)` typical; with a warm start near the answer, only a
/// few boxes are opened.
#[derive(Debug, Clone)]
pub struct SurfaceIndex {
    nodes: Vec<Node>,
    order: Vec<u32>,
    tris: Vec<[DVec3; 3]>,
    neighbours: Vec<[u32; 3]>,
}

const LEAF_SIZE: usize = 4;
/// Longest warm-start walk before falling back to the hierarchy.
const WALK_STEPS: usize = 8;

impl SurfaceIndex {
    /// Builds the index of `mesh`.
    pub fn new(mesh: &SurfaceMesh) -> Self {
        let tris: Vec<[DVec3; 3]> = (0..mesh.triangles().len())
            .map(|t| mesh.triangle_points(t))
            .collect();
        let centroids: Vec<DVec3> = tris.iter().map(|t| (t[0] + t[1] + t[2]) / 3.0).collect();
        let mut order: Vec<u32> = (0..tris.len() as u32).collect();
        let mut nodes = Vec::with_capacity(2 * tris.len() / LEAF_SIZE + 1);
        build(&mut nodes, &mut order, 0, tris.len(), &tris, &centroids);
        Self {
            nodes,
            order,
            tris,
            neighbours: mesh.neighbours().to_vec(),
        }
    }

    /// The unit normal of triangle `t` (by the right-hand rule on its vertex order; zero for
    /// a degenerate triangle).
    ///
    /// # Panics
    /// If `t` is not a triangle of the index.
    pub fn triangle_normal(&self, t: u32) -> DVec3 {
        let [a, b, c] = self.tris[t as usize];
        (b - a).cross(c - a).normalize_or_zero()
    }

    /// Number of triangles indexed.
    pub fn triangle_count(&self) -> usize {
        self.tris.len()
    }

    /// The closest point found by walking from triangle `hint` across the edges the answer
    /// lies on, while the distance falls; `None` when the walk ends at a vertex or runs long,
    /// where only the full query is safe. Cost: a few triangle tests.
    #[inline]
    fn walk(&self, p: DVec3, hint: u32) -> Option<SurfacePoint> {
        let mut t = hint;
        // The previous triangle's distance (none before the first).
        let mut best: Option<f64> = None;
        for _ in 0..WALK_STEPS {
            let [a, b, c] = self.tris[t as usize];
            let (q, w) = closest_on_triangle(p, a, b, c);
            let d = q.distance_squared(p);
            if best.is_some_and(|bst| d >= bst) {
                return None;
            }
            let here = SurfacePoint {
                point: q,
                triangle: t,
                barycentric: w,
                distance_squared: d,
            };
            let out = [w[0] <= 0.0, w[1] <= 0.0, w[2] <= 0.0];
            match out {
                [false, false, false] => return Some(here),
                [true, false, false] | [false, true, false] | [false, false, true] => {
                    let i = usize::from(out[1]) + 2 * usize::from(out[2]);
                    // Edge k runs (t[k], t[k+1]); the one opposite vertex i is k = i + 1.
                    let across = self.neighbours[t as usize][(i + 1) % 3];
                    if across == crate::surface_mesh::NO_NEIGHBOUR {
                        return Some(here);
                    }
                    best = Some(d);
                    t = across;
                }
                _ => return None,
            }
        }
        None
    }

    /// The closest point on the surface to `p`. `hint` is a triangle near the answer (the
    /// previous answer for the same node) or `None`.
    ///
    /// With a hint, a short walk over neighbouring triangles answers first; it accepts only a
    /// point strictly inside a triangle (or on a boundary edge), which for the small steps of
    /// relaxation is the common case. Otherwise the hierarchy is searched, seeded with the
    /// hint's distance so that few boxes are opened.
    pub fn closest_point(&self, p: DVec3, hint: Option<u32>) -> SurfacePoint {
        let hint = hint.filter(|&t| (t as usize) < self.tris.len());
        if let Some(t) = hint {
            if let Some(hit) = self.walk(p, t) {
                return hit;
            }
        }
        self.closest_point_searched(p, hint)
    }

    /// The hierarchy search of [`Self::closest_point`], seeded with the hint's own answer:
    /// out of line, so that the walk's common answer stays cheap.
    #[inline(never)]
    fn closest_point_searched(&self, p: DVec3, hint: Option<u32>) -> SurfacePoint {
        let mut best = SurfacePoint {
            point: p,
            triangle: 0,
            barycentric: [1.0, 0.0, 0.0],
            distance_squared: f64::INFINITY,
        };
        if let Some(t) = hint {
            self.test(p, t, &mut best);
        }
        self.search(p, best)
    }

    /// The closest point by the full hierarchy search alone (no walk).
    pub fn closest_point_exact(&self, p: DVec3) -> SurfacePoint {
        let best = SurfacePoint {
            point: p,
            triangle: 0,
            barycentric: [1.0, 0.0, 0.0],
            distance_squared: f64::INFINITY,
        };
        self.search(p, best)
    }

    fn search(&self, p: DVec3, mut best: SurfacePoint) -> SurfacePoint {
        let mut stack: [u32; 64] = [0; 64];
        let mut top = 1usize;
        while top > 0 {
            top -= 1;
            let node = self.nodes[stack[top] as usize];
            if box_distance_squared(p, node.lo, node.hi) >= best.distance_squared {
                continue;
            }
            if node.count > 0 {
                for &t in &self.order[node.start as usize..(node.start + node.count) as usize] {
                    self.test(p, t, &mut best);
                }
            } else {
                let left = stack[top] + 1;
                let right = node.start;
                let dl = box_distance_squared(
                    p,
                    self.nodes[left as usize].lo,
                    self.nodes[left as usize].hi,
                );
                let dr = box_distance_squared(
                    p,
                    self.nodes[right as usize].lo,
                    self.nodes[right as usize].hi,
                );
                // Push the farther child first so the nearer one is opened first.
                let (first, second) = if dl < dr {
                    (right, left)
                } else {
                    (left, right)
                };
                if top + 2 <= stack.len() {
                    stack[top] = first;
                    stack[top + 1] = second;
                    top += 2;
                }
            }
        }
        best
    }

    #[inline]
    fn test(&self, p: DVec3, t: u32, best: &mut SurfacePoint) {
        let [a, b, c] = self.tris[t as usize];
        let (q, bary) = closest_on_triangle(p, a, b, c);
        let d = q.distance_squared(p);
        if d < best.distance_squared {
            *best = SurfacePoint {
                point: q,
                triangle: t,
                barycentric: bary,
                distance_squared: d,
            };
        }
    }
}

fn box_distance_squared(p: DVec3, lo: DVec3, hi: DVec3) -> f64 {
    let d = (lo - p).max(DVec3::ZERO).max(p - hi);
    d.length_squared()
}

fn build(
    nodes: &mut Vec<Node>,
    order: &mut [u32],
    start: usize,
    end: usize,
    tris: &[[DVec3; 3]],
    centroids: &[DVec3],
) -> usize {
    let mut lo = DVec3::splat(f64::INFINITY);
    let mut hi = DVec3::splat(f64::NEG_INFINITY);
    for &t in &order[start..end] {
        for p in tris[t as usize] {
            lo = lo.min(p);
            hi = hi.max(p);
        }
    }
    let me = nodes.len();
    nodes.push(Node {
        lo,
        hi,
        start: start as u32,
        count: (end - start) as u32,
    });
    if end - start <= LEAF_SIZE {
        return me;
    }
    let mut clo = DVec3::splat(f64::INFINITY);
    let mut chi = DVec3::splat(f64::NEG_INFINITY);
    for &t in &order[start..end] {
        clo = clo.min(centroids[t as usize]);
        chi = chi.max(centroids[t as usize]);
    }
    let ext = chi - clo;
    let axis = if ext.x >= ext.y && ext.x >= ext.z {
        0
    } else if ext.y >= ext.z {
        1
    } else {
        2
    };
    let mid = (start + end) / 2;
    order[start..end].select_nth_unstable_by(mid - start, |&a, &b| {
        centroids[a as usize][axis].total_cmp(&centroids[b as usize][axis])
    });
    build(nodes, order, start, mid, tris, centroids);
    let right = build(nodes, order, mid, end, tris, centroids);
    nodes[me].start = right as u32;
    nodes[me].count = 0;
    me
}

#[cfg(test)]
mod tests {
    use super::*;
    use proptest::prelude::*;

    fn wavy(n: usize) -> SurfaceMesh {
        let mut p = Vec::new();
        for j in 0..=n {
            for i in 0..=n {
                let (x, y) = (i as f64 / n as f64 * 10.0, j as f64 / n as f64 * 10.0);
                p.push(DVec3::new(x, y, (x * 0.7).sin() + (y * 0.5).cos()));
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
        SurfaceMesh::new(p, t).unwrap()
    }

    #[test]
    fn walk_finds_the_exact_answer_near_the_surface() {
        let m = wavy(14);
        let idx = SurfaceIndex::new(&m);
        for k in 0..200 {
            let (x, y) = (0.3 + (k % 20) as f64 * 0.47, 0.2 + (k / 20) as f64 * 0.93);
            let p = DVec3::new(x, y, (x * 0.7).sin() + (y * 0.5).cos() + 0.01);
            let exact = idx.closest_point_exact(p);
            // Hint: a triangle a few steps away, as after one relaxation step.
            let hint = exact.triangle.saturating_sub(2);
            let walked = idx.closest_point(p, Some(hint));
            prop_assert_close(walked.distance_squared, exact.distance_squared);
        }
    }

    fn prop_assert_close(a: f64, b: f64) {
        assert!((a - b).abs() < 1e-9, "{a} vs {b}");
    }

    #[test]
    fn triangle_regions() {
        let (a, b, c) = (DVec3::ZERO, DVec3::X, DVec3::Y);
        assert_eq!(
            closest_on_triangle(DVec3::new(-1.0, -1.0, 0.0), a, b, c).0,
            a
        );
        assert_eq!(
            closest_on_triangle(DVec3::new(0.25, 0.25, 3.0), a, b, c).0,
            DVec3::new(0.25, 0.25, 0.0)
        );
        assert_eq!(
            closest_on_triangle(DVec3::new(0.5, -2.0, 1.0), a, b, c).0,
            DVec3::new(0.5, 0.0, 0.0)
        );
        let (q, _) = closest_on_triangle(DVec3::new(1.0, 1.0, 0.0), a, b, c);
        assert!(q.distance(DVec3::new(0.5, 0.5, 0.0)) < 1e-15);
    }

    proptest! {
        #![proptest_config(ProptestConfig::with_cases(64))]
        #[test]
        fn bvh_matches_brute_force(x in -2.0f64..12.0, y in -2.0f64..12.0, z in -3.0f64..3.0, hint in 0u32..392) {
            let m = wavy(14);
            let idx = SurfaceIndex::new(&m);
            let p = DVec3::new(x, y, z);
            let hit = idx.closest_point_exact(p);
            let walked = idx.closest_point(p, Some(hint));
            // The walk may stop at a local answer; it is never farther than the hint's own.
            let [ha, hb, hc] = m.triangle_points(hint as usize);
            prop_assert!(walked.distance_squared <= closest_on_triangle(p, ha, hb, hc).0.distance_squared(p) + 1e-12);
            let brute = (0..m.triangles().len()).map(|t| {
                let [a, b, c] = m.triangle_points(t);
                closest_on_triangle(p, a, b, c).0.distance_squared(p)
            }).fold(f64::INFINITY, f64::min);
            prop_assert!((hit.distance_squared - brute).abs() < 1e-12);
            let [a, b, c] = m.triangle_points(hit.triangle as usize);
            let w = hit.barycentric;
            prop_assert!((a * w[0] + b * w[1] + c * w[2]).distance(hit.point) < 1e-9);
        }
    }
}
