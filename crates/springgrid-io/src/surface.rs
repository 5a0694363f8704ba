//! Reading the architect's surface mesh from OBJ, PLY or STL, picked by the file extension.

use std::io::{BufReader, Read};
use std::path::Path;

use springgrid_geometry::{DVec3, SurfaceError, SurfaceMesh};

use crate::error::IoError;
use crate::limits::{Limited, ReadLimits};
use crate::{obj, ply, stl};

/// A surface mesh as read from a file, with what the reader changed.
#[derive(Debug, Clone)]
pub struct SurfaceFile {
    /// The validated surface.
    pub mesh: SurfaceMesh,
    /// Vertices no face uses, dropped (LSCM cannot place them).
    pub unused_vertices: usize,
}

/// The surface mesh formats [`read_surface`] knows.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum MeshFormat {
    /// Wavefront OBJ (`.obj`), text.
    Obj,
    /// Stanford PLY (`.ply`): ASCII, binary little-endian or binary big-endian.
    Ply,
    /// STL (`.stl`): ASCII or binary; coincident corners are welded.
    Stl,
}

impl MeshFormat {
    /// The format named by `path`'s extension (case-insensitive: `.obj`, `.ply`, `.stl`).
    ///
    /// # Errors
    /// [`IoError::UnsupportedFormat`] for any other extension, or none.
    pub fn from_path(path: &Path) -> Result<Self, IoError> {
        let extension = path
            .extension()
            .map(|e| e.to_string_lossy().into_owned())
            .unwrap_or_default();
        match extension.to_ascii_lowercase().as_str() {
            "obj" => Ok(Self::Obj),
            "ply" => Ok(Self::Ply),
            "stl" => Ok(Self::Stl),
            _ => Err(IoError::UnsupportedFormat { extension }),
        }
    }
}

/// Reads and validates a surface mesh from `path`, in the format its extension names.
///
/// Polygons are split into triangle fans; vertices no face uses are dropped (LSCM cannot
/// place them), keeping the others in file order; STL corners are welded (see
/// [`MeshFormat::Stl`] and [`crate::weld_points`]). Positions are in the file's model units.
///
/// # Errors
/// [`IoError::Io`] if the file cannot be read, [`IoError::UnsupportedFormat`] for an unknown
/// extension, [`IoError::Parse`] / [`IoError::Binary`] for malformed content (naming the file
/// and the line or byte), [`IoError::Empty`] with no faces, and [`IoError::Surface`] when the
/// triangles are not a valid surface ([`SurfaceMesh::new`]).
///
/// # Runtime
/// Linear in the file size, plus `O(F log F)` validation.
pub fn read_surface(path: &Path) -> Result<SurfaceMesh, IoError> {
    read_surface_file(path, &ReadLimits::DEFAULT).map(|f| f.mesh)
}

/// [`read_surface`] within `limits`, also saying how many unused vertices were dropped.
///
/// The file is streamed: a file longer than [`ReadLimits::max_bytes`] is refused before it is
/// read, and one that declares or holds more than [`ReadLimits::max_elements`] vertices or
/// triangles as soon as the count passes the cap.
///
/// # Errors
/// As [`read_surface`], plus [`IoError::IsDirectory`] for a directory and
/// [`IoError::TooLarge`] past a cap.
pub fn read_surface_file(path: &Path, limits: &ReadLimits) -> Result<SurfaceFile, IoError> {
    if path.is_dir() {
        return Err(IoError::IsDirectory {
            path: path.to_path_buf(),
        });
    }
    let format = MeshFormat::from_path(path)?;
    let file = std::fs::File::open(path).map_err(|source| IoError::Io {
        path: path.to_path_buf(),
        source,
    })?;
    if let Ok(meta) = file.metadata()
        && meta.is_file()
        && meta.len() > limits.max_bytes
    {
        return Err(limits.too_many_bytes(Some(meta.len())).in_file(path));
    }
    read_surface_from_reader(file, format, limits).map_err(|e| e.in_file(path))
}

