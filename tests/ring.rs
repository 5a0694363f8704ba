//! Ringed surfaces (paper section 7.1) on the Sun Valley of section 9.1: the periodic node
//! matrix closes with no seam, and the grid meets the paper's Table 3 targets against the
//! mapping grid at the same mean edge length.

use springgrid::{
    Example, GridOptions, GridResult, GridSize, Pattern, SurfaceMesh, Topology, generate,
};

use crate::invariants;

fn sun_valley(pattern: Pattern) -> (SurfaceMesh, GridResult) {
    let ex = Example::SunValley;
    let mesh = ex.default_mesh();
    let options = GridOptions::DEFAULT
        .with_size(GridSize::EdgeLength(ex.default_edge_length()))
        .with_pattern(pattern);
    let r = generate(&mesh, &options, &mut |_, _, _| true).unwrap();
    (mesh, r)
}

#[test]
fn sun_valley_triangles_meet_table_3() {
    let (mesh, r) = sun_valley(Pattern::M4);
    assert_eq!(r.resolved.topology, Topology::Ring);
    invariants::check(&mesh, &r);
    let q = &r.quality;
    let l = q.edge_length_mean.unwrap();
    assert!((l - 2.5).abs() < 0.15, "mean edge {l}");
    assert!(q.q_mean.unwrap() >= 0.990, "{q}");
    assert!(q.q_std.unwrap() <= 0.0096, "{q}");
    assert_eq!(q.singular_vertices, 0);
    // The mapping grid with the same count around and the same mean edge length, in the
    // more fluent of its two triangle patterns.
    let mapping_delta = invariants::sun_valley_mapping_delta(r.resolved.n, l);
    let delta = q.delta_mean.unwrap();
    assert!(
        delta <= 1.3 * mapping_delta,
        "δ {delta} vs mapping {mapping_delta}"
    );
}

#[test]
fn ring_closes_without_seam_or_duplicate() {
    let (mesh, r) = sun_valley(Pattern::M1);
    invariants::check(&mesh, &r);
    let n = r.resolved.n as u32;
    assert!(r.initial.periodic);
    assert_eq!(r.initial.cols as u32, n);
    // Every node once: the grid has exactly rows x n nodes and rows - 1 rings of n quads, and
    // every interior node (rows 1..m) has four quads, column 0 included.
    let rows = r.initial.rows;
    assert_eq!(r.grid.nodes.len(), rows * n as usize);
    assert_eq!(r.grid.cells.len(), (rows - 1) * n as usize);
    let mut cells_at = vec![0; r.grid.nodes.len()];
    for c in &r.grid.cells {
        for &v in c.nodes() {
            cells_at[v as usize] += 1;
        }
    }
    for (i, &(row, _)) in r.matrix_node.iter().enumerate() {
        let want = if row == 0 || row as usize == rows - 1 {
            2
        } else {
            4
        };
        assert_eq!(cells_at[i], want, "node {i} at row {row}");
    }
    // The only boundary nodes are the two loops' rows, held on curves 0 (inner) and 1 (outer).
    for (i, b) in r.grid.boundary_nodes().into_iter().enumerate() {
        let row = r.matrix_node[i].0 as usize;
        assert_eq!(b, row == 0 || row == rows - 1);
        let want = match row {
            0 => Some(0),
            x if x == rows - 1 => Some(1),
            _ => None,
        };
        assert_eq!(r.constraints.node_curve[i], want);
    }
    assert!(r.quality.q_mean.unwrap() > 0.99, "{}", r.quality);
}

#[test]
fn a_ring_asked_for_as_a_patch_is_refused() {
    let mesh = Example::SunValley.mesh(40, 10);
    let options = GridOptions::DEFAULT.with_topology(Topology::Patch);
    let err = generate(&mesh, &options, &mut |_, _, _| true).unwrap_err();
    assert!(err.to_string().contains("2"), "{err}");
    let patch = Example::Patch.mesh(10, 10);
    let err = generate(
        &patch,
        &GridOptions::DEFAULT.with_topology(Topology::Ring),
        &mut |_, _, _| true,
    )
    .unwrap_err();
    assert!(err.to_string().contains("boundary loop"), "{err}");
}

#[test]
fn nodes_slide_round_the_loops_joint_without_sticking() {
    // M3 shears the rows round the ring, so loop nodes cross the loops' joint (their first and
    // last point): none may stick there on top of another.
    let (mesh, r) = sun_valley(Pattern::M3);
    invariants::check(&mesh, &r);
    let l = r.quality.edge_length_mean.unwrap();
    let on_loops: Vec<usize> = (0..r.grid.nodes.len())
        .filter(|&i| r.constraints.node_curve[i].is_some())
        .collect();
    for (k, &a) in on_loops.iter().enumerate() {
        for &b in &on_loops[..k] {
            let d = r.grid.nodes[a].distance(r.grid.nodes[b]);
            assert!(d > 0.3 * l, "loop nodes {a} and {b} are {d} apart");
        }
    }
    assert!(r.quality.q_min.unwrap() > 0.5, "{}", r.quality);
}
