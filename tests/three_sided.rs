//! Surfaces with three boundary curves (paper 7.2, Figs. 20-21). Triangle patterns get a
//! triangular lattice whose lines run parallel to the three sides, M1 quads three patches
//! meeting at the centre: no degenerate corner, so no cells cluster at one and no polylines
//! need recombining.

use springgrid::{Example, GridOptions, GridSize, Pattern, Topology, generate};

use crate::invariants;

#[test]
fn the_triangle_lattice_is_regular_and_does_not_cluster_at_a_corner() {
    let ex = Example::ThreeSided;
    let mesh = ex.default_mesh();
    let options = GridOptions::DEFAULT
        .with_size(GridSize::EdgeLength(ex.default_edge_length()))
        .with_pattern(Pattern::M4);
    let r = generate(&mesh, &options, &mut |_, _, _| true).unwrap();
    assert_eq!(r.resolved.topology, Topology::ThreeSided);
    invariants::check(&mesh, &r);
    let q = &r.quality;
    assert!(q.q_mean.unwrap() > 0.99 && q.q_min.unwrap() > 0.9, "{q}");
    assert!(q.delta_mean.unwrap() < 3.0, "{q}");
    let l = q.edge_length_mean.unwrap();
    assert!((l - ex.default_edge_length()).abs() < 0.15 * l, "{l}");
    // The cells at each corner are as large as the rest: nothing clusters.
    for p in &r.constraints.points {
        let at: Vec<f64> = r
            .grid
            .cells
            .iter()
            .filter(|c| c.nodes().contains(&p.node))
            .map(|c| {
                let v = c.nodes();
                (0..v.len())
                    .map(|k| {
                        r.grid.nodes[v[k] as usize]
                            .distance(r.grid.nodes[v[(k + 1) % v.len()] as usize])
                    })
                    .sum::<f64>()
                    / v.len() as f64
            })
            .collect();
        assert_eq!(at.len(), 1, "a lattice corner has one triangle");
        assert!(at[0] > 0.7 * l, "corner cell edge {} vs mean {l}", at[0]);
    }
}

#[test]
fn quads_are_three_patches_meeting_at_the_centre() {
    let ex = Example::ThreeSided;
    let mesh = ex.default_mesh();
    let options = GridOptions::DEFAULT
        .with_size(GridSize::EdgeLength(ex.default_edge_length()))
        .with_pattern(Pattern::M1);
    let r = generate(&mesh, &options, &mut |_, _, _| true).unwrap();
    assert_eq!(r.resolved.topology, Topology::ThreeSided);
    invariants::check_without_valence(&mesh, &r);
    let q = &r.quality;
    assert_eq!(
        q.singular_vertices, 1,
        "only the centre, where three patches meet"
    );
    assert!(q.q_mean.unwrap() > 0.98 && q.q_min.unwrap() > 0.8, "{q}");
    let l = q.edge_length_mean.unwrap();
    assert!((l - ex.default_edge_length()).abs() < 0.15 * l, "{l}");
    assert!(r.grid.cells.iter().all(|c| c.len() == 4));
    assert_eq!(r.constraints.points.len(), 3);
}

#[test]
fn the_diagrid_splits_the_longest_side_and_stays_valid() {
    let ex = Example::ThreeSided;
    let mesh = ex.default_mesh();
    let options = GridOptions::DEFAULT
        .with_size(GridSize::EdgeLength(ex.default_edge_length()))
        .with_pattern(Pattern::M2);
    let r = generate(&mesh, &options, &mut |_, _, _| true).unwrap();
    assert_eq!(r.resolved.topology, Topology::ThreeSided);
    r.grid.check_invariants().unwrap();
    // Four fixed corners: the three corners and the middle of the longest side.
    assert_eq!(r.constraints.points.len(), 4);
    assert!(r.quality.q_mean.unwrap() > 0.9, "{}", r.quality);
}
