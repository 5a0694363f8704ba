//! Point location in the planar (parameter) mesh (paper ref. 38): which planar triangle holds
//! a sample point, and its barycentric coordinates there (Fig. 14).
//!
//! Two ways to find it. A walk from a nearby triangle over the triangles' adjacency (the
//! samples of a line come in order, each a fraction of a triangle from the previous one), and
//! a global search in a uniform bucket grid, built on first use, for the walk's first point
//! and whenever a walk cannot go on: it met the domain's boundary (a non-convex domain, or a
//! point outside it) or its step limit (a folded or badly shaped planar mesh).

use std::borrow::Cow;
use std::sync::OnceLock;
use std::sync::atomic::{AtomicUsize, Ordering};

use springgrid_geometry::{DVec2, DVec3, NO_NEIGHBOUR, SurfaceMesh, tolerance};

/// Locates points in a planar triangle mesh: by walking from a nearby triangle
/// ([`PlanarLocator::locate_from`]) or by a global search ([`PlanarLocator::locate`]).
///
/// # Runtime
/// Build: `O(1)` with the neighbours given ([`PlanarLocator::for_mesh`],
/// [`PlanarLocator::with_neighbours`]), `O(F log F)` when it derives them
/// ([`PlanarLocator::new`]). The first global search indexes the triangles in a uniform
/// bucket grid, `O(F)` (about one bucket per triangle); each later one scans the few triangles
/// of one bucket, or rings of buckets outward when the point falls outside the planar mesh.
/// A walk costs one barycentric evaluation per triangle it crosses.
#[derive(Debug)]
pub struct PlanarLocator<'a> {
    uv: &'a [DVec2],
    triangles: &'a [[u32; 3]],
    /// Per triangle, the neighbour across edge `(t[k], t[k+1])` or [`NO_NEIGHBOUR`].
    neighbours: Cow<'a, [[u32; 3]]>,
    /// Triangles a walk may cross before it gives way to a global search.
    max_walk: usize,
    buckets: OnceLock<Buckets>,
    searches: AtomicUsize,
}

impl Clone for PlanarLocator<'_> {
    fn clone(&self) -> Self {
        Self {
            uv: self.uv,
            triangles: self.triangles,
            neighbours: self.neighbours.clone(),
            max_walk: self.max_walk,
            buckets: self.buckets.clone(),
            searches: AtomicUsize::new(self.searches.load(Ordering::Relaxed)),
        }
    }
}

/// The uniform bucket grid of the global search.
#[derive(Debug, Clone)]
struct Buckets {
    lo: DVec2,
    cell: f64,
    nx: usize,
    ny: usize,
    start: Vec<u32>,
    items: Vec<u32>,
}

/// Where a point was found.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Location {
    /// Triangle index.
    pub triangle: u32,
    /// Barycentric coordinates, summing to one, each within `[0, 1]`.
    pub barycentric: [f64; 3],
    /// Whether the point was outside the planar mesh and was clamped to its nearest point.
    pub clamped: bool,
}

impl<'a> PlanarLocator<'a> {
    /// Indexes the planar mesh `(uv, triangles)`, deriving the triangles' adjacency from their
    /// shared vertex indices (`O(F log F)`).
    pub fn new(uv: &'a [DVec2], triangles: &'a [[u32; 3]]) -> Self {
        Self::with_neighbours(uv, triangles, shared_edge_neighbours(triangles))
    }

    /// The planar mesh of `mesh` under the parameterization `uv` (one point per vertex),
    /// walking over the mesh's own adjacency.
    pub fn for_mesh(mesh: &'a SurfaceMesh, uv: &'a [DVec2]) -> Self {
        Self::with_neighbours(uv, mesh.triangles(), mesh.neighbours())
    }

