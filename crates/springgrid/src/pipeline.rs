//! The whole spring net-like method (paper sections 5.1-5.3, 7): parameterization -> initial
//! grid -> node adjustment -> node connection -> (filtering) -> relaxation -> quality. The
//! first two stages are the topology's [`crate::layout`] (a four-sided patch, a ring or a
//! three-sided surface); every later stage is this module's, the same for all of them.

use springgrid_connect::{ConnectOptions, ConnectedGrid, Pattern, connect};
use springgrid_filter::{NodeHold, filter, flat_trim_triangles};
use springgrid_geometry::{
    CornerSpec, DVec3, Grid, NodeMatrix, Polyline, SurfaceIndex, SurfaceMesh,
};
use springgrid_quality::{QualityReport, evaluate};
use springgrid_relax::{
    Constraints, PointConstraint, RelaxReport, SpringNet, relax, size_control_springs,
};

use crate::error::GridError;
use crate::frame::Frame;
use crate::inputs::{Anchor, GridInputs};
use crate::layout::{Hold, Layout, lay_out, resolve_topology};
use crate::options::{GridOptions, GridSize, SizeControl, Topology};
use crate::progress::go;
use crate::stage::{Resolved, Stage};
use crate::warnings::{Checked, GridWarning, WarningKind, check};

/// Everything [`generate`] produced.
#[derive(Debug, Clone)]
pub struct GridResult {
    /// The final grid.
    pub grid: Grid,
    /// Its quality indexes.
    pub quality: QualityReport,
    /// Grid lines through interior nodes (triples of consecutive nodes).
    pub lines: Vec<[u32; 3]>,
    /// For each grid node, its `(row, column)` in the node matrix.
    pub matrix_node: Vec<(u32, u32)>,
    /// The settled counts and choices.
    pub resolved: Resolved,
    /// The initial node matrix (before node adjustment): `(m + 2) x (n + 2)`, or `(m + 2) x n`
    /// and periodic for a ring. A three-sided surface's lattice or patches are laid out by
    /// their lattice coordinates, with the unused slots at the origin.
    pub initial: NodeMatrix,
    /// The curves boundary nodes are held on: a patch's four sides `[row 0, last column, last
    /// row, column 0]`, a ring's loops `[inner, outer]`, then any trim curves.
    pub curves: Vec<Polyline>,
    /// The constraints of the final relaxation: per node its curve (into `curves`), and the
    /// point constraints (corners, anchors).
    pub constraints: Constraints,
    /// How node adjustment ended (all zero when the layout needs none: a three-sided
    /// triangle lattice).
    pub node_adjustment: RelaxReport,
    /// How the final relaxation ended.
    pub relaxation: RelaxReport,
    /// Largest angle distortion of the LSCM map, radians (`None` for a ring, which uses its
    /// cylinder map).
    pub lscm_angle_distortion: Option<f64>,
    /// How the planarity stage ended (`None` unless [`GridOptions::planar`] asked for it);
    /// the grid, its quality and these warnings are of the planar grid.
    pub planar: Option<springgrid_planar::PlanarReport>,
    /// What to look at before trusting the grid (folded cells, slivers, nodes off the
    /// surface, a missed edge length, a step limit hit); empty for a clean grid.
    pub warnings: Vec<GridWarning>,
}

impl GridResult {
    /// Every position back in world units.
    fn scale_to_world(&mut self, frame: Frame) {
        frame.points_to_world(&mut self.grid.nodes);
        frame.points_to_world(&mut self.initial.positions);
        self.curves = self
            .curves
            .iter()
            .map(|c| frame.polyline_to_world(c))
            .collect();
        self.constraints.curves = self
            .constraints
            .curves
            .iter()
            .map(|c| frame.polyline_to_world(c))
            .collect();
        for p in &mut self.constraints.points {
            p.target = frame.to_world(p.target);
        }
        if let Some(p) = &mut self.planar {
            crate::planar::report_to_world(p, frame);
        }
    }
}

/// Runs the whole method: a four-sided patch, a ring or a three-sided surface, as the
/// surface's boundary (or [`GridOptions::topology`]) says, with no trims or anchors. See [`generate_with`].
///
/// # Errors
/// [`GridError`] naming the stage that refused; no partial result.
pub fn generate(
    mesh: &SurfaceMesh,
    options: &GridOptions,
    progress: &mut dyn FnMut(Stage, usize, f64) -> bool,
) -> Result<GridResult, GridError> {
    generate_with(mesh, &GridInputs::default(), options, progress)
}

