//! Tiny random surfaces, grid options, trims and anchors for the pipeline and C ABI targets.
//!
//! A [`MeshSpec`] is a shape (a warped, jittered square or a built-in example, patch, ring or
//! three-sided), a resolution of a few to a few hundred triangles, and a similarity-plus-
//! stretch transform whose scale runs from 1e-80 to 1e300. [`OptionSpec`] draws every grid
//! option, valid or not, but only values that stay cheap (issue 12 item 3 lists the
//! expensive ones, which are another helper's to cap).

use proptest::prelude::*;
use springgrid::{
    Anchor, CornerSpec, DVec3, DiagonalPhase, Example, GridInputs, GridOptions, GridSize, LinePair,
    LineShape, Pattern, SurfaceMesh, Topology, Trim, TrimKind,
};

/// The shape of a random surface.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Shape {
    /// `z = a sin(2π f u) cos(2π g v) + b u v` over the unit square, its inner vertices
    /// jittered by up to `jitter` cells (a large jitter folds triangles).
    Warped {
        /// Amplitude of the wave.
        a: f64,
        /// Wave numbers in `u` and `v`.
        f: f64,
        /// Wave number in `v`.
        g: f64,
        /// Twist.
        b: f64,
        /// Jitter of the inner vertices, in cells.
        jitter: f64,
    },
    /// `Example::ALL[i]`.
    Example(usize),
}

/// A random surface: shape, resolution and transform.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct MeshSpec {
    /// The shape.
    pub shape: Shape,
    /// Cells along `u` and `v`.
    pub nu: usize,
    /// Cells along `v`.
    pub nv: usize,
    /// Scale of the whole surface, model units per unit.
    pub scale: f64,
    /// Stretch of `x`, `y`, `z` before scaling.
    pub stretch: [f64; 3],
    /// Rotation about `z`, radians, then about `x`.
    pub rotate: [f64; 2],
    /// Translation in units of the scaled extent.
    pub offset: f64,
}

/// Scales worth trying: the extremes of issue 12 and the ordinary ones.
fn scale() -> impl Strategy<Value = f64> {
    prop_oneof![
        4 => Just(1.0),
        2 => (-3.0f64..6.0).prop_map(|e| 10f64.powf(e)),
        1 => prop::sample::select(vec![
            1e-80, 1e-79, 1e-40, 1e-20, 1e-12, 1e-8, 1e12, 1e20, 1e100, 1e150, 1e200, 1e300,
        ]),
        1 => (-80.0f64..300.0).prop_map(|e| 10f64.powf(e)),
    ]
}

impl MeshSpec {
    /// A strategy for specs of at most about `2 * 12 * 12` triangles.
    pub fn strategy() -> impl Strategy<Value = Self> {
        let warped = (
            -1.0f64..1.0,
            0.0f64..1.5,
            0.0f64..1.5,
            -1.0f64..1.0,
            prop_oneof![4 => Just(0.0), 2 => 0.0f64..0.3, 1 => 0.3f64..1.5],
        )
            .prop_map(|(a, f, g, b, jitter)| Shape::Warped { a, f, g, b, jitter });
        let shape = prop_oneof![
            2 => warped,
            3 => (0..Example::ALL.len()).prop_map(Shape::Example),
        ];
        let stretch = prop_oneof![
            4 => Just([1.0, 1.0, 1.0]),
            2 => [0.2f64..5.0, 0.2f64..5.0, 0.0f64..5.0],
            1 => prop::sample::select(vec![
                [1000.0, 0.01, 1.0],
                [1.0, 1.0, 0.0],
                [1.0, 1e-9, 1.0],
                [1e6, 1.0, 1.0],
            ]),
        ];
        (
            shape,
            2usize..12,
            2usize..12,
            scale(),
            stretch,
            (0.0f64..6.3, prop_oneof![2 => Just(0.0), 1 => 0.0f64..6.3]),
            prop_oneof![4 => Just(0.0), 1 => prop::sample::select(vec![1.0, 1e3, 1e8])],
        )
            .prop_map(|(shape, nu, nv, scale, stretch, (rz, rx), offset)| Self {
                shape,
                nu,
                nv,
                scale,
                stretch,
                rotate: [rz, rx],
                offset,
            })
    }

    /// The shape's point at `(u, v)`, before the transform.
    fn raw_point(&self, u: f64, v: f64) -> DVec3 {
        match self.shape {
            Shape::Warped { a, f, g, b, .. } => {
                let tau = std::f64::consts::TAU;
                DVec3::new(
                    u,
                    v,
                    a * (tau * f * u).sin() * (tau * g * v).cos() + b * u * v,
                )
            }
            Shape::Example(i) => {
                let e = Example::ALL[i];
                // The examples are tens of metres across: bring them to about 1.
                e.point(u, v) / 50.0
            }
        }
    }

