//! Caps on what a reader takes in, checked while it reads: bytes, elements (vertices, faces,
//! triangles, polylines, points) and the length of one text line. A file, a pipe or an endless
//! stream (`/dev/zero`, `std::io::repeat`) is read in bounded memory and refused at the first
//! cap it passes, with the cap named and how to raise it.

use std::borrow::Cow;
use std::fmt;
use std::io::{self, BufRead, Read};
use std::path::PathBuf;

use crate::error::IoError;

/// How much a reader takes in before refusing the input.
///
/// ```
/// use springgrid_io::{MeshFormat, ReadLimits, read_surface_from_reader};
/// // An endless stream of NUL bytes (`/dev/zero`) is refused at the line cap, at once.
/// let e = read_surface_from_reader(std::io::repeat(0), MeshFormat::Obj, &ReadLimits::DEFAULT)
///     .unwrap_err();
/// assert!(e.to_string().contains("longer than"), "{e}");
/// ```
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct ReadLimits {
    /// The most bytes read from one input. Default: [`ReadLimits::DEFAULT_MAX_BYTES`].
    pub max_bytes: u64,
    /// The most vertices, and separately the most triangles (polygons counted after their
    /// split into fans), polylines or points, one input may hold; a declared count above it
    /// (PLY header, binary STL) is refused before anything is read for it.
    /// Default: [`ReadLimits::DEFAULT_MAX_ELEMENTS`].
    pub max_elements: usize,
}

impl ReadLimits {
    /// Default [`ReadLimits::max_bytes`]: 4 GiB (an ASCII STL of ten million triangles is
    /// about 2.5 GB).
    pub const DEFAULT_MAX_BYTES: u64 = 4 << 30;
    /// Default [`ReadLimits::max_elements`]: ten million, about 1 GB of memory while reading
    /// (2 s for an OBJ, release build) and far more surface than a grid of a million nodes
    /// (the pipeline's default cap) needs.
    pub const DEFAULT_MAX_ELEMENTS: usize = 10_000_000;
    /// The longest text line (an OBJ statement with its `\` continuations, a PLY header
    /// line), bytes: 1 MiB, room for a polygon of about 100,000 corners.
    pub const MAX_LINE_BYTES: usize = 1 << 20;

    /// All defaults.
    pub const DEFAULT: Self = Self {
        max_bytes: Self::DEFAULT_MAX_BYTES,
        max_elements: Self::DEFAULT_MAX_ELEMENTS,
    };

    /// Sets the byte cap.
    pub const fn with_max_bytes(mut self, n: u64) -> Self {
        self.max_bytes = n;
        self
    }

    /// Sets the element cap.
    pub const fn with_max_elements(mut self, n: usize) -> Self {
        self.max_elements = n;
        self
    }

    /// The error for `count` elements of kind `what` (`"vertices"`, `"triangles"` ...) above
    /// the cap; `declared` when a header announced them.
    pub(crate) fn too_many(&self, what: &str, count: u64, declared: bool) -> IoError {
        let cap = self.max_elements;
        let how = if declared {
            format!("declares {count} {what}, above the cap of {cap} per file")
        } else {
            format!("holds more {what} than the cap of {cap} per file")
        };
        IoError::TooLarge {
            path: None,
            message: format!(
                "the file {how}: simplify the mesh (a surface of a few hundred thousand \
                 triangles is plenty), or raise the cap with ReadLimits::max_elements \
                 (--max-input-elements on the command line)"
            ),
        }
    }

    /// The error for an input longer than [`ReadLimits::max_bytes`].
    pub(crate) fn too_many_bytes(&self, size: Option<u64>) -> IoError {
        let size = size.map_or_else(String::new, |s| format!(" ({} MB)", s.div_ceil(1 << 20)));
        IoError::TooLarge {
            path: None,
            message: format!(
                "the input is longer than the cap of {} MB{size}: simplify the mesh, or raise \
                 the cap with ReadLimits::max_bytes (--max-input-mb on the command line)",
                self.max_bytes.div_ceil(1 << 20)
            ),
        }
    }

    /// `Err` when `count` passes the element cap.
    pub(crate) fn check(&self, what: &str, count: usize) -> Result<(), IoError> {
        if count > self.max_elements {
            Err(self.too_many(what, count as u64, false))
        } else {
            Ok(())
        }
    }
}

impl Default for ReadLimits {
    fn default() -> Self {
        Self::DEFAULT
    }
}

/// The marker inside the `io::Error` a [`Limited`] reader returns past its cap.
#[derive(Debug)]
struct CapExceeded;

impl fmt::Display for CapExceeded {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str("input byte cap exceeded")
    }
}

impl std::error::Error for CapExceeded {}

/// A reader that fails, with [`CapExceeded`], once more than its cap of bytes is asked for
/// and the input has more.
#[derive(Debug)]
pub(crate) struct Limited<R> {
    inner: R,
    left: u64,
}

