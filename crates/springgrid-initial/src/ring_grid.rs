//! The initial grid of a ringed surface (paper section 7.1): both boundary loops divided into
//! `n` segments from matching start points, `n` lines between matching points, each divided
//! into `m + 1`; the periodic `(m + 2) x n` node matrix (no seam, no duplicated nodes).
//!
//! The lines are straight in the ring's cylinder map ([`AnnulusMap`], computed by
//! `springgrid_lscm::annulus_map`),
//! where both loops are straight, so every line stays on the surface.

use serde::{Deserialize, Serialize};
use springgrid_geometry::{AnnulusMap, unwrap_near};
use springgrid_geometry::{DVec2, DVec3, NO_NEIGHBOUR, NodeMatrix, Polyline, SurfaceMesh};

use crate::InitialGridError;
use crate::initial_grid::{triangle_at_vertex, validate};
use crate::line_samples::{LineBuffer, line_sample_count, mean_planar_edge};
use crate::point_location::{Location, PlanarLocator, Walker, surface_point};

/// Where the `m` interior rings sit along each line.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
pub enum RowSpacing {
    /// Equal steps of the conformal radial coordinate: cells stay near-square in the cylinder
    /// map, so their size grades with the ring's circumference.
    #[default]
    Conformal,
    /// Equal 3D arc lengths along each line, as the paper divides them.
    ArcLength,
}

/// How the two loops are divided into `n` segments.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
pub enum LoopDivision {
    /// Equal steps of the cylinder map's angle θ on both loops: every line is straight up the
    /// cylinder, so cells start near-square however off-centre the loops are.
    #[default]
    Conformal,
    /// Equal 3D arc lengths on each loop, as the paper divides them: on an off-centre ring
    /// the lines slant in the cylinder map and the initial cells shear.
    ArcLength,
}

/// Options of [`ring_grid`].
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct RingGridOptions {
    /// Nodes around each ring (the matrix has `n` columns), at least 3. Default: 48.
    pub n: usize,
    /// Interior rings (the matrix has `m + 2` rows), at least 1. Default: 12.
    pub m: usize,
    /// Row spacing along the lines. Default: [`RowSpacing::Conformal`].
    pub spacing: RowSpacing,
    /// Division of the loops. Default: [`LoopDivision::Conformal`].
    pub division: LoopDivision,
    /// Sampling factor `ρ` of Eq. (14) for [`RowSpacing::ArcLength`]. Default: 0.1.
    pub rho: f64,
}

impl RingGridOptions {
    /// All defaults.
    pub const DEFAULT: Self = Self {
        n: 48,
        m: 12,
        spacing: RowSpacing::Conformal,
        division: LoopDivision::Conformal,
        rho: 0.1,
    };

    /// Sets the counts.
    pub const fn with_counts(mut self, n: usize, m: usize) -> Self {
        self.n = n;
        self.m = m;
        self
    }

    /// Sets the loop division.
    pub const fn with_division(mut self, division: LoopDivision) -> Self {
        self.division = division;
        self
    }

    /// Sets the row spacing.
    pub const fn with_spacing(mut self, spacing: RowSpacing) -> Self {
        self.spacing = spacing;
        self
    }
}

impl Default for RingGridOptions {
    fn default() -> Self {
        Self::DEFAULT
    }
}

/// The initial grid of a ring.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct RingGrid {
    /// The periodic `(m + 2) x n` node matrix: row 0 on the inner loop, row `m + 1` on the
    /// outer loop; columns run so that the matrix cells are counter-clockwise.
    pub nodes: NodeMatrix,
    /// The two loops as closed 3D polylines (last point equal to the first), `[inner, outer]`.
    pub loops: [Polyline; 2],
}

/// Builds the initial grid of a ring on `mesh` with its cylinder map `map`.
///
/// # Runtime
/// `O(F)` to lay out the cylinder plane, then `O(n m)` located points (`O(n m / ρ)` samples
/// for [`RowSpacing::ArcLength`], capped as in [`crate::initial_grid`]), each found by walking
/// from the previous point of its line.
///
/// # Errors
/// [`InitialGridError::TooFewLines`] for `n < 3` or `m < 1`;
/// [`InitialGridError::TooManyNodes`] when `(m + 2) n` exceeds
/// [`crate::InitialGridOptions::MAX_NODES`] (checked before any allocation);
/// [`InitialGridError::RhoOutOfRange`]; [`InitialGridError::UvCountMismatch`] when the map
/// does not belong to the mesh; [`InitialGridError::NonFiniteParameterization`].
pub fn ring_grid(
    mesh: &SurfaceMesh,
    map: &AnnulusMap,
    options: &RingGridOptions,
) -> Result<RingGrid, InitialGridError> {
    ring_grid_with_progress(mesh, map, options, &mut |_, _| true)
}

