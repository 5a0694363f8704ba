//! Built-in example surfaces, each a parametric surface `S(u, v)` over `[0, 1]²` meshed into
//! triangles, with its own "plain mapping grid" (uniform steps of `u` and `v`) for comparison.
//! Four-sided patches have corners at the four parameter corners; the ring (`sunvalley`) is
//! periodic in `u`.

use serde::{Deserialize, Serialize};
use springgrid_connect::{ConnectOptions, Pattern, connect};
use springgrid_geometry::{DVec3, Grid, NodeMatrix, SurfaceMesh};

use crate::inputs::{GridInputs, Trim};
use crate::options::{GridOptions, GridSize, Topology};
use springgrid_filter::TrimKind;
use springgrid_geometry::CornerSpec;

/// A built-in example surface.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize, Deserialize)]
pub enum Example {
    /// A doubly curved four-sided roof, 60 m x 40 m in plan with bowed sides, rising 9 m,
    /// with a twist: the reference patch (`patch`).
    Patch,
    /// The slender-waist surface of the paper's Fig. 18: 48 m long, 24 m wide at the ends and
    /// 8 m at the waist, arched (`waist`).
    Waist,
    /// The Sun Valley of Expo Axis, Shanghai (paper section 9.1), reconstructed from its
    /// published dimensions: a flaring funnel from a 30 m x 27 m bottom ellipse to a 100 m x
    /// 80 m top ellipse, 40 m high, the bottom set 6 m off-centre (`sunvalley`). A ring.
    SunValley,
    /// `patch` with an elliptic hole of about 14 m x 12 m, off-centre (paper 7.3, Fig. 28):
    /// `patch-hole`.
    PatchHole,
    /// `patch` cut down to a free-form lobed outline inside it (paper 7.4, Fig. 29):
    /// `patch-outline`.
    PatchOutline,
    /// `sunvalley` trimmed by two closed curves, two openings in the funnel wall (paper
    /// Fig. 33): `sunvalley-trimmed`.
    SunValleyTrimmed,
    /// A roof over a plan with seven boundary curves (paper 7.2, Fig. 22): the patch's four
    /// corners plus kinks in three of its sides (`seven-sided`).
    SevenSided,
    /// A dome over a triangular plan of about 60 m x 50 m (paper 7.2, Fig. 20): three
    /// boundary curves (`three-sided`). Its `(u, v)` are barycentric, `u + v <= 1`.
    ThreeSided,
    /// A saddle roof that narrows 1:3: 40 m long, 30 m wide at its ends and 10 m at the
    /// middle, its ridge dipping 4 m between two 8 m high ends (`saddle`).
    Saddle,
    /// A vault that tapers 1:4: 48 m long, 32 m wide at one end and 8 m at the other, its
    /// crown falling from 10 m to 4 m, with a slight lean (`taper`).
    Taper,
}

impl Example {
    /// All examples.
    pub const ALL: [Example; 10] = [
        Example::Patch,
        Example::Waist,
        Example::Saddle,
        Example::Taper,
        Example::SunValley,
        Example::PatchHole,
        Example::PatchOutline,
        Example::SunValleyTrimmed,
        Example::SevenSided,
        Example::ThreeSided,
    ];

    /// The untrimmed surface the example is gridded on.
    pub fn base(self) -> Example {
        match self {
            Example::PatchHole | Example::PatchOutline => Example::Patch,
            Example::SunValleyTrimmed => Example::SunValley,
            e => e,
        }
    }

    /// The example's trim loops in its own `(u, v)` parameters (none for the untrimmed
    /// examples), each a closed polygon of `(u, v)` points with its kind.
    pub fn trim_uv(self) -> Vec<(TrimKind, Vec<(f64, f64)>)> {
        use std::f64::consts::TAU;
        let curve = |count: usize, f: &dyn Fn(f64) -> (f64, f64)| -> Vec<(f64, f64)> {
            (0..count)
                .map(|k| f(TAU * k as f64 / count as f64))
                .collect()
        };
        match self {
            Example::PatchHole => vec![(
                TrimKind::Hole,
                curve(120, &|a| (0.56 + 0.115 * a.cos(), 0.47 + 0.15 * a.sin())),
            )],
            Example::PatchOutline => vec![(
                TrimKind::Outline,
                curve(240, &|a| {
                    let r = 1.0 + 0.13 * (3.0 * a).cos() + 0.05 * (5.0 * a + 0.7).sin();
                    (0.5 + 0.40 * r * a.cos(), 0.5 + 0.38 * r * a.sin())
                }),
            )],
            Example::SunValleyTrimmed => vec![
                (
                    TrimKind::Hole,
                    curve(160, &|a| (0.25 + 0.075 * a.cos(), 0.58 + 0.2 * a.sin())),
                ),
                (
                    TrimKind::Hole,
                    curve(160, &|a| {
                        (
                            0.75 + 0.06 * a.cos() + 0.01 * (2.0 * a).sin(),
                            0.5 + 0.24 * a.sin(),
                        )
                    }),
                ),
            ],
            _ => Vec::new(),
        }
    }

