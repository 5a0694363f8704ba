//! The quality indexes of any grid (paper section 8): per-cell q, per-vertex delta and their
//! statistics.

use springgrid::QualityReport;
use springgrid::quality::try_evaluate;

use crate::boundary::{Result, ffi_boundary, sg_status};
use crate::grid::sg_grid;
use crate::ptr::{self, Out};

/// The numbers of a quality report. A statistic with no samples (no cells, no edges, no
/// regular interior vertex) is NaN.
#[repr(C)]
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct sg_quality_summary {
    /// Number of nodes.
    pub node_count: usize,
    /// Number of cells.
    pub cell_count: usize,
    /// Number of triangles.
    pub triangle_count: usize,
    /// Number of quads.
    pub quad_count: usize,
    /// Cells naming a missing or non-finite node (0 for a grid from this library).
    pub invalid_cells: usize,
    /// Quads that are non-convex, self-intersecting or folded.
    pub folded_quads: usize,
    /// Mean q, Eq. (23); larger is more regular.
    pub q_mean: f64,
    /// Sample standard deviation of q, Eq. (24).
    pub q_std: f64,
    /// Smallest q.
    pub q_min: f64,
    /// Largest q.
    pub q_max: f64,
    /// Interior vertices (closed fan).
    pub interior_vertices: usize,
    /// Interior vertices of valence 4 or 6 with a fluency index.
    pub regular_vertices: usize,
    /// Interior vertices of another valence.
    pub singular_vertices: usize,
    /// Vertices on the boundary or a hole.
    pub boundary_vertices: usize,
    /// Vertices that cannot be evaluated (non-manifold, degenerate).
    pub non_evaluable_vertices: usize,
    /// Nodes no cell uses.
    pub isolated_nodes: usize,
    /// Mean delta over the regular interior vertices, degrees, Eqs. (25-27); smaller is more fluent.
    pub delta_mean: f64,
    /// Largest delta, degrees.
    pub delta_max: f64,
    /// Number of unique edges.
    pub edge_count: usize,
    /// Mean edge length, model units.
    pub edge_length_mean: f64,
    /// Sample standard deviation of the edge lengths.
    pub edge_length_std: f64,
    /// Shortest edge.
    pub edge_length_min: f64,
    /// Longest edge.
    pub edge_length_max: f64,
}

/// Quality indexes of a grid (opaque). Immutable after creation; shareable across threads.
/// Free with `sg_quality_free`.
#[derive(Debug)]
pub struct sg_quality {
    pub(crate) summary: sg_quality_summary,
    pub(crate) cell_q: Vec<f64>,
    /// NaN where the vertex has no fluency index.
    pub(crate) vertex_delta: Vec<f64>,
}

impl From<&QualityReport> for sg_quality {
    fn from(r: &QualityReport) -> Self {
        let nan = |x: Option<f64>| x.unwrap_or(f64::NAN);
        Self {
            summary: sg_quality_summary {
                node_count: r.node_count,
                cell_count: r.cell_count,
                triangle_count: r.triangle_count,
                quad_count: r.quad_count,
                invalid_cells: r.invalid_cells,
                folded_quads: r.folded_quads,
                q_mean: nan(r.q_mean),
                q_std: nan(r.q_std),
                q_min: nan(r.q_min),
                q_max: nan(r.q_max),
                interior_vertices: r.interior_vertices,
                regular_vertices: r.regular_vertices,
                singular_vertices: r.singular_vertices,
                boundary_vertices: r.boundary_vertices,
                non_evaluable_vertices: r.non_evaluable_vertices,
                isolated_nodes: r.isolated_nodes,
                delta_mean: nan(r.delta_mean),
                delta_max: nan(r.delta_max),
                edge_count: r.edge_count,
                edge_length_mean: nan(r.edge_length_mean),
                edge_length_std: nan(r.edge_length_std),
                edge_length_min: nan(r.edge_length_min),
                edge_length_max: nan(r.edge_length_max),
            },
            cell_q: r.cell_q.clone(),
            vertex_delta: r
                .vertex_fluency
                .iter()
                .map(|f| f.map_or(f64::NAN, |f| f.delta))
                .collect(),
        }
    }
}

