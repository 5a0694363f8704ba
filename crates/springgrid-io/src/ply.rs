//! Stanford PLY surface meshes: ASCII, binary little-endian and binary big-endian.
//!
//! The `vertex` element must have scalar `x`, `y`, `z` properties (any numeric type); the
//! `face` element a list property `vertex_indices` (or `vertex_index`, or its only list).
//! Other properties and elements are read past and ignored; polygons are split into fans.

use std::io::BufRead;

use springgrid_geometry::DVec3;
#[cfg(test)]
use springgrid_geometry::SurfaceMesh;

use crate::error::{IoError, binary_error, parse_error};
use crate::limits::{Lines, ReadLimits, from_io};
use crate::surface::{SurfaceFile, build_surface};

#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Encoding {
    Ascii,
    LittleEndian,
    BigEndian,
}

#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Scalar {
    I8,
    U8,
    I16,
    U16,
    I32,
    U32,
    F32,
    F64,
}

impl Scalar {
    fn from_name(name: &str) -> Option<Self> {
        Some(match name {
            "char" | "int8" => Self::I8,
            "uchar" | "uint8" => Self::U8,
            "short" | "int16" => Self::I16,
            "ushort" | "uint16" => Self::U16,
            "int" | "int32" => Self::I32,
            "uint" | "uint32" => Self::U32,
            "float" | "float32" => Self::F32,
            "double" | "float64" => Self::F64,
            _ => return None,
        })
    }

    fn size(self) -> usize {
        match self {
            Self::I8 | Self::U8 => 1,
            Self::I16 | Self::U16 => 2,
            Self::I32 | Self::U32 | Self::F32 => 4,
            Self::F64 => 8,
        }
    }

    fn is_integer(self) -> bool {
        !matches!(self, Self::F32 | Self::F64)
    }
}

#[derive(Debug)]
enum Property {
    Scalar {
        name: String,
        ty: Scalar,
    },
    List {
        name: String,
        count: Scalar,
        item: Scalar,
    },
}

#[derive(Debug)]
struct Element {
    name: String,
    count: u64,
    properties: Vec<Property>,
    /// Header line declaring the element.
    line: usize,
}

#[derive(Debug)]
struct Header {
    encoding: Encoding,
    elements: Vec<Element>,
    /// Byte offset where the data begins.
    data_start: u64,
    /// Number of header lines (ASCII data lines continue from here).
    lines: usize,
}

