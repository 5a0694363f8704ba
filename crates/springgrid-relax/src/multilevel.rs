//! Nonlinear multigrid on the structured node matrix: the full approximation scheme (FAS,
//! Brandt 1977) with the spring net of each coarser matrix as its coarse operator.
//!
//! Every grid of the pipeline comes from an `(m+2) x (n+2)` node matrix (a ring's `(m+2) x n`,
//! a three-sided lattice's triangle of it), and its nodes keep their matrix coordinates
//! through connection and filtering. A coarse level keeps the nodes of even rows and columns
//! (and the last row and column), joined as a quad spring net of their own (grid-edge,
//! face-edge, visual and fairness springs) with the same constraints: the surface, a
//! boundary node's curve, a corner's or anchor's point. One V-cycle on level `l`:
//!
//! 1. smooth: damped Jacobi sweeps `x_i ← Π_i(x_i + ω (F_i + τ_i) / K_i)` (`ω` 1, and 0.5
//!    from the first cycle that raises the residual on);
//! 2. restrict: the coarse nodes start where their fine nodes are, `x⁰`, and get the constant
//!    force `τ = Pᵀ g - g_c(x⁰)`, with `g` the fine level's constrained force (the one the
//!    residual measures) and `g_c` the coarse net's own: at `x⁰` the coarse net feels exactly
//!    the fine residual, so a fine equilibrium is a coarse one and nothing moves;
//! 3. solve the coarse level by the same cycle (the coarsest by sweeps alone);
//! 4. correct: `x ← Π(x + P (x_c - x⁰))`, `P` bilinear on the matrix coordinates;
//! 5. smooth again.
//!
//! The smoother removes what varies from node to node in a few sweeps, the coarse levels
//! what varies slowly, which is what takes explicit integration its hundreds of steps: the
//! cycle count hardly grows with the node count. All passes are sequential and in node
//! order, so results are deterministic.

use springgrid_geometry::{Cell, DVec3, Grid};

use crate::constraints::Constraints;
use crate::relax::{Model, Outcome, State};
use crate::spring_net::SpringNet;

/// Damping of the Jacobi smoother at the start of a run. `K_i`, the sum of the coefficients
/// on node `i`, bounds the diagonal of the springs' stiffness from above, so the full step
/// `ω = 1` is the largest the bound allows. Measured at the default tolerance (1e-4, patch
/// M4, default stages): 18 -> 9 cycles at 8k nodes, 26 -> 13 at 64k, against 0.5; on the
/// every-pattern table the same figures to the digits printed.
const OMEGA: f64 = 1.0;
/// The damping a run drops to, for good, on the first cycle that raises the fine residual:
/// with 1.0 throughout, some runs stalled into the fallback (waist M1 84 -> 508 steps, waist
/// M3 76 -> 620, three-sided M1 128 -> 184), which 0.5 (the damping of the sixth and seventh
/// sessions) does not.
const OMEGA_SAFE: f64 = 0.5;
/// Jacobi sweeps before and after each coarse correction.
const PRE_SWEEPS: usize = 2;
const POST_SWEEPS: usize = 2;
/// Jacobi sweeps on the coarsest level (a few rows by a few columns): 5, 10, 20 and 40 took
/// the same cycles on the patch at 8k nodes.
const COARSEST_SWEEPS: usize = 10;
/// A level with fewer nodes is not coarsened further.
const MIN_COARSE_NODES: usize = 24;
/// A matrix direction with fewer indices is not coarsened (a ring's columns: twice that).
const MIN_AXIS: u32 = 5;

/// One direction of a level's matrix: its index count, whether it wraps, and the fine
/// indices the next coarser level keeps.
#[derive(Clone)]
struct Axis {
    n: u32,
    periodic: bool,
    coarsen: bool,
    /// The kept fine indices, ascending.
    keep: Vec<u32>,
    /// Per fine index, its coarse index, or `u32::MAX` when not kept.
    coarse: Vec<u32>,
}

