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

    #[test]
    fn too_small() {
        assert!(connect(&matrix(1, 5, false), &ConnectOptions::DEFAULT).is_err());
    }
}
