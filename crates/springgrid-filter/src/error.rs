//! Why a grid cannot be filtered.

use springgrid_geometry::DVec2;

/// Why [`crate::validate_trims`] or [`crate::filter`] refused its input.
///
/// Every variant but [`FilterError::Internal`] is a problem with the input, and its
/// `Display` text says how to fix it. Point and segment indices are the caller's, counted in
/// [`crate::TrimLoop::points`].
#[derive(Debug, Clone, PartialEq)]
pub enum FilterError {
    /// A trim loop has fewer than three points.
    TooFewPoints {
        /// Index of the loop in the caller's slice.
        loop_index: usize,
        /// How many points it has.
        points: usize,
    },
    /// A trim loop point has a NaN or infinite coordinate.
    NonFinitePoint {
        /// Index of the loop.
        loop_index: usize,
        /// Index of the point in the loop.
        point_index: usize,
    },
    /// A trim loop encloses no area: its points coincide or lie on one line.
    DegenerateLoop {
        /// Index of the loop.
        loop_index: usize,
    },
    /// Two edges of one trim loop cross or touch.
    SelfCrossing {
        /// Index of the loop.
        loop_index: usize,
        /// The first points of the two edges that meet (edge `i` runs from point `i` to the
        /// next one).
        edges: (usize, usize),
        /// Where they meet, in the parameter plane.
        near: DVec2,
    },
    /// Two trim loops cross or touch.
    LoopsCross {
        /// Index of one loop.
        first: usize,
        /// Index of the other.
        second: usize,
        /// Where they meet, in the parameter plane (in the first loop's frame when the plane
        /// is periodic).
        near: DVec2,
    },
    /// The period is not a finite positive number.
    InvalidPeriod {
        /// The period given.
        period: f64,
    },
    /// The period is so small against the `u` values that unwrapping a cell across it is
    /// meaningless: `|u| / period` reaches 2^52, beyond which `u` cannot tell the copies apart.
    PeriodTooSmall {
        /// The period given.
        period: f64,
        /// The largest `|u|` of the nodes and loop points.
        largest_u: f64,
    },
    /// A trim loop spans a whole period or more in `u`, so it would overlap itself on the
    /// ring.
    ExtentExceedsPeriod {
        /// Index of the loop.
        loop_index: usize,
        /// Its `u`-extent, `max u - min u`.
        extent: f64,
        /// The period.
        period: f64,
    },
    /// `node_uv` does not have one entry per grid node.
    UvCountMismatch {
        /// Number of grid nodes.
        nodes: usize,
        /// Number of `(u, v)` entries.
        uvs: usize,
    },
    /// A node's `(u, v)` has a NaN or infinite coordinate.
    NonFiniteUv {
        /// Index of the node.
        node: usize,
    },
    /// The input grid breaks [`springgrid_geometry::Grid::check_invariants`].
    InvalidGrid {
        /// The invariant checker's sentence.
        reason: String,
    },
    /// An options field is out of its documented range.
    InvalidOption {
        /// The field's name.
        field: &'static str,
        /// Its value.
        value: f64,
        /// What it must be.
        requirement: &'static str,
    },
    /// Every cell was removed: the grid does not reach the kept region.
    NothingLeft {
        /// Number of cells in the input grid.
        cells: usize,
    },
    /// The filtered grid broke an invariant. This is a bug in springgrid-filter; please
    /// report it with the input.
    Internal {
        /// What broke.
        reason: String,
    },
}

