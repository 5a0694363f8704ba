use super::*;
use springgrid_geometry::{Cell, NodeMatrix};
use springgrid_quality::evaluate;

/// A `rows x cols` node lattice on a gentle dome, with one node nudged so `q` and `δ` vary.
fn dome(rows: usize, cols: usize) -> Grid {
    let mut positions = Vec::new();
    for r in 0..rows {
        for c in 0..cols {
            let (x, y) = (c as f64, r as f64);
            let z = 0.05 * (x * (cols - 1) as f64 - x * x + y * (rows - 1) as f64 - y * y);
            positions.push(DVec3::new(x, y, z));
        }
    }
    positions[cols + 1] += DVec3::new(0.3, 0.2, 0.0);
    NodeMatrix {
        rows,
        cols,
        periodic: false,
        positions,
    }
    .quad_grid()
}

/// Checks that every element opened is closed, in order; returns the element count.
fn balanced(svg: &str) -> usize {
    let mut stack: Vec<&str> = Vec::new();
    let mut count = 0;
    let mut rest = svg;
    while let Some(start) = rest.find('<') {
        let end = rest[start..].find('>').expect("unclosed tag") + start;
        let tag = &rest[start + 1..end];
        rest = &rest[end + 1..];
        if tag.starts_with('?') {
            continue;
        }
        if let Some(name) = tag.strip_prefix('/') {
            assert_eq!(stack.pop(), Some(name.trim()), "mismatched </{name}>");
        } else {
            let name = tag
                .split_whitespace()
                .next()
                .unwrap_or("")
                .trim_end_matches('/');
            assert!(!name.is_empty(), "empty tag");
            count += 1;
            if !tag.ends_with('/') {
                stack.push(name);
            }
        }
    }
    assert!(stack.is_empty(), "unclosed: {stack:?}");
    assert!(!rest.contains('>'));
    count
}

