//! Warnings about a grid that was made but should not be trusted as it is: folded cells,
//! slivers, nodes off the surface, an edge length the surface could not give, a relaxation
//! stopped by its step limit. A warning never withholds the grid; it says what to look at.

use std::fmt;

use serde::{Deserialize, Serialize};
use springgrid_geometry::{Cell, DVec3, Grid, SurfaceIndex, SurfaceMesh};
use springgrid_quality::QualityReport;

use crate::frame::Frame;

/// What a [`GridWarning`] is about; its [`WarningKind::code`] is stable (the C ABI's
/// `SG_WARNING_*` numbers).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize, Deserialize)]
pub enum WarningKind {
    /// Cells folded over: a quad that is non-convex or self-intersecting, or a cell whose
    /// normal points against the surface's.
    FoldedCells,
    /// Cells with `q` below [`POOR_CELL_Q`] (slivers).
    PoorCells,
    /// Nodes farther from the surface than [`OFF_SURFACE_RELATIVE`] of the mean edge.
    OffSurface,
    /// The mean edge length is far from the requested one (by more than
    /// [`EDGE_LENGTH_MISMATCH`]): the surface is too small or too narrow for it.
    EdgeLength,
    /// A relaxation stopped at its step limit before its residual met the tolerance.
    StepLimit,
    /// Cells with `q` below [`CAPPED_CELL_Q`] next to a boundary corner sharper than
    /// [`SHARP_CORNER_DEG`] or flatter than [`FLAT_CORNER_DEG`]: the corner, not the grid,
    /// caps the quality there. The message names the corner.
    CornerCap,
    /// The planarity stage ([`crate::GridOptions::planar`]) left quads beyond the tolerance.
    Planarity,
}

impl WarningKind {
    /// The stable number of the kind (1-based; the C ABI's `SG_WARNING_*`).
    pub fn code(self) -> u32 {
        match self {
            Self::FoldedCells => 1,
            Self::PoorCells => 2,
            Self::OffSurface => 3,
            Self::EdgeLength => 4,
            Self::StepLimit => 5,
            Self::CornerCap => 6,
            Self::Planarity => 7,
        }
    }

    /// A short lower-case name (`grid.json`'s `warnings[].kind`).
    pub fn name(self) -> &'static str {
        match self {
            Self::FoldedCells => "folded-cells",
            Self::PoorCells => "poor-cells",
            Self::OffSurface => "off-surface",
            Self::EdgeLength => "edge-length",
            Self::StepLimit => "step-limit",
            Self::CornerCap => "corner-cap",
            Self::Planarity => "planarity",
        }
    }
}

/// One warning: its kind and a message that says what is wrong and what to try.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct GridWarning {
    /// What it is about.
    pub kind: WarningKind,
    /// A sentence for a person.
    pub message: String,
}

impl fmt::Display for GridWarning {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(&self.message)
    }
}

/// Cells below this `q` are slivers worth a warning.
pub const POOR_CELL_Q: f64 = 0.1;
/// Cells below this `q` count as capped when they sit next to a capping corner.
pub const CAPPED_CELL_Q: f64 = 0.5;
/// A boundary corner sharper than this (degrees) may cap the quality of its cells.
pub const SHARP_CORNER_DEG: f64 = 30.0;
/// A boundary corner flatter than this (degrees), but still a corner, may cap it too.
pub const FLAT_CORNER_DEG: f64 = 150.0;
/// Cells within this many mean edges of a capping corner are its to cap.
const CORNER_REACH_EDGES: f64 = 3.0;
/// Nodes farther from the surface than this fraction of the mean edge are off the surface.
pub const OFF_SURFACE_RELATIVE: f64 = 0.01;
/// Relative difference between the requested and the measured mean edge length beyond which
/// the request was not met (a quarter).
pub const EDGE_LENGTH_MISMATCH: f64 = 0.25;

/// What the checks need to know beyond the grid.
pub(crate) struct Checked<'a> {
    pub grid: &'a Grid,
    pub quality: &'a QualityReport,
    pub mesh: &'a SurfaceMesh,
    pub surface: &'a SurfaceIndex,
    /// The requested mean edge length in world units, if the size was one.
    pub edge_length: Option<f64>,
    /// The working frame the grid, mesh and surface are in (lengths are reported in world
    /// units).
    pub frame: Frame,
    /// Whether the corners were named by the caller (a bad result then hints at letting them
    /// be detected).
    pub corners_given: bool,
    /// The nodes held on points (the patch corners, anchors): a held boundary node whose
    /// cells meet flat or sharp there is a corner that may cap them.
    pub held: &'a [u32],
}