/// Runs the whole method with trims and anchors.
///
/// `progress(stage, iteration, residual)` is called at each stage start (iteration 0), after
/// each line of the initial grid (iteration: lines done; the third argument: the fraction
/// done) and after each relaxation step (the residual); returning `false` cancels with
/// [`GridError::Cancelled`].
///
/// # Errors
/// [`GridError`] naming the stage that refused, or the input (a trim off the surface, an
/// anchor far from it); [`GridError::InvalidOptions`] naming an option (or the trims) the
/// surface's topology cannot honour, and the topology, before any stage runs; no partial
/// result.
pub fn generate_with(
    mesh: &SurfaceMesh,
    inputs: &GridInputs,
    options: &GridOptions,
    progress: &mut dyn FnMut(Stage, usize, f64) -> bool,
) -> Result<GridResult, GridError> {
    validate_options(options)?;
    let frame = Frame::of(mesh)?;
    let local = frame.mesh(mesh)?;
    // One closest-point index for every run of the count search and the checks after it.
    let surface = SurfaceIndex::new(&local);
    let mut result = run(
        &local,
        &surface,
        &frame.inputs(inputs),
        &frame.options(options),
        progress,
    )
    .map_err(|e| frame.error_to_world(e))?;
    crate::planar::planar_stage(&mut result, &surface, options, progress)?;
    let mut warnings = check(&Checked {
        grid: &result.grid,
        quality: &result.quality,
        mesh: &local,
        surface: &surface,
        edge_length: match options.size {
            GridSize::EdgeLength(l) => Some(l),
            GridSize::Counts { .. } => None,
        },
        frame,
        corners_given: options.corners != CornerSpec::Auto,
        held: &result
            .constraints
            .points
            .iter()
            .map(|p| p.node)
            .collect::<Vec<_>>(),
    });
    // Node adjustment's step limit is by design (the connected grid is relaxed again with
    // its own cells); the final relaxation's, with nodes still moving by more than
    // STEP_LIMIT_RESIDUAL of an edge per step, is a grid that did not finish.
    for (stage, report) in [(Stage::Relaxation, &result.relaxation)] {
        if report.hit_step_limit && report.residual > STEP_LIMIT_RESIDUAL {
            warnings.push(GridWarning {
                kind: WarningKind::StepLimit,
                message: format!(
                    "{} stopped at its step limit ({} steps) with the residual at {:.2e} of an \
                     edge per step: raise max_iterations for a finished grid",
                    stage.name(),
                    report.iterations,
                    report.residual
                ),
            });
        }
    }
    if !frame.is_identity() {
        result.scale_to_world(frame);
        // The frame's scale is a power of two: the same bits as evaluating the world grid.
        result.quality.scale_lengths(frame.scale());
    }
    warnings.extend(result.planar.as_ref().and_then(crate::planar::warning));
    result.warnings = warnings;
    Ok(result)
}

/// Residual (relative to the mean edge) above which a relaxation stopped by its step limit is
/// warned of as unfinished ([`WarningKind::StepLimit`]).
pub const STEP_LIMIT_RESIDUAL: f64 = 1e-2;

/// Graded grids of at most this many nodes try their eight neighbouring counts and keep the
/// best (README, "Grading by default").
pub const COUNT_SEARCH_MAX_NODES: usize = 20_000;

