//! A regular lattice laid over a conformal plane of the surface (issue 15, uniform member
//! lengths; the paper's section 10 names uniformity as what its method could not give).
//!
//! A structured grid tiled from the sides keeps its count across the surface, so its cells
//! grow with the surface (threefold round the Sun Valley's ring). Here the grid does not
//! come from the sides at all: equilateral triangles (or squares) of one size are laid over
//! a conformal map of the surface, whose only distortion is a scale that varies slowly, and
//! mapped back. Every interior node then has the regular valence (no singular vertex
//! anywhere inside), and the lengths vary only as much as the map's scale does. The lattice
//! runs past the boundary; filtering (paper 7.3-7.4, Eqs. 18-19) cuts it to the surface, and
//! the relaxation pulls the cut nodes onto the boundary curves.
//!
//! Nodes outside the planar mesh are placed at its nearest point ([`Location::clamped`]),
//! so every node has a surface position; filtering removes the cells that are mostly outside.

use springgrid_geometry::{Cell, DVec2, Grid, SurfaceMesh};

use crate::InitialGridError;
use crate::initial_grid::validate;
use crate::point_location::{Location, PlanarLocator, surface_point};

/// The lattice's cells.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum LatticeCells {
    /// Equilateral triangles of side `spacing`, one family of lines along the plane's `u`.
    Triangles,
    /// Squares of side `spacing` along `u` and `v`.
    Squares,
    /// Squares of side `spacing` at 45° to `u` and `v` (a diagrid).
    Diamonds,
}

/// A lattice over the plane's bounding box, every node on the surface.
#[derive(Debug, Clone, PartialEq)]
pub struct ConformalLattice {
    /// The lattice's nodes (on the surface) and cells (counter-clockwise in the plane).
    pub grid: Grid,
    /// Per node, its plane point.
    pub uv: Vec<DVec2>,
    /// Per node, its `(row, column)` in the lattice.
    pub lattice: Vec<(u32, u32)>,
    /// Per node, whether its plane point lies outside the planar mesh (its surface position
    /// is then the nearest point of the mesh).
    pub outside: Vec<bool>,
    /// Lattice lines through nodes: triples `a v b` of consecutive nodes along each family.
    pub lines: Vec<[u32; 3]>,
    /// Rows and columns of the lattice.
    pub rows: usize,
    pub cols: usize,
}

