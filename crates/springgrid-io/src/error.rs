//! What can go wrong reading a file, and how to fix it.

use std::fmt;
use std::path::{Path, PathBuf};

use springgrid_geometry::SurfaceError;

/// Why a file could not be read. Every variant is a problem with the input (or the file
/// system); none is springgrid's own fault.
///
/// Messages name the file where one is known (readers given a path fill it in; the
/// `*_from_str` / `*_from_bytes` readers leave it `None`), the line (1-based) or byte offset,
/// what is wrong, and how to fix it.
#[derive(Debug)]
pub enum IoError {
    /// The file could not be opened or read.
    Io {
        /// The file.
        path: PathBuf,
        /// What the operating system said.
        source: std::io::Error,
    },
    /// A line of a text file (OBJ, ASCII PLY, ASCII STL) is malformed.
    Parse {
        /// The file, when read from a path.
        path: Option<PathBuf>,
        /// 1-based line number; for a statement continued with `\`, its first line.
        line: usize,
        /// What is wrong and how to fix it.
        message: String,
    },
    /// The data of a binary file (binary PLY or STL) is malformed or truncated.
    Binary {
        /// The file, when read from a path.
        path: Option<PathBuf>,
        /// Byte offset from the start of the file.
        offset: u64,
        /// What is wrong and how to fix it.
        message: String,
    },
    /// The input passes a cap of [`crate::ReadLimits`] (bytes or elements); nothing more of it
    /// was read.
    TooLarge {
        /// The file, when read from a path.
        path: Option<PathBuf>,
        /// The size met, the cap, and how to raise it.
        message: String,
    },
    /// The path names a directory, not a file.
    IsDirectory {
        /// The directory.
        path: PathBuf,
    },
    /// The file's extension names no format this reader knows.
    UnsupportedFormat {
        /// The extension, without the dot (empty when the file has none).
        extension: String,
    },
    /// The file parsed, but its triangles are not a surface springgrid can work on
    /// (non-manifold, NaN coordinates, several pieces, closed, ...).
    ///
    /// Vertex numbers count from 0 in the file's vertex order (for STL, in the order the
    /// welded vertices first appear); triangle numbers count the triangles after polygons are
    /// split into fans, from 0.
    Surface(SurfaceError),
    /// The file holds none of what was asked for (no faces, cells, polylines or points).
    Empty {
        /// The file, when read from a path.
        path: Option<PathBuf>,
        /// What was missing: `"faces"`, `"cells"`, `"polylines"` or `"points"`.
        what: &'static str,
    },
}

impl IoError {
    /// The file the error is about, when known.
    pub fn path(&self) -> Option<&Path> {
        match self {
            Self::Io { path, .. } | Self::IsDirectory { path } => Some(path),
            Self::Parse { path, .. }
            | Self::Binary { path, .. }
            | Self::Empty { path, .. }
            | Self::TooLarge { path, .. } => path.as_deref(),
            Self::UnsupportedFormat { .. } | Self::Surface(_) => None,
        }
    }

    /// The same error, naming `file` where it can.
    pub(crate) fn in_file(mut self, file: &Path) -> Self {
        match &mut self {
            Self::Parse { path, .. }
            | Self::Binary { path, .. }
            | Self::Empty { path, .. }
            | Self::TooLarge { path, .. } => {
                *path = Some(file.to_path_buf());
            }
            Self::Io { path, .. } if path.as_os_str().is_empty() => *path = file.to_path_buf(),
            Self::Io { .. }
            | Self::IsDirectory { .. }
            | Self::UnsupportedFormat { .. }
            | Self::Surface(_) => {}
        }
        self
    }
}

/// A [`IoError::Parse`] without a path.
pub(crate) fn parse_error(line: usize, message: impl Into<String>) -> IoError {
    IoError::Parse {
        path: None,
        line,
        message: message.into(),
    }
}

/// A [`IoError::Binary`] without a path.
pub(crate) fn binary_error(offset: u64, message: impl Into<String>) -> IoError {
    IoError::Binary {
        path: None,
        offset,
        message: message.into(),
    }
}

struct InFile<'a>(&'a Option<PathBuf>);

impl fmt::Display for InFile<'_> {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self.0 {
            Some(path) => write!(f, "{}: ", path.display()),
            None => Ok(()),
        }
    }
}

impl fmt::Display for IoError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Self::Io { path, source } if path.as_os_str().is_empty() => {
                write!(f, "cannot read the input ({source})")
            }
            Self::Io { path, source } => {
                write!(
                    f,
                    "{}: cannot read the file ({source}): check the path and its permissions",
                    path.display()
                )
            }
            Self::Parse {
                path,
                line,
                message,
            } => write!(f, "{}line {line}: {message}", InFile(path)),
            Self::Binary {
                path,
                offset,
                message,
            } => write!(f, "{}byte {offset}: {message}", InFile(path)),
            Self::TooLarge { path, message } => write!(f, "{}{message}", InFile(path)),
            Self::IsDirectory { path } => write!(
                f,
                "{} is a directory, not a mesh file: give the path of an .obj, .ply or .stl file",
                path.display()
            ),
            Self::UnsupportedFormat { extension } if extension.is_empty() => write!(
                f,
                "the file has no extension, so its format is unknown: name it .obj, .ply or .stl"
            ),
            Self::UnsupportedFormat { extension } => write!(
                f,
                "`.{extension}` files are not supported: export the surface as OBJ (.obj), PLY (.ply) or STL (.stl)"
            ),
            Self::Surface(e) => write!(f, "the mesh is not a usable surface: {e}"),
            Self::Empty { path, what } => {
                let fix = match *what {
                    "faces" => {
                        "export the surface as a triangle or polygon mesh, not as points or curves"
                    }
                    "cells" => "give a file with `f` lines of three or four vertices",
                    "polylines" => "give a file with `l` lines (OBJ polylines)",
                    _ => "give a file with `v` lines",
                };
                write!(f, "{}the file has no {what}: {fix}", InFile(path))
            }
        }
    }
}

impl std::error::Error for IoError {
    fn source(&self) -> Option<&(dyn std::error::Error + 'static)> {
        match self {
            Self::Io { source, .. } => Some(source),
            Self::Surface(e) => Some(e),
            _ => None,
        }
    }
}

impl From<SurfaceError> for IoError {
    fn from(e: SurfaceError) -> Self {
        Self::Surface(e)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn messages_name_file_and_line() {
        let e = parse_error(7, "`x` is not a number").in_file(Path::new("roof.obj"));
        assert_eq!(e.to_string(), "roof.obj: line 7: `x` is not a number");
        assert_eq!(e.path(), Some(Path::new("roof.obj")));
        let e = binary_error(84, "truncated");
        assert_eq!(e.to_string(), "byte 84: truncated");
        let e = IoError::UnsupportedFormat {
            extension: "dxf".into(),
        };
        assert!(e.to_string().contains(".dxf") && e.to_string().contains("OBJ"));
        let e = IoError::Surface(SurfaceError::NoBoundary);
        assert!(e.to_string().contains("closed"));
        assert!(std::error::Error::source(&e).is_some());
        let e = IoError::Empty {
            path: None,
            what: "faces",
        };
        assert!(e.to_string().starts_with("the file has no faces"));
    }
}
