//! The parameter plane trims are mapped into and the grid filtered in (paper 7.3, 7.4): a
//! patch's LSCM map, or a ring's cylinder map unwrapped along its period.

use springgrid_geometry::{DVec2, DVec3, SurfaceIndex, SurfaceMesh};

/// A parameter plane for filtering: per-vertex points and, for a ring, the period of `u`.
#[derive(Debug, Clone)]
pub(crate) struct Plane {
    pub uv: Vec<DVec2>,
    pub period: Option<f64>,
}

impl Plane {
    /// The plane point of a surface point on triangle `t` with barycentric `w`.
    pub fn at(&self, mesh: &SurfaceMesh, t: u32, w: [f64; 3]) -> DVec2 {
        let tri = mesh.triangles()[t as usize];
        let p = tri.map(|v| self.uv[v as usize]);
        match self.period {
            None => p[0] * w[0] + p[1] * w[1] + p[2] * w[2],
            Some(period) => {
                let x = [0, 1, 2].map(|k| springgrid_geometry::unwrap_near(p[k].x, p[0].x, period));
                let u = x[0] * w[0] + x[1] * w[1] + x[2] * w[2];
                DVec2::new(
                    u.rem_euclid(period),
                    p[0].y * w[0] + p[1].y * w[1] + p[2].y * w[2],
                )
            }
        }
    }

    /// The plane points of surface points (nearest surface point of each).
    pub fn project(&self, mesh: &SurfaceMesh, index: &SurfaceIndex, pts: &[DVec3]) -> Vec<DVec2> {
        let mut hint = None;
        pts.iter()
            .map(|&p| {
                let sp = index.closest_point(p, hint);
                hint = Some(sp.triangle);
                self.at(mesh, sp.triangle, sp.barycentric)
            })
            .collect()
    }
}
