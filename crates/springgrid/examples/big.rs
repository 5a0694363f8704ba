//! Scratch: the 10k-node case with default options, stage timings.
use springgrid::*;

fn main() {
    let args: Vec<String> = std::env::args().collect();
    let adj: usize = args.get(1).and_then(|s| s.parse().ok()).unwrap_or(GridOptions::DEFAULT_ADJUSTMENT_ITERATIONS);
    let rel: usize = args.get(2).and_then(|s| s.parse().ok()).unwrap_or(RelaxOptions::DEFAULT_MAX_ITERATIONS);
    let ex = Example::Patch;
    let mesh = ex.mesh(200, 125);
    let mut opts = GridOptions::DEFAULT.with_size(GridSize::EdgeLength(0.55)).with_corners(CornerSpec::Vertices(Example::corner_vertices(200, 125)));
    opts.node_adjustment.max_iterations = adj;
    opts.relaxation.max_iterations = rel;
    let t = std::time::Instant::now();
    let mut marks = Vec::new();
    let r = generate(&mesh, &opts, &mut |s, i, _| { if i == 0 { marks.push((s, t.elapsed().as_secs_f64())); } true }).unwrap();
    let q = &r.quality;
    println!("nodes={} q={:.4} s={:.4} d={:.2} it={}+{} res={:.1e}/{:.1e} total {:.3}s", q.node_count, q.q_mean.unwrap(), q.q_std.unwrap(), q.delta_mean.unwrap(),
        r.node_adjustment.iterations, r.relaxation.iterations, r.node_adjustment.residual, r.relaxation.residual, t.elapsed().as_secs_f64());
    for (s, at) in marks { print!("{}@{at:.3} ", s.name()); }
    println!();
}
