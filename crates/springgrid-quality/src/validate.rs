//! The input check [`crate::try_evaluate`] runs first, also offered on its own.

use std::fmt;

use springgrid_geometry::Grid;

/// Why a grid cannot be evaluated strictly. Every variant is a problem with the input.
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum QualityError {
    /// A cell names a node that does not exist.
    ///
    /// How to fix: the cell list and the node list are out of step (often a 1-based OBJ index
    /// read as 0-based, or nodes removed without renumbering the cells).
    NodeOutOfRange {
        /// Index of the cell in `grid.cells`.
        cell: usize,
        /// The node index it names.
        node: u32,
        /// `grid.nodes.len()`.
        node_count: usize,
    },
    /// A node has a NaN or infinite coordinate.
    ///
    /// How to fix: find where the node was computed (a division by zero upstream) or drop it.
    NonFiniteNode {
        /// Index of the node in `grid.nodes`.
        node: usize,
    },
}

impl fmt::Display for QualityError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Self::NodeOutOfRange {
                cell,
                node,
                node_count,
            } => write!(
                f,
                "cell {cell} names node {node} but the grid has only {node_count} nodes; \
                 renumber the cells to match the node list (0-based)"
            ),
            Self::NonFiniteNode { node } => {
                write!(
                    f,
                    "node {node} has a NaN or infinite coordinate; fix or remove it"
                )
            }
        }
    }
}

impl std::error::Error for QualityError {}

/// Checks that every cell names an existing node and every node is finite. Cost `O(N + C)`.
///
/// Cells that repeat a node, non-manifold spots, boundaries, holes and isolated nodes are all
/// accepted: the indexes handle them (see [`crate::evaluate`]).
///
/// # Errors
/// The first [`QualityError`] found: non-finite nodes first, then cells in order.
pub fn validate(grid: &Grid) -> Result<(), QualityError> {
    if let Some(node) = grid.nodes.iter().position(|p| !p.is_finite()) {
        return Err(QualityError::NonFiniteNode { node });
    }
    let node_count = grid.nodes.len();
    for (cell, c) in grid.cells.iter().enumerate() {
        if let Some(&node) = c.nodes().iter().find(|&&v| v as usize >= node_count) {
            return Err(QualityError::NodeOutOfRange {
                cell,
                node,
                node_count,
            });
        }
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;
    use springgrid_geometry::{Cell, DVec3};

    #[test]
    fn reports_the_first_problem() {
        let mut g = Grid {
            nodes: vec![DVec3::ZERO, DVec3::X, DVec3::Y],
            cells: vec![Cell::Tri([0, 1, 2])],
        };
        assert_eq!(validate(&g), Ok(()));
        g.cells.push(Cell::Quad([0, 1, 2, 3]));
        let e = validate(&g).unwrap_err();
        assert_eq!(
            e,
            QualityError::NodeOutOfRange {
                cell: 1,
                node: 3,
                node_count: 3
            }
        );
        assert!(e.to_string().contains("cell 1 names node 3"));
        g.nodes[1].y = f64::INFINITY;
        assert_eq!(validate(&g), Err(QualityError::NonFiniteNode { node: 1 }));
        // Repeated nodes are fine.
        let g = Grid {
            nodes: vec![DVec3::ZERO, DVec3::X],
            cells: vec![Cell::Tri([0, 0, 1])],
        };
        assert_eq!(validate(&g), Ok(()));
    }
}
