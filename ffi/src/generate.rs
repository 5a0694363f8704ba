//! The whole pipeline in one call, and the result's getters.

use std::ffi::{c_char, c_void};

use springgrid::{Anchor, DVec3, GridInputs, GridWarning, Stage, Trim, WarningKind, generate_with};

use crate::boundary::{Error, Result, ffi_boundary, sg_status};
use crate::grid::SG_NO_NODE;
use crate::grid::{copy_cells, copy_lines, sg_grid};
use crate::loops::{check_total, split_loops};
use crate::options::{line_pair_to, pattern_to, phase_to, sg_generate_options, topology_to};
use crate::ptr::{self, Out};
use crate::quality::{sg_quality, sg_quality_summary};
use crate::relax::{
    SG_STAGE_CONNECTION, SG_STAGE_FILTERING, SG_STAGE_INITIAL_GRID, SG_STAGE_NODE_ADJUSTMENT,
    SG_STAGE_PARAMETERIZATION, SG_STAGE_PLANARITY, SG_STAGE_QUALITY, SG_STAGE_RELAXATION, report,
    sg_progress_fn, sg_relax_report,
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
    /// Largest angle distortion of the LSCM parameterization, radians; NaN for a ring (which
    /// uses its cylinder map, not LSCM).
    pub lscm_angle_distortion: f64,
    /// `SG_TOPOLOGY_PATCH`, `SG_TOPOLOGY_RING` or `SG_TOPOLOGY_THREE_SIDED`: what the surface was
    /// gridded as. (ABI 2.)
    pub topology: u32,
    /// Number of warnings on the result (folded or poor cells, nodes off the surface, a missed
    /// edge length, a step limit): 0 for a clean grid; read them with
    /// `sg_grid_result_warning`. (ABI 3.)
    pub warnings: usize,
    /// With `sg_generate_options::uniform`, the cone the lattice was laid on: the lattice
    /// symmetry units (60 degrees for triangles, 90 for squares) added to the full turn, 0
    /// for a patch's flat lattice; 0 when `uniform` is off. (ABI 5.)
    pub uniform_turn: i32,
    /// With `sg_generate_options::uniform`, the cone's angle over a full turn,
    /// `1 + uniform_turn / units` (1 for a patch's flat lattice); 0 when `uniform` is off, so
    /// a caller can tell. (ABI 5.)
    pub uniform_beta: f64,
}

/// Warning: cells folded over (a non-convex or self-intersecting quad, or a cell facing
/// against the surface). (ABI 3.)
pub const SG_WARNING_FOLDED_CELLS: u32 = 1;
/// Warning: cells with q below 0.1 (slivers). (ABI 3.)
pub const SG_WARNING_POOR_CELLS: u32 = 2;
/// Warning: nodes off the surface beyond tolerance. (ABI 3.)
pub const SG_WARNING_OFF_SURFACE: u32 = 3;
/// Warning: the mean edge length is far from the requested one. (ABI 3.)
pub const SG_WARNING_EDGE_LENGTH: u32 = 4;
/// Warning: a relaxation stopped at its step limit before meeting its tolerance. (ABI 3.)
pub const SG_WARNING_STEP_LIMIT: u32 = 5;
/// Warning: cells below q 0.5 by a boundary corner sharper than 30° or flatter than 150°,
/// which caps them; the message names the corner. (ABI 3.)
pub const SG_WARNING_CORNER_CAP: u32 = 6;
/// Warning: the planarity stage left quads beyond its tolerance (the message says by how much).
/// (ABI 4.)
pub const SG_WARNING_PLANARITY: u32 = 7;

/// The `SG_WARNING_*` number of a warning kind (`WarningKind::code`).
fn warning_code(kind: WarningKind) -> u32 {
    kind.code()
}

/// A trim loop is a hole: the grid inside it is removed (paper 7.3).
pub const SG_TRIM_HOLE: u32 = 0;
/// A trim loop is an outline: only the grid inside it is kept (paper 7.4).
pub const SG_TRIM_OUTLINE: u32 = 1;