/// [`read_surface_file`] from any reader (a pipe, a socket, an archive member): streamed, in
/// memory bounded by `limits`, whatever the reader gives.
///
/// # Errors
/// As [`read_surface_file`], with no path in the messages.
pub fn read_surface_from_reader(
    reader: impl Read,
    format: MeshFormat,
    limits: &ReadLimits,
) -> Result<SurfaceFile, IoError> {
    let mut r = BufReader::with_capacity(1 << 16, Limited::new(reader, limits.max_bytes));
    match format {
        MeshFormat::Obj => obj::read_surface_obj(&mut r, limits),
        MeshFormat::Ply => ply::read_surface_ply_from(&mut r, limits),
        MeshFormat::Stl => stl::read_surface_stl_from(&mut r, limits),
    }
}

/// [`read_surface`] from the bytes of a file.
///
/// # Errors
/// As [`read_surface`], without [`IoError::Io`] and with no path in the messages.
pub fn read_surface_from_bytes(bytes: &[u8], format: MeshFormat) -> Result<SurfaceMesh, IoError> {
    read_surface_from_reader(bytes, format, &ReadLimits::DEFAULT).map(|f| f.mesh)
}

/// [`read_surface`] from the text of a file (OBJ, ASCII PLY or ASCII STL).
///
/// ```
/// use springgrid_io::{MeshFormat, read_surface_from_str};
/// let mesh = read_surface_from_str("v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nf 1 2 3 4\n", MeshFormat::Obj).unwrap();
/// assert_eq!(mesh.triangles(), &[[0, 1, 2], [0, 2, 3]]);
/// ```
///
/// # Errors
/// As [`read_surface_from_bytes`].
pub fn read_surface_from_str(text: &str, format: MeshFormat) -> Result<SurfaceMesh, IoError> {
    read_surface_from_bytes(text.as_bytes(), format)
}

/// Drops unused vertices, validates, and reports vertex numbers in the caller's numbering.
pub(crate) fn build_surface(
    positions: Vec<DVec3>,
    triangles: Vec<[u32; 3]>,
) -> Result<SurfaceFile, IoError> {
    if triangles.is_empty() {
        return Err(IoError::Empty {
            path: None,
            what: "faces",
        });
    }
    let mut used = vec![false; positions.len()];
    for t in &triangles {
        for &v in t {
            if let Some(u) = used.get_mut(v as usize) {
                *u = true;
            }
        }
    }
    let unused_vertices = used.iter().filter(|&&u| !u).count();
    if unused_vertices == 0 {
        return SurfaceMesh::new(positions, triangles)
            .map(|mesh| SurfaceFile {
                mesh,
                unused_vertices,
            })
            .map_err(IoError::Surface);
    }
    let mut new_index = vec![u32::MAX; positions.len()];
    let mut kept = Vec::new();
    let mut compact = Vec::new();
    for (i, p) in positions.iter().enumerate() {
        if used[i] {
            new_index[i] = kept.len() as u32;
            kept.push(i as u32);
            compact.push(*p);
        }
    }
    let triangles = triangles
        .iter()
        .map(|t| t.map(|v| new_index.get(v as usize).copied().unwrap_or(v)))
        .collect();
    SurfaceMesh::new(compact, triangles)
        .map(|mesh| SurfaceFile {
            mesh,
            unused_vertices,
        })
        .map_err(|e| IoError::Surface(renumber(e, &kept)))
}

