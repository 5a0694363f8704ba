//! STL surface meshes, ASCII and binary. STL stores every facet with its own three corners,
//! so coincident corners are welded ([`crate::weld_points`], with [`crate::weld_tolerance`])
//! to recover which triangles share edges.

use std::io::{BufRead, Cursor, Read};

use springgrid_geometry::DVec3;
#[cfg(test)]
use springgrid_geometry::SurfaceMesh;

use crate::error::{IoError, binary_error, parse_error};
use crate::limits::{Lines, ReadLimits, from_io};
use crate::surface::{SurfaceFile, build_surface};
use crate::weld::{weld_points, weld_tolerance};

/// Bytes before the first facet of a binary STL: an 80-byte header and a `u32` count.
const BINARY_HEADER: usize = 84;
/// Bytes per binary facet: normal and three corners as 12 `f32`, and a `u16` attribute.
const BINARY_FACET: usize = 50;

/// [`read_surface_stl_from`] on bytes in memory, with the default limits.
#[cfg(test)]
pub(crate) fn read_surface_stl(bytes: &[u8]) -> Result<SurfaceMesh, IoError> {
    read_surface_stl_from(&mut &bytes[..], &ReadLimits::DEFAULT).map(|f| f.mesh)
}

/// Reads an STL from `reader`, streamed.
///
/// Binary when the size matches the facet count exactly (some binary headers begin with
/// `solid` too), or when the input does not begin with `solid`. To tell the two apart
/// without knowing the size, an input beginning with `solid` whose count is within the cap
/// is buffered up to the size that count gives; an ASCII file's count bytes are text, which
/// reads as more than 167 million, so an ASCII file is never buffered under the default cap.
pub(crate) fn read_surface_stl_from(
    reader: &mut impl BufRead,
    limits: &ReadLimits,
) -> Result<SurfaceFile, IoError> {
    let mut head = Vec::with_capacity(BINARY_HEADER);
    reader
        .take(BINARY_HEADER as u64)
        .read_to_end(&mut head)
        .map_err(|e| from_io(e, limits))?;
    let start = head
        .iter()
        .position(|b| !b.is_ascii_whitespace())
        .unwrap_or(head.len());
    let solid = head[start..]
        .get(..5)
        .is_some_and(|s| s.eq_ignore_ascii_case(b"solid"));
    let count = binary_count(&head);
    let corners = match (solid, count) {
        (false, _) => parse_binary(&head, reader, limits)?,
        (true, Some(c)) if (c as usize) <= limits.max_elements => {
            let body_len = BINARY_FACET as u64 * u64::from(c);
            let mut body = Vec::new();
            reader
                .take(body_len + 1)
                .read_to_end(&mut body)
                .map_err(|e| from_io(e, limits))?;
            if body.len() as u64 == body_len {
                parse_binary(&head, &mut &body[..], limits)?
            } else {
                parse_ascii(
                    &mut Cursor::new(head).chain(Cursor::new(body)).chain(reader),
                    limits,
                )?
            }
        }
        (true, _) => parse_ascii(&mut Cursor::new(head).chain(reader), limits)?,
    };
    if corners.is_empty() {
        return Err(IoError::Empty {
            path: None,
            what: "faces",
        });
    }
    let (positions, map) = weld_points(&corners, weld_tolerance(&corners));
    let triangles = map.chunks_exact(3).map(|c| [c[0], c[1], c[2]]).collect();
    build_surface(positions, triangles)
}

fn binary_count(bytes: &[u8]) -> Option<u32> {
    let c = bytes.get(80..84)?;
    Some(u32::from_le_bytes([c[0], c[1], c[2], c[3]]))
}

/// Reads into `buf` until it is full or the input ends; the count read.
fn read_full(reader: &mut impl Read, buf: &mut [u8]) -> std::io::Result<usize> {
    let mut got = 0;
    while got < buf.len() {
        match reader.read(&mut buf[got..]) {
            Ok(0) => break,
            Ok(k) => got += k,
            Err(e) if e.kind() == std::io::ErrorKind::Interrupted => {}
            Err(e) => return Err(e),
        }
    }
    Ok(got)
}

