//! The initial grid (paper section 5.1, Eq. 14) on a 40,000-triangle doubly curved patch at
//! about 2,000 and 8,000 nodes. Run with `cargo bench -p springgrid-initial`.

use std::hint::black_box;
use std::time::Duration;

use criterion::{BenchmarkId, Criterion, criterion_group, criterion_main};
use springgrid_geometry::{CornerSpec, DVec2, DVec3, PatchSides, SurfaceMesh};
use springgrid_initial::internals::initial_grid_by_global_search;
use springgrid_initial::{InitialGridOptions, initial_grid};
use springgrid_lscm::{LscmOptions, lscm};

/// The built-in `patch` example's surface (a twisted, doubly curved 60 m x 40 m roof with
/// bowed sides), meshed `nu x nv` quads of two triangles, diagonals in a checkerboard.
fn patch(nu: usize, nv: usize) -> (SurfaceMesh, [u32; 4]) {
    use std::f64::consts::PI;
    let point = |u: f64, v: f64| {
        let (s, t) = (2.0 * u - 1.0, 2.0 * v - 1.0);
        let x = 30.0 * s + 2.5 * (PI * v).sin() * (1.0 - 0.3 * s);
        let y = 20.0 * t + 1.8 * (PI * u).sin();
        let z =
            9.0 * (1.0 - 0.75 * s * s) * (1.0 - 0.55 * t * t) + 2.5 * s * t - (PI * u).sin() * t;
        DVec3::new(x, y, z)
    };
    let mut p = Vec::new();
    for j in 0..=nv {
        for i in 0..=nu {
            p.push(point(i as f64 / nu as f64, j as f64 / nv as f64));
        }
    }
    let w = (nu + 1) as u32;
    let mut t = Vec::new();
    for j in 0..nv as u32 {
        for i in 0..nu as u32 {
            let a = j * w + i;
            let (b, c, d) = (a + 1, a + w + 1, a + w);
            if (i + j) % 2 == 0 {
                t.extend([[a, b, c], [a, c, d]]);
            } else {
                t.extend([[a, b, d], [b, c, d]]);
            }
        }
    }
    let corners = [
        0,
        nu as u32,
        ((nu + 1) * (nv + 1) - 1) as u32,
        (nv * (nu + 1)) as u32,
    ];
    (SurfaceMesh::new(p, t).unwrap(), corners)
}

/// (label, n, m): `(n + 2) (m + 2)` nodes, cells near-square on the 60 x 40 patch.
const SIZES: [(&str, usize, usize); 2] = [("2k nodes", 54, 36), ("8k nodes", 110, 73)];

fn bench_initial_grid(c: &mut Criterion) {
    let (mesh, corners) = patch(200, 100);
    let uv: Vec<DVec2> = lscm(&mesh, &LscmOptions::DEFAULT).unwrap().uv;
    let sides = PatchSides::new(&mesh, CornerSpec::Vertices(corners)).unwrap();
    let mut g = c.benchmark_group("initial grid (40k tris)");
    g.sample_size(20).measurement_time(Duration::from_secs(4));
    for (label, n, m) in SIZES {
        let o = InitialGridOptions::DEFAULT.with_counts(n, m);
        g.bench_function(BenchmarkId::new("walk", label), |b| {
            b.iter(|| initial_grid(black_box(&mesh), &uv, &sides, &o).unwrap())
        });
        g.bench_function(BenchmarkId::new("global search (before)", label), |b| {
            b.iter(|| initial_grid_by_global_search(black_box(&mesh), &uv, &sides, &o).unwrap())
        });
    }
    g.finish();
}

criterion_group!(benches, bench_initial_grid);
criterion_main!(benches);
