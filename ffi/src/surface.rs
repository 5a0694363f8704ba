//! The surface handle: a validated triangle mesh, from the caller's arrays or a built-in
//! example, with its closest-point index built on first use.

use std::sync::OnceLock;

use springgrid::geometry::{PatchSides, SurfaceIndex};
use springgrid::{CornerSpec, Example, SurfaceMesh};

use crate::boundary::{Error, Result, ffi_boundary, sg_status};
use crate::options::sg_corners;
use crate::ptr::{self, Out};

/// The built-in doubly curved four-sided patch, 60 x 40 m in plan, 9 m rise, twisted.
pub const SG_EXAMPLE_PATCH: u32 = 0;
/// The slender-waist surface of the paper's Fig. 18.
pub const SG_EXAMPLE_WAIST: u32 = 1;
/// The Sun Valley funnel of the paper's section 9.1: a ring (two boundary loops; ABI 2).
pub const SG_EXAMPLE_SUNVALLEY: u32 = 2;
/// A roof with seven boundary curves (paper 7.2, Fig. 22; ABI 2).
pub const SG_EXAMPLE_SEVEN_SIDED: u32 = 3;
/// A dome over a triangular plan: three boundary curves (paper 7.2, Fig. 20; ABI 2). `nv` is
/// ignored: the mesh has `nu` divisions per side; its corners are `SG_NO_NODE`.
pub const SG_EXAMPLE_THREE_SIDED: u32 = 4;

/// Largest `nu` or `nv` of `sg_example_surface`.
pub const SG_EXAMPLE_MAX_RESOLUTION: usize = 2000;

/// A validated surface mesh (opaque). Immutable after creation: one surface may be used by
/// several threads at once. Free with `sg_surface_free`.
#[derive(Debug)]
pub struct sg_surface {
    pub(crate) mesh: SurfaceMesh,
    index: OnceLock<SurfaceIndex>,
}

impl sg_surface {
    pub(crate) fn new(mesh: SurfaceMesh) -> Self {
        Self {
            mesh,
            index: OnceLock::new(),
        }
    }

    /// The closest-point index, built once (thread-safely) on first use.
    pub(crate) fn index(&self) -> &SurfaceIndex {
        self.index.get_or_init(|| SurfaceIndex::new(&self.mesh))
    }
}

/// Facts about a built-in example surface.
#[repr(C)]
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct sg_example_info {
    /// The default mesh resolution `nu` (quads along u; the mesh has `2 nu nv` triangles).
    pub default_nu: usize,
    /// The default mesh resolution `nv`.
    pub default_nv: usize,
    /// The default target edge length, model units (about 2,000 grid nodes).
    pub default_edge_length: f64,
    /// The four corner vertices of the mesh at the resolution asked for, counter-clockwise
    /// from `(u, v) = (0, 0)`; `SG_NO_NODE` for a ring, which has no corners.
    pub corners: [u32; 4],
}

pub(crate) use crate::example::example_from;

/// `(nu, nv)` with 0 meaning the example's default, each checked against the maximum.
pub(crate) fn resolution(example: Example, nu: usize, nv: usize) -> Result<(usize, usize)> {
    let (du, dv) = example.default_resolution();
    let (nu, nv) = (if nu == 0 { du } else { nu }, if nv == 0 { dv } else { nv });
    if nu > SG_EXAMPLE_MAX_RESOLUTION || nv > SG_EXAMPLE_MAX_RESOLUTION {
        return Err(Error::invalid(format!(
            "example resolution {nu} x {nv}: each must be at most {SG_EXAMPLE_MAX_RESOLUTION}"
        )));
    }
    Ok((nu, nv))
}

