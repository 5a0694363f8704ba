//! The whole spring net-like method on a four-sided patch (paper sections 5.1-5.3):
//! LSCM -> initial grid -> node adjustment -> node connection -> relaxation -> quality.

use serde::{Deserialize, Serialize};
use springgrid_connect::{ConnectOptions, ConnectedGrid, DiagonalPhase, Pattern, connect};
use springgrid_geometry::{Grid, NodeMatrix, PatchSides, SurfaceIndex, SurfaceMesh};
use springgrid_initial::{InitialGrid, InitialGridOptions, LinePair, initial_grid};
use springgrid_lscm::lscm;
use springgrid_quality::{QualityReport, evaluate};
use springgrid_relax::{
    Constraints, PointConstraint, RelaxReport, SpringNet, relax, size_control_springs,
};

use crate::error::GridError;
use crate::options::{GridOptions, GridSize};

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
            Stage::Relaxation => "relaxation",
            Stage::Quality => "quality",
        }
    }
}

/// The counts and choices the pipeline settled on.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Resolved {
    /// Interior lines `n`.
    pub n: usize,
    /// Interior polylines `m`.
    pub m: usize,
    /// The divided pair of sides.
    pub line_pair: LinePair,
    /// The diagonal phase.
    pub phase: DiagonalPhase,
    /// The pattern.
    pub pattern: Pattern,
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
    /// The initial grid (before relaxation).
    pub initial: InitialGrid,
    /// How node adjustment ended.
    pub node_adjustment: RelaxReport,
    /// How the final relaxation ended.
    pub relaxation: RelaxReport,
    /// Largest angle distortion of the parameterization, radians.
    pub lscm_angle_distortion: f64,
}

/// Runs the whole method on a four-sided patch.
///
/// `progress(stage, iteration, residual)` is called at each stage start (iteration 0) and
/// after each relaxation step; returning `false` cancels with [`GridError::Cancelled`].
///
/// # Errors
/// [`GridError`] naming the stage that refused; no partial result.
pub fn generate(
    mesh: &SurfaceMesh,
    options: &GridOptions,
    progress: &mut dyn FnMut(Stage, usize, f64) -> bool,
) -> Result<GridResult, GridError> {
    validate_options(options)?;
    let sides = PatchSides::new(mesh, options.corners)?;

    go(progress, Stage::Parameterization)?;
    let param = lscm(mesh, &options.lscm)?;
    let distortion = springgrid_lscm::angle_distortion(mesh, &param.uv).max_abs;

    go(progress, Stage::InitialGrid)?;
    let side_len: Vec<f64> = sides
        .sides
        .iter()
        .map(|s| {
            s.windows(2)
                .map(|w| mesh.positions()[w[0] as usize].distance(mesh.positions()[w[1] as usize]))
                .sum()
        })
        .collect();
    let line_pair =
        options
            .line_pair
            .unwrap_or(if side_len[0] + side_len[2] >= side_len[1] + side_len[3] {
                LinePair::First
            } else {
                LinePair::Second
            });
    let k = if line_pair == LinePair::First { 0 } else { 1 };
    // Corner angles, in matrix orientation: (0,0), (0,n+1), (m+1,n+1), (m+1,0).
    let sums = mesh.angle_sums();
    let angle = |j: usize| sums[sides.corners[(k + j) % 4] as usize];
    let (row_len, col_len) = (
        (side_len[k] + side_len[k + 2]) / 2.0,
        (side_len[(k + 1) % 4] + side_len[(k + 3) % 4]) / 2.0,
    );
    let (n, m_ideal) = counts(options.size, options.pattern, row_len, col_len);
    let phase = options.phase.unwrap_or(if angle(0) >= angle(1) {
        DiagonalPhase::Rising
    } else {
        DiagonalPhase::Falling
    });
    let m = match (options.size, options.pattern, options.phase) {
        (GridSize::EdgeLength(_), Pattern::M4, None) => {
            // Row m (the last cell row) is rising when m is even and row 0 rises (M4
            // alternates); rising splits corner (m+1, n+1), falling splits (m+1, 0).
            let want_rising_last = angle(2) >= angle(3);
            let rising_first = phase == DiagonalPhase::Rising;
            let parity_ok = |m: usize| ((m % 2 == 0) == rising_first) == want_rising_last;
            let base = m_ideal.round().max(1.0) as usize;
            if parity_ok(base) {
                base
            } else if (m_ideal - (base as f64 - 1.0)).abs() < (m_ideal - (base as f64 + 1.0)).abs()
                && base > 1
            {
                base - 1
            } else {
                base + 1
            }
        }
        _ => m_ideal.round().max(1.0) as usize,
    };
    let init_opts = InitialGridOptions {
        n,
        m,
        rho: options.rho,
        line_pair,
        lines: options.lines,
    };
    let initial = initial_grid(mesh, &param.uv, &sides, &init_opts)?;
    let surface = SurfaceIndex::new(mesh);

    go(progress, Stage::NodeAdjustment)?;
    let mut quad = initial.nodes.quad_grid();
    let quad_lines = connect(
        &initial.nodes,
        &ConnectOptions::DEFAULT.with_pattern(Pattern::M1),
    )?
    .lines;
    let all = initial.nodes.coordinates();
    let constraints = matrix_constraints(&initial, &initial.nodes, &all);
    let mut net = SpringNet::new(&quad).with_lines(quad_lines);
    if options.size_control {
        let c = &options.node_adjustment.coefficients;
        let (slack, k) =
            size_control_springs(&initial.nodes, &all, net.edges(), c.f_g, c.k_g, false);
        net = net
            .with_edge_springs(slack, k)
            .map_err(GridError::InvalidOptions)?;
    }
    let mut cancelled = false;
    let node_adjustment = relax(
        &mut quad,
        &net,
        &surface,
        &constraints,
        &options.node_adjustment,
        &mut |it, r| {
            let go_on = progress(Stage::NodeAdjustment, it, r);
            cancelled |= !go_on;
            go_on
        },
    )?;
    if cancelled {
        return Err(GridError::Cancelled);
    }

    go(progress, Stage::Connection)?;
    let adjusted = NodeMatrix {
        positions: quad.nodes,
        ..initial.nodes.clone()
    };
    let ConnectedGrid {
        mut grid,
        matrix_node,
        lines,
    } = connect(
        &adjusted,
        &ConnectOptions {
            pattern: options.pattern,
            phase,
        },
    )?;

    go(progress, Stage::Relaxation)?;
    let constraints = matrix_constraints(&initial, &adjusted, &matrix_node);
    let mut net = SpringNet::new(&grid).with_lines(lines.clone());
    if options.size_control {
        let c = &options.relaxation.coefficients;
        let diagrid = options.pattern == Pattern::M2;
        let (slack, k) =
            size_control_springs(&adjusted, &matrix_node, net.edges(), c.f_g, c.k_g, diagrid);
        net = net
            .with_edge_springs(slack, k)
            .map_err(GridError::InvalidOptions)?;
    }
    let relaxation = relax(
        &mut grid,
        &net,
        &surface,
        &constraints,
        &options.relaxation,
        &mut |it, r| {
            let go_on = progress(Stage::Relaxation, it, r);
            cancelled |= !go_on;
            go_on
        },
    )?;
    if cancelled {
        return Err(GridError::Cancelled);
    }

    go(progress, Stage::Quality)?;
    let quality = evaluate(&grid);
    Ok(GridResult {
        grid,
        quality,
        lines,
        matrix_node,
        resolved: Resolved {
            n,
            m,
            line_pair,
            phase,
            pattern: options.pattern,
        },
        initial,
        node_adjustment,
        relaxation,
        lscm_angle_distortion: distortion,
    })
}

