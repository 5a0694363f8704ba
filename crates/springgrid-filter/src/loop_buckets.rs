//! A bucket grid over one trim loop that answers "does this box lie wholly inside or wholly
//! outside the loop?" in `O(boxes' buckets)`, so that only the cells the loop's boundary may
//! cross pay for a clip.

use springgrid_geometry::{DVec2, tolerance};

use crate::trim::PreparedLoop;

/// What a bucket holds.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Bucket {
    /// No loop edge comes near; the bucket is wholly outside.
    Outside,
    /// No loop edge comes near; the bucket is wholly inside.
    Inside,
    /// A loop edge's box meets the bucket.
    Crossed,
}

/// `G x G` buckets over a loop's bounding box, `G ≈ 2 sqrt(n)` for `n` points.
#[derive(Debug, Clone)]
pub(crate) struct LoopBuckets {
    min: DVec2,
    max: DVec2,
    size: DVec2,
    side: usize,
    buckets: Vec<Bucket>,
}

impl LoopBuckets {
    /// Most buckets along one side.
    const MAX_SIDE: usize = 512;

    /// # Runtime
    /// `O(G n)`: edges marked by their boxes, then one scanline per bucket row for the
    /// inside flags.
    pub fn new(l: &PreparedLoop) -> Self {
        let n = l.points.len();
        let side = ((2.0 * (n as f64).sqrt()).ceil() as usize).clamp(1, Self::MAX_SIDE);
        let extent = l.max - l.min;
        // The floor only keeps the division finite for a loop flat in one direction, which
        // validation rejects; it is not a geometric tolerance.
        let size = (extent / side as f64).max(DVec2::splat(f64::MIN_POSITIVE));
        let mut grid = Self {
            min: l.min,
            max: l.max,
            size,
            side,
            buckets: vec![Bucket::Outside; side * side],
        };
        // Mark every bucket an edge's box meets, the box grown a little so that an edge on a
        // bucket line marks both sides.
        let margin = DVec2::splat(tolerance::COINCIDENT_RELATIVE * extent.length());
        for k in 0..n {
            let (a, b) = (l.points[k], l.points[(k + 1) % n]);
            let (i0, j0) = grid.bucket(a.min(b) - margin);
            let (i1, j1) = grid.bucket(a.max(b) + margin);
            for j in j0..=j1 {
                for i in i0..=i1 {
                    grid.buckets[j * side + i] = Bucket::Crossed;
                }
            }
        }
        // Inside flags of the untouched buckets from their centres, row by row.
        let mut crossings = Vec::new();
        for j in 0..side {
            let y = l.min.y + (j as f64 + 0.5) * size.y;
            crossings.clear();
            for k in 0..n {
                let (a, b) = (l.points[k], l.points[(k + 1) % n]);
                if (a.y > y) != (b.y > y) {
                    crossings.push(a.x + (y - a.y) / (b.y - a.y) * (b.x - a.x));
                }
            }
            crossings.sort_unstable_by(f64::total_cmp);
            let mut left = 0;
            for i in 0..side {
                let x = l.min.x + (i as f64 + 0.5) * size.x;
                while left < crossings.len() && crossings[left] < x {
                    left += 1;
                }
                let b = &mut grid.buckets[j * side + i];
                if *b == Bucket::Outside && left % 2 == 1 {
                    *b = Bucket::Inside;
                }
            }
        }
        grid
    }

    /// The bucket holding `p`, clamped to the grid.
    fn bucket(&self, p: DVec2) -> (usize, usize) {
        let q = ((p - self.min) / self.size).floor();
        let clamp = |v: f64| (v.max(0.0) as usize).min(self.side - 1);
        (clamp(q.x), clamp(q.y))
    }

