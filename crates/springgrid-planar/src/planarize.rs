//! The planarity solver: a projection solver in the ShapeOp / Kangaroo2 style. Each step,
//! every goal proposes where its nodes should be (the local step) and every node moves to the
//! weighted mean of its proposals (the global step, a Jacobi average):
//!
//! - each quad proposes its four corners projected onto its plane (the plane through their
//!   centroid normal to both diagonals; weight `w_plane`);
//! - each node proposes its closest point on the surface mesh (weight `surface`);
//! - each edge and each quad diagonal proposes its two ends moved along it, about its middle,
//!   to its length in the relaxed grid (weight `regularity`), which keeps the cell shapes.
//!
//! Boundary nodes are then put back on their curves and corners or anchors on their points,
//! as the relaxation holds them. The steps repeat until every quad is within the tolerance
//! or the step limit. Each time the nodes settle (move by less than
//! [`PlanarOptions::settled`] of an edge in a step) short of the tolerance, `w_plane` (1 at
//! first) doubles, up to [`PlanarOptions::max_stiffening`]: the weights set where the balance
//! starts, the tolerance how far planarity is pushed past it.

use springgrid_geometry::{Cell, DVec3, Grid, SurfaceIndex};
use springgrid_relax::Constraints;

use crate::options::{PlanarOptions, PlanarSolver};
use crate::planarity::{PlanaritySummary, cell_planarity, max_quad_planarity};

/// Why [`planarize`] refused; the grid is left unchanged.
#[derive(Debug, Clone, PartialEq)]
pub enum PlanarError {
    /// The options, the constraints or the grid are not usable; the text says which and why.
    InvalidInput(String),
}

impl std::fmt::Display for PlanarError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            Self::InvalidInput(m) => write!(f, "planarity: {m}"),
        }
    }
}

impl std::error::Error for PlanarError {}

/// How [`planarize`] ended.
#[derive(Debug, Clone, Default, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct PlanarReport {
    /// Steps taken (both solvers' under [`PlanarSolver::Auto`]).
    pub iterations: usize,
    /// The solver whose grid was kept.
    #[serde(default)]
    pub solver: PlanarSolver,
    /// The tolerance asked for.
    pub tolerance: f64,
    /// The quads' planarity before the stage.
    pub before: PlanaritySummary,
    /// The quads' planarity after it.
    pub after: PlanaritySummary,
    /// Per cell, its planarity after the stage (`None` for a triangle). `#C` long.
    pub cell_planarity: Vec<Option<f64>>,
    /// Largest node distance from the surface mesh after the stage, model units.
    pub max_surface_distance: f64,
    /// Mean node distance from the surface mesh after the stage, model units.
    pub mean_surface_distance: f64,
    /// Largest node move of the stage, model units.
    pub max_move: f64,
    /// Whether every quad is within the tolerance.
    pub reached: bool,
    /// By how much the largest planarity exceeds the tolerance (0 when reached).
    pub missed_by: f64,
    /// The quad-plane weight the solver ended with (1, doubled each time the nodes settled
    /// short of the tolerance, at most [`PlanarOptions::max_stiffening`]).
    pub plane_weight: f64,
    /// Whether the nodes stopped moving short of the tolerance with the plane weight at its
    /// cap: the weights allow no more planarity.
    pub settled: bool,
    /// Whether the sliding solver's regularity guard stopped the stiffening: a stiffer plane
    /// weight folded a quad or took the quads' q below the guard
    /// ([`crate::GUARD_MEAN_Q`], [`crate::GUARD_MIN_Q`]), so the grid is the last one that
    /// passed (the relaxed grid when the first weight already failed).
    #[serde(default)]
    pub guarded: bool,
    /// Whether the step limit stopped the solver.
    pub hit_step_limit: bool,
    /// Whether `progress` cancelled it.
    pub cancelled: bool,
}

