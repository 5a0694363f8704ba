//! Assembly of the LSCM least-squares system `A x ≈ b` (Lévy et al. 2002, §3.3 and §4.3) with
//! the two pinned vertices eliminated, and its solution through the normal equations.

use faer::linalg::solvers::Solve;
use faer::sparse::linalg::LltError;
use faer::sparse::linalg::matmul::sparse_sparse_matmul;
use faer::sparse::{SparseColMat, SymbolicSparseColMat};
use faer::{Mat, Par, Side};
use springgrid_geometry::{DVec2, SurfaceMesh};

use crate::LscmError;
use crate::frame::local_corners;

/// Marks a pinned vertex in [`LscmSystem::free_index`].
const PINNED: u32 = u32::MAX;

/// The LSCM system of one mesh and one choice of pins.
///
/// Unknowns are interleaved: free vertex `f` owns `x[2f] = u` and `x[2f + 1] = v`. Each
/// triangle `t` owns two rows, `2t` for the residual `√A (∂u/∂x - ∂v/∂y)` and `2t + 1` for
/// `√A (∂u/∂y + ∂v/∂x)`, so `|A x - b|²` is the conformal energy of the whole map.
#[derive(Debug)]
pub(crate) struct LscmSystem {
    /// `Aᵀ`, `2·free × 2F`: stored by columns, so each column is one row of `A` (≤ 6 entries).
    at: SparseColMat<usize, f64>,
    /// The right-hand side, `2F`: minus the pinned vertices' contribution to each row.
    b: Vec<f64>,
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
        let mut col_ptr = Vec::with_capacity(2 * tri_count + 1);
        let mut row_idx = Vec::with_capacity(12 * tri_count);
        let mut val = Vec::with_capacity(12 * tri_count);
        let mut b = vec![0.0; 2 * tri_count];
        col_ptr.push(0usize);
        for (t, tri) in mesh.triangles().iter().enumerate() {
            let q = local_corners(mesh.triangle_points(t));
            let double_area = q[1].x * q[2].y;
            // The gradient of the hat function of corner k is J e_k / (2A), e_k the opposite
            // edge and J the quarter turn; weighting each residual by √A gives 1 / (2√A).
            let s = 1.0 / (2.0 * (0.5 * double_area).sqrt());
            let mut row1 = [(0u32, 0.0, 0.0); 3];
            let mut row2 = [(0u32, 0.0, 0.0); 3];
            for k in 0..3 {
                let e = q[(k + 2) % 3] - q[(k + 1) % 3];
                let (gx, gy) = (-e.y * s, e.x * s);
                // (u, v) coefficients: row 1 is u_x - v_y, row 2 is u_y + v_x.
                row1[k] = (tri[k], gx, -gy);
                row2[k] = (tri[k], gy, gx);
            }
            for (r, row) in [(2 * t, row1), (2 * t + 1, row2)] {
                let mut entries = [(0usize, 0.0); 6];
                let mut n = 0;
                for &(vertex, cu, cv) in &row {
                    match free_index[vertex as usize] {
                        PINNED => {
                            let p = pin_uv[if vertex == pins[0] { 0 } else { 1 }];
                            b[r] -= cu * p.x + cv * p.y;
                        }
                        f => {
                            entries[n] = (2 * f as usize, cu);
                            entries[n + 1] = (2 * f as usize + 1, cv);
                            n += 2;
                        }
                    }
                }
                let entries = &mut entries[..n];
                entries.sort_unstable_by_key(|e| e.0);
                for &(i, c) in entries.iter() {
                    row_idx.push(i);
                    val.push(c);
                }
                col_ptr.push(row_idx.len());
            }
        }
        let symbolic = SymbolicSparseColMat::new_checked(
            2 * free as usize,
            2 * tri_count,
            col_ptr,
            None,
            row_idx,
        );
        Self {
            at: SparseColMat::new(symbolic, val),
            b,
            free_index,
            pins,
            pin_uv,
        }
    }

    /// Number of unknowns, `2 · (V - 2)`.
    pub(crate) fn unknowns(&self) -> usize {
        self.at.nrows()
    }

    /// Gathers the free unknowns `x` out of a full per-vertex `uv`.
    pub(crate) fn gather(&self, uv: &[DVec2]) -> Vec<f64> {
        let mut x = vec![0.0; self.unknowns()];
        for (v, &f) in self.free_index.iter().enumerate() {
            if f != PINNED {
                x[2 * f as usize] = uv[v].x;
                x[2 * f as usize + 1] = uv[v].y;
            }
        }
        x
    }

    /// Scatters the free unknowns `x` and the pins back into a per-vertex `uv`.
    pub(crate) fn scatter(&self, x: &[f64]) -> Vec<DVec2> {
        self.free_index
            .iter()
            .enumerate()
            .map(|(v, &f)| match f {
                PINNED => self.pin_uv[if v as u32 == self.pins[0] { 0 } else { 1 }],
                f => DVec2::new(x[2 * f as usize], x[2 * f as usize + 1]),
            })
            .collect()
    }

    /// The squared residual `|A x - b|²`: the conformal energy of the map whose free
    /// vertices are at `x` and pins at the assembled positions. Cost: `O(F)`.
    pub(crate) fn residual_squared(&self, x: &[f64]) -> f64 {
        let at = self.at.as_ref();
        (0..at.ncols())
            .map(|r| {
                let ax: f64 = at
                    .row_idx_of_col(r)
                    .zip(at.val_of_col(r))
                    .map(|(i, &c)| c * x[i])
                    .sum();
                (ax - self.b[r]).powi(2)
            })
            .sum()
    }

    /// Minimises `|A x - b|²` by the normal equations `(AᵀA) x = Aᵀb`, factorised by faer's
    /// sparse Cholesky (`LLᵀ` with AMD fill-reducing ordering). `AᵀA` is positive definite for
    /// a connected mesh of non-degenerate triangles with two distinct pins (Lévy et al. 2002,
    /// theorem 2). Cost: about `O(V^1.5)` for surface meshes (nested-dissection-like fill).
    ///
    /// # Errors
    /// [`LscmError::IllConditioned`] when a pivot is not positive, [`LscmError::SolverFailed`]
    /// on index overflow or out of memory.
    pub(crate) fn solve(&self) -> Result<Vec<f64>, LscmError> {
        let internal = |e: faer::sparse::FaerError| LscmError::SolverFailed {
            detail: format!("{e:?}"),
        };
        let a = self
            .at
            .as_ref()
            .transpose()
            .to_col_major()
            .map_err(internal)?;
        let normal =
            sparse_sparse_matmul(self.at.as_ref(), a.as_ref(), 1.0, Par::Seq).map_err(internal)?;
        let llt = normal.sp_cholesky(Side::Lower).map_err(|e| match e {
            LltError::Numeric(
                faer::linalg::cholesky::llt::factor::LltError::NonPositivePivot { index },
            ) => LscmError::IllConditioned { pivot: index },
            LltError::Generic(e) => internal(e),
        })?;
        let at = self.at.as_ref();
        let mut rhs = Mat::<f64>::zeros(self.unknowns(), 1);
        for r in 0..at.ncols() {
            for (i, &c) in at.row_idx_of_col(r).zip(at.val_of_col(r)) {
                rhs[(i, 0)] += c * self.b[r];
            }
        }
        llt.solve_in_place(rhs.as_mut());
        Ok((0..self.unknowns()).map(|i| rhs[(i, 0)]).collect())
    }
}