    /// The transform of a raw point.
    pub fn transform(&self, p: DVec3) -> DVec3 {
        let s = DVec3::from(self.stretch);
        let q = p * s;
        let (sz, cz) = self.rotate[0].sin_cos();
        let q = DVec3::new(cz * q.x - sz * q.y, sz * q.x + cz * q.y, q.z);
        let (sx, cx) = self.rotate[1].sin_cos();
        let q = DVec3::new(q.x, cx * q.y - sx * q.z, sx * q.y + cx * q.z);
        (q + DVec3::splat(self.offset)) * self.scale
    }

    /// The surface point at `(u, v)`, transformed.
    pub fn point(&self, u: f64, v: f64) -> DVec3 {
        self.transform(self.raw_point(u, v))
    }

    /// Positions and counter-clockwise triangles, not validated.
    pub fn arrays(&self) -> (Vec<DVec3>, Vec<[u32; 3]>) {
        let (positions, triangles) = match self.shape {
            Shape::Example(i) => {
                let m = Example::ALL[i].mesh(self.nu, self.nv);
                let p = m.positions().iter().map(|&p| p / 50.0).collect();
                (p, m.triangles().to_vec())
            }
            Shape::Warped { jitter, .. } => {
                let (nu, nv) = (self.nu, self.nv);
                let mut p = Vec::with_capacity((nu + 1) * (nv + 1));
                for j in 0..=nv {
                    for i in 0..=nu {
                        let (mut u, mut v) = (i as f64 / nu as f64, j as f64 / nv as f64);
                        if i > 0 && i < nu && j > 0 && j < nv {
                            // A fixed pseudo-random jitter from the indices.
                            let h = (i * 7919 + j * 104_729) as f64;
                            u += jitter * (h.sin() * 0.5) / nu as f64;
                            v += jitter * ((h * 1.618).cos() * 0.5) / nv as f64;
                        }
                        p.push(self.raw_point(u, v));
                    }
                }
                let w = (nu + 1) as u32;
                let mut t = Vec::with_capacity(2 * nu * nv);
                for j in 0..nv as u32 {
                    for i in 0..nu as u32 {
                        let a = j * w + i;
                        t.push([a, a + 1, a + w + 1]);
                        t.push([a, a + w + 1, a + w]);
                    }
                }
                (p, t)
            }
        };
        (
            positions.into_iter().map(|p| self.transform(p)).collect(),
            triangles,
        )
    }

    /// The validated mesh, or why it is not one.
    pub fn mesh(&self) -> Result<SurfaceMesh, springgrid::geometry::SurfaceError> {
        let (p, t) = self.arrays();
        SurfaceMesh::new(p, t)
    }

    /// The diagonal of the transformed raw shape's bounding box (0 if not finite).
    pub fn extent(&self) -> f64 {
        let (p, _) = self.arrays();
        let lo = p.iter().copied().reduce(DVec3::min).unwrap_or(DVec3::ZERO);
        let hi = p.iter().copied().reduce(DVec3::max).unwrap_or(DVec3::ZERO);
        let d = lo.distance(hi);
        if d.is_finite() { d } else { 0.0 }
    }
}

/// A trim loop drawn in the shape's `(u, v)` square and lifted onto it: a circle, or a
/// polygon of random radii, some crossing themselves.
#[derive(Debug, Clone, PartialEq)]
pub struct TrimSpec {
    /// Centre in `(u, v)`.
    pub centre: (f64, f64),
    /// Radius per point, in `(u, v)` units.
    pub radii: Vec<f64>,
    /// Hole or outline.
    pub outline: bool,
    /// Points lifted off the surface by this many extents (0: on it).
    pub lift: f64,
}

impl TrimSpec {
    /// A strategy for 3 to 16 point loops.
    pub fn strategy() -> impl Strategy<Value = Self> {
        (
            (0.1f64..0.9, 0.1f64..0.9),
            prop_oneof![
                3 => (0.05f64..0.5, 3usize..16).prop_map(|(r, n)| vec![r; n]),
                1 => prop::collection::vec(0.0f64..0.7, 3..12),
            ],
            any::<bool>(),
            prop_oneof![6 => Just(0.0), 1 => 0.0f64..2.0],
        )
            .prop_map(|(centre, radii, outline, lift)| Self {
                centre,
                radii,
                outline,
                lift,
            })
    }

