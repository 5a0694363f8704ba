//! Relaxation of the spring net (paper sections 4.2, 4.3 and 5.2) to the equilibrium of the
//! resultant force of Eq. (13) with strict constraints by projection, by the solver the
//! options name, stopping on the residual or at the step limit. This file holds what the
//! solvers share: validation, the force evaluation, the projections and the report.

use std::fmt;

use serde::{Deserialize, Serialize};
use springgrid_geometry::{DVec3, Grid, SurfaceIndex};

use crate::constraints::Constraints;
use crate::forces;
use crate::options::{RelaxOptions, Solver};
use crate::spring_net::SpringNet;
use crate::{multilevel, projective, verlet};

/// Why relaxation could not run.
#[derive(Debug, Clone, PartialEq)]
pub enum RelaxError {
    /// The spring net, constraints or options do not fit the grid.
    InvalidInput(String),
    /// A node position became NaN or infinite: the time step is too large for the
    /// coefficients given.
    Diverged { iteration: usize },
}

impl fmt::Display for RelaxError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Self::InvalidInput(s) => write!(f, "{s}"),
            Self::Diverged { iteration } => write!(
                f,
                "the relaxation diverged at step {iteration}: lower the time step or the spring coefficients"
            ),
        }
    }
}

impl std::error::Error for RelaxError {}

/// How a relaxation run ended.
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, Deserialize)]
pub struct RelaxReport {
    /// Steps (iterations) taken.
    pub iterations: usize,
    /// The residual after the last step (see [`RelaxOptions::tolerance`]): the largest
    /// Jacobi displacement, relative to the mean edge length.
    pub residual: f64,
    /// Whether the residual fell below the tolerance.
    pub converged: bool,
    /// Whether the run stopped at the step limit [`RelaxOptions::max_iterations`] before
    /// converging: the grid is not finished; raise the limit or the tolerance.
    #[serde(default)]
    pub hit_step_limit: bool,
    /// Whether the progress callback asked to stop.
    pub cancelled: bool,
    /// The solver used.
    #[serde(default)]
    pub solver: Solver,
    /// The particle mass used, kg ([`Solver::Verlet`]; 0 for the other solvers).
    pub mass: f64,
    /// The time step used, s ([`Solver::Verlet`]; 0 for the other solvers).
    pub time_step: f64,
}

/// Per-node warm-start state of the closest-point queries.
#[derive(Debug, Clone)]
pub(crate) struct Hints {
    pub(crate) triangle: Vec<Option<u32>>,
    pub(crate) arc: Vec<f64>,
}

/// What a solver works on: the net, its constraints and per-node constants.
#[derive(Clone)]
pub(crate) struct Model<'a> {
    pub(crate) net: &'a SpringNet,
    pub(crate) surface: &'a SurfaceIndex,
    pub(crate) constraints: &'a Constraints,
    pub(crate) options: &'a RelaxOptions,
    /// Per node, the sum of the coefficients of its springs ([`node_stiffness`]).
    pub(crate) stiffness: Vec<f64>,
    /// Per node, whether a point constraint holds it.
    pub(crate) pointed: Vec<bool>,
}

/// A solver's evolving state; every buffer is allocated once per run.
pub(crate) struct State {
    /// Node positions.
    pub(crate) x: Vec<DVec3>,
    /// Resultant force at `x` (springs and soft constraints; Eq. 13 without the drag).
    pub(crate) f: Vec<DVec3>,
    /// The force at `x` as the strict constraints let it act (see [`Model::evaluate`]).
    pub(crate) g: Vec<DVec3>,
    /// Mean edge length at `x`.
    pub(crate) l_mean: f64,
    pub(crate) hints: Hints,
    scratch: forces::Scratch,
}

impl State {
    /// A state at `x` with zero forces and no warm-start hints.
    pub(crate) fn new(x: Vec<DVec3>) -> Self {
        let n = x.len();
        Self {
            x,
            f: vec![DVec3::ZERO; n],
            g: vec![DVec3::ZERO; n],
            l_mean: 0.0,
            hints: Hints {
                triangle: vec![None; n],
                arc: vec![0.0; n],
            },
            scratch: forces::Scratch::default(),
        }
    }
}

