//! A four-sided patch (paper 5.1): the LSCM map, then the initial node matrix between its four
//! sides, with counts from the side lengths and the pattern's cells (graded where the surface
//! narrows), the divided pair of sides and the diagonal phase chosen from the corner angles.

use springgrid_connect::{DiagonalPhase, Pattern};
use springgrid_geometry::{CornerSpec, NodeMatrix, PatchSides, SurfaceMesh};
use springgrid_initial::{InitialGridOptions, LinePair, initial_grid_with_progress};
use springgrid_lscm::lscm;

use super::{Hold, Layout, check_counts, refuse_unhonoured};
use crate::error::GridError;
use crate::options::{GridOptions, GridSize, SizeControl, Topology};
use crate::plane::Plane;
use crate::progress::{go, line_progress};
use crate::stage::{Resolved, Stage};

/// Refuses the options a patch cannot honour: [`GridOptions::ring_grid_edge`], a factor of
/// rings only. Everything else shapes the patch's node matrix or its relaxations.
///
/// # Errors
/// [`GridError::InvalidOptions`] naming the options and the topology.
pub(super) fn refuse(options: &GridOptions) -> Result<(), GridError> {
    refuse_unhonoured(
        Topology::Patch,
        "a patch has no ring's grid-edge factor",
        &[(
            "ring_grid_edge",
            options.ring_grid_edge != GridOptions::DEFAULT.ring_grid_edge,
        )],
        "leave ring_grid_edge at its default on a patch",
    )
}

/// The four-sided patch cut at `corners`: LSCM, then the initial grid of section 5.1.
/// `topology` is what [`Resolved`] reports: a three-sided surface in pattern M2 is this patch
/// with its longest side split at its middle (see [`super::three_sided`]). `trimmed`: trims
/// will cut the grid, which may cut its corners away, so M2 takes no phase or count parity
/// from the patch's corners ([`diagrid_choice`]).
pub(super) fn layout(
    mesh: &SurfaceMesh,
    options: &GridOptions,
    corners: CornerSpec,
    topology: Topology,
    trimmed: bool,
    progress: &mut dyn FnMut(Stage, usize, f64) -> bool,
) -> Result<Layout, GridError> {
    let sides = PatchSides::new(mesh, corners)?;
    go(progress, Stage::Parameterization)?;
    let param = lscm(mesh, &options.lscm)?;
    let distortion = springgrid_lscm::angle_distortion(mesh, &param.uv).max_abs;

    go(progress, Stage::InitialGrid)?;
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
            let parity_ok = |m: usize| Pattern::M4.split_corners(phase, m)[2] == want_rising_last;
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
    let corner_angles = [angle(0), angle(1), angle(2), angle(3)];
    // M2 takes its phase (the parity of its diamonds' corners) and the parity of its counts
    // from the corner angles: see [`diagrid_choice`].
    let diagrid = |n_real: f64, m_real: f64| {
        let fixed = matches!(options.size, GridSize::Counts { .. });
        diagrid_choice(
            corner_angles,
            options.phase,
            (n_real, fixed),
            (m_real, fixed),
        )
    };
    let diagrid_corners = options.pattern.is_diagrid() && !trimmed;
    let (phase, n, m) = if diagrid_corners {
        let n_real = match options.size {
            GridSize::EdgeLength(l) => (row_len / options.pattern.cell_steps(l).0 - 1.0).max(1.0),
            GridSize::Counts { .. } => n as f64,
        };
        diagrid(n_real, m_ideal)
    } else if options.pattern.is_diagrid() {
        // Trimmed: the parity of the untrimmed matrix.
        (options.phase.unwrap_or(DiagonalPhase::Rising), n, m)
    } else {
        (phase, n, m)
    };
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
    if let GridSize::EdgeLength(l) = options.size {
        // The sides only estimate the grid curves: where the surface rises or bulges between
        // its sides (a dome over a flat outline) the curves are longer than the sides, and
        // counts from the sides leave the mean edge long (`seven-sided`: 1.09 of the request).
        // So the counts follow the first grid's measured curves: their harmonic mean when
        // cells grade with the width, their arithmetic mean when they are uniform.
        let (rows_len, columns_len) = if size_control {
            (curves.rows_harmonic, curves.columns_harmonic)
        } else {
            (curves.rows_mean, curves.columns_mean)
        };
        let (along, across) = options.pattern.cell_steps(l);
        let measured_n = ((rows_len / along).round() as usize)
            .saturating_sub(1)
            .max(1);
        let measured_m = pick_m((columns_len / across - 1.0).max(1.0));
        let (measured_n, measured_m) = if diagrid_corners {
            let (_, n, m) = diagrid(
                (rows_len / along - 1.0).max(1.0),
                (columns_len / across - 1.0).max(1.0),
            );
            (n, m)
        } else {
            (measured_n, measured_m)
        };
        // Graded counts always follow the curves; uniform ones only where the sides' lengths
        // miss the measured curves' by more than the mean edge's tolerance (lengths, not
        // rounded counts: at coarse cells one count is more than 5 %), so a patch whose sides
        // stand for its curves keeps the counts its sides give.
        let misses = |measured: f64, sides: f64| {
            let t = GridOptions::COUNT_TOLERANCE;
            !(1.0 / (1.0 + t)..=1.0 + t).contains(&(measured / sides))
        };
        // `SizeControl::Off` asks for the paper's grid as published: uniform springs on the
        // counts the sides give.
        let recount = match options.size_control {
            SizeControl::Off => false,
            _ => size_control || misses(rows_len, row_len) || misses(columns_len, col_len),
        };
        if (measured_n, measured_m) != (n, m) && recount {
            (n, m) = (measured_n, measured_m);
            initial = build(n, m)?;
        }
    }
    Ok(Layout {
        nodes: initial.nodes,
        curves: initial.sides.to_vec(),
        hold: Hold::Matrix {
            sides: [Some(0), Some(1), Some(2), Some(3)],
            fixed_corners: true,
            side_points: sides
                .merged
                .iter()
                .map(|&v| mesh.positions()[v as usize])
                .collect(),
        },
        connected: None,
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
            uniform: None,
        },
        plane: Plane {
            uv: param.uv,
            period: None,
        },
        distortion: Some(distortion),
    })
}

