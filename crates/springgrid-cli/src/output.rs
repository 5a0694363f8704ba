//! What `generate` writes: grid.obj, grid.json and grid.svg.

use std::fs;
use std::io::BufWriter;
use std::path::Path;

use serde::Serialize;
use springgrid::{GridOptions, GridResult, QualityReport, RelaxOptions, Schedule};
use springgrid_io::{ColourBy, SvgOptions, View, grid_svg, write_grid_obj};

/// The headline numbers of a quality report.
#[derive(Debug, Serialize)]
pub struct QualitySummary {
    pub q_mean: Option<f64>,
    pub q_std: Option<f64>,
    pub q_min: Option<f64>,
    pub delta_mean: Option<f64>,
    pub delta_max: Option<f64>,
    pub edge_length_mean: Option<f64>,
    pub singular_vertices: usize,
    pub interior_vertices: usize,
    pub cells: usize,
    pub nodes: usize,
}

impl From<&QualityReport> for QualitySummary {
    fn from(q: &QualityReport) -> Self {
        Self {
            q_mean: q.q_mean,
            q_std: q.q_std,
            q_min: q.q_min,
            delta_mean: q.delta_mean,
            delta_max: q.delta_max,
            edge_length_mean: q.edge_length_mean,
            singular_vertices: q.singular_vertices,
            interior_vertices: q.interior_vertices,
            cells: q.cell_count,
            nodes: q.node_count,
        }
    }
}

#[derive(Debug, Serialize)]
struct Settings<'a> {
    input: &'a str,
    requested: &'a GridOptions,
    n: usize,
    m: usize,
    pattern: String,
    line_pair: springgrid::LinePair,
    phase: springgrid::DiagonalPhase,
    /// Everything the pipeline settled on (size control, curve ratio, counts tried).
    resolved: &'a springgrid::Resolved,
    /// What was chosen and why, as a sentence.
    why: String,
    node_adjustment: &'a RelaxOptions,
    relaxation: &'a RelaxOptions,
}

/// One warning as `grid.json` lists it.
#[derive(Debug, Serialize)]
struct WarningJson<'a> {
    /// [`springgrid::WarningKind::name`].
    kind: &'static str,
    /// [`springgrid::WarningKind::code`], the C ABI's `SG_WARNING_*`.
    code: u32,
    message: &'a str,
}

#[derive(Debug, Serialize)]
struct GridJson<'a> {
    springgrid_version: &'static str,
    settings: Settings<'a>,
    /// What to look at before trusting the grid; empty when there is nothing.
    warnings: Vec<WarningJson<'a>>,
    nodes: Vec<[f64; 3]>,
    edges: Vec<[u32; 2]>,
    faces: Vec<&'a [u32]>,
    face_q: &'a [f64],
    /// Per face, its planarity (diagonal distance over mean diagonal); `null` for a triangle.
    face_planarity: Vec<Option<f64>>,
    vertex_delta: Vec<Option<f64>>,
    quality: QualitySummary,
    node_adjustment: springgrid::relaxation::RelaxReport,
    relaxation: springgrid::relaxation::RelaxReport,
    lscm_angle_distortion_max_deg: Option<f64>,
    /// The member and node schedule (`schedule_output.rs`).
    schedule: crate::schedule_output::ScheduleJson<'a>,
    /// The planarity stage's report, without its per-cell list (that is `face_planarity`);
    /// `null` unless `--planar` asked for it.
    planarity: Option<PlanarJson>,
}

/// [`springgrid::PlanarReport`] as `grid.json` keeps it.
#[derive(Debug, Serialize)]
struct PlanarJson {
    tolerance: f64,
    reached: bool,
    missed_by: f64,
    mean: f64,
    max: f64,
    before_mean: f64,
    before_max: f64,
    max_surface_distance: f64,
    mean_surface_distance: f64,
    iterations: usize,
    plane_weight: f64,
    max_move: f64,
    settled: bool,
    hit_step_limit: bool,
    /// The solver whose grid was kept (`sliding` or `projection`).
    solver: &'static str,
    /// Whether the sliding solver's regularity guard stopped its stiffening.
    guarded: bool,
}

