//! Whole-grid tests: named lattices whose indexes are known by hand.

use super::*;
use crate::test_meshes::{H, at, cylinder_quads, fan, square_lattice, tri_lattice};
use springgrid_geometry::DVec3;

const EPS: f64 = 1e-9;

/// Every statistic finite or `None`, every per-item vector the right length: the report
/// sanity check every test runs.
fn sanity_check(grid: &Grid, r: &QualityReport) {
    assert_eq!(r.cell_q.len(), grid.cells.len());
    assert_eq!(r.vertex_class.len(), grid.nodes.len());
    assert_eq!(r.vertex_fluency.len(), grid.nodes.len());
    assert!(r.cell_q.iter().all(|q| (0.0..=1.0).contains(q)));
    for x in [
        r.q_mean,
        r.q_std,
        r.q_min,
        r.q_max,
        r.delta_mean,
        r.delta_max,
        r.edge_length_mean,
        r.edge_length_std,
        r.edge_length_min,
        r.edge_length_max,
    ]
    .into_iter()
    .flatten()
    {
        assert!(x.is_finite());
    }
    for (c, f) in r.vertex_class.iter().zip(&r.vertex_fluency) {
        assert_eq!(*c == VertexClass::Regular, f.is_some());
        if let Some(f) = f {
            assert!(f.sigma.is_finite() && f.tau.is_finite() && f.delta.is_finite());
        }
    }
    assert_eq!(
        r.regular_vertices,
        r.vertex_fluency.iter().flatten().count()
    );
    assert_eq!(
        r.interior_vertices + r.boundary_vertices + r.isolated_nodes + r.non_evaluable_vertices,
        r.node_count
            + r.vertex_class
                .iter()
                .filter(|c| matches!(c, VertexClass::Degenerate { .. }))
                .count()
    );
    assert_eq!(r.triangle_count + r.quad_count, r.cell_count);
}

fn report(grid: &Grid) -> QualityReport {
    let r = evaluate(grid);
    sanity_check(grid, &r);
    r
}

fn delta(r: &QualityReport, v: u32) -> f64 {
    r.vertex_fluency[v as usize].unwrap().delta
}

#[test]
fn equilateral_lattice_is_ideal() {
    let g = tri_lattice(7, 7, 1.0);
    g.check_invariants().unwrap();
    let r = report(&g);
    assert_eq!((r.cell_count, r.triangle_count, r.quad_count), (72, 72, 0));
    assert!(r.cell_q.iter().all(|q| (q - 1.0).abs() < EPS));
    assert!((r.q_mean.unwrap() - 1.0).abs() < EPS && r.q_std.unwrap() < EPS);
    // Rows and columns 1..=5 are interior: 5 x 5 = 25 vertices, all valence 6.
    assert_eq!(r.interior_vertices, 25);
    assert_eq!(r.regular_vertices, 25);
    assert_eq!(r.singular_vertices, 0);
    assert_eq!(r.boundary_vertices, 49 - 25);
    for row in 1..6 {
        for col in 1..6 {
            let f = r.vertex_fluency[at(7, row, col) as usize].unwrap();
            assert_eq!(f.valence, 6);
            assert!(f.delta < EPS);
        }
    }
    assert!(r.delta_mean.unwrap() < EPS && r.delta_max.unwrap() < EPS);
    // Edges: 7 rows x 6 + 6 bands x 13 = 42 + 78 = 120, all of length 1 (Euler: 49 − 120 + 72 = 1).
    assert_eq!(r.edge_count, 120);
    assert!((r.edge_length_mean.unwrap() - 1.0).abs() < EPS && r.edge_length_std.unwrap() < EPS);
}

#[test]
fn square_lattice_is_ideal() {
    let g = square_lattice(5, 6, 0.5);
    g.check_invariants().unwrap();
    let r = report(&g);
    assert!(r.cell_q.iter().all(|q| (q - 1.0).abs() < EPS));
    // 3 x 4 interior vertices, valence 4, δ = 0.
    assert_eq!(
        (r.interior_vertices, r.regular_vertices, r.singular_vertices),
        (12, 12, 0)
    );
    assert!(
        r.vertex_fluency
            .iter()
            .flatten()
            .all(|f| f.valence == 4 && f.delta < EPS)
    );
    assert_eq!(r.delta_mean, Some(0.0));
    assert_eq!(r.folded_quads, 0);
    assert!((r.edge_length_min.unwrap() - 0.5).abs() < EPS);
    assert!((r.edge_length_max.unwrap() - 0.5).abs() < EPS);
}

