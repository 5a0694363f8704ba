//! Node connection (paper section 5.3): the relaxed node matrix tiled with one pattern's unit
//! cell, producing a grid whose interior nodes all have one valence (4 or 6), plus the grid
//! lines through each interior node for the fairness springs.

use serde::{Deserialize, Serialize};
use springgrid_geometry::{Cell, Grid, NodeMatrix};

use crate::pattern::{DiagonalPhase, Pattern};

/// Options of node connection.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
pub struct ConnectOptions {
    /// The pattern. Default: [`Pattern::M4`].
    pub pattern: Pattern,
    /// Diagonal phase of M3/M4; in M2 the parity of the kept nodes
    /// ([`Pattern::diagrid_parity`]). Default: [`DiagonalPhase::Rising`].
    pub phase: DiagonalPhase,
}

impl ConnectOptions {
    /// All defaults.
    pub const DEFAULT: Self = Self {
        pattern: Pattern::M4,
        phase: DiagonalPhase::Rising,
    };

    /// Sets the pattern.
    pub const fn with_pattern(mut self, pattern: Pattern) -> Self {
        self.pattern = pattern;
        self
    }

    /// Sets the diagonal phase.
    pub const fn with_phase(mut self, phase: DiagonalPhase) -> Self {
        self.phase = phase;
        self
    }
}

/// A connected grid.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct ConnectedGrid {
    /// Nodes and cells.
    pub grid: Grid,
    /// For each grid node, its `(row, column)` in the node matrix.
    pub matrix_node: Vec<(u32, u32)>,
    /// Grid lines through interior nodes: triples `[a, v, b]` of consecutive nodes.
    pub lines: Vec<[u32; 3]>,
}

/// Why nodes cannot be connected.
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum ConnectError {
    /// The matrix is smaller than 2 x 2.
    TooSmall { rows: usize, cols: usize },
    /// The diagrid of a ring needs an even number of columns.
    OddRingForDiagrid { cols: usize },
}

impl std::fmt::Display for ConnectError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            Self::TooSmall { rows, cols } => {
                write!(f, "a {rows} x {cols} node matrix is too small to connect")
            }
            Self::OddRingForDiagrid { cols } => {
                write!(
                    f,
                    "the M2 diagrid of a ring needs an even count around, not {cols}"
                )
            }
        }
    }
}

impl std::error::Error for ConnectError {}

/// Connects the node matrix into the chosen pattern.
///
/// Cost: `O(rows x cols)`.
///
/// # Errors
/// [`ConnectError`] for a matrix too small to connect or an odd ring in M2.
pub fn connect(
    matrix: &NodeMatrix,
    options: &ConnectOptions,
) -> Result<ConnectedGrid, ConnectError> {
    let (rows, cols) = (matrix.rows, matrix.cols);
    if rows < 2 || cols < 2 {
        return Err(ConnectError::TooSmall { rows, cols });
    }
    if matrix.periodic && options.pattern == Pattern::M2 && cols % 2 == 1 {
        return Err(ConnectError::OddRingForDiagrid { cols });
    }
    let mut builder = Builder {
        m: matrix,
        rising_first: options.phase == DiagonalPhase::Rising,
        end_rows: [None, None],
        bands: 1,
    };
    if options.pattern.is_triangular() {
        builder.end_rows = builder.end_rows_for_corners(options.pattern == Pattern::M4);
    }
    if options.pattern == Pattern::M3 {
        builder.bands = builder.m3_bands();
    }
    Ok(match options.pattern {
        Pattern::M1 => builder.m1(),
        Pattern::M2 => builder.m2(),
        Pattern::M3 => builder.triangles(false),
        Pattern::M4 => builder.triangles(true),
    })
}

