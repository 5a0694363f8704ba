//! Corner handling of every pattern on hand-made patches with acute and obtuse corners (issue
//! 10, "no slivers in any pattern"); none of them a built-in example.

use springgrid::{DVec3, GridOptions, GridSize, Pattern, SurfaceMesh, WarningKind, generate};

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
