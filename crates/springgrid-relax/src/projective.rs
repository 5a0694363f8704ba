//! Preconditioned descent with one prefactored sparse solve per step, after projective
//! dynamics' global step (Bouaziz et al. 2014; as in ShapeOp and Kangaroo2).
//!
//! Each spring `k (|d| - e)²/2` is, at its current slack `e` (the grid-edge slack of Eq. 2,
//! the face-edge slack of Eq. 5 and the visual slack of Eq. 6, all measured on the current
//! grid and so lagged by one step), the distance of `d` to the nearest vector of length `e`,
//! whose quadratic part is `k |d|²/2` whatever `e` and the direction are. Their sum over the
//! net is a constant weighted graph Laplacian `L` (one scalar matrix acting on x, y and z
//! alike), factored once per run. A step is then
//!
//! `Δ = T L⁻¹ T F`, `x ← Π(x + Δ)`,
//!
//! with `F` the resultant force, `T` the free directions of the strict constraints (the
//! surface's tangent plane, a curve's tangent) and `Π` the projection onto them. Since `L` is
//! symmetric positive definite, `T L⁻¹ T` is positive definite on the free directions, so the
//! step descends and its fixed points are exactly the equilibria `T F = 0` the residual
//! measures. `L` bounds the springs' Hessian from above, which makes the full step safe;
//! it captures the net's slow, long-wavelength modes that explicit integration takes
//! hundreds of steps to move, so the step count hardly grows with the node count.
//!
//! Status (measured on the patch, M4, tolerance 1e-4): node adjustment converges in 22 to
//! 135 steps from 1k to 16k nodes; the relaxation of the connected M4 grid reaches the
//! converged Verlet grid's quality but its residual stalls at 1e-3 to 1e-2, and a step costs
//! five to ten Verlet steps (the triangular solves with three right-hand sides), so it is not
//! yet faster than [`Solver::Verlet`](crate::Solver::Verlet) or the default
//! [`Solver::Multilevel`](crate::Solver::Multilevel).

use faer::dyn_stack::{MemBuffer, MemStack};
use faer::linalg::cholesky::llt::factor::LltRegularization;
use faer::sparse::linalg::cholesky::{LltRef, SymbolicCholesky, factorize_symbolic_cholesky};
use faer::sparse::{SparseColMat, Triplet};
use faer::{Conj, Mat, Par, Side};
use springgrid_geometry::{Cell, DVec3};

use crate::relax::{Model, Outcome, RelaxError, State};

/// The factored stiffness matrix and the buffers of its solves.
struct Factor {
    symbolic: SymbolicCholesky<usize>,
    values: Vec<f64>,
    stack: MemBuffer,
}

impl Factor {
    /// Solves `L z = rhs` in place (three columns: x, y, z).
    fn solve(&mut self, rhs: &mut Mat<f64>) {
        LltRef::new(&self.symbolic, &self.values).solve_in_place_with_conj(
            Conj::No,
            rhs.as_mut(),
            Par::Seq,
            MemStack::new(&mut self.stack),
        );
    }
}

/// Momentum of the heavy-ball step on the last displacement: measured best on the patch at
/// 2k and 16k nodes among 0, 0.4, 0.5, 0.6, 0.8, 0.9.
const MOMENTUM: f64 = 0.5;

/// The largest move of a node per step, as a fraction of the mean edge: without it the
/// connected M4 grid's first steps (its rows shifting by half a cell) overshoot by one or two
/// edges and fold cells; 0.1, 0.25 and 0.5 gave the same grid, 0.25 the fewest steps.
const TRUST_REGION: f64 = 0.25;

/// A strictly held curve node's extra diagonal, as a fraction of `k_c`: the scalar matrix
/// cannot hold a node on its curve's tangent only, and a node free in every direction lets
/// the net contract away from its boundary in the solve; a tenth of `k_c` converged fastest
/// of 0, 0.1, 0.2, 0.3, 1 and 10 on the patch.
const CURVE_DIAGONAL: f64 = 0.1;

