//! Node connection (paper section 5.3): the relaxed node matrix joined into quad patterns
//! M1 and M2 or triangle patterns M3 and M4.
#![forbid(unsafe_code)]

mod connect;
mod pattern;

pub use connect::{ConnectError, ConnectOptions, ConnectedGrid, connect};
pub use pattern::{DiagonalPhase, Pattern};

#[cfg(test)]
mod tests {
    use super::*;
    use springgrid_geometry::{DVec3, Grid, NodeMatrix};

    fn matrix(rows: usize, cols: usize, periodic: bool) -> NodeMatrix {
        let mut positions = Vec::new();
        for r in 0..rows {
            for c in 0..cols {
                positions.push(DVec3::new(c as f64, r as f64, 0.0));
            }
        }
        NodeMatrix {
            rows,
            cols,
            periodic,
            positions,
        }
    }

    fn valences(g: &Grid) -> Vec<usize> {
        let mut v = vec![0; g.nodes.len()];
        for (a, b) in g.edges() {
            v[a as usize] += 1;
            v[b as usize] += 1;
        }
        v
    }

    fn check(cg: &ConnectedGrid, want: usize) {
        cg.grid.check_invariants().unwrap();
        let boundary = cg.grid.boundary_nodes();
        let val = valences(&cg.grid);
        let mut interior = 0;
        for i in 0..cg.grid.nodes.len() {
            if !boundary[i] {
                assert_eq!(val[i], want, "node {i} at {:?}", cg.matrix_node[i]);
                interior += 1;
            }
        }
        assert!(interior > 0);
        // Every line triple is three distinct nodes joined by two grid edges.
        let edges = cg.grid.edges();
        for &[a, v, b] in &cg.lines {
            assert!(edges.binary_search(&(a.min(v), a.max(v))).is_ok());
            assert!(edges.binary_search(&(b.min(v), b.max(v))).is_ok());
            assert!(a != b);
        }
        // Positive (counter-clockwise) signed area for every cell in the plane.
        for cell in &cg.grid.cells {
            let p: Vec<DVec3> = cell
                .nodes()
                .iter()
                .map(|&i| cg.grid.nodes[i as usize])
                .collect();
            let mut area = 0.0;
            for k in 0..p.len() {
                let (a, b) = (p[k], p[(k + 1) % p.len()]);
                area += a.x * b.y - b.x * a.y;
            }
            assert!(area > 0.0, "{cell:?}");
        }
    }

    #[test]
    fn every_pattern_is_regular_inside() {
        let m = matrix(7, 9, false);
        for (pattern, valence) in [
            (Pattern::M1, 4),
            (Pattern::M2, 4),
            (Pattern::M3, 6),
            (Pattern::M4, 6),
        ] {
            for phase in [DiagonalPhase::Rising, DiagonalPhase::Falling] {
                let cg = connect(
                    &m,
                    &ConnectOptions::DEFAULT
                        .with_pattern(pattern)
                        .with_phase(phase),
                )
                .unwrap();
                check(&cg, valence);
            }
        }
    }

    #[test]
    fn counts() {
        let m = matrix(5, 6, false);
        let o = ConnectOptions::DEFAULT;
        assert_eq!(
            connect(&m, &o.with_pattern(Pattern::M1))
                .unwrap()
                .grid
                .cells
                .len(),
            4 * 5
        );
        assert_eq!(
            connect(&m, &o.with_pattern(Pattern::M3))
                .unwrap()
                .grid
                .cells
                .len(),
            2 * 4 * 5
        );
        let m1 = connect(&m, &o.with_pattern(Pattern::M1)).unwrap();
        // Two lines per interior node.
        assert_eq!(m1.lines.len(), 2 * 3 * 4);
        let m4 = connect(&m, &o).unwrap();
        assert_eq!(m4.lines.len(), 3 * 3 * 4);
        // M2 keeps the nodes with r + c even and the corners: 15 even nodes, and of the
        // corners (0,5) and (4,5) are odd.
        let m2 = connect(&m, &o.with_pattern(Pattern::M2)).unwrap();
        assert_eq!(m2.grid.nodes.len(), 17);
    }

