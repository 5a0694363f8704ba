//! Whole-filter tests on named test grids: a 10 x 10 quad grid (`quads10`), the same split
//! into triangles (`tris10`), a 20 x 20 quad grid (`quads20`) and a periodic 16 x 6 strip
//! (`ring16`), with circular holes and outlines.

use std::collections::HashMap;

use springgrid_geometry::{Cell, DVec2, DVec3, Grid};

use crate::*;

/// `n x n` unit quads over `[0, n]²`; node `r * (n + 1) + c` at `(c, r)`.
fn quad_grid(n: usize) -> (Grid, Vec<DVec2>) {
    let m = n + 1;
    let nodes: Vec<DVec3> = (0..m * m)
        .map(|i| DVec3::new((i % m) as f64, (i / m) as f64, 0.0))
        .collect();
    let mut cells = Vec::new();
    for r in 0..n {
        for c in 0..n {
            let i = (r * m + c) as u32;
            let m = m as u32;
            cells.push(Cell::Quad([i, i + 1, i + 1 + m, i + m]));
        }
    }
    let uv = nodes.iter().map(|p| p.truncate()).collect();
    (Grid { nodes, cells }, uv)
}

/// [`quad_grid`] with each square split along its rising diagonal.
fn tri_grid(n: usize) -> (Grid, Vec<DVec2>) {
    let (mut g, uv) = quad_grid(n);
    g.cells = g
        .cells
        .iter()
        .flat_map(|c| {
            let [a, b, c, d] = match c {
                Cell::Quad(v) => *v,
                Cell::Tri(_) => unreachable!(),
            };
            [Cell::Tri([a, b, c]), Cell::Tri([a, c, d])]
        })
        .collect();
    (g, uv)
}

/// A ring strip: `cols` columns around (period `cols`), `rows` cell rows; node
/// `r * cols + c` at `u = c`, `v = r`, on a cylinder in 3D.
fn ring(cols: usize, rows: usize) -> (Grid, Vec<DVec2>) {
    let mut nodes = Vec::new();
    let mut uv = Vec::new();
    for r in 0..=rows {
        for c in 0..cols {
            let t = std::f64::consts::TAU * c as f64 / cols as f64;
            nodes.push(DVec3::new(t.cos(), t.sin(), r as f64));
            uv.push(DVec2::new(c as f64, r as f64));
        }
    }
    let idx = |r: usize, c: usize| (r * cols + c % cols) as u32;
    let mut cells = Vec::new();
    for r in 0..rows {
        for c in 0..cols {
            cells.push(Cell::Quad([
                idx(r, c),
                idx(r, c + 1),
                idx(r + 1, c + 1),
                idx(r + 1, c),
            ]));
        }
    }
    (Grid { nodes, cells }, uv)
}

fn circle(centre: DVec2, radius: f64, points: usize) -> Vec<DVec2> {
    (0..points)
        .map(|k| {
            let t = std::f64::consts::TAU * k as f64 / points as f64;
            centre + radius * DVec2::new(t.cos(), t.sin())
        })
        .collect()
}

fn area(p: &[DVec2]) -> f64 {
    let n = p.len();
    0.5 * (0..n).map(|k| p[k].perp_dot(p[(k + 1) % n])).sum::<f64>()
}

fn uv_of(cell: &[u32], uv: &[DVec2], period: Option<f64>) -> Vec<DVec2> {
    let first = uv[cell[0] as usize];
    cell.iter()
        .map(|&i| {
            let mut p = uv[i as usize];
            if let Some(per) = period {
                p.x = first.x + (p.x - first.x) - per * ((p.x - first.x) / per).round();
            }
            p
        })
        .collect()
}

/// The ratio of a (convex) polygon, computed with the public `inside_area` on the whole
/// polygon rather than the filter's triangle split.
fn ratio_of(p: &[DVec2], trims: &[TrimLoop], period: Option<f64>) -> f64 {
    let whole = area(p).abs();
    let inside = inside_area(p, trims, period);
    if whole - inside <= 1e-12 * whole {
        f64::INFINITY
    } else {
        inside / (whole - inside)
    }
}

