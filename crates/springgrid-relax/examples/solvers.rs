//! Runs the whole pipeline on a built-in example with each solver and prints, per run, the
//! iterations, residual and time of both relaxation stages and the grid quality.
//!
//! `cargo run --release -p springgrid-relax --example solvers -- [EXAMPLE] [EDGE] [PATTERN] [SOLVERS] [TOL] [MESH_SCALE]`
//! e.g. `-- patch 0.42 m4 verlet,projective 1e-4 2` (defaults: patch, the example's edge
//! length, m4, both solvers, the default tolerance, the default mesh).

use std::time::Instant;

use springgrid::{
    CornerSpec, Example, GridInputs, GridOptions, GridSize, Pattern, RelaxOptions, Stage,
    generate_with, relaxation::Solver,
};

fn main() {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let arg = |i: usize| args.get(i).map(String::as_str);
    let example: Example = arg(0).unwrap_or("patch").parse().unwrap();
    let edge: f64 = arg(1).map_or(example.default_edge_length(), |s| s.parse().unwrap());
    let pattern: Pattern = arg(2).unwrap_or("m4").parse().unwrap();
    let solvers: Vec<Solver> = arg(3)
        .unwrap_or("verlet,projective")
        .split(',')
        .map(|s| s.parse().unwrap())
        .collect();
    let tol: f64 = arg(4).map_or(RelaxOptions::DEFAULT_TOLERANCE, |s| s.parse().unwrap());
    let scale: usize = arg(5).map_or(1, |s| s.parse().unwrap());
    let (nu, nv) = example.default_resolution();
    let mesh = example.mesh(nu * scale, nv * scale);
    let inputs = GridInputs {
        trims: example.trims(),
        ..GridInputs::default()
    };
    for solver in solvers {
        let mut options = GridOptions::DEFAULT
            .with_size(GridSize::EdgeLength(edge))
            .with_pattern(pattern);
        if example.default_corners().is_some() {
            options = options.with_corners(CornerSpec::Vertices(Example::corner_vertices(
                nu * scale,
                nv * scale,
            )));
        }
        for stage in [&mut options.node_adjustment, &mut options.relaxation] {
            stage.solver = solver;
            stage.tolerance = tol;
            stage.max_iterations = std::env::var("SG_MAXIT")
                .ok()
                .and_then(|s| s.parse().ok())
                .unwrap_or(20_000);
        }
        if let Ok(s) = std::env::var("SG_ADJ_SOLVER") {
            options.node_adjustment.solver = s.parse().unwrap();
        }
        if let Ok(s) = std::env::var("SG_COEFF") {
            let v: Vec<f64> = s.split(',').map(|x| x.parse().unwrap()).collect();
            for st in [&mut options.node_adjustment, &mut options.relaxation] {
                st.coefficients.k_f = v[0];
                st.coefficients.k_v = v[1];
                st.coefficients.k_fair = v[2];
            }
        }
        if let Ok(s) = std::env::var("SG_REL_TOL") {
            options.relaxation.tolerance = s.parse().unwrap();
        }
        let mut times = [0.0f64; 2];
        let mut last = (Stage::Parameterization, Instant::now());
        let t0 = Instant::now();
        let trace = std::env::var("SG_TRACE").is_ok();
        let r = generate_with(&mesh, &inputs, &options, &mut |stage, it, res| {
            if trace && matches!(stage, Stage::NodeAdjustment | Stage::Relaxation) {
                eprintln!("{stage:?} {it} {res:.3e}");
            }
            if stage != last.0 {
                let dt = last.1.elapsed().as_secs_f64();
                match last.0 {
                    Stage::NodeAdjustment => times[0] += dt,
                    Stage::Relaxation => times[1] += dt,
                    _ => {}
                }
                last = (stage, Instant::now());
            }
            true
        })
        .unwrap();
        let total = t0.elapsed().as_secs_f64();
        if last.0 == Stage::Relaxation {
            times[1] += last.1.elapsed().as_secs_f64();
        }
        let q = &r.quality;
        let (a, b) = (r.node_adjustment, r.relaxation);
        println!(
            "{:12} {:5} {:3} {:10} nodes={:6} adj it={:5} res={:.1e} conv={} t={:.3}s | rel it={:5} res={:.1e} conv={} t={:.3}s | total={:.3}s q={:.4} min={:.3} d={:.2}",
            example.name(),
            edge,
            pattern.name(),
            solver.name(),
            r.grid.nodes.len(),
            a.iterations,
            a.residual,
            a.converged,
            times[0],
            b.iterations,
            b.residual,
            b.converged,
            times[1],
            total,
            q.q_mean.unwrap_or(f64::NAN),
            q.q_min.unwrap_or(f64::NAN),
            q.delta_mean.unwrap_or(f64::NAN),
        );
    }
}