    #[test]
    fn m2_phase_picks_the_kept_parity_and_so_the_split_corners() {
        // A 5 x 6 matrix (n = 4, m = 3): with r + c even kept, (0,0) and (4,0) are split and
        // (0,5), (4,5) quarter diamonds; falling keeps r + c odd and swaps them.
        let m = matrix(5, 6, false);
        let corners = [(0u32, 0u32), (0, 5), (4, 5), (4, 0)];
        for phase in [DiagonalPhase::Rising, DiagonalPhase::Falling] {
            let o = ConnectOptions::DEFAULT
                .with_pattern(Pattern::M2)
                .with_phase(phase);
            let cg = connect(&m, &o).unwrap();
            check(&cg, 4);
            let p = Pattern::diagrid_parity(phase) as u32;
            for r in 1..4u32 {
                for c in 1..5u32 {
                    let kept = cg.matrix_node.contains(&(r, c));
                    assert_eq!(kept, (r + c) % 2 == p, "{phase:?} ({r}, {c})");
                }
            }
            // A split corner lies in two triangles, a quarter diamond in one.
            let split = Pattern::diagrid_split_corners(phase, 4, 3);
            for (j, rc) in corners.iter().enumerate() {
                let node = cg.matrix_node.iter().position(|x| x == rc).unwrap() as u32;
                let cells = cg
                    .grid
                    .cells
                    .iter()
                    .filter(|cell| cell.nodes().contains(&node))
                    .count();
                assert_eq!(cells, if split[j] { 2 } else { 1 }, "{phase:?} {rc:?}");
            }
        }
        assert_eq!(
            Pattern::diagrid_split_corners(DiagonalPhase::Rising, 4, 3),
            [true, false, false, true]
        );
    }

    #[test]
    fn ring_has_no_seam() {
        let m = matrix(5, 8, true);
        for (pattern, valence) in [
            (Pattern::M1, 4),
            (Pattern::M2, 4),
            (Pattern::M3, 6),
            (Pattern::M4, 6),
        ] {
            let cg = connect(&m, &ConnectOptions::DEFAULT.with_pattern(pattern)).unwrap();
            cg.grid.check_invariants().unwrap();
            let boundary = cg.grid.boundary_nodes();
            let val = valences(&cg.grid);
            for i in 0..cg.grid.nodes.len() {
                let (r, _) = cg.matrix_node[i];
                assert_eq!(boundary[i], r == 0 || r == 4, "{pattern} node {i}");
                if !boundary[i] {
                    assert_eq!(val[i], valence);
                }
            }
        }
        assert!(
            connect(
                &matrix(5, 7, true),
                &ConnectOptions::DEFAULT.with_pattern(Pattern::M2)
            )
            .is_err()
        );
    }

    #[test]
    fn m4_phase_splits_chosen_corners() {
        let m = matrix(4, 5, false);
        let diagonal_at = |cg: &ConnectedGrid, node: u32| {
            cg.grid
                .cells
                .iter()
                .filter(|c| c.nodes().contains(&node))
                .count()
        };
        let rising = connect(&m, &ConnectOptions::DEFAULT).unwrap();
        let falling = connect(
            &m,
            &ConnectOptions::DEFAULT.with_phase(DiagonalPhase::Falling),
        )
        .unwrap();
        // Corner (0,0) is split (two triangles) with rising row 0, left to one with falling.
        assert_eq!(diagonal_at(&rising, 0), 2);
        assert_eq!(diagonal_at(&falling, 0), 1);
        assert_eq!(diagonal_at(&rising, 4), 1);
        assert_eq!(diagonal_at(&falling, 4), 2);
    }

    /// A flat `rows x cols` matrix filling the quadrilateral `p` (counter-clockwise from
    /// node `(0, 0)`) bilinearly.
    fn quad_matrix(rows: usize, cols: usize, p: [DVec3; 4]) -> NodeMatrix {
        let mut positions = Vec::new();
        for r in 0..rows {
            for c in 0..cols {
                let (u, v) = (c as f64 / (cols - 1) as f64, r as f64 / (rows - 1) as f64);
                positions.push(
                    p[0] * (1.0 - u) * (1.0 - v)
                        + p[1] * u * (1.0 - v)
                        + p[2] * u * v
                        + p[3] * (1.0 - u) * v,
                );
            }
        }
        NodeMatrix {
            rows,
            cols,
            periodic: false,
            positions,
        }
    }

    fn cells_at(cg: &ConnectedGrid, node: u32) -> usize {
        cg.grid
            .cells
            .iter()
            .filter(|c| c.nodes().contains(&node))
            .count()
    }

    fn angle_at(p: [DVec3; 4], k: usize) -> f64 {
        (p[(k + 3) % 4] - p[k])
            .angle_between(p[(k + 1) % 4] - p[k])
            .to_degrees()
    }