/// The warnings of a finished grid.
pub(crate) fn check(c: &Checked<'_>) -> Vec<GridWarning> {
    let mut out = Vec::new();
    let hint = if c.corners_given {
        " The corners were given by hand: check that they are the surface's four corners, or \
         let them be detected (corners auto)."
    } else {
        ""
    };
    let folded = c.quality.folded_quads + reversed_cells(c.grid, c.mesh, c.surface);
    if folded > 0 {
        out.push(GridWarning {
            kind: WarningKind::FoldedCells,
            message: format!(
                "{folded} of {} cells are folded over: the grid overlaps itself there. Try grid \
                 size control, another pattern or a larger edge length.{hint}",
                c.grid.cells.len()
            ),
        });
    }
    let poor = c
        .quality
        .cell_q
        .iter()
        .filter(|&&q| q < POOR_CELL_Q)
        .count();
    if poor > 0 {
        out.push(GridWarning {
            kind: WarningKind::PoorCells,
            message: format!(
                "{poor} cells have q below {POOR_CELL_Q} (the worst {:.3}): slivers a structure \
                 cannot use.{hint}",
                c.quality.q_min.unwrap_or(0.0)
            ),
        });
    }
    let local_mean = c.grid.mean_edge_length();
    let mean = c.frame.length_to_world(local_mean);
    if local_mean > 0.0 {
        let reach = OFF_SURFACE_RELATIVE * local_mean;
        let mut hint = None;
        let (mut off, mut worst) = (0usize, 0.0f64);
        for &p in &c.grid.nodes {
            let sp = c.surface.closest_point(p, hint);
            hint = Some(sp.triangle);
            let d = sp.distance_squared.sqrt();
            if d > reach {
                off += 1;
                worst = worst.max(d);
            }
        }
        let (reach, worst) = (
            c.frame.length_to_world(reach),
            c.frame.length_to_world(worst),
        );
        if off > 0 {
            out.push(GridWarning {
                kind: WarningKind::OffSurface,
                message: format!(
                    "{off} of {} nodes are off the surface by more than {reach:.3e} (the \
                     farthest {worst:.3e}): make the surface constraint strict or stiffer",
                    c.grid.nodes.len()
                ),
            });
        }
    }
    out.extend(corner_cap(c));
    if let Some(l) = c.edge_length {
        if mean > 0.0 && ((mean - l) / l).abs() > EDGE_LENGTH_MISMATCH {
            out.push(GridWarning {
                kind: WarningKind::EdgeLength,
                message: format!(
                    "the requested edge length {l:.4} gave a mean edge of {mean:.4} ({} nodes): \
                     the surface is too small or too narrow for it; choose an edge length \
                     nearer the surface's size",
                    c.grid.nodes.len()
                ),
            });
        }
    }
    out
}

