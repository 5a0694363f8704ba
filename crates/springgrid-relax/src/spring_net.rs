//! The spring net of a grid (paper Fig. 12): which springs join which particles.

use springgrid_geometry::{Cell, Grid};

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

    /// The grid edges `(a, b)`, `a < b`, sorted: the order per-edge values follow.
    pub fn edges(&self) -> &[(u32, u32)] {
        &self.edges
    }

    /// Number of fairness lines.
    pub fn line_count(&self) -> usize {
        self.lines.len()
    }
}
