//! Surfaces with three boundary curves (paper 7.2, Figs. 20-21). Triangle patterns get a
//! triangular lattice whose lines run parallel to the three sides, M1 quads three patches
//! meeting at the centre: no degenerate corner, so no cells cluster at one and no polylines
//! need recombining.

use springgrid::{
    DVec3, Example, GridOptions, GridSize, Pattern, SurfaceMesh, Topology, WarningKind, generate,
};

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
fn the_diagrid_runs_over_the_three_patches_without_a_flat_corner() {
    let ex = Example::ThreeSided;
    let mesh = ex.default_mesh();
    let options = GridOptions::DEFAULT
        .with_size(GridSize::EdgeLength(ex.default_edge_length()))
        .with_pattern(Pattern::M2);
    let r = generate(&mesh, &options, &mut |_, _, _| true).unwrap();
    assert_eq!(r.resolved.topology, Topology::ThreeSided);
    // The centre is a triangle among the diamonds: no interior node is singular.
    invariants::check(&mesh, &r);
    // Three fixed corners, no split side.
    assert_eq!(r.constraints.points.len(), 3);
    let q = &r.quality;
    assert!(q.q_mean.unwrap() >= 0.97 && q.q_min.unwrap() >= 0.5, "{q}");
    assert!(r.warnings.is_empty(), "{:?}", r.warnings);
    let l = q.edge_length_mean.unwrap();
    assert!((l - ex.default_edge_length()).abs() < 0.05 * l, "{l}");
    // Diamonds inside, half-diamonds along the outline and one triangle at the centre.
    let boundary = r.grid.boundary_nodes();
    let inner_triangles = r
        .grid
        .cells
        .iter()
        .filter(|c| c.len() == 3 && c.nodes().iter().all(|&v| !boundary[v as usize]))
        .count();
    assert_eq!(inner_triangles, 1);
}

#[test]
fn the_diagrid_with_an_option_only_a_node_matrix_honours_splits_the_longest_side() {
    let ex = Example::ThreeSided;
    let mesh = ex.default_mesh();
    let options = GridOptions::DEFAULT
        .with_size(GridSize::EdgeLength(ex.default_edge_length()))
        .with_pattern(Pattern::M2)
        .with_size_control(true);
    let r = generate(&mesh, &options, &mut |_, _, _| true).unwrap();
    assert_eq!(r.resolved.topology, Topology::ThreeSided);
    r.grid.check_invariants().unwrap();
    // Four fixed corners: the three corners and the middle of the longest side.
    assert_eq!(r.constraints.points.len(), 4);
    assert!(r.quality.q_mean.unwrap() > 0.9, "{}", r.quality);
}

/// A three-sided surface with corners `a`, `b`, `c` (counter-clockwise in x, y) meshed `k`
/// per side: the point at barycentric `(1 - u - v, u, v)` lifted by `height` times 27 times
/// the product of its barycentrics (a dome vanishing on the sides), and pushed `bulge` times
/// `4 u v` outwards from side `b c` (a curved side; the other two stay straight).
fn triangle_surface(
    a: DVec3,
    b: DVec3,
    c: DVec3,
    height: f64,
    bulge: f64,
    k: usize,
) -> SurfaceMesh {
    let out = {
        let t = c - b;
        DVec3::new(t.y, -t.x, 0.0).normalize()
    };
    let mut idx = vec![vec![0u32; k + 1]; k + 1];
    let mut p = Vec::new();
    for j in 0..=k {
        for i in 0..=k - j {
            let (u, v) = (i as f64 / k as f64, j as f64 / k as f64);
            let w = 1.0 - u - v;
            idx[i][j] = p.len() as u32;
            let q = a * w + b * u + c * v + out * (bulge * 4.0 * u * v);
            p.push(q + DVec3::Z * (height * 27.0 * u * v * w));
        }
    }
    let mut t = Vec::new();
    for j in 0..k {
        for i in 0..k - j {
            t.push([idx[i][j], idx[i + 1][j], idx[i][j + 1]]);
            if i + j + 1 < k {
                t.push([idx[i + 1][j], idx[i + 1][j + 1], idx[i][j + 1]]);
            }
        }
    }
    SurfaceMesh::new(p, t).unwrap()
}

#[test]
fn the_diagrid_keeps_its_cells_on_held_out_three_sided_surfaces() {
    // Corners of 50°, 60° and 70°: a = 50° at the origin, b = 60° on the x axis.
    let (ab, ang_a, ang_b) = (30.0, 50f64.to_radians(), 60f64.to_radians());
    let ac = ab * ang_b.sin() / (ang_a + ang_b).sin();
    let (a, b) = (DVec3::ZERO, DVec3::new(ab, 0.0, 0.0));
    let c = DVec3::new(ac * ang_a.cos(), ac * ang_a.sin(), 0.0);
    let equilateral = (
        DVec3::ZERO,
        DVec3::new(20.0, 0.0, 0.0),
        DVec3::new(10.0, 10.0 * 3f64.sqrt(), 0.0),
    );
    let e = equilateral;
    for (name, mesh, edge) in [
        (
            "flat 50/60/70",
            triangle_surface(a, b, c, 0.0, 0.0, 40),
            1.5,
        ),
        (
            "tall dome",
            triangle_surface(e.0, e.1, e.2, 12.0, 0.0, 40),
            1.0,
        ),
        (
            "one curved side",
            triangle_surface(e.0, e.1, e.2, 3.0, 4.0, 40),
            1.2,
        ),
    ] {
        let options = GridOptions::DEFAULT
            .with_size(GridSize::EdgeLength(edge))
            .with_pattern(Pattern::M2);
        let r = generate(&mesh, &options, &mut |_, _, _| true).unwrap();
        assert_eq!(r.resolved.topology, Topology::ThreeSided, "{name}");
        invariants::check(&mesh, &r);
        let q = &r.quality;
        eprintln!(
            "{name}: mean q {:.4}, min q {:.3}, mean edge {:.3}",
            q.q_mean.unwrap(),
            q.q_min.unwrap(),
            q.edge_length_mean.unwrap()
        );
        assert!(
            q.q_min.unwrap() >= 0.5 && q.q_mean.unwrap() >= 0.95,
            "{name}: {q}"
        );
        assert_eq!(q.folded_quads + q.invalid_cells, 0, "{name}");
        // Counted from the area as well as the outline: a dome's mean edge keeps to the request.
        let l = q.edge_length_mean.unwrap();
        assert!((l - edge).abs() < 0.05 * edge, "{name}: mean edge {l}");
        let kinds: Vec<_> = r.warnings.iter().map(|w| w.kind).collect();
        assert!(
            !kinds.iter().any(|k| matches!(
                k,
                WarningKind::FoldedCells | WarningKind::PoorCells | WarningKind::CornerCap
            )),
            "{name}: {kinds:?}"
        );
    }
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
    // A step limit of the node adjustment's own (one given to both relaxations is honoured).
    let mut steps = base;
    steps.node_adjustment.max_iterations = 10;
    for (o, name) in [
        (base.with_size_control(true), "size_control on"),
        (line_pair, "line_pair"),
        (rho, "rho"),
        (steps, "node_adjustment"),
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
    // The same options in pattern m2 (then a patch with its longest side split) are honoured.
    let ok = base
        .with_size_control(true)
        .with_pattern(springgrid::Pattern::M2);
    springgrid::generate(&mesh, &ok, &mut |_, _, _| true).unwrap();
}
