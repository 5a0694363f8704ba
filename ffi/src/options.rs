//! The options of every stage as `#[repr(C)]` structs, their `sg_*_options_default()`
//! functions (built from the Rust `DEFAULT` constants, so they cannot drift), and the checked
//! conversions to the Rust options.
//!
//! Conversions to the Rust options end in `..DEFAULT` even where every field is set today, so
//! a field added to a stage's options keeps its Rust default until the C ABI exposes it.
#![allow(clippy::needless_update)]

use springgrid::{
    ConnectOptions, CornerSpec, DiagonalPhase, FilterOptions, GridOptions, GridSize,
    InitialGridOptions, LinePair, LineShape, LscmOptions, Pattern, RelaxOptions,
    SpringCoefficients, Strictness, Topology, relaxation::Solver,
};

use std::mem::offset_of;

use crate::boundary::{Error, Result, ffi_boundary};
use crate::ptr::InputStruct;

/// Pattern M1: quads along the grid lines.
pub const SG_PATTERN_M1: u32 = 1;
/// Pattern M2: quads along the diagonals (a diagrid).
pub const SG_PATTERN_M2: u32 = 2;
/// Pattern M3: triangles, one diagonal direction everywhere.
pub const SG_PATTERN_M3: u32 = 3;
/// Pattern M4: triangles, diagonals alternating from row to row (the default).
pub const SG_PATTERN_M4: u32 = 4;

/// Diagonal phase chosen by the pipeline (only in `sg_generate_options`): split the more
/// obtuse corner at each end of the rows (M2: split the corners over 90 degrees).
pub const SG_PHASE_AUTO: u32 = 0;
/// Row 0 has diagonals `(r,c)-(r+1,c+1)` ("/"); in M2 the diagrid keeps the nodes with
/// `r + c` even.
pub const SG_PHASE_RISING: u32 = 1;
/// Row 0 has diagonals `(r,c+1)-(r+1,c)` ("\"); in M2 the diagrid keeps the nodes with
/// `r + c` odd.
pub const SG_PHASE_FALLING: u32 = 2;

/// Divided pair of sides chosen by the pipeline (only in `sg_generate_options`): the longer pair.
pub const SG_LINE_PAIR_AUTO: u32 = 0;
/// Sides 0 and 2 (corner 0 to 1, corner 3 to 2) are divided into `n + 1`.
pub const SG_LINE_PAIR_FIRST: u32 = 1;
/// Sides 1 and 3 are divided into `n + 1`: the grid turned by a quarter.
pub const SG_LINE_PAIR_SECOND: u32 = 2;

/// Grid size by counts: `n` lines and `m` polylines (node matrix `(m+2) x (n+2)`).
pub const SG_SIZE_COUNTS: u32 = 0;
/// Grid size by a target mean edge length, model units.
pub const SG_SIZE_EDGE_LENGTH: u32 = 1;
/// Topology from the mesh: one boundary loop is a patch, two a ring (the default).
pub const SG_TOPOLOGY_AUTO: u32 = 0;
/// A four-sided patch (paper 5.1).
pub const SG_TOPOLOGY_PATCH: u32 = 1;
/// A ringed surface (paper 7.1): two boundary loops, a periodic node matrix.
pub const SG_TOPOLOGY_RING: u32 = 2;
/// Three boundary curves (paper 7.2): a triangular lattice (triangle patterns), three quad
/// patches meeting at the centre (M1), or the longest side split (M2).
pub const SG_TOPOLOGY_THREE_SIDED: u32 = 3;

/// Largest `max_iterations` of `sg_relax_options`: a million steps (minutes on a large grid).
/// A larger value is `SG_INVALID_ARGUMENT`, so a typo cannot start a run without end. (ABI 3.)
pub const SG_MAX_ITERATIONS: usize = 1_000_000;
/// Largest `n` or `m` of `sg_generate_options` and `sg_initial_grid_options`. (ABI 3.)
pub const SG_MAX_COUNT: usize = 5000;
/// The default `max_nodes` of `sg_generate_options` (`GridOptions::DEFAULT_MAX_NODES`), and
/// the cap of `sg_initial_grid_new`'s `(n + 2) (m + 2)` nodes. (ABI 3.)
pub const SG_DEFAULT_MAX_NODES: usize = 1_000_000;

/// Initial lines: straight segments in the parameter plane, as in the paper.
pub const SG_LINES_STRAIGHT: u32 = 0;
/// Initial lines: bent like the two sides they run between (the default).
pub const SG_LINES_BLENDED: u32 = 1;

