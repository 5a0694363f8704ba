//! Time per stage of one `generate` of the patch at about 8,000 nodes on its 43,200-triangle
//! mesh (the mesh of the "against flatten" benchmark), three runs, with stage boundaries
//! taken from the progress callback:
//! `cargo run --release -p springgrid --example stage_times -- [default|verlet|multilevel|projective]`
//! (`default`: the library's per-stage solvers; a name: that solver on both stages).
//! `STAGE_TIMES_TOL` sets the final relaxation's tolerance. A look, not a benchmark: the
//! benchmark is `cargo bench -p springgrid --bench pipeline -- "against flatten"`.
use std::time::Instant;

use springgrid::relaxation::Solver;
use springgrid::{CornerSpec, Example, GridOptions, GridSize, Stage, generate};

fn main() {
    let arg = std::env::args().nth(1).unwrap_or_else(|| "default".into());
    let solver: Option<Solver> = (arg != "default").then(|| arg.parse().expect("a solver name"));
    let (nu, nv) = (180, 120);
    let mesh = Example::Patch.mesh(nu, nv);
    let mut opts = GridOptions::DEFAULT
        .with_size(GridSize::EdgeLength(0.6))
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
    for _ in 0..3 {
        let t0 = Instant::now();
        // (stage, its start in seconds); the first entry is the set-up before any stage.
        let mut starts: Vec<(Option<Stage>, f64)> = vec![(None, 0.0)];
        let r = generate(&mesh, &opts, &mut |stage, iteration, _| {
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
