//! The whole pipeline in one call, and the result's getters.

use std::ffi::c_void;

use springgrid::{Stage, generate};

use crate::boundary::{ffi_boundary, sg_status};
use crate::grid::{copy_cells, copy_lines, sg_grid};
use crate::options::{line_pair_to, pattern_to, phase_to, sg_generate_options};
use crate::ptr::{self, Out};
use crate::quality::{sg_quality, sg_quality_summary};
use crate::relax::{
    SG_STAGE_CONNECTION, SG_STAGE_INITIAL_GRID, SG_STAGE_NODE_ADJUSTMENT,
    SG_STAGE_PARAMETERIZATION, SG_STAGE_QUALITY, SG_STAGE_RELAXATION, report, sg_progress_fn,
    sg_relax_report,
};
use crate::surface::sg_surface;

/// The counts and choices the pipeline settled on, and how both relaxations ended.
#[repr(C)]
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct sg_generate_report {
    /// Interior lines `n`.
    pub n: usize,
    /// Interior polylines `m`.
    pub m: usize,
    /// The divided pair of sides, `SG_LINE_PAIR_FIRST` or `SG_LINE_PAIR_SECOND`.
    pub line_pair: u32,
    /// The diagonal phase, `SG_PHASE_RISING` or `SG_PHASE_FALLING`.
    pub phase: u32,
    /// The pattern, `SG_PATTERN_M1` .. `SG_PATTERN_M4`.
    pub pattern: u32,
    /// Node adjustment (relaxation of the initial quad grid).
    pub node_adjustment: sg_relax_report,
    /// Relaxation of the connected grid.
    pub relaxation: sg_relax_report,
    /// Largest angle distortion of the parameterization, radians.
    pub lscm_angle_distortion: f64,
}

/// Everything `sg_generate` produced (opaque). Immutable after creation; shareable across
/// threads. Free with `sg_grid_result_free`.
#[derive(Debug)]
pub struct sg_grid_result {
    grid: sg_grid,
    quality: sg_quality,
    report: sg_generate_report,
}

fn stage_number(stage: Stage) -> u32 {
    match stage {
        Stage::Parameterization => SG_STAGE_PARAMETERIZATION,
        Stage::InitialGrid => SG_STAGE_INITIAL_GRID,
        Stage::NodeAdjustment => SG_STAGE_NODE_ADJUSTMENT,
        Stage::Connection => SG_STAGE_CONNECTION,
        Stage::Relaxation => SG_STAGE_RELAXATION,
        Stage::Quality => SG_STAGE_QUALITY,
    }
}

/// Runs the whole spring net-like method on a four-sided patch: LSCM, initial grid, node
/// adjustment, connection, relaxation, quality (`springgrid::generate`). `options` may be NULL
/// for the defaults; `progress` NULL for no callback (see `sg_progress_fn`: stages in the
/// order above, `SG_STAGE_*`). On success `*out` receives the result, which the caller frees
/// with `sg_grid_result_free`.
///
/// Returns `SG_NULL_POINTER` for a NULL `surface` or `out`; `SG_INVALID_ARGUMENT` for options
/// out of range (counts outside 1..5000, a non-positive edge length, an unknown enum value,
/// rho outside (0, 0.2), bad pins or corners, bad coefficients); `SG_INVALID_GEOMETRY` for a
/// surface that is not a single-loop patch or does not flatten; `SG_FAILED` if a relaxation
/// diverged; `SG_CANCELLED` if `progress` returned false. On error `*out` is not touched.
#[unsafe(no_mangle)]
pub extern "C" fn sg_generate(
    surface: *const sg_surface,
    options: *const sg_generate_options,
    progress: sg_progress_fn,
    user_data: *mut c_void,
    out: *mut *mut sg_grid_result,
) -> sg_status {
    ffi_boundary!({
        // SAFETY: a live surface by the caller's contract.
        let s = unsafe { ptr::handle(surface, "surface")? };
        let out = Out::new(out, "out")?;
        // SAFETY: NULL or an initialised struct by the caller's contract.
        let options =
            unsafe { ptr::struct_or(options, crate::options::sg_generate_options_default()) }
                .to_rust()?;
        let r = generate(&s.mesh, &options, &mut |stage, it, res| {
            report(progress, user_data, stage_number(stage), it, res)
        })?;
        let result = sg_grid_result {
            quality: sg_quality::from(&r.quality),
            report: sg_generate_report {
                n: r.resolved.n,
                m: r.resolved.m,
                line_pair: line_pair_to(r.resolved.line_pair),
                phase: phase_to(r.resolved.phase),
                pattern: pattern_to(r.resolved.pattern),
                node_adjustment: r.node_adjustment.into(),
                relaxation: r.relaxation.into(),
                lscm_angle_distortion: r.lscm_angle_distortion,
            },
            grid: sg_grid {
                grid: r.grid,
                lines: r.lines,
                matrix_node: r.matrix_node,
            },
        };
        ptr::give(out, result);
        Ok(())
    })
}

/// Number of grid nodes; 0 for NULL.
#[unsafe(no_mangle)]
pub extern "C" fn sg_grid_result_node_count(result: *const sg_grid_result) -> usize {
    ffi_boundary!(value 0, {
        // SAFETY: NULL or a live handle by the caller's contract.
        unsafe { ptr::handle(result, "result") }.map_or(0, |r| r.grid.grid.nodes.len())
    })
}

/// Number of cells; 0 for NULL.
#[unsafe(no_mangle)]
pub extern "C" fn sg_grid_result_cell_count(result: *const sg_grid_result) -> usize {
    ffi_boundary!(value 0, {
        // SAFETY: NULL or a live handle by the caller's contract.
        unsafe { ptr::handle(result, "result") }.map_or(0, |r| r.grid.grid.cells.len())
    })
}