/// Builds a surface from mesh arrays, validated as `SurfaceMesh::new` does.
///
/// `positions` holds `3 * vertex_count` doubles (`x y z` per vertex, model units);
/// `triangles` holds `3 * triangle_count` 0-based vertex indices, counter-clockwise seen from
/// the surface's outside. Both are only read during the call. On success `*out` receives a new
/// surface the caller frees with `sg_surface_free`.
///
/// Returns `SG_NULL_POINTER` if `positions`, `triangles` or `out` is NULL (even with a zero
/// count); `SG_INVALID_ARGUMENT` if a count times 3 overflows; `SG_INVALID_GEOMETRY`, with the
/// mesh check's message, for an empty mesh, NaN or infinite coordinates, an index out of
/// range, a repeated or degenerate triangle, non-manifold edges or vertices, inconsistent
/// orientation, several components or a closed mesh. On error `*out` is not touched.
#[unsafe(no_mangle)]
pub extern "C" fn sg_surface_new(
    positions: *const f64,
    vertex_count: usize,
    triangles: *const u32,
    triangle_count: usize,
    out: *mut *mut sg_surface,
) -> sg_status {
    ffi_boundary!({
        let out = Out::new(out, "out")?;
        // SAFETY: the caller's contract: `3 * vertex_count` doubles at `positions`.
        let points = unsafe { ptr::read_points(positions, vertex_count, "positions")? };
        let n = ptr::times(triangle_count, 3, "triangles")?;
        // SAFETY: the caller's contract: `3 * triangle_count` indices at `triangles`.
        let flat = unsafe { ptr::required(triangles, n, "triangles")? };
        let tris = flat.chunks_exact(3).map(|t| [t[0], t[1], t[2]]).collect();
        let mesh = SurfaceMesh::new(points, tris)?;
        ptr::give(out, sg_surface::new(mesh));
        Ok(())
    })
}

/// Builds a built-in example surface (`SG_EXAMPLE_PATCH`, `SG_EXAMPLE_WAIST`, the ring
/// `SG_EXAMPLE_SUNVALLEY`, `SG_EXAMPLE_SEVEN_SIDED`, `SG_EXAMPLE_THREE_SIDED`, and the others
/// numbered below `SG_EXAMPLE_COUNT`; a trimmed one gives its untrimmed surface) meshed into
/// `2 nu nv` triangles (the three-sided one: `nu²`); `nu` or `nv` of 0 takes the example's default resolution. The caller
/// frees `*out` with `sg_surface_free`.
///
/// Returns `SG_NULL_POINTER` for a NULL `out`; `SG_INVALID_ARGUMENT` for an unknown example
/// or a resolution above `SG_EXAMPLE_MAX_RESOLUTION`.
#[unsafe(no_mangle)]
pub extern "C" fn sg_example_surface(
    example: u32,
    nu: usize,
    nv: usize,
    out: *mut *mut sg_surface,
) -> sg_status {
    ffi_boundary!({
        let out = Out::new(out, "out")?;
        let example = example_from(example)?;
        let (nu, nv) = resolution(example, nu, nv)?;
        ptr::give(out, sg_surface::new(example.mesh(nu, nv)));
        Ok(())
    })
}

/// Writes the example's default resolution and edge length, and its corner vertices at
/// resolution `nu x nv` (0 for the default), into `*out`.
///
/// Returns `SG_NULL_POINTER` for a NULL `out`; `SG_INVALID_ARGUMENT` as `sg_example_surface`.
#[unsafe(no_mangle)]
pub extern "C" fn sg_example_get_info(
    example: u32,
    nu: usize,
    nv: usize,
    out: *mut sg_example_info,
) -> sg_status {
    ffi_boundary!({
        let out = Out::new(out, "out")?;
        let example = example_from(example)?;
        let (nu, nv) = resolution(example, nu, nv)?;
        let (default_nu, default_nv) = example.default_resolution();
        out.write(sg_example_info {
            default_nu,
            default_nv,
            default_edge_length: example.default_edge_length(),
            corners: if example.is_ring() || example == Example::ThreeSided {
                [crate::grid::SG_NO_NODE; 4]
            } else {
                Example::corner_vertices(nu, nv)
            },
        });
        Ok(())
    })
}

/// Number of vertices of the surface; 0 for NULL.
#[unsafe(no_mangle)]
pub extern "C" fn sg_surface_vertex_count(surface: *const sg_surface) -> usize {
    ffi_boundary!(value 0, {
        // SAFETY: NULL or a live surface, by the caller's contract.
        unsafe { ptr::handle(surface, "surface") }.map_or(0, |s| s.mesh.positions().len())
    })
}