/// Assembles and factors the stiffness matrix of the net: the springs' weighted Laplacian,
/// the soft constraints' coefficients on the diagonal, strictly held points eliminated.
fn factor(model: &Model<'_>) -> Result<Factor, RelaxError> {
    let net = model.net;
    let c = &model.options.coefficients;
    let strict = model.options.strict;
    let n = model.stiffness.len();
    let held = |i: u32| strict.points && model.pointed[i as usize];
    let mut diag = vec![0.0; n];
    let mut off: Vec<Triplet<usize, usize, f64>> = Vec::new();
    let mut pair = |diag: &mut [f64], a: u32, b: u32, w: f64| {
        // A spring of weight w between a and b: w on both diagonals, -w between them; a held
        // node's row and column are eliminated (its position is known).
        diag[a as usize] += w;
        diag[b as usize] += w;
        if !held(a) && !held(b) {
            let (lo, hi) = (a.min(b) as usize, a.max(b) as usize);
            off.push(Triplet::new(hi, lo, -w));
        }
    };
    // Grid-edge springs plus the one or two face-edge springs along each edge.
    let mut edge_w: Vec<f64> = match &net.edge_springs {
        Some((_, k)) => k.clone(),
        None => vec![c.k_g; net.edges.len()],
    };
    for (cell, ce) in net.cells.iter().zip(&net.cell_edges) {
        for &e in &ce[..cell.len()] {
            if let Some(w) = edge_w.get_mut(e as usize) {
                *w += c.k_f;
            }
        }
    }
    for (&(a, b), &w) in net.edges.iter().zip(&edge_w) {
        pair(&mut diag, a, b, w);
    }
    if c.k_v > 0.0 {
        for cell in &net.cells {
            if let Cell::Quad([a, b, cc, d]) = *cell {
                pair(&mut diag, a, cc, c.k_v);
                pair(&mut diag, b, d, c.k_v);
            }
        }
    }
    // Fairness, (k/4)|a + b - 2v|²: Hessian k/2 [1 1 -2]ᵀ[1 1 -2].
    let k = c.k_fair;
    if k > 0.0 {
        for &[a, v, b] in &net.lines {
            for (i, j, w) in [
                (a, a, 0.5 * k),
                (b, b, 0.5 * k),
                (v, v, 2.0 * k),
                (a, b, 0.5 * k),
                (a, v, -k),
                (b, v, -k),
            ] {
                if i == j {
                    diag[i as usize] += w;
                } else if !held(i) && !held(j) {
                    let (lo, hi) = (i.min(j) as usize, i.max(j) as usize);
                    off.push(Triplet::new(hi, lo, w));
                }
            }
        }
    }
    if !strict.surface {
        diag.iter_mut().for_each(|d| *d += c.k_s);
    }
    for (i, curve) in model.constraints.node_curve.iter().enumerate() {
        if curve.is_some() {
            diag[i] += if strict.curves {
                CURVE_DIAGONAL * c.k_c
            } else {
                c.k_c
            };
        }
    }
    if !strict.points {
        for p in &model.constraints.points {
            diag[p.node as usize] += c.k_p;
        }
    }
    // A net held by nothing but the surface (a ring) can slide and turn freely: a tiny
    // diagonal keeps the matrix definite without slowing any real mode.
    let mean = diag.iter().sum::<f64>() / n.max(1) as f64;
    let eps = 1e-8 * mean.max(f64::MIN_POSITIVE);
    let mut triplets = off;
    for (i, &d) in diag.iter().enumerate() {
        let d = if held(i as u32) { 1.0 } else { d + eps };
        triplets.push(Triplet::new(i, i, d));
    }
    let failed = |what: &str, e: &dyn std::fmt::Debug| {
        RelaxError::InvalidInput(format!(
            "the stiffness matrix of the spring net could not be {what} ({e:?}); this is a bug, please report it"
        ))
    };
    let a = SparseColMat::<usize, f64>::try_new_from_triplets(n, n, &triplets)
        .map_err(|e| failed("assembled", &e))?;
    let symbolic = factorize_symbolic_cholesky(
        a.symbolic(),
        Side::Lower,
        Default::default(),
        Default::default(),
    )
    .map_err(|e| failed("ordered", &e))?;
    let mut values = vec![0.0; symbolic.len_val()];
    let mut mem =
        MemBuffer::new(symbolic.factorize_numeric_llt_scratch::<f64>(Par::Seq, Default::default()));
    symbolic
        .factorize_numeric_llt(
            &mut values,
            a.as_ref(),
            Side::Lower,
            LltRegularization::default(),
            Par::Seq,
            MemStack::new(&mut mem),
            Default::default(),
        )
        .map_err(|e| failed("factored", &e))?;
    let stack = MemBuffer::new(symbolic.solve_in_place_scratch::<f64>(3, Par::Seq));
    Ok(Factor {
        symbolic,
        values,
        stack,
    })
}

