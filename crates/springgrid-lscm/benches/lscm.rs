//! LSCM on doubly curved height-field grids of about 2k, 12k and 50k triangles.

use criterion::{BenchmarkId, Criterion, Throughput, criterion_group, criterion_main};
use springgrid_geometry::{DVec3, SurfaceMesh};
use springgrid_lscm::{LscmOptions, lscm};

/// An `n x n` grid over `[-5, 5]²` on `z = 0.05 (x² - y²) + 0.3 sin x cos y`: `2 n²` triangles.
fn height_field(n: usize) -> SurfaceMesh {
    let mut positions = Vec::with_capacity((n + 1) * (n + 1));
    for j in 0..=n {
        for i in 0..=n {
            let x = -5.0 + 10.0 * i as f64 / n as f64;
            let y = -5.0 + 10.0 * j as f64 / n as f64;
            positions.push(DVec3::new(
                x,
                y,
                0.05 * (x * x - y * y) + 0.3 * x.sin() * y.cos(),
            ));
        }
    }
    let w = (n + 1) as u32;
    let mut triangles = Vec::with_capacity(2 * n * n);
    for j in 0..n as u32 {
        for i in 0..n as u32 {
            let a = j * w + i;
            triangles.push([a, a + 1, a + w + 1]);
            triangles.push([a, a + w + 1, a + w]);
        }
    }
    SurfaceMesh::new(positions, triangles).unwrap()
}

fn bench_lscm(c: &mut Criterion) {
    let mut group = c.benchmark_group("lscm");
    group.sample_size(20);
    for n in [32, 78, 158] {
        let mesh = height_field(n);
        let triangles = mesh.triangles().len();
        group.throughput(Throughput::Elements(triangles as u64));
        group.bench_with_input(BenchmarkId::from_parameter(triangles), &mesh, |b, mesh| {
            b.iter(|| lscm(mesh, &LscmOptions::DEFAULT).unwrap())
        });
    }
    group.finish();
}

criterion_group!(benches, bench_lscm);
criterion_main!(benches);