/// Relaxation solver: the paper's dynamic relaxation, explicit Verlet integration with drag.
/// (ABI 3.)
pub const SG_SOLVER_VERLET: u32 = 0;
/// Relaxation solver: preconditioned descent with one prefactored sparse solve per step
/// (projective dynamics' global step). Experimental: it does not yet converge on every
/// connected grid. (ABI 3.)
pub const SG_SOLVER_PROJECTIVE: u32 = 1;
/// Relaxation solver: nonlinear multigrid (FAS V-cycles) on the node matrix; on a grid
/// without matrix coordinates (`sg_relax` of a foreign grid) it runs the paper's Verlet.
/// The default of `sg_relax_options_default`. (ABI 3.)
pub const SG_SOLVER_MULTILEVEL: u32 = 2;

/// Elastic coefficients of the springs (paper section 4.3), N/m, and the drag, kg/s.
/// The paper's ranges: `k_s`, `k_c` 2800-3200; `k_p` 8000-10000; `k_g`, `k_f`, `k_v` 260-300;
/// drag 25-30. Each must be finite and non-negative.
#[repr(C)]
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct sg_spring_coefficients {
    /// Grid-edge springs `k_g` (Eq. 3). Default 280.
    pub k_g: f64,
    /// Face-edge springs `k_f` (Eq. 5). Default 280.
    pub k_f: f64,
    /// Visual springs on quad diagonals `k_v` (Eq. 6). Default 280.
    pub k_v: f64,
    /// Surface constraint springs `k_s` (Eq. 9), used when the surface is not strict. Default 3000.
    pub k_s: f64,
    /// Curve constraint springs `k_c` (Eq. 10), used when curves are not strict. Default 3000.
    pub k_c: f64,
    /// Point constraint springs `k_p` (Eq. 11), used when points are not strict. Default 9000.
    pub k_p: f64,
    /// Drag coefficient `k_ve` (Eq. 12). Default 27.
    pub drag: f64,
    /// Slack factor `f_g` of the grid-edge springs (Eq. 2), in (0, 1). Default 0.8.
    pub f_g: f64,
    /// Fairness springs along grid lines (beyond the paper); 0 turns them off. Default 100.
    pub k_fair: f64,
}

/// Which constraints are met exactly by projection after each step rather than by springs.
#[repr(C)]
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub struct sg_strictness {
    /// Nodes projected onto the surface. Default true.
    pub surface: bool,
    /// Boundary nodes projected onto their curves. Default true.
    pub curves: bool,
    /// Point-constrained nodes placed on their points. Default true.
    pub points: bool,
}

/// Options of one relaxation run.
#[repr(C)]
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct sg_relax_options {
    /// Spring coefficients.
    pub coefficients: sg_spring_coefficients,
    /// Which constraints are strict.
    pub strict: sg_strictness,
    /// Step limit (a guard: runs stop on their residual), at most `SG_MAX_ITERATIONS`.
    /// Default 10,000 (the pipeline's node adjustment: 100).
    pub max_iterations: usize,
    /// Stop when the largest step of a node falls below this fraction of the mean edge
    /// length (the residual); finite, non-negative. Default 3e-4.
    pub tolerance: f64,
    /// Particle mass, kg; 0 (the default) chooses it so the drag critically damps the net.
    pub mass: f64,
    /// Time step, s; 0 (the default) takes half the explicit stability limit.
    pub time_step: f64,
    /// `SG_SOLVER_MULTILEVEL` (the default of `sg_relax_options_default`),
    /// `SG_SOLVER_VERLET` (the paper's) or `SG_SOLVER_PROJECTIVE` (experimental). Every
    /// solver stops on the same residual.
    pub solver: u32,
}

/// Options of the LSCM parameterization.
#[repr(C)]
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub struct sg_lscm_options {
    /// Whether `pins` is used; false (the default) picks two far-apart boundary vertices.
    pub pins_given: bool,
    /// The two pinned vertices: the first maps to (0, 0), the second to (d, 0), d their 3D
    /// distance.
    pub pins: [u32; 2],
}

/// The four patch corners: detected, or four boundary vertex indices.
#[repr(C)]
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub struct sg_corners {
    /// Whether `vertices` is used; false (the default) takes the four boundary vertices with
    /// the sharpest turn.
    pub given: bool,
    /// Four boundary vertex indices, any order; the first is corner 0.
    pub vertices: [u32; 4],
}

