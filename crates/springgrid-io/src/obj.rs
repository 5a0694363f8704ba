//! Wavefront OBJ: surface meshes, grids, trim polylines (`l`) and anchor points (`v` / `p`)
//! in; grids and planar meshes out.
//!
//! Read: `v x y z [w]` (up to seven numbers, as some exporters append a weight or an RGB
//! colour; only `x y z` are kept), `f` / `fo` with `i`, `i/j`, `i//k` or `i/j/k` corners,
//! `l`, `p`, 1-based and negative (relative) indices, `#` comments, and `\` line
//! continuation. Every other statement of the OBJ specification (`vt`, `vn`, `g`, `o`, `s`,
//! `usemtl`, `mtllib`, free-form curves ...) is skipped; an unknown statement is an error.

use std::borrow::Cow;
use std::io::{self, BufRead, BufReader, BufWriter, Write};
use std::path::Path;

use springgrid_geometry::{Cell, DVec3, Grid};

use crate::error::{IoError, parse_error};
use crate::limits::{Limited, Lines, ReadLimits};
use crate::surface::{SurfaceFile, build_surface};

/// Statements of the OBJ specification that carry nothing springgrid needs.
const IGNORED: &[&str] = &[
    "vt",
    "vn",
    "vp",
    "g",
    "o",
    "s",
    "mg",
    "usemtl",
    "mtllib",
    "usemap",
    "maplib",
    "lod",
    "bevel",
    "c_interp",
    "d_interp",
    "shadow_obj",
    "trace_obj",
    "ctech",
    "stech",
    "cstype",
    "deg",
    "bmat",
    "step",
    "curv",
    "curv2",
    "surf",
    "parm",
    "trim",
    "hole",
    "scrv",
    "sp",
    "end",
    "con",
    "call",
    "csh",
];

/// One `f`, `l` or `p` element: its line and its 0-based vertex indices.
#[derive(Debug)]
struct Element {
    line: usize,
    /// 0-based; a positive file index is checked against the vertex count only once the whole
    /// file is read (OBJ allows forward references), by [`check_range`].
    indices: Vec<u32>,
}

/// The parsed statements of an OBJ file.
#[derive(Debug, Default)]
struct ObjData {
    vertices: Vec<DVec3>,
    /// The line of each vertex, for error messages.
    vertex_lines: Vec<usize>,
    faces: Vec<Element>,
    lines: Vec<Element>,
    points: Vec<Element>,
    /// Triangles the faces split into, plus polyline and point vertices: what the element
    /// cap counts.
    elements: usize,
}

fn parse(text: &str) -> Result<ObjData, IoError> {
    parse_reader(&mut text.as_bytes(), &ReadLimits::DEFAULT)
}

/// Parses OBJ statements from `reader` line by line, refusing at the caps of `limits`.
fn parse_reader(reader: &mut impl BufRead, limits: &ReadLimits) -> Result<ObjData, IoError> {
    let mut data = ObjData::default();
    let mut pending: Option<(usize, String)> = None;
    let mut lines = Lines::new(reader, limits);
    while let Some((number, raw)) = lines.next_line()? {
        let raw = if number == 1 {
            raw.strip_prefix('\u{feff}')
                .unwrap_or(&raw)
                .to_owned()
                .into()
        } else {
            raw
        };
        let content = raw.split('#').next().unwrap_or("").trim_end();
        if let Some(head) = content.strip_suffix('\\') {
            let (_, joined) = pending.get_or_insert_with(|| (number, String::new()));
            if joined.len() + head.len() > ReadLimits::MAX_LINE_BYTES {
                return Err(parse_error(
                    number,
                    format!(
                        "a statement continued with `\\` is longer than {} bytes: this is not a \
                         usable OBJ file (or it is corrupt)",
                        ReadLimits::MAX_LINE_BYTES
                    ),
                ));
            }
            joined.push_str(head);
            joined.push(' ');
            continue;
        }
        let (line, statement) = match pending.take() {
            Some((first, mut joined)) => {
                joined.push_str(content);
                (first, Cow::Owned(joined))
            }
            None => (number, Cow::Borrowed(content)),
        };
        parse_statement(line, &statement, &mut data, limits)?;
    }
    if let Some((first, joined)) = pending {
        parse_statement(first, &joined, &mut data, limits)?;
    }
    Ok(data)
}

