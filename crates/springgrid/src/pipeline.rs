//! The whole spring net-like method (paper sections 5.1-5.3, 7): parameterization -> initial
//! grid -> node adjustment -> node connection -> (filtering) -> relaxation -> quality, on a
//! four-sided patch or a ring.

use serde::{Deserialize, Serialize};
use springgrid_connect::{ConnectOptions, ConnectedGrid, DiagonalPhase, Pattern, connect};
use springgrid_filter::filter;
use springgrid_geometry::{
    CornerSpec, DVec3, Grid, NodeMatrix, Polyline, SurfaceIndex, SurfaceMesh,
};
use springgrid_initial::LinePair;
use springgrid_quality::{QualityReport, evaluate};
use springgrid_relax::{
    Constraints, PointConstraint, RelaxReport, SpringNet, relax, size_control_springs,
};

use crate::error::GridError;
use crate::frame::Frame;
use crate::inputs::{Anchor, GridInputs};
use crate::layout::{Layout, patch_layout, resolve_topology, ring_layout};
use crate::options::{GridOptions, GridSize, SizeControl, Topology};
use crate::warnings::{Checked, GridWarning, WarningKind, check};

/// A pipeline stage, as reported to the progress callback.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
pub enum Stage {
    /// LSCM parameterization.
    Parameterization,
    /// The initial structured grid.
    InitialGrid,
    /// Relaxation of the initial quad grid.
    NodeAdjustment,
    /// Node connection into the pattern.
    Connection,
    /// Filtering against the trim curves (only with trims).
    Filtering,
    /// Relaxation of the connected grid.
    Relaxation,
    /// Quality indexes.
    Quality,
}

impl Stage {
    /// A short name for messages.
    pub fn name(self) -> &'static str {
        match self {
            Stage::Parameterization => "parameterization",
            Stage::InitialGrid => "initial grid",
            Stage::NodeAdjustment => "node adjustment",
            Stage::Connection => "connection",
            Stage::Filtering => "filtering",
            Stage::Relaxation => "relaxation",
            Stage::Quality => "quality",
        }
    }
}

/// The counts and choices the pipeline settled on.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Resolved {
    /// Patch or ring.
    pub topology: Topology,
    /// Interior lines `n` (a ring: nodes around; three-sided: divisions per side of the
    /// triangle lattice, or per half side of the three quad patches).
    pub n: usize,
    /// Interior polylines `m` (a ring: interior rings; three-sided: equal to `n`).
    pub m: usize,
    /// The divided pair of sides.
    pub line_pair: LinePair,
    /// The diagonal phase.
    pub phase: DiagonalPhase,
    /// The pattern.
    pub pattern: Pattern,
    /// Whether the grid-edge springs follow their grid curves (Eqs. 15-17).
    pub size_control: bool,
    /// Longest over shortest grid curve of the first initial grid, across and along (the
    /// larger); beyond [`GridOptions::GRADING_RATIO`] automatic size control grades the
    /// cells. 1 where it was not measured (rings, three-sided lattices).
    pub curve_ratio: f64,
    /// How many `(n, m)` were run to choose these (1: the formula's alone; more when a
    /// graded grid searched its neighbouring counts).
    pub counts_tried: usize,
}

impl Resolved {
    /// A sentence saying what was chosen and why (the CLI prints it, `grid.json` keeps it).
    pub fn why(&self) -> String {
        let grading = if self.size_control {
            if self.curve_ratio > GridOptions::GRADING_RATIO {
                format!(
                    "the grid curves differ {:.2} times in length (over {}): cells grade with \
                     size control (Eqs. 15-17)",
                    self.curve_ratio,
                    GridOptions::GRADING_RATIO
                )
            } else {
                "size control (Eqs. 15-17) as asked".to_string()
            }
        } else if self.curve_ratio > 1.0 {
            format!(
                "the grid curves differ {:.2} times in length (at most {}): uniform grid-edge \
                 springs (Eq. 2)",
                self.curve_ratio,
                GridOptions::GRADING_RATIO
            )
        } else {
            "uniform grid-edge springs (Eq. 2)".to_string()
        };
        let search = if self.counts_tried > 1 {
            format!(
                "; n = {}, m = {} the best of {} neighbouring counts",
                self.n, self.m, self.counts_tried
            )
        } else {
            String::new()
        };
        format!(
            "{} topology, pattern {}, lines on the {} pair of sides; {grading}{search}",
            self.topology.name(),
            self.pattern,
            match self.line_pair {
                LinePair::First => "first",
                LinePair::Second => "second",
            }
        )
    }
}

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
    }
}

