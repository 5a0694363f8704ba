//! Named test grids, chosen for their topology and for answers known by hand.

use springgrid_geometry::{Cell, DVec3, Grid, NodeMatrix};

/// `√3 / 2`, the row height of a unit equilateral lattice.
pub const H: f64 = 0.866_025_403_784_438_6;

/// Index of node `(r, c)` in a `cols`-wide row-major lattice.
pub fn at(cols: usize, r: usize, c: usize) -> u32 {
    (r * cols + c) as u32
}

/// An equilateral triangular lattice, `rows x cols` nodes, odd rows offset by half a spacing:
/// node `(r, c)` at `((c + (r % 2) / 2) s, r (√3/2) s, 0)`. Every triangle is equilateral;
/// nodes in rows and columns `1..=n-2` are interior with valence 6.
pub fn tri_lattice(rows: usize, cols: usize, s: f64) -> Grid {
    let mut nodes = Vec::with_capacity(rows * cols);
    for r in 0..rows {
        for c in 0..cols {
            let shift = if r % 2 == 1 { 0.5 } else { 0.0 };
            nodes.push(DVec3::new((c as f64 + shift) * s, r as f64 * H * s, 0.0));
        }
    }
    let mut cells = Vec::new();
    let p = |r, c| at(cols, r, c);
    for r in 0..rows - 1 {
        for c in 0..cols - 1 {
            if r % 2 == 0 {
                cells.push(Cell::Tri([p(r, c), p(r, c + 1), p(r + 1, c)]));
                cells.push(Cell::Tri([p(r, c + 1), p(r + 1, c + 1), p(r + 1, c)]));
            } else {
                cells.push(Cell::Tri([p(r, c), p(r, c + 1), p(r + 1, c + 1)]));
                cells.push(Cell::Tri([p(r, c), p(r + 1, c + 1), p(r + 1, c)]));
            }
        }
    }
    Grid { nodes, cells }
}

/// A square lattice of quads, `rows x cols` nodes, spacing `s`, node `(r, c)` at `(c s, r s, 0)`.
pub fn square_lattice(rows: usize, cols: usize, s: f64) -> Grid {
    let mut positions = Vec::with_capacity(rows * cols);
    for r in 0..rows {
        for c in 0..cols {
            positions.push(DVec3::new(c as f64 * s, r as f64 * s, 0.0));
        }
    }
    NodeMatrix {
        rows,
        cols,
        periodic: false,
        positions,
    }
    .quad_grid()
}

/// A full ring of quads on the cylinder of radius `radius` about the z axis: `rows` rings of
/// `ring` nodes, ring `r` at height `r h`, node `(r, c)` at angle `c · 360° / ring`.
/// Its cells are `chord x h` rectangles with `chord = 2 radius sin(180° / ring)`.
pub fn cylinder_quads(rows: usize, ring: usize, radius: f64, h: f64) -> Grid {
    let mut positions = Vec::with_capacity(rows * ring);
    for r in 0..rows {
        for c in 0..ring {
            let t = std::f64::consts::TAU * c as f64 / ring as f64;
            positions.push(DVec3::new(radius * t.cos(), radius * t.sin(), r as f64 * h));
        }
    }
    NodeMatrix {
        rows,
        cols: ring,
        periodic: true,
        positions,
    }
    .quad_grid()
}

/// `fan_k`: a centre node 0 and `k` rim nodes `1..=k` on the unit circle, joined into `k`
/// triangles. The centre is interior with valence `k`; the rim is boundary.
pub fn fan(k: usize) -> Grid {
    let mut nodes = vec![DVec3::ZERO];
    for j in 0..k {
        let t = std::f64::consts::TAU * j as f64 / k as f64;
        nodes.push(DVec3::new(t.cos(), t.sin(), 0.0));
    }
    let k32 = k as u32;
    let cells = (0..k32)
        .map(|j| Cell::Tri([0, 1 + j, 1 + (j + 1) % k32]))
        .collect();
    Grid { nodes, cells }
}
