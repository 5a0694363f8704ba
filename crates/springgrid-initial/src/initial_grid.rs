//! The initial structured quad grid (paper section 5.1, Fig. 13): one pair of opposite sides
//! divided into `n + 1` segments, straight lines between matching points in the LSCM plane,
//! each line sampled at spacing `ε` (Eq. 14), located in its planar triangle and mapped back
//! to 3D by barycentric interpolation (Fig. 14), then every polyline divided into `m + 1`.

use std::fmt;

use serde::{Deserialize, Serialize};
use springgrid_geometry::{DVec2, DVec3, NodeMatrix, PatchSides, Polyline, SurfaceMesh};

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
    /// `ρ` is outside `(0, 0.2)`.
    RhoOutOfRange { rho: f64 },
    /// The parameterization does not match the mesh.
    UvCountMismatch { uv: usize, vertices: usize },
    /// Two matching side points coincide in the plane, so a line has no direction.
    DegenerateLine { line: usize },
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
            Self::DegenerateLine { line } => write!(
                f,
                "line {line} has zero length in the parameter plane: the opposite sides touch; choose other corners"
            ),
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
}

/// Builds the initial grid of section 5.1 on `mesh` with parameterization `uv`.
///
/// `uv` holds one parameter-plane point per mesh vertex (from LSCM). Cost: `O(F)` to index
/// the plane plus `O(n (m + 1) / ρ)` samples, each located in `O(1)` expected time.
///
/// # Errors
/// [`InitialGridError`] for bad counts, `ρ` out of range, or a `uv` of the wrong length.
pub fn initial_grid(
    mesh: &SurfaceMesh,
    uv: &[DVec2],
    sides: &PatchSides,
    options: &InitialGridOptions,
) -> Result<InitialGrid, InitialGridError> {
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
    if !(rho > 0.0 && rho < 0.2) {
        return Err(InitialGridError::RhoOutOfRange { rho });
    }
    if uv.len() != mesh.positions().len() {
        return Err(InitialGridError::UvCountMismatch {
            uv: uv.len(),
            vertices: mesh.positions().len(),
        });
    }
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
    // Matrix orientation: row 0 on side k, row m+1 on side k+2 (reversed), column 0 on side
    // k+3 (reversed), column n+1 on side k+1.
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
    // Eq. (14): sample spacing on every line.
    let eps = rho * d_min / (m + 1) as f64;

    let locator = PlanarLocator::new(uv, mesh.triangles());
    let rows = m + 2;
    let cols = n + 2;
    let mut positions = vec![DVec3::ZERO; rows * cols];
    let mut clamped_samples = 0;
    let mut samples = 0;
    let set_column = |c: usize, pts: &[DVec3], positions: &mut Vec<DVec3>| {
        for (r, p) in pts.iter().enumerate() {
            positions[r * cols + c] = *p;
        }
    };
    let first: Vec<DVec3> = col_first.xyz.divide(m + 1);
    set_column(0, &first, &mut positions);
    let last: Vec<DVec3> = col_last.xyz.divide(m + 1);
    set_column(n + 1, &last, &mut positions);
    let (left_0, left_1) = (a[0].1, b[0].1);
    let (right_0, right_1) = (a[n + 1].1, b[n + 1].1);
    for i in 1..=n {
        let (pa, ua) = a[i];
        let (pb, ub) = b[i];
        let across = i as f64 / (n + 1) as f64;
        let count = ((ua.distance(ub) / eps).ceil() as usize).max(m + 1);
        let mut line = Vec::with_capacity(count + 1);
        line.push(pa);
        for s in 1..count {
            let t = s as f64 / count as f64;
            let mut q = ua.lerp(ub, t);
            if lines == LineShape::Blended {
                // How far the two bounding sides bow from their chords at t, blended.
                let bow_left = col_first.uv_at(t) - left_0.lerp(left_1, t);
                let bow_right = col_last.uv_at(t) - right_0.lerp(right_1, t);
                q += bow_left * (1.0 - across) + bow_right * across;
            }
            let loc = locator.locate(q);
            clamped_samples += usize::from(loc.clamped);
            line.push(surface_point(mesh, loc.triangle as usize, loc.barycentric));
        }
        line.push(pb);
        samples += count - 1;
        let pts = Polyline::new(line).divide(m + 1);
        set_column(i, &pts, &mut positions);
    }
    // Row ends are the side divisions themselves (exactly, not re-derived).
    for (c, (p, _)) in a.iter().enumerate() {
        positions[c] = *p;
    }
    for (c, (p, _)) in b.iter().enumerate() {
        positions[(rows - 1) * cols + c] = *p;
    }
    Ok(InitialGrid {
        nodes: NodeMatrix {
            rows,
            cols,
            periodic: false,
            positions,
        },
        sides: [row_first.xyz, col_last.xyz, row_last.xyz, col_first.xyz],
        clamped_samples,
        samples,
    })
}

#[cfg(test)]
mod tests {
    use super::*;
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
}
