//! The one place where springgrid's tolerances live (COMPAS `tolerance.py`, parry's
//! `DEFAULT_EPSILON`). Kernels take their thresholds from here or from their options struct,
//! never from a literal.

/// Relative area below which a surface triangle counts as degenerate: a triangle is rejected
/// when its area is below `DEGENERATE_AREA_RELATIVE * mean_edge²`.
pub const DEGENERATE_AREA_RELATIVE: f64 = 1e-12;

/// Relative length below which two points count as coincident (times the mesh's mean edge).
pub const COINCIDENT_RELATIVE: f64 = 1e-9;

/// Distance (relative to the grid's mean edge length) within which a node counts as lying on
/// the surface, its curve or its point in [`crate::Grid`] invariant checks.
pub const ON_SURFACE_RELATIVE: f64 = 1e-3;

/// Barycentric slack when deciding whether a parameter-plane point lies in a triangle.
pub const BARYCENTRIC_SLACK: f64 = 1e-9;

/// Signed-area threshold below which a parameter-plane triangle counts as flipped
/// (relative to the mean parameter-triangle area).
pub const FLIP_AREA_RELATIVE: f64 = 1e-12;

/// Turning angle (radians) beyond which a boundary vertex is a curve vertex: a kink where two
/// boundary curves meet (15°).
pub const CURVE_VERTEX_TURN: f64 = 15.0 * std::f64::consts::PI / 180.0;