/// Options of the initial grid (`sg_initial_grid_new`).
#[repr(C)]
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct sg_initial_grid_options {
    /// Interior lines between the divided pair of sides, 1 to `SG_MAX_COUNT` (the matrix has
    /// `n + 2` columns; at most `SG_DEFAULT_MAX_NODES` nodes in all). Default 20.
    pub n: usize,
    /// Interior polylines across them, 1 to `SG_MAX_COUNT` (`m + 2` rows). Default 20.
    pub m: usize,
    /// Sampling factor rho of Eq. (14), in (0, 0.2). Default 0.1.
    pub rho: f64,
    /// `SG_LINE_PAIR_FIRST` (the default) or `SG_LINE_PAIR_SECOND`.
    pub line_pair: u32,
    /// The patch corners. Default: detected.
    pub corners: sg_corners,
    /// `SG_LINES_BLENDED` (the default) or `SG_LINES_STRAIGHT`.
    pub lines: u32,
}

/// Options of node connection (`sg_connect`).
#[repr(C)]
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub struct sg_connect_options {
    /// One of `SG_PATTERN_M1` .. `SG_PATTERN_M4`. Default `SG_PATTERN_M4`.
    pub pattern: u32,
    /// `SG_PHASE_RISING` (the default) or `SG_PHASE_FALLING`; used by M2, M3 and M4.
    pub phase: u32,
}

/// Options of the whole pipeline (`sg_generate`).
#[repr(C)]
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct sg_generate_options {
    /// `SG_SIZE_COUNTS` (the default: use `n`, `m`) or `SG_SIZE_EDGE_LENGTH` (use `edge_length`).
    pub size: u32,
    /// Interior lines, 1 to 5000. Default 20.
    pub n: usize,
    /// Interior polylines, 1 to 5000. Default 20.
    pub m: usize,
    /// Target mean edge length, model units, finite and positive. Default 0 (unused with
    /// `SG_SIZE_COUNTS`).
    pub edge_length: f64,
    /// The patch corners. Default: detected.
    pub corners: sg_corners,
    /// `SG_LINE_PAIR_AUTO` (the default: the longer pair), `_FIRST` or `_SECOND`.
    pub line_pair: u32,
    /// One of `SG_PATTERN_M1` .. `SG_PATTERN_M4`. Default `SG_PATTERN_M4`.
    pub pattern: u32,
    /// `SG_PHASE_AUTO` (the default), `SG_PHASE_RISING` or `SG_PHASE_FALLING`.
    pub phase: u32,
    /// Sampling factor rho of Eq. (14), in (0, 0.2). Default 0.1.
    pub rho: f64,
    /// `SG_LINES_BLENDED` (the default) or `SG_LINES_STRAIGHT`.
    pub lines: u32,
    /// Grid size control (paper section 6, Eqs. 15-17): true always grades the cells with the
    /// surface (Eqs. 15-17 as published); false (the default) is automatic: on where the
    /// surface narrows (its grid curves differ in length by more than 1.5 times) with an
    /// edge-length request, off otherwise.
    pub size_control: bool,
    /// LSCM options.
    pub lscm: sg_lscm_options,
    /// Node adjustment: relaxation of the initial quad grid. Default: the relaxation defaults
    /// with at most 100 steps.
    pub node_adjustment: sg_relax_options,
    /// Relaxation of the connected grid. Default: the relaxation defaults (300 steps).
    pub relaxation: sg_relax_options,
    /// `SG_TOPOLOGY_AUTO` (the default: two boundary loops are a ring, one loop with three
    /// corners three-sided, else a patch), `SG_TOPOLOGY_PATCH`, `SG_TOPOLOGY_RING` or
    /// `SG_TOPOLOGY_THREE_SIDED`. (ABI 2.)
    pub topology: u32,
    /// Factor on `k_g` for rings, finite and non-negative: a weak uniform-length pull lets the
    /// cells grade with the ring's circumference. Default 0.05. (ABI 2.)
    pub ring_grid_edge: f64,
    /// Filtering against trim loops (`sg_generate_with`). Default: the paper's thresholds.
    /// (ABI 2.)
    pub filter: sg_filter_options,
    /// A grouping of the boundary curves into four sides (paper 7.2); when its counts are not
    /// all 0 it replaces `corners`. Default: unused (all 0). (ABI 2.)
    pub sides: sg_side_grouping,
    /// The most nodes a request may give, at least 1: a larger one is refused with
    /// `SG_INVALID_ARGUMENT` before anything is allocated for it, the message naming the
    /// estimate of nodes, memory and time. Default `SG_DEFAULT_MAX_NODES` (a million). (ABI 3.)
    pub max_nodes: usize,
    /// Planar quads (M1, M2; issue 15): after the relaxation, make the quads planar to this
    /// tolerance (diagonal distance over mean diagonal; 0.001 is 0.1 %). 0 (the default): off;
    /// otherwise finite and positive, and refused with `SG_INVALID_ARGUMENT` for M3/M4. (ABI 4.)
    pub planar: f64,
    /// Uniform member lengths (issue 15): one lattice of equal cells over a conformal map of
    /// the surface, cut by its boundary, instead of a node matrix tiled from its sides; every
    /// interior node is regular and the count changes across the surface by itself. The
    /// cone it was laid on is `sg_generate_report::uniform_turn` and `uniform_beta`. False
    /// (the default): off. With it on, `line_pair`, `phase`, `lines`, `rho`, `size_control`
    /// and `planar` must keep their defaults (else `SG_INVALID_ARGUMENT`, the message naming
    /// them). (ABI 5.)
    pub uniform: bool,
}