impl<'a> Model<'a> {
    /// The model of `net` under `constraints` (validated by the caller).
    pub(crate) fn new(
        net: &'a SpringNet,
        surface: &'a SurfaceIndex,
        constraints: &'a Constraints,
        options: &'a RelaxOptions,
    ) -> Self {
        let n = constraints.node_curve.len();
        let mut pointed = vec![false; n];
        for p in &constraints.points {
            pointed[p.node as usize] = true;
        }
        Model {
            net,
            surface,
            constraints,
            options,
            stiffness: node_stiffness(n, net, constraints, options),
            pointed,
        }
    }

    /// Evaluates the forces at `st.x`; returns the residual of
    /// [`RelaxOptions::tolerance`].
    pub(crate) fn evaluate(&self, st: &mut State) -> f64 {
        self.forces(st);
        self.residual(st)
    }

    /// Whether [`Model::forces`] leaves the warm-start hints as they are (every constraint
    /// strict: no constraint spring queries the surface or a curve), so that evaluating the
    /// same positions again gives the same bits.
    pub(crate) fn forces_keep_hints(&self) -> bool {
        let strict = self.options.strict;
        strict.surface && strict.curves
    }

    /// Evaluates the forces `st.f` and the mean edge `st.l_mean` at `st.x`.
    pub(crate) fn forces(&self, st: &mut State) {
        let c = &self.options.coefficients;
        st.f.iter_mut().for_each(|v| *v = DVec3::ZERO);
        st.l_mean = forces::edge_springs(&st.x, &mut st.f, self.net, c, &mut st.scratch);
        if c.k_fair > 0.0 {
            forces::fairness_springs(&st.x, &mut st.f, &self.net.lines, c.k_fair);
        }
        constraint_springs(
            &st.x,
            &mut st.f,
            self.surface,
            self.constraints,
            self.options,
            &mut st.hints,
        );
    }

    /// The Jacobi displacement `|Π_i(x_i + F_i / K_i) - x_i|`, largest over the nodes,
    /// relative to the mean edge: `Π_i` is node `i`'s strict projection, so a node pressed
    /// against its constraint (into the surface, outward at a kink of its boundary polyline)
    /// counts as balanced. Infinity when a force or position is not finite.
    ///
    /// Also stores `g_i = K_i (Π_i(x_i + F_i / K_i) - x_i)` in `st.g`: the force as the strict
    /// constraints let it act, which [`Solver::Projective`] steps along.
    pub(crate) fn residual(&self, st: &mut State) -> f64 {
        let strict = self.options.strict;
        let mut max = 0.0f64;
        let mut finite = true;
        for i in 0..st.x.len() {
            let k = self.stiffness[i];
            let x = st.x[i];
            finite &= st.f[i].is_finite() && x.is_finite();
            if k <= 0.0 || !finite {
                st.g[i] = DVec3::ZERO;
                continue;
            }
            let y = x + st.f[i] / k;
            let q = if strict.points && self.pointed[i] {
                x
            } else if let (true, Some(c)) = (strict.curves, self.constraints.node_curve[i]) {
                self.constraints.curves[c as usize]
                    .closest_point_near(y, st.hints.arc[i])
                    .0
            } else if strict.surface {
                self.surface.closest_point(y, st.hints.triangle[i]).point
            } else {
                y
            };
            max = max.max(q.distance(x));
            st.g[i] = (q - x) * k;
        }
        if !finite {
            f64::INFINITY
        } else if st.l_mean > 0.0 {
            max / st.l_mean
        } else {
            0.0
        }
    }

    /// Projects `st.x` onto the strict constraints (`all`: onto every constraint).
    pub(crate) fn project(&self, st: &mut State, all: bool) {
        project(
            &mut st.x,
            self.surface,
            self.constraints,
            self.options.strict,
            &mut st.hints,
            all,
        );
    }
}

