//! The grid a shell is built from: nodes joined into triangular and quadrilateral cells
//! (paper section 2, Fig. 5), and the structured node matrix that precedes it (section 5.1).

use glam::DVec3;
use serde::{Deserialize, Serialize};

/// One grid cell: three or four node indices, counter-clockwise seen from the surface normal.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
pub enum Cell {
    /// A triangle `A B C`.
    Tri([u32; 3]),
    /// A quadrilateral `A B C D` (paper Eq. 22 names its corners so).
    Quad([u32; 4]),
}

impl Cell {
    /// The node indices of the cell, in order.
    pub fn nodes(&self) -> &[u32] {
        match self {
            Cell::Tri(v) => v,
            Cell::Quad(v) => v,
        }
    }

    /// Number of corners (3 or 4).
    pub fn len(&self) -> usize {
        self.nodes().len()
    }

    /// Always false: a cell has three or four corners.
    pub fn is_empty(&self) -> bool {
        false
    }
}

/// A grid: `#N` nodes and `#C` cells over them.
#[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize)]
pub struct Grid {
    /// Node positions, model units.
    pub nodes: Vec<DVec3>,
    /// Cells, each counter-clockwise.
    pub cells: Vec<Cell>,
}

/// An undirected grid edge `(a, b)` with `a < b`.
pub type Edge = (u32, u32);

impl Grid {
    /// The unique edges of the cells, each `(a, b)` with `a < b`, sorted.
    /// Cost: `O(C log C)`.
    pub fn edges(&self) -> Vec<Edge> {
        let mut edges = Vec::with_capacity(self.cells.len() * 4);
        for cell in &self.cells {
            let v = cell.nodes();
            for k in 0..v.len() {
                let (a, b) = (v[k], v[(k + 1) % v.len()]);
                edges.push((a.min(b), a.max(b)));
            }
        }
        edges.sort_unstable();
        edges.dedup();
        edges
    }

    /// Mean length of the unique edges (0 for a grid with no edges).
    pub fn mean_edge_length(&self) -> f64 {
        let edges = self.edges();
        if edges.is_empty() {
            return 0.0;
        }
        edges
            .iter()
            .map(|&(a, b)| self.nodes[a as usize].distance(self.nodes[b as usize]))
            .sum::<f64>()
            / edges.len() as f64
    }

    /// For each node, whether it lies on the grid's boundary (on an edge used by one cell).
    pub fn boundary_nodes(&self) -> Vec<bool> {
        let mut directed: Vec<(u32, u32)> = Vec::with_capacity(self.cells.len() * 4);
        for cell in &self.cells {
            let v = cell.nodes();
            for k in 0..v.len() {
                let (a, b) = (v[k], v[(k + 1) % v.len()]);
                directed.push((a.min(b), a.max(b)));
            }
        }
        directed.sort_unstable();
        let mut on_boundary = vec![false; self.nodes.len()];
        let mut i = 0;
        while i < directed.len() {
            let mut j = i + 1;
            while j < directed.len() && directed[j] == directed[i] {
                j += 1;
            }
            if j - i == 1 {
                on_boundary[directed[i].0 as usize] = true;
                on_boundary[directed[i].1 as usize] = true;
            }
            i = j;
        }
        // Nodes used by no cell are isolated: count them as boundary so they are never
        // mistaken for interior vertices.
        let mut used = vec![false; self.nodes.len()];
        for cell in &self.cells {
            for &v in cell.nodes() {
                used[v as usize] = true;
            }
        }
        for (b, u) in on_boundary.iter_mut().zip(used) {
            if !u {
                *b = true;
            }
        }
        on_boundary
    }

    /// Checks the structural invariants every stage must keep: every index in range, no cell
    /// repeating a node, every coordinate finite, no edge shared by more than two cells, and
    /// neighbouring cells oriented alike.
    ///
    /// # Errors
    /// A sentence naming the first broken invariant.
    pub fn check_invariants(&self) -> Result<(), String> {
        if let Some(i) = self.nodes.iter().position(|p| !p.is_finite()) {
            return Err(format!("node {i} is not finite"));
        }
        let mut directed = Vec::new();
        for (c, cell) in self.cells.iter().enumerate() {
            let v = cell.nodes();
            for k in 0..v.len() {
                if v[k] as usize >= self.nodes.len() {
                    return Err(format!(
                        "cell {c} names node {} of {}",
                        v[k],
                        self.nodes.len()
                    ));
                }
                for l in k + 1..v.len() {
                    if v[k] == v[l] {
                        return Err(format!("cell {c} repeats node {}", v[k]));
                    }
                }
                directed.push((v[k], v[(k + 1) % v.len()]));
            }
        }
        directed.sort_unstable();
        if let Some(w) = directed.windows(2).find(|w| w[0] == w[1]) {
            return Err(format!(
                "the directed edge {}->{} is used twice: cells overlap or are oriented inconsistently",
                w[0].0, w[0].1
            ));
        }
        Ok(())
    }
}

