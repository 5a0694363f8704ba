//! The filtering kernel (paper 7.3-7.4, Eqs. 18-19) on its own: a grid cut down by trim loops
//! in the surface's parameter plane.

use springgrid::DVec2;
use springgrid::filtering::{Filtered, TrimLoop, filter};

use crate::boundary::{Error, ffi_boundary, sg_status};
use crate::grid::{SG_NO_NODE, sg_grid};
use crate::loops::{check_total, split_loops};
use crate::options::sg_filter_options;
use crate::ptr::{self, Out};

/// What `sg_filter` produced (opaque, ABI 2): the filtered grid and, per node, where it came
/// from and which trim loop holds it. Immutable; shareable across threads. Free with
/// `sg_filter_result_free`.
#[derive(Debug)]
pub struct sg_filter_result {
    grid: sg_grid,
    filtered: Filtered,
}

/// Filters `grid` against trim loops in the parameter plane (ABI 2).
///
/// `node_uv` holds `2 * node_count` doubles, each node's parameter-plane point (`node_count`
/// must equal the grid's). The loops are `loop_count` closed polygons in the same plane:
/// `loop_points` holds `2 * loop_point_count` doubles, loop after loop, `loop_sizes[i]` points
/// each (at least 3, summing to `loop_point_count`); `loop_kinds[i]` is `SG_TRIM_HOLE` or
/// `SG_TRIM_OUTLINE` (NULL: all holes). `period` is the period of `u` for a ring's cylinder
/// plane, or 0 for none. `options` may be NULL for the paper's thresholds. Each quad follows
/// Eq. (18), each triangle Eq. (19); ears and two-triangle corners left on the new boundary are
/// cleaned up. The grid's lines and matrix nodes are carried over. On success `*out` receives
/// a result the caller frees with `sg_filter_result_free`.
///
/// No loops (`loop_count` and `loop_point_count` 0, the arrays NULL) keeps every cell.
///
/// Returns `SG_NULL_POINTER` for a NULL `grid`, `node_uv` or `out`, or a NULL `loop_points` or
/// `loop_sizes` with a non-zero count; `SG_INVALID_ARGUMENT` for counts that do not match, NaN or infinite
/// values, a loop of fewer than 3 points, an unknown kind, a negative or non-finite period,
/// or bad options; `SG_INVALID_GEOMETRY` for loops that cross themselves or each other, or
/// that leave no cell. On error `*out` is not touched.
#[unsafe(no_mangle)]
pub extern "C" fn sg_filter(
    grid: *const sg_grid,
    node_uv: *const f64,
    node_count: usize,
    loop_points: *const f64,
    loop_point_count: usize,
    loop_sizes: *const u32,
    loop_kinds: *const u32,
    loop_count: usize,
    period: f64,
    options: *const sg_filter_options,
    out: *mut *mut sg_filter_result,
) -> sg_status {
    ffi_boundary!({
        // SAFETY: a live handle by the caller's contract.
        let g = unsafe { ptr::handle(grid, "grid")? };
        let out = Out::new(out, "out")?;
        if node_count != g.grid.nodes.len() {
            return Err(Error::invalid(format!(
                "node_count {node_count}, but the grid has {} nodes",
                g.grid.nodes.len()
            )));
        }
        let n = ptr::times(node_count, 2, "node_uv")?;
        // SAFETY: `2 * node_count` doubles at `node_uv` by the caller's contract.
        let flat = unsafe { ptr::required(node_uv, n, "node_uv")? };
        let uv = plane_points(flat, "node_uv")?;
        if loop_point_count > 0 && loop_points.is_null() {
            return Err(Error::null("loop_points"));
        }
        // SAFETY: NULL with 0, or `loop_count` sizes at `loop_sizes`, by the caller's contract.
        let sizes = unsafe { ptr::optional(loop_sizes, loop_count, "loop_sizes")? };
        // The sizes must add up before the points are read.
        check_total(sizes, loop_point_count, "loop_point_count")?;
        let n = ptr::times(loop_point_count, 2, "loop_points")?;
        // SAFETY: NULL with 0, or `2 * loop_point_count` doubles at `loop_points`, by the
        // caller's contract.
        let flat = unsafe { ptr::optional(loop_points, n, "loop_points")? };
        let points = plane_points(flat, "loop_points")?;
        // SAFETY: NULL, or `loop_count` kinds at `loop_kinds`, by the caller's contract.
        let kinds = unsafe {
            ptr::optional(
                loop_kinds,
                if loop_kinds.is_null() { 0 } else { loop_count },
                "loop_kinds",
            )?
        };
        let loops: Vec<TrimLoop> = split_loops(&points, sizes, kinds, "loop_point_count")?
            .into_iter()
            .map(|(points, kind)| TrimLoop { points, kind })
            .collect();
        if !(period.is_finite() && period >= 0.0) {
            return Err(Error::invalid(format!(
                "period {period} must be finite and non-negative (0 for none)"
            )));
        }
        let period = (period > 0.0).then_some(period);
        // SAFETY: NULL or an initialised struct by the caller's contract.
        let options =
            unsafe { ptr::struct_or(options, crate::options::sg_filter_options_default())? }
                .to_rust()?;
        let filtered = filter(&g.grid, &uv, &loops, period, &options).map_err(|e| {
            use springgrid::filtering::FilterError as F;
            let geometric = matches!(
                e,
                F::SelfCrossing { .. }
                    | F::LoopsCross { .. }
                    | F::NothingLeft { .. }
                    | F::DegenerateLoop { .. }
                    | F::ExtentExceedsPeriod { .. }
            );
            let message = format!("filtering: {e}");
            if geometric {
                Error::new(crate::boundary::SG_INVALID_GEOMETRY, message)
            } else {
                Error::invalid(message)
            }
        })?;
        let grid = sg_grid {
            grid: filtered.grid.clone(),
            lines: filtered.carry_lines(&g.lines),
            matrix_node: if g.matrix_node.is_empty() {
                Vec::new()
            } else {
                filtered
                    .node_origin
                    .iter()
                    .map(|&o| g.matrix_node[o as usize])
                    .collect()
            },
        };
        ptr::give(out, sg_filter_result { grid, filtered });
        Ok(())
    })
}

