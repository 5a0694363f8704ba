//! The whole-grid quality report (paper section 8): per-cell `q`, per-vertex `δ`, their
//! statistics, and edge-length statistics.

use std::fmt;

use serde::{Deserialize, Serialize};
use springgrid_geometry::{Cell, Grid, tolerance};

use crate::fan::vertex_fans;
use crate::fluency::{VertexClass, VertexFluency, grid_fluency};
use crate::regularity::{cell_is_folded, cell_q, corners, mean_std};
use crate::validate::{QualityError, validate};

/// Quality indexes of a grid (paper section 8).
///
/// Statistics that have no samples (no cells, no edges, no regular interior vertex) are `None`
/// rather than NaN, so the report serializes to JSON (`null`) without loss.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct QualityReport {
    /// `#N`, the number of nodes.
    pub node_count: usize,
    /// `#C`, the number of cells (the `N` of Eqs. 23-24).
    pub cell_count: usize,
    /// Number of triangular cells.
    pub triangle_count: usize,
    /// Number of quadrilateral cells.
    pub quad_count: usize,
    /// Number of cells naming a missing or non-finite node (scored `q = 0`). Always 0 for a grid
    /// that passes [`crate::validate`].
    pub invalid_cells: usize,
    /// Number of quadrilaterals that are non-convex, self-intersecting or folded
    /// ([`crate::cell_is_folded`]); Eq. (22) does not penalise them, so check this too.
    pub folded_quads: usize,

    /// `q` of each cell, Eq. (20), in `grid.cells` order, dimensionless in `[0, 1]`.
    pub cell_q: Vec<f64>,
    /// `q̄`, Eq. (23), over all cells. Larger is more regular.
    pub q_mean: Option<f64>,
    /// `s`, Eq. (24), sample standard deviation (`N − 1`) of `q`; 0 for one cell.
    pub q_std: Option<f64>,
    /// Smallest `q`.
    pub q_min: Option<f64>,
    /// Largest `q`.
    pub q_max: Option<f64>,

    /// Class of each node, in `grid.nodes` order.
    pub vertex_class: Vec<VertexClass>,
    /// Fluency of each node, Eqs. (25-27), in `grid.nodes` order: `Some` exactly for the
    /// [`VertexClass::Regular`] nodes (interior, with the valence of their own cells,
    /// [`crate::regular_valence`]), `None` for every other class.
    pub vertex_fluency: Vec<Option<VertexFluency>>,
    /// Nodes whose fan of cells closes ([`VertexClass::is_interior`]).
    pub interior_vertices: usize,
    /// Interior vertices with their regular valence and a fluency index.
    pub regular_vertices: usize,
    /// Interior vertices whose valence is not the [`crate::regular_valence`] of their own cells
    /// (a valence-4 vertex among triangles: [`VertexClass::Singular`]).
    pub singular_vertices: usize,
    /// Nodes on the boundary or on a hole ([`VertexClass::Boundary`]).
    pub boundary_vertices: usize,
    /// Nodes that cannot be evaluated: [`VertexClass::NonManifold`] and
    /// [`VertexClass::Degenerate`].
    pub non_evaluable_vertices: usize,
    /// Nodes no cell uses ([`VertexClass::Isolated`]).
    pub isolated_nodes: usize,
    /// Mean `δ` over the regular interior vertices, degrees. Smaller is more fluent.
    pub delta_mean: Option<f64>,
    /// Largest `δ` over the regular interior vertices, degrees.
    pub delta_max: Option<f64>,

    /// Number of unique edges (self-loops of cells that repeat a node are not edges).
    pub edge_count: usize,
    /// Mean length of the unique edges, model units.
    pub edge_length_mean: Option<f64>,
    /// Sample standard deviation (`N − 1`, as Eq. 24) of the unique edge lengths, model units.
    pub edge_length_std: Option<f64>,
    /// Shortest unique edge, model units.
    pub edge_length_min: Option<f64>,
    /// Longest unique edge, model units.
    pub edge_length_max: Option<f64>,
}

impl QualityReport {
    /// The report of the grid scaled by `factor`, a power of two, from this one: the lengths
    /// scale, `q` and `δ` do not. For a power of two the scaled grid's [`evaluate`] gives
    /// these very bits (every product, sum and square root of its evaluation scales exactly),
    /// at none of its cost.
    ///
    /// ```
    /// use springgrid_geometry::{Cell, DVec3, Grid};
    /// use springgrid_quality::evaluate;
    /// let g = Grid {
    ///     nodes: vec![DVec3::ZERO, DVec3::X, DVec3::new(1.3, 0.9, 0.2), DVec3::new(0.1, 1.1, 0.0)],
    ///     cells: vec![Cell::Tri([0, 1, 2]), Cell::Tri([0, 2, 3])],
    /// };
    /// let mut scaled = g.clone();
    /// scaled.nodes.iter_mut().for_each(|p| *p *= 8.0);
    /// let mut r = evaluate(&g);
    /// r.scale_lengths(8.0);
    /// assert_eq!(r, evaluate(&scaled));
    /// ```
    pub fn scale_lengths(&mut self, factor: f64) {
        for x in [
            &mut self.edge_length_mean,
            &mut self.edge_length_std,
            &mut self.edge_length_min,
            &mut self.edge_length_max,
        ]
        .into_iter()
        .flatten()
        {
            *x *= factor;
        }
    }
}

