//! A mesh of extreme size brought near unit size before a solve, exactly.
//!
//! The LSCM and cylinder systems hold products of up to four coordinates (areas times
//! squared lengths), which overflow above about 1e77 and sink into subnormals below about
//! 1e-77: a mesh scaled by 1e100 was "numerically singular". Scaling by a power of two with
//! an even exponent is exact (every product, quotient and square root scales exactly), so the
//! solve runs on the scaled mesh and the result is scaled back.

use springgrid_geometry::SurfaceMesh;

/// Largest binary exponent of the coordinates solved as they are: `2^±100 ≈ 1e±30`, far
/// inside the range where the systems' products stay normal.
const EXPONENT_SOLVED_AS_IS: i32 = 100;

/// `Some((scaled mesh, factor))` when the largest coordinate's binary exponent is beyond
/// ±[`EXPONENT_SOLVED_AS_IS`]: the mesh times `factor`, a power of two with an even exponent
/// that brings the largest coordinate into `[1, 4)`. `None` otherwise (and for a mesh
/// without a finite non-zero coordinate). Cost `O(V)` plus the mesh check, `O(F log F)`.
pub(crate) fn unit_scaled(mesh: &SurfaceMesh) -> Option<(SurfaceMesh, f64)> {
    let e = springgrid_geometry::largest_exponent(mesh.positions())?;
    if e.abs() <= EXPONENT_SOLVED_AS_IS {
        return None;
    }
    // Even, and within the normal range of both the factor and its inverse.
    let factor = springgrid_geometry::power_of_two(-(e - e.rem_euclid(2)));
    let positions = mesh.positions().iter().map(|&p| p * factor).collect();
    // The same triangles on exactly scaled points pass the same checks.
    let scaled = SurfaceMesh::new(positions, mesh.triangles().to_vec()).ok()?;
    Some((scaled, factor))
}

#[cfg(test)]
mod tests {
    use springgrid_geometry::{DVec2, SurfaceMesh};

    use crate::test_meshes;
    use crate::{LscmOptions, annulus_map, lscm};

    fn scaled(mesh: &SurfaceMesh, s: f64) -> SurfaceMesh {
        let p = mesh.positions().iter().map(|&p| p * s).collect();
        SurfaceMesh::new(p, mesh.triangles().to_vec()).unwrap()
    }

    fn close(a: DVec2, b: DVec2, size: f64) -> bool {
        a.distance(b) <= 1e-9 * size
    }

    /// The fuzz find (springgrid-fuzz): a patch scaled by 1e100 was refused as "numerically
    /// singular"; one at 1e-80 lost its digits in subnormals. Both now map as at unit size.
    #[test]
    fn test_lscm_fuzz_1_extreme_scales_map_as_at_unit_size() {
        let mesh = test_meshes::saddle();
        let unit = lscm(&mesh, &LscmOptions::DEFAULT).unwrap();
        for s in [1e100, 1e150, 1e-80, 1e-140, 2f64.powi(101)] {
            let p = lscm(&scaled(&mesh, s), &LscmOptions::DEFAULT)
                .unwrap_or_else(|e| panic!("scale {s:e}: {e}"));
            assert_eq!(p.pins, unit.pins);
            for (a, b) in p.uv.iter().zip(&unit.uv) {
                assert!(close(*a / s, *b, 1.0), "scale {s:e}: {a} vs {b}");
            }
        }
    }

    #[test]
    fn test_annulus_fuzz_1_extreme_scales_map_as_at_unit_size() {
        let mesh = test_meshes::annulus();
        let unit = annulus_map(&mesh).unwrap();
        for s in [1e120, 1e-90] {
            let m = annulus_map(&scaled(&mesh, s)).unwrap_or_else(|e| panic!("scale {s:e}: {e}"));
            assert_eq!(
                (m.inner_loop, m.outer_loop),
                (unit.inner_loop, unit.outer_loop)
            );
            assert!((m.period - unit.period).abs() <= 1e-9 * unit.period);
            for (a, b) in m.radial.iter().zip(&unit.radial) {
                assert!((a - b).abs() <= 1e-9, "scale {s:e}");
            }
            for (a, b) in m.angular.iter().zip(&unit.angular) {
                assert!((a - b).abs() <= 1e-9 * unit.period, "scale {s:e}");
            }
        }
    }

    #[test]
    fn ordinary_scales_are_left_alone() {
        let mesh = test_meshes::saddle();
        assert!(super::unit_scaled(&mesh).is_none());
        assert!(super::unit_scaled(&scaled(&mesh, 1e25)).is_none());
        let (m, f) = super::unit_scaled(&scaled(&mesh, 1e40)).unwrap();
        assert_eq!(f.log2().fract(), 0.0);
        assert_eq!((f.log2() as i32) % 2, 0);
        let largest = m
            .positions()
            .iter()
            .map(|p| p.abs().max_element())
            .fold(0.0, f64::max);
        assert!((1.0..4.0).contains(&largest), "{largest}");
    }
}
