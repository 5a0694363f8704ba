//! The built-in examples' own defaults, so every binding runs an example as the command line
//! does: their numbers and names, the options a run takes (`Example::grid_options`: the
//! example's edge length, pattern, topology and corners) and the trims it carries
//! (`Example::grid_inputs`).

use std::ffi::{CStr, c_char};

use springgrid::{CornerSpec, Example, TrimKind};

use crate::boundary::{Error, Result, ffi_boundary, sg_status};
use crate::generate::{SG_TRIM_HOLE, SG_TRIM_OUTLINE};
use crate::options::sg_generate_options;
use crate::ptr::{self, Out};
use crate::surface::{
    SG_EXAMPLE_PATCH, SG_EXAMPLE_SEVEN_SIDED, SG_EXAMPLE_SUNVALLEY, SG_EXAMPLE_THREE_SIDED,
    SG_EXAMPLE_WAIST, resolution,
};

/// A saddle roof narrowing 1:3 (`saddle`).
pub const SG_EXAMPLE_SADDLE: u32 = 5;
/// A vault tapering 1:4 (`taper`).
pub const SG_EXAMPLE_TAPER: u32 = 6;
/// The patch with an elliptic hole (paper 7.3): its surface is the patch's, its hole comes
/// from `sg_example_trim_points` (`patch-hole`).
pub const SG_EXAMPLE_PATCH_HOLE: u32 = 7;
/// The patch cut to a lobed outline (paper 7.4; `patch-outline`): a trim of kind
/// `SG_TRIM_OUTLINE`.
pub const SG_EXAMPLE_PATCH_OUTLINE: u32 = 8;
/// The Sun Valley ring with two openings (paper Fig. 33; `sunvalley-trimmed`).
pub const SG_EXAMPLE_SUNVALLEY_TRIMMED: u32 = 9;
/// Number of built-in examples: they are numbered 0 to `SG_EXAMPLE_COUNT - 1`.
pub const SG_EXAMPLE_COUNT: u32 = 10;

/// Every example with its number and its name as a C string (the command line's name).
const EXAMPLES: [(u32, Example, &CStr); SG_EXAMPLE_COUNT as usize] = [
    (SG_EXAMPLE_PATCH, Example::Patch, c"patch"),
    (SG_EXAMPLE_WAIST, Example::Waist, c"waist"),
    (SG_EXAMPLE_SUNVALLEY, Example::SunValley, c"sunvalley"),
    (SG_EXAMPLE_SEVEN_SIDED, Example::SevenSided, c"seven-sided"),
    (SG_EXAMPLE_THREE_SIDED, Example::ThreeSided, c"three-sided"),
    (SG_EXAMPLE_SADDLE, Example::Saddle, c"saddle"),
    (SG_EXAMPLE_TAPER, Example::Taper, c"taper"),
    (SG_EXAMPLE_PATCH_HOLE, Example::PatchHole, c"patch-hole"),
    (
        SG_EXAMPLE_PATCH_OUTLINE,
        Example::PatchOutline,
        c"patch-outline",
    ),
    (
        SG_EXAMPLE_SUNVALLEY_TRIMMED,
        Example::SunValleyTrimmed,
        c"sunvalley-trimmed",
    ),
];

/// The example numbered `v`, or an error listing every number and name.
pub(crate) fn example_from(v: u32) -> Result<Example> {
    EXAMPLES
        .iter()
        .find(|(n, _, _)| *n == v)
        .map(|&(_, e, _)| e)
        .ok_or_else(|| {
            let all: Vec<String> = EXAMPLES
                .iter()
                .map(|(n, e, _)| format!("{n} ({})", e.name()))
                .collect();
            Error::invalid(format!(
                "example {v} is not a built-in example: choose one of {}",
                all.join(", ")
            ))
        })
}