/// Evaluates every quality index of `grid`.
///
/// The grid may be triangular, quadrilateral or mixed, structured or not, with boundaries,
/// holes, isolated nodes and non-manifold spots; cells are expected counter-clockwise but a
/// flipped cell does not disturb the fluency index. Never panics, and never produces NaN:
/// - a cell naming a missing or non-finite node scores `q = 0`, contributes no edge, and makes
///   the valid nodes it names [`VertexClass::NonManifold`] (counted in
///   [`QualityReport::invalid_cells`]; use [`try_evaluate`] to reject such grids instead);
/// - a cell repeating a node is degenerate (`q = 0`) and makes its nodes non-manifold;
/// - a vertex whose fan cannot be chained into one cycle is not evaluable, not an error.
///
/// # Runtime
/// `O(C log C + N)` for `C` cells and `N` nodes (sorting the edges dominates); well under
/// a tenth of a second for 100k cells in a release build.
///
/// ```
/// use springgrid_geometry::{Cell, DVec3, Grid};
/// use springgrid_quality::evaluate;
/// // A unit square split into two right isosceles triangles: q = √3/2 each.
/// let grid = Grid {
///     nodes: vec![DVec3::ZERO, DVec3::X, DVec3::new(1.0, 1.0, 0.0), DVec3::Y],
///     cells: vec![Cell::Tri([0, 1, 2]), Cell::Tri([0, 2, 3])],
/// };
/// let report = evaluate(&grid);
/// assert!((report.q_mean.unwrap() - 3f64.sqrt() / 2.0).abs() < 1e-12);
/// assert_eq!(report.q_std, Some(0.0));
/// assert_eq!(report.interior_vertices, 0);
/// assert_eq!(report.delta_mean, None);
/// ```
pub fn evaluate(grid: &Grid) -> QualityReport {
    // q and δ are dimensionless, but their squared lengths and cross products overflow above
    // about 1e154 and underflow below 1e-154 (a grid at 1.8e155 had an infinite mean edge
    // length). Such a grid is evaluated as its copy scaled by a power of two, which is exact,
    // and only the lengths are scaled back.
    if let Some(factor) = unit_factor(grid) {
        let scaled = Grid {
            nodes: grid.nodes.iter().map(|&p| p * factor).collect(),
            cells: grid.cells.clone(),
        };
        let mut r = evaluate_as_is(&scaled);
        r.scale_lengths(1.0 / factor);
        return r;
    }
    evaluate_as_is(grid)
}

/// Largest binary exponent of the coordinates evaluated as they are: `2^±100 ≈ 1e±30`.
const EXPONENT_EVALUATED_AS_IS: i32 = 100;

/// The power of two with an even exponent that brings the largest finite coordinate into
/// `[1, 4)`, when that coordinate is beyond `2^±`[`EXPONENT_EVALUATED_AS_IS`]; else `None`.
fn unit_factor(grid: &Grid) -> Option<f64> {
    let e = springgrid_geometry::largest_exponent(&grid.nodes)?;
    if e.abs() <= EXPONENT_EVALUATED_AS_IS {
        return None;
    }
    Some(springgrid_geometry::power_of_two(-(e - e.rem_euclid(2))))
}