/// Corner angles (radians) within which of a right angle it does not matter whether the M2
/// diagrid splits the corner: there its count nearest the request wins.
const DIAGRID_CORNER_MARGIN: f64 = 5.0 * std::f64::consts::PI / 180.0;

/// M2's phase, `n` and `m`.
type DiagridChoice = (DiagonalPhase, usize, usize);

/// M2's phase and counts on a patch with corner angles `angle` (radians, matrix order as
/// [`Pattern::diagrid_split_corners`]): each count is `(value, fixed)`, the real-valued ideal
/// count (rounded down or up) or one given by the caller (kept), and `phase` the caller's.
///
/// A corner the diagrid splits sits in two triangles with half its angle each, an unsplit
/// one in a single triangle with the whole angle: an obtuse corner wants splitting, an
/// acute one not (a 51° corner split leaves two 26° angles, q about 0.65, where the
/// quarter diamond reaches 0.95). The phase fixes corner `(0,0)`, the parities of `n`, `m`
/// and `n + m` the other three; the choice is the one that leaves the least corner angle
/// (beyond [`DIAGRID_CORNER_MARGIN`] of a right angle) on the wrong side, then the counts
/// nearest their ideal.
pub(super) fn diagrid_choice(
    angle: [f64; 4],
    phase: Option<DiagonalPhase>,
    n: (f64, bool),
    m: (f64, bool),
) -> DiagridChoice {
    let candidates = |(x, fixed): (f64, bool)| -> Vec<usize> {
        if fixed {
            vec![x.round().max(1.0) as usize]
        } else {
            let lo = x.floor().max(1.0) as usize;
            vec![lo, lo + 1]
        }
    };
    let phases = match phase {
        Some(p) => vec![p],
        None => vec![DiagonalPhase::Rising, DiagonalPhase::Falling],
    };
    let right = std::f64::consts::FRAC_PI_2;
    let mut best: Option<((f64, f64), DiagridChoice)> = None;
    for &p in &phases {
        for &cn in &candidates(n) {
            for &cm in &candidates(m) {
                let split = Pattern::diagrid_split_corners(p, cn, cm);
                let wrong: f64 = (0..4)
                    .map(|j| {
                        let off = (angle[j] - right).abs();
                        if split[j] != (angle[j] > right) && off > DIAGRID_CORNER_MARGIN {
                            off
                        } else {
                            0.0
                        }
                    })
                    .sum();
                let dev =
                    (cn as f64 - n.0).abs() / n.0.max(1.0) + (cm as f64 - m.0).abs() / m.0.max(1.0);
                if best.is_none_or(|(b, _)| (wrong, dev) < b) {
                    best = Some(((wrong, dev), (p, cn, cm)));
                }
            }
        }
    }
    best.map_or((DiagonalPhase::Rising, 1, 1), |(_, c)| c)
}

