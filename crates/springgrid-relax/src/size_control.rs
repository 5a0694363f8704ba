//! Grid size control (paper section 6, Eqs. 15-17): grid-edge springs whose slack lengths and
//! coefficients follow the grid curves they lie on, so cells may grow and shrink with the
//! surface (a waist) instead of being pulled to one uniform size (Eq. 2), which folds them.

use springgrid_geometry::{Edge, NodeMatrix};

/// Eq. (16): the slack lengths of the `s + 1` edges along one grid curve `l_{t,j}` of length
/// `curve_length`, given the lengths of the `s + 2` crossing curves `l_{s,0} .. l_{s,s+1}`:
/// `e_i = f_g l_{t,j} (l_{s,i} + l_{s,i+1}) / Σ_i (l_{s,i} + l_{s,i+1})`. The slacks along
/// the curve add up to `f_g l_{t,j}`; an edge between long crossing curves gets a long slack.
///
/// # Panics
/// With fewer than two crossing curves.
pub fn eq16_slack_lengths(f_g: f64, curve_length: f64, crossing: &[f64]) -> Vec<f64> {
    assert!(
        crossing.len() >= 2,
        "a grid curve is crossed by at least two curves"
    );
    let pair: Vec<f64> = crossing.windows(2).map(|w| w[0] + w[1]).collect();
    let total: f64 = pair.iter().sum();
    pair.iter()
        .map(|p| {
            if total > 0.0 {
                f_g * curve_length * p / total
            } else {
                0.0
            }
        })
        .collect()
}

/// Eq. (17): the coefficient of the grid-edge springs on each of the `t + 2` curves of one
/// family: `k_{t,j} = k_g Σ_i l_{t,i} / ((t + 2) l_{t,j})`, the mean curve length over this
/// curve's, so shorter curves get stiffer springs.
pub fn eq17_coefficients(k_g: f64, curve_lengths: &[f64]) -> Vec<f64> {
    let mean = curve_lengths.iter().sum::<f64>() / curve_lengths.len().max(1) as f64;
    curve_lengths
        .iter()
        .map(|&l| if l > 0.0 { k_g * mean / l } else { k_g })
        .collect()
}

/// The weight of the first and the last matrix step of a grid curve in the M2 diagrid's
/// diagonal slacks: `√3`. A half-diamond on the outline is one triangle whose base (the
/// outline edge) spans two matrix steps; with the step off the outline as long as the others
/// it rests right-angled (q 0.866 at best, the ceiling of every boundary cell of the
/// diagrid), with that step `√3` times as long it rests equilateral, and the diamonds beside
/// it become kites. Measured on the built-in narrowing examples: saddle M2 mean q 0.9638 at
/// weight 1 and 0.9716 at `√3`; the mean δ grows by 0.5-1° (the diagonal lines bend at the
/// first row off the outline).
pub const DIAGRID_OUTLINE_STEP: f64 = 1.732_050_807_568_877_2;

/// The slacks of one grid curve's matrix steps as the M2 diagrid's diagonals see them: the
/// first and the last step (those off the outline, when `ends`) weighted by
/// [`DIAGRID_OUTLINE_STEP`], the whole rescaled so the curve's slacks keep their sum
/// (`f_g` times its length, Eq. 16). A curve of fewer than three steps, or a ring's row
/// (`ends` false), is returned as it is.
///
/// ```
/// use springgrid_relax::diagrid_step_slacks;
/// let s = diagrid_step_slacks(&[1.0, 1.0, 1.0, 1.0], true);
/// assert!((s.iter().sum::<f64>() - 4.0).abs() < 1e-12);
/// assert!((s[0] / s[1] - 3f64.sqrt()).abs() < 1e-12);
/// assert_eq!(diagrid_step_slacks(&[1.0, 2.0], true), vec![1.0, 2.0]);
/// ```
pub fn diagrid_step_slacks(steps: &[f64], ends: bool) -> Vec<f64> {
    let k = steps.len();
    if !ends || k < 3 {
        return steps.to_vec();
    }
    let weight = |i: usize| {
        if i == 0 || i + 1 == k {
            DIAGRID_OUTLINE_STEP
        } else {
            1.0
        }
    };
    let sum: f64 = steps.iter().sum();
    let weighted: f64 = steps.iter().enumerate().map(|(i, x)| weight(i) * x).sum();
    if weighted.is_nan() || weighted <= 0.0 {
        return steps.to_vec();
    }
    steps
        .iter()
        .enumerate()
        .map(|(i, x)| weight(i) * x * sum / weighted)
        .collect()
}

