//! springgrid's shared geometry: the validated surface mesh and its boundary sides, the
//! node matrix and the grid, polylines, closest-point queries and the tolerance constants.
//!
//! Every later stage of the pipeline (LSCM, initial grid, relaxation, connection, quality)
//! speaks in these types.
#![forbid(unsafe_code)]

mod annulus_map;
mod boundary;
mod closest_point;
mod grid;
mod polyline;
mod surface_mesh;
pub mod tolerance;
mod unit_scale;

pub use annulus_map::{AnnulusMap, unwrap_near};
pub use boundary::{CornerSpec, PatchSides, SidesError, curve_vertices};
pub use closest_point::{SurfaceIndex, SurfacePoint, closest_on_triangle};
pub use glam::{DVec2, DVec3};
pub use grid::{Cell, Edge, Grid, NodeMatrix};
pub use polyline::{Polyline, closest_on_segment, divide_segment_2d};
pub use surface_mesh::{NO_NEIGHBOUR, SurfaceError, SurfaceMesh, triangle_area};
pub use unit_scale::{largest_exponent, power_of_two};
