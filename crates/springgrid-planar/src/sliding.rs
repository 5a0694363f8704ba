//! The sliding solver (tenth session): damped Gauss-Newton (Levenberg-Marquardt) on every
//! node's position at once, with the nodes free to slide along the surface.
//!
//! A quad can be planar only where the grid follows a conjugate net of the surface; the
//! projection solver ([`crate::PlanarSolver::Projection`]) holds each edge near its relaxed
//! length, so the nodes cannot slide to such a net and must leave the surface instead. Here
//! the goals are residuals of one least-squares problem, each dimensionless:
//!
//! - **plane**, per quad: the distance between its diagonals over their mean length (its
//!   planarity, signed), weight `w_plane` (stiffened until the tolerance is met);
//! - **shape**, per quad: its diagonals equal and each side equal to the next (a square,
//!   which is what Eq. 22's `q` rewards), over the mean diagonal, weight [`SHAPE`];
//! - **fairness**, per line triple `a - v - b`: the second difference `a - 2v + b` in the
//!   tangent plane at `v`, over the mean edge, weight [`FAIRNESS`] (the grid lines stay
//!   fluent);
//! - **surface**, per node not on a curve or a point: its offset along the surface normal
//!   over the mean edge, weight [`SURFACE`] (nodes slide along the surface freely but leave
//!   it only against this);
//! - **hold**: a boundary node moves along its curve's tangent only, a corner or anchor not
//!   at all; after each step they are put back on their curves and points exactly.
//!
//! Each step linearises the residuals (the quad normals, the edge directions, the surface's
//! closest points and normals frozen), solves the normal equations `(JᵀJ + λ D) Δ = -Jᵀ r`
//! with a sparse Cholesky factorisation (faer; the pattern is ordered once), and keeps the
//! step only if the cost falls (λ shrinks), else retries with a larger λ. When the cost stops
//! falling short of the tolerance, `w_plane` grows fourfold, up to
//! [`crate::PlanarOptions::max_stiffening`] times its start.
//!
//! Deterministic: the assembly visits the cells, lines and nodes in their order and the
//! factorisation is sequential.

use std::collections::HashMap;

use faer::dyn_stack::{MemBuffer, MemStack};
use faer::linalg::cholesky::llt::factor::LltRegularization;
use faer::sparse::linalg::cholesky::{LltRef, SymbolicCholesky, factorize_symbolic_cholesky};
use faer::sparse::{SparseColMat, Triplet};
use faer::{Conj, Mat, Par, Side};
use springgrid_geometry::{Cell, DVec3, Grid, SurfaceIndex};
use springgrid_relax::Constraints;

use crate::options::{PlanarOptions, PlanarWeights};
use crate::planarity::max_quad_planarity;
use crate::planarize::{PlanarError, PlanarReport};

/// Weight of the plane residuals at the start, before any stiffening: the probe of the
/// eighth session (`docs/planar_lm_probe.py` on the Sun Valley) reached 0.1 % at 10 and 100.
pub const PLANE_START: f64 = 10.0;
/// Weight of the shape residuals at the default regularity weight (scaled by
/// `regularity / PlanarWeights::DEFAULT_REGULARITY`).
pub const SHAPE: f64 = 1.0;
/// Weight of the tangential fairness residuals at the default regularity weight.
pub const FAIRNESS: f64 = 1.0;
/// Weight of the normal offsets (over the mean edge) at the default surface weight (scaled
/// by `surface / PlanarWeights::DEFAULT_SURFACE`): an offset of 1 % of an edge costs as much
/// as a planarity of 0.25 % at the plane's start.
pub const SURFACE: f64 = 250.0;
/// Weight of the hold residuals (a boundary node off its curve's tangent, a held node off
/// its point), over the mean edge.
const HOLD: f64 = 1e4;
/// The cost's relative fall below which a weight's solve has settled.
const SETTLED_FALL: f64 = 1e-5;
/// The most nodes [`crate::PlanarSolver::Auto`] runs the sliding solver on; above, it runs the
/// projection solver alone. The sliding solver's sparse factorisation fills in faster than
/// the grid grows (Sun Valley M1, one run each with the other core busy: 1,276 nodes 80 steps
/// 2 s; 2,400 nodes 90 steps 12 s; 4,945 nodes 104 steps 70 s; 11,880 nodes 120 steps 356 s,
/// 205 MB), and the projection solver's 20,000 steps take 3-10 s up to about this size.
pub const SLIDING_AUTO_MAX_NODES: usize = 3_000;
/// The most nodes the sliding solver takes when asked for by name: about the largest grid
/// measured (a larger one is refused with a message, before any work).
pub const SLIDING_MAX_NODES: usize = 12_000;
/// Retries of a step with a larger damping before the weight's solve counts as settled.
const RETRIES: usize = 12;