impl<R: Read> Limited<R> {
    pub(crate) fn new(inner: R, max_bytes: u64) -> Self {
        Self {
            inner,
            left: max_bytes,
        }
    }
}

impl<R: Read> Read for Limited<R> {
    fn read(&mut self, buf: &mut [u8]) -> io::Result<usize> {
        if buf.is_empty() {
            return Ok(0);
        }
        if self.left == 0 {
            let mut probe = [0u8; 1];
            return match self.inner.read(&mut probe)? {
                0 => Ok(0),
                _ => Err(io::Error::other(CapExceeded)),
            };
        }
        let n = buf
            .len()
            .min(usize::try_from(self.left).unwrap_or(usize::MAX));
        let k = self.inner.read(&mut buf[..n])?;
        self.left -= k as u64;
        Ok(k)
    }
}

/// An `io::Error` met while reading, as an [`IoError`]: the byte cap as
/// [`IoError::TooLarge`], anything else as [`IoError::Io`] (its path filled in later).
pub(crate) fn from_io(e: io::Error, limits: &ReadLimits) -> IoError {
    if e.get_ref().is_some_and(|i| i.is::<CapExceeded>()) {
        limits.too_many_bytes(None)
    } else {
        IoError::Io {
            path: PathBuf::new(),
            source: e,
        }
    }
}

/// Text lines of at most [`ReadLimits::MAX_LINE_BYTES`], read one at a time, with their
/// 1-based numbers and the byte offset after the last one.
pub(crate) struct Lines<'a, R> {
    reader: &'a mut R,
    buf: Vec<u8>,
    /// The number of the last line returned.
    pub(crate) number: usize,
    /// Bytes consumed so far.
    pub(crate) offset: u64,
    limits: ReadLimits,
}

impl<'a, R: BufRead> Lines<'a, R> {
    pub(crate) fn new(reader: &'a mut R, limits: &ReadLimits) -> Self {
        Self {
            reader,
            buf: Vec::new(),
            number: 0,
            offset: 0,
            limits: *limits,
        }
    }

    /// The next line's number and text without its `\n` or `\r\n`, or `None` at the end of
    /// the input.
    pub(crate) fn next_line(&mut self) -> Result<Option<(usize, Cow<'_, str>)>, IoError> {
        self.buf.clear();
        let mut any = false;
        loop {
            let available = self
                .reader
                .fill_buf()
                .map_err(|e| from_io(e, &self.limits))?;
            if available.is_empty() {
                break;
            }
            any = true;
            let (take, done) = match available.iter().position(|&b| b == b'\n') {
                Some(k) => (k + 1, true),
                None => (available.len(), false),
            };
            let room = ReadLimits::MAX_LINE_BYTES + 2 - self.buf.len();
            self.buf.extend_from_slice(&available[..take.min(room)]);
            self.reader.consume(take);
            self.offset += take as u64;
            if self.buf.len() > ReadLimits::MAX_LINE_BYTES + 1 {
                return Err(crate::error::parse_error(
                    self.number + 1,
                    format!(
                        "the line is longer than {} bytes: this is not a text mesh file (or the \
                         file is corrupt)",
                        ReadLimits::MAX_LINE_BYTES
                    ),
                ));
            }
            if done {
                break;
            }
        }
        if !any {
            return Ok(None);
        }
        self.number += 1;
        if self.buf.last() == Some(&b'\n') {
            self.buf.pop();
        }
        if self.buf.last() == Some(&b'\r') {
            self.buf.pop();
        }
        Ok(Some((self.number, String::from_utf8_lossy(&self.buf))))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn limited_refuses_past_the_cap_only_if_there_is_more() {
        let mut exact = Limited::new(&b"abcd"[..], 4);
        let mut out = Vec::new();
        assert_eq!(exact.read_to_end(&mut out).unwrap(), 4);
        let mut over = Limited::new(&b"abcde"[..], 4);
        let e = over.read_to_end(&mut Vec::new()).unwrap_err();
        assert!(matches!(
            from_io(e, &ReadLimits::DEFAULT),
            IoError::TooLarge { .. }
        ));
    }

    #[test]
    fn lines_split_and_cap() {
        let mut r = &b"a\r\nb\n\nc"[..];
        let mut lines = Lines::new(&mut r, &ReadLimits::DEFAULT);
        let mut got = Vec::new();
        while let Some((_, l)) = lines.next_line().unwrap() {
            got.push(l.into_owned());
        }
        assert_eq!(got, ["a", "b", "", "c"]);
        assert_eq!(lines.number, 4);
        let mut zeros = std::io::BufReader::new(std::io::repeat(0));
        let mut lines = Lines::new(&mut zeros, &ReadLimits::DEFAULT);
        let e = lines.next_line().unwrap_err();
        assert!(e.to_string().contains("longer than"), "{e}");
    }
}
