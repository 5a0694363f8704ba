//! The reference case: the built-in doubly curved patch at its default size (about
//! 2,000 nodes), every pattern, against the plain mapping grid.

use springgrid::{
    ConnectOptions, CornerSpec, Example, GridOptions, GridResult, GridSize, Pattern, connection,
    generate, quality,
};

use crate::invariants;

fn run(pattern: Pattern) -> (springgrid::SurfaceMesh, GridResult) {
    let ex = Example::Patch;
    let mesh = ex.default_mesh();
    let (nu, nv) = ex.default_resolution();
    let options = GridOptions::DEFAULT
        .with_size(GridSize::EdgeLength(ex.default_edge_length()))
        .with_pattern(pattern)
        .with_corners(CornerSpec::Vertices(Example::corner_vertices(nu, nv)));
    let r = generate(&mesh, &options, &mut |_, _, _| true).unwrap();
    (mesh, r)
}

fn mapping(r: &GridResult, pattern: Pattern) -> springgrid::QualityReport {
    let nodes = Example::Patch.mapping_nodes(r.resolved.m + 2, r.resolved.n + 2);
    quality::evaluate(
        &connection::connect(&nodes, &ConnectOptions::DEFAULT.with_pattern(pattern))
            .unwrap()
            .grid,
    )
}

#[test]
fn m4_triangles_meet_the_targets() {
    let (mesh, r) = run(Pattern::M4);
    invariants::check(&mesh, &r);
    let q = &r.quality;
    assert!(
        (1800..2600).contains(&q.node_count),
        "{} nodes",
        q.node_count
    );
    assert!(q.q_mean.unwrap() >= 0.98, "mean q {:?}", q.q_mean);
    assert!(
        q.delta_mean.unwrap() <= 5.0,
        "mean delta {:?}",
        q.delta_mean
    );
    assert_eq!(q.singular_vertices, 0);
    // Every interior vertex of a triangle grid has valence 6.
    assert!(q.interior_vertices > 1500);
}

#[test]
fn m1_quads_beat_the_mapping_grid() {
    let (mesh, r) = run(Pattern::M1);
    invariants::check(&mesh, &r);
    let q = &r.quality;
    let map = mapping(&r, Pattern::M1);
    assert!(q.q_mean.unwrap() >= 0.97);
    assert!(
        q.q_mean.unwrap() >= map.q_mean.unwrap(),
        "{:?} vs mapping {:?}",
        q.q_mean,
        map.q_mean
    );
    assert!((q.delta_mean.unwrap() - map.delta_mean.unwrap()).abs() <= 1.0);
    assert_eq!(q.singular_vertices, 0);
}

#[test]
fn m2_and_m3_are_regular_inside() {
    for pattern in [Pattern::M2, Pattern::M3] {
        let (mesh, r) = run(pattern);
        invariants::check(&mesh, &r);
        assert!(
            r.quality.q_mean.unwrap() > 0.9,
            "{pattern}: {:?}",
            r.quality.q_mean
        );
    }
}

#[test]
fn m4_beats_its_mapping_grid_in_regularity() {
    let (_, r) = run(Pattern::M4);
    let map = mapping(&r, Pattern::M4);
    assert!(r.quality.q_mean.unwrap() > map.q_mean.unwrap() + 0.1);
}

#[test]
fn auto_corners_find_the_patch_corners() {
    let ex = Example::Patch;
    let mesh = ex.default_mesh();
    let (nu, nv) = ex.default_resolution();
    let sides = springgrid::geometry::PatchSides::new(&mesh, CornerSpec::Auto).unwrap();
    let mut found = sides.corners;
    found.sort_unstable();
    let mut want = Example::corner_vertices(nu, nv);
    want.sort_unstable();
    assert_eq!(found, want);
}
