//! Uniform member lengths (issue 15, item 2; the paper's section 10): one lattice of equal
//! cells over a conformal map of the whole surface, filtered to its boundary, instead of a
//! node matrix tiled from its sides.
//!
//! A grid tiled from the sides keeps its count across the surface, so round a ring whose
//! circumference grows threefold its members grow threefold. Changing the count takes
//! irregular vertices: a dislocation (a 5-7 pair) per node added round the ring, about 160 on
//! the Sun Valley at 2.5 m. A conformal map has no such constraint: its only distortion is a
//! scale that varies slowly, so a lattice of equal cells laid over it comes back with nearly
//! equal members and every interior node regular, and its count changes across the surface
//! by itself. The map is LSCM for a patch or a three-sided surface and, for a ring, the
//! flat annulus `exp(2π (ρ + iθ) / P)` of its cylinder map (radii 1 to `e^(2π / P)`), which
//! needs no cut. The boundary cuts the lattice's cells as a trim does (paper 7.3-7.4,
//! Eqs. 18-19), and the final relaxation, with its grid-edge springs' uniform pull at full
//! strength, pulls the cut nodes onto the boundary and evens the lengths.
//!
//! What it gives up: grid lines that follow the boundary (the cells along it are cut), and
//! the pattern's own diagonals (M3 and M4 are the same equilateral lattice; M2 is M1's
//! squares at 45°).

use springgrid_connect::{ConnectedGrid, DiagonalPhase, Pattern};
use springgrid_filter::{TrimLoop, filter};
use springgrid_geometry::{DVec2, DVec3, NodeMatrix, Polyline, SurfaceMesh};
use springgrid_initial::{
    LatticeCells, LinePair, boundary_alignment, cone_fit, cone_lattice, conformal_lattice,
    lattice_symmetry, mean_map_scale, signed_map_area,
};
use springgrid_lscm::annulus_map;

use super::{Hold, Layout, refuse_unhonoured};
use crate::error::GridError;
use crate::options::{GridOptions, GridSize, SizeControl, Topology};
use crate::plane::Plane;
use crate::progress::{go, line_progress};
use crate::stage::{Resolved, Stage, UniformCone};

/// Refuses what a uniform lattice cannot honour: the options of a node matrix tiled from
/// the sides (line pair, phase, line shape, ρ, size control on) and planar quads. Corners
/// (given or detected) are not used: the boundary is held as whole loops.
///
/// # Errors
/// [`GridError::InvalidOptions`] naming them.
pub(super) fn refuse(options: &GridOptions, topology: Topology) -> Result<(), GridError> {
    let d = GridOptions::DEFAULT;
    refuse_unhonoured(
        topology,
        "with uniform lengths it is one lattice of equal cells over a conformal map, cut by \
         its boundary: no node matrix from its sides, no node adjustment and no planarity stage",
        &[
            ("line_pair", options.line_pair.is_some()),
            ("phase", options.phase.is_some()),
            ("lines", options.lines != d.lines),
            ("rho", options.rho != d.rho),
            ("size_control on", options.size_control == SizeControl::On),
            ("planar", options.planar.is_some()),
        ],
        "leave them at their defaults with uniform lengths",
    )
}

/// The conformal plane of `mesh`, counter-clockwise like the mesh: the flat annulus of a
/// ring's cylinder map, or LSCM (with its largest angle distortion).
fn conformal_plane(
    mesh: &SurfaceMesh,
    topology: Topology,
    options: &GridOptions,
) -> Result<(Vec<DVec2>, Option<f64>), GridError> {
    let (mut uv, distortion) = if topology == Topology::Ring {
        let map = annulus_map(mesh)?;
        let k = std::f64::consts::TAU / map.period;
        let uv: Vec<DVec2> = map
            .radial
            .iter()
            .zip(&map.angular)
            .map(|(&r, &t)| (k * r).exp() * DVec2::from_angle(k * t))
            .collect();
        if !uv.iter().all(|p: &DVec2| p.is_finite()) {
            return Err(GridError::InvalidInput(format!(
                "with uniform lengths a ring is laid flat as an annulus of radii 1 and \
                 e^(2π / {:.4}), too wide to represent for a ring this long against its \
                 circumference: grid it without uniform lengths (its rows keep their count, \
                 which on a tube is already uniform)",
                map.period
            )));
        }
        (uv, None)
    } else {
        let param = springgrid_lscm::lscm(mesh, &options.lscm)?;
        let distortion = springgrid_lscm::angle_distortion(mesh, &param.uv).max_abs;
        (param.uv, Some(distortion))
    };
    if signed_map_area(mesh, &uv) < 0.0 {
        for p in &mut uv {
            p.y = -p.y;
        }
    }
    Ok((uv, distortion))
}

