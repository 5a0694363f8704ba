//! The C ABI targets: `sg_surface_new`, `sg_generate_with` and `sg_filter` called from Rust
//! with structured-random arguments, and the invariants every call must keep.
//!
//! Every argument stays inside the C contract — a pointer always has at least as much
//! memory behind it as its count says — so whatever goes wrong is the library's fault: a
//! count smaller than the buffer, a count whose product overflows (checked before any read),
//! a NULL pointer with or without a count, NaN, infinite and subnormal values, unknown enum
//! values and progress callbacks that cancel.

use std::ffi::c_void;
use std::ptr::{NonNull, null, null_mut};

use proptest::prelude::*;
use proptest::sample::Index;
use sg_ffi as ffi;
use springgrid::DVec3;

use crate::meshes::{MeshSpec, OptionSpec, bad_f64};

/// `SG_OK`.
pub const SG_OK: u32 = 0;
/// `SG_CANCELLED`.
pub const SG_CANCELLED: u32 = 5;
/// `SG_PANIC`.
pub const SG_PANIC: u32 = 7;
/// Not a status: the call was not made.
pub const NOT_CALLED: u32 = u32::MAX;

/// What went wrong in one call, in words a regression test can assert on.
pub type Verdict = Result<u32, String>;

/// The calling thread's last error message.
pub fn last_error() -> String {
    let mut needed = 0usize;
    let _ = ffi::sg_last_error_message(null_mut(), 0, &mut needed);
    let mut buf = vec![0u8; needed.max(1)];
    let _ = ffi::sg_last_error_message(buf.as_mut_ptr().cast(), buf.len(), &mut needed);
    let end = buf.iter().position(|&b| b == 0).unwrap_or(buf.len());
    String::from_utf8_lossy(&buf[..end]).into_owned()
}

/// A non-NULL pointer the library must leave alone on error (never dereferenced).
fn sentinel<T>() -> *mut T {
    NonNull::dangling().as_ptr()
}

/// Checks a call's status and out-parameter: no `SG_PANIC`; `SG_OK` with a fresh handle;
/// any other status with the sentinel untouched and a message. Returns the status.
fn check_status<T>(call: &str, status: u32, out: *mut T, out_given: bool) -> Verdict {
    if status == SG_PANIC {
        return Err(format!("{call}: SG_PANIC: {}", last_error()));
    }
    if status > SG_PANIC {
        return Err(format!("{call}: unknown status {status}"));
    }
    if !out_given {
        return Ok(status);
    }
    if status == SG_OK {
        if out.is_null() || out == sentinel() {
            return Err(format!("{call}: SG_OK without a result"));
        }
    } else {
        if out != sentinel() {
            return Err(format!("{call}: status {status} but *out was written"));
        }
        if last_error().is_empty() {
            return Err(format!("{call}: status {status} with an empty message"));
        }
    }
    Ok(status)
}

/// Flattens points into `x y z` doubles.
fn flat(points: &[DVec3]) -> Vec<f64> {
    points.iter().flat_map(|p| p.to_array()).collect()
}

/// A change to `sg_surface_new`'s arrays or arguments.
#[derive(Debug, Clone)]
pub enum SurfaceFault {
    /// A coordinate set to a bad double.
    Coordinate(Index, f64),
    /// A triangle index set to a value (often out of range).
    VertexIndex(Index, u32),
    /// A triangle's corners reversed (inconsistent orientation).
    Flip(Index),
    /// A triangle repeated.
    Repeat(Index),
    /// `vertex_count` below the array's (some triangles then name missing vertices).
    FewerVertices(Index),
    /// `triangle_count` below the array's.
    FewerTriangles(Index),
    /// `vertex_count` whose `3 *` overflows.
    HugeVertexCount(usize),
    /// `triangle_count` whose `3 *` overflows.
    HugeTriangleCount(usize),
    /// NULL `positions`.
    NullPositions,
    /// NULL `triangles`.
    NullTriangles,
    /// NULL `out`.
    NullOut,
}

fn huge() -> impl Strategy<Value = usize> {
    prop::sample::select(vec![
        usize::MAX,
        usize::MAX / 2,
        usize::MAX / 3 + 1,
        isize::MAX as usize / 8,
        isize::MAX as usize,
    ])
}

