//! Every pattern on every built-in example with a chosen solver per stage, as the README's
//! every-pattern table plus the time of each run:
//! `cargo run --release -p springgrid --example solver_table -- ADJUST RELAX [RELAX_TRIMMED]`
//! (each `verlet`, `projective`, `multilevel` or `auto`; RELAX_TRIMMED defaults to RELAX).
use std::time::Instant;

use springgrid::relaxation::Solver;
use springgrid::{Example, GridSize, Pattern, generate_with};

fn main() {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let solver = |i: usize, default: Solver| -> Solver {
        args.get(i)
            .map_or(default, |s| s.parse().expect("a solver name"))
    };
    let adjust = solver(0, Solver::default());
    let relax = solver(1, Solver::default());
    let relax_trimmed = solver(2, relax);
    // Optional: SOLVER_TABLE_SCALE multiplies each example's edge length (0.5: about four
    // times the nodes), SOLVER_TABLE_TOL sets the final relaxation's tolerance.
    let env = |k: &str| std::env::var(k).ok().and_then(|v| v.parse::<f64>().ok());
    let scale = env("SOLVER_TABLE_SCALE").unwrap_or(1.0);
    let tolerance = env("SOLVER_TABLE_TOL");
    // SOLVER_TABLE_ADJUST_TOL sets node adjustment's tolerance, SOLVER_TABLE_RING_GRID_EDGE
    // the ring's grid-edge factor.
    let adjust_tolerance = env("SOLVER_TABLE_ADJUST_TOL");
    let ring_grid_edge = env("SOLVER_TABLE_RING_GRID_EDGE");
    // SOLVER_TABLE_EXAMPLES: a comma-separated list of example names (default: all).
    let only = std::env::var("SOLVER_TABLE_EXAMPLES").ok();
    println!(
        "| example | pattern | nodes | mean q | min q | mean δ (°) | singular | mean l / requested | graded | warnings | ms | iterations |"
    );
    println!("|---|---|---:|---:|---:|---:|---:|---:|---|---|---:|---:|");
    let mut total = 0.0;
    for e in Example::ALL {
        if only
            .as_deref()
            .is_some_and(|o| !o.split(',').any(|n| n == e.name()))
        {
            continue;
        }
        let mesh = e.default_mesh();
        let inputs = e.grid_inputs();
        for p in [Pattern::M1, Pattern::M2, Pattern::M3, Pattern::M4] {
            let mut o = e.grid_options().with_pattern(p);
            if let GridSize::EdgeLength(l) = o.size {
                o.size = GridSize::EdgeLength(l * scale);
            }
            if let Some(t) = tolerance {
                o.relaxation.tolerance = t;
            }
            if let Some(t) = adjust_tolerance {
                o.node_adjustment.tolerance = t;
            }
            if let Some(f) = ring_grid_edge.filter(|_| e.is_ring()) {
                o.ring_grid_edge = f;
            }
            o.node_adjustment.solver = adjust;
            o.relaxation.solver = if inputs.trims.is_empty() {
                relax
            } else {
                relax_trimmed
            };
            let t = Instant::now();
            let r = generate_with(&mesh, &inputs, &o, &mut |_, _, _| true)
                .or_else(|_| {
                    // A three-sided lattice has no node adjustment and takes a solver only
                    // given to both stages.
                    o.node_adjustment.solver = o.relaxation.solver;
                    generate_with(&mesh, &inputs, &o, &mut |_, _, _| true)
                })
                .expect("a grid");
            let ms = t.elapsed().as_secs_f64() * 1e3;
            total += ms;
            let q = &r.quality;
            let ratio = match o.size {
                GridSize::EdgeLength(l) => format!("{:.3}", q.edge_length_mean.unwrap() / l),
                GridSize::Counts { .. } => "-".into(),
            };
            let warns: Vec<&str> = r
                .warnings
                .iter()
                .map(|w| w.kind.name())
                .filter(|k| *k != "step-limit")
                .collect();
            println!(
                "| {} | {} | {} | {:.4} | {:.3} | {:.2} | {} | {} | {} | {} | {:.0} | {} + {} |",
                e.name(),
                p,
                r.grid.nodes.len(),
                q.q_mean.unwrap(),
                q.q_min.unwrap(),
                q.delta_mean.unwrap(),
                q.singular_vertices,
                ratio,
                if r.resolved.size_control { "yes" } else { "no" },
                if warns.is_empty() {
                    "-".to_string()
                } else {
                    warns.join(", ")
                },
                ms,
                r.node_adjustment.iterations,
                r.relaxation.iterations
            );
        }
    }
    println!("total {total:.0} ms");
}