/// Lays a lattice of `cells` with side `spacing` (plane units), its first family of lines
/// at `rotation` (radians) to the plane's `u`, over the bounding box of `uv`, the planar map
/// of `mesh` (counter-clockwise like the mesh), grown by one spacing on each side, and maps
/// every node onto the surface.
///
/// # Runtime
/// `O(N)` for `N` lattice nodes, each located by walking from the previous node of its row.
///
/// # Errors
/// [`InitialGridError::UvCountMismatch`], [`InitialGridError::NonFiniteParameterization`];
/// [`InitialGridError::TooManyNodes`] when the lattice would exceed `max_nodes` or
/// [`crate::InitialGridOptions::MAX_NODES`] (checked before any allocation);
/// [`InitialGridError::TooFewLines`] for a spacing that is not finite and positive;
/// [`InitialGridError::Cancelled`] when `progress(rows_done, rows)` returns `false`.
pub fn conformal_lattice(
    mesh: &SurfaceMesh,
    uv: &[DVec2],
    spacing: f64,
    cells: LatticeCells,
    rotation: f64,
    max_nodes: usize,
    progress: &mut dyn FnMut(usize, usize) -> bool,
) -> Result<ConformalLattice, InitialGridError> {
    check_request(mesh, uv, spacing)?;
    // The lattice is built along u and v in the plane turned by -rotation (and a further
    // -45° for diamonds), then turned back.
    let turned = rotation
        + match cells {
            LatticeCells::Diamonds => std::f64::consts::FRAC_PI_4,
            _ => 0.0,
        };
    if !turned.is_finite() {
        return Err(InitialGridError::TooFewLines { n: 0, m: 0 });
    }
    let (s, c) = (-turned).sin_cos();
    let turn = |p: DVec2, s: f64| DVec2::new(c * p.x - s * p.y, s * p.x + c * p.y);
    let (mut lo, mut hi) = (DVec2::splat(f64::INFINITY), DVec2::splat(f64::NEG_INFINITY));
    for &p in uv {
        let q = turn(p, s);
        lo = lo.min(q);
        hi = hi.max(q);
    }
    let row_step = match cells {
        LatticeCells::Triangles => spacing * 3f64.sqrt() / 2.0,
        _ => spacing,
    };
    let extent = hi - lo;
    // Columns and rows: the box's steps, one more on each side, and one for the last node.
    let count = |len: f64, step: f64| {
        let k = len / step;
        if k.is_finite() && k < 1e9 {
            k.ceil() as usize + 3
        } else {
            usize::MAX
        }
    };
    let (cols, rows) = (count(extent.x, spacing), count(extent.y, row_step));
    let limit = max_nodes.min(crate::InitialGridOptions::MAX_NODES);
    let total = match rows.checked_mul(cols) {
        Some(k) if k <= limit => k,
        _ => {
            return Err(InitialGridError::TooManyNodes {
                n: cols,
                m: rows,
                limit,
            });
        }
    };
    // The lattice is centred on the box.
    let origin = lo
        + 0.5 * extent
        + DVec2::new(
            -0.5 * (cols - 1) as f64 * spacing,
            -0.5 * (rows - 1) as f64 * row_step,
        );
    let plane_point = |r: usize, k: usize| {
        let shift = match cells {
            LatticeCells::Triangles if r % 2 == 1 => 0.5 * spacing,
            _ => 0.0,
        };
        turn(
            origin + DVec2::new(k as f64 * spacing + shift, r as f64 * row_step),
            -s,
        )
    };
    let locator = PlanarLocator::for_mesh(mesh, uv);
    let mut points = Vec::with_capacity(total);
    let mut plane = Vec::with_capacity(total);
    let mut outside = Vec::with_capacity(total);
    let mut lattice = Vec::with_capacity(total);
    let mut hint: Option<u32> = None;
    for r in 0..rows {
        for k in 0..cols {
            let p = plane_point(r, k);
            let at: Location = match hint {
                Some(t) => locator.locate_from(p, t),
                None => locator.locate(p),
            };
            hint = Some(at.triangle);
            points.push(surface_point(mesh, at.triangle as usize, at.barycentric));
            plane.push(p);
            outside.push(at.clamped);
            lattice.push((r as u32, k as u32));
        }
        if !progress(r + 1, rows) {
            return Err(InitialGridError::Cancelled);
        }
    }
    let id = |r: usize, k: usize| (r * cols + k) as u32;
    let mut out = Vec::new();
    let mut lines = Vec::new();
    match cells {
        LatticeCells::Triangles => {
            // Row r + 1 is shifted half a spacing right of row r when r is even, left when odd.
            for r in 0..rows - 1 {
                for k in 0..cols - 1 {
                    if r % 2 == 0 {
                        out.push(Cell::Tri([id(r, k), id(r, k + 1), id(r + 1, k)]));
                        out.push(Cell::Tri([id(r, k + 1), id(r + 1, k + 1), id(r + 1, k)]));
                    } else {
                        out.push(Cell::Tri([id(r, k), id(r + 1, k + 1), id(r + 1, k)]));
                        out.push(Cell::Tri([id(r, k), id(r, k + 1), id(r + 1, k + 1)]));
                    }
                }
            }
            // In doubled coordinates (2k + r mod 2, r) the three families step (±2, 0),
            // (±1, ±1) and (∓1, ±1).
            let at = |x: i64, y: i64| -> Option<u32> {
                if y < 0 || y >= rows as i64 {
                    return None;
                }
                let x = x - y % 2;
                (x >= 0 && x % 2 == 0 && ((x / 2) as usize) < cols)
                    .then(|| id(y as usize, (x / 2) as usize))
            };
            for r in 0..rows as i64 {
                for k in 0..cols as i64 {
                    let (x, y) = (2 * k + r % 2, r);
                    for (dx, dy) in [(2, 0), (1, 1), (-1, 1)] {
                        if let (Some(a), Some(b)) = (at(x - dx, y - dy), at(x + dx, y + dy)) {
                            lines.push([a, id(r as usize, k as usize), b]);
                        }
                    }
                }
            }
        }
        LatticeCells::Squares | LatticeCells::Diamonds => {
            for r in 0..rows - 1 {
                for k in 0..cols - 1 {
                    out.push(Cell::Quad([
                        id(r, k),
                        id(r, k + 1),
                        id(r + 1, k + 1),
                        id(r + 1, k),
                    ]));
                }
            }
            for r in 0..rows {
                for k in 0..cols {
                    if k > 0 && k + 1 < cols {
                        lines.push([id(r, k - 1), id(r, k), id(r, k + 1)]);
                    }
                    if r > 0 && r + 1 < rows {
                        lines.push([id(r - 1, k), id(r, k), id(r + 1, k)]);
                    }
                }
            }
        }
    }
    Ok(ConformalLattice {
        grid: Grid {
            nodes: points,
            cells: out,
        },
        uv: plane,
        lattice,
        outside,
        lines,
        rows,
        cols,
    })
}

