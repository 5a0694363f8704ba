//! The slender-waist surface of the paper's Fig. 18. Without grid size control the waist
//! cells crowd and fold (Fig. 18(b)); the grid still stays on the surface and its outline.

use springgrid::{CornerSpec, Example, GridOptions, GridSize, Pattern, generate};

#[test]
fn waist_without_size_control_stays_on_the_surface() {
    let ex = Example::Waist;
    let mesh = ex.mesh(60, 24);
    let (nu, nv) = (60, 24);
    let options = GridOptions::DEFAULT
        .with_size(GridSize::EdgeLength(2.0))
        .with_pattern(Pattern::M1)
        .with_corners(CornerSpec::Vertices(Example::corner_vertices(nu, nv)));
    let r = generate(&mesh, &options, &mut |_, _, _| true).unwrap();
    r.grid.check_invariants().unwrap();
    let index = springgrid::geometry::SurfaceIndex::new(&mesh);
    for p in &r.grid.nodes {
        assert!(index.closest_point_exact(*p).distance_squared.sqrt() < 1e-6);
    }
    // The uniform slack crowds the waist: its cells are much worse than the ends'.
    assert!(r.quality.q_min.unwrap() < r.quality.q_mean.unwrap() - 0.2);
}