/// `(n, m)` for a size request: `n` from the row sides, `m` (unrounded) from the column sides.
fn counts(size: GridSize, pattern: Pattern, row_len: f64, col_len: f64) -> (usize, f64) {
    match size {
        GridSize::Counts { n, m } => (n, m as f64),
        GridSize::EdgeLength(l) => {
            let (along, across) = match pattern {
                Pattern::M1 => (l, l),
                // The diamond edge is a cell diagonal.
                Pattern::M2 => (l / std::f64::consts::SQRT_2, l / std::f64::consts::SQRT_2),
                // Equilateral rows are √3/2 L apart.
                Pattern::M3 | Pattern::M4 => (l, l * 3f64.sqrt() / 2.0),
            };
            let n = ((row_len / along).round() as usize)
                .saturating_sub(1)
                .max(1);
            let m = (col_len / across - 1.0).max(1.0);
            (n, m)
        }
    }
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

/// Constraints of a grid whose nodes sit at `matrix_node` in the node matrix: boundary rows
/// and columns on their sides (curves 0-3 as in [`InitialGrid::sides`]), the four corners on
/// their points.
fn matrix_constraints(
    initial: &InitialGrid,
    matrix: &NodeMatrix,
    matrix_node: &[(u32, u32)],
) -> Constraints {
    let (rows, cols) = (matrix.rows as u32, matrix.cols as u32);
    let mut node_curve = Vec::with_capacity(matrix_node.len());
    let mut points = Vec::new();
    for (i, &(r, c)) in matrix_node.iter().enumerate() {
        let curve = if r == 0 {
            Some(0)
        } else if r == rows - 1 {
            Some(2)
        } else if !matrix.periodic && c == 0 {
            Some(3)
        } else if !matrix.periodic && c == cols - 1 {
            Some(1)
        } else {
            None
        };
        node_curve.push(curve);
        let corner = (r == 0 || r == rows - 1) && (c == 0 || c == cols - 1) && !matrix.periodic;
        if corner {
            points.push(PointConstraint {
                node: i as u32,
                target: initial.nodes.at(r as usize, c as usize),
            });
        }
    }
    Constraints {
        curves: initial.sides.to_vec(),
        node_curve,
        points,
    }
}

fn go(progress: &mut dyn FnMut(Stage, usize, f64) -> bool, stage: Stage) -> Result<(), GridError> {
    if progress(stage, 0, 0.0) {
        Ok(())
    } else {
        Err(GridError::Cancelled)
    }
}
