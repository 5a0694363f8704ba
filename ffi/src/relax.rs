//! Relaxation on its own: a grid relaxed as a spring net on a surface, with optional curve
//! and point constraints, and the progress callback every long call takes.

use std::ffi::c_void;

use springgrid::RelaxOptions;
use springgrid::geometry::Polyline;
use springgrid::relaxation::{Constraints, PointConstraint, RelaxReport, SpringNet, relax};

use crate::boundary::{Error, Result, ffi_boundary, sg_status};
use crate::grid::{SG_NO_NODE, sg_grid};
use crate::options::sg_relax_options;
use crate::ptr::{self, Out};
use crate::surface::sg_surface;

/// Stage reported to the progress callback: LSCM parameterization.
pub const SG_STAGE_PARAMETERIZATION: u32 = 0;
/// Stage: the initial structured grid.
pub const SG_STAGE_INITIAL_GRID: u32 = 1;
/// Stage: relaxation of the initial quad grid (node adjustment).
pub const SG_STAGE_NODE_ADJUSTMENT: u32 = 2;
/// Stage: node connection into the pattern.
pub const SG_STAGE_CONNECTION: u32 = 3;
/// Stage: relaxation of the connected grid (also the stage of `sg_relax`).
pub const SG_STAGE_RELAXATION: u32 = 4;
/// Stage: quality indexes.
pub const SG_STAGE_QUALITY: u32 = 5;
/// Stage: filtering against the trim loops (`sg_generate_with` with trims; ABI 2). It comes
/// after `SG_STAGE_CONNECTION` and before `SG_STAGE_RELAXATION`.
pub const SG_STAGE_FILTERING: u32 = 6;
/// Stage: planar quads (only with `sg_generate_options::planar`), after
/// `SG_STAGE_RELAXATION` and before `SG_STAGE_QUALITY`'s report.
pub const SG_STAGE_PLANARITY: u32 = 7;

/// Progress callback of the long calls: called on the caller's thread, at each stage start
/// (`iteration` 0, `residual` 0) and after each relaxation step (`iteration` from 1, `residual`
/// the step's largest node move over the mean edge length). Return true to go on, false to
/// cancel: the call then stops within one step and returns `SG_CANCELLED` with no result.
/// `user_data` is passed through untouched. NULL means no callback.
pub type sg_progress_fn = Option<
    unsafe extern "C" fn(
        user_data: *mut c_void,
        stage: u32,
        iteration: usize,
        residual: f64,
    ) -> bool,
>;

/// Calls the caller's progress callback, if any.
pub(crate) fn report(
    progress: sg_progress_fn,
    user_data: *mut c_void,
    stage: u32,
    iteration: usize,
    residual: f64,
) -> bool {
    match progress {
        None => true,
        // SAFETY: a valid function pointer by the caller's contract; `user_data` is the
        // caller's own and is passed back untouched, on the caller's thread.
        Some(f) => unsafe { f(user_data, stage, iteration, residual) },
    }
}

/// Constraints of `sg_relax` besides the surface, which holds every node. Every array is the
/// caller's and only read during the call; any part may be empty (NULL with a zero count).
#[repr(C)]
#[derive(Debug, Clone, Copy)]
pub struct sg_constraints {
    /// The points of every curve, one after the other, `x y z` each.
    pub curve_points: *const f64,
    /// Number of points of each curve (each at least 2), `curve_count` entries.
    pub curve_point_counts: *const usize,
    /// Number of curves.
    pub curve_count: usize,
    /// Per grid node, the curve holding it (Eq. 10) or `SG_NO_NODE` for none; NULL (with
    /// `node_curve_count` 0) holds no node on a curve, otherwise `node_curve_count` must be
    /// the grid's node count.
    pub node_curve: *const u32,
    /// Number of entries of `node_curve`.
    pub node_curve_count: usize,
    /// Nodes held at points (Eq. 11), `point_count` entries.
    pub point_nodes: *const u32,
    /// Their target points, `x y z` each, `point_count` entries.
    pub point_targets: *const f64,
    /// Number of point constraints.
    pub point_count: usize,
}

/// How a relaxation run ended.
#[repr(C)]
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct sg_relax_report {
    /// Steps taken by the solver.
    pub iterations: usize,
    /// Largest node step of the last step, over the mean edge length.
    pub residual: f64,
    /// Whether the residual fell below the tolerance (else the step limit was reached).
    pub converged: bool,
    /// The particle mass used, kg.
    pub mass: f64,
    /// The time step used, s.
    pub time_step: f64,
    /// Whether the run stopped at `max_iterations` (the guard) before its residual fell
    /// below the tolerance. (ABI 3.)
    pub hit_step_limit: bool,
}

impl From<RelaxReport> for sg_relax_report {
    fn from(r: RelaxReport) -> Self {
        Self {
            iterations: r.iterations,
            residual: r.residual,
            converged: r.converged,
            mass: r.mass,
            time_step: r.time_step,
            hit_step_limit: r.hit_step_limit,
        }
    }
}

