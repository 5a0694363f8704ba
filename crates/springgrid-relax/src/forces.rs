//! The spring forces of the paper, each accumulated into a per-node force buffer.
//! Every spring is linear (Eq. 1): `T = k (e - |d|) d / |d|`, pushing its ends apart when
//! shorter than its slack length `e` and pulling them together when longer.

use springgrid_geometry::{Cell, DVec3};

/// Adds the force of a linear spring between nodes `i` and `j` (Eq. 1).
#[inline]
fn spring(x: &[DVec3], f: &mut [DVec3], i: u32, j: u32, k: f64, e: f64) {
    let d = x[j as usize] - x[i as usize];
    let len = d.length();
    if len <= 0.0 {
        return;
    }
    // Force on i along d: k (|d| - e) d/|d| (a stretched spring pulls i toward j).
    let t = d * (k * (len - e) / len);
    f[i as usize] += t;
    f[j as usize] -= t;
}

/// Mean length of the unique edges.
pub(crate) fn mean_edge_length(x: &[DVec3], edges: &[(u32, u32)]) -> f64 {
    if edges.is_empty() {
        return 0.0;
    }
    edges.iter().map(|&(a, b)| x[a as usize].distance(x[b as usize])).sum::<f64>() / edges.len() as f64
}

/// Grid-edge springs (Eqs. 2-4): all with coefficient `k_g` and slack `e_g = f_g l̄`.
pub(crate) fn grid_edge_springs(x: &[DVec3], f: &mut [DVec3], edges: &[(u32, u32)], k_g: f64, e_g: f64) {
    for &(a, b) in edges {
        spring(x, f, a, b, k_g, e_g);
    }
}

/// Grid-edge springs with per-edge slack lengths and coefficients (Eq. 15).
pub(crate) fn sized_edge_springs(x: &[DVec3], f: &mut [DVec3], edges: &[(u32, u32)], rest: &[f64], k: &[f64]) {
    for (n, &(a, b)) in edges.iter().enumerate() {
        spring(x, f, a, b, k[n], rest[n]);
    }
}

/// Face-edge springs (Eqs. 5, 7, 8) with slack the mean edge of their own cell, and visual
/// springs on the two diagonals of each quad (Eq. 6) with slack the mean diagonal.
pub(crate) fn face_springs(x: &[DVec3], f: &mut [DVec3], cells: &[Cell], k_f: f64, k_v: f64) {
    for cell in cells {
        match *cell {
            Cell::Tri([a, b, c]) => {
                let e = (x[a as usize].distance(x[b as usize])
                    + x[b as usize].distance(x[c as usize])
                    + x[c as usize].distance(x[a as usize]))
                    / 3.0;
                spring(x, f, a, b, k_f, e);
                spring(x, f, b, c, k_f, e);
                spring(x, f, c, a, k_f, e);
            }
            Cell::Quad([a, b, c, d]) => {
                let (pa, pb, pc, pd) = (x[a as usize], x[b as usize], x[c as usize], x[d as usize]);
                let e = (pa.distance(pb) + pb.distance(pc) + pc.distance(pd) + pd.distance(pa)) / 4.0;
                spring(x, f, a, b, k_f, e);
                spring(x, f, b, c, k_f, e);
                spring(x, f, c, d, k_f, e);
                spring(x, f, d, a, k_f, e);
                if k_v > 0.0 {
                    let ev = (pa.distance(pc) + pb.distance(pd)) / 2.0;
                    spring(x, f, a, c, k_v, ev);
                    spring(x, f, b, d, k_v, ev);
                }
            }
        }
    }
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