fn key(a: u32, b: u32) -> (u32, u32) {
    (a.min(b), a.max(b))
}

fn edge_uses(cells: &[Cell]) -> HashMap<(u32, u32), u32> {
    let mut m = HashMap::new();
    for c in cells {
        let v = c.nodes();
        for k in 0..v.len() {
            *m.entry(key(v[k], v[(k + 1) % v.len()])).or_insert(0) += 1;
        }
    }
    m
}

/// Everything a filtered grid must satisfy; returns how many cells the cleanup (rather
/// than the rule) removed.
fn check(
    grid: &Grid,
    uv: &[DVec2],
    trims: &[TrimLoop],
    period: Option<f64>,
    o: &FilterOptions,
    f: &Filtered,
) -> usize {
    f.grid.check_invariants().unwrap();
    assert_eq!(f.cell_fate.len(), grid.cells.len());
    assert_eq!(f.ratios.len(), grid.cells.len());
    assert_eq!(f.node_origin.len(), f.grid.nodes.len());
    assert_eq!(f.trim_node.len(), f.grid.nodes.len());
    assert!(f.node_origin.windows(2).all(|w| w[0] < w[1]));
    for (i, &o) in f.node_origin.iter().enumerate() {
        assert_eq!(f.grid.nodes[i], grid.nodes[o as usize]);
    }
    // The output cells are the kept shapes, in input order, over renumbered nodes.
    let back: Vec<Cell> = f
        .grid
        .cells
        .iter()
        .map(|c| match c {
            Cell::Tri(v) => Cell::Tri(v.map(|i| f.node_origin[i as usize])),
            Cell::Quad(v) => Cell::Quad(v.map(|i| f.node_origin[i as usize])),
        })
        .collect();
    let want: Vec<Cell> = grid
        .cells
        .iter()
        .zip(&f.cell_fate)
        .filter_map(|(c, fate)| match fate {
            CellFate::Kept => Some(*c),
            CellFate::Removed => None,
            CellFate::Triangle(t) => Some(Cell::Tri(*t)),
        })
        .collect();
    assert_eq!(back, want);
    // Every node is used.
    let mut used = vec![false; f.grid.nodes.len()];
    for c in &f.grid.cells {
        for &v in c.nodes() {
            used[v as usize] = true;
        }
    }
    assert!(used.iter().all(|&u| u));

    // Each cell satisfies its rule; the ratio matches an independent computation.
    let mut cleaned = 0;
    for (c, cell) in grid.cells.iter().enumerate() {
        let r = f.ratios[c];
        let p = uv_of(cell.nodes(), uv, period);
        let want = ratio_of(&p, trims, period);
        // Compare the outside fractions 1 / (1 + ratio): the ratio itself is ill-conditioned
        // when S_out is small.
        assert!(
            (1.0 / (1.0 + r) - 1.0 / (1.0 + want)).abs() <= 1e-9,
            "cell {c}: {r} vs {want}"
        );
        let quad = matches!(cell, Cell::Quad(_));
        match f.cell_fate[c] {
            CellFate::Kept if quad => assert!(r > o.keep_above, "cell {c}: {r}"),
            CellFate::Kept => assert!(r > o.triangle_keep_above, "cell {c}: {r}"),
            CellFate::Triangle(t) => {
                assert!(
                    quad && r > o.remove_at_most && r <= o.keep_above,
                    "cell {c}"
                );
                assert!(t.iter().all(|v| cell.nodes().contains(v)));
            }
            CellFate::Removed => {
                let by_rule = if quad {
                    r <= o.remove_at_most
                } else {
                    r <= o.triangle_keep_above
                };
                if !by_rule {
                    cleaned += 1;
                }
            }
        }
    }

    // trim_node is set exactly on the nodes of created boundary edges.
    let input_uses = edge_uses(&grid.cells);
    let mut on_created = vec![false; f.grid.nodes.len()];
    for (&(a, b), &n) in &edge_uses(&f.grid.cells) {
        let (ia, ib) = (f.node_origin[a as usize], f.node_origin[b as usize]);
        if n == 1 && input_uses.get(&key(ia, ib)) != Some(&1) {
            on_created[a as usize] = true;
            on_created[b as usize] = true;
        }
    }
    for (i, t) in f.trim_node.iter().enumerate() {
        assert_eq!(t.is_some(), on_created[i], "node {i}");
        if let Some(l) = t {
            assert!((*l as usize) < trims.len());
        }
    }

    // No ear left, and no pinched node.
    if o.remove_ears {
        assert_eq!(ears_left(grid, uv, trims, period, o, f), 0);
    }
    let mut around: Vec<Vec<usize>> = vec![Vec::new(); f.grid.nodes.len()];
    for (c, cell) in f.grid.cells.iter().enumerate() {
        for &v in cell.nodes() {
            around[v as usize].push(c);
        }
    }
    for (v, cs) in around.iter().enumerate() {
        let v = v as u32;
        // One fan: walking edge-adjacency from the first cell reaches all.
        let mut reached = vec![cs.first().copied().unwrap_or(0)];
        let mut grew = true;
        while grew {
            grew = false;
            for &c in cs {
                if reached.contains(&c) {
                    continue;
                }
                let shares = reached.iter().any(|&d| {
                    let (a, b) = (f.grid.cells[c].nodes(), f.grid.cells[d].nodes());
                    a.iter().any(|&w| {
                        w != v
                            && b.contains(&w)
                            && {
                                let ka = a.iter().position(|&x| x == v).unwrap();
                                let la = a.len();
                                a[(ka + 1) % la] == w || a[(ka + la - 1) % la] == w
                            }
                            && {
                                let kb = b.iter().position(|&x| x == v).unwrap();
                                let lb = b.len();
                                b[(kb + 1) % lb] == w || b[(kb + lb - 1) % lb] == w
                            }
                    })
                });
                if shares {
                    reached.push(c);
                    grew = true;
                }
            }
        }
        assert_eq!(reached.len(), cs.len().max(1), "node {v} is pinched");
    }
    cleaned
}