fn parse_statement(
    line: usize,
    statement: &str,
    data: &mut ObjData,
    limits: &ReadLimits,
) -> Result<(), IoError> {
    let mut tokens = statement.split_whitespace();
    let Some(keyword) = tokens.next() else {
        return Ok(());
    };
    match keyword {
        "v" => {
            let mut xyz = [0.0; 3];
            let mut count = 0;
            for token in tokens {
                let x: f64 = token.parse().map_err(|_| {
                    parse_error(
                        line,
                        format!(
                            "{} is not a number: write a vertex as `v x y z`",
                            quote(token)
                        ),
                    )
                })?;
                if count < 3 {
                    xyz[count] = x;
                }
                count += 1;
            }
            if !(3..=7).contains(&count) {
                return Err(parse_error(
                    line,
                    format!(
                        "a vertex needs three coordinates `v x y z`, but this one has {count} numbers"
                    ),
                ));
            }
            limits.check("vertices", data.vertices.len() + 1)?;
            data.vertices.push(DVec3::from_array(xyz));
            data.vertex_lines.push(line);
        }
        "f" | "fo" | "l" | "p" => {
            let mut indices = Vec::new();
            for token in tokens {
                indices.push(parse_index(line, token, data.vertices.len())?);
            }
            let (list, least, what) = match keyword {
                "l" => (
                    &mut data.lines,
                    2,
                    "a polyline `l` needs at least two vertices",
                ),
                "p" => (
                    &mut data.points,
                    1,
                    "a point element `p` needs at least one vertex",
                ),
                _ => (&mut data.faces, 3, "a face needs at least three vertices"),
            };
            let fix = match keyword {
                "l" => "give the polyline its points, or remove the line",
                "p" => "name the point's vertex, or remove the line",
                _ => "remove the face or give it all its corners",
            };
            if indices.len() < least {
                return Err(parse_error(
                    line,
                    format!("{what}, but this one has {}: {fix}", indices.len()),
                ));
            }
            // Faces count as the triangles they split into.
            data.elements += indices.len().saturating_sub(least - 1);
            limits.check(
                if least == 3 {
                    "triangles"
                } else {
                    "polyline or point vertices"
                },
                data.elements,
            )?;
            list.push(Element { line, indices });
        }
        k if IGNORED.contains(&k) => {}
        k => {
            return Err(parse_error(
                line,
                format!(
                    "unknown OBJ statement {}: expected `v`, `f`, `l`, `p` or another OBJ keyword \
                     (is this really an OBJ file?)",
                    quote(k)
                ),
            ));
        }
    }
    Ok(())
}

/// The 0-based vertex index of one corner token (`i`, `i/j`, `i//k` or `i/j/k`);
/// `so_far` vertices precede the statement (negative indices count back from there).
fn parse_index(line: usize, token: &str, so_far: usize) -> Result<u32, IoError> {
    let mut parts = token.split('/');
    let first = parts.next().unwrap_or("");
    let bad = || {
        parse_error(
            line,
            format!(
                "{} is not a vertex reference: write `i`, `i/j`, `i//k` or `i/j/k` with integer i",
                quote(token)
            ),
        )
    };
    let index: i64 = first.parse().map_err(|_| bad())?;
    for (k, rest) in parts.enumerate() {
        if k >= 2 || !(rest.is_empty() || rest.parse::<i64>().is_ok()) {
            return Err(bad());
        }
    }
    let resolved = if index > 0 {
        index - 1
    } else if index < 0 {
        let r = so_far as i64 + index;
        if r < 0 {
            return Err(parse_error(
                line,
                format!(
                    "the relative index {index} reaches before the first vertex (only {so_far} vertices precede this line): \
                     negative indices count back from the last `v` above the element"
                ),
            ));
        }
        r
    } else {
        return Err(parse_error(
            line,
            "vertex index 0 does not exist: OBJ indices start at 1 (or count back from -1)",
        ));
    };
    u32::try_from(resolved).map_err(|_| {
        parse_error(
            line,
            format!(
                "vertex index {index} is too large (at most {} vertices are supported): check \
                 the index, which counts from 1",
                u32::MAX
            ),
        )
    })
}