    /// Hand-made patches with an acute and an obtuse corner at each end: whatever the phase,
    /// each end cell row of M3 and M4 splits its obtuse corner (two triangles there) and
    /// leaves the acute one whole, with every interior node still at valence 6.
    #[test]
    fn triangle_patterns_split_each_ends_obtuse_corner() {
        // Corners (0,0) 120°, (0,n) 60°, and on the last row (m,n) 60°, (m,0) 120°: the
        // two obtuse corners sit on one side, which no single lean splits both of.
        let x = 20.0 * 3f64.sqrt() / 2.0;
        let a = DVec3::new(0.0, -5.0, 0.0);
        let b = DVec3::new(x, -15.0, 0.0);
        let c = DVec3::new(x, 15.0, 0.0);
        let d = DVec3::new(0.0, 5.0, 0.0);
        // Turned by half, the obtuse corners change ends of each row.
        let shapes = [[a, b, c, d], [c, d, a, b]];
        for p in shapes {
            let m = quad_matrix(9, 10, p);
            let corners = [0u32, 9, 89, 80];
            for pattern in [Pattern::M3, Pattern::M4] {
                for phase in [DiagonalPhase::Rising, DiagonalPhase::Falling] {
                    let cg = connect(
                        &m,
                        &ConnectOptions::DEFAULT
                            .with_pattern(pattern)
                            .with_phase(phase),
                    )
                    .unwrap();
                    check(&cg, 6);
                    for (k, &corner) in corners.iter().enumerate() {
                        let angle = angle_at(p, k);
                        let fan = cells_at(&cg, corner);
                        if angle > 100.0 {
                            assert_eq!(fan, 2, "{pattern} {phase:?}: {angle:.0}° corner {k}");
                        } else if angle < 80.0 {
                            assert_eq!(fan, 1, "{pattern} {phase:?}: {angle:.0}° corner {k}");
                        }
                    }
                }
            }
        }
    }

    /// Near-right corners keep the pattern: M3 leans one way in every row.
    #[test]
    fn right_corners_keep_one_lean() {
        let m = matrix(6, 7, false);
        for phase in [DiagonalPhase::Rising, DiagonalPhase::Falling] {
            let cg = connect(
                &m,
                &ConnectOptions::DEFAULT
                    .with_pattern(Pattern::M3)
                    .with_phase(phase),
            )
            .unwrap();
            let split = Pattern::M3.split_corners(phase, 4);
            for (k, corner) in [0u32, 6, 41, 35].into_iter().enumerate() {
                assert_eq!(cells_at(&cg, corner), if split[k] { 2 } else { 1 });
            }
        }
    }

    /// Whether cell row `r` of a connected M3/M4 `cols`-column matrix leans rising: its first
    /// cell's first triangle holds `(r+1, 1)`.
    fn row_rises(cg: &ConnectedGrid, cols: usize, r: usize) -> bool {
        let cell = &cg.grid.cells[2 * r * (cols - 1)];
        cell.nodes().contains(&(((r + 1) * cols + 1) as u32))
    }

    /// A trapezoid whose last row has two 110° corners: whichever lean that row takes, it
    /// cuts one of them, so M3 forms bands of whole rows (5 of about 6 rows for 24 cell rows,
    /// an odd count since both end rows keep the pattern's lean), each row one lean, every
    /// interior node at valence 6. A rectangle keeps one lean.
    #[test]
    fn m3_bands_rows_where_an_end_row_cuts_an_obtuse_corner() {
        let h = 30.0;
        let inset = h / 110f64.to_radians().tan().abs();
        let p = [
            DVec3::new(0.0, 0.0, 0.0),
            DVec3::new(60.0, 0.0, 0.0),
            DVec3::new(60.0 - inset, h, 0.0),
            DVec3::new(inset, h, 0.0),
        ];
        assert!((angle_at(p, 2) - 110.0).abs() < 1e-9 && (angle_at(p, 3) - 110.0).abs() < 1e-9);
        let (rows, cols) = (25, 30);
        for phase in [DiagonalPhase::Rising, DiagonalPhase::Falling] {
            let o = ConnectOptions::DEFAULT
                .with_pattern(Pattern::M3)
                .with_phase(phase);
            let cg = connect(&quad_matrix(rows, cols, p), &o).unwrap();
            check(&cg, 6);
            let leans: Vec<bool> = (0..rows - 1).map(|r| row_rises(&cg, cols, r)).collect();
            for (r, cell) in cg.grid.cells.chunks(2 * (cols - 1)).enumerate() {
                // Every cell of a row leans alike: each cell's first triangle holds (r+1, c+1)
                // when rising.
                for (c, pair) in cell.chunks(2).enumerate() {
                    let holds = pair[0].nodes().contains(&(((r + 1) * cols + c + 1) as u32));
                    assert_eq!(holds, leans[r], "{phase:?}: row {r} cell {c}");
                }
            }
            let changes = leans.windows(2).filter(|w| w[0] != w[1]).count();
            assert_eq!(changes, 4, "{phase:?}: {leans:?}");
            assert_eq!(leans[0], phase == DiagonalPhase::Rising);
            assert_eq!(leans[0], leans[rows - 2]);
            let rectangle = connect(&matrix(rows, cols, false), &o).unwrap();
            assert!(
                (0..rows - 1).all(|r| row_rises(&rectangle, cols, r) == leans[0]),
                "{phase:?}"
            );
        }
    }

    #[test]
    fn too_small() {
        assert!(connect(&matrix(1, 5, false), &ConnectOptions::DEFAULT).is_err());
    }
}