/// Kept cells with a node no other cell uses, both edges there created by the filtering,
/// and a ratio (of the cell as kept) below `keep_above`.
fn ears_left(
    grid: &Grid,
    uv: &[DVec2],
    trims: &[TrimLoop],
    period: Option<f64>,
    o: &FilterOptions,
    f: &Filtered,
) -> usize {
    let input_uses = edge_uses(&grid.cells);
    let out_uses = edge_uses(&f.grid.cells);
    let created = |a: u32, b: u32| {
        out_uses[&key(a, b)] == 1
            && input_uses.get(&key(f.node_origin[a as usize], f.node_origin[b as usize]))
                != Some(&1)
    };
    let mut users = vec![0; f.grid.nodes.len()];
    for cell in &f.grid.cells {
        for &v in cell.nodes() {
            users[v as usize] += 1;
        }
    }
    let mut ears = 0;
    for cell in &f.grid.cells {
        let n = cell.nodes();
        for k in 0..n.len() {
            let (p, v, q) = (n[(k + n.len() - 1) % n.len()], n[k], n[(k + 1) % n.len()]);
            if users[v as usize] == 1 && created(p, v) && created(v, q) {
                let orig: Vec<u32> = n.iter().map(|&i| f.node_origin[i as usize]).collect();
                if ratio_of(&uv_of(&orig, uv, period), trims, period) < o.keep_above {
                    ears += 1;
                    break;
                }
            }
        }
    }
    ears
}

fn centroid(grid: &Grid, cell: &Cell) -> DVec2 {
    cell.nodes()
        .iter()
        .map(|&i| grid.nodes[i as usize].truncate())
        .sum::<DVec2>()
        / cell.len() as f64
}