/// [`ring_grid`] reporting progress: `progress(lines_done, lines_total)` after each of the
/// `n` lines (`lines_total = n`); returning `false` stops with [`InitialGridError::Cancelled`].
///
/// # Errors
/// As [`ring_grid`], and [`InitialGridError::Cancelled`].
pub fn ring_grid_with_progress(
    mesh: &SurfaceMesh,
    map: &AnnulusMap,
    options: &RingGridOptions,
    progress: &mut dyn FnMut(usize, usize) -> bool,
) -> Result<RingGrid, InitialGridError> {
    build(mesh, map, options, Locate::Walk, progress)
}

/// How the ring's points are located: walking (the default), or a global search each (the
/// reference the walk is tested against).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Locate {
    Walk,
    #[cfg(test)]
    Global,
}

fn build(
    mesh: &SurfaceMesh,
    map: &AnnulusMap,
    options: &RingGridOptions,
    how: Locate,
    progress: &mut dyn FnMut(usize, usize) -> bool,
) -> Result<RingGrid, InitialGridError> {
    let RingGridOptions {
        n,
        m,
        spacing,
        division,
        rho,
    } = *options;
    if n < 3 || m == 0 {
        return Err(InitialGridError::TooFewLines { n, m });
    }
    let v_count = mesh.positions().len();
    validate(
        (n, m),
        m.checked_add(2).and_then(|rows| rows.checked_mul(n)),
        Some(rho),
        (map.angular.len().min(map.radial.len()), v_count),
        (map.angular.len() == map.radial.len())
            .then(|| map.angular.iter().zip(&map.radial))
            .into_iter()
            .flatten()
            .map(|(a, r)| a.is_finite() && r.is_finite()),
    )?;
    if map.angular.len() != v_count || map.radial.len() != v_count {
        return Err(InitialGridError::UvCountMismatch {
            uv: map.angular.len().max(map.radial.len()),
            vertices: v_count,
        });
    }
    let period = map.period;
    let loops = mesh.boundary_loops();
    let inner = LoopCurve::new(mesh, map, &loops[map.inner_loop], None);
    let outer = LoopCurve::new(mesh, map, &loops[map.outer_loop], Some(inner.angle[0]));
    let (a, b) = match division {
        LoopDivision::Conformal => (inner.divide_angle(n), outer.divide_angle(n)),
        LoopDivision::ArcLength => (inner.divide(n), outer.divide(n)),
    };

    // The cylinder plane (θ, ρ): every triangle unwrapped on its own, then copied one period
    // either side so that any θ in [0, P) falls inside a copy.
    let f_count = mesh.triangles().len();
    let angles: Vec<[f64; 3]> = (0..f_count).map(|t| map.triangle_angles(mesh, t)).collect();
    let mut plane = Vec::with_capacity(9 * f_count);
    let mut plane_tris = Vec::with_capacity(3 * f_count);
    for shift in [-period, 0.0, period] {
        for (t, th) in angles.iter().enumerate() {
            let tri = mesh.triangles()[t];
            let base = plane.len() as u32;
            for k in 0..3 {
                plane.push(DVec2::new(th[k] + shift, map.radial[tri[k] as usize]));
            }
            plane_tris.push([base, base + 1, base + 2]);
        }
    }
    let neighbours = cylinder_neighbours(mesh, &angles, period);
    let locator = PlanarLocator::with_neighbours(&plane, &plane_tris, neighbours);
    let wrap = |q: DVec2| DVec2::new(q.x.rem_euclid(period), q.y);
    let lift =
        |loc: Location| surface_point(mesh, loc.triangle as usize % f_count, loc.barycentric);
    let locate = |walk: &mut Walker<'_, '_>, q: DVec2| match how {
        Locate::Walk => walk.locate(wrap(q)),
        #[cfg(test)]
        Locate::Global => locator.locate(wrap(q)),
    };

    let rows = m + 2;
    let mut positions = vec![DVec3::ZERO; rows * n];
    // Eq. (14) spacing for arc-length division: the shortest line in the plane.
    let lines: Vec<(DVec2, DVec2)> = (0..n)
        .map(|j| {
            let ua = DVec2::new(a[j].1, 0.0);
            let ub = DVec2::new(unwrap_near(b[j].1, a[j].1, period), 1.0);
            (ua, ub)
        })
        .collect();
    let d_min = lines
        .iter()
        .map(|(p, q)| p.distance(*q))
        .fold(f64::INFINITY, f64::min);
    let eps = rho * d_min / (m + 1) as f64;
    let mut planar_edge = None;
    // Each line's walk starts where the previous line's first point was found; the first at a
    // triangle of the inner loop, in the copy that holds its angle in [0, P).
    let mut line_start = {
        let v = loops[map.inner_loop][0];
        let t = triangle_at_vertex(mesh, v) as usize;
        let k = mesh.triangles()[t]
            .iter()
            .position(|&w| w == v)
            .unwrap_or(0);
        let theta = angles[t][k];
        let copy = (1.0 + (theta.rem_euclid(period) - theta) / period).round();
        copy.clamp(0.0, 2.0) as u32 * f_count as u32 + t as u32
    };
    let mut samples = LineBuffer::default();
    for (j, &(ua, ub)) in lines.iter().enumerate() {
        positions[j] = a[j].0;
        positions[(rows - 1) * n + j] = b[j].0;
        let mut walk = locator.walker(line_start);
        match spacing {
            RowSpacing::Conformal => {
                for r in 1..=m {
                    let loc = locate(&mut walk, ua.lerp(ub, r as f64 / (m + 1) as f64));
                    if r == 1 {
                        line_start = loc.triangle;
                    }
                    positions[r * n + j] = lift(loc);
                }
            }
            RowSpacing::ArcLength => {
                let count = line_sample_count(ua.distance(ub), eps, m, &mut || {
                    *planar_edge.get_or_insert_with(|| {
                        mean_planar_edge(&plane, &plane_tris[f_count..2 * f_count])
                    })
                });
                samples.start(a[j].0, count);
                for s in 1..count {
                    let loc = locate(&mut walk, ua.lerp(ub, s as f64 / count as f64));
                    if s == 1 {
                        line_start = loc.triangle;
                    }
                    samples.push(lift(loc));
                }
                samples.push(b[j].0);
                samples.divide(m + 1, |r, p| {
                    if (1..=m).contains(&r) {
                        positions[r * n + j] = p;
                    }
                });
            }
        }
        if !progress(j + 1, n) {
            return Err(InitialGridError::Cancelled);
        }
    }
    Ok(RingGrid {
        nodes: NodeMatrix {
            rows,
            cols: n,
            periodic: true,
            positions,
        },
        loops: [inner.xyz, outer.xyz],
    })
}