/// One residual row: its value and its gradient per node (at most four nodes).
struct Row {
    value: f64,
    grad: [(u32, DVec3); 4],
    len: usize,
}

impl Row {
    fn new(value: f64) -> Self {
        Self {
            value,
            grad: [(0, DVec3::ZERO); 4],
            len: 0,
        }
    }
    fn with(mut self, node: u32, g: DVec3) -> Self {
        if let Some(k) = self.grad[..self.len].iter().position(|e| e.0 == node) {
            self.grad[k].1 += g;
        } else {
            self.grad[self.len] = (node, g);
            self.len += 1;
        }
        self
    }
}

/// What holds a node.
#[derive(Clone, Copy)]
enum Held {
    Free,
    Curve(u32),
    Point(DVec3),
}

/// The problem: the grid's quads and lines, the holds, the weights, the normalisers.
struct Problem<'a> {
    quads: &'a [[u32; 4]],
    lines: &'a [[u32; 3]],
    held: Vec<Held>,
    constraints: &'a Constraints,
    surface: &'a SurfaceIndex,
    /// Per quad, its mean diagonal at the start.
    scale: Vec<f64>,
    mean_edge: f64,
    shape: f64,
    fairness: f64,
    offset: f64,
}

/// The linearisation point's surface data per node: closest point and unit normal.
#[derive(Clone)]
struct Foot {
    point: Vec<DVec3>,
    normal: Vec<DVec3>,
    hint: Vec<Option<u32>>,
    arc: Vec<f64>,
}

impl Problem<'_> {
    fn feet(&self, x: &[DVec3], foot: &mut Foot) {
        for (i, &p) in x.iter().enumerate() {
            let hit = self.surface.closest_point(p, foot.hint[i]);
            foot.hint[i] = Some(hit.triangle);
            foot.point[i] = hit.point;
            foot.normal[i] = self.surface.triangle_normal(hit.triangle);
            if let Held::Curve(c) = self.held[i] {
                foot.arc[i] = self.constraints.curves[c as usize]
                    .closest_point_near(p, foot.arc[i])
                    .1;
            }
        }
    }

    /// Every residual row at `x` for the plane weight `w_plane`, into `out`.
    fn rows(&self, x: &[DVec3], foot: &Foot, w_plane: f64, out: &mut Vec<Row>) {
        out.clear();
        let length = |i: u32, j: u32| {
            let d = x[i as usize] - x[j as usize];
            let l = d.length();
            (l, if l > 0.0 { d / l } else { DVec3::ZERO })
        };
        for (q, &s) in self.quads.iter().zip(&self.scale) {
            if s <= 1e-9 * self.mean_edge {
                // A degenerate quad (its diagonals vanish): nothing to make planar or square.
                continue;
            }
            let p = q.map(|i| x[i as usize]);
            let m = (p[2] - p[0]).cross(p[3] - p[1]).normalize_or_zero();
            let w = w_plane / (2.0 * s);
            let v = m.dot(p[0] - p[1] + p[2] - p[3]) * w;
            out.push(
                Row::new(v)
                    .with(q[0], m * w)
                    .with(q[1], -m * w)
                    .with(q[2], m * w)
                    .with(q[3], -m * w),
            );
            if self.shape > 0.0 {
                let k = self.shape / s;
                // Diagonals equal, then each side equal to the next.
                let pairs = [
                    ((q[2], q[0]), (q[3], q[1])),
                    ((q[1], q[0]), (q[2], q[1])),
                    ((q[2], q[1]), (q[3], q[2])),
                    ((q[3], q[2]), (q[0], q[3])),
                ];
                for ((a, b), (c, d)) in pairs {
                    let (l1, u1) = length(a, b);
                    let (l2, u2) = length(c, d);
                    out.push(
                        Row::new(k * (l1 - l2))
                            .with(a, u1 * k)
                            .with(b, -u1 * k)
                            .with(c, -u2 * k)
                            .with(d, u2 * k),
                    );
                }
            }
        }
        if self.fairness > 0.0 {
            let k = self.fairness / self.mean_edge;
            for &[a, v, b] in self.lines {
                let n = foot.normal[v as usize];
                let s = x[a as usize] - 2.0 * x[v as usize] + x[b as usize];
                for e in [DVec3::X, DVec3::Y, DVec3::Z] {
                    // Row e of (I - n nᵀ) s: the gradient is that row of the projector.
                    let g = (e - n * n.dot(e)) * k;
                    out.push(Row::new(g.dot(s)).with(a, g).with(v, -2.0 * g).with(b, g));
                }
            }
        }
        let hold = HOLD / self.mean_edge;
        for (i, h) in self.held.iter().enumerate() {
            let node = i as u32;
            match *h {
                Held::Free => {
                    let n = foot.normal[i];
                    let k = self.offset / self.mean_edge;
                    out.push(Row::new(k * n.dot(x[i] - foot.point[i])).with(node, n * k));
                }
                Held::Curve(c) => {
                    let curve = &self.constraints.curves[c as usize];
                    let t = curve_tangent(curve, foot.arc[i], self.mean_edge);
                    let on = curve.point_at_length(foot.arc[i]);
                    for e in [DVec3::X, DVec3::Y, DVec3::Z] {
                        let g = (e - t * t.dot(e)) * hold;
                        out.push(Row::new(g.dot(x[i] - on)).with(node, g));
                    }
                }
                Held::Point(target) => {
                    for e in [DVec3::X, DVec3::Y, DVec3::Z] {
                        out.push(Row::new(hold * e.dot(x[i] - target)).with(node, e * hold));
                    }
                }
            }
        }
    }

    /// Puts the held nodes back on their curves and points.
    fn restore(&self, x: &mut [DVec3], foot: &mut Foot) {
        for (i, h) in self.held.iter().enumerate() {
            match *h {
                Held::Free => {}
                Held::Curve(c) => {
                    let (q, s) =
                        self.constraints.curves[c as usize].closest_point_near(x[i], foot.arc[i]);
                    x[i] = q;
                    foot.arc[i] = s;
                }
                Held::Point(t) => x[i] = t,
            }
        }
    }
}

