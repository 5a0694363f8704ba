//! The initial grid (paper section 5.1, Eq. 14) on a 40,000-triangle doubly curved patch at
//! about 2,000 and 8,000 nodes. Run with `cargo bench -p springgrid-initial`.

use std::hint::black_box;
use std::time::Duration;

use criterion::{BenchmarkId, Criterion, criterion_group, criterion_main};
use springgrid_geometry::{CornerSpec, DVec2, PatchSides, SurfaceMesh};
use springgrid_initial::internals::initial_grid_by_global_search;
use springgrid_initial::{InitialGridOptions, initial_grid};
use springgrid_lscm::{LscmOptions, lscm};

/// The built-in `patch` example's surface (a twisted, doubly curved 60 m x 40 m roof with
/// bowed sides), meshed `nu x nv` quads of two triangles, and its corners.
fn patch(nu: usize, nv: usize) -> (SurfaceMesh, [u32; 4]) {
    (
        springgrid::Example::Patch.mesh(nu, nv),
        springgrid::Example::corner_vertices(nu, nv),
    )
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
