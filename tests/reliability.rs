//! Never a silent garbage grid: scale-free geometry, a node cap checked before allocating,
//! warnings for folded or sliver cells (issue 12's findings, each a test that failed before).

use springgrid::{
    CornerSpec, Example, GridError, GridOptions, GridSize, Pattern, SurfaceMesh, WarningKind,
    generate,
};

fn scaled(mesh: &SurfaceMesh, s: f64) -> SurfaceMesh {
    SurfaceMesh::new(
        mesh.positions().iter().map(|&p| p * s).collect(),
        mesh.triangles().to_vec(),
    )
    .unwrap()
}

/// The three-sided dome scaled by 1e-79 passed every mesh check and came back with 750 of
/// 759 coordinates NaN as a success; now every scale gives the same grid up to the scale.
#[test]
fn the_same_grid_at_any_scale() {
    let mesh = Example::ThreeSided.mesh(30, 30);
    let options = GridOptions::DEFAULT.with_size(GridSize::Counts { n: 9, m: 9 });
    let reference = generate(&mesh, &options, &mut |_, _, _| true).unwrap();
    for s in [1e-79, 1e-3, 1e3, 1e100] {
        let r = generate(&scaled(&mesh, s), &options, &mut |_, _, _| true).unwrap();
        assert!(r.grid.nodes.iter().all(|p| p.is_finite()), "scale {s}");
        assert_eq!(r.grid.cells, reference.grid.cells, "scale {s}");
        for (a, b) in r.grid.nodes.iter().zip(&reference.grid.nodes) {
            assert!(
                (*a / s - *b).length() < 1e-9 * 60.0,
                "scale {s}: {a} / s vs {b}"
            );
        }
        let (qa, qb) = (r.quality.q_mean.unwrap(), reference.quality.q_mean.unwrap());
        assert!((qa - qb).abs() < 1e-9, "scale {s}: q {qa} vs {qb}");
    }
}

/// The waist and seven-sided examples scaled far down gave NaN successes under the fuzzer.
#[test]
fn tiny_and_huge_examples_give_finite_grids_with_edge_lengths_in_scale() {
    for (example, s) in [
        (Example::Waist, 1e-79),
        (Example::SevenSided, 1e-80),
        (Example::Patch, 1e150),
    ] {
        let mesh = scaled(&example.mesh(40, 20), s);
        let l = example.default_edge_length() * 2.0 * s;
        let r = generate(
            &mesh,
            &GridOptions::DEFAULT.with_size(GridSize::EdgeLength(l)),
            &mut |_, _, _| true,
        )
        .unwrap();
        assert!(r.grid.nodes.iter().all(|p| p.is_finite()), "{example:?}");
        let mean = r.quality.edge_length_mean.unwrap();
        assert!(
            mean > 0.5 * l && mean < 2.0 * l,
            "{example:?}: {mean} vs {l}"
        );
    }
}

/// `--edge-length 0.02` on the patch (7 million nodes) ran for minutes; now it is refused at
/// once, naming the estimate and the option that raises the cap.
#[test]
fn an_oversized_request_is_refused_with_its_estimate() {
    let mesh = Example::Patch.mesh(30, 20);
    let mut stages = 0;
    let err = generate(
        &mesh,
        &GridOptions::DEFAULT.with_size(GridSize::EdgeLength(0.05)),
        &mut |_, _, _| {
            stages += 1;
            true
        },
    )
    .unwrap_err();
    assert!(matches!(err, GridError::TooLarge(_)), "{err}");
    let msg = err.to_string();
    assert!(
        msg.contains("nodes") && msg.contains("GB") && msg.contains("max_nodes"),
        "{msg}"
    );
    // Refused before the initial grid was built (only the parameterization ran).
    assert!(stages <= 2, "{stages} stages ran");
    // A raised cap lets a smaller one through, a lowered cap refuses a default-sized one.
    let options = GridOptions::DEFAULT
        .with_size(GridSize::Counts { n: 10, m: 10 })
        .with_max_nodes(100);
    let err = generate(&mesh, &options, &mut |_, _, _| true).unwrap_err();
    assert!(err.to_string().contains("about 144 nodes"), "{err}");
}

/// Four neighbouring boundary vertices as corners gave a folded grid (mean q 0.43, min q 0)
/// with exit status 0 and no word.
#[test]
fn neighbouring_corners_give_a_warning_with_a_hint() {
    let (nu, nv) = (30, 20);
    let mesh = Example::Patch.mesh(nu, nv);
    let options = GridOptions::DEFAULT
        .with_size(GridSize::Counts { n: 8, m: 6 })
        .with_corners(CornerSpec::Vertices([0, 1, 2, 3]));
    let r = generate(&mesh, &options, &mut |_, _, _| true).unwrap();
    assert!(!r.warnings.is_empty(), "q {:?}", r.quality.q_mean);
    assert!(
        r.warnings
            .iter()
            .any(|w| w.message.contains("corners auto")),
        "{:?}",
        r.warnings
    );
}

/// The waist without size control has folded cells (min q 0.014): reported, not silent.
#[test]
fn the_waist_without_size_control_warns_of_its_folds() {
    let mesh = Example::Waist.default_mesh();
    let options = GridOptions::DEFAULT
        .with_size(GridSize::EdgeLength(Example::Waist.default_edge_length()))
        .with_pattern(Pattern::M1)
        .with_size_control(false);
    let r = generate(&mesh, &options, &mut |_, _, _| true).unwrap();
    assert!(r.quality.folded_quads > 0, "the case lost its folds");
    let kinds: Vec<WarningKind> = r.warnings.iter().map(|w| w.kind).collect();
    assert!(kinds.contains(&WarningKind::FoldedCells), "{kinds:?}");
    assert!(kinds.contains(&WarningKind::PoorCells), "{kinds:?}");
}

/// `--edge-length 1e9` silently gave a 9-node grid.
#[test]
fn an_edge_length_beyond_the_surface_is_reported() {
    let mesh = Example::Patch.mesh(30, 20);
    let r = generate(
        &mesh,
        &GridOptions::DEFAULT.with_size(GridSize::EdgeLength(1e9)),
        &mut |_, _, _| true,
    )
    .unwrap();
    assert!(
        r.warnings.iter().any(|w| w.kind == WarningKind::EdgeLength),
        "{:?}",
        r.warnings
    );
}

/// A clean default grid carries no quality warning.
#[test]
fn a_good_grid_has_no_quality_warning() {
    let mesh = Example::Patch.mesh(45, 30);
    let r = generate(
        &mesh,
        &GridOptions::DEFAULT.with_size(GridSize::EdgeLength(2.4)),
        &mut |_, _, _| true,
    )
    .unwrap();
    let quality: Vec<_> = r
        .warnings
        .iter()
        .filter(|w| w.kind != WarningKind::StepLimit)
        .collect();
    assert!(quality.is_empty(), "{quality:?}");
}