impl SurfaceFault {
    /// A strategy for one fault.
    pub fn strategy() -> impl Strategy<Value = Self> {
        prop_oneof![
            3 => (any::<Index>(), bad_f64()).prop_map(|(i, x)| Self::Coordinate(i, x)),
            2 => (any::<Index>(), prop_oneof![0u32..400, Just(u32::MAX), Just(u32::MAX - 1)])
                .prop_map(|(i, v)| Self::VertexIndex(i, v)),
            1 => any::<Index>().prop_map(Self::Flip),
            1 => any::<Index>().prop_map(Self::Repeat),
            1 => any::<Index>().prop_map(Self::FewerVertices),
            1 => any::<Index>().prop_map(Self::FewerTriangles),
            1 => huge().prop_map(Self::HugeVertexCount),
            1 => huge().prop_map(Self::HugeTriangleCount),
            1 => Just(Self::NullPositions),
            1 => Just(Self::NullTriangles),
            1 => Just(Self::NullOut),
        ]
    }
}

/// The arguments of one `sg_surface_new` call, owned.
#[derive(Debug)]
struct SurfaceArgs {
    positions: Vec<f64>,
    triangles: Vec<u32>,
    vertex_count: usize,
    triangle_count: usize,
    null_positions: bool,
    null_triangles: bool,
    null_out: bool,
}

impl SurfaceArgs {
    fn new(spec: &MeshSpec, faults: &[SurfaceFault]) -> Self {
        let (p, t) = spec.arrays();
        let mut a = Self {
            positions: flat(&p),
            triangles: t.iter().flatten().copied().collect(),
            vertex_count: p.len(),
            triangle_count: t.len(),
            null_positions: false,
            null_triangles: false,
            null_out: false,
        };
        for f in faults {
            let (np, nt) = (a.positions.len(), a.triangles.len() / 3);
            match f {
                SurfaceFault::Coordinate(i, x) if np > 0 => a.positions[i.index(np)] = *x,
                SurfaceFault::VertexIndex(i, v) if nt > 0 => a.triangles[i.index(3 * nt)] = *v,
                SurfaceFault::Flip(i) if nt > 0 => a.triangles[3 * i.index(nt)..][..3].reverse(),
                SurfaceFault::Repeat(i) if nt > 0 => {
                    let k = 3 * i.index(nt);
                    let tri: Vec<u32> = a.triangles[k..k + 3].to_vec();
                    a.triangles.extend(tri);
                    a.triangle_count += 1;
                }
                SurfaceFault::FewerVertices(i) => {
                    a.vertex_count = i.index(a.vertex_count.min(np / 3) + 1);
                }
                SurfaceFault::FewerTriangles(i) => {
                    a.triangle_count = i.index(a.triangle_count.min(nt) + 1);
                }
                SurfaceFault::HugeVertexCount(n) => a.vertex_count = *n,
                SurfaceFault::HugeTriangleCount(n) => a.triangle_count = *n,
                SurfaceFault::NullPositions => a.null_positions = true,
                SurfaceFault::NullTriangles => a.null_triangles = true,
                SurfaceFault::NullOut => a.null_out = true,
                _ => {}
            }
        }
        a
    }

    /// Whether every count is within its array or overflows (and so is refused unread).
    fn in_contract(&self) -> bool {
        let fits = |count: usize, len: usize| {
            count
                .checked_mul(3)
                .is_none_or(|n| n <= len || n > isize::MAX as usize / 8)
        };
        fits(self.vertex_count, self.positions.len())
            && fits(self.triangle_count, self.triangles.len())
    }

    /// Calls `sg_surface_new`; on `SG_OK` the new handle.
    fn call(&self) -> Result<Option<*mut ffi::sg_surface>, String> {
        assert!(self.in_contract(), "a fuzz input out of the C contract");
        let mut out: *mut ffi::sg_surface = sentinel();
        let out_ptr: *mut *mut ffi::sg_surface = if self.null_out { null_mut() } else { &mut out };
        let status = ffi::sg_surface_new(
            if self.null_positions {
                null()
            } else {
                self.positions.as_ptr()
            },
            self.vertex_count,
            if self.null_triangles {
                null()
            } else {
                self.triangles.as_ptr()
            },
            self.triangle_count,
            out_ptr,
        ) as u32;
        let status = check_status("sg_surface_new", status, out, !self.null_out)?;
        Ok((status == SG_OK && !self.null_out).then_some(out))
    }
}