/// A lattice request's checks before anything is built: a finite, positive spacing (else
/// [`InitialGridError::TooFewLines`]) and a map of one finite point per mesh vertex.
fn check_request(mesh: &SurfaceMesh, uv: &[DVec2], spacing: f64) -> Result<(), InitialGridError> {
    if !(spacing.is_finite() && spacing > 0.0) {
        return Err(InitialGridError::TooFewLines { n: 0, m: 0 });
    }
    validate(
        (0, 0),
        Some(0),
        None,
        (uv.len(), mesh.positions().len()),
        uv.iter().map(|p| p.is_finite()),
    )
}

/// The turn (radians) that lines a lattice of `cells` up with the boundary loops of `uv`'s
/// mesh best: the mean direction of the loops' edges modulo the lattice's symmetry
/// (`arg(Σ l e^(i n φ)) / n` over edges of plane length `l` and direction `φ`, `n` =
/// [`lattice_symmetry`]), so a patch's longer sides run along lattice lines and fewer cells
/// are cut at a slant. 0 when the directions cancel.
pub fn boundary_alignment(mesh: &SurfaceMesh, uv: &[DVec2], cells: LatticeCells) -> f64 {
    let n = f64::from(lattice_symmetry(cells));
    let mut sum = DVec2::ZERO;
    for lp in mesh.boundary_loops() {
        for k in 0..lp.len() {
            let d = uv[lp[(k + 1) % lp.len()] as usize] - uv[lp[k] as usize];
            let (l, phi) = (d.length(), d.y.atan2(d.x));
            if l.is_finite() && l > 0.0 {
                sum += l * DVec2::from_angle(n * phi);
            }
        }
    }
    let turn = sum.y.atan2(sum.x) / n;
    if sum.length() > 0.0 && turn.is_finite() {
        turn
    } else {
        0.0
    }
}

/// Units of a lattice's rotational symmetry in a full turn: 6 for triangles, 4 for squares.
pub fn lattice_symmetry(cells: LatticeCells) -> i32 {
    match cells {
        LatticeCells::Triangles => 6,
        LatticeCells::Squares | LatticeCells::Diamonds => 4,
    }
}

/// The first ray of a cone lattice's sector (radians): one no lattice point near the ring lies
/// on, so no node sits on the seam.
const SEAM_ANGLE: f64 = 0.123_456_789_1;