/// `e` with its vertex numbers mapped back through `kept` (new index -> original index).
fn renumber(e: SurfaceError, kept: &[u32]) -> SurfaceError {
    let old = |v: u32| kept.get(v as usize).copied().unwrap_or(v);
    match e {
        SurfaceError::NonFiniteCoordinate { vertex } => SurfaceError::NonFiniteCoordinate {
            vertex: old(vertex as u32) as usize,
        },
        SurfaceError::IndexOutOfRange {
            triangle, vertex, ..
        } => SurfaceError::IndexOutOfRange {
            triangle,
            vertex,
            vertex_count: kept.len(),
        },
        SurfaceError::NonManifoldEdge { a, b, triangles } => SurfaceError::NonManifoldEdge {
            a: old(a),
            b: old(b),
            triangles,
        },
        SurfaceError::InconsistentOrientation { a, b } => SurfaceError::InconsistentOrientation {
            a: old(a),
            b: old(b),
        },
        SurfaceError::NonManifoldVertex { vertex } => SurfaceError::NonManifoldVertex {
            vertex: old(vertex),
        },
        other => other,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn format_from_extension() {
        assert_eq!(
            MeshFormat::from_path(Path::new("a/roof.OBJ")).unwrap(),
            MeshFormat::Obj
        );
        assert_eq!(
            MeshFormat::from_path(Path::new("roof.ply")).unwrap(),
            MeshFormat::Ply
        );
        assert_eq!(
            MeshFormat::from_path(Path::new("roof.Stl")).unwrap(),
            MeshFormat::Stl
        );
        assert!(matches!(
            MeshFormat::from_path(Path::new("roof.dxf")),
            Err(IoError::UnsupportedFormat { extension }) if extension == "dxf"
        ));
        assert!(matches!(
            MeshFormat::from_path(Path::new("roof")),
            Err(IoError::UnsupportedFormat { extension }) if extension.is_empty()
        ));
    }

    #[test]
    fn missing_file_names_the_path() {
        let e = read_surface(Path::new("/nonexistent/springgrid/roof.obj")).unwrap_err();
        assert!(matches!(e, IoError::Io { .. }));
        assert!(
            e.to_string().contains("/nonexistent/springgrid/roof.obj"),
            "{e}"
        );
    }

    #[test]
    fn a_directory_is_named_as_one() {
        let dir = std::env::temp_dir();
        for e in [
            read_surface(&dir).unwrap_err(),
            crate::read_grid(&dir).unwrap_err(),
            crate::read_polylines_obj(&dir).unwrap_err(),
        ] {
            assert!(matches!(e, IoError::IsDirectory { .. }), "{e:?}");
            assert!(e.to_string().contains("is a directory"), "{e}");
        }
    }

    #[test]
    fn a_file_above_the_byte_cap_is_refused_before_reading() {
        let path = std::env::temp_dir().join(format!("sg-io-cap-{}.obj", std::process::id()));
        std::fs::write(&path, "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n").unwrap();
        let e = read_surface_file(&path, &ReadLimits::DEFAULT.with_max_bytes(10)).unwrap_err();
        assert!(e.to_string().contains("cap of 1 MB (1 MB)"), "{e}");
        assert_eq!(e.path(), Some(path.as_path()));
        assert!(read_surface_file(&path, &ReadLimits::DEFAULT).is_ok());
        let _ = std::fs::remove_file(&path);
    }

    #[test]
    fn unused_vertices_are_dropped_and_errors_keep_file_numbers() {
        // Vertex 0 is a stray point; the triangle uses 1, 2, 3.
        let p = vec![DVec3::splat(9.0), DVec3::ZERO, DVec3::X, DVec3::Y];
        let file = build_surface(p.clone(), vec![[1, 2, 3]]).unwrap();
        assert_eq!(file.unused_vertices, 1);
        let mesh = file.mesh;
        assert_eq!(mesh.positions(), &p[1..]);
        assert_eq!(mesh.triangles(), &[[0, 1, 2]]);
        let mut bad = p;
        bad[2].x = f64::NAN;
        let e = build_surface(bad, vec![[1, 2, 3]]).unwrap_err();
        assert!(
            matches!(
                e,
                IoError::Surface(SurfaceError::NonFiniteCoordinate { vertex: 2 })
            ),
            "{e}"
        );
    }
}