/// Enum fields of `sg_generate_options` and the inputs, set to any value.
#[derive(Debug, Clone, Copy)]
pub enum EnumField {
    /// `size`.
    Size,
    /// `pattern`.
    Pattern,
    /// `phase`.
    Phase,
    /// `line_pair`.
    LinePair,
    /// `lines`.
    Lines,
    /// `topology`.
    Topology,
    /// A trim kind.
    TrimKind,
}

/// How a progress callback behaves.
#[derive(Debug, Clone, Copy)]
pub enum Progress {
    /// NULL.
    None,
    /// Always goes on.
    Continue,
    /// Cancels at its `k`-th call.
    CancelAt(u32),
}

thread_local! {
    static CALLS: std::cell::Cell<u32> = const { std::cell::Cell::new(0) };
    static CANCEL_AT: std::cell::Cell<u32> = const { std::cell::Cell::new(u32::MAX) };
}

extern "C" fn progress_callback(
    _user_data: *mut c_void,
    _stage: u32,
    _iteration: usize,
    residual: f64,
) -> bool {
    let k = CALLS.with(|c| {
        c.set(c.get() + 1);
        c.get()
    });
    // The residual is a finite, non-negative number (0 at a stage start), or the
    // callback is being lied to; a NaN here is reported by the campaign counters.
    let _ = residual;
    k < CANCEL_AT.with(|c| c.get())
}

impl Progress {
    fn strategy() -> impl Strategy<Value = Self> {
        prop_oneof![
            4 => Just(Self::None),
            2 => Just(Self::Continue),
            1 => (1u32..200).prop_map(Self::CancelAt),
        ]
    }

    fn install(self) -> ffi::sg_progress_fn {
        CALLS.with(|c| c.set(0));
        match self {
            Self::None => None,
            Self::Continue => {
                CANCEL_AT.with(|c| c.set(u32::MAX));
                Some(progress_callback)
            }
            Self::CancelAt(k) => {
                CANCEL_AT.with(|c| c.set(k));
                Some(progress_callback)
            }
        }
    }
}

/// One `sg_surface_new` call and, if it succeeds, one `sg_generate_with` call on its surface.
#[derive(Debug, Clone)]
pub struct GenerateCase {
    /// The surface.
    pub mesh: MeshSpec,
    /// Faults in `sg_surface_new`'s arguments.
    pub surface_faults: Vec<SurfaceFault>,
    /// The grid options, trims and anchors.
    pub options: OptionSpec,
    /// Enum fields set to raw values.
    pub enums: Vec<(EnumField, u32)>,
    /// NULL options (the defaults: 20 x 20, so only on surfaces of few triangles).
    pub null_options: bool,
    /// NULL inputs.
    pub null_inputs: bool,
    /// Faults in the inputs: a loop size changed by this (wrapping), a NULL array.
    pub input_faults: (Option<(Index, u32)>, bool, bool),
    /// The inputs' tolerance.
    pub tolerance: f64,
    /// Anchor node rows and columns (or `SG_NO_NODE`), if given.
    pub anchor_nodes: Option<Vec<u32>>,
    /// The progress callback.
    pub progress: Progress,
    /// NULL `out` for `sg_generate_with`.
    pub null_out: bool,
}

impl GenerateCase {
    /// A strategy for cases: mostly valid surfaces, a share of faults everywhere.
    pub fn strategy() -> impl Strategy<Value = Self> {
        let enums = prop_oneof![
            6 => Just(Vec::new()),
            1 => prop::collection::vec(
                (
                    prop::sample::select(vec![
                        EnumField::Size,
                        EnumField::Pattern,
                        EnumField::Phase,
                        EnumField::LinePair,
                        EnumField::Lines,
                        EnumField::Topology,
                        EnumField::TrimKind,
                    ]),
                    prop_oneof![0u32..6, Just(u32::MAX), Just(0x8000_0000)],
                ),
                1..3,
            ),
        ];
        (
            MeshSpec::strategy(),
            prop_oneof![6 => Just(Vec::new()), 1 => prop::collection::vec(SurfaceFault::strategy(), 1..3)],
            OptionSpec::strategy(),
            enums,
            (prop::bool::weighted(0.05), prop::bool::weighted(0.1)),
            (
                prop_oneof![8 => Just(None), 1 => (any::<Index>(), any::<u32>()).prop_map(Some)],
                prop::bool::weighted(0.05),
                prop::bool::weighted(0.05),
            ),
            prop_oneof![6 => Just(0.0), 1 => 0.0f64..1.0, 1 => bad_f64()],
            prop_oneof![
                4 => Just(None),
                1 => prop::collection::vec(prop_oneof![0u32..12, Just(u32::MAX)], 0..8).prop_map(Some)
            ],
            Progress::strategy(),
            prop::bool::weighted(0.03),
        )
            .prop_map(
                |(
                    mesh,
                    surface_faults,
                    options,
                    enums,
                    (null_options, null_inputs),
                    input_faults,
                    tolerance,
                    anchor_nodes,
                    progress,
                    null_out,
                )| Self {
                    mesh,
                    surface_faults,
                    options,
                    enums,
                    null_options,
                    null_inputs,
                    input_faults,
                    tolerance,
                    anchor_nodes,
                    progress,
                    null_out,
                },
            )
    }

