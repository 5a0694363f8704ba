//! Boundary cleanup after the rule of Eqs. (18)-(19): ears and bow-tie vertices that the
//! filtering created are removed, so that the final relaxation, which pulls every
//! trim-boundary node onto its trim curve, cannot flatten a cell.

use springgrid_geometry::{Cell, Edge};

/// The undirected key of the edge `a-b`.
pub(crate) fn edge_key(a: u32, b: u32) -> Edge {
    (a.min(b), a.max(b))
}

/// How many cells use each edge, as a sorted table.
#[derive(Debug)]
pub(crate) struct EdgeCounts(Vec<(Edge, u32)>);

impl EdgeCounts {
    /// # Runtime
    /// `O(C log C)`.
    pub fn new<'c>(cells: impl Iterator<Item = &'c Cell>) -> Self {
        let mut all: Vec<Edge> = Vec::new();
        for cell in cells {
            let v = cell.nodes();
            for k in 0..v.len() {
                all.push(edge_key(v[k], v[(k + 1) % v.len()]));
            }
        }
        all.sort_unstable();
        let mut counts: Vec<(Edge, u32)> = Vec::with_capacity(all.len() / 2 + 1);
        for e in all {
            match counts.last_mut() {
                Some((last, n)) if *last == e => *n += 1,
                _ => counts.push((e, 1)),
            }
        }
        Self(counts)
    }

    /// How many cells use `e` (0 for an edge of none).
    pub fn get(&self, e: Edge) -> u32 {
        self.0
            .binary_search_by(|(f, _)| f.cmp(&e))
            .map_or(0, |i| self.0[i].1)
    }

    /// Every edge with its count, sorted.
    pub fn iter(&self) -> impl Iterator<Item = (Edge, u32)> + '_ {
        self.0.iter().copied()
    }
}

/// The two neighbours of `v` in `cell` (previous and next corner), if `v` is a corner.
fn neighbours(cell: &Cell, v: u32) -> Option<(u32, u32)> {
    let n = cell.nodes();
    let k = n.iter().position(|&x| x == v)?;
    Some((n[(k + n.len() - 1) % n.len()], n[(k + 1) % n.len()]))
}

/// The cells around `v` grouped into fans (cells sharing an edge at `v` are in one fan):
/// for each cell, the index of its fan, and the number of fans. Every cell must have `v` as
/// a corner.
fn fans(v: u32, cells: &[&Cell]) -> (Vec<usize>, usize) {
    debug_assert!(cells.iter().all(|c| c.nodes().contains(&v)));
    let around: Vec<(u32, u32)> = cells
        .iter()
        .map(|cell| neighbours(cell, v).unwrap_or((v, v)))
        .collect();
    let mut group: Vec<usize> = (0..around.len()).collect();
    fn root(group: &mut [usize], mut i: usize) -> usize {
        while group[i] != i {
            group[i] = group[group[i]];
            i = group[i];
        }
        i
    }
    for i in 0..around.len() {
        for j in i + 1..around.len() {
            let ((p, q), (r, s)) = (around[i], around[j]);
            if p == r || p == s || q == r || q == s {
                let (a, b) = (root(&mut group, i), root(&mut group, j));
                group[a] = b;
            }
        }
    }
    // Number the roots in order of first appearance.
    let mut label = vec![usize::MAX; around.len()];
    let mut count = 0;
    let mut fan = vec![0; around.len()];
    for i in 0..around.len() {
        let r = root(&mut group, i);
        if label[r] == usize::MAX {
            label[r] = count;
            count += 1;
        }
        fan[i] = label[r];
    }
    (fan, count)
}