/// The pipeline in the working frame; the quality and warnings are the caller's.
///
/// Where automatic size control graded the cells (a narrowing surface, an edge-length
/// request), the counts of the formula are a starting point: the eight neighbouring
/// `(n ± 1, m ± 1)` are run too (with the first run's phase and line pair, so M4 keeps the
/// corner split it chose; M2 on an untrimmed patch tries `(n ± 2, m ± 2)`, which keep the
/// parities that decide its corner split), and the grid with the best mean q whose mean edge is within 5 % of the request is kept (or
/// the nearest in edge length when none is). Skipped above [`COUNT_SEARCH_MAX_NODES`].
fn run(
    mesh: &SurfaceMesh,
    surface: &SurfaceIndex,
    inputs: &GridInputs,
    options: &GridOptions,
    progress: &mut dyn FnMut(Stage, usize, f64) -> bool,
) -> Result<GridResult, GridError> {
    let first = run_once(mesh, surface, inputs, options, progress)?;
    let r = first.resolved;
    let GridSize::EdgeLength(l) = options.size else {
        return Ok(first);
    };
    if !(options.size_control == SizeControl::Auto
        && r.size_control
        && r.topology == Topology::Patch
        && first.grid.nodes.len() <= COUNT_SEARCH_MAX_NODES)
    {
        return Ok(first);
    }
    let fixed = GridOptions {
        size_control: SizeControl::On,
        phase: Some(r.phase),
        line_pair: Some(r.line_pair),
        ..*options
    };
    let score = |g: &GridResult| {
        let mean = g.quality.edge_length_mean.unwrap_or(0.0);
        let within = ((mean - l) / l).abs() <= 0.05;
        (
            within,
            if within {
                g.quality.q_mean.unwrap_or(0.0)
            } else {
                -(mean - l).abs()
            },
        )
    };
    let mut best = first;
    let mut tried = 1;
    // The diagrid's counts carry its corner split in their parity (the patch layout's
    // `diagrid_choice`, untrimmed): its neighbours are two counts away.
    let step: i64 = if options.pattern.is_diagrid() && inputs.trims.is_empty() {
        2
    } else {
        1
    };
    for dn in [-step, 0, step] {
        for dm in [-step, 0, step] {
            let (n, m) = (r.n as i64 + dn, r.m as i64 + dm);
            if (dn, dm) == (0, 0) || n < 1 || m < 1 {
                continue;
            }
            let o = fixed.with_size(GridSize::Counts {
                n: n as usize,
                m: m as usize,
            });
            let candidate = run_once(mesh, surface, inputs, &o, progress)?;
            tried += 1;
            let (a, b) = (score(&candidate), score(&best));
            if (a.0, a.1) > (b.0, b.1) {
                best = candidate;
            }
        }
    }
    best.resolved.size_control = true;
    best.resolved.curve_ratio = r.curve_ratio;
    best.resolved.counts_tried = tried;
    Ok(best)
}