    /// The C options from the Rust ones, with the raw enum values applied.
    fn c_options(&self, vertices: usize) -> ffi::sg_generate_options {
        let o = self.options.grid_options(&self.mesh, vertices);
        let mut c = ffi::sg_generate_options_default();
        match o.size {
            springgrid::GridSize::Counts { n, m } => {
                c.size = ffi::SG_SIZE_COUNTS;
                c.n = n;
                c.m = m;
            }
            springgrid::GridSize::EdgeLength(l) => {
                c.size = ffi::SG_SIZE_EDGE_LENGTH;
                c.edge_length = l;
            }
        }
        c.pattern = self.options.pattern as u32 + 1;
        c.topology = self.options.topology as u32;
        c.phase = self.options.phase as u32;
        c.line_pair = self.options.line_pair as u32;
        c.lines = if self.options.straight {
            ffi::SG_LINES_STRAIGHT
        } else {
            ffi::SG_LINES_BLENDED
        };
        c.rho = o.rho;
        c.size_control = o.size_control == springgrid::SizeControl::On;
        if let springgrid::CornerSpec::Vertices(v) = o.corners {
            c.corners.given = true;
            c.corners.vertices = v;
        }
        c.ring_grid_edge = o.ring_grid_edge;
        for (dst, src) in [
            (&mut c.node_adjustment, o.node_adjustment),
            (&mut c.relaxation, o.relaxation),
        ] {
            dst.max_iterations = src.max_iterations;
            dst.tolerance = src.tolerance;
            let k = &src.coefficients;
            dst.coefficients.k_g = k.k_g;
            dst.coefficients.k_f = k.k_f;
            dst.coefficients.k_v = k.k_v;
            dst.coefficients.k_s = k.k_s;
            dst.coefficients.k_c = k.k_c;
            dst.coefficients.k_p = k.k_p;
            dst.coefficients.drag = k.drag;
            dst.coefficients.f_g = k.f_g;
            dst.strict.surface = src.strict.surface;
            dst.strict.curves = src.strict.curves;
            dst.strict.points = src.strict.points;
        }
        for &(field, v) in &self.enums {
            match field {
                EnumField::Size => c.size = v,
                EnumField::Pattern => c.pattern = v,
                EnumField::Phase => c.phase = v,
                EnumField::LinePair => c.line_pair = v,
                EnumField::Lines => c.lines = v,
                EnumField::Topology => c.topology = v,
                EnumField::TrimKind => {}
            }
        }
        c
    }

    /// Runs the case. `Ok(status)` of the last call made, or the broken invariant.
    /// [`NOT_CALLED`] when `sg_surface_new` refused (rightly) and `sg_generate_with` was not called.
    pub fn run(&self) -> Verdict {
        let args = SurfaceArgs::new(&self.mesh, &self.surface_faults);
        let Some(surface) = args.call()? else {
            return Ok(NOT_CALLED);
        };
        let r = self.generate(surface, args.vertex_count);
        ffi::sg_surface_free(surface);
        r
    }