/// A ring's lattice on a cone whose apex lies in its hole: the lattice of [`conformal_lattice`]
/// over `w = ζ^β` of the flat annulus `uv` (`ζ`, centred on 0, counter-clockwise), where the
/// cone's angle `2πβ = 2π + k` units of the lattice's symmetry ([`lattice_symmetry`]: 60°
/// for triangles, 90° for squares). Its sector is cut along one ray and closed again by that
/// rotation, which maps the lattice onto itself, so the lattice runs across the seam with
/// every node regular and every line straight: the cone's curvature sits at its apex, in the
/// ring's hole. `k < 0` (a ring whose circumference grows more slowly than a flat annulus's)
/// takes fewer nodes round the inside; `k` is clamped to above `-units`.
///
/// `spacing` is the lattice side in the cone plane `w`; `lattice` names each node's lattice
/// coordinates (shifted to be non-negative; nodes of a second sheet share them).
///
/// # Errors
/// As [`conformal_lattice`].
pub fn cone_lattice(
    mesh: &SurfaceMesh,
    uv: &[DVec2],
    spacing: f64,
    cells: LatticeCells,
    k: i32,
    max_nodes: usize,
    progress: &mut dyn FnMut(usize, usize) -> bool,
) -> Result<ConformalLattice, InitialGridError> {
    use std::collections::HashMap;
    use std::f64::consts::{FRAC_1_SQRT_2, TAU};
    check_request(mesh, uv, spacing)?;
    let units = lattice_symmetry(cells);
    let k = k.max(1 - units);
    let beta = 1.0 + f64::from(k) / f64::from(units);
    let sector = TAU * beta;
    let (e1, e2) = match cells {
        LatticeCells::Triangles => (DVec2::X, DVec2::new(0.5, 3f64.sqrt() / 2.0)),
        LatticeCells::Squares => (DVec2::X, DVec2::Y),
        LatticeCells::Diamonds => (
            DVec2::new(FRAC_1_SQRT_2, FRAC_1_SQRT_2),
            DVec2::new(-FRAC_1_SQRT_2, FRAC_1_SQRT_2),
        ),
    };
    // One unit of the lattice's symmetry, `n` times, on integer coordinates.
    let turn = |(mut a, mut b): (i64, i64), n: i32| {
        for _ in 0..n.rem_euclid(units) {
            (a, b) = match cells {
                LatticeCells::Triangles => (-b, a + b),
                _ => (-b, a),
            };
        }
        (a, b)
    };
    let (mut r_lo, mut r_hi) = (f64::INFINITY, 0.0f64);
    for p in uv {
        r_lo = r_lo.min(p.length());
        r_hi = r_hi.max(p.length());
    }
    let (w_lo, w_hi) = (
        (r_lo.powf(beta) - 1.5 * spacing).max(0.5 * spacing),
        r_hi.powf(beta) + 1.5 * spacing,
    );
    // Estimate before allocating: the sector's area over a cell's.
    let cell_area = (e1.perp_dot(e2)).abs() * spacing * spacing;
    let estimate = 0.5 * sector * (w_hi * w_hi - w_lo * w_lo) / cell_area;
    let limit = max_nodes.min(crate::InitialGridOptions::MAX_NODES);
    let reach = (2.5 * w_hi / spacing).ceil() + 2.0;
    if !(estimate.is_finite() && estimate <= limit as f64 && reach < 1e6) {
        let side = if estimate.is_finite() {
            estimate.sqrt().min(usize::MAX as f64 / 2.0) as usize
        } else {
            usize::MAX
        };
        return Err(InitialGridError::TooManyNodes {
            n: side,
            m: side,
            limit,
        });
    }
    let reach = reach as i64;
    let plane = |a: i64, b: i64| spacing * (a as f64 * e1 + b as f64 * e2);
    // Row b's lattice points within the annulus of radii lo..hi (plane units): `a` in at most
    // two runs, found from |a e1 + b e2|² = (a + b e1·e2)² + (b e1 × e2)² (e1 a unit vector),
    // so the enumeration costs the nodes it finds, however thin or wide the ring.
    let (dot, cross) = (e1.dot(e2), e1.perp_dot(e2).abs());
    let runs = |b: i64, lo: f64, hi: f64| -> [(i64, i64); 2] {
        let half = |r: f64| {
            let u = r / spacing;
            let d = u * u - (b as f64 * cross).powi(2);
            (d >= 0.0).then(|| d.sqrt())
        };
        let centre = -(b as f64) * dot;
        match (half(hi), half(lo)) {
            (None, _) => [(1, 0), (1, 0)],
            (Some(o), None) => [
                ((centre - o).ceil() as i64, (centre + o).floor() as i64),
                (1, 0),
            ],
            (Some(o), Some(i)) => [
                ((centre - o).ceil() as i64, (centre - i).ceil() as i64 - 1),
                ((centre + i).floor() as i64 + 1, (centre + o).floor() as i64),
            ],
        }
    };
    // A plane point's angle from the seam, in [0, 2π).
    let angle = |w: DVec2| (w.y.atan2(w.x) - SEAM_ANGLE).rem_euclid(TAU);
    let sheets = beta.ceil() as i64;
    let mut id: HashMap<(i64, i64, i64), u32> = HashMap::new();
    let mut nodes: Vec<(i64, i64, f64)> = Vec::new();
    for sheet in 0..sheets {
        for b in -reach..=reach {
            for (first, last) in runs(b, w_lo, w_hi) {
                for a in first..=last {
                    let w = plane(a, b);
                    let r = w.length();
                    if r < w_lo || r > w_hi {
                        continue;
                    }
                    let phi = angle(w) + TAU * sheet as f64;
                    if phi < sector {
                        id.insert((a, b, sheet), nodes.len() as u32);
                        nodes.push((a, b, phi));
                    }
                }
            }
        }
    }
    if nodes.len() > limit {
        return Err(InitialGridError::TooManyNodes {
            n: nodes.len(),
            m: 1,
            limit,
        });
    }
    // The node at lattice coordinates `(a, b)` seen at cone angle `phi` (continued past the
    // seam from a neighbour), brought back into the sector.
    let find = |(a, b): (i64, i64), mut phi: f64| -> Option<u32> {
        let mut c = (a, b);
        if phi >= sector {
            phi -= sector;
            c = turn(c, -k);
        } else if phi < 0.0 {
            phi += sector;
            c = turn(c, k);
        }
        let sheet = (phi / TAU).floor() as i64;
        id.get(&(c.0, c.1, sheet)).copied()
    };
    // The angle of `q` continued from the cone angle `phi` of the plane point `p`.
    let continued = |phi: f64, p: DVec2, q: DVec2| {
        let d = (angle(q) - angle(p) + std::f64::consts::PI).rem_euclid(TAU) - std::f64::consts::PI;
        phi + d
    };

    let locator = PlanarLocator::for_mesh(mesh, uv);
    let total = nodes.len();
    let mut points = Vec::with_capacity(total);
    let mut zeta = Vec::with_capacity(total);
    let mut outside = Vec::with_capacity(total);
    let mut lattice = Vec::with_capacity(total);
    let mut hint: Option<u32> = None;
    let rows_total = (2 * reach + 1) as usize * sheets as usize;
    let mut row = (i64::MIN, i64::MIN);
    let mut rows_done = 0;
    for &(a, b, phi) in &nodes {
        let w = plane(a, b);
        let z = w.length().powf(1.0 / beta) * DVec2::from_angle((SEAM_ANGLE + phi) / beta);
        let at: Location = match hint {
            Some(t) => locator.locate_from(z, t),
            None => locator.locate(z),
        };
        hint = Some(at.triangle);
        points.push(surface_point(mesh, at.triangle as usize, at.barycentric));
        zeta.push(z);
        outside.push(at.clamped);
        lattice.push(((b + reach) as u32, (a + reach) as u32));
        let this_row = ((phi / TAU).floor() as i64, b);
        if this_row != row {
            row = this_row;
            rows_done += 1;
            if !progress(rows_done.min(rows_total), rows_total) {
                return Err(InitialGridError::Cancelled);
            }
        }
    }

    // Cells: each lattice cell once per sheet its centre lies on, its corners found from there.
    let shapes: &[&[(i64, i64)]] = match cells {
        LatticeCells::Triangles => &[&[(0, 0), (1, 0), (0, 1)], &[(1, 0), (1, 1), (0, 1)]],
        _ => &[&[(0, 0), (1, 0), (1, 1), (0, 1)]],
    };
    let mut out = Vec::new();
    for sheet in 0..sheets {
        for b in -reach..reach {
            // Cells whose corners lie in rows b and b + 1: their `a` within two spacings of
            // row b's nodes.
            let widen = 2.0 * spacing;
            // Each run from one further left (a cell's corner a + 1), merged when they meet.
            let mut spans: Vec<(i64, i64)> = Vec::with_capacity(2);
            for (f, l) in runs(b, (w_lo - widen).max(0.0), w_hi + widen) {
                if f > l {
                    continue;
                }
                match spans.last_mut() {
                    Some(last) if f - 1 <= last.1 + 1 => last.1 = last.1.max(l),
                    _ => spans.push((f - 1, l)),
                }
            }
            for (first, last) in spans {
                for a in first..=last {
                    for shape in shapes {
                        let corners: Vec<(i64, i64)> =
                            shape.iter().map(|&(da, db)| (a + da, b + db)).collect();
                        let centre = corners.iter().map(|&(a, b)| plane(a, b)).sum::<DVec2>()
                            / corners.len() as f64;
                        let r = centre.length();
                        if r < w_lo || r > w_hi {
                            continue;
                        }
                        let phi = angle(centre) + TAU * sheet as f64;
                        if phi >= sector {
                            continue;
                        }
                        let ids: Option<Vec<u32>> = corners
                            .iter()
                            .map(|&c| find(c, continued(phi, centre, plane(c.0, c.1))))
                            .collect();
                        match ids.as_deref() {
                            Some(&[p, q, r]) => out.push(Cell::Tri([p, q, r])),
                            Some(&[p, q, r, s]) => out.push(Cell::Quad([p, q, r, s])),
                            _ => {}
                        }
                    }
                }
            }
        }
    }
    // Lines: per node, each family's two neighbours.
    let steps: &[(i64, i64)] = match cells {
        LatticeCells::Triangles => &[(1, 0), (0, 1), (-1, 1)],
        _ => &[(1, 0), (0, 1)],
    };
    let mut lines = Vec::new();
    for (v, &(a, b, phi)) in nodes.iter().enumerate() {
        let p = plane(a, b);
        for &(da, db) in steps {
            let (n1, n2) = ((a - da, b - db), (a + da, b + db));
            let f1 = find(n1, continued(phi, p, plane(n1.0, n1.1)));
            let f2 = find(n2, continued(phi, p, plane(n2.0, n2.1)));
            if let (Some(x), Some(y)) = (f1, f2) {
                lines.push([x, v as u32, y]);
            }
        }
    }
    let side = (2 * reach + 1) as usize;
    Ok(ConformalLattice {
        grid: Grid {
            nodes: points,
            cells: out,
        },
        uv: zeta,
        lattice,
        outside,
        lines,
        rows: side,
        cols: side,
    })
}