/// Makes the quads of `grid` planar to within `options.tolerance` as far as the weights
/// allow, keeping nodes near `surface`, the edge and diagonal lengths they have now, and the
/// boundary nodes on what `constraints` holds them to. Triangles are left to follow.
///
/// `progress(step, max planarity)` is called after each step; returning `false` stops at
/// once (the report says `cancelled`).
///
/// Deterministic: every step visits the cells, edges and nodes in their order, and the
/// result depends on nothing else.
///
/// # Runtime
/// `O(N + C)` per step plus one warm-started closest-point query per node; at most
/// `options.max_iterations` steps; one exact closest-point query per node at the end.
///
/// # Errors
/// [`PlanarError::InvalidInput`] for options out of range, constraints that do not fit the
/// grid, or a non-finite node; the grid is then unchanged.
pub fn planarize(
    grid: &mut Grid,
    surface: &SurfaceIndex,
    constraints: &Constraints,
    lines: &[[u32; 3]],
    options: &PlanarOptions,
    progress: &mut dyn FnMut(usize, f64) -> bool,
) -> Result<PlanarReport, PlanarError> {
    options.validate().map_err(PlanarError::InvalidInput)?;
    constraints
        .validate(grid.nodes.len())
        .map_err(PlanarError::InvalidInput)?;
    if options.solver == PlanarSolver::Sliding && grid.nodes.len() > crate::SLIDING_MAX_NODES {
        return Err(PlanarError::InvalidInput(format!(
            "the sliding planarity solver takes grids of at most {} nodes (its sparse \
             factorisation grows faster than the grid: 12k nodes took 6 minutes), this one has \
             {}: use the projection solver (or auto), or a larger edge",
            crate::SLIDING_MAX_NODES,
            grid.nodes.len()
        )));
    }
    if let Some(i) = grid.nodes.iter().position(|p| !p.is_finite()) {
        return Err(PlanarError::InvalidInput(format!("node {i} is not finite")));
    }
    let n = grid.nodes.len();
    if let Some(c) = grid
        .cells
        .iter()
        .position(|c| c.nodes().iter().any(|&v| v as usize >= n))
    {
        return Err(PlanarError::InvalidInput(format!(
            "cell {c} names a node the grid does not have"
        )));
    }

    let before = PlanaritySummary::of_grid(grid);
    let x0 = grid.nodes.clone();
    let quads: Vec<[u32; 4]> = grid
        .cells
        .iter()
        .filter_map(|c| match *c {
            Cell::Quad(q) => Some(q),
            Cell::Tri(_) => None,
        })
        .collect();
    let start = PlanarReport {
        tolerance: options.tolerance,
        before,
        ..PlanarReport::default()
    };
    let projection = |grid: &mut Grid,
                      progress: &mut dyn FnMut(usize, f64) -> bool|
     -> Result<PlanarReport, PlanarError> {
        let mut r = PlanarReport {
            solver: PlanarSolver::Projection,
            ..start.clone()
        };
        project(
            grid,
            surface,
            constraints,
            &quads,
            options,
            progress,
            &mut r,
        );
        finish(grid, surface, &x0, options, r)
    };
    // Auto slides only where it costs about what the projection solver does.
    if options.solver == PlanarSolver::Projection
        || (options.solver == PlanarSolver::Auto && n > crate::SLIDING_AUTO_MAX_NODES)
    {
        return projection(grid, progress);
    }
    let mut sliding = PlanarReport {
        solver: PlanarSolver::Sliding,
        ..start.clone()
    };
    let mut slid = grid.clone();
    crate::sliding::run(
        &mut slid,
        surface,
        constraints,
        lines,
        &quads,
        options,
        progress,
        &mut sliding,
    )?;
    let sliding = finish(&slid, surface, &x0, options, sliding)?;
    if options.solver == PlanarSolver::Sliding || sliding.reached || sliding.cancelled {
        *grid = slid;
        return Ok(sliding);
    }
    // Short of the tolerance: the projection solver from the same grid, the flatter kept.
    let mut projected = grid.clone();
    let steps = sliding.iterations;
    let other = projection(&mut projected, &mut |it, worst| progress(steps + it, worst))?;
    if other.cancelled || other.after.max < sliding.after.max {
        *grid = projected;
        Ok(PlanarReport {
            iterations: steps + other.iterations,
            ..other
        })
    } else {
        *grid = slid;
        Ok(PlanarReport {
            iterations: steps + other.iterations,
            ..sliding
        })
    }
}