#[test]
fn quads10_with_a_circular_hole() {
    let (g, uv) = quad_grid(10);
    let centre = DVec2::new(4.7, 5.2);
    let trims = [TrimLoop::hole(circle(centre, 2.6, 96))];
    // Corner cutting (tested below) changes fates after the rule; these check the rule.
    let o = FilterOptions::DEFAULT.with_cut_corners(false);
    let f = filter(&g, &uv, &trims, None, &o).unwrap();
    let cleaned = check(&g, &uv, &trims, None, &o, &f);
    assert!(cleaned <= 4, "{cleaned}");
    for cell in &f.grid.cells {
        let c = centroid(&f.grid, cell);
        assert!(c.distance(centre) > 2.6 - 0.75, "{cell:?} at {c}");
    }
    let fates = |want: fn(&CellFate) -> bool| f.cell_fate.iter().filter(|x| want(x)).count();
    assert!(fates(|x| matches!(x, CellFate::Triangle(_))) > 0);
    assert!(fates(|x| *x == CellFate::Removed) > 10);
    // Cells far from the hole are untouched.
    for (c, cell) in g.cells.iter().enumerate() {
        if centroid(&g, cell).distance(centre) > 2.6 + 0.75 {
            assert_eq!(f.cell_fate[c], CellFate::Kept);
            assert_eq!(f.ratios[c], f64::INFINITY);
        }
    }
    // The outer boundary of the grid is original: its nodes are not trim nodes.
    for (i, &o) in f.node_origin.iter().enumerate() {
        let p = g.nodes[o as usize];
        if p.x == 0.0 || p.y == 0.0 || p.x == 10.0 || p.y == 10.0 {
            assert_eq!(f.trim_node[i], None);
        }
    }
    assert!(f.trim_node.iter().filter(|t| t.is_some()).count() >= 12);
}

#[test]
fn tris10_with_a_circular_hole() {
    let (g, uv) = tri_grid(10);
    let centre = DVec2::new(5.3, 4.9);
    let trims = [TrimLoop::hole(circle(centre, 2.9, 80))];
    // Corner cutting (tested below) changes fates after the rule; these check the rule.
    let o = FilterOptions::DEFAULT.with_cut_corners(false);
    let f = filter(&g, &uv, &trims, None, &o).unwrap();
    check(&g, &uv, &trims, None, &o, &f);
    assert!(
        !f.cell_fate
            .iter()
            .any(|x| matches!(x, CellFate::Triangle(_)))
    );
    for cell in &f.grid.cells {
        assert!(centroid(&f.grid, cell).distance(centre) > 2.9 - 0.75);
    }
    let removed = f
        .cell_fate
        .iter()
        .filter(|x| **x == CellFate::Removed)
        .count();
    // About the hole's area, pi 2.9² ≈ 26.4, in half-unit triangles.
    assert!((40..=66).contains(&removed), "{removed}");
}

#[test]
fn corner_cutting_leaves_no_two_triangle_corner_on_the_trim() {
    let (g, uv) = tri_grid(10);
    let centre = DVec2::new(5.3, 4.9);
    let trims = [TrimLoop::hole(circle(centre, 2.9, 80))];
    let plain = filter(
        &g,
        &uv,
        &trims,
        None,
        &FilterOptions::DEFAULT.with_cut_corners(false),
    )
    .unwrap();
    let cut = filter(&g, &uv, &trims, None, &FilterOptions::DEFAULT).unwrap();
    cut.grid.check_invariants().unwrap();
    let corners = |f: &Filtered| {
        let mut count = vec![0; f.grid.nodes.len()];
        for c in &f.grid.cells {
            for &v in c.nodes() {
                count[v as usize] += 1;
            }
        }
        (0..count.len())
            .filter(|&v| count[v] == 2 && f.trim_node[v].is_some())
            .count()
    };
    assert!(corners(&plain) > 0, "the hole leaves convex corners to cut");
    assert_eq!(corners(&cut), 0);
    // Each cut drops one node and one cell, and the fates say so.
    let cuts = cut
        .cell_fate
        .iter()
        .zip(&plain.cell_fate)
        .filter(|(a, b)| matches!(a, CellFate::Triangle(_)) && **b == CellFate::Kept)
        .count();
    assert!(cuts > 0);
    assert_eq!(plain.grid.cells.len() - cut.grid.cells.len(), cuts);
    assert_eq!(plain.grid.nodes.len() - cut.grid.nodes.len(), cuts);
    // Every boundary node around the hole still names its loop.
    let boundary = cut.grid.boundary_nodes();
    for (v, b) in boundary.iter().enumerate() {
        if *b && uv[cut.node_origin[v] as usize].distance(centre) < 4.0 {
            assert_eq!(cut.trim_node[v], Some(0), "node {v}");
        }
    }
}