    /// The planar mesh `(uv, triangles)` with `neighbours[t][k]` the triangle across edge
    /// `(t[k], t[k+1])` of triangle `t`, or [`NO_NEIGHBOUR`]. A wrong neighbour costs only
    /// speed: a walk ends only in a triangle that holds the point, and falls back to the
    /// global search otherwise.
    pub fn with_neighbours(
        uv: &'a [DVec2],
        triangles: &'a [[u32; 3]],
        neighbours: impl Into<Cow<'a, [[u32; 3]]>>,
    ) -> Self {
        let neighbours = neighbours.into();
        assert_eq!(
            neighbours.len(),
            triangles.len(),
            "one neighbour triple per triangle"
        );
        // Walks between consecutive samples cross a few triangles; one across the whole
        // domain about sqrt(F). Beyond that the planar mesh is folded or oddly shaped, and the
        // global search is the cheaper way on.
        let max_walk = 64 + 4 * (triangles.len() as f64).sqrt() as usize;
        Self {
            uv,
            triangles,
            neighbours,
            max_walk,
            buckets: OnceLock::new(),
            searches: AtomicUsize::new(0),
        }
    }

    /// Barycentric coordinates of `p` in triangle `t` (unclamped).
    #[inline]
    pub fn barycentric(&self, t: u32, p: DVec2) -> [f64; 3] {
        let [a, b, c] = self.triangles[t as usize].map(|v| self.uv[v as usize]);
        let d = (b - a).perp_dot(c - a);
        let wb = (p - a).perp_dot(c - a) / d;
        let wc = (b - a).perp_dot(p - a) / d;
        [1.0 - wb - wc, wb, wc]
    }

    /// Number of global searches so far (by [`PlanarLocator::locate`] and by walks that
    /// gave way to one).
    pub fn global_searches(&self) -> usize {
        self.searches.load(Ordering::Relaxed)
    }

    /// The triangle containing `p`, found by a global search; when `p` lies outside the planar
    /// mesh, the nearest point of the nearest triangle (and `clamped` is set). Among
    /// triangles that share `p` (within [`tolerance::BARYCENTRIC_SLACK`]), the first in
    /// bucket order.
    pub fn locate(&self, p: DVec2) -> Location {
        self.searches.fetch_add(1, Ordering::Relaxed);
        let buckets = self
            .buckets
            .get_or_init(|| Buckets::new(self.uv, self.triangles));
        buckets.locate(self, p)
    }

    /// The triangle containing `p`, found by walking from triangle `hint` towards it
    /// (a visibility walk: step across the edge `p` lies furthest beyond); when the walk
    /// reaches the boundary of the planar mesh or its step limit, the global search of
    /// [`PlanarLocator::locate`]. The result is the one of [`PlanarLocator::locate`] (the
    /// same triangle and barycentric coordinates, bit for bit) except where `p` lies on an
    /// edge or vertex shared by two triangles, where either may be returned.
    ///
    /// # Runtime
    /// One barycentric evaluation per triangle crossed: `O(1)` when `p` lies a fraction of
    /// a triangle from `hint`.
    #[inline]
    pub fn locate_from(&self, p: DVec2, hint: u32) -> Location {
        if (hint as usize) < self.triangles.len() {
            if let Some(found) = self.walk(p, hint) {
                return found;
            }
        }
        self.locate(p)
    }

    /// The visibility walk from `start`; `None` when it cannot reach `p`.
    #[inline]
    fn walk(&self, p: DVec2, start: u32) -> Option<Location> {
        let slack = tolerance::BARYCENTRIC_SLACK;
        let (mut t, mut came_from) = (start, NO_NEIGHBOUR);
        for _ in 0..self.max_walk {
            let w = self.barycentric(t, p);
            if w[0] >= -slack && w[1] >= -slack && w[2] >= -slack {
                return Some(Location {
                    triangle: t,
                    barycentric: normalise(w),
                    clamped: false,
                });
            }
            // w[j] < 0: p lies beyond the edge opposite vertex j, edge (j+1, j+2), whose
            // neighbour is neighbours[t][(j+1) % 3]. Most negative first; never straight back
            // (p lies strictly on this side of the edge just crossed); a NaN (a degenerate
            // triangle) stops the walk.
            let j = if w[0] <= w[1] && w[0] <= w[2] {
                0
            } else if w[1] <= w[2] {
                1
            } else {
                2
            };
            let (k, l) = ((j + 1) % 3, (j + 2) % 3);
            let second = if w[k] <= w[l] { k } else { l };
            let nb = self.neighbours[t as usize];
            let next = [j, second]
                .into_iter()
                .filter(|&j| w[j] < -slack)
                .map(|j| nb[(j + 1) % 3])
                .find(|&u| u != NO_NEIGHBOUR && u != came_from)?;
            came_from = t;
            t = next;
        }
        None
    }
}