/// The structured `rows x cols` node matrix of the initial grid (paper section 5.1:
/// `(m+2) x (n+2)`), stored row-major: node `(r, c)` is `positions[r * cols + c]`.
///
/// Row `r` lies on the polyline `l_{m,r}` (rows 0 and `rows-1` on the first pair of boundary
/// sides); column `c` lies on `l_{n,c}` (columns 0 and `cols-1` on the second pair).
/// When `periodic` is true, column `cols-1` is followed by column 0 again (a ringed surface,
/// section 7.1), and the matrix is `(m+2) x n`.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct NodeMatrix {
    /// Number of rows, `m + 2`.
    pub rows: usize,
    /// Number of columns, `n + 2` (or `n` when periodic).
    pub cols: usize,
    /// Whether the columns close into a ring.
    pub periodic: bool,
    /// Positions, `rows * cols`, row-major.
    pub positions: Vec<DVec3>,
}

impl NodeMatrix {
    /// Index of node `(r, c)`.
    #[inline]
    pub fn index(&self, r: usize, c: usize) -> u32 {
        (r * self.cols + c) as u32
    }

    /// Position of node `(r, c)`.
    #[inline]
    pub fn at(&self, r: usize, c: usize) -> DVec3 {
        self.positions[r * self.cols + c]
    }

    /// `(row, column)` of every node, in storage order.
    pub fn coordinates(&self) -> Vec<(u32, u32)> {
        (0..self.rows * self.cols)
            .map(|k| ((k / self.cols) as u32, (k % self.cols) as u32))
            .collect()
    }

    /// Number of cells across a row: `cols - 1`, or `cols` when periodic.
    pub fn cell_cols(&self) -> usize {
        if self.periodic {
            self.cols
        } else {
            self.cols - 1
        }
    }

    /// Column after `c` (wrapping when periodic).
    #[inline]
    pub fn next_col(&self, c: usize) -> usize {
        if self.periodic {
            (c + 1) % self.cols
        } else {
            c + 1
        }
    }

    /// The matrix as a quadrilateral grid: cell `(r, c)` is `(r,c) (r,c+1) (r+1,c+1) (r+1,c)`.
    pub fn quad_grid(&self) -> Grid {
        let mut cells = Vec::with_capacity((self.rows - 1) * self.cell_cols());
        for r in 0..self.rows - 1 {
            for c in 0..self.cell_cols() {
                let c1 = self.next_col(c);
                cells.push(Cell::Quad([
                    self.index(r, c),
                    self.index(r, c1),
                    self.index(r + 1, c1),
                    self.index(r + 1, c),
                ]));
            }
        }
        Grid {
            nodes: self.positions.clone(),
            cells,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn matrix(rows: usize, cols: usize, periodic: bool) -> NodeMatrix {
        let mut positions = Vec::new();
        for r in 0..rows {
            for c in 0..cols {
                positions.push(DVec3::new(c as f64, r as f64, 0.0));
            }
        }
        NodeMatrix {
            rows,
            cols,
            periodic,
            positions,
        }
    }

    #[test]
    fn quad_grid_counts() {
        let g = matrix(4, 5, false).quad_grid();
        assert_eq!(g.cells.len(), 3 * 4);
        assert_eq!(g.edges().len(), 4 * 4 + 3 * 5);
        g.check_invariants().unwrap();
        let b = g.boundary_nodes();
        assert_eq!(b.iter().filter(|&&x| x).count(), 2 * 5 + 2 * 2);
        assert!((g.mean_edge_length() - 1.0).abs() < 1e-15);
    }

    #[test]
    fn periodic_quad_grid_has_no_seam() {
        let g = matrix(3, 6, true).quad_grid();
        assert_eq!(g.cells.len(), 2 * 6);
        g.check_invariants().unwrap();
        let b = g.boundary_nodes();
        // Only the first and last rows are boundary: the ring closes.
        assert_eq!(b.iter().filter(|&&x| x).count(), 12);
    }

    #[test]
    fn invariants_catch_overlap() {
        let mut g = matrix(2, 3, false).quad_grid();
        g.cells.push(g.cells[0]);
        assert!(g.check_invariants().is_err());
    }
}