/// Boundary curves grouped into four sides (paper 7.2, Figs. 22-26). The boundary is split into
/// curves where it turns by more than 15 degrees, numbered in boundary-loop order from the
/// loop's first vertex; side `k` takes `counts[k]` consecutive curves and corner 0 is curve
/// vertex `first`. The counts must add up to the number of curves; each curve vertex inside a
/// merged side holds its nearest boundary node by a point constraint.
#[repr(C)]
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub struct sg_side_grouping {
    /// Curves per side, each at least 1; all 0 means no grouping.
    pub counts: [u32; 4],
    /// The curve vertex that is corner 0.
    pub first: u32,
}

/// Thresholds of the grid filter (paper Eqs. 18-19): `S_in / S_out` of a cell against the
/// trimmed region.
#[repr(C)]
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct sg_filter_options {
    /// A quad with `S_in / S_out` at most this is removed (Eq. 18). Default 1/3.
    pub remove_at_most: f64,
    /// A quad above this is kept whole; in between, its corner triangle that overlaps the
    /// kept region most is kept (Eq. 18). Default 3.
    pub keep_above: f64,
    /// A triangle above this is kept (Eq. 19). Default 1.
    pub triangle_keep_above: f64,
    /// Remove ears left on a created boundary (a cell with a node no other cell uses), so
    /// holding the boundary on the trim cannot flatten them. Default true.
    pub remove_ears: bool,
    /// An ear whose own `S_in / S_out` is at least this stays. Default infinity (all go).
    pub ear_keep_above: f64,
    /// Cut convex two-triangle corners of the created boundary. Default true.
    pub cut_corners: bool,
}

macro_rules! input_struct {
    ($t:ident: $($($f:ident).+),*) => {
        impl InputStruct for $t {
            const NAME: &'static str = stringify!($t);
            const BOOLS: &'static [(usize, &'static str)] =
                &[$((offset_of!($t, $($f).+), stringify!($($f).+))),*];
        }
    };
}

input_struct!(sg_filter_options: remove_ears, cut_corners);
input_struct!(sg_relax_options: strict.surface, strict.curves, strict.points);
input_struct!(sg_lscm_options: pins_given);
input_struct!(sg_corners: given);
input_struct!(sg_initial_grid_options: corners.given);
input_struct!(sg_connect_options:);
input_struct!(sg_generate_options:
    corners.given, size_control, lscm.pins_given,
    node_adjustment.strict.surface, node_adjustment.strict.curves, node_adjustment.strict.points,
    relaxation.strict.surface, relaxation.strict.curves, relaxation.strict.points,
    filter.remove_ears, filter.cut_corners, uniform);

/// Refuses a value that is not finite and at least 0, naming the field.
fn non_negative(v: f64, what: &str) -> Result<()> {
    if v.is_finite() && v >= 0.0 {
        Ok(())
    } else {
        Err(Error::invalid(format!(
            "{what} is {v}: it must be finite and non-negative"
        )))
    }
}

/// Refuses rho outside (0, 0.2), the range of Eq. (14).
fn check_rho(rho: f64, what: &str) -> Result<()> {
    if rho > 0.0 && rho < 0.2 {
        Ok(())
    } else {
        Err(Error::invalid(format!(
            "{what} is {rho}: it must be in (0, 0.2), the range of the paper's Eq. (14) (default 0.1)"
        )))
    }
}

impl From<FilterOptions> for sg_filter_options {
    fn from(o: FilterOptions) -> Self {
        Self {
            remove_at_most: o.remove_at_most,
            keep_above: o.keep_above,
            triangle_keep_above: o.triangle_keep_above,
            remove_ears: o.remove_ears,
            ear_keep_above: o.ear_keep_above,
            cut_corners: o.cut_corners,
        }
    }
}

impl sg_filter_options {
    pub(crate) fn to_rust(self) -> Result<FilterOptions> {
        let o = FilterOptions {
            remove_at_most: self.remove_at_most,
            keep_above: self.keep_above,
            triangle_keep_above: self.triangle_keep_above,
            remove_ears: self.remove_ears,
            ear_keep_above: self.ear_keep_above,
            cut_corners: self.cut_corners,
            ..FilterOptions::DEFAULT
        };
        o.validate()
            .map_err(|e| Error::invalid(format!("filter options: {e}")))?;
        Ok(o)
    }
}