impl Axis {
    /// The axis of `n` indices that keeps every index in `forced` (the rows or columns of
    /// point-held boundary nodes: a coarse level without them lets the boundary slide past a
    /// merged side's vertex) and every second index between them. A span between two
    /// forced indices is taken in steps of two, the last one of three when the span is odd:
    /// a coarse cell of half the size would hold compressed springs, which buckle.
    fn new(n: u32, periodic: bool, forced: &[u32]) -> Self {
        let coarsen = if periodic {
            n >= 2 * MIN_AXIS
        } else {
            n >= MIN_AXIS
        };
        let keep: Vec<u32> = if !coarsen {
            (0..n).collect()
        } else {
            let mut f: Vec<u32> = forced.iter().copied().filter(|&i| i < n).collect();
            if periodic {
                f.push(0);
            } else {
                f.extend([0, n - 1]);
            }
            f.sort_unstable();
            f.dedup();
            let mut keep = Vec::new();
            for (k, &lo) in f.iter().enumerate() {
                // The next forced index (a ring: the first again, one period on).
                let hi = match f.get(k + 1) {
                    Some(&hi) => hi,
                    None if periodic => f[0] + n,
                    None => {
                        keep.push(lo);
                        break;
                    }
                };
                let mut i = lo;
                while hi - i >= 4 {
                    keep.push(i);
                    i += 2;
                }
                keep.push(i);
            }
            keep
        };
        let mut coarse = vec![u32::MAX; n as usize];
        for (k, &i) in keep.iter().enumerate() {
            coarse[i as usize] = k as u32;
        }
        Self {
            n,
            periodic,
            coarsen,
            keep,
            coarse,
        }
    }

    /// The coarse index of fine index `i`, when it is kept.
    fn kept(&self, i: u32) -> Option<u32> {
        let k = self.coarse[i as usize];
        (k != u32::MAX).then_some(k)
    }

    fn coarse_n(&self) -> u32 {
        self.keep.len() as u32
    }

    /// The coarse indices fine index `i` is interpolated from, with their weights (linear
    /// in the index).
    fn parents(&self, i: u32) -> [(u32, f64); 2] {
        if let Some(k) = self.kept(i) {
            return [(k, 1.0), (k, 0.0)];
        }
        // The kept indices either side (a ring: past the last kept, the first again).
        let after = self.keep.partition_point(|&k| k < i);
        let (lo, a) = (self.keep[after - 1], after as u32 - 1);
        let (hi, b) = match self.keep.get(after) {
            Some(&hi) => (hi, after as u32),
            None => (self.keep[0] + self.n, 0),
        };
        let t = f64::from(i - lo) / f64::from(hi - lo);
        [(a, 1.0 - t), (b, t)]
    }
}

/// The matrix coordinates of one level's nodes.
struct Coords {
    node: Vec<(u32, u32)>,
    /// The level's cells (node indices), for which unit squares of the matrix they cover.
    cells: Vec<Cell>,
    rows: u32,
    cols: u32,
    periodic: bool,
}

/// One coarse level and its link to the next finer one.
struct Level {
    net: SpringNet,
    constraints: Constraints,
    /// Per node of this level, the node of the finer level it was.
    fine: Vec<u32>,
    /// Prolongation: finer node `i` is interpolated from `weights[start[i]..start[i + 1]]`.
    start: Vec<u32>,
    weights: Vec<(u32, f64)>,
}

impl Level {
    fn parents(&self, i: usize) -> &[(u32, f64)] {
        &self.weights[self.start[i] as usize..self.start[i + 1] as usize]
    }
}

/// The coarse levels below a grid, finest first.
pub(crate) struct Hierarchy {
    levels: Vec<Level>,
    /// Whether the fine matrix lacks slots (a trimmed grid, or a diagrid's alternate nodes):
    /// a stalled run then goes on from its start, not from its best state.
    holed: bool,
}

impl Hierarchy {
    /// The hierarchy of `model`'s net, or `None` without matrix coordinates or when the grid
    /// is too small to coarsen.
    pub(crate) fn new(model: &Model<'_>) -> Option<Self> {
        let (node, periodic_cols) = model.net.matrix.as_ref()?;
        let rows = node.iter().map(|&(r, _)| r + 1).max()?;
        let cols =
            periodic_cols.unwrap_or_else(|| node.iter().map(|&(_, c)| c + 1).max().unwrap_or(0));
        let holed = (node.len() as u64) < u64::from(rows) * u64::from(cols);
        let mut coords = Coords {
            node: node.clone(),
            cells: model.net.cells.clone(),
            rows,
            cols,
            periodic: periodic_cols.is_some(),
        };
        let mut levels = Vec::new();
        let mut constraints = model.constraints;
        while let Some((level, next)) = coarsen(&coords, constraints) {
            levels.push(level);
            coords = next;
            constraints = &levels.last()?.constraints;
        }
        (!levels.is_empty()).then_some(Self { levels, holed })
    }

    /// Whether the fine matrix lacks slots ([`Hierarchy::holed`]).
    pub(crate) fn holed(&self) -> bool {
        self.holed
    }

    /// Number of coarse levels.
    #[cfg(test)]
    pub(crate) fn depth(&self) -> usize {
        self.levels.len()
    }
}

