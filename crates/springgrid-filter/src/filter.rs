//! Grid filtering (paper sections 7.3-7.4): every cell judged by its inside ratio, the
//! boundary cleaned, and the kept cells re-indexed into a new grid.

use serde::{Deserialize, Serialize};
use springgrid_geometry::{Cell, DVec2, Grid, tolerance};

use crate::cleanup::{EdgeCounts, clean, edge_key};
use crate::corners::cut_corners;
use crate::error::FilterError;
use crate::options::FilterOptions;
use crate::region::Region;
use crate::rule::{CellFate, Rule};
use crate::trim::{TrimLoop, twice_signed_area};
use crate::validate::prepare_trims;

/// A filtered grid and how it came from the input.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Filtered {
    /// The kept cells (and corner triangles), over the nodes they use, renumbered in input
    /// order. Positions are the input grid's 3D nodes.
    pub grid: Grid,
    /// For each node of `grid`, its index in the input grid.
    pub node_origin: Vec<u32>,
    /// For each input cell, what became of it.
    pub cell_fate: Vec<CellFate>,
    /// For each node of `grid`: `Some(loop index)` when the node lies on a boundary edge the
    /// filtering created (a boundary edge of `grid` that was not a boundary edge of the
    /// input, including the diagonal of a corner triangle), naming the trim loop nearest to
    /// it in the parameter plane; `None` otherwise. These are the nodes the final relaxation
    /// pulls onto the trim curves.
    pub trim_node: Vec<Option<u32>>,
    /// For each input cell, `S_in / S_out` in the parameter plane (Eq. 18):
    /// `f64::INFINITY` for a cell wholly inside the kept region, 0 for one wholly outside.
    pub ratios: Vec<f64>,
}

impl Filtered {
    /// The grid lines of the input (triples `a v b` of consecutive nodes, input indices) that
    /// survive whole in the filtered grid, renumbered: both edges still there.
    ///
    /// ```
    /// # use springgrid_filter::{DVec2, FilterOptions, TrimLoop, filter};
    /// # use springgrid_geometry::{Cell, DVec3, Grid};
    /// // Three quads in a row; an outline keeps the first two.
    /// let nodes: Vec<DVec3> = (0..8).map(|i| DVec3::new((i % 4) as f64, (i / 4) as f64, 0.0)).collect();
    /// let uv: Vec<DVec2> = nodes.iter().map(|p| p.truncate()).collect();
    /// let cells = (0..3).map(|i| Cell::Quad([i, i + 1, i + 5, i + 4])).collect();
    /// let grid = Grid { nodes, cells };
    /// let keep = TrimLoop::outline(vec![DVec2::new(-0.1, -0.1), DVec2::new(2.1, -0.1), DVec2::new(2.1, 1.1), DVec2::new(-0.1, 1.1)]);
    /// let f = filter(&grid, &uv, &[keep], None, &FilterOptions::DEFAULT).unwrap();
    /// // The line 0-1-2 survives; 1-2-3 loses its edge 2-3.
    /// assert_eq!(f.carry_lines(&[[0, 1, 2], [1, 2, 3]]), vec![[0, 1, 2]]);
    /// ```
    pub fn carry_lines(&self, lines: &[[u32; 3]]) -> Vec<[u32; 3]> {
        let input_nodes = self
            .node_origin
            .iter()
            .map(|&o| o as usize + 1)
            .max()
            .unwrap_or(0);
        let mut new_index = vec![u32::MAX; input_nodes];
        for (i, &o) in self.node_origin.iter().enumerate() {
            new_index[o as usize] = i as u32;
        }
        let edges = self.grid.edges();
        let has_edge = |a: u32, b: u32| edges.binary_search(&(a.min(b), a.max(b))).is_ok();
        lines
            .iter()
            .map(|l| l.map(|v| new_index.get(v as usize).copied().unwrap_or(u32::MAX)))
            .filter(|l| {
                l.iter().all(|&v| v != u32::MAX) && has_edge(l[0], l[1]) && has_edge(l[1], l[2])
            })
            .collect()
    }
}

