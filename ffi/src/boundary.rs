//! The panic boundary every exported body runs in, the status codes, and the calling thread's
//! last error message.

use std::any::Any;
use std::cell::{Cell, RefCell};
use std::sync::Once;

/// The result of every fallible call. The numbers are fixed: new codes are only ever added.
#[repr(C)]
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum sg_status {
    /// Success.
    SG_OK = 0,
    /// A required pointer argument was NULL.
    SG_NULL_POINTER = 1,
    /// An option, count, index or array length is out of range or inconsistent; the last
    /// error message names it.
    SG_INVALID_ARGUMENT = 2,
    /// The surface mesh or the result of a stage on it is not usable (non-manifold, several
    /// boundary loops, NaN coordinates, an LSCM map that folds, ...); the message says how
    /// to fix it.
    SG_INVALID_GEOMETRY = 3,
    /// The caller's buffer is shorter than `*needed`; nothing was written to it.
    SG_BUFFER_TOO_SMALL = 4,
    /// The progress callback returned false; nothing was produced.
    SG_CANCELLED = 5,
    /// A computation failed for a reason that is not the input's shape (the relaxation
    /// diverged, the sparse solver failed); the message says what to change or to report.
    SG_FAILED = 6,
    /// springgrid panicked: a bug in springgrid, please report it with the last error
    /// message. The call had no effect and the library stays usable.
    SG_PANIC = 7,
}

pub(crate) use sg_status::*;

/// An error on its way to the C caller: the status and the message for the last error.
#[derive(Debug, Clone, PartialEq)]
pub(crate) struct Error {
    pub status: sg_status,
    pub message: String,
}

impl Error {
    pub fn new(status: sg_status, message: impl Into<String>) -> Self {
        Self {
            status,
            message: message.into(),
        }
    }
    pub fn null(what: &str) -> Self {
        Self::new(SG_NULL_POINTER, format!("{what} is NULL"))
    }
    pub fn invalid(message: impl Into<String>) -> Self {
        Self::new(SG_INVALID_ARGUMENT, message)
    }
    pub fn geometry(message: impl Into<String>) -> Self {
        Self::new(SG_INVALID_GEOMETRY, message)
    }
    pub fn cancelled() -> Self {
        Self::new(SG_CANCELLED, "cancelled by the progress callback")
    }
}

pub(crate) type Result<T> = std::result::Result<T, Error>;

thread_local! {
    static LAST_ERROR: RefCell<String> = const { RefCell::new(String::new()) };
    /// How many exported calls are running on this thread (callbacks may re-enter).
    static DEPTH: Cell<u32> = const { Cell::new(0) };
    static PANIC_MESSAGE: RefCell<Option<String>> = const { RefCell::new(None) };
}

static HOOK: Once = Once::new();

/// Installs, once per process, a panic hook that keeps panics inside springgrid's calls off
/// the host's stderr (their message becomes the last error) and passes every other panic to
/// the hook that was there before.
fn install_hook() {
    HOOK.call_once(|| {
        let previous = std::panic::take_hook();
        std::panic::set_hook(Box::new(move |info| {
            let inside = DEPTH.try_with(|d| d.get() > 0).unwrap_or(false);
            if inside {
                let _ = PANIC_MESSAGE.try_with(|m| *m.borrow_mut() = Some(info.to_string()));
            } else {
                previous(info);
            }
        }));
    });
}

/// Marks this thread as inside an exported call while it lives.
#[derive(Debug)]
pub(crate) struct Entered(());

impl Entered {
    pub fn new() -> Self {
        install_hook();
        DEPTH.with(|d| d.set(d.get() + 1));
        Entered(())
    }
}

impl Drop for Entered {
    fn drop(&mut self) {
        DEPTH.with(|d| d.set(d.get().saturating_sub(1)));
    }
}

pub(crate) fn set_last_error(message: &str) {
    LAST_ERROR.with(|e| {
        let mut e = e.borrow_mut();
        e.clear();
        // The message is handed out as a C string: no interior NUL.
        e.extend(message.chars().map(|c| if c == '\0' { ' ' } else { c }));
    });
}

pub(crate) fn with_last_error<T>(f: impl FnOnce(&str) -> T) -> T {
    LAST_ERROR.with(|e| f(&e.borrow()))
}

/// Records a caught panic as the last error.
pub(crate) fn record_panic(payload: Box<dyn Any + Send>) {
    let from_hook = PANIC_MESSAGE.with(|m| m.borrow_mut().take());
    let message = from_hook.unwrap_or_else(|| {
        payload
            .downcast_ref::<&str>()
            .map(|s| (*s).to_owned())
            .or_else(|| payload.downcast_ref::<String>().cloned())
            .unwrap_or_else(|| "unknown panic".to_owned())
    });
    set_last_error(&format!(
        "internal error: springgrid panicked ({message}); this is a bug in springgrid, please report it"
    ));
    drop_payload(payload);
}

/// Drops a caught panic's payload. Its destructor may itself panic (a payload is any type the
/// panicking code chose): that second panic is caught too, and only its own payload is leaked,
/// so nothing unwinds out of the boundary and an ordinary payload leaks nothing.
fn drop_payload(payload: Box<dyn Any + Send>) {
    let dropped = std::panic::catch_unwind(std::panic::AssertUnwindSafe(move || drop(payload)));
    if let Err(second) = dropped {
        std::mem::forget(second);
        // The hook kept the second panic's message: it is not the next call's.
        let _ = PANIC_MESSAGE.try_with(|m| m.borrow_mut().take());
    }
}

/// The status of a caught call; errors and panics become the last error.
pub(crate) fn status_of(caught: std::thread::Result<Result<()>>) -> sg_status {
    match caught {
        Ok(Ok(())) => SG_OK,
        Ok(Err(e)) => {
            set_last_error(&e.message);
            e.status
        }
        Err(payload) => {
            record_panic(payload);
            SG_PANIC
        }
    }
}

/// The panic boundary of every exported function.
///
/// `ffi_boundary!({ body })` runs a body returning `Result<()>` and gives its `sg_status`;
/// `ffi_boundary!(value DEFAULT, { body })` runs a body returning a plain value and gives
/// `DEFAULT` if it panics. Either way a panic never leaves the call, and its message is kept
/// as the last error instead of being printed.
macro_rules! ffi_boundary {
    ($body:block) => {{
        let _entered = $crate::boundary::Entered::new();
        let caught = ::std::panic::catch_unwind(::std::panic::AssertUnwindSafe(
            || -> $crate::boundary::Result<()> { $body },
        ));
        $crate::boundary::status_of(caught)
    }};
    (value $default:expr, $body:block) => {{
        let _entered = $crate::boundary::Entered::new();
        match ::std::panic::catch_unwind(::std::panic::AssertUnwindSafe(|| $body)) {
            Ok(v) => v,
            Err(payload) => {
                $crate::boundary::record_panic(payload);
                $default
            }
        }
    }};
}

pub(crate) use ffi_boundary;
