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

    /// `count + 1` points dividing the side into equal 3D arc lengths, with their plane points.
    pub(crate) fn divide(&self, count: usize) -> Vec<(DVec3, DVec2)> {
        (0..=count)
            .map(|i| self.at_fraction(i as f64 / count as f64))
            .collect()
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
