//! The initial grid as it was built before the walk (kept as the reference the walk is
//! tested and benchmarked against): every line sample located by a global search in the
//! planar mesh, the bounding sides' plane points by binary search, Eq. (14)'s sample count
//! uncapped.

use springgrid_geometry::{DVec2, DVec3, PatchSides, Polyline, SurfaceMesh};

use crate::initial_grid::Frame;
use crate::point_location::{PlanarLocator, surface_point};
use crate::{InitialGrid, InitialGridError, InitialGridOptions, LineShape};

/// [`crate::initial_grid`] as it was before the walk: every sample located by a global
/// search, Eq. (14)'s sample count uncapped (so a tiny `ρ` costs without end). The walk's
/// results are compared with it, and benchmarked against it.
///
/// # Errors
/// As [`crate::initial_grid`].
pub fn initial_grid_by_global_search(
    mesh: &SurfaceMesh,
    uv: &[DVec2],
    sides: &PatchSides,
    options: &InitialGridOptions,
) -> Result<InitialGrid, InitialGridError> {
    let frame = Frame::new(mesh, uv, sides, options)?;
    let (n, m, cols, eps) = (frame.n, frame.m, frame.n + 2, frame.eps);
    let locator = PlanarLocator::for_mesh(mesh, uv);
    let mut positions = frame.boundary_columns();
    let (mut clamped_samples, mut samples) = (0, 0);
    let (left_0, left_1) = (frame.a[0].1, frame.b[0].1);
    let (right_0, right_1) = (frame.a[n + 1].1, frame.b[n + 1].1);
    for i in 1..=n {
        let (pa, ua) = frame.a[i];
        let (pb, ub) = frame.b[i];
        let across = i as f64 / (n + 1) as f64;
        let count = ((ua.distance(ub) / eps).ceil() as usize).max(m + 1);
        let mut line = Vec::with_capacity(count + 1);
        line.push(pa);
        for s in 1..count {
            let t = s as f64 / count as f64;
            let mut q = ua.lerp(ub, t);
            if frame.lines == LineShape::Blended {
                // How far the two bounding sides bow from their chords at t, blended.
                let bow_left = frame.col_first.uv_at(t) - left_0.lerp(left_1, t);
                let bow_right = frame.col_last.uv_at(t) - right_0.lerp(right_1, t);
                q += bow_left * (1.0 - across) + bow_right * across;
            }
            let loc = locator.locate(q);
            clamped_samples += usize::from(loc.clamped);
            line.push(surface_point(mesh, loc.triangle as usize, loc.barycentric));
        }
        line.push(pb);
        samples += count - 1;
        let pts: Vec<DVec3> = Polyline::new(line).divide(m + 1);
        for (r, p) in pts.into_iter().enumerate() {
            positions[r * cols + i] = p;
        }
    }
    let searched = locator.global_searches();
    Ok(frame.finish(positions, clamped_samples, samples, searched))
}