/// The uniform layout of `mesh` as `topology` (resolved): the conformal plane, the lattice
/// over it at the requested length, filtered to the boundary loops; already the connected
/// grid, its cut nodes held on the loops.
pub(super) fn layout(
    mesh: &SurfaceMesh,
    topology: Topology,
    options: &GridOptions,
    progress: &mut dyn FnMut(Stage, usize, f64) -> bool,
) -> Result<Layout, GridError> {
    go(progress, Stage::Parameterization)?;
    let (uv, distortion) = conformal_plane(mesh, topology, options)?;
    go(progress, Stage::InitialGrid)?;
    let cells = match options.pattern {
        Pattern::M1 => LatticeCells::Squares,
        Pattern::M2 => LatticeCells::Diamonds,
        Pattern::M3 | Pattern::M4 => LatticeCells::Triangles,
    };
    // A ring's lattice lies on the cone that evens its scale best, its angle a whole number
    // of the lattice's symmetry units past the full turn.
    let units = lattice_symmetry(cells);
    let best_beta = if topology == Topology::Ring {
        cone_fit(mesh, &uv)
    } else {
        None
    };
    let k = match best_beta {
        Some(beta) => {
            let k = ((beta - 1.0) * f64::from(units)).round();
            if k < f64::from(1 - units) {
                // Nearer a cylinder than the narrowest cone the lattice closes on (1/6 of a
                // turn for triangles): the lattice would turn round the ring for ever under
                // the misfit (a best cone of 0.006 kept moving 3e-4 of an edge a step to the
                // 10,000-step guard). A tube's own rows already keep their length.
                return Err(GridError::InvalidOptions(format!(
                    "uniform lengths: this ring is nearly a tube (its best cone is {beta:.3} \
                     of a turn, below the narrowest the lattice closes on, 1/{units}): grid \
                     it without uniform lengths, whose rows keep their length round a tube"
                )));
            }
            (k as i32).min(2 * units)
        }
        _ => 0,
    };
    let beta = 1.0 + f64::from(k) / f64::from(units);
    let scale = mean_map_scale(mesh, &uv, beta)
        .ok_or_else(|| GridError::InvalidInput("the surface's conformal map has no area".into()))?;
    // The member length on the surface: asked for, or from the counts as a node matrix of
    // (n + 1) x (m + 1) square cells over the surface's area would have it.
    let length = match options.size {
        GridSize::EdgeLength(l) => l,
        GridSize::Counts { n, m } => (mesh.area() / ((n as f64 + 1.0) * (m as f64 + 1.0))).sqrt(),
    };
    let too_large = |e| match e {
        springgrid_initial::InitialGridError::TooManyNodes { n, m, .. } => GridError::TooLarge {
            edge_length: Some(length),
            n,
            m,
            nodes: n.saturating_mul(m),
            max_nodes: options.max_nodes,
        },
        e => e.into(),
    };
    let spacing = length / scale;
    let lattice = {
        let mut rows = line_progress(progress);
        if topology == Topology::Ring {
            cone_lattice(mesh, &uv, spacing, cells, k, options.max_nodes, &mut rows)
        } else {
            // A patch's lattice runs along its longer sides.
            let turn = boundary_alignment(mesh, &uv, cells);
            conformal_lattice(
                mesh,
                &uv,
                spacing,
                cells,
                turn,
                options.max_nodes,
                &mut rows,
            )
        }
    }
    .map_err(too_large)?;

    // The boundary loops as trims in the plane: the one of largest area is the outline,
    // the others holes; the curves the cut nodes are held on, in the same order.
    let loops = mesh.boundary_loops();
    let polygons: Vec<Vec<DVec2>> = loops
        .iter()
        .map(|l| l.iter().map(|&v| uv[v as usize]).collect())
        .collect();
    let area = |p: &[DVec2]| {
        (0..p.len())
            .map(|i| p[i].perp_dot(p[(i + 1) % p.len()]))
            .sum::<f64>()
            .abs()
    };
    let outer = (0..polygons.len())
        .max_by(|&a, &b| area(&polygons[a]).total_cmp(&area(&polygons[b])))
        .unwrap_or(0);
    let trims: Vec<TrimLoop> = polygons
        .iter()
        .cloned()
        .enumerate()
        .map(|(k, p)| {
            if k == outer {
                TrimLoop::outline(p)
            } else {
                TrimLoop::hole(p)
            }
        })
        .collect();
    let curves: Vec<Polyline> = loops
        .iter()
        .map(|l| {
            let mut p: Vec<DVec3> = l.iter().map(|&v| mesh.positions()[v as usize]).collect();
            p.push(p[0]);
            Polyline::new(p)
        })
        .collect();
    go(progress, Stage::Filtering)?;
    // The cut corners stay: cutting one leaves its inner node at valence 5 (measured on the
    // Sun Valley: 28 such nodes, member-length cv 0.112 against 0.102 kept).
    let filter_options = springgrid_filter::FilterOptions {
        cut_corners: false,
        ..options.filter
    };
    let f = filter(&lattice.grid, &lattice.uv, &trims, None, &filter_options)
        .map_err(|e| GridError::InvalidInput(e.to_string()))?;
    if f.grid.cells.is_empty() {
        return Err(GridError::InvalidInput(format!(
            "a member length of {length} leaves no cell inside the surface: choose a shorter one"
        )));
    }
    // Every boundary node on a loop: the filter names the loop of each node on an edge it
    // cut; a node on the lattice's own edge (next to a ring's apex, when the hole is under
    // about a cell across) takes the loop nearest it in the plane.
    let mut node_curve = f.trim_node.clone();
    for (i, on_boundary) in f.grid.boundary_nodes().into_iter().enumerate() {
        if on_boundary && node_curve[i].is_none() {
            let p = lattice.uv[f.node_origin[i] as usize];
            node_curve[i] = (0..polygons.len())
                .min_by(|&a, &b| {
                    let d = |k: usize| {
                        polygons[k]
                            .iter()
                            .map(|q| q.distance_squared(p))
                            .fold(f64::INFINITY, f64::min)
                    };
                    d(a).total_cmp(&d(b))
                })
                .map(|k| k as u32);
        }
    }
    let lines = f.carry_lines(&lattice.lines);
    let matrix_node: Vec<(u32, u32)> = f
        .node_origin
        .iter()
        .map(|&o| lattice.lattice[o as usize])
        .collect();
    let (rows, cols) = (lattice.rows, lattice.cols);
    Ok(Layout {
        nodes: NodeMatrix {
            rows,
            cols,
            periodic: false,
            positions: lattice.grid.nodes,
        },
        curves,
        hold: Hold::Nodes {
            node_curve,
            points: Vec::new(),
        },
        connected: Some(ConnectedGrid {
            grid: f.grid,
            matrix_node,
            lines,
        }),
        resolved: Resolved {
            topology,
            n: cols,
            m: rows,
            line_pair: LinePair::First,
            phase: DiagonalPhase::Rising,
            pattern: options.pattern,
            size_control: false,
            curve_ratio: 1.0,
            counts_tried: 1,
            uniform: Some(UniformCone {
                turn: k,
                beta,
                best_beta,
            }),
        },
        plane: Plane { uv, period: None },
        distortion,
    })
}