/// The filter defaults (the paper's thresholds 1/3, 3 and 1; ears removed). Never fails.
#[unsafe(no_mangle)]
pub extern "C" fn sg_filter_options_default() -> sg_filter_options {
    ffi_boundary!(value Default::default(), { FilterOptions::DEFAULT.into() })
}

fn topology_from(v: u32) -> Result<Topology> {
    match v {
        SG_TOPOLOGY_AUTO => Ok(Topology::Auto),
        SG_TOPOLOGY_PATCH => Ok(Topology::Patch),
        SG_TOPOLOGY_RING => Ok(Topology::Ring),
        SG_TOPOLOGY_THREE_SIDED => Ok(Topology::ThreeSided),
        v => Err(Error::invalid(format!(
            "topology {v} is not SG_TOPOLOGY_AUTO (0), SG_TOPOLOGY_PATCH (1), SG_TOPOLOGY_RING (2) \
             or SG_TOPOLOGY_THREE_SIDED (3)"
        ))),
    }
}

pub(crate) fn topology_to(t: Topology) -> u32 {
    match t {
        Topology::Auto => SG_TOPOLOGY_AUTO,
        Topology::Patch => SG_TOPOLOGY_PATCH,
        Topology::Ring => SG_TOPOLOGY_RING,
        Topology::ThreeSided => SG_TOPOLOGY_THREE_SIDED,
    }
}

impl From<SpringCoefficients> for sg_spring_coefficients {
    fn from(c: SpringCoefficients) -> Self {
        Self {
            k_g: c.k_g,
            k_f: c.k_f,
            k_v: c.k_v,
            k_s: c.k_s,
            k_c: c.k_c,
            k_p: c.k_p,
            drag: c.drag,
            f_g: c.f_g,
            k_fair: c.k_fair,
        }
    }
}

impl From<sg_spring_coefficients> for SpringCoefficients {
    fn from(c: sg_spring_coefficients) -> Self {
        Self {
            k_g: c.k_g,
            k_f: c.k_f,
            k_v: c.k_v,
            k_s: c.k_s,
            k_c: c.k_c,
            k_p: c.k_p,
            drag: c.drag,
            f_g: c.f_g,
            k_fair: c.k_fair,
            ..SpringCoefficients::DEFAULT
        }
    }
}

impl From<RelaxOptions> for sg_relax_options {
    fn from(o: RelaxOptions) -> Self {
        Self {
            coefficients: o.coefficients.into(),
            strict: sg_strictness {
                surface: o.strict.surface,
                curves: o.strict.curves,
                points: o.strict.points,
            },
            max_iterations: o.max_iterations,
            tolerance: o.tolerance,
            mass: o.mass.unwrap_or(0.0),
            time_step: o.time_step.unwrap_or(0.0),
            solver: solver_to(o.solver),
        }
    }
}

fn solver_from(v: u32, what: &str) -> Result<Solver> {
    match v {
        SG_SOLVER_VERLET => Ok(Solver::Verlet),
        SG_SOLVER_PROJECTIVE => Ok(Solver::Projective),
        SG_SOLVER_MULTILEVEL => Ok(Solver::Multilevel),
        v => Err(Error::invalid(format!(
            "{what}.solver is {v}: it must be SG_SOLVER_VERLET (0), SG_SOLVER_PROJECTIVE (1) or SG_SOLVER_MULTILEVEL (2)"
        ))),
    }
}

fn solver_to(s: Solver) -> u32 {
    match s {
        Solver::Verlet => SG_SOLVER_VERLET,
        Solver::Projective => SG_SOLVER_PROJECTIVE,
        Solver::Multilevel => SG_SOLVER_MULTILEVEL,
    }
}

