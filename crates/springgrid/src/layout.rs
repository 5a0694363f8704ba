//! The first two stages per topology: the parameterization and the initial node matrix of a
//! four-sided patch (paper 5.1) or of a ring (7.1), with the curves its boundary rows and
//! columns are held on.

use springgrid_connect::{DiagonalPhase, Pattern};
use springgrid_geometry::{
    CornerSpec, DVec2, NodeMatrix, PatchSides, Polyline, SurfaceIndex, SurfaceMesh, curve_vertices,
};
use springgrid_initial::{
    InitialGridOptions, LinePair, LoopDivision, RingGridOptions, RowSpacing,
    initial_grid_with_progress, ring_grid_with_progress,
};
use springgrid_lscm::{annulus_map, lscm};

use crate::error::GridError;
use crate::options::{GridOptions, GridSize, SizeControl, Topology};
use crate::pipeline::{Resolved, Stage};

/// The node matrix with what holds its boundary, and the plane the filter works in.
#[derive(Debug, Clone)]
pub(crate) struct Layout {
    pub nodes: NodeMatrix,
    /// Curves boundary nodes are held on.
    pub curves: Vec<Polyline>,
    /// Curve of row 0, the last column, the last row, column 0 (`None`: no curve, a ring's
    /// columns).
    pub sides: [Option<u32>; 4],
    /// Whether the four matrix corners are held on their points.
    pub fixed_corners: bool,
    /// Points inside merged sides (paper 7.2): each holds its nearest boundary node.
    pub side_points: Vec<springgrid_geometry::DVec3>,
    pub resolved: Resolved,
    /// Per mesh vertex, its parameter-plane point (patch: LSCM; ring: `(θ, ρ)` scaled to the
    /// ring's mean circumference), and the period of the first coordinate for a ring.
    pub plane: Plane,
    /// Largest angle distortion of the LSCM map, radians (patches only).
    pub distortion: Option<f64>,
}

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
    pub fn project(
        &self,
        mesh: &SurfaceMesh,
        index: &SurfaceIndex,
        pts: &[springgrid_geometry::DVec3],
    ) -> Vec<DVec2> {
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

/// The topology the options ask for, or the one the mesh has.
pub(crate) fn resolve_topology(
    mesh: &SurfaceMesh,
    topology: Topology,
    corners: CornerSpec,
) -> Result<Topology, GridError> {
    let loops = mesh.boundary_loops().len();
    match (topology, loops) {
        (Topology::Auto, 2) => Ok(Topology::Ring),
        (Topology::Auto, 1) => Ok(if corners == CornerSpec::Auto && looks_three_sided(mesh) {
            Topology::ThreeSided
        } else {
            Topology::Patch
        }),
        (Topology::Ring, 2) | (Topology::Patch | Topology::ThreeSided, 1) => Ok(topology),
        (Topology::Auto, n) => Err(GridError::InvalidInput(format!(
            "the surface has {n} boundary loops: springgrid grids a patch (one loop) or a ring \
             (two); trim holes with trim curves on the untrimmed surface instead"
        ))),
        (t, n) => Err(GridError::InvalidInput(format!(
            "topology '{}' needs {} boundary loop(s), the surface has {n}",
            t.name(),
            if t == Topology::Ring { 2 } else { 1 }
        ))),
    }
}

/// Three curve vertices and nothing near a fourth corner: the fourth-sharpest boundary turn is
/// under [`THREE_SIDED_FOURTH_TURN`], so a four-sided patch with one obtuse corner (a turn of
/// 10°, say, below the 15° of a curve vertex) stays a patch.
fn looks_three_sided(mesh: &SurfaceMesh) -> bool {
    if curve_vertices(mesh).len() != 3 {
        return false;
    }
    let sums = mesh.angle_sums();
    let mut turns: Vec<f64> = mesh.boundary_loops()[0]
        .iter()
        .map(|&v| (sums[v as usize] - std::f64::consts::PI).abs())
        .collect();
    turns.sort_by(|a, b| b.total_cmp(a));
    turns.get(3).is_none_or(|&t| t < THREE_SIDED_FOURTH_TURN)
}

/// The largest fourth-sharpest boundary turn (radians) of a surface taken as three-sided (5°).
const THREE_SIDED_FOURTH_TURN: f64 = 5.0 * std::f64::consts::PI / 180.0;

/// The corners of a three-sided surface as a patch: its three curve vertices and the middle
/// (by length) of its longest side.
fn three_sided_corners(mesh: &SurfaceMesh) -> Result<CornerSpec, GridError> {
    let c = curve_vertices(mesh);
    if c.len() != 3 {
        return Err(GridError::InvalidInput(format!(
            "a three-sided surface has three corners (boundary turns over 15°), this one has {}: \
             grid it as a patch, with corners if need be",
            c.len()
        )));
    }
    let lp = &mesh.boundary_loops()[0];
    let at = |v: u32| lp.iter().position(|&w| w == v).unwrap_or(0);
    let p = |v: u32| mesh.positions()[v as usize];
    let mut best: Option<(f64, u32, usize)> = None;
    for k in 0..3 {
        let (s, e) = (at(c[k]), at(c[(k + 1) % 3]));
        let chain: Vec<u32> = (0..lp.len())
            .map(|i| lp[(s + i) % lp.len()])
            .take((e + lp.len() - s) % lp.len() + 1)
            .collect();
        let len: f64 = chain.windows(2).map(|w| p(w[0]).distance(p(w[1]))).sum();
        if chain.len() < 3 {
            continue;
        }
        // The chain vertex nearest half its length.
        let mut run = 0.0;
        let mut mid = (f64::INFINITY, chain[1]);
        for w in chain.windows(2) {
            run += p(w[0]).distance(p(w[1]));
            let d = (run - 0.5 * len).abs();
            if d < mid.0 && w[1] != chain[chain.len() - 1] {
                mid = (d, w[1]);
            }
        }
        if best.is_none_or(|b| len > b.0) {
            best = Some((len, mid.1, k));
        }
    }
    let (_, mid, k) = best.ok_or_else(|| {
        GridError::InvalidInput("the three-sided surface's sides are too short to split".into())
    })?;
    // Corners in loop order: the side k runs from c[k] to c[k+1]; mid sits between them.
    Ok(CornerSpec::Vertices([
        c[k],
        mid,
        c[(k + 1) % 3],
        c[(k + 2) % 3],
    ]))
}

/// The four-sided patch: LSCM, then the initial grid of section 5.1. A three-sided surface
/// is the patch with its longest side split at its middle.
pub(crate) fn patch_layout(
    mesh: &SurfaceMesh,
    options: &GridOptions,
    topology: Topology,
    progress: &mut dyn FnMut(Stage, usize, f64) -> bool,
) -> Result<Layout, GridError> {
    let corners = if topology == Topology::ThreeSided {
        three_sided_corners(mesh)?
    } else {
        options.corners
    };
    let sides = PatchSides::new(mesh, corners)?;
    crate::pipeline::go(progress, Stage::Parameterization)?;
    let param = lscm(mesh, &options.lscm)?;
    let distortion = springgrid_lscm::angle_distortion(mesh, &param.uv).max_abs;

    crate::pipeline::go(progress, Stage::InitialGrid)?;
    let side_len: Vec<f64> = sides
        .sides
        .iter()
        .map(|s| {
            s.windows(2)
                .map(|w| mesh.positions()[w[0] as usize].distance(mesh.positions()[w[1] as usize]))
                .sum()
        })
        .collect();
    let line_pair =
        options
            .line_pair
            .unwrap_or(if side_len[0] + side_len[2] >= side_len[1] + side_len[3] {
                LinePair::First
            } else {
                LinePair::Second
            });
    let k = if line_pair == LinePair::First { 0 } else { 1 };
    // Corner angles, in matrix orientation: (0,0), (0,n+1), (m+1,n+1), (m+1,0).
    let sums = mesh.angle_sums();
    let angle = |j: usize| sums[sides.corners[(k + j) % 4] as usize];
    let (row_len, col_len) = (
        (side_len[k] + side_len[k + 2]) / 2.0,
        (side_len[(k + 1) % 4] + side_len[(k + 3) % 4]) / 2.0,
    );
    let (n, m_ideal) = counts(options.size, options.pattern, row_len, col_len);
    let phase = options.phase.unwrap_or(match options.pattern {
        // One diagonal direction splits two opposite corners: split the pair that leaves the
        // smaller corner angle unsplit (an obtuse corner in one triangle is a sliver).
        Pattern::M3 => {
            let unsplit = |phase| {
                let split = Pattern::M3.split_corners(phase, 0);
                (0..4).filter(|&j| !split[j]).map(angle).fold(0.0, f64::max)
            };
            if unsplit(DiagonalPhase::Rising) <= unsplit(DiagonalPhase::Falling) {
                DiagonalPhase::Rising
            } else {
                DiagonalPhase::Falling
            }
        }
        _ if angle(0) >= angle(1) => DiagonalPhase::Rising,
        _ => DiagonalPhase::Falling,
    });
    let pick_m = |m_ideal: f64| match (options.size, options.pattern, options.phase) {
        (GridSize::EdgeLength(_), Pattern::M4, None) => {
            // Row m (the last cell row) is rising when m is even and row 0 rises (M4
            // alternates); rising splits corner (m+1, n+1), falling splits (m+1, 0).
            let want_rising_last = angle(2) >= angle(3);
            let rising_first = phase == DiagonalPhase::Rising;
            let parity_ok = |m: usize| ((m % 2 == 0) == rising_first) == want_rising_last;
            let base = m_ideal.round().max(1.0) as usize;
            if parity_ok(base) {
                base
            } else if (m_ideal - (base as f64 - 1.0)).abs() < (m_ideal - (base as f64 + 1.0)).abs()
                && base > 1
            {
                base - 1
            } else {
                base + 1
            }
        }
        _ => m_ideal.round().max(1.0) as usize,
    };
    let m = pick_m(m_ideal);
    let mut build = |n: usize, m: usize| {
        check_counts(
            n,
            m,
            n.saturating_add(2).saturating_mul(m.saturating_add(2)),
            options,
        )?;
        let init_opts = InitialGridOptions {
            n,
            m,
            rho: options.rho,
            line_pair,
            lines: options.lines,
        };
        Ok::<_, GridError>(initial_grid_with_progress(
            mesh,
            &param.uv,
            &sides,
            &init_opts,
            &mut line_progress(progress),
        )?)
    };
    let mut initial = build(n, m)?;
    let (mut n, mut m) = (n, m);
    // Counts from the surface (issue: grids that grade): the first grid's curves measure how
    // the surface narrows; beyond the grading ratio the cells grade with it (Eqs. 15-17) and
    // the counts follow the harmonic mean of the curve lengths, which keeps the mean edge at
    // the request when cell size follows the local width.
    let curves = CurveLengths::of(&initial.nodes);
    let ratio = curves.ratio();
    let size_control = match (options.size_control, options.size) {
        (SizeControl::On, _) => true,
        (SizeControl::Auto, GridSize::EdgeLength(_)) => ratio > GridOptions::GRADING_RATIO,
        _ => false,
    };
    if size_control {
        if let GridSize::EdgeLength(l) = options.size {
            let (along, across) = pattern_steps(options.pattern, l);
            let graded_n = ((curves.rows_harmonic / along).round() as usize)
                .saturating_sub(1)
                .max(1);
            let graded_m = pick_m((curves.columns_harmonic / across - 1.0).max(1.0));
            if (graded_n, graded_m) != (n, m) {
                (n, m) = (graded_n, graded_m);
                initial = build(n, m)?;
            }
        }
    }
    Ok(Layout {
        nodes: initial.nodes,
        curves: initial.sides.to_vec(),
        sides: [Some(0), Some(1), Some(2), Some(3)],
        fixed_corners: true,
        side_points: sides
            .merged
            .iter()
            .map(|&v| mesh.positions()[v as usize])
            .collect(),
        resolved: Resolved {
            topology,
            n,
            m,
            line_pair,
            phase,
            pattern: options.pattern,
            size_control,
            curve_ratio: ratio,
            counts_tried: 1,
        },
        plane: Plane {
            uv: param.uv,
            period: None,
        },
        distortion: Some(distortion),
    })
}

/// The ring: the cylinder map, then the initial grid of section 7.1 with the count around
/// from the edge length and the number of rings from the conformal modulus.
pub(crate) fn ring_layout(
    mesh: &SurfaceMesh,
    options: &GridOptions,
    progress: &mut dyn FnMut(Stage, usize, f64) -> bool,
) -> Result<Layout, GridError> {
    crate::pipeline::go(progress, Stage::Parameterization)?;
    let map = annulus_map(mesh)?;
    crate::pipeline::go(progress, Stage::InitialGrid)?;
    let mean_circumference = 0.5 * (mesh.loop_length(0) + mesh.loop_length(1));
    let phase = options.phase.unwrap_or(DiagonalPhase::Rising);
    // Rows per node around for square cells in the cylinder map, or equilateral rows √3/2 of
    // a cell apart for triangles, and diagonal squares for the diagrid.
    let rows_per_col = match options.pattern {
        Pattern::M1 | Pattern::M2 => 1.0,
        Pattern::M3 | Pattern::M4 => 2.0 / 3f64.sqrt(),
    } / map.period;
    let m_for = |n: usize| {
        ((n as f64 * rows_per_col).round() as usize)
            .saturating_sub(1)
            .max(1)
    };
    let even = |n: usize| {
        if options.pattern == Pattern::M2 && n % 2 == 1 {
            n + 1
        } else {
            n
        }
    };
    let mut build = |n: usize, m: usize| {
        ring_grid_with_progress(
            mesh,
            &map,
            &RingGridOptions {
                n,
                m,
                spacing: RowSpacing::Conformal,
                division: LoopDivision::Conformal,
                rho: options.rho,
            },
            &mut line_progress(progress),
        )
    };
    let (n, m, ring) = match options.size {
        GridSize::Counts { n, .. } if n < 3 => {
            return Err(GridError::InvalidOptions(format!(
                "n = {n}: a ring needs at least 3 nodes around"
            )));
        }
        GridSize::Counts { n, m } => {
            check_counts(n, m, n.saturating_mul(m.saturating_add(2)), options)?;
            (n, m, build(n, m)?)
        }
        GridSize::EdgeLength(l) => {
            // Start from the mean loop length, then rescale by the mean edge the relaxed
            // pattern will have: its matrix cells' sides, w around and h across, become
            // equilateral triangles of side w (h = √3/2 w), squares of side w, or diamonds
            // of side √2 w.
            let along = match options.pattern {
                Pattern::M2 => l / std::f64::consts::SQRT_2,
                _ => l,
            };
            let relaxed_per_matrix_edge = match options.pattern {
                Pattern::M1 => 1.0,
                Pattern::M2 => std::f64::consts::SQRT_2,
                Pattern::M3 | Pattern::M4 => 2.0 / (1.0 + 3f64.sqrt() / 2.0),
            };
            let mut n = even(((mean_circumference / along).round() as usize).max(3));
            check_counts(
                n,
                m_for(n),
                n.saturating_mul(m_for(n).saturating_add(2)),
                options,
            )?;
            let mut ring = build(n, m_for(n))?;
            for _ in 0..3 {
                let mean = ring.nodes.quad_grid().mean_edge_length() * relaxed_per_matrix_edge;
                let next = even(((n as f64 * mean / l).round() as usize).max(3));
                if next == n {
                    break;
                }
                n = next;
                check_counts(
                    n,
                    m_for(n),
                    n.saturating_mul(m_for(n).saturating_add(2)),
                    options,
                )?;
                ring = build(n, m_for(n))?;
            }
            (n, m_for(n), ring)
        }
    };
    let scale = mean_circumference / map.period;
    let uv = map
        .angular
        .iter()
        .zip(&map.radial)
        .map(|(&t, &r)| DVec2::new(t * scale, r * scale))
        .collect();
    Ok(Layout {
        nodes: ring.nodes,
        curves: ring.loops.to_vec(),
        sides: [Some(0), None, Some(1), None],
        fixed_corners: false,
        side_points: Vec::new(),
        resolved: Resolved {
            topology: Topology::Ring,
            n,
            m,
            line_pair: LinePair::First,
            phase,
            pattern: options.pattern,
            size_control: options.size_control == SizeControl::On,
            curve_ratio: 1.0,
            counts_tried: 1,
        },
        plane: Plane {
            uv,
            period: Some(map.period * scale),
        },
        distortion: None,
    })
}

/// The initial grid's per-line progress as the pipeline reports it: `(Stage::InitialGrid,
/// lines done, fraction done)`.
pub(crate) fn line_progress<'a>(
    progress: &'a mut dyn FnMut(Stage, usize, f64) -> bool,
) -> impl FnMut(usize, usize) -> bool + 'a {
    move |done, total| progress(Stage::InitialGrid, done, done as f64 / total.max(1) as f64)
}