/// Runs preconditioned steps from `st` until the residual falls below the tolerance, the
/// step limit, or a cancel.
///
/// # Errors
/// [`RelaxError::InvalidInput`] should the stiffness matrix not factor (a bug: it is
/// diagonally dominant with a positive diagonal by construction).
pub(crate) fn run(
    model: &Model<'_>,
    st: &mut State,
    progress: &mut dyn FnMut(usize, f64) -> bool,
) -> Result<Outcome, RelaxError> {
    let options = model.options;
    let n = st.x.len();
    let mut residual = model.evaluate(st);
    if residual < options.tolerance {
        return Ok(Outcome::Stopped(0, residual, true, false));
    }
    let mut factor = factor(model)?;
    let mut rhs = Mat::<f64>::zeros(n, 3);
    let mut prev = st.x.clone();
    for it in 1..=options.max_iterations {
        for i in 0..n {
            let g = st.g[i];
            rhs[(i, 0)] = g.x;
            rhs[(i, 1)] = g.y;
            rhs[(i, 2)] = g.z;
        }
        factor.solve(&mut rhs);
        // Trust region: the linear model holds for small moves only (springs turn as the net
        // shears), so the step is scaled to move no node more than a fraction of an edge.
        let mut dmax = 0.0f64;
        for i in 0..n {
            let d =
                DVec3::new(rhs[(i, 0)], rhs[(i, 1)], rhs[(i, 2)]) + (st.x[i] - prev[i]) * MOMENTUM;
            dmax = dmax.max(d.length());
        }
        let cap = TRUST_REGION * st.l_mean;
        let scale = if dmax > cap { cap / dmax } else { 1.0 };
        for i in 0..n {
            let d = DVec3::new(rhs[(i, 0)], rhs[(i, 1)], rhs[(i, 2)]);
            let x = st.x[i];
            // Heavy-ball momentum on the last (projected) displacement.
            st.x[i] = x + (d + (x - prev[i]) * MOMENTUM) * scale;
            prev[i] = x;
        }
        model.project(st, false);
        let last = residual;
        residual = model.evaluate(st);
        if !residual.is_finite() || st.x.iter().any(|p| !p.is_finite()) {
            return Ok(Outcome::Diverged(it));
        }
        if residual > last {
            // Adaptive restart (O'Donoghue and Candès 2015): momentum that raised the
            // residual is dropped.
            prev.copy_from_slice(&st.x);
        }
        if !progress(it, residual) {
            return Ok(Outcome::Stopped(it, residual, false, true));
        }
        if residual < options.tolerance {
            return Ok(Outcome::Stopped(it, residual, true, false));
        }
    }
    Ok(Outcome::Stopped(
        options.max_iterations,
        residual,
        false,
        false,
    ))
}