impl sg_relax_options {
    /// The Rust options, every value checked first: finite non-negative coefficients,
    /// `f_g` in (0, 1), at most [`SG_MAX_ITERATIONS`] steps, finite non-negative tolerance,
    /// mass and time step (0 for automatic), a known solver. `what` names the struct in messages.
    pub(crate) fn to_rust(self, what: &str) -> Result<RelaxOptions> {
        let c = &self.coefficients;
        for (name, v) in [
            ("k_g", c.k_g),
            ("k_f", c.k_f),
            ("k_v", c.k_v),
            ("k_s", c.k_s),
            ("k_c", c.k_c),
            ("k_p", c.k_p),
            ("drag", c.drag),
            ("k_fair", c.k_fair),
        ] {
            non_negative(v, &format!("{what}.coefficients.{name}"))?;
        }
        if !(c.f_g > 0.0 && c.f_g < 1.0) {
            return Err(Error::invalid(format!(
                "{what}.coefficients.f_g is {}: the slack factor of Eq. (2) must be in (0, 1) \
                 (default 0.8)",
                c.f_g
            )));
        }
        if self.max_iterations > SG_MAX_ITERATIONS {
            return Err(Error::invalid(format!(
                "{what}.max_iterations is {}: at most SG_MAX_ITERATIONS ({SG_MAX_ITERATIONS})",
                self.max_iterations
            )));
        }
        non_negative(self.tolerance, &format!("{what}.tolerance"))?;
        non_negative(self.mass, &format!("{what}.mass"))?;
        non_negative(self.time_step, &format!("{what}.time_step"))?;
        let solver = solver_from(self.solver, what)?;
        let auto = |v: f64| (v != 0.0).then_some(v);
        Ok(RelaxOptions {
            coefficients: self.coefficients.into(),
            strict: Strictness {
                surface: self.strict.surface,
                curves: self.strict.curves,
                points: self.strict.points,
            },
            max_iterations: self.max_iterations,
            tolerance: self.tolerance,
            mass: auto(self.mass),
            time_step: auto(self.time_step),
            solver,
            ..RelaxOptions::DEFAULT
        })
    }
}

impl From<LscmOptions> for sg_lscm_options {
    fn from(o: LscmOptions) -> Self {
        Self {
            pins_given: o.pins.is_some(),
            pins: o.pins.unwrap_or([0, 0]),
        }
    }
}

impl From<sg_lscm_options> for LscmOptions {
    fn from(o: sg_lscm_options) -> Self {
        Self {
            pins: o.pins_given.then_some(o.pins),
            ..LscmOptions::DEFAULT
        }
    }
}

impl From<CornerSpec> for sg_corners {
    fn from(c: CornerSpec) -> Self {
        match c {
            CornerSpec::Auto => Self {
                given: false,
                vertices: [0; 4],
            },
            CornerSpec::Vertices(v) => Self {
                given: true,
                vertices: v,
            },
            // Not expressible in this struct; no default of the library is grouped.
            CornerSpec::Grouped { .. } => Self {
                given: false,
                vertices: [0; 4],
            },
        }
    }
}

impl From<sg_corners> for CornerSpec {
    fn from(c: sg_corners) -> Self {
        if c.given {
            CornerSpec::Vertices(c.vertices)
        } else {
            CornerSpec::Auto
        }
    }
}

pub(crate) fn pattern_from(v: u32) -> Result<Pattern> {
    match v {
        SG_PATTERN_M1 => Ok(Pattern::M1),
        SG_PATTERN_M2 => Ok(Pattern::M2),
        SG_PATTERN_M3 => Ok(Pattern::M3),
        SG_PATTERN_M4 => Ok(Pattern::M4),
        _ => Err(Error::invalid(format!(
            "pattern {v} is not one of SG_PATTERN_M1 (1) .. SG_PATTERN_M4 (4)"
        ))),
    }
}

pub(crate) fn pattern_to(p: Pattern) -> u32 {
    match p {
        Pattern::M1 => SG_PATTERN_M1,
        Pattern::M2 => SG_PATTERN_M2,
        Pattern::M3 => SG_PATTERN_M3,
        Pattern::M4 => SG_PATTERN_M4,
    }
}

/// `None` for `SG_PHASE_AUTO` when `auto_ok`.
fn phase_from(v: u32, auto_ok: bool) -> Result<Option<DiagonalPhase>> {
    match v {
        SG_PHASE_AUTO if auto_ok => Ok(None),
        SG_PHASE_RISING => Ok(Some(DiagonalPhase::Rising)),
        SG_PHASE_FALLING => Ok(Some(DiagonalPhase::Falling)),
        _ => Err(Error::invalid(format!(
            "phase {v} is not {}SG_PHASE_RISING (1) or SG_PHASE_FALLING (2)",
            if auto_ok { "SG_PHASE_AUTO (0), " } else { "" }
        ))),
    }
}

pub(crate) fn phase_to(p: DiagonalPhase) -> u32 {
    match p {
        DiagonalPhase::Rising => SG_PHASE_RISING,
        DiagonalPhase::Falling => SG_PHASE_FALLING,
    }
}