    fn generate(&self, surface: *mut ffi::sg_surface, vertices: usize) -> Verdict {
        // The defaults ask for a 20 x 20 grid: cheap only on the smallest surfaces.
        let null_options = self.null_options && vertices <= 40;
        let options = self.c_options(vertices);
        let inputs = self.options.inputs(&self.mesh);
        // Trim arrays.
        let trim_points: Vec<f64> = inputs.trims.iter().flat_map(|t| flat(&t.points)).collect();
        let mut sizes: Vec<u32> = inputs.trims.iter().map(|t| t.points.len() as u32).collect();
        let mut kinds: Vec<u32> = inputs
            .trims
            .iter()
            .map(|t| match t.kind {
                springgrid::TrimKind::Hole => ffi::SG_TRIM_HOLE,
                springgrid::TrimKind::Outline => ffi::SG_TRIM_OUTLINE,
            })
            .collect();
        for &(field, v) in &self.enums {
            if let (EnumField::TrimKind, Some(k)) = (field, kinds.first_mut()) {
                *k = v;
            }
        }
        if let (Some((i, d)), false) = (self.input_faults.0, sizes.is_empty()) {
            let k = i.index(sizes.len());
            sizes[k] = sizes[k].wrapping_add(d);
        }
        let anchor_points: Vec<f64> = inputs
            .anchors
            .iter()
            .flat_map(|a| a.point.to_array())
            .collect();
        let anchor_nodes: Option<Vec<u32>> = self.anchor_nodes.as_ref().map(|v| {
            let mut v = v.clone();
            v.resize(2 * inputs.anchors.len(), u32::MAX);
            v
        });
        let mut c_inputs = ffi::sg_grid_inputs_default();
        if !inputs.trims.is_empty() {
            c_inputs.trim_points = trim_points.as_ptr();
            c_inputs.trim_point_count = trim_points.len() / 3;
            c_inputs.trim_loop_sizes = if self.input_faults.1 {
                null()
            } else {
                sizes.as_ptr()
            };
            c_inputs.trim_kinds = kinds.as_ptr();
            c_inputs.trim_loop_count = sizes.len();
        }
        if !inputs.anchors.is_empty() {
            c_inputs.anchor_points = if self.input_faults.2 {
                null()
            } else {
                anchor_points.as_ptr()
            };
            c_inputs.anchor_count = inputs.anchors.len();
            if let Some(n) = &anchor_nodes {
                c_inputs.anchor_nodes = n.as_ptr();
            }
        }
        c_inputs.tolerance = self.tolerance;

        let progress = self.progress.install();
        let mut out: *mut ffi::sg_grid_result = sentinel();
        let status = ffi::sg_generate_with(
            surface,
            if null_options { null() } else { &options },
            if self.null_inputs { null() } else { &c_inputs },
            progress,
            null_mut(),
            if self.null_out { null_mut() } else { &mut out },
        ) as u32;
        let status = check_status("sg_generate_with", status, out, !self.null_out)?;
        if let (Progress::CancelAt(k), SG_OK) = (self.progress, status) {
            let calls = CALLS.with(|c| c.get());
            if calls >= k {
                return Err(format!("SG_OK after the callback cancelled at call {k}"));
            }
        }
        if status != SG_OK || self.null_out {
            return Ok(status);
        }
        let r = check_result(out);
        ffi::sg_grid_result_free(out);
        r.map(|()| status)
    }
}

/// Copies a result's nodes and summary out; every coordinate and statistic must be finite.
fn check_result(result: *mut ffi::sg_grid_result) -> Result<(), String> {
    let mut needed = 0usize;
    let s = ffi::sg_grid_result_nodes(result, null_mut(), 0, &mut needed) as u32;
    if s != SG_OK && s != 4 {
        return Err(format!("sg_grid_result_nodes (size): status {s}"));
    }
    let mut nodes = vec![0f64; needed];
    let s = ffi::sg_grid_result_nodes(result, nodes.as_mut_ptr(), nodes.len(), &mut needed) as u32;
    if s != SG_OK {
        return Err(format!("sg_grid_result_nodes: status {s}"));
    }
    if nodes.is_empty() {
        return Err("SG_OK with no nodes".into());
    }
    if let Some(i) = nodes.iter().position(|x| !x.is_finite()) {
        let bad = nodes.iter().filter(|x| !x.is_finite()).count();
        return Err(format!(
            "SG_OK with a non-finite coordinate: node {} ({bad} of {} values)",
            i / 3,
            nodes.len()
        ));
    }
    Ok(())
}