/// Verlet steps a stalled multilevel run on a holed matrix takes from its start before the
/// projective solver: they settle the nodes next to the trims where the paper's integration
/// puts them. The projective step straight from the start can carry a trim's nodes past one
/// another along the curve into another equilibrium (a seeded random outline of the
/// `trim_sweep` example, patch M3: min q along the trim 0.37 against 0.69); 50 steps were
/// enough there, 100 and 200 gave the same 64 runs.
const HOLED_SETTLE_STEPS: usize = 100;

/// Step limit of the projective solver after those steps; Verlet takes the steps left when it
/// has not converged by then.
const HOLED_PROJECTIVE_ITERATIONS: usize = 500;

/// Where a multilevel run on a holed matrix ([`multilevel::Hierarchy::holed`]: a trimmed
/// grid, or a diagrid's) stalled after `cycles`, `st` back at its start: Verlet for
/// [`HOLED_SETTLE_STEPS`], the projective solver to the tolerance (at most
/// [`HOLED_PROJECTIVE_ITERATIONS`]), Verlet for the steps left if it did not get there, all
/// counted on from the cycles. Measured on 64 seeded random trims (`trim_sweep` example) at
/// the default 1e-4: 22,786 steps in all against 101,023 with Verlet alone after the cycles
/// (at most 1,020 in one run against 10,000), mean q within 0.0002, and where the lowest q
/// along a trim differs it is Verlet's own figure at 1e-5 (Verlet stops short).
fn holed_fallback(
    model: &Model<'_>,
    st: &mut State,
    cycles: usize,
    (mass, dt): (f64, f64),
    progress: &mut dyn FnMut(usize, f64) -> bool,
) -> Outcome {
    let max = model.options.max_iterations;
    let settle_until = max.min(cycles + HOLED_SETTLE_STEPS);
    let done = match verlet_until(model, st, cycles, settle_until, (mass, dt), progress) {
        Outcome::Stopped(it, r, converged, cancelled) if converged || cancelled || it >= max => {
            return Outcome::Stopped(it, r, converged, cancelled);
        }
        Outcome::Stopped(it, ..) => it,
        diverged @ Outcome::Diverged(_) => return diverged,
    };
    let projective = RelaxOptions {
        max_iterations: (max - done).min(HOLED_PROJECTIVE_ITERATIONS),
        ..*model.options
    };
    let projective_model = Model {
        options: &projective,
        ..model.clone()
    };
    let saved = (st.x.clone(), st.hints.clone());
    let done = match projective::run(&projective_model, st, &mut |it, r| progress(done + it, r)) {
        Ok(Outcome::Stopped(it, r, converged, cancelled))
            if converged || cancelled || done + it >= max =>
        {
            return Outcome::Stopped(done + it, r, converged, cancelled);
        }
        Ok(Outcome::Stopped(it, ..)) => done + it,
        // A factorization refused or a diverged step: Verlet from the settled state.
        Ok(Outcome::Diverged(_)) | Err(_) => {
            (st.x, st.hints) = saved;
            done
        }
    };
    verlet_until(model, st, done, max, (mass, dt), progress)
}

/// The paper's Verlet from iteration `done` on to iteration `until` at most (its steps counted
/// on from `done`).
fn verlet_until(
    model: &Model<'_>,
    st: &mut State,
    done: usize,
    until: usize,
    (mass, dt): (f64, f64),
    progress: &mut dyn FnMut(usize, f64) -> bool,
) -> Outcome {
    let rest = RelaxOptions {
        max_iterations: until.saturating_sub(done),
        ..*model.options
    };
    let rest_model = Model {
        options: &rest,
        ..model.clone()
    };
    match verlet::run(&rest_model, st, mass, dt, &mut |it, r| {
        progress(done + it, r)
    }) {
        Outcome::Stopped(it, r, c, k) => Outcome::Stopped(done + it, r, c, k),
        Outcome::Diverged(it) => Outcome::Diverged(done + it),
    }
}