/// Removes created ears and created bow-ties from the kept `shapes` (one per input cell,
/// `None` once removed) until none is left.
///
/// * An ear is a shape with a node no other shape uses, whose two edges there are both
///   boundary edges created by the filtering (not boundary edges of `input`). It goes when
///   its `kept_ratio` is below `keep_above`; `remove_ears` false skips this step.
/// * A bow-tie is a node, manifold in `input`, where the shapes around it fall into two or
///   more fans meeting only at the node: every fan but the one with the largest total
///   `kept_in` goes (the first in input order on a tie).
///
/// Returns how many shapes were removed.
///
/// # Runtime
/// `O(C log C)` for the edge table, then work proportional to the nodes of changed cells:
/// only they can become ears or bow-ties.
pub(crate) fn clean(
    node_count: usize,
    input: &[Cell],
    shapes: &mut [Option<Cell>],
    kept_in: &[f64],
    kept_ratio: &[f64],
    keep_above: f64,
    remove_ears: bool,
) -> usize {
    let input_edges = EdgeCounts::new(input.iter());
    let created = |a: u32, b: u32| input_edges.get(edge_key(a, b)) != 1;
    // Node -> input cells, compressed rows.
    let mut start = vec![0usize; node_count + 1];
    for cell in input {
        for &v in cell.nodes() {
            start[v as usize + 1] += 1;
        }
    }
    for i in 0..node_count {
        start[i + 1] += start[i];
    }
    let mut incident = vec![0usize; start[node_count]];
    let mut fill = start.clone();
    for (c, cell) in input.iter().enumerate() {
        for &v in cell.nodes() {
            incident[fill[v as usize]] = c;
            fill[v as usize] += 1;
        }
    }
    let mut node_use = vec![0u32; node_count];
    for shape in shapes.iter().flatten() {
        for &v in shape.nodes() {
            node_use[v as usize] += 1;
        }
    }
    // Only the nodes of cells the rule changed can be ears or bow-ties at first.
    let mut dirty: Vec<u32> = Vec::new();
    for (c, cell) in input.iter().enumerate() {
        if shapes[c].as_ref() != Some(cell) {
            dirty.extend_from_slice(cell.nodes());
        }
    }
    let mut removed = 0;
    // Takes shape `c` out, queueing its nodes for the next pass.
    let mut remove =
        |c: usize, shapes: &mut [Option<Cell>], node_use: &mut [u32], next: &mut Vec<u32>| {
            if let Some(shape) = shapes[c].take() {
                for &v in shape.nodes() {
                    node_use[v as usize] -= 1;
                }
                next.extend_from_slice(shape.nodes());
                removed += 1;
            }
        };
    while !dirty.is_empty() {
        dirty.sort_unstable();
        dirty.dedup();
        let mut next = Vec::new();
        if remove_ears {
            let mut ears = Vec::new();
            for &v in &dirty {
                if node_use[v as usize] != 1 {
                    continue;
                }
                let around = &incident[start[v as usize]..start[v as usize + 1]];
                let Some(&c) = around
                    .iter()
                    .find(|&&c| shapes[c].is_some_and(|s| s.nodes().contains(&v)))
                else {
                    continue;
                };
                let (p, q) = neighbours(&shapes[c].unwrap(), v).unwrap();
                if created(p, v) && created(v, q) && kept_ratio[c] < keep_above {
                    ears.push(c);
                }
            }
            for c in ears {
                remove(c, shapes, &mut node_use, &mut next);
            }
        }
        for &v in &dirty {
            if node_use[v as usize] < 2 {
                continue;
            }
            let around = &incident[start[v as usize]..start[v as usize + 1]];
            let ids: Vec<usize> = around
                .iter()
                .copied()
                .filter(|&c| shapes[c].is_some_and(|s| s.nodes().contains(&v)))
                .collect();
            let cells: Vec<&Cell> = ids.iter().map(|&c| shapes[c].as_ref().unwrap()).collect();
            let (fan, count) = fans(v, &cells);
            if count < 2 {
                continue;
            }
            // A vertex already pinched in the input is not the filtering's doing.
            let originals: Vec<&Cell> = around.iter().map(|&c| &input[c]).collect();
            if fans(v, &originals).1 > 1 {
                continue;
            }
            let mut weight = vec![0.0; count];
            for (i, &c) in ids.iter().enumerate() {
                weight[fan[i]] += kept_in[c];
            }
            let mut keep = 0;
            for f in 1..count {
                if weight[f] > weight[keep] {
                    keep = f;
                }
            }
            for (i, &c) in ids.iter().enumerate() {
                if fan[i] != keep {
                    remove(c, shapes, &mut node_use, &mut next);
                }
            }
        }
        dirty = next;
    }
    removed
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A 3 x 3 node, 2 x 2 quad patch: nodes r * 3 + c.
    fn patch() -> Vec<Cell> {
        vec![
            Cell::Quad([0, 1, 4, 3]),
            Cell::Quad([1, 2, 5, 4]),
            Cell::Quad([3, 4, 7, 6]),
            Cell::Quad([4, 5, 8, 7]),
        ]
    }

    #[test]
    fn diagonal_pair_is_a_bow_tie() {
        let input = patch();
        let mut shapes: Vec<Option<Cell>> = vec![Some(input[0]), None, None, Some(input[3])];
        let kept_in = [0.9, 0.0, 0.0, 1.0];
        let removed = clean(9, &input, &mut shapes, &kept_in, &[9.0; 4], 3.0, true);
        assert_eq!(removed, 1);
        assert_eq!(shapes, vec![None, None, None, Some(input[3])]);
    }

    #[test]
    fn ears_go_but_original_boundary_ears_stay() {
        // A 3 x 1 strip of quads (nodes 0..=3 bottom, 4..=7 top) with a triangle on top of
        // the middle one: its apex 8 is used by no other cell and both its edges there are
        // "created" (interior in an input that also had cells above).
        let mut input = vec![
            Cell::Quad([0, 1, 5, 4]),
            Cell::Quad([1, 2, 6, 5]),
            Cell::Quad([2, 3, 7, 6]),
            Cell::Tri([5, 6, 8]),
        ];
        input.push(Cell::Tri([6, 9, 8]));
        input.push(Cell::Tri([5, 8, 10]));
        let mut shapes: Vec<Option<Cell>> = input[..4].iter().copied().map(Some).collect();
        shapes.extend([None, None]);
        let ratio = [f64::INFINITY, f64::INFINITY, f64::INFINITY, 2.0, 0.0, 0.0];
        let removed = clean(11, &input, &mut shapes, &[1.0; 6], &ratio, 3.0, true);
        assert_eq!(removed, 1);
        assert!(shapes[3].is_none());
        // The strip's corners are ears of the original boundary: kept.
        assert!(shapes[..3].iter().all(Option::is_some));
        // With ear removal off, or a ratio at keep_above, the triangle stays.
        let mut again: Vec<Option<Cell>> = input[..4].iter().copied().map(Some).collect();
        again.extend([None, None]);
        assert_eq!(
            clean(11, &input, &mut again, &[1.0; 6], &ratio, 3.0, false),
            0
        );
        let ratio = [f64::INFINITY, f64::INFINITY, f64::INFINITY, 3.0, 0.0, 0.0];
        assert_eq!(
            clean(11, &input, &mut again, &[1.0; 6], &ratio, 3.0, true),
            0
        );
    }
}
