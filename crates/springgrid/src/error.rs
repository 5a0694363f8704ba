//! The pipeline's error: which stage refused, and why.

use std::fmt;

use springgrid_connect::ConnectError;
use springgrid_geometry::{SidesError, SurfaceError};
use springgrid_initial::InitialGridError;
use springgrid_lscm::LscmError;
use springgrid_relax::RelaxError;

/// Why [`crate::generate`] produced no grid. Nothing is returned on error: no partial output.
#[derive(Debug, Clone, PartialEq)]
pub enum GridError {
    /// The surface mesh is not valid.
    Surface(SurfaceError),
    /// The boundary cannot be cut into the requested sides.
    Sides(SidesError),
    /// The parameterization failed.
    Lscm(LscmError),
    /// The initial grid cannot be built.
    InitialGrid(InitialGridError),
    /// Relaxation failed.
    Relax(RelaxError),
    /// Node connection failed.
    Connect(ConnectError),
    /// An option is out of range.
    InvalidOptions(String),
    /// A trim curve or an anchor does not fit the surface.
    InvalidInput(String),
    /// The progress callback asked to stop.
    Cancelled,
    /// A stage left a non-finite coordinate. This is springgrid's bug (or a surface so
    /// degenerate that no check caught it): please report it with the surface.
    NonFinite {
        /// The stage whose output was checked.
        stage: crate::Stage,
        /// The first non-finite node.
        node: usize,
        /// How many are non-finite.
        count: usize,
    },
    /// The request would give more nodes than the cap allows (or counts beyond
    /// [`crate::MAX_COUNT`]); refused before anything proportional to it was allocated.
    TooLarge {
        /// The requested edge length, model units (`None`: counts were given).
        edge_length: Option<f64>,
        /// The counts it gives.
        n: usize,
        /// The counts it gives.
        m: usize,
        /// The estimated node count.
        nodes: usize,
        /// The cap ([`crate::GridOptions::max_nodes`]).
        max_nodes: usize,
    },
}

impl fmt::Display for GridError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Self::Surface(e) => write!(f, "invalid surface: {e}"),
            Self::Sides(e) => write!(f, "invalid boundary sides: {e}"),
            Self::Lscm(e) => write!(f, "parameterization failed: {e}"),
            Self::InitialGrid(e) => write!(f, "initial grid failed: {e}"),
            Self::Relax(e) => write!(f, "relaxation failed: {e}"),
            Self::Connect(e) => write!(f, "node connection failed: {e}"),
            Self::InvalidOptions(e) => write!(f, "invalid options: {e}"),
            Self::InvalidInput(e) => write!(f, "invalid input: {e}"),
            Self::Cancelled => write!(f, "cancelled"),
            Self::NonFinite { stage, node, count } => write!(
                f,
                "internal error: the {} stage left {count} non-finite coordinate(s) (node \
                 {node} first); no grid is returned. This is a bug in springgrid: please report \
                 it with the surface",
                stage.name()
            ),
            Self::TooLarge {
                edge_length,
                n,
                m,
                nodes,
                max_nodes,
            } => {
                let (what, fix) = match edge_length {
                    Some(l) => (
                        format!("the edge length {l}"),
                        "choose a larger edge length",
                    ),
                    None => ("the counts".to_string(), "choose smaller counts"),
                };
                if *n > crate::MAX_COUNT || *m > crate::MAX_COUNT {
                    write!(
                        f,
                        "request too large: {what} would give n = {n}, m = {m}: each must be at \
                         most {}; {fix}",
                        crate::MAX_COUNT
                    )
                } else {
                    write!(
                        f,
                        "request too large: {what} would give n = {n}, m = {m}, about {nodes} \
                         nodes (about {:.1} GB and {:.0} s on one core), above the cap of \
                         {max_nodes} nodes: {fix}, or raise the cap with max_nodes \
                         (--max-nodes on the command line)",
                        *nodes as f64 * crate::limits::BYTES_PER_NODE / 1e9,
                        *nodes as f64 * crate::limits::SECONDS_PER_NODE,
                    )
                }
            }
        }
    }
}

impl std::error::Error for GridError {}

macro_rules! from_stage {
    ($($t:ty => $v:ident),*) => {$(
        impl From<$t> for GridError {
            fn from(e: $t) -> Self {
                GridError::$v(e)
            }
        }
    )*};
}

from_stage!(SurfaceError => Surface, SidesError => Sides, LscmError => Lscm,
    RelaxError => Relax, ConnectError => Connect);

impl From<InitialGridError> for GridError {
    fn from(e: InitialGridError) -> Self {
        match e {
            // The progress callback asked to stop inside the sampling loop.
            InitialGridError::Cancelled => GridError::Cancelled,
            e => GridError::InitialGrid(e),
        }
    }
}