/// A solver's outcome before the report is completed.
pub(crate) enum Outcome {
    /// Converged, cancelled or at the step limit: `(iterations, residual, converged, cancelled)`.
    Stopped(usize, f64, bool, bool),
    /// A position became non-finite at this iteration.
    Diverged(usize),
}

/// Relaxes `grid` in place on the surface indexed by `surface`.
///
/// `progress(iteration, residual)` is called after every step; returning `false` stops the
/// run at once with `cancelled` set (the grid keeps the last completed step's positions).
/// The run stops when the residual (see [`RelaxOptions::tolerance`]) falls below the
/// tolerance, or at the step limit, reported as [`RelaxReport::hit_step_limit`].
///
/// Cost per step: `O(E + C + L)` for the springs plus one warm-started closest-point query
/// per node; [`Solver::Projective`] adds one sparse triangular solve pair per step and one
/// sparse Cholesky factorization per run (`O(N^1.5)` for a grid of `N` nodes). Steps to
/// converge: tens for [`Solver::Projective`] at any size, hundreds to thousands growing with
/// the node count for [`Solver::Verlet`] (see the benchmarks).
///
/// # Errors
/// [`RelaxError::InvalidInput`] when the net, constraints or options do not fit the grid
/// (nothing is changed); [`RelaxError::Diverged`] when a position became non-finite (the grid
/// is restored to its input).
pub fn relax(
    grid: &mut Grid,
    net: &SpringNet,
    surface: &SurfaceIndex,
    constraints: &Constraints,
    options: &RelaxOptions,
    progress: &mut dyn FnMut(usize, f64) -> bool,
) -> Result<RelaxReport, RelaxError> {
    validate(grid, net, constraints, options)?;
    let model = Model::new(net, surface, constraints, options);
    let mut st = State::new(grid.nodes.clone());
    // Start on the constraints so the first step measures only the springs' motion.
    model.project(&mut st, true);
    let mut report = RelaxReport {
        solver: options.solver,
        ..RelaxReport::default()
    };
    let outcome = match options.solver {
        Solver::Verlet => {
            let (mass, dt) = integration_constants(&model.stiffness, options);
            report.mass = mass;
            report.time_step = dt;
            verlet::run(&model, &mut st, mass, dt, progress)
        }
        Solver::Projective => projective::run(&model, &mut st, progress)?,
        Solver::Multilevel => {
            let (mass, dt) = integration_constants(&model.stiffness, options);
            match multilevel::Hierarchy::new(&model) {
                Some(h) => match multilevel::run(&model, &h, &mut st, progress) {
                    Ok(outcome) => outcome,
                    Err(cycles) if h.holed() => {
                        report.mass = mass;
                        report.time_step = dt;
                        holed_fallback(&model, &mut st, cycles, (mass, dt), progress)
                    }
                    Err(cycles) => {
                        report.mass = mass;
                        report.time_step = dt;
                        verlet_until(
                            &model,
                            &mut st,
                            cycles,
                            options.max_iterations,
                            (mass, dt),
                            progress,
                        )
                    }
                },
                None => {
                    // No matrix coordinates (or too small to coarsen): the paper's Verlet.
                    report.mass = mass;
                    report.time_step = dt;
                    verlet_until(
                        &model,
                        &mut st,
                        0,
                        options.max_iterations,
                        (mass, dt),
                        progress,
                    )
                }
            }
        }
    };
    match outcome {
        Outcome::Diverged(iteration) => Err(RelaxError::Diverged { iteration }),
        Outcome::Stopped(iterations, residual, converged, cancelled) => {
            report.iterations = iterations;
            report.residual = residual;
            report.converged = converged;
            report.cancelled = cancelled;
            report.hit_step_limit = !converged && !cancelled;
            grid.nodes = st.x;
            Ok(report)
        }
    }
}