/// One `sg_grid_new` + `sg_filter` call on a lattice in the parameter plane.
#[derive(Debug, Clone)]
pub struct FilterCase {
    /// Lattice rows and columns of nodes.
    pub size: (usize, usize),
    /// Quads (else triangles).
    pub quads: bool,
    /// Scale of the plane.
    pub scale: f64,
    /// Loops: centre and radii, in lattice units of `[0, 1]²`.
    pub loops: Vec<((f64, f64), Vec<f64>)>,
    /// Per loop kind (raw; NULL when `None`).
    pub kinds: Option<Vec<u32>>,
    /// `period` (0 for none, or a bad value).
    pub period: f64,
    /// Options: NULL, or thresholds `remove_at_most, keep_above, triangle_keep_above,
    /// ear_keep_above` and the two flags.
    pub options: Option<([f64; 4], bool, bool)>,
    /// A bad `node_uv` value at an index.
    pub bad_uv: Option<(Index, f64)>,
    /// `node_count` off by this (wrapping; 0 is right).
    pub node_count_delta: usize,
    /// A loop size changed by this (wrapping).
    pub size_delta: Option<(Index, u32)>,
    /// `loop_point_count` smaller by this much.
    pub fewer_points: usize,
    /// NULL `grid`, `node_uv`, `loop_points`, `loop_sizes`, `out`.
    pub nulls: [bool; 5],
}

impl FilterCase {
    /// A strategy for filter calls.
    pub fn strategy() -> impl Strategy<Value = Self> {
        let threshold = prop_oneof![6 => 0.0f64..4.0, 1 => bad_f64()];
        (
            ((2usize..10, 2usize..10), any::<bool>(), prop_oneof![4 => Just(1.0), 1 => (-80.0f64..300.0).prop_map(|e| 10f64.powf(e))]),
            prop::collection::vec(
                ((-0.2f64..1.2, -0.2f64..1.2), prop_oneof![
                    3 => (0.05f64..0.8, 3usize..12).prop_map(|(r, n)| vec![r; n]),
                    1 => prop::collection::vec(0.0f64..1.0, 0..8),
                ]),
                0..3,
            ),
            prop_oneof![4 => Just(None), 1 => prop::collection::vec(prop_oneof![0u32..2, Just(2u32), Just(u32::MAX)], 0..4).prop_map(Some)],
            prop_oneof![6 => Just(0.0), 1 => 0.0f64..3.0, 1 => bad_f64()],
            prop_oneof![3 => Just(None), 2 => ([threshold.clone(), threshold.clone(), threshold.clone(), threshold], any::<bool>(), any::<bool>()).prop_map(Some)],
            (
                prop_oneof![8 => Just(None), 1 => (any::<Index>(), bad_f64()).prop_map(Some)],
                prop_oneof![8 => Just(0usize), 1 => prop::sample::select(vec![1, usize::MAX, usize::MAX / 2 + 1, 3])],
                prop_oneof![8 => Just(None), 1 => (any::<Index>(), any::<u32>()).prop_map(Some)],
                prop_oneof![8 => Just(0usize), 1 => 1usize..4],
                prop_oneof![10 => Just([false; 5]), 1 => prop::array::uniform5(prop::bool::weighted(0.3))],
            ),
        )
            .prop_map(
                |((size, quads, scale), loops, kinds, period, options, (bad_uv, node_count_delta, size_delta, fewer_points, nulls))| Self {
                    size,
                    quads,
                    scale,
                    loops,
                    kinds,
                    period,
                    options,
                    bad_uv,
                    node_count_delta,
                    size_delta,
                    fewer_points,
                    nulls,
                },
            )
    }

    /// Runs the case. `Ok(status)` of `sg_filter`, or the broken invariant.
    pub fn run(&self) -> Verdict {
        let (rows, cols) = self.size;
        let s = self.scale;
        let mut nodes = Vec::new();
        let mut uv = Vec::new();
        for r in 0..rows {
            for c in 0..cols {
                let (u, v) = (c as f64 / (cols - 1) as f64, r as f64 / (rows - 1) as f64);
                nodes.extend([u * s, v * s, 0.1 * u * v * s]);
                uv.extend([u * s, v * s]);
            }
        }
        let p = |r: usize, c: usize| (r * cols + c) as u32;
        let mut cells = Vec::new();
        for r in 0..rows - 1 {
            for c in 0..cols - 1 {
                let (a, b, cc, d) = (p(r, c), p(r, c + 1), p(r + 1, c + 1), p(r + 1, c));
                if self.quads {
                    cells.extend([a, b, cc, d]);
                } else {
                    cells.extend([a, b, cc, u32::MAX, a, cc, d, u32::MAX]);
                }
            }
        }
        let mut grid: *mut ffi::sg_grid = sentinel();
        let status = ffi::sg_grid_new(
            nodes.as_ptr(),
            rows * cols,
            cells.as_ptr(),
            cells.len() / 4,
            null(),
            0,
            &mut grid,
        ) as u32;
        if check_status("sg_grid_new", status, grid, true)? != SG_OK {
            return Err(format!("sg_grid_new refused a lattice: {}", last_error()));
        }
        let r = self.filter(grid, &mut uv);
        ffi::sg_grid_free(grid);
        r
    }