struct Builder<'a> {
    m: &'a NodeMatrix,
    rising_first: bool,
    /// Whether the first and the last cell row lean rising, where corner angles override
    /// the pattern's own lean ([`Builder::end_rows_for_corners`]).
    end_rows: [Option<bool>; 2],
    /// M3's lean bands: runs of whole cell rows with one lean, alternating from the first
    /// row's lean to the last row's ([`Builder::m3_bands`]); 1 is the paper's single lean.
    bands: usize,
}

/// How much more obtuse (radians, 5°) the corner an end cell row leaves unsplit must be than
/// the one it splits before that row leans the other way: near-equal corners keep the pattern.
const CORNER_LEAN_MARGIN: f64 = 5.0 * std::f64::consts::PI / 180.0;

/// The corner angle (radians, 100°) above which M3 re-leans for a cut corner: its lattice
/// shears to favour one diagonal pair of corners, and re-leaning half its rows for a
/// near-right corner costs more than it gains (it moved the trims of `patch-hole` and
/// `patch-outline` onto worse cuts). M4 has no such preference and re-leans its end row
/// whenever the margin alone says so.
const CORNER_OBTUSE_CUT: f64 = 100.0 * std::f64::consts::PI / 180.0;

/// Cell rows per lean band (about 6) where M3 still cuts a corner over [`CORNER_OBTUSE_CUT`]
/// after its end rows chose their lean. One lean shears the relaxed lattice by half a cell per
/// row; the side boundaries hold their columns, so over many rows the lattice turns near the
/// sides and its rows crowd into the cut corner (seven-sided at 0.8 m rows: the rows by its
/// 104° corner folded, min q 0.005). Bands of this height bound that shear to three cells and
/// leave M3 one diagonal direction over each band; 4 to 8 rows measured alike there (min q
/// 0.74-0.75, mean q 0.988-0.992), 2 and 3 rows approach M4.
const M3_BAND_ROWS: f64 = 6.0;