/// The mean scale of the planar map `uv` of `mesh` taken to the power `beta` (`ζ -> ζ^β`,
/// the cone of [`cone_lattice`]; 1 for the map itself): surface length per plane length,
/// weighted by plane area, the side a lattice of plane side 1 has on the surface on average.
/// `None` when the map has no area.
pub fn mean_map_scale(mesh: &SurfaceMesh, uv: &[DVec2], beta: f64) -> Option<f64> {
    let (mut sum, mut area) = (0.0, 0.0);
    for (t, tri) in mesh.triangles().iter().enumerate() {
        let [a, b, c] = tri.map(|v| uv[v as usize]);
        // |d(ζ^β)/dζ|² = β² |ζ|^(2β - 2) at the centroid.
        let stretch = if beta == 1.0 {
            1.0
        } else {
            beta * beta * ((a + b + c) / 3.0).length().powf(2.0 * beta - 2.0)
        };
        let plane = 0.5 * (b - a).perp_dot(c - a).abs() * stretch;
        let [p, q, r] = mesh.triangle_points(t);
        let surface = 0.5 * (q - p).cross(r - p).length();
        if plane > 0.0 {
            sum += (surface / plane).sqrt() * plane;
            area += plane;
        }
    }
    (area > 0.0 && sum.is_finite()).then(|| sum / area)
}