/// The capping corners of a grid with cells below [`CAPPED_CELL_Q`]: surface outline
/// vertices that turn (sharper than [`SHARP_CORNER_DEG`], or flatter than
/// [`FLAT_CORNER_DEG`] but not smooth) and held boundary nodes whose cells meet flat or sharp
/// there (a patch corner set in a three-sided surface's split side), each with the
/// poor cells within [`CORNER_REACH_EDGES`] mean edges of it.
fn corner_cap(c: &Checked<'_>) -> Option<GridWarning> {
    let poor: Vec<(usize, DVec3)> = c
        .quality
        .cell_q
        .iter()
        .enumerate()
        .filter(|&(_, &q)| q < CAPPED_CELL_Q)
        .map(|(i, _)| {
            let nodes = c.grid.cells[i].nodes();
            let centre = nodes
                .iter()
                .map(|&k| c.grid.nodes[k as usize])
                .sum::<DVec3>()
                / nodes.len() as f64;
            (i, centre)
        })
        .collect();
    if poor.is_empty() {
        return None;
    }
    let (sharp, flat) = (SHARP_CORNER_DEG.to_radians(), FLAT_CORNER_DEG.to_radians());
    let caps = |a: f64| a < sharp || a > flat;
    let mut corners: Vec<(DVec3, f64)> = Vec::new();
    let sums = c.mesh.angle_sums();
    for lp in c.mesh.boundary_loops() {
        for &v in lp {
            let a = sums[v as usize];
            let turn = (std::f64::consts::PI - a).abs();
            if caps(a) && turn > springgrid_geometry::tolerance::CURVE_VERTEX_TURN {
                corners.push((c.mesh.positions()[v as usize], a));
            }
        }
    }
    let mut fan = vec![(0usize, 0.0f64); c.grid.nodes.len()];
    for cell in &c.grid.cells {
        let n = cell.nodes();
        for (k, &v) in n.iter().enumerate() {
            let p = c.grid.nodes[v as usize];
            let (a, b) = (
                c.grid.nodes[n[(k + n.len() - 1) % n.len()] as usize],
                c.grid.nodes[n[(k + 1) % n.len()] as usize],
            );
            let f = &mut fan[v as usize];
            f.0 += 1;
            f.1 += (a - p).angle_between(b - p);
        }
    }
    let boundary = c.grid.boundary_nodes();
    for &v in c.held {
        let v = v as usize;
        let (cells, a) = fan.get(v).copied().unwrap_or((0, 0.0));
        if v < boundary.len() && boundary[v] && cells > 0 && caps(a) {
            let p = c.grid.nodes[v];
            if corners.iter().all(|&(q, _)| {
                q.distance(p)
                    > springgrid_geometry::tolerance::COINCIDENT_RELATIVE * (1.0 + p.length())
            }) {
                corners.push((p, a));
            }
        }
    }
    let reach = CORNER_REACH_EDGES * c.grid.mean_edge_length();
    let mut named = Vec::new();
    let mut capped = 0;
    for &(p, a) in &corners {
        let near: Vec<usize> = poor
            .iter()
            .filter(|(_, centre)| centre.distance(p) <= reach)
            .map(|&(i, _)| i)
            .collect();
        if near.is_empty() {
            continue;
        }
        capped += near.len();
        let worst = near
            .iter()
            .map(|&i| c.quality.cell_q[i])
            .fold(f64::INFINITY, f64::min);
        let w = c.frame.to_world(p);
        named.push(format!(
            "({:.3}, {:.3}, {:.3}), {:.0}°, worst q {worst:.3}",
            w.x,
            w.y,
            w.z,
            a.to_degrees()
        ));
    }
    if named.is_empty() {
        return None;
    }
    Some(GridWarning {
        kind: WarningKind::CornerCap,
        message: format!(
            "{capped} of the {} cells below q {CAPPED_CELL_Q} sit by a boundary corner sharper \
             than {SHARP_CORNER_DEG}° or flatter than {FLAT_CORNER_DEG}°, which caps them: {}",
            poor.len(),
            named.join("; ")
        ),
    })
}

/// Cells whose normal points against the surface's, when most cells agree with it (the grid's
/// own orientation is whichever the majority has).
fn reversed_cells(grid: &Grid, mesh: &SurfaceMesh, surface: &SurfaceIndex) -> usize {
    let mut hint = None;
    let signs: Vec<f64> = grid
        .cells
        .iter()
        .map(|cell| {
            let p: Vec<DVec3> = cell
                .nodes()
                .iter()
                .map(|&i| grid.nodes[i as usize])
                .collect();
            let normal = match cell {
                Cell::Tri(_) => (p[1] - p[0]).cross(p[2] - p[0]),
                Cell::Quad(_) => (p[2] - p[0]).cross(p[3] - p[1]),
            };
            let centre = p.iter().copied().sum::<DVec3>() / p.len() as f64;
            let sp = surface.closest_point(centre, hint);
            hint = Some(sp.triangle);
            let [a, b, c] = mesh.triangle_points(sp.triangle as usize);
            normal.dot((b - a).cross(c - a))
        })
        .collect();
    let positive = signs.iter().filter(|&&s| s > 0.0).count();
    let negative = signs.iter().filter(|&&s| s < 0.0).count();
    positive.min(negative)
}

#[cfg(test)]
mod tests {
    use super::*;
    use springgrid_geometry::Cell;

    fn plane() -> SurfaceMesh {
        let p = vec![
            DVec3::new(0.0, 0.0, 0.0),
            DVec3::new(4.0, 0.0, 0.0),
            DVec3::new(4.0, 4.0, 0.0),
            DVec3::new(0.0, 4.0, 0.0),
        ];
        SurfaceMesh::new(p, vec![[0, 1, 2], [0, 2, 3]]).unwrap()
    }