/// Number of triangles of the surface; 0 for NULL.
#[unsafe(no_mangle)]
pub extern "C" fn sg_surface_triangle_count(surface: *const sg_surface) -> usize {
    ffi_boundary!(value 0, {
        // SAFETY: NULL or a live surface, by the caller's contract.
        unsafe { ptr::handle(surface, "surface") }.map_or(0, |s| s.mesh.triangles().len())
    })
}

/// Number of boundary loops of the surface (1 for a four-sided patch); 0 for NULL.
#[unsafe(no_mangle)]
pub extern "C" fn sg_surface_boundary_loop_count(surface: *const sg_surface) -> usize {
    ffi_boundary!(value 0, {
        // SAFETY: NULL or a live surface, by the caller's contract.
        unsafe { ptr::handle(surface, "surface") }.map_or(0, |s| s.mesh.boundary_loops().len())
    })
}

/// Copies the vertex positions out, `3 * vertex_count` doubles (two-call pattern: `len` counts
/// doubles; a NULL `buf` only writes `*needed`; a shorter `buf` gets `SG_BUFFER_TOO_SMALL` and
/// is not written).
///
/// Returns `SG_NULL_POINTER` for a NULL `surface` or `needed`.
#[unsafe(no_mangle)]
pub extern "C" fn sg_surface_positions(
    surface: *const sg_surface,
    buf: *mut f64,
    len: usize,
    needed: *mut usize,
) -> sg_status {
    ffi_boundary!({
        // SAFETY: a live surface by the caller's contract.
        let s = unsafe { ptr::handle(surface, "surface")? };
        // SAFETY: `buf` writable for `len` doubles by the caller's contract.
        unsafe { ptr::copy_points(s.mesh.positions(), buf, len, needed, "positions") }
    })
}

/// Copies the triangles out, `3 * triangle_count` vertex indices (two-call pattern; `len`
/// counts indices).
///
/// Returns `SG_NULL_POINTER` for a NULL `surface` or `needed`.
#[unsafe(no_mangle)]
pub extern "C" fn sg_surface_triangles(
    surface: *const sg_surface,
    buf: *mut u32,
    len: usize,
    needed: *mut usize,
) -> sg_status {
    ffi_boundary!({
        // SAFETY: a live surface by the caller's contract.
        let s = unsafe { ptr::handle(surface, "surface")? };
        let tris = s.mesh.triangles();
        let n = ptr::times(tris.len(), 3, "triangles")?;
        // SAFETY: `buf` writable for `len` indices by the caller's contract.
        unsafe {
            ptr::copy_out(buf, len, needed, n, "triangles", |dst| {
                for (d, t) in dst.chunks_exact_mut(3).zip(tris) {
                    d.copy_from_slice(t);
                }
            })
        }
    })
}

/// Cuts the surface's single boundary loop at the given or detected corners and writes the
/// four corner vertices, in loop order starting with the first given one, to `out_corners`
/// (an array of 4).
/// `corners` may be NULL for detected corners.
///
/// Returns `SG_NULL_POINTER` for a NULL `surface` or `out_corners`; `SG_INVALID_ARGUMENT` for a
/// corner off the boundary or given twice; `SG_INVALID_GEOMETRY` when the surface has not
/// exactly one boundary loop or it is too short.
#[unsafe(no_mangle)]
pub extern "C" fn sg_surface_patch_corners(
    surface: *const sg_surface,
    corners: *const sg_corners,
    out_corners: *mut u32,
) -> sg_status {
    ffi_boundary!({
        // SAFETY: a live surface by the caller's contract.
        let s = unsafe { ptr::handle(surface, "surface")? };
        let out = Out::new(out_corners.cast::<[u32; 4]>(), "out_corners")?;
        // SAFETY: NULL or an initialised struct by the caller's contract.
        let spec: CornerSpec = unsafe { ptr::struct_or(corners, sg_corners::default())? }.into();
        let sides = PatchSides::new(&s.mesh, spec)?;
        out.write(sides.corners);
        Ok(())
    })
}

/// Frees a surface. NULL is fine. The surface must not be used afterwards; results computed
/// from it stay valid (they own their data).
#[unsafe(no_mangle)]
pub extern "C" fn sg_surface_free(surface: *mut sg_surface) {
    ffi_boundary!(value(), {
        // SAFETY: NULL or a live surface from this library, freed once, by the caller's contract.
        unsafe { ptr::free(surface) }
    })
}
