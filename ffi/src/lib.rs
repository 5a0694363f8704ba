//! springgrid's C ABI: `libspringgrid` (cdylib and staticlib) and its header
//! `include/springgrid.h`, generated from this crate by cbindgen.
//!
//! The conventions (naming, statuses, ownership, the two-call pattern, errors, threads,
//! callbacks) are written once, in the top README ("The C ABI"). Each file wraps one stage:
//! `surface.rs` (meshes and built-in examples), `example.rs` (the examples' own options and
//! trims), `lscm.rs`, `initial.rs`, `relax.rs`,
//! `connect.rs`, `quality.rs`, `generate.rs` (the whole pipeline), over `grid.rs` (the grid
//! handle) and `options.rs` (the `#[repr(C)]` options). `boundary.rs` is the panic boundary
//! and the last error; `ptr.rs` is every check of the caller's pointers.
//!
//! `unsafe` lives only in this crate; every unsafe block says why it is sound.
#![allow(non_camel_case_types)]
// The exported functions take raw pointers but are not `unsafe fn`: C sees no difference, and
// their contract (valid memory behind every non-NULL pointer, documented per function and in
// the README) is the caller's. Everything checkable (NULL, alignment, lengths, indices) is
// checked in `ptr.rs` before use.
#![allow(clippy::not_unsafe_ptr_arg_deref)]

mod boundary;
mod connect;
mod filter;
mod generate;
mod grid;
mod initial;
mod loops;
mod lscm;
mod options;
mod ptr;
mod quality;
mod relax;
mod schedule;
mod stage_errors;
mod surface;
// After the others: its items come last in the header.
mod example;
#[cfg(test)]
mod tests;

use std::ffi::c_char;

use boundary::{Error, SG_OK, ffi_boundary, sg_status};

pub use connect::*;
pub use example::*;
pub use filter::*;
pub use generate::*;
pub use grid::*;
pub use initial::*;
pub use lscm::*;
pub use options::*;
pub use quality::*;
pub use relax::*;
pub use schedule::*;
pub use surface::*;

/// Major version of the library: the workspace version, also as the string `SPRINGGRID_VERSION`
/// (`ffi/cbindgen.toml`); tests check both against Cargo.toml.
pub const SPRINGGRID_VERSION_MAJOR: u32 = 0;
/// Minor version of the library.
pub const SPRINGGRID_VERSION_MINOR: u32 = 1;
/// Patch version of the library.
pub const SPRINGGRID_VERSION_PATCH: u32 = 0;
/// Version of the binary interface: raised on every change that breaks a caller compiled
/// against an older header (a changed struct layout, a renumbered constant). Bindings compare
/// it with `sg_abi_version()` at load time.
pub const SG_ABI_VERSION: u32 = 5;
/// The same as `SG_ABI_VERSION`.
pub const SPRINGGRID_ABI_VERSION: u32 = SG_ABI_VERSION;

const VERSION_C: &str = concat!(env!("CARGO_PKG_VERSION"), "\0");

/// The library's version as a static NUL-terminated string, e.g. "0.1.0". Never NULL; the
/// caller must not free it.
#[unsafe(no_mangle)]
pub extern "C" fn sg_version() -> *const c_char {
    ffi_boundary!(value c"".as_ptr(), { VERSION_C.as_ptr().cast() })
}

/// The binary interface version of the loaded library; equal to the header's
/// `SG_ABI_VERSION` when the two match.
#[unsafe(no_mangle)]
pub extern "C" fn sg_abi_version() -> u32 {
    ffi_boundary!(value SG_ABI_VERSION, { SG_ABI_VERSION })
}

/// The name of a status code as a static NUL-terminated string ("SG_OK", ...), or
/// "SG_UNKNOWN_STATUS" for a number that is not one. Never NULL; not to be freed.
#[unsafe(no_mangle)]
pub extern "C" fn sg_status_name(status: u32) -> *const c_char {
    ffi_boundary!(value c"SG_UNKNOWN_STATUS".as_ptr(), {
        let name = match status {
            0 => c"SG_OK",
            1 => c"SG_NULL_POINTER",
            2 => c"SG_INVALID_ARGUMENT",
            3 => c"SG_INVALID_GEOMETRY",
            4 => c"SG_BUFFER_TOO_SMALL",
            5 => c"SG_CANCELLED",
            6 => c"SG_FAILED",
            7 => c"SG_PANIC",
            _ => c"SG_UNKNOWN_STATUS",
        };
        name.as_ptr()
    })
}

/// Copies the message of the last error on the calling thread into `buf` as a NUL-terminated
/// string (two-call pattern: `*needed` receives the length in bytes including the NUL; a NULL
/// `buf` only asks it; a shorter `buf` gets `SG_BUFFER_TOO_SMALL` and is not written). The
/// message is set by every call that returns a status other than `SG_OK` and kept until the
/// next error on the same thread; it is empty before the first error. This call never changes
/// it.
///
/// Returns `SG_NULL_POINTER` for a NULL `needed`.
#[unsafe(no_mangle)]
pub extern "C" fn sg_last_error_message(
    buf: *mut c_char,
    len: usize,
    needed: *mut usize,
) -> sg_status {
    // Not `ffi_boundary!({..})`: that would replace the message being read with this call's
    // own error.
    ffi_boundary!(value boundary::SG_PANIC, {
        boundary::with_last_error(|message| {
            let bytes = message.as_bytes();
            // SAFETY: `buf` writable for `len` bytes by the caller's contract.
            let r = unsafe {
                ptr::copy_out(
                    buf.cast::<u8>(),
                    len,
                    needed,
                    bytes.len() + 1,
                    "message",
                    |dst| {
                        dst[..bytes.len()].copy_from_slice(bytes);
                        dst[bytes.len()] = 0;
                    },
                )
            };
            match r {
                Ok(()) => SG_OK,
                Err(Error { status, .. }) => status,
            }
        })
    })
}

// Every handle is immutable after creation and owns its data: shareable across threads.
const _: () = {
    const fn send_sync<T: Send + Sync>() {}
    send_sync::<sg_surface>();
    send_sync::<sg_parameterization>();
    send_sync::<sg_initial_grid>();
    send_sync::<sg_grid>();
    send_sync::<sg_quality>();
    send_sync::<sg_grid_result>();
};