#[test]
fn ears_are_removed_only_when_asked() {
    // On the triangle grid this hole leaves ears, which the cleanup removes.
    let (g, uv) = tri_grid(10);
    let trims = [TrimLoop::hole(circle(DVec2::new(5.3, 4.9), 2.9, 80))];
    let on_o = FilterOptions::DEFAULT.with_cut_corners(false);
    let on = filter(&g, &uv, &trims, None, &on_o).unwrap();
    let off_o = FilterOptions::DEFAULT
        .with_remove_ears(false)
        .with_cut_corners(false);
    let off = filter(&g, &uv, &trims, None, &off_o).unwrap();
    check(&g, &uv, &trims, None, &off_o, &off);
    assert!(ears_left(&g, &uv, &trims, None, &on_o, &off) > 0);
    assert_eq!(ears_left(&g, &uv, &trims, None, &on_o, &on), 0);
    let cleaned = check(&g, &uv, &trims, None, &on_o, &on);
    assert_eq!(on.grid.cells.len() + cleaned, off.grid.cells.len());
}

#[test]
fn quads4_created_bow_tie_keeps_the_heavier_fan() {
    // Holes over cells (1, 1) and (2, 2) of a 4 x 4 grid leave cells (1, 2) and (2, 1)
    // touching only at node (2, 2). The first hole also bites 0.09 off cell (1, 2), so
    // that fan is the lighter and goes.
    let (g, uv) = quad_grid(4);
    let rect = |x0: f64, y0: f64, x1: f64, y1: f64| {
        TrimLoop::hole(vec![
            DVec2::new(x0, y0),
            DVec2::new(x1, y0),
            DVec2::new(x1, y1),
            DVec2::new(x0, y1),
        ])
    };
    let trims = [rect(1.05, 1.05, 2.1, 1.95), rect(2.05, 2.05, 2.95, 2.95)];
    // Corner cutting (tested below) changes fates after the rule; these check the rule.
    let o = FilterOptions::DEFAULT.with_cut_corners(false);
    let f = filter(&g, &uv, &trims, None, &o).unwrap();
    let cleaned = check(&g, &uv, &trims, None, &o, &f);
    let cell = |r: usize, c: usize| r * 4 + c;
    assert_eq!(f.cell_fate[cell(1, 1)], CellFate::Removed);
    assert_eq!(f.cell_fate[cell(2, 2)], CellFate::Removed);
    assert!(f.ratios[cell(1, 2)] > 3.0);
    assert_eq!(f.cell_fate[cell(1, 2)], CellFate::Removed);
    assert_eq!(f.cell_fate[cell(2, 1)], CellFate::Kept);
    assert_eq!(cleaned, 1);
}

/// Regression: the corner a kept triangle drops was counted as a fan of its own at that
/// node, so the triangle looked like a bow-tie and was removed.
#[test]
fn quads3_triangle_dropping_a_shared_corner_stays() {
    let (g, uv) = quad_grid(3);
    // A hole inside the middle cell [1, 2]² near its corner C = (2, 2): ratio 2.3, and ABD
    // is wholly inside the kept region.
    let trims = [TrimLoop::hole(vec![
        DVec2::new(1.2, 1.98),
        DVec2::new(1.98, 1.2),
        DVec2::new(1.98, 1.98),
    ])];
    // Corner cutting (tested below) changes fates after the rule; these check the rule.
    let o = FilterOptions::DEFAULT.with_cut_corners(false);
    let f = filter(&g, &uv, &trims, None, &o).unwrap();
    assert_eq!(check(&g, &uv, &trims, None, &o, &f), 0);
    // Middle cell nodes: A = 5, B = 6, C = 10, D = 9.
    assert_eq!(f.cell_fate[4], CellFate::Triangle([5, 6, 9]));
    assert_eq!(f.grid.cells.len(), 9);
    assert_eq!(f.grid.nodes.len(), 16);
}

