//! Built-in example surfaces, each a parametric patch `S(u, v)` over `[0, 1]²` meshed into
//! triangles, with its own "plain mapping grid" (uniform steps of `u` and `v`) for comparison.

use serde::{Deserialize, Serialize};
use springgrid_geometry::{DVec3, NodeMatrix, SurfaceMesh};

/// A built-in example surface.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize, Deserialize)]
pub enum Example {
    /// A doubly curved four-sided roof, 60 m x 40 m in plan with bowed sides, rising 9 m,
    /// with a twist: the reference patch (`patch`).
    Patch,
    /// The slender-waist surface of the paper's Fig. 18: 48 m long, 24 m wide at the ends and
    /// 8 m at the waist, arched (`waist`).
    Waist,
}

impl Example {
    /// All examples.
    pub const ALL: [Example; 2] = [Example::Patch, Example::Waist];

    /// The example's command-line name.
    pub fn name(self) -> &'static str {
        match self {
            Example::Patch => "patch",
            Example::Waist => "waist",
        }
    }

    /// One sentence on what the example is.
    pub fn description(self) -> &'static str {
        match self {
            Example::Patch => {
                "doubly curved four-sided roof, 60 x 40 m in plan with bowed sides, 9 m rise, twisted"
            }
            Example::Waist => {
                "slender-waist surface of the paper's Fig. 18, 48 m long, 24 m wide at the ends, 8 m at the waist"
            }
        }
    }

    /// The default target edge length, m, for about 2,000 grid nodes.
    pub fn default_edge_length(self) -> f64 {
        match self {
            Example::Patch => 1.2,
            Example::Waist => 1.0,
        }
    }

    /// The surface point at parameters `(u, v)` in `[0, 1]²`, m.
    pub fn point(self, u: f64, v: f64) -> DVec3 {
        use std::f64::consts::PI;
        match self {
            Example::Patch => {
                let (s, t) = (2.0 * u - 1.0, 2.0 * v - 1.0);
                let x = 30.0 * s + 2.5 * (PI * v).sin() * (1.0 - 0.3 * s);
                let y = 20.0 * t + 1.8 * (PI * u).sin();
                let z = 9.0 * (1.0 - 0.75 * s * s) * (1.0 - 0.55 * t * t) + 2.5 * s * t
                    - 1.0 * (PI * u).sin() * t;
                DVec3::new(x, y, z)
            }
            Example::Waist => {
                let s = 2.0 * u - 1.0;
                let half_width = 12.0 - 8.0 * (1.0 - s * s).powi(2);
                let x = 24.0 * s;
                let y = (2.0 * v - 1.0) * half_width;
                let z = 6.0 * (1.0 - s * s) + 1.5 * (1.0 - (2.0 * v - 1.0).powi(2));
                DVec3::new(x, y, z)
            }
        }
    }

    /// The example meshed into `2 x nu x nv` triangles, diagonals alternating in a
    /// checkerboard so the mesh has no preferred direction; corners are vertices
    /// `0, nu, (nu+1)(nv+1)-1, nv(nu+1)` (see [`Example::corner_vertices`]).
    pub fn mesh(self, nu: usize, nv: usize) -> SurfaceMesh {
        let nu = nu.max(1);
        let nv = nv.max(1);
        let mut positions = Vec::with_capacity((nu + 1) * (nv + 1));
        for j in 0..=nv {
            for i in 0..=nu {
                positions.push(self.point(i as f64 / nu as f64, j as f64 / nv as f64));
            }
        }
        let w = (nu + 1) as u32;
        let mut triangles = Vec::with_capacity(2 * nu * nv);
        for j in 0..nv as u32 {
            for i in 0..nu as u32 {
                let a = j * w + i;
                let (b, c, d) = (a + 1, a + w + 1, a + w);
                if (i + j) % 2 == 0 {
                    triangles.push([a, b, c]);
                    triangles.push([a, c, d]);
                } else {
                    triangles.push([a, b, d]);
                    triangles.push([b, c, d]);
                }
            }
        }
        // The examples are smooth, non-degenerate patches by construction.
        SurfaceMesh::new(positions, triangles).expect("built-in example surfaces are valid meshes")
    }

    /// The default surface mesh: about 10,000 triangles.
    pub fn default_mesh(self) -> SurfaceMesh {
        let (nu, nv) = self.default_resolution();
        self.mesh(nu, nv)
    }

    /// The default mesh resolution `(nu, nv)`.
    pub fn default_resolution(self) -> (usize, usize) {
        match self {
            Example::Patch => (90, 60),
            Example::Waist => (100, 40),
        }
    }

    /// The four corner vertices of [`Example::mesh`]`(nu, nv)`, counter-clockwise from
    /// `(u, v) = (0, 0)`.
    pub fn corner_vertices(nu: usize, nv: usize) -> [u32; 4] {
        let w = nu as u32 + 1;
        [0, nu as u32, nv as u32 * w + nu as u32, nv as u32 * w]
    }

    /// The plain mapping grid: `rows x cols` nodes at uniform steps of `v` (rows) and `u`
    /// (columns), on the exact surface, no relaxation.
    pub fn mapping_nodes(self, rows: usize, cols: usize) -> NodeMatrix {
        let mut positions = Vec::with_capacity(rows * cols);
        for r in 0..rows {
            for c in 0..cols {
                positions
                    .push(self.point(c as f64 / (cols - 1) as f64, r as f64 / (rows - 1) as f64));
            }
        }
        NodeMatrix {
            rows,
            cols,
            periodic: false,
            positions,
        }
    }
}

impl std::str::FromStr for Example {
    type Err = String;
    fn from_str(s: &str) -> Result<Self, Self::Err> {
        Example::ALL
            .into_iter()
            .find(|e| e.name() == s)
            .ok_or_else(|| {
                format!(
                    "unknown example '{s}': choose one of {}",
                    Example::ALL.map(Example::name).join(", ")
                )
            })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn meshes_are_valid_single_patches() {
        for e in Example::ALL {
            let m = e.mesh(20, 12);
            assert_eq!(m.boundary_loops().len(), 1);
            assert_eq!(m.triangles().len(), 2 * 20 * 12);
            let c = Example::corner_vertices(20, 12);
            assert_eq!(m.positions()[c[2] as usize], e.point(1.0, 1.0));
        }
    }

    #[test]
    fn names_round_trip() {
        for e in Example::ALL {
            assert_eq!(e.name().parse::<Example>().unwrap(), e);
        }
        assert!("nope".parse::<Example>().is_err());
    }
}