fn plane_points(flat: &[f64], what: &str) -> crate::boundary::Result<Vec<DVec2>> {
    if let Some(i) = flat.iter().position(|x| !x.is_finite()) {
        return Err(Error::invalid(format!(
            "{what}: point {} is NaN or infinite",
            i / 2
        )));
    }
    Ok(flat
        .chunks_exact(2)
        .map(|p| DVec2::new(p[0], p[1]))
        .collect())
}

/// A copy of the filtered grid (lines and matrix nodes carried over) as a new grid handle
/// the caller frees with `sg_grid_free`; usable with `sg_relax`, `sg_evaluate` and the grid
/// getters.
///
/// Returns `SG_NULL_POINTER` for a NULL `result` or `out`.
#[unsafe(no_mangle)]
pub extern "C" fn sg_filter_result_grid(
    result: *const sg_filter_result,
    out: *mut *mut sg_grid,
) -> sg_status {
    ffi_boundary!({
        // SAFETY: a live handle by the caller's contract.
        let r = unsafe { ptr::handle(result, "result")? };
        let out = Out::new(out, "out")?;
        ptr::give(out, r.grid.clone());
        Ok(())
    })
}

/// Per node of the filtered grid, its index in the input grid (two-call pattern).
///
/// Returns `SG_NULL_POINTER` for a NULL `result` or `needed`.
#[unsafe(no_mangle)]
pub extern "C" fn sg_filter_result_node_origin(
    result: *const sg_filter_result,
    buf: *mut u32,
    len: usize,
    needed: *mut usize,
) -> sg_status {
    ffi_boundary!({
        // SAFETY: a live handle by the caller's contract.
        let r = unsafe { ptr::handle(result, "result")? };
        // SAFETY: `buf` writable for `len` indices by the caller's contract.
        unsafe { ptr::copy_slice(&r.filtered.node_origin, buf, len, needed, "node origin") }
    })
}

/// Per node of the filtered grid, the trim loop it lies on (a boundary edge the filtering
/// created), or `SG_NO_NODE` (two-call pattern). These are the nodes to hold on their loops
/// (as curves) when relaxing the filtered grid.
///
/// Returns `SG_NULL_POINTER` for a NULL `result` or `needed`.
#[unsafe(no_mangle)]
pub extern "C" fn sg_filter_result_trim_loops(
    result: *const sg_filter_result,
    buf: *mut u32,
    len: usize,
    needed: *mut usize,
) -> sg_status {
    ffi_boundary!({
        // SAFETY: a live handle by the caller's contract.
        let r = unsafe { ptr::handle(result, "result")? };
        let v: Vec<u32> = r
            .filtered
            .trim_node
            .iter()
            .map(|t| t.unwrap_or(SG_NO_NODE))
            .collect();
        // SAFETY: `buf` writable for `len` indices by the caller's contract.
        unsafe { ptr::copy_slice(&v, buf, len, needed, "trim loops") }
    })
}

/// Per cell of the input grid, `S_in / S_out` (Eq. 18), infinity for a cell wholly inside
/// (two-call pattern).
///
/// Returns `SG_NULL_POINTER` for a NULL `result` or `needed`.
#[unsafe(no_mangle)]
pub extern "C" fn sg_filter_result_ratios(
    result: *const sg_filter_result,
    buf: *mut f64,
    len: usize,
    needed: *mut usize,
) -> sg_status {
    ffi_boundary!({
        // SAFETY: a live handle by the caller's contract.
        let r = unsafe { ptr::handle(result, "result")? };
        // SAFETY: `buf` writable for `len` doubles by the caller's contract.
        unsafe { ptr::copy_slice(&r.filtered.ratios, buf, len, needed, "ratios") }
    })
}

/// Frees a filter result. NULL is fine.
#[unsafe(no_mangle)]
pub extern "C" fn sg_filter_result_free(result: *mut sg_filter_result) {
    ffi_boundary!(value(), {
        // SAFETY: NULL or a live handle from this library, freed once, by the caller's contract.
        unsafe { ptr::free(result) }
    })
}
