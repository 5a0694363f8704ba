//! The member and node schedule of a whole grid.

use serde::{Deserialize, Serialize};
use springgrid_geometry::{Cell, Edge, Grid};

use crate::cell_shape::{quad_area, quad_planarity, triangle_area};
use crate::error::ScheduleError;
use crate::length_groups::LengthGroups;
use crate::node_angles::corner_angles;
use crate::options::ScheduleOptions;
use crate::stats::{Histogram, Stats};

/// What a fabricator prices: the members (the grid's unique edges) and their lengths, the
/// nodes' valences and angles, and the cells' areas and planarity.
///
/// Lengths and areas are in model units; angles in degrees. Per-member arrays follow
/// `members` (the order of `Grid::edges`, which is also `grid.json`'s `edges`), per-node
/// arrays `grid.nodes`, per-cell arrays `grid.cells`.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Schedule {
    /// The members: each unique cell edge `(a, b)`, `a < b`, sorted.
    pub members: Vec<Edge>,
    /// Length of each member.
    pub member_length: Vec<f64>,
    /// Statistics of the member lengths (min, mean, max, std, coefficient of variation).
    pub length: Stats,
    /// Member lengths in [`ScheduleOptions::length_bins`] equal bins over `[min, max]`.
    pub length_histogram: Histogram,
    /// The members grouped at each of [`ScheduleOptions::tolerances`], in that order.
    pub length_groups: Vec<LengthGroups>,

    /// Valence of each node: the number of members meeting at it (0 for an isolated node).
    pub node_valence: Vec<u32>,
    /// `valence_counts[k]`: the number of nodes of valence `k`.
    pub valence_counts: Vec<usize>,
    /// Smallest angle at each node between two consecutive members, degrees; `None` for a
    /// node no cell uses.
    pub node_min_angle: Vec<Option<f64>>,
    /// Statistics of every angle between consecutive members over all nodes, degrees.
    pub angle: Stats,
    /// Those angles in [`ScheduleOptions::angle_bins`] equal bins over `[0°, 180°]`.
    pub angle_histogram: Histogram,

    /// Area of each cell ([`crate::triangle_area`], [`crate::quad_area`]).
    pub cell_area: Vec<f64>,
    /// Statistics of the cell areas; `total_area` is their sum.
    pub area: Stats,
    /// Sum of the cell areas.
    pub total_area: f64,
    /// Planarity of each quad ([`crate::quad_planarity`]); `None` for a triangle (always
    /// planar) or a collapsed quad.
    pub cell_planarity: Vec<Option<f64>>,
    /// Statistics of the quads' planarity (count 0 for a triangle grid).
    pub planarity: Stats,
}

