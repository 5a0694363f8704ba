//! The first two stages per topology, one module each: the parameterization and the initial
//! grid of a four-sided patch (paper 5.1, [`patch`]), a ring (7.1, [`ring`]) or a three-sided
//! surface (7.2, [`three_sided`]). Each produces a [`Layout`], which the later stages of
//! [`crate::pipeline`] consume alike, and refuses, in its own `refuse`, the options it cannot
//! honour.

mod patch;
mod ring;
mod three_sided;
mod uniform;

use springgrid_connect::ConnectedGrid;
use springgrid_geometry::{CornerSpec, DVec3, NodeMatrix, Polyline, SurfaceMesh, curve_vertices};
use springgrid_relax::{Constraints, PointConstraint};

use crate::error::GridError;
use crate::inputs::GridInputs;
use crate::limits::MAX_COUNT;
use crate::options::{GridOptions, GridSize, Topology};
use crate::plane::Plane;
use crate::stage::{Resolved, Stage};

/// What a topology's layout hands to the later stages: the initial node matrix, the curves
/// its boundary is held on and how, the connected grid when the layout is one already, what
/// was resolved, and the plane the filter works in.
#[derive(Debug, Clone)]
pub(crate) struct Layout {
    /// The initial node matrix: `(m + 2) x (n + 2)`, or `(m + 2) x n` and periodic for a ring;
    /// a three-sided lattice's (or three patches') nodes laid out by their lattice
    /// coordinates, the unused slots at the origin.
    pub nodes: NodeMatrix,
    /// Curves boundary nodes are held on.
    pub curves: Vec<Polyline>,
    /// What holds the boundary nodes on `curves` and on points.
    pub hold: Hold,
    /// `Some` when the layout is already the connected grid (a three-sided lattice or three
    /// patches): no node adjustment and no connection; `None`: `nodes` are adjusted, then
    /// connected in the pattern.
    pub connected: Option<ConnectedGrid>,
    pub resolved: Resolved,
    /// Per mesh vertex, its parameter-plane point (patch: LSCM; ring: `(θ, ρ)` scaled to the
    /// ring's mean circumference), and the period of the first coordinate for a ring.
    pub plane: Plane,
    /// Largest angle distortion of the LSCM map, radians (`None` for a ring).
    pub distortion: Option<f64>,
}

/// What holds a layout's boundary nodes.
#[derive(Debug, Clone)]
pub(crate) enum Hold {
    /// A node matrix's boundary rows and columns on curves, its corners on their points.
    Matrix {
        /// Curve of row 0, the last column, the last row, column 0 (`None`: no curve, a
        /// ring's columns).
        sides: [Option<u32>; 4],
        /// Whether the four matrix corners are held on their points.
        fixed_corners: bool,
        /// Points inside merged sides (paper 7.2): each holds its nearest boundary node.
        side_points: Vec<DVec3>,
    },
    /// Per node of the connected grid, its curve; and its point constraints.
    Nodes {
        node_curve: Vec<Option<u32>>,
        points: Vec<PointConstraint>,
    },
}

