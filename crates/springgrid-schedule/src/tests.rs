//! The schedule on hand-made grids, against hand arithmetic, and its invariants on random ones.

use proptest::prelude::*;
use springgrid_geometry::{Cell, DVec3, Grid, NodeMatrix};

use crate::{LengthGroups, ScheduleOptions, schedule};

/// A `rows x cols` node lattice of `dx x dy` rectangles in the xy plane.
fn lattice(rows: usize, cols: usize, dx: f64, dy: f64) -> Grid {
    let positions = (0..rows * cols)
        .map(|i| DVec3::new((i % cols) as f64 * dx, (i / cols) as f64 * dy, 0.0))
        .collect();
    NodeMatrix {
        rows,
        cols,
        periodic: false,
        positions,
    }
    .quad_grid()
}

#[test]
fn unit_square_grid() {
    // 3 x 3 nodes, four unit squares: 12 members of length 1; the centre has valence 4, the
    // edge midpoints 3, the corners 2; every angle 90°; every cell planar with area 1.
    let grid = lattice(3, 3, 1.0, 1.0);
    let s = schedule(&grid, &ScheduleOptions::DEFAULT).unwrap();
    assert_eq!(s.members.len(), 12);
    assert!(s.member_length.iter().all(|&l| l == 1.0));
    assert_eq!(s.length.cv, Some(0.0));
    assert_eq!(s.length_histogram.counts[0], 12);
    assert_eq!(
        s.length_groups
            .iter()
            .map(|g| g.count())
            .collect::<Vec<_>>(),
        vec![1, 1]
    );
    assert_eq!(s.node_valence, vec![2, 3, 2, 3, 4, 3, 2, 3, 2]);
    assert_eq!(s.valence_counts, vec![0, 0, 4, 4, 1]);
    assert!(s.node_min_angle.iter().all(|&a| a == Some(90.0)));
    // 4 cells x 4 corners, all in the bin [90°, 95°).
    assert_eq!(s.angle.count, 16);
    assert_eq!(s.angle_histogram.counts[18], 16);
    assert_eq!(s.cell_area, vec![1.0; 4]);
    assert_eq!(s.planarity.max, Some(0.0));
}

#[test]
fn rectangles_of_two_lengths() {
    // 2 x 3 nodes of 1.0 x 1.003 rectangles: 4 members of 1.0 along x, 3 of 1.003 along y.
    // Distinct at 1 mm: 2; at 5 mm: 1. Mean (4 + 3.009) / 7; the diagonal angle is 90°.
    let grid = lattice(2, 3, 1.0, 1.003);
    let s = schedule(&grid, &ScheduleOptions::DEFAULT).unwrap();
    assert_eq!(s.length.count, 7);
    assert!((s.length.mean.unwrap() - 7.009 / 7.0).abs() < 1e-15);
    assert_eq!(s.length_groups[0].count(), 2);
    assert_eq!(s.length_groups[0].groups[0].members, 4);
    assert_eq!(s.length_groups[1].count(), 1);
    // Members sorted (a, b): (0,1) x, (0,3) y, (1,2) x, (1,4) y, (2,5) y, (3,4) x, (4,5) x.
    assert_eq!(s.length_groups[0].member_group, vec![0, 1, 0, 1, 1, 0, 0]);
    assert_eq!(s.length_histogram.counts.first(), Some(&4));
    assert_eq!(s.length_histogram.counts.last(), Some(&3));
    assert!((s.total_area - 2.006).abs() < 1e-14);
}

