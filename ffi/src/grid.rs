//! The grid handle: nodes and cells (triangles and quads), with the grid lines and matrix
//! positions when the grid came from node connection.

use springgrid::{Cell, Grid};

use crate::boundary::{Error, Result, ffi_boundary, sg_status};
use crate::ptr::{self, Out};

/// The padding of a triangle in a 4-wide cell array, and "no node" wherever an index is
/// optional (`UINT32_MAX`).
pub const SG_NO_NODE: u32 = u32::MAX;

/// A grid (opaque): nodes joined into triangles and quads, and, for a grid made by
/// `sg_connect`, the grid lines through its interior nodes (used by the fairness springs of
/// `sg_relax`) and each node's matrix row and column. Immutable after creation; shareable
/// across threads. Free with `sg_grid_free`.
#[derive(Debug, Clone)]
pub struct sg_grid {
    pub(crate) grid: Grid,
    pub(crate) lines: Vec<[u32; 3]>,
    pub(crate) matrix_node: Vec<(u32, u32)>,
}

/// Builds a grid from arrays.
///
/// `nodes` holds `3 * node_count` doubles. `cells` holds `4 * cell_count` node indices, four
/// per cell, counter-clockwise; a triangle has `SG_NO_NODE` as its fourth entry. `lines` holds
/// `3 * line_count` indices `a v b`, consecutive nodes of one grid line through `v`, for the
/// fairness springs; NULL with `line_count` 0 means none. All arrays are only read during the
/// call. On success `*out` receives a grid the caller frees with `sg_grid_free`.
///
/// Returns `SG_NULL_POINTER` for a NULL `nodes`, `cells` or `out` (even with a zero count),
/// or a NULL `lines` with a non-zero `line_count`; `SG_INVALID_ARGUMENT` for a NaN or infinite
/// coordinate, an index out of range, `SG_NO_NODE` in the first three entries of a cell, a
/// count that overflows or `node_count` of `SG_NO_NODE` or more.
#[unsafe(no_mangle)]
pub extern "C" fn sg_grid_new(
    nodes: *const f64,
    node_count: usize,
    cells: *const u32,
    cell_count: usize,
    lines: *const u32,
    line_count: usize,
    out: *mut *mut sg_grid,
) -> sg_status {
    ffi_boundary!({
        let out = Out::new(out, "out")?;
        if node_count >= SG_NO_NODE as usize {
            return Err(Error::invalid(format!(
                "node_count {node_count}: node indices are 32-bit, so at most {} nodes",
                SG_NO_NODE - 1
            )));
        }
        // SAFETY: `3 * node_count` doubles at `nodes` by the caller's contract.
        let points = unsafe { ptr::read_points(nodes, node_count, "nodes")? };
        ptr::finite(&points, "nodes")?;
        let n = ptr::times(cell_count, 4, "cells")?;
        // SAFETY: `4 * cell_count` indices at `cells` by the caller's contract.
        let flat = unsafe { ptr::required(cells, n, "cells")? };
        let in_range = |v: u32| (v as usize) < node_count;
        let mut grid_cells = Vec::with_capacity(cell_count);
        for (c, v) in flat.chunks_exact(4).enumerate() {
            if let Some(&bad) = v[..3].iter().find(|&&v| !in_range(v)) {
                return Err(Error::invalid(format!(
                    "cell {c} names node {bad}, but the grid has {node_count} nodes"
                )));
            }
            grid_cells.push(if v[3] == SG_NO_NODE {
                Cell::Tri([v[0], v[1], v[2]])
            } else if in_range(v[3]) {
                Cell::Quad([v[0], v[1], v[2], v[3]])
            } else {
                return Err(Error::invalid(format!(
                    "cell {c} names node {}, but the grid has {node_count} nodes \
                     (a triangle's fourth entry is SG_NO_NODE)",
                    v[3]
                )));
            });
        }
        let n = ptr::times(line_count, 3, "lines")?;
        // SAFETY: NULL with 0, or `3 * line_count` indices at `lines`, by the caller's contract.
        let flat = unsafe { ptr::optional(lines, n, "lines")? };
        if let Some(bad) = flat.iter().position(|&v| !in_range(v)) {
            return Err(Error::invalid(format!(
                "line {} names node {}, but the grid has {node_count} nodes",
                bad / 3,
                flat[bad]
            )));
        }
        let lines = flat.chunks_exact(3).map(|l| [l[0], l[1], l[2]]).collect();
        ptr::give(
            out,
            sg_grid {
                grid: Grid {
                    nodes: points,
                    cells: grid_cells,
                },
                lines,
                matrix_node: Vec::new(),
            },
        );
        Ok(())
    })
}

/// Number of nodes; 0 for NULL.
#[unsafe(no_mangle)]
pub extern "C" fn sg_grid_node_count(grid: *const sg_grid) -> usize {
    ffi_boundary!(value 0, {
        // SAFETY: NULL or a live handle by the caller's contract.
        unsafe { ptr::handle(grid, "grid") }.map_or(0, |g| g.grid.nodes.len())
    })
}

/// Number of cells; 0 for NULL.
#[unsafe(no_mangle)]
pub extern "C" fn sg_grid_cell_count(grid: *const sg_grid) -> usize {
    ffi_boundary!(value 0, {
        // SAFETY: NULL or a live handle by the caller's contract.
        unsafe { ptr::handle(grid, "grid") }.map_or(0, |g| g.grid.cells.len())
    })
}