/// A walk that goes on from where the previous point was found: the affine map from the
/// plane to the barycentric coordinates of its current triangle kept, so a point in the same
/// triangle costs two dot products (the same coordinates as [`PlanarLocator::barycentric`]
/// up to rounding); any other goes on by [`PlanarLocator::locate_from`].
#[derive(Debug, Clone)]
pub struct Walker<'l, 'a> {
    locator: &'l PlanarLocator<'a>,
    triangle: u32,
    /// The triangle's first corner and the gradients of its second and third barycentric
    /// coordinates; `None` before the first point.
    map: Option<(DVec2, DVec2, DVec2)>,
}

impl<'l, 'a> Walker<'l, 'a> {
    /// The triangle the walk stands on.
    pub fn triangle(&self) -> u32 {
        self.triangle
    }

    /// Moves the walk to triangle `t` without locating anything.
    pub fn restart(&mut self, t: u32) {
        self.triangle = t;
        self.map = None;
    }

    /// Locates `p`, walking on from the previous point's triangle.
    #[inline]
    pub fn locate(&mut self, p: DVec2) -> Location {
        let slack = tolerance::BARYCENTRIC_SLACK;
        if let Some((a, gb, gc)) = self.map {
            let d = p - a;
            let (wb, wc) = (d.dot(gb), d.dot(gc));
            let w = [1.0 - wb - wc, wb, wc];
            if w[0] >= 0.0 && wb >= 0.0 && wc >= 0.0 {
                return Location {
                    triangle: self.triangle,
                    barycentric: w,
                    clamped: false,
                };
            }
            if w[0] >= -slack && wb >= -slack && wc >= -slack {
                return Location {
                    triangle: self.triangle,
                    barycentric: normalise(w),
                    clamped: false,
                };
            }
        }
        let found = self.locator.locate_from(p, self.triangle);
        self.triangle = found.triangle;
        let [a, b, c] =
            self.locator.triangles[found.triangle as usize].map(|v| self.locator.uv[v as usize]);
        let det = (b - a).perp_dot(c - a);
        let (ab, ac) = (b - a, c - a);
        // wb = (p - a) x (c - a) / det, wc = (b - a) x (p - a) / det.
        self.map = Some((
            a,
            DVec2::new(ac.y, -ac.x) / det,
            DVec2::new(-ab.y, ab.x) / det,
        ));
        found
    }
}

impl<'a> PlanarLocator<'a> {
    /// A walk starting at triangle `start`.
    pub fn walker(&self, start: u32) -> Walker<'_, 'a> {
        Walker {
            locator: self,
            triangle: start,
            map: None,
        }
    }
}

