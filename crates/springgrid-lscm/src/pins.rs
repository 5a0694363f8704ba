//! Choosing and checking the two pinned vertices of LSCM.

use springgrid_geometry::{SurfaceMesh, tolerance};

use crate::LscmError;

/// Two far-apart vertices of the boundary loop with the greatest 3D perimeter (the outer
/// boundary of a surface with holes; ties go to the earlier of [`SurfaceMesh::boundary_loops`]),
/// found by two farthest-point sweeps: from the loop's first vertex to the vertex farthest from
/// it (in 3D), then to the vertex farthest from that one.
///
/// The pair approximates the loop's 3D diameter (it is exact for convex-ish loops and at least
/// half the diameter always); far-apart pins make LSCM better conditioned and its result less
/// dependent on the choice. Deterministic. Cost: `O(boundary length)`.
pub fn default_pins(mesh: &SurfaceMesh) -> [u32; 2] {
    let positions = mesh.positions();
    let perimeter = |lp: &[u32]| -> f64 {
        let n = lp.len();
        (0..n)
            .map(|k| positions[lp[k] as usize].distance(positions[lp[(k + 1) % n] as usize]))
            .sum()
    };
    // A validated mesh has at least one boundary loop of at least three vertices.
    let loops = mesh.boundary_loops();
    let mut lp = &loops[0];
    let mut best = perimeter(lp);
    for other in &loops[1..] {
        let length = perimeter(other);
        if length > best {
            (lp, best) = (other, length);
        }
    }
    let farthest = |from: u32| -> u32 {
        let p = positions[from as usize];
        let mut best = (from, -1.0);
        for &v in lp {
            let d = positions[v as usize].distance_squared(p);
            if d > best.1 {
                best = (v, d);
            }
        }
        best.0
    };
    let a = farthest(lp[0]);
    let b = farthest(a);
    [a, b]
}

/// Checks that `pins` can pin an LSCM map of `mesh`: both exist, differ and lie apart by more
/// than [`tolerance::COINCIDENT_RELATIVE`] times the mean edge; also that every vertex belongs
/// to a triangle (an unused vertex would leave the system singular). Cost: `O(V + F)`.
///
/// # Errors
/// [`LscmError::PinOutOfRange`], [`LscmError::PinsEqual`], [`LscmError::PinsCoincident`],
/// [`LscmError::IsolatedVertex`].
pub fn validate_pins(mesh: &SurfaceMesh, pins: [u32; 2]) -> Result<(), LscmError> {
    let positions = mesh.positions();
    let vertex_count = positions.len();
    for pin in pins {
        if pin as usize >= vertex_count {
            return Err(LscmError::PinOutOfRange { pin, vertex_count });
        }
    }
    if pins[0] == pins[1] {
        return Err(LscmError::PinsEqual { vertex: pins[0] });
    }
    let mut used = vec![false; vertex_count];
    for tri in mesh.triangles() {
        for &v in tri {
            used[v as usize] = true;
        }
    }
    if let Some(vertex) = used.iter().position(|&u| !u) {
        return Err(LscmError::IsolatedVertex {
            vertex: vertex as u32,
        });
    }
    let distance = positions[pins[0] as usize].distance(positions[pins[1] as usize]);
    if distance <= tolerance::COINCIDENT_RELATIVE * mesh.mean_edge() {
        return Err(LscmError::PinsCoincident { pins, distance });
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::test_meshes;

    #[test]
    fn default_pins_span_a_rectangle_diagonal() {
        // On a flat 4 x 2 rectangle the farthest boundary pair is a pair of opposite corners.
        let mesh = test_meshes::grid(8, 4, |i, j| {
            springgrid_geometry::DVec3::new(0.5 * i as f64, 0.5 * j as f64, 0.0)
        });
        let [a, b] = default_pins(&mesh);
        let d = mesh.positions()[a as usize].distance(mesh.positions()[b as usize]);
        assert!((d - 20f64.sqrt()).abs() < 1e-12, "d = {d}");
        assert!(validate_pins(&mesh, [a, b]).is_ok());
    }

    #[test]
    fn bad_pins_are_reported() {
        let mesh = test_meshes::grid(3, 3, |i, j| {
            springgrid_geometry::DVec3::new(i as f64, j as f64, 0.0)
        });
        let n = mesh.positions().len();
        assert_eq!(
            validate_pins(&mesh, [0, 99]),
            Err(LscmError::PinOutOfRange {
                pin: 99,
                vertex_count: n
            })
        );
        assert_eq!(
            validate_pins(&mesh, [5, 5]),
            Err(LscmError::PinsEqual { vertex: 5 })
        );
    }

    #[test]
    fn coincident_pins_are_reported() {
        // A square fan slit open along one spoke: vertices 1 and 6 are the two lips of the slit.
        let mesh = test_meshes::slit_square();
        let err = validate_pins(&mesh, [1, 6]).unwrap_err();
        assert!(
            matches!(err, LscmError::PinsCoincident { pins: [1, 6], .. }),
            "{err}"
        );
    }

    #[test]
    fn isolated_vertex_is_reported() {
        use springgrid_geometry::DVec3;
        let p = vec![DVec3::ZERO, DVec3::X, DVec3::Y, DVec3::new(5.0, 5.0, 5.0)];
        let mesh = SurfaceMesh::new(p, vec![[0, 1, 2]]).unwrap();
        assert_eq!(
            validate_pins(&mesh, [0, 1]),
            Err(LscmError::IsolatedVertex { vertex: 3 })
        );
    }
}
