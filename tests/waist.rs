//! The slender-waist surface of the paper's Fig. 18. Without grid size control the waist
//! cells crowd and fold (Fig. 18(b)); with it (section 6, Eqs. 15-17) no cell overlaps or
//! flips (Fig. 18(c)).

use springgrid::geometry::SurfaceIndex;
use springgrid::{
    CornerSpec, Example, GridOptions, GridResult, GridSize, Pattern, SurfaceMesh, generate,
};

use crate::invariants;

fn run(pattern: Pattern, size_control: bool) -> (SurfaceMesh, GridResult) {
    let ex = Example::Waist;
    let mesh = ex.default_mesh();
    let (nu, nv) = ex.default_resolution();
    let options = GridOptions::DEFAULT
        .with_size(GridSize::EdgeLength(ex.default_edge_length()))
        .with_pattern(pattern)
        .with_size_control(size_control)
        .with_corners(CornerSpec::Vertices(Example::corner_vertices(nu, nv)));
    let r = generate(&mesh, &options, &mut |_, _, _| true).unwrap();
    (mesh, r)
}

#[test]
fn without_size_control_the_waist_folds() {
    for pattern in [Pattern::M1, Pattern::M4] {
        let (mesh, r) = run(pattern, false);
        r.grid.check_invariants().unwrap();
        let index = SurfaceIndex::new(&mesh);
        for p in &r.grid.nodes {
            assert!(index.closest_point_exact(*p).distance_squared.sqrt() < 1e-6);
        }
        assert!(
            invariants::flipped_cells(&mesh, &index, &r.grid) > 0,
            "{pattern}"
        );
        assert!(r.quality.q_min.unwrap() < 0.1);
    }
}

#[test]
fn with_size_control_nothing_folds() {
    for pattern in [Pattern::M1, Pattern::M4] {
        let (mesh, r) = run(pattern, true);
        invariants::check(&mesh, &r);
        assert!(
            r.quality.q_min.unwrap() > 0.5,
            "{pattern}: {:?}",
            r.quality.q_min
        );
        assert!(r.quality.q_std.unwrap() < 0.1);
    }
}
