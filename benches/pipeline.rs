//! Benchmarks of LSCM, relaxation and the whole pipeline at three sizes, of section 7's cases
//! (ring, trims, three-sided) against their untrimmed surfaces, and of the closest-point query
//! against its brute-force baseline. Run with `cargo bench -p springgrid`.
//! Results and how to read them: benches/README.md.

use std::hint::black_box;
use std::time::Duration;

use criterion::{BenchmarkId, Criterion, Throughput, criterion_group, criterion_main};
use springgrid::geometry::{SurfaceIndex, closest_on_triangle};
use springgrid::relaxation::{Constraints, SpringNet, relax};
use springgrid::{
    CornerSpec, Example, GridInputs, GridOptions, GridSize, RelaxOptions, generate, generate_with,
    lscm,
};

/// (label, mesh resolution nu x nv, target edge length): about 500, 2,000 and 10,000 nodes
/// on about 2,500, 12,000 and 50,000 triangles.
const SIZES: [(&str, usize, usize, f64); 3] = [
    ("500 nodes / 2.4k tris", 40, 30, 2.4),
    ("2k nodes / 12k tris", 90, 66, 1.2),
    ("10k nodes / 50k tris", 200, 125, 0.55),
];

fn options(nu: usize, nv: usize, l: f64) -> GridOptions {
    GridOptions::DEFAULT
        .with_size(GridSize::EdgeLength(l))
        .with_corners(CornerSpec::Vertices(Example::corner_vertices(nu, nv)))
}

fn bench_lscm(c: &mut Criterion) {
    let mut g = c.benchmark_group("lscm");
    g.sample_size(10).measurement_time(Duration::from_secs(3));
    for (label, nu, nv, _) in SIZES {
        let mesh = Example::Patch.mesh(nu, nv);
        g.throughput(Throughput::Elements(mesh.triangles().len() as u64));
        g.bench_function(BenchmarkId::from_parameter(label), |b| {
            b.iter(|| lscm::lscm(black_box(&mesh), &lscm::LscmOptions::DEFAULT).unwrap())
        });
    }
    g.finish();
}

fn bench_relaxation(c: &mut Criterion) {
    let mut g = c.benchmark_group("relaxation (100 steps)");
    g.sample_size(10).measurement_time(Duration::from_secs(3));
    for (label, nu, nv, l) in SIZES {
        let mesh = Example::Patch.mesh(nu, nv);
        let r = generate(&mesh, &options(nu, nv, l), &mut |_, _, _| true).unwrap();
        let surface = SurfaceIndex::new(&mesh);
        let net = SpringNet::new(&r.grid).with_lines(r.lines.clone());
        let constraints = Constraints::surface_only(r.grid.nodes.len());
        let opts = RelaxOptions::DEFAULT
            .with_max_iterations(100)
            .with_tolerance(0.0);
        // Throughput in node-iterations: criterion reports them per second.
        g.throughput(Throughput::Elements(100 * r.grid.nodes.len() as u64));
        g.bench_function(BenchmarkId::from_parameter(label), |b| {
            b.iter(|| {
                let mut grid = r.initial.quad_grid();
                grid.cells = r.grid.cells.clone();
                grid.nodes = r.initial.positions.clone();
                relax(
                    &mut grid,
                    &net,
                    &surface,
                    &constraints,
                    &opts,
                    &mut |_, _| true,
                )
                .unwrap()
            })
        });
    }
    g.finish();
}

fn bench_pipeline(c: &mut Criterion) {
    let mut g = c.benchmark_group("pipeline");
    g.sample_size(10).measurement_time(Duration::from_secs(5));
    for (label, nu, nv, l) in SIZES {
        let mesh = Example::Patch.mesh(nu, nv);
        let opts = options(nu, nv, l);
        g.bench_function(BenchmarkId::from_parameter(label), |b| {
            b.iter(|| generate(black_box(&mesh), &opts, &mut |_, _, _| true).unwrap())
        });
    }
    g.finish();
}