/// The projection solver's steps (the module's description), filling the report's
/// iterations, plane weight and stop flags.
fn project(
    grid: &mut Grid,
    surface: &SurfaceIndex,
    constraints: &Constraints,
    quads: &[[u32; 4]],
    options: &PlanarOptions,
    progress: &mut dyn FnMut(usize, f64) -> bool,
    report: &mut PlanarReport,
) {
    let n = grid.nodes.len();
    // Regularity springs: every edge and every quad diagonal, at its relaxed length.
    let mut springs: Vec<(u32, u32, f64)> = grid
        .edges()
        .into_iter()
        .chain(quads.iter().flat_map(|q| [(q[0], q[2]), (q[1], q[3])]))
        .map(|(a, b)| {
            (
                a,
                b,
                grid.nodes[a as usize].distance(grid.nodes[b as usize]),
            )
        })
        .collect();
    springs.retain(|s| s.2 > 0.0);
    let mean_edge = grid.mean_edge_length().max(f64::MIN_POSITIVE);

    let mut point: Vec<Option<DVec3>> = vec![None; n];
    for p in &constraints.points {
        point[p.node as usize] = Some(p.target);
    }
    let mut curve_hint: Vec<f64> = (0..n)
        .map(|i| match constraints.node_curve[i] {
            Some(c) => {
                constraints.curves[c as usize]
                    .closest_point(grid.nodes[i])
                    .1
            }
            None => 0.0,
        })
        .collect();
    let mut surface_hint: Vec<Option<u32>> = vec![None; n];

    let w = options.weights;
    let mut worst = report.before.max;
    let mut plane_weight = 1.0f64;
    let mut next = grid.nodes.clone();
    let mut acc = vec![DVec3::ZERO; n];
    let mut weight = vec![0.0f64; n];
    while worst > options.tolerance {
        if report.iterations >= options.max_iterations {
            report.hit_step_limit = true;
            break;
        }
        let nodes = &grid.nodes;
        acc.fill(DVec3::ZERO);
        weight.fill(0.0);
        for (i, &p) in nodes.iter().enumerate() {
            if point[i].is_some() || constraints.node_curve[i].is_some() {
                continue;
            }
            let hit = surface.closest_point(p, surface_hint[i]);
            surface_hint[i] = Some(hit.triangle);
            acc[i] += w.surface * hit.point;
            weight[i] += w.surface;
        }
        for q in quads {
            let p = q.map(|i| nodes[i as usize]);
            let centre = 0.25 * (p[0] + p[1] + p[2] + p[3]);
            let normal = (p[2] - p[0]).cross(p[3] - p[1]).normalize_or_zero();
            for (k, &i) in q.iter().enumerate() {
                acc[i as usize] += plane_weight * (p[k] - normal * normal.dot(p[k] - centre));
                weight[i as usize] += plane_weight;
            }
        }
        if w.regularity > 0.0 {
            for &(a, b, rest) in &springs {
                let (pa, pb) = (nodes[a as usize], nodes[b as usize]);
                let mid = 0.5 * (pa + pb);
                let Some(u) = (pa - pb).try_normalize() else {
                    continue;
                };
                acc[a as usize] += w.regularity * (mid + 0.5 * rest * u);
                acc[b as usize] += w.regularity * (mid - 0.5 * rest * u);
                weight[a as usize] += w.regularity;
                weight[b as usize] += w.regularity;
            }
        }
        let mut moved = 0.0f64;
        for i in 0..n {
            let mut p = if weight[i] > 0.0 {
                acc[i] / weight[i]
            } else {
                nodes[i]
            };
            if let Some(t) = point[i] {
                p = t;
            } else if let Some(c) = constraints.node_curve[i] {
                let (q, s) = constraints.curves[c as usize].closest_point_near(p, curve_hint[i]);
                curve_hint[i] = s;
                p = q;
            }
            moved = moved.max(p.distance(nodes[i]));
            next[i] = p;
        }
        std::mem::swap(&mut grid.nodes, &mut next);
        report.iterations += 1;
        worst = max_quad_planarity(quads, &grid.nodes);
        if !progress(report.iterations, worst) {
            report.cancelled = true;
            break;
        }
        if moved <= options.settled * mean_edge && worst > options.tolerance {
            if plane_weight * 2.0 > options.max_stiffening {
                report.settled = true;
                break;
            }
            plane_weight *= 2.0;
        }
    }

    report.plane_weight = plane_weight;
}