/// One run of the pipeline at the options' counts: the topology's layout, then the same later
/// stages for every topology (node adjustment and connection unless the layout is connected
/// already, filtering with trims, relaxation, quality).
fn run_once(
    mesh: &SurfaceMesh,
    surface: &SurfaceIndex,
    inputs: &GridInputs,
    options: &GridOptions,
    progress: &mut dyn FnMut(Stage, usize, f64) -> bool,
) -> Result<GridResult, GridError> {
    let topology = resolve_topology(mesh, options.topology, options.corners)?;
    let anchors = inputs.validated_anchors(mesh, surface)?;
    let layout = lay_out(mesh, topology, inputs, options, progress)?;
    finite(Stage::InitialGrid, &layout.nodes.positions)?;
    let trims = inputs.plane_trims(mesh, surface, &layout.plane)?;
    let Layout {
        nodes: initial,
        mut curves,
        hold,
        connected,
        resolved,
        plane,
        distortion,
    } = layout;

    go(progress, Stage::NodeAdjustment)?;
    let (node_adjustment, adjusted, connected) = match connected {
        // Already the connected grid, relaxed once with its own cells.
        Some(c) => {
            go(progress, Stage::Connection)?;
            (RelaxReport::default(), None, c)
        }
        None => {
            let (report, adjusted) = adjust_nodes(
                &initial, &hold, &curves, &anchors, &resolved, topology, surface, options, progress,
            )?;
            go(progress, Stage::Connection)?;
            let c = connect(
                &adjusted,
                &ConnectOptions {
                    pattern: options.pattern,
                    phase: resolved.phase,
                },
            )?;
            (report, Some(adjusted), c)
        }
    };
    let ConnectedGrid {
        mut grid,
        mut matrix_node,
        mut lines,
    } = connected;
    let mut trim_node = Vec::new();
    // Per node of the trimmed grid, its node before (a connected layout's hold is per node).
    let mut trimmed_from: Option<Vec<u32>> = None;
    // The first trim curve's index in `curves` (the curves after the surface's own).
    let mut first_trim_curve = u32::MAX;
    if !trims.is_empty() {
        go(progress, Stage::Filtering)?;
        let node_uv = plane.project(mesh, surface, &grid.nodes);
        let f = filter(&grid, &node_uv, &trims, plane.period, &options.filter)
            .map_err(|e| GridError::InvalidInput(e.to_string()))?;
        lines = f.carry_lines(&lines);
        matrix_node = f
            .node_origin
            .iter()
            .map(|&o| matrix_node[o as usize])
            .collect();
        let base = curves.len() as u32;
        first_trim_curve = base;
        let spacing = 0.25 * mesh.mean_edge();
        curves.extend(
            inputs
                .trims
                .iter()
                .map(|t| t.draped_polyline(surface, spacing)),
        );
        trim_node = f.trim_node.iter().map(|t| t.map(|k| base + k)).collect();
        trimmed_from = Some(f.node_origin);
        grid = f.grid;
    }

    if options.uniform {
        // A uniform lattice is cut by the surface's own loops (curve 0 on), a trim's way.
        first_trim_curve = 0;
    }
    finite(Stage::Connection, &grid.nodes)?;
    go(progress, Stage::Relaxation)?;
    let mut constraints = hold.constraints(&initial, &matrix_node, &curves);
    if let (Hold::Nodes { .. }, Some(origin)) = (&hold, &trimmed_from) {
        // A connected layout's hold names the nodes before the trims cut them.
        constraints = constraints.restricted(origin);
    }
    for (i, t) in trim_node.iter().enumerate() {
        // A node on a created boundary follows its trim; one still on the surface's own
        // boundary keeps that curve.
        if t.is_some() && constraints.node_curve[i].is_none() {
            constraints.node_curve[i] = *t;
        }
    }
    anchor_nodes(&mut constraints, &grid.nodes, &matrix_node, &anchors)?;
    let spring_net = |grid: &Grid, lines: &[[u32; 3]]| -> Result<SpringNet, GridError> {
        let mut net = SpringNet::new(grid).with_lines(lines.to_vec());
        // A uniform lattice has no node matrix to coarsen (a ring's is cut and turned at its
        // seam): the multilevel solver runs Verlet there. Measured on the examples, Verlet
        // converges in 176-1,504 steps where multilevel stalled on the cut matrix and fell
        // back, and on a narrow funnel the fallback drifted round the ring to the step limit.
        if !options.uniform {
            net = net
                .with_matrix_nodes(
                    matrix_node.clone(),
                    initial.periodic.then_some(initial.cols as u32),
                )
                .map_err(GridError::InvalidOptions)?;
        }
        // Size control follows the adjusted node matrix's grid curves; a connected layout
        // has none, and refuses size control (its `resolved.size_control` is false).
        if let (true, Some(adjusted)) = (resolved.size_control, &adjusted) {
            let c = &options.relaxation.coefficients;
            let (slack, k) = size_control_springs(
                adjusted,
                &matrix_node,
                net.edges(),
                c.f_g,
                c.k_g,
                options.pattern.is_diagrid(),
            );
            net = net
                .with_edge_springs(slack, k)
                .map_err(GridError::InvalidOptions)?;
        }
        Ok(net)
    };
    let relaxation_options = options.relaxation_options(topology);
    let net = spring_net(&grid, &lines)?;
    let mut relaxation = relax_stage(
        Stage::Relaxation,
        &mut grid,
        &net,
        surface,
        &constraints,
        &relaxation_options,
        progress,
    )?;
    finite(Stage::Relaxation, &grid.nodes)?;

    let mut quality = evaluate(&grid);
    if first_trim_curve != u32::MAX {
        let shaved =
            shave_flat_trim_triangles(&grid, &quality, &lines, &constraints, first_trim_curve);
        if let Some((mut g, l, c)) = shaved {
            // The same stage going on: its steps count on from the first run's.
            let net = spring_net(&g, &l)?;
            let done = relaxation.iterations;
            let again = relax_stage(
                Stage::Relaxation,
                &mut g,
                &net,
                surface,
                &c,
                &relaxation_options,
                &mut |stage, it, r| progress(stage, done + it, r),
            )?;
            finite(Stage::Relaxation, &g.nodes)?;
            let q = evaluate(&g);
            // Kept only where the lowest cell along the trims rose.
            let trim_min = |g: &Grid, q: &QualityReport, c: &Constraints| {
                trim_min_q(g, q, c, first_trim_curve)
            };
            if trim_min(&g, &q, &c) > trim_min(&grid, &quality, &constraints) {
                relaxation = RelaxReport {
                    iterations: relaxation.iterations + again.iterations,
                    ..again
                };
                (grid, lines, constraints, quality) = (g, l, c, q);
            }
        }
    }
    go(progress, Stage::Quality)?;
    Ok(GridResult {
        grid,
        quality,
        lines,
        matrix_node,
        resolved,
        initial,
        curves,
        constraints,
        node_adjustment,
        relaxation,
        lscm_angle_distortion: distortion,
        planar: None,
        warnings: Vec::new(),
    })
}