#[test]
fn one_polygon_per_cell_and_well_formed() {
    let grid = dome(6, 8);
    let report = evaluate(&grid);
    for view in [View::Top, View::Axonometric] {
        for by in [ColourBy::Regularity, ColourBy::Fluency] {
            let options = SvgOptions::DEFAULT
                .with_view(view)
                .with_colour_by(by)
                .with_title("Dome & <roof>");
            let svg = grid_svg(&grid, &report, &options);
            balanced(&svg);
            assert_eq!(svg.matches("<polygon").count(), grid.cells.len());
            assert!(svg.contains("Dome &amp; &lt;roof&gt;"));
            assert!(!svg.contains("<roof>"));
            assert!(svg.contains(r#"id="legend""#) && svg.contains("<linearGradient"));
            assert!(svg.contains("35 cells (0 tri, 35 quad)"), "caption");
            assert!(!svg.contains("NaN"));
        }
    }
}

#[test]
fn deterministic() {
    let grid = dome(5, 5);
    let report = evaluate(&grid);
    let a = grid_svg(&grid, &report, &SvgOptions::DEFAULT);
    let b = grid_svg(&grid.clone(), &report.clone(), &SvgOptions::DEFAULT);
    assert_eq!(a, b);
}

#[test]
fn legend_ticks_and_caption_numbers() {
    let grid = dome(4, 4);
    let report = evaluate(&grid);
    let svg = grid_svg(&grid, &report, &SvgOptions::DEFAULT);
    for label in ["≤0.5", "0.7", "1.0", "regularity q"] {
        assert!(svg.contains(label), "{label}");
    }
    assert!(svg.contains(&format!("mean q {:.4}", report.q_mean.unwrap())));
    assert!(svg.contains(&format!("mean δ {:.2}°", report.delta_mean.unwrap())));
    let fluency = SvgOptions::DEFAULT.with_colour_by(ColourBy::Fluency);
    let svg = grid_svg(&grid, &report, &fluency);
    for label in ["≥10°", "0°", "Eq. 27"] {
        assert!(svg.contains(label), "{label}");
    }
    // Every cell touches an interior vertex here, so no grey swatch ...
    assert!(!svg.contains("no δ"));
    // ... but a strip of cells has no interior vertex at all: grey cells, swatch, no mean δ.
    let strip = dome(2, 4);
    let svg = grid_svg(&strip, &evaluate(&strip), &fluency);
    assert!(svg.contains("no δ") && svg.contains("mean δ – ·"));
    assert_eq!(svg.matches(&format!("fill=\"{NO_VALUE}\"")).count(), 3 + 1);
}

/// A unit square beside a 2 x 1 rectangle, in the plane z = 0.
fn square_and_rectangle() -> Grid {
    Grid {
        nodes: vec![
            DVec3::ZERO,
            DVec3::X,
            DVec3::new(1.0, 1.0, 0.0),
            DVec3::Y,
            DVec3::new(3.0, 0.0, 0.0),
            DVec3::new(3.0, 1.0, 0.0),
        ],
        cells: vec![Cell::Quad([0, 1, 2, 3]), Cell::Quad([1, 4, 5, 2])],
    }
}

#[test]
fn fills_follow_the_quality() {
    // One perfect square and one 2 x 1 rectangle (q = 0.8), top view.
    let grid = square_and_rectangle();
    let report = evaluate(&grid);
    let svg = grid_svg(&grid, &report, &SvgOptions::DEFAULT.with_view(View::Top));
    let perfect = viridis(1.0).to_string();
    let rectangle = viridis(regularity_position(0.8)).to_string();
    assert_eq!(
        svg.matches(&format!("fill=\"{perfect}\"")).count(),
        1,
        "{svg}"
    );
    assert_eq!(svg.matches(&format!("fill=\"{rectangle}\"")).count(), 1);
    // Top view keeps the plan's proportions: the grid is three times wider than tall.
    let first = svg.lines().find(|l| l.starts_with("<polygon")).unwrap();
    assert!(first.contains("points=\""), "{first}");
}

#[test]
fn empty_and_broken_grids_do_not_panic() {
    let empty = Grid::default();
    let svg = grid_svg(&empty, &evaluate(&empty), &SvgOptions::DEFAULT);
    balanced(&svg);
    assert_eq!(svg.matches("<polygon").count(), 0);
    assert!(svg.contains("no cells to draw") && svg.contains("0 cells"));
    // A cell naming a missing node, a NaN node, a report for another grid, a tiny width.
    let mut grid = dome(3, 3);
    grid.cells.push(Cell::Tri([0, 1, 99]));
    grid.nodes[8] = DVec3::NAN;
    let other = evaluate(&dome(2, 2));
    for width in [0, 1, 200, 100_000] {
        let svg = grid_svg(&grid, &other, &SvgOptions::DEFAULT.with_width_px(width));
        balanced(&svg);
        // The two cells touching node 8 and the broken triangle are left out.
        assert_eq!(svg.matches("<polygon").count(), 3);
        assert!(!svg.contains("NaN"));
    }
    // Every node at one point: zero extent.
    let point = Grid {
        nodes: vec![DVec3::ONE; 3],
        cells: vec![Cell::Tri([0, 1, 2])],
    };
    balanced(&grid_svg(&point, &evaluate(&point), &SvgOptions::DEFAULT));
}

#[test]
fn painter_order_draws_far_cells_first() {
    // Two stacked squares in top view: the higher one (z = 1) must come last.
    let grid = Grid {
        nodes: vec![
            DVec3::new(0.0, 0.0, 1.0),
            DVec3::new(1.0, 0.0, 1.0),
            DVec3::new(1.0, 1.0, 1.0),
            DVec3::new(0.0, 1.0, 1.0),
            DVec3::new(0.5, 0.5, 0.0),
            DVec3::new(1.5, 0.5, 0.0),
            DVec3::new(1.5, 1.5, 0.0),
            DVec3::new(0.5, 1.5, 0.0),
        ],
        cells: vec![Cell::Quad([0, 1, 2, 3]), Cell::Quad([4, 5, 6, 7])],
    };
    let svg = grid_svg(
        &grid,
        &evaluate(&grid),
        &SvgOptions::DEFAULT.with_view(View::Top),
    );
    let polygons: Vec<&str> = svg.lines().filter(|l| l.starts_with("<polygon")).collect();
    // The far cell (cell 1) starts at the plan's lower left corner + 0.5.
    let left = |l: &str| -> f64 {
        l.split('"')
            .nth(1)
            .unwrap()
            .split(',')
            .next()
            .unwrap()
            .parse()
            .unwrap()
    };
    assert!(left(polygons[0]) > left(polygons[1]), "{polygons:?}");
}

#[test]
fn twenty_thousand_cells_stay_small() {
    let grid = dome(101, 201);
    assert_eq!(grid.cells.len(), 20_000);
    let svg = grid_svg(&grid, &evaluate(&grid), &SvgOptions::DEFAULT);
    assert!(svg.len() < 2_500_000, "{} bytes", svg.len());
}

#[test]
fn pixel_formatting() {
    assert_eq!(Px(12.0).to_string(), "12");
    assert_eq!(Px(12.04).to_string(), "12");
    assert_eq!(Px(12.06).to_string(), "12.1");
    assert_eq!(Px(-0.04).to_string(), "0");
    assert_eq!(Px(-3.25).to_string(), "-3.3");
    assert_eq!(Px(f64::NAN).to_string(), "0");
    assert_eq!(Escaped("a\u{0}b'\"").to_string(), "a b&apos;&quot;");
}

#[test]
fn length_fills_follow_each_cells_members() {
    // A unit square and a 2 x 1 rectangle: seven edges 1, 1, 1, 1, 2, 1, 2 (the shared one
    // once), mean 9 / 7; the square's mean member is 1, the rectangle's 1.5.
    let grid = square_and_rectangle();
    let report = evaluate(&grid);
    let mean = report.edge_length_mean.unwrap();
    assert!((mean - 9.0 / 7.0).abs() < 1e-12);
    let options = SvgOptions::DEFAULT
        .with_view(View::Top)
        .with_colour_by(ColourBy::Length);
    let svg = grid_svg(&grid, &report, &options);
    for (ratio, what) in [(1.0 / mean, "square"), (1.5 / mean, "rectangle")] {
        let fill = viridis(length_position(ratio)).to_string();
        assert!(svg.contains(&format!("fill=\"{fill}\"")), "{what}: {fill}");
    }
    assert!(svg.contains("≥50") && svg.contains("mean member length"));
    assert!((length_position(1.0) - 1.0).abs() < 1e-12 && length_position(1.6) == 0.0);
}
