//! The initial structured quad grid (paper section 5.1, Fig. 13): one pair of opposite sides
//! divided into `n + 1` segments, straight lines between matching points in the LSCM plane,
//! each line sampled at spacing `ε` (Eq. 14), located in its planar triangle and mapped back
//! to 3D by barycentric interpolation (Fig. 14), then every polyline divided into `m + 1`.

use std::fmt;

use serde::{Deserialize, Serialize};
use springgrid_geometry::{DVec2, DVec3, NodeMatrix, PatchSides, Polyline, SurfaceMesh};

use crate::line_samples::{LineBuffer, line_sample_count, mean_planar_edge};
use crate::point_location::{PlanarLocator, surface_point};
use crate::side_curve::SideCurve;

/// Which pair of opposite patch sides carries the end points of the `n` lines.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
pub enum LinePair {
    /// Sides 0 and 2 (corner 0 to 1, corner 3 to 2) are divided into `n + 1`; the `n` lines
    /// run from side 0 to side 2, and the grid rows lie along sides 0 and 2.
    #[default]
    First,
    /// Sides 1 and 3 carry the lines instead: the grid turned by a quarter.
    Second,
}

/// The shape of the `n` lines in the parameter plane.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
pub enum LineShape {
    /// Straight segments between matching side points, as in the paper (Fig. 13(d)). On a
    /// non-convex parameter domain a line can leave the domain; its samples there are clamped
    /// to the domain's nearest point.
    Straight,
    /// The segments bent like the two sides they run between (transfinite, Coons-style
    /// blending of the other pair of sides): identical to `Straight` where those sides are
    /// straight, and inside the domain where they bow inward.
    #[default]
    Blended,
}

/// Options of the initial grid.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct InitialGridOptions {
    /// Number of interior lines between the divided pair of sides (the matrix has `n + 2`
    /// columns). Default value: [`InitialGridOptions::DEFAULT_N`].
    pub n: usize,
    /// Number of interior polylines across them (the matrix has `m + 2` rows).
    /// Default value: [`InitialGridOptions::DEFAULT_M`].
    pub m: usize,
    /// Sampling factor `ρ` of Eq. (14), `0 < ρ < 0.2`: the sample spacing on each line is
    /// `ε = ρ d_min / (m + 1)`. Default value: [`InitialGridOptions::DEFAULT_RHO`].
    pub rho: f64,
    /// Which pair of sides is divided into `n + 1`. Default: [`LinePair::First`].
    pub line_pair: LinePair,
    /// Straight or blended lines. Default: [`LineShape::Blended`].
    pub lines: LineShape,
}

impl InitialGridOptions {
    /// Default `n`.
    pub const DEFAULT_N: usize = 20;
    /// Default `m`.
    pub const DEFAULT_M: usize = 20;
    /// Default `ρ`: the middle of the paper's range `(0, 0.2)`.
    pub const DEFAULT_RHO: f64 = 0.1;
    /// The most nodes an initial grid may have, `2^25 = 33,554,432` (800 MB of positions):
    /// above the 5,000 x 5,000 the command line allows, far below where the node matrix's
    /// index arithmetic or the `u32` node indices of the connected grid overflow. Larger
    /// counts are refused with [`InitialGridError::TooManyNodes`] before any allocation.
    pub const MAX_NODES: usize = 1 << 25;
    /// All defaults.
    pub const DEFAULT: Self = Self {
        n: Self::DEFAULT_N,
        m: Self::DEFAULT_M,
        rho: Self::DEFAULT_RHO,
        line_pair: LinePair::First,
        lines: LineShape::Blended,
    };

    /// Sets `n` and `m`.
    pub const fn with_counts(mut self, n: usize, m: usize) -> Self {
        self.n = n;
        self.m = m;
        self
    }

    /// Sets `ρ`.
    pub const fn with_rho(mut self, rho: f64) -> Self {
        self.rho = rho;
        self
    }

    /// Sets the line shape.
    pub const fn with_lines(mut self, lines: LineShape) -> Self {
        self.lines = lines;
        self
    }

    /// Sets the divided pair of sides.
    pub const fn with_line_pair(mut self, line_pair: LinePair) -> Self {
        self.line_pair = line_pair;
        self
    }
}

