//! Bad requests give a clear error and no output.

use springgrid::{CornerSpec, Example, GridError, GridOptions, GridSize, Stage, generate};

#[test]
fn corner_off_the_boundary() {
    let mesh = Example::Patch.mesh(10, 8);
    let options = GridOptions::DEFAULT.with_corners(CornerSpec::Vertices([0, 10, 12, 88]));
    let err = generate(&mesh, &options, &mut |_, _, _| true).unwrap_err();
    assert!(matches!(err, GridError::Sides(_)));
    assert!(err.to_string().contains("not on the boundary"), "{err}");
}

#[test]
fn bad_sizes() {
    let mesh = Example::Patch.mesh(10, 8);
    for size in [
        GridSize::EdgeLength(0.0),
        GridSize::EdgeLength(f64::NAN),
        GridSize::Counts { n: 0, m: 3 },
    ] {
        let err = generate(
            &mesh,
            &GridOptions::DEFAULT.with_size(size),
            &mut |_, _, _| true,
        )
        .unwrap_err();
        assert!(matches!(err, GridError::InvalidOptions(_)), "{err}");
    }
}

#[test]
fn cancel_during_node_adjustment() {
    let mesh = Example::Patch.mesh(20, 14);
    let mut seen = Vec::new();
    let err = generate(&mesh, &GridOptions::DEFAULT, &mut |s, i, _| {
        seen.push((s, i));
        !(s == Stage::NodeAdjustment && i == 5)
    })
    .unwrap_err();
    assert_eq!(err, GridError::Cancelled);
    assert_eq!(seen.last(), Some(&(Stage::NodeAdjustment, 5)));
    assert!(!seen.iter().any(|&(s, _)| s == Stage::Relaxation));
}

#[test]
fn cancel_at_the_first_stage() {
    let mesh = Example::Patch.mesh(20, 14);
    let err = generate(&mesh, &GridOptions::DEFAULT, &mut |_, _, _| false).unwrap_err();
    assert_eq!(err, GridError::Cancelled);
}

#[test]
fn an_edge_length_too_small_for_the_surface_is_refused_before_allocating() {
    for ex in [Example::Patch, Example::SunValley, Example::ThreeSided] {
        let mesh = ex.mesh(20, 10);
        let options = GridOptions::DEFAULT.with_size(GridSize::EdgeLength(1e-6));
        match generate(&mesh, &options, &mut |_, _, _| true) {
            Err(e) => assert!(e.to_string().contains("at most 5000"), "{}: {e}", ex.name()),
            Ok(_) => panic!("{} accepted a 1 µm edge length", ex.name()),
        }
    }
}