impl std::fmt::Display for FilterError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            Self::TooFewPoints { loop_index, points } => write!(
                f,
                "trim loop {loop_index} has {points} point(s) but a loop needs at least 3; \
                 give its corner points in order (repeating the first point at the end is fine)"
            ),
            Self::NonFinitePoint {
                loop_index,
                point_index,
            } => write!(
                f,
                "point {point_index} of trim loop {loop_index} is not finite (NaN or infinite); \
                 check the curve sampling that produced it"
            ),
            Self::DegenerateLoop { loop_index } => write!(
                f,
                "trim loop {loop_index} encloses no area (its points coincide or lie on one line); \
                 drop it or sample its curve more finely"
            ),
            Self::SelfCrossing {
                loop_index,
                edges: (i, j),
                near,
            } => write!(
                f,
                "trim loop {loop_index} crosses itself near ({}, {}), where its edge from point \
                 {i} meets its edge from point {j}; split a figure-eight into two loops or \
                 resample the curve so its polygon stays simple",
                near.x, near.y
            ),
            Self::LoopsCross {
                first,
                second,
                near,
            } => write!(
                f,
                "trim loops {first} and {second} cross or touch near ({}, {}); trim loops must \
                 be disjoint or nested: merge overlapping holes into one loop",
                near.x, near.y
            ),
            Self::InvalidPeriod { period } => write!(
                f,
                "the period {period} is not a finite positive number; pass the surface's \
                 u-period, or None for a plane that does not wrap"
            ),
            Self::PeriodTooSmall { period, largest_u } => write!(
                f,
                "the period {period} is too small for u values up to {largest_u}: the plane \
                 would wrap more than 2^52 times; pass the surface's u-period (in the same \
                 units as node_uv), or None for a plane that does not wrap"
            ),
            Self::ExtentExceedsPeriod {
                loop_index,
                extent,
                period,
            } => write!(
                f,
                "trim loop {loop_index} spans {extent} in u, at least the period {period}, so it \
                 would overlap itself on the ring; a loop around the whole ring is not a trim \
                 loop: trim the surface's v-range instead"
            ),
            Self::UvCountMismatch { nodes, uvs } => write!(
                f,
                "the grid has {nodes} nodes but node_uv has {uvs} entries; give one (u, v) per \
                 grid node, in node order"
            ),
            Self::NonFiniteUv { node } => write!(
                f,
                "the (u, v) of node {node} is not finite (NaN or infinite); check the \
                 parameterization of that node"
            ),
            Self::InvalidGrid { reason } => write!(
                f,
                "the input grid is invalid: {reason}; filter the grid the connection stage \
                 produced, unmodified"
            ),
            Self::InvalidOption {
                field,
                value,
                requirement,
            } => write!(
                f,
                "option {field} is {value} but must be {requirement}; start from \
                 FilterOptions::DEFAULT"
            ),
            Self::NothingLeft { cells } => write!(
                f,
                "all {cells} cells were removed: the grid does not overlap the kept region; \
                 check that the trim loops and node (u, v) are in the same parameter plane and \
                 that an outline is not marked as a hole"
            ),
            Self::Internal { reason } => write!(
                f,
                "springgrid-filter produced an invalid grid ({reason}); this is a bug, please \
                 report it with the input"
            ),
        }
    }
}

impl std::error::Error for FilterError {}

impl FilterError {
    /// The error with its parameter-plane values (points, extents, periods) multiplied by
    /// `factor`: [`crate::filter`] works on a scaled plane and reports in the caller's.
    pub(crate) fn unscaled(self, factor: f64) -> Self {
        match self {
            Self::SelfCrossing {
                loop_index,
                edges,
                near,
            } => Self::SelfCrossing {
                loop_index,
                edges,
                near: near * factor,
            },
            Self::LoopsCross {
                first,
                second,
                near,
            } => Self::LoopsCross {
                first,
                second,
                near: near * factor,
            },
            Self::InvalidPeriod { period } => Self::InvalidPeriod {
                period: period * factor,
            },
            Self::PeriodTooSmall { period, largest_u } => Self::PeriodTooSmall {
                period: period * factor,
                largest_u: largest_u * factor,
            },
            Self::ExtentExceedsPeriod {
                loop_index,
                extent,
                period,
            } => Self::ExtentExceedsPeriod {
                loop_index,
                extent: extent * factor,
                period: period * factor,
            },
            e => e,
        }
    }
}
