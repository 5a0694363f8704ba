//! Grid filtering (paper sections 7.3 and 7.4): a grid generated over an extended,
//! untrimmed surface is cut down to the trimmed surface by keeping, halving or removing each
//! cell the trim curves cross.
//!
//! # Where it sits in the pipeline
//!
//! surface mesh -> LSCM -> initial grid -> spring-mass relaxation -> node connection ->
//! **filtering** -> final relaxation -> quality.
//!
//! For a surface with internal boundaries (holes, section 7.3) or a complex external
//! boundary (section 7.4), the grid is first generated over the complete four-sided surface
//! and connected into cells. [`filter`] then removes the cells outside the trimmed surface,
//! working in the surface's `(u, v)` parameter plane where the trim curves are closed
//! polygons ([`TrimLoop`]). Its output feeds the final relaxation, which pulls the nodes on
//! the new boundary ([`Filtered::trim_node`]) onto their trim curves.
//!
//! # The rule
//!
//! The kept region `R` is the union of the [`TrimKind::Outline`] loops' insides (the whole
//! plane when there is none) minus the union of the [`TrimKind::Hole`] loops' insides. For
//! each cell, `S_in = area(cell ∩ R)` and `S_out = area(cell) - S_in`, computed exactly: the
//! cell is split into triangles (a quad `ABCD` into `ABD + BCD`, with signed areas so a
//! non-convex quad comes out right) and each loop polygon, concave or not, is clipped by each
//! convex triangle (Sutherland-Hodgman) and measured with the shoelace formula.
//!
//! * Quads, Eq. (18): `S_in/S_out <= 1/3` removes the quad, `> 3` keeps it, and in between
//!   the quad is replaced by one corner triangle.
//! * Triangles, Eq. (19): `S_in/S_out > 1` keeps the triangle, otherwise it goes.
//!
//! The thresholds are [`FilterOptions`] fields with the paper's values as defaults.
//!
//! ## Which corner triangle (Eq. 18, generalised)
//!
//! The paper states the middle case for one configuration only (Fig. 27): the trim crosses
//! `BC` at `E` and `AD` at `F`, `ABEF` is inside, and "if `l_BE/l_BC <= l_AF/l_AD` keep
//! `ABD`" (else, by mirror symmetry, `ABC`). A grid meets trims in every other way too:
//! crossing adjacent sides, either side inside, twice per cell, or a non-square cell. So this
//! crate keeps, of the four corner triangles `ABD`, `BCD`, `ABC`, `CDA` (in that order on
//! ties), the one whose overlap with `R` is largest, among those lying inside the quad
//! (both triangles of their split turning the quad's way). That is the paper's rule where
//! the paper has one. On the unit square with `E = (1, e)`, `F = (0, f)`:
//!
//! * `ABD` and `ABC` share the bottom quarter `ABM` (`M` the centre); `ABD` adds the left
//!   quarter `AMD`, `ABC` the right quarter `BCM`. Mirroring `x -> 1 - x` maps `BCM` onto
//!   `AMD` and the line `FE`, `y = f + (e - f) x`, onto `y = e + (f - e) x`. On the left
//!   half the difference of those lines is `(f - e)(1 - 2x)`, so `R` covers more of `AMD`
//!   than of `BCM` exactly when `e < f`: `ABD` beats `ABC` iff `e <= f` (ties to `ABD`).
//! * `BCD` and `CDA` are the complements of `ABD` and `ABC` in the square, so they cannot
//!   win: `ov(ABD) + ov(ABC) = S_in - ov(CMD) + ov(ABM) >= S_in` (`ov` the overlap with `R`),
//!   because mirroring `y -> 1 - y` maps `R ∩ CMD` into `R ∩ ABM`.
//!
//! A unit test runs the rule over a 21 x 21 grid of `(e, f)` and checks it against the
//! paper's.
//!
//! # Cleanup
//!
//! The final relaxation projects every node on a created boundary onto its trim curve, so a
//! cell with all its boundary nodes on created edges can be flattened onto the curve. After
//! the rule, [`filter`] therefore removes, until nothing changes:
//!
//! * ears: a kept cell with a node no other kept cell uses, whose two edges there are both
//!   boundary edges created by the filtering, and whose own ratio is below
//!   [`FilterOptions::keep_above`] (an ear on the input's own boundary is never touched;
//!   [`FilterOptions::remove_ears`] turns this off);
//! * bow-ties: a node, manifold in the input, where the kept cells form fans touching only
//!   at that node: all fans but the one with the largest total `S_in` go;
//!
//! and finally drops the nodes no cell uses.
//!
//! # Periodic planes
//!
//! On a ring surface the parameter plane wraps in `u`; pass `period = Some(P)`. Cells that
//! straddle the cut are unwrapped, and loops may be given on either side of it.
//!
//! ```
//! use springgrid_filter::{DVec2, FilterOptions, TrimLoop, filter};
//! use springgrid_geometry::{Cell, DVec3, Grid};
//! // A 10 x 10 quad grid over [0, 10]² with a circular hole of radius 3 in the middle.
//! let n = 11;
//! let nodes: Vec<DVec3> = (0..n * n)
//!     .map(|i| DVec3::new((i % n) as f64, (i / n) as f64, 0.0))
//!     .collect();
//! let mut cells = Vec::new();
//! for r in 0..n - 1 {
//!     for c in 0..n - 1 {
//!         let i = (r * n + c) as u32;
//!         cells.push(Cell::Quad([i, i + 1, i + 1 + n as u32, i + n as u32]));
//!     }
//! }
//! let grid = Grid { nodes, cells };
//! let uv: Vec<DVec2> = grid.nodes.iter().map(|p| p.truncate()).collect();
//! let circle: Vec<DVec2> = (0..64)
//!     .map(|k| {
//!         let t = std::f64::consts::TAU * k as f64 / 64.0;
//!         DVec2::new(5.0 + 3.0 * t.cos(), 5.0 + 3.0 * t.sin())
//!     })
//!     .collect();
//! let f = filter(&grid, &uv, &[TrimLoop::hole(circle)], None, &FilterOptions::DEFAULT).unwrap();
//! f.grid.check_invariants().unwrap();
//! assert!(f.grid.cells.len() < 100 && f.grid.cells.len() > 60);
//! assert!(f.trim_node.iter().any(|t| *t == Some(0)));
//! ```
#![forbid(unsafe_code)]

mod cleanup;
mod clip;
mod corners;
mod error;
mod filter;
mod loop_buckets;
mod options;
mod region;
mod rule;
mod shave;
mod trim;
mod validate;

pub use error::FilterError;
pub use filter::{Filtered, filter};
pub use options::FilterOptions;
pub use region::inside_area;
pub use rule::CellFate;
pub use shave::{NodeHold, flat_trim_triangles};
pub use springgrid_geometry::DVec2;
pub use trim::{TrimKind, TrimLoop};
pub use validate::validate_trims;

#[cfg(test)]
mod tests;