/// Size-controlled slack lengths and coefficients for the `edges` of a grid whose nodes sit
/// at `matrix_node` in the node matrix `matrix` (curve lengths measured there).
///
/// Row edges follow their row (Eqs. 16-17 with `t = m`), column edges their column (`t = n`).
/// Diagonal edges (patterns M2-M4) take the column rule: in M3 and M4 a diagonal is as long
/// as the column edge beside it, so it gets the mean slack and coefficient of the column
/// edges at its two ends; in the M2 diagrid a diagonal spans one row step and one column step,
/// so its slack is `sqrt(row² + column²)` of the two, with the steps off the outline
/// lengthened by [`diagrid_step_slacks`] so its boundary triangles rest equilateral.
/// Returns `(slack, coefficient)` per edge.
pub fn size_control_springs(
    matrix: &NodeMatrix,
    matrix_node: &[(u32, u32)],
    edges: &[Edge],
    f_g: f64,
    k_g: f64,
    diagrid: bool,
) -> (Vec<f64>, Vec<f64>) {
    let (rows, cols) = (matrix.rows, matrix.cols);
    let cell_cols = matrix.cell_cols();
    let row_len: Vec<f64> = (0..rows)
        .map(|r| {
            (0..cell_cols)
                .map(|c| matrix.at(r, c).distance(matrix.at(r, matrix.next_col(c))))
                .sum()
        })
        .collect();
    let col_len: Vec<f64> = (0..cols)
        .map(|c| {
            (0..rows - 1)
                .map(|r| matrix.at(r, c).distance(matrix.at(r + 1, c)))
                .sum()
        })
        .collect();
    // Crossing curves of a row are the columns, in order around (closing the ring when periodic).
    let mut crossing_cols = col_len.clone();
    if matrix.periodic {
        crossing_cols.push(col_len[0]);
    }
    let row_slack: Vec<Vec<f64>> = row_len
        .iter()
        .map(|&l| eq16_slack_lengths(f_g, l, &crossing_cols))
        .collect();
    let col_slack: Vec<Vec<f64>> = col_len
        .iter()
        .map(|&l| eq16_slack_lengths(f_g, l, &row_len))
        .collect();
    // What the diagrid's diagonals see of the steps (unused by the other patterns).
    let (row_diag, col_diag): (Vec<Vec<f64>>, Vec<Vec<f64>>) = if diagrid {
        (
            row_slack
                .iter()
                .map(|v| diagrid_step_slacks(v, !matrix.periodic))
                .collect(),
            col_slack
                .iter()
                .map(|v| diagrid_step_slacks(v, true))
                .collect(),
        )
    } else {
        (Vec::new(), Vec::new())
    };
    let row_k = eq17_coefficients(k_g, &row_len);
    let col_k = eq17_coefficients(k_g, &col_len);
    // Column edge (r, c)-(r+1, c).
    let vertical = |r: usize, c: usize| (col_slack[c][r], col_k[c]);
    let mut slack = Vec::with_capacity(edges.len());
    let mut coeff = Vec::with_capacity(edges.len());
    for &(a, b) in edges {
        let (ra, ca) = matrix_node[a as usize];
        let (rb, cb) = matrix_node[b as usize];
        let ((r0, c0), (r1, c1)) = if (ra, ca) <= (rb, cb) {
            ((ra, ca), (rb, cb))
        } else {
            ((rb, cb), (ra, ca))
        };
        let (r0, c0, r1, c1) = (r0 as usize, c0 as usize, r1 as usize, c1 as usize);
        let (e, k) = if r0 == r1 {
            // A row edge: cell column index is the left node's column (wrapping on a ring).
            let c = if matrix.periodic && c0 == 0 && c1 == cols - 1 {
                cols - 1
            } else {
                c0
            };
            (row_slack[r0][c.min(cell_cols - 1)], row_k[r0])
        } else if c0 == c1 {
            vertical(r0, c0)
        } else {
            let lower = r0.min(r1);
            let (v0, v1) = (vertical(lower, c0), vertical(lower, c1));
            if diagrid {
                let c = if matrix.periodic && c0.max(c1) == cols - 1 && c0.min(c1) == 0 {
                    cols - 1
                } else {
                    c0.min(c1)
                };
                let row = row_diag[r0.min(r1)][c.min(cell_cols - 1)];
                let col = 0.5 * (col_diag[c0][lower] + col_diag[c1][lower]);
                (
                    (row * row + col * col).sqrt(),
                    0.5 * (row_k[r0.min(r1)] + 0.5 * (v0.1 + v1.1)),
                )
            } else {
                (0.5 * (v0.0 + v1.0), 0.5 * (v0.1 + v1.1))
            }
        };
        slack.push(e);
        coeff.push(k);
    }
    (slack, coeff)
}

#[cfg(test)]
mod tests {
    use super::*;
    use springgrid_geometry::DVec3;

    #[test]
    fn eq16_by_hand() {
        // A curve of length 10 crossed by curves of lengths 2, 4, 4, 6 (s = 2): the pair sums
        // are 6, 8, 10, total 24, so with f_g = 0.8 the slacks are 8 x 6/24 = 2, 8 x 8/24 = 8/3
        // and 8 x 10/24 = 10/3; they add up to f_g x 10 = 8.
        let e = eq16_slack_lengths(0.8, 10.0, &[2.0, 4.0, 4.0, 6.0]);
        let want = [2.0, 8.0 / 3.0, 10.0 / 3.0];
        for (a, b) in e.iter().zip(want) {
            assert!((a - b).abs() < 1e-12, "{e:?}");
        }
        assert!((e.iter().sum::<f64>() - 8.0).abs() < 1e-12);
    }

