//! The paper's dynamic relaxation (section 4.3): Verlet integration of the resultant force
//! with drag (Eqs. 12-13), each particle of mass `m` moved by `x + (x - x_prev) + F dt² / m`,
//! then the strict constraints met by projection.

use springgrid_geometry::DVec3;

use crate::relax::{Model, Outcome, State};

/// Steps between two residual evaluations: the residual costs one closest-point query per
/// node, as much as the step's own projection, and a Verlet step changes it little.
const RESIDUAL_INTERVAL: usize = 8;

/// Runs Verlet steps from `st` (projected by the caller) until the residual, evaluated every
/// [`RESIDUAL_INTERVAL`] steps and at the step limit, falls below the tolerance, the step
/// limit, or a cancel. `progress` gets the last evaluated residual.
pub(crate) fn run(
    model: &Model<'_>,
    st: &mut State,
    mass: f64,
    dt: f64,
    progress: &mut dyn FnMut(usize, f64) -> bool,
) -> Outcome {
    let options = model.options;
    let drag = options.coefficients.drag;
    let strict_points = options.strict.points;
    let dt2_m = dt * dt / mass;
    let mut prev = st.x.clone();
    let mut next = vec![DVec3::ZERO; st.x.len()];
    let mut residual = model.evaluate(st);
    if residual < options.tolerance {
        return Outcome::Stopped(0, residual, true, false);
    }
    for it in 1..=options.max_iterations {
        // Verlet step with drag (Eqs. 12-13): v = (x - x_prev) / dt.
        for i in 0..st.x.len() {
            let x = st.x[i];
            next[i] = if strict_points && model.pointed[i] {
                x
            } else {
                let v = (x - prev[i]) / dt;
                let force = st.f[i] - v * drag;
                x + (x - prev[i]) + force * dt2_m
            };
        }
        std::mem::swap(&mut prev, &mut st.x);
        std::mem::swap(&mut st.x, &mut next);
        model.project(st, false);
        model.forces(st);
        let check = it % RESIDUAL_INTERVAL == 0 || it == options.max_iterations;
        if check {
            residual = model.residual(st);
        }
        if !residual.is_finite() || st.x.iter().any(|p| !p.is_finite()) {
            return Outcome::Diverged(it);
        }
        if !progress(it, residual) {
            return Outcome::Stopped(it, residual, false, true);
        }
        if check && residual < options.tolerance {
            return Outcome::Stopped(it, residual, true, false);
        }
    }
    Outcome::Stopped(options.max_iterations, residual, false, false)
}
