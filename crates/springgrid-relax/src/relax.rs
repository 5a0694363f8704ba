//! Dynamic relaxation of the spring net (paper sections 4.2, 4.3 and 5.2): Verlet integration
//! of the resultant force of Eq. (13), strict constraints by projection after each step,
//! stopping on the largest displacement of a step or the iteration limit.

use std::fmt;

use serde::{Deserialize, Serialize};
use springgrid_geometry::{DVec3, Grid, SurfaceIndex};

use crate::constraints::Constraints;
use crate::forces;
use crate::options::RelaxOptions;
use crate::spring_net::SpringNet;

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
    /// Verlet steps taken.
    pub iterations: usize,
    /// Largest node displacement of the last step, relative to the mean edge length.
    pub residual: f64,
    /// Whether the residual fell below the tolerance.
    pub converged: bool,
    /// Whether the progress callback asked to stop.
    pub cancelled: bool,
    /// The particle mass used, kg.
    pub mass: f64,
    /// The time step used, s.
    pub time_step: f64,
}

/// Per-node warm-start state of the closest-point queries.
#[derive(Debug, Clone)]
struct Hints {
    triangle: Vec<Option<u32>>,
    arc: Vec<f64>,
}

/// Relaxes `grid` in place on the surface indexed by `surface`.
///
/// `progress(iteration, residual)` is called after every step; returning `false` stops the
/// run at once with `cancelled` set (the grid keeps the last completed step's positions).
///
/// Cost per step: `O(E + C + L)` for the springs plus one warm-started closest-point query
/// per node; typically a few hundred steps (see [`RelaxOptions::mass`]).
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
    let n = grid.nodes.len();
    let c = options.coefficients;
    let strict = options.strict;
    let input = grid.nodes.clone();

    let stiffness = node_stiffness(n, net, constraints, options);
    let (mass, dt) = integration_constants(&stiffness, options);

    let mut hints = Hints {
        triangle: vec![None; n],
        arc: vec![0.0; n],
    };
    // Start on the constraints so the first step measures only the springs' motion.
    let mut x = grid.nodes.clone();
    project(&mut x, surface, constraints, strict, &mut hints, true);
    let mut prev = x.clone();
    let mut f = vec![DVec3::ZERO; n];
    let mut is_pointed = vec![false; n];
    for p in &constraints.points {
        is_pointed[p.node as usize] = true;
    }
    let dt2_m = dt * dt / mass;
    let mut scratch = forces::Scratch::default();
    let mut report = RelaxReport {
        iterations: 0,
        residual: f64::INFINITY,
        converged: false,
        cancelled: false,
        mass,
        time_step: dt,
    };
    for it in 1..=options.max_iterations {
        f.iter_mut().for_each(|v| *v = DVec3::ZERO);
        let l_mean = forces::edge_springs(&x, &mut f, net, &c, &mut scratch);
        if c.k_fair > 0.0 {
            forces::fairness_springs(&x, &mut f, &net.lines, c.k_fair);
        }
        constraint_springs(&x, &mut f, surface, constraints, options, &mut hints);
        // Verlet step with drag (Eqs. 12-13): v = (x - x_prev) / dt.
        let mut max_step = 0.0f64;
        for i in 0..n {
            if strict.points && is_pointed[i] {
                continue;
            }
            let v = (x[i] - prev[i]) / dt;
            let force = f[i] - v * c.drag;
            let next = x[i] + (x[i] - prev[i]) + force * dt2_m;
            prev[i] = x[i];
            x[i] = next;
        }
        project(&mut x, surface, constraints, strict, &mut hints, false);
        for i in 0..n {
            max_step = max_step.max(x[i].distance(prev[i]));
        }
        if !max_step.is_finite() {
            grid.nodes = input;
            return Err(RelaxError::Diverged { iteration: it });
        }
        let residual = if l_mean > 0.0 { max_step / l_mean } else { 0.0 };
        report.iterations = it;
        report.residual = residual;
        if !progress(it, residual) {
            report.cancelled = true;
            break;
        }
        if residual < options.tolerance {
            report.converged = true;
            break;
        }
    }
    grid.nodes = x;
    Ok(report)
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
    let c = &options.coefficients;
    let all = [
        c.k_g, c.k_f, c.k_v, c.k_s, c.k_c, c.k_p, c.drag, c.f_g, c.k_fair,
    ];
    if all.iter().any(|v| !(v.is_finite() && *v >= 0.0)) {
        return Err(RelaxError::InvalidInput(
            "every spring coefficient must be finite and non-negative".into(),
        ));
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
fn integration_constants(stiffness: &[f64], options: &RelaxOptions) -> (f64, f64) {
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
fn constraint_springs(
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
