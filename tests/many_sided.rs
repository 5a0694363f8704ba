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

/// A roof that rises between flat sides has grid curves longer than its sides: the counts
/// follow the first grid's measured curves, so the mean edge keeps to the request (before:
/// `seven-sided` 1.09 of it). A held-out high dome over a rectangle, not tuned on, likewise.
#[test]
fn a_roof_rising_between_its_sides_keeps_its_mean_edge() {
    use springgrid::Pattern;
    let dome = crate::surfaces::mesh_of(
        |u, v| {
            let (x, y) = (40.0 * u - 20.0, 24.0 * v - 12.0);
            let z = 9.0 * (1.0 - (x / 20.0).powi(2)) * (1.0 - (y / 12.0).powi(2));
            springgrid::DVec3::new(x, y, z)
        },
        60,
        40,
    );
    let seven = Example::SevenSided;
    let cases = [
        (seven.default_mesh(), seven.default_edge_length()),
        (dome, 1.5),
    ];
    for (mesh, l) in &cases {
        for pattern in [Pattern::M1, Pattern::M2, Pattern::M4] {
            let options = GridOptions::DEFAULT
                .with_size(GridSize::EdgeLength(*l))
                .with_pattern(pattern);
            let r = generate(mesh, &options, &mut |_, _, _| true).unwrap();
            invariants::check(mesh, &r);
            let ratio = r.quality.edge_length_mean.unwrap() / l;
            assert!(
                (ratio - 1.0).abs() <= 0.05,
                "{pattern:?}: mean edge {ratio} of the request"
            );
            assert!(
                r.quality.q_mean.unwrap() > 0.98,
                "{pattern:?}: {}",
                r.quality
            );
        }
    }
}

#[test]
fn multilevel_keeps_merged_vertices_in_its_coarse_levels() {
    // Regression: the coarse levels dropped the point constraint of a merged side's vertex
    // at an odd matrix index, the boundary slid past the 153° kink and seven-sided M3 folded
    // (min q 0.327 against Verlet's 0.370).
    let ex = Example::SevenSided;
    let mesh = ex.default_mesh();
    let verlet = ex.grid_options().with_pattern(springgrid::Pattern::M3);
    let mut multilevel = verlet;
    multilevel.node_adjustment.solver = springgrid::relaxation::Solver::Multilevel;
    multilevel.relaxation.solver = springgrid::relaxation::Solver::Multilevel;
    let m = generate(&mesh, &multilevel, &mut |_, _, _| true).unwrap();
    let v = generate(&mesh, &verlet, &mut |_, _, _| true).unwrap();
    invariants::check(&mesh, &m);
    let folded = m
        .warnings
        .iter()
        .any(|w| w.kind == springgrid::WarningKind::FoldedCells);
    assert!(!folded, "{:?}", m.warnings);
    assert!(
        m.relaxation.converged && m.relaxation.time_step == 0.0,
        "{:?}",
        m.relaxation
    );
    let (mm, mv) = (m.quality.q_min.unwrap(), v.quality.q_min.unwrap());
    assert!(mm > mv - 0.02, "min q {mm} against Verlet's {mv}");
}
