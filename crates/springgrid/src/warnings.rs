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
            Self::Planarity => 6,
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

    #[test]
    fn codes_are_stable_and_distinct() {
        let all = [
            WarningKind::FoldedCells,
            WarningKind::PoorCells,
            WarningKind::OffSurface,
            WarningKind::EdgeLength,
            WarningKind::StepLimit,
            WarningKind::Planarity,
        ];
        let codes: Vec<u32> = all.iter().map(|k| k.code()).collect();
        assert_eq!(codes, vec![1, 2, 3, 4, 5, 6]);
    }
}
