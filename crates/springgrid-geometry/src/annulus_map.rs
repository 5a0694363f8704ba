//! The cylinder coordinates of a ringed surface (paper section 7.1): plain data computed by
//! `springgrid_lscm::annulus_map` and read by the ring's initial grid and by filtering.

use crate::SurfaceMesh;

/// A ringed surface mapped onto a cylinder of height 1 and circumference [`AnnulusMap::period`].
#[derive(Debug, Clone, PartialEq)]
pub struct AnnulusMap {
    /// Per vertex, the radial coordinate `ρ`: 0 on the inner loop, 1 on the outer loop,
    /// harmonic in between. `#V` values.
    pub radial: Vec<f64>,
    /// Per vertex, the angular coordinate `θ` in `[0, period)`. Along a triangle's edges it
    /// changes by much less than `period / 2`, so a triangle's values are unwrapped by
    /// [`AnnulusMap::triangle_angles`]. `#V` values.
    pub angular: Vec<f64>,
    /// The cylinder's circumference for height 1: the ring's conformal modulus (for a flat
    /// annulus of radii `r < R`, `2π / ln(R / r)`).
    pub period: f64,
    /// Index into [`SurfaceMesh::boundary_loops`] of the inner loop (`ρ = 0`): the shorter one.
    pub inner_loop: usize,
    /// Index of the outer loop (`ρ = 1`).
    pub outer_loop: usize,
}

impl AnnulusMap {
    /// The angular coordinates of triangle `t`'s corners, unwrapped to within `period / 2` of
    /// its first corner.
    pub fn triangle_angles(&self, mesh: &SurfaceMesh, t: usize) -> [f64; 3] {
        let tri = mesh.triangles()[t];
        let a = self.angular[tri[0] as usize];
        let mut out = [a; 3];
        for k in 1..3 {
            out[k] = unwrap_near(self.angular[tri[k] as usize], a, self.period);
        }
        out
    }
}

/// `x + k P` for the integer `k` that brings it within `P / 2` of `reference`.
pub fn unwrap_near(x: f64, reference: f64, period: f64) -> f64 {
    x - ((x - reference) / period).round() * period
}