impl Hold {
    /// Constraints of a grid whose nodes sit at `matrix_node` in the node matrix `matrix`:
    /// boundary rows and columns on their curves, the corners (of a patch) on their points.
    /// A connected layout's own constraints are per node of its (unfiltered) grid.
    pub fn constraints(
        &self,
        matrix: &NodeMatrix,
        matrix_node: &[(u32, u32)],
        curves: &[Polyline],
    ) -> Constraints {
        let (sides, fixed_corners, side_points) = match self {
            Hold::Matrix {
                sides,
                fixed_corners,
                side_points,
            } => (sides, fixed_corners, side_points),
            Hold::Nodes { node_curve, points } => {
                return Constraints {
                    curves: curves.to_vec(),
                    node_curve: node_curve.clone(),
                    points: points.clone(),
                };
            }
        };
        let (rows, cols) = (matrix.rows as u32, matrix.cols as u32);
        let periodic = matrix.periodic;
        let mut node_curve = Vec::with_capacity(matrix_node.len());
        let mut points = Vec::new();
        for (i, &(r, c)) in matrix_node.iter().enumerate() {
            let curve = if r == 0 {
                sides[0]
            } else if r == rows - 1 {
                sides[2]
            } else if !periodic && c == 0 {
                sides[3]
            } else if !periodic && c == cols - 1 {
                sides[1]
            } else {
                None
            };
            node_curve.push(curve);
            let corner = (r == 0 || r == rows - 1) && (c == 0 || c == cols - 1) && !periodic;
            if corner && *fixed_corners {
                points.push(PointConstraint {
                    node: i as u32,
                    target: matrix.at(r as usize, c as usize),
                });
            }
        }
        // Paper 7.2: "point constraint springs that only work on the boundary vertices of
        // the grid are set at the vertices of each merged boundary curve".
        for &p in side_points {
            let nearest = (0..matrix_node.len())
                .filter(|&i| node_curve[i].is_some() && points.iter().all(|q| q.node as usize != i))
                .min_by(|&i, &j| {
                    let d = |k: usize| {
                        matrix.positions[matrix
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

/// The layout of `topology` (resolved): refuses the options it cannot honour, then lays out.
///
/// # Errors
/// [`GridError::InvalidOptions`] for an option (or trims) the topology cannot honour; the
/// layout's own errors.
pub(crate) fn lay_out(
    mesh: &SurfaceMesh,
    topology: Topology,
    inputs: &GridInputs,
    options: &GridOptions,
    progress: &mut dyn FnMut(Stage, usize, f64) -> bool,
) -> Result<Layout, GridError> {
    if options.uniform {
        let topology = match topology {
            Topology::Auto => Topology::Patch,
            t => t,
        };
        uniform::refuse(options, topology)?;
        return uniform::layout(mesh, topology, options, progress);
    }
    match topology {
        Topology::Ring => {
            ring::refuse(options)?;
            ring::layout(mesh, options, progress)
        }
        Topology::ThreeSided => {
            three_sided::refuse(options, inputs)?;
            three_sided::layout(mesh, inputs, options, progress)
        }
        Topology::Patch | Topology::Auto => {
            patch::refuse(options)?;
            let trimmed = !inputs.trims.is_empty();
            patch::layout(
                mesh,
                options,
                options.corners,
                Topology::Patch,
                trimmed,
                progress,
            )
        }
    }
}

/// The one refusal message of every topology: the options set in `unhonoured` (name, whether
/// set) cannot be honoured on `topology` because of `how`; `hint` says what to do.
///
/// # Errors
/// [`GridError::InvalidOptions`] when any is set.
fn refuse_unhonoured(
    topology: Topology,
    how: &str,
    unhonoured: &[(&str, bool)],
    hint: &str,
) -> Result<(), GridError> {
    let names: Vec<&str> = unhonoured
        .iter()
        .filter(|(_, set)| *set)
        .map(|(n, _)| *n)
        .collect();
    if names.is_empty() {
        return Ok(());
    }
    Err(GridError::InvalidOptions(format!(
        "{} cannot be honoured on a {} surface ({how}): {hint}",
        names.join(", "),
        topology.name()
    )))
}

/// The topology the options ask for, or the one the mesh has.
pub(crate) fn resolve_topology(
    mesh: &SurfaceMesh,
    topology: Topology,
    corners: CornerSpec,
) -> Result<Topology, GridError> {
    let loops = mesh.boundary_loops().len();
    match (topology, loops) {
        (Topology::Auto, 2) => Ok(Topology::Ring),
        (Topology::Auto, 1) => Ok(if corners == CornerSpec::Auto && looks_three_sided(mesh) {
            Topology::ThreeSided
        } else {
            Topology::Patch
        }),
        (Topology::Ring, 2) | (Topology::Patch | Topology::ThreeSided, 1) => Ok(topology),
        (Topology::Auto, n) => Err(GridError::InvalidInput(format!(
            "the surface has {n} boundary loops: springgrid grids a patch (one loop) or a ring \
             (two); trim holes with trim curves on the untrimmed surface instead"
        ))),
        (t, n) => Err(GridError::InvalidInput(format!(
            "topology '{}' needs {} boundary loop(s), the surface has {n}",
            t.name(),
            if t == Topology::Ring { 2 } else { 1 }
        ))),
    }
}

/// Three curve vertices and nothing near a fourth corner: the fourth-sharpest boundary turn is
/// under [`THREE_SIDED_FOURTH_TURN`], so a four-sided patch with one obtuse corner (a turn of
/// 10°, say, below the 15° of a curve vertex) stays a patch.
fn looks_three_sided(mesh: &SurfaceMesh) -> bool {
    if curve_vertices(mesh).len() != 3 {
        return false;
    }
    let sums = mesh.angle_sums();
    let mut turns: Vec<f64> = mesh.boundary_loops()[0]
        .iter()
        .map(|&v| (sums[v as usize] - std::f64::consts::PI).abs())
        .collect();
    turns.sort_by(|a, b| b.total_cmp(a));
    turns.get(3).is_none_or(|&t| t < THREE_SIDED_FOURTH_TURN)
}

/// The largest fourth-sharpest boundary turn (radians) of a surface taken as three-sided (5°).
const THREE_SIDED_FOURTH_TURN: f64 = 5.0 * std::f64::consts::PI / 180.0;

/// Refuses counts beyond [`MAX_COUNT`] or an estimated node count beyond the options' cap,
/// before anything proportional to them is allocated.
pub(crate) fn check_counts(
    n: usize,
    m: usize,
    nodes: usize,
    options: &GridOptions,
) -> Result<(), GridError> {
    if n > MAX_COUNT || m > MAX_COUNT || nodes > options.max_nodes {
        return Err(GridError::TooLarge {
            edge_length: match options.size {
                GridSize::EdgeLength(l) => Some(l),
                GridSize::Counts { .. } => None,
            },
            n,
            m,
            nodes,
            max_nodes: options.max_nodes,
        });
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use springgrid_connect::{DiagonalPhase, Pattern};
    use springgrid_geometry::CornerSpec;
    use springgrid_initial::{LinePair, LineShape};
    use springgrid_lscm::LscmOptions;

    use super::{patch, ring, three_sided};
    use crate::error::GridError;
    use crate::examples::Example;
    use crate::inputs::{GridInputs, Trim};
    use crate::options::{GridOptions, GridSize, Topology};

    /// Every option `refuse` must refuse, one set at a time: its name in the message.
    fn refused(
        refuse: &dyn Fn(&GridOptions) -> Result<(), GridError>,
        base: GridOptions,
        topology: &str,
        cases: &[(GridOptions, &str)],
    ) {
        refuse(&base).unwrap();
        for (o, name) in cases {
            let err = refuse(o).unwrap_err();
            let GridError::InvalidOptions(message) = &err else {
                panic!("{name}: {err}");
            };
            assert!(
                message.starts_with(&format!(
                    "{name} cannot be honoured on a {topology} surface"
                )),
                "{name}: {message}"
            );
        }
    }

    fn with(base: GridOptions, set: impl Fn(&mut GridOptions)) -> GridOptions {
        let mut o = base;
        set(&mut o);
        o
    }

    #[test]
    fn a_patch_refuses_the_ring_grid_edge_factor() {
        let base = GridOptions::DEFAULT;
        refused(
            &patch::refuse,
            base,
            "patch",
            &[(with(base, |o| o.ring_grid_edge = 0.5), "ring_grid_edge")],
        );
    }

    #[test]
    fn a_ring_refuses_corners_line_pair_lines_and_lscm() {
        let base = GridOptions::DEFAULT;
        refused(
            &ring::refuse,
            base,
            "ring",
            &[
                (
                    base.with_corners(CornerSpec::Vertices([0, 1, 2, 3])),
                    "corners",
                ),
                (
                    with(base, |o| o.line_pair = Some(LinePair::First)),
                    "line_pair",
                ),
                (with(base, |o| o.lines = LineShape::Straight), "lines"),
                (
                    with(base, |o| o.lscm = LscmOptions::DEFAULT.with_pins([0, 1])),
                    "lscm",
                ),
            ],
        );
        // What a ring honours passes: its phase, rho, size control, grid-edge factor.
        let honoured = with(base.with_size_control(true), |o| {
            o.phase = Some(DiagonalPhase::Falling);
            o.rho = 0.05;
            o.ring_grid_edge = 0.5;
        });
        ring::refuse(&honoured).unwrap();
    }

    #[test]
    fn a_three_sided_lattice_refuses_what_needs_a_node_matrix() {
        let none = GridInputs::default();
        let lattice = |o: &GridOptions| three_sided::refuse(o, &none);
        for pattern in [Pattern::M1, Pattern::M3, Pattern::M4] {
            let base = GridOptions::DEFAULT
                .with_pattern(pattern)
                .with_size(GridSize::Counts { n: 6, m: 6 });
            refused(
                &lattice,
                base,
                "three-sided",
                &[
                    (
                        base.with_corners(CornerSpec::Vertices([0, 1, 2, 3])),
                        "corners",
                    ),
                    (with(base, |o| o.ring_grid_edge = 0.5), "ring_grid_edge"),
                    (base.with_size_control(true), "size_control on"),
                    (
                        with(base, |o| o.line_pair = Some(LinePair::Second)),
                        "line_pair",
                    ),
                    (
                        with(base, |o| o.phase = Some(DiagonalPhase::Falling)),
                        "phase",
                    ),
                    (with(base, |o| o.lines = LineShape::Straight), "lines"),
                    (with(base, |o| o.rho = 0.05), "rho"),
                    (
                        with(base, |o| o.node_adjustment.max_iterations = 10),
                        "node_adjustment",
                    ),
                    (
                        base.with_size(GridSize::Counts { n: 6, m: 8 }),
                        "m other than n",
                    ),
                ],
            );
            // A setting given to both relaxations at once (as `--solver` or `--k-g` give
            // it) is the relaxation's and is honoured.
            let both = with(base, |o| {
                o.node_adjustment.solver = springgrid_relax::Solver::Multilevel;
                o.relaxation.solver = springgrid_relax::Solver::Multilevel;
            })
            .with_max_iterations(500);
            let mut c = both.relaxation.coefficients;
            c.k_g *= 2.0;
            assert!(lattice(&both.with_coefficients(c)).is_ok());
            // Several at once are named together.
            let two = with(base, |o| o.rho = 0.05).with_size_control(true);
            let message = lattice(&two).unwrap_err().to_string();
            assert!(message.contains("size_control on, rho cannot"), "{message}");
            // Trims, an input, are refused too.
            let trims = GridInputs {
                trims: vec![Trim::hole(Vec::new())],
                ..GridInputs::default()
            };
            let message = three_sided::refuse(&base, &trims).unwrap_err().to_string();
            assert!(
                message.contains("trims cannot be honoured on a three-sided surface"),
                "{message}"
            );
        }
    }

    #[test]
    fn a_three_sided_diagrid_is_a_patch_and_refuses_only_corners_and_the_ring_factor() {
        let none = GridInputs::default();
        let diagrid = |o: &GridOptions| three_sided::refuse(o, &none);
        let base = GridOptions::DEFAULT.with_pattern(Pattern::M2);
        refused(
            &diagrid,
            base,
            "three-sided",
            &[
                (
                    base.with_corners(CornerSpec::Vertices([0, 1, 2, 3])),
                    "corners",
                ),
                (with(base, |o| o.ring_grid_edge = 0.5), "ring_grid_edge"),
            ],
        );
        let honoured = with(base.with_size_control(true), |o| {
            o.line_pair = Some(LinePair::Second);
            o.rho = 0.05;
            o.lines = LineShape::Straight;
            o.node_adjustment.max_iterations = 10;
            o.size = GridSize::Counts { n: 6, m: 8 };
        });
        diagrid(&honoured).unwrap();
    }

    /// The refusals are wired into `generate`, before any stage runs.
    #[test]
    fn generate_refuses_before_the_first_stage() {
        let cases = [
            (
                Example::SunValley.mesh(24, 6),
                with(GridOptions::DEFAULT, |o| o.lines = LineShape::Straight),
                "lines cannot be honoured on a ring surface",
            ),
            (
                Example::Patch.mesh(12, 8),
                with(GridOptions::DEFAULT, |o| o.ring_grid_edge = 0.5),
                "ring_grid_edge cannot be honoured on a patch surface",
            ),
            (
                Example::ThreeSided.mesh(12, 12),
                GridOptions::DEFAULT
                    .with_topology(Topology::ThreeSided)
                    .with_corners(CornerSpec::Vertices([0, 1, 2, 3])),
                "corners cannot be honoured on a three-sided surface",
            ),
        ];
        for (mesh, options, message) in cases {
            let mut stages = Vec::new();
            let err = crate::generate(&mesh, &options, &mut |s, _, _| {
                stages.push(s);
                true
            })
            .unwrap_err();
            assert!(err.to_string().contains(message), "{err}");
            assert!(stages.is_empty(), "{stages:?}");
        }
    }
}