    /// `Some(true)` when the box `[lo, hi]` lies wholly inside the loop, `Some(false)` when
    /// wholly outside, `None` when the loop's boundary may pass through it.
    pub fn classify(&self, lo: DVec2, hi: DVec2) -> Option<bool> {
        if hi.x < self.min.x || hi.y < self.min.y || lo.x > self.max.x || lo.y > self.max.y {
            return Some(false);
        }
        let (i0, j0) = self.bucket(lo);
        let (i1, j1) = self.bucket(hi);
        let first = self.buckets[j0 * self.side + i0];
        for j in j0..=j1 {
            for i in i0..=i1 {
                let b = self.buckets[j * self.side + i];
                // Untouched buckets next to each other are on one side of the boundary, so
                // any difference means an edge is near.
                if b == Bucket::Crossed || b != first {
                    return None;
                }
            }
        }
        let within = lo.cmpge(self.min).all() && hi.cmple(self.max).all();
        match (first, within) {
            (Bucket::Inside, true) => Some(true),
            (Bucket::Outside, _) => Some(false),
            // Partly beyond the loop's box yet "inside": only rounding gets here; clip.
            _ => None,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::trim::TrimLoop;

    /// Whatever the grid answers agrees with the polygon at the box's corners and centre.
    fn agrees(l: &PreparedLoop, g: &LoopBuckets, from: DVec2, step: f64, box_side: f64) {
        let mut answered = [0, 0];
        for j in 0..60 {
            for i in 0..60 {
                let lo = from + DVec2::new(i as f64, j as f64) * step;
                let hi = lo + DVec2::splat(box_side);
                if let Some(inside) = g.classify(lo, hi) {
                    answered[usize::from(inside)] += 1;
                    let mid = (lo + hi) / 2.0;
                    for p in [lo, hi, mid, DVec2::new(lo.x, hi.y), DVec2::new(hi.x, lo.y)] {
                        assert_eq!(l.contains(p), inside, "{p}");
                    }
                }
            }
        }
        assert!(answered[0] > 0 && answered[1] > 0, "{answered:?}");
    }

    #[test]
    fn circle() {
        let pts = (0..100)
            .map(|k| {
                let t = std::f64::consts::TAU * k as f64 / 100.0;
                DVec2::new(5.0 * t.cos(), 5.0 * t.sin())
            })
            .collect();
        let l = PreparedLoop::new(0, &TrimLoop::hole(pts)).unwrap();
        let g = LoopBuckets::new(&l);
        assert_eq!(g.side, 20);
        let b = |x: f64, y: f64, s: f64| g.classify(DVec2::new(x, y), DVec2::new(x + s, y + s));
        assert_eq!(b(-0.5, -0.5, 1.0), Some(true));
        assert_eq!(b(4.2, 4.2, 0.3), Some(false));
        assert_eq!(b(4.5, -0.5, 1.0), None);
        assert_eq!(b(7.0, 7.0, 1.0), Some(false));
        agrees(&l, &g, DVec2::splat(-6.0), 0.2, 0.4);
    }

    #[test]
    fn concave_c_shape() {
        // The square [0, 8]² minus the slot [2, 8] x [2, 6], each side split into unit edges.
        let corners = [
            (0.0, 0.0),
            (8.0, 0.0),
            (8.0, 2.0),
            (2.0, 2.0),
            (2.0, 6.0),
            (8.0, 6.0),
            (8.0, 8.0),
            (0.0, 8.0),
        ];
        let mut pts = Vec::new();
        for k in 0..corners.len() {
            let a = DVec2::from(corners[k]);
            let b = DVec2::from(corners[(k + 1) % corners.len()]);
            let steps = a.distance(b) as usize;
            pts.extend((0..steps).map(|s| a.lerp(b, s as f64 / steps as f64)));
        }
        let l = PreparedLoop::new(0, &TrimLoop::outline(pts)).unwrap();
        let g = LoopBuckets::new(&l);
        agrees(&l, &g, DVec2::splat(-1.0), 0.17, 0.3);
    }
}
