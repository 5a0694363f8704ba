//! springgrid's member and node schedule: what a fabricator prices from a finished grid.
//!
//! A stage after quality (paper section 8), reading only a [`springgrid_geometry::Grid`]:
//!
//! - members (the unique cell edges): each length, their [`Stats`] (min, mean, max,
//!   coefficient of variation) and [`Histogram`], and the number of distinct lengths at each
//!   fabrication tolerance ([`LengthGroups`]: greedy clustering of the sorted lengths into
//!   groups no wider than the tolerance; 1 mm and 5 mm by default);
//! - nodes: each valence and the angles between consecutive members (the cells' corner
//!   angles, `node_angles.rs`), the smallest per node, and their distribution;
//! - cells: each area and, for a quad, its planarity (the distance between its diagonals over
//!   their mean length, `cell_shape.rs`).
//!
//! [`schedule`] computes all of it in `O(E log E + C)`; nothing is cached in the grid.
//!
//! ```
//! use springgrid_geometry::{Cell, DVec3, Grid};
//! use springgrid_schedule::{ScheduleOptions, schedule};
//! // A regular triangle of side 2: three members of length 2, three 60° corners.
//! let h = 3f64.sqrt();
//! let grid = Grid {
//!     nodes: vec![DVec3::ZERO, DVec3::new(2.0, 0.0, 0.0), DVec3::new(1.0, h, 0.0)],
//!     cells: vec![Cell::Tri([0, 1, 2])],
//! };
//! let s = schedule(&grid, &ScheduleOptions::DEFAULT).unwrap();
//! assert!(s.member_length.iter().all(|l| (l - 2.0).abs() < 1e-15));
//! assert_eq!(s.length_groups[0].count(), 1);
//! assert!((s.angle.min.unwrap() - 60.0).abs() < 1e-12);
//! assert!((s.total_area - h).abs() < 1e-15);
//! ```
#![forbid(unsafe_code)]

mod cell_shape;
mod error;
mod length_groups;
mod node_angles;
mod options;
mod schedule;
mod stats;
#[cfg(test)]
mod tests;

pub use cell_shape::{quad_area, quad_planarity, triangle_area};
pub use error::ScheduleError;
pub use length_groups::{LengthGroup, LengthGroups};
pub use node_angles::corner_angles;
pub use options::ScheduleOptions;
pub use schedule::{Schedule, schedule, validate};
pub use stats::{Histogram, Stats};
