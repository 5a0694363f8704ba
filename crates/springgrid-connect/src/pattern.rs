//! The four node-connection patterns of the paper (section 5.3, Fig. 16).
//!
//! Node `(r, c)` is row `r`, column `c` of the node matrix; rows run along the first pair of
//! sides. One matrix cell, corners `(r,c) (r,c+1) (r+1,c+1) (r+1,c)`:
//!
//! ```text
//!  M1 quad         M2 diagrid        M3 one diagonal     M4 alternating diagonals
//!  o---o---o       o . o . o         o---o---o           row r+1  o---o---o
//!  |   |   |        \ / \ /          | / | / |                    | \ | \ |   ("\" rows)
//!  o---o---o       . o . o .         o---o---o           row r    o---o---o
//!  |   |   |        / \ / \          | / | / |                    | / | / |   ("/" rows)
//!  o---o---o       o . o . o         o---o---o           row r-1  o---o---o
//! ```
//!
//! - **M1**: the matrix cells themselves, quads along the grid lines.
//! - **M2**: the diagrid: quads whose edges are the matrix cells' diagonals, centred on the
//!   nodes with `r + c` odd (which are left out inside the patch); along the boundary the
//!   half-diamonds are split into two triangles so every boundary node stays on the outline.
//! - **M3**: every cell split by the same diagonal `(r,c)-(r+1,c+1)`. Its triangles can only
//!   become equilateral by shearing the whole lattice, which the side boundaries resist.
//!   Where that lean would cut off a clearly obtuse patch corner while splitting a sharper
//!   one, the half of the rows nearer that corner leans the other way (M4 re-leans only its
//!   end row): interior nodes keep valence 6 either way.
//! - **M4**: the diagonal alternates from row to row, so relaxed rows shift by half a cell
//!   against each other and the triangles become equilateral without accumulated shear.
//!   [`DiagonalPhase`] picks which rows lean which way.

use serde::{Deserialize, Serialize};

/// A node-connection pattern.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Default, Serialize, Deserialize)]
pub enum Pattern {
    /// Quads along the grid lines (Fig. 16(a)).
    M1,
    /// Quads along the diagonals, a diagrid (Fig. 16(b)).
    M2,
    /// Triangles, one diagonal direction everywhere (Fig. 16(c)).
    M3,
    /// Triangles, diagonal direction alternating from row to row (Fig. 16(d)).
    #[default]
    M4,
}

impl Pattern {
    /// All four patterns.
    pub const ALL: [Pattern; 4] = [Pattern::M1, Pattern::M2, Pattern::M3, Pattern::M4];

    /// Whether the pattern's cells are triangles.
    pub fn is_triangular(self) -> bool {
        matches!(self, Pattern::M3 | Pattern::M4)
    }

    /// Which patch corners a diagonal splits, in matrix order `(0,0)`, `(0,n+1)`,
    /// `(m+1,n+1)`, `(m+1,0)`, for a node matrix with `m` interior rows connected with the
    /// first cell row leaning `phase`. A corner no diagonal splits sits in one triangle whose
    /// angle is the whole corner angle: an obtuse corner left unsplit is a sliver. Quads split
    /// none. This is the pattern's own lean; connection re-leans an end row whose cut corner
    /// is obtuse and clearly more so than the one it splits.
    ///
    /// ```
    /// use springgrid_connect::{DiagonalPhase, Pattern};
    /// // M3 leans one way everywhere: rising splits (0,0) and (m+1,n+1).
    /// assert_eq!(Pattern::M3.split_corners(DiagonalPhase::Rising, 5), [true, false, true, false]);
    /// // M4 alternates by row: with m even the last row leans like the first.
    /// assert_eq!(Pattern::M4.split_corners(DiagonalPhase::Rising, 4), [true, false, true, false]);
    /// assert_eq!(Pattern::M4.split_corners(DiagonalPhase::Rising, 5), [true, false, false, true]);
    /// ```
    pub fn split_corners(self, phase: DiagonalPhase, m: usize) -> [bool; 4] {
        let rising_first = phase == DiagonalPhase::Rising;
        let rising_last = match self {
            Pattern::M1 | Pattern::M2 => return [false; 4],
            Pattern::M3 => rising_first,
            // Cell row m leans like row 0 when m is even.
            Pattern::M4 => rising_first == (m % 2 == 0),
        };
        [rising_first, !rising_first, rising_last, !rising_last]
    }

    /// The pattern's lower-case name, `m1` to `m4`.
    pub fn name(self) -> &'static str {
        match self {
            Pattern::M1 => "m1",
            Pattern::M2 => "m2",
            Pattern::M3 => "m3",
            Pattern::M4 => "m4",
        }
    }
}

impl std::str::FromStr for Pattern {
    type Err = String;
    fn from_str(s: &str) -> Result<Self, Self::Err> {
        match s.to_ascii_lowercase().as_str() {
            "m1" => Ok(Pattern::M1),
            "m2" => Ok(Pattern::M2),
            "m3" => Ok(Pattern::M3),
            "m4" => Ok(Pattern::M4),
            _ => Err(format!("unknown pattern '{s}': use m1, m2, m3 or m4")),
        }
    }
}

impl std::fmt::Display for Pattern {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(self.name())
    }
}

/// Which way the diagonals of the first cell row lean in M3 and M4 (and so, in M4, which
/// patch corners are split by a diagonal).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
pub enum DiagonalPhase {
    /// Row 0 has diagonals `(r,c)-(r+1,c+1)` ("/"): splits corners `(0,0)` and, when the last
    /// cell row leans the same way, `(m+1,n+1)`.
    #[default]
    Rising,
    /// Row 0 has diagonals `(r,c+1)-(r+1,c)` ("\"): splits corner `(0,n+1)`.
    Falling,
}