/// The unit tangent of `curve` at arc length `s`, by a central difference over about a
/// quarter of an edge.
fn curve_tangent(curve: &springgrid_geometry::Polyline, s: f64, edge: f64) -> DVec3 {
    let h = 0.25 * edge;
    let len = curve.length();
    let (lo, hi) = if curve.is_closed() {
        (s - h, s + h)
    } else {
        ((s - h).max(0.0), (s + h).min(len))
    };
    let wrap = |t: f64| {
        if curve.is_closed() && len > 0.0 {
            t.rem_euclid(len)
        } else {
            t
        }
    };
    (curve.point_at_length(wrap(hi)) - curve.point_at_length(wrap(lo))).normalize_or_zero()
}

/// The regularity guard: the mean `q` (Eq. 23) of the cells the stiffening may not take
/// below (or below the relaxed grid's mean, when that is lower). On the patch at 2.5 m the
/// plane weight 16 times its start gives planarity 1.0 % at mean q 0.875 (min 0.35), 64 times
/// folds 23 quads; the issue asks for q of at least 0.95.
pub const GUARD_MEAN_Q: f64 = 0.95;
/// The smallest cell `q` the stiffening may leave (or the relaxed grid's smallest, when that
/// is lower): the triangles a trim leaves count too, as they follow their quads.
pub const GUARD_MIN_Q: f64 = 0.5;

/// The guard's floors for a grid: `(min, mean)`, each the guard's constant or the grid's own
/// figure when that is lower.
fn guard_floors(cells: &[Cell], x: &[DVec3]) -> (f64, f64) {
    let (min, mean) = regularity(cells, x);
    (min.min(GUARD_MIN_Q), mean.min(GUARD_MEAN_Q))
}

