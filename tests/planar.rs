//! Planar quads (issue 15 item 1) on the built-in doubly curved patch, M1 at 2.5 m: the
//! planarity stage after the relaxation, checked against an independent measure.

use springgrid::geometry::SurfaceIndex;
use springgrid::{
    Cell, CornerSpec, DVec3, Example, GridError, GridOptions, GridResult, GridSize, Pattern,
    WarningKind, generate,
};

fn options(pattern: Pattern, planar: Option<f64>) -> GridOptions {
    let (nu, nv) = Example::Patch.default_resolution();
    GridOptions::DEFAULT
        .with_size(GridSize::EdgeLength(2.5))
        .with_pattern(pattern)
        .with_corners(CornerSpec::Vertices(Example::corner_vertices(nu, nv)))
        .with_planar(planar)
}

fn run(planar: Option<f64>) -> GridResult {
    generate(
        &Example::Patch.default_mesh(),
        &options(Pattern::M1, planar),
        &mut |_, _, _| true,
    )
    .unwrap()
}

/// The distance between the diagonal lines `ac` and `bd` by minimising over both parameters
/// (a 2 x 2 solve), over their mean length: an independent answer to `quad_planarity`'s
/// closed form (the triple product over the normal's length).
fn diagonal_gap(a: DVec3, b: DVec3, c: DVec3, d: DVec3) -> f64 {
    let (u, v, w) = (c - a, d - b, a - b);
    let (uu, uv, vv, uw, vw) = (u.dot(u), u.dot(v), v.dot(v), u.dot(w), v.dot(w));
    let det = uu * vv - uv * uv;
    let s = (uv * vw - vv * uw) / det;
    let t = (uu * vw - uv * uw) / det;
    let gap = (a + u * s).distance(b + v * t);
    gap / (0.5 * (u.length() + v.length()))
}

/// Boundary nodes stay on their curves and corners on their points.
fn assert_held(r: &GridResult) {
    let c = &r.constraints;
    for (i, curve) in c.node_curve.iter().enumerate() {
        if let Some(k) = curve {
            let (q, _) = c.curves[*k as usize].closest_point(r.grid.nodes[i]);
            assert!(q.distance(r.grid.nodes[i]) < 1e-9, "node {i} off its curve");
        }
    }
    for pc in &c.points {
        assert!(r.grid.nodes[pc.node as usize].distance(pc.target) < 1e-9);
    }
}

#[test]
fn m1_on_the_patch_gets_flatter_quads_and_says_how_far() {
    let plain = run(None);
    assert!(plain.planar.is_none());
    let r = run(Some(0.001));
    let p = r.planar.as_ref().expect("a planarity report");
    r.grid.check_invariants().unwrap();
    assert_eq!(r.grid.nodes.len(), plain.grid.nodes.len());

    // The report's per-quad planarity is the grid's, measured independently.
    let mut worst: f64 = 0.0;
    for (k, cell) in r.grid.cells.iter().enumerate() {
        let Cell::Quad(q) = *cell else {
            panic!("M1 has only quads")
        };
        let [a, b, c, d] = q.map(|i| r.grid.nodes[i as usize]);
        let independent = diagonal_gap(a, b, c, d);
        let reported = p.cell_planarity[k].unwrap();
        assert!(
            (independent - reported).abs() < 1e-9,
            "cell {k}: {independent} vs {reported}"
        );
        worst = worst.max(independent);
    }
    assert!((worst - p.after.max).abs() < 1e-9);
    // The relaxed grid's planarity is the "before".
    let before = springgrid::planarity::PlanaritySummary::of_grid(&plain.grid);
    assert!(
        (before.max - p.before.max).abs() < 1e-12 && (before.mean - p.before.mean).abs() < 1e-12
    );
    // Flatter, both on average and at the worst quad, and the regularity kept.
    assert!(p.after.mean < 0.97 * p.before.mean, "{p:?}");
    assert!(p.after.max < 0.85 * p.before.max, "{p:?}");
    assert!(r.quality.q_mean.unwrap() > 0.95, "q {:?}", r.quality.q_mean);
    // The default weights fold no cell (a regularity weight of 0.001 folded two corner quads).
    assert!(
        !r.warnings
            .iter()
            .any(|w| w.kind == WarningKind::FoldedCells),
        "{:?}",
        r.warnings
    );

    // The reported surface distance is the nodes', within the issue's 10 cm.
    let surface = SurfaceIndex::new(&Example::Patch.default_mesh());
    let far = r
        .grid
        .nodes
        .iter()
        .map(|&n| surface.closest_point_exact(n).distance_squared.sqrt())
        .fold(0.0f64, f64::max);
    assert!(
        (far - p.max_surface_distance).abs() < 1e-9,
        "{far} vs {p:?}"
    );
    assert!(far < 0.10, "{far}");

    assert_held(&r);

    // A missed tolerance is a warning that says by how much.
    let warned = r.warnings.iter().find(|w| w.kind == WarningKind::Planarity);
    assert_eq!(warned.is_some(), !p.reached);
    if let Some(w) = warned {
        assert!(
            w.message.contains(&format!("{:.3} %", 100.0 * p.missed_by)),
            "{w}"
        );
    }

    // Deterministic: the same request gives the same bits.
    let again = run(Some(0.001));
    assert_eq!(again.grid, r.grid);
    assert_eq!(again.planar, r.planar);
}

