//! Assembly of the LSCM least-squares system `M z ≈ b` (Lévy et al. 2002, §3.3, Eq. (6) and
//! §4.3) with the two pinned vertices eliminated, and its solution through the normal
//! equations.
//!
//! Lévy's complex form is used: one complex unknown `U = u + i v` per free vertex and one
//! complex residual per triangle. It is the real system `A x ≈ b` (two real rows per triangle,
//! `(u, v)` per vertex) written with half the rows and columns, so its normal matrix has a
//! quarter of the entries and factorises about twice as fast.

use faer::c64;
use faer::linalg::solvers::Solve;
use faer::sparse::linalg::LltError;
use faer::sparse::linalg::matmul::sparse_sparse_matmul;
use faer::sparse::{FaerError, SparseColMat, SymbolicSparseColMat};
use faer::{Mat, Par, Side};
use springgrid_geometry::{DVec2, SurfaceMesh};

use crate::LscmError;
use crate::frame::local_corners;

/// Marks a pinned vertex in [`LscmSystem::free_index`].
const PINNED: u32 = u32::MAX;

/// The LSCM system of one mesh and one choice of pins.
///
/// Free vertex `f` owns unknown `z[f] = u + i v`. Triangle `t` owns row `t`, the residual
/// `√A ((∂u/∂x - ∂v/∂y) + i (∂u/∂y + ∂v/∂x))` (Cauchy-Riemann, `∂U/∂z̄ = 0`), so
/// `|M z - b|²` is the conformal energy of the whole map.
#[derive(Debug)]
pub(crate) struct LscmSystem {
    /// `Mᵀ`, `free × F`: stored by columns, so each column is one row of `M` (≤ 3 entries).
    mt: SparseColMat<usize, c64>,
    /// The right-hand side, `F`: minus the pinned vertices' contribution to each row.
    b: Vec<c64>,
    /// Per vertex, its free index or [`PINNED`].
    free_index: Vec<u32>,
    pins: [u32; 2],
    pin_uv: [DVec2; 2],
}

impl LscmSystem {
    /// Assembles the system for `mesh` with vertex `pins[k]` fixed at `pin_uv[k]`.
    /// The pins must have passed [`crate::validate_pins`]. Cost: `O(V + F)`.
    pub(crate) fn new(mesh: &SurfaceMesh, pins: [u32; 2], pin_uv: [DVec2; 2]) -> Self {
        let vertex_count = mesh.positions().len();
        let mut free_index = vec![0u32; vertex_count];
        let mut free = 0u32;
        for (v, slot) in free_index.iter_mut().enumerate() {
            if pins.contains(&(v as u32)) {
                *slot = PINNED;
            } else {
                *slot = free;
                free += 1;
            }
        }
        let tri_count = mesh.triangles().len();
        let mut col_ptr = Vec::with_capacity(tri_count + 1);
        let mut row_idx = Vec::with_capacity(3 * tri_count);
        let mut val = Vec::with_capacity(3 * tri_count);
        let mut b = vec![c64::new(0.0, 0.0); tri_count];
        col_ptr.push(0usize);
        for (t, tri) in mesh.triangles().iter().enumerate() {
            let q = local_corners(mesh.triangle_points(t));
            let double_area = q[1].x * q[2].y;
            // The gradient of corner k's hat function is the opposite edge e_k turned a
            // quarter, over 2A; as a complex number ∂/∂x + i ∂/∂y of it is i e_k / (2A).
            // Weighting the residual by √A gives Lévy's coefficient i e_k / (2√A).
            let s = 1.0 / (2.0 * (0.5 * double_area).sqrt());
            let mut entries = [(0usize, c64::new(0.0, 0.0)); 3];
            let mut n = 0;
            for k in 0..3 {
                let e = q[(k + 2) % 3] - q[(k + 1) % 3];
                let m = c64::new(-e.y * s, e.x * s);
                let vertex = tri[k];
                match free_index[vertex as usize] {
                    PINNED => {
                        let p = pin_uv[if vertex == pins[0] { 0 } else { 1 }];
                        b[t] -= m * c64::new(p.x, p.y);
                    }
                    f => {
                        entries[n] = (f as usize, m);
                        n += 1;
                    }
                }
            }
            let entries = &mut entries[..n];
            entries.sort_unstable_by_key(|e| e.0);
            for &(i, m) in entries.iter() {
                row_idx.push(i);
                val.push(m);
            }
            col_ptr.push(row_idx.len());
        }
        let symbolic =
            SymbolicSparseColMat::new_checked(free as usize, tri_count, col_ptr, None, row_idx);
        Self {
            mt: SparseColMat::new(symbolic, val),
            b,
            free_index,
            pins,
            pin_uv,
        }
    }