/// The smallest and the mean cell q of `x` (1 and 1 with no cell); minus infinity for both
/// when a quad is folded.
fn regularity(cells: &[Cell], x: &[DVec3]) -> (f64, f64) {
    let grid = Grid {
        nodes: x.to_vec(),
        cells: cells.to_vec(),
    };
    let (mut sum, mut min) = (0.0, 1.0f64);
    for c in cells {
        if springgrid_quality::cell_is_folded(&grid, c) {
            return (f64::NEG_INFINITY, f64::NEG_INFINITY);
        }
        let v = springgrid_quality::cell_q(&grid, c);
        sum += v;
        min = min.min(v);
    }
    (
        min,
        if cells.is_empty() {
            1.0
        } else {
            sum / cells.len() as f64
        },
    )
}

/// Whether no quad of `x` is folded and its smallest and mean cell q are at the floors.
fn regular_enough(cells: &[Cell], x: &[DVec3], floors: (f64, f64)) -> bool {
    let (min, mean) = regularity(cells, x);
    min >= floors.0 && mean >= floors.1
}

fn cost(rows: &[Row]) -> f64 {
    rows.iter().map(|r| r.value * r.value).sum()
}

/// The normal equations' pattern: one 3 x 3 block per pair of nodes sharing a row, its
/// scalar lower triangle ordered once. Block `i < n` is node `i`'s diagonal block.
struct Normal {
    n: usize,
    /// Per row, per pair `(a, b)` of its entries with `a`'s node at or after `b`'s, in the
    /// order [`Normal::assemble`] visits them, the pair's block: the rows have the same nodes
    /// at every step.
    slots: Vec<usize>,
    /// Per block, its pair.
    pairs: Vec<(u32, u32)>,
    values: Vec<[f64; 9]>,
    symbolic: SymbolicCholesky<usize>,
    factor: Vec<f64>,
    numeric_stack: MemBuffer,
    solve_stack: MemBuffer,
}

impl Normal {
    fn new(n: usize, rows: &[Row]) -> Result<Self, PlanarError> {
        let mut block = HashMap::new();
        let mut pairs = Vec::new();
        for i in 0..n as u32 {
            block.insert((i, i), pairs.len());
            pairs.push((i, i));
        }
        let mut slots = Vec::new();
        for r in rows {
            for a in &r.grad[..r.len] {
                for b in &r.grad[..r.len] {
                    if a.0 >= b.0 {
                        slots.push(*block.entry((a.0, b.0)).or_insert_with(|| {
                            pairs.push((a.0, b.0));
                            pairs.len() - 1
                        }));
                    }
                }
            }
        }
        let values = vec![[0.0; 9]; pairs.len()];
        let a = Self::matrix(n, &pairs, &values, &vec![0.0; 3 * n])?;
        let symbolic = factorize_symbolic_cholesky(
            a.symbolic(),
            Side::Lower,
            Default::default(),
            Default::default(),
        )
        .map_err(|e| failed("ordered", &e))?;
        let factor = vec![0.0; symbolic.len_val()];
        let numeric_stack = MemBuffer::new(
            symbolic.factorize_numeric_llt_scratch::<f64>(Par::Seq, Default::default()),
        );
        let solve_stack = MemBuffer::new(symbolic.solve_in_place_scratch::<f64>(1, Par::Seq));
        Ok(Self {
            n,
            slots,
            pairs,
            values,
            symbolic,
            factor,
            numeric_stack,
            solve_stack,
        })
    }

    /// The scalar lower triangle of the blocks, with `diag_extra` added on the diagonal.
    fn matrix(
        n: usize,
        pairs: &[(u32, u32)],
        values: &[[f64; 9]],
        diag_extra: &[f64],
    ) -> Result<SparseColMat<usize, f64>, PlanarError> {
        let mut t = Vec::with_capacity(9 * pairs.len());
        for (&(i, j), v) in pairs.iter().zip(values) {
            let (i, j) = (3 * i as usize, 3 * j as usize);
            for r in 0..3 {
                for c in 0..3 {
                    if i == j && c > r {
                        continue;
                    }
                    let mut x = v[3 * r + c];
                    if i == j && r == c {
                        x += diag_extra[i + r];
                    }
                    t.push(Triplet::new(i + r, j + c, x));
                }
            }
        }
        SparseColMat::<usize, f64>::try_new_from_triplets(3 * n, 3 * n, &t)
            .map_err(|e| failed("assembled", &e))
    }