impl Default for InitialGridOptions {
    fn default() -> Self {
        Self::DEFAULT
    }
}

/// What is wrong with the initial-grid request.
#[derive(Debug, Clone, PartialEq)]
pub enum InitialGridError {
    /// `n` or `m` is zero.
    TooFewLines { n: usize, m: usize },
    /// `n` and `m` ask for more nodes than [`InitialGridOptions::MAX_NODES`] (or more than a
    /// `usize` can count); refused before anything is allocated.
    TooManyNodes { n: usize, m: usize, limit: usize },
    /// `ρ` is outside `(0, 0.2)` (or not a number).
    RhoOutOfRange { rho: f64 },
    /// The parameterization does not match the mesh.
    UvCountMismatch { uv: usize, vertices: usize },
    /// The parameterization of vertex `vertex` is not finite.
    NonFiniteParameterization { vertex: usize },
    /// Two matching side points coincide in the plane, so a line has no direction.
    DegenerateLine { line: usize },
    /// The progress callback returned `false`.
    Cancelled,
}

impl fmt::Display for InitialGridError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Self::TooFewLines { n, m } => {
                write!(
                    f,
                    "n = {n} and m = {m}: both need at least one interior line"
                )
            }
            Self::TooManyNodes { n, m, limit } => write!(
                f,
                "n = {n} and m = {m} ask for more than {limit} grid nodes, the most one initial \
                 grid holds; choose fewer lines (a larger edge length)"
            ),
            Self::RhoOutOfRange { rho } => {
                write!(
                    f,
                    "rho = {rho} is outside (0, 0.2), the range of the paper's Eq. (14)"
                )
            }
            Self::UvCountMismatch { uv, vertices } => {
                write!(
                    f,
                    "the parameterization has {uv} points for a mesh of {vertices} vertices"
                )
            }
            Self::NonFiniteParameterization { vertex } => write!(
                f,
                "the parameterization of vertex {vertex} is not finite: parameterize the mesh again"
            ),
            Self::DegenerateLine { line } => write!(
                f,
                "line {line} has zero length in the parameter plane: the opposite sides touch; choose other corners"
            ),
            Self::Cancelled => write!(f, "cancelled by the progress callback"),
        }
    }
}

impl std::error::Error for InitialGridError {}

/// The initial grid: the node matrix and the four boundary sides it was built on.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct InitialGrid {
    /// The `(m + 2) x (n + 2)` node matrix.
    pub nodes: NodeMatrix,
    /// The boundary sides as 3D polylines, in the matrix's orientation:
    /// `[row 0, last column, last row, column 0]`, each running with increasing column or row.
    pub sides: [Polyline; 4],
    /// Number of line samples that fell outside the planar mesh (a non-convex parameter
    /// domain) and were clamped to its nearest point.
    pub clamped_samples: usize,
    /// Total number of line samples taken.
    pub samples: usize,
    /// How many of them were located by a global search rather than by walking from the
    /// previous sample's triangle: a line's walk meets the boundary of a non-convex planar
    /// domain, or leaves it (the clamped samples).
    pub searched_samples: usize,
}

/// Builds the initial grid of section 5.1 on `mesh` with parameterization `uv`.
///
/// `uv` holds one parameter-plane point per mesh vertex (from LSCM).
///
/// # Runtime
/// `O(n m / ρ)` samples (each line gets `⌈length / ε⌉` of Eq. (14), capped at the larger of
/// 64 per cell and 16 per mean planar edge: see below), each located by walking from the
/// previous sample's triangle, `O(1)` as it lies a fraction of a triangle further on. Only
/// when a walk meets the boundary of the planar domain (a non-convex domain, or a sample
/// outside it) does a global search run, whose bucket grid costs `O(F)` once.
///
/// The cap keeps a tiny `ρ` from costing without end, and changes no node measurably: a
/// line's 3D image is piecewise linear, bending only where it crosses a planar mesh edge, so
/// samples far below the mesh's edge length only cut those bends closer, an error that shrinks
/// with the spacing. Measured on the patch example meshed 200 x 100 (LSCM, 2,000 and 8,000
/// nodes, `ρ = 10⁻³`): the capped nodes lie within `3.1·10⁻⁵` of a grid edge of those from
/// the uncapped 16 times as many samples, while the default `ρ = 0.1` itself puts them
/// `2.3·10⁻⁴` of an edge from there. At the default `ρ` the cap applies only to lines over 6.4
/// times as long as the shortest on a planar mesh coarser than `16 ε`.
///
/// # Errors
/// [`InitialGridError`] for bad counts (checked before any allocation), `ρ` out of range,
/// a `uv` of the wrong length or not finite, or two opposite sides that touch.
pub fn initial_grid(
    mesh: &SurfaceMesh,
    uv: &[DVec2],
    sides: &PatchSides,
    options: &InitialGridOptions,
) -> Result<InitialGrid, InitialGridError> {
    initial_grid_with_progress(mesh, uv, sides, options, &mut |_, _| true)
}