/// Checks every index of `elements` against the final vertex count.
fn check_range(elements: &[Element], vertex_count: usize) -> Result<(), IoError> {
    for e in elements {
        if let Some(&v) = e.indices.iter().find(|&&v| v as usize >= vertex_count) {
            return Err(parse_error(
                e.line,
                format!(
                    "this element names vertex {}, but the file has only {vertex_count} vertices (`v` lines): \
                     check the indices, which count from 1",
                    v as u64 + 1
                ),
            ));
        }
    }
    Ok(())
}

/// `Err` naming the line of the first repeated index in `e`.
fn check_distinct(e: &Element) -> Result<(), IoError> {
    for (k, &v) in e.indices.iter().enumerate() {
        if e.indices[..k].contains(&v) {
            return Err(parse_error(
                e.line,
                format!(
                    "this face names vertex {} twice: remove the face or weld the mesh again",
                    v as u64 + 1
                ),
            ));
        }
    }
    Ok(())
}

/// The position of vertex `v`, or an error at the line that defines it if it is not finite.
fn finite_vertex(data: &ObjData, v: u32) -> Result<DVec3, IoError> {
    let p = data.vertices[v as usize];
    if p.is_finite() {
        Ok(p)
    } else {
        Err(parse_error(
            data.vertex_lines[v as usize],
            "this vertex has a NaN or infinite coordinate: fix or remove it",
        ))
    }
}

/// Reads a surface mesh from OBJ text: faces only (`l` and `p` are ignored), polygons split
/// into fans `(0, k, k+1)`.
pub(crate) fn read_surface_obj(
    reader: &mut impl BufRead,
    limits: &ReadLimits,
) -> Result<SurfaceFile, IoError> {
    let data = parse_reader(reader, limits)?;
    check_range(&data.faces, data.vertices.len())?;
    let mut triangles = Vec::with_capacity(data.faces.len());
    for face in &data.faces {
        check_distinct(face)?;
        let v = &face.indices;
        for k in 1..v.len() - 1 {
            triangles.push([v[0], v[k], v[k + 1]]);
        }
    }
    build_surface(data.vertices, triangles)
}

/// Reads a grid from an OBJ file: every `v` is a node (in file order), every `f` of three or
/// four vertices a cell (`l` and `p` are ignored).
///
/// The grid is not checked beyond what each line says (indices in range, no cell repeating a
/// node, finite nodes); run [`Grid::check_invariants`] for orientation and overlap.
///
/// # Errors
/// [`IoError::Io`], [`IoError::UnsupportedFormat`] unless the extension is `.obj`, and as
/// [`read_grid_from_str`].
pub fn read_grid(path: &Path) -> Result<Grid, IoError> {
    let data = read_obj_file(path)?;
    grid_from(data).map_err(|e| e.in_file(path))
}

/// [`read_grid`] from OBJ text.
///
/// ```
/// use springgrid_geometry::Cell;
/// use springgrid_io::read_grid_from_str;
/// let grid = read_grid_from_str("v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nf 1 2 3 4\n").unwrap();
/// assert_eq!(grid.cells, vec![Cell::Quad([0, 1, 2, 3])]);
/// ```
///
/// # Errors
/// [`IoError::Parse`] naming the line of a malformed statement, an index out of range, a
/// polygon of five or more vertices, a cell repeating a node, or a non-finite node;
/// [`IoError::Empty`] when there is no cell.
pub fn read_grid_from_str(text: &str) -> Result<Grid, IoError> {
    grid_from(parse(text)?)
}

fn grid_from(data: ObjData) -> Result<Grid, IoError> {
    check_range(&data.faces, data.vertices.len())?;
    let mut cells = Vec::with_capacity(data.faces.len());
    for face in &data.faces {
        let v = &face.indices;
        let cell = match *v.as_slice() {
            [a, b, c] => Cell::Tri([a, b, c]),
            [a, b, c, d] => Cell::Quad([a, b, c, d]),
            _ => {
                return Err(parse_error(
                    face.line,
                    format!(
                        "a grid cell has three or four corners, but this face has {}: split it into \
                         triangles or quadrilaterals",
                        v.len()
                    ),
                ));
            }
        };
        check_distinct(face)?;
        cells.push(cell);
    }
    if cells.is_empty() {
        return Err(IoError::Empty {
            path: None,
            what: "cells",
        });
    }
    for v in 0..data.vertices.len() {
        finite_vertex(&data, v as u32)?;
    }
    Ok(Grid {
        nodes: data.vertices,
        cells,
    })
}