#[test]
fn quads20_inside_a_circular_outline() {
    let (g, uv) = quad_grid(20);
    let centre = DVec2::new(10.2, 9.6);
    let r = 6.3;
    let trims = [TrimLoop::outline(circle(centre, r, 200))];
    // Corner cutting (tested below) changes fates after the rule; these check the rule.
    let o = FilterOptions::DEFAULT.with_cut_corners(false);
    let f = filter(&g, &uv, &trims, None, &o).unwrap();
    check(&g, &uv, &trims, None, &o, &f);
    for cell in &f.grid.cells {
        assert!(centroid(&f.grid, cell).distance(centre) < r + 0.75);
    }
    for (c, cell) in g.cells.iter().enumerate() {
        let d = centroid(&g, cell).distance(centre);
        if d < r - 0.75 {
            assert_eq!(f.cell_fate[c], CellFate::Kept);
        }
        if d > r + 0.75 {
            assert_eq!(f.cell_fate[c], CellFate::Removed);
        }
    }
    // The whole boundary is created, so every boundary node is a trim node.
    let boundary = f.grid.boundary_nodes();
    for i in 0..f.grid.nodes.len() {
        assert_eq!(boundary[i], f.trim_node[i] == Some(0), "node {i}");
    }
}

#[test]
fn quads20_annulus_names_the_nearest_loop() {
    let (g, uv) = quad_grid(20);
    let centre = DVec2::new(10.1, 9.8);
    let trims = [
        TrimLoop::outline(circle(centre, 8.2, 160)),
        TrimLoop::hole(circle(centre, 3.1, 60)),
    ];
    // Corner cutting (tested below) changes fates after the rule; these check the rule.
    let o = FilterOptions::DEFAULT.with_cut_corners(false);
    let f = filter(&g, &uv, &trims, None, &o).unwrap();
    check(&g, &uv, &trims, None, &o, &f);
    for (i, t) in f.trim_node.iter().enumerate() {
        if let Some(l) = t {
            let d = uv[f.node_origin[i] as usize].distance(centre);
            assert_eq!(*l, if d < 5.6 { 1 } else { 0 }, "node {i} at {d}");
        }
    }
    assert!(f.trim_node.contains(&Some(0)) && f.trim_node.contains(&Some(1)));
}

/// Removed/kept/triangle pattern of a ring filter, with cell `(r, c)` shifted by `shift`
/// columns.
fn ring_pattern(f: &Filtered, cols: usize, shift: usize) -> Vec<CellFate> {
    let rows = f.cell_fate.len() / cols;
    let move_node = |v: u32| {
        let (r, c) = (v as usize / cols, v as usize % cols);
        (r * cols + (c + shift) % cols) as u32
    };
    let mut out = vec![CellFate::Removed; f.cell_fate.len()];
    for r in 0..rows {
        for c in 0..cols {
            let fate = match f.cell_fate[r * cols + c] {
                CellFate::Triangle(t) => CellFate::Triangle(t.map(move_node)),
                other => other,
            };
            out[r * cols + (c + shift) % cols] = fate;
        }
    }
    out
}

#[test]
fn ring16_hole_across_the_cut_matches_the_same_hole_in_the_middle() {
    let (cols, rows) = (16, 6);
    let (g, uv) = ring(cols, rows);
    let period = Some(cols as f64);
    // Corner cutting (tested below) changes fates after the rule; these check the rule.
    let o = FilterOptions::DEFAULT.with_cut_corners(false);
    let run = |cu: f64| {
        let trims = [TrimLoop::hole(circle(DVec2::new(cu, 3.1), 2.35, 72))];
        let f = filter(&g, &uv, &trims, period, &o).unwrap();
        check(&g, &uv, &trims, period, &o, &f);
        f
    };
    let across = run(0.2);
    let middle = run(8.2);
    let above = run(16.2);
    assert!(across.cell_fate.contains(&CellFate::Removed));
    assert!(
        across
            .cell_fate
            .iter()
            .any(|x| matches!(x, CellFate::Triangle(_)))
    );
    // Shifting the "across" result by half the ring gives the "middle" one.
    assert_eq!(ring_pattern(&across, cols, 8), middle.cell_fate);
    for (c, r) in across.ratios.iter().enumerate() {
        let (row, col) = (c / cols, c % cols);
        let m = middle.ratios[row * cols + (col + 8) % cols];
        assert!(*r == m || (r - m).abs() < 1e-9 * (1.0 + m), "{r} vs {m}");
    }
    // A hole given one period up is the same hole.
    assert_eq!(above.cell_fate, across.cell_fate);
    // Without the period the hole across the cut only removes cells on one side.
    let trims = [TrimLoop::hole(circle(DVec2::new(0.2, 3.1), 2.35, 72))];
    let flat = filter(&g, &uv, &trims, None, &o);
    assert!(flat.is_err() || flat.unwrap().cell_fate != across.cell_fate);
}