#[test]
fn one_perturbed_vertex_by_hand() {
    // Vertex (3, 3) of the 7 x 7 lattice sits at (3.5, 3h), h = √3/2; move it by (0.1, 0).
    // Its neighbours, relative to the old position, are (1,0) (½,h) (−½,h) (−1,0) (−½,−h)
    // (½,−h); relative to the moved vertex the edges are
    //   E1 = (0.9, 0), E2 = (0.4, h), E3 = (−0.6, h), E4 = (−1.1, 0), E5 = (−0.6, −h), E6 = (0.4, −h)
    // with directions 0°, θ1, θ2, 180°, 360° − θ2, 360° − θ1, where
    //   θ1 = atan2(h, 0.4) = 65.2087°, θ2 = 180° − atan2(h, 0.6) = 124.7150°.
    // The six angles: β1 = θ1 = 65.2087, β2 = θ2 − θ1 = 59.5063, β3 = 180 − θ2 = 55.2850,
    //   β4 = 55.2850, β5 = 59.5063, β6 = 65.2087 (degrees; they sum to 360).
    // Opposite edges: β14 = 180, β25 = β36 = 360 − θ1 − θ2 = 170.0763.
    // Eq. (25): σ = √((0² + 2 (θ1 + θ2 − 180)²) / 3) = 9.92372 √(2/3) = 8.10269.
    // Eq. (26): β1 − β4 = θ1 + θ2 − 180, β2 − β5 = 0, β3 − β6 = −(θ1 + θ2 − 180), so τ = σ.
    // Eq. (27): δ = √2 σ = 9.92372 · 2/√3 = 11.45893.
    let mut g = tri_lattice(7, 7, 1.0);
    let v = at(7, 3, 3);
    assert!((g.nodes[v as usize] - DVec3::new(3.5, 3.0 * H, 0.0)).length() < EPS);
    g.nodes[v as usize].x += 0.1;
    let r = report(&g);

    let theta1 = H.atan2(0.4).to_degrees();
    let theta2 = 180.0 - H.atan2(0.6).to_degrees();
    let excess = theta1 + theta2 - 180.0;
    let sigma = (2.0 * excess * excess / 3.0).sqrt();
    let f = r.vertex_fluency[v as usize].unwrap();
    assert!((f.sigma - sigma).abs() < EPS, "{} vs {sigma}", f.sigma);
    assert!((f.tau - sigma).abs() < EPS);
    assert!((f.delta - 2f64.sqrt() * sigma).abs() < EPS);
    assert!((f.delta - 11.45893).abs() < 1e-5);

    // The four neighbours off the line of motion see their edge to v turn and lose their
    // ideal δ. The two on it, (3, 2) and (3, 4), see that edge lengthen or shorten without
    // turning, so their angles and δ = 0 stay; so does every vertex not next to v.
    let neighbours = [
        at(7, 3, 2),
        at(7, 3, 4),
        at(7, 2, 3),
        at(7, 2, 4),
        at(7, 4, 3),
        at(7, 4, 4),
    ];
    for &w in &neighbours[..2] {
        assert!(
            delta(&r, w) < EPS,
            "on-line neighbour {w}: {}",
            delta(&r, w)
        );
    }
    for &w in &neighbours[2..] {
        assert!(delta(&r, w) > 0.1, "neighbour {w}: {}", delta(&r, w));
    }
    for (w, f) in r.vertex_fluency.iter().enumerate() {
        let w = w as u32;
        match f {
            Some(f) if w != v && !neighbours[2..].contains(&w) => {
                assert!(f.delta < EPS, "vertex {w}: {}", f.delta)
            }
            _ => {}
        }
    }
    assert!(r.delta_max.unwrap() >= f.delta);
    assert!(r.q_min.unwrap() < 1.0);
}

#[test]
fn delta_grows_with_the_perturbation() {
    // Not Table 1's grid (Fig. 31 gives no coordinates), but the same behaviour: a small shift
    // gives a few degrees, a shift of a third of the spacing tens of degrees, as p5 and p7.
    let v = at(7, 3, 3) as usize;
    let mut last = 0.0;
    for t in [0.02, 0.05, 0.1, 0.2, 0.33] {
        let mut g = tri_lattice(7, 7, 1.0);
        g.nodes[v] += DVec3::new(t, 0.6 * t, 0.0);
        let d = report(&g).vertex_fluency[v].unwrap().delta;
        assert!(d > last, "t = {t}: {d} <= {last}");
        last = d;
    }
    assert!((20.0..90.0).contains(&last), "{last}");
}