/// `None` for `SG_LINE_PAIR_AUTO` when `auto_ok`.
fn line_pair_from(v: u32, auto_ok: bool) -> Result<Option<LinePair>> {
    match v {
        SG_LINE_PAIR_AUTO if auto_ok => Ok(None),
        SG_LINE_PAIR_FIRST => Ok(Some(LinePair::First)),
        SG_LINE_PAIR_SECOND => Ok(Some(LinePair::Second)),
        _ => Err(Error::invalid(format!(
            "line pair {v} is not {}SG_LINE_PAIR_FIRST (1) or SG_LINE_PAIR_SECOND (2)",
            if auto_ok {
                "SG_LINE_PAIR_AUTO (0), "
            } else {
                ""
            }
        ))),
    }
}

pub(crate) fn line_pair_to(p: LinePair) -> u32 {
    match p {
        LinePair::First => SG_LINE_PAIR_FIRST,
        LinePair::Second => SG_LINE_PAIR_SECOND,
    }
}

impl sg_initial_grid_options {
    pub(crate) fn to_rust(self) -> Result<(InitialGridOptions, CornerSpec)> {
        let line_pair = line_pair_from(self.line_pair, false)?.unwrap_or_default();
        for (name, v) in [("n", self.n), ("m", self.m)] {
            if !(1..=SG_MAX_COUNT).contains(&v) {
                return Err(Error::invalid(format!(
                    "{name} = {v}: it must be 1 to SG_MAX_COUNT ({SG_MAX_COUNT})"
                )));
            }
        }
        // Both at most SG_MAX_COUNT: no overflow.
        let nodes = (self.n + 2) * (self.m + 2);
        if nodes > SG_DEFAULT_MAX_NODES {
            return Err(Error::invalid(format!(
                "n = {} and m = {} give {nodes} nodes, above the cap of SG_DEFAULT_MAX_NODES \
                 ({SG_DEFAULT_MAX_NODES}): choose smaller counts, or use sg_generate, whose \
                 max_nodes raises the cap",
                self.n, self.m
            )));
        }
        check_rho(self.rho, "rho")?;
        Ok((
            InitialGridOptions {
                n: self.n,
                m: self.m,
                rho: self.rho,
                line_pair,
                lines: lines_from(self.lines)?,
            },
            self.corners.into(),
        ))
    }
}

impl sg_connect_options {
    pub(crate) fn to_rust(self) -> Result<ConnectOptions> {
        Ok(ConnectOptions {
            pattern: pattern_from(self.pattern)?,
            phase: phase_from(self.phase, false)?.unwrap_or_default(),
        })
    }
}

impl sg_generate_options {
    pub(crate) fn to_rust(self) -> Result<GridOptions> {
        let size = match self.size {
            SG_SIZE_COUNTS => GridSize::Counts {
                n: self.n,
                m: self.m,
            },
            SG_SIZE_EDGE_LENGTH => GridSize::EdgeLength(self.edge_length),
            v => {
                return Err(Error::invalid(format!(
                    "size {v} is not SG_SIZE_COUNTS (0) or SG_SIZE_EDGE_LENGTH (1)"
                )));
            }
        };
        // n, m and the edge length are checked by the pipeline, before anything is allocated.
        check_rho(self.rho, "rho")?;
        if self.max_nodes == 0 {
            return Err(Error::invalid(
                "max_nodes is 0: it must be at least 1 (default SG_DEFAULT_MAX_NODES, a million)",
            ));
        }
        if !(self.ring_grid_edge.is_finite() && self.ring_grid_edge >= 0.0) {
            return Err(Error::invalid(format!(
                "ring_grid_edge {} must be finite and non-negative",
                self.ring_grid_edge
            )));
        }
        let corners = if self.sides.counts == [0; 4] {
            self.corners.into()
        } else {
            CornerSpec::Grouped {
                counts: self.sides.counts,
                first: self.sides.first,
            }
        };
        Ok(GridOptions {
            topology: topology_from(self.topology)?,
            ring_grid_edge: self.ring_grid_edge,
            filter: self.filter.to_rust()?,
            size,
            corners,
            line_pair: line_pair_from(self.line_pair, true)?,
            pattern: pattern_from(self.pattern)?,
            phase: phase_from(self.phase, true)?,
            rho: self.rho,
            lines: lines_from(self.lines)?,
            size_control: if self.size_control {
                springgrid::SizeControl::On
            } else {
                springgrid::SizeControl::Auto
            },
            lscm: self.lscm.into(),
            node_adjustment: self.node_adjustment.to_rust("node_adjustment")?,
            relaxation: self.relaxation.to_rust("relaxation")?,
            max_nodes: self.max_nodes,
            planar: (self.planar != 0.0).then_some(self.planar),
            planar_weights: springgrid::PlanarWeights::DEFAULT,
            planar_solver: springgrid::PlanarSolver::Auto,
            uniform: self.uniform,
        })
    }

