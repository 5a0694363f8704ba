//! The walk against the global search it replaced, on the built-in four-sided examples with
//! their LSCM parameterizations: the same node matrix to 1e-9 of the grid's extent, the
//! same samples, and a global search only where a walk meets the domain's boundary.

use springgrid::Example;
use springgrid_geometry::{CornerSpec, DVec3, PatchSides};
use springgrid_initial::internals::initial_grid_by_global_search;
use springgrid_initial::{InitialGridOptions, LinePair, LineShape, initial_grid};
use springgrid_lscm::{LscmOptions, lscm};

#[test]
fn the_walk_gives_the_global_search_grid_on_every_four_sided_example() {
    let four_sided = [Example::Patch, Example::Waist, Example::SevenSided];
    for example in four_sided {
        let mesh = example.default_mesh();
        let uv = lscm(&mesh, &LscmOptions::DEFAULT).unwrap().uv;
        let corners = example.default_corners().unwrap();
        let sides = PatchSides::new(&mesh, CornerSpec::Vertices(corners)).unwrap();
        for (n, m) in [(7, 5), (40, 27)] {
            for lines in [LineShape::Straight, LineShape::Blended] {
                for pair in [LinePair::First, LinePair::Second] {
                    let o = InitialGridOptions::DEFAULT
                        .with_counts(n, m)
                        .with_lines(lines)
                        .with_line_pair(pair);
                    let walked = initial_grid(&mesh, &uv, &sides, &o).unwrap();
                    let searched = initial_grid_by_global_search(&mesh, &uv, &sides, &o).unwrap();
                    let what = format!("{example:?} {n}x{m} {lines:?} {pair:?}");
                    let (lo, hi) = searched.nodes.positions.iter().fold(
                        (DVec3::splat(f64::INFINITY), DVec3::splat(f64::NEG_INFINITY)),
                        |(lo, hi), p| (lo.min(*p), hi.max(*p)),
                    );
                    let tol = 1e-9 * (hi - lo).length();
                    let worst = walked
                        .nodes
                        .positions
                        .iter()
                        .zip(&searched.nodes.positions)
                        .map(|(p, q)| p.distance(*q))
                        .fold(0.0, f64::max);
                    assert!(worst <= tol, "{what}: a node moved {worst}");
                    assert_eq!(walked.samples, searched.samples, "{what}");
                    assert_eq!(walked.clamped_samples, searched.clamped_samples, "{what}");
                    assert_eq!(searched.searched_samples, searched.samples, "{what}");
                    // A search for each clamped sample and at most one to re-enter per line.
                    assert!(
                        walked.searched_samples <= walked.clamped_samples + 2 * n,
                        "{what}: {} searches for {} clamped of {}",
                        walked.searched_samples,
                        walked.clamped_samples,
                        walked.samples
                    );
                }
            }
        }
    }
}
