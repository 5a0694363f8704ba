//! Grids that grade by default: counts chosen from the surface and automatic size control on
//! narrowing surfaces made here, none of them a built-in example (kept aside from tuning).

use springgrid::{
    DVec3, Example, GridOptions, GridSize, LinePair, Pattern, SizeControl, SurfaceMesh,
    WarningKind, generate,
};

use crate::invariants;
use crate::surfaces::mesh_of;

/// A twisted, arched strip 44 m long whose width falls from 22 m at the ends to 22/r at the
/// middle.
fn narrowing(r: f64) -> SurfaceMesh {
    mesh_of(
        |u, v| {
            let s = 2.0 * u - 1.0;
            let half = 11.0 * (1.0 - (1.0 - 1.0 / r) * (1.0 - s * s));
            let t = 2.0 * v - 1.0;
            let (x, y) = (22.0 * s, t * half);
            DVec3::new(x, y + 1.5 * s * s * s, 5.0 * (1.0 - s * s) + 0.08 * x * t)
        },
        88,
        44,
    )
}

/// A shell 40 m long whose width falls linearly from 24 m to 24/r, bowing up 6 m.
fn tapering(r: f64) -> SurfaceMesh {
    mesh_of(
        |u, v| {
            let half = 12.0 * (1.0 - (1.0 - 1.0 / r) * u);
            let t = 2.0 * v - 1.0;
            DVec3::new(40.0 * u, t * half, 6.0 * (1.0 - t * t) * (1.0 - 0.4 * u))
        },
        80,
        40,
    )
}

fn run(mesh: &SurfaceMesh, pattern: Pattern, l: f64) -> springgrid::GridResult {
    let options = GridOptions::DEFAULT
        .with_size(GridSize::EdgeLength(l))
        .with_pattern(pattern);
    generate(mesh, &options, &mut |_, _, _| true).unwrap()
}

/// Grading switched on by itself, no folded quad, no fold or poor-cell warning, min q >= 0.5.
fn assert_graded_without_folds_or_slivers(g: &springgrid::GridResult, what: &str) {
    let q = &g.quality;
    assert!(
        g.resolved.size_control,
        "{what}: grading was not switched on"
    );
    assert_eq!(q.folded_quads, 0, "{what}");
    assert!(
        g.warnings
            .iter()
            .all(|w| w.kind != WarningKind::FoldedCells && w.kind != WarningKind::PoorCells),
        "{what}: {:?}",
        g.warnings
    );
    assert!(q.q_min.unwrap() >= 0.5, "{what}: min q {:?}", q.q_min);
}

#[test]
fn narrowing_and_tapering_surfaces_grade_without_folds_or_slivers() {
    for r in [2.0, 3.0, 4.0] {
        for (name, mesh) in [("narrowing", narrowing(r)), ("tapering", tapering(r))] {
            for pattern in [Pattern::M1, Pattern::M4] {
                let g = run(&mesh, pattern, 2.0);
                let q = &g.quality;
                let what = format!("{name} 1:{r} {pattern}");
                assert_graded_without_folds_or_slivers(&g, &what);
                assert!(q.q_mean.unwrap() >= 0.97, "{what}: mean q {:?}", q.q_mean);
                let mean = q.edge_length_mean.unwrap();
                assert!((mean - 2.0).abs() <= 0.1, "{what}: mean edge {mean}");
            }
        }
    }
}

#[test]
fn a_surface_that_does_not_narrow_keeps_uniform_springs() {
    let mesh = narrowing(1.1);
    let g = run(&mesh, Pattern::M4, 2.0);
    assert!(!g.resolved.size_control);
    assert!(g.resolved.curve_ratio < GridOptions::GRADING_RATIO);
    assert_eq!(g.resolved.counts_tried, 1);
}

#[test]
fn size_control_off_is_honoured_and_given_counts_win() {
    let mesh = narrowing(3.0);
    let off = GridOptions::DEFAULT
        .with_size(GridSize::EdgeLength(2.0))
        .with_size_control(false);
    assert_eq!(off.size_control, SizeControl::Off);
    let g = generate(&mesh, &off, &mut |_, _, _| true).unwrap();
    assert!(!g.resolved.size_control);
    let counts = GridOptions::DEFAULT.with_size(GridSize::Counts { n: 12, m: 5 });
    let g = generate(&mesh, &counts, &mut |_, _, _| true).unwrap();
    assert_eq!((g.resolved.n, g.resolved.m), (12, 5));
    assert_eq!(g.resolved.counts_tried, 1);
}