/// What `sg_generate_with` takes besides the surface and the options: trim loops and anchors
/// (ABI 2). All arrays are only read during the call; a zero count with a NULL pointer means
/// none. `sg_grid_inputs_default()` gives none of either.
#[repr(C)]
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct sg_grid_inputs {
    /// The trim loops' points on the untrimmed surface, 3 doubles each, loop after loop.
    pub trim_points: *const f64,
    /// Number of points in `trim_points`.
    pub trim_point_count: usize,
    /// Per loop, its number of points (at least 3); they sum to `trim_point_count`.
    pub trim_loop_sizes: *const u32,
    /// Per loop, `SG_TRIM_HOLE` or `SG_TRIM_OUTLINE`; NULL means all holes.
    pub trim_kinds: *const u32,
    /// Number of loops.
    pub trim_loop_count: usize,
    /// Anchor points, 3 doubles each: each holds the nearest node (strictly, by default).
    pub anchor_points: *const f64,
    /// Per anchor, the node-matrix `row, column` to hold instead of the nearest node
    /// (`SG_NO_NODE, SG_NO_NODE` for the nearest); NULL means nearest for all.
    pub anchor_nodes: *const u32,
    /// Number of anchors.
    pub anchor_count: usize,
    /// How far from the surface a trim point or an anchor may be, model units; 0 (the
    /// default) means twice the surface mesh's mean edge length.
    pub tolerance: f64,
}

impl ptr::InputStruct for sg_grid_inputs {
    const NAME: &'static str = "sg_grid_inputs";
    const BOOLS: &'static [(usize, &'static str)] = &[];
}

/// No trims, no anchors, the default tolerance. Never fails.
#[unsafe(no_mangle)]
pub extern "C" fn sg_grid_inputs_default() -> sg_grid_inputs {
    let none = sg_grid_inputs {
        trim_points: std::ptr::null(),
        trim_point_count: 0,
        trim_loop_sizes: std::ptr::null(),
        trim_kinds: std::ptr::null(),
        trim_loop_count: 0,
        anchor_points: std::ptr::null(),
        anchor_nodes: std::ptr::null(),
        anchor_count: 0,
        tolerance: 0.0,
    };
    ffi_boundary!(value none, { none })
}

impl sg_grid_inputs {
    /// The inputs as Rust values, every pointer and count checked.
    ///
    /// # Safety
    /// The arrays hold what the counts say, by the caller's contract.
    unsafe fn to_rust(self) -> Result<GridInputs> {
        if self.trim_point_count > 0 && self.trim_points.is_null() {
            return Err(Error::null("trim_points"));
        }
        // SAFETY: forwarded contract.
        let sizes = unsafe {
            ptr::optional(
                self.trim_loop_sizes,
                self.trim_loop_count,
                "trim_loop_sizes",
            )?
        };
        if self.trim_loop_count > 0 && self.trim_loop_sizes.is_null() {
            return Err(Error::null("trim_loop_sizes"));
        }
        // SAFETY: forwarded contract.
        let kinds = unsafe {
            ptr::optional(
                self.trim_kinds,
                if self.trim_kinds.is_null() {
                    0
                } else {
                    self.trim_loop_count
                },
                "trim_kinds",
            )?
        };
        // The sizes must add up before the points are read.
        check_total(sizes, self.trim_point_count, "trim_point_count")?;
        let points = if self.trim_point_count == 0 {
            Vec::new()
        } else {
            // SAFETY: forwarded contract.
            unsafe { ptr::read_points(self.trim_points, self.trim_point_count, "trim_points")? }
        };
        ptr::finite(&points, "trim_points")?;
        let trims = split_loops(&points, sizes, kinds, "trim_point_count")?
            .into_iter()
            .map(|(points, kind)| Trim { points, kind })
            .collect();
        // SAFETY: forwarded contract.
        let anchor_points: Vec<DVec3> = if self.anchor_count == 0 && self.anchor_points.is_null() {
            Vec::new()
        } else {
            unsafe { ptr::read_points(self.anchor_points, self.anchor_count, "anchor_points")? }
        };
        ptr::finite(&anchor_points, "anchor_points")?;
        let n = ptr::times(self.anchor_count, 2, "anchor_nodes")?;
        // SAFETY: forwarded contract.
        let nodes = unsafe {
            ptr::optional(
                self.anchor_nodes,
                if self.anchor_nodes.is_null() { 0 } else { n },
                "anchor_nodes",
            )?
        };
        let anchors = anchor_points
            .iter()
            .enumerate()
            .map(|(i, &point)| {
                let node = nodes
                    .get(2 * i..2 * i + 2)
                    .filter(|rc| rc[0] != SG_NO_NODE && rc[1] != SG_NO_NODE)
                    .map(|rc| (rc[0], rc[1]));
                Anchor { point, node }
            })
            .collect();
        if !(self.tolerance.is_finite() && self.tolerance >= 0.0) {
            return Err(Error::invalid(format!(
                "tolerance {} must be finite and non-negative (0 for the default)",
                self.tolerance
            )));
        }
        Ok(GridInputs {
            trims,
            anchors,
            tolerance: (self.tolerance > 0.0).then_some(self.tolerance),
        })
    }
}

