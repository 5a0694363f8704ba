//! Checked access to the caller's pointers: handles, input arrays, out-parameters and the
//! two-call copy-out. Every raw pointer the library touches goes through this file.

use springgrid::DVec3;

use crate::boundary::{Error, Result, SG_BUFFER_TOO_SMALL};

/// `count * width`, or an error naming `what` when it overflows.
pub(crate) fn times(count: usize, width: usize, what: &str) -> Result<usize> {
    count
        .checked_mul(width)
        .filter(|&n| n <= isize::MAX as usize / 8)
        .ok_or_else(|| Error::invalid(format!("{what}: the count {count} is too large")))
}

fn check_shape<T>(ptr: *const T, len: usize, what: &str) -> Result<()> {
    if (ptr as usize) % std::mem::align_of::<T>() != 0 {
        return Err(Error::invalid(format!(
            "{what} is not aligned for its element type"
        )));
    }
    if len
        .checked_mul(std::mem::size_of::<T>())
        .is_none_or(|b| b > isize::MAX as usize)
    {
        return Err(Error::invalid(format!("{what}: length {len} is too large")));
    }
    Ok(())
}

/// The caller's array `ptr[0..len]`. NULL is refused even when `len` is 0.
///
/// # Safety
/// A non-NULL `ptr` must point to `len` initialised elements that stay unchanged during the
/// call (the C API's documented contract).
pub(crate) unsafe fn required<'a, T>(ptr: *const T, len: usize, what: &str) -> Result<&'a [T]> {
    if ptr.is_null() {
        return Err(Error::null(what));
    }
    check_shape(ptr, len, what)?;
    // SAFETY: non-NULL and aligned (checked above), `len` elements by the caller's contract,
    // and the byte length fits in isize.
    Ok(unsafe { std::slice::from_raw_parts(ptr, len) })
}

/// The caller's array `ptr[0..len]`, where NULL with `len == 0` means "none".
///
/// # Safety
/// As [`required`].
pub(crate) unsafe fn optional<'a, T>(ptr: *const T, len: usize, what: &str) -> Result<&'a [T]> {
    if ptr.is_null() && len == 0 {
        return Ok(&[]);
    }
    // SAFETY: forwarded contract.
    unsafe { required(ptr, len, what) }
}

/// A handle the caller passed in.
///
/// # Safety
/// A non-NULL `ptr` must be a live handle of this type returned by this library.
pub(crate) unsafe fn handle<'a, T>(ptr: *const T, what: &str) -> Result<&'a T> {
    if ptr.is_null() {
        return Err(Error::null(what));
    }
    // SAFETY: non-NULL, and a live handle by the caller's contract.
    Ok(unsafe { &*ptr })
}

/// An input struct with `bool` fields. A C `bool` holding another byte than 0 or 1 is not a
/// `bool` to Rust (reading it would be undefined behaviour), so those bytes are checked first.
pub(crate) trait InputStruct: Copy {
    /// The struct's name in messages.
    const NAME: &'static str;
    /// Byte offset and field path of every `bool` in the struct, nested ones included.
    const BOOLS: &'static [(usize, &'static str)];
}

/// An input struct the caller passed by pointer; NULL gives `default`.
///
/// # Errors
/// `SG_INVALID_ARGUMENT` for a `bool` field holding neither 0 nor 1 (garbage memory).
///
/// # Safety
/// A non-NULL `ptr` must point to an initialised `T` (its fields written; the bytes of its
/// `bool` fields may hold anything).
pub(crate) unsafe fn struct_or<T: InputStruct>(ptr: *const T, default: T) -> Result<T> {
    if ptr.is_null() {
        return Ok(default);
    }
    for &(offset, field) in T::BOOLS {
        // SAFETY: `offset` is within `T` (from `offset_of!`), whose bytes the caller wrote.
        let byte = unsafe { ptr.cast::<u8>().add(offset).read() };
        if byte > 1 {
            return Err(Error::invalid(format!(
                "{}.{field} holds {byte}, neither true (1) nor false (0): the struct is not \
                 initialised; start from its sg_*_default() function",
                T::NAME
            )));
        }
    }
    // SAFETY: non-NULL and initialised by the caller's contract, every `bool` checked valid;
    // `T: Copy`.
    Ok(unsafe { ptr.read_unaligned() })
}

/// An out-parameter, checked before any work so that nothing is computed for a NULL one.
#[derive(Debug)]
pub(crate) struct Out<T>(*mut T);

impl<T> Out<T> {
    pub fn new(ptr: *mut T, what: &str) -> Result<Self> {
        if ptr.is_null() {
            Err(Error::null(what))
        } else {
            Ok(Out(ptr))
        }
    }