    /// Accumulates `JᵀJ` and `Jᵀr` of `rows`.
    fn assemble(&mut self, rows: &[Row], g: &mut [f64]) {
        self.values.iter_mut().for_each(|v| *v = [0.0; 9]);
        g.iter_mut().for_each(|v| *v = 0.0);
        let mut slot = self.slots.iter();
        for r in rows {
            for a in &r.grad[..r.len] {
                let ga = a.1.to_array();
                for k in 0..3 {
                    g[3 * a.0 as usize + k] += ga[k] * r.value;
                }
                for b in &r.grad[..r.len] {
                    if a.0 < b.0 {
                        continue;
                    }
                    let gb = b.1.to_array();
                    let v = &mut self.values[*slot.next().expect("the rows of the pattern")];
                    for rr in 0..3 {
                        for cc in 0..3 {
                            v[3 * rr + cc] += ga[rr] * gb[cc];
                        }
                    }
                }
            }
        }
    }

    /// Solves `(JᵀJ + λ (diag(JᵀJ) + ε)) Δ = -Jᵀr`.
    fn solve(&mut self, g: &[f64], lambda: f64) -> Result<Vec<f64>, PlanarError> {
        let mut extra = vec![0.0; 3 * self.n];
        for (i, e) in extra.iter_mut().enumerate() {
            let d = self.values[i / 3][4 * (i % 3)];
            *e = lambda * (d + 1e-9);
        }
        let a = Self::matrix(self.n, &self.pairs, &self.values, &extra)?;
        self.symbolic
            .factorize_numeric_llt(
                &mut self.factor,
                a.as_ref(),
                Side::Lower,
                LltRegularization::default(),
                Par::Seq,
                MemStack::new(&mut self.numeric_stack),
                Default::default(),
            )
            .map_err(|e| failed("factored", &e))?;
        let mut rhs = Mat::<f64>::from_fn(3 * self.n, 1, |i, _| -g[i]);
        LltRef::new(&self.symbolic, &self.factor).solve_in_place_with_conj(
            Conj::No,
            rhs.as_mut(),
            Par::Seq,
            MemStack::new(&mut self.solve_stack),
        );
        Ok((0..3 * self.n).map(|i| rhs[(i, 0)]).collect())
    }
}

fn failed(what: &str, e: &dyn std::fmt::Debug) -> PlanarError {
    PlanarError::InvalidInput(format!(
        "the planarity normal equations could not be {what} ({e:?})"
    ))
}

