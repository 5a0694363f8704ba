//! The member and node schedule on every built-in example at its default settings (as the
//! CLI's `generate --example NAME` runs it), checked against the quality report and the
//! schedule's own invariants.

use springgrid::{
    CornerSpec, Example, GridInputs, GridOptions, GridSize, ScheduleOptions, generate_with,
};

#[test]
fn the_schedule_of_every_example() {
    for ex in Example::ALL {
        let mesh = ex.default_mesh();
        let mut options =
            GridOptions::DEFAULT.with_size(GridSize::EdgeLength(ex.default_edge_length()));
        if let Some(c) = ex.default_corners() {
            options = options.with_corners(CornerSpec::Vertices(c));
        }
        let inputs = GridInputs {
            trims: ex.trims(),
            ..GridInputs::default()
        };
        let r = generate_with(&mesh, &inputs, &options, &mut |_, _, _| true)
            .unwrap_or_else(|e| panic!("{}: {e}", ex.name()));
        let s = r.schedule(&ScheduleOptions::DEFAULT).unwrap();
        let q = &r.quality;
        let name = ex.name();
        assert_eq!(s.members.len(), q.edge_count, "{name}");
        let rel = |a: f64, b: f64| (a - b).abs() <= 1e-12 * b.abs();
        assert!(
            rel(s.length.mean.unwrap(), q.edge_length_mean.unwrap()),
            "{name}"
        );
        assert!(
            rel(s.length.min.unwrap(), q.edge_length_min.unwrap()),
            "{name}"
        );
        assert!(
            rel(s.length.max.unwrap(), q.edge_length_max.unwrap()),
            "{name}"
        );
        assert_eq!(s.length_histogram.total(), s.members.len(), "{name}");
        let distinct: Vec<usize> = s.length_groups.iter().map(|g| g.count()).collect();
        assert!(distinct[1] <= distinct[0], "{name}: {distinct:?}");
        assert!(distinct[0] <= s.members.len(), "{name}");
        // Every node a cell uses has a valence of at least 2 and an angle; every cell an area.
        let used: Vec<bool> = {
            let mut u = vec![false; r.grid.nodes.len()];
            r.grid
                .cells
                .iter()
                .flat_map(|c| c.nodes())
                .for_each(|&v| u[v as usize] = true);
            u
        };
        for (v, &u) in used.iter().enumerate() {
            assert_eq!(u, s.node_min_angle[v].is_some(), "{name}: node {v}");
            assert!(!u || s.node_valence[v] >= 2, "{name}: node {v}");
        }
        assert!(s.cell_area.iter().all(|&a| a > 0.0), "{name}");
        assert_eq!(s.planarity.count, q.quad_count, "{name}");
        // No folded cell: the smallest angle of a sound grid is well above zero, the largest
        // below a straight line.
        assert!(s.angle.min.unwrap() > 10.0, "{name}: {:?}", s.angle);
        assert!(s.angle.max.unwrap() < 170.0, "{name}: {:?}", s.angle);
        println!(
            "{name}: {} members, {:.3}..{:.3} m (cv {:.3}), distinct {distinct:?}, angle min {:.1} deg, planarity max {:?}",
            s.members.len(),
            s.length.min.unwrap(),
            s.length.max.unwrap(),
            s.length.cv.unwrap(),
            s.angle.min.unwrap(),
            s.planarity.max,
        );
    }
}

#[test]
fn the_schedule_of_a_quad_grid_has_every_quad_planarity() {
    let ex = Example::Patch;
    let options = GridOptions::DEFAULT
        .with_size(GridSize::EdgeLength(2.0 * ex.default_edge_length()))
        .with_pattern(springgrid::Pattern::M1);
    let r = springgrid::generate(&ex.default_mesh(), &options, &mut |_, _, _| true).unwrap();
    let s = r.schedule(&ScheduleOptions::DEFAULT).unwrap();
    assert_eq!(s.planarity.count, r.quality.quad_count);
    assert!(r.quality.quad_count > 0);
    // A doubly curved roof cannot be covered by planar quads, but its quads are near-planar
    // at this size: the diagonals pass within a small fraction of their length.
    let worst = s.planarity.max.unwrap();
    assert!(worst > 0.0 && worst < 0.1, "{worst}");
    // Quad corners at a regular interior node: four angles near 90°.
    assert!((s.angle.mean.unwrap() - 90.0).abs() < 2.0, "{:?}", s.angle);
}
