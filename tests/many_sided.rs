//! Surfaces with more than four boundary curves (paper 7.2, Figs. 22-26): the curves grouped
//! into four sides, a point constraint at every vertex inside a merged side.

use springgrid::geometry::{PatchSides, curve_vertices};
use springgrid::{CornerSpec, Example, GridOptions, GridSize, generate};

use crate::invariants;

#[test]
fn merged_vertices_hold_a_boundary_node_each() {
    let ex = Example::SevenSided;
    let mesh = ex.default_mesh();
    assert_eq!(curve_vertices(&mesh).len(), 7);
    for corners in [
        CornerSpec::Auto,
        CornerSpec::Grouped {
            counts: [2, 1, 2, 2],
            first: 0,
        },
    ] {
        let sides = PatchSides::new(&mesh, corners).unwrap();
        assert_eq!(sides.merged.len(), 3);
        let options = GridOptions::DEFAULT
            .with_size(GridSize::EdgeLength(ex.default_edge_length()))
            .with_corners(corners);
        let r = generate(&mesh, &options, &mut |_, _, _| true).unwrap();
        invariants::check(&mesh, &r);
        let boundary = r.grid.boundary_nodes();
        for &v in &sides.merged {
            let p = mesh.positions()[v as usize];
            let hit = (0..r.grid.nodes.len())
                .filter(|&i| boundary[i])
                .any(|i| r.grid.nodes[i].distance(p) < 1e-9);
            assert!(hit, "no boundary node on merged vertex {v}");
        }
        assert!(r.quality.q_mean.unwrap() > 0.98, "{}", r.quality);
    }
}

#[test]
fn a_grouping_that_is_not_four_sides_is_refused() {
    let mesh = Example::SevenSided.default_mesh();
    let options = GridOptions::DEFAULT.with_corners(CornerSpec::Grouped {
        counts: [2, 2, 2, 2],
        first: 0,
    });
    let Err(e) = generate(&mesh, &options, &mut |_, _, _| true) else {
        panic!("a grouping of 8 curves on 7 was accepted");
    };
    assert!(e.to_string().contains("adding up to 7"), "{e}");
}