/// Filters `grid` against trim loops in the parameter plane.
///
/// * `grid`: `#N` nodes, `#C` cells, as node connection produced it over the extended
///   (untrimmed) surface.
/// * `node_uv`: `#N` parameter-plane points, one per node.
/// * `trims`: the loops; see [`TrimLoop`] and [`crate::TrimKind`]. No loops keeps
///   everything.
/// * `period`: `Some(P)` when the plane wraps in `u` with period `P` (a ring surface cut at
///   `u = 0`): each cell's corners are unwrapped to within `P/2` of its first corner, and
///   its overlap with a loop is summed over the loop's copies shifted by `k P`.
///
/// Each quad follows Eq. (18) and each triangle Eq. (19) (see the crate documentation for
/// the corner-triangle choice). The boundary is then cleaned until stable: a created ear
/// whose own ratio is below [`FilterOptions::keep_above`] goes (unless
/// [`FilterOptions::remove_ears`] is off), and at a created bow-tie vertex every fan but the
/// one with the most inside area goes (always). Unused nodes are dropped.
///
/// # Runtime
/// `O(C log C)` for the invariant check and edge tables, plus `O(n)` clipping work for each
/// (cell, loop) pair where the loop's edges may pass through the cell's bounding box (`n`
/// loop points; found with a per-loop bucket grid of `~4n` buckets built in `O(n^1.5)`);
/// every other pair costs a box test and a bucket look-up. Validation is `O(n log n)` in
/// practice (see [`crate::validate_trims`]); the cleanup only revisits nodes of changed
/// cells. Finding the nearest loop costs `O(total loop points)` per created-boundary node.
/// A 10 000-quad grid with two 500-point holes filters in about 10 ms (release build).
///
/// # Errors
/// Bad options ([`FilterError::InvalidOption`]), any [`crate::validate_trims`] error, an
/// input grid failing its invariants, a `node_uv` of the wrong length or with a non-finite
/// point, [`FilterError::PeriodTooSmall`] for a period below the resolution of the `u`
/// values, [`FilterError::NothingLeft`] when every cell goes, and [`FilterError::Internal`]
/// should the output break an invariant (a bug). On error nothing is returned.
///
/// ```
/// use springgrid_filter::{CellFate, DVec2, FilterOptions, TrimLoop, filter};
/// use springgrid_geometry::{Cell, DVec3, Grid};
/// // Two unit quads side by side; a hole over the right half of the right one.
/// let grid = Grid {
///     nodes: (0..6).map(|i| DVec3::new((i % 3) as f64, (i / 3) as f64, 0.0)).collect(),
///     cells: vec![Cell::Quad([0, 1, 4, 3]), Cell::Quad([1, 2, 5, 4])],
/// };
/// let uv: Vec<DVec2> = grid.nodes.iter().map(|p| p.truncate()).collect();
/// let hole = TrimLoop::hole(vec![
///     DVec2::new(1.5, -1.0),
///     DVec2::new(3.0, -1.0),
///     DVec2::new(3.0, 2.0),
///     DVec2::new(1.5, 2.0),
/// ]);
/// let f = filter(&grid, &uv, &[hole], None, &FilterOptions::DEFAULT).unwrap();
/// assert_eq!(f.cell_fate[0], CellFate::Kept);
/// // Half inside: ratio 1, so one corner triangle of the right quad stays.
/// assert!(matches!(f.cell_fate[1], CellFate::Triangle(_)));
/// assert_eq!(f.grid.cells.len(), 2);
/// ```
pub fn filter(
    grid: &Grid,
    node_uv: &[DVec2],
    trims: &[TrimLoop],
    period: Option<f64>,
    options: &FilterOptions,
) -> Result<Filtered, FilterError> {
    // Eqs. (18-19) compare areas, so the plane may be scaled freely. Scaling by a power of
    // two is exact, so bringing the largest coordinate near 1 changes no decision at an
    // ordinary scale and keeps the products of coordinates from overflowing (a plane at
    // 1e214 gave a NaN area and a panic) or underflowing at extreme ones.
    let Some(s) = plane_scale(node_uv, trims, period) else {
        return filter_scaled(grid, node_uv, trims, period, options);
    };
    let uv: Vec<DVec2> = node_uv.iter().map(|&p| p * s).collect();
    let trims: Vec<TrimLoop> = trims
        .iter()
        .map(|t| TrimLoop {
            points: t.points.iter().map(|&p| p * s).collect(),
            kind: t.kind,
        })
        .collect();
    filter_scaled(grid, &uv, &trims, period.map(|p| p * s), options)
        .map_err(|e| e.unscaled(1.0 / s))
}