    pub(crate) fn from_rust(o: &GridOptions) -> Self {
        let (size, n, m, edge_length) = match o.size {
            GridSize::Counts { n, m } => (SG_SIZE_COUNTS, n, m, 0.0),
            GridSize::EdgeLength(l) => (
                SG_SIZE_EDGE_LENGTH,
                InitialGridOptions::DEFAULT_N,
                InitialGridOptions::DEFAULT_M,
                l,
            ),
        };
        Self {
            size,
            n,
            m,
            edge_length,
            corners: o.corners.into(),
            line_pair: o.line_pair.map_or(SG_LINE_PAIR_AUTO, line_pair_to),
            pattern: pattern_to(o.pattern),
            phase: o.phase.map_or(SG_PHASE_AUTO, phase_to),
            rho: o.rho,
            lines: lines_to(o.lines),
            size_control: o.size_control == springgrid::SizeControl::On,
            lscm: o.lscm.into(),
            node_adjustment: o.node_adjustment.into(),
            relaxation: o.relaxation.into(),
            topology: topology_to(o.topology),
            ring_grid_edge: o.ring_grid_edge,
            filter: o.filter.into(),
            sides: match o.corners {
                CornerSpec::Grouped { counts, first } => sg_side_grouping { counts, first },
                _ => sg_side_grouping::default(),
            },
            max_nodes: o.max_nodes,
            planar: o.planar.unwrap_or(0.0),
            uniform: o.uniform,
        }
    }
}

fn lines_from(v: u32) -> Result<LineShape> {
    match v {
        SG_LINES_STRAIGHT => Ok(LineShape::Straight),
        SG_LINES_BLENDED => Ok(LineShape::Blended),
        v => Err(Error::invalid(format!(
            "lines {v} is not SG_LINES_STRAIGHT (0) or SG_LINES_BLENDED (1)"
        ))),
    }
}

fn lines_to(l: LineShape) -> u32 {
    match l {
        LineShape::Straight => SG_LINES_STRAIGHT,
        LineShape::Blended => SG_LINES_BLENDED,
    }
}

/// The paper's spring coefficients (`SpringCoefficients::DEFAULT`). Never fails.
#[unsafe(no_mangle)]
pub extern "C" fn sg_spring_coefficients_default() -> sg_spring_coefficients {
    ffi_boundary!(value Default::default(), { SpringCoefficients::DEFAULT.into() })
}

/// The relaxation defaults (`RelaxOptions::DEFAULT`): paper coefficients, everything strict,
/// 10,000 steps (a guard), tolerance 3e-4, automatic mass and time step, the multilevel
/// solver (which runs Verlet on a grid without matrix coordinates).
/// Never fails.
#[unsafe(no_mangle)]
pub extern "C" fn sg_relax_options_default() -> sg_relax_options {
    ffi_boundary!(value Default::default(), { RelaxOptions::DEFAULT.into() })
}

/// The LSCM defaults (`LscmOptions::DEFAULT`): automatic pins. Never fails.
#[unsafe(no_mangle)]
pub extern "C" fn sg_lscm_options_default() -> sg_lscm_options {
    ffi_boundary!(value Default::default(), { LscmOptions::DEFAULT.into() })
}

/// The initial-grid defaults (`InitialGridOptions::DEFAULT`): n = m = 20, rho = 0.1, first
/// line pair, detected corners. Never fails.
#[unsafe(no_mangle)]
pub extern "C" fn sg_initial_grid_options_default() -> sg_initial_grid_options {
    ffi_boundary!(value Default::default(), {
        let o = InitialGridOptions::DEFAULT;
        sg_initial_grid_options {
            n: o.n,
            m: o.m,
            rho: o.rho,
            line_pair: line_pair_to(o.line_pair),
            corners: CornerSpec::Auto.into(),
            lines: lines_to(o.lines),
        }
    })
}

/// The connection defaults (`ConnectOptions::DEFAULT`): M4, rising. Never fails.
#[unsafe(no_mangle)]
pub extern "C" fn sg_connect_options_default() -> sg_connect_options {
    ffi_boundary!(value Default::default(), {
        let o = ConnectOptions::DEFAULT;
        sg_connect_options {
            pattern: pattern_to(o.pattern),
            phase: phase_to(o.phase),
        }
    })
}

/// The pipeline defaults (`GridOptions::DEFAULT`): n = m = 20, detected corners, automatic
/// line pair and phase, M4, rho = 0.1, automatic LSCM pins, 100 node-adjustment steps and 300
/// relaxation steps with the paper's coefficients. Never fails.
#[unsafe(no_mangle)]
pub extern "C" fn sg_generate_options_default() -> sg_generate_options {
    ffi_boundary!(value Default::default(), { sg_generate_options::from_rust(&GridOptions::DEFAULT) })
}