/// The most lines, polylines or nodes around a size request may give (as for explicit counts).
pub const MAX_COUNT: usize = 5000;

/// Memory per grid node, bytes: measured on the built-in patch from 8k to 32k nodes (peak
/// resident size of the whole `generate` command, output included).
pub(crate) const BYTES_PER_NODE: f64 = 1000.0;
/// Time per grid node, seconds, on one core: measured as above.
pub(crate) const SECONDS_PER_NODE: f64 = 70e-6;

/// Refuses counts beyond [`MAX_COUNT`] or an estimated node count beyond the options' cap,
/// before anything proportional to them is allocated.
pub(crate) fn check_counts(
    n: usize,
    m: usize,
    nodes: usize,
    options: &GridOptions,
) -> Result<(), GridError> {
    if n > MAX_COUNT || m > MAX_COUNT || nodes > options.max_nodes {
        return Err(GridError::TooLarge {
            edge_length: match options.size {
                GridSize::EdgeLength(l) => Some(l),
                GridSize::Counts { .. } => None,
            },
            n,
            m,
            nodes,
            max_nodes: options.max_nodes,
        });
    }
    Ok(())
}

/// The lengths of a node matrix's grid curves: its columns (the `n + 2` curves across the
/// divided pair of sides) and its rows (the `m + 2` curves along them).
struct CurveLengths {
    rows: Vec<f64>,
    columns: Vec<f64>,
    rows_harmonic: f64,
    columns_harmonic: f64,
}

