//! Named test meshes, each chosen for its geometry or topology, and a seeded random source.

use std::f64::consts::PI;

use springgrid_geometry::{DVec2, DVec3, SurfaceMesh};

use crate::{Parameterization, flipped_triangles};

/// A fixed seed, so every randomised test is reproducible.
pub const SEED: u64 = 0x5eed_1a5c_2002;

/// SplitMix64: a tiny, seeded, dependency-free random source for tests.
#[derive(Debug, Clone)]
pub struct Rng(u64);

impl Rng {
    pub fn new(seed: u64) -> Self {
        Self(seed)
    }

    pub fn next_u64(&mut self) -> u64 {
        self.0 = self.0.wrapping_add(0x9e37_79b9_7f4a_7c15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xbf58_476d_1ce4_e5b9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94d0_49bb_1331_11eb);
        z ^ (z >> 31)
    }

    /// Uniform in `[-1, 1)`.
    pub fn symmetric(&mut self) -> f64 {
        (self.next_u64() >> 11) as f64 / (1u64 << 52) as f64 - 1.0
    }
}

/// A structured `nx x ny` quad grid, each quad split along the diagonal, vertex `(i, j)` at
/// `f(i, j)` with index `j * (nx + 1) + i`.
pub fn grid(nx: usize, ny: usize, f: impl Fn(usize, usize) -> DVec3) -> SurfaceMesh {
    let mut p = Vec::with_capacity((nx + 1) * (ny + 1));
    for j in 0..=ny {
        for i in 0..=nx {
            p.push(f(i, j));
        }
    }
    let w = (nx + 1) as u32;
    let mut t = Vec::with_capacity(2 * nx * ny);
    for j in 0..ny as u32 {
        for i in 0..nx as u32 {
            let a = j * w + i;
            t.push([a, a + 1, a + w + 1]);
            t.push([a, a + w + 1, a + w]);
        }
    }
    SurfaceMesh::new(p, t).unwrap()
}

/// A 120° piece of a cylinder of radius 5 and height 6, 30 x 20 quads: developable, and every
/// quad is a planar rectangle, so the mesh is intrinsically flat.
pub fn cylinder_patch() -> SurfaceMesh {
    let (nx, ny) = (30, 20);
    grid(nx, ny, |i, j| {
        let theta = (2.0 * PI / 3.0) * i as f64 / nx as f64;
        DVec3::new(
            5.0 * theta.cos(),
            5.0 * theta.sin(),
            6.0 * j as f64 / ny as f64,
        )
    })
}

/// A piece of a cone frustum (half-angle 30°, 150° around the axis, slant distance 2..7 from
/// the apex), 24 x 16 quads: each quad is planar (it spans two generators), so the mesh is flat.
pub fn cone_patch() -> SurfaceMesh {
    let (nx, ny) = (24, 16);
    let alpha = PI / 6.0;
    grid(nx, ny, |i, j| {
        let theta = (150f64).to_radians() * i as f64 / nx as f64;
        let s = 2.0 + 5.0 * j as f64 / ny as f64;
        s * DVec3::new(
            alpha.sin() * theta.cos(),
            alpha.sin() * theta.sin(),
            alpha.cos(),
        )
    })
}

/// An orthonormal pair spanning a plane tilted away from every axis.
pub fn tilted_frame() -> (DVec3, DVec3, DVec3) {
    let origin = DVec3::new(1.5, -2.0, 0.7);
    let e1 = DVec3::new(1.0, 2.0, -0.5).normalize();
    let e2 = e1.cross(DVec3::new(0.3, -0.4, 1.0)).normalize();
    (origin, e1, e2)
}

/// A 16 x 12 grid with its interior vertices jittered by up to 0.3 of a cell, lying in a plane
/// tilted in 3D. Returns the mesh and the planar coordinates of its vertices.
pub fn jittered_plane() -> (SurfaceMesh, Vec<DVec2>) {
    let (nx, ny) = (16, 12);
    let mut rng = Rng::new(SEED);
    let mut flat = Vec::new();
    for j in 0..=ny {
        for i in 0..=nx {
            let interior = i > 0 && i < nx && j > 0 && j < ny;
            let jitter = if interior {
                DVec2::new(rng.symmetric(), rng.symmetric()) * 0.3
            } else {
                DVec2::ZERO
            };
            flat.push(DVec2::new(i as f64, j as f64) * 0.5 + jitter * 0.5);
        }
    }
    let (o, e1, e2) = tilted_frame();
    let mesh = grid(nx, ny, |i, j| {
        let q = flat[j * (nx + 1) + i];
        o + q.x * e1 + q.y * e2
    });
    (mesh, flat)
}