/// Number of built-in examples (`SG_EXAMPLE_COUNT`): they are numbered 0 to this minus 1.
/// Never fails.
#[unsafe(no_mangle)]
pub extern "C" fn sg_example_count() -> u32 {
    ffi_boundary!(value SG_EXAMPLE_COUNT, { SG_EXAMPLE_COUNT })
}

/// The name of example `example` as a static NUL-terminated string ("patch", "sunvalley",
/// ..., the command line's `--example` names), or "" for a number that is not an example.
/// Never NULL; not to be freed.
#[unsafe(no_mangle)]
pub extern "C" fn sg_example_name(example: u32) -> *const c_char {
    ffi_boundary!(value c"".as_ptr(), {
        EXAMPLES
            .iter()
            .find(|(n, _, _)| *n == example)
            .map_or(c"", |(_, _, name)| name)
            .as_ptr()
    })
}

/// Writes the number of the example named `name` (a NUL-terminated string such as
/// "sunvalley", as `sg_example_name` gives them) into `*out`.
///
/// Returns `SG_NULL_POINTER` for a NULL `name` or `out`; `SG_INVALID_ARGUMENT` for a name
/// that is not an example (the message lists them all). On error `*out` is not touched.
#[unsafe(no_mangle)]
pub extern "C" fn sg_example_from_name(name: *const c_char, out: *mut u32) -> sg_status {
    ffi_boundary!({
        let out = Out::new(out, "out")?;
        if name.is_null() {
            return Err(Error::null("name"));
        }
        // SAFETY: a NUL-terminated string by the caller's contract.
        let name = unsafe { CStr::from_ptr(name) }.to_string_lossy();
        let example: Example = name.parse().map_err(Error::invalid)?;
        let &(number, _, _) = EXAMPLES
            .iter()
            .find(|(_, e, _)| *e == example)
            .expect("every Example is in EXAMPLES");
        out.write(number);
        Ok(())
    })
}

/// Writes the options a run on the example takes by default into `*out`: the defaults of
/// `sg_generate_options_default()` with the example's edge length (`SG_SIZE_EDGE_LENGTH`),
/// pattern, topology and, for a four-sided example, its corners on the mesh
/// `sg_example_surface(example, nu, nv)` gives (0 for the default resolution). This is what
/// the command line's `springgrid generate --example NAME` runs: with the surface of
/// `sg_example_surface` and the trims of `sg_example_trim_points` (through
/// `sg_generate_with`), the grid is the same, bit for bit.
///
/// Returns `SG_NULL_POINTER` for a NULL `out`; `SG_INVALID_ARGUMENT` for an unknown example
/// or a resolution above `SG_EXAMPLE_MAX_RESOLUTION`. On error `*out` is not touched.
#[unsafe(no_mangle)]
pub extern "C" fn sg_example_generate_options(
    example: u32,
    nu: usize,
    nv: usize,
    out: *mut sg_generate_options,
) -> sg_status {
    ffi_boundary!({
        let out = Out::new(out, "out")?;
        let example = example_from(example)?;
        let (nu, nv) = resolution(example, nu, nv)?;
        let mut options = example.grid_options();
        if let CornerSpec::Vertices(_) = options.corners {
            options.corners = CornerSpec::Vertices(Example::corner_vertices(nu, nv));
        }
        out.write(sg_generate_options::from_rust(&options));
        Ok(())
    })
}

/// Copies the example's trim loops' points out, `x y z` per point, loop after loop, on the
/// untrimmed surface of `sg_example_surface` (two-call pattern: `len` counts doubles; a NULL
/// `buf` only writes `*needed`; a shorter `buf` gets `SG_BUFFER_TOO_SMALL` and is not
/// written). An untrimmed example has none (`*needed` = 0). With `sg_example_trim_loop_sizes`
/// and `sg_example_trim_kinds` they fill `sg_grid_inputs`.
///
/// Returns `SG_NULL_POINTER` for a NULL `needed`; `SG_INVALID_ARGUMENT` for an unknown example.
#[unsafe(no_mangle)]
pub extern "C" fn sg_example_trim_points(
    example: u32,
    buf: *mut f64,
    len: usize,
    needed: *mut usize,
) -> sg_status {
    ffi_boundary!({
        let example = example_from(example)?;
        let points: Vec<_> = example.trims().into_iter().flat_map(|t| t.points).collect();
        // SAFETY: `buf` writable for `len` doubles by the caller's contract.
        unsafe { ptr::copy_points(&points, buf, len, needed, "trim points") }
    })
}