#[test]
fn singular_vertex_is_counted_and_excluded() {
    // fan5: valence 5 at the centre, a pentagon of boundary nodes.
    let g = fan(5);
    g.check_invariants().unwrap();
    let r = report(&g);
    assert_eq!(r.vertex_class[0], VertexClass::Singular { valence: 5 });
    assert_eq!(
        (r.interior_vertices, r.singular_vertices, r.regular_vertices),
        (1, 1, 0)
    );
    assert_eq!(r.boundary_vertices, 5);
    assert_eq!((r.delta_mean, r.delta_max), (None, None));
    // Each triangle: legs 1, apex 72°: S = ½ sin 72°, Σl² = 2 + (2 sin 36°)².
    let (s72, s36) = (72f64.to_radians().sin(), 36f64.to_radians().sin());
    let q = 4.0 * 3f64.sqrt() * 0.5 * s72 / (2.0 + 4.0 * s36 * s36);
    assert!(r.cell_q.iter().all(|x| (x - q).abs() < EPS));
}

/// The fuzz find (springgrid-fuzz): a grid at 1.8e155 had an infinite mean edge length
/// (squared lengths overflowed), and angles from overflowing cross products. At any scale
/// the report is the unit grid's, lengths scaled.
#[test]
fn test_quality_fuzz_1_extreme_scales() {
    let mut g = tri_lattice(6, 6, 1.0);
    // Perturb one interior vertex so δ and q are not trivially 0 and 1.
    g.nodes[at(6, 2, 2) as usize] += DVec3::new(0.13, -0.07, 0.05);
    let unit = report(&g);
    for s in [1.794_228_553_043_436e155, 1e300, 1e-160, 1e-300] {
        let big = Grid {
            nodes: g.nodes.iter().map(|&p| p * s).collect(),
            cells: g.cells.clone(),
        };
        let r = report(&big);
        assert_eq!(r.vertex_class, unit.vertex_class, "{s:e}");
        let rel = |a: Option<f64>, b: Option<f64>, scale: f64| {
            let (a, b) = (a.unwrap(), b.unwrap());
            (a / scale - b).abs() <= 1e-9 * b.abs().max(1e-300)
        };
        assert!(rel(r.q_mean, unit.q_mean, 1.0), "{s:e}: {:?}", r.q_mean);
        assert!(rel(r.q_min, unit.q_min, 1.0), "{s:e}");
        assert!(
            (r.delta_mean.unwrap() - unit.delta_mean.unwrap()).abs() < 1e-6,
            "{s:e}"
        );
        assert!(rel(r.edge_length_mean, unit.edge_length_mean, s), "{s:e}");
        assert!(rel(r.edge_length_max, unit.edge_length_max, s), "{s:e}");
    }
}

#[test]
fn valence_four_triangle_vertex_is_singular() {
    // fan4: four triangles around the centre, a straight cross of edges (δ would be 0). Six is
    // the regular valence of a triangle fan (section 8.2), so the centre is singular.
    let g = fan(4);
    let r = report(&g);
    assert_eq!(r.vertex_class[0], VertexClass::Singular { valence: 4 });
    assert_eq!(
        (r.interior_vertices, r.singular_vertices, r.regular_vertices),
        (1, 1, 0)
    );
    assert_eq!((r.delta_mean, r.delta_max), (None, None));
}

/// A right-triangulated square lattice, `n x n` nodes of spacing 1, every square split along
/// its rising diagonal, except square `(k, k)-(k+1, k+1)`, which gets a centre node at
/// `(k + t, k + t)` on that diagonal joined to its four corners (four triangles). The
/// returned index is the centre's.
fn lattice_with_a_four_triangle_vertex(n: usize, k: usize, t: f64) -> (Grid, u32) {
    let mut g = square_lattice(n, n, 1.0);
    let p = |r, c| at(n, r, c);
    let centre = g.nodes.len() as u32;
    g.nodes.push(DVec3::new(k as f64 + t, k as f64 + t, 0.0));
    g.cells = Vec::new();
    for r in 0..n - 1 {
        for c in 0..n - 1 {
            let (a, b, cc, d) = (p(r, c), p(r, c + 1), p(r + 1, c + 1), p(r + 1, c));
            if (r, c) == (k, k) {
                for (x, y) in [(a, b), (b, cc), (cc, d), (d, a)] {
                    g.cells.push(Cell::Tri([x, y, centre]));
                }
            } else {
                g.cells.push(Cell::Tri([a, b, cc]));
                g.cells.push(Cell::Tri([a, cc, d]));
            }
        }
    }
    (g, centre)
}

