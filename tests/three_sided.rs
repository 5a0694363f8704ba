//! Surfaces with three boundary curves (paper 7.2, Figs. 20-21). Triangle patterns get a
//! triangular lattice whose lines run parallel to the three sides, M1 quads three patches
//! meeting at the centre: no degenerate corner, so no cells cluster at one and no polylines
//! need recombining.

use springgrid::{DVec3, Example, GridOptions, GridSize, Pattern, SurfaceMesh, Topology, generate};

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

#[test]
fn a_four_sided_patch_with_one_obtuse_corner_stays_a_patch() {
    // A flat quad with corners (0,0), (20,0), (20,10) and a 170° corner at (10, 10.9): three
    // curve vertices (turns over 15°), but a fourth corner, so not three-sided.
    let (nx, ny) = (20usize, 10usize);
    let corner = |u: f64, v: f64| {
        let bottom = DVec3::new(20.0 * u, 0.0, 0.0);
        let top = if u < 0.5 {
            DVec3::new(0.0, 10.0, 0.0).lerp(DVec3::new(10.0, 10.9, 0.0), 2.0 * u)
        } else {
            DVec3::new(10.0, 10.9, 0.0).lerp(DVec3::new(20.0, 10.0, 0.0), 2.0 * u - 1.0)
        };
        bottom.lerp(top, v)
    };
    let mut p = Vec::new();
    for j in 0..=ny {
        for i in 0..=nx {
            p.push(corner(i as f64 / nx as f64, j as f64 / ny as f64));
        }
    }
    let w = (nx + 1) as u32;
    let mut t = Vec::new();
    for j in 0..ny as u32 {
        for i in 0..nx as u32 {
            let a = j * w + i;
            t.push([a, a + 1, a + w + 1]);
            t.push([a, a + w + 1, a + w]);
        }
    }
    let mesh = SurfaceMesh::new(p, t).unwrap();
    let r = generate(
        &mesh,
        &GridOptions::DEFAULT.with_size(GridSize::Counts { n: 8, m: 4 }),
        &mut |_, _, _| true,
    )
    .unwrap();
    assert_eq!(r.resolved.topology, Topology::Patch);
}

#[test]
fn options_the_lattice_cannot_honour_are_refused() {
    use springgrid::{GridError, LinePair};
    let mesh = Example::ThreeSided.mesh(30, 30);
    let base = GridOptions::DEFAULT.with_size(GridSize::Counts { n: 6, m: 6 });
    let mut line_pair = base;
    line_pair.line_pair = Some(LinePair::Second);
    let mut rho = base;
    rho.rho = 0.05;
    for (o, name) in [
        (base.with_size_control(true), "size_control on"),
        (line_pair, "line_pair"),
        (rho, "rho"),
        (base.with_max_iterations(10), "node_adjustment"),
    ] {
        let err = springgrid::generate(&mesh, &o, &mut |_, _, _| true).unwrap_err();
        assert!(matches!(err, GridError::InvalidOptions(_)), "{err}");
        assert!(
            err.to_string().contains(&format!(
                "{name} cannot be honoured on a three-sided surface"
            )),
            "{name}: {err}"
        );
    }
    // Trims too: the lattice is not filtered.
    let inputs = springgrid::GridInputs {
        trims: Example::PatchHole.trims(),
        ..Default::default()
    };
    let err = springgrid::generate_with(&mesh, &inputs, &base, &mut |_, _, _| true).unwrap_err();
    assert!(
        err.to_string()
            .contains("trims cannot be honoured on a three-sided surface in pattern m4"),
        "{err}"
    );
    // The same options in pattern m2 (a patch) are honoured.
    let ok = base
        .with_size_control(true)
        .with_pattern(springgrid::Pattern::M2);
    springgrid::generate(&mesh, &ok, &mut |_, _, _| true).unwrap();
}