/// [`initial_grid`] reporting progress: `progress(lines_done, lines_total)` is called after
/// each of the `n` lines is sampled (`lines_total = n`); returning `false` stops the work with
/// [`InitialGridError::Cancelled`].
///
/// # Errors
/// As [`initial_grid`], and [`InitialGridError::Cancelled`].
pub fn initial_grid_with_progress(
    mesh: &SurfaceMesh,
    uv: &[DVec2],
    sides: &PatchSides,
    options: &InitialGridOptions,
    progress: &mut dyn FnMut(usize, usize) -> bool,
) -> Result<InitialGrid, InitialGridError> {
    build(mesh, uv, sides, options, progress)
}

/// The checks every initial grid makes before allocating: counts (with `nodes`, the node
/// count or `None` on overflow), `ρ` (when the grid samples lines), the parameterization's
/// length and finiteness.
pub(crate) fn validate(
    (n, m): (usize, usize),
    nodes: Option<usize>,
    rho: Option<f64>,
    (uv_count, vertices): (usize, usize),
    mut finite: impl Iterator<Item = bool>,
) -> Result<(), InitialGridError> {
    let limit = InitialGridOptions::MAX_NODES;
    if nodes.is_none_or(|count| count > limit) {
        return Err(InitialGridError::TooManyNodes { n, m, limit });
    }
    if let Some(rho) = rho.filter(|rho| !(*rho > 0.0 && *rho < 0.2)) {
        return Err(InitialGridError::RhoOutOfRange { rho });
    }
    if uv_count != vertices {
        return Err(InitialGridError::UvCountMismatch {
            uv: uv_count,
            vertices,
        });
    }
    if let Some(vertex) = finite.position(|ok| !ok) {
        return Err(InitialGridError::NonFiniteParameterization { vertex });
    }
    Ok(())
}

/// What every way of sampling the lines starts from: the validated request, the four sides
/// in matrix orientation, their divisions and Eq. (14)'s spacing.
pub(crate) struct Frame {
    pub(crate) n: usize,
    pub(crate) m: usize,
    pub(crate) lines: LineShape,
    /// The first corner's vertex: the walks start at one of its triangles.
    pub(crate) corner: u32,
    pub(crate) row_first: SideCurve,
    pub(crate) col_last: SideCurve,
    pub(crate) row_last: SideCurve,
    pub(crate) col_first: SideCurve,
    /// Row 0's and row m+1's division into `n + 1`: the lines' end points, 3D and plane.
    pub(crate) a: Vec<(DVec3, DVec2)>,
    pub(crate) b: Vec<(DVec3, DVec2)>,
    /// Eq. (14): the sample spacing on every line.
    pub(crate) eps: f64,
}