#[test]
fn regular_triangle_with_its_centre() {
    // An equilateral triangle of side 1 split at its centroid into three triangles: the
    // sides have length 1, the spokes 1/sqrt(3); the centre has valence 3 and three 120°
    // angles, the corners valence 3 and two 30° angles each.
    let h = 3f64.sqrt() / 2.0;
    let grid = Grid {
        nodes: vec![
            DVec3::ZERO,
            DVec3::X,
            DVec3::new(0.5, h, 0.0),
            DVec3::new(0.5, h / 3.0, 0.0),
        ],
        cells: vec![
            Cell::Tri([0, 1, 3]),
            Cell::Tri([1, 2, 3]),
            Cell::Tri([2, 0, 3]),
        ],
    };
    let s = schedule(&grid, &ScheduleOptions::DEFAULT).unwrap();
    assert_eq!(s.members.len(), 6);
    let spoke = 1.0 / 3f64.sqrt();
    for (&(a, b), &l) in s.members.iter().zip(&s.member_length) {
        let want = if b == 3 { spoke } else { 1.0 };
        assert!((l - want).abs() < 1e-15, "member {a}-{b}: {l}");
    }
    assert_eq!(s.node_valence, vec![3, 3, 3, 3]);
    for v in 0..3 {
        assert!((s.node_min_angle[v].unwrap() - 30.0).abs() < 1e-12);
    }
    assert!((s.node_min_angle[3].unwrap() - 120.0).abs() < 1e-12);
    assert_eq!(s.angle.count, 9);
    assert!((s.angle.mean.unwrap() - 60.0).abs() < 1e-12);
    assert!((s.total_area - h / 2.0).abs() < 1e-15);
    for a in &s.cell_area {
        assert!((a - h / 6.0).abs() < 1e-15);
    }
    assert_eq!(s.planarity.count, 0);
    assert!(s.cell_planarity.iter().all(Option::is_none));
}

#[test]
fn skew_quad() {
    // The unit square with C lifted by h = 1: diagonals AC = (1, 1, 1), BD = (-1, 1, 0), their
    // common normal (-1, -1, 2), distance |AB . n| / |n| = 1 / sqrt(6); mean diagonal
    // (sqrt(3) + sqrt(2)) / 2. Area |AC x BD| / 2 = sqrt(6) / 2. Angles: at A between
    // AB = (1,0,0) and AD = (0,1,0) 90°; at B between BC = (0,1,1) and BA = (-1,0,0) 90°;
    // at C between CD = (-1,0,-1) and CB = (0,-1,-1): cos = 1/2, 60°; at D 90°.
    let grid = Grid {
        nodes: vec![DVec3::ZERO, DVec3::X, DVec3::new(1.0, 1.0, 1.0), DVec3::Y],
        cells: vec![Cell::Quad([0, 1, 2, 3])],
    };
    let s = schedule(&grid, &ScheduleOptions::DEFAULT).unwrap();
    let want = (1.0 / 6f64.sqrt()) / ((3f64.sqrt() + 2f64.sqrt()) / 2.0);
    assert!((s.cell_planarity[0].unwrap() - want).abs() < 1e-15);
    assert!((s.cell_area[0] - 6f64.sqrt() / 2.0).abs() < 1e-15);
    let mins: Vec<f64> = s.node_min_angle.iter().map(|a| a.unwrap()).collect();
    for (got, want) in mins.iter().zip([90.0, 90.0, 60.0, 90.0]) {
        assert!((got - want).abs() < 1e-12, "{mins:?}");
    }
    // Members 0-1, 0-3 of length 1 and 1-2, 2-3 of length sqrt(2).
    assert_eq!(s.length_groups[1].count(), 2);
    assert!((s.length.max.unwrap() - 2f64.sqrt()).abs() < 1e-15);
}

#[test]
fn an_empty_grid_has_an_empty_schedule() {
    let s = schedule(&Grid::default(), &ScheduleOptions::DEFAULT).unwrap();
    assert_eq!(s.length.count, 0);
    assert_eq!(s.length.mean, None);
    assert_eq!(s.length_histogram.total(), 0);
    assert_eq!(s.valence_counts, vec![0]);
    assert_eq!(s.length_groups[0].count(), 0);
}

#[test]
fn bad_input_is_refused() {
    let mut grid = lattice(2, 2, 1.0, 1.0);
    let bad = ScheduleOptions::DEFAULT.with_tolerances(vec![0.001, -1.0]);
    assert!(schedule(&grid, &bad).is_err());
    assert!(schedule(&grid, &ScheduleOptions::DEFAULT.with_length_bins(0)).is_err());
    assert!(schedule(&grid, &ScheduleOptions::DEFAULT.with_angle_bins(0)).is_err());
    grid.cells.push(Cell::Tri([0, 1, 7]));
    let e = schedule(&grid, &ScheduleOptions::DEFAULT).unwrap_err();
    assert!(e.to_string().contains("node 7"), "{e}");
    grid.cells.pop();
    grid.nodes[2].z = f64::NAN;
    assert!(schedule(&grid, &ScheduleOptions::DEFAULT).is_err());
}