    /// Writes the value: the last step of a successful call.
    pub fn write(self, value: T) {
        // SAFETY: non-NULL (checked in `new`) and writable by the caller's contract; the
        // old contents are not read or dropped (they are the caller's uninitialised storage).
        unsafe { self.0.write_unaligned(value) }
    }
}

/// An optional out-parameter: NULL means the caller does not want it.
pub(crate) fn write_optional<T>(ptr: *mut T, value: T) {
    if !ptr.is_null() {
        Out(ptr).write(value);
    }
}

/// Moves a result into a new handle for the caller.
pub(crate) fn give<T>(out: Out<*mut T>, value: T) {
    out.write(Box::into_raw(Box::new(value)));
}

/// Frees a handle made by [`give`]; NULL is fine.
///
/// # Safety
/// A non-NULL `ptr` must be a live handle of this type, not used again afterwards.
pub(crate) unsafe fn free<T>(ptr: *mut T) {
    if !ptr.is_null() {
        // SAFETY: made by `Box::into_raw` in `give`, freed once by the caller's contract.
        drop(unsafe { Box::from_raw(ptr) });
    }
}

/// The two-call copy-out: writes `needed` elements produced by `fill` into `buf[0..len]`.
///
/// `*needed_out` always receives `needed`. A NULL `buf` only asks the size; a `buf` shorter
/// than `needed` gets [`SG_BUFFER_TOO_SMALL`] and is not written.
///
/// # Safety
/// A non-NULL `buf` must be writable for `len` elements.
pub(crate) unsafe fn copy_out<T: Copy>(
    buf: *mut T,
    len: usize,
    needed_out: *mut usize,
    needed: usize,
    what: &str,
    fill: impl FnOnce(&mut [T]),
) -> Result<()> {
    let needed_out = Out::new(needed_out, "needed")?;
    if !buf.is_null() {
        check_shape(buf.cast_const(), len, what)?;
    }
    needed_out.write(needed);
    if buf.is_null() {
        return Ok(());
    }
    if len < needed {
        return Err(Error::new(
            SG_BUFFER_TOO_SMALL,
            format!("{what}: the buffer holds {len} elements but {needed} are needed"),
        ));
    }
    // SAFETY: non-NULL, aligned, writable for `len >= needed` elements by the caller's
    // contract; the slice lives only during `fill`.
    let dst = unsafe { std::slice::from_raw_parts_mut(buf, needed) };
    fill(dst);
    Ok(())
}

/// [`copy_out`] of points as `x y z` triples.
///
/// # Safety
/// As [`copy_out`].
pub(crate) unsafe fn copy_points(
    points: &[DVec3],
    buf: *mut f64,
    len: usize,
    needed: *mut usize,
    what: &str,
) -> Result<()> {
    let n = times(points.len(), 3, what)?;
    // SAFETY: forwarded contract.
    unsafe {
        copy_out(buf, len, needed, n, what, |dst| {
            for (d, p) in dst.chunks_exact_mut(3).zip(points) {
                d.copy_from_slice(&p.to_array());
            }
        })
    }
}

/// [`copy_out`] of a plain slice.
///
/// # Safety
/// As [`copy_out`].
pub(crate) unsafe fn copy_slice<T: Copy>(
    src: &[T],
    buf: *mut T,
    len: usize,
    needed: *mut usize,
    what: &str,
) -> Result<()> {
    // SAFETY: forwarded contract.
    unsafe {
        copy_out(buf, len, needed, src.len(), what, |dst| {
            dst.copy_from_slice(src)
        })
    }
}

/// `count` points read from `x y z` triples (not checked for finiteness: see [`finite`]).
///
/// # Safety
/// As [`required`], for `3 * count` doubles.
pub(crate) unsafe fn read_points(ptr: *const f64, count: usize, what: &str) -> Result<Vec<DVec3>> {
    let n = times(count, 3, what)?;
    // SAFETY: forwarded contract.
    let flat = unsafe { required(ptr, n, what)? };
    Ok(flat.chunks_exact(3).map(DVec3::from_slice).collect())
}

/// Refuses a NaN or infinite coordinate with an error naming `what` and the point.
pub(crate) fn finite(points: &[DVec3], what: &str) -> Result<()> {
    match points.iter().position(|p| !p.is_finite()) {
        Some(i) => Err(Error::invalid(format!(
            "{what}: point {i} has a NaN or infinite coordinate; fix or remove it"
        ))),
        None => Ok(()),
    }
}