impl Frame {
    pub(crate) fn new(
        mesh: &SurfaceMesh,
        uv: &[DVec2],
        sides: &PatchSides,
        options: &InitialGridOptions,
    ) -> Result<Self, InitialGridError> {
        let InitialGridOptions {
            n,
            m,
            rho,
            line_pair,
            lines,
        } = *options;
        if n == 0 || m == 0 {
            return Err(InitialGridError::TooFewLines { n, m });
        }
        let nodes = m
            .checked_add(2)
            .zip(n.checked_add(2))
            .and_then(|(r, c)| r.checked_mul(c));
        validate(
            (n, m),
            nodes,
            Some(rho),
            (uv.len(), mesh.positions().len()),
            uv.iter().map(|p| p.is_finite()),
        )?;
        let k = match line_pair {
            LinePair::First => 0,
            LinePair::Second => 1,
        };
        let side = |j: usize, reverse: bool| {
            let mut chain = sides.sides[(k + j) % 4].clone();
            if reverse {
                chain.reverse();
            }
            SideCurve::new(mesh, uv, &chain)
        };
        // Matrix orientation: row 0 on side k, row m+1 on side k+2 (reversed), column 0 on
        // side k+3 (reversed), column n+1 on side k+1.
        let row_first = side(0, false);
        let col_last = side(1, false);
        let row_last = side(2, true);
        let col_first = side(3, true);

        let a = row_first.divide(n + 1);
        let b = row_last.divide(n + 1);
        let d_min = (1..=n)
            .map(|i| a[i].1.distance(b[i].1))
            .fold(f64::INFINITY, f64::min);
        if let Some(line) = (1..=n).find(|&i| a[i].1.distance(b[i].1) <= 0.0) {
            return Err(InitialGridError::DegenerateLine { line });
        }
        let eps = rho * d_min / (m + 1) as f64;
        Ok(Self {
            n,
            m,
            lines,
            corner: sides.sides[k][0],
            row_first,
            col_last,
            row_last,
            col_first,
            a,
            b,
            eps,
        })
    }

    /// The `(m + 2) x (n + 2)` positions with the two bounding columns set.
    pub(crate) fn boundary_columns(&self) -> Vec<DVec3> {
        let cols = self.n + 2;
        let mut positions = vec![DVec3::ZERO; (self.m + 2) * cols];
        for (c, side) in [(0, &self.col_first), (self.n + 1, &self.col_last)] {
            for (r, p) in side.xyz.divide(self.m + 1).into_iter().enumerate() {
                positions[r * cols + c] = p;
            }
        }
        positions
    }

    /// The grid from `positions` (every interior column set), with the two bounding rows set
    /// to the side divisions themselves (exactly, not re-derived).
    pub(crate) fn finish(
        self,
        mut positions: Vec<DVec3>,
        clamped_samples: usize,
        samples: usize,
        searched_samples: usize,
    ) -> InitialGrid {
        let (rows, cols) = (self.m + 2, self.n + 2);
        for (c, (p, _)) in self.a.iter().enumerate() {
            positions[c] = *p;
        }
        for (c, (p, _)) in self.b.iter().enumerate() {
            positions[(rows - 1) * cols + c] = *p;
        }
        InitialGrid {
            nodes: NodeMatrix {
                rows,
                cols,
                periodic: false,
                positions,
            },
            sides: [
                self.row_first.xyz,
                self.col_last.xyz,
                self.row_last.xyz,
                self.col_first.xyz,
            ],
            clamped_samples,
            samples,
            searched_samples,
        }
    }
}

/// A triangle of `mesh` with vertex `v` (the first triangle when none has it).
pub(crate) fn triangle_at_vertex(mesh: &SurfaceMesh, v: u32) -> u32 {
    mesh.triangles()
        .iter()
        .position(|t| t.contains(&v))
        .map_or(0, |t| t as u32)
}