impl Buckets {
    fn new(uv: &[DVec2], triangles: &[[u32; 3]]) -> Self {
        let mut lo = DVec2::splat(f64::INFINITY);
        let mut hi = DVec2::splat(f64::NEG_INFINITY);
        for &p in uv {
            lo = lo.min(p);
            hi = hi.max(p);
        }
        let ext = (hi - lo).max(DVec2::splat(f64::MIN_POSITIVE));
        let cell = ((ext.x * ext.y) / triangles.len().max(1) as f64)
            .sqrt()
            .max(ext.max_element() * 1e-6);
        let nx = ((ext.x / cell).ceil() as usize).max(1);
        let ny = ((ext.y / cell).ceil() as usize).max(1);
        let mut counts = vec![0u32; nx * ny + 1];
        let bucket_range = |t: &[u32; 3]| {
            let (mut a, mut b) = (DVec2::splat(f64::INFINITY), DVec2::splat(f64::NEG_INFINITY));
            for &v in t {
                a = a.min(uv[v as usize]);
                b = b.max(uv[v as usize]);
            }
            let i0 = (((a.x - lo.x) / cell) as usize).min(nx - 1);
            let i1 = (((b.x - lo.x) / cell) as usize).min(nx - 1);
            let j0 = (((a.y - lo.y) / cell) as usize).min(ny - 1);
            let j1 = (((b.y - lo.y) / cell) as usize).min(ny - 1);
            (i0, i1, j0, j1)
        };
        for t in triangles {
            let (i0, i1, j0, j1) = bucket_range(t);
            for j in j0..=j1 {
                for i in i0..=i1 {
                    counts[j * nx + i + 1] += 1;
                }
            }
        }
        for k in 1..counts.len() {
            counts[k] += counts[k - 1];
        }
        let start = counts.clone();
        let mut fill = counts;
        let mut items = vec![0u32; *start.last().unwrap_or(&0) as usize];
        for (ti, t) in triangles.iter().enumerate() {
            let (i0, i1, j0, j1) = bucket_range(t);
            for j in j0..=j1 {
                for i in i0..=i1 {
                    let b = j * nx + i;
                    items[fill[b] as usize] = ti as u32;
                    fill[b] += 1;
                }
            }
        }
        Self {
            lo,
            cell,
            nx,
            ny,
            start,
            items,
        }
    }

    fn bucket(&self, i: usize, j: usize) -> &[u32] {
        let b = j * self.nx + i;
        &self.items[self.start[b] as usize..self.start[b + 1] as usize]
    }

    fn locate(&self, mesh: &PlanarLocator<'_>, p: DVec2) -> Location {
        let fi = ((p.x - self.lo.x) / self.cell).floor();
        let fj = ((p.y - self.lo.y) / self.cell).floor();
        let inside_box =
            fi >= 0.0 && fj >= 0.0 && (fi as usize) < self.nx && (fj as usize) < self.ny;
        if inside_box {
            for &t in self.bucket(fi as usize, fj as usize) {
                let w = mesh.barycentric(t, p);
                if w.iter().all(|&x| x >= -tolerance::BARYCENTRIC_SLACK) {
                    return Location {
                        triangle: t,
                        barycentric: normalise(w),
                        clamped: false,
                    };
                }
            }
        }
        self.nearest(mesh, p, fi, fj)
    }

    /// Ring search outward from bucket `(fi, fj)` for the nearest triangle point.
    fn nearest(&self, mesh: &PlanarLocator<'_>, p: DVec2, fi: f64, fj: f64) -> Location {
        let ci = fi.clamp(0.0, (self.nx - 1) as f64) as isize;
        let cj = fj.clamp(0.0, (self.ny - 1) as f64) as isize;
        let mut best: Option<(f64, u32, [f64; 3])> = None;
        let max_ring = self.nx.max(self.ny) as isize;
        for ring in 0..=max_ring {
            for j in cj - ring..=cj + ring {
                for i in ci - ring..=ci + ring {
                    let on_ring = (i - ci).abs() == ring || (j - cj).abs() == ring;
                    if !on_ring || i < 0 || j < 0 || i >= self.nx as isize || j >= self.ny as isize
                    {
                        continue;
                    }
                    for &t in self.bucket(i as usize, j as usize) {
                        let (q, w) = closest_in_triangle_2d(
                            p,
                            mesh.triangles[t as usize].map(|v| mesh.uv[v as usize]),
                        );
                        let d = q.distance_squared(p);
                        if best.is_none_or(|b| d < b.0) {
                            best = Some((d, t, w));
                        }
                    }
                }
            }
            // Any point in a bucket beyond this ring is at least `ring * cell` away.
            if let Some((d, t, w)) = best {
                let reach = ring as f64 * self.cell;
                if d <= reach * reach {
                    return Location {
                        triangle: t,
                        barycentric: w,
                        clamped: true,
                    };
                }
            }
        }
        let (_, t, w) = best.unwrap_or((0.0, 0, [1.0, 0.0, 0.0]));
        Location {
            triangle: t,
            barycentric: w,
            clamped: true,
        }
    }
}