/// The cone angle that evens a ring's scale best: `β` of the power `ζ^β` of the flat annulus
/// `uv` (centred on 0) whose scale varies least, by least squares of `ln λ` against `ln |ζ|`
/// weighted by plane area (`λ`, the surface length per plane length, goes as `|ζ|^(β - 1)`
/// times a constant for the best cone). `None` when the map has no area or no spread in
/// `|ζ|`.
pub fn cone_fit(mesh: &SurfaceMesh, uv: &[DVec2]) -> Option<f64> {
    let (mut w, mut sx, mut sy, mut sxx, mut sxy) = (0.0, 0.0, 0.0, 0.0, 0.0);
    for (t, tri) in mesh.triangles().iter().enumerate() {
        let [a, b, c] = tri.map(|v| uv[v as usize]);
        let plane = 0.5 * (b - a).perp_dot(c - a).abs();
        let [p, q, r] = mesh.triangle_points(t);
        let surface = 0.5 * (q - p).cross(r - p).length();
        let radius = ((a + b + c) / 3.0).length();
        if !(plane > 0.0 && surface > 0.0 && radius > 0.0) {
            continue;
        }
        let (x, y) = (radius.ln(), 0.5 * (surface / plane).ln());
        w += plane;
        sx += plane * x;
        sy += plane * y;
        sxx += plane * x * x;
        sxy += plane * x * y;
    }
    if w <= 0.0 {
        return None;
    }
    let (mx, my) = (sx / w, sy / w);
    let var = sxx / w - mx * mx;
    let slope = (sxy / w - mx * my) / var;
    (var > 0.0 && slope.is_finite()).then_some(1.0 + slope)
}

/// Signed area of the planar map `uv` of `mesh`: positive when it keeps the mesh's turning.
pub fn signed_map_area(mesh: &SurfaceMesh, uv: &[DVec2]) -> f64 {
    mesh.triangles()
        .iter()
        .map(|tri| {
            let [a, b, c] = tri.map(|v| uv[v as usize]);
            0.5 * (b - a).perp_dot(c - a)
        })
        .sum()
}

#[cfg(test)]
mod tests {
    use super::*;
    use springgrid_geometry::DVec3;

    /// A flat `w x h` rectangle of `2 k²` triangles, its own plane.
    fn rectangle(w: f64, h: f64, k: usize) -> (SurfaceMesh, Vec<DVec2>) {
        let mut pos = Vec::new();
        for j in 0..=k {
            for i in 0..=k {
                pos.push(DVec3::new(
                    w * i as f64 / k as f64,
                    h * j as f64 / k as f64,
                    0.0,
                ));
            }
        }
        let v = |i: usize, j: usize| (j * (k + 1) + i) as u32;
        let mut tris = Vec::new();
        for j in 0..k {
            for i in 0..k {
                tris.push([v(i, j), v(i + 1, j), v(i + 1, j + 1)]);
                tris.push([v(i, j), v(i + 1, j + 1), v(i, j + 1)]);
            }
        }
        let uv = pos.iter().map(|p| p.truncate()).collect();
        (SurfaceMesh::new(pos, tris).unwrap(), uv)
    }

