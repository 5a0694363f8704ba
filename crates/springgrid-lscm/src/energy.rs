//! The conformal energy that LSCM minimises (Lévy et al. 2002, Eq. (4)-(6)), computed from
//! its definition triangle by triangle, and through the assembled sparse system.

use springgrid_geometry::{DVec2, SurfaceMesh};

use crate::LscmError;
use crate::frame::local_corners;
use crate::pins::validate_pins;
use crate::system::LscmSystem;

/// The conformal energy of the map `uv` of `mesh`:
/// `Σ_t A_t ((∂u/∂x - ∂v/∂y)² + (∂u/∂y + ∂v/∂x)²)`, with `(x, y)` an orthonormal frame of
/// triangle `t`'s plane, `A_t` its 3D area and the derivatives those of the affine map on it.
///
/// Units: uv units², scaled like area (it is zero exactly for maps that are similarities on
/// every triangle, and invariant under rotating or translating the uv plane). Cost: `O(F)`.
///
/// # Panics
/// If `uv.len()` differs from the mesh's vertex count.
pub fn lscm_energy(mesh: &SurfaceMesh, uv: &[DVec2]) -> f64 {
    assert_eq!(
        uv.len(),
        mesh.positions().len(),
        "need one uv per mesh vertex"
    );
    let mut energy = 0.0;
    for (t, tri) in mesh.triangles().iter().enumerate() {
        let q = local_corners(mesh.triangle_points(t));
        // Jacobian J = U Q⁻¹ of the affine map, with Q and U the edge matrices
        // [q1 - q0, q2 - q0] and [uv1 - uv0, uv2 - uv0].
        let (q1, q2) = (q[1] - q[0], q[2] - q[0]);
        let (w1, w2) = (
            uv[tri[1] as usize] - uv[tri[0] as usize],
            uv[tri[2] as usize] - uv[tri[0] as usize],
        );
        let det = q1.perp_dot(q2);
        // Q⁻¹ = [[q2.y, -q2.x], [-q1.y, q1.x]] / det; J's columns are ∂uv/∂x and ∂uv/∂y.
        let d_dx = (w1 * q2.y - w2 * q1.y) / det;
        let d_dy = (w2 * q1.x - w1 * q2.x) / det;
        let area = 0.5 * det;
        // Eq. (5), Cauchy-Riemann residuals: u_x = v_y and u_y = -v_x.
        let r1 = d_dx.x - d_dy.y;
        let r2 = d_dy.x + d_dx.y;
        energy += area * (r1 * r1 + r2 * r2);
    }
    energy
}