impl CurveLengths {
    fn of(m: &NodeMatrix) -> Self {
        let row = |r: usize| {
            (1..m.cols)
                .map(|c| m.at(r, c).distance(m.at(r, c - 1)))
                .sum::<f64>()
        };
        let column = |c: usize| {
            (1..m.rows)
                .map(|r| m.at(r, c).distance(m.at(r - 1, c)))
                .sum::<f64>()
        };
        let rows: Vec<f64> = (0..m.rows).map(row).collect();
        let columns: Vec<f64> = (0..m.cols).map(column).collect();
        let harmonic = |v: &[f64]| v.len() as f64 / v.iter().map(|x| 1.0 / x).sum::<f64>();
        Self {
            rows_harmonic: harmonic(&rows),
            columns_harmonic: harmonic(&columns),
            rows,
            columns,
        }
    }

    /// Longest over shortest curve, across or along, whichever is larger.
    fn ratio(&self) -> f64 {
        let r = |v: &[f64]| {
            let max = v.iter().copied().fold(0.0, f64::max);
            let min = v.iter().copied().fold(f64::INFINITY, f64::min);
            if min > 0.0 { max / min } else { 1.0 }
        };
        r(&self.rows).max(r(&self.columns))
    }
}

/// The step along the rows and across them of a pattern's cells at edge length `l`.
fn pattern_steps(pattern: Pattern, l: f64) -> (f64, f64) {
    match pattern {
        Pattern::M1 => (l, l),
        // The diamond edge is a cell diagonal.
        Pattern::M2 => (l / std::f64::consts::SQRT_2, l / std::f64::consts::SQRT_2),
        // Equilateral rows are √3/2 L apart.
        Pattern::M3 | Pattern::M4 => (l, l * 3f64.sqrt() / 2.0),
    }
}

/// `(n, m)` for a size request: `n` from the row sides, `m` (unrounded) from the column sides.
fn counts(size: GridSize, pattern: Pattern, row_len: f64, col_len: f64) -> (usize, f64) {
    match size {
        GridSize::Counts { n, m } => (n, m as f64),
        GridSize::EdgeLength(l) => {
            let (along, across) = pattern_steps(pattern, l);
            let n = ((row_len / along).round() as usize)
                .saturating_sub(1)
                .max(1);
            let m = (col_len / across - 1.0).max(1.0);
            (n, m)
        }
    }
}
