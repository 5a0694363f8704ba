//! Scratch: residual trace.
use springgrid::*;

fn main() {
    let args: Vec<String> = std::env::args().collect();
    let mass: Option<f64> = args.get(1).and_then(|s| s.parse().ok());
    let dt: Option<f64> = args.get(2).and_then(|s| s.parse().ok());
    let ex = Example::Patch;
    let mesh = ex.mesh(200, 125);
    let mut opts = GridOptions::DEFAULT.with_size(GridSize::EdgeLength(0.55)).with_max_iterations(600);
    opts.node_adjustment.mass = mass; opts.node_adjustment.time_step = dt;
    opts.relaxation.mass = mass; opts.relaxation.time_step = dt;
    let r = generate(&mesh, &opts, &mut |s, i, r| { if i % 50 == 0 && i > 0 { print!("{}{i}:{r:.1e} ", &s.name()[..1]); } true }).unwrap();
    println!("\nmass {} dt {} q {:.4} d {:.2}", r.node_adjustment.mass, r.node_adjustment.time_step, r.quality.q_mean.unwrap(), r.quality.delta_mean.unwrap());
}