/// Per triangle, the triangle sharing each edge `(t[k], t[k+1])` by vertex indices, or
/// [`NO_NEIGHBOUR`] (a boundary edge, or one shared by more than two triangles).
fn shared_edge_neighbours(triangles: &[[u32; 3]]) -> Vec<[u32; 3]> {
    let mut half: Vec<(u64, u32, u8)> = Vec::with_capacity(3 * triangles.len());
    for (t, tri) in triangles.iter().enumerate() {
        for k in 0..3 {
            let (a, b) = (tri[k], tri[(k + 1) % 3]);
            let key = (u64::from(a.min(b)) << 32) | u64::from(a.max(b));
            half.push((key, t as u32, k as u8));
        }
    }
    half.sort_unstable_by_key(|h| h.0);
    let mut neighbours = vec![[NO_NEIGHBOUR; 3]; triangles.len()];
    for run in half.chunk_by(|x, y| x.0 == y.0) {
        if let [(_, t0, k0), (_, t1, k1)] = *run {
            neighbours[t0 as usize][k0 as usize] = t1;
            neighbours[t1 as usize][k1 as usize] = t0;
        }
    }
    neighbours
}

/// The surface point at barycentric `w` in mesh triangle `triangle`: a located plane point
/// mapped back to 3D (paper Fig. 14).
pub(crate) fn surface_point(mesh: &SurfaceMesh, triangle: usize, w: [f64; 3]) -> DVec3 {
    let [a, b, c] = mesh.triangles()[triangle].map(|v| mesh.positions()[v as usize]);
    a * w[0] + b * w[1] + c * w[2]
}

fn normalise(w: [f64; 3]) -> [f64; 3] {
    let c = w.map(|x| x.max(0.0));
    let s = c[0] + c[1] + c[2];
    [c[0] / s, c[1] / s, c[2] / s]
}

