//! Time per stage of one `generate` of the patch at about 8,000 nodes on its 43,200-triangle
//! mesh (the mesh of the "against flatten" benchmark), three runs, with stage boundaries
//! taken from the progress callback:
//! `cargo run --release -p springgrid --example stage_times -- [default|verlet|multilevel|projective]`
//! (`default`: the library's per-stage solvers; a name: that solver on both stages).
//! `STAGE_TIMES_TOL` sets the final relaxation's tolerance, `STAGE_TIMES_SCALE` the size (a
//! finer mesh and edge by that factor: 2.83 gives about 64k nodes), `STAGE_TIMES_TRACE=1`
//! prints the final relaxation's residual per iteration. A look, not a benchmark: the
//! benchmark is `cargo bench -p springgrid --bench pipeline -- "against flatten"`.
use std::time::Instant;

use springgrid::relaxation::Solver;
use springgrid::{CornerSpec, Example, GridOptions, GridSize, Stage, generate};

fn main() {
    let arg = std::env::args().nth(1).unwrap_or_else(|| "default".into());
    let solver: Option<Solver> = (arg != "default").then(|| arg.parse().expect("a solver name"));
    // STAGE_TIMES_SCALE k: a k times finer mesh and k^2 times the nodes (2: about 32k nodes,
    // 2.83: about 64k).
    let k: f64 = std::env::var("STAGE_TIMES_SCALE")
        .ok()
        .and_then(|t| t.parse().ok())
        .unwrap_or(1.0);
    let (nu, nv) = ((180.0 * k).round() as usize, (120.0 * k).round() as usize);
    let mesh = Example::Patch.mesh(nu, nv);
    let mut opts = GridOptions::DEFAULT
        .with_size(GridSize::EdgeLength(0.6 / k))
        .with_corners(CornerSpec::Vertices(Example::corner_vertices(nu, nv)));
    if let Some(s) = solver {
        opts.node_adjustment.solver = s;
        opts.relaxation.solver = s;
    }
    if let Some(t) = std::env::var("STAGE_TIMES_TOL")
        .ok()
        .and_then(|t| t.parse().ok())
    {
        opts.relaxation.tolerance = t;
    }
    let trace = std::env::var("STAGE_TIMES_TRACE").is_ok();
    for _ in 0..3 {
        let t0 = Instant::now();
        // (stage, its start in seconds); the first entry is the set-up before any stage.
        let mut starts: Vec<(Option<Stage>, f64)> = vec![(None, 0.0)];
        let r = generate(&mesh, &opts, &mut |stage, iteration, residual| {
            if trace && stage == Stage::Relaxation {
                eprint!("{iteration}:{residual:.1e} ");
            }
            if iteration == 0 && starts.last().is_none_or(|(s, _)| *s != Some(stage)) {
                starts.push((Some(stage), t0.elapsed().as_secs_f64()));
            }
            true
        })
        .expect("a grid");
        let total = t0.elapsed().as_secs_f64();
        println!(
            "total {:.1} ms, {} nodes, {} + {} iterations ({} + {})",
            total * 1e3,
            r.grid.nodes.len(),
            r.node_adjustment.iterations,
            r.relaxation.iterations,
            r.node_adjustment.solver,
            r.relaxation.solver,
        );
        let ends = starts.iter().skip(1).map(|s| s.1).chain([total]);
        let parts: Vec<String> = starts
            .iter()
            .zip(ends)
            .map(|((stage, start), end)| {
                let name = stage.map_or("set-up", |s| s.name());
                format!("{name} {:.1} ms", (end - start) * 1e3)
            })
            .collect();
        println!("  {}", parts.join(", "));
    }
}