/// Which unit squares of a level's matrix its cells cover (a square counts as covered when
/// its centre lies in or on a cell, in matrix coordinates).
struct Coverage {
    rows: u32,
    cols: u32,
    periodic: bool,
    square: Vec<bool>,
}

/// Twice the signed area of `a b c` in matrix coordinates `(row, column)`.
fn cross(a: (f64, f64), b: (f64, f64), c: (f64, f64)) -> f64 {
    (b.0 - a.0) * (c.1 - a.1) - (b.1 - a.1) * (c.0 - a.0)
}

/// Whether `p` lies in the convex polygon `poly` (either orientation): strictly inside, or
/// `on_edge` also on its boundary.
fn inside(poly: &[(f64, f64)], p: (f64, f64), on_edge: bool) -> bool {
    let eps = 1e-9;
    let s: Vec<f64> = (0..poly.len())
        .map(|k| cross(poly[k], poly[(k + 1) % poly.len()], p))
        .collect();
    let lim = if on_edge { -eps } else { eps };
    s.iter().all(|&x| x >= lim) || s.iter().all(|&x| -x >= lim)
}

impl Coverage {
    fn new(coords: &Coords) -> Self {
        let (rows, cols) = (coords.rows, coords.cols);
        let mut square = vec![false; (rows * cols) as usize];
        for cell in &coords.cells {
            let mut poly: Vec<(f64, f64)> = cell
                .nodes()
                .iter()
                .map(|&v| {
                    let (r, c) = coords.node[v as usize];
                    (f64::from(r), f64::from(c))
                })
                .collect();
            if coords.periodic {
                // A cell across the seam: its low columns one period on.
                let (lo, hi) = poly
                    .iter()
                    .fold((f64::MAX, f64::MIN), |(l, h), p| (l.min(p.1), h.max(p.1)));
                if hi - lo > f64::from(cols) / 2.0 {
                    poly.iter_mut()
                        .filter(|p| p.1 < f64::from(cols) / 2.0)
                        .for_each(|p| p.1 += f64::from(cols));
                }
            }
            let (r_lo, r_hi, c_lo, c_hi) = poly.iter().fold(
                (f64::MAX, f64::MIN, f64::MAX, f64::MIN),
                |(a, b, c, d), p| (a.min(p.0), b.max(p.0), c.min(p.1), d.max(p.1)),
            );
            for r in r_lo as u32..r_hi as u32 {
                for c in c_lo as u32..c_hi as u32 {
                    let centre = (f64::from(r) + 0.5, f64::from(c) + 0.5);
                    if r < rows && inside(&poly, centre, true) {
                        square[(r * cols + c % cols) as usize] = true;
                    }
                }
            }
        }
        Self {
            rows,
            cols,
            periodic: coords.periodic,
            square,
        }
    }

    fn at(&self, r: u32, c: u32) -> bool {
        let c = if self.periodic { c % self.cols } else { c };
        r < self.rows && c < self.cols && self.square[(r * self.cols + c) as usize]
    }

    /// Whether every unit square of rows `r0..r1` and columns `c0..c1` is covered.
    fn covers_rect(&self, r0: u32, r1: u32, c0: u32, c1: u32) -> bool {
        (r0..r1).all(|r| (c0..c1).all(|c| self.at(r, c)))
    }

    /// Whether every unit square whose centre lies strictly inside the triangle `t` (matrix
    /// corners) is covered.
    fn covers(&self, t: [(u32, u32); 3]) -> bool {
        let poly = t.map(|(r, c)| (f64::from(r), f64::from(c)));
        let r0 = t.iter().map(|p| p.0).min().unwrap_or(0);
        let r1 = t.iter().map(|p| p.0).max().unwrap_or(0);
        let c0 = t.iter().map(|p| p.1).min().unwrap_or(0);
        let c1 = t.iter().map(|p| p.1).max().unwrap_or(0);
        (r0..r1).all(|r| {
            (c0..c1).all(|c| {
                let centre = (f64::from(r) + 0.5, f64::from(c) + 0.5);
                !inside(&poly, centre, false) || self.at(r, c)
            })
        })
    }
}

