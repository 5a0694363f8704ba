//! The fan of cells around each vertex, chained into the cyclic order of its edges, which the
//! fluency index (section 8.2) needs: `E_1 … E_d` in turn around the vertex.
//!
//! Each cell containing `v` contributes one link `(previous corner, next corner)` around `v`.
//! The links are chained by their shared end nodes; when they form exactly one closed cycle the
//! vertex is interior and the cycle's nodes are its neighbours in order. One open chain is a
//! boundary vertex; anything else (two cycles meeting at a vertex, an edge shared by three
//! cells, a cell that repeats a node) is non-manifold and not evaluable.
//!
//! The chaining is undirected: a cell with the opposite orientation to its neighbours still
//! closes the fan. That costs nothing, because Eqs. (25-27) pair opposite edges and opposite
//! angles, which reversing the cycle leaves unchanged.

use springgrid_geometry::{Cell, Grid};

use crate::regularity::corners;

/// The topological shape of one vertex's fan.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(crate) enum FanShape {
    /// Used by no evaluable cell.
    Unused,
    /// The links form one open chain.
    Open,
    /// Anything that is neither one closed cycle nor one open chain.
    Tangled,
    /// The links form one closed cycle; the ring holds the neighbours in cyclic order.
    Closed,
}

/// Every vertex's fan: `shape[v]`, and for closed fans the neighbours in cyclic order,
/// `ring[ring_start[v]..ring_start[v + 1]]` (empty for other shapes). `triangles[v]` counts
/// the usable triangles at `v`; in a closed fan every cell gives one link, so the fan has
/// `ring(v).len() - triangles[v]` quadrilaterals.
#[derive(Debug, Clone)]
pub(crate) struct VertexFans {
    pub shape: Vec<FanShape>,
    pub triangles: Vec<u32>,
    pub ring_start: Vec<usize>,
    pub ring: Vec<u32>,
}

impl VertexFans {
    /// The neighbours of `v` in cyclic order (empty unless its fan is closed).
    pub fn ring(&self, v: usize) -> &[u32] {
        &self.ring[self.ring_start[v]..self.ring_start[v + 1]]
    }
}

/// Chains every vertex's fan. Cells naming a missing or non-finite node, or repeating a node,
/// make each valid node they name [`FanShape::Tangled`].
///
/// Cost: `O(C + N)` to bucket the links, plus `O(d log d)` per vertex of valence `d`, so
/// `O(C log C)` in the worst case (one vertex in every cell) and `O(C + N)` for a grid of
/// bounded valence.
pub(crate) fn vertex_fans(grid: &Grid) -> VertexFans {
    let n = grid.nodes.len();
    let mut tainted = vec![false; n];
    let mut triangles = vec![0u32; n];
    let mut count = vec![0usize; n + 1];
    let usable = |c: &Cell| {
        let v = c.nodes();
        corners(grid, c).is_some() && (0..v.len()).all(|i| (i + 1..v.len()).all(|j| v[i] != v[j]))
    };
    for cell in &grid.cells {
        if usable(cell) {
            for &v in cell.nodes() {
                count[v as usize + 1] += 1;
                if matches!(cell, Cell::Tri(_)) {
                    triangles[v as usize] += 1;
                }
            }
        } else {
            for &v in cell.nodes() {
                if let Some(t) = tainted.get_mut(v as usize) {
                    *t = true;
                }
            }
        }
    }
    // Bucket the links by vertex (counting sort: CSR offsets, then fill).
    for v in 0..n {
        count[v + 1] += count[v];
    }
    let start = count.clone();
    let mut links = vec![(0u32, 0u32); count[n]];
    for cell in grid.cells.iter().filter(|c| usable(c)) {
        let c = cell.nodes();
        let k = c.len();
        for i in 0..k {
            let v = c[i] as usize;
            links[count[v]] = (c[(i + k - 1) % k], c[(i + 1) % k]);
            count[v] += 1;
        }
    }

    let mut shape = Vec::with_capacity(n);
    let mut ring_start = Vec::with_capacity(n + 1);
    let mut ring = Vec::with_capacity(links.len());
    let mut ends = Vec::new();
    for v in 0..n {
        ring_start.push(ring.len());
        let fan = &links[start[v]..start[v + 1]];
        let s = if tainted[v] {
            FanShape::Tangled
        } else if fan.is_empty() {
            FanShape::Unused
        } else {
            chain(fan, &mut ends, &mut ring)
        };
        shape.push(s);
    }
    ring_start.push(ring.len());
    VertexFans {
        shape,
        triangles,
        ring_start,
        ring,
    }
}

