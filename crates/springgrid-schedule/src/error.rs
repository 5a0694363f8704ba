//! What can be wrong with a schedule's input.

use std::fmt;

/// Why [`crate::schedule`] refused its input.
#[derive(Debug, Clone, PartialEq)]
pub enum ScheduleError {
    /// A cell names a node the grid does not have. How to fix: pass a grid whose cells index
    /// its nodes (`Grid::check_invariants` finds the first bad cell).
    NodeOutOfRange {
        /// The cell.
        cell: usize,
        /// The node it names.
        node: u32,
        /// The number of nodes.
        node_count: usize,
    },
    /// A node has a NaN or infinite coordinate. How to fix: pass finite coordinates.
    NonFiniteNode {
        /// The node.
        node: usize,
    },
    /// A tolerance is negative, NaN or infinite. How to fix: pass finite tolerances `>= 0`.
    BadTolerance {
        /// The value given.
        value: f64,
    },
    /// A histogram was asked for with no bins or more than
    /// [`crate::ScheduleOptions::MAX_BINS`]. How to fix: ask for `1..=MAX_BINS`.
    BadBins {
        /// Which histogram ("length" or "angle").
        which: &'static str,
        /// The number asked for.
        bins: usize,
    },
}

impl fmt::Display for ScheduleError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Self::NodeOutOfRange {
                cell,
                node,
                node_count,
            } => write!(
                f,
                "cell {cell} names node {node}, but the grid has {node_count} nodes"
            ),
            Self::NonFiniteNode { node } => {
                write!(f, "node {node} has a NaN or infinite coordinate")
            }
            Self::BadTolerance { value } => write!(
                f,
                "the length tolerance {value} is not a finite number >= 0 (model units)"
            ),
            Self::BadBins { which, bins } => write!(
                f,
                "the {which} histogram cannot have {bins} bins: give 1 to {}",
                crate::ScheduleOptions::MAX_BINS
            ),
        }
    }
}

impl std::error::Error for ScheduleError {}