/// Below this q a triangle flattened against a trim is shaved off (issue 10's rule along the
/// trims).
const SHAVE_BELOW_Q: f64 = 0.5;

/// The grid, lines and constraints with the flat triangles on the trims shaved off
/// ([`springgrid_filter::flat_trim_triangles`]): each removed, its apex held on the trim
/// curve from then on and the grid lines through the apex or along the base dropped; `None`
/// when there is none.
fn shave_flat_trim_triangles(
    grid: &Grid,
    quality: &QualityReport,
    lines: &[[u32; 3]],
    constraints: &Constraints,
    first_trim_curve: u32,
) -> Option<(Grid, Vec<[u32; 3]>, Constraints)> {
    let pointed: std::collections::HashSet<u32> =
        constraints.points.iter().map(|p| p.node).collect();
    let hold: Vec<NodeHold> = (0..grid.nodes.len() as u32)
        .map(|v| match constraints.node_curve[v as usize] {
            _ if pointed.contains(&v) => NodeHold::Point,
            Some(c) => NodeHold::Curve {
                c,
                trim: c >= first_trim_curve,
            },
            None => NodeHold::Free,
        })
        .collect();
    let found = flat_trim_triangles(grid, &quality.cell_q, &hold, SHAVE_BELOW_Q);
    if found.is_empty() {
        return None;
    }
    let mut c = constraints.clone();
    let mut gone = vec![false; grid.cells.len()];
    for &(cell, apex, curve) in &found {
        gone[cell] = true;
        c.node_curve[apex as usize] = Some(curve);
    }
    let g = Grid {
        nodes: grid.nodes.clone(),
        cells: (grid.cells.iter().zip(&gone))
            .filter(|(_, gone)| !**gone)
            .map(|(cell, _)| *cell)
            .collect(),
    };
    // A line through an apex, or along a shaved triangle's base (an edge no cell has now).
    let apexes: Vec<u32> = found.iter().map(|f| f.1).collect();
    let bases: Vec<(u32, u32)> = found
        .iter()
        .map(|&(cell, apex, _)| {
            let v: Vec<u32> = grid.cells[cell]
                .nodes()
                .iter()
                .copied()
                .filter(|&x| x != apex)
                .collect();
            (v[0].min(v[1]), v[0].max(v[1]))
        })
        .collect();
    let on_base = |a: u32, b: u32| bases.contains(&(a.min(b), a.max(b)));
    let l = lines
        .iter()
        .filter(|l| !apexes.contains(&l[1]) && !on_base(l[0], l[1]) && !on_base(l[1], l[2]))
        .copied()
        .collect();
    Some((g, l, c))
}

/// The lowest q of a cell with a node on a trim curve (curves from `first_trim_curve` on).
fn trim_min_q(
    grid: &Grid,
    quality: &QualityReport,
    constraints: &Constraints,
    first_trim_curve: u32,
) -> f64 {
    grid.cells
        .iter()
        .zip(&quality.cell_q)
        .filter(|(cell, _)| {
            cell.nodes()
                .iter()
                .any(|&v| constraints.node_curve[v as usize].is_some_and(|c| c >= first_trim_curve))
        })
        .map(|(_, &q)| q)
        .fold(f64::INFINITY, f64::min)
}

/// Node adjustment (paper 5.2): the initial node matrix relaxed as a quad grid, its boundary
/// held as `hold` says; returns the report and the adjusted matrix.
#[allow(clippy::too_many_arguments)]
fn adjust_nodes(
    initial: &NodeMatrix,
    hold: &Hold,
    curves: &[Polyline],
    anchors: &[Anchor],
    resolved: &Resolved,
    topology: Topology,
    surface: &SurfaceIndex,
    options: &GridOptions,
    progress: &mut dyn FnMut(Stage, usize, f64) -> bool,
) -> Result<(RelaxReport, NodeMatrix), GridError> {
    let mut quad = initial.quad_grid();
    let quad_lines = connect(initial, &ConnectOptions::DEFAULT.with_pattern(Pattern::M1))?.lines;
    let all = initial.coordinates();
    let mut constraints = hold.constraints(initial, &all, curves);
    anchor_nodes(&mut constraints, &quad.nodes, &all, anchors)?;
    let mut net = SpringNet::new(&quad)
        .with_lines(quad_lines)
        .with_matrix_nodes(all.clone(), initial.periodic.then_some(initial.cols as u32))
        .map_err(GridError::InvalidOptions)?;
    if resolved.size_control {
        let c = &options.node_adjustment.coefficients;
        let (slack, k) = size_control_springs(initial, &all, net.edges(), c.f_g, c.k_g, false);
        net = net
            .with_edge_springs(slack, k)
            .map_err(GridError::InvalidOptions)?;
    }
    let adjustment_options = options.node_adjustment_options(topology);
    let report = relax_stage(
        Stage::NodeAdjustment,
        &mut quad,
        &net,
        surface,
        &constraints,
        &adjustment_options,
        progress,
    )?;
    finite(Stage::NodeAdjustment, &quad.nodes)?;
    Ok((
        report,
        NodeMatrix {
            positions: quad.nodes,
            ..initial.clone()
        },
    ))
}