/// Reads the polylines (`l` elements) of an OBJ file, each as its points in order, model
/// units; faces and points are ignored. Each polyline has at least two points.
///
/// # Errors
/// [`IoError::Io`], [`IoError::UnsupportedFormat`] unless the extension is `.obj`, and as
/// [`read_polylines_obj_from_str`].
pub fn read_polylines_obj(path: &Path) -> Result<Vec<Vec<DVec3>>, IoError> {
    let data = read_obj_file(path)?;
    polylines_from(data).map_err(|e| e.in_file(path))
}

/// [`read_polylines_obj`] from OBJ text.
///
/// ```
/// use springgrid_geometry::DVec3;
/// use springgrid_io::read_polylines_obj_from_str;
/// let lines = read_polylines_obj_from_str("v 0 0 0\nv 1 0 0\nv 2 1 0\nl 1 2 3\n").unwrap();
/// assert_eq!(lines, vec![vec![DVec3::ZERO, DVec3::X, DVec3::new(2.0, 1.0, 0.0)]]);
/// ```
///
/// # Errors
/// [`IoError::Parse`] naming the line of a malformed statement, an index out of range, an
/// `l` with fewer than two vertices, or a non-finite point; [`IoError::Empty`] with no `l`.
pub fn read_polylines_obj_from_str(text: &str) -> Result<Vec<Vec<DVec3>>, IoError> {
    polylines_from(parse(text)?)
}

fn polylines_from(data: ObjData) -> Result<Vec<Vec<DVec3>>, IoError> {
    check_range(&data.lines, data.vertices.len())?;
    if data.lines.is_empty() {
        return Err(IoError::Empty {
            path: None,
            what: "polylines",
        });
    }
    data.lines
        .iter()
        .map(|l| l.indices.iter().map(|&v| finite_vertex(&data, v)).collect())
        .collect()
}

/// Reads points from an OBJ file, model units: the vertices named by its `p` elements, in
/// order, if it has any; otherwise every `v`, in order.
///
/// # Errors
/// [`IoError::Io`], [`IoError::UnsupportedFormat`] unless the extension is `.obj`, and as
/// [`read_points_obj_from_str`].
pub fn read_points_obj(path: &Path) -> Result<Vec<DVec3>, IoError> {
    let data = read_obj_file(path)?;
    points_from(data).map_err(|e| e.in_file(path))
}

/// [`read_points_obj`] from OBJ text.
///
/// # Errors
/// [`IoError::Parse`] naming the line of a malformed statement, an index out of range or a
/// non-finite point; [`IoError::Empty`] with no vertex.
pub fn read_points_obj_from_str(text: &str) -> Result<Vec<DVec3>, IoError> {
    points_from(parse(text)?)
}

fn points_from(data: ObjData) -> Result<Vec<DVec3>, IoError> {
    check_range(&data.points, data.vertices.len())?;
    let points: Vec<DVec3> = if data.points.is_empty() {
        (0..data.vertices.len() as u32)
            .map(|v| finite_vertex(&data, v))
            .collect::<Result<_, _>>()?
    } else {
        data.points
            .iter()
            .flat_map(|p| &p.indices)
            .map(|&v| finite_vertex(&data, v))
            .collect::<Result<_, _>>()?
    };
    if points.is_empty() {
        return Err(IoError::Empty {
            path: None,
            what: "points",
        });
    }
    Ok(points)
}

/// The parsed statements of the OBJ file at `path`, streamed within the default limits.
fn read_obj_file(path: &Path) -> Result<ObjData, IoError> {
    let extension = path
        .extension()
        .map(|e| e.to_string_lossy().into_owned())
        .unwrap_or_default();
    if path.is_dir() {
        return Err(IoError::IsDirectory {
            path: path.to_path_buf(),
        });
    }
    if !extension.eq_ignore_ascii_case("obj") {
        return Err(IoError::UnsupportedFormat { extension });
    }
    let limits = ReadLimits::DEFAULT;
    let file = std::fs::File::open(path).map_err(|source| IoError::Io {
        path: path.to_path_buf(),
        source,
    })?;
    let mut reader = BufReader::new(Limited::new(file, limits.max_bytes));
    parse_reader(&mut reader, &limits).map_err(|e| e.in_file(path))
}