/// Found by the C ABI storm (tests/c/storm.py): `SIZE_MAX` bins asked for an allocation of
/// that many counts and aborted.
#[test]
fn storm_find_huge_bin_count() {
    let grid = lattice(2, 2, 1.0, 1.0);
    let huge = ScheduleOptions::DEFAULT.with_length_bins(usize::MAX);
    let e = schedule(&grid, &huge).unwrap_err();
    assert!(e.to_string().contains("give 1 to 100000"), "{e}");
    let most = ScheduleOptions::DEFAULT.with_angle_bins(ScheduleOptions::MAX_BINS);
    assert_eq!(
        schedule(&grid, &most).unwrap().angle_histogram.counts.len(),
        100_000
    );
}

/// A jittered lattice of quads and triangles.
fn random_grid() -> impl Strategy<Value = Grid> {
    (
        2usize..6,
        2usize..6,
        any::<u64>(),
        0.0f64..0.4,
        any::<bool>(),
    )
        .prop_map(|(rows, cols, seed, jitter, triangles)| {
            let mut state = seed | 1;
            let mut next = move || {
                // xorshift64
                state ^= state << 13;
                state ^= state >> 7;
                state ^= state << 17;
                (state >> 11) as f64 / (1u64 << 53) as f64 - 0.5
            };
            let mut grid = lattice(rows, cols, 1.0, 1.0);
            for p in &mut grid.nodes {
                *p += DVec3::new(next(), next(), next()) * jitter;
            }
            if triangles {
                grid.cells = grid
                    .cells
                    .iter()
                    .flat_map(|c| match *c {
                        Cell::Quad([a, b, c, d]) => {
                            vec![Cell::Tri([a, b, c]), Cell::Tri([a, c, d])]
                        }
                        tri => vec![tri],
                    })
                    .collect();
            }
            grid
        })
}

proptest! {
    #[test]
    fn invariants(grid in random_grid(), bins in 1usize..40) {
        let options = ScheduleOptions::DEFAULT.with_length_bins(bins);
        let s = schedule(&grid, &options).unwrap();
        let edges = grid.edges();
        prop_assert_eq!(s.length_histogram.total(), edges.len());
        prop_assert_eq!(s.length_histogram.counts.len(), bins);
        prop_assert_eq!(s.angle_histogram.total(), s.angle.count);
        // Every member has two ends.
        prop_assert_eq!(s.node_valence.iter().map(|&k| k as usize).sum::<usize>(), 2 * edges.len());
        prop_assert_eq!(s.valence_counts.iter().sum::<usize>(), grid.nodes.len());
        let (lo, hi) = (s.length.min.unwrap(), s.length.max.unwrap());
        prop_assert!(lo <= s.length.mean.unwrap() && s.length.mean.unwrap() <= hi);
        for g in &s.length_groups {
            prop_assert_eq!(g.groups.iter().map(|g| g.members).sum::<usize>(), edges.len());
            prop_assert!(g.groups.iter().all(|x| x.max - x.min <= g.tolerance));
            for (m, &k) in g.member_group.iter().enumerate() {
                let group = g.groups[k as usize];
                prop_assert!(group.min <= s.member_length[m] && s.member_length[m] <= group.max);
            }
        }
        // On a flat-ish lattice the corner angles at a node sum to at most 360° + slack; each
        // is in [0°, 180°].
        prop_assert!(s.angle.min.unwrap() >= 0.0 && s.angle.max.unwrap() <= 180.0);
        prop_assert!((s.total_area - s.cell_area.iter().sum::<f64>()).abs() < 1e-12);
        prop_assert!(s.planarity.count == 0 || s.planarity.min.unwrap() >= 0.0);
    }

    #[test]
    fn distinct_count_falls_as_tolerance_grows(
        lengths in proptest::collection::vec(0.5f64..1.5, 0..60),
        t1 in 0.0f64..0.2,
        t2 in 0.0f64..0.2,
    ) {
        let (small, large) = (t1.min(t2), t1.max(t2));
        let a = LengthGroups::new(&lengths, small).count();
        let b = LengthGroups::new(&lengths, large).count();
        prop_assert!(b <= a, "{a} groups at {small}, {b} at {large}");
        let spread = lengths.iter().copied().fold(f64::NEG_INFINITY, f64::max)
            - lengths.iter().copied().fold(f64::INFINITY, f64::min);
        if !lengths.is_empty() {
            prop_assert_eq!(LengthGroups::new(&lengths, spread).count(), 1);
        }
    }
}