#[test]
fn gmsh_like_grid_mean_delta_is_over_valence_six_only() {
    // The gmsh case in small: an all-triangle grid with one valence-4 interior vertex.
    // At every valence-6 vertex of the right-triangulated lattice the edges run at 0°, 45°,
    // 90°, 180°, 225°, 270°: opposite edges straight (σ = 0) and angles 45, 45, 90 twice
    // (τ = 0), so δ = 0 by hand. The centre sits on the diagonal, so the diagonal corners keep
    // straight edges; the two other corners gain an edge (valence 7).
    let n = 6;
    let (g, centre) = lattice_with_a_four_triangle_vertex(n, 2, 0.3);
    g.check_invariants().unwrap();
    let r = report(&g);
    let p = |r, c| at(n, r, c) as usize;
    assert_eq!(
        r.vertex_class[centre as usize],
        VertexClass::Singular { valence: 4 }
    );
    assert_eq!(
        r.vertex_class[p(2, 3)],
        VertexClass::Singular { valence: 7 }
    );
    assert_eq!(
        r.vertex_class[p(3, 2)],
        VertexClass::Singular { valence: 7 }
    );
    // 16 lattice interior nodes plus the centre; 3 singular, the other 14 of valence 6.
    assert_eq!(
        (r.interior_vertices, r.singular_vertices, r.regular_vertices),
        (17, 3, 14)
    );
    assert!(r.vertex_fluency.iter().flatten().all(|f| f.valence == 6));
    assert!(r.delta_mean.unwrap().abs() < EPS, "{:?}", r.delta_mean);
    assert!(r.delta_max.unwrap().abs() < EPS);
    // Counting the centre (as before the fix) would have raised the mean by δ_centre / 15.
    let c = g.nodes[centre as usize];
    let ring: Vec<DVec3> = [p(2, 2), p(2, 3), p(3, 3), p(3, 2)]
        .iter()
        .map(|&v| g.nodes[v] - c)
        .collect();
    let centre_delta = crate::vertex_fluency(&ring).unwrap().delta;
    assert!(centre_delta > 10.0, "{centre_delta}");
}

/// A straight cross around the origin, valence 4: `quads` of its four quadrants are squares
/// (corner at `(±1, ±1)`), the others right triangles.
fn cross_fan(quads: usize) -> Grid {
    let mut nodes = vec![DVec3::ZERO, DVec3::X, DVec3::Y, -DVec3::X, -DVec3::Y];
    let mut cells = Vec::new();
    for k in 0..4u32 {
        let (a, b) = (1 + k, 1 + (k + 1) % 4);
        if (k as usize) < quads {
            let corner = nodes[a as usize] + nodes[b as usize];
            nodes.push(corner);
            cells.push(Cell::Quad([0, a, nodes.len() as u32 - 1, b]));
        } else {
            cells.push(Cell::Tri([0, a, b]));
        }
    }
    Grid { nodes, cells }
}