/// Chains one fan's links. On [`FanShape::Closed`] the neighbours have been appended to `ring`
/// in cyclic order; otherwise `ring` is left as it was. `ends` is scratch space.
fn chain(fan: &[(u32, u32)], ends: &mut Vec<(u32, u32)>, ring: &mut Vec<u32>) -> FanShape {
    let d = fan.len();
    // Both ends of every link, sorted by node: (node, link index).
    ends.clear();
    for (l, &(p, q)) in fan.iter().enumerate() {
        ends.push((p, l as u32));
        ends.push((q, l as u32));
    }
    ends.sort_unstable();
    // Every neighbour must end one link (chain end) or two (inside the chain); never three.
    let (mut chain_ends, mut first_end) = (0, 0);
    let mut i = 0;
    while i < ends.len() {
        let mut j = i + 1;
        while j < ends.len() && ends[j].0 == ends[i].0 {
            j += 1;
        }
        match j - i {
            1 => {
                if chain_ends == 0 {
                    first_end = i;
                }
                chain_ends += 1;
            }
            2 => {}
            _ => return FanShape::Tangled,
        }
        i = j;
    }
    // The other link at `node`, if any.
    let other = |node: u32, link: u32| -> Option<u32> {
        let at = ends.partition_point(|e| e.0 < node);
        ends[at..]
            .iter()
            .take_while(|e| e.0 == node)
            .map(|e| e.1)
            .find(|&l| l != link)
    };
    let far = |link: u32, node: u32| {
        let (p, q) = fan[link as usize];
        if p == node { q } else { p }
    };
    match chain_ends {
        0 => {
            // Walk from link 0 until the chain returns to it; it must have used every link.
            let mark = ring.len();
            let (mut link, mut node) = (0u32, fan[0].1);
            ring.push(fan[0].0);
            let mut steps = 1;
            while let Some(next) = other(node, link) {
                if next == 0 {
                    break;
                }
                if steps == d {
                    break;
                }
                ring.push(node);
                link = next;
                node = far(link, node);
                steps += 1;
            }
            if steps == d && node == fan[0].0 {
                FanShape::Closed
            } else {
                ring.truncate(mark);
                FanShape::Tangled
            }
        }
        2 => {
            let (mut node, mut link) = ends[first_end];
            node = far(link, node);
            let mut steps = 1;
            while let Some(next) = other(node, link) {
                if steps == d {
                    break;
                }
                link = next;
                node = far(link, node);
                steps += 1;
            }
            if steps == d {
                FanShape::Open
            } else {
                FanShape::Tangled
            }
        }
        _ => FanShape::Tangled,
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::test_meshes;
    use springgrid_geometry::{Cell, DVec3};

    fn fan_grid(cells: Vec<Cell>, n: usize) -> Grid {
        Grid {
            nodes: (0..n)
                .map(|i| DVec3::new(i as f64, (i * i) as f64, 0.0))
                .collect(),
            cells,
        }
    }

    #[test]
    fn hexagon_fan_closes_in_order() {
        // Centre 0, rim 1..=6 counter-clockwise.
        let cells = (0..6)
            .map(|k| Cell::Tri([0, 1 + k, 1 + (k + 1) % 6]))
            .collect();
        let fans = vertex_fans(&fan_grid(cells, 7));
        assert_eq!(fans.shape[0], FanShape::Closed);
        let ring = fans.ring(0);
        assert_eq!(ring.len(), 6);
        // Cyclic order up to rotation and direction: consecutive rim nodes differ by ±1 mod 6.
        for j in 0..6 {
            let (a, b) = (ring[j] - 1, ring[(j + 1) % 6] - 1);
            assert!((a + 1) % 6 == b || (b + 1) % 6 == a, "{ring:?}");
        }
        for v in 1..7 {
            assert_eq!(fans.shape[v], FanShape::Open);
            assert!(fans.ring(v).is_empty());
        }
    }

    #[test]
    fn flipped_cell_still_closes() {
        let mut cells: Vec<Cell> = (0..6)
            .map(|k| Cell::Tri([0, 1 + k, 1 + (k + 1) % 6]))
            .collect();
        cells[2] = Cell::Tri([0, 4, 3]);
        assert_eq!(vertex_fans(&fan_grid(cells, 7)).shape[0], FanShape::Closed);
    }

    #[test]
    fn non_manifold_fans_are_tangled() {
        // Two hexagon fans sharing the centre (a "bow tie" of cones).
        let mut cells: Vec<Cell> = (0..6)
            .map(|k| Cell::Tri([0, 1 + k, 1 + (k + 1) % 6]))
            .collect();
        cells.extend((0..6).map(|k| Cell::Tri([0, 7 + k, 7 + (k + 1) % 6])));
        assert_eq!(
            vertex_fans(&fan_grid(cells, 13)).shape[0],
            FanShape::Tangled
        );
        // Three triangles on one edge 0-1.
        let cells = vec![
            Cell::Tri([0, 1, 2]),
            Cell::Tri([1, 0, 3]),
            Cell::Tri([0, 1, 4]),
        ];
        let fans = vertex_fans(&fan_grid(cells, 5));
        assert_eq!(fans.shape[0], FanShape::Tangled);
        assert_eq!(fans.shape[2], FanShape::Open);
        // Two open chains at one vertex (two triangles touching at a corner).
        let cells = vec![Cell::Tri([0, 1, 2]), Cell::Tri([0, 3, 4])];
        assert_eq!(vertex_fans(&fan_grid(cells, 5)).shape[0], FanShape::Tangled);
        // A closed cycle plus a stray triangle at the same centre.
        let mut cells: Vec<Cell> = (0..6)
            .map(|k| Cell::Tri([0, 1 + k, 1 + (k + 1) % 6]))
            .collect();
        cells.push(Cell::Tri([0, 7, 8]));
        assert_eq!(vertex_fans(&fan_grid(cells, 9)).shape[0], FanShape::Tangled);
    }

    #[test]
    fn broken_cells_taint_their_nodes() {
        let mut cells: Vec<Cell> = (0..6)
            .map(|k| Cell::Tri([0, 1 + k, 1 + (k + 1) % 6]))
            .collect();
        cells.push(Cell::Tri([1, 1, 2]));
        cells.push(Cell::Quad([3, 4, 99, 5]));
        let fans = vertex_fans(&fan_grid(cells, 8));
        assert_eq!(fans.shape[0], FanShape::Closed);
        for v in 1..=5 {
            assert_eq!(fans.shape[v], FanShape::Tangled);
        }
        assert_eq!(fans.shape[6], FanShape::Open);
        assert_eq!(fans.shape[7], FanShape::Unused);
    }

    #[test]
    fn square_lattice_valence_four() {
        let g = test_meshes::square_lattice(5, 5, 1.0);
        let fans = vertex_fans(&g);
        let closed = fans
            .shape
            .iter()
            .filter(|&&s| s == FanShape::Closed)
            .count();
        assert_eq!(closed, 9);
        for v in 0..g.nodes.len() {
            if fans.shape[v] == FanShape::Closed {
                assert_eq!(fans.ring(v).len(), 4);
            }
        }
    }

    #[test]
    fn two_cell_pillow_closes_with_valence_two() {
        // Two triangles glued along all three edges: every vertex sees links (a,b), (b,a).
        let cells = vec![Cell::Tri([0, 1, 2]), Cell::Tri([0, 2, 1])];
        let fans = vertex_fans(&fan_grid(cells, 3));
        assert!(fans.shape.iter().all(|&s| s == FanShape::Closed));
        assert_eq!(fans.ring(0).len(), 2);
    }
}