/// The lengths of a node matrix's grid curves: its columns (the `n + 2` curves across the
/// divided pair of sides) and its rows (the `m + 2` curves along them).
struct CurveLengths {
    rows: Vec<f64>,
    columns: Vec<f64>,
    rows_harmonic: f64,
    columns_harmonic: f64,
    rows_mean: f64,
    columns_mean: f64,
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
        let mean = |v: &[f64]| v.iter().sum::<f64>() / v.len() as f64;
        Self {
            rows_mean: mean(&rows),
            columns_mean: mean(&columns),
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

/// `(n, m)` for a size request: `n` from the row sides, `m` (unrounded) from the column sides.
fn counts(size: GridSize, pattern: Pattern, row_len: f64, col_len: f64) -> (usize, f64) {
    match size {
        GridSize::Counts { n, m } => (n, m as f64),
        GridSize::EdgeLength(l) => {
            let (along, across) = pattern.cell_steps(l);
            let n = ((row_len / along).round() as usize)
                .saturating_sub(1)
                .max(1);
            let m = (col_len / across - 1.0).max(1.0);
            (n, m)
        }
    }
}

#[cfg(test)]
mod diagrid_tests {
    use super::*;

    const DEG: f64 = std::f64::consts::PI / 180.0;

    #[test]
    fn acute_corners_stay_whole_and_obtuse_ones_split() {
        let free = |x: f64| (x, false);
        // Four 51° corners (the saddle): none split, so n, m odd and the phase falling.
        let (p, n, m) = diagrid_choice([51.0 * DEG; 4], None, free(24.3), free(9.4));
        assert_eq!((p, n, m), (DiagonalPhase::Falling, 25, 9));
        assert_eq!(Pattern::diagrid_split_corners(p, n, m), [false; 4]);
        // Four 120° corners: every one split.
        let (p, n, m) = diagrid_choice([120.0 * DEG; 4], None, free(24.3), free(9.4));
        assert_eq!(Pattern::diagrid_split_corners(p, n, m), [true; 4]);
        // Obtuse at (0,0) and (0,n+1), acute at the far end: all four can be met.
        let a = [110.0 * DEG, 110.0 * DEG, 70.0 * DEG, 70.0 * DEG];
        let (p, n, m) = diagrid_choice(a, None, free(24.3), free(9.4));
        assert_eq!(
            Pattern::diagrid_split_corners(p, n, m),
            [true, true, false, false]
        );
        // Near-right corners do not matter: the counts nearest the ideal win.
        let (_, n, m) = diagrid_choice([88.0 * DEG; 4], None, free(24.3), free(9.4));
        assert_eq!((n, m), (24, 9));
    }

    #[test]
    fn given_counts_and_phase_are_kept() {
        // Counts given: only the phase follows the corners (here either leaves two whole).
        let (p, n, m) = diagrid_choice([51.0 * DEG; 4], None, (24.0, true), (9.0, true));
        assert_eq!((n, m), (24, 9));
        let whole = Pattern::diagrid_split_corners(p, n, m)
            .iter()
            .filter(|&&s| !s)
            .count();
        assert_eq!(whole, 2);
        // A phase given: rising splits (0,0), and the parities of n + 1, m + 1 and n + m
        // cannot all be odd, so one more corner is split: the nearest counts that do it.
        let (p, n, m) = diagrid_choice(
            [51.0 * DEG; 4],
            Some(DiagonalPhase::Rising),
            (24.3, false),
            (9.4, false),
        );
        assert_eq!((p, n, m), (DiagonalPhase::Rising, 24, 9));
        assert_eq!(
            Pattern::diagrid_split_corners(p, n, m),
            [true, false, false, true]
        );
    }
}