#[test]
fn mixed_fans_take_the_valence_of_their_cells() {
    // Valence 4 is regular with at least as many quads as triangles (the M2 diagrid's
    // boundary row has three quads and a triangle), singular with more triangles.
    for (quads, class) in [
        (4, VertexClass::Regular),
        (3, VertexClass::Regular),
        (2, VertexClass::Regular),
        (1, VertexClass::Singular { valence: 4 }),
        (0, VertexClass::Singular { valence: 4 }),
    ] {
        let g = cross_fan(quads);
        g.check_invariants().unwrap();
        let r = report(&g);
        assert_eq!(r.vertex_class[0], class, "{quads} quads");
        if class == VertexClass::Regular {
            assert!(delta(&r, 0).abs() < EPS);
        }
    }

    // fan6 with one triangle widened into a quad: valence 6 among five triangles and a quad,
    // regular; the same with three quads of six, singular.
    let mut g = fan(6);
    let (a, b) = (g.nodes[1], g.nodes[2]);
    g.nodes.push((a + b) * 1.2);
    g.cells[0] = Cell::Quad([0, 1, 7, 2]);
    g.check_invariants().unwrap();
    let r = report(&g);
    assert_eq!(r.vertex_class[0], VertexClass::Regular);
    assert!(delta(&r, 0).abs() < EPS);
    for k in [2usize, 4] {
        let (a, b) = (g.nodes[1 + k], g.nodes[1 + (k + 1) % 6]);
        g.nodes.push((a + b) * 1.2);
        let far = g.nodes.len() as u32 - 1;
        g.cells[k] = Cell::Quad([0, 1 + k as u32, far, 1 + (k as u32 + 1) % 6]);
    }
    g.check_invariants().unwrap();
    let r = report(&g);
    assert_eq!(r.vertex_class[0], VertexClass::Singular { valence: 6 });
    assert_eq!(r.delta_mean, None);
}

#[test]
fn elongated_triangular_tiling_is_singular_everywhere() {
    // Rows y = 0, 1 (a row of unit squares), y = 1 + H (a row of unit triangles, its nodes
    // shifted by ½), y = 2 + H (squares again, shifted). Every interior vertex is 3.3.3.4.4:
    // three triangles and two quads, so of regular valence 6 by `regular_valence`, but of
    // valence 5, with no opposite edges for Eqs. (25-27).
    let cols = 7;
    let ys = [0.0, 1.0, 1.0 + H, 2.0 + H];
    let shift = [0.0, 0.0, 0.5, 0.5];
    let mut nodes = Vec::new();
    for (y, s) in ys.iter().zip(shift) {
        nodes.extend((0..cols).map(|c| DVec3::new(c as f64 + s, *y, 0.0)));
    }
    let p = |r: usize, c: usize| at(cols, r, c);
    let mut cells = Vec::new();
    for c in 0..cols - 1 {
        cells.push(Cell::Quad([p(0, c), p(0, c + 1), p(1, c + 1), p(1, c)]));
        cells.push(Cell::Tri([p(1, c), p(1, c + 1), p(2, c)]));
        cells.push(Cell::Quad([p(2, c), p(2, c + 1), p(3, c + 1), p(3, c)]));
    }
    for c in 0..cols - 1 {
        cells.push(Cell::Tri([p(1, c + 1), p(2, c + 1), p(2, c)]));
    }
    let g = Grid { nodes, cells };
    g.check_invariants().unwrap();
    let r = report(&g);
    assert!(r.cell_q.iter().all(|q| (q - 1.0).abs() < EPS));
    // Rows 1 and 2 without their end nodes.
    assert_eq!(r.interior_vertices, 2 * (cols - 2));
    for row in [1, 2] {
        for c in 1..cols - 1 {
            assert_eq!(
                r.vertex_class[p(row, c) as usize],
                VertexClass::Singular { valence: 5 }
            );
        }
    }
    assert_eq!(r.singular_vertices, r.interior_vertices);
    assert_eq!(r.delta_mean, None);
}