/// The rule's pick (formula and neighbour search) against a brute-force sweep of (n, m):
/// within 0.005 of the best mean q among the sweep's grids whose mean edge is within 5 % of
/// the request.
#[test]
fn the_count_rule_is_near_the_best_of_a_sweep() {
    for (name, mesh) in [
        ("narrowing 1:3", narrowing(3.0)),
        ("tapering 1:3", tapering(3.0)),
    ] {
        let l = 2.5;
        let pick = run(&mesh, Pattern::M4, l);
        let q_pick = pick.quality.q_mean.unwrap();
        let (n0, m0) = (pick.resolved.n, pick.resolved.m);
        let mut best = 0.0f64;
        for n in n0.saturating_sub(3).max(1)..=n0 + 3 {
            for m in m0.saturating_sub(2).max(1)..=m0 + 2 {
                let o = GridOptions::DEFAULT
                    .with_size(GridSize::Counts { n, m })
                    .with_size_control(true);
                let g = generate(&mesh, &o, &mut |_, _, _| true).unwrap();
                let mean = g.quality.edge_length_mean.unwrap();
                if ((mean - l) / l).abs() <= 0.05 {
                    best = best.max(g.quality.q_mean.unwrap());
                }
            }
        }
        assert!(
            q_pick >= best - 0.005,
            "{name}: pick ({n0}, {m0}) q {q_pick} vs best {best}"
        );
    }
}

/// Which pair of sides carries the lines: the rule (the longer pair, so rows run along the longer
/// sides) against the other pair on the held-out surfaces, the turned copy included so that the
/// rule has to pick each pair once. Measured on the built-in examples too (README): the other
/// pair never beats the rule by more than 0.001 in mean q.
#[test]
fn the_line_pair_rule_picks_the_better_pair() {
    let turned = mesh_of(
        |u, v| {
            let half = 12.0 * (1.0 - (1.0 - 1.0 / 3.0) * v);
            let t = 2.0 * u - 1.0;
            DVec3::new(40.0 * v, t * half, 6.0 * (1.0 - t * t) * (1.0 - 0.4 * v))
        },
        40,
        80,
    );
    for (name, mesh) in [
        ("narrowing 1:3", narrowing(3.0)),
        ("tapering 1:3", tapering(3.0)),
        ("tapering 1:3 turned", turned),
    ] {
        for pattern in [Pattern::M1, Pattern::M4] {
            let options = GridOptions::DEFAULT
                .with_size(GridSize::EdgeLength(2.5))
                .with_pattern(pattern);
            let rule = generate(&mesh, &options, &mut |_, _, _| true).unwrap();
            let other_pair = match rule.resolved.line_pair {
                LinePair::First => LinePair::Second,
                LinePair::Second => LinePair::First,
            };
            let mut other = options;
            other.line_pair = Some(other_pair);
            let other = generate(&mesh, &other, &mut |_, _, _| true).unwrap();
            let (q_rule, q_other) = (rule.quality.q_mean.unwrap(), other.quality.q_mean.unwrap());
            assert!(
                q_rule >= q_other - 0.005,
                "{name} {pattern}: rule {:?} q {q_rule} against {other_pair:?} q {q_other}",
                rule.resolved.line_pair
            );
        }
    }
}