/// The next coarser level of a level with coordinates `coords` and constraints `fine`.
fn coarsen(coords: &Coords, fine: &Constraints) -> Option<(Level, Coords)> {
    // The rows and columns of point-held boundary nodes (corners, merged sides' vertices)
    // stay in the coarse matrix: without them its boundary slides past the point.
    let (mut pr, mut pc): (Vec<u32>, Vec<u32>) = fine
        .points
        .iter()
        .filter(|p| fine.node_curve[p.node as usize].is_some())
        .map(|p| coords.node[p.node as usize])
        .unzip();
    pr.sort_unstable();
    pc.sort_unstable();
    let ra = Axis::new(coords.rows, false, &pr);
    let ca = Axis::new(coords.cols, coords.periodic, &pc);
    if !ra.coarsen && !ca.coarsen {
        return None;
    }
    let (cr, cc) = (ra.coarse_n(), ca.coarse_n());
    let slot_of = |a: u32, b: u32| (a * cc + b) as usize;
    let mut slot = vec![u32::MAX; (cr * cc) as usize];
    let mut fine_of = Vec::new();
    let mut node = Vec::new();
    for (i, &(r, c)) in coords.node.iter().enumerate() {
        if let (Some(a), Some(b)) = (ra.kept(r), ca.kept(c)) {
            let s = slot_of(a, b);
            if slot[s] == u32::MAX {
                slot[s] = fine_of.len() as u32;
                fine_of.push(i as u32);
                node.push((a, b));
            }
        }
    }
    let nc = fine_of.len();
    if nc < MIN_COARSE_NODES || 10 * nc > 7 * coords.node.len() {
        return None;
    }
    let at = |a: u32, b: u32| slot[slot_of(a, b)];
    // The coarse matrix's cells: quads, or triangles where a corner is missing.
    // A coarse cell only where the finer cells cover it: across a trimmed notch or hole a
    // coarse spring would join nodes the finer net does not, and pull them over the trim.
    let covered = Coverage::new(coords);
    let mut cells = Vec::new();
    let cell_cols = if ca.periodic { cc } else { cc - 1 };
    for a in 0..cr - 1 {
        for b in 0..cell_cols {
            let b1 = (b + 1) % cc;
            let q = [at(a, b), at(a, b1), at(a + 1, b1), at(a + 1, b)];
            // The corners in the finer matrix (a ring's last column unwrapped).
            let (r0, r1) = (ra.keep[a as usize], ra.keep[a as usize + 1]);
            let c0 = ca.keep[b as usize];
            let c1 = ca.keep.get(b as usize + 1).copied().unwrap_or(ca.n);
            let corner = [(r0, c0), (r0, c1), (r1, c1), (r1, c0)];
            let present: Vec<usize> = (0..4).filter(|&k| q[k] != u32::MAX).collect();
            let tri = |k: [usize; 3]| {
                covered
                    .covers(k.map(|i| corner[i]))
                    .then_some(Cell::Tri(k.map(|i| q[i])))
            };
            match present.len() {
                4 if covered.covers_rect(r0, r1, c0, c1) => cells.push(Cell::Quad(q)),
                4 => {
                    let mut halves: Vec<Cell> =
                        [[0, 1, 2], [0, 2, 3]].into_iter().filter_map(tri).collect();
                    if halves.is_empty() {
                        halves = [[0, 1, 3], [1, 2, 3]].into_iter().filter_map(tri).collect();
                    }
                    cells.extend(halves);
                }
                3 => cells.extend(tri([present[0], present[1], present[2]])),
                _ => {}
            }
        }
    }
    let constraints = fine.restricted(&fine_of);
    let node_curve = &constraints.node_curve;
    let mut pointed = vec![false; nc];
    for p in &constraints.points {
        pointed[p.node as usize] = true;
    }
    // Fairness along the coarse rows and columns through the free nodes.
    let mut lines = Vec::new();
    for (k, &(a, b)) in node.iter().enumerate() {
        if node_curve[k].is_some() || pointed[k] {
            continue;
        }
        let k = k as u32;
        let (left, right) = if ca.periodic {
            (Some((b + cc - 1) % cc), Some((b + 1) % cc))
        } else {
            (b.checked_sub(1), (b + 1 < cc).then_some(b + 1))
        };
        if let (Some(l), Some(r)) = (left, right) {
            let (l, r) = (at(a, l), at(a, r));
            if l != u32::MAX && r != u32::MAX {
                lines.push([l, k, r]);
            }
        }
        if a >= 1 && a + 1 < cr {
            let (l, r) = (at(a - 1, b), at(a + 1, b));
            if l != u32::MAX && r != u32::MAX {
                lines.push([l, k, r]);
            }
        }
    }
    // Bilinear prolongation on the matrix coordinates, renormalised over the parents that
    // exist (a trimmed or triangular matrix lacks some).
    let mut start = Vec::with_capacity(coords.node.len() + 1);
    let mut weights = Vec::with_capacity(coords.node.len() * 4);
    start.push(0);
    for &(r, c) in &coords.node {
        let first = weights.len();
        for (pa, wa) in ra.parents(r) {
            for (pb, wb) in ca.parents(c) {
                let w = wa * wb;
                let s = at(pa, pb);
                if w > 0.0 && s != u32::MAX {
                    weights.push((s, w));
                }
            }
        }
        let sum: f64 = weights[first..].iter().map(|&(_, w)| w).sum();
        weights[first..].iter_mut().for_each(|(_, w)| *w /= sum);
        start.push(weights.len() as u32);
    }
    let grid = Grid {
        nodes: Vec::new(),
        cells,
    };
    let level = Level {
        net: SpringNet::new(&grid).with_lines(lines),
        constraints,
        fine: fine_of,
        start,
        weights,
    };
    let next = Coords {
        node,
        cells: level.net.cells.clone(),
        rows: cr,
        cols: cc,
        periodic: ca.periodic,
    };
    Some((level, next))
}