/// Runs the sliding solver on `grid` (validated by the caller), filling the report's
/// iterations, plane weight and stop flags.
pub(crate) fn run(
    grid: &mut Grid,
    surface: &SurfaceIndex,
    constraints: &Constraints,
    lines: &[[u32; 3]],
    quads: &[[u32; 4]],
    options: &PlanarOptions,
    progress: &mut dyn FnMut(usize, f64) -> bool,
    report: &mut PlanarReport,
) -> Result<(), PlanarError> {
    let n = grid.nodes.len();
    let mut held = vec![Held::Free; n];
    for (i, c) in constraints.node_curve.iter().enumerate() {
        if let Some(c) = c {
            held[i] = Held::Curve(*c);
        }
    }
    for p in &constraints.points {
        held[p.node as usize] = Held::Point(p.target);
    }
    let mean_edge = grid.mean_edge_length().max(f64::MIN_POSITIVE);
    let w: PlanarWeights = options.weights;
    let regularity = w.regularity / PlanarWeights::DEFAULT_REGULARITY;
    let problem = Problem {
        quads,
        lines,
        held,
        constraints,
        surface,
        scale: quads
            .iter()
            .map(|q| {
                let p = q.map(|i| grid.nodes[i as usize]);
                0.5 * (p[2].distance(p[0]) + p[3].distance(p[1]))
            })
            .collect(),
        mean_edge,
        shape: SHAPE * regularity,
        fairness: FAIRNESS * regularity,
        offset: SURFACE * w.surface / PlanarWeights::DEFAULT_SURFACE,
    };
    let mut foot = Foot {
        point: vec![DVec3::ZERO; n],
        normal: vec![DVec3::Z; n],
        hint: vec![None; n],
        arc: (0..n)
            .map(|i| match problem.held[i] {
                Held::Curve(c) => {
                    constraints.curves[c as usize]
                        .closest_point(grid.nodes[i])
                        .1
                }
                _ => 0.0,
            })
            .collect(),
    };
    let mut x = grid.nodes.clone();
    let floors = guard_floors(&grid.cells, &x);
    problem.feet(&x, &mut foot);
    let mut rows = Vec::new();
    let mut stiffening = 1.0f64;
    problem.rows(&x, &foot, PLANE_START * stiffening, &mut rows);
    let mut normal = Normal::new(n, &rows)?;
    let mut g = vec![0.0; 3 * n];
    let mut lambda = 1e-3;
    let mut worst = max_quad_planarity(quads, &x);
    let mut trial = x.clone();
    let mut trial_rows = Vec::new();
    // The last state the regularity guard passed (the relaxed grid at first).
    let mut kept = x.clone();
    let mut kept_stiffening = 0.0;
    while worst > options.tolerance {
        if report.iterations >= options.max_iterations {
            report.hit_step_limit = true;
            break;
        }
        let w_plane = PLANE_START * stiffening;
        problem.rows(&x, &foot, w_plane, &mut rows);
        let before = cost(&rows);
        normal.assemble(&rows, &mut g);
        let mut accepted = None;
        for _ in 0..RETRIES {
            let dx = normal.solve(&g, lambda)?;
            for (i, t) in trial.iter_mut().enumerate() {
                *t = x[i] + DVec3::new(dx[3 * i], dx[3 * i + 1], dx[3 * i + 2]);
            }
            let mut trial_foot = foot.clone();
            problem.restore(&mut trial, &mut trial_foot);
            problem.feet(&trial, &mut trial_foot);
            problem.rows(&trial, &trial_foot, w_plane, &mut trial_rows);
            let after = cost(&trial_rows);
            if after.is_finite() && after < before {
                lambda = (lambda / 3.0).max(1e-9);
                accepted = Some((after, trial_foot));
                break;
            }
            lambda *= 4.0;
        }
        report.iterations += 1;
        let settled = match accepted {
            Some((after, f)) => {
                std::mem::swap(&mut x, &mut trial);
                foot = f;
                worst = max_quad_planarity(quads, &x);
                before - after <= SETTLED_FALL * before
            }
            None => true,
        };
        if !progress(report.iterations, worst) {
            report.cancelled = true;
            break;
        }
        if settled && worst > options.tolerance {
            if !regular_enough(&grid.cells, &x, floors) {
                report.guarded = true;
                break;
            }
            kept.clone_from(&x);
            kept_stiffening = stiffening;
            if stiffening * 4.0 > options.max_stiffening {
                report.settled = true;
                break;
            }
            stiffening *= 4.0;
            lambda = 1e-3;
        }
    }
    if !report.cancelled && !regular_enough(&grid.cells, &x, floors) {
        // The last weight cost the cells more than the guard allows: back to the last one
        // that did not.
        report.guarded = true;
    }
    if report.guarded {
        x = kept;
        stiffening = kept_stiffening;
    }
    report.plane_weight = stiffening;
    grid.nodes = x;
    Ok(())
}

#[cfg(test)]
mod tests {
    use springgrid_geometry::{Cell, DVec3, Grid, SurfaceIndex};
    use springgrid_relax::Constraints;

    use crate::planarize::tests::height_field;
    use crate::{PlanarOptions, PlanarSolver, PlanaritySummary, planarize};

    /// The elliptic paraboloid `z = 0.08 (x - 1.5)² + 0.03 (y - 1.5)²` over `[0, 3]²`: its
    /// only conjugate net near a square one runs along x and y. The grid is a square one
    /// turned by `turn` radians about the centre, `k x k` quads of side `3 / (k + 2)`, its
    /// nodes on the surface: turned, its quads are not planar.
    fn turned(turn: f64, k: usize) -> (Grid, SurfaceIndex) {
        let f = |x: f64, y: f64| 0.08 * (x - 1.5).powi(2) + 0.03 * (y - 1.5).powi(2);
        let s = 3.0 / (k as f64 + 2.0);
        let (sin, cos) = turn.sin_cos();
        let mut nodes = Vec::new();
        for j in 0..=k {
            for i in 0..=k {
                let (u, v) = (
                    (i as f64 - k as f64 / 2.0) * s,
                    (j as f64 - k as f64 / 2.0) * s,
                );
                let (x, y) = (1.5 + cos * u - sin * v, 1.5 + sin * u + cos * v);
                nodes.push(DVec3::new(x, y, f(x, y)));
            }
        }
        let k1 = (k + 1) as u32;
        let mut cells = Vec::new();
        for j in 0..k as u32 {
            for i in 0..k as u32 {
                let a = j * k1 + i;
                cells.push(Cell::Quad([a, a + 1, a + k1 + 1, a + k1]));
            }
        }
        (
            Grid { nodes, cells },
            SurfaceIndex::new(&height_field(48, f)),
        )
    }