/// Copies the nodes out, `3 * node_count` doubles (two-call pattern; `len` counts doubles).
///
/// Returns `SG_NULL_POINTER` for a NULL `result` or `needed`.
#[unsafe(no_mangle)]
pub extern "C" fn sg_grid_result_nodes(
    result: *const sg_grid_result,
    buf: *mut f64,
    len: usize,
    needed: *mut usize,
) -> sg_status {
    ffi_boundary!({
        // SAFETY: a live handle by the caller's contract.
        let r = unsafe { ptr::handle(result, "result")? };
        // SAFETY: `buf` writable for `len` doubles by the caller's contract.
        unsafe { ptr::copy_points(&r.grid.grid.nodes, buf, len, needed, "nodes") }
    })
}

/// Copies the cells out, `4 * cell_count` node indices, a triangle padded with `SG_NO_NODE`
/// (two-call pattern; `len` counts indices).
///
/// Returns `SG_NULL_POINTER` for a NULL `result` or `needed`.
#[unsafe(no_mangle)]
pub extern "C" fn sg_grid_result_cells(
    result: *const sg_grid_result,
    buf: *mut u32,
    len: usize,
    needed: *mut usize,
) -> sg_status {
    ffi_boundary!({
        // SAFETY: a live handle by the caller's contract.
        let r = unsafe { ptr::handle(result, "result")? };
        // SAFETY: `buf` writable for `len` indices by the caller's contract.
        unsafe { copy_cells(&r.grid.grid.cells, buf, len, needed) }
    })
}

/// Copies the grid lines out, `3 * line_count` node indices `a v b` (two-call pattern).
///
/// Returns `SG_NULL_POINTER` for a NULL `result` or `needed`.
#[unsafe(no_mangle)]
pub extern "C" fn sg_grid_result_lines(
    result: *const sg_grid_result,
    buf: *mut u32,
    len: usize,
    needed: *mut usize,
) -> sg_status {
    ffi_boundary!({
        // SAFETY: a live handle by the caller's contract.
        let r = unsafe { ptr::handle(result, "result")? };
        // SAFETY: `buf` writable for `len` indices by the caller's contract.
        unsafe { copy_lines(&r.grid.lines, buf, len, needed) }
    })
}

/// Copies q of each cell out, `cell_count` doubles (two-call pattern).
///
/// Returns `SG_NULL_POINTER` for a NULL `result` or `needed`.
#[unsafe(no_mangle)]
pub extern "C" fn sg_grid_result_cell_q(
    result: *const sg_grid_result,
    buf: *mut f64,
    len: usize,
    needed: *mut usize,
) -> sg_status {
    ffi_boundary!({
        // SAFETY: a live handle by the caller's contract.
        let r = unsafe { ptr::handle(result, "result")? };
        // SAFETY: `buf` writable for `len` doubles by the caller's contract.
        unsafe { r.quality.copy_cell_q(buf, len, needed) }
    })
}

/// Copies delta of each node out, `node_count` doubles, degrees; NaN where the node has no
/// fluency index (boundary, singular, isolated or non-evaluable). Two-call pattern.
///
/// Returns `SG_NULL_POINTER` for a NULL `result` or `needed`.
#[unsafe(no_mangle)]
pub extern "C" fn sg_grid_result_vertex_delta(
    result: *const sg_grid_result,
    buf: *mut f64,
    len: usize,
    needed: *mut usize,
) -> sg_status {
    ffi_boundary!({
        // SAFETY: a live handle by the caller's contract.
        let r = unsafe { ptr::handle(result, "result")? };
        // SAFETY: `buf` writable for `len` doubles by the caller's contract.
        unsafe { r.quality.copy_vertex_delta(buf, len, needed) }
    })
}

/// Writes the quality numbers of the final grid to `*out`.
///
/// Returns `SG_NULL_POINTER` for a NULL argument.
#[unsafe(no_mangle)]
pub extern "C" fn sg_grid_result_get_summary(
    result: *const sg_grid_result,
    out: *mut sg_quality_summary,
) -> sg_status {
    ffi_boundary!({
        // SAFETY: a live handle by the caller's contract.
        let r = unsafe { ptr::handle(result, "result")? };
        Out::new(out, "out")?.write(r.quality.summary);
        Ok(())
    })
}

/// Writes the settled counts and choices and both relaxations' iterations and residuals to
/// `*out`.
///
/// Returns `SG_NULL_POINTER` for a NULL argument.
#[unsafe(no_mangle)]
pub extern "C" fn sg_grid_result_get_report(
    result: *const sg_grid_result,
    out: *mut sg_generate_report,
) -> sg_status {
    ffi_boundary!({
        // SAFETY: a live handle by the caller's contract.
        let r = unsafe { ptr::handle(result, "result")? };
        Out::new(out, "out")?.write(r.report);
        Ok(())
    })
}

/// Copies the final grid (nodes, cells, lines, matrix positions) into a new grid handle, for
/// `sg_relax` or `sg_evaluate`; the caller frees `*out` with `sg_grid_free`.
///
/// Returns `SG_NULL_POINTER` for a NULL argument.
#[unsafe(no_mangle)]
pub extern "C" fn sg_grid_result_grid(
    result: *const sg_grid_result,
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

/// Frees a result. NULL is fine.
#[unsafe(no_mangle)]
pub extern "C" fn sg_grid_result_free(result: *mut sg_grid_result) {
    ffi_boundary!(value(), {
        // SAFETY: NULL or a live handle from this library, freed once, by the caller's contract.
        unsafe { ptr::free(result) }
    })
}