/// The forces of `model` at `st.x`, plus the constant `tau` of a coarse level.
fn forces(model: &Model<'_>, st: &mut State, tau: Option<&[DVec3]>) {
    model.forces(st);
    if let Some(tau) = tau {
        st.f.iter_mut().zip(tau).for_each(|(f, t)| *f += *t);
    }
}

/// The residual of `model` (plus `tau`) at `st.x`, its constrained force left in `st.g`.
fn residual(model: &Model<'_>, st: &mut State, tau: Option<&[DVec3]>) -> f64 {
    forces(model, st, tau);
    model.residual(st)
}

/// Damped Jacobi sweeps, each followed by the strict projections.
///
/// On a coarse level (`tau` given) the step is taken along the constrained force `g + τ`
/// (the residual's), not the raw force: the coarse net's own force at its start, far from
/// its own equilibrium, has large components the constraints absorb, and stepping along them
/// would move the nodes where the fine residual asks for nothing.
///
/// `evaluated`: `st.f` (and with `tau`, `st.g`) already hold the model's force (and
/// constrained force) at `st.x`, so the first sweep need not evaluate them again, which it
/// would only repeat exactly when the evaluation leaves the warm-start hints as they are
/// ([`Model::forces_keep_hints`]).
fn smooth(
    model: &Model<'_>,
    st: &mut State,
    tau: Option<&[DVec3]>,
    (sweeps, omega): (usize, f64),
    evaluated: bool,
) {
    let held = model.options.strict.points;
    let mut fresh = evaluated && model.forces_keep_hints();
    for _ in 0..sweeps {
        let reuse = std::mem::take(&mut fresh);
        match tau {
            None if reuse => {}
            None => forces(model, st, None),
            Some(tau) => {
                if !reuse {
                    model.forces(st);
                    model.residual(st);
                }
                st.f.iter_mut()
                    .zip(st.g.iter().zip(tau))
                    .for_each(|(f, (g, t))| *f = *g + *t);
            }
        }
        for (i, x) in st.x.iter_mut().enumerate() {
            let k = model.stiffness[i];
            if k > 0.0 && !(held && model.pointed[i]) {
                *x += st.f[i] * (omega / k);
            }
        }
        model.project(st, false);
    }
}

/// The buffers of the coarse levels.
struct Coarse<'a> {
    models: Vec<Model<'a>>,
    states: Vec<State>,
    start: Vec<Vec<DVec3>>,
    tau: Vec<Vec<DVec3>>,
}