    #[test]
    fn eq17_by_hand() {
        // Curves 2, 4, 6 (t + 2 = 3): mean 4, so k = 280 x 4/2, 280 x 4/4, 280 x 4/6.
        let k = eq17_coefficients(280.0, &[2.0, 4.0, 6.0]);
        assert_eq!(k, vec![560.0, 280.0, 280.0 * 4.0 / 6.0]);
    }

    #[test]
    fn uniform_lattice_gives_uniform_springs() {
        // A 3 x 4 unit lattice: rows of length 3, columns of length 2. Every row edge gets
        // f_g x 3 x (2 + 2) / (3 x 4) = f_g, every column edge f_g x 2 x (3 + 3) / (2 x 6) = f_g.
        let mut positions = Vec::new();
        for r in 0..3 {
            for c in 0..4 {
                positions.push(DVec3::new(c as f64, r as f64, 0.0));
            }
        }
        let m = NodeMatrix {
            rows: 3,
            cols: 4,
            periodic: false,
            positions,
        };
        let grid = m.quad_grid();
        let edges = grid.edges();
        let mn: Vec<(u32, u32)> = (0..12).map(|k| ((k / 4) as u32, (k % 4) as u32)).collect();
        let (e, k) = size_control_springs(&m, &mn, &edges, 0.8, 280.0, false);
        assert!(e.iter().all(|&x| (x - 0.8).abs() < 1e-12), "{e:?}");
        assert!(k.iter().all(|&x| (x - 280.0).abs() < 1e-12));
    }

    #[test]
    fn diagrid_diagonals_off_the_outline_rest_longer() {
        // A 5 x 5 unit lattice (4 steps each way) connected as a diagrid, slacks by hand: every
        // step's Eq. 16 slack is f_g = 1 here; the diagrid's steps off the outline weigh √3,
        // rescaled to keep each curve's sum 4: end steps 4√3 / (2√3 + 2), inner 4 / (2√3 + 2).
        let n = 5;
        let mut positions = Vec::new();
        for r in 0..n {
            for c in 0..n {
                positions.push(DVec3::new(c as f64, r as f64, 0.0));
            }
        }
        let m = NodeMatrix {
            rows: n,
            cols: n,
            periodic: false,
            positions,
        };
        let mn: Vec<(u32, u32)> = (0..n * n)
            .map(|k| ((k / n) as u32, (k % n) as u32))
            .collect();
        let id = |r: usize, c: usize| (r * n + c) as u32;
        // Diagonals (0,0)-(1,1): both steps ends; (1,1)-(2,2): both inner; (0,2)-(1,1): ends.
        let edges = vec![
            (id(0, 0), id(1, 1)),
            (id(1, 1), id(2, 2)),
            (id(1, 1), id(0, 2)),
        ];
        let (e, _) = size_control_springs(&m, &mn, &edges, 1.0, 280.0, true);
        let s3 = 3f64.sqrt();
        let (end, inner) = (4.0 * s3 / (2.0 * s3 + 2.0), 4.0 / (2.0 * s3 + 2.0));
        let want = [
            end * 2f64.sqrt(),
            inner * 2f64.sqrt(),
            (inner * inner + end * end).sqrt(),
        ];
        for (a, b) in e.iter().zip(want) {
            assert!((a - b).abs() < 1e-12, "{e:?} {want:?}");
        }
        // The other patterns' diagonals keep the column rule.
        let (e, _) = size_control_springs(&m, &mn, &edges, 1.0, 280.0, false);
        assert!(e.iter().all(|&x| (x - 1.0).abs() < 1e-12), "{e:?}");
    }

    #[test]
    fn a_short_row_gets_short_stiff_springs() {
        // The middle row is half as long as the others (a waist).
        let mut positions = Vec::new();
        for r in 0..3 {
            let w = if r == 1 { 0.5 } else { 1.0 };
            for c in 0..4 {
                positions.push(DVec3::new(c as f64 * w, r as f64, 0.0));
            }
        }
        let m = NodeMatrix {
            rows: 3,
            cols: 4,
            periodic: false,
            positions,
        };
        let edges = m.quad_grid().edges();
        let mn: Vec<(u32, u32)> = (0..12).map(|k| ((k / 4) as u32, (k % 4) as u32)).collect();
        let (e, k) = size_control_springs(&m, &mn, &edges, 0.8, 280.0, false);
        let at = |a: u32, b: u32| edges.iter().position(|&x| x == (a, b)).unwrap();
        assert!(e[at(4, 5)] < e[at(0, 1)]);
        assert!(k[at(4, 5)] > k[at(0, 1)]);
        // Along the short row the slacks still add up to f_g times its length.
        let sum: f64 = [at(4, 5), at(5, 6), at(6, 7)].iter().map(|&i| e[i]).sum();
        assert!((sum - 0.8 * 1.5).abs() < 1e-12);
    }
}