#[test]
fn input_problems_are_reported() {
    let (g, uv) = quad_grid(4);
    // Corner cutting (tested below) changes fates after the rule; these check the rule.
    let o = FilterOptions::DEFAULT.with_cut_corners(false);
    let e = filter(&g, &uv[1..], &[], None, &o).unwrap_err();
    assert_eq!(e, FilterError::UvCountMismatch { nodes: 25, uvs: 24 });
    assert!(
        e.to_string()
            .contains("25 nodes but node_uv has 24 entries")
    );
    let mut bad = uv.clone();
    bad[7].x = f64::INFINITY;
    let e = filter(&g, &bad, &[], None, &o).unwrap_err();
    assert_eq!(e, FilterError::NonFiniteUv { node: 7 });
    assert!(e.to_string().contains("(u, v) of node 7 is not finite"));
    let far = [TrimLoop::outline(circle(DVec2::new(50.0, 50.0), 1.0, 8))];
    let e = filter(&g, &uv, &far, None, &o).unwrap_err();
    assert_eq!(e, FilterError::NothingLeft { cells: 16 });
    assert!(e.to_string().contains("all 16 cells were removed"));
    let e = filter(&g, &uv, &[], None, &o.with_keep_above(f64::NAN)).unwrap_err();
    assert!(matches!(
        e,
        FilterError::InvalidOption {
            field: "keep_above",
            ..
        }
    ));
    let mut broken = g.clone();
    broken.cells.push(Cell::Tri([0, 1, 99]));
    let e = filter(&broken, &uv, &[], None, &o).unwrap_err();
    assert!(matches!(e, FilterError::InvalidGrid { .. }), "{e:?}");
    assert!(e.to_string().contains("the input grid is invalid"));
    let eight = TrimLoop::hole(vec![
        DVec2::new(0.0, 0.0),
        DVec2::new(2.0, 2.0),
        DVec2::new(2.0, 0.0),
        DVec2::new(0.0, 2.0),
    ]);
    assert!(matches!(
        filter(&g, &uv, &[eight], None, &o),
        Err(FilterError::SelfCrossing { loop_index: 0, .. })
    ));
    // No loops: everything kept, nothing on a trim.
    let f = filter(&g, &uv, &[], None, &o).unwrap();
    assert_eq!(f.grid, g);
    assert!(f.trim_node.iter().all(Option::is_none));
}

/// The fuzz find `sg_filter` on a 2 x 3 triangle lattice at 1e214 with no loops
/// (springgrid-fuzz): the cell areas overflowed to NaN and `clamp` panicked.
#[test]
fn test_filter_fuzz_1_huge_plane_no_loops() {
    let (g, uv) = tri_grid(2);
    let s = 1.007_570_366_125_207_1e214;
    let big: Vec<DVec2> = uv.iter().map(|&p| p * s).collect();
    let f = filter(&g, &big, &[], None, &FilterOptions::DEFAULT).unwrap();
    assert_eq!(f.grid, g);
}