/// The rest of one V-cycle from the fine level `st`, already smoothed and its constrained
/// force in `st.g` (by [`run`], which tests its residual there): down the hierarchy and back.
fn cycle(model: &Model<'_>, h: &Hierarchy, st: &mut State, c: &mut Coarse<'_>, omega: f64) {
    let depth = h.levels.len();
    // Down: smooth each level, then hand its residual to the next as a constant force.
    for l in 0..depth {
        let (fine_st, coarse_st) = pair(st, &mut c.states, l);
        let fine_model = if l == 0 { model } else { &c.models[l - 1] };
        let fine_tau = if l == 0 {
            None
        } else {
            Some(&c.tau[l - 1][..])
        };
        if l > 0 {
            // The state was evaluated at its restriction (below, one level up).
            smooth(fine_model, fine_st, fine_tau, (PRE_SWEEPS, omega), true);
            residual(fine_model, fine_st, fine_tau);
        }
        let level = &h.levels[l];
        for (k, &i) in level.fine.iter().enumerate() {
            let i = i as usize;
            coarse_st.x[k] = fine_st.x[i];
            coarse_st.hints.triangle[k] = fine_st.hints.triangle[i];
            coarse_st.hints.arc[k] = fine_st.hints.arc[i];
        }
        c.start[l].copy_from_slice(&coarse_st.x);
        let coarse_model = &c.models[l];
        coarse_model.forces(coarse_st);
        coarse_model.residual(coarse_st);
        let tau = &mut c.tau[l];
        for (t, g) in tau.iter_mut().zip(&coarse_st.g) {
            *t = -*g;
        }
        for (i, g) in fine_st.g.iter().enumerate() {
            for &(k, w) in level.parents(i) {
                tau[k as usize] += *g * w;
            }
        }
    }
    smooth(
        &c.models[depth - 1],
        &mut c.states[depth - 1],
        Some(&c.tau[depth - 1]),
        (COARSEST_SWEEPS, omega),
        true,
    );
    // Up: each level takes its coarse level's correction, then is smoothed again.
    for l in (0..depth).rev() {
        let (fine_st, coarse_st) = pair(st, &mut c.states, l);
        let fine_model = if l == 0 { model } else { &c.models[l - 1] };
        let fine_tau = if l == 0 {
            None
        } else {
            Some(&c.tau[l - 1][..])
        };
        let level = &h.levels[l];
        let start = &c.start[l];
        for (i, x) in fine_st.x.iter_mut().enumerate() {
            let mut d = DVec3::ZERO;
            for &(k, w) in level.parents(i) {
                d += (coarse_st.x[k as usize] - start[k as usize]) * w;
            }
            *x += d;
        }
        // No projection here: the first sweep's own projection puts the nodes back.
        smooth(fine_model, fine_st, fine_tau, (POST_SWEEPS, omega), false);
    }
}

/// Level `l`'s state and the next coarser one's (level 0 is the fine state `st`).
fn pair<'s>(
    st: &'s mut State,
    coarse: &'s mut [State],
    l: usize,
) -> (&'s mut State, &'s mut State) {
    if l == 0 {
        (st, &mut coarse[0])
    } else {
        let (a, b) = coarse.split_at_mut(l);
        (&mut a[l - 1], &mut b[0])
    }
}

/// Cycles after which a run that has not converged is handed to the paper's Verlet: the
/// patch converges in 9 to 16 cycles from 1k to 64k nodes; a diagrid (M2) on a graded
/// surface can stall, its coarse quads a poor model of the diagonal net.
pub(crate) const MAX_CYCLES: usize = 60;

/// A stalled or diverging run falls back when its residual exceeds the best one by this factor.
const GROWTH: f64 = 20.0;