    /// The trim on `spec`'s surface.
    pub fn trim(&self, spec: &MeshSpec) -> Trim {
        let n = self.radii.len();
        let extent = spec.extent();
        let points = self
            .radii
            .iter()
            .enumerate()
            .map(|(k, r)| {
                let t = std::f64::consts::TAU * k as f64 / n as f64;
                let (u, v) = (self.centre.0 + r * t.cos(), self.centre.1 + r * t.sin());
                spec.point(u, v) + DVec3::Z * self.lift * extent
            })
            .collect();
        Trim {
            points,
            kind: if self.outline {
                TrimKind::Outline
            } else {
                TrimKind::Hole
            },
        }
    }
}

/// The size of the grid, relative to the surface so it stays cheap.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum SizeSpec {
    /// `n`, `m` counts (0 and above 5000 are invalid).
    Counts(usize, usize),
    /// An edge length of this many extents.
    Relative(f64),
    /// An absolute edge length (most invalid: 0, negative, NaN, infinite).
    Absolute(f64),
}

/// Every option of [`GridOptions`] that the targets vary, and the trims and anchors.
#[derive(Debug, Clone, PartialEq)]
pub struct OptionSpec {
    /// Grid size.
    pub size: SizeSpec,
    /// Pattern index 0..4 (M1..M4).
    pub pattern: usize,
    /// Topology index 0..4 (auto, patch, ring, three-sided).
    pub topology: usize,
    /// Phase: 0 auto, 1 rising, 2 falling.
    pub phase: usize,
    /// Line pair: 0 auto, 1 first, 2 second.
    pub line_pair: usize,
    /// Straight initial lines.
    pub straight: bool,
    /// `ρ`.
    pub rho: f64,
    /// Size control.
    pub size_control: bool,
    /// Given corners (vertex indices, taken modulo the vertex count plus 2).
    pub corners: Option<[u32; 4]>,
    /// Iteration limits of node adjustment and relaxation.
    pub iterations: (usize, usize),
    /// Relaxation tolerance.
    pub tolerance: f64,
    /// Factor on every spring coefficient, and `f_g`.
    pub coefficients: (f64, f64),
    /// `ring_grid_edge`.
    pub ring_grid_edge: f64,
    /// Trim loops.
    pub trims: Vec<TrimSpec>,
    /// Anchors at `(u, v)`, lifted off the surface by the second value (extents).
    pub anchors: Vec<((f64, f64), f64)>,
    /// Strictness of surface, curves, points.
    pub strict: [bool; 3],
}

/// Doubles that break things: NaN, infinities, zero, negative, subnormal, huge.
pub fn bad_f64() -> impl Strategy<Value = f64> {
    prop::sample::select(vec![
        f64::NAN,
        f64::INFINITY,
        f64::NEG_INFINITY,
        0.0,
        -0.0,
        -1.0,
        f64::MIN_POSITIVE,
        5e-324,
        1e-300,
        f64::MAX,
        -f64::MAX,
    ])
}