    /// Number of (complex) unknowns, `V - 2`.
    pub(crate) fn unknowns(&self) -> usize {
        self.mt.nrows()
    }

    /// Gathers the free unknowns `z` out of a full per-vertex `uv`.
    pub(crate) fn gather(&self, uv: &[DVec2]) -> Vec<c64> {
        let mut z = vec![c64::new(0.0, 0.0); self.unknowns()];
        for (v, &f) in self.free_index.iter().enumerate() {
            if f != PINNED {
                z[f as usize] = c64::new(uv[v].x, uv[v].y);
            }
        }
        z
    }

    /// Scatters the free unknowns `z` and the pins back into a per-vertex `uv`.
    pub(crate) fn scatter(&self, z: &[c64]) -> Vec<DVec2> {
        self.free_index
            .iter()
            .enumerate()
            .map(|(v, &f)| match f {
                PINNED => self.pin_uv[if v as u32 == self.pins[0] { 0 } else { 1 }],
                f => DVec2::new(z[f as usize].re, z[f as usize].im),
            })
            .collect()
    }

    /// The squared residual `|M z - b|²`: the conformal energy of the map whose free
    /// vertices are at `z` and pins at the assembled positions. Cost: `O(F)`.
    pub(crate) fn residual_squared(&self, z: &[c64]) -> f64 {
        let mt = self.mt.as_ref();
        (0..mt.ncols())
            .map(|t| {
                let mz: c64 = mt
                    .row_idx_of_col(t)
                    .zip(mt.val_of_col(t))
                    .map(|(i, &m)| m * z[i])
                    .sum();
                (mz - self.b[t]).norm_sqr()
            })
            .sum()
    }

    /// Minimises `|M z - b|²` by the normal equations `(Mᴴ M) z = Mᴴ b`, factorised by faer's
    /// sparse Cholesky (`LLᴴ` with AMD fill-reducing ordering). `Mᴴ M` is positive definite
    /// for a connected mesh of non-degenerate triangles with two distinct pins (Lévy et al.
    /// 2002, theorem 2). Cost: the factorisation dominates; its fill grows a little faster
    /// than `V` on surface meshes.
    ///
    /// # Errors
    /// [`LscmError::IllConditioned`] when a pivot is not positive, [`LscmError::SolverFailed`]
    /// on index overflow or out of memory.
    pub(crate) fn solve(&self) -> Result<Vec<c64>, LscmError> {
        let internal = |e: FaerError| LscmError::SolverFailed {
            detail: format!("{e:?}"),
        };
        let mt = self.mt.as_ref();
        let m = mt.transpose().to_col_major().map_err(internal)?;
        let normal = sparse_sparse_matmul(mt.conjugate(), m.as_ref(), c64::new(1.0, 0.0), Par::Seq)
            .map_err(internal)?;
        let llt = normal.sp_cholesky(Side::Lower).map_err(|e| match e {
            LltError::Numeric(
                faer::linalg::cholesky::llt::factor::LltError::NonPositivePivot { index },
            ) => LscmError::IllConditioned { pivot: index },
            LltError::Generic(e) => internal(e),
        })?;
        let mut rhs = Mat::<c64>::zeros(self.unknowns(), 1);
        for t in 0..mt.ncols() {
            for (i, &m) in mt.row_idx_of_col(t).zip(mt.val_of_col(t)) {
                rhs[(i, 0)] += m.conj() * self.b[t];
            }
        }
        llt.solve_in_place(rhs.as_mut());
        Ok((0..self.unknowns()).map(|i| rhs[(i, 0)]).collect())
    }
}
