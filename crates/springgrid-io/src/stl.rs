//! STL surface meshes, ASCII and binary. STL stores every facet with its own three corners,
//! so coincident corners are welded ([`crate::weld_points`], with [`crate::weld_tolerance`])
//! to recover which triangles share edges.

use springgrid_geometry::{DVec3, SurfaceMesh};

use crate::error::{IoError, binary_error, parse_error};
use crate::surface::build_surface;
use crate::weld::{weld_points, weld_tolerance};

/// Bytes before the first facet of a binary STL: an 80-byte header and a `u32` count.
const BINARY_HEADER: usize = 84;
/// Bytes per binary facet: normal and three corners as 12 `f32`, and a `u16` attribute.
const BINARY_FACET: usize = 50;

pub(crate) fn read_surface_stl(bytes: &[u8]) -> Result<SurfaceMesh, IoError> {
    let corners = if is_binary(bytes) {
        parse_binary(bytes)?
    } else {
        parse_ascii(bytes)?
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

/// Binary when the size matches the facet count exactly (some binary headers begin with
/// `solid` too), or when the file does not begin with `solid`.
fn is_binary(bytes: &[u8]) -> bool {
    let exact = binary_count(bytes).is_some_and(|count| {
        BINARY_HEADER as u64 + BINARY_FACET as u64 * u64::from(count) == bytes.len() as u64
    });
    if exact {
        return true;
    }
    let start = bytes
        .iter()
        .position(|b| !b.is_ascii_whitespace())
        .unwrap_or(bytes.len());
    !bytes[start..]
        .get(..5)
        .is_some_and(|s| s.eq_ignore_ascii_case(b"solid"))
}

fn binary_count(bytes: &[u8]) -> Option<u32> {
    let c = bytes.get(80..84)?;
    Some(u32::from_le_bytes([c[0], c[1], c[2], c[3]]))
}

/// The corners of every facet, three per facet. Bytes after the last facet are ignored.
fn parse_binary(bytes: &[u8]) -> Result<Vec<DVec3>, IoError> {
    let Some(count) = binary_count(bytes) else {
        return Err(binary_error(
            0,
            format!(
                "a binary STL has an 84-byte header, but the file has only {} bytes",
                bytes.len()
            ),
        ));
    };
    let needed = BINARY_HEADER as u64 + BINARY_FACET as u64 * u64::from(count);
    if (bytes.len() as u64) < needed {
        return Err(binary_error(
            bytes.len() as u64,
            format!(
                "the binary STL declares {count} triangles ({needed} bytes), but the file has only {} bytes: \
                 it is truncated",
                bytes.len()
            ),
        ));
    }
    let f32_at = |at: usize| {
        f64::from(f32::from_le_bytes([
            bytes[at],
            bytes[at + 1],
            bytes[at + 2],
            bytes[at + 3],
        ]))
    };
    let mut corners = Vec::with_capacity(3 * count as usize);
    for t in 0..count as usize {
        let facet = BINARY_HEADER + t * BINARY_FACET;
        for k in 0..3 {
            let at = facet + 12 + 12 * k;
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
fn parse_ascii(bytes: &[u8]) -> Result<Vec<DVec3>, IoError> {
    let text = String::from_utf8_lossy(bytes);
    let mut corners = Vec::new();
    let mut state = State::Outside;
    let mut lp: Vec<DVec3> = Vec::new();
    let mut last_line = 0;
    for (i, raw) in text.lines().enumerate() {
        let line = i + 1;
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
                        format!("a corner is `vertex x y z`, but this one has {count} numbers"),
                    ));
                }
                lp.push(DVec3::from_array(xyz));
                State::InLoop
            }
            (State::InLoop, "endloop") => {
                if lp.len() < 3 {
                    return Err(parse_error(
                        line,
                        format!("a facet needs three corners, but this one has {}", lp.len()),
                    ));
                }
                for k in 1..lp.len() - 1 {
                    corners.extend([lp[0], lp[k], lp[k + 1]]);
                }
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