impl OptionSpec {
    /// A strategy, mostly valid options with a share of invalid ones.
    pub fn strategy() -> impl Strategy<Value = Self> {
        let size = prop_oneof![
            4 => (1usize..9, 1usize..9).prop_map(|(n, m)| SizeSpec::Counts(n, m)),
            1 => prop::sample::select(vec![(0, 3), (3, 0), (5001, 2), (2, usize::MAX)])
                .prop_map(|(n, m)| SizeSpec::Counts(n, m)),
            3 => prop_oneof![0.06f64..0.6, 0.6f64..3.0, Just(1e9)].prop_map(SizeSpec::Relative),
            1 => bad_f64()
                .prop_filter("cheap", |x| !(x.is_finite() && *x > 0.0))
                .prop_map(SizeSpec::Absolute),
        ];
        let rho = prop_oneof![
            6 => Just(0.1),
            3 => 0.03f64..0.2,
            1 => prop::sample::select(vec![0.0, 0.2, 0.5, -0.1, f64::NAN, f64::INFINITY]),
        ];
        let corners = prop_oneof![
            4 => Just(None),
            1 => prop::array::uniform4(0u32..200).prop_map(Some),
        ];
        let iterations = (
            prop_oneof![3 => 1usize..20, 1 => Just(0usize)],
            prop_oneof![3 => 1usize..30, 1 => Just(0usize)],
        );
        let coefficients = (
            prop_oneof![6 => Just(1.0), 2 => 0.1f64..10.0, 1 => bad_f64()],
            prop_oneof![6 => Just(0.8), 2 => 0.1f64..1.5, 1 => bad_f64()],
        );
        let trims = prop_oneof![
            4 => Just(Vec::new()),
            2 => prop::collection::vec(TrimSpec::strategy(), 1..3),
        ];
        let anchors = prop_oneof![
            5 => Just(Vec::new()),
            1 => prop::collection::vec(
                ((0.0f64..1.0, 0.0f64..1.0), prop_oneof![4 => Just(0.0), 1 => 0.0f64..3.0]),
                1..4,
            ),
        ];
        (
            (size, 0usize..4, prop_oneof![6 => Just(0usize), 1 => 0usize..4], 0usize..3, 0usize..3),
            (any::<bool>(), rho, prop::bool::weighted(0.3), corners, iterations),
            (
                prop_oneof![4 => Just(1e-4), 1 => prop::sample::select(vec![0.0, 1e-12, 0.5, 10.0])],
                coefficients,
                prop_oneof![4 => Just(0.05), 1 => 0.0f64..1.0],
                trims,
                anchors,
                prop_oneof![6 => Just([true; 3]), 1 => prop::array::uniform3(any::<bool>())],
            ),
        )
            .prop_map(
                |(
                    (size, pattern, topology, phase, line_pair),
                    (straight, rho, size_control, corners, iterations),
                    (tolerance, coefficients, ring_grid_edge, trims, anchors, strict),
                )| Self {
                    size,
                    pattern,
                    topology,
                    phase,
                    line_pair,
                    straight,
                    rho,
                    size_control,
                    corners,
                    iterations,
                    tolerance,
                    coefficients,
                    ring_grid_edge,
                    trims,
                    anchors,
                    strict,
                },
            )
    }

    /// The grid size for a surface of `extent`.
    pub fn grid_size(&self, extent: f64) -> GridSize {
        match self.size {
            SizeSpec::Counts(n, m) => GridSize::Counts { n, m },
            SizeSpec::Relative(f) => GridSize::EdgeLength(f * extent),
            SizeSpec::Absolute(x) => GridSize::EdgeLength(x),
        }
    }

    /// The options for `spec`'s surface with `vertices` vertices.
    pub fn grid_options(&self, spec: &MeshSpec, vertices: usize) -> GridOptions {
        let mut o = GridOptions::DEFAULT
            .with_size(self.grid_size(spec.extent()))
            .with_pattern([Pattern::M1, Pattern::M2, Pattern::M3, Pattern::M4][self.pattern])
            .with_topology(
                [
                    Topology::Auto,
                    Topology::Patch,
                    Topology::Ring,
                    Topology::ThreeSided,
                ][self.topology],
            )
            .with_size_control(self.size_control);
        o.phase = [
            None,
            Some(DiagonalPhase::Rising),
            Some(DiagonalPhase::Falling),
        ][self.phase];
        o.line_pair = [None, Some(LinePair::First), Some(LinePair::Second)][self.line_pair];
        o.lines = if self.straight {
            LineShape::Straight
        } else {
            LineShape::Blended
        };
        o.rho = self.rho;
        if let Some(c) = self.corners {
            let n = vertices as u32 + 2;
            o.corners = CornerSpec::Vertices(c.map(|v| v % n));
        }
        o.ring_grid_edge = self.ring_grid_edge;
        for (r, it) in [
            (&mut o.node_adjustment, self.iterations.0),
            (&mut o.relaxation, self.iterations.1),
        ] {
            r.max_iterations = it;
            r.tolerance = self.tolerance;
            let (k, f_g) = self.coefficients;
            let c = &mut r.coefficients;
            for x in [
                &mut c.k_g,
                &mut c.k_f,
                &mut c.k_v,
                &mut c.k_s,
                &mut c.k_c,
                &mut c.k_p,
                &mut c.drag,
            ] {
                *x *= k;
            }
            c.f_g = f_g;
            r.strict.surface = self.strict[0];
            r.strict.curves = self.strict[1];
            r.strict.points = self.strict[2];
        }
        o
    }

    /// The trims and anchors on `spec`'s surface.
    pub fn inputs(&self, spec: &MeshSpec) -> GridInputs {
        let extent = spec.extent();
        GridInputs {
            trims: self.trims.iter().map(|t| t.trim(spec)).collect(),
            anchors: self
                .anchors
                .iter()
                .map(|&((u, v), lift)| Anchor {
                    point: spec.point(u, v) + DVec3::Z * lift * extent,
                    node: None,
                })
                .collect(),
            tolerance: None,
        }
    }
}
