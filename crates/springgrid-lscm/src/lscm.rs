//! Least squares conformal maps (Lévy, Petitjean, Ray, Maillot 2002), the parameterization of
//! the paper's section 5.1: the surface mesh flattened onto the plane with low angle distortion
//! and a free (natural) boundary.

use springgrid_geometry::{DVec2, SurfaceMesh};

use crate::orientation::{flipped_triangles, signed_areas};
use crate::pins::validate_pins;
use crate::system::LscmSystem;
use crate::unit_scale::unit_scaled;
use crate::{LscmError, LscmOptions};

/// A planar map of a surface mesh.
#[derive(Debug, Clone, PartialEq)]
pub struct Parameterization {
    /// Parameter-plane position of each vertex, `#V` points indexed like
    /// [`SurfaceMesh::positions`], in model units (see [`LscmOptions::pins`]).
    pub uv: Vec<DVec2>,
    /// The two pinned vertices: `uv[pins[0]] = (0, 0)`, `uv[pins[1]] = (d, 0)`.
    pub pins: [u32; 2],
}

/// Flattens `mesh` by least squares conformal maps: the map, linear on each triangle, that
/// minimises the conformal energy [`crate::lscm_energy`] with two vertices pinned (see
/// [`LscmOptions::pins`]).
///
/// The result is orientation-preserving (counter-clockwise triangles stay counter-clockwise)
/// and has no flipped triangle. A developable mesh is flattened isometrically up to one scale
/// factor; a planar mesh is mapped by a similarity.
///
/// # Errors
/// Bad pins ([`LscmError::PinOutOfRange`], [`LscmError::PinsEqual`],
/// [`LscmError::PinsCoincident`]), an unused vertex ([`LscmError::IsolatedVertex`]), a
/// numerically singular system ([`LscmError::IllConditioned`], [`LscmError::NonFiniteResult`]),
/// a map that is not one-to-one ([`LscmError::FlippedTriangles`]), or springgrid's own failure
/// ([`LscmError::SolverFailed`]). On error nothing is returned.
///
/// # Runtime
/// Assembly `O(V + F)`, then one sparse Cholesky factorisation of the `(V-2)`-square complex
/// normal matrix, which dominates: about 40 ms for 50 000 triangles on one core (release
/// build; `benches/lscm.rs`, results in `benches/README.md`). Memory: the Cholesky factor,
/// a few tens of MB at that size.
pub fn lscm(mesh: &SurfaceMesh, options: &LscmOptions) -> Result<Parameterization, LscmError> {
    // A mesh near 1e100 or 1e-80 is solved at unit size, exactly, and its map scaled back.
    if let Some((scaled, factor)) = unit_scaled(mesh) {
        let mut p = lscm(&scaled, options)?;
        for q in &mut p.uv {
            *q /= factor;
        }
        return Ok(p);
    }
    let pins = options.resolve_pins(mesh);
    validate_pins(mesh, pins)?;
    let positions = mesh.positions();
    let d = positions[pins[0] as usize].distance(positions[pins[1] as usize]);
    let system = LscmSystem::new(mesh, pins, [DVec2::ZERO, DVec2::new(d, 0.0)]);
    let z = system.solve()?;
    let mut uv = system.scatter(&z);
    if let Some(vertex) = uv.iter().position(|q| !q.is_finite()) {
        return Err(LscmError::NonFiniteResult {
            vertex: vertex as u32,
        });
    }
    // The conformal energy penalises mirroring, so a mirrored optimum should not happen;
    // reflecting v keeps both pins in place if it does.
    if signed_areas(&uv, mesh.triangles()).iter().sum::<f64>() < 0.0 {
        for q in &mut uv {
            q.y = -q.y;
        }
    }
    let flipped = flipped_triangles(mesh, &uv);
    if let Some(&first) = flipped.first() {
        return Err(LscmError::FlippedTriangles {
            count: flipped.len(),
            first,
        });
    }
    Ok(Parameterization { uv, pins })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::angle_distortion;
    use crate::test_meshes::{self, check_invariants};
    use proptest::prelude::*;
    use springgrid_geometry::DVec3;

    /// `(min, max)` over all edges of `|uv edge| / |3D edge|`.
    fn edge_ratio_range(mesh: &SurfaceMesh, uv: &[DVec2]) -> (f64, f64) {
        let p = mesh.positions();
        let (mut lo, mut hi) = (f64::INFINITY, 0.0f64);
        for tri in mesh.triangles() {
            for k in 0..3 {
                let (a, b) = (tri[k] as usize, tri[(k + 1) % 3] as usize);
                let r = uv[a].distance(uv[b]) / p[a].distance(p[b]);
                lo = lo.min(r);
                hi = hi.max(r);
            }
        }
        (lo, hi)
    }

    fn assert_isometric_up_to_scale(mesh: &SurfaceMesh, tol: f64) -> f64 {
        let param = lscm(mesh, &LscmOptions::DEFAULT).unwrap();
        check_invariants(mesh, &param);
        let d = angle_distortion(mesh, &param.uv);
        assert!(d.max_abs < tol, "angle distortion {d:?}");
        let (lo, hi) = edge_ratio_range(mesh, &param.uv);
        assert!((hi - lo) / hi < tol, "edge ratios in [{lo}, {hi}]");
        lo
    }

    #[test]
    fn cylinder_patch_flattens_isometrically() {
        let mesh = test_meshes::cylinder_patch();
        let scale = assert_isometric_up_to_scale(&mesh, 1e-6);
        // The pins sit at (0, 0) and (chord, 0), while the flat distance between them is
        // measured along the (polygonal) arc, so the scale is below one.
        assert!(scale < 1.0 && scale > 0.5, "scale {scale}");
    }

    #[test]
    fn cone_patch_flattens_isometrically() {
        let mesh = test_meshes::cone_patch();
        assert_isometric_up_to_scale(&mesh, 1e-6);
    }

    #[test]
    fn tilted_irregular_plane_maps_by_a_similarity() {
        let (mesh, flat) = test_meshes::jittered_plane();
        let param = lscm(&mesh, &LscmOptions::DEFAULT).unwrap();
        check_invariants(&mesh, &param);
        assert!(angle_distortion(&mesh, &param.uv).max_abs < 1e-9);
        // A plane's pins are at their true distance, so the similarity has scale one.
        let (lo, hi) = edge_ratio_range(&mesh, &param.uv);
        assert!(
            (lo - 1.0).abs() < 1e-9 && (hi - 1.0).abs() < 1e-9,
            "[{lo}, {hi}]"
        );
        // Compared with the planar coordinates the mesh was built from: a rigid motion,
        // so all pairwise distances agree.
        for (a, b) in [(0, 100), (5, 220), (17, 150)] {
            let d_uv = param.uv[a].distance(param.uv[b]);
            assert!((d_uv - flat[a].distance(flat[b])).abs() < 1e-9);
        }
    }

    #[test]
    fn annulus_with_two_boundary_loops_maps_by_a_similarity() {
        let mesh = test_meshes::annulus();
        assert_eq!(mesh.boundary_loops().len(), 2);
        let param = lscm(&mesh, &LscmOptions::DEFAULT).unwrap();
        check_invariants(&mesh, &param);
        assert!(angle_distortion(&mesh, &param.uv).max_abs < 1e-9);
        // The default pins lie on the outer (longer) loop, a diameter apart.
        let d = param.uv[param.pins[1] as usize].x;
        assert!((d - 4.0).abs() < 1e-9, "pin distance {d}");
    }

    #[test]
    fn slit_square_opens_without_flips() {
        let mesh = test_meshes::slit_square();
        let param = lscm(&mesh, &LscmOptions::DEFAULT).unwrap();
        check_invariants(&mesh, &param);
    }

    #[test]
    fn saddle_has_no_flipped_triangle() {
        let mesh = test_meshes::saddle();
        let param = lscm(&mesh, &LscmOptions::DEFAULT).unwrap();
        check_invariants(&mesh, &param);
        let d = angle_distortion(&mesh, &param.uv);
        // Non-developable: some distortion, but LSCM keeps it small.
        assert!(d.max_abs > 1e-6 && d.mean_abs < 0.01, "{d:?}");
    }

    #[test]
    fn given_pins_are_honoured_and_result_is_ccw() {
        let mesh = test_meshes::saddle();
        for pins in [[0, 960], [960, 0], [30, 930], [480, 17]] {
            let param = lscm(&mesh, &LscmOptions::DEFAULT.with_pins(pins)).unwrap();
            assert_eq!(param.pins, pins);
            check_invariants(&mesh, &param);
            assert!(
                signed_areas(&param.uv, mesh.triangles())
                    .iter()
                    .all(|&a| a > 0.0)
            );
        }
    }

    #[test]
    fn single_triangle_is_congruent() {
        let p = vec![
            DVec3::new(1.0, 2.0, 3.0),
            DVec3::new(4.0, 2.0, 3.0),
            DVec3::new(2.0, 5.0, 7.0),
        ];
        let mesh = SurfaceMesh::new(p.clone(), vec![[0, 1, 2]]).unwrap();
        let param = lscm(&mesh, &LscmOptions::DEFAULT.with_pins([0, 1])).unwrap();
        check_invariants(&mesh, &param);
        assert!((param.uv[2].distance(param.uv[0]) - p[2].distance(p[0])).abs() < 1e-12);
        assert!((param.uv[2].distance(param.uv[1]) - p[2].distance(p[1])).abs() < 1e-12);
    }

    #[test]
    fn bad_pins_are_rejected() {
        let mesh = test_meshes::saddle();
        let n = mesh.positions().len();
        let run = |pins| lscm(&mesh, &LscmOptions::DEFAULT.with_pins(pins));
        assert_eq!(
            run([0, n as u32]),
            Err(LscmError::PinOutOfRange {
                pin: n as u32,
                vertex_count: n
            })
        );
        assert_eq!(
            run([u32::MAX, 0]),
            Err(LscmError::PinOutOfRange {
                pin: u32::MAX,
                vertex_count: n
            })
        );
        assert_eq!(run([7, 7]), Err(LscmError::PinsEqual { vertex: 7 }));
        let slit = test_meshes::slit_square();
        let err = lscm(&slit, &LscmOptions::DEFAULT.with_pins([6, 1])).unwrap_err();
        assert!(
            matches!(err, LscmError::PinsCoincident { pins: [6, 1], .. }),
            "{err}"
        );
        // Every message says how to fix it.
        for e in [run([7, 7]).unwrap_err(), err] {
            assert!(e.to_string().contains("pin"), "{e}");
        }
    }

    #[test]
    fn isolated_vertex_is_rejected() {
        let p = vec![DVec3::ZERO, DVec3::X, DVec3::Y, DVec3::ONE];
        let mesh = SurfaceMesh::new(p, vec![[0, 1, 2]]).unwrap();
        assert_eq!(
            lscm(&mesh, &LscmOptions::DEFAULT),
            Err(LscmError::IsolatedVertex { vertex: 3 })
        );
        assert_eq!(
            LscmOptions::DEFAULT.validate(&mesh),
            Err(LscmError::IsolatedVertex { vertex: 3 })
        );
    }

    proptest! {
        #![proptest_config(ProptestConfig { cases: 12, ..ProptestConfig::default() })]

        #[test]
        fn mild_height_fields_flatten_without_flips(
            a in -0.4f64..0.4, b in -0.4f64..0.4, c in -0.4f64..0.4,
            amp in 0.0f64..0.15, freq in 1.0f64..4.0, seed in any::<u64>(),
        ) {
            let mesh = test_meshes::height_field(14, 0.25, seed, |x, y| {
                a * x * x + b * x * y + c * y * y + amp * (freq * x).sin() * (freq * y).cos()
            });
            let param = lscm(&mesh, &LscmOptions::DEFAULT).unwrap();
            check_invariants(&mesh, &param);
        }
    }
}