/// The same energy as [`lscm_energy`], computed independently as `|M z - b|²` from the sparse
/// system [`crate::lscm`] solves (Lévy's complex form): `z` the free vertices' `u + i v` and
/// `b` built from the pinned vertices' uv (`uv[pins[0]]`, `uv[pins[1]]`). Agreeing with [`lscm_energy`] checks the
/// assembly, including the elimination of the pins. Cost: `O(V + F)`.
///
/// # Errors
/// The pin errors of [`crate::validate_pins`].
///
/// # Panics
/// If `uv.len()` differs from the mesh's vertex count.
pub fn lscm_energy_sparse(
    mesh: &SurfaceMesh,
    uv: &[DVec2],
    pins: [u32; 2],
) -> Result<f64, LscmError> {
    assert_eq!(
        uv.len(),
        mesh.positions().len(),
        "need one uv per mesh vertex"
    );
    validate_pins(mesh, pins)?;
    let system = LscmSystem::new(mesh, pins, [uv[pins[0] as usize], uv[pins[1] as usize]]);
    Ok(system.residual_squared(&system.gather(uv)))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::test_meshes::{self, Rng, SEED};
    use crate::{LscmOptions, lscm};

    /// A third, frame-free form (libigl's `lscm`): the Dirichlet energy by the cotangent
    /// formula minus twice the signed uv area, per triangle.
    fn cotangent_energy(mesh: &SurfaceMesh, uv: &[DVec2]) -> f64 {
        let p = mesh.positions();
        let mut e = 0.0;
        for tri in mesh.triangles() {
            for k in 0..3 {
                let (i, j, l) = (
                    tri[k] as usize,
                    tri[(k + 1) % 3] as usize,
                    tri[(k + 2) % 3] as usize,
                );
                let (a, b) = (p[j] - p[i], p[l] - p[i]);
                let cot = a.dot(b) / a.cross(b).length();
                e += 0.5 * cot * uv[j].distance_squared(uv[l]);
            }
            let (a, b, c) = (
                uv[tri[0] as usize],
                uv[tri[1] as usize],
                uv[tri[2] as usize],
            );
            e -= (b - a).perp_dot(c - a);
        }
        e
    }

    fn random_uv(n: usize, rng: &mut Rng) -> Vec<DVec2> {
        (0..n)
            .map(|_| DVec2::new(rng.symmetric(), rng.symmetric()) * 3.0)
            .collect()
    }

    #[test]
    fn identity_of_a_plane_has_zero_energy_and_mirror_has_positive() {
        let (mesh, flat) = test_meshes::jittered_plane();
        assert!(lscm_energy(&mesh, &flat) < 1e-24);
        // A mirrored map is anti-conformal: its energy is 4 × the area (r1 = 2, r2 = 0).
        let mirrored: Vec<DVec2> = flat.iter().map(|q| DVec2::new(q.x, -q.y)).collect();
        let e = lscm_energy(&mesh, &mirrored);
        assert!(
            (e - 4.0 * mesh.area()).abs() < 1e-10 * e,
            "{e} vs {}",
            4.0 * mesh.area()
        );
    }

    #[test]
    fn energy_three_ways_agrees_on_random_maps_of_a_saddle() {
        let mesh = test_meshes::saddle();
        let mut rng = Rng::new(SEED);
        for pins in [[0, 960], [17, 400]] {
            let uv = random_uv(mesh.positions().len(), &mut rng);
            let e = lscm_energy(&mesh, &uv);
            let sparse = lscm_energy_sparse(&mesh, &uv, pins).unwrap();
            let cot = cotangent_energy(&mesh, &uv);
            assert!((e - sparse).abs() <= 1e-10 * e, "{e} vs {sparse}");
            assert!((e - cot).abs() <= 1e-10 * e, "{e} vs {cot}");
        }
    }

    #[test]
    fn energy_two_ways_agrees_at_the_lscm_solution() {
        let mesh = test_meshes::saddle();
        let param = lscm(&mesh, &LscmOptions::DEFAULT).unwrap();
        let e = lscm_energy(&mesh, &param.uv);
        let sparse = lscm_energy_sparse(&mesh, &param.uv, param.pins).unwrap();
        assert!(e > 0.0, "a saddle is not developable");
        assert!((e - sparse).abs() <= 1e-10 * e, "{e} vs {sparse}");
    }

    #[test]
    fn lscm_solution_is_the_minimiser() {
        let mesh = test_meshes::saddle();
        let param = lscm(&mesh, &LscmOptions::DEFAULT).unwrap();
        let e0 = lscm_energy(&mesh, &param.uv);
        let mut rng = Rng::new(SEED ^ 1);
        let h = 1e-3 * mesh.mean_edge();
        for _ in 0..20 {
            let mut uv = param.uv.clone();
            for (v, q) in uv.iter_mut().enumerate() {
                if !param.pins.contains(&(v as u32)) {
                    *q += DVec2::new(rng.symmetric(), rng.symmetric()) * h;
                }
            }
            let e = lscm_energy(&mesh, &uv);
            assert!(e > e0, "perturbed energy {e} below the LSCM energy {e0}");
        }
        // A perturbation along one coordinate direction: the quadratic rises on both sides.
        for sign in [-1.0, 1.0] {
            let mut uv = param.uv.clone();
            let v = (0..uv.len())
                .find(|v| !param.pins.contains(&(*v as u32)))
                .unwrap();
            uv[v].x += sign * h;
            assert!(lscm_energy(&mesh, &uv) > e0);
        }
    }

    #[test]
    fn sparse_energy_rejects_bad_pins() {
        let mesh = test_meshes::saddle();
        let uv = vec![DVec2::ZERO; mesh.positions().len()];
        assert!(matches!(
            lscm_energy_sparse(&mesh, &uv, [3, 3]),
            Err(LscmError::PinsEqual { vertex: 3 })
        ));
    }
}