/// Runs V-cycles from `st` (projected by the caller) until the fine residual falls below the
/// tolerance, the step limit (in cycles), or a cancel.
///
/// Returns `Err(cycles)` when the run stalls (no convergence in [`MAX_CYCLES`]) or its residual
/// grows [`GROWTH`] times over its best: `st` then holds the best state met, for the caller to
/// finish with Verlet; on a holed matrix ([`Hierarchy::holed`]: trimmed) it holds the state the
/// run started from instead, which the caller finishes with Verlet's first steps and the
/// projective solver (`relax::holed_fallback`). The best state of a stalled run on a trimmed
/// grid can hold the trim nodes in an arrangement Verlet does not recover from (seeded random
/// trims, `trim_sweep` example: 2 of 64 runs fell from min q 0.75 / 0.69 along the trim to
/// 0.13 / 0.24), while on a full matrix it is Verlet's best start (patch M3: 132 steps after
/// the cycles against 1,132 from the start).
pub(crate) fn run(
    model: &Model<'_>,
    h: &Hierarchy,
    st: &mut State,
    progress: &mut dyn FnMut(usize, f64) -> bool,
) -> Result<Outcome, usize> {
    let options = model.options;
    let mut residual = model.evaluate(st);
    if residual < options.tolerance {
        return Ok(Outcome::Stopped(0, residual, true, false));
    }
    // The best state met, with its warm-start hints: a curve's projection searches near its
    // hint, and the hints of a diverged state would pull the restored nodes to far arcs.
    let mut best = (residual, st.x.clone(), st.hints.clone());
    let start = h.holed.then(|| (st.x.clone(), st.hints.clone()));
    let mut coarse = Coarse {
        models: h
            .levels
            .iter()
            .map(|l| Model::new(&l.net, model.surface, &l.constraints, options))
            .collect(),
        states: h
            .levels
            .iter()
            .map(|l| State::new(vec![DVec3::ZERO; l.fine.len()]))
            .collect(),
        start: h
            .levels
            .iter()
            .map(|l| vec![DVec3::ZERO; l.fine.len()])
            .collect(),
        tau: h
            .levels
            .iter()
            .map(|l| vec![DVec3::ZERO; l.fine.len()])
            .collect(),
    };
    let mut omega = OMEGA;
    // Each cycle starts with the fine level's pre-smoothing, whose residual is the one tested:
    // the end of a cycle needs no evaluation of its own.
    for it in 0..=options.max_iterations {
        if it > 0 {
            smooth(model, st, None, (PRE_SWEEPS, omega), false);
            let last = residual;
            residual = self::residual(model, st, None);
            if residual > last {
                omega = OMEGA_SAFE;
            }
            if !progress(it, residual) {
                if !residual.is_finite() || st.x.iter().any(|p| !p.is_finite()) {
                    st.x.copy_from_slice(&best.1);
                    st.hints.clone_from(&best.2);
                }
                return Ok(Outcome::Stopped(it, residual, false, true));
            }
            if residual < options.tolerance {
                return Ok(Outcome::Stopped(it, residual, true, false));
            }
            if residual < best.0 {
                best.0 = residual;
                best.1.copy_from_slice(&st.x);
                best.2.clone_from(&st.hints);
            }
            let diverging = !residual.is_finite() || residual > GROWTH * best.0;
            if it == options.max_iterations && !diverging {
                break;
            }
            if diverging || it >= MAX_CYCLES {
                let (x, hints) = start.as_ref().map_or((&best.1, &best.2), |s| (&s.0, &s.1));
                st.x.copy_from_slice(x);
                st.hints.clone_from(hints);
                return Err(it);
            }
        } else {
            // `evaluate` above left the forces at `st.x`.
            smooth(model, st, None, (PRE_SWEEPS, omega), true);
            self::residual(model, st, None);
        }
        cycle(model, h, st, &mut coarse, omega);
    }
    Ok(Outcome::Stopped(
        options.max_iterations,
        residual,
        false,
        false,
    ))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::{PointConstraint, RelaxOptions, Solver, relax};
    use springgrid_geometry::{SurfaceIndex, SurfaceMesh};

    #[test]
    fn odd_ends_are_taken_as_spans_of_three() {
        // Open, 7 indices: 0 2 4 6 kept.
        let a = Axis::new(7, false, &[]);
        let kept: Vec<Option<u32>> = (0..7).map(|i| a.kept(i)).collect();
        assert_eq!(kept, [Some(0), None, Some(1), None, Some(2), None, Some(3)]);
        assert_eq!(a.coarse_n(), 4);
        // Open, 6 indices: 0 2 5 kept, 3 and 4 at a third and two thirds of the last span.
        let a = Axis::new(6, false, &[]);
        assert_eq!(a.coarse_n(), 3);
        assert_eq!(a.kept(5), Some(2));
        assert_eq!(a.kept(4), None);
        let [(p, w), (q, v)] = a.parents(3);
        assert_eq!((p, q), (1, 2));
        assert!((w - 2.0 / 3.0).abs() < 1e-15 && (v - 1.0 / 3.0).abs() < 1e-15);
        // A ring of 11: 0 2 4 6 8 kept, 9 and 10 between 8 and 0 again.
        let a = Axis::new(11, true, &[]);
        assert_eq!(a.coarse_n(), 5);
        let [(p, w), (q, v)] = a.parents(10);
        assert_eq!((p, q), (4, 0));
        assert!((w - 1.0 / 3.0).abs() < 1e-15 && (v - 2.0 / 3.0).abs() < 1e-15);
        // A forced index (a point-held node's row) is kept, the spans either side in twos
        // and threes: 13 indices forced at 5 keep 0 2 5 7 9 12.
        let a = Axis::new(13, false, &[5]);
        let kept: Vec<u32> = (0..13).filter(|&i| a.kept(i).is_some()).collect();
        assert_eq!(kept, [0, 2, 5, 7, 9, 12]);
        let [(p, w), (q, v)] = a.parents(4);
        assert_eq!((p, q), (1, 2));
        assert!((w - 1.0 / 3.0).abs() < 1e-15 && (v - 2.0 / 3.0).abs() < 1e-15);
        // Adjacent forced indices make a span of one.
        let a = Axis::new(11, true, &[3, 4]);
        let kept: Vec<u32> = (0..11).filter(|&i| a.kept(i).is_some()).collect();
        assert_eq!(kept, [0, 3, 4, 6, 8]);
        // Too short to coarsen: identity.
        assert_eq!(Axis::new(4, false, &[]).coarse_n(), 4);
    }

    /// A 17 x 17 quad matrix on the plane z = 0 with a spacing of 1, interior nodes displaced
    /// by a smooth bump, the boundary held.
    fn bumped() -> (Grid, SpringNet, Constraints, SurfaceIndex) {
        let n = 17u32;
        let mut nodes = Vec::new();
        let mut coords = Vec::new();
        for r in 0..n {
            for c in 0..n {
                let (x, y) = (c as f64 - 8.0, r as f64 - 8.0);
                let bump = (std::f64::consts::PI * (x + 8.0) / 16.0).sin()
                    * (std::f64::consts::PI * (y + 8.0) / 16.0).sin();
                nodes.push(DVec3::new(x + 1.5 * bump, y + 0.7 * bump, 0.0));
                coords.push((r, c));
            }
        }
        let mut cells = Vec::new();
        for r in 0..n - 1 {
            for c in 0..n - 1 {
                let i = r * n + c;
                cells.push(Cell::Quad([i, i + 1, i + n + 1, i + n]));
            }
        }
        let grid = Grid { nodes, cells };
        let mut lines = Vec::new();
        for r in 1..n - 1 {
            for c in 1..n - 1 {
                let i = r * n + c;
                lines.push([i - 1, i, i + 1]);
                lines.push([i - n, i, i + n]);
            }
        }
        let net = SpringNet::new(&grid)
            .with_lines(lines)
            .with_matrix_nodes(coords, None)
            .unwrap();
        let mut constraints = Constraints::surface_only(grid.nodes.len());
        for (i, &(r, c)) in net.matrix.as_ref().unwrap().0.iter().enumerate() {
            if r == 0 || c == 0 || r == n - 1 || c == n - 1 {
                constraints.points.push(PointConstraint {
                    node: i as u32,
                    target: grid.nodes[i],
                });
            }
        }
        let p: Vec<DVec3> = (0..=4)
            .flat_map(|j| {
                (0..=4)
                    .map(move |i| DVec3::new(-10.0 + 5.0 * i as f64, -10.0 + 5.0 * j as f64, 0.0))
            })
            .collect();
        let mut t = Vec::new();
        for j in 0..4u32 {
            for i in 0..4u32 {
                let a = j * 5 + i;
                t.push([a, a + 1, a + 6]);
                t.push([a, a + 6, a + 5]);
            }
        }
        let surface = SurfaceIndex::new(&SurfaceMesh::new(p, t).unwrap());
        (grid, net, constraints, surface)
    }

    #[test]
    fn multilevel_settles_where_verlet_does_in_fewer_iterations() {
        let (grid, net, constraints, surface) = bumped();
        let model_options = RelaxOptions::DEFAULT;
        let model = Model::new(&net, &surface, &constraints, &model_options);
        let h = Hierarchy::new(&model).unwrap();
        // 17 -> 9 -> 5: two coarse levels.
        assert_eq!(h.depth(), 2);
        let mut out = Vec::new();
        for solver in [Solver::Verlet, Solver::Multilevel] {
            let mut g = grid.clone();
            let opts = RelaxOptions::DEFAULT
                .with_solver(solver)
                .with_tolerance(1e-9)
                .with_max_iterations(100_000);
            let rep = relax(&mut g, &net, &surface, &constraints, &opts, &mut |_, _| {
                true
            })
            .unwrap();
            assert!(rep.converged, "{solver}: {rep:?}");
            out.push((g, rep));
        }
        let (verlet, multilevel) = (&out[0], &out[1]);
        let gap = verlet
            .0
            .nodes
            .iter()
            .zip(&multilevel.0.nodes)
            .map(|(a, b)| a.distance(*b))
            .fold(0.0, f64::max);
        assert!(gap < 1e-5, "{gap}");
        // The bump is gone: the equilibrium of a square net is the square lattice.
        assert!(multilevel.0.nodes[8 * 17 + 8].length() < 1e-5);
        assert!(
            5 * multilevel.1.iterations < verlet.1.iterations,
            "{} cycles against {} steps",
            multilevel.1.iterations,
            verlet.1.iterations
        );
        assert_eq!(multilevel.1.time_step, 0.0);
    }

    #[test]
    fn without_matrix_coordinates_it_runs_verlet() {
        let (grid, net, constraints, surface) = bumped();
        let net = SpringNet {
            matrix: None,
            ..net
        };
        let mut g = grid.clone();
        let opts = RelaxOptions::DEFAULT.with_solver(Solver::Multilevel);
        let rep = relax(&mut g, &net, &surface, &constraints, &opts, &mut |_, _| {
            true
        })
        .unwrap();
        assert!(rep.converged && rep.time_step > 0.0, "{rep:?}");
        assert_eq!(rep.solver, Solver::Multilevel);
    }
}
