//! A surface with three boundary curves (paper 7.2, Figs. 20-21), laid out without a
//! degenerate corner: a triangular lattice whose lines run parallel to the three sides for the
//! triangle patterns, three quad patches meeting at the centre for M1, and for the M2 diagrid
//! the diagonals of those three patches (each already the connected grid: no node adjustment,
//! no connection). M2 with an option only a node matrix honours is instead the four-sided
//! patch whose fourth corner is the middle of the longest side: that corner is straight
//! (180°), and the diagrid's cells there may flatten or fold.

use springgrid_connect::{ConnectedGrid, DiagonalPhase, Pattern};
use springgrid_geometry::{CornerSpec, DVec3, NodeMatrix, SurfaceMesh, curve_vertices};
use springgrid_initial::LinePair;
use springgrid_relax::PointConstraint;

use super::{Hold, Layout, check_counts, patch, refuse_unhonoured};
use crate::error::GridError;
use crate::inputs::GridInputs;
use crate::options::{GridOptions, GridSize, SizeControl, Topology};
use crate::plane::Plane;
use crate::progress::{go, line_progress};
use crate::stage::{Resolved, Stage};

/// Refuses the options and inputs a three-sided surface cannot honour. In every pattern:
/// `corners` (its corners are its three curve vertices) and `ring_grid_edge` (a factor of
/// rings only). For the lattice and the three patches (M1, M3, M4), which are already the
/// connected grid with no node matrix: size control on, `line_pair`, `phase`, `lines`, `rho`,
/// `node_adjustment`, an `m` other than `n`, and trims. M2 honours those on the patch with its
/// longest side split.
///
/// # Errors
/// [`GridError::InvalidOptions`] naming the options (or the trims) and the topology.
pub(super) fn refuse(options: &GridOptions, inputs: &GridInputs) -> Result<(), GridError> {
    let d = GridOptions::DEFAULT;
    let everywhere = [
        ("corners", options.corners != CornerSpec::Auto),
        ("ring_grid_edge", options.ring_grid_edge != d.ring_grid_edge),
    ];
    if options.pattern == Pattern::M2 {
        return refuse_unhonoured(
            Topology::ThreeSided,
            "in pattern m2 it is the diagrid of three quad patches (or, with an option only a \
             node matrix honours, a patch cut at its three corners and the middle of its \
             longest side), with no ring's grid-edge factor",
            &everywhere,
            "leave them at their defaults on a three-sided surface",
        );
    }
    if !inputs.trims.is_empty() {
        return Err(GridError::InvalidOptions(format!(
            "trims cannot be honoured on a three-sided surface in pattern {} (its triangle \
             lattice and three-patch quads are not filtered yet): trim a four-sided base \
             surface, or use pattern m2",
            options.pattern
        )));
    }
    let lattice = needs_a_node_matrix(options, inputs);
    let unhonoured: Vec<(&str, bool)> = everywhere.into_iter().chain(lattice).collect();
    refuse_unhonoured(
        Topology::ThreeSided,
        &format!(
            "in pattern {} it is laid out as a triangular lattice (or three quad patches for \
             m1), n divisions per side, with no node matrix",
            options.pattern
        ),
        &unhonoured,
        "leave them at their defaults, or use pattern m2 (a patch with its longest side split)",
    )
}

