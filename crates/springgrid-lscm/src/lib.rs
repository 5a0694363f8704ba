//! springgrid's parameterization stage (paper section 5.1): the surface mesh flattened onto
//! the plane by least squares conformal maps (LSCM, Lévy, Petitjean, Ray and Maillot 2002),
//! so that the initial grid can be laid out in the plane and mapped back onto the surface.
//!
//! - [`lscm`] computes the map; [`LscmOptions`] chooses the two pinned vertices.
//! - [`lscm_energy`], [`angle_distortion`], [`signed_areas`] and [`flipped_triangles`] measure
//!   any planar map of a mesh.
//!
//! ```
//! use springgrid_geometry::{DVec3, SurfaceMesh};
//! use springgrid_lscm::{LscmOptions, angle_distortion, lscm};
//!
//! // A 2 x 2 grid of squares, bent along its middle into two planes (a developable fold).
//! let mut positions = Vec::new();
//! for j in 0..3 {
//!     for i in 0..3 {
//!         let x = i as f64;
//!         positions.push(DVec3::new(x.min(1.0), j as f64, (x - 1.0).max(0.0)));
//!     }
//! }
//! let mut triangles = Vec::new();
//! for j in 0..2u32 {
//!     for i in 0..2u32 {
//!         let a = 3 * j + i;
//!         triangles.push([a, a + 1, a + 4]);
//!         triangles.push([a, a + 4, a + 3]);
//!     }
//! }
//! let mesh = SurfaceMesh::new(positions, triangles).unwrap();
//! let param = lscm(&mesh, &LscmOptions::DEFAULT).unwrap();
//! assert_eq!(param.uv.len(), 9);
//! assert!(angle_distortion(&mesh, &param.uv).max_abs < 1e-9);
//! ```
#![forbid(unsafe_code)]

mod annulus;
mod distortion;
mod energy;
mod error;
mod frame;
mod lscm;
mod options;
mod orientation;
mod pins;
mod system;
#[cfg(test)]
mod test_meshes;
mod unit_scale;

pub use annulus::annulus_map;
pub use distortion::{AngleDistortion, angle_distortion};
pub use energy::lscm_energy;
pub use error::LscmError;
pub use lscm::{Parameterization, lscm};
pub use options::LscmOptions;
pub use orientation::{flipped_triangles, signed_areas};
pub use pins::{default_pins, validate_pins};

/// Public for tests and benchmarks, but not a promise: may change in any release.
pub mod internals {
    pub use crate::energy::lscm_energy_sparse;
}