    #[test]
    fn triangles_are_equilateral_inside_and_clamped_outside() {
        let (mesh, uv) = rectangle(10.0, 6.0, 8);
        let l = conformal_lattice(
            &mesh,
            &uv,
            1.0,
            LatticeCells::Triangles,
            0.0,
            1 << 20,
            &mut |_, _| true,
        )
        .unwrap();
        let mut inside = 0;
        for cell in &l.grid.cells {
            let v = cell.nodes();
            if v.iter().any(|&n| l.outside[n as usize]) {
                continue;
            }
            inside += 1;
            for k in 0..3 {
                let d = l.grid.nodes[v[k] as usize].distance(l.grid.nodes[v[(k + 1) % 3] as usize]);
                assert!((d - 1.0).abs() < 1e-9, "side {d}");
            }
            // Counter-clockwise in the plane.
            let [a, b, c] = [v[0], v[1], v[2]].map(|n| l.uv[n as usize]);
            assert!((b - a).perp_dot(c - a) > 0.0);
        }
        assert!(inside > 80, "{inside} cells inside");
        for (i, p) in l.grid.nodes.iter().enumerate() {
            // Every node on the rectangle, the outside ones on its boundary.
            assert!(p.x >= -1e-9 && p.x <= 10.0 + 1e-9 && p.y >= -1e-9 && p.y <= 6.0 + 1e-9);
            let on_edge = p.x.abs() < 1e-9
                || (p.x - 10.0).abs() < 1e-9
                || p.y.abs() < 1e-9
                || (p.y - 6.0).abs() < 1e-9;
            if l.outside[i] {
                assert!(on_edge, "outside node {i} at {p} not on the boundary");
            }
        }
        // Every node of a line is one spacing from the middle one, on a straight line.
        for &[a, v, b] in &l.lines {
            let (a, v, b) = (l.uv[a as usize], l.uv[v as usize], l.uv[b as usize]);
            assert!((a.distance(v) - 1.0).abs() < 1e-9 && (b.distance(v) - 1.0).abs() < 1e-9);
            assert!((a + b - 2.0 * v).length() < 1e-9);
        }
    }

    #[test]
    fn diamonds_turn_the_squares() {
        let (mesh, uv) = rectangle(8.0, 8.0, 4);
        let l = conformal_lattice(
            &mesh,
            &uv,
            1.0,
            LatticeCells::Diamonds,
            0.0,
            1 << 20,
            &mut |_, _| true,
        )
        .unwrap();
        let Cell::Quad([a, b, ..]) = l.grid.cells[0] else {
            panic!("a quad")
        };
        let d = l.uv[b as usize] - l.uv[a as usize];
        assert!((d.length() - 1.0).abs() < 1e-12);
        assert!((d.x.abs() - d.y.abs()).abs() < 1e-12, "45°: {d}");
        assert_eq!(l.lines.len(), 2 * l.rows * l.cols - 2 * l.rows - 2 * l.cols);
    }

    #[test]
    fn refuses_a_lattice_too_large_before_building_it() {
        let (mesh, uv) = rectangle(10.0, 10.0, 2);
        let e = conformal_lattice(
            &mesh,
            &uv,
            1e-3,
            LatticeCells::Squares,
            0.0,
            1000,
            &mut |_, _| true,
        );
        assert!(
            matches!(e, Err(InitialGridError::TooManyNodes { .. })),
            "{e:?}"
        );
        let e = conformal_lattice(
            &mesh,
            &uv,
            0.0,
            LatticeCells::Squares,
            0.0,
            1000,
            &mut |_, _| true,
        );
        assert!(e.is_err());
    }

    #[test]
    fn map_scale_of_a_doubled_plane_is_two() {
        let (mesh, uv) = rectangle(4.0, 2.0, 3);
        let half: Vec<DVec2> = uv.iter().map(|&p| 0.5 * p).collect();
        assert!((mean_map_scale(&mesh, &half, 1.0).unwrap() - 2.0).abs() < 1e-12);
        assert!(signed_map_area(&mesh, &uv) > 0.0);
    }