    fn lines(k: usize) -> Vec<[u32; 3]> {
        let k1 = (k + 1) as u32;
        let mut l = Vec::new();
        for j in 0..k1 {
            for i in 1..k1 - 1 {
                l.push([j * k1 + i - 1, j * k1 + i, j * k1 + i + 1]);
                l.push([(i - 1) * k1 + j, i * k1 + j, (i + 1) * k1 + j]);
            }
        }
        l
    }

    fn solve(
        g: &mut Grid,
        surface: &SurfaceIndex,
        solver: PlanarSolver,
        k: usize,
    ) -> crate::PlanarReport {
        let c = Constraints::surface_only(g.nodes.len());
        let o = PlanarOptions::DEFAULT.with_solver(solver);
        planarize(g, surface, &c, &lines(k), &o, &mut |_, _| true).unwrap()
    }

    #[test]
    fn a_turned_grid_slides_to_planar_quads_on_the_surface() {
        let k = 8;
        let (g0, surface) = turned(0.35, k);
        let edge = g0.mean_edge_length();
        let (mut slid, mut projected) = (g0.clone(), g0.clone());
        let s = solve(&mut slid, &surface, PlanarSolver::Sliding, k);
        let p = solve(&mut projected, &surface, PlanarSolver::Projection, k);
        assert!(s.before.max > 0.003, "{s:?}");
        assert!(s.reached && !s.guarded && !s.hit_step_limit, "{s:?}");
        assert_eq!(PlanaritySummary::of_grid(&slid), s.after);
        // Planar by sliding along the surface, not by leaving it.
        assert!(s.max_surface_distance < 0.01 * edge, "{s:?}");
        assert!(s.max_move > 0.05 * edge, "{s:?}");
        let q = springgrid_quality::evaluate(&slid);
        assert!(q.q_min.unwrap() > 0.99, "{q:?}");
        // The projection solver, holding the edges near their lengths, cannot get there.
        assert!(!p.reached && p.after.max > 2.0 * s.after.max, "{p:?}");
        // Auto takes the sliding grid, which reached the tolerance.
        let mut auto = g0.clone();
        let a = solve(&mut auto, &surface, PlanarSolver::Auto, k);
        assert_eq!((a.solver, &auto), (PlanarSolver::Sliding, &slid));
    }

    #[test]
    fn the_guard_keeps_the_last_regular_enough_grid() {
        // The twisted surface's grid runs along its asymptotic lines and its four sides are
        // held on their curves: no regular grid of it is planar. Asked for 1e-9 of a
        // diagonal and stiffened a million times, the guard stops with every quad regular.
        let (mut g, surface) = crate::planarize::tests::twisted();
        let mut c = Constraints::surface_only(16);
        let sides = [
            [0u32, 1, 2, 3],
            [3, 7, 11, 15],
            [15, 14, 13, 12],
            [12, 8, 4, 0],
        ];
        for (k, side) in sides.iter().enumerate() {
            c.curves.push(springgrid_geometry::Polyline::new(
                side.iter().map(|&i| g.nodes[i as usize]).collect(),
            ));
            for &i in &side[1..] {
                c.node_curve[i as usize] = Some(k as u32);
            }
        }
        let lines = vec![
            [4, 5, 6],
            [5, 6, 7],
            [8, 9, 10],
            [9, 10, 11],
            [1, 5, 9],
            [5, 9, 13],
            [2, 6, 10],
            [6, 10, 14],
        ];
        let o = PlanarOptions::DEFAULT
            .with_solver(PlanarSolver::Sliding)
            .with_tolerance(1e-9)
            .with_max_stiffening(1e6);
        let r = planarize(&mut g, &surface, &c, &lines, &o, &mut |_, _| true).unwrap();
        assert!(!r.reached && r.guarded, "{r:?}");
        let q = springgrid_quality::evaluate(&g);
        assert_eq!(q.folded_quads, 0);
        assert!(q.q_min.unwrap() >= super::GUARD_MIN_Q, "{q:?}");
        assert!(q.q_mean.unwrap() >= super::GUARD_MEAN_Q, "{q:?}");
        assert!(r.after.max < r.before.max, "{r:?}");
    }

