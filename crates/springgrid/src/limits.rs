//! How large a request may be: the counts and the cost per node a size request is checked
//! against before anything proportional to it is allocated.

/// The most lines, polylines or nodes around a size request may give (as for explicit counts).
pub const MAX_COUNT: usize = 5000;

/// Memory per grid node, bytes: measured on the built-in patch from 8k to 32k nodes (peak
/// resident size of the whole `generate` command, output included).
pub(crate) const BYTES_PER_NODE: f64 = 1000.0;
/// Time per grid node, seconds, on one core: measured as above.
pub(crate) const SECONDS_PER_NODE: f64 = 70e-6;