/// The whole pipeline against `flatten` (LSCM and its angle distortion) of the same
/// 43,200-triangle patch mesh at about 8,000 nodes, each relaxation solver, in the same run
/// (issue 11's target: generate at most 2.5x flatten). The ratio of medians of five timed
/// runs is printed once per solver; criterion times each beside it.
fn bench_against_flatten(c: &mut Criterion) {
    use springgrid::relaxation::Solver;
    use std::time::Instant;
    let (nu, nv) = (180, 120);
    let mesh = Example::Patch.mesh(nu, nv);
    let flatten = || {
        let p = lscm::lscm(&mesh, &lscm::LscmOptions::DEFAULT).unwrap();
        lscm::angle_distortion(&mesh, &p.uv)
    };
    let median = |f: &mut dyn FnMut()| {
        let mut t: Vec<f64> = (0..5)
            .map(|_| {
                let t0 = Instant::now();
                f();
                t0.elapsed().as_secs_f64()
            })
            .collect();
        t.sort_by(f64::total_cmp);
        t[2]
    };
    let base = median(&mut || {
        black_box(flatten());
    });
    let mut g = c.benchmark_group("generate against flatten (8k nodes, 43k tris)");
    g.sample_size(10).measurement_time(Duration::from_secs(5));
    g.bench_function("flatten", |b| b.iter(|| black_box(flatten())));
    // Per stage (node adjustment, relaxation): the two solvers and the mixed candidates of a
    // per-stage default.
    for (adjust, relax) in [
        (Solver::Verlet, Solver::Verlet),
        (Solver::Multilevel, Solver::Multilevel),
        (Solver::Multilevel, Solver::Verlet),
        (Solver::Verlet, Solver::Multilevel),
    ] {
        let solver = if adjust == relax {
            adjust.name().to_string()
        } else {
            format!("{adjust}+{relax}")
        };
        let mut opts = options(nu, nv, 0.6);
        opts.node_adjustment.solver = adjust;
        opts.relaxation.solver = relax;
        let r = generate(&mesh, &opts, &mut |_, _, _| true).unwrap();
        let t = median(&mut || {
            black_box(generate(&mesh, &opts, &mut |_, _, _| true).unwrap());
        });
        eprintln!(
            "generate ({solver}, {} nodes, {} + {} iterations) / flatten = {:.3} s / {:.3} s = {:.2}x",
            r.grid.nodes.len(),
            r.node_adjustment.iterations,
            r.relaxation.iterations,
            t,
            base,
            t / base
        );
        g.bench_function(BenchmarkId::new("generate", &solver), |b| {
            b.iter(|| generate(black_box(&mesh), &opts, &mut |_, _, _| true).unwrap())
        });
    }
    g.finish();
}

/// Section 7's cases against the untrimmed grid of the same surface, in the same run: the ratio
/// trimmed / untrimmed is the cost of filtering and of the trim constraints.
fn bench_complex_boundaries(c: &mut Criterion) {
    let mut g = c.benchmark_group("complex boundaries");
    g.sample_size(10).measurement_time(Duration::from_secs(5));
    for ex in [
        Example::SunValley,
        Example::SunValleyTrimmed,
        Example::Patch,
        Example::PatchHole,
        Example::ThreeSided,
    ] {
        let mesh = ex.default_mesh();
        let mut opts =
            GridOptions::DEFAULT.with_size(GridSize::EdgeLength(ex.default_edge_length()));
        if let Some(c) = ex.default_corners() {
            opts = opts.with_corners(CornerSpec::Vertices(c));
        }
        let inputs = GridInputs {
            trims: ex.trims(),
            ..GridInputs::default()
        };
        g.bench_function(BenchmarkId::from_parameter(ex.name()), |b| {
            b.iter(|| generate_with(black_box(&mesh), &inputs, &opts, &mut |_, _, _| true).unwrap())
        });
    }
    g.finish();
}

/// The warm-started closest point against the cold hierarchy search and brute force, on the
/// 50k-triangle mesh: the ratio is what the relaxation's surface projection saves.
fn bench_closest_point(c: &mut Criterion) {
    let mesh = Example::Patch.mesh(200, 125);
    let index = SurfaceIndex::new(&mesh);
    let queries: Vec<_> = (0..1000)
        .map(|k| {
            let (u, v) = ((k % 37) as f64 / 37.0 + 0.01, (k / 37) as f64 / 28.0 + 0.01);
            Example::Patch.point(u, v) + springgrid::DVec3::new(0.01, -0.02, 0.03)
        })
        .collect();
    let hints: Vec<u32> = queries
        .iter()
        .map(|&p| index.closest_point_exact(p).triangle)
        .collect();
    let mut g = c.benchmark_group("closest point (1000 queries, 50k tris)");
    g.sample_size(10).measurement_time(Duration::from_secs(3));
    g.bench_function("warm walk", |b| {
        b.iter(|| {
            queries
                .iter()
                .zip(&hints)
                .map(|(&p, &h)| index.closest_point(p, Some(h)).distance_squared)
                .sum::<f64>()
        })
    });
    g.bench_function("hierarchy", |b| {
        b.iter(|| {
            queries
                .iter()
                .map(|&p| index.closest_point_exact(p).distance_squared)
                .sum::<f64>()
        })
    });
    g.bench_function("brute force (100 queries)", |b| {
        b.iter(|| {
            queries[..100]
                .iter()
                .map(|&p| {
                    (0..mesh.triangles().len())
                        .map(|t| {
                            let [a, bb, cc] = mesh.triangle_points(t);
                            closest_on_triangle(p, a, bb, cc).0.distance_squared(p)
                        })
                        .fold(f64::INFINITY, f64::min)
                })
                .sum::<f64>()
        })
    });
    g.finish();
}

criterion_group!(
    benches,
    bench_lscm,
    bench_relaxation,
    bench_pipeline,
    bench_against_flatten,
    bench_complex_boundaries,
    bench_closest_point
);
criterion_main!(benches);
