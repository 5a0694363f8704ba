//! The spring forces of the paper, each accumulated into a per-node force buffer.
//! Every spring is linear (Eq. 1): `T = k (e - |d|) d / |d|`, pushing its ends apart when
//! shorter than its slack length `e` and pulling them together when longer.

use springgrid_geometry::{Cell, DVec3};

use crate::options::SpringCoefficients;
use crate::spring_net::SpringNet;

/// Adds the force of a linear spring between nodes `i` and `j` (Eq. 1), given
/// `d = x_j - x_i` and its length.
#[inline]
fn spring(f: &mut [DVec3], i: usize, j: usize, d: DVec3, len: f64, k: f64, e: f64) {
    if len <= 0.0 {
        return;
    }
    // Force on i along d: k (|d| - e) d/|d| (a stretched spring pulls i toward j).
    let t = d * (k * (len - e) / len);
    f[i] += t;
    f[j] -= t;
}

/// The face-edge springs of one cell of `N` sides (Eq. 5): each edge's tension gets
/// `k_f (l - e_f)`, `e_f` the mean current length of the cell's edges. The lengths are read
/// once (a cell of fixed size: no slice bounds per edge).
#[inline]
fn face_edges<const N: usize>(len: &[f64], tension: &mut [f64], edges: [u32; N], k_f: f64) {
    let l = edges.map(|e| len[e as usize]);
    let mut e_f = 0.0;
    for &li in &l {
        e_f += li;
    }
    e_f /= N as f64;
    for (&e, &li) in edges.iter().zip(&l) {
        tension[e as usize] += k_f * (li - e_f);
    }
}

/// Reused per-step buffers.
#[derive(Debug, Default)]
pub(crate) struct Scratch {
    /// Per edge `(a, b)`, `x_b - x_a`: computed once, for the length and the force.
    d: Vec<DVec3>,
    len: Vec<f64>,
    tension: Vec<f64>,
}

/// The grid-edge springs (Eqs. 2-4, or Eq. 15 with size control), the face-edge springs
/// (Eqs. 5, 7, 8) and the visual springs (Eq. 6), accumulated into `f`. Returns the mean edge
/// length `l̄`.
///
/// Each edge's length is computed once: its grid-edge spring and the face-edge springs of
/// the one or two cells beside it act along the same line, so their tensions are summed per
/// edge and applied in one pass.
pub(crate) fn edge_springs(
    x: &[DVec3],
    f: &mut [DVec3],
    net: &SpringNet,
    c: &SpringCoefficients,
    s: &mut Scratch,
) -> f64 {
    let edges = &net.edges;
    // Structure of arrays: the differences once, then the lengths from them (the same bits
    // as `distance`, whose operand order does not change a length).
    s.d.clear();
    s.d.extend(edges.iter().map(|&(a, b)| x[b as usize] - x[a as usize]));
    s.len.clear();
    s.len.extend(s.d.iter().map(|d| d.length()));
    let l_mean = if edges.is_empty() {
        0.0
    } else {
        s.len.iter().sum::<f64>() / edges.len() as f64
    };
    s.tension.clear();
    match &net.edge_springs {
        Some((rest, k)) => s.tension.extend(
            s.len
                .iter()
                .zip(rest.iter().zip(k))
                .map(|(&l, (&e, &k))| k * (l - e)),
        ),
        // Eq. (2): e_g = f_g l̄, refreshed every step.
        None => {
            let e_g = c.f_g * l_mean;
            s.tension.extend(s.len.iter().map(|&l| c.k_g * (l - e_g)));
        }
    }
    for (cell, ce) in net.cells.iter().zip(&net.cell_edges) {
        match cell {
            Cell::Tri(_) => face_edges(&s.len, &mut s.tension, [ce[0], ce[1], ce[2]], c.k_f),
            Cell::Quad(_) => face_edges(&s.len, &mut s.tension, *ce, c.k_f),
        }
        if let (Cell::Quad([a, b, cc, d]), true) = (cell, c.k_v > 0.0) {
            // Eq. (6): both diagonals at their mean length, each length computed once.
            let (a, b, cc, d) = (*a as usize, *b as usize, *cc as usize, *d as usize);
            let (d1, d2) = (x[cc] - x[a], x[d] - x[b]);
            let (l1, l2) = (d1.length(), d2.length());
            let ev = (l1 + l2) / 2.0;
            spring(f, a, cc, d1, l1, c.k_v, ev);
            spring(f, b, d, d2, l2, c.k_v, ev);
        }
    }
    for ((&(a, b), &len), (&d, &tension)) in
        edges.iter().zip(&s.len).zip(s.d.iter().zip(&s.tension))
    {
        if len > 0.0 {
            let t = d * (tension / len);
            f[a as usize] += t;
            f[b as usize] -= t;
        }
    }
    l_mean
}

/// Fairness springs (beyond the paper): for each line triple `a - v - b`, the energy
/// `k/4 |a + b - 2v|²`, whose gradient pulls `v` toward the midpoint of `a` and `b` and its
/// neighbours the other way, straightening the grid line without moving its ends.
pub(crate) fn fairness_springs(x: &[DVec3], f: &mut [DVec3], lines: &[[u32; 3]], k: f64) {
    for &[a, v, b] in lines {
        let r = x[a as usize] + x[b as usize] - 2.0 * x[v as usize];
        f[v as usize] += r * k;
        f[a as usize] -= r * (0.5 * k);
        f[b as usize] -= r * (0.5 * k);
    }
}
