//! What can go wrong when flattening a surface with LSCM, and how to fix it.

use std::fmt;

/// Why [`crate::lscm`] could not flatten the surface.
///
/// Every variant except [`LscmError::SolverFailed`] is a problem with the input and says how to
/// fix it; `SolverFailed` is springgrid's own fault and should be reported.
#[derive(Debug, Clone, PartialEq)]
pub enum LscmError {
    /// A pin names a vertex that does not exist.
    PinOutOfRange { pin: u32, vertex_count: usize },
    /// Both pins name the same vertex.
    PinsEqual { vertex: u32 },
    /// The two pinned vertices sit (almost) at the same place, so they cannot fix the scale.
    PinsCoincident { pins: [u32; 2], distance: f64 },
    /// A vertex belongs to no triangle, so nothing determines its parameter position.
    IsolatedVertex { vertex: u32 },
    /// The sparse Cholesky factorisation found the system not positive definite: numerically
    /// the mesh is too ill-conditioned (extreme slivers or enormous size ratios).
    IllConditioned { pivot: usize },
    /// The sparse solver failed for a reason that is not the mesh's fault (index overflow,
    /// out of memory, or a bug in the assembly).
    SolverFailed { detail: String },
    /// The solution contains NaN or infinity at this vertex.
    NonFiniteResult { vertex: u32 },
    /// Some parameter-plane triangles are flipped or collapsed: the map is not bijective.
    FlippedTriangles { count: usize, first: usize },
    /// The ring map needs a mesh with exactly two boundary loops.
    NotARing { loops: usize },
    /// Two boundary loops, but not an annulus (a handle or more: Euler characteristic not 0).
    NotAnAnnulus { euler: i64 },
}

impl fmt::Display for LscmError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Self::PinOutOfRange { pin, vertex_count } => write!(
                f,
                "LSCM pin {pin} does not exist (the mesh has {vertex_count} vertices): \
                 pin two vertex indices below {vertex_count}, or leave the pins unset to choose them automatically"
            ),
            Self::PinsEqual { vertex } => write!(
                f,
                "both LSCM pins are vertex {vertex}: pin two different vertices, ideally far apart on the boundary"
            ),
            Self::PinsCoincident { pins, distance } => write!(
                f,
                "the LSCM pins {} and {} are only {distance:.3e} apart, so they cannot fix the map's scale: \
                 pin two vertices far apart (or weld the duplicate vertices)",
                pins[0], pins[1]
            ),
            Self::IsolatedVertex { vertex } => write!(
                f,
                "vertex {vertex} belongs to no triangle, so LSCM cannot place it: remove unused vertices from the mesh"
            ),
            Self::IllConditioned { pivot } => write!(
                f,
                "the LSCM system is numerically singular (non-positive pivot {pivot} in the sparse Cholesky \
                 factorisation): the mesh is too ill-conditioned; remesh it more evenly, without slivers"
            ),
            Self::SolverFailed { detail } => write!(
                f,
                "the LSCM sparse solver failed ({detail}): this is a bug in springgrid-lscm (or the machine ran \
                 out of memory); please report it together with the mesh"
            ),
            Self::NonFiniteResult { vertex } => write!(
                f,
                "the LSCM solution is NaN or infinite at vertex {vertex}: the mesh is too ill-conditioned; \
                 remesh it more evenly, without slivers"
            ),
            Self::FlippedTriangles { count, first } => write!(
                f,
                "the LSCM map flips {count} triangle(s) (first: triangle {first}), so it is not one-to-one: \
                 the surface is too far from developable for one free-boundary map; cut it into patches, \
                 remesh it more evenly, or pin other vertices"
            ),
            Self::NotARing { loops } => write!(
                f,
                "a ringed surface has exactly two boundary loops, this mesh has {loops}: \
                 give a ring (annulus) mesh, or grid it as a patch"
            ),
            Self::NotAnAnnulus { euler } => write!(
                f,
                "the surface has two boundary loops but Euler characteristic {euler}, not 0: it is \
                 not an annulus (it has a handle); cut it into simpler pieces"
            ),
        }
    }
}

impl std::error::Error for LscmError {}