/// [`evaluate`] on coordinates of ordinary size.
fn evaluate_as_is(grid: &Grid) -> QualityReport {
    let cell_count = grid.cells.len();
    let triangle_count = grid
        .cells
        .iter()
        .filter(|c| matches!(c, Cell::Tri(_)))
        .count();
    let invalid_cells = grid
        .cells
        .iter()
        .filter(|c| corners(grid, c).is_none())
        .count();
    let folded_quads = grid
        .cells
        .iter()
        .filter(|c| matches!(c, Cell::Quad(_)) && cell_is_folded(grid, c))
        .count();

    // Eqs. (20-24)
    let q: Vec<f64> = grid.cells.iter().map(|c| cell_q(grid, c)).collect();
    let (q_mean, q_std) = mean_std(&q).unzip();

    let lengths = edge_lengths(grid);
    let (edge_length_mean, edge_length_std) = mean_std(&lengths).unzip();

    // Eqs. (25-27)
    let min_edge = tolerance::COINCIDENT_RELATIVE * edge_length_mean.unwrap_or(0.0);
    let fans = vertex_fans(grid);
    let (vertex_class, vertex_fluency) = grid_fluency(grid, &fans, min_edge);
    let deltas: Vec<f64> = vertex_fluency.iter().flatten().map(|f| f.delta).collect();
    let count = |pred: fn(&VertexClass) -> bool| vertex_class.iter().filter(|c| pred(c)).count();

    QualityReport {
        node_count: grid.nodes.len(),
        cell_count,
        triangle_count,
        quad_count: cell_count - triangle_count,
        invalid_cells,
        folded_quads,
        q_mean,
        q_std,
        q_min: min(&q),
        q_max: max(&q),
        cell_q: q,
        interior_vertices: count(VertexClass::is_interior),
        regular_vertices: deltas.len(),
        singular_vertices: count(|c| matches!(c, VertexClass::Singular { .. })),
        boundary_vertices: count(|c| matches!(c, VertexClass::Boundary)),
        non_evaluable_vertices: count(|c| {
            matches!(c, VertexClass::NonManifold | VertexClass::Degenerate { .. })
        }),
        isolated_nodes: count(|c| matches!(c, VertexClass::Isolated)),
        delta_mean: mean_std(&deltas).map(|(m, _)| m),
        delta_max: max(&deltas),
        vertex_class,
        vertex_fluency,
        edge_count: lengths.len(),
        edge_length_mean,
        edge_length_std,
        edge_length_min: min(&lengths),
        edge_length_max: max(&lengths),
    }
}

/// [`evaluate`], after [`validate`]: rejects a grid with a cell naming a missing node or a
/// non-finite node instead of scoring around it.
///
/// # Errors
/// The [`QualityError`] from [`validate`]; nothing is evaluated then.
///
/// # Runtime
/// As [`evaluate`].
pub fn try_evaluate(grid: &Grid) -> Result<QualityReport, QualityError> {
    validate(grid)?;
    Ok(evaluate(grid))
}

/// Lengths of the unique edges of the cells with usable corners, in edge order. `O(C log C)`.
fn edge_lengths(grid: &Grid) -> Vec<f64> {
    let mut edges = Vec::with_capacity(grid.cells.len() * 4);
    for cell in grid.cells.iter().filter(|c| corners(grid, c).is_some()) {
        let v = cell.nodes();
        for k in 0..v.len() {
            let (a, b) = (v[k], v[(k + 1) % v.len()]);
            if a != b {
                edges.push((a.min(b), a.max(b)));
            }
        }
    }
    edges.sort_unstable();
    edges.dedup();
    edges
        .iter()
        .map(|&(a, b)| grid.nodes[a as usize].distance(grid.nodes[b as usize]))
        .collect()
}

fn min(x: &[f64]) -> Option<f64> {
    x.iter().copied().reduce(f64::min)
}

fn max(x: &[f64]) -> Option<f64> {
    x.iter().copied().reduce(f64::max)
}

impl fmt::Display for QualityReport {
    /// A small aligned table, as the CLI prints it. Missing statistics print as `-`.
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        fn opt(x: Option<f64>, digits: usize) -> String {
            x.map_or_else(|| "-".to_owned(), |v| format!("{v:.digits$}"))
        }
        let rows = [
            (
                "cells",
                format!(
                    "{} ({} tri, {} quad)",
                    self.cell_count, self.triangle_count, self.quad_count
                ),
            ),
            ("mean q (Eq. 23)", opt(self.q_mean, 4)),
            ("s of q (Eq. 24)", opt(self.q_std, 4)),
            ("min q", opt(self.q_min, 4)),
            ("mean delta (deg)", opt(self.delta_mean, 2)),
            ("max delta (deg)", opt(self.delta_max, 2)),
            ("mean edge length", opt(self.edge_length_mean, 4)),
            (
                "singular vertices",
                format!(
                    "{} of {} interior",
                    self.singular_vertices, self.interior_vertices
                ),
            ),
        ];
        let width = rows
            .iter()
            .map(|(_, v)| v.chars().count())
            .max()
            .unwrap_or(0);
        for (name, value) in rows {
            writeln!(f, "{name:<18} {value:>width$}")?;
        }
        if self.non_evaluable_vertices > 0 || self.invalid_cells > 0 || self.folded_quads > 0 {
            writeln!(
                f,
                "note: {} non-evaluable vertices, {} invalid cells, {} folded quads",
                self.non_evaluable_vertices, self.invalid_cells, self.folded_quads
            )?;
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests;