/// The schedule of `grid` (see [`Schedule`]).
///
/// "Consecutive members" at a node are the two members along one cell's corner at that node,
/// so the angles at a node are its cells' corner angles: an interior node of valence `k` has
/// `k`, a boundary node one fewer (the gap outside the grid is not an angle), and a member
/// that no cell borders on one side adds none.
///
/// # Errors
/// [`ScheduleError`] for a cell naming a missing node, a non-finite coordinate, a negative or
/// non-finite tolerance, or a bin count outside `1..=MAX_BINS`; nothing is computed then.
///
/// # Runtime
/// `O(E log E + C)` for `E` members and `C` cells: a few milliseconds for 10,000 nodes.
///
/// ```
/// use springgrid_geometry::{DVec3, NodeMatrix};
/// use springgrid_schedule::{ScheduleOptions, schedule};
/// // A 3 x 3 node unit square lattice: 12 members of length 1, right angles everywhere.
/// let positions = (0..9).map(|i| DVec3::new((i % 3) as f64, (i / 3) as f64, 0.0)).collect();
/// let grid = NodeMatrix { rows: 3, cols: 3, periodic: false, positions }.quad_grid();
/// let s = schedule(&grid, &ScheduleOptions::DEFAULT).unwrap();
/// assert_eq!(s.length.count, 12);
/// assert_eq!(s.length_groups[0].count(), 1);
/// assert_eq!(s.node_valence[4], 4);
/// assert_eq!(s.angle.max, Some(90.0));
/// assert_eq!(s.total_area, 4.0);
/// ```
pub fn schedule(grid: &Grid, options: &ScheduleOptions) -> Result<Schedule, ScheduleError> {
    validate(grid, options)?;
    let p = |v: u32| grid.nodes[v as usize];

    let members = grid.edges();
    let member_length: Vec<f64> = members.iter().map(|&(a, b)| p(a).distance(p(b))).collect();
    let length = Stats::of(&member_length);
    let length_histogram = Histogram::new(
        &member_length,
        length.min.unwrap_or(0.0),
        length.max.unwrap_or(0.0),
        options.length_bins,
    );
    let length_groups = options
        .tolerances
        .iter()
        .map(|&t| LengthGroups::new(&member_length, t))
        .collect();

    let mut node_valence = vec![0u32; grid.nodes.len()];
    for &(a, b) in &members {
        node_valence[a as usize] += 1;
        node_valence[b as usize] += 1;
    }
    let max_valence = node_valence.iter().copied().max().unwrap_or(0) as usize;
    let mut valence_counts = vec![0usize; max_valence + 1];
    for &k in &node_valence {
        valence_counts[k as usize] += 1;
    }
    let mut node_min_angle: Vec<Option<f64>> = vec![None; grid.nodes.len()];
    let mut angles = Vec::with_capacity(grid.cells.len() * 4);
    for cell in &grid.cells {
        for (v, angle) in corner_angles(grid, cell) {
            let m = &mut node_min_angle[v as usize];
            *m = Some(m.map_or(angle, |m| m.min(angle)));
            angles.push(angle);
        }
    }
    let angle = Stats::of(&angles);
    let angle_histogram = Histogram::new(&angles, 0.0, 180.0, options.angle_bins);

    let mut cell_area = Vec::with_capacity(grid.cells.len());
    let mut cell_planarity = Vec::with_capacity(grid.cells.len());
    for cell in &grid.cells {
        match *cell {
            Cell::Tri([a, b, c]) => {
                cell_area.push(triangle_area(p(a), p(b), p(c)));
                cell_planarity.push(None);
            }
            Cell::Quad([a, b, c, d]) => {
                cell_area.push(quad_area(p(a), p(b), p(c), p(d)));
                cell_planarity.push(quad_planarity(p(a), p(b), p(c), p(d)));
            }
        }
    }
    let area = Stats::of(&cell_area);
    let total_area = cell_area.iter().sum();
    let planarities: Vec<f64> = cell_planarity.iter().flatten().copied().collect();
    let planarity = Stats::of(&planarities);

    Ok(Schedule {
        members,
        member_length,
        length,
        length_histogram,
        length_groups,
        node_valence,
        valence_counts,
        node_min_angle,
        angle,
        angle_histogram,
        cell_area,
        area,
        total_area,
        cell_planarity,
        planarity,
    })
}

/// The checks [`schedule`] runs first; `Ok` means it will succeed.
///
/// # Errors
/// As [`schedule`].
pub fn validate(grid: &Grid, options: &ScheduleOptions) -> Result<(), ScheduleError> {
    if let Some(&value) = options
        .tolerances
        .iter()
        .find(|t| !(t.is_finite() && **t >= 0.0))
    {
        return Err(ScheduleError::BadTolerance { value });
    }
    for (which, bins) in [
        ("length", options.length_bins),
        ("angle", options.angle_bins),
    ] {
        if !(1..=ScheduleOptions::MAX_BINS).contains(&bins) {
            return Err(ScheduleError::BadBins { which, bins });
        }
    }
    if let Some(node) = grid.nodes.iter().position(|p| !p.is_finite()) {
        return Err(ScheduleError::NonFiniteNode { node });
    }
    for (c, cell) in grid.cells.iter().enumerate() {
        if let Some(&node) = cell
            .nodes()
            .iter()
            .find(|&&v| v as usize >= grid.nodes.len())
        {
            return Err(ScheduleError::NodeOutOfRange {
                cell: c,
                node,
                node_count: grid.nodes.len(),
            });
        }
    }
    Ok(())
}