/// Everything `sg_generate` produced (opaque). Immutable after creation; shareable across
/// threads. Free with `sg_grid_result_free`.
#[derive(Debug)]
pub struct sg_grid_result {
    grid: sg_grid,
    quality: sg_quality,
    report: sg_generate_report,
    warnings: Vec<GridWarning>,
}

fn stage_number(stage: Stage) -> u32 {
    match stage {
        Stage::Parameterization => SG_STAGE_PARAMETERIZATION,
        Stage::InitialGrid => SG_STAGE_INITIAL_GRID,
        Stage::NodeAdjustment => SG_STAGE_NODE_ADJUSTMENT,
        Stage::Connection => SG_STAGE_CONNECTION,
        Stage::Filtering => SG_STAGE_FILTERING,
        Stage::Relaxation => SG_STAGE_RELAXATION,
        Stage::Quality => SG_STAGE_QUALITY,
        Stage::Planarity => SG_STAGE_PLANARITY,
    }
}

/// Runs the whole spring net-like method: parameterization, initial grid, node adjustment,
/// connection, relaxation, quality (`springgrid::generate`), on a four-sided patch or a ring
/// (`topology` in the options; by default from the number of boundary loops). `options` may
/// be NULL for the defaults; `progress` NULL for no callback (see `sg_progress_fn`: stages in
/// the order above, `SG_STAGE_*`). On success `*out` receives the result, which the caller
/// frees with `sg_grid_result_free`. The same as `sg_generate_with` with no trims or anchors.
///
/// A result may carry warnings (folded or poor cells, nodes off the surface, a missed edge
/// length, a step limit): it is still `SG_OK`; see `sg_grid_result_warning_count`. Its
/// coordinates are always finite: a stage that leaves a NaN gives `SG_FAILED` naming it.
///
/// Returns `SG_NULL_POINTER` for a NULL `surface` or `out`; `SG_INVALID_ARGUMENT` for options
/// out of range (counts outside 1..5000, a non-positive edge length, an unknown enum value,
/// rho outside (0, 0.2), bad pins or corners, bad coefficients, `f_g` outside (0, 1), more
/// than `SG_MAX_ITERATIONS` steps, a bool field that is neither 0 nor 1) or a request above
/// `max_nodes` (refused before anything is allocated, naming the estimate); `SG_INVALID_GEOMETRY` for a
/// surface that is neither a patch nor a ring (or not the topology asked for) or does not
/// flatten; `SG_FAILED` if a relaxation diverged; `SG_CANCELLED` if `progress` returned false.
/// On error `*out` is not touched.
#[unsafe(no_mangle)]
pub extern "C" fn sg_generate(
    surface: *const sg_surface,
    options: *const sg_generate_options,
    progress: sg_progress_fn,
    user_data: *mut c_void,
    out: *mut *mut sg_grid_result,
) -> sg_status {
    ffi_boundary!({
        run(
            surface,
            options,
            GridInputs::default(),
            progress,
            user_data,
            out,
        )
    })
}

/// `sg_generate` with trim loops and anchors (ABI 2; paper 7.3, 7.4 and 4.1.3). The grid is
/// generated on the untrimmed surface, filtered against the trims by Eqs. (18-19) (stage
/// `SG_STAGE_FILTERING`), and relaxed with the new boundary nodes held on their trim loops;
/// each anchor holds its node (the nearest, or the named matrix node) by a point constraint.
/// `inputs` may be NULL for none.
///
/// Returns, besides `sg_generate`'s statuses, `SG_NULL_POINTER` for a NULL array with a
/// non-zero count; `SG_INVALID_ARGUMENT` for NaN or infinite points, loop sizes that do not
/// add up, a loop of fewer than 3 points, an unknown trim kind or a bad tolerance;
/// `SG_INVALID_GEOMETRY` for a trim that leaves the surface, crosses itself or another, an
/// anchor too far from the surface, or trims that leave no cell.
#[unsafe(no_mangle)]
pub extern "C" fn sg_generate_with(
    surface: *const sg_surface,
    options: *const sg_generate_options,
    inputs: *const sg_grid_inputs,
    progress: sg_progress_fn,
    user_data: *mut c_void,
    out: *mut *mut sg_grid_result,
) -> sg_status {
    ffi_boundary!({
        // SAFETY: NULL or an initialised struct by the caller's contract.
        let inputs = unsafe { ptr::struct_or(inputs, sg_grid_inputs_default())? };
        // SAFETY: its arrays hold what its counts say by the caller's contract.
        let inputs = unsafe { inputs.to_rust()? };
        run(surface, options, inputs, progress, user_data, out)
    })
}