#[test]
fn mixed_triangles_and_quads() {
    // A 5 x 5 square lattice with quad (1,1)-(2,2) split along its diagonal into two right
    // isosceles triangles. Nodes (1,1) and (2,2) gain the diagonal: valence 5, singular. Nodes
    // (1,2) and (2,1) keep valence 4 among three quads and a triangle, their regular valence
    // (`regular_valence`). The 7 regular vertices keep a straight cross: δ = 0.
    let mut g = square_lattice(5, 5, 1.0);
    let p = |r, c| at(5, r, c);
    let split = g
        .cells
        .iter()
        .position(|c| *c == Cell::Quad([p(1, 1), p(1, 2), p(2, 2), p(2, 1)]))
        .unwrap();
    g.cells[split] = Cell::Tri([p(1, 1), p(1, 2), p(2, 2)]);
    g.cells.push(Cell::Tri([p(1, 1), p(2, 2), p(2, 1)]));
    g.check_invariants().unwrap();
    let r = report(&g);
    assert_eq!((r.cell_count, r.triangle_count, r.quad_count), (17, 2, 15));
    assert!((r.cell_q[split] - 3f64.sqrt() / 2.0).abs() < EPS);
    // Eq. (23): q̄ = (15 · 1 + 2 · √3/2) / 17 = (15 + √3) / 17.
    // Eq. (24): s² = (15 (1 − q̄)² + 2 (√3/2 − q̄)²) / 16.
    let m = (15.0 + 3f64.sqrt()) / 17.0;
    let s = ((15.0 * (1.0 - m).powi(2) + 2.0 * (3f64.sqrt() / 2.0 - m).powi(2)) / 16.0).sqrt();
    assert!((r.q_mean.unwrap() - m).abs() < EPS);
    assert!((r.q_std.unwrap() - s).abs() < EPS);
    assert!((r.q_min.unwrap() - 3f64.sqrt() / 2.0).abs() < EPS);
    assert_eq!(r.q_max, Some(1.0));
    assert_eq!(
        r.vertex_class[p(1, 1) as usize],
        VertexClass::Singular { valence: 5 }
    );
    assert_eq!(
        r.vertex_class[p(2, 2) as usize],
        VertexClass::Singular { valence: 5 }
    );
    for (row, col) in [(1, 2), (2, 1)] {
        assert_eq!(r.vertex_class[p(row, col) as usize], VertexClass::Regular);
    }
    assert_eq!(
        (r.interior_vertices, r.singular_vertices, r.regular_vertices),
        (9, 2, 7)
    );
    assert_eq!(r.delta_mean, Some(0.0));
    // Edges: 40 lattice edges of length 1 plus one diagonal √2.
    assert_eq!(r.edge_count, 41);
    assert!((r.edge_length_mean.unwrap() - (40.0 + 2f64.sqrt()) / 41.0).abs() < EPS);
    assert!((r.edge_length_max.unwrap() - 2f64.sqrt()).abs() < EPS);
}

#[test]
fn square_lattice_on_a_cylinder() {
    // 12 nodes per ring on radius R = 2, rings h = 0.7 apart: φ = 30° between generators.
    // At an interior node the generator edges (0, 0, ±h) are straight (β = 180°) and meet the
    // horizontal chords at 90°, so all four β_j are 90° and τ = 0. Each chord makes φ/2 with
    // the tangent, so the two chords meet at 180° − φ = 150°.
    // Eq. (25): σ = √((0² + 30²) / 2) = 30/√2; Eq. (27): δ = σ.
    // Each cell is a planar chord x h rectangle, chord c = 2R sin 15°: q = 2ch / (c² + h²).
    let (radius, h) = (2.0, 0.7);
    let g = cylinder_quads(4, 12, radius, h);
    g.check_invariants().unwrap();
    let r = report(&g);
    assert_eq!(
        (r.interior_vertices, r.regular_vertices, r.boundary_vertices),
        (24, 24, 24)
    );
    for f in r.vertex_fluency.iter().flatten() {
        assert_eq!(f.valence, 4);
        assert!((f.sigma - 30.0 / 2f64.sqrt()).abs() < EPS, "{}", f.sigma);
        assert!(f.tau.abs() < EPS);
        assert!((f.delta - 30.0 / 2f64.sqrt()).abs() < EPS);
    }
    let c = 2.0 * radius * 15f64.to_radians().sin();
    let q = 2.0 * c * h / (c * c + h * h);
    assert!(r.cell_q.iter().all(|x| (x - q).abs() < EPS));
    assert_eq!(r.folded_quads, 0);
    // 4 rings x 12 chords and 3 x 12 generators.
    assert_eq!(r.edge_count, 84);
    assert!((r.edge_length_mean.unwrap() - (48.0 * c + 36.0 * h) / 84.0).abs() < EPS);
}