/// One relaxation run reported to `progress` as `stage`; cancelling it is
/// [`GridError::Cancelled`].
fn relax_stage(
    stage: Stage,
    grid: &mut Grid,
    net: &SpringNet,
    surface: &SurfaceIndex,
    constraints: &Constraints,
    options: &springgrid_relax::RelaxOptions,
    progress: &mut dyn FnMut(Stage, usize, f64) -> bool,
) -> Result<RelaxReport, GridError> {
    let mut cancelled = false;
    let report = relax(grid, net, surface, constraints, options, &mut |it, r| {
        let go_on = progress(stage, it, r);
        cancelled |= !go_on;
        go_on
    })?;
    if cancelled {
        return Err(GridError::Cancelled);
    }
    Ok(report)
}

/// Holds the node nearest each anchor (or the anchor's own matrix node) on it; an anchor
/// replaces a corner's or merged vertex's point constraint on the same node.
///
/// # Errors
/// [`GridError::InvalidInput`] for a named node the grid does not have (outside the matrix,
/// left out by the M2 diagrid, or removed by the trims) and for two anchors on one node.
fn anchor_nodes(
    constraints: &mut Constraints,
    nodes: &[DVec3],
    matrix_node: &[(u32, u32)],
    anchors: &[Anchor],
) -> Result<(), GridError> {
    let mut held: Vec<(u32, usize)> = Vec::with_capacity(anchors.len());
    for (k, a) in anchors.iter().enumerate() {
        let node = match a.node {
            Some(rc) => matrix_node.iter().position(|&x| x == rc).ok_or_else(|| {
                GridError::InvalidInput(format!(
                    "anchor {k} names node (row {}, column {}), which this grid does not have \
                     (outside the node matrix, left out by the pattern, or trimmed away)",
                    rc.0, rc.1
                ))
            })?,
            None => (0..nodes.len())
                .min_by(|&i, &j| {
                    nodes[i]
                        .distance_squared(a.point)
                        .total_cmp(&nodes[j].distance_squared(a.point))
                })
                .unwrap_or(0),
        } as u32;
        if let Some(&(_, other)) = held.iter().find(|h| h.0 == node) {
            return Err(GridError::InvalidInput(format!(
                "anchors {other} and {k} both hold node {node}: keep anchors at least a cell apart"
            )));
        }
        held.push((node, k));
        constraints.points.retain(|p| p.node != node);
        constraints.points.push(PointConstraint {
            node,
            target: a.point,
        });
    }
    Ok(())
}

fn validate_options(o: &GridOptions) -> Result<(), GridError> {
    crate::planar::refuse(o)?;
    match o.size {
        GridSize::Counts { n, m } if n == 0 || m == 0 || n > 5000 || m > 5000 => Err(
            GridError::InvalidOptions(format!("n = {n}, m = {m}: each must be between 1 and 5000")),
        ),
        GridSize::EdgeLength(l) if !(l.is_finite() && l > 0.0) => Err(GridError::InvalidOptions(
            format!("the edge length must be finite and positive, not {l}"),
        )),
        _ => Ok(()),
    }
}

/// Turns a non-finite coordinate left by `stage` into an error naming the stage, so that no
/// NaN grid is ever returned as a success.
fn finite(stage: Stage, points: &[DVec3]) -> Result<(), GridError> {
    match points.iter().position(|p| !p.is_finite()) {
        None => Ok(()),
        Some(i) => Err(GridError::NonFinite {
            stage,
            node: i,
            count: points.iter().filter(|p| !p.is_finite()).count(),
        }),
    }
}
