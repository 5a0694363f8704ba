//! Scratch: quality against iteration budget.
use springgrid::*;

fn main() {
    let ex = Example::Patch;
    let mesh = ex.default_mesh();
    let args: Vec<String> = std::env::args().collect();
    let mass: Option<f64> = args.get(1).and_then(|s| s.parse().ok());
    for iters in [50, 100, 200, 400, 800, 1600] {
        let mut opts = GridOptions::DEFAULT.with_size(GridSize::EdgeLength(ex.default_edge_length())).with_max_iterations(iters);
        opts.node_adjustment.mass = mass;
        opts.relaxation.mass = mass;
        let t = std::time::Instant::now();
        let mut last = (0, 0.0);
        let r = generate(&mesh, &opts, &mut |s, i, res| { if s == Stage::NodeAdjustment && i % 100 == 0 { last = (i, res); } true }).unwrap();
        let q = &r.quality;
        println!("{iters}: q={:.4} d={:.2} adj res={:.1e} rel it={} res={:.1e} mass={:.1} dt={:.3} {:.2}s",
            q.q_mean.unwrap(), q.delta_mean.unwrap(), r.node_adjustment.residual, r.relaxation.iterations, r.relaxation.residual,
            r.node_adjustment.mass, r.node_adjustment.time_step, t.elapsed().as_secs_f64());
    }
}
