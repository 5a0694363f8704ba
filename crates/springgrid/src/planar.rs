//! The planarity stage (issue 15): after the relaxation, the quads of an M1 or M2 grid made
//! planar by [`springgrid_planar::planarize`], with the boundary held as the relaxation held
//! it; the quality is evaluated again on the planar grid.

use springgrid_geometry::SurfaceIndex;
use springgrid_planar::{PlanarOptions, PlanarReport, planarize};
use springgrid_quality::evaluate;

use crate::error::GridError;
use crate::frame::Frame;
use crate::options::GridOptions;
use crate::pipeline::GridResult;
use crate::progress::go;
use crate::stage::Stage;
use crate::warnings::{GridWarning, WarningKind};

/// Runs the planarity stage on `result` (in the working frame) when `options.planar` asks
/// for it, and stores its report in `result.planar`.
///
/// # Errors
/// [`GridError::InvalidOptions`] for weights or a tolerance out of range;
/// [`GridError::Cancelled`] when `progress` says stop.
pub(crate) fn planar_stage(
    result: &mut GridResult,
    surface: &SurfaceIndex,
    options: &GridOptions,
    progress: &mut dyn FnMut(Stage, usize, f64) -> bool,
) -> Result<(), GridError> {
    let Some(tolerance) = options.planar else {
        return Ok(());
    };
    go(progress, Stage::Planarity)?;
    let planar_options = PlanarOptions::DEFAULT
        .with_tolerance(tolerance)
        .with_weights(options.planar_weights)
        .with_solver(options.planar_solver);
    let mut cancelled = false;
    let report = planarize(
        &mut result.grid,
        surface,
        &result.constraints,
        &result.lines,
        &planar_options,
        &mut |it, worst| {
            let go_on = progress(Stage::Planarity, it, worst);
            cancelled |= !go_on;
            go_on
        },
    )
    .map_err(|e| GridError::InvalidOptions(e.to_string()))?;
    if cancelled {
        return Err(GridError::Cancelled);
    }
    result.quality = evaluate(&result.grid);
    result.planar = Some(report);
    Ok(())
}

/// The refusal of a planarity request the pattern cannot honour: triangles are planar
/// already, so only the quad patterns M1 and M2 take it.
pub(crate) fn refuse(options: &GridOptions) -> Result<(), GridError> {
    match options.planar {
        Some(_) if options.pattern.is_triangular() => Err(GridError::InvalidOptions(format!(
            "planar quads (planar) need a quad pattern, M1 or M2; {} is a triangle pattern, \
             whose cells are planar already: drop the planarity tolerance or choose M1 or M2",
            options.pattern
        ))),
        Some(t) if !(t.is_finite() && t > 0.0) => Err(GridError::InvalidOptions(format!(
            "the planarity tolerance must be finite and positive (0.001 is 0.1 %), not {t}"
        ))),
        _ => Ok(()),
    }
}

/// Distances of `report` to world units.
pub(crate) fn report_to_world(report: &mut PlanarReport, frame: Frame) {
    report.max_surface_distance = frame.length_to_world(report.max_surface_distance);
    report.mean_surface_distance = frame.length_to_world(report.mean_surface_distance);
}

/// The warning for quads left beyond the tolerance: by how much, and what to try.
pub(crate) fn warning(report: &PlanarReport) -> Option<GridWarning> {
    if report.reached || report.cancelled {
        return None;
    }
    let beyond = report
        .cell_planarity
        .iter()
        .flatten()
        .filter(|&&p| p > report.tolerance)
        .count();
    let why = if report.hit_step_limit {
        "the planarity stage hit its step limit"
    } else {
        "the surface pull and regularity allow no more at the stiffest plane weight"
    };
    Some(GridWarning {
        kind: WarningKind::Planarity,
        message: format!(
            "{beyond} of {} quads are beyond the planarity tolerance {:.3} %: the largest is \
             {:.3} % (missed by {:.3} %), mean {:.3} %, nodes up to {:.4} off the surface; {why} \
             (a surface whose grid does not follow a conjugate net cannot have planar quads on \
             it): lower the surface or regularity weight, or raise the tolerance",
            report.after.quads,
            100.0 * report.tolerance,
            100.0 * report.after.max,
            100.0 * report.missed_by,
            100.0 * report.after.mean,
            report.max_surface_distance,
        ),
    })
}
