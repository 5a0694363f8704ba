//! The spring-mass model of the spring net-like method (paper section 4) and its dynamic
//! relaxation (section 5.2).
//!
//! Each grid node is a particle; each grid edge a grid-edge spring (Eq. 3) that evens out the
//! grid size; each cell's edges face-edge springs (Eq. 5) and each quad's diagonals visual
//! springs (Eq. 6) that regularise the cell; constraint springs or strict projections keep the
//! nodes on the surface (Eq. 9), boundary nodes on their curves (Eq. 10) and corners or anchors
//! on their points (Eq. 11); drag (Eq. 12) dissipates the motion. The resultant (Eq. 13) is
//! integrated by the Verlet algorithm.
#![forbid(unsafe_code)]

mod constraints;
mod forces;
mod options;
mod relax;
mod spring_net;

pub use constraints::{Constraints, PointConstraint};
pub use options::{RelaxOptions, SpringCoefficients, Strictness};
pub use relax::{RelaxError, RelaxReport, relax};
pub use spring_net::SpringNet;