/// Runs the whole method: a four-sided patch or a ring, as the surface's boundary (or
/// [`GridOptions::topology`]) says, with no trims or anchors. See [`generate_with`].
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
/// anchor far from it); no partial result.
pub fn generate_with(
    mesh: &SurfaceMesh,
    inputs: &GridInputs,
    options: &GridOptions,
    progress: &mut dyn FnMut(Stage, usize, f64) -> bool,
) -> Result<GridResult, GridError> {
    validate_options(options)?;
    let frame = Frame::of(mesh)?;
    let local = frame.mesh(mesh)?;
    let mut result = run(
        &local,
        &frame.inputs(inputs),
        &frame.options(options),
        progress,
    )
    .map_err(|e| frame.error_to_world(e))?;
    let surface = SurfaceIndex::new(&local);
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
        result.quality = evaluate(&result.grid);
    }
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
/// `(n ± 1, m ± δ)` (δ = 2 for M4, which keeps its corner parity, else 1) are run too, and
/// the grid with the best mean q whose mean edge is within 5 % of the request is kept (or
/// the nearest in edge length when none is). Skipped above [`COUNT_SEARCH_MAX_NODES`].
fn run(
    mesh: &SurfaceMesh,
    inputs: &GridInputs,
    options: &GridOptions,
    progress: &mut dyn FnMut(Stage, usize, f64) -> bool,
) -> Result<GridResult, GridError> {
    let first = run_once(mesh, inputs, options, progress)?;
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
    let step = 1;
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
    for dn in [-1i64, 0, 1] {
        for dm in [-step, 0, step] {
            let (n, m) = (r.n as i64 + dn, r.m as i64 + dm);
            if (dn, dm) == (0, 0) || n < 1 || m < 1 {
                continue;
            }
            let o = fixed.with_size(GridSize::Counts {
                n: n as usize,
                m: m as usize,
            });
            let candidate = run_once(mesh, inputs, &o, progress)?;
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

/// One run of the pipeline at the options' counts.
fn run_once(
    mesh: &SurfaceMesh,
    inputs: &GridInputs,
    options: &GridOptions,
    progress: &mut dyn FnMut(Stage, usize, f64) -> bool,
) -> Result<GridResult, GridError> {
    let topology = resolve_topology(mesh, options.topology, options.corners)?;
    let surface = SurfaceIndex::new(mesh);
    let anchors = inputs.validated_anchors(mesh, &surface)?;
    let layout = match topology {
        Topology::Ring => ring_layout(mesh, options, progress)?,
        Topology::ThreeSided if options.pattern != Pattern::M2 => {
            if !inputs.trims.is_empty() {
                return Err(GridError::InvalidOptions(
                    "trims on a three-sided surface are not supported yet (its triangle lattice \
                     and three-patch quads): trim a four-sided base surface, or use pattern m2"
                        .into(),
                ));
            }
            refuse_unhonoured_by_lattice(options)?;
            return three_sided_lattice(mesh, &surface, &anchors, options, progress);
        }
        t => patch_layout(mesh, options, t, progress)?,
    };
    finite(Stage::InitialGrid, &layout.nodes.positions)?;
    let trims = inputs.plane_trims(mesh, &surface, &layout.plane)?;
    let Layout {
        nodes: initial,
        mut curves,
        sides,
        fixed_corners,
        side_points,
        resolved,
        plane,
        distortion,
    } = layout;

    go(progress, Stage::NodeAdjustment)?;
    let mut quad = initial.quad_grid();
    let quad_lines = connect(&initial, &ConnectOptions::DEFAULT.with_pattern(Pattern::M1))?.lines;
    let all = initial.coordinates();
    let boundary = MatrixBoundary {
        matrix: &initial,
        sides,
        fixed_corners,
        side_points: &side_points,
    };
    let mut constraints = boundary.constraints(&all, &curves);
    anchor_nodes(&mut constraints, &quad.nodes, &all, &anchors)?;
    let mut net = SpringNet::new(&quad)
        .with_lines(quad_lines)
        .with_matrix_nodes(all.clone(), initial.periodic.then_some(initial.cols as u32))
        .map_err(GridError::InvalidOptions)?;
    if resolved.size_control {
        let c = &options.node_adjustment.coefficients;
        let (slack, k) = size_control_springs(&initial, &all, net.edges(), c.f_g, c.k_g, false);
        net = net
            .with_edge_springs(slack, k)
            .map_err(GridError::InvalidOptions)?;
    }
    let adjustment_options = options.stage_relax_options(topology, options.node_adjustment);
    let node_adjustment = relax_stage(
        Stage::NodeAdjustment,
        &mut quad,
        &net,
        &surface,
        &constraints,
        &adjustment_options,
        progress,
    )?;

    finite(Stage::NodeAdjustment, &quad.nodes)?;
    go(progress, Stage::Connection)?;
    let adjusted = NodeMatrix {
        positions: quad.nodes,
        ..initial.clone()
    };
    let ConnectedGrid {
        mut grid,
        mut matrix_node,
        mut lines,
    } = connect(
        &adjusted,
        &ConnectOptions {
            pattern: options.pattern,
            phase: resolved.phase,
        },
    )?;
    let mut trim_node = Vec::new();
    if !trims.is_empty() {
        go(progress, Stage::Filtering)?;
        let node_uv = plane.project(mesh, &surface, &grid.nodes);
        let f = filter(&grid, &node_uv, &trims, plane.period, &options.filter)
            .map_err(|e| GridError::InvalidInput(e.to_string()))?;
        lines = f.carry_lines(&lines);
        matrix_node = f
            .node_origin
            .iter()
            .map(|&o| matrix_node[o as usize])
            .collect();
        let base = curves.len() as u32;
        let spacing = 0.25 * mesh.mean_edge();
        curves.extend(
            inputs
                .trims
                .iter()
                .map(|t| t.draped_polyline(&surface, spacing)),
        );
        trim_node = f.trim_node.iter().map(|t| t.map(|k| base + k)).collect();
        grid = f.grid;
    }

    finite(Stage::Connection, &grid.nodes)?;
    go(progress, Stage::Relaxation)?;
    let mut constraints = boundary.constraints(&matrix_node, &curves);
    for (i, t) in trim_node.iter().enumerate() {
        // A node on a created boundary follows its trim; one still on the surface's own
        // boundary keeps that curve.
        if t.is_some() && constraints.node_curve[i].is_none() {
            constraints.node_curve[i] = *t;
        }
    }
    anchor_nodes(&mut constraints, &grid.nodes, &matrix_node, &anchors)?;
    let mut net = SpringNet::new(&grid)
        .with_lines(lines.clone())
        .with_matrix_nodes(
            matrix_node.clone(),
            initial.periodic.then_some(initial.cols as u32),
        )
        .map_err(GridError::InvalidOptions)?;
    if resolved.size_control {
        let c = &options.relaxation.coefficients;
        let diagrid = options.pattern == Pattern::M2;
        let (slack, k) =
            size_control_springs(&adjusted, &matrix_node, net.edges(), c.f_g, c.k_g, diagrid);
        net = net
            .with_edge_springs(slack, k)
            .map_err(GridError::InvalidOptions)?;
    }
    let relaxation_options = options.stage_relax_options(topology, options.relaxation);
    let relaxation = relax_stage(
        Stage::Relaxation,
        &mut grid,
        &net,
        &surface,
        &constraints,
        &relaxation_options,
        progress,
    )?;
    finite(Stage::Relaxation, &grid.nodes)?;

    go(progress, Stage::Quality)?;
    let quality = evaluate(&grid);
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
        warnings: Vec::new(),
    })
}

/// A three-sided surface (paper 7.2 done without a degenerate corner): the triangular lattice
/// for triangle patterns, three quad patches meeting at the centre for M1; relaxed once with
/// its own cells, no node adjustment, since either is already the connected grid.
fn three_sided_lattice(
    mesh: &SurfaceMesh,
    surface: &SurfaceIndex,
    anchors: &[Anchor],
    options: &GridOptions,
    progress: &mut dyn FnMut(Stage, usize, f64) -> bool,
) -> Result<GridResult, GridError> {
    let corners = springgrid_geometry::curve_vertices(mesh);
    let corners: [u32; 3] = corners.try_into().map_err(|c: Vec<u32>| {
        GridError::InvalidInput(format!(
            "a three-sided surface has three corners (boundary turns over 15°), this one has {}",
            c.len()
        ))
    })?;
    go(progress, Stage::Parameterization)?;
    let param = springgrid_lscm::lscm(mesh, &options.lscm)?;
    let distortion = springgrid_lscm::angle_distortion(mesh, &param.uv).max_abs;
    go(progress, Stage::InitialGrid)?;
    let perimeter = mesh.loop_length(0);
    let quads = !options.pattern.is_triangular();
    // Divisions per side (the lattice) or per half side (the three patches).
    // A patch's sides are half a side and a middle-to-centre curve, about 3/4 of that on average.
    let per = if quads { 8.0 } else { 3.0 };
    let n = match options.size {
        GridSize::Counts { n, .. } => n + 1,
        GridSize::EdgeLength(l) => ((perimeter / per / l).round() as usize).max(2),
    };
    // The lattice has (n+1)(n+2)/2 nodes; the three patches 3 (n+1)^2 at most.
    let side = n.saturating_add(1);
    crate::layout::check_counts(n, n, side.saturating_mul(side).saturating_mul(3), options)?;
    let lattice = if quads {
        springgrid_initial::three_patch_grid_with_progress(
            mesh,
            &param.uv,
            corners,
            n,
            &mut crate::layout::line_progress(progress),
        )?
    } else {
        springgrid_initial::triangle_lattice_with_progress(
            mesh,
            &param.uv,
            corners,
            n,
            &mut crate::layout::line_progress(progress),
        )?
    };
    go(progress, Stage::NodeAdjustment)?;
    go(progress, Stage::Connection)?;
    go(progress, Stage::Relaxation)?;
    finite(Stage::InitialGrid, &lattice.grid.nodes)?;
    let mut grid = lattice.grid.clone();
    let curves = lattice.sides.to_vec();
    let mut constraints = Constraints {
        curves: curves.clone(),
        node_curve: lattice.node_side.clone(),
        points: lattice
            .corners
            .iter()
            .map(|&c| PointConstraint {
                node: c,
                target: grid.nodes[c as usize],
            })
            .collect(),
    };
    // Row j, column i, as a node matrix would name them.
    let lattice_node: Vec<(u32, u32)> = lattice.lattice.iter().map(|&(i, j)| (j, i)).collect();
    anchor_nodes(&mut constraints, &grid.nodes, &lattice_node, anchors)?;
    let net = SpringNet::new(&grid)
        .with_lines(lattice.lines.clone())
        .with_matrix_nodes(lattice_node.clone(), None)
        .map_err(GridError::InvalidOptions)?;
    let relaxation = relax_stage(
        Stage::Relaxation,
        &mut grid,
        &net,
        surface,
        &constraints,
        &options.relaxation,
        progress,
    )?;
    finite(Stage::Relaxation, &grid.nodes)?;
    go(progress, Stage::Quality)?;
    let quality = evaluate(&grid);
    // The initial nodes laid out by their lattice coordinates (unused slots stay at zero:
    // a lattice is not a full matrix).
    let rows = lattice
        .lattice
        .iter()
        .map(|&(_, j)| j as usize + 1)
        .max()
        .unwrap_or(1);
    let cols = lattice
        .lattice
        .iter()
        .map(|&(i, _)| i as usize + 1)
        .max()
        .unwrap_or(1);
    let mut initial = NodeMatrix {
        rows,
        cols,
        periodic: false,
        positions: vec![DVec3::ZERO; rows * cols],
    };
    for (k, &(i, j)) in lattice.lattice.iter().enumerate() {
        initial.positions[j as usize * cols + i as usize] = lattice.grid.nodes[k];
    }
    Ok(GridResult {
        grid,
        quality,
        lines: lattice.lines,
        matrix_node: lattice_node,
        resolved: Resolved {
            topology: Topology::ThreeSided,
            n,
            m: n,
            line_pair: LinePair::First,
            phase: DiagonalPhase::Rising,
            pattern: options.pattern,
            size_control: false,
            curve_ratio: 1.0,
            counts_tried: 1,
        },
        initial,
        curves,
        constraints,
        node_adjustment: RelaxReport::default(),
        relaxation,
        lscm_angle_distortion: Some(distortion),
        warnings: Vec::new(),
    })
}

/// The three-sided lattice and three-patch layouts are already the connected grid: options
/// about the lines of a node matrix, its node adjustment or its size control cannot be
/// honoured there, and are refused rather than ignored.
fn refuse_unhonoured_by_lattice(o: &GridOptions) -> Result<(), GridError> {
    let d = GridOptions::DEFAULT;
    let unhonoured = [
        ("size_control on", o.size_control == SizeControl::On),
        ("line_pair", o.line_pair.is_some()),
        ("phase", o.phase.is_some()),
        ("lines", o.lines != d.lines),
        ("rho", o.rho != d.rho),
        ("node_adjustment", o.node_adjustment != d.node_adjustment),
    ];
    let names: Vec<&str> = unhonoured
        .iter()
        .filter(|(_, set)| *set)
        .map(|(n, _)| *n)
        .collect();
    if names.is_empty() {
        return Ok(());
    }
    Err(GridError::InvalidOptions(format!(
        "a three-sided surface in pattern {} is laid out as a triangular lattice (or three \
         quad patches) with no node matrix: {} cannot be honoured there. Leave them at their \
         defaults, or use pattern m2 (a patch with its longest side split)",
        o.pattern,
        names.join(", ")
    )))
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

/// What holds a node matrix's boundary: curves per side, fixed corners.
#[derive(Clone, Copy)]
struct MatrixBoundary<'a> {
    matrix: &'a NodeMatrix,
    /// Curve of row 0, the last column, the last row, column 0.
    sides: [Option<u32>; 4],
    fixed_corners: bool,
    /// Vertices inside merged sides, each holding its nearest boundary node.
    side_points: &'a [DVec3],
}

impl MatrixBoundary<'_> {
    /// Constraints of a grid whose nodes sit at `matrix_node` in the node matrix: boundary
    /// rows and columns on their curves, the corners (of a patch) on their points.
    fn constraints(&self, matrix_node: &[(u32, u32)], curves: &[Polyline]) -> Constraints {
        let (rows, cols) = (self.matrix.rows as u32, self.matrix.cols as u32);
        let periodic = self.matrix.periodic;
        let mut node_curve = Vec::with_capacity(matrix_node.len());
        let mut points = Vec::new();
        for (i, &(r, c)) in matrix_node.iter().enumerate() {
            let curve = if r == 0 {
                self.sides[0]
            } else if r == rows - 1 {
                self.sides[2]
            } else if !periodic && c == 0 {
                self.sides[3]
            } else if !periodic && c == cols - 1 {
                self.sides[1]
            } else {
                None
            };
            node_curve.push(curve);
            let corner = (r == 0 || r == rows - 1) && (c == 0 || c == cols - 1) && !periodic;
            if corner && self.fixed_corners {
                points.push(PointConstraint {
                    node: i as u32,
                    target: self.matrix.at(r as usize, c as usize),
                });
            }
        }
        // Paper 7.2: "point constraint springs that only work on the boundary vertices of
        // the grid are set at the vertices of each merged boundary curve".
        for &p in self.side_points {
            let nearest = (0..matrix_node.len())
                .filter(|&i| node_curve[i].is_some() && points.iter().all(|q| q.node as usize != i))
                .min_by(|&i, &j| {
                    let d = |k: usize| {
                        self.matrix.positions[self
                            .matrix
                            .index(matrix_node[k].0 as usize, matrix_node[k].1 as usize)
                            as usize]
                            .distance_squared(p)
                    };
                    d(i).total_cmp(&d(j))
                });
            if let Some(i) = nearest {
                points.push(PointConstraint {
                    node: i as u32,
                    target: p,
                });
            }
        }
        Constraints {
            curves: curves.to_vec(),
            node_curve,
            points,
        }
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

pub(crate) fn go(
    progress: &mut dyn FnMut(Stage, usize, f64) -> bool,
    stage: Stage,
) -> Result<(), GridError> {
    if progress(stage, 0, 0.0) {
        Ok(())
    } else {
        Err(GridError::Cancelled)
    }
}
