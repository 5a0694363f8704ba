//! The spring-mass model of the spring net-like method (paper section 4) and its dynamic
//! relaxation (section 5.2).
//!
//! Each grid node is a particle; each grid edge a grid-edge spring (Eq. 3) that evens out the
//! grid size; each cell's edges face-edge springs (Eq. 5) and each quad's diagonals visual
//! springs (Eq. 6) that regularise the cell; constraint springs or strict projections keep the
//! nodes on the surface (Eq. 9), boundary nodes on their curves (Eq. 10) and corners or anchors
//! on their points (Eq. 11); drag (Eq. 12) dissipates the motion. The resultant (Eq. 13) is
//! integrated by the Verlet algorithm.
#![forbid(unsafe_code)]

mod constraints;
mod forces;
mod options;
mod relax;
mod size_control;
mod spring_net;

pub use constraints::{Constraints, PointConstraint};
pub use options::{RelaxOptions, SpringCoefficients, Strictness};
pub use relax::{RelaxError, RelaxReport, relax};
pub use size_control::{eq16_slack_lengths, eq17_coefficients, size_control_springs};
pub use spring_net::SpringNet;

#[cfg(test)]
mod tests {
    use super::*;
    use springgrid_geometry::{Cell, DVec3, Grid, SurfaceIndex, SurfaceMesh};

    /// The plane z = 0 over [-10, 10]², 8 x 8 squares.
    fn plane() -> SurfaceIndex {
        let mut p = Vec::new();
        for j in 0..=8 {
            for i in 0..=8 {
                p.push(DVec3::new(
                    -10.0 + 2.5 * i as f64,
                    -10.0 + 2.5 * j as f64,
                    0.0,
                ));
            }
        }
        let mut t = Vec::new();
        for j in 0..8u32 {
            for i in 0..8u32 {
                let a = j * 9 + i;
                t.push([a, a + 1, a + 10]);
                t.push([a, a + 10, a + 9]);
            }
        }
        SurfaceIndex::new(&SurfaceMesh::new(p, t).unwrap())
    }

    fn triangle(apex: DVec3) -> (Grid, Constraints) {
        let grid = Grid {
            nodes: vec![DVec3::new(0.0, 0.0, 0.0), DVec3::new(3.0, 0.0, 0.0), apex],
            cells: vec![Cell::Tri([0, 1, 2])],
        };
        let mut c = Constraints::surface_only(3);
        c.points = vec![
            PointConstraint {
                node: 0,
                target: grid.nodes[0],
            },
            PointConstraint {
                node: 1,
                target: grid.nodes[1],
            },
        ];
        (grid, c)
    }

    fn run(grid: &mut Grid, c: &Constraints, coeff: SpringCoefficients) -> RelaxReport {
        let opts = RelaxOptions::DEFAULT
            .with_coefficients(coeff)
            .with_tolerance(1e-12)
            .with_max_iterations(100_000);
        let net = SpringNet::new(grid);
        relax(grid, &net, &plane(), c, &opts, &mut |_, _| true).unwrap()
    }

    #[test]
    fn grid_edge_springs_settle_where_statics_says() {
        // Grid-edge springs alone (k_f = k_v = 0), both base nodes fixed 3 m apart. By
        // symmetry the apex sits on the bisector; it is in equilibrium when its two springs
        // are slack, |d| = e_g = f_g l̄ with l̄ = (2|d| + 3) / 3, so |d| = 3 f_g / (3 - 2 f_g)
        // = 2.4 / 1.4 for f_g = 0.8, at height sqrt(|d|² - 1.5²).
        let (mut g, c) = triangle(DVec3::new(1.2, 0.4, 0.0));
        let rep = run(
            &mut g,
            &c,
            SpringCoefficients::DEFAULT.with_k_f(0.0).with_k_v(0.0),
        );
        assert!(rep.converged, "{rep:?}");
        let d = 2.4 / 1.4;
        let h = (d * d - 1.5f64 * 1.5).sqrt();
        assert!(
            g.nodes[2].distance(DVec3::new(1.5, h, 0.0)) < 1e-6,
            "{}",
            g.nodes[2]
        );
        assert_eq!(g.nodes[0], DVec3::ZERO);
    }

    #[test]
    fn face_springs_make_the_triangle_equilateral() {
        // Face-edge springs alone: all three sides pulled to their mean, so the apex goes to
        // the equilateral position (1.5, 3 √3 / 2).
        let (mut g, c) = triangle(DVec3::new(0.7, 1.0, 0.0));
        let rep = run(&mut g, &c, SpringCoefficients::DEFAULT.with_k_g(0.0));
        assert!(rep.converged);
        assert!(
            g.nodes[2].distance(DVec3::new(1.5, 1.5 * 3f64.sqrt(), 0.0)) < 1e-6,
            "{}",
            g.nodes[2]
        );
    }

    #[test]
    fn strict_surface_keeps_nodes_on_the_plane() {
        let (mut g, c) = triangle(DVec3::new(1.0, 1.0, 0.5));
        let opts = RelaxOptions::DEFAULT.with_max_iterations(30);
        let net = SpringNet::new(&g);
        relax(&mut g, &net, &plane(), &c, &opts, &mut |_, _| true).unwrap();
        assert!(g.nodes.iter().all(|p| p.z.abs() < 1e-12));
    }

    #[test]
    fn cancel_stops_at_once() {
        let (mut g, c) = triangle(DVec3::new(1.0, 1.0, 0.0));
        let opts = RelaxOptions::DEFAULT;
        let mut calls = 0;
        let net = SpringNet::new(&g);
        let rep = relax(&mut g, &net, &plane(), &c, &opts, &mut |it, _| {
            calls += 1;
            it < 3
        })
        .unwrap();
        assert!(rep.cancelled);
        assert_eq!((rep.iterations, calls), (3, 3));
    }

    #[test]
    fn bad_input_changes_nothing() {
        let (mut g, mut c) = triangle(DVec3::new(1.0, 1.0, 0.0));
        let before = g.clone();
        c.node_curve[2] = Some(5);
        let net = SpringNet::new(&g);
        let err = relax(
            &mut g,
            &net,
            &plane(),
            &c,
            &RelaxOptions::DEFAULT,
            &mut |_, _| true,
        );
        assert!(matches!(err, Err(RelaxError::InvalidInput(_))));
        assert_eq!(g, before);
        let c = triangle(DVec3::ZERO).1;
        let opts =
            RelaxOptions::DEFAULT.with_coefficients(SpringCoefficients::DEFAULT.with_k_g(f64::NAN));
        let net = SpringNet::new(&g);
        assert!(relax(&mut g, &net, &plane(), &c, &opts, &mut |_, _| true).is_err());
        assert_eq!(g, before);
    }

    #[test]
    fn sized_springs_must_match_the_edges() {
        let (g, _) = triangle(DVec3::new(1.0, 1.0, 0.0));
        assert!(
            SpringNet::new(&g)
                .with_edge_springs(vec![1.0; 2], vec![1.0; 3])
                .is_err()
        );
        assert!(
            SpringNet::new(&g)
                .with_edge_springs(vec![1.0; 3], vec![1.0; 3])
                .is_ok()
        );
    }
}