/// The adjacency of the cylinder plane's three copies of the mesh (copy `c` holds triangle
/// `t` as `c F + t`): across a mesh edge, the copy of the neighbour whose shared vertices
/// have the same unwrapped angle, or none beyond the outer copies.
fn cylinder_neighbours(mesh: &SurfaceMesh, angles: &[[f64; 3]], period: f64) -> Vec<[u32; 3]> {
    let f_count = mesh.triangles().len();
    let mut neighbours = vec![[NO_NEIGHBOUR; 3]; 3 * f_count];
    for t in 0..f_count {
        for k in 0..3 {
            let u = mesh.neighbours()[t][k];
            if u == NO_NEIGHBOUR {
                continue;
            }
            let v = mesh.triangles()[t][k];
            let Some(ku) = mesh.triangles()[u as usize].iter().position(|&w| w == v) else {
                continue;
            };
            // Copies differ by whole periods: the one where the shared vertex meets.
            let dc = ((angles[t][k] - angles[u as usize][ku]) / period).round();
            for c in 0..3i64 {
                let cu = c + dc as i64;
                if (0..3).contains(&cu) {
                    neighbours[c as usize * f_count + t][k] = (cu as usize * f_count) as u32 + u;
                }
            }
        }
    }
    neighbours
}

/// A boundary loop as a closed polyline running with decreasing `θ` (so that, with rows going
/// from the inner to the outer loop, matrix cells are counter-clockwise), with the unwrapped
/// angle of each of its points.
struct LoopCurve {
    xyz: Polyline,
    angle: Vec<f64>,
}

