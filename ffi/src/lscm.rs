//! LSCM on its own: the parameter-plane point of every vertex, and the angle distortion of
//! any planar map of a surface.

use springgrid::DVec2;
use springgrid::lscm::{angle_distortion, lscm};

use crate::boundary::{Error, Result, ffi_boundary, sg_status};
use crate::options::sg_lscm_options;
use crate::ptr::{self, Out};
use crate::surface::sg_surface;

/// A parameterization (opaque): one `u v` point per surface vertex. Immutable after
/// creation; shareable across threads. Free with `sg_parameterization_free`.
#[derive(Debug)]
pub struct sg_parameterization {
    uv: Vec<DVec2>,
    pins: [u32; 2],
}

/// Flattens the surface by least squares conformal maps (paper 5.1). `options` may be NULL
/// for the defaults. On success `*out` receives a parameterization the caller frees with
/// `sg_parameterization_free`.
///
/// Returns `SG_NULL_POINTER` for a NULL `surface` or `out`; `SG_INVALID_ARGUMENT` for pins out
/// of range, equal or coincident; `SG_INVALID_GEOMETRY` for an isolated vertex, an
/// ill-conditioned mesh or a map that flips triangles; `SG_FAILED` if the solver fails.
#[unsafe(no_mangle)]
pub extern "C" fn sg_lscm(
    surface: *const sg_surface,
    options: *const sg_lscm_options,
    out: *mut *mut sg_parameterization,
) -> sg_status {
    ffi_boundary!({
        // SAFETY: a live surface by the caller's contract.
        let s = unsafe { ptr::handle(surface, "surface")? };
        let out = Out::new(out, "out")?;
        // SAFETY: NULL or an initialised struct by the caller's contract.
        let options = unsafe { ptr::struct_or(options, sg_lscm_options::default())? };
        let p = lscm(&s.mesh, &options.into())?;
        ptr::give(
            out,
            sg_parameterization {
                uv: p.uv,
                pins: p.pins,
            },
        );
        Ok(())
    })
}

/// Copies the parameter-plane points out, `2 * vertex_count` doubles `u v`, model units
/// (two-call pattern; `len` counts doubles).
///
/// Returns `SG_NULL_POINTER` for a NULL `parameterization` or `needed`.
#[unsafe(no_mangle)]
pub extern "C" fn sg_parameterization_uv(
    parameterization: *const sg_parameterization,
    buf: *mut f64,
    len: usize,
    needed: *mut usize,
) -> sg_status {
    ffi_boundary!({
        // SAFETY: a live handle by the caller's contract.
        let p = unsafe { ptr::handle(parameterization, "parameterization")? };
        let n = ptr::times(p.uv.len(), 2, "uv")?;
        // SAFETY: `buf` writable for `len` doubles by the caller's contract.
        unsafe {
            ptr::copy_out(buf, len, needed, n, "uv", |dst| {
                for (d, q) in dst.chunks_exact_mut(2).zip(&p.uv) {
                    d.copy_from_slice(&q.to_array());
                }
            })
        }
    })
}

/// Writes the two pinned vertices to `out_pins` (an array of 2): `uv[pins[0]] = (0, 0)`,
/// `uv[pins[1]] = (d, 0)`.
///
/// Returns `SG_NULL_POINTER` for a NULL argument.
#[unsafe(no_mangle)]
pub extern "C" fn sg_parameterization_pins(
    parameterization: *const sg_parameterization,
    out_pins: *mut u32,
) -> sg_status {
    ffi_boundary!({
        // SAFETY: a live handle by the caller's contract.
        let p = unsafe { ptr::handle(parameterization, "parameterization")? };
        Out::new(out_pins.cast::<[u32; 2]>(), "out_pins")?.write(p.pins);
        Ok(())
    })
}

/// Frees a parameterization. NULL is fine.
#[unsafe(no_mangle)]
pub extern "C" fn sg_parameterization_free(parameterization: *mut sg_parameterization) {
    ffi_boundary!(value(), {
        // SAFETY: NULL or a live handle from this library, freed once, by the caller's contract.
        unsafe { ptr::free(parameterization) }
    })
}

/// Angle distortion of the planar map `uv` (`2 * uv_count` doubles, one `u v` per surface
/// vertex) of `surface`: the largest and the mean `|angle in 3D - angle in uv|` over all
/// triangle corners, radians, written to `*out_max` and `*out_mean`.
///
/// Returns `SG_NULL_POINTER` for a NULL argument; `SG_INVALID_ARGUMENT` when `uv_count` is not
/// the vertex count or a `uv` value is NaN or infinite.
#[unsafe(no_mangle)]
pub extern "C" fn sg_angle_distortion(
    surface: *const sg_surface,
    uv: *const f64,
    uv_count: usize,
    out_max: *mut f64,
    out_mean: *mut f64,
) -> sg_status {
    ffi_boundary!({
        // SAFETY: a live surface by the caller's contract.
        let s = unsafe { ptr::handle(surface, "surface")? };
        let out_max = Out::new(out_max, "out_max")?;
        let out_mean = Out::new(out_mean, "out_mean")?;
        if uv.is_null() {
            return Err(Error::null("uv"));
        }
        check_uv_count(s, uv_count)?;
        // SAFETY: `2 * uv_count` doubles at `uv` by the caller's contract.
        let uv = unsafe { read_uv(uv, uv_count)? };
        let d = angle_distortion(&s.mesh, &uv);
        out_max.write(d.max_abs);
        out_mean.write(d.mean_abs);
        Ok(())
    })
}

/// `count` parameter-plane points from `u v` pairs, each finite.
///
/// # Safety
/// As [`ptr::required`], for `2 * count` doubles.
pub(crate) unsafe fn read_uv(uv: *const f64, count: usize) -> Result<Vec<DVec2>> {
    let n = ptr::times(count, 2, "uv")?;
    // SAFETY: forwarded contract.
    let flat = unsafe { ptr::required(uv, n, "uv")? };
    let uv: Vec<DVec2> = flat.chunks_exact(2).map(DVec2::from_slice).collect();
    if let Some(i) = uv.iter().position(|q| !q.is_finite()) {
        return Err(Error::invalid(format!(
            "uv: point {i} has a NaN or infinite coordinate"
        )));
    }
    Ok(uv)
}

/// Refuses a `uv_count` other than the vertex count, before anything is read from `uv`.
pub(crate) fn check_uv_count(s: &sg_surface, uv_count: usize) -> Result<()> {
    let vertices = s.mesh.positions().len();
    if uv_count != vertices {
        return Err(Error::invalid(format!(
            "uv_count is {uv_count}, but the surface has {vertices} vertices: give one u v \
             pair per vertex"
        )));
    }
    Ok(())
}