    /// The example's trim curves on its base surface: [`Example::trim_uv`] mapped by
    /// [`Example::point`].
    pub fn trims(self) -> Vec<Trim> {
        let base = self.base();
        self.trim_uv()
            .into_iter()
            .map(|(kind, uv)| Trim {
                points: uv.into_iter().map(|(u, v)| base.point(u, v)).collect(),
                kind,
            })
            .collect()
    }

    /// The example's command-line name.
    pub fn name(self) -> &'static str {
        match self {
            Example::Patch => "patch",
            Example::Waist => "waist",
            Example::SunValley => "sunvalley",
            Example::PatchHole => "patch-hole",
            Example::PatchOutline => "patch-outline",
            Example::SunValleyTrimmed => "sunvalley-trimmed",
            Example::SevenSided => "seven-sided",
            Example::ThreeSided => "three-sided",
            Example::Saddle => "saddle",
            Example::Taper => "taper",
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
            Example::SunValley => {
                "ringed funnel of the Expo Axis Sun Valley: 30 x 27 m bottom ellipse, 100 x 80 m top ellipse, 40 m high"
            }
            Example::PatchHole => "the patch with an elliptic hole of about 14 x 12 m",
            Example::PatchOutline => "the patch cut to a free lobed outline inside it",
            Example::SunValleyTrimmed => "the Sun Valley funnel with two openings in its wall",
            Example::SevenSided => {
                "a 60 x 40 m roof whose plan has seven boundary curves: kinks in three sides"
            }
            Example::ThreeSided => "a dome over a triangular plan, three boundary curves",
            Example::Saddle => "a saddle roof narrowing 1:3, 40 m long, 30 m to 10 m wide",
            Example::Taper => "a vault tapering 1:4, 48 m long, 32 m to 8 m wide",
        }
    }

    /// The default target edge length, m, for about 2,000 grid nodes.
    pub fn default_edge_length(self) -> f64 {
        match self {
            Example::Patch => 1.2,
            Example::Waist => 1.0,
            Example::SunValley | Example::SunValleyTrimmed => 2.5,
            Example::PatchHole | Example::PatchOutline | Example::SevenSided => 1.2,
            Example::ThreeSided => 1.5,
            Example::Saddle | Example::Taper => 2.5,
        }
    }

    /// The example's topology: [`Topology::Ring`] for the Sun Valley and its trimmed
    /// variant, [`Topology::ThreeSided`] for the dome, [`Topology::Patch`] otherwise.
    pub fn topology(self) -> Topology {
        match self {
            e if e.is_ring() => Topology::Ring,
            Example::ThreeSided => Topology::ThreeSided,
            _ => Topology::Patch,
        }
    }

    /// The options a run on the example takes when the caller gives none: the library
    /// defaults ([`GridOptions::DEFAULT`], pattern M4) with the example's
    /// [`default_edge_length`](Example::default_edge_length), its [`topology`](Example::topology)
    /// and, for the four-sided ones, the corners of [`Example::default_mesh`]. Every front end
    /// (the command line, the C ABI's `sg_example_generate_options`, and through it C#, Python
    /// and Grasshopper) starts from these, so the same call gives the same grid.
    pub fn grid_options(self) -> GridOptions {
        let mut options =
            GridOptions::DEFAULT.with_size(GridSize::EdgeLength(self.default_edge_length()));
        if let Some(c) = self.default_corners() {
            options = options.with_corners(CornerSpec::Vertices(c));
        }
        options.topology = self.topology();
        options
    }

    /// What a run on the example takes besides the surface: its [`trims`](Example::trims)
    /// (none for the untrimmed examples), no anchors, the default tolerance.
    pub fn grid_inputs(self) -> GridInputs {
        GridInputs {
            trims: self.trims(),
            ..GridInputs::default()
        }
    }

    /// The surface point at parameters `(u, v)` in `[0, 1]²`, m.
    pub fn point(self, u: f64, v: f64) -> DVec3 {
        use std::f64::consts::PI;
        match self.base() {
            Example::Patch => {
                let (s, t) = (2.0 * u - 1.0, 2.0 * v - 1.0);
                let x = 30.0 * s + 2.5 * (PI * v).sin() * (1.0 - 0.3 * s);
                let y = 20.0 * t + 1.8 * (PI * u).sin();
                let z = 9.0 * (1.0 - 0.75 * s * s) * (1.0 - 0.55 * t * t) + 2.5 * s * t
                    - 1.0 * (PI * u).sin() * t;
                DVec3::new(x, y, z)
            }
            Example::ThreeSided => {
                let (a, b, c) = ((-28.0, -18.0), (32.0, -22.0), (-4.0, 30.0));
                let w = 1.0 - u - v;
                let x = a.0 * w + b.0 * u + c.0 * v;
                let y = a.1 * w + b.1 * u + c.1 * v;
                let z = 11.0 - 0.006 * x * x - 0.008 * (y - 2.0) * (y - 2.0) + 0.04 * x;
                DVec3::new(x, y, z)
            }
            Example::SevenSided => {
                // Kinks at u = 0.5 on the bottom side, u = 0.6 on the top, v = 0.5 on the left:
                // each tent is zero at the corners, so they stay put.
                let tent = |x: f64, at: f64| {
                    if x <= at {
                        x / at
                    } else {
                        (1.0 - x) / (1.0 - at)
                    }
                };
                let (s, t) = (2.0 * u - 1.0, 2.0 * v - 1.0);
                let x = 30.0 * s - 6.0 * tent(v, 0.5) * (1.0 - u);
                let y = 20.0 * t - 7.0 * tent(u, 0.5) * (1.0 - v) + 6.0 * tent(u, 0.6) * v;
                let (a, b) = (x / 30.0, y / 20.0);
                let z = 9.0 * (1.0 - 0.75 * a * a) * (1.0 - 0.55 * b * b) + 2.5 * a * b;
                DVec3::new(x, y, z)
            }
            Example::Saddle => {
                let s = 2.0 * u - 1.0;
                let half_width = 5.0 + 10.0 * s * s;
                let t = 2.0 * v - 1.0;
                let (x, y) = (20.0 * s, t * half_width);
                // Rising along its length to the ends, falling across to the sides.
                let z = 4.0 + 4.0 * s * s - 0.012 * y * y;
                DVec3::new(x, y, z)
            }
            Example::Taper => {
                let t = 2.0 * v - 1.0;
                let half_width = 16.0 - 12.0 * u;
                let x = 48.0 * u;
                let y = t * half_width + 3.0 * u * u;
                let z = (10.0 - 6.0 * u) * (1.0 - t * t) + 1.0;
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
            _ => {
                // The Sun Valley. u runs once around (counter-clockwise seen from above), v from the bottom
                // ellipse up; the flare s(v) = v² makes the wall vertical at the bottom.
                let (sin, cos) = (std::f64::consts::TAU * u).sin_cos();
                let s = v * v;
                let (a, b) = (15.0 + 35.0 * s, 13.5 + 26.5 * s);
                let offset = 6.0 * (1.0 - s);
                DVec3::new(offset + a * cos, b * sin, 40.0 * v)
            }
        }
    }

    /// Whether the example is a ring (periodic in `u`, two boundary loops).
    pub fn is_ring(self) -> bool {
        self.base() == Example::SunValley
    }

    /// The example meshed into `2 x nu x nv` triangles, diagonals alternating in a
    /// checkerboard so the mesh has no preferred direction; corners are vertices
    /// `0, nu, (nu+1)(nv+1)-1, nv(nu+1)` (see [`Example::corner_vertices`]).
    pub fn mesh(self, nu: usize, nv: usize) -> SurfaceMesh {
        if self.is_ring() {
            return self.ring_mesh(nu.max(3), nv.max(1));
        }
        if self == Example::ThreeSided {
            return self.triangle_mesh(nu.max(2));
        }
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

    /// A ring meshed `nu` around and `nv` up, `2 nu nv` triangles, counter-clockwise seen
    /// from outside; vertex `(i, j)` is `j nu + i`.
    fn ring_mesh(self, nu: usize, nv: usize) -> SurfaceMesh {
        let mut positions = Vec::with_capacity(nu * (nv + 1));
        for j in 0..=nv {
            for i in 0..nu {
                positions.push(self.point(i as f64 / nu as f64, j as f64 / nv as f64));
            }
        }
        let w = nu as u32;
        let mut triangles = Vec::with_capacity(2 * nu * nv);
        for j in 0..nv as u32 {
            for i in 0..w {
                let a = j * w + i;
                let b = j * w + (i + 1) % w;
                let (c, d) = (b + w, a + w);
                if (i + j) % 2 == 0 {
                    triangles.push([a, b, c]);
                    triangles.push([a, c, d]);
                } else {
                    triangles.push([a, b, d]);
                    triangles.push([b, c, d]);
                }
            }
        }
        SurfaceMesh::new(positions, triangles).expect("built-in example surfaces are valid meshes")
    }

    /// A triangular domain meshed `n` per side, `n²` triangles; vertex `(i, j)` (`i + j <= n`)
    /// sits at `(u, v) = (i / n, j / n)`.
    fn triangle_mesh(self, n: usize) -> SurfaceMesh {
        let mut index = vec![vec![0u32; n + 1]; n + 1];
        let mut positions = Vec::new();
        for j in 0..=n {
            for i in 0..=n - j {
                index[i][j] = positions.len() as u32;
                positions.push(self.point(i as f64 / n as f64, j as f64 / n as f64));
            }
        }
        let mut triangles = Vec::with_capacity(n * n);
        for j in 0..n {
            for i in 0..n - j {
                triangles.push([index[i][j], index[i + 1][j], index[i][j + 1]]);
                if i + j + 1 < n {
                    triangles.push([index[i + 1][j], index[i + 1][j + 1], index[i][j + 1]]);
                }
            }
        }
        SurfaceMesh::new(positions, triangles).expect("built-in example surfaces are valid meshes")
    }

    /// The default surface mesh: about 10,000 triangles.
    pub fn default_mesh(self) -> SurfaceMesh {
        let (nu, nv) = self.default_resolution();
        self.mesh(nu, nv)
    }

    /// The default mesh resolution `(nu, nv)`.
    pub fn default_resolution(self) -> (usize, usize) {
        match self.base() {
            Example::Patch | Example::SevenSided => (90, 60),
            Example::ThreeSided => (90, 90),
            Example::Waist => (100, 40),
            Example::Saddle => (80, 60),
            Example::Taper => (96, 48),
            _ => (160, 40),
        }
    }

    /// The corners of [`Example::default_mesh`] for the four-sided examples (`None` for the
    /// ring and the three-sided dome, whose layout finds its own).
    pub fn default_corners(self) -> Option<[u32; 4]> {
        if self.is_ring() || self == Example::ThreeSided {
            return None;
        }
        let (nu, nv) = self.default_resolution();
        Some(Self::corner_vertices(nu, nv))
    }

    /// The four corner vertices of [`Example::mesh`]`(nu, nv)`, counter-clockwise from
    /// `(u, v) = (0, 0)`.
    pub fn corner_vertices(nu: usize, nv: usize) -> [u32; 4] {
        let w = nu as u32 + 1;
        [0, nu as u32, nv as u32 * w + nu as u32, nv as u32 * w]
    }

    /// The plain mapping grid: `rows x cols` nodes at uniform steps of `v` (rows) and `u`
    /// (columns), on the exact surface, no relaxation. For a ring the columns close around
    /// (`u = c / cols`, periodic matrix). `rows` is at least 2 and `cols` at least 2 (3 for a
    /// ring); smaller values are raised to that.
    pub fn mapping_nodes(self, rows: usize, cols: usize) -> NodeMatrix {
        let ring = self.is_ring();
        let rows = rows.max(2);
        let cols = cols.max(if ring { 3 } else { 2 });
        let du = if ring { cols } else { cols - 1 } as f64;
        let mut positions = Vec::with_capacity(rows * cols);
        for r in 0..rows {
            for c in 0..cols {
                positions.push(self.point(c as f64 / du, r as f64 / (rows - 1) as f64));
            }
        }
        NodeMatrix {
            rows,
            cols,
            periodic: ring,
            positions,
        }
    }
}

impl Example {
    /// The plain mapping grid in `pattern` with `cols` nodes across (around, for a ring) and
    /// the number of rows whose connected grid's mean edge length is nearest `mean_edge`:
    /// the comparison "at the same mean edge length" of the paper's Table 3. `cols` is raised
    /// to at least 3.
    pub fn mapping_grid(self, pattern: Pattern, cols: usize, mean_edge: f64) -> Grid {
        let cols = cols.max(3);
        let grid = |rows: usize| {
            connect(
                &self.mapping_nodes(rows, cols),
                &ConnectOptions::DEFAULT.with_pattern(pattern),
            )
            .expect("a mapping matrix of at least 3 x 3 connects")
            .grid
        };
        (3..(4 * cols).max(8))
            .map(grid)
            .min_by(|a, b| {
                (a.mean_edge_length() - mean_edge)
                    .abs()
                    .total_cmp(&(b.mean_edge_length() - mean_edge).abs())
            })
            .expect("the range of row counts is not empty")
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
        for e in [
            Example::Patch,
            Example::Waist,
            Example::SevenSided,
            Example::Saddle,
            Example::Taper,
        ] {
            let m = e.mesh(20, 12);
            assert_eq!(m.boundary_loops().len(), 1);
            assert_eq!(m.triangles().len(), 2 * 20 * 12);
            let c = Example::corner_vertices(20, 12);
            assert_eq!(m.positions()[c[2] as usize], e.point(1.0, 1.0));
        }
    }

    #[test]
    fn sun_valley_is_a_ring_of_the_published_size() {
        let m = Example::SunValley.mesh(80, 20);
        assert_eq!(m.boundary_loops().len(), 2);
        let (lo, hi) = m.bounds();
        assert!((hi.z - lo.z - 40.0).abs() < 1e-9);
        // Top ellipse 100 x 80 m, bottom 30 x 27 m (the bottom is off-centre inside the top).
        assert!((hi.x - lo.x - 100.0).abs() < 1e-9 && (hi.y - lo.y - 80.0).abs() < 1e-9);
        let bottom: Vec<_> = m.positions().iter().filter(|p| p.z == 0.0).collect();
        let w = bottom.iter().map(|p| p.x).fold(f64::MIN, f64::max)
            - bottom.iter().map(|p| p.x).fold(f64::MAX, f64::min);
        assert!((w - 30.0).abs() < 1e-9);
    }

    #[test]
    fn seven_sided_has_seven_boundary_curves() {
        let (nu, nv) = Example::SevenSided.default_resolution();
        let m = Example::SevenSided.mesh(nu, nv);
        assert_eq!(springgrid_geometry::curve_vertices(&m).len(), 7);
    }

    #[test]
    fn the_narrowing_examples_have_their_published_ratios() {
        let width = |e: Example, u: f64| e.point(u, 1.0).distance(e.point(u, 0.0));
        let r = width(Example::Saddle, 0.0) / width(Example::Saddle, 0.5);
        assert!((r - 3.0).abs() < 0.05, "saddle {r}");
        let r = width(Example::Taper, 0.0) / width(Example::Taper, 1.0);
        assert!((r - 4.0).abs() < 1e-9, "taper {r}");
    }

    #[test]
    fn grid_options_carry_the_example_defaults() {
        for e in Example::ALL {
            let o = e.grid_options();
            assert_eq!(
                o.size,
                GridSize::EdgeLength(e.default_edge_length()),
                "{e:?}"
            );
            assert_eq!(o.pattern, GridOptions::DEFAULT.pattern);
            assert_eq!(o.topology, e.topology());
            assert_eq!(
                o.corners,
                e.default_corners()
                    .map_or(CornerSpec::Auto, CornerSpec::Vertices)
            );
            assert_eq!(e.grid_inputs().trims.len(), e.trim_uv().len());
            // The topology matches the default mesh's boundary loops.
            let loops = e.default_mesh().boundary_loops().len();
            assert_eq!(loops, if o.topology == Topology::Ring { 2 } else { 1 });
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