/// Writes `grid.obj`, `grid.json` and `grid.svg` into `dir`, and the schedule's
/// `schedule.csv`, `nodes.csv` and `lengths.svg`.
pub fn write_all(
    dir: &Path,
    input: &str,
    options: &GridOptions,
    r: &GridResult,
    schedule: &Schedule,
    colour: ColourBy,
) -> Result<(), String> {
    fs::create_dir_all(dir).map_err(|e| format!("cannot create {}: {e}", dir.display()))?;
    let obj_path = dir.join("grid.obj");
    let file = fs::File::create(&obj_path)
        .map_err(|e| format!("cannot write {}: {e}", obj_path.display()))?;
    write_grid_obj(&r.grid, &mut BufWriter::new(file))
        .map_err(|e| format!("cannot write {}: {e}", obj_path.display()))?;

    let json = GridJson {
        springgrid_version: env!("CARGO_PKG_VERSION"),
        settings: Settings {
            input,
            requested: options,
            n: r.resolved.n,
            m: r.resolved.m,
            pattern: r.resolved.pattern.to_string(),
            line_pair: r.resolved.line_pair,
            phase: r.resolved.phase,
            resolved: &r.resolved,
            why: r.resolved.why(),
            node_adjustment: &options.node_adjustment,
            relaxation: &options.relaxation,
        },
        warnings: r
            .warnings
            .iter()
            .map(|w| WarningJson {
                kind: w.kind.name(),
                code: w.kind.code(),
                message: &w.message,
            })
            .collect(),
        nodes: r.grid.nodes.iter().map(|p| p.to_array()).collect(),
        edges: r.grid.edges().into_iter().map(|(a, b)| [a, b]).collect(),
        faces: r.grid.cells.iter().map(|c| c.nodes()).collect(),
        face_q: &r.quality.cell_q,
        face_planarity: springgrid::planarity::cell_planarity(&r.grid),
        vertex_delta: r
            .quality
            .vertex_fluency
            .iter()
            .map(|v| v.map(|v| v.delta))
            .collect(),
        quality: QualitySummary::from(&r.quality),
        node_adjustment: r.node_adjustment,
        relaxation: r.relaxation,
        lscm_angle_distortion_max_deg: r.lscm_angle_distortion.map(f64::to_degrees),
        schedule: schedule.into(),
        planarity: r.planar.as_ref().map(|p| PlanarJson {
            tolerance: p.tolerance,
            reached: p.reached,
            missed_by: p.missed_by,
            mean: p.after.mean,
            max: p.after.max,
            before_mean: p.before.mean,
            before_max: p.before.max,
            max_surface_distance: p.max_surface_distance,
            mean_surface_distance: p.mean_surface_distance,
            iterations: p.iterations,
            plane_weight: p.plane_weight,
            max_move: p.max_move,
            settled: p.settled,
            hit_step_limit: p.hit_step_limit,
            solver: p.solver.name(),
            guarded: p.guarded,
        }),
    };
    let json_path = dir.join("grid.json");
    let text = serde_json::to_string_pretty(&json)
        .map_err(|e| format!("cannot encode the report: {e}"))?;
    fs::write(&json_path, text)
        .map_err(|e| format!("cannot write {}: {e}", json_path.display()))?;

    let title = format!("springgrid {} {}", r.resolved.pattern, input);
    crate::schedule_output::write_schedule(
        dir,
        schedule,
        &r.grid.nodes,
        &format!("member lengths, {} {}", r.resolved.pattern, input),
    )?;
    write_svg(&dir.join("grid.svg"), &r.grid, &r.quality, colour, &title)
}

/// Writes an axonometric picture of `grid` coloured by `colour`.
pub fn write_svg(
    path: &Path,
    grid: &springgrid::Grid,
    report: &QualityReport,
    colour: ColourBy,
    title: &str,
) -> Result<(), String> {
    let svg = grid_svg(
        grid,
        report,
        &SvgOptions::DEFAULT
            .with_colour_by(colour)
            .with_view(View::Axonometric)
            .with_title(title),
    );
    fs::write(path, svg).map_err(|e| format!("cannot write {}: {e}", path.display()))
}