/// The corners of every facet, three per facet, after the 84-byte `head`. Bytes after the
/// last facet are not read.
fn parse_binary(
    head: &[u8],
    reader: &mut impl Read,
    limits: &ReadLimits,
) -> Result<Vec<DVec3>, IoError> {
    let Some(count) = binary_count(head) else {
        return Err(binary_error(
            0,
            format!(
                "a binary STL has an 84-byte header, but the file has only {} bytes: it is \
                 truncated, or not an STL file",
                head.len()
            ),
        ));
    };
    if count as usize > limits.max_elements {
        return Err(limits.too_many("triangles", u64::from(count), true));
    }
    let needed = BINARY_HEADER as u64 + BINARY_FACET as u64 * u64::from(count);
    let mut corners = Vec::with_capacity(3 * count as usize);
    let mut facet = [0u8; BINARY_FACET];
    for t in 0..u64::from(count) {
        let got = read_full(reader, &mut facet).map_err(|e| from_io(e, limits))?;
        if got < BINARY_FACET {
            let size = BINARY_HEADER as u64 + BINARY_FACET as u64 * t + got as u64;
            return Err(binary_error(
                size,
                format!(
                    "the binary STL declares {count} triangles ({needed} bytes), but the file has only {size} bytes: \
                     it is truncated"
                ),
            ));
        }
        let f32_at = |at: usize| {
            f64::from(f32::from_le_bytes([
                facet[at],
                facet[at + 1],
                facet[at + 2],
                facet[at + 3],
            ]))
        };
        for k in 0..3 {
            let at = 12 + 12 * k;
            corners.push(DVec3::new(f32_at(at), f32_at(at + 4), f32_at(at + 8)));
        }
    }
    Ok(corners)
}

#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum State {
    Outside,
    InSolid,
    InFacet,
    InLoop,
}

/// The corners of every facet of an ASCII STL, three per triangle (loops of more than three
/// vertices split into fans). Keywords are case-insensitive; `endsolid` may be missing.
fn parse_ascii(reader: &mut impl BufRead, limits: &ReadLimits) -> Result<Vec<DVec3>, IoError> {
    let mut corners = Vec::new();
    let mut state = State::Outside;
    let mut lp: Vec<DVec3> = Vec::new();
    let mut last_line = 0;
    let mut lines = Lines::new(reader, limits);
    while let Some((line, raw)) = lines.next_line()? {
        last_line = line;
        let mut tokens = raw.split_whitespace();
        let Some(keyword) = tokens.next() else {
            continue;
        };
        let keyword = keyword.to_ascii_lowercase();
        let unexpected = |expected: &str| {
            parse_error(
                line,
                format!(
                    "expected {expected}, found `{}`: the ASCII STL is malformed",
                    keyword.chars().take(24).collect::<String>().escape_debug()
                ),
            )
        };
        state = match (state, keyword.as_str()) {
            (State::Outside, "solid") => State::InSolid,
            (State::Outside, _) => return Err(unexpected("`solid`")),
            (State::InSolid, "facet") => State::InFacet,
            (State::InSolid, "endsolid") => State::Outside,
            (State::InSolid, _) => return Err(unexpected("`facet` or `endsolid`")),
            (State::InFacet, "outer") => {
                lp.clear();
                State::InLoop
            }
            (State::InFacet, "endfacet") => State::InSolid,
            (State::InFacet, _) => return Err(unexpected("`outer loop` or `endfacet`")),
            (State::InLoop, "vertex") => {
                let mut xyz = [0.0; 3];
                let mut count = 0;
                for token in tokens {
                    if count < 3 {
                        xyz[count] = token.parse().map_err(|_| {
                            parse_error(
                                line,
                                format!(
                                    "`{}` is not a number: write a corner as `vertex x y z`",
                                    token.chars().take(24).collect::<String>().escape_debug()
                                ),
                            )
                        })?;
                    }
                    count += 1;
                }
                if count != 3 {
                    return Err(parse_error(
                        line,
                        format!(
                            "a corner is `vertex x y z`, but this one has {count} numbers: \
                             fix the line (is the file truncated?)"
                        ),
                    ));
                }
                if lp.len() >= ReadLimits::MAX_LINE_BYTES {
                    return Err(parse_error(
                        line,
                        "a facet loop has more than a million corners: the ASCII STL is malformed",
                    ));
                }
                lp.push(DVec3::from_array(xyz));
                State::InLoop
            }
            (State::InLoop, "endloop") => {
                if lp.len() < 3 {
                    return Err(parse_error(
                        line,
                        format!(
                            "a facet needs three corners, but this one has {}: remove the \
                             facet or export the mesh again",
                            lp.len()
                        ),
                    ));
                }
                for k in 1..lp.len() - 1 {
                    corners.extend([lp[0], lp[k], lp[k + 1]]);
                }
                limits.check("triangles", corners.len() / 3)?;
                State::InFacet
            }
            (State::InLoop, _) => return Err(unexpected("`vertex` or `endloop`")),
        };
    }
    if matches!(state, State::InFacet | State::InLoop) {
        return Err(parse_error(
            last_line.max(1),
            "the file ends inside a facet: the ASCII STL is truncated",
        ));
    }
    Ok(corners)
}

#[cfg(test)]
mod tests;
