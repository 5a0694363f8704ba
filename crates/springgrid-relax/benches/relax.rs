//! Relaxation to the default tolerance with each solver on the pipeline's own grids: the
//! built-in patch at about 1k, 4k, 16k and 64k nodes, node adjustment (the quad grid from the
//! initial node positions) and the final relaxation (the connected M4 grid from the same
//! positions), with the pipeline's constraints and fairness lines.
//! Run with `cargo bench -p springgrid-relax --bench relax`; iterations to converge are
//! printed once per case, the throughput is in node-steps per second. A run that does not
//! converge within the guard is reported and not timed. For `multilevel` an iteration is a
//! V-cycle, so its node-steps per second count cycles. `RELAX_BENCH_SIZES=1k,4k` limits
//! the sizes set up (the 64k grid takes a while to generate).

use std::hint::black_box;
use std::time::Duration;

use criterion::{BenchmarkId, Criterion, Throughput, criterion_group, criterion_main};
use springgrid::geometry::{Grid, SurfaceIndex};
use springgrid::relaxation::{Constraints, RelaxReport, Solver, SpringNet, relax};
use springgrid::{CornerSpec, Example, GridOptions, GridSize, RelaxOptions, generate};

/// (label, target edge length, mesh refinement of the default 90 x 60 patch mesh).
const SIZES: [(&str, f64, usize); 4] = [
    ("1k", 1.7, 1),
    ("4k", 0.85, 1),
    ("16k", 0.42, 2),
    ("64k", 0.21, 3),
];

/// Guard of the benchmark runs: a solver that does not converge is reported, not timed forever.
const GUARD: usize = 3_000;

struct Case {
    label: String,
    grid: Grid,
    net: SpringNet,
    constraints: Constraints,
    surface: SurfaceIndex,
}

fn cases() -> Vec<Case> {
    let mut out = Vec::new();
    let only = std::env::var("RELAX_BENCH_SIZES").ok();
    for (label, edge, scale) in SIZES {
        if only
            .as_ref()
            .is_some_and(|o| !o.split(',').any(|s| s == label))
        {
            continue;
        }
        let (nu, nv) = Example::Patch.default_resolution();
        let (nu, nv) = (nu * scale, nv * scale);
        let mesh = Example::Patch.mesh(nu, nv);
        let options = GridOptions::DEFAULT
            .with_size(GridSize::EdgeLength(edge))
            .with_corners(CornerSpec::Vertices(Example::corner_vertices(nu, nv)));
        let r = generate(&mesh, &options, &mut |_, _, _| true).unwrap();
        let surface = SurfaceIndex::new(&mesh);
        let quad = r.initial.quad_grid();
        let mut connected = quad.clone();
        connected.cells = r.grid.cells.clone();
        let nodes = r.grid.nodes.len();
        assert_eq!(
            quad.nodes.len(),
            nodes,
            "the untrimmed patch keeps every matrix node"
        );
        for (stage, grid) in [("node adjustment", quad), ("relaxation", connected)] {
            out.push(Case {
                label: format!("{stage} {label} ({nodes} nodes)"),
                // The matrix coordinates let Solver::Multilevel coarsen the grid.
                net: SpringNet::new(&grid)
                    .with_lines(r.lines.clone())
                    .with_matrix_nodes(r.matrix_node.clone(), None)
                    .unwrap(),
                grid,
                constraints: r.constraints.clone(),
                surface: surface.clone(),
            });
        }
    }
    out
}

fn run(case: &Case, solver: Solver) -> RelaxReport {
    let opts = RelaxOptions::DEFAULT
        .with_solver(solver)
        .with_max_iterations(GUARD);
    let mut grid = case.grid.clone();
    relax(
        &mut grid,
        &case.net,
        &case.surface,
        &case.constraints,
        &opts,
        &mut |_, _| true,
    )
    .unwrap()
}

fn bench_relax(c: &mut Criterion) {
    let mut g = c.benchmark_group("relax to 1e-4");
    g.sample_size(10)
        .measurement_time(Duration::from_secs(5))
        .warm_up_time(Duration::from_millis(500));
    for case in cases() {
        for solver in Solver::ALL {
            let r = run(&case, solver);
            eprintln!(
                "{} {}: {} iterations, residual {:.1e}, converged {}, hit the {GUARD}-step guard {}",
                case.label, solver, r.iterations, r.residual, r.converged, r.hit_step_limit
            );
            if !r.converged {
                continue;
            }
            g.throughput(Throughput::Elements(
                (r.iterations.max(1) * case.grid.nodes.len()) as u64,
            ));
            g.bench_function(BenchmarkId::new(solver.name(), &case.label), |b| {
                b.iter(|| run(black_box(&case), solver))
            });
        }
    }
    g.finish();
}

criterion_group!(benches, bench_relax);
criterion_main!(benches);