    fn filter(&self, grid: *mut ffi::sg_grid, uv: &mut [f64]) -> Verdict {
        if let Some((i, x)) = self.bad_uv {
            uv[i.index(uv.len())] = x;
        }
        let s = self.scale;
        let mut points = Vec::new();
        let mut sizes = Vec::new();
        for ((cu, cv), radii) in &self.loops {
            let n = radii.len();
            for (k, r) in radii.iter().enumerate() {
                let t = std::f64::consts::TAU * k as f64 / n as f64;
                points.extend([(cu + r * t.cos()) * s, (cv + r * t.sin()) * s]);
            }
            sizes.push(n as u32);
        }
        if let (Some((i, d)), false) = (self.size_delta, sizes.is_empty()) {
            let k = i.index(sizes.len());
            sizes[k] = sizes[k].wrapping_add(d);
        }
        let kinds: Option<Vec<u32>> = self.kinds.as_ref().map(|k| {
            let mut k = k.clone();
            k.resize(sizes.len(), ffi::SG_TRIM_HOLE);
            k
        });
        let point_count = (points.len() / 2).saturating_sub(self.fewer_points);
        let options = self.options.map(|(t, ears, corners)| {
            let mut o = ffi::sg_filter_options_default();
            o.remove_at_most = t[0];
            o.keep_above = t[1];
            o.triangle_keep_above = t[2];
            o.ear_keep_above = t[3];
            o.remove_ears = ears;
            o.cut_corners = corners;
            o
        });
        let node_count = (uv.len() / 2).wrapping_add(self.node_count_delta);
        // A node_count above the array is only in contract because it is refused unread: it
        // must differ from the grid's count, which the call checks first.
        let [null_grid, null_uv, null_points, null_sizes, null_out] = self.nulls;
        let mut out: *mut ffi::sg_filter_result = sentinel();
        let status = ffi::sg_filter(
            if null_grid { null() } else { grid },
            if null_uv { null() } else { uv.as_ptr() },
            node_count,
            if null_points || points.is_empty() {
                null()
            } else {
                points.as_ptr()
            },
            point_count,
            if null_sizes || sizes.is_empty() {
                null()
            } else {
                sizes.as_ptr()
            },
            kinds.as_ref().map_or(null(), |k| k.as_ptr()),
            sizes.len(),
            self.period,
            options.as_ref().map_or(null(), |o| o as *const _),
            if null_out { null_mut() } else { &mut out },
        ) as u32;
        let status = check_status("sg_filter", status, out, !null_out)?;
        if status != SG_OK || null_out {
            return Ok(status);
        }
        let mut g: *mut ffi::sg_grid = sentinel();
        let s = ffi::sg_filter_result_grid(out, &mut g) as u32;
        ffi::sg_filter_result_free(out);
        if s != SG_OK {
            return Err(format!("sg_filter_result_grid: status {s}"));
        }
        let mut needed = 0usize;
        let _ = ffi::sg_grid_nodes(g, null_mut(), 0, &mut needed);
        let mut nodes = vec![0f64; needed];
        let s = ffi::sg_grid_nodes(g, nodes.as_mut_ptr(), nodes.len(), &mut needed) as u32;
        let cells = ffi::sg_grid_cell_count(g);
        ffi::sg_grid_free(g);
        if s != SG_OK {
            return Err(format!("sg_grid_nodes: status {s}"));
        }
        if cells == 0 {
            return Err("sg_filter: SG_OK with no cell left".into());
        }
        if nodes.iter().any(|x| !x.is_finite()) {
            return Err("sg_filter: SG_OK with a non-finite node".into());
        }
        Ok(status)
    }
}