fn parse_header(reader: &mut impl BufRead, limits: &ReadLimits) -> Result<Header, IoError> {
    let mut encoding = None;
    let mut elements: Vec<Element> = Vec::new();
    let mut lines = Lines::new(reader, limits);
    loop {
        let last = lines.number;
        let Some((line, text)) = lines.next_line()? else {
            return Err(parse_error(
                last.max(1),
                "the PLY header has no `end_header` line: the file is truncated",
            ));
        };
        let mut tokens = text.split_whitespace();
        let keyword = tokens.next().unwrap_or("");
        if line == 1 {
            if keyword != "ply" {
                return Err(parse_error(
                    1,
                    "a PLY file starts with the line `ply`: this is not a PLY file",
                ));
            }
            continue;
        }
        let words: Vec<&str> = tokens.collect();
        match keyword {
            "" | "comment" | "obj_info" => {}
            "format" => {
                encoding = Some(match words.first().copied() {
                    Some("ascii") => Encoding::Ascii,
                    Some("binary_little_endian") => Encoding::LittleEndian,
                    Some("binary_big_endian") => Encoding::BigEndian,
                    _ => {
                        return Err(parse_error(
                            line,
                            "unknown PLY format: expected `format ascii 1.0`, `format binary_little_endian 1.0` \
                             or `format binary_big_endian 1.0`",
                        ));
                    }
                });
            }
            "element" => {
                let (Some(name), Some(count), None) = (words.first(), words.get(1), words.get(2))
                else {
                    return Err(parse_error(
                        line,
                        "write an element as `element <name> <count>`",
                    ));
                };
                let count: u64 = count.parse().map_err(|_| {
                    parse_error(
                        line,
                        format!(
                            "the element count `{count}` is not a whole number: write \
                             `element <name> <count>`"
                        ),
                    )
                })?;
                let what = match *name {
                    "vertex" => Some("vertices"),
                    "face" => Some("faces"),
                    _ => None,
                };
                if let Some(what) = what
                    && count > limits.max_elements as u64
                {
                    return Err(limits.too_many(what, count, true));
                }
                elements.push(Element {
                    name: (*name).to_owned(),
                    count,
                    properties: Vec::new(),
                    line,
                });
            }
            "property" => {
                let Some(element) = elements.last_mut() else {
                    return Err(parse_error(
                        line,
                        "a `property` line must follow an `element` line",
                    ));
                };
                let scalar = |name: &str| {
                    Scalar::from_name(name).ok_or_else(|| {
                        parse_error(
                            line,
                            format!("unknown PLY type `{name}`: use char, uchar, short, ushort, int, uint, float or double"),
                        )
                    })
                };
                let property = match words.as_slice() {
                    ["list", count, item, name] => {
                        let count = scalar(count)?;
                        if !count.is_integer() {
                            return Err(parse_error(
                                line,
                                "a list's count type must be an integer type: write \
                                 `property list uchar int vertex_indices`",
                            ));
                        }
                        Property::List {
                            name: (*name).to_owned(),
                            count,
                            item: scalar(item)?,
                        }
                    }
                    [ty, name] if *ty != "list" => Property::Scalar {
                        name: (*name).to_owned(),
                        ty: scalar(ty)?,
                    },
                    _ => {
                        return Err(parse_error(
                            line,
                            "write a property as `property <type> <name>` or `property list <count type> <item type> <name>`",
                        ));
                    }
                };
                element.properties.push(property);
            }
            "end_header" => break,
            other => {
                return Err(parse_error(
                    line,
                    format!(
                        "unknown PLY header line `{}`: expected `format`, `element`, \
                         `property`, `comment` or `end_header` (is this really a PLY file?)",
                        other.chars().take(24).collect::<String>().escape_debug()
                    ),
                ));
            }
        }
    }
    let Some(encoding) = encoding else {
        return Err(parse_error(
            2,
            "the PLY header has no `format` line: add `format ascii 1.0` (or \
             `binary_little_endian 1.0`) after `ply`",
        ));
    };
    Ok(Header {
        encoding,
        elements,
        data_start: lines.offset,
        lines: lines.number,
    })
}

/// Where in the file a value was read: a line (ASCII) or a byte offset (binary).
#[derive(Debug, Clone, Copy)]
enum Location {
    Line(usize),
    Offset(u64),
}

impl Location {
    fn error(self, message: impl Into<String>) -> IoError {
        match self {
            Self::Line(l) => parse_error(l, message),
            Self::Offset(o) => binary_error(o, message),
        }
    }
}

/// Reads the values of the data section one by one, as f64 (exact for every PLY type).
struct Reader<'a, R> {
    reader: &'a mut R,
    /// Byte offset of the next byte.
    pos: u64,
    encoding: Encoding,
    line: usize,
    limits: ReadLimits,
    /// The ASCII value being read (kept to reuse its allocation).
    token: Vec<u8>,
}

/// The longest ASCII PLY value, bytes (a double needs at most 24).
const MAX_TOKEN: usize = 64;

