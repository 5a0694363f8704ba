//! Scratch: the quality of every pattern on the built-in patch.
use springgrid::*;

fn main() {
    let args: Vec<String> = std::env::args().collect();
    let kg: f64 = args.get(1).and_then(|s| s.parse().ok()).unwrap_or(280.0);
    let kfair: f64 = args.get(2).and_then(|s| s.parse().ok()).unwrap_or(0.0);
    let ex = Example::Patch;
    let mesh = ex.default_mesh();
    for pattern in [Pattern::M1, Pattern::M3, Pattern::M4] {
        let c = SpringCoefficients::DEFAULT.with_k_g(kg).with_k_fair(kfair);
        let opts = GridOptions::DEFAULT
            .with_size(GridSize::EdgeLength(ex.default_edge_length()))
            .with_pattern(pattern)
            .with_fairness(kfair);
        let _ = c;
        let t = std::time::Instant::now();
        let r = generate(&mesh, &opts, &mut |_, _, _| true).unwrap();
        let q = &r.quality;
        println!(
            "{pattern}: n={} m={} nodes={} q={:.4} s={:.4} qmin={:.3} delta={:.2} sing={} it={}+{} res={:.1e} {:.2}s",
            r.resolved.n, r.resolved.m, q.node_count, q.q_mean.unwrap(), q.q_std.unwrap(), q.q_min.unwrap(),
            q.delta_mean.unwrap_or(f64::NAN), q.singular_vertices, r.node_adjustment.iterations, r.relaxation.iterations,
            r.relaxation.residual, t.elapsed().as_secs_f64()
        );
        if pattern == Pattern::M1 || pattern == Pattern::M4 {
            let mapping = ex.mapping_nodes(r.resolved.m + 2, r.resolved.n + 2);
            let g = connection::connect(&mapping, &ConnectOptions::DEFAULT.with_pattern(pattern)).unwrap().grid;
            let q = quality::evaluate(&g);
            println!("   mapping {pattern}: q={:.4} s={:.4} delta={:.2}", q.q_mean.unwrap(), q.q_std.unwrap(), q.delta_mean.unwrap());
        }
    }
}