/// Copies the number of points of each of the example's trim loops out, one `uint32_t` per
/// loop (two-call pattern; `len` counts loops).
///
/// Returns `SG_NULL_POINTER` for a NULL `needed`; `SG_INVALID_ARGUMENT` for an unknown example.
#[unsafe(no_mangle)]
pub extern "C" fn sg_example_trim_loop_sizes(
    example: u32,
    buf: *mut u32,
    len: usize,
    needed: *mut usize,
) -> sg_status {
    ffi_boundary!({
        let example = example_from(example)?;
        let sizes = example
            .trims()
            .iter()
            .map(|t| u32::try_from(t.points.len()).expect("an example's loop is short"))
            .collect::<Vec<_>>();
        // SAFETY: `buf` writable for `len` indices by the caller's contract.
        unsafe { ptr::copy_slice(&sizes, buf, len, needed, "trim loop sizes") }
    })
}

/// Copies the kind of each of the example's trim loops out, `SG_TRIM_HOLE` or
/// `SG_TRIM_OUTLINE` per loop (two-call pattern; `len` counts loops).
///
/// Returns `SG_NULL_POINTER` for a NULL `needed`; `SG_INVALID_ARGUMENT` for an unknown example.
#[unsafe(no_mangle)]
pub extern "C" fn sg_example_trim_kinds(
    example: u32,
    buf: *mut u32,
    len: usize,
    needed: *mut usize,
) -> sg_status {
    ffi_boundary!({
        let example = example_from(example)?;
        let kinds = example
            .trims()
            .iter()
            .map(|t| match t.kind {
                TrimKind::Hole => SG_TRIM_HOLE,
                TrimKind::Outline => SG_TRIM_OUTLINE,
            })
            .collect::<Vec<_>>();
        // SAFETY: `buf` writable for `len` values by the caller's contract.
        unsafe { ptr::copy_slice(&kinds, buf, len, needed, "trim kinds") }
    })
}

#[cfg(test)]
mod tests {
    use std::ptr::{null, null_mut};

    use super::*;
    use crate::boundary::{SG_BUFFER_TOO_SMALL, SG_INVALID_ARGUMENT, SG_NULL_POINTER, SG_OK};

    #[test]
    fn every_example_has_one_number_and_its_own_name() {
        assert_eq!(EXAMPLES.len(), Example::ALL.len());
        for e in Example::ALL {
            let rows: Vec<_> = EXAMPLES.iter().filter(|(_, x, _)| *x == e).collect();
            assert_eq!(rows.len(), 1, "{e:?}");
            let (n, _, name) = rows[0];
            assert_eq!(name.to_str().unwrap(), e.name());
            // SAFETY: a static string.
            let got = unsafe { CStr::from_ptr(sg_example_name(*n)) };
            assert_eq!(got.to_str().unwrap(), e.name());
            let mut back = u32::MAX;
            assert_eq!(sg_example_from_name(name.as_ptr(), &mut back), SG_OK);
            assert_eq!(back, *n);
        }
        let mut numbers: Vec<u32> = EXAMPLES.iter().map(|r| r.0).collect();
        numbers.sort_unstable();
        assert_eq!(numbers, (0..sg_example_count()).collect::<Vec<_>>());
        // SAFETY: a static string.
        assert!(unsafe { CStr::from_ptr(sg_example_name(SG_EXAMPLE_COUNT)) }.is_empty());
    }