/// The Rust constraints for a grid of `nodes` nodes.
///
/// # Safety
/// Every non-NULL array of `c` holds the count its field documents.
unsafe fn read_constraints(c: &sg_constraints, nodes: usize) -> Result<Constraints> {
    // SAFETY (this block): the arrays hold their documented counts by the caller's contract.
    let counts =
        unsafe { ptr::optional(c.curve_point_counts, c.curve_count, "curve_point_counts")? };
    let mut total = 0usize;
    for (k, &n) in counts.iter().enumerate() {
        if n < 2 {
            return Err(Error::invalid(format!(
                "curve {k} has {n} points: a curve needs at least 2"
            )));
        }
        total = total
            .checked_add(n)
            .ok_or_else(|| Error::invalid("the curve point counts overflow"))?;
    }
    let points = if total == 0 && c.curve_points.is_null() {
        Vec::new()
    } else {
        // SAFETY: `3 * total` doubles at `curve_points` by the caller's contract.
        unsafe { ptr::read_points(c.curve_points, total, "curve_points")? }
    };
    ptr::finite(&points, "curve_points")?;
    let mut curves = Vec::with_capacity(counts.len());
    let mut start = 0;
    for &n in counts {
        curves.push(Polyline::new(points[start..start + n].to_vec()));
        start += n;
    }
    if c.node_curve_count != 0 && c.node_curve_count != nodes {
        return Err(Error::invalid(format!(
            "node_curve_count is {}: a curve assignment for {} nodes, but the grid has {nodes} \
             nodes; give one entry per node (SG_NO_NODE for none), or 0 with NULL for no curve",
            c.node_curve_count, c.node_curve_count
        )));
    }
    // SAFETY: `node_curve_count` indices at `node_curve` by the caller's contract.
    let node_curve = unsafe { ptr::optional(c.node_curve, c.node_curve_count, "node_curve")? };
    let node_curve = if node_curve.is_empty() {
        vec![None; nodes]
    } else {
        node_curve
            .iter()
            .map(|&k| (k != SG_NO_NODE).then_some(k))
            .collect()
    };
    // SAFETY: `point_count` indices and `3 * point_count` doubles by the caller's contract.
    let point_nodes = unsafe { ptr::optional(c.point_nodes, c.point_count, "point_nodes")? };
    let targets = if c.point_count == 0 && c.point_targets.is_null() {
        Vec::new()
    } else {
        // SAFETY: as above.
        unsafe { ptr::read_points(c.point_targets, c.point_count, "point_targets")? }
    };
    let points = point_nodes
        .iter()
        .zip(targets)
        .map(|(&node, target)| PointConstraint { node, target })
        .collect();
    // The stage checks the rest: node_curve length, curve and node indices, finite targets.
    Ok(Constraints {
        curves,
        node_curve,
        points,
    })
}

/// Relaxes a copy of `grid` as a spring net on `surface` (paper sections 4 and 5.2), with
/// the grid's own lines as fairness springs. `constraints` may be NULL (the surface alone
/// holds the nodes), `options` NULL for the defaults, `progress` NULL for no callback. On
/// success `*out_grid` receives the relaxed grid (same cells, lines and matrix positions),
/// which the caller frees with `sg_grid_free`, and `*out_report`, unless NULL, how the run
/// ended. The input grid is not changed.
///
/// Returns `SG_NULL_POINTER` for a NULL `surface`, `grid` or `out_grid` or a NULL constraint
/// array with a non-zero count; `SG_INVALID_ARGUMENT` for a grid that breaks the invariants
/// (a cell repeating a node, overlapping or inconsistently oriented cells), constraints that
/// do not fit the grid (wrong `node_curve_count`, an unknown curve, a curve of fewer than 2
/// points, a node out of range, NaN points) or options out of range; `SG_FAILED` if the
/// relaxation diverged; `SG_CANCELLED` if `progress` returned false. On error the outputs are
/// not touched.
#[unsafe(no_mangle)]
pub extern "C" fn sg_relax(
    surface: *const sg_surface,
    grid: *const sg_grid,
    constraints: *const sg_constraints,
    options: *const sg_relax_options,
    progress: sg_progress_fn,
    user_data: *mut c_void,
    out_grid: *mut *mut sg_grid,
    out_report: *mut sg_relax_report,
) -> sg_status {
    ffi_boundary!({
        // SAFETY: live handles by the caller's contract.
        let (s, g) = unsafe { (ptr::handle(surface, "surface")?, ptr::handle(grid, "grid")?) };
        let out_grid = Out::new(out_grid, "out_grid")?;
        let n = g.grid.nodes.len();
        let constraints = if constraints.is_null() {
            Constraints::surface_only(n)
        } else {
            // SAFETY: non-NULL, an initialised struct whose arrays hold their counts, by the
            // caller's contract.
            unsafe { read_constraints(&constraints.read_unaligned(), n)? }
        };
        // SAFETY: NULL or an initialised struct by the caller's contract.
        let options: RelaxOptions =
            unsafe { ptr::struct_or(options, crate::options::sg_relax_options_default())? }
                .to_rust("options")?;
        if !report(progress, user_data, SG_STAGE_RELAXATION, 0, 0.0) {
            return Err(Error::cancelled());
        }
        let mut relaxed = g.clone();
        let net = SpringNet::new(&relaxed.grid).with_lines(relaxed.lines.clone());
        let r = relax(
            &mut relaxed.grid,
            &net,
            s.index(),
            &constraints,
            &options,
            &mut |it, res| report(progress, user_data, SG_STAGE_RELAXATION, it, res),
        )?;
        if r.cancelled {
            return Err(Error::cancelled());
        }
        ptr::give(out_grid, relaxed);
        ptr::write_optional(out_report, r.into());
        Ok(())
    })
}