fn validate(
    grid: &Grid,
    net: &SpringNet,
    constraints: &Constraints,
    options: &RelaxOptions,
) -> Result<(), RelaxError> {
    let n = grid.nodes.len();
    grid.check_invariants().map_err(RelaxError::InvalidInput)?;
    if let Some(&(a, b)) = net
        .edges
        .iter()
        .find(|&&(a, b)| a as usize >= n || b as usize >= n)
    {
        return Err(RelaxError::InvalidInput(format!(
            "the spring net names edge {a}-{b} of a grid of {n} nodes"
        )));
    }
    if let Some(l) = net
        .lines
        .iter()
        .find(|l| l.iter().any(|&v| v as usize >= n))
    {
        return Err(RelaxError::InvalidInput(format!(
            "the fairness line {l:?} names a node beyond {n}"
        )));
    }
    constraints.validate(n).map_err(RelaxError::InvalidInput)?;
    if let Some((m, _)) = &net.matrix {
        if m.len() != n {
            return Err(RelaxError::InvalidInput(format!(
                "matrix coordinates for {} nodes, but the grid has {n}",
                m.len()
            )));
        }
    }
    let c = &options.coefficients;
    let all = [
        c.k_g, c.k_f, c.k_v, c.k_s, c.k_c, c.k_p, c.drag, c.f_g, c.k_fair,
    ];
    if all.iter().any(|v| !(v.is_finite() && *v >= 0.0)) {
        return Err(RelaxError::InvalidInput(
            "every spring coefficient must be finite and non-negative".into(),
        ));
    }
    if !(c.f_g > 0.0 && c.f_g < 1.0) {
        return Err(RelaxError::InvalidInput(format!(
            "the grid-edge slack factor f_g must lie strictly between 0 and 1 (paper Eq. 2; default {}), not {}",
            crate::SpringCoefficients::DEFAULT_F_G,
            c.f_g
        )));
    }
    if options.max_iterations > RelaxOptions::MAX_ITERATIONS_CAP {
        return Err(RelaxError::InvalidInput(format!(
            "the step limit must be at most {}, not {}",
            RelaxOptions::MAX_ITERATIONS_CAP,
            options.max_iterations
        )));
    }
    if !(options.tolerance.is_finite() && options.tolerance >= 0.0) {
        return Err(RelaxError::InvalidInput(
            "the tolerance must be finite and non-negative".into(),
        ));
    }
    for (name, v) in [("mass", options.mass), ("time step", options.time_step)] {
        if let Some(v) = v {
            if !(v.is_finite() && v > 0.0) {
                return Err(RelaxError::InvalidInput(format!(
                    "the {name} must be finite and positive, not {v}"
                )));
            }
        }
    }
    Ok(())
}

/// Per node, the sum of the coefficients of the springs acting on it (an upper bound on the
/// stiffness it feels, used for the stable time step).
fn node_stiffness(
    n: usize,
    net: &SpringNet,
    constraints: &Constraints,
    options: &RelaxOptions,
) -> Vec<f64> {
    let c = &options.coefficients;
    let mut s = vec![0.0; n];
    match &net.edge_springs {
        Some((_, k)) => {
            for (e, &(a, b)) in net.edges.iter().enumerate() {
                s[a as usize] += k[e];
                s[b as usize] += k[e];
            }
        }
        None => {
            for &(a, b) in &net.edges {
                s[a as usize] += c.k_g;
                s[b as usize] += c.k_g;
            }
        }
    }
    for cell in &net.cells {
        let v = cell.nodes();
        for &i in v {
            // Two face-edge springs per cell corner; a quad corner also has a visual spring.
            s[i as usize] += 2.0 * c.k_f + if v.len() == 4 { c.k_v } else { 0.0 };
        }
    }
    for &[a, v, b] in &net.lines {
        s[v as usize] += 2.0 * c.k_fair;
        s[a as usize] += c.k_fair;
        s[b as usize] += c.k_fair;
    }
    if !options.strict.surface {
        s.iter_mut().for_each(|x| *x += c.k_s);
    }
    if !options.strict.curves {
        for (i, curve) in constraints.node_curve.iter().enumerate() {
            if curve.is_some() {
                s[i] += c.k_c;
            }
        }
    }
    if !options.strict.points {
        for p in &constraints.points {
            s[p.node as usize] += c.k_p;
        }
    }
    s
}