/// The report's planarity, surface distances and moves after either solver.
fn finish(
    grid: &Grid,
    surface: &SurfaceIndex,
    x0: &[DVec3],
    options: &PlanarOptions,
    mut report: PlanarReport,
) -> Result<PlanarReport, PlanarError> {
    let n = grid.nodes.len();
    report.cell_planarity = cell_planarity(grid);
    report.after = PlanaritySummary::of(&report.cell_planarity);
    report.reached = report.after.max <= options.tolerance;
    report.missed_by = (report.after.max - options.tolerance).max(0.0);
    let (mut sum, mut max) = (0.0, 0.0f64);
    for (&p, &p0) in grid.nodes.iter().zip(x0) {
        let d = surface.closest_point_exact(p).distance_squared.sqrt();
        sum += d;
        max = max.max(d);
        report.max_move = report.max_move.max(p.distance(p0));
    }
    report.max_surface_distance = max;
    report.mean_surface_distance = if n > 0 { sum / n as f64 } else { 0.0 };
    Ok(report)
}

#[cfg(test)]
pub(crate) mod tests {
    use super::*;
    use springgrid_geometry::{Polyline, SurfaceMesh};
    use springgrid_relax::PointConstraint;

    /// The surface `z = f(x, y)` over `[0, 3]²`, `k x k` squares split in two.
    pub(crate) fn height_field(k: usize, f: impl Fn(f64, f64) -> f64) -> SurfaceMesh {
        let s = 3.0 / k as f64;
        let mut p = Vec::new();
        for j in 0..=k {
            for i in 0..=k {
                let (x, y) = (s * i as f64, s * j as f64);
                p.push(DVec3::new(x, y, f(x, y)));
            }
        }
        let mut t = Vec::new();
        let k1 = (k + 1) as u32;
        for j in 0..k as u32 {
            for i in 0..k as u32 {
                let a = j * k1 + i;
                t.push([a, a + 1, a + k1 + 1]);
                t.push([a, a + k1 + 1, a + k1]);
            }
        }
        SurfaceMesh::new(p, t).unwrap()
    }

    /// A `(c + 1) x (c + 1)` node grid of unit quads over `[0, c]²` at height `f`.
    pub(crate) fn quad_grid(c: usize, f: impl Fn(f64, f64) -> f64) -> Grid {
        let mut nodes = Vec::new();
        for j in 0..=c {
            for i in 0..=c {
                let (x, y) = (i as f64, j as f64);
                nodes.push(DVec3::new(x, y, f(x, y)));
            }
        }
        let c1 = (c + 1) as u32;
        let mut cells = Vec::new();
        for j in 0..c as u32 {
            for i in 0..c as u32 {
                let a = j * c1 + i;
                cells.push(Cell::Quad([a, a + 1, a + c1 + 1, a + c1]));
            }
        }
        Grid { nodes, cells }
    }

    /// A weak surface pull and strong regularity, with which the twisted grid gets planar.
    fn loose() -> crate::PlanarWeights {
        crate::PlanarWeights::DEFAULT
            .with_surface(0.02)
            .with_regularity(0.1)
    }

    fn run(
        grid: &mut Grid,
        surface: &SurfaceIndex,
        c: &Constraints,
        o: &PlanarOptions,
    ) -> PlanarReport {
        // The projection solver's tests; the sliding solver's are in `sliding`.
        let o = o.with_solver(crate::PlanarSolver::Projection);
        planarize(grid, surface, c, &[], &o, &mut |_, _| true).unwrap()
    }

