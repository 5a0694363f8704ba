//! A ring (paper 7.1): the cylinder map of the annulus, then the periodic node matrix between
//! its two loops, with the count around from the edge length and the rings from the
//! conformal modulus.

use springgrid_connect::DiagonalPhase;
use springgrid_geometry::{CornerSpec, DVec2, SurfaceMesh};
use springgrid_initial::{
    LinePair, LoopDivision, RingGridOptions, RowSpacing, ring_grid_with_progress,
};
use springgrid_lscm::annulus_map;

use super::{Hold, Layout, check_counts, refuse_unhonoured};
use crate::error::GridError;
use crate::options::{GridOptions, GridSize, SizeControl, Topology};
use crate::plane::Plane;
use crate::progress::{go, line_progress};
use crate::stage::{Resolved, Stage};

/// Refuses the options a ring cannot honour: `corners` (a ring has none), `line_pair` (its
/// rows run around its loops), `lines` (its rows follow the cylinder map's circles, with no
/// line shape) and `lscm` (it is mapped by the cylinder map, not LSCM).
///
/// # Errors
/// [`GridError::InvalidOptions`] naming the options and the topology.
pub(super) fn refuse(options: &GridOptions) -> Result<(), GridError> {
    refuse_unhonoured(
        Topology::Ring,
        "a ring is laid out by its cylinder map, rows around its two loops: it has no corners, \
         no pair of sides to choose, no line shape and no LSCM map",
        &[
            ("corners", options.corners != CornerSpec::Auto),
            ("line_pair", options.line_pair.is_some()),
            ("lines", options.lines != GridOptions::DEFAULT.lines),
            ("lscm", options.lscm != GridOptions::DEFAULT.lscm),
        ],
        "leave them at their defaults on a ring",
    )
}

/// The ring: the cylinder map, then the initial grid of section 7.1 with the count around
/// from the edge length and the number of rings from the conformal modulus.
pub(super) fn layout(
    mesh: &SurfaceMesh,
    options: &GridOptions,
    progress: &mut dyn FnMut(Stage, usize, f64) -> bool,
) -> Result<Layout, GridError> {
    go(progress, Stage::Parameterization)?;
    let map = annulus_map(mesh)?;
    go(progress, Stage::InitialGrid)?;
    let mean_circumference = 0.5 * (mesh.loop_length(0) + mesh.loop_length(1));
    let phase = options.phase.unwrap_or(DiagonalPhase::Rising);
    // Rows per node around for square cells in the cylinder map, or equilateral rows √3/2 of
    // a cell apart for triangles, and diagonal squares for the diagrid.
    let rows_per_col = options.pattern.rows_per_column() / map.period;
    let m_for = |n: usize| {
        ((n as f64 * rows_per_col).round() as usize)
            .saturating_sub(1)
            .max(1)
    };
    let even = |n: usize| options.pattern.periodic_count(n);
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
            let (along, _) = options.pattern.cell_steps(l);
            let relaxed_per_matrix_edge = options.pattern.relaxed_edge_per_matrix_edge();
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
        hold: Hold::Matrix {
            sides: [Some(0), None, Some(1), None],
            fixed_corners: false,
            side_points: Vec::new(),
        },
        connected: None,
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
            uniform: None,
        },
        plane: Plane {
            uv,
            period: Some(map.period * scale),
        },
        distortion: None,
    })
}
