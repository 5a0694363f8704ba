//! The pipeline stage by stage on the built-in patch, with the invariants checked after each
//! stage: no flipped parameter triangle after LSCM; every node on the surface, boundary nodes
//! on their own side and corners on the corners after the initial grid and each relaxation;
//! one valence inside after connection.

use springgrid::geometry::{PatchSides, SurfaceIndex, tolerance};
use springgrid::initial::{InitialGrid, initial_grid};
use springgrid::relaxation::{Constraints, PointConstraint, SpringNet, relax};
use springgrid::{
    ConnectOptions, CornerSpec, Example, Grid, InitialGridOptions, LscmOptions, NodeMatrix,
    Pattern, RelaxOptions, connection, lscm, quality,
};

fn on_surface(index: &SurfaceIndex, nodes: &[springgrid::DVec3], tol: f64, stage: &str) {
    for (i, p) in nodes.iter().enumerate() {
        let d = index.closest_point_exact(*p).distance_squared.sqrt();
        assert!(d <= tol, "{stage}: node {i} is {d:e} off the surface");
    }
}

fn on_sides(init: &InitialGrid, m: &NodeMatrix, tol: f64, stage: &str) {
    let (rows, cols) = (m.rows, m.cols);
    for r in 0..rows {
        for c in 0..cols {
            let side = if r == 0 {
                0
            } else if r == rows - 1 {
                2
            } else if c == 0 {
                3
            } else if c == cols - 1 {
                1
            } else {
                continue;
            };
            let p = m.at(r, c);
            let (q, _) = init.sides[side].closest_point(p);
            assert!(
                q.distance(p) <= tol,
                "{stage}: boundary node ({r},{c}) is off side {side}"
            );
        }
    }
    for (r, c) in [(0, 0), (0, cols - 1), (rows - 1, cols - 1), (rows - 1, 0)] {
        assert!(
            m.at(r, c).distance(init.nodes.at(r, c)) <= 1e-12,
            "{stage}: corner ({r},{c}) moved"
        );
    }
}

fn constraints(init: &InitialGrid, rows: usize, cols: usize) -> Constraints {
    let mut c = Constraints::surface_only(rows * cols);
    c.curves = init.sides.to_vec();
    for r in 0..rows {
        for col in 0..cols {
            let k = r * cols + col;
            c.node_curve[k] = if r == 0 {
                Some(0)
            } else if r == rows - 1 {
                Some(2)
            } else if col == 0 {
                Some(3)
            } else if col == cols - 1 {
                Some(1)
            } else {
                None
            };
        }
    }
    for (r, col) in [(0, 0), (0, cols - 1), (rows - 1, cols - 1), (rows - 1, 0)] {
        c.points.push(PointConstraint {
            node: (r * cols + col) as u32,
            target: init.nodes.at(r, col),
        });
    }
    c
}

#[test]
fn every_stage_keeps_its_invariants() {
    let ex = Example::Patch;
    let (nu, nv) = (60, 40);
    let mesh = ex.mesh(nu, nv);
    let index = SurfaceIndex::new(&mesh);

    let param = lscm::lscm(&mesh, &LscmOptions::DEFAULT).unwrap();
    assert!(lscm::flipped_triangles(&mesh, &param.uv).is_empty());

    let sides = PatchSides::new(
        &mesh,
        CornerSpec::Vertices(Example::corner_vertices(nu, nv)),
    )
    .unwrap();
    let init = initial_grid(
        &mesh,
        &param.uv,
        &sides,
        &InitialGridOptions::DEFAULT.with_counts(30, 20),
    )
    .unwrap();
    let (rows, cols) = (init.nodes.rows, init.nodes.cols);
    assert_eq!((rows, cols), (22, 32));
    let l = Grid::mean_edge_length(&init.nodes.quad_grid());
    let tol = tolerance::ON_SURFACE_RELATIVE * l;
    on_surface(&index, &init.nodes.positions, tol, "initial grid");
    on_sides(&init, &init.nodes, tol, "initial grid");
    // The LSCM domain of the bowed patch is slightly non-convex: a few line samples fall
    // outside it and are clamped to its nearest point, which still lies on the surface.
    assert!(
        init.clamped_samples * 100 < init.samples,
        "{} of {}",
        init.clamped_samples,
        init.samples
    );

    // Node adjustment on the quad grid.
    let mut quad = init.nodes.quad_grid();
    let c = constraints(&init, rows, cols);
    let quad_net = SpringNet::new(&quad);
    let rep = relax(
        &mut quad,
        &quad_net,
        &index,
        &c,
        &RelaxOptions::DEFAULT,
        &mut |_, _| true,
    )
    .unwrap();
    assert!(rep.iterations > 0 && rep.residual.is_finite());
    let adjusted = NodeMatrix {
        positions: quad.nodes.clone(),
        ..init.nodes.clone()
    };
    on_surface(&index, &adjusted.positions, tol, "node adjustment");
    on_sides(&init, &adjusted, tol, "node adjustment");

    // Connection: one valence inside, every pattern.
    for (pattern, valence) in [(Pattern::M1, 4), (Pattern::M3, 6), (Pattern::M4, 6)] {
        let cg =
            connection::connect(&adjusted, &ConnectOptions::DEFAULT.with_pattern(pattern)).unwrap();
        let report = quality::evaluate(&cg.grid);
        assert_eq!(report.singular_vertices, 0, "{pattern}");
        assert_eq!(
            report.interior_vertices,
            (rows - 2) * (cols - 2),
            "{pattern}"
        );
        assert!(
            report
                .vertex_fluency
                .iter()
                .flatten()
                .all(|v| v.valence == valence)
        );
    }

    // Final relaxation with the M4 cells.
    let mut cg = connection::connect(&adjusted, &ConnectOptions::DEFAULT).unwrap();
    let net = SpringNet::new(&cg.grid).with_lines(cg.lines.clone());
    relax(
        &mut cg.grid,
        &net,
        &index,
        &c,
        &RelaxOptions::DEFAULT,
        &mut |_, _| true,
    )
    .unwrap();
    let relaxed = NodeMatrix {
        positions: cg.grid.nodes.clone(),
        ..init.nodes.clone()
    };
    on_surface(&index, &relaxed.positions, tol, "relaxation");
    on_sides(&init, &relaxed, tol, "relaxation");
    assert!(quality::evaluate(&cg.grid).q_mean.unwrap() > 0.98);
}