/// The power of two that brings the largest finite coordinate of the plane (node points, loop
/// points, period) into `[1, 2)`, or `None` when there is nothing to scale or it is 1.
fn plane_scale(node_uv: &[DVec2], trims: &[TrimLoop], period: Option<f64>) -> Option<f64> {
    let largest = node_uv
        .iter()
        .chain(trims.iter().flat_map(|t| &t.points))
        .flat_map(|p| [p.x.abs(), p.y.abs()])
        .chain(period.map(f64::abs))
        .filter(|x| x.is_finite())
        .fold(0.0, f64::max);
    if largest == 0.0 {
        return None;
    }
    // Within ±1020 so that both the factor and its inverse are normal powers of two.
    let e = (largest.log2().floor() as i32).clamp(-1020, 1020);
    (e != 0).then(|| 2f64.powi(-e))
}

/// [`filter`] on a plane already scaled.
fn filter_scaled(
    grid: &Grid,
    node_uv: &[DVec2],
    trims: &[TrimLoop],
    period: Option<f64>,
    options: &FilterOptions,
) -> Result<Filtered, FilterError> {
    options.validate()?;
    let loops = prepare_trims(trims, period)?;
    grid.check_invariants()
        .map_err(|reason| FilterError::InvalidGrid { reason })?;
    if node_uv.len() != grid.nodes.len() {
        return Err(FilterError::UvCountMismatch {
            nodes: grid.nodes.len(),
            uvs: node_uv.len(),
        });
    }
    if let Some(node) = node_uv.iter().position(|p| !p.is_finite()) {
        return Err(FilterError::NonFiniteUv { node });
    }
    if let Some(period) = period {
        // Unwrapping rounds `du / period`: beyond 2^52 windings that is noise (and at a
        // subnormal period, infinity and NaN areas).
        let largest_u = node_uv
            .iter()
            .chain(trims.iter().flat_map(|t| &t.points))
            .map(|p| p.x.abs())
            .fold(0.0, f64::max);
        // `period` is finite and positive here (`prepare_trims`), so the ratio is not NaN.
        if largest_u / period >= 2f64.powi(52) {
            return Err(FilterError::PeriodTooSmall { period, largest_u });
        }
    }
    let region = Region::new(loops, period);

    // Each cell's corners, unwrapped on a periodic plane so the cell is connected.
    let corners = |cell: &Cell| -> Vec<DVec2> {
        let v = cell.nodes();
        let first = node_uv[v[0] as usize];
        v.iter()
            .map(|&i| {
                let p = node_uv[i as usize];
                match period {
                    Some(per) => {
                        let du = p.x - first.x;
                        DVec2::new(first.x + du - per * (du / per).round(), p.y)
                    }
                    None => p,
                }
            })
            .collect()
    };
    let uv: Vec<Vec<DVec2>> = grid.cells.iter().map(corners).collect();
    let mean_area = if uv.is_empty() {
        0.0
    } else {
        uv.iter()
            .map(|p| 0.5 * twice_signed_area(p).abs())
            .sum::<f64>()
            / uv.len() as f64
    };
    let mut rule = Rule::new(
        &region,
        options,
        tolerance::DEGENERATE_AREA_RELATIVE * mean_area,
    );
    let decisions: Vec<_> = grid
        .cells
        .iter()
        .zip(&uv)
        .map(|(cell, p)| rule.decide(cell, p))
        .collect();

    let mut shapes: Vec<Option<Cell>> = grid
        .cells
        .iter()
        .zip(&decisions)
        .map(|(cell, d)| match d.fate {
            CellFate::Kept => Some(*cell),
            CellFate::Removed => None,
            CellFate::Triangle(t) => Some(Cell::Tri(t)),
        })
        .collect();
    let kept_in: Vec<f64> = decisions.iter().map(|d| d.kept_in).collect();
    let kept_ratio: Vec<f64> = decisions.iter().map(|d| d.kept_ratio).collect();
    clean(
        grid.nodes.len(),
        &grid.cells,
        &mut shapes,
        &kept_in,
        &kept_ratio,
        options.ear_keep_above,
        options.remove_ears,
    );
    let cuts = if options.cut_corners {
        cut_corners(&grid.cells, &mut shapes, node_uv, period, &|p| {
            region.closest_point(p)
        })
    } else {
        Vec::new()
    };
    if shapes.iter().all(Option::is_none) {
        return Err(FilterError::NothingLeft {
            cells: grid.cells.len(),
        });
    }
    let mut cell_fate: Vec<CellFate> = shapes
        .iter()
        .zip(&decisions)
        .map(|(s, d)| {
            if s.is_some() {
                d.fate
            } else {
                CellFate::Removed
            }
        })
        .collect();
    for &(kept, _, tri) in &cuts {
        cell_fate[kept] = CellFate::Triangle(tri);
    }

    // Renumber the used nodes in input order.
    let mut new_index = vec![u32::MAX; grid.nodes.len()];
    for shape in shapes.iter().flatten() {
        for &v in shape.nodes() {
            new_index[v as usize] = 0;
        }
    }
    let mut node_origin = Vec::new();
    for (i, slot) in new_index.iter_mut().enumerate() {
        if *slot == 0 {
            *slot = node_origin.len() as u32;
            node_origin.push(i as u32);
        }
    }
    let renumber = |cell: &Cell| match *cell {
        Cell::Tri(v) => Cell::Tri(v.map(|i| new_index[i as usize])),
        Cell::Quad(v) => Cell::Quad(v.map(|i| new_index[i as usize])),
    };
    let out = Grid {
        nodes: node_origin
            .iter()
            .map(|&i| grid.nodes[i as usize])
            .collect(),
        cells: shapes.iter().flatten().map(renumber).collect(),
    };

    // Created boundary edges: boundary now, not boundary in the input.
    let input_edges = EdgeCounts::new(grid.cells.iter());
    let mut on_created = vec![false; out.nodes.len()];
    for ((a, b), n) in EdgeCounts::new(out.cells.iter()).iter() {
        let (ia, ib) = (node_origin[a as usize], node_origin[b as usize]);
        if n == 1 && input_edges.get(edge_key(ia, ib)) != 1 {
            on_created[a as usize] = true;
            on_created[b as usize] = true;
        }
    }
    let trim_node = on_created
        .iter()
        .zip(&node_origin)
        .map(|(&created, &i)| {
            if !created {
                return None;
            }
            region
                .nearest_loop(node_uv[i as usize])
                .map(|(l, _)| l as u32)
        })
        .collect();

    out.check_invariants()
        .map_err(|reason| FilterError::Internal { reason })?;
    Ok(Filtered {
        grid: out,
        node_origin,
        cell_fate,
        trim_node,
        ratios: decisions.iter().map(|d| d.ratio).collect(),
    })
}
