//! Node connection on its own: a node matrix joined into one pattern.

use springgrid::NodeMatrix;
use springgrid::connection::connect;

use crate::boundary::{Error, ffi_boundary, sg_status};
use crate::grid::{SG_NO_NODE, sg_grid};
use crate::options::sg_connect_options;
use crate::ptr::{self, Out};

/// Connects the `rows x cols` node matrix `positions` (row-major, `3 * rows * cols` doubles,
/// node `(r, c)` at `3 * (r * cols + c)`, only read during the call) into the pattern of
/// `options` (NULL for the defaults: M4, rising). `periodic` closes the columns into a ring
/// (column `cols - 1` is followed by column 0). On success `*out` receives a grid with its
/// grid lines and matrix positions, which the caller frees with `sg_grid_free`.
///
/// Returns `SG_NULL_POINTER` for a NULL `positions` or `out`; `SG_INVALID_ARGUMENT` for a
/// matrix smaller than 2 x 2, more than `SG_NO_NODE - 1` nodes, a NaN coordinate, an unknown
/// pattern or phase, or an M2 ring with an odd column count.
#[unsafe(no_mangle)]
pub extern "C" fn sg_connect(
    positions: *const f64,
    rows: usize,
    cols: usize,
    periodic: bool,
    options: *const sg_connect_options,
    out: *mut *mut sg_grid,
) -> sg_status {
    ffi_boundary!({
        let out = Out::new(out, "out")?;
        let count = rows
            .checked_mul(cols)
            .filter(|&n| n < SG_NO_NODE as usize)
            .ok_or_else(|| {
                Error::invalid(format!(
                    "a {rows} x {cols} matrix has too many nodes for 32-bit indices"
                ))
            })?;
        // SAFETY: `3 * rows * cols` doubles at `positions` by the caller's contract.
        let points = unsafe { ptr::read_points(positions, count, "positions")? };
        ptr::finite(&points, "positions")?;
        // SAFETY: NULL or an initialised struct by the caller's contract.
        let options =
            unsafe { ptr::struct_or(options, crate::options::sg_connect_options_default())? };
        let options = options.to_rust()?;
        let matrix = NodeMatrix {
            rows,
            cols,
            periodic,
            positions: points,
        };
        let c = connect(&matrix, &options)?;
        ptr::give(
            out,
            sg_grid {
                grid: c.grid,
                lines: c.lines,
                matrix_node: c.matrix_node,
            },
        );
        Ok(())
    })
}