    /// A flat annulus of radii 1 and 3, its own flat annulus map.
    fn annulus() -> (SurfaceMesh, Vec<DVec2>) {
        let (rings, around) = (16, 96);
        let mut pos = Vec::new();
        for j in 0..=rings {
            let r = 1.0 + 2.0 * j as f64 / rings as f64;
            for i in 0..around {
                let t = std::f64::consts::TAU * i as f64 / around as f64;
                pos.push(DVec3::new(r * t.cos(), r * t.sin(), 0.0));
            }
        }
        let v = |i: usize, j: usize| (j * around + i % around) as u32;
        let mut tris = Vec::new();
        for j in 0..rings {
            for i in 0..around {
                tris.push([v(i, j), v(i + 1, j), v(i + 1, j + 1)]);
                tris.push([v(i, j), v(i + 1, j + 1), v(i, j + 1)]);
            }
        }
        let uv = pos.iter().map(|p| p.truncate()).collect();
        (SurfaceMesh::new(pos, tris).unwrap(), uv)
    }

    /// Per node, its distinct neighbours and its cell count.
    fn fans(grid: &Grid) -> (Vec<std::collections::BTreeSet<u32>>, Vec<usize>) {
        let mut nb = vec![std::collections::BTreeSet::new(); grid.nodes.len()];
        let mut count = vec![0; grid.nodes.len()];
        for cell in &grid.cells {
            let v = cell.nodes();
            for k in 0..v.len() {
                nb[v[k] as usize].insert(v[(k + 1) % v.len()]);
                nb[v[(k + 1) % v.len()] as usize].insert(v[k]);
                count[v[k] as usize] += 1;
            }
        }
        (nb, count)
    }

    #[test]
    fn a_cone_lattice_closes_its_seam_with_every_node_regular() {
        let (mesh, uv) = annulus();
        for (cells, k, valence) in [
            (LatticeCells::Triangles, 0, 6),
            (LatticeCells::Triangles, -1, 6),
            (LatticeCells::Triangles, -2, 6),
            (LatticeCells::Triangles, 3, 6),
            (LatticeCells::Squares, -1, 4),
            (LatticeCells::Diamonds, 1, 4),
        ] {
            let units = lattice_symmetry(cells);
            let beta = 1.0 + f64::from(k) / f64::from(units);
            let h = 0.1;
            let l = cone_lattice(&mesh, &uv, h, cells, k, 1 << 20, &mut |_, _| true).unwrap();
            let (nb, count) = fans(&l.grid);
            let mut checked = 0;
            for (v, z) in l.uv.iter().enumerate() {
                // Well inside the lattice's radii (its cone radii are |ζ|^β), every node has
                // its full fan, across the seam too.
                let w = z.length().powf(beta);
                if w > 1f64.powf(beta) + 2.0 * h && w < 3f64.powf(beta) - 2.0 * h {
                    assert_eq!(nb[v].len(), valence, "{cells:?} k {k}: node {v} at {z}");
                    assert_eq!(count[v], valence, "{cells:?} k {k}: node {v} cells");
                    checked += 1;
                }
            }
            assert!(checked > 100, "{cells:?} k {k}: {checked} nodes checked");
            // Every cell turns the plane's way, those across the seam included.
            for cell in &l.grid.cells {
                let v = cell.nodes();
                let p: Vec<DVec2> = v.iter().map(|&n| l.uv[n as usize]).collect();
                let area: f64 = (0..p.len())
                    .map(|i| p[i].perp_dot(p[(i + 1) % p.len()]))
                    .sum();
                assert!(area > 0.0, "{cells:?} k {k}: cell {v:?} turns back");
            }
            // The nodes in a band round the cone: its area, 2πβ r times its width 4h, over a
            // node's share of the plane, so the cone takes k / units fewer or more than the
            // flat lattice.
            let r = 0.5 * (1.0 + 3f64.powf(beta));
            let band =
                l.uv.iter()
                    .filter(|z| (z.length().powf(beta) - r).abs() < 2.0 * h)
                    .count();
            let share = match cells {
                LatticeCells::Triangles => h * h * 3f64.sqrt() / 2.0,
                _ => h * h,
            };
            let expected = std::f64::consts::TAU * beta * r * 4.0 * h / share;
            let ratio = band as f64 / expected;
            assert!(
                (0.9..1.1).contains(&ratio),
                "{cells:?} k {k}: {band} nodes, expected {expected}"
            );
        }
    }

    #[test]
    fn the_best_cone_of_a_flat_annulus_is_flat() {
        let (mesh, uv) = annulus();
        let beta = cone_fit(&mesh, &uv).unwrap();
        assert!((beta - 1.0).abs() < 1e-3, "beta {beta}");
        // A map squeezed towards the hole as |ζ|^2: the cone undoes it, beta 2.
        let squeezed: Vec<DVec2> = uv
            .iter()
            .map(|z| z.length().sqrt() * z.normalize())
            .collect();
        let beta = cone_fit(&mesh, &squeezed).unwrap();
        assert!((beta - 2.0).abs() < 0.02, "beta {beta}");
    }
}
