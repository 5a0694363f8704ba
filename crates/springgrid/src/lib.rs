//! springgrid: regular, fluent triangular and quadrilateral grids on free-form surfaces for
//! single-layer grid shells, by the spring net-like method.
//!
//! The pipeline, one crate per stage, data flowing one way:
//!
//! ```text
//! SurfaceMesh ─ lscm ─> uv ─ initial_grid ─> NodeMatrix ─ relax ─> connect ─> Grid ─ relax ─> evaluate
//! (geometry)   (lscm)       (initial)                     (relax)  (connect)          (relax)  (quality)
//! ```
//!
//! [`generate`] runs it end to end on a four-sided patch:
//!
//! ```
//! use springgrid::{generate, Example, GridOptions, GridSize, Pattern};
//!
//! let mesh = Example::Patch.mesh(45, 30);
//! let options = GridOptions::DEFAULT.with_size(GridSize::EdgeLength(2.4)).with_pattern(Pattern::M4);
//! let result = generate(&mesh, &options, &mut |_stage, _step, _residual| true).unwrap();
//! assert!(result.quality.q_mean.unwrap() > 0.98);
//! assert_eq!(result.quality.singular_vertices, 0);
//! ```
#![forbid(unsafe_code)]

mod error;
mod examples;
mod frame;
mod inputs;
mod layout;
mod limits;
mod options;
mod pipeline;
mod planar;
mod plane;
mod progress;
mod schedule;
mod stage;
mod warnings;

pub use error::GridError;
pub use examples::Example;
pub use inputs::{Anchor, GridInputs, Trim};
pub use limits::MAX_COUNT;
pub use options::{GridOptions, GridSize, SizeControl, Topology};
pub use pipeline::{
    COUNT_SEARCH_MAX_NODES, GridResult, STEP_LIMIT_RESIDUAL, generate, generate_with,
};
pub use stage::{Resolved, Stage, UniformCone};
pub use warnings::{
    CAPPED_CELL_Q, EDGE_LENGTH_MISMATCH, FLAT_CORNER_DEG, GridWarning, OFF_SURFACE_RELATIVE,
    POOR_CELL_Q, SHARP_CORNER_DEG, WarningKind,
};

pub use springgrid_connect::{self as connection, ConnectOptions, DiagonalPhase, Pattern};
pub use springgrid_filter::{self as filtering, FilterOptions, TrimKind};
pub use springgrid_geometry::{
    self as geometry, Cell, CornerSpec, DVec2, DVec3, Grid, NodeMatrix, SurfaceMesh,
};
pub use springgrid_initial::{self as initial, InitialGridOptions, LinePair, LineShape};
pub use springgrid_lscm::{self as lscm, LscmOptions};
pub use springgrid_planar::{self as planarity, PlanarReport, PlanarSolver, PlanarWeights};
pub use springgrid_quality::{self as quality, QualityReport};
pub use springgrid_relax::{self as relaxation, RelaxOptions, SpringCoefficients, Strictness};
pub use springgrid_schedule::{self as scheduling, Schedule, ScheduleError, ScheduleOptions};