#[test]
fn robust_to_bad_cells_and_isolated_nodes() {
    let mut g = tri_lattice(5, 5, 1.0);
    let before = report(&g);
    let n = g.nodes.len() as u32;
    g.nodes.push(DVec3::new(50.0, 50.0, 0.0)); // isolated
    g.cells.push(Cell::Tri([0, 0, 1])); // repeats node 0
    g.cells.push(Cell::Quad([2, 3, n + 7, 4])); // names a missing node
    g.cells.push(Cell::Tri([u32::MAX, u32::MAX, u32::MAX]));
    let r = report(&g);
    assert_eq!(r.isolated_nodes, 1);
    assert_eq!(r.vertex_class[n as usize], VertexClass::Isolated);
    assert_eq!(r.invalid_cells, 2);
    let k = before.cell_count;
    assert_eq!(&r.cell_q[k..], &[0.0, 0.0, 0.0]);
    for v in [0, 1, 2, 3, 4] {
        assert_eq!(r.vertex_class[v], VertexClass::NonManifold);
    }
    // Edges: only the repeating cell's 0-1 edge, which the lattice already has.
    assert_eq!(r.edge_count, before.edge_count);
    // Interior vertices away from the bad cells are unaffected.
    assert_eq!(r.regular_vertices, before.regular_vertices);
    assert!(
        matches!(try_evaluate(&g), Err(QualityError::NodeOutOfRange { cell, .. }) if cell == k + 1)
    );

    // A non-finite node: evaluate scores around it, try_evaluate refuses.
    let mut g = tri_lattice(5, 5, 1.0);
    let v = at(5, 2, 2) as usize;
    g.nodes[v] = DVec3::new(f64::NAN, 0.0, 0.0);
    let r = report(&g);
    assert_eq!(r.vertex_class[v], VertexClass::NonManifold);
    assert_eq!(r.invalid_cells, 6);
    assert_eq!(
        try_evaluate(&g),
        Err(QualityError::NonFiniteNode { node: v })
    );
}

#[test]
fn empty_grid_and_nodes_only() {
    for g in [
        Grid::default(),
        Grid {
            nodes: vec![DVec3::ZERO; 3],
            cells: vec![],
        },
    ] {
        let r = report(&g);
        assert_eq!(
            (r.q_mean, r.q_std, r.q_min, r.delta_mean, r.edge_length_mean),
            (None, None, None, None, None)
        );
        assert_eq!(r.isolated_nodes, g.nodes.len());
        assert!(r.to_string().contains("mean q"));
        assert_eq!(try_evaluate(&g), Ok(r));
    }
}

#[test]
fn non_manifold_vertex_is_not_evaluable() {
    // Two hexagonal fans sharing their centre: two closed cycles at one vertex.
    let mut g = fan(6);
    let second = fan(6);
    let off = g.nodes.len() as u32 - 1;
    g.nodes
        .extend(second.nodes[1..].iter().map(|p| *p * 2.0 + DVec3::Z));
    g.cells.extend(second.cells.iter().map(|c| match *c {
        Cell::Tri([a, b, c]) => Cell::Tri([a, b + off, c + off]),
        q => q,
    }));
    g.check_invariants().unwrap();
    let r = report(&g);
    assert_eq!(r.vertex_class[0], VertexClass::NonManifold);
    assert_eq!(
        (
            r.interior_vertices,
            r.non_evaluable_vertices,
            r.boundary_vertices
        ),
        (0, 1, 12)
    );
}

#[test]
fn coincident_neighbour_is_degenerate_not_nan() {
    let mut g = tri_lattice(7, 7, 1.0);
    let (v, w) = (at(7, 3, 3) as usize, at(7, 3, 4) as usize);
    g.nodes[w] = g.nodes[v];
    let r = report(&g);
    assert_eq!(r.vertex_class[v], VertexClass::Degenerate { valence: 6 });
    assert_eq!(r.vertex_class[w], VertexClass::Degenerate { valence: 6 });
    assert_eq!(r.edge_length_min, Some(0.0));
    assert!(r.q_min == Some(0.0));
}

#[test]
fn flipped_cell_does_not_change_fluency() {
    // Fluency pairs opposite edges and angles, which reversing a fan leaves alone, so a cell
    // imported with the wrong orientation still chains into its vertices' fans.
    let mut g = tri_lattice(7, 7, 1.0);
    let k = g.cells.len() / 2;
    if let Cell::Tri([a, b, c]) = g.cells[k] {
        g.cells[k] = Cell::Tri([a, c, b]);
    }
    assert!(g.check_invariants().is_err());
    let r = report(&g);
    assert_eq!(r.regular_vertices, 25);
    assert!(r.delta_max.unwrap() < EPS);
}

#[test]
fn folded_quad_is_counted() {
    let mut g = square_lattice(3, 3, 1.0);
    // Pull the centre node across its cells' diagonals: cell 0 (nodes 0 1 4 3) becomes a dart.
    g.nodes[4] = DVec3::new(0.2, 0.2, 0.0);
    let r = report(&g);
    assert!(r.folded_quads >= 1);
    assert!(r.cell_q[0] > 0.0);
    assert!(r.to_string().contains("folded quads"));
}