/// Number of grid lines (fairness triples); 0 for NULL.
#[unsafe(no_mangle)]
pub extern "C" fn sg_grid_line_count(grid: *const sg_grid) -> usize {
    ffi_boundary!(value 0, {
        // SAFETY: NULL or a live handle by the caller's contract.
        unsafe { ptr::handle(grid, "grid") }.map_or(0, |g| g.lines.len())
    })
}

/// Copies the nodes out, `3 * node_count` doubles (two-call pattern; `len` counts doubles).
///
/// Returns `SG_NULL_POINTER` for a NULL `grid` or `needed`.
#[unsafe(no_mangle)]
pub extern "C" fn sg_grid_nodes(
    grid: *const sg_grid,
    buf: *mut f64,
    len: usize,
    needed: *mut usize,
) -> sg_status {
    ffi_boundary!({
        // SAFETY: a live handle by the caller's contract.
        let g = unsafe { ptr::handle(grid, "grid")? };
        // SAFETY: `buf` writable for `len` doubles by the caller's contract.
        unsafe { ptr::copy_points(&g.grid.nodes, buf, len, needed, "nodes") }
    })
}

/// Copies the cells out, `4 * cell_count` node indices, a triangle padded with `SG_NO_NODE`
/// (two-call pattern; `len` counts indices).
///
/// Returns `SG_NULL_POINTER` for a NULL `grid` or `needed`.
#[unsafe(no_mangle)]
pub extern "C" fn sg_grid_cells(
    grid: *const sg_grid,
    buf: *mut u32,
    len: usize,
    needed: *mut usize,
) -> sg_status {
    ffi_boundary!({
        // SAFETY: a live handle by the caller's contract.
        let g = unsafe { ptr::handle(grid, "grid")? };
        // SAFETY: `buf` writable for `len` indices by the caller's contract.
        unsafe { copy_cells(&g.grid.cells, buf, len, needed) }
    })
}

/// Copies the grid lines out, `3 * line_count` node indices `a v b` (two-call pattern).
///
/// Returns `SG_NULL_POINTER` for a NULL `grid` or `needed`.
#[unsafe(no_mangle)]
pub extern "C" fn sg_grid_lines(
    grid: *const sg_grid,
    buf: *mut u32,
    len: usize,
    needed: *mut usize,
) -> sg_status {
    ffi_boundary!({
        // SAFETY: a live handle by the caller's contract.
        let g = unsafe { ptr::handle(grid, "grid")? };
        // SAFETY: `buf` writable for `len` indices by the caller's contract.
        unsafe { copy_lines(&g.lines, buf, len, needed) }
    })
}

/// Copies each node's node-matrix position out, `2 * node_count` indices `row column`, for a
/// grid made by `sg_connect`, `sg_relax` of such a grid or `sg_grid_result_grid`; a grid made
/// by `sg_grid_new` has none (`*needed` is 0). Two-call pattern.
///
/// Returns `SG_NULL_POINTER` for a NULL `grid` or `needed`.
#[unsafe(no_mangle)]
pub extern "C" fn sg_grid_matrix_nodes(
    grid: *const sg_grid,
    buf: *mut u32,
    len: usize,
    needed: *mut usize,
) -> sg_status {
    ffi_boundary!({
        // SAFETY: a live handle by the caller's contract.
        let g = unsafe { ptr::handle(grid, "grid")? };
        let n = ptr::times(g.matrix_node.len(), 2, "matrix nodes")?;
        // SAFETY: `buf` writable for `len` indices by the caller's contract.
        unsafe {
            ptr::copy_out(buf, len, needed, n, "matrix nodes", |dst| {
                for (d, &(r, c)) in dst.chunks_exact_mut(2).zip(&g.matrix_node) {
                    d.copy_from_slice(&[r, c]);
                }
            })
        }
    })
}

/// Frees a grid. NULL is fine.
#[unsafe(no_mangle)]
pub extern "C" fn sg_grid_free(grid: *mut sg_grid) {
    ffi_boundary!(value(), {
        // SAFETY: NULL or a live handle from this library, freed once, by the caller's contract.
        unsafe { ptr::free(grid) }
    })
}

/// Cells as 4-wide rows padded with [`SG_NO_NODE`], two-call.
///
/// # Safety
/// As [`ptr::copy_out`].
pub(crate) unsafe fn copy_cells(
    cells: &[Cell],
    buf: *mut u32,
    len: usize,
    needed: *mut usize,
) -> Result<()> {
    let n = ptr::times(cells.len(), 4, "cells")?;
    // SAFETY: forwarded contract.
    unsafe {
        ptr::copy_out(buf, len, needed, n, "cells", |dst| {
            for (d, c) in dst.chunks_exact_mut(4).zip(cells) {
                d.copy_from_slice(&match *c {
                    Cell::Tri([a, b, c]) => [a, b, c, SG_NO_NODE],
                    Cell::Quad(q) => q,
                });
            }
        })
    }
}

/// Line triples, two-call.
///
/// # Safety
/// As [`ptr::copy_out`].
pub(crate) unsafe fn copy_lines(
    lines: &[[u32; 3]],
    buf: *mut u32,
    len: usize,
    needed: *mut usize,
) -> Result<()> {
    let n = ptr::times(lines.len(), 3, "lines")?;
    // SAFETY: forwarded contract.
    unsafe {
        ptr::copy_out(buf, len, needed, n, "lines", |dst| {
            for (d, l) in dst.chunks_exact_mut(3).zip(lines) {
                d.copy_from_slice(l);
            }
        })
    }
}