    /// A 2 x 1 strip of unit squares; `flip` moves the middle top node past its neighbour so
    /// that one triangle turns over.
    fn strip(flip: bool) -> Grid {
        let x = if flip { 2.5 } else { 1.0 };
        Grid {
            nodes: vec![
                DVec3::new(0.0, 0.0, 0.0),
                DVec3::new(1.0, 0.0, 0.0),
                DVec3::new(2.0, 0.0, 0.0),
                DVec3::new(0.0, 1.0, 0.0),
                DVec3::new(x, 1.0, 0.0),
                DVec3::new(2.0, 1.0, 0.0),
            ],
            cells: vec![
                Cell::Tri([0, 1, 4]),
                Cell::Tri([0, 4, 3]),
                Cell::Tri([1, 2, 5]),
                Cell::Tri([1, 5, 4]),
            ],
        }
    }

    fn run(grid: &Grid, edge_length: Option<f64>, corners_given: bool) -> Vec<GridWarning> {
        run_held(grid, edge_length, corners_given, &[])
    }

    fn run_held(
        grid: &Grid,
        edge_length: Option<f64>,
        corners_given: bool,
        held: &[u32],
    ) -> Vec<GridWarning> {
        let mesh = plane();
        let surface = SurfaceIndex::new(&mesh);
        let quality = springgrid_quality::evaluate(grid);
        check(&Checked {
            grid,
            quality: &quality,
            mesh: &mesh,
            surface: &surface,
            edge_length,
            frame: Frame::IDENTITY,
            corners_given,
            held,
        })
    }

    #[test]
    fn a_clean_grid_has_no_warning() {
        assert_eq!(run(&strip(false), Some(1.1), false), vec![]);
    }

    #[test]
    fn a_turned_over_triangle_is_a_folded_cell_and_the_hint_names_the_corners() {
        let w = run(&strip(true), None, true);
        let folded = w
            .iter()
            .find(|w| w.kind == WarningKind::FoldedCells)
            .unwrap();
        assert!(folded.message.starts_with("1 of 4 cells"), "{folded}");
        assert!(folded.message.contains("corners auto"), "{folded}");
    }

    #[test]
    fn off_surface_nodes_and_a_missed_edge_length_are_reported() {
        let mut g = strip(false);
        g.nodes[4].z = 0.5;
        let w = run(&g, Some(100.0), false);
        let kinds: Vec<WarningKind> = w.iter().map(|w| w.kind).collect();
        assert_eq!(
            kinds,
            vec![WarningKind::OffSurface, WarningKind::EdgeLength]
        );
        assert!(w[0].message.starts_with("1 of 6 nodes"), "{}", w[0]);
        assert!(w[1].message.contains("100.0000"), "{}", w[1]);
    }

    /// Two flat triangles over a node held on a straight stretch of the outline (a patch corner
    /// at 180°): the corner caps them and is named; not held, it is just a side node.
    #[test]
    fn slivers_at_a_flat_held_corner_name_it() {
        let g = Grid {
            nodes: vec![
                DVec3::new(0.0, 0.0, 0.0),
                DVec3::new(1.0, 0.0, 0.0),
                DVec3::new(2.0, 0.0, 0.0),
                DVec3::new(1.0, 0.2, 0.0),
            ],
            cells: vec![Cell::Tri([0, 1, 3]), Cell::Tri([1, 2, 3])],
        };
        let capped = run_held(&g, None, false, &[1]);
        let cap = capped
            .iter()
            .find(|w| w.kind == WarningKind::CornerCap)
            .expect("the flat held corner caps the slivers");
        assert!(cap.message.starts_with("2 of the 2 cells"), "{cap}");
        assert!(cap.message.contains("(1.000, 0.000, 0.000), 180°"), "{cap}");
        // The plane's own corners are right angles: nothing caps the slivers then.
        let free = run_held(&g, None, false, &[]);
        assert!(
            free.iter().all(|w| w.kind != WarningKind::CornerCap),
            "{free:?}"
        );
    }

    #[test]
    fn codes_are_stable_and_distinct() {
        let all = [
            WarningKind::FoldedCells,
            WarningKind::PoorCells,
            WarningKind::OffSurface,
            WarningKind::EdgeLength,
            WarningKind::StepLimit,
            WarningKind::CornerCap,
            WarningKind::Planarity,
        ];
        let codes: Vec<u32> = all.iter().map(|k| k.code()).collect();
        assert_eq!(codes, vec![1, 2, 3, 4, 5, 6, 7]);
    }
}