/// Writes `grid` as OBJ: a header comment, one `v x y z` per node (shortest round-trip
/// formatting, so reading the file back with [`read_grid`] gives bit-identical coordinates),
/// then one `f` per cell with 1-based indices in the cell's own (counter-clockwise) order.
///
/// Buffered internally; `w` is flushed at the end.
///
/// # Errors
/// `io::ErrorKind::InvalidInput`, before anything is written, if a cell names a node that
/// does not exist; otherwise any error of `w`.
pub fn write_grid_obj(grid: &Grid, w: &mut impl Write) -> io::Result<()> {
    let node_count = grid.nodes.len();
    if let Some(c) = grid
        .cells
        .iter()
        .position(|c| c.nodes().iter().any(|&v| v as usize >= node_count))
    {
        return Err(io::Error::new(
            io::ErrorKind::InvalidInput,
            format!("cell {c} names a node beyond the {node_count} nodes of the grid"),
        ));
    }
    let triangles = grid
        .cells
        .iter()
        .filter(|c| matches!(c, Cell::Tri(_)))
        .count();
    let mut out = BufWriter::new(w);
    writeln!(
        out,
        "# springgrid grid: {node_count} nodes, {} cells ({triangles} triangles, {} quadrilaterals)",
        grid.cells.len(),
        grid.cells.len() - triangles
    )?;
    writeln!(
        out,
        "# v: node positions in model units; f: cells, 1-based, counter-clockwise"
    )?;
    write_vertices(&mut out, &grid.nodes)?;
    for cell in &grid.cells {
        out.write_all(b"f")?;
        for &v in cell.nodes() {
            write!(out, " {}", v as u64 + 1)?;
        }
        out.write_all(b"\n")?;
    }
    out.flush()
}

/// Writes a triangle mesh as OBJ: a header comment, one `v x y z` per position (shortest
/// round-trip formatting), one `f a b c` per triangle, 1-based. For the `flatten` command,
/// pass the surface's triangles with the parameter-plane positions at `z = 0`.
///
/// Buffered internally; `w` is flushed at the end.
///
/// # Errors
/// `io::ErrorKind::InvalidInput`, before anything is written, if a triangle names a position
/// that does not exist; otherwise any error of `w`.
pub fn write_mesh_obj(
    positions: &[DVec3],
    triangles: &[[u32; 3]],
    w: &mut impl Write,
) -> io::Result<()> {
    if let Some(t) = triangles
        .iter()
        .position(|t| t.iter().any(|&v| v as usize >= positions.len()))
    {
        return Err(io::Error::new(
            io::ErrorKind::InvalidInput,
            format!(
                "triangle {t} names a vertex beyond the {} positions",
                positions.len()
            ),
        ));
    }
    let mut out = BufWriter::new(w);
    writeln!(
        out,
        "# springgrid mesh: {} vertices, {} triangles",
        positions.len(),
        triangles.len()
    )?;
    write_vertices(&mut out, positions)?;
    for t in triangles {
        writeln!(
            out,
            "f {} {} {}",
            t[0] as u64 + 1,
            t[1] as u64 + 1,
            t[2] as u64 + 1
        )?;
    }
    out.flush()
}

fn write_vertices(out: &mut impl Write, points: &[DVec3]) -> io::Result<()> {
    for p in points {
        // `{:?}` is the shortest representation that parses back to the same f64.
        writeln!(out, "v {:?} {:?} {:?}", p.x, p.y, p.z)?;
    }
    Ok(())
}

/// A token for an error message: quoted, escaped, and cut short if long.
fn quote(token: &str) -> String {
    let short: String = token.chars().take(24).collect();
    let ellipsis = if short.len() < token.len() { "..." } else { "" };
    format!("`{}{ellipsis}`", short.escape_debug())
}

#[cfg(test)]
mod tests;