    /// The twisted surface z = 0.1 (x - 1.5)(y - 1.5) (a hyperbolic paraboloid), on which
    /// the unit quads of a 3 x 3 grid are skew by up to 3.5 %.
    pub(crate) fn twisted() -> (Grid, SurfaceIndex) {
        let f = |x: f64, y: f64| 0.1 * (x - 1.5) * (y - 1.5);
        (quad_grid(3, f), SurfaceIndex::new(&height_field(24, f)))
    }

    #[test]
    fn a_twisted_grid_is_made_planar_near_the_surface() {
        let (mut g, surface) = twisted();
        let before = g.clone();
        let o = PlanarOptions::DEFAULT.with_weights(loose());
        let rep = run(&mut g, &surface, &Constraints::surface_only(16), &o);
        assert!(rep.before.max > 0.03, "{rep:?}");
        assert!(
            rep.reached && !rep.settled && !rep.hit_step_limit,
            "{rep:?}"
        );
        assert_eq!(rep.missed_by, 0.0);
        let measured = PlanaritySummary::of_grid(&g);
        assert_eq!(measured, rep.after);
        assert!(measured.max <= o.tolerance);
        // The grid lines are the surface's asymptotic lines, the worst case (planar quads
        // need a conjugate net): the weak surface pull lets the nodes go as far as
        // flattening it, but no farther than its height, 0.225 m either side.
        assert!(
            rep.max_surface_distance > 0.0 && rep.max_surface_distance <= 0.225 + 1e-9,
            "{rep:?}"
        );
        assert!(rep.max_move >= rep.max_surface_distance - 1e-12);
        // The edges keep their lengths to within 2 %.
        for (a, b) in g.edges() {
            let (l0, l1) = (
                before.nodes[a as usize].distance(before.nodes[b as usize]),
                g.nodes[a as usize].distance(g.nodes[b as usize]),
            );
            assert!((l1 / l0 - 1.0).abs() < 0.02, "edge {a}-{b}: {l0} -> {l1}");
        }
    }

    #[test]
    fn one_twisted_quad_with_three_held_corners_moves_only_the_fourth() {
        // Three corners held on points: the fourth has to go into their plane, z = 0.
        let (surface, mut g) = (
            SurfaceIndex::new(&height_field(8, |x, y| 0.05 * x * y)),
            Grid {
                nodes: vec![DVec3::ZERO, DVec3::X, DVec3::new(1.0, 1.0, 0.05), DVec3::Y],
                cells: vec![Cell::Quad([0, 1, 2, 3])],
            },
        );
        let mut c = Constraints::surface_only(4);
        c.points = [0u32, 1, 3]
            .map(|i| PointConstraint {
                node: i,
                target: g.nodes[i as usize],
            })
            .to_vec();
        let o = PlanarOptions::DEFAULT.with_tolerance(1e-4);
        let rep = run(&mut g, &surface, &c, &o);
        assert!(rep.reached, "{rep:?}");
        assert_eq!(&g.nodes[..2], &[DVec3::ZERO, DVec3::X]);
        assert_eq!(g.nodes[3], DVec3::Y);
        // Planarity 1e-4 of a √2 diagonal: the node at most 2 * 1e-4 * √2 out of z = 0.
        assert!(
            g.nodes[2].z.abs() < 2.0 * 1e-4 * 2f64.sqrt(),
            "{}",
            g.nodes[2]
        );
    }

    #[test]
    fn a_planar_grid_stays_unchanged() {
        // On a tilted plane the quads are planar to rounding; a tolerance below rounding
        // makes the solver step, and every goal proposes the node where it is.
        let f = |x: f64, y: f64| 0.3 * x - 0.2 * y;
        let surface = SurfaceIndex::new(&height_field(6, f));
        let mut g = quad_grid(3, f);
        let before = g.clone();
        let o = PlanarOptions::DEFAULT.with_tolerance(f64::MIN_POSITIVE);
        let rep = run(&mut g, &surface, &Constraints::surface_only(16), &o);
        assert!(rep.iterations >= 1 && rep.settled, "{rep:?}");
        for (p, q) in g.nodes.iter().zip(&before.nodes) {
            assert!(p.distance(*q) < 1e-12, "{p} vs {q}");
        }
        assert!(rep.max_surface_distance < 1e-12);
        // With the default tolerance no step is taken and nothing changes at all.
        let mut h = before.clone();
        let rep = run(
            &mut h,
            &surface,
            &Constraints::surface_only(16),
            &PlanarOptions::DEFAULT,
        );
        assert_eq!((rep.iterations, rep.reached), (0, true));
        assert_eq!(h, before);
    }

