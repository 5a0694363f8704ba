//! Angle distortion of a parameterization: how far each triangle corner's angle moved.

use springgrid_geometry::{DVec2, SurfaceMesh};

/// Angle distortion over all `3F` triangle corners, in radians.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct AngleDistortion {
    /// The largest `|angle in 3D - angle in uv|` over all corners.
    pub max_abs: f64,
    /// The mean of `|angle in 3D - angle in uv|` over all corners.
    pub mean_abs: f64,
}

/// Compares every corner angle of `mesh` with the same corner in `uv`. Angles are unsigned
/// (in `[0, π]`), so a flipped triangle's distortion shows only through its shape; use
/// [`crate::flipped_triangles`] for orientation. Zero for a conformal (e.g. isometric or
/// similar) map. Cost: `O(F)`.
///
/// # Panics
/// If `uv.len()` differs from the mesh's vertex count.
pub fn angle_distortion(mesh: &SurfaceMesh, uv: &[DVec2]) -> AngleDistortion {
    assert_eq!(
        uv.len(),
        mesh.positions().len(),
        "need one uv per mesh vertex"
    );
    let positions = mesh.positions();
    let (mut max_abs, mut sum) = (0.0f64, 0.0);
    for tri in mesh.triangles() {
        for k in 0..3 {
            let (i, j, l) = (
                tri[k] as usize,
                tri[(k + 1) % 3] as usize,
                tri[(k + 2) % 3] as usize,
            );
            let (a, b) = (positions[j] - positions[i], positions[l] - positions[i]);
            let angle_3d = a.cross(b).length().atan2(a.dot(b));
            let (a, b) = (uv[j] - uv[i], uv[l] - uv[i]);
            let angle_uv = a.perp_dot(b).abs().atan2(a.dot(b));
            let d = (angle_3d - angle_uv).abs();
            max_abs = max_abs.max(d);
            sum += d;
        }
    }
    AngleDistortion {
        max_abs,
        mean_abs: sum / (3 * mesh.triangles().len()) as f64,
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use springgrid_geometry::DVec3;
    use std::f64::consts::FRAC_PI_4;

    #[test]
    fn shear_of_one_right_triangle() {
        let mesh =
            SurfaceMesh::new(vec![DVec3::ZERO, DVec3::X, DVec3::Y], vec![[0, 1, 2]]).unwrap();
        let same: Vec<DVec2> = mesh.positions().iter().map(|p| p.truncate()).collect();
        assert_eq!(angle_distortion(&mesh, &same).max_abs, 0.0);
        // Moving the apex to (1, 1): corner 0 goes 90° -> 45°, corner 1 goes 45° -> 90°,
        // corner 2 stays 45°.
        let sheared = [DVec2::ZERO, DVec2::X, DVec2::ONE];
        let d = angle_distortion(&mesh, &sheared);
        assert!((d.max_abs - FRAC_PI_4).abs() < 1e-15);
        assert!((d.mean_abs - 2.0 * FRAC_PI_4 / 3.0).abs() < 1e-15);
    }
}
