//! The local 2D frame of a surface triangle, in which LSCM measures conformality.

use springgrid_geometry::{DVec2, DVec3};

/// The corners of the triangle `p` in an orthonormal frame of its own plane: `p[0]` at the
/// origin, `p[1]` on the positive x axis, `p[2]` above it (so the corners stay
/// counter-clockwise). Lengths are preserved, so the returned twice-area `q[1].x * q[2].y` is
/// the 3D one.
pub(crate) fn local_corners(p: [DVec3; 3]) -> [DVec2; 3] {
    let a = p[1] - p[0];
    let b = p[2] - p[0];
    let len_a = a.length();
    let x = a / len_a;
    let bx = b.dot(x);
    // The height of p[2] over the first edge, from |a x b| = |a| h; positive for any valid
    // (non-degenerate) triangle.
    let h = a.cross(b).length() / len_a;
    [DVec2::ZERO, DVec2::new(len_a, 0.0), DVec2::new(bx, h)]
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn right_triangle_in_a_tilted_plane() {
        let e1 = DVec3::new(1.0, 1.0, 0.0).normalize();
        let e2 = DVec3::new(0.0, 0.0, 1.0);
        let o = DVec3::new(3.0, -1.0, 2.0);
        let q = local_corners([o, o + 3.0 * e1, o + 4.0 * e2]);
        assert!((q[1] - DVec2::new(3.0, 0.0)).length() < 1e-14);
        assert!((q[2] - DVec2::new(0.0, 4.0)).length() < 1e-14);
    }
}