/// The fuzz find `sg_filter` on a 2 x 2 lattice with the period 5e-324 (springgrid-fuzz):
/// the unwrapping divided by a subnormal period, and `clamp` panicked on the NaN area.
#[test]
fn test_filter_fuzz_2_subnormal_period() {
    let (g, uv) = tri_grid(1);
    let e = filter(&g, &uv, &[], Some(5e-324), &FilterOptions::DEFAULT).unwrap_err();
    assert_eq!(
        e,
        FilterError::PeriodTooSmall {
            period: 5e-324,
            largest_u: 1.0
        }
    );
    assert!(
        e.to_string().contains("too small for u values up to 1"),
        "{e}"
    );
    // A period of 1e-10 on a plane of u up to 1e9 is too small too; 1e-3 is not.
    let big: Vec<DVec2> = uv.iter().map(|&p| p * 1e9).collect();
    assert!(matches!(
        filter(&g, &big, &[], Some(1e-10), &FilterOptions::DEFAULT),
        Err(FilterError::PeriodTooSmall { .. })
    ));
    assert!(filter(&g, &big, &[], Some(1e-3), &FilterOptions::DEFAULT).is_ok());
}

/// The filter is scale-free: a hole at 1e214, 1e-200 or 3 times the unit plane (a period
/// too) gives the same fates, ratios and trim nodes as at 1, and errors report the caller's
/// values.
#[test]
fn same_result_at_any_scale() {
    let (g, uv) = quad_grid(10);
    let trims = [TrimLoop::hole(circle(DVec2::new(4.7, 5.2), 2.6, 96))];
    let o = FilterOptions::DEFAULT;
    let want = filter(&g, &uv, &trims, None, &o).unwrap();
    for s in [1e214, 1e-200, 3.0, 1e-300] {
        let uv_s: Vec<DVec2> = uv.iter().map(|&p| p * s).collect();
        let trims_s: Vec<TrimLoop> = trims
            .iter()
            .map(|t| TrimLoop::hole(t.points.iter().map(|&p| p * s).collect()))
            .collect();
        let f = filter(&g, &uv_s, &trims_s, None, &o).unwrap();
        assert_eq!(f.cell_fate, want.cell_fate, "scale {s}");
        assert_eq!(f.trim_node, want.trim_node, "scale {s}");
        for (a, b) in f.ratios.iter().zip(&want.ratios) {
            assert!(
                a == b || (a - b).abs() <= 1e-9 * (1.0 + b.abs()),
                "scale {s}: {a} vs {b}"
            );
        }
    }
    // A loop wider than the period, at 1e200: the error names the caller's numbers.
    let (g, uv) = ring(16, 6);
    let s = 1e200;
    let uv_s: Vec<DVec2> = uv.iter().map(|&p| p * s).collect();
    let wide = TrimLoop::hole(circle(DVec2::new(8.0, 3.0), 9.0, 24))
        .points
        .iter()
        .map(|&p| p * s)
        .collect();
    match filter(&g, &uv_s, &[TrimLoop::hole(wide)], Some(16.0 * s), &o) {
        Err(FilterError::ExtentExceedsPeriod { extent, period, .. }) => {
            assert!((period / (16.0 * s) - 1.0).abs() < 1e-12, "{period}");
            assert!(extent > period, "{extent}");
        }
        other => panic!("{other:?}"),
    }
}

/// Timing check for the documented cost; run with
/// `cargo test -p springgrid-filter --release -- --ignored`.
#[test]
#[ignore = "timing; meaningful in release only"]
fn timing_10k_quads_two_500_point_holes() {
    let (g, uv) = quad_grid(100);
    let trims = [
        TrimLoop::hole(circle(DVec2::new(30.3, 40.1), 18.7, 500)),
        TrimLoop::hole(circle(DVec2::new(72.2, 61.9), 21.3, 500)),
    ];
    // Corner cutting (tested below) changes fates after the rule; these check the rule.
    let o = FilterOptions::DEFAULT.with_cut_corners(false);
    let start = std::time::Instant::now();
    let f = filter(&g, &uv, &trims, None, &o).unwrap();
    let took = start.elapsed();
    eprintln!("10k quads, 2 x 500-point holes: {took:?}");
    assert!(took.as_millis() < 100, "{took:?}");
    check(&g, &uv, &trims, None, &o, &f);
}
