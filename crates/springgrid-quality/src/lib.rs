//! springgrid's grid quality indexes (paper section 8): how regular the cells are and how
//! fluent the grid lines run.
//!
//! - Regularity (section 8.1): each cell's shape quality `q` in `[0, 1]`, Eq. (21) for
//!   triangles and Eq. (22) for quadrilaterals, and over the grid the mean `q̄` (Eq. 23) and the
//!   sample standard deviation `s` (Eq. 24). See `regularity.rs`.
//! - Fluency (section 8.2): at each interior vertex whose valence is the regular valence of
//!   its own cells (6 among triangles, 4 among quadrilaterals, [`regular_valence`]), `σ`
//!   (opposite edges
//!   straight), `τ` (opposite angles equal) and `δ = √(σ² + τ²)` in degrees, Eqs. (25-27), with
//!   the edges taken in cyclic order from the fan of cells around the vertex. See `fan.rs`
//!   and `fluency.rs`.
//! - [`evaluate`] puts both together with edge-length statistics in a [`QualityReport`]
//!   (`report.rs`); [`try_evaluate`] first runs [`validate`].
//!
//! This is the last stage of the pipeline; it reads a [`springgrid_geometry::Grid`] and
//! depends on nothing else.
//!
//! ```
//! use springgrid_geometry::{DVec3, Grid, NodeMatrix};
//! use springgrid_quality::evaluate;
//! // A 3 x 3 node square lattice: four unit squares around one ideal interior vertex.
//! let positions = (0..9).map(|i| DVec3::new((i % 3) as f64, (i / 3) as f64, 0.0)).collect();
//! let grid: Grid = NodeMatrix { rows: 3, cols: 3, periodic: false, positions }.quad_grid();
//! let report = evaluate(&grid);
//! assert_eq!(report.q_mean, Some(1.0));
//! assert_eq!(report.interior_vertices, 1);
//! assert_eq!(report.delta_mean, Some(0.0));
//! ```
#![forbid(unsafe_code)]

mod fan;
mod fluency;
mod regularity;
mod report;
#[cfg(test)]
mod test_meshes;
mod validate;

pub use fluency::{VertexClass, VertexFluency, regular_valence, vertex_fluency};
pub use regularity::{cell_is_folded, cell_q, mean_std, q_qua, q_tri, quad_is_folded};
pub use report::{QualityReport, evaluate, try_evaluate};
pub use validate::{QualityError, validate};