#[test]
fn triangle_patterns_and_bad_tolerances_are_refused() {
    let mesh = Example::Patch.mesh(20, 14);
    for pattern in [Pattern::M3, Pattern::M4] {
        let e = generate(&mesh, &options(pattern, Some(0.001)), &mut |_, _, _| true);
        assert!(
            matches!(&e, Err(GridError::InvalidOptions(m)) if m.contains("M1 or M2")),
            "{pattern}: {e:?}"
        );
    }
    for bad in [0.0, -1.0, f64::NAN, f64::INFINITY] {
        let e = generate(&mesh, &options(Pattern::M2, Some(bad)), &mut |_, _, _| true);
        assert!(
            matches!(&e, Err(GridError::InvalidOptions(m)) if m.contains("planarity tolerance")),
            "{bad}: {e:?}"
        );
    }
}

/// Issue 15's Sun Valley target, default settings plus `--planar`: M1, max planarity at most
/// 0.1 % with every node within 5 cm of the surface. The sliding solver lets the nodes slide
/// along the funnel toward its conjugate net; the projection solver alone stops at 0.40 %.
#[test]
fn sun_valley_m1_planar_meets_the_issue_target() {
    let ex = Example::SunValley;
    let mesh = ex.default_mesh();
    let o = ex
        .grid_options()
        .with_pattern(Pattern::M1)
        .with_planar(Some(0.001));
    let r = generate(&mesh, &o, &mut |_, _, _| true).unwrap();
    let p = r.planar.as_ref().expect("a planarity report");
    r.grid.check_invariants().unwrap();
    assert!(p.reached && p.after.max <= 0.001, "{p:?}");
    assert_eq!(p.solver, springgrid::PlanarSolver::Sliding);
    let surface = SurfaceIndex::new(&mesh);
    let far = r
        .grid
        .nodes
        .iter()
        .map(|&n| surface.closest_point_exact(n).distance_squared.sqrt())
        .fold(0.0f64, f64::max);
    assert!(far <= 0.05, "{far}");
    // Regularity and fluency kept: mean q 0.9945, mean δ 5.95° (relaxed 0.9990, 5.91°).
    assert!(r.quality.q_mean.unwrap() >= 0.99, "{:?}", r.quality);
    assert!(
        r.quality.delta_mean.unwrap() <= 1.05 * 5.91,
        "{:?}",
        r.quality
    );
    assert_eq!(r.quality.folded_quads, 0);
    assert!(
        !r.warnings.iter().any(|w| w.kind == WarningKind::Planarity),
        "{:?}",
        r.warnings
    );
    assert_held(&r);
    // The projection solver alone, for the record: it keeps the edges and misses.
    let mut proj = o;
    proj.planar_solver = springgrid::PlanarSolver::Projection;
    let q = generate(&mesh, &proj, &mut |_, _, _| true).unwrap();
    let qp = q.planar.as_ref().unwrap();
    assert!(!qp.reached && qp.after.max > 2.0 * p.after.max, "{qp:?}");
}