/// Closest point of the planar triangle `abc` to `p`, with barycentric coordinates.
fn closest_in_triangle_2d(p: DVec2, [a, b, c]: [DVec2; 3]) -> (DVec2, [f64; 3]) {
    let lift = |v: DVec2| springgrid_geometry::DVec3::new(v.x, v.y, 0.0);
    let (q, w) = springgrid_geometry::closest_on_triangle(lift(p), lift(a), lift(b), lift(c));
    (DVec2::new(q.x, q.y), w)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn fan() -> (Vec<DVec2>, Vec<[u32; 3]>) {
        let mut uv = vec![DVec2::ZERO];
        for k in 0..8 {
            let a = k as f64 * std::f64::consts::TAU / 8.0;
            uv.push(DVec2::new(a.cos(), a.sin()));
        }
        let t = (0..8).map(|k| [0, 1 + k, 1 + (k + 1) % 8]).collect();
        (uv, t)
    }

    #[test]
    fn finds_containing_triangle() {
        let (uv, t) = fan();
        let loc = PlanarLocator::new(&uv, &t);
        for k in 0..8 {
            let a = (k as f64 + 0.5) * std::f64::consts::TAU / 8.0;
            let p = DVec2::new(a.cos(), a.sin()) * 0.5;
            let l = loc.locate(p);
            assert_eq!(l.triangle, k);
            assert!(!l.clamped);
            let [a, b, c] = t[k as usize].map(|v| uv[v as usize]);
            let q = a * l.barycentric[0] + b * l.barycentric[1] + c * l.barycentric[2];
            assert!(q.distance(p) < 1e-12);
        }
    }

    #[test]
    fn clamps_outside_points() {
        let (uv, t) = fan();
        let loc = PlanarLocator::new(&uv, &t);
        let l = loc.locate(DVec2::new(3.0, 0.1));
        assert!(l.clamped);
        let [a, b, c] = t[l.triangle as usize].map(|v| uv[v as usize]);
        let q = a * l.barycentric[0] + b * l.barycentric[1] + c * l.barycentric[2];
        // The nearest point of the octagon to (3, 0.1) lies on its edge through (1, 0).
        assert!(q.x > 0.9 && q.x <= 1.0 + 1e-12, "{q}");
    }

    /// A seeded xorshift: the tests' only randomness.
    struct Rng(u64);

    impl Rng {
        fn next(&mut self) -> f64 {
            self.0 ^= self.0 << 13;
            self.0 ^= self.0 >> 7;
            self.0 ^= self.0 << 17;
            (self.0 >> 11) as f64 / (1u64 << 53) as f64
        }
    }

    /// A jittered 30 x 20 grid of the rectangle [0, 3] x [0, 2] with a notch cut out of its
    /// top (a non-convex domain), diagonals alternating.
    fn notched(rng: &mut Rng) -> (Vec<DVec2>, Vec<[u32; 3]>) {
        let (nx, ny) = (30u32, 20u32);
        let mut uv = Vec::new();
        for j in 0..=ny {
            for i in 0..=nx {
                let inner = i > 0 && i < nx && j > 0 && j < ny;
                let jitter = if inner {
                    DVec2::new(rng.next() - 0.5, rng.next() - 0.5) * 0.06
                } else {
                    DVec2::ZERO
                };
                uv.push(DVec2::new(i as f64 * 0.1, j as f64 * 0.1) + jitter);
            }
        }
        let mut t = Vec::new();
        for j in 0..ny {
            for i in 0..nx {
                if j >= 8 && (12..18).contains(&i) {
                    continue; // the notch
                }
                let a = j * (nx + 1) + i;
                let (b, c, d) = (a + 1, a + nx + 2, a + nx + 1);
                if (i + j) % 2 == 0 {
                    t.extend([[a, b, c], [a, c, d]]);
                } else {
                    t.extend([[a, b, d], [b, c, d]]);
                }
            }
        }
        (uv, t)
    }

    #[test]
    fn walks_find_what_the_global_search_finds() {
        let mut rng = Rng(0x5eed_1234_abcd_ef01);
        let (uv, t) = notched(&mut rng);
        let loc = PlanarLocator::new(&uv, &t);
        let mut outside = 0;
        for _ in 0..5000 {
            // Points over the domain and beyond it (outside the box, in the notch).
            let p = DVec2::new(rng.next() * 3.6 - 0.3, rng.next() * 2.6 - 0.3);
            let hint = (rng.next() * t.len() as f64) as u32;
            let global = loc.locate(p);
            let walked = loc.locate_from(p, hint);
            assert_eq!(walked, global, "{p} from {hint}");
            outside += usize::from(global.clamped);
        }
        assert!(outside > 500, "{outside}");
    }

    #[test]
    fn a_walker_follows_a_line_without_searching() {
        let mut rng = Rng(0x0dd_ba11);
        let (uv, t) = notched(&mut rng);
        let loc = PlanarLocator::new(&uv, &t);
        // Along the bottom strip, below the notch: every sample is reached by walking.
        let (a, b) = (DVec2::new(0.05, 0.3), DVec2::new(2.95, 0.7));
        let mut walk = loc.walker(0);
        for s in 0..=2000 {
            let p = a.lerp(b, s as f64 / 2000.0);
            let walked = walk.locate(p);
            let global = loc.locate(p);
            assert_eq!(walked.triangle, global.triangle, "{p}");
            for k in 0..3 {
                assert!((walked.barycentric[k] - global.barycentric[k]).abs() < 1e-12);
            }
        }
        // One global search per point checked above, none for the walk.
        assert_eq!(loc.global_searches(), 2001);
        // Across the notch the walk meets the boundary and searches, and still agrees.
        let searches = loc.global_searches();
        let (a, b) = (DVec2::new(0.5, 1.5), DVec2::new(2.5, 1.5));
        let mut walk = loc.walker(0);
        let mut clamped = 0;
        for s in 0..=400 {
            let p = a.lerp(b, s as f64 / 400.0);
            let walked = walk.locate(p);
            let global = loc.locate(p);
            assert_eq!(walked.triangle, global.triangle, "{p}");
            assert_eq!(walked.clamped, global.clamped, "{p}");
            clamped += usize::from(global.clamped);
        }
        // The points in the notch (about 0.6 / 2 of them), and one or two to get back.
        let walk_searches = loc.global_searches() - searches - 401;
        assert!(clamped > 100, "{clamped}");
        assert!(
            walk_searches >= clamped && walk_searches <= clamped + 2,
            "{walk_searches} for {clamped}"
        );
    }
}
