//! Surfaces made here for the tests (none of them a built-in example).

use springgrid::{DVec3, SurfaceMesh};

/// `f` over `[0, 1]²` meshed into `2 nu nv` triangles.
pub fn mesh_of(f: impl Fn(f64, f64) -> DVec3, nu: usize, nv: usize) -> SurfaceMesh {
    let mut p = Vec::new();
    for j in 0..=nv {
        for i in 0..=nu {
            p.push(f(i as f64 / nu as f64, j as f64 / nv as f64));
        }
    }
    let w = nu as u32 + 1;
    let mut t = Vec::new();
    for j in 0..nv as u32 {
        for i in 0..nu as u32 {
            let a = j * w + i;
            t.push([a, a + 1, a + w + 1]);
            t.push([a, a + w + 1, a + w]);
        }
    }
    SurfaceMesh::new(p, t).unwrap()
}
