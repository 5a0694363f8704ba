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
//!   nodes with `r + c` odd (rising phase; even when falling), which are left out inside the
//!   patch; along the boundary a half-diamond is one triangle whose base joins two outline
//!   nodes. A corner of the kept parity is split by its diagonal, one of the other parity
//!   is a quarter diamond ([`Pattern::diagrid_split_corners`]).
//! - **M3**: every cell split by the same diagonal `(r,c)-(r+1,c+1)`. Its triangles can only
//!   become equilateral by shearing the whole lattice, which the side boundaries resist.
//!   Where that lean would cut off a clearly obtuse patch corner while splitting a sharper
//!   one, the half of the rows nearer that corner leans the other way (M4 re-leans only its
//!   end row); where an end row still cuts a corner over 100°, the rows form lean bands of
//!   about six rows, which bound the shear. Interior nodes keep valence 6 either way.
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

    /// The parity of `r + c` of the nodes the M2 diagrid keeps inside the patch (its diamonds'
    /// corners) for `phase`: 0 (even) rising, 1 (odd) falling. The other nodes are the
    /// diamonds' centres, left out.
    pub fn diagrid_parity(phase: DiagonalPhase) -> usize {
        match phase {
            DiagonalPhase::Rising => 0,
            DiagonalPhase::Falling => 1,
        }
    }

    /// Which patch corners the M2 diagrid splits, in matrix order `(0,0)`, `(0,n+1)`,
    /// `(m+1,n+1)`, `(m+1,0)`, for an `n x m` node matrix in `phase`: a corner of the kept
    /// parity ([`Pattern::diagrid_parity`]) is a diamond corner whose diagonal to the node
    /// `(1,1)` from it halves the corner angle between two triangles (good for an obtuse
    /// corner); one of the other parity closes a quarter diamond, one triangle with the whole
    /// corner angle (good for an acute one).
    ///
    /// ```
    /// use springgrid_connect::{DiagonalPhase, Pattern};
    /// // Rising keeps `r + c` even: (0,0) is split; n, m odd make every corner even.
    /// assert_eq!(Pattern::diagrid_split_corners(DiagonalPhase::Rising, 3, 5), [true; 4]);
    /// assert_eq!(Pattern::diagrid_split_corners(DiagonalPhase::Falling, 3, 5), [false; 4]);
    /// assert_eq!(
    ///     Pattern::diagrid_split_corners(DiagonalPhase::Rising, 4, 5),
    ///     [true, false, false, true]
    /// );
    /// ```
    pub fn diagrid_split_corners(phase: DiagonalPhase, n: usize, m: usize) -> [bool; 4] {
        let p = Self::diagrid_parity(phase);
        [(0, 0), (0, n + 1), (m + 1, n + 1), (m + 1, 0)].map(|(r, c)| (r + c) % 2 == p)
    }

    /// Whether the pattern is the diagrid (M2), whose edges are the matrix cells' diagonals.
    pub fn is_diagrid(self) -> bool {
        self == Pattern::M2
    }

    /// The steps of the node matrix, along its rows and across them, that give the pattern's
    /// ideal cells an edge length `l`: `l` both ways for M1 squares, `l/√2` both ways for the
    /// M2 diagrid (its edge is a cell diagonal), `l` along and `√3/2 l` across for the
    /// equilateral rows of M3 and M4.
    ///
    /// ```
    /// use springgrid_connect::Pattern;
    /// assert_eq!(Pattern::M1.cell_steps(2.0), (2.0, 2.0));
    /// let (along, across) = Pattern::M4.cell_steps(2.0);
    /// assert_eq!(along, 2.0);
    /// assert!((across - 3f64.sqrt()).abs() < 1e-15);
    /// ```
    pub fn cell_steps(self, l: f64) -> (f64, f64) {
        match self {
            Pattern::M1 => (l, l),
            Pattern::M2 => (l / std::f64::consts::SQRT_2, l / std::f64::consts::SQRT_2),
            Pattern::M3 | Pattern::M4 => (l, l * 3f64.sqrt() / 2.0),
        }
    }

    /// Rows per column of the pattern's ideal cells in the node matrix: its cell width over
    /// its height, 1 for the squares of M1 and the diagonal squares of M2, `2/√3` for the
    /// equilateral rows of M3 and M4.
    pub fn rows_per_column(self) -> f64 {
        match self {
            Pattern::M1 | Pattern::M2 => 1.0,
            Pattern::M3 | Pattern::M4 => 2.0 / 3f64.sqrt(),
        }
    }

    /// The relaxed pattern's mean edge per side of the node matrix's cells, when a cell `w`
    /// wide and `h = w / `[`Pattern::rows_per_column`] high relaxes into the pattern's ideal
    /// cells: squares of side `w` (1), diamonds of side `√2 w` (√2), or equilateral
    /// triangles of side `w`, whose matrix quad has the mean side `(w + h) / 2`.
    pub fn relaxed_edge_per_matrix_edge(self) -> f64 {
        match self {
            Pattern::M1 => 1.0,
            Pattern::M2 => std::f64::consts::SQRT_2,
            Pattern::M3 | Pattern::M4 => 2.0 / (1.0 + 3f64.sqrt() / 2.0),
        }
    }

    /// The count of nodes around a periodic node matrix (a ring) nearest `n` from above that
    /// the pattern closes on: the diagrid alternates kept and left-out nodes along a row, so it
    /// needs an even count; the other patterns take any.
    ///
    /// ```
    /// use springgrid_connect::Pattern;
    /// assert_eq!(Pattern::M2.periodic_count(7), 8);
    /// assert_eq!(Pattern::M4.periodic_count(7), 7);
    /// ```
    pub fn periodic_count(self, n: usize) -> usize {
        if self.is_diagrid() && n % 2 == 1 {
            n + 1
        } else {
            n
        }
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
/// patch corners are split by a diagonal); in M2, which parity of nodes the diagrid keeps
/// ([`Pattern::diagrid_parity`]).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
pub enum DiagonalPhase {
    /// Row 0 has diagonals `(r,c)-(r+1,c+1)` ("/"): splits corners `(0,0)` and, when the last
    /// cell row leans the same way, `(m+1,n+1)`.
    #[default]
    Rising,
    /// Row 0 has diagonals `(r,c+1)-(r+1,c)` ("\"): splits corner `(0,n+1)`.
    Falling,
}

#[cfg(test)]
mod cell_geometry_tests {
    use super::Pattern;

    #[test]
    fn the_cell_steps_agree_with_rows_per_column_and_the_relaxed_edge() {
        let l = 2.5;
        for p in Pattern::ALL {
            let (along, across) = p.cell_steps(l);
            assert!((along / across - p.rows_per_column()).abs() < 1e-12, "{p}");
            // A matrix cell `along` by `across` relaxes into cells of edge l: the matrix quad's
            // mean side times the factor is l (the diagrid's edge is the cell diagonal).
            let mean_side = 0.5 * (along + across);
            assert!(
                (mean_side * p.relaxed_edge_per_matrix_edge() - l).abs() < 1e-12,
                "{p}: {}",
                mean_side * p.relaxed_edge_per_matrix_edge()
            );
        }
    }

    #[test]
    fn only_the_diagrid_needs_an_even_count_around() {
        for p in Pattern::ALL {
            for n in 3..12 {
                let k = p.periodic_count(n);
                assert!(k == n || (p.is_diagrid() && k == n + 1), "{p} {n} {k}");
                assert!(!p.is_diagrid() || k % 2 == 0, "{p} {n} {k}");
            }
        }
    }
}
