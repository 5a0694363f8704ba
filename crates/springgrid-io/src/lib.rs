//! springgrid's file formats.
//!
//! - In: the architect's surface mesh from OBJ, PLY (ASCII and binary) or STL (ASCII and
//!   binary, corners welded), picked by extension ([`read_surface`]); grids, trim polylines and
//!   anchor points from OBJ ([`read_grid`], [`read_polylines_obj`], [`read_points_obj`]).
//! - Out: grids and planar (flattened) meshes as OBJ with round-trip exact coordinates
//!   ([`write_grid_obj`], [`write_mesh_obj`]), and SVG pictures of grids coloured by the
//!   paper's quality indexes ([`grid_svg`]).
//!
//! Readers stream their input and stop at the caps of [`ReadLimits`] (4 GiB, ten million
//! vertices or triangles, 1 MiB per text line), so an endless or huge input is refused in
//! bounded memory. Readers never panic: bad input is an [`IoError`] naming the file, the line (or byte), what
//! is wrong and how to fix it; surface validation errors pass through as
//! [`IoError::Surface`]. Every `read_*(path)` has a `*_from_str` (or `*_from_bytes`) twin.
//!
//! ```
//! use springgrid_io::{read_grid_from_str, write_grid_obj};
//! let grid = read_grid_from_str("v 0 0 0\nv 1 0 0\nv 0.1 0.7 0\nf 1 2 3\n").unwrap();
//! let mut obj = Vec::new();
//! write_grid_obj(&grid, &mut obj).unwrap();
//! assert_eq!(read_grid_from_str(std::str::from_utf8(&obj).unwrap()).unwrap(), grid);
//! ```
#![forbid(unsafe_code)]

mod colormap;
mod error;
mod histogram_svg;
mod limits;
mod obj;
mod ply;
mod stl;
mod surface;
mod svg;
#[cfg(test)]
mod test_files;
mod weld;

pub use colormap::{
    DELTA_BAD_DEGREES, Q_BAD, Q_GOOD, Rgb, fluency_position, red_yellow_green, regularity_position,
    viridis,
};
pub use error::IoError;
pub use histogram_svg::histogram_svg;
pub use limits::ReadLimits;
pub use obj::{
    read_grid, read_grid_from_str, read_points_obj, read_points_obj_from_str, read_polylines_obj,
    read_polylines_obj_from_str, write_grid_obj, write_mesh_obj,
};
pub use surface::{
    MeshFormat, SurfaceFile, read_surface, read_surface_file, read_surface_from_bytes,
    read_surface_from_reader, read_surface_from_str,
};
pub use svg::{ColourBy, SvgOptions, View, grid_svg};
pub use weld::{weld_points, weld_tolerance};