/// The particle mass and time step.
///
/// The net's slowest mode has a stiffness of about `K π² / N` for `N` nodes of stiffness `K`
/// (a 2D Laplacian over a square-ish patch); the mass that critically damps it under the drag
/// `c` is `c² / (4 K_low)`. The step is half the explicit stability limit `2 / ω_max`, with
/// `ω_max² = 2 K_max / m` (Gershgorin), and never more than `m / c`, where explicit drag
/// would overshoot.
pub(crate) fn integration_constants(stiffness: &[f64], options: &RelaxOptions) -> (f64, f64) {
    let n = stiffness.len().max(1) as f64;
    let k_max = stiffness.iter().copied().fold(0.0, f64::max).max(1e-12);
    let k_mean = stiffness.iter().sum::<f64>() / n;
    let drag = options.coefficients.drag;
    let mass = options.mass.unwrap_or_else(|| {
        let k_low = (k_mean * std::f64::consts::PI.powi(2) / n).clamp(1e-12, k_mean.max(1e-12));
        if drag > 0.0 {
            drag * drag / (4.0 * k_low)
        } else {
            1.0
        }
    });
    let dt = options.time_step.unwrap_or_else(|| {
        let omega_max = (2.0 * k_max / mass).sqrt();
        // Explicit drag is stable only while c dt / m stays below 2; keep it at 1 at most.
        let drag_limit = if drag > 0.0 {
            mass / drag
        } else {
            f64::INFINITY
        };
        (0.5 * 2.0 / omega_max).min(drag_limit)
    });
    (mass, dt)
}

/// Constraint springs (Eqs. 9-11) for the constraints that are not strict.
pub(crate) fn constraint_springs(
    x: &[DVec3],
    f: &mut [DVec3],
    surface: &SurfaceIndex,
    constraints: &Constraints,
    options: &RelaxOptions,
    hints: &mut Hints,
) {
    let c = &options.coefficients;
    if !options.strict.surface {
        for (i, p) in x.iter().enumerate() {
            let hit = surface.closest_point(*p, hints.triangle[i]);
            hints.triangle[i] = Some(hit.triangle);
            f[i] += (hit.point - *p) * c.k_s;
        }
    }
    if !options.strict.curves {
        for (i, curve) in constraints.node_curve.iter().enumerate() {
            if let Some(k) = curve {
                let (q, s) = constraints.curves[*k as usize].closest_point_near(x[i], hints.arc[i]);
                hints.arc[i] = s;
                f[i] += (q - x[i]) * c.k_c;
            }
        }
    }
    if !options.strict.points {
        for p in &constraints.points {
            f[p.node as usize] += (p.target - x[p.node as usize]) * c.k_p;
        }
    }
}

/// Strict constraints by projection (paper 4.3): surface, then curves, then points.
/// `all` projects every constraint regardless of strictness (the start of a run).
fn project(
    x: &mut [DVec3],
    surface: &SurfaceIndex,
    constraints: &Constraints,
    strict: crate::options::Strictness,
    hints: &mut Hints,
    all: bool,
) {
    if strict.surface || all {
        for (i, p) in x.iter_mut().enumerate() {
            let hit = surface.closest_point(*p, hints.triangle[i]);
            hints.triangle[i] = Some(hit.triangle);
            *p = hit.point;
        }
    }
    if strict.curves || all {
        for (i, curve) in constraints.node_curve.iter().enumerate() {
            if let Some(k) = curve {
                let curve = &constraints.curves[*k as usize];
                let (q, s) = if all {
                    curve.closest_point(x[i])
                } else {
                    curve.closest_point_near(x[i], hints.arc[i])
                };
                hints.arc[i] = s;
                x[i] = q;
            }
        }
    }
    if strict.points || all {
        for p in &constraints.points {
            x[p.node as usize] = p.target;
        }
    }
}