impl sg_quality {
    /// # Safety
    /// As [`ptr::copy_out`].
    pub(crate) unsafe fn copy_cell_q(
        &self,
        buf: *mut f64,
        len: usize,
        needed: *mut usize,
    ) -> Result<()> {
        // SAFETY: forwarded contract.
        unsafe { ptr::copy_slice(&self.cell_q, buf, len, needed, "cell q") }
    }

    /// # Safety
    /// As [`ptr::copy_out`].
    pub(crate) unsafe fn copy_vertex_delta(
        &self,
        buf: *mut f64,
        len: usize,
        needed: *mut usize,
    ) -> Result<()> {
        // SAFETY: forwarded contract.
        unsafe { ptr::copy_slice(&self.vertex_delta, buf, len, needed, "vertex delta") }
    }
}

/// Evaluates every quality index of `grid` (triangles, quads or mixed). On success `*out`
/// receives a report the caller frees with `sg_quality_free`. Cost `O(C log C + N)`.
///
/// Returns `SG_NULL_POINTER` for a NULL `grid` or `out`.
#[unsafe(no_mangle)]
pub extern "C" fn sg_evaluate(grid: *const sg_grid, out: *mut *mut sg_quality) -> sg_status {
    ffi_boundary!({
        // SAFETY: a live handle by the caller's contract.
        let g = unsafe { ptr::handle(grid, "grid")? };
        let out = Out::new(out, "out")?;
        let report = try_evaluate(&g.grid)?;
        ptr::give(out, sg_quality::from(&report));
        Ok(())
    })
}

/// Writes the report's numbers to `*out`.
///
/// Returns `SG_NULL_POINTER` for a NULL argument.
#[unsafe(no_mangle)]
pub extern "C" fn sg_quality_get_summary(
    quality: *const sg_quality,
    out: *mut sg_quality_summary,
) -> sg_status {
    ffi_boundary!({
        // SAFETY: a live handle by the caller's contract.
        let q = unsafe { ptr::handle(quality, "quality")? };
        Out::new(out, "out")?.write(q.summary);
        Ok(())
    })
}

/// Copies q of each cell out, `cell_count` doubles in `[0, 1]`, in cell order (two-call pattern).
///
/// Returns `SG_NULL_POINTER` for a NULL `quality` or `needed`.
#[unsafe(no_mangle)]
pub extern "C" fn sg_quality_cell_q(
    quality: *const sg_quality,
    buf: *mut f64,
    len: usize,
    needed: *mut usize,
) -> sg_status {
    ffi_boundary!({
        // SAFETY: a live handle by the caller's contract.
        let q = unsafe { ptr::handle(quality, "quality")? };
        // SAFETY: `buf` writable for `len` doubles by the caller's contract.
        unsafe { q.copy_cell_q(buf, len, needed) }
    })
}

/// Copies delta of each node out, `node_count` doubles, degrees, in node order; NaN where the
/// node has no fluency index (boundary, singular, isolated or non-evaluable nodes). Two-call
/// pattern.
///
/// Returns `SG_NULL_POINTER` for a NULL `quality` or `needed`.
#[unsafe(no_mangle)]
pub extern "C" fn sg_quality_vertex_delta(
    quality: *const sg_quality,
    buf: *mut f64,
    len: usize,
    needed: *mut usize,
) -> sg_status {
    ffi_boundary!({
        // SAFETY: a live handle by the caller's contract.
        let q = unsafe { ptr::handle(quality, "quality")? };
        // SAFETY: `buf` writable for `len` doubles by the caller's contract.
        unsafe { q.copy_vertex_delta(buf, len, needed) }
    })
}

/// Frees a quality report. NULL is fine.
#[unsafe(no_mangle)]
pub extern "C" fn sg_quality_free(quality: *mut sg_quality) {
    ffi_boundary!(value(), {
        // SAFETY: NULL or a live handle from this library, freed once, by the caller's contract.
        unsafe { ptr::free(quality) }
    })
}