    #[test]
    fn held_nodes_stay_on_their_curves_and_points_and_the_bits_repeat() {
        let k = 6;
        let (g0, surface) = turned(0.35, k);
        let mut c = Constraints::surface_only(g0.nodes.len());
        // Row 0 on its own polyline, node k (its end) on its point.
        c.curves = vec![springgrid_geometry::Polyline::new(g0.nodes[..=k].to_vec())];
        for i in 0..k {
            c.node_curve[i] = Some(0);
        }
        c.points = vec![springgrid_relax::PointConstraint {
            node: k as u32,
            target: g0.nodes[k],
        }];
        let o = PlanarOptions::DEFAULT.with_solver(PlanarSolver::Sliding);
        let (mut a, mut b) = (g0.clone(), g0.clone());
        let ra = planarize(&mut a, &surface, &c, &lines(k), &o, &mut |_, _| true).unwrap();
        let rb = planarize(&mut b, &surface, &c, &lines(k), &o, &mut |_, _| true).unwrap();
        assert_eq!((&a, &ra), (&b, &rb));
        assert!(ra.after.max < ra.before.max, "{ra:?}");
        for i in 0..k {
            let (q, _) = c.curves[0].closest_point(a.nodes[i]);
            assert!(q.distance(a.nodes[i]) < 1e-12, "node {i}");
        }
        assert_eq!(a.nodes[k], g0.nodes[k]);
    }

    #[test]
    fn auto_slides_only_small_grids_and_sliding_refuses_huge_ones() {
        // A twisted grid just above the auto limit: auto runs the projection solver alone.
        let k = 55; // 56 x 56 = 3,136 nodes
        assert!((k + 1) * (k + 1) > super::SLIDING_AUTO_MAX_NODES);
        let f = |x: f64, y: f64| 0.1 * (x - 1.5) * (y - 1.5);
        let mut g =
            crate::planarize::tests::quad_grid(k, |x, y| f(x * 3.0 / k as f64, y * 3.0 / k as f64));
        g.nodes
            .iter_mut()
            .for_each(|p| *p = DVec3::new(p.x * 3.0 / k as f64, p.y * 3.0 / k as f64, p.z));
        let surface = SurfaceIndex::new(&height_field(24, f));
        let c = Constraints::surface_only(g.nodes.len());
        let o = PlanarOptions::DEFAULT.with_max_iterations(1);
        let r = planarize(&mut g, &surface, &c, &[], &o, &mut |_, _| true).unwrap();
        assert_eq!(
            (r.solver, r.iterations),
            (PlanarSolver::Projection, 1),
            "{r:?}"
        );
        // Above the hard limit the sliding solver by name is refused, the grid untouched.
        let k = 110; // 111 x 111 = 12,321 nodes
        assert!((k + 1) * (k + 1) > super::SLIDING_MAX_NODES);
        let mut big = crate::planarize::tests::quad_grid(k, |_, _| 0.0);
        let before = big.clone();
        let c = Constraints::surface_only(big.nodes.len());
        let o = PlanarOptions::DEFAULT.with_solver(PlanarSolver::Sliding);
        let e = planarize(&mut big, &surface, &c, &[], &o, &mut |_, _| true);
        assert!(
            matches!(&e, Err(crate::PlanarError::InvalidInput(m)) if m.contains("projection")),
            "{e:?}"
        );
        assert_eq!(big, before);
    }

    #[test]
    fn a_degenerate_quad_is_left_alone() {
        let k = 4;
        let (mut g, surface) = turned(0.35, k);
        g.cells.push(Cell::Quad([0, 0, 0, 0]));
        let c = Constraints::surface_only(g.nodes.len());
        let o = PlanarOptions::DEFAULT.with_solver(PlanarSolver::Sliding);
        let r = planarize(&mut g, &surface, &c, &lines(k), &o, &mut |_, _| true).unwrap();
        assert!(g.nodes.iter().all(|p| p.is_finite()));
        assert!(r.after.max < r.before.max, "{r:?}");
    }
}