impl LoopCurve {
    /// The loop through `vertices`, starting at its first vertex, or where its angle equals
    /// `start` when given.
    fn new(mesh: &SurfaceMesh, map: &AnnulusMap, vertices: &[u32], start: Option<f64>) -> Self {
        let p = map.period;
        let mut verts = vertices.to_vec();
        let turn: f64 = (0..verts.len())
            .map(|k| {
                let a = map.angular[verts[k] as usize];
                unwrap_near(map.angular[verts[(k + 1) % verts.len()] as usize], a, p) - a
            })
            .sum();
        if turn > 0.0 {
            verts.reverse();
        }
        // Unwrapped angles along the loop, decreasing by one period in all.
        let mut pts: Vec<DVec3> = verts
            .iter()
            .map(|&v| mesh.positions()[v as usize])
            .collect();
        let mut ang = vec![map.angular[verts[0] as usize]];
        for k in 1..verts.len() {
            let prev = ang[k - 1];
            ang.push(unwrap_near(map.angular[verts[k] as usize], prev, p));
        }
        pts.push(pts[0]);
        ang.push(ang[0] - p);
        if let Some(s) = start {
            // Rotate so the loop starts where θ = s (mod P), splitting that segment.
            let s = unwrap_near(s, ang[0], p);
            let s = if s > ang[0] { s - p } else { s };
            let k = (0..pts.len() - 1)
                .find(|&k| ang[k] >= s && ang[k + 1] <= s)
                .unwrap_or(0);
            let t = if ang[k] > ang[k + 1] {
                (ang[k] - s) / (ang[k] - ang[k + 1])
            } else {
                0.0
            };
            let q = pts[k].lerp(pts[k + 1], t);
            let mut new_pts = vec![q];
            let mut new_ang = vec![s];
            let last = pts.len() - 1;
            for i in 1..=last {
                let idx = k + i;
                if idx < last {
                    new_pts.push(pts[idx]);
                    new_ang.push(ang[idx]);
                } else {
                    new_pts.push(pts[idx - last]);
                    new_ang.push(ang[idx - last] - p);
                }
            }
            new_pts.push(q);
            new_ang.push(s - p);
            pts = new_pts;
            ang = new_ang;
        }
        Self {
            xyz: Polyline::new(pts),
            angle: ang,
        }
    }

    /// `n` points dividing the closed loop into equal steps of its angle from its start (which
    /// decreases by one period round the loop), each with its angle.
    fn divide_angle(&self, n: usize) -> Vec<(DVec3, f64)> {
        let (start, pts) = (self.angle[0], self.xyz.points());
        let period = start - self.angle[self.angle.len() - 1];
        let mut seg = 0;
        (0..n)
            .map(|i| {
                let want = start - period * i as f64 / n as f64;
                // The angle decreases along the loop; walk on to the segment holding `want`.
                while seg + 2 < pts.len() && self.angle[seg + 1] > want {
                    seg += 1;
                }
                let (a0, a1) = (self.angle[seg], self.angle[seg + 1]);
                let t = if a0 > a1 {
                    ((a0 - want) / (a0 - a1)).clamp(0.0, 1.0)
                } else {
                    0.0
                };
                (pts[seg].lerp(pts[seg + 1], t), a0 + (a1 - a0) * t)
            })
            .collect()
    }