fn build(
    mesh: &SurfaceMesh,
    uv: &[DVec2],
    sides: &PatchSides,
    options: &InitialGridOptions,
    progress: &mut dyn FnMut(usize, usize) -> bool,
) -> Result<InitialGrid, InitialGridError> {
    let frame = Frame::new(mesh, uv, sides, options)?;
    let (n, m, cols) = (frame.n, frame.m, frame.n + 2);
    let locator = PlanarLocator::for_mesh(mesh, uv);
    let mut planar_edge = None;
    let mut positions = frame.boundary_columns();
    let (mut clamped_samples, mut samples) = (0, 0);
    let blended = frame.lines == LineShape::Blended;
    // How far the two bounding sides bow from their chords, blended across the lines.
    let bow_first = frame.col_first.bow(frame.a[0].1, frame.b[0].1);
    let bow_last = frame.col_last.bow(frame.a[n + 1].1, frame.b[n + 1].1);
    // The first walk starts at a triangle of the first corner; each line's first sample
    // walks from the previous line's.
    let mut line_start = triangle_at_vertex(mesh, frame.corner);
    let mut line = LineBuffer::default();
    for i in 1..=n {
        let (pa, ua) = frame.a[i];
        let (pb, ub) = frame.b[i];
        let across = i as f64 / (n + 1) as f64;
        let count = line_sample_count(ua.distance(ub), frame.eps, m, &mut || {
            *planar_edge.get_or_insert_with(|| mean_planar_edge(uv, mesh.triangles()))
        });
        line.start(pa, count);
        let (mut first_seg, mut last_seg) = (0, 0);
        let mut walk = locator.walker(line_start);
        for s in 1..count {
            let t = s as f64 / count as f64;
            let mut q = ua.lerp(ub, t);
            if blended {
                q += bow_first.at(&mut first_seg, t) * (1.0 - across)
                    + bow_last.at(&mut last_seg, t) * across;
            }
            let loc = walk.locate(q);
            if s == 1 {
                line_start = loc.triangle;
            }
            clamped_samples += usize::from(loc.clamped);
            line.push(surface_point(mesh, loc.triangle as usize, loc.barycentric));
        }
        line.push(pb);
        samples += count - 1;
        line.divide(m + 1, |r, p| positions[r * cols + i] = p);
        if !progress(i, n) {
            return Err(InitialGridError::Cancelled);
        }
    }
    let searched = locator.global_searches();
    Ok(frame.finish(positions, clamped_samples, samples, searched))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::line_samples::mean_planar_edge;
    use springgrid_geometry::CornerSpec;

    /// A flat 4 x 2 rectangle meshed 8 x 4, parameterized by its own x, y.
    fn rect() -> (SurfaceMesh, Vec<DVec2>) {
        let (nx, ny) = (8u32, 4u32);
        let mut p = Vec::new();
        for j in 0..=ny {
            for i in 0..=nx {
                p.push(DVec3::new(i as f64 * 0.5, j as f64 * 0.5, 0.0));
            }
        }
        let mut t = Vec::new();
        for j in 0..ny {
            for i in 0..nx {
                let a = j * (nx + 1) + i;
                t.push([a, a + 1, a + nx + 2]);
                t.push([a, a + nx + 2, a + nx + 1]);
            }
        }
        let uv = p.iter().map(|q| DVec2::new(q.x, q.y)).collect();
        (SurfaceMesh::new(p, t).unwrap(), uv)
    }

    #[test]
    fn rectangle_gives_a_uniform_lattice() {
        let (mesh, uv) = rect();
        let sides = PatchSides::new(&mesh, CornerSpec::Vertices([0, 8, 44, 36])).unwrap();
        let g = initial_grid(
            &mesh,
            &uv,
            &sides,
            &InitialGridOptions::DEFAULT.with_counts(7, 3),
        )
        .unwrap();
        assert_eq!((g.nodes.rows, g.nodes.cols), (5, 9));
        for r in 0..5 {
            for c in 0..9 {
                let want = DVec3::new(c as f64 * 0.5, r as f64 * 0.5, 0.0);
                assert!(
                    g.nodes.at(r, c).distance(want) < 1e-9,
                    "({r},{c}) {} vs {want}",
                    g.nodes.at(r, c)
                );
            }
        }
        assert_eq!(g.clamped_samples, 0);
        assert!((g.sides[0].length() - 4.0).abs() < 1e-12);
        assert!((g.sides[1].length() - 2.0).abs() < 1e-12);
    }

    #[test]
    fn second_pair_turns_the_grid() {
        let (mesh, uv) = rect();
        let sides = PatchSides::new(&mesh, CornerSpec::Vertices([0, 8, 44, 36])).unwrap();
        let opts = InitialGridOptions::DEFAULT
            .with_counts(3, 7)
            .with_line_pair(LinePair::Second);
        let g = initial_grid(&mesh, &uv, &sides, &opts).unwrap();
        assert_eq!((g.nodes.rows, g.nodes.cols), (9, 5));
        // Row 0 now lies on the right side x = 4.
        for c in 0..5 {
            assert!((g.nodes.at(0, c).x - 4.0).abs() < 1e-9);
        }
    }

    /// A plane patch whose left side bows inward: x from `0.6 sin(πy/2)` to 4, y in [0, 2].
    fn bowed() -> (SurfaceMesh, Vec<DVec2>) {
        let (nx, ny) = (16u32, 12u32);
        let mut p = Vec::new();
        for j in 0..=ny {
            let y = 2.0 * j as f64 / ny as f64;
            let left = 0.6 * (std::f64::consts::FRAC_PI_2 * y).sin();
            for i in 0..=nx {
                p.push(DVec3::new(
                    left + (4.0 - left) * i as f64 / nx as f64,
                    y,
                    0.0,
                ));
            }
        }
        let mut t = Vec::new();
        for j in 0..ny {
            for i in 0..nx {
                let a = j * (nx + 1) + i;
                t.push([a, a + 1, a + nx + 2]);
                t.push([a, a + nx + 2, a + nx + 1]);
            }
        }
        let uv = p.iter().map(|q| DVec2::new(q.x, q.y)).collect();
        (SurfaceMesh::new(p, t).unwrap(), uv)
    }

    #[test]
    fn blended_lines_stay_inside_a_bowed_domain() {
        let (mesh, uv) = bowed();
        // Rows along the bottom and top (x direction): the lines run from y = 0 to y = 2.
        let sides = PatchSides::new(&mesh, CornerSpec::Vertices([0, 16, 220, 204])).unwrap();
        let o = InitialGridOptions::DEFAULT.with_counts(9, 6);
        let straight =
            initial_grid(&mesh, &uv, &sides, &o.with_lines(LineShape::Straight)).unwrap();
        let blended = initial_grid(&mesh, &uv, &sides, &o).unwrap();
        assert!(straight.clamped_samples > 0);
        assert_eq!(blended.clamped_samples, 0);
        // The first interior line follows the bowed side: at mid-height it is pushed right.
        let mid = blended.nodes.at(blended.nodes.rows / 2, 1);
        let chord = straight.nodes.at(straight.nodes.rows / 2, 1);
        assert!(mid.x > chord.x + 0.2, "{mid} vs {chord}");
    }

    #[test]
    fn errors() {
        let (mesh, uv) = rect();
        let sides = PatchSides::new(&mesh, CornerSpec::Auto).unwrap();
        let o = InitialGridOptions::DEFAULT;
        assert!(matches!(
            initial_grid(&mesh, &uv, &sides, &o.with_counts(0, 3)),
            Err(InitialGridError::TooFewLines { .. })
        ));
        assert!(matches!(
            initial_grid(&mesh, &uv, &sides, &o.with_rho(0.2)),
            Err(InitialGridError::RhoOutOfRange { .. })
        ));
        assert!(matches!(
            initial_grid(&mesh, &uv[1..], &sides, &o),
            Err(InitialGridError::UvCountMismatch { .. })
        ));
    }

    /// The node matrices agree to `tol` relative to the grid's extent.
    fn assert_same_nodes(a: &InitialGrid, b: &InitialGrid, tol: f64) {
        assert_eq!((a.nodes.rows, a.nodes.cols), (b.nodes.rows, b.nodes.cols));
        let (lo, hi) = a.nodes.positions.iter().fold(
            (DVec3::splat(f64::INFINITY), DVec3::splat(f64::NEG_INFINITY)),
            |(lo, hi), p| (lo.min(*p), hi.max(*p)),
        );
        let scale = (hi - lo).length();
        for (k, (p, q)) in a.nodes.positions.iter().zip(&b.nodes.positions).enumerate() {
            assert!(p.distance(*q) <= tol * scale, "node {k}: {p} vs {q}");
        }
    }

    #[test]
    fn the_walk_gives_the_global_search_grid() {
        use crate::internals::initial_grid_by_global_search;
        for (mesh, uv, corners) in [
            (rect().0, rect().1, [0, 8, 44, 36]),
            (bowed().0, bowed().1, [0, 16, 220, 204]),
        ] {
            let sides = PatchSides::new(&mesh, CornerSpec::Vertices(corners)).unwrap();
            for lines in [LineShape::Straight, LineShape::Blended] {
                for pair in [LinePair::First, LinePair::Second] {
                    let o = InitialGridOptions::DEFAULT
                        .with_counts(9, 6)
                        .with_lines(lines)
                        .with_line_pair(pair);
                    let walked = initial_grid(&mesh, &uv, &sides, &o).unwrap();
                    let searched = initial_grid_by_global_search(&mesh, &uv, &sides, &o).unwrap();
                    assert_same_nodes(&walked, &searched, 1e-9);
                    assert_eq!(walked.samples, searched.samples);
                    assert_eq!(walked.clamped_samples, searched.clamped_samples);
                    // Before the walk every sample was a global search; now only those a
                    // walk cannot reach (across the bowed domain's concave side).
                    assert_eq!(searched.searched_samples, searched.samples);
                    assert!(
                        walked.searched_samples <= walked.clamped_samples + walked.nodes.cols,
                        "{} searched, {} clamped",
                        walked.searched_samples,
                        walked.clamped_samples
                    );
                }
            }
        }
    }

    #[test]
    fn a_tiny_rho_takes_a_bounded_number_of_samples() {
        let (mesh, uv) = bowed();
        let sides = PatchSides::new(&mesh, CornerSpec::Vertices([0, 16, 220, 204])).unwrap();
        let (n, m) = (9, 6);
        let o = InitialGridOptions::DEFAULT.with_counts(n, m);
        let reference = initial_grid(&mesh, &uv, &sides, &o).unwrap();
        // The cap: 64 per cell, or 16 per mean planar edge (about 0.2 here on lines 2 long).
        let edge = mean_planar_edge(&uv, mesh.triangles());
        let per_line = (64 * (m + 1)).max((16.0 * 2.0 / edge).ceil() as usize + 1);
        for rho in [1e-4, 1e-7, 1e-300, f64::MIN_POSITIVE, 5e-324] {
            let g = initial_grid(&mesh, &uv, &sides, &o.with_rho(rho)).unwrap();
            // Before the cap: about 2 (m + 1) / (rho 2) samples per line (7e8 at 1e-7).
            assert!(
                g.samples <= n * per_line,
                "rho {rho}: {} samples",
                g.samples
            );
            assert_same_nodes(&g, &reference, 1e-3);
        }
    }

    /// A parametric, doubly curved patch (the `patch` example's surface) meshed nu x nv.
    fn patch(nu: usize, nv: usize) -> (SurfaceMesh, Vec<DVec2>, [u32; 4]) {
        // Plane points: the mesh's own (u, v) scaled to the patch's size, a conformal-ish
        // stand-in for LSCM that keeps the unit tests free of the solver.
        let uv = (0..=nv)
            .flat_map(|j| {
                (0..=nu).map(move |i| {
                    DVec2::new(60.0 * i as f64 / nu as f64, 40.0 * j as f64 / nv as f64)
                })
            })
            .collect();
        let corners = springgrid::Example::corner_vertices(nu, nv);
        (springgrid::Example::Patch.mesh(nu, nv), uv, corners)
    }

    #[test]
    fn the_sample_cap_moves_no_node_measurably() {
        use crate::internals::initial_grid_by_global_search;
        let (mesh, uv, corners) = patch(60, 40);
        let sides = PatchSides::new(&mesh, CornerSpec::Vertices(corners)).unwrap();
        let o = InitialGridOptions::DEFAULT.with_counts(30, 20);
        let fine = o.with_rho(2e-3);
        let capped = initial_grid(&mesh, &uv, &sides, &fine).unwrap();
        let full = initial_grid_by_global_search(&mesh, &uv, &sides, &fine).unwrap();
        let default = initial_grid(&mesh, &uv, &sides, &o).unwrap();
        assert!(
            full.samples > 5 * capped.samples,
            "{} {}",
            full.samples,
            capped.samples
        );
        let edge = springgrid_geometry::Grid::mean_edge_length(&full.nodes.quad_grid());
        let moved = |g: &InitialGrid| {
            g.nodes
                .positions
                .iter()
                .zip(&full.nodes.positions)
                .map(|(p, q)| p.distance(*q))
                .fold(0.0, f64::max)
                / edge
        };
        // The cap's error is a fraction of the one Eq. (14) accepts at the default rho: both
        // shrink with the spacing, and the cap's spacing is several times finer.
        let (by_cap, by_default) = (moved(&capped), moved(&default));
        assert!(by_cap < 2e-4, "{by_cap} of an edge");
        assert!(by_cap < by_default / 3.0, "{by_cap} vs {by_default}");
    }

    #[test]
    fn rho_outside_the_paper_range_is_refused() {
        let (mesh, uv) = rect();
        let sides = PatchSides::new(&mesh, CornerSpec::Auto).unwrap();
        for rho in [
            0.0,
            -0.0,
            -1e-9,
            0.2,
            0.5,
            f64::NAN,
            f64::INFINITY,
            -f64::INFINITY,
        ] {
            let e = initial_grid(
                &mesh,
                &uv,
                &sides,
                &InitialGridOptions::DEFAULT.with_rho(rho),
            )
            .unwrap_err();
            assert!(matches!(e, InitialGridError::RhoOutOfRange { .. }), "{rho}");
            assert!(e.to_string().contains("(0, 0.2)"), "{e}");
        }
    }

    #[test]
    fn huge_counts_are_refused_before_any_allocation() {
        let (mesh, uv) = rect();
        let sides = PatchSides::new(&mesh, CornerSpec::Auto).unwrap();
        let max = usize::MAX;
        let limit = InitialGridOptions::MAX_NODES;
        for (n, m) in [
            (max, max),
            (max / 2, max / 2),
            (max - 1, 1),
            (1, max - 2),
            (max / 2, 3),
            (1 << 32, 1 << 32),
            (limit, 1),
        ] {
            let o = InitialGridOptions::DEFAULT.with_counts(n, m);
            let e = initial_grid(&mesh, &uv, &sides, &o).unwrap_err();
            assert_eq!(e, InitialGridError::TooManyNodes { n, m, limit }, "{n} {m}");
            // Whatever else is wrong: the counts are checked first.
            let far_too_many = vec![DVec2::ZERO; 1000 * uv.len()];
            let e = initial_grid(&mesh, &far_too_many, &sides, &o).unwrap_err();
            assert!(matches!(e, InitialGridError::TooManyNodes { .. }), "{e}");
        }
        // Just under the cap passes the count check (and fails on the parameterization).
        let huge_uv = vec![DVec2::ZERO; 1000 * uv.len()];
        let o = InitialGridOptions::DEFAULT.with_counts(limit / 4 - 2, 2);
        assert_eq!(
            initial_grid(&mesh, &huge_uv, &sides, &o).unwrap_err(),
            InitialGridError::UvCountMismatch {
                uv: huge_uv.len(),
                vertices: uv.len()
            }
        );
        let mut bad = uv.clone();
        bad[7].y = f64::NAN;
        assert_eq!(
            initial_grid(&mesh, &bad, &sides, &InitialGridOptions::DEFAULT).unwrap_err(),
            InitialGridError::NonFiniteParameterization { vertex: 7 }
        );
    }

    #[test]
    fn progress_counts_the_lines_and_cancels() {
        let (mesh, uv) = bowed();
        let sides = PatchSides::new(&mesh, CornerSpec::Vertices([0, 16, 220, 204])).unwrap();
        let o = InitialGridOptions::DEFAULT.with_counts(9, 6);
        let mut calls = Vec::new();
        let g = initial_grid_with_progress(&mesh, &uv, &sides, &o, &mut |done, total| {
            calls.push((done, total));
            true
        })
        .unwrap();
        assert_eq!(calls, (1..=9).map(|i| (i, 9)).collect::<Vec<_>>());
        assert_eq!(g, initial_grid(&mesh, &uv, &sides, &o).unwrap());
        let mut seen = 0;
        let e = initial_grid_with_progress(&mesh, &uv, &sides, &o, &mut |done, _| {
            seen = done;
            done < 3
        })
        .unwrap_err();
        assert_eq!((e, seen), (InitialGridError::Cancelled, 3));
    }
}