/// A flat patch with one obtuse (120°) and one acute (60°) corner: M3's single diagonal
/// direction splits the obtuse corner (its phase leaves the smaller corners whole), and no
/// cell is a sliver in either triangle pattern.
#[test]
fn triangle_patterns_split_the_obtuse_corner() {
    let (a, b, c, d) = (
        DVec3::new(0.0, 0.0, 0.0),
        DVec3::new(24.0, 0.0, 0.0),
        DVec3::new(24.0, 12.0, 0.0),
        DVec3::new(12.0 / 3f64.sqrt() - 0.0, 12.0, 0.0) * DVec3::new(-1.0, 1.0, 1.0),
    );
    // Corner A is 120°, corner D 60°, B and C right angles; the parameter square starts at
    // each corner in turn, so the obtuse corner takes every place in the node matrix.
    let q = [a, b, c, d];
    for turn in 0..4 {
        let [p0, p1, p2, p3] = [0, 1, 2, 3].map(|k| q[(k + turn) % 4]);
        let mesh = mesh_of(
            |u, v| {
                p0 * (1.0 - u) * (1.0 - v) + p1 * u * (1.0 - v) + p2 * u * v + p3 * (1.0 - u) * v
            },
            48,
            24,
        );
        for pattern in [Pattern::M3, Pattern::M4] {
            let g = run(&mesh, pattern, 2.0);
            let corner = g
                .grid
                .nodes
                .iter()
                .position(|p| p.distance(a) < 1e-9)
                .expect("the obtuse corner carries a node") as u32;
            let fan = g
                .grid
                .cells
                .iter()
                .filter(|cell| cell.nodes().contains(&corner))
                .count();
            assert_eq!(
                fan, 2,
                "{pattern}, turn {turn}: the 120° corner is not split"
            );
            assert!(
                g.quality.q_min.unwrap() >= 0.5,
                "{pattern}, turn {turn}: min q {:?}",
                g.quality.q_min
            );
        }
    }
}

/// A hyperbolic strip 36 m long narrowing 1:r, its ends skewed so its corners are about 65°
/// and 115° (the diagrid's corner rule meets acute and obtuse corners at once). Held out
/// like the surfaces above: no figure was tuned on it.
fn skewed(r: f64) -> SurfaceMesh {
    mesh_of(
        |u, v| {
            let (s, t) = (2.0 * u - 1.0, 2.0 * v - 1.0);
            let half = 10.0 * (1.0 - (1.0 - 1.0 / r) * (1.0 - s * s));
            DVec3::new(18.0 * s + 5.0 * t, t * half, 3.0 * s * t)
        },
        80,
        40,
    )
}

/// Issue 10's target for every pattern on every built-in example, on the one row it missed:
/// the diagrid (M2) on the saddle narrowing 1:3, default settings. Its four corners are
/// acute (51°), so the counts and the phase leave each one whole in a quarter diamond
/// rather than split into two 26° triangles.
#[test]
fn the_diagrid_reaches_the_target_on_the_saddle() {
    let ex = Example::Saddle;
    let mesh = ex.default_mesh();
    let options = ex.grid_options().with_pattern(Pattern::M2);
    let g = generate(&mesh, &options, &mut |_, _, _| true).unwrap();
    invariants::check(&mesh, &g);
    let q = &g.quality;
    assert!(g.resolved.size_control, "grading was not switched on");
    assert_eq!(q.folded_quads, 0);
    assert!(q.q_mean.unwrap() >= 0.97, "mean q {:?}", q.q_mean);
    assert!(q.q_min.unwrap() >= 0.5, "min q {:?}", q.q_min);
    let r = &g.resolved;
    assert_eq!(
        Pattern::diagrid_split_corners(r.phase, r.n, r.m),
        [false; 4],
        "{r:?}"
    );
    let l = ex.default_edge_length();
    let mean = q.edge_length_mean.unwrap();
    assert!((mean - l).abs() <= 0.05 * l, "mean edge {mean}");
}

/// The diagrid on the held-out narrowing, tapering and skewed surfaces at 1:2, 1:3 and 1:4:
/// graded, no fold, no cell below q 0.5.
#[test]
fn the_diagrid_grades_without_folds_or_slivers() {
    for r in [2.0, 3.0, 4.0] {
        for (name, mesh) in [
            ("narrowing", narrowing(r)),
            ("tapering", tapering(r)),
            ("skewed", skewed(r)),
        ] {
            let g = run(&mesh, Pattern::M2, 2.0);
            let what = format!("{name} 1:{r} M2");
            invariants::check(&mesh, &g);
            assert_graded_without_folds_or_slivers(&g, &what);
        }
    }
}