fn run(
    surface: *const sg_surface,
    options: *const sg_generate_options,
    inputs: GridInputs,
    progress: sg_progress_fn,
    user_data: *mut c_void,
    out: *mut *mut sg_grid_result,
) -> Result<()> {
    // SAFETY: a live surface by the caller's contract.
    let s = unsafe { ptr::handle(surface, "surface")? };
    let out = Out::new(out, "out")?;
    // SAFETY: NULL or an initialised struct by the caller's contract.
    let options =
        unsafe { ptr::struct_or(options, crate::options::sg_generate_options_default())? }
            .to_rust()?;
    let r = generate_with(&s.mesh, &inputs, &options, &mut |stage, it, res| {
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
            lscm_angle_distortion: r.lscm_angle_distortion.unwrap_or(f64::NAN),
            topology: topology_to(r.resolved.topology),
            warnings: r.warnings.len(),
            uniform_turn: r.resolved.uniform.map_or(0, |u| u.turn),
            uniform_beta: r.resolved.uniform.map_or(0.0, |u| u.beta),
        },
        warnings: r.warnings,
        grid: sg_grid {
            grid: r.grid,
            lines: r.lines,
            matrix_node: r.matrix_node,
        },
    };
    ptr::give(out, result);
    Ok(())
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

/// Number of warnings on the result (ABI 3): 0 for a clean grid and for NULL. A result with
/// warnings is still `SG_OK`; the grid is there, but worth a look.
#[unsafe(no_mangle)]
pub extern "C" fn sg_grid_result_warning_count(result: *const sg_grid_result) -> usize {
    ffi_boundary!(value 0, {
        // SAFETY: NULL or a live handle by the caller's contract.
        unsafe { ptr::handle(result, "result") }.map_or(0, |r| r.warnings.len())
    })
}

/// Warning `index` of the result (ABI 3): its kind, an `SG_WARNING_*` number, to `*out_code`
/// (unless NULL), and its message as a NUL-terminated string into `buf` (two-call pattern:
/// `*needed` receives the length in bytes including the NUL; a NULL `buf` only asks it; a
/// shorter `buf` gets `SG_BUFFER_TOO_SMALL` and neither it nor `*out_code` is written).
///
/// Returns `SG_NULL_POINTER` for a NULL `result` or `needed`; `SG_INVALID_ARGUMENT` for an
/// `index` not below `sg_grid_result_warning_count`.
#[unsafe(no_mangle)]
pub extern "C" fn sg_grid_result_warning(
    result: *const sg_grid_result,
    index: usize,
    out_code: *mut u32,
    buf: *mut c_char,
    len: usize,
    needed: *mut usize,
) -> sg_status {
    ffi_boundary!({
        // SAFETY: a live handle by the caller's contract.
        let r = unsafe { ptr::handle(result, "result")? };
        if needed.is_null() {
            return Err(Error::null("needed"));
        }
        let w = r.warnings.get(index).ok_or_else(|| {
            Error::invalid(format!(
                "warning index {index}, but the result has {} warning(s)",
                r.warnings.len()
            ))
        })?;
        let bytes: Vec<u8> = w
            .message
            .bytes()
            .map(|b| if b == 0 { b' ' } else { b })
            .collect();
        // SAFETY: `buf` writable for `len` bytes by the caller's contract.
        unsafe {
            ptr::copy_out(
                buf.cast::<u8>(),
                len,
                needed,
                bytes.len() + 1,
                "message",
                |dst| {
                    dst[..bytes.len()].copy_from_slice(&bytes);
                    dst[bytes.len()] = 0;
                },
            )?
        };
        ptr::write_optional(out_code, warning_code(w.kind));
        Ok(())
    })
}

/// The short name of an `SG_WARNING_*` number as a static NUL-terminated string
/// ("folded-cells", "poor-cells", "off-surface", "edge-length", "step-limit", "corner-cap",
/// "planarity": the names in `grid.json`), or "unknown" for another number. Never NULL; not to be freed. (ABI 3.)
#[unsafe(no_mangle)]
pub extern "C" fn sg_warning_name(code: u32) -> *const c_char {
    ffi_boundary!(value c"unknown".as_ptr(), {
        let name = match code {
            SG_WARNING_FOLDED_CELLS => c"folded-cells",
            SG_WARNING_POOR_CELLS => c"poor-cells",
            SG_WARNING_OFF_SURFACE => c"off-surface",
            SG_WARNING_EDGE_LENGTH => c"edge-length",
            SG_WARNING_STEP_LIMIT => c"step-limit",
            SG_WARNING_CORNER_CAP => c"corner-cap",
            SG_WARNING_PLANARITY => c"planarity",
            _ => c"unknown",
        };
        name.as_ptr()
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
