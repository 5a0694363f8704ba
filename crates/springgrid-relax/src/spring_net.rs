//! The spring net of a grid (paper Fig. 12): which springs join which particles.

use springgrid_geometry::{Cell, Grid};

/// Per node its `(row, column)`, and a ring's column count.
pub(crate) type MatrixNodes = (Vec<(u32, u32)>, Option<u32>);

/// The springs of a grid: one grid-edge spring per unique edge (Eq. 3), the face-edge and
/// visual springs of each cell (Eqs. 5-6), and the fairness springs along grid lines.
#[derive(Debug, Clone, PartialEq)]
pub struct SpringNet {
    pub(crate) edges: Vec<(u32, u32)>,
    pub(crate) cells: Vec<Cell>,
    pub(crate) lines: Vec<[u32; 3]>,
    /// Per-edge slack lengths and coefficients replacing Eq. (2)-(3) (grid size control,
    /// Eqs. 15-17); `None` for the uniform grid-edge springs.
    pub(crate) edge_springs: Option<(Vec<f64>, Vec<f64>)>,
    /// Per cell, the indices into `edges` of its sides in order (`u32::MAX` pads triangles).
    pub(crate) cell_edges: Vec<[u32; 4]>,
    /// Per node, its `(row, column)` in the node matrix the grid came from, and the column
    /// count when the columns close into a ring: what [`Solver::Multilevel`](crate::Solver)
    /// coarsens.
    pub(crate) matrix: Option<MatrixNodes>,
}

impl SpringNet {
    /// The springs of `grid`, without fairness lines.
    pub fn new(grid: &Grid) -> Self {
        let edges = grid.edges();
        let find = |a: u32, b: u32| {
            edges
                .binary_search(&(a.min(b), a.max(b)))
                .map_or(u32::MAX, |i| i as u32)
        };
        let cell_edges = grid
            .cells
            .iter()
            .map(|cell| {
                let v = cell.nodes();
                let mut e = [u32::MAX; 4];
                for k in 0..v.len() {
                    e[k] = find(v[k], v[(k + 1) % v.len()]);
                }
                e
            })
            .collect();
        Self {
            edges,
            cells: grid.cells.clone(),
            lines: Vec::new(),
            edge_springs: None,
            cell_edges,
            matrix: None,
        }
    }

    /// Adds fairness lines: triples `[a, v, b]` where `a - v - b` are consecutive nodes of one
    /// grid line through node `v`.
    pub fn with_lines(mut self, lines: Vec<[u32; 3]>) -> Self {
        self.lines = lines;
        self
    }

    /// Replaces the uniform grid-edge springs by per-edge slack lengths and coefficients, in
    /// the order of [`SpringNet::edges`] (grid size control, paper section 6).
    ///
    /// # Errors
    /// When the lengths do not match the number of edges or a value is not finite and positive.
    pub fn with_edge_springs(mut self, rest: Vec<f64>, k: Vec<f64>) -> Result<Self, String> {
        if rest.len() != self.edges.len() || k.len() != self.edges.len() {
            return Err(format!(
                "{} slack lengths and {} coefficients for {} grid edges",
                rest.len(),
                k.len(),
                self.edges.len()
            ));
        }
        if rest.iter().chain(&k).any(|x| !(x.is_finite() && *x >= 0.0)) {
            return Err(
                "grid-edge slack lengths and coefficients must be finite and non-negative".into(),
            );
        }
        self.edge_springs = Some((rest, k));
        Ok(self)
    }

    /// Names each node's `(row, column)` in the structured node matrix the grid was made
    /// from (paper 5.1; a connected grid's `matrix_node`), and `periodic_cols`, the column count
    /// of a ring's matrix whose last column is followed by the first (section 7.1), or `None`.
    /// [`Solver::Multilevel`](crate::Solver::Multilevel) coarsens these coordinates by two;
    /// without them it runs the paper's Verlet. Nodes may share a coordinate (a split vertex).
    ///
    /// # Errors
    /// When a periodic column is not below `periodic_cols`.
    pub fn with_matrix_nodes(
        mut self,
        nodes: Vec<(u32, u32)>,
        periodic_cols: Option<u32>,
    ) -> Result<Self, String> {
        if let Some(cols) = periodic_cols {
            if let Some(&(r, c)) = nodes.iter().find(|&&(_, c)| c >= cols) {
                return Err(format!(
                    "matrix node ({r}, {c}) lies beyond the ring's {cols} columns"
                ));
            }
        }
        self.matrix = Some((nodes, periodic_cols));
        Ok(self)
    }

    /// The grid edges `(a, b)`, `a < b`, sorted: the order per-edge values follow.
    pub fn edges(&self) -> &[(u32, u32)] {
        &self.edges
    }

    /// Number of fairness lines.
    pub fn line_count(&self) -> usize {
        self.lines.len()
    }
}