impl<R: BufRead> Reader<'_, R> {
    /// Where the next value starts.
    fn location(&mut self) -> Result<Location, IoError> {
        Ok(match self.encoding {
            Encoding::Ascii => {
                self.skip_whitespace()?;
                Location::Line(self.line)
            }
            _ => Location::Offset(self.pos),
        })
    }

    fn skip_whitespace(&mut self) -> Result<(), IoError> {
        loop {
            let buf = self
                .reader
                .fill_buf()
                .map_err(|e| from_io(e, &self.limits))?;
            let len = buf.len();
            let k = buf
                .iter()
                .position(|c| !c.is_ascii_whitespace())
                .unwrap_or(len);
            self.line += buf[..k].iter().filter(|&&c| c == b'\n').count();
            self.reader.consume(k);
            self.pos += k as u64;
            if k < len || len == 0 {
                return Ok(());
            }
        }
    }

    /// Reads the next run of non-whitespace bytes, at most [`MAX_TOKEN`] + 1 of them, into
    /// `self.token`.
    fn token(&mut self) -> Result<(), IoError> {
        let token = &mut self.token;
        token.clear();
        loop {
            let buf = self
                .reader
                .fill_buf()
                .map_err(|e| from_io(e, &self.limits))?;
            let len = buf.len();
            let k = buf
                .iter()
                .position(u8::is_ascii_whitespace)
                .unwrap_or(len)
                .min(MAX_TOKEN + 1 - token.len());
            token.extend_from_slice(&buf[..k]);
            self.reader.consume(k);
            self.pos += k as u64;
            if k < len || len == 0 || token.len() > MAX_TOKEN {
                return Ok(());
            }
        }
    }

    fn read(&mut self, ty: Scalar, what: &str) -> Result<f64, IoError> {
        if self.encoding == Encoding::Ascii {
            return self.read_ascii(ty, what);
        }
        let size = ty.size();
        let mut b = [0u8; 8];
        let mut got = 0;
        while got < size {
            let available = self
                .reader
                .fill_buf()
                .map_err(|e| from_io(e, &self.limits))?;
            if available.is_empty() {
                return Err(binary_error(
                    self.pos,
                    format!("the file ends while reading {what}: the binary PLY is truncated"),
                ));
            }
            let k = available.len().min(size - got);
            b[got..got + k].copy_from_slice(&available[..k]);
            self.reader.consume(k);
            got += k;
        }
        if self.encoding == Encoding::BigEndian {
            b[..size].reverse();
        }
        self.pos += size as u64;
        Ok(match ty {
            Scalar::I8 => f64::from(b[0] as i8),
            Scalar::U8 => f64::from(b[0]),
            Scalar::I16 => f64::from(i16::from_le_bytes([b[0], b[1]])),
            Scalar::U16 => f64::from(u16::from_le_bytes([b[0], b[1]])),
            Scalar::I32 => f64::from(i32::from_le_bytes([b[0], b[1], b[2], b[3]])),
            Scalar::U32 => f64::from(u32::from_le_bytes([b[0], b[1], b[2], b[3]])),
            Scalar::F32 => f64::from(f32::from_le_bytes([b[0], b[1], b[2], b[3]])),
            Scalar::F64 => f64::from_le_bytes(b),
        })
    }

    fn read_ascii(&mut self, ty: Scalar, what: &str) -> Result<f64, IoError> {
        self.skip_whitespace()?;
        self.token()?;
        let token = &self.token;
        if token.is_empty() {
            return Err(parse_error(
                self.line,
                format!("the file ends while reading {what}: the PLY is truncated"),
            ));
        }
        let token = String::from_utf8_lossy(token);
        let value = if ty.is_integer() {
            token.parse::<i64>().ok().map(|v| v as f64)
        } else {
            token.parse::<f64>().ok()
        };
        value.ok_or_else(|| {
            let kind = if ty.is_integer() {
                "an integer"
            } else {
                "a number"
            };
            parse_error(
                self.line,
                format!(
                    "`{}` is not {kind} ({what}): the data does not match the header's \
                     properties (is the file corrupt?)",
                    token.chars().take(24).collect::<String>().escape_debug()
                ),
            )
        })
    }
}

/// A whole number in `0..=u32::MAX`, or `None`.
fn as_index(x: f64) -> Option<u32> {
    (x >= 0.0 && x <= f64::from(u32::MAX) && x.fract() == 0.0).then_some(x as u32)
}

/// [`read_surface_ply_from`] on bytes in memory, with the default limits.
#[cfg(test)]
pub(crate) fn read_surface_ply(bytes: &[u8]) -> Result<SurfaceMesh, IoError> {
    read_surface_ply_from(&mut &bytes[..], &ReadLimits::DEFAULT).map(|f| f.mesh)
}

