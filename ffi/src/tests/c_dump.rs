//! The C test `tests/c/test_api.c` writes what `sg_generate` gave it on the patch example to
//! the file named by `SPRINGGRID_C_DUMP`; this test recomputes the same with the Rust API and
//! compares every number's bits. `tests/c/run.sh` runs it right after the C programs; without
//! the variable (plain `cargo test`) there is nothing to compare and it returns early.

use springgrid::{Cell, Example, GridOptions, GridSize, generate};

/// Must match `dump_generate` in tests/c/test_api.c.
const NU: usize = 30;
const NV: usize = 20;
const EDGE_LENGTH: f64 = 3.0;

#[test]
fn c_dump_matches_rust_api() {
    let Ok(path) = std::env::var("SPRINGGRID_C_DUMP") else {
        return;
    };
    let text = std::fs::read_to_string(&path).unwrap();
    let mesh = Example::Patch.mesh(NU, NV);
    let r = generate(
        &mesh,
        &GridOptions::DEFAULT.with_size(GridSize::EdgeLength(EDGE_LENGTH)),
        &mut |_, _, _| true,
    )
    .unwrap();
    let mut want = String::new();
    let hex = |x: f64| format!("{:016x}", x.to_bits());
    want.push_str(&format!("nodes {}\n", r.grid.nodes.len()));
    for p in &r.grid.nodes {
        want.push_str(&format!("{} {} {}\n", hex(p.x), hex(p.y), hex(p.z)));
    }
    want.push_str(&format!("cells {}\n", r.grid.cells.len()));
    for c in &r.grid.cells {
        let v = match *c {
            Cell::Tri([a, b, c]) => [a, b, c, u32::MAX],
            Cell::Quad(q) => q,
        };
        want.push_str(&format!("{} {} {} {}\n", v[0], v[1], v[2], v[3]));
    }
    want.push_str(&format!("q {}\n", r.quality.cell_q.len()));
    for &q in &r.quality.cell_q {
        want.push_str(&format!("{}\n", hex(q)));
    }
    want.push_str(&format!("delta {}\n", r.quality.vertex_fluency.len()));
    for f in &r.quality.vertex_fluency {
        want.push_str(&match f {
            Some(f) => format!("{}\n", hex(f.delta)),
            None => "none\n".to_owned(),
        });
    }
    let o = |x: Option<f64>| hex(x.unwrap_or(f64::NAN));
    want.push_str(&format!(
        "summary {} {} {} {} {}\n",
        o(r.quality.q_mean),
        o(r.quality.q_std),
        o(r.quality.delta_mean),
        o(r.quality.edge_length_mean),
        r.quality.singular_vertices
    ));
    want.push_str(&format!(
        "iterations {} {} {} {}\n",
        r.node_adjustment.iterations,
        hex(r.node_adjustment.residual),
        r.relaxation.iterations,
        hex(r.relaxation.residual)
    ));
    assert!(
        text == want,
        "the C ABI's result in {path} differs from the Rust API's"
    );
}
