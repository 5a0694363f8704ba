//! Point location in the planar (parameter) mesh (paper ref. 38): which planar triangle holds
//! a sample point, and its barycentric coordinates there (Fig. 14).

use springgrid_geometry::{DVec2, DVec3, SurfaceMesh, tolerance};

/// A uniform bucket grid over the parameter-plane triangles.
///
/// Build: `O(F)` (each triangle goes into the buckets its bounding box covers; about one
/// bucket per triangle). Query: the few triangles of one bucket, or a ring search outward
/// when the point falls outside the planar mesh.
#[derive(Debug, Clone)]
pub struct PlanarLocator<'a> {
    uv: &'a [DVec2],
    triangles: &'a [[u32; 3]],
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
    /// Indexes the planar mesh `(uv, triangles)`.
    pub fn new(uv: &'a [DVec2], triangles: &'a [[u32; 3]]) -> Self {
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
            uv,
            triangles,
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

    /// Barycentric coordinates of `p` in triangle `t` (unclamped).
    pub fn barycentric(&self, t: u32, p: DVec2) -> [f64; 3] {
        let [a, b, c] = self.triangles[t as usize].map(|v| self.uv[v as usize]);
        let d = (b - a).perp_dot(c - a);
        let wb = (p - a).perp_dot(c - a) / d;
        let wc = (b - a).perp_dot(p - a) / d;
        [1.0 - wb - wc, wb, wc]
    }

    /// The triangle containing `p`; when `p` lies outside the planar mesh, the nearest point
    /// of the nearest triangle (and `clamped` is set).
    pub fn locate(&self, p: DVec2) -> Location {
        let fi = ((p.x - self.lo.x) / self.cell).floor();
        let fj = ((p.y - self.lo.y) / self.cell).floor();
        let inside_box =
            fi >= 0.0 && fj >= 0.0 && (fi as usize) < self.nx && (fj as usize) < self.ny;
        if inside_box {
            for &t in self.bucket(fi as usize, fj as usize) {
                let w = self.barycentric(t, p);
                if w.iter().all(|&x| x >= -tolerance::BARYCENTRIC_SLACK) {
                    return Location {
                        triangle: t,
                        barycentric: normalise(w),
                        clamped: false,
                    };
                }
            }
        }
        self.nearest(p, fi, fj)
    }

    /// Ring search outward from bucket `(fi, fj)` for the nearest triangle point.
    fn nearest(&self, p: DVec2, fi: f64, fj: f64) -> Location {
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
                            self.triangles[t as usize].map(|v| self.uv[v as usize]),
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
}