impl Builder<'_> {
    fn idx(&self, r: usize, c: usize) -> u32 {
        self.m.index(r, c)
    }

    /// Column `c + d` or `None` past an open side.
    fn col(&self, c: usize, d: isize) -> Option<usize> {
        let cols = self.m.cols as isize;
        let k = c as isize + d;
        if self.m.periodic {
            Some(k.rem_euclid(cols) as usize)
        } else if (0..cols).contains(&k) {
            Some(k as usize)
        } else {
            None
        }
    }

    fn row(&self, r: usize, d: isize) -> Option<usize> {
        let k = r as isize + d;
        (0..self.m.rows as isize).contains(&k).then_some(k as usize)
    }

    fn at(&self, r: usize, c: usize, dr: isize, dc: isize) -> Option<u32> {
        Some(self.idx(self.row(r, dr)?, self.col(c, dc)?))
    }

    fn is_interior(&self, r: usize, c: usize) -> bool {
        r > 0 && r + 1 < self.m.rows && (self.m.periodic || (c > 0 && c + 1 < self.m.cols))
    }

    fn all_nodes(&self, cells: Vec<Cell>, lines: Vec<[u32; 3]>) -> ConnectedGrid {
        let matrix_node = self.m.coordinates();
        ConnectedGrid {
            grid: Grid {
                nodes: self.m.positions.clone(),
                cells,
            },
            matrix_node,
            lines,
        }
    }

    fn m1(&self) -> ConnectedGrid {
        let mut grid = self.m.quad_grid();
        let cells = std::mem::take(&mut grid.cells);
        let mut lines = Vec::new();
        for r in 0..self.m.rows {
            for c in 0..self.m.cols {
                if !self.is_interior(r, c) {
                    continue;
                }
                let v = self.idx(r, c);
                lines.extend(self.line(r, c, (0, -1), (0, 1), v));
                lines.extend(self.line(r, c, (-1, 0), (1, 0), v));
            }
        }
        self.all_nodes(cells, lines)
    }

    fn line(
        &self,
        r: usize,
        c: usize,
        a: (isize, isize),
        b: (isize, isize),
        v: u32,
    ) -> Option<[u32; 3]> {
        Some([self.at(r, c, a.0, a.1)?, v, self.at(r, c, b.0, b.1)?])
    }

    /// The angle (radians) of the outline at corner node `(r, c)` between its neighbours
    /// along its row and column.
    fn corner_angle(&self, r: usize, c: usize) -> f64 {
        let (rn, cn) = (
            if r == 0 { 1 } else { r - 1 },
            if c == 0 { 1 } else { c - 1 },
        );
        let p = self.m.at(r, c);
        (self.m.at(rn, c) - p).angle_between(self.m.at(r, cn) - p)
    }

    /// Corner handling of the triangle patterns: an end cell row leaning rising splits the
    /// patch corner at its lower left or upper right by a diagonal and cuts its other corner
    /// off with one triangle holding the whole corner angle. An obtuse corner
    /// cut that way is a sliver and its cutting diagonal drags the outline nodes into the
    /// corner, so the first and the last cell row lean whichever way splits the more obtuse
    /// of their two corners (when the cut one is more obtuse than the split one by
    /// [`CORNER_LEAN_MARGIN`], and for M3 also over [`CORNER_OBTUSE_CUT`]). Any lean per cell row
    /// keeps every interior node at valence 6, so this costs no singular vertex.
    fn end_rows_for_corners(&self, alternate: bool) -> [Option<bool>; 2] {
        let (rows, cols) = (self.m.rows, self.m.cols);
        if self.m.periodic || rows < 3 || cols < 2 {
            return [None, None];
        }
        let last = rows - 2;
        // Row 0 rising splits (0, 0) and cuts (0, cols-1); the last row rising splits
        // (rows-1, cols-1) and cuts (rows-1, 0).
        let lean = |split_if_rising: f64, split_if_falling: f64, pattern: bool| {
            let worse = |cut: f64, split: f64| {
                (alternate || cut > CORNER_OBTUSE_CUT) && cut > split + CORNER_LEAN_MARGIN
            };
            if pattern && worse(split_if_falling, split_if_rising) {
                Some(false)
            } else if !pattern && worse(split_if_rising, split_if_falling) {
                Some(true)
            } else {
                None
            }
        };
        let first = lean(
            self.corner_angle(0, 0),
            self.corner_angle(0, cols - 1),
            self.pattern_rising(0, alternate),
        );
        let top = lean(
            self.corner_angle(rows - 1, cols - 1),
            self.corner_angle(rows - 1, 0),
            self.pattern_rising(last, alternate),
        );
        [first, top]
    }

    /// How many lean bands M3's cell rows form. One lean where it splits or cuts only corners
    /// up to [`CORNER_OBTUSE_CUT`]; the two halves of the rows where the end rows chose
    /// different leans for their corners; and bands of about [`M3_BAND_ROWS`] rows (an odd
    /// count when both end rows lean alike, an even one when not) where an end row still cuts a
    /// corner over [`CORNER_OBTUSE_CUT`]. Whole rows change lean, so interior nodes keep valence
    /// 6 (a lean change inside a row would leave a valence 5 and a 7 at each end of the seam).
    fn m3_bands(&self) -> usize {
        let (rows, cols) = (self.m.rows, self.m.cols);
        if self.m.periodic || rows < 3 || cols < 2 {
            return 1;
        }
        let cell_rows = rows - 1;
        let (first, last) = (self.end_lean(0), self.end_lean(1));
        let halves = if first == last { 1 } else { 2 };
        // Row 0 rising cuts (0, cols-1), falling (0, 0); the last row rising cuts
        // (rows-1, 0), falling (rows-1, cols-1).
        let cut_first = self.corner_angle(0, if first { cols - 1 } else { 0 });
        let cut_last = self.corner_angle(rows - 1, if last { 0 } else { cols - 1 });
        if cut_first.max(cut_last) <= CORNER_OBTUSE_CUT {
            return halves;
        }
        let mut bands = (cell_rows as f64 / M3_BAND_ROWS).round().max(1.0) as usize;
        if (bands % 2 == 1) != (first == last) {
            bands += 1;
        }
        while bands > cell_rows {
            bands -= 2;
        }
        bands.max(halves)
    }

    /// The lean of the first (`end` 0) or the last (`end` 1) cell row of M3.
    fn end_lean(&self, end: usize) -> bool {
        self.end_rows[end].unwrap_or(self.rising_first)
    }

    /// Whether cell row `r` has rising diagonals `(r,c)-(r+1,c+1)`.
    ///
    /// M4 overrides only its end rows. M3's lattice shears the same way everywhere, so a lean
    /// chosen for a corner holds the band of rows nearer that corner ([`Builder::m3_bands`]):
    /// a lone flipped end row would still leave the rows below it wanting a sharp corner where
    /// the patch has an obtuse one.
    fn rising(&self, r: usize, alternate: bool) -> bool {
        if alternate {
            let cell_rows = self.m.rows.saturating_sub(1);
            if let (Some(lean), true) = (self.end_rows[0], r < 1) {
                return lean;
            }
            if let (Some(lean), true) = (self.end_rows[1], r + 1 >= cell_rows) {
                return lean;
            }
            return self.pattern_rising(r, alternate);
        }
        let band = self.m3_band(r);
        // Band 0 leans like the first row; the count's parity makes the last band lean like
        // the last row.
        (band % 2 == 0) == self.end_lean(0)
    }

    /// The band of M3 cell row `r`: band `k` starts at row `floor(k x cell_rows / bands)`.
    fn m3_band(&self, r: usize) -> usize {
        let cell_rows = self.m.rows.saturating_sub(1).max(1);
        (((r + 1) * self.bands).saturating_sub(1) / cell_rows).min(self.bands - 1)
    }

    /// The pattern's own lean of cell row `r`.
    fn pattern_rising(&self, r: usize, alternate: bool) -> bool {
        if alternate {
            (r % 2 == 0) == self.rising_first
        } else {
            self.rising_first
        }
    }

    fn triangles(&self, alternate: bool) -> ConnectedGrid {
        let mut cells = Vec::with_capacity(2 * (self.m.rows - 1) * self.m.cell_cols());
        for r in 0..self.m.rows - 1 {
            let rising = self.rising(r, alternate);
            for c in 0..self.m.cell_cols() {
                let c1 = self.m.next_col(c);
                let (a, b, cc, d) = (
                    self.idx(r, c),
                    self.idx(r, c1),
                    self.idx(r + 1, c1),
                    self.idx(r + 1, c),
                );
                if rising {
                    cells.push(Cell::Tri([a, b, cc]));
                    cells.push(Cell::Tri([a, cc, d]));
                } else {
                    cells.push(Cell::Tri([a, b, d]));
                    cells.push(Cell::Tri([b, cc, d]));
                }
            }
        }
        let mut lines = Vec::new();
        for r in 0..self.m.rows {
            for c in 0..self.m.cols {
                if !self.is_interior(r, c) {
                    continue;
                }
                let v = self.idx(r, c);
                lines.extend(self.line(r, c, (0, -1), (0, 1), v));
                // Upper neighbours come from cell row r, lower ones from cell row r - 1.
                let (ul, ur) = if self.rising(r, alternate) {
                    (0, 1)
                } else {
                    (-1, 0)
                };
                let (ll, lr) = if self.rising(r - 1, alternate) {
                    (-1, 0)
                } else {
                    (0, 1)
                };
                lines.extend(self.line(r, c, (1, ul), (-1, lr), v));
                lines.extend(self.line(r, c, (1, ur), (-1, ll), v));
            }
        }
        self.all_nodes(cells, lines)
    }

    fn m2(&self) -> ConnectedGrid {
        let (rows, cols) = (self.m.rows, self.m.cols);
        let is_corner = |r: usize, c: usize| {
            !self.m.periodic && (r == 0 || r + 1 == rows) && (c == 0 || c + 1 == cols)
        };
        // The diamonds' corners are the nodes of the phase's parity (rising: `r + c` even).
        let parity = Pattern::diagrid_parity(if self.rising_first {
            DiagonalPhase::Rising
        } else {
            DiagonalPhase::Falling
        });
        let kept = |r: usize, c: usize| (r + c) % 2 == parity;
        let keep = |r: usize, c: usize| kept(r, c) || is_corner(r, c);
        let mut new_index = vec![u32::MAX; rows * cols];
        let mut nodes = Vec::new();
        let mut matrix_node = Vec::new();
        for r in 0..rows {
            for c in 0..cols {
                if keep(r, c) {
                    new_index[r * cols + c] = nodes.len() as u32;
                    nodes.push(self.m.at(r, c));
                    matrix_node.push((r as u32, c as u32));
                }
            }
        }
        let id = |r: usize, c: usize| new_index[r * cols + c];
        let mut cells = Vec::new();
        // Diamonds centred on the nodes of the other parity. On the outline such a node's
        // diamond is cut in half: its three neighbours make one triangle and the node is left
        // out (the outline edge joins its two neighbours along the side); such a corner is
        // kept and closes its quarter diamond with its two neighbours.
        for r in 0..rows {
            for c in 0..cols {
                if kept(r, c) {
                    continue;
                }
                let ring = [
                    self.row(r, -1).map(|rr| id(rr, c)),
                    self.col(c, 1).map(|cc| id(r, cc)),
                    self.row(r, 1).map(|rr| id(rr, c)),
                    self.col(c, -1).map(|cc| id(r, cc)),
                ];
                let present: Vec<u32> = ring.iter().flatten().copied().collect();
                match present.len() {
                    4 => cells.push(Cell::Quad([present[0], present[1], present[2], present[3]])),
                    3 => {
                        // Counter-clockwise from the neighbour after the missing one.
                        let gap = ring.iter().position(Option::is_none).unwrap_or(0);
                        let tri: Vec<u32> = (1..4).filter_map(|k| ring[(gap + k) % 4]).collect();
                        cells.push(Cell::Tri([tri[0], tri[1], tri[2]]));
                    }
                    2 => {
                        let first = ring
                            .iter()
                            .enumerate()
                            .find(|(k, x)| x.is_some() && ring[(k + 3) % 4].is_none());
                        if let Some((k, _)) = first {
                            if let (Some(a), Some(b)) = (ring[k], ring[(k + 1) % 4]) {
                                cells.push(Cell::Tri([id(r, c), a, b]));
                            }
                        }
                    }
                    _ => {}
                }
            }
        }
        // Even outline nodes next to an odd outline corner are already covered; the even
        // corners need nothing. Lines run along the diagonals through interior kept nodes.
        let mut lines = Vec::new();
        for r in 1..rows.saturating_sub(1) {
            for c in 0..cols {
                if !kept(r, c) || !self.is_interior(r, c) {
                    continue;
                }
                let v = id(r, c);
                for (a, b) in [((-1, -1), (1, 1)), ((-1, 1), (1, -1))] {
                    let pa = self
                        .row(r, a.0)
                        .zip(self.col(c, a.1))
                        .map(|(rr, cc)| id(rr, cc));
                    let pb = self
                        .row(r, b.0)
                        .zip(self.col(c, b.1))
                        .map(|(rr, cc)| id(rr, cc));
                    if let (Some(pa), Some(pb)) = (pa, pb) {
                        if pa != u32::MAX && pb != u32::MAX {
                            lines.push([pa, v, pb]);
                        }
                    }
                }
            }
        }
        ConnectedGrid {
            grid: Grid { nodes, cells },
            matrix_node,
            lines,
        }
    }
}