    #[test]
    fn boundary_nodes_stay_on_their_curves() {
        let (mut g, surface) = twisted();
        let mut c = Constraints::surface_only(16);
        // Row 0 held on its own polyline, which the twisted surface's edge is.
        c.curves = vec![Polyline::new(g.nodes[..4].to_vec())];
        for i in 0..4 {
            c.node_curve[i] = Some(0);
        }
        let rep = run(
            &mut g,
            &surface,
            &c,
            &PlanarOptions::DEFAULT.with_weights(loose()),
        );
        assert!(rep.reached, "{rep:?}");
        for i in 0..4 {
            let (q, _) = c.curves[0].closest_point(g.nodes[i]);
            assert!(q.distance(g.nodes[i]) < 1e-12, "node {i}");
        }
    }

    #[test]
    fn the_same_input_gives_the_same_bits() {
        let (g0, surface) = twisted();
        let o = PlanarOptions::DEFAULT.with_tolerance(1e-5);
        let (mut a, mut b) = (g0.clone(), g0);
        let ra = run(&mut a, &surface, &Constraints::surface_only(16), &o);
        let rb = run(&mut b, &surface, &Constraints::surface_only(16), &o);
        assert_eq!(a, b);
        assert_eq!(ra, rb);
    }

    #[test]
    fn tight_weights_say_by_how_much_they_miss() {
        // A strong pull to the surface settles short of the tolerance, and says so.
        let (mut g, surface) = twisted();
        let o =
            PlanarOptions::DEFAULT.with_weights(crate::PlanarWeights::DEFAULT.with_surface(100.0));
        let rep = run(&mut g, &surface, &Constraints::surface_only(16), &o);
        assert!(
            !rep.reached && (rep.settled || rep.hit_step_limit),
            "{rep:?}"
        );
        assert!((rep.missed_by - (rep.after.max - o.tolerance)).abs() < 1e-15);
        assert!(rep.after.max < rep.before.max);
    }

    #[test]
    fn bad_input_is_refused_and_changes_nothing() {
        let (mut g, surface) = twisted();
        let before = g.clone();
        let c = Constraints::surface_only(16);
        for o in [
            PlanarOptions::DEFAULT.with_tolerance(0.0),
            PlanarOptions::DEFAULT.with_tolerance(f64::NAN),
            PlanarOptions::DEFAULT.with_max_iterations(0),
            PlanarOptions::DEFAULT.with_weights(crate::PlanarWeights::DEFAULT.with_surface(0.0)),
            PlanarOptions::DEFAULT
                .with_weights(crate::PlanarWeights::DEFAULT.with_regularity(-1.0)),
        ] {
            let e = planarize(&mut g, &surface, &c, &[], &o, &mut |_, _| true);
            assert!(
                matches!(e, Err(PlanarError::InvalidInput(_))),
                "{o:?}: {e:?}"
            );
        }
        let e = planarize(
            &mut g,
            &surface,
            &Constraints::surface_only(3),
            &[],
            &PlanarOptions::DEFAULT,
            &mut |_, _| true,
        );
        assert!(e.is_err());
        assert_eq!(g, before);
    }

    #[test]
    fn cancel_stops_at_once() {
        let (mut g, surface) = twisted();
        let mut calls = 0;
        let rep = planarize(
            &mut g,
            &surface,
            &Constraints::surface_only(16),
            &[],
            &PlanarOptions::DEFAULT,
            &mut |it, _| {
                calls += 1;
                it < 2
            },
        )
        .unwrap();
        assert!(rep.cancelled && !rep.reached);
        assert_eq!((rep.iterations, calls), (2, 2));
    }
}
