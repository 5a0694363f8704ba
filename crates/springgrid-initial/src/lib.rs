//! The initial structured grid of the spring net-like method (paper section 5.1): from the
//! surface mesh and its LSCM parameterization to an `(m + 2) x (n + 2)` node matrix.
#![forbid(unsafe_code)]

mod conformal_lattice;
mod global_search_reference;
mod initial_grid;
mod line_samples;
mod point_location;
mod ring_grid;
mod side_curve;
mod three_patch;
mod triangle_lattice;

pub use conformal_lattice::{
    ConformalLattice, LatticeCells, boundary_alignment, cone_fit, cone_lattice, conformal_lattice,
    lattice_symmetry, mean_map_scale, signed_map_area,
};
pub use initial_grid::{
    InitialGrid, InitialGridError, InitialGridOptions, LinePair, LineShape, initial_grid,
    initial_grid_with_progress,
};
pub use point_location::Walker;
pub use point_location::{Location, PlanarLocator};
pub use ring_grid::{
    LoopDivision, RingGrid, RingGridOptions, RowSpacing, ring_grid, ring_grid_with_progress,
};
pub use three_patch::{diagrid, three_patch_grid, three_patch_grid_with_progress};
pub use triangle_lattice::{TriangleLattice, triangle_lattice, triangle_lattice_with_progress};

/// Not a promise: entry points kept for the crate's tests and benchmarks.
pub mod internals {
    pub use crate::global_search_reference::initial_grid_by_global_search;
}