/// The doubly curved saddle `z = 0.1 (x² - y²)` over `[-3, 3]²`, 30 x 30 quads: not developable.
pub fn saddle() -> SurfaceMesh {
    let n = 30;
    grid(n, n, |i, j| {
        let x = -3.0 + 6.0 * i as f64 / n as f64;
        let y = -3.0 + 6.0 * j as f64 / n as f64;
        DVec3::new(x, y, 0.1 * (x * x - y * y))
    })
}

/// A flat annulus (radii 1 and 2, 32 sectors x 4 rings) in a tilted plane: two boundary loops.
pub fn annulus() -> SurfaceMesh {
    let (sectors, rings) = (32usize, 4usize);
    let (o, e1, e2) = tilted_frame();
    let mut p = Vec::new();
    for r in 0..=rings {
        let radius = 1.0 + r as f64 / rings as f64;
        for s in 0..sectors {
            let theta = 2.0 * PI * s as f64 / sectors as f64;
            p.push(o + radius * (theta.cos() * e1 + theta.sin() * e2));
        }
    }
    let idx = |r: usize, s: usize| (r * sectors + s % sectors) as u32;
    let mut t = Vec::new();
    for r in 0..rings {
        for s in 0..sectors {
            let (a, b, c, d) = (idx(r, s), idx(r, s + 1), idx(r + 1, s + 1), idx(r + 1, s));
            t.push([a, b, c]);
            t.push([a, c, d]);
        }
    }
    SurfaceMesh::new(p, t).unwrap()
}

/// A square fan around the origin slit open along the spoke to `(1, 0)`: vertices 1 and 6 are
/// the two lips of the slit and sit at the same point.
pub fn slit_square() -> SurfaceMesh {
    let p = vec![
        DVec3::new(0.0, 0.0, 0.0),
        DVec3::new(1.0, 0.0, 0.0),
        DVec3::new(1.0, 1.0, 0.0),
        DVec3::new(-1.0, 1.0, 0.0),
        DVec3::new(-1.0, -1.0, 0.0),
        DVec3::new(1.0, -1.0, 0.0),
        DVec3::new(1.0, 0.0, 0.0),
    ];
    SurfaceMesh::new(
        p,
        vec![[0, 1, 2], [0, 2, 3], [0, 3, 4], [0, 4, 5], [0, 5, 6]],
    )
    .unwrap()
}

/// A jittered `n x n` grid over `[-1, 1]²` lifted onto the height field `z = h(x, y)`.
pub fn height_field(n: usize, jitter: f64, seed: u64, h: impl Fn(f64, f64) -> f64) -> SurfaceMesh {
    let mut rng = Rng::new(seed);
    let step = 2.0 / n as f64;
    let mut xy = Vec::new();
    for j in 0..=n {
        for i in 0..=n {
            let interior = i > 0 && i < n && j > 0 && j < n;
            let d = if interior {
                DVec2::new(rng.symmetric(), rng.symmetric()) * jitter * step
            } else {
                DVec2::ZERO
            };
            xy.push(DVec2::new(-1.0 + step * i as f64, -1.0 + step * j as f64) + d);
        }
    }
    grid(n, n, |i, j| {
        let q = xy[j * (n + 1) + i];
        DVec3::new(q.x, q.y, h(q.x, q.y))
    })
}

/// The invariants every LSCM result must meet: one finite uv per vertex, the pins where the
/// options promise, positive orientation and no flipped triangle.
pub fn check_invariants(mesh: &SurfaceMesh, param: &Parameterization) {
    assert_eq!(param.uv.len(), mesh.positions().len());
    assert!(param.uv.iter().all(|q| q.is_finite()));
    let [a, b] = param.pins;
    let d = mesh.positions()[a as usize].distance(mesh.positions()[b as usize]);
    assert_eq!(param.uv[a as usize], DVec2::ZERO);
    assert_eq!(param.uv[b as usize], DVec2::new(d, 0.0));
    let flipped = flipped_triangles(mesh, &param.uv);
    assert!(
        flipped.is_empty(),
        "{} flipped triangles, first {:?}",
        flipped.len(),
        flipped.first()
    );
}