    /// `n` points dividing the closed loop into equal 3D arc lengths from its start, each with
    /// its angle.
    fn divide(&self, n: usize) -> Vec<(DVec3, f64)> {
        let total = self.xyz.length();
        (0..n)
            .map(|i| {
                let (seg, t) = self.xyz.locate_length(total * i as f64 / n as f64);
                let pts = self.xyz.points();
                (
                    pts[seg].lerp(pts[seg + 1], t),
                    self.angle[seg] + (self.angle[seg + 1] - self.angle[seg]) * t,
                )
            })
            .collect()
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use springgrid_lscm::annulus_map;
    use std::f64::consts::TAU;

    /// A cone ring between radii 2 and 6, counter-clockwise seen from +z.
    fn cone() -> SurfaceMesh {
        let (nt, nr) = (64usize, 16usize);
        let mut p = Vec::new();
        for j in 0..=nr {
            let r = 2.0 + 4.0 * j as f64 / nr as f64;
            for i in 0..nt {
                let a = TAU * i as f64 / nt as f64;
                p.push(DVec3::new(r * a.cos(), r * a.sin(), 0.5 * r));
            }
        }
        let n = nt as u32;
        let mut t = Vec::new();
        for j in 0..nr as u32 {
            for i in 0..n {
                let (a, b) = (j * n + i, j * n + (i + 1) % n);
                let (c, d) = ((j + 1) * n + (i + 1) % n, (j + 1) * n + i);
                t.push([a, c, b]);
                t.push([a, d, c]);
            }
        }
        SurfaceMesh::new(p, t).unwrap()
    }

    #[test]
    fn ring_closes_without_seam_and_cells_turn_with_the_mesh() {
        let mesh = cone();
        let map = annulus_map(&mesh).unwrap();
        let g = ring_grid(&mesh, &map, &RingGridOptions::DEFAULT.with_counts(30, 6)).unwrap();
        assert_eq!(
            (g.nodes.rows, g.nodes.cols, g.nodes.periodic),
            (8, 30, true)
        );
        let quads = g.nodes.quad_grid();
        assert_eq!(quads.cells.len(), 7 * 30);
        quads.check_invariants().unwrap();
        // Row 0 on the inner circle (r = 2), the last row on the outer (r = 6), evenly spaced.
        for c in 0..30 {
            let r0 = g.nodes.at(0, c).truncate().length();
            let r1 = g.nodes.at(7, c).truncate().length();
            assert!(
                (r0 - 2.0).abs() < 0.01 && (r1 - 6.0).abs() < 0.01,
                "{r0} {r1}"
            );
        }
        // Every matrix cell counter-clockwise seen from the mesh normal (+z here).
        for cell in &quads.cells {
            let v = cell.nodes();
            let [a, b, c] = [v[0], v[1], v[2]].map(|i| quads.nodes[i as usize]);
            assert!((b - a).cross(c - a).z > 0.0);
        }
        // No duplicated node: all distinct.
        for i in 0..quads.nodes.len() {
            for j in 0..i {
                assert!(quads.nodes[i].distance(quads.nodes[j]) > 0.05);
            }
        }
        assert!((g.loops[0].length() - TAU * 2.0).abs() < 0.05);
        assert_eq!(g.loops[1].points()[0], *g.loops[1].points().last().unwrap());
    }

    #[test]
    fn conformal_rows_grade_geometrically_and_arc_length_rows_do_not() {
        let mesh = cone();
        let map = annulus_map(&mesh).unwrap();
        let o = RingGridOptions::DEFAULT.with_counts(24, 3);
        let conformal = ring_grid(&mesh, &map, &o).unwrap();
        let arc = ring_grid(&mesh, &map, &o.with_spacing(RowSpacing::ArcLength)).unwrap();
        let radius = |g: &RingGrid, r: usize| g.nodes.at(r, 0).truncate().length();
        // Conformal: radii in geometric progression 2 · 3^(r/4).
        for r in 0..5 {
            assert!((radius(&conformal, r) - 2.0 * 3f64.powf(r as f64 / 4.0)).abs() < 0.03);
            assert!((radius(&arc, r) - (2.0 + r as f64)).abs() < 0.03);
        }
    }

    /// A flat annulus between a unit circle centred at `(c, 0)` and the circle of radius 5.
    fn off_centre(c: f64) -> SurfaceMesh {
        let (nt, nr) = (96usize, 24usize);
        let mut p = Vec::new();
        for j in 0..=nr {
            let f = j as f64 / nr as f64;
            for i in 0..nt {
                let a = TAU * i as f64 / nt as f64;
                let inner = DVec3::new(c + a.cos(), a.sin(), 0.0);
                let outer = DVec3::new(5.0 * a.cos(), 5.0 * a.sin(), 0.0);
                p.push(inner.lerp(outer, f));
            }
        }
        let n = nt as u32;
        let mut t = Vec::new();
        for j in 0..nr as u32 {
            for i in 0..n {
                let (a, b) = (j * n + i, j * n + (i + 1) % n);
                let (c, d) = ((j + 1) * n + (i + 1) % n, (j + 1) * n + i);
                t.push([a, c, b]);
                t.push([a, d, c]);
            }
        }
        SurfaceMesh::new(p, t).unwrap()
    }

    #[test]
    fn conformal_division_keeps_lines_straight_up_an_off_centre_ring() {
        let mesh = off_centre(2.5);
        let map = annulus_map(&mesh).unwrap();
        let o = RingGridOptions::DEFAULT.with_counts(24, 6);
        let quality = |g: &RingGrid| {
            let grid = g.nodes.quad_grid();
            grid.cells
                .iter()
                .map(|c| {
                    let v = c.nodes();
                    let p: Vec<DVec3> = v.iter().map(|&i| grid.nodes[i as usize]).collect();
                    // The smallest corner sine: 1 for rectangles, 0 for a flat corner.
                    (0..4)
                        .map(|k| {
                            let (a, b) = (p[(k + 1) % 4] - p[k], p[(k + 3) % 4] - p[k]);
                            a.cross(b).length() / (a.length() * b.length())
                        })
                        .fold(f64::INFINITY, f64::min)
                })
                .fold(f64::INFINITY, f64::min)
        };
        let conformal = ring_grid(&mesh, &map, &o).unwrap();
        let arc = ring_grid(&mesh, &map, &o.with_division(LoopDivision::ArcLength)).unwrap();
        conformal.nodes.quad_grid().check_invariants().unwrap();
        // Conformal cells keep near-right corners; arc-length ones shear.
        assert!(quality(&conformal) > 0.9, "{}", quality(&conformal));
        assert!(
            quality(&arc) < quality(&conformal) - 0.1,
            "{} {}",
            quality(&arc),
            quality(&conformal)
        );
    }

    #[test]
    fn errors() {
        let mesh = cone();
        let map = annulus_map(&mesh).unwrap();
        let o = RingGridOptions::DEFAULT;
        assert!(matches!(
            ring_grid(&mesh, &map, &o.with_counts(2, 3)),
            Err(InitialGridError::TooFewLines { .. })
        ));
        let mut short = map.clone();
        short.radial.pop();
        assert!(matches!(
            ring_grid(&mesh, &short, &o),
            Err(InitialGridError::UvCountMismatch { .. })
        ));
    }

    #[test]
    fn the_walk_gives_the_global_search_ring() {
        for mesh in [cone(), off_centre(2.5)] {
            let map = annulus_map(&mesh).unwrap();
            for spacing in [RowSpacing::Conformal, RowSpacing::ArcLength] {
                for division in [LoopDivision::Conformal, LoopDivision::ArcLength] {
                    let o = RingGridOptions::DEFAULT
                        .with_counts(30, 6)
                        .with_spacing(spacing)
                        .with_division(division);
                    let walked = ring_grid(&mesh, &map, &o).unwrap();
                    let searched =
                        build(&mesh, &map, &o, Locate::Global, &mut |_, _| true).unwrap();
                    for (p, q) in walked.nodes.positions.iter().zip(&searched.nodes.positions) {
                        assert!(p.distance(*q) < 1e-9 * 12.0, "{p} vs {q}");
                    }
                }
            }
        }
    }

    #[test]
    fn huge_counts_tiny_rho_progress_and_cancellation() {
        let mesh = cone();
        let map = annulus_map(&mesh).unwrap();
        let o = RingGridOptions::DEFAULT;
        let limit = crate::InitialGridOptions::MAX_NODES;
        for (n, m) in [
            (usize::MAX, usize::MAX),
            (usize::MAX / 2, usize::MAX / 2),
            (usize::MAX, 1),
            (limit, 1),
        ] {
            assert_eq!(
                ring_grid(&mesh, &map, &o.with_counts(n, m)).unwrap_err(),
                InitialGridError::TooManyNodes { n, m, limit }
            );
        }
        let mut nan = map.clone();
        nan.radial[3] = f64::NAN;
        assert_eq!(
            ring_grid(&mesh, &nan, &o).unwrap_err(),
            InitialGridError::NonFiniteParameterization { vertex: 3 }
        );
        // A tiny rho with arc-length rows: capped, and the same grid as the default rho's
        // within a thousandth of the cone's size.
        let arc = o.with_counts(24, 3).with_spacing(RowSpacing::ArcLength);
        let base = ring_grid(&mesh, &map, &arc).unwrap();
        let tiny = ring_grid(&mesh, &map, &RingGridOptions { rho: 1e-300, ..arc }).unwrap();
        for (p, q) in base.nodes.positions.iter().zip(&tiny.nodes.positions) {
            assert!(p.distance(*q) < 1e-2, "{p} vs {q}");
        }
        let mut calls = Vec::new();
        ring_grid_with_progress(&mesh, &map, &arc, &mut |done, total| {
            calls.push((done, total));
            true
        })
        .unwrap();
        assert_eq!(calls, (1..=24).map(|j| (j, 24)).collect::<Vec<_>>());
        let e = ring_grid_with_progress(&mesh, &map, &arc, &mut |done, _| done < 5).unwrap_err();
        assert_eq!(e, InitialGridError::Cancelled);
    }
}
