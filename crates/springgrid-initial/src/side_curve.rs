//! A boundary side as the initial grids walk it: its vertices' 3D points with their
//! parameter-plane points, both looked up by 3D arc length.

use springgrid_geometry::{DVec2, DVec3, Polyline, SurfaceMesh};

/// A chain of boundary vertices: a 3D polyline and the same vertices in the plane.
pub(crate) struct SideCurve {
    pub(crate) xyz: Polyline,
    uv: Vec<DVec2>,
}

impl SideCurve {
    pub(crate) fn new(mesh: &SurfaceMesh, uv: &[DVec2], chain: &[u32]) -> Self {
        let xyz = Polyline::new(
            chain
                .iter()
                .map(|&v| mesh.positions()[v as usize])
                .collect(),
        );
        let uv = chain.iter().map(|&v| uv[v as usize]).collect();
        Self { xyz, uv }
    }

    /// The 3D point at arc length `s` and its parameter-plane point.
    pub(crate) fn at_length(&self, s: f64) -> (DVec3, DVec2) {
        let (seg, t) = self.xyz.locate_length(s);
        let pts = self.xyz.points();
        (
            pts[seg].lerp(pts[seg + 1], t),
            self.uv[seg].lerp(self.uv[seg + 1], t),
        )
    }

    /// The 3D and plane points at the fraction `t` (clamped to `[0, 1]`) of the 3D length.
    pub(crate) fn at_fraction(&self, t: f64) -> (DVec3, DVec2) {
        self.at_length(t.clamp(0.0, 1.0) * self.xyz.length())
    }

    /// The parameter-plane point at the fraction `t` of the side's 3D length.
    pub(crate) fn uv_at(&self, t: f64) -> DVec2 {
        self.at_fraction(t).1
    }

    /// How far the side bows from the chord `start -> end` in the plane, as a function of
    /// the fraction of its 3D length: `uv_at(t) - start.lerp(end, t)`, piecewise linear in
    /// `t`.
    pub(crate) fn bow(&self, start: DVec2, end: DVec2) -> Bow {
        let length = self.xyz.length();
        let cum = self.xyz.cumulative();
        let chord = end - start;
        let mut bow = Bow {
            from: Vec::with_capacity(cum.len() - 1),
            value: Vec::with_capacity(cum.len() - 1),
            slope: Vec::with_capacity(cum.len() - 1),
        };
        for seg in 0..cum.len() - 1 {
            let (t0, t1) = (cum[seg] / length, cum[seg + 1] / length);
            bow.from.push(t0);
            bow.value.push(self.uv[seg] - start.lerp(end, t0));
            let du = if t1 > t0 {
                (self.uv[seg + 1] - self.uv[seg]) / (t1 - t0)
            } else {
                DVec2::ZERO
            };
            bow.slope.push(du - chord);
        }
        bow
    }

    /// `count + 1` points dividing the side into equal 3D arc lengths, with their plane points.
    pub(crate) fn divide(&self, count: usize) -> Vec<(DVec3, DVec2)> {
        (0..=count)
            .map(|i| self.at_fraction(i as f64 / count as f64))
            .collect()
    }
}

/// A side's bow from a chord (see [`SideCurve::bow`]): on segment `k`, from fraction
/// `from[k]` on, `value[k] + slope[k] (t - from[k])`.
pub(crate) struct Bow {
    from: Vec<f64>,
    value: Vec<DVec2>,
    slope: Vec<DVec2>,
}

impl Bow {
    /// The bow at fraction `t` (in `[0, 1]`). `cursor` holds the segment of the previous call:
    /// for fractions that increase from call to call, `O(1)` amortized.
    pub(crate) fn at(&self, cursor: &mut usize, t: f64) -> DVec2 {
        let last = self.from.len() - 1;
        if *cursor > last || self.from[*cursor] > t {
            *cursor = 0;
        }
        while *cursor < last && self.from[*cursor + 1] <= t {
            *cursor += 1;
        }
        let k = *cursor;
        self.value[k] + self.slope[k] * (t - self.from[k])
    }
}

/// The three sides of a three-sided surface's single boundary loop cut at `corners` (three
/// boundary vertices in loop order): side `k` from corner `k` to corner `k + 1`.
pub(crate) fn three_sides(mesh: &SurfaceMesh, uv: &[DVec2], corners: [u32; 3]) -> [SideCurve; 3] {
    let lp = &mesh.boundary_loops()[0];
    let at = |v: u32| lp.iter().position(|&w| w == v).unwrap_or(0);
    std::array::from_fn(|k| {
        let (s, e) = (at(corners[k]), at(corners[(k + 1) % 3]));
        let chain: Vec<u32> = (0..=(e + lp.len() - s) % lp.len())
            .map(|i| lp[(s + i) % lp.len()])
            .collect();
        SideCurve::new(mesh, uv, &chain)
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_bow_is_the_side_less_its_chord() {
        // A strip with uneven vertex spacing along its bottom side.
        let xs = [0.0, 0.3, 0.35, 1.1, 2.0, 2.05, 3.0];
        let mut p: Vec<DVec3> = xs
            .iter()
            .map(|&x| DVec3::new(x, 0.0, 0.1 * x * x))
            .collect();
        p.extend(xs.iter().map(|&x| DVec3::new(x, 1.0, 0.1 * x * x)));
        let w = xs.len() as u32;
        let mut t = Vec::new();
        for i in 0..w - 1 {
            t.push([i, i + 1, i + w + 1]);
            t.push([i, i + w + 1, i + w]);
        }
        let uv: Vec<DVec2> = p
            .iter()
            .map(|q| DVec2::new(q.x * 1.3, q.y - 0.2 * q.x * q.x))
            .collect();
        let mesh = SurfaceMesh::new(p, t).unwrap();
        let side = SideCurve::new(&mesh, &uv, &(0..w).collect::<Vec<_>>());
        let (start, end) = (DVec2::new(0.1, -0.2), DVec2::new(3.5, 0.4));
        let bow = side.bow(start, end);
        let mut cursor = 0;
        let count = 997;
        let fractions = (0..=count)
            .map(|s| s as f64 / count as f64)
            // Exactly at the vertices, and going back.
            .chain(
                side.xyz
                    .cumulative()
                    .iter()
                    .rev()
                    .map(|c| c / side.xyz.length()),
            );
        for f in fractions {
            let want = side.uv_at(f) - start.lerp(end, f);
            let got = bow.at(&mut cursor, f);
            assert!(got.distance(want) < 1e-14, "{f}: {got} vs {want}");
        }
    }
}
