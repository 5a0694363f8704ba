//! The initial structured grid on its own: the `(m + 2) x (n + 2)` node matrix and the four
//! boundary sides it was built on.

use springgrid::geometry::PatchSides;
use springgrid::initial::{InitialGrid, initial_grid};

use crate::boundary::{Error, ffi_boundary, sg_status};
use crate::lscm::{check_uv_count, read_uv};
use crate::options::sg_initial_grid_options;
use crate::ptr::{self, Out};
use crate::surface::sg_surface;

/// An initial grid (opaque). Immutable after creation; shareable across threads. Free with
/// `sg_initial_grid_free`.
#[derive(Debug)]
pub struct sg_initial_grid {
    grid: InitialGrid,
}

/// Builds the initial grid of paper section 5.1 on `surface` with the parameterization `uv`
/// (`2 * uv_count` doubles, from `sg_parameterization_uv`). `options` may be NULL for the
/// defaults. On success `*out` receives a handle the caller frees with `sg_initial_grid_free`.
///
/// Returns `SG_NULL_POINTER` for a NULL `surface`, `uv` or `out`; `SG_INVALID_ARGUMENT` for
/// `n` or `m` of 0, rho outside (0, 0.2), an unknown line pair (`SG_LINE_PAIR_AUTO` is not
/// accepted here), `uv_count` other than the vertex count, NaN in `uv`, or corners off the
/// boundary; `SG_INVALID_GEOMETRY` when the surface is not a single-loop patch or a line
/// degenerates.
#[unsafe(no_mangle)]
pub extern "C" fn sg_initial_grid_new(
    surface: *const sg_surface,
    uv: *const f64,
    uv_count: usize,
    options: *const sg_initial_grid_options,
    out: *mut *mut sg_initial_grid,
) -> sg_status {
    ffi_boundary!({
        // SAFETY: a live surface by the caller's contract.
        let s = unsafe { ptr::handle(surface, "surface")? };
        let out = Out::new(out, "out")?;
        // Every count and option is checked before `uv` is read.
        if uv.is_null() {
            return Err(Error::null("uv"));
        }
        check_uv_count(s, uv_count)?;
        // SAFETY: NULL or an initialised struct by the caller's contract.
        let options =
            unsafe { ptr::struct_or(options, crate::options::sg_initial_grid_options_default())? };
        let (options, corners) = options.to_rust()?;
        // SAFETY: `2 * uv_count` doubles at `uv` by the caller's contract.
        let uv = unsafe { read_uv(uv, uv_count)? };
        let sides = PatchSides::new(&s.mesh, corners)?;
        let grid = initial_grid(&s.mesh, &uv, &sides, &options)?;
        ptr::give(out, sg_initial_grid { grid });
        Ok(())
    })
}

/// Number of rows of the node matrix, `m + 2`; 0 for NULL.
#[unsafe(no_mangle)]
pub extern "C" fn sg_initial_grid_rows(grid: *const sg_initial_grid) -> usize {
    ffi_boundary!(value 0, {
        // SAFETY: NULL or a live handle by the caller's contract.
        unsafe { ptr::handle(grid, "grid") }.map_or(0, |g| g.grid.nodes.rows)
    })
}

/// Number of columns of the node matrix, `n + 2`; 0 for NULL.
#[unsafe(no_mangle)]
pub extern "C" fn sg_initial_grid_cols(grid: *const sg_initial_grid) -> usize {
    ffi_boundary!(value 0, {
        // SAFETY: NULL or a live handle by the caller's contract.
        unsafe { ptr::handle(grid, "grid") }.map_or(0, |g| g.grid.nodes.cols)
    })
}

/// Copies the node matrix out, row-major, `3 * rows * cols` doubles: node `(r, c)` at
/// `3 * (r * cols + c)` (two-call pattern; `len` counts doubles).
///
/// Returns `SG_NULL_POINTER` for a NULL `grid` or `needed`.
#[unsafe(no_mangle)]
pub extern "C" fn sg_initial_grid_positions(
    grid: *const sg_initial_grid,
    buf: *mut f64,
    len: usize,
    needed: *mut usize,
) -> sg_status {
    ffi_boundary!({
        // SAFETY: a live handle by the caller's contract.
        let g = unsafe { ptr::handle(grid, "grid")? };
        // SAFETY: `buf` writable for `len` doubles by the caller's contract.
        unsafe { ptr::copy_points(&g.grid.nodes.positions, buf, len, needed, "positions") }
    })
}

/// Copies boundary side `side` out as a 3D polyline, `3 * point_count` doubles (two-call
/// pattern). Sides in the matrix's orientation: 0 row 0, 1 the last column, 2 the last row,
/// 3 column 0, each running with increasing column or row; they are the curves to hold the
/// boundary nodes on in `sg_relax`.
///
/// Returns `SG_NULL_POINTER` for a NULL `grid` or `needed`; `SG_INVALID_ARGUMENT` for a
/// `side` above 3.
#[unsafe(no_mangle)]
pub extern "C" fn sg_initial_grid_side(
    grid: *const sg_initial_grid,
    side: u32,
    buf: *mut f64,
    len: usize,
    needed: *mut usize,
) -> sg_status {
    ffi_boundary!({
        // SAFETY: a live handle by the caller's contract.
        let g = unsafe { ptr::handle(grid, "grid")? };
        let curve = g
            .grid
            .sides
            .get(side as usize)
            .ok_or_else(|| Error::invalid(format!("side {side} is not 0, 1, 2 or 3")))?;
        // SAFETY: `buf` writable for `len` doubles by the caller's contract.
        unsafe { ptr::copy_points(curve.points(), buf, len, needed, "side") }
    })
}

/// Frees an initial grid. NULL is fine.
#[unsafe(no_mangle)]
pub extern "C" fn sg_initial_grid_free(grid: *mut sg_initial_grid) {
    ffi_boundary!(value(), {
        // SAFETY: NULL or a live handle from this library, freed once, by the caller's contract.
        unsafe { ptr::free(grid) }
    })
}
