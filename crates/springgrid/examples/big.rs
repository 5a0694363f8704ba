//! Scratch: the 10k-node case, stage timings.
use springgrid::*;

fn main() {
    let args: Vec<String> = std::env::args().collect();
    let iters: usize = args.get(1).and_then(|s| s.parse().ok()).unwrap_or(2000);
    let tol: f64 = args.get(2).and_then(|s| s.parse().ok()).unwrap_or(1e-5);
    let ex = Example::Patch;
    let mesh = ex.mesh(200, 125);
    let mut opts = GridOptions::DEFAULT.with_size(GridSize::EdgeLength(0.55)).with_max_iterations(iters);
    opts.node_adjustment.tolerance = tol;
    opts.relaxation.tolerance = tol;
    let t = std::time::Instant::now();
    let mut marks = Vec::new();
    let r = generate(&mesh, &opts, &mut |s, i, _| { if i == 0 { marks.push((s, t.elapsed().as_secs_f64())); } true }).unwrap();
    let q = &r.quality;
    println!("nodes={} q={:.4} d={:.2} it={}+{} res={:.1e}/{:.1e} total {:.3}s", q.node_count, q.q_mean.unwrap(), q.delta_mean.unwrap(),
        r.node_adjustment.iterations, r.relaxation.iterations, r.node_adjustment.residual, r.relaxation.residual, t.elapsed().as_secs_f64());
    for (s, at) in marks { println!("  {:>16} starts at {at:.3}s", s.name()); }
}
