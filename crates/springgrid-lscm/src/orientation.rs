//! Signed areas of parameter-plane triangles, and which of them are flipped.

use springgrid_geometry::{DVec2, SurfaceMesh, tolerance};

/// Signed area of each triangle in the parameter plane, `#F` values in uv units²: positive
/// for counter-clockwise (orientation-preserving) triangles. Cost: `O(F)`.
///
/// # Panics
/// If a triangle names a vertex beyond `uv`.
pub fn signed_areas(uv: &[DVec2], triangles: &[[u32; 3]]) -> Vec<f64> {
    triangles
        .iter()
        .map(|&[a, b, c]| {
            let (a, b, c) = (uv[a as usize], uv[b as usize], uv[c as usize]);
            0.5 * (b - a).perp_dot(c - a)
        })
        .collect()
}

/// Indices of the triangles of `mesh` that `uv` flips or collapses: signed area at most
/// [`tolerance::FLIP_AREA_RELATIVE`] times the mean absolute parameter-triangle area.
/// Ascending; empty for a valid map. Cost: `O(F)`.
///
/// # Panics
/// If `uv.len()` differs from the mesh's vertex count.
pub fn flipped_triangles(mesh: &SurfaceMesh, uv: &[DVec2]) -> Vec<usize> {
    assert_eq!(
        uv.len(),
        mesh.positions().len(),
        "need one uv per mesh vertex"
    );
    let areas = signed_areas(uv, mesh.triangles());
    let mean_abs = areas.iter().map(|a| a.abs()).sum::<f64>() / areas.len() as f64;
    let threshold = tolerance::FLIP_AREA_RELATIVE * mean_abs;
    // NaN areas (from a non-finite uv) count as flipped too.
    areas
        .iter()
        .enumerate()
        .filter(|&(_, &a)| a.is_nan() || a <= threshold)
        .map(|(t, _)| t)
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::test_meshes;

    #[test]
    fn hand_made_areas() {
        let uv = [DVec2::ZERO, DVec2::new(2.0, 0.0), DVec2::new(0.0, 3.0)];
        assert_eq!(signed_areas(&uv, &[[0, 1, 2], [0, 2, 1]]), vec![3.0, -3.0]);
    }

    #[test]
    fn finds_the_one_folded_vertex() {
        let mesh = test_meshes::grid(4, 4, |i, j| {
            springgrid_geometry::DVec3::new(i as f64, j as f64, 0.0)
        });
        let mut uv: Vec<DVec2> = mesh.positions().iter().map(|p| p.truncate()).collect();
        assert!(flipped_triangles(&mesh, &uv).is_empty());
        // Drag interior vertex (1, 1) past its neighbour (2, 2): the triangles around it fold.
        uv[6] = DVec2::new(2.5, 2.5);
        let flipped = flipped_triangles(&mesh, &uv);
        assert!(!flipped.is_empty());
        let areas = signed_areas(&uv, mesh.triangles());
        for (t, a) in areas.iter().enumerate() {
            assert_eq!(flipped.contains(&t), *a <= 0.0, "triangle {t} area {a}");
        }
    }
}