    #[test]
    fn bad_arguments_are_refused_with_a_status() {
        let mut n = 7u32;
        assert_eq!(
            sg_example_from_name(c"nope".as_ptr(), &mut n),
            SG_INVALID_ARGUMENT
        );
        assert_eq!(n, 7);
        assert_eq!(sg_example_from_name(null(), &mut n), SG_NULL_POINTER);
        assert_eq!(
            sg_example_from_name(c"patch".as_ptr(), null_mut()),
            SG_NULL_POINTER
        );
        let mut o = sg_generate_options::default();
        assert_eq!(
            sg_example_generate_options(99, 0, 0, &mut o),
            SG_INVALID_ARGUMENT
        );
        assert_eq!(
            sg_example_generate_options(0, 5000, 0, &mut o),
            SG_INVALID_ARGUMENT
        );
        assert_eq!(
            sg_example_generate_options(0, 0, 0, null_mut()),
            SG_NULL_POINTER
        );
        assert_eq!(o, sg_generate_options::default());
        let mut needed = 0;
        assert_eq!(
            sg_example_trim_points(99, null_mut(), 0, &mut needed),
            SG_INVALID_ARGUMENT
        );
        assert_eq!(
            sg_example_trim_points(SG_EXAMPLE_PATCH_HOLE, null_mut(), 0, null_mut()),
            SG_NULL_POINTER
        );
        let mut one = [0.0; 3];
        assert_eq!(
            sg_example_trim_points(SG_EXAMPLE_PATCH_HOLE, one.as_mut_ptr(), 3, &mut needed),
            SG_BUFFER_TOO_SMALL
        );
        assert_eq!((needed, one), (3 * 120, [0.0; 3]));
    }

    #[test]
    fn options_and_trims_are_the_examples_own() {
        for &(n, e, _) in &EXAMPLES {
            let mut o = sg_generate_options::default();
            assert_eq!(sg_example_generate_options(n, 0, 0, &mut o), SG_OK);
            assert_eq!(o, sg_generate_options::from_rust(&e.grid_options()));
            let trims = e.trims();
            let (mut np, mut nl, mut nk) = (0, 0, 0);
            assert_eq!(sg_example_trim_points(n, null_mut(), 0, &mut np), SG_OK);
            assert_eq!(sg_example_trim_loop_sizes(n, null_mut(), 0, &mut nl), SG_OK);
            assert_eq!(sg_example_trim_kinds(n, null_mut(), 0, &mut nk), SG_OK);
            let mut points = vec![0.0; np];
            let (mut sizes, mut kinds) = (vec![0u32; nl], vec![9u32; nk]);
            assert_eq!(
                sg_example_trim_points(n, points.as_mut_ptr(), np, &mut np),
                SG_OK
            );
            assert_eq!(
                sg_example_trim_loop_sizes(n, sizes.as_mut_ptr(), nl, &mut nl),
                SG_OK
            );
            assert_eq!(
                sg_example_trim_kinds(n, kinds.as_mut_ptr(), nk, &mut nk),
                SG_OK
            );
            assert_eq!(sizes.len(), trims.len());
            let mut at = 0;
            for (k, t) in trims.iter().enumerate() {
                assert_eq!(sizes[k] as usize, t.points.len());
                assert_eq!(kinds[k], if t.kind == TrimKind::Hole { 0 } else { 1 });
                for p in &t.points {
                    assert_eq!(&points[at..at + 3], &p.to_array());
                    at += 3;
                }
            }
            assert_eq!(at, points.len());
        }
        // The corners follow the resolution asked for.
        let mut o = sg_generate_options::default();
        assert_eq!(
            sg_example_generate_options(SG_EXAMPLE_PATCH, 10, 6, &mut o),
            SG_OK
        );
        assert!(o.corners.given);
        assert_eq!(o.corners.vertices, Example::corner_vertices(10, 6));
    }
}