/// The options and inputs only a node matrix honours, each with whether it is asked for: the
/// lattice and the three patches refuse them; M2 honours them on the patch with its longest
/// side split.
fn needs_a_node_matrix(options: &GridOptions, inputs: &GridInputs) -> [(&'static str, bool); 8] {
    let d = GridOptions::DEFAULT;
    [
        ("trims", !inputs.trims.is_empty()),
        ("size_control on", options.size_control == SizeControl::On),
        ("line_pair", options.line_pair.is_some()),
        ("phase", options.phase.is_some()),
        ("lines", options.lines != d.lines),
        ("rho", options.rho != d.rho),
        ("node_adjustment", node_adjustment_of_its_own(options, &d)),
        (
            "m other than n",
            matches!(options.size, GridSize::Counts { n, m } if m != n),
        ),
    ]
}

/// The layout of a three-sided surface in `options.pattern`: the lattice, the three patches,
/// or (M2) the diagrid of the three patches. M2 with an option or input only a node matrix
/// honours ([`needs_a_node_matrix`]: trims, size control on, line pair, lines, rho, node
/// adjustment of its own, `m` other than `n`) is the patch with its longest side split
/// instead, whose straight fourth corner may cap its quality.
pub(super) fn layout(
    mesh: &SurfaceMesh,
    inputs: &GridInputs,
    options: &GridOptions,
    progress: &mut dyn FnMut(Stage, usize, f64) -> bool,
) -> Result<Layout, GridError> {
    if options.pattern == Pattern::M2
        && needs_a_node_matrix(options, inputs)
            .iter()
            .any(|&(_, on)| on)
    {
        return patch::layout(
            mesh,
            options,
            patch_corners(mesh)?,
            Topology::ThreeSided,
            !inputs.trims.is_empty(),
            progress,
        );
    }
    lattice(mesh, options, progress)
}

/// The triangular lattice for triangle patterns, three quad patches meeting at the centre for
/// M1: LSCM, then the lattice (or patches) in the plane, already connected; relaxed once
/// with its own cells.
fn lattice(
    mesh: &SurfaceMesh,
    options: &GridOptions,
    progress: &mut dyn FnMut(Stage, usize, f64) -> bool,
) -> Result<Layout, GridError> {
    let corners = curve_vertices(mesh);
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
    // A patch's sides are half a side and a middle-to-centre curve, about 3/4 of that on average;
    // the diagrid's edge is a quad's diagonal, so its quads are 1/√2 the edge, and its outline
    // edges span two quads (√2 the edge), which lengthens the mean edge by about 3 %.
    let per = match options.pattern {
        Pattern::M1 => 8.0,
        Pattern::M2 => 7.8 / std::f64::consts::SQRT_2,
        Pattern::M3 | Pattern::M4 => 3.0,
    };
    let n = match options.size {
        GridSize::Counts { n, .. } => n + 1,
        GridSize::EdgeLength(l) => {
            let by_outline = perimeter / per / l;
            // A dome's inside outgrows its outline: the diagrid also takes enough quads,
            // 3 n² of area (l/√2)² each (with the same 3 % for its outline edges), to cover it.
            let by_area = if options.pattern.is_diagrid() {
                (2.0 * mesh.area() / 3.0).sqrt() * (8.0 / 7.8) / l
            } else {
                0.0
            };
            (by_outline.max(by_area).round() as usize).max(2)
        }
    };
    // The lattice has (n+1)(n+2)/2 nodes; the three patches 3 (n+1)^2 at most.
    let side = n.saturating_add(1);
    check_counts(n, n, side.saturating_mul(side).saturating_mul(3), options)?;
    let lattice = if quads {
        let patches = springgrid_initial::three_patch_grid_with_progress(
            mesh,
            &param.uv,
            corners,
            n,
            &mut line_progress(progress),
        )?;
        if options.pattern.is_diagrid() {
            springgrid_initial::diagrid(&patches, false)
        } else {
            patches
        }
    } else {
        springgrid_initial::triangle_lattice_with_progress(
            mesh,
            &param.uv,
            corners,
            n,
            &mut line_progress(progress),
        )?
    };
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
    let points = lattice
        .corners
        .iter()
        .map(|&c| PointConstraint {
            node: c,
            target: lattice.grid.nodes[c as usize],
        })
        .collect();
    // Row j, column i, as a node matrix would name them.
    let matrix_node: Vec<(u32, u32)> = lattice.lattice.iter().map(|&(i, j)| (j, i)).collect();
    Ok(Layout {
        nodes: initial,
        curves: lattice.sides.to_vec(),
        hold: Hold::Nodes {
            node_curve: lattice.node_side,
            points,
        },
        connected: Some(ConnectedGrid {
            grid: lattice.grid,
            matrix_node,
            lines: lattice.lines,
        }),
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
            uniform: None,
        },
        plane: Plane {
            uv: param.uv,
            period: None,
        },
        distortion: Some(distortion),
    })
}

/// The corners of a three-sided surface as a patch: its three curve vertices and the middle
/// (by length) of its longest side.
fn patch_corners(mesh: &SurfaceMesh) -> Result<CornerSpec, GridError> {
    let c = curve_vertices(mesh);
    if c.len() != 3 {
        return Err(GridError::InvalidInput(format!(
            "a three-sided surface has three corners (boundary turns over 15°), this one has {}: \
             grid it as a patch, with corners if need be",
            c.len()
        )));
    }
    let lp = &mesh.boundary_loops()[0];
    let at = |v: u32| lp.iter().position(|&w| w == v).unwrap_or(0);
    let p = |v: u32| mesh.positions()[v as usize];
    let mut best: Option<(f64, u32, usize)> = None;
    for k in 0..3 {
        let (s, e) = (at(c[k]), at(c[(k + 1) % 3]));
        let chain: Vec<u32> = (0..lp.len())
            .map(|i| lp[(s + i) % lp.len()])
            .take((e + lp.len() - s) % lp.len() + 1)
            .collect();
        let len: f64 = chain.windows(2).map(|w| p(w[0]).distance(p(w[1]))).sum();
        if chain.len() < 3 {
            continue;
        }
        // The chain vertex nearest half its length.
        let mut run = 0.0;
        let mut mid = (f64::INFINITY, chain[1]);
        for w in chain.windows(2) {
            run += p(w[0]).distance(p(w[1]));
            let d = (run - 0.5 * len).abs();
            if d < mid.0 && w[1] != chain[chain.len() - 1] {
                mid = (d, w[1]);
            }
        }
        if best.is_none_or(|b| len > b.0) {
            best = Some((len, mid.1, k));
        }
    }
    let (_, mid, k) = best.ok_or_else(|| {
        GridError::InvalidInput("the three-sided surface's sides are too short to split".into())
    })?;
    // Corners in loop order: the side k runs from c[k] to c[k+1]; mid sits between them.
    Ok(CornerSpec::Vertices([
        c[k],
        mid,
        c[(k + 1) % 3],
        c[(k + 2) % 3],
    ]))
}

/// Whether `node_adjustment` asks for something of its own. The lattice has no node
/// adjustment, so a setting given to both relaxations at once (a solver, the coefficients,
/// the strictness, as `--solver` or `--k-g` give them) is honoured by the relaxation and is
/// not refused; only a node-adjustment setting that differs from both the default and the
/// relaxation's is.
fn node_adjustment_of_its_own(options: &GridOptions, d: &GridOptions) -> bool {
    let (mut na, r) = (options.node_adjustment, options.relaxation);
    if na.solver == r.solver {
        na.solver = d.node_adjustment.solver;
    }
    if na.coefficients == r.coefficients {
        na.coefficients = d.node_adjustment.coefficients;
    }
    if na.strict == r.strict {
        na.strict = d.node_adjustment.strict;
    }
    if na.max_iterations == r.max_iterations {
        na.max_iterations = d.node_adjustment.max_iterations;
    }
    na != d.node_adjustment
}
