//! Anchors (paper 4.1.3): the nearest node, or a named one, held on a point; strict anchors
//! land exactly.

use springgrid::{Anchor, DVec3, Example, GridInputs, GridOptions, GridSize, generate_with};

use crate::invariants;

#[test]
fn anchors_pull_the_nearest_or_the_named_node_onto_them() {
    let ex = Example::Patch;
    let mesh = ex.mesh(45, 30);
    let (nu, nv) = (45, 30);
    let options = GridOptions::DEFAULT
        .with_size(GridSize::EdgeLength(2.4))
        .with_corners(springgrid::CornerSpec::Vertices(Example::corner_vertices(
            nu, nv,
        )));
    let free = generate_with(&mesh, &GridInputs::default(), &options, &mut |_, _, _| true).unwrap();
    // Two points on the surface between nodes, and one named matrix node.
    let a = ex.point(0.31, 0.42);
    let b = ex.point(0.77, 0.63);
    // Near where matrix node (3, 4) settles without anchors.
    let named_free = free
        .matrix_node
        .iter()
        .position(|&rc| rc == (3, 4))
        .unwrap();
    let c = free.grid.nodes[named_free] + DVec3::new(0.3, -0.2, 0.0);
    let inputs = GridInputs {
        anchors: vec![
            Anchor {
                point: a,
                node: None,
            },
            Anchor {
                point: b,
                node: None,
            },
            Anchor {
                point: c,
                node: Some((3, 4)),
            },
        ],
        ..GridInputs::default()
    };
    let r = generate_with(&mesh, &inputs, &options, &mut |_, _, _| true).unwrap();
    invariants::check(&mesh, &r);
    let nearest = |p: DVec3| {
        r.grid
            .nodes
            .iter()
            .map(|n| n.distance(p))
            .fold(f64::INFINITY, f64::min)
    };
    // The anchors project onto the mesh (within its chord error of the exact surface).
    assert!(
        nearest(a) < 0.05 && nearest(b) < 0.05,
        "{} {}",
        nearest(a),
        nearest(b)
    );
    assert!(
        nearest(a)
            < free
                .grid
                .nodes
                .iter()
                .map(|n| n.distance(a))
                .fold(f64::INFINITY, f64::min)
                + 1e-12
    );
    let named = r.matrix_node.iter().position(|&rc| rc == (3, 4)).unwrap();
    assert!(r.grid.nodes[named].distance(c) < 0.05);
    // Exactly on the projected point: the point constraints say where, and they are met.
    assert_eq!(r.constraints.points.len(), 4 + 3);
    for p in &r.constraints.points {
        assert!(r.grid.nodes[p.node as usize].distance(p.target) < 1e-12);
    }
    assert!(r.quality.q_mean.unwrap() > 0.98);
}

#[test]
fn an_anchor_far_from_the_surface_is_refused() {
    let mesh = Example::Patch.mesh(20, 12);
    let inputs = GridInputs {
        anchors: vec![Anchor {
            point: DVec3::new(0.0, 0.0, 50.0),
            node: None,
        }],
        ..GridInputs::default()
    };
    let e = generate_with(&mesh, &inputs, &GridOptions::DEFAULT, &mut |_, _, _| true).unwrap_err();
    assert!(e.to_string().contains("from the surface"), "{e}");
    let inputs = GridInputs {
        anchors: vec![Anchor {
            point: DVec3::new(f64::NAN, 0.0, 0.0),
            node: None,
        }],
        ..GridInputs::default()
    };
    let e = generate_with(&mesh, &inputs, &GridOptions::DEFAULT, &mut |_, _, _| true).unwrap_err();
    assert!(e.to_string().contains("not finite"), "{e}");
}

#[test]
fn anchors_on_missing_or_shared_nodes_are_refused() {
    let ex = Example::Patch;
    let mesh = ex.mesh(30, 20);
    let options = GridOptions::DEFAULT.with_size(GridSize::Counts { n: 6, m: 4 });
    let err = |anchors: Vec<Anchor>| {
        let inputs = GridInputs {
            anchors,
            ..GridInputs::default()
        };
        match generate_with(&mesh, &inputs, &options, &mut |_, _, _| true) {
            Err(e) => e.to_string(),
            Ok(_) => panic!("accepted"),
        }
    };
    let p = ex.point(0.5, 0.5);
    let e = err(vec![Anchor {
        point: p,
        node: Some((99, 99)),
    }]);
    assert!(e.contains("does not have"), "{e}");
    let e = err(vec![
        Anchor {
            point: p,
            node: None,
        },
        Anchor {
            point: p + DVec3::new(0.01, 0.0, 0.0),
            node: None,
        },
    ]);
    assert!(e.contains("both hold node"), "{e}");
}