/// Reads a PLY from `reader`, streamed; a declared vertex or face count above the cap is
/// refused from the header.
pub(crate) fn read_surface_ply_from(
    reader: &mut impl BufRead,
    limits: &ReadLimits,
) -> Result<SurfaceFile, IoError> {
    let header = parse_header(reader, limits)?;
    let vertex_element = header.elements.iter().find(|e| e.name == "vertex");
    let vertex_count = vertex_element.map_or(0, |e| e.count);
    // Where x, y, z sit among the vertex properties.
    let mut xyz = [usize::MAX; 3];
    if let Some(e) = vertex_element {
        for (k, axis) in ["x", "y", "z"].iter().enumerate() {
            xyz[k] = e
                .properties
                .iter()
                .position(|p| matches!(p, Property::Scalar { name, .. } if name == axis))
                .ok_or_else(|| {
                    parse_error(
                        e.line,
                        format!(
                            "the vertex element has no scalar `{axis}` property: give x, y and z"
                        ),
                    )
                })?;
        }
    }
    let face_list = header.elements.iter().find(|e| e.name == "face").map(|e| {
        let lists: Vec<usize> = (0..e.properties.len())
            .filter(|&k| matches!(e.properties[k], Property::List { .. }))
            .collect();
        let named = lists.iter().copied().find(
            |&k| matches!(&e.properties[k], Property::List { name, .. } if name == "vertex_indices" || name == "vertex_index"),
        );
        (e, named.or(if lists.len() == 1 { Some(lists[0]) } else { None }))
    });
    if let Some((e, None)) = face_list {
        return Err(parse_error(
            e.line,
            "the face element has no `vertex_indices` list property: give it \
             `property list uchar int vertex_indices`",
        ));
    }

    let mut reader = Reader {
        reader,
        pos: header.data_start,
        encoding: header.encoding,
        line: header.lines + 1,
        limits: *limits,
        token: Vec::new(),
    };
    // Reserve no more than a million ahead of the data that fills it.
    let cap = |count: u64| count.min(1 << 20) as usize;
    let mut positions = Vec::new();
    let mut triangles = Vec::new();
    for e in &header.elements {
        if e.properties.is_empty() {
            continue;
        }
        let is_vertex = e.name == "vertex";
        let face_property = match face_list {
            Some((f, k)) if std::ptr::eq(f, e) => k,
            _ => None,
        };
        if is_vertex {
            positions.reserve(cap(e.count));
        }
        let mut values = [0.0; 3];
        let mut polygon: Vec<u32> = Vec::new();
        for item in 0..e.count {
            let mut face_at = reader.location()?;
            for (k, p) in e.properties.iter().enumerate() {
                match p {
                    Property::Scalar { name, ty } => {
                        let x = reader.read(*ty, name)?;
                        if let Some(axis) = xyz.iter().position(|&a| is_vertex && a == k) {
                            values[axis] = x;
                        }
                    }
                    Property::List {
                        name,
                        count,
                        item: item_ty,
                    } => {
                        let at = reader.location()?;
                        let n = reader.read(*count, name)?;
                        let Some(n) = as_index(n) else {
                            return Err(at.error(format!(
                                "the list length {n} of `{name}` is not a whole number"
                            )));
                        };
                        let keep = face_property == Some(k);
                        if keep {
                            polygon.clear();
                            face_at = at;
                        }
                        for _ in 0..n {
                            let at = reader.location()?;
                            let v = reader.read(*item_ty, name)?;
                            if keep {
                                match as_index(v).filter(|&v| u64::from(v) < vertex_count) {
                                    Some(v) => polygon.push(v),
                                    None => {
                                        return Err(at.error(format!(
                                            "face {item} names vertex {v}, but the file has {vertex_count} vertices: \
                                             check the face's indices, which count from 0"
                                        )));
                                    }
                                }
                            }
                        }
                    }
                }
            }
            if is_vertex {
                positions.push(DVec3::from_array(values));
            }
            if face_property.is_some() {
                if polygon.len() < 3 {
                    return Err(face_at.error(format!(
                        "face {item} has {} vertices: a face needs at least three; remove it \
                         or give it all its corners",
                        polygon.len()
                    )));
                }
                if let Some(k) = (1..polygon.len()).find(|&k| polygon[..k].contains(&polygon[k])) {
                    return Err(face_at.error(format!(
                        "face {item} names vertex {} twice: remove the face or weld the mesh again",
                        polygon[k]
                    )));
                }
                for k in 1..polygon.len() - 1 {
                    triangles.push([polygon[0], polygon[k], polygon[k + 1]]);
                }
                limits.check("triangles", triangles.len())?;
            }
        }
    }
    build_surface(positions, triangles)
}

#[cfg(test)]
mod tests;
