//! Corner handling of every pattern on hand-made patches with acute and obtuse corners (issue
//! 10, "no slivers in any pattern"); none of them a built-in example but `seven-sided`.

use springgrid::{
    DVec3, Example, GridOptions, GridSize, Pattern, SurfaceMesh, WarningKind, generate,
    generate_with,
};

use crate::invariants;
use crate::surfaces::mesh_of;

/// A domed fan 30 m long widening from 10 m to 30 m: corners of 108° at its narrow end, 72° at
/// its wide one. Rows run along the long sides, so the two obtuse corners sit at the start of
/// the first and the last cell row, where no single diagonal direction splits both.
fn fan() -> SurfaceMesh {
    mesh_of(
        |u, v| {
            let t = 2.0 * v - 1.0;
            DVec3::new(
                30.0 * u,
                t * (5.0 + 10.0 * u),
                3.0 * (1.0 - t * t) * (0.5 + u),
            )
        },
        60,
        30,
    )
}

#[test]
fn every_pattern_keeps_its_cells_at_acute_and_obtuse_corners() {
    let mesh = fan();
    let obtuse = [DVec3::new(0.0, -5.0, 0.0), DVec3::new(0.0, 5.0, 0.0)];
    for pattern in Pattern::ALL {
        let options = GridOptions::DEFAULT
            .with_size(GridSize::EdgeLength(1.0))
            .with_pattern(pattern);
        let r = generate(&mesh, &options, &mut |_, _, _| true).unwrap();
        invariants::check(&mesh, &r);
        let q = &r.quality;
        assert!(q.q_min.unwrap() >= 0.5, "{pattern}: {q}");
        assert!(q.q_mean.unwrap() >= 0.98, "{pattern}: {q}");
        assert!(
            r.warnings
                .iter()
                .all(|w| w.kind != WarningKind::FoldedCells && w.kind != WarningKind::PoorCells),
            "{pattern}: {:?}",
            r.warnings
        );
        if pattern == Pattern::M3 {
            // With one lean everywhere M3 cut the 108° corner at the last row (mean q 0.983,
            // min q 0.62 before the end rows re-leaned).
            assert!(q.q_mean.unwrap() >= 0.99 && q.q_min.unwrap() >= 0.7, "{q}");
        }
        if pattern.is_triangular() {
            // Both obtuse corners split: two triangles at each.
            for corner in obtuse {
                let node = r
                    .grid
                    .nodes
                    .iter()
                    .position(|p| p.distance(corner) < 1e-6)
                    .expect("a node on the corner") as u32;
                let fan = r
                    .grid
                    .cells
                    .iter()
                    .filter(|c| c.nodes().contains(&node))
                    .count();
                assert_eq!(fan, 2, "{pattern}: corner {corner}");
            }
        }
    }
}

/// A dome over a quadrilateral plan with corners `plan` (counter-clockwise), its sides bulged
/// outward by `bulge` (0 for straight sides), meshed finely enough for its cells.
fn dome(plan: [(f64, f64); 4], bulge: f64) -> SurfaceMesh {
    mesh_of(
        |u, v| {
            let w = [(1.0 - u) * (1.0 - v), u * (1.0 - v), u * v, (1.0 - u) * v];
            let (x, y) = (0..4).fold((0.0, 0.0), |(x, y), k| {
                (x + w[k] * plan[k].0, y + w[k] * plan[k].1)
            });
            let (s, t) = (2.0 * u - 1.0, 2.0 * v - 1.0);
            let (x, y) = (
                x * (1.0 + bulge * (1.0 - t * t)),
                y * (1.0 + bulge * (1.0 - s * s)),
            );
            let z = 7.0 * (1.0 - 0.7 * (x / 40.0).powi(2)) * (1.0 - 0.6 * (y / 30.0).powi(2));
            DVec3::new(x, y, z)
        },
        80,
        60,
    )
}

/// M3 by obtuse corners it cannot split: a dome over a plan whose sides bulge (corners about
/// 110°-120°, each end row cuts one) and one over a trapezoid with two 110° corners on one
/// side. One lean there sheared the lattice into those corners and folded their rows (pillow
/// min q 0.003 at 1.8 m, trapezoid 0.001 at 0.9 m); the lean bands keep every cell whole.
/// Neither surface is a built-in example or was tuned on.
#[test]
fn m3_keeps_its_cells_by_cut_obtuse_corners() {
    let pillow = dome(
        [(-25.0, -18.0), (25.0, -18.0), (25.0, 18.0), (-25.0, 18.0)],
        0.12,
    );
    let trapezoid = dome(
        [(-25.0, -15.0), (25.0, -15.0), (14.0, 15.0), (-14.0, 15.0)],
        0.0,
    );
    for (name, mesh, lengths) in [
        ("pillow", &pillow, [1.8, 0.9]),
        ("trapezoid", &trapezoid, [1.2, 0.9]),
    ] {
        for l in lengths {
            let options = GridOptions::DEFAULT
                .with_size(GridSize::EdgeLength(l))
                .with_pattern(Pattern::M3);
            let r = generate(mesh, &options, &mut |_, _, _| true).unwrap();
            invariants::check(mesh, &r);
            let q = &r.quality;
            assert!(q.q_min.unwrap() >= 0.5, "{name} at {l} m: {q}");
            assert!(q.q_mean.unwrap() >= 0.985, "{name} at {l} m: {q}");
            assert!(
                r.warnings
                    .iter()
                    .all(|w| w.kind != WarningKind::FoldedCells),
                "{name} at {l} m: {:?}",
                r.warnings
            );
        }
    }
}

/// The `seven-sided` example (all four patch corners obtuse, 99.5°-120°, and a 153° kink by
/// its top side) with M3 at its default counts: no fold and no cell below q 0.5, the kink's
/// neighbours included (one lean folded three cells by the 104° corner, min q 0.005).
#[test]
fn m3_on_seven_sided_keeps_its_corners() {
    let ex = Example::SevenSided;
    let mesh = ex.default_mesh();
    let options = ex.grid_options().with_pattern(Pattern::M3);
    let r = generate_with(&mesh, &ex.grid_inputs(), &options, &mut |_, _, _| true).unwrap();
    invariants::check(&mesh, &r);
    let q = &r.quality;
    assert!(q.q_min.unwrap() >= 0.5, "{q}");
    assert!(q.q_mean.unwrap() >= 0.985, "{q}");
    assert!(
        r.warnings
            .iter()
            .all(|w| w.kind != WarningKind::FoldedCells && w.kind != WarningKind::PoorCells),
        "{:?}",
        r.warnings
    );
}