#[test]
fn display_is_an_aligned_table() {
    let r = report(&square_lattice(3, 3, 1.0));
    let text = r.to_string();
    let lines: Vec<&str> = text.lines().collect();
    assert_eq!(lines.len(), 8);
    assert!(lines.iter().all(|l| l.len() == lines[0].len()), "{text}");
    assert!(lines[0].starts_with("cells") && lines[0].ends_with("4 (0 tri, 4 quad)"));
    assert!(lines[1].ends_with("1.0000"));
    assert!(lines[4].starts_with("mean delta (deg)") && lines[4].ends_with("0.00"));
    assert!(lines[7].ends_with("0 of 1 interior"));
}

#[test]
fn hundred_thousand_cells() {
    // 230 x 230 nodes: 2 · 229² = 104 882 triangles; 228² interior vertices.
    let g = tri_lattice(230, 230, 1.0);
    let t = std::time::Instant::now();
    let r = report(&g);
    let elapsed = t.elapsed();
    assert_eq!(r.cell_count, 104_882);
    assert_eq!(r.regular_vertices, 228 * 228);
    // Generous: the test profile is barely optimised and machines are shared.
    assert!(elapsed.as_secs_f64() < 10.0, "{elapsed:?}");
}

mod invariance {
    use super::*;
    use proptest::prelude::*;
    use proptest::test_runner::RngSeed;

    const SEED: u64 = 0x5eed_9a1d;

    /// Rodrigues' rotation of `p` about the unit `axis` by `angle` radians.
    fn rotate(p: DVec3, axis: DVec3, angle: f64) -> DVec3 {
        let (s, c) = angle.sin_cos();
        p * c + axis.cross(p) * s + axis * axis.dot(p) * (1.0 - c)
    }

    fn jittered(square: bool, jitter: &[f64]) -> Grid {
        let mut g = if square {
            square_lattice(6, 6, 1.0)
        } else {
            tri_lattice(6, 6, 1.0)
        };
        for (p, j) in g.nodes.iter_mut().zip(jitter.chunks(3)) {
            *p += DVec3::new(j[0], j[1], j[2]);
        }
        g
    }

    proptest! {
        #![proptest_config(ProptestConfig {
            cases: 64,
            rng_seed: RngSeed::Fixed(SEED),
            ..ProptestConfig::default()
        })]

        #[test]
        fn similarity_invariant(
            square in any::<bool>(),
            jitter in proptest::collection::vec(-0.2f64..0.2, 108),
            axis in (-1.0f64..1.0, -1.0f64..1.0, -1.0f64..1.0)
                .prop_filter("axis not too short", |(x, y, z)| x * x + y * y + z * z > 0.01),
            angle in -3.2f64..3.2,
            shift in (-100.0f64..100.0, -100.0f64..100.0, -100.0f64..100.0),
            scale in 0.01f64..100.0,
            mirror in any::<bool>(),
        ) {
            let g = jittered(square, &jitter);
            let axis = DVec3::new(axis.0, axis.1, axis.2).normalize();
            let shift = DVec3::new(shift.0, shift.1, shift.2);
            let mut h = g.clone();
            for p in &mut h.nodes {
                let m = if mirror { DVec3::new(-p.x, p.y, p.z) } else { *p };
                *p = rotate(m, axis, angle) * scale + shift;
            }
            let (a, b) = (report(&g), report(&h));
            for (qa, qb) in a.cell_q.iter().zip(&b.cell_q) {
                prop_assert!((0.0..=1.0).contains(qa));
                prop_assert!((qa - qb).abs() < 1e-9, "q {} vs {}", qa, qb);
            }
            prop_assert_eq!(&a.vertex_class, &b.vertex_class);
            prop_assert!(a.regular_vertices == 16);
            for (fa, fb) in a.vertex_fluency.iter().zip(&b.vertex_fluency) {
                if let (Some(fa), Some(fb)) = (fa, fb) {
                    prop_assert!((fa.delta - fb.delta).abs() < 1e-9, "δ {} vs {}", fa.delta, fb.delta);
                    prop_assert!((fa.sigma - fb.sigma).abs() < 1e-9);
                    prop_assert!((fa.tau - fb.tau).abs() < 1e-9);
                }
            }
            prop_assert_eq!(a.folded_quads, b.folded_quads);
        }
    }
}
