//! The spring-mass model of the spring net-like method (paper section 4) and its dynamic
//! relaxation (section 5.2).
//!
//! Each grid node is a particle; each grid edge a grid-edge spring (Eq. 3) that evens out the
//! grid size; each cell's edges face-edge springs (Eq. 5) and each quad's diagonals visual
//! springs (Eq. 6) that regularise the cell; constraint springs or strict projections keep the
//! nodes on the surface (Eq. 9), boundary nodes on their curves (Eq. 10) and corners or anchors
//! on their points (Eq. 11); drag (Eq. 12) dissipates the motion. The equilibrium of the
//! resultant (Eq. 13) is found by the paper's Verlet integration ([`Solver::Verlet`], the
//! default) or by a preconditioned descent with one prefactored sparse solve per step
//! ([`Solver::Projective`], experimental), both stopping on the same residual.
#![forbid(unsafe_code)]

mod constraints;
mod forces;
mod multilevel;
mod options;
mod projective;
mod relax;
mod size_control;
mod spring_net;
mod verlet;

pub use constraints::{Constraints, PointConstraint};
pub use options::{RelaxOptions, Solver, SpringCoefficients, Strictness};
pub use relax::{RelaxError, RelaxReport, relax};
pub use size_control::{
    DIAGRID_OUTLINE_STEP, diagrid_step_slacks, eq16_slack_lengths, eq17_coefficients,
    size_control_springs,
};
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
        run_with(grid, c, coeff, Solver::Verlet)
    }

    fn run_with(
        grid: &mut Grid,
        c: &Constraints,
        coeff: SpringCoefficients,
        solver: Solver,
    ) -> RelaxReport {
        let opts = RelaxOptions::DEFAULT
            .with_coefficients(coeff)
            .with_solver(solver)
            .with_tolerance(1e-12)
            .with_max_iterations(100_000);
        let net = SpringNet::new(grid);
        relax(grid, &net, &plane(), c, &opts, &mut |_, _| true).unwrap()
    }

    #[test]
    fn every_solver_settles_where_statics_says() {
        // As `grid_edge_springs_settle_where_statics_says`, for each solver.
        for solver in Solver::ALL {
            let (mut g, c) = triangle(DVec3::new(1.2, 0.4, 0.0));
            let rep = run_with(
                &mut g,
                &c,
                SpringCoefficients::DEFAULT.with_k_f(0.0).with_k_v(0.0),
                solver,
            );
            assert!(rep.converged && !rep.hit_step_limit, "{solver}: {rep:?}");
            assert_eq!(rep.solver, solver);
            let d = 2.4 / 1.4;
            let h = (d * d - 1.5f64 * 1.5).sqrt();
            assert!(
                g.nodes[2].distance(DVec3::new(1.5, h, 0.0)) < 1e-6,
                "{solver}: {}",
                g.nodes[2]
            );
        }
    }

    #[test]
    fn the_step_limit_is_reported() {
        let (mut g, c) = triangle(DVec3::new(1.2, 0.4, 0.0));
        let net = SpringNet::new(&g);
        let opts = RelaxOptions::DEFAULT
            .with_tolerance(1e-12)
            .with_max_iterations(5);
        let rep = relax(&mut g, &net, &plane(), &c, &opts, &mut |_, _| true).unwrap();
        assert_eq!(rep.iterations, 5);
        assert!(rep.hit_step_limit && !rep.converged, "{rep:?}");
        assert!(rep.residual > 1e-12);
    }

    #[test]
    fn f_g_outside_zero_one_and_huge_step_limits_are_refused() {
        // Issue 12 items 3 and 4: f_g of 1, 1.5 and 10 and a step limit of usize::MAX
        // were accepted.
        let (mut g, c) = triangle(DVec3::new(1.0, 1.0, 0.0));
        let before = g.clone();
        let net = SpringNet::new(&g);
        for f_g in [0.0, 1.0, 1.5, 10.0] {
            let opts =
                RelaxOptions::DEFAULT.with_coefficients(SpringCoefficients::DEFAULT.with_f_g(f_g));
            let err = relax(&mut g, &net, &plane(), &c, &opts, &mut |_, _| true);
            assert!(
                matches!(&err, Err(RelaxError::InvalidInput(m)) if m.contains("f_g")),
                "{f_g}: {err:?}"
            );
        }
        for limit in [usize::MAX, RelaxOptions::MAX_ITERATIONS_CAP + 1] {
            let opts = RelaxOptions::DEFAULT.with_max_iterations(limit);
            let err = relax(&mut g, &net, &plane(), &c, &opts, &mut |_, _| true);
            assert!(
                matches!(&err, Err(RelaxError::InvalidInput(m)) if m.contains("step limit")),
                "{limit}: {err:?}"
            );
        }
        assert_eq!(g, before);
        let opts = RelaxOptions::DEFAULT.with_max_iterations(RelaxOptions::MAX_ITERATIONS_CAP);
        assert!(relax(&mut g, &net, &plane(), &c, &opts, &mut |_, _| true).is_ok());
    }

    #[test]
    fn solver_names_round_trip() {
        for s in Solver::ALL {
            assert_eq!(s.name().parse::<Solver>(), Ok(s));
            assert_eq!(s.to_string().to_uppercase().parse::<Solver>(), Ok(s));
        }
        assert!("newton".parse::<Solver>().is_err());
        assert_eq!(RelaxOptions::DEFAULT.solver, Solver::Multilevel);
    }

    #[test]
    fn options_without_a_solver_deserialize_to_the_default() {
        let mut v =
            serde_json::to_value(RelaxOptions::DEFAULT.with_solver(Solver::Projective)).unwrap();
        assert_eq!(v["solver"], "projective");
        v.as_object_mut().unwrap().remove("solver");
        let back: RelaxOptions = serde_json::from_value(v).unwrap();
        assert_eq!(back, RelaxOptions::DEFAULT);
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
