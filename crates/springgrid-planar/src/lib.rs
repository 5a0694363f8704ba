//! The planarity stage of springgrid (issue 15, the paper's section 10 future work): after the
//! relaxation (section 5.3), the quads of an M1 or M2 grid are made planar, as flat glass or
//! sheet panels need, balanced against closeness to the surface and against the relaxed
//! grid's regularity.
//!
//! A quad can be planar only where the grid follows a conjugate network of the surface, so on
//! a general doubly curved surface the nodes must leave it a little: [`PlanarReport`] says how
//! planar the quads got ([`quad_planarity`]: diagonal distance over mean diagonal), how far
//! the nodes moved off the surface, and by how much the tolerance was missed, if it was.
#![forbid(unsafe_code)]

mod options;
mod planarity;
mod planarize;
mod sliding;

pub use options::{PlanarOptions, PlanarSolver, PlanarWeights};
pub use planarity::{PlanaritySummary, cell_planarity, quad_planarity};
pub use planarize::{PlanarError, PlanarReport, planarize};
pub use sliding::{
    FAIRNESS, GUARD_MEAN_Q, GUARD_MIN_Q, PLANE_START, SHAPE, SLIDING_AUTO_MAX_NODES,
    SLIDING_MAX_NODES, SURFACE,
};
