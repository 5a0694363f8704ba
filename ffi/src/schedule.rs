//! The member and node schedule of a grid (`springgrid-schedule`): member lengths and their
//! distinct groups at fabrication tolerances, node valences and angles, cell areas and quad
//! planarity.

use std::borrow::Cow;

use springgrid::{Schedule, ScheduleOptions};

use crate::boundary::{Error, ffi_boundary, sg_status};
use crate::grid::sg_grid;
use crate::ptr::{self, InputStruct, Out};

/// Options of `sg_schedule_new` (the tolerances are an argument of their own).
#[repr(C)]
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct sg_schedule_options {
    /// Equal bins of the member-length histogram over `[min, max]`, 1 to 100000. Default 20.
    pub length_bins: usize,
    /// Equal bins of the angle histogram over `[0, 180]` degrees, 1 to 100000. Default 36.
    pub angle_bins: usize,
}

impl InputStruct for sg_schedule_options {
    const NAME: &'static str = "sg_schedule_options";
    const BOOLS: &'static [(usize, &'static str)] = &[];
}

/// The default schedule options.
#[unsafe(no_mangle)]
pub extern "C" fn sg_schedule_options_default() -> sg_schedule_options {
    ffi_boundary!(value DEFAULT_OPTIONS, { DEFAULT_OPTIONS })
}

const DEFAULT_OPTIONS: sg_schedule_options = sg_schedule_options {
    length_bins: ScheduleOptions::DEFAULT_LENGTH_BINS,
    angle_bins: ScheduleOptions::DEFAULT_ANGLE_BINS,
};

/// The numbers of a schedule. Lengths and areas in model units, angles in degrees. A
/// statistic with no samples (no members, no angles, no quads) is NaN.
#[repr(C)]
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct sg_schedule_summary {
    /// Number of members (unique cell edges).
    pub member_count: usize,
    /// Shortest member.
    pub length_min: f64,
    /// Mean member length.
    pub length_mean: f64,
    /// Longest member.
    pub length_max: f64,
    /// Sample standard deviation of the member lengths.
    pub length_std: f64,
    /// Coefficient of variation of the member lengths, std / mean.
    pub length_cv: f64,
    /// Number of bins of the member-length histogram (over `[length_min, length_max]`).
    pub length_bins: usize,
    /// Number of tolerances the distinct lengths were counted at.
    pub tolerance_count: usize,
    /// Number of nodes.
    pub node_count: usize,
    /// Smallest valence of a node.
    pub valence_min: u32,
    /// Largest valence of a node.
    pub valence_max: u32,
    /// Number of angles between consecutive members (cell corners).
    pub angle_count: usize,
    /// Smallest angle.
    pub angle_min: f64,
    /// Mean angle.
    pub angle_mean: f64,
    /// Largest angle.
    pub angle_max: f64,
    /// Number of bins of the angle histogram (over `[0, 180]`).
    pub angle_bins: usize,
    /// Number of cells.
    pub cell_count: usize,
    /// Sum of the cell areas.
    pub area_total: f64,
    /// Smallest cell area.
    pub area_min: f64,
    /// Mean cell area.
    pub area_mean: f64,
    /// Largest cell area.
    pub area_max: f64,
    /// Number of quads with a planarity.
    pub planarity_count: usize,
    /// Mean quad planarity (distance between the diagonals over their mean length).
    pub planarity_mean: f64,
    /// Largest quad planarity.
    pub planarity_max: f64,
}

/// A grid's schedule (opaque). Immutable after creation; shareable across threads. Free with
/// `sg_schedule_free`.
#[derive(Debug)]
pub struct sg_schedule {
    schedule: Schedule,
    summary: sg_schedule_summary,
    members: Vec<u32>,
    tolerances: Vec<f64>,
    distinct: Vec<usize>,
    node_min_angle: Vec<f64>,
    cell_planarity: Vec<f64>,
}

impl From<Schedule> for sg_schedule {
    fn from(s: Schedule) -> Self {
        let nan = |x: Option<f64>| x.unwrap_or(f64::NAN);
        let summary = sg_schedule_summary {
            member_count: s.members.len(),
            length_min: nan(s.length.min),
            length_mean: nan(s.length.mean),
            length_max: nan(s.length.max),
            length_std: nan(s.length.std),
            length_cv: nan(s.length.cv),
            length_bins: s.length_histogram.counts.len(),
            tolerance_count: s.length_groups.len(),
            node_count: s.node_valence.len(),
            valence_min: s.node_valence.iter().copied().min().unwrap_or(0),
            valence_max: s.node_valence.iter().copied().max().unwrap_or(0),
            angle_count: s.angle.count,
            angle_min: nan(s.angle.min),
            angle_mean: nan(s.angle.mean),
            angle_max: nan(s.angle.max),
            angle_bins: s.angle_histogram.counts.len(),
            cell_count: s.cell_area.len(),
            area_total: s.total_area,
            area_min: nan(s.area.min),
            area_mean: nan(s.area.mean),
            area_max: nan(s.area.max),
            planarity_count: s.planarity.count,
            planarity_mean: nan(s.planarity.mean),
            planarity_max: nan(s.planarity.max),
        };
        Self {
            summary,
            members: s.members.iter().flat_map(|&(a, b)| [a, b]).collect(),
            tolerances: s.length_groups.iter().map(|g| g.tolerance).collect(),
            distinct: s.length_groups.iter().map(|g| g.count()).collect(),
            node_min_angle: s.node_min_angle.iter().map(|&a| nan(a)).collect(),
            cell_planarity: s.cell_planarity.iter().map(|&p| nan(p)).collect(),
            schedule: s,
        }
    }
}

/// Computes the schedule of `grid`. `options` NULL means the defaults. `tolerances` holds
/// `tolerance_count` fabrication tolerances (model units, each finite and `>= 0`) at which
/// distinct member lengths are counted; NULL means the defaults 0.001 and 0.005 (1 mm and
/// 5 mm in metres) and then `tolerance_count` must be 0. On success `*out` receives a
/// schedule the caller frees with `sg_schedule_free`. Cost `O(E log E + C)`.
///
/// "Distinct lengths at tolerance t": the sorted lengths are grouped greedily, the shortest
/// ungrouped member opening a group that takes every length up to its own plus t; the count
/// never grows with t. The angles at a node are its cells' corner angles (between two
/// consecutive members).
///
/// Returns `SG_NULL_POINTER` for a NULL `grid` or `out`; `SG_INVALID_ARGUMENT` for a
/// negative or non-finite tolerance, a bin count outside 1..100000; `SG_NULL_POINTER` for a
/// NULL `tolerances` with a non-zero count.
#[unsafe(no_mangle)]
pub extern "C" fn sg_schedule_new(
    grid: *const sg_grid,
    options: *const sg_schedule_options,
    tolerances: *const f64,
    tolerance_count: usize,
    out: *mut *mut sg_schedule,
) -> sg_status {
    ffi_boundary!({
        // SAFETY: a live handle by the caller's contract.
        let g = unsafe { ptr::handle(grid, "grid")? };
        let out = Out::new(out, "out")?;
        // SAFETY: NULL or an initialised struct by the caller's contract.
        let o = unsafe { ptr::struct_or(options, DEFAULT_OPTIONS)? };
        let tolerances = if tolerances.is_null() {
            if tolerance_count != 0 {
                return Err(Error::null("tolerances"));
            }
            Cow::Borrowed(ScheduleOptions::DEFAULT_TOLERANCES)
        } else {
            // SAFETY: `tolerance_count` doubles at `tolerances` by the caller's contract.
            Cow::Owned(
                unsafe { ptr::required(tolerances, tolerance_count, "tolerances")? }.to_vec(),
            )
        };
        let options = ScheduleOptions {
            tolerances,
            length_bins: o.length_bins,
            angle_bins: o.angle_bins,
        };
        let s = springgrid::scheduling::schedule(&g.grid, &options)
            .map_err(|e| Error::invalid(e.to_string()))?;
        ptr::give(out, sg_schedule::from(s));
        Ok(())
    })
}

/// Writes the schedule's numbers to `*out`.
///
/// Returns `SG_NULL_POINTER` for a NULL argument.
#[unsafe(no_mangle)]
pub extern "C" fn sg_schedule_get_summary(
    schedule: *const sg_schedule,
    out: *mut sg_schedule_summary,
) -> sg_status {
    ffi_boundary!({
        // SAFETY: a live handle by the caller's contract.
        let s = unsafe { ptr::handle(schedule, "schedule")? };
        Out::new(out, "out")?.write(s.summary);
        Ok(())
    })
}

/// Copies the members out, `2 * member_count` node indices `a b` (`a < b`, sorted), the
/// order of every per-member array (two-call pattern).
///
/// Returns `SG_NULL_POINTER` for a NULL `schedule` or `needed`.
#[unsafe(no_mangle)]
pub extern "C" fn sg_schedule_members(
    schedule: *const sg_schedule,
    buf: *mut u32,
    len: usize,
    needed: *mut usize,
) -> sg_status {
    ffi_boundary!({
        // SAFETY: a live handle by the caller's contract.
        let s = unsafe { ptr::handle(schedule, "schedule")? };
        // SAFETY: `buf` writable for `len` elements by the caller's contract.
        unsafe { ptr::copy_slice(&s.members, buf, len, needed, "members") }
    })
}

/// Copies each member's length out, `member_count` doubles (two-call pattern).
///
/// Returns `SG_NULL_POINTER` for a NULL `schedule` or `needed`.
#[unsafe(no_mangle)]
pub extern "C" fn sg_schedule_member_lengths(
    schedule: *const sg_schedule,
    buf: *mut f64,
    len: usize,
    needed: *mut usize,
) -> sg_status {
    ffi_boundary!({
        // SAFETY: a live handle by the caller's contract.
        let s = unsafe { ptr::handle(schedule, "schedule")? };
        // SAFETY: `buf` writable for `len` elements by the caller's contract.
        unsafe {
            ptr::copy_slice(
                &s.schedule.member_length,
                buf,
                len,
                needed,
                "member lengths",
            )
        }
    })
}

/// Copies the member-length histogram out, `length_bins` counts over
/// `[length_min, length_max]` in equal bins, summing to `member_count` (two-call pattern).
///
/// Returns `SG_NULL_POINTER` for a NULL `schedule` or `needed`.
#[unsafe(no_mangle)]
pub extern "C" fn sg_schedule_length_histogram(
    schedule: *const sg_schedule,
    buf: *mut usize,
    len: usize,
    needed: *mut usize,
) -> sg_status {
    ffi_boundary!({
        // SAFETY: a live handle by the caller's contract.
        let s = unsafe { ptr::handle(schedule, "schedule")? };
        // SAFETY: `buf` writable for `len` elements by the caller's contract.
        unsafe {
            ptr::copy_slice(
                &s.schedule.length_histogram.counts,
                buf,
                len,
                needed,
                "length histogram",
            )
        }
    })
}

/// Copies the tolerances out, `tolerance_count` doubles, in the order given (two-call
/// pattern).
///
/// Returns `SG_NULL_POINTER` for a NULL `schedule` or `needed`.
#[unsafe(no_mangle)]
pub extern "C" fn sg_schedule_tolerances(
    schedule: *const sg_schedule,
    buf: *mut f64,
    len: usize,
    needed: *mut usize,
) -> sg_status {
    ffi_boundary!({
        // SAFETY: a live handle by the caller's contract.
        let s = unsafe { ptr::handle(schedule, "schedule")? };
        // SAFETY: `buf` writable for `len` elements by the caller's contract.
        unsafe { ptr::copy_slice(&s.tolerances, buf, len, needed, "tolerances") }
    })
}

/// Copies the number of distinct member lengths at each tolerance out, `tolerance_count`
/// counts (two-call pattern).
///
/// Returns `SG_NULL_POINTER` for a NULL `schedule` or `needed`.
#[unsafe(no_mangle)]
pub extern "C" fn sg_schedule_distinct_lengths(
    schedule: *const sg_schedule,
    buf: *mut usize,
    len: usize,
    needed: *mut usize,
) -> sg_status {
    ffi_boundary!({
        // SAFETY: a live handle by the caller's contract.
        let s = unsafe { ptr::handle(schedule, "schedule")? };
        // SAFETY: `buf` writable for `len` elements by the caller's contract.
        unsafe { ptr::copy_slice(&s.distinct, buf, len, needed, "distinct lengths") }
    })
}

/// Copies each node's valence out, `node_count` counts of members (two-call pattern).
///
/// Returns `SG_NULL_POINTER` for a NULL `schedule` or `needed`.
#[unsafe(no_mangle)]
pub extern "C" fn sg_schedule_node_valence(
    schedule: *const sg_schedule,
    buf: *mut u32,
    len: usize,
    needed: *mut usize,
) -> sg_status {
    ffi_boundary!({
        // SAFETY: a live handle by the caller's contract.
        let s = unsafe { ptr::handle(schedule, "schedule")? };
        // SAFETY: `buf` writable for `len` elements by the caller's contract.
        unsafe { ptr::copy_slice(&s.schedule.node_valence, buf, len, needed, "node valence") }
    })
}

/// Copies each node's smallest angle between consecutive members out, `node_count`
/// doubles, degrees; NaN for a node no cell uses (two-call pattern).
///
/// Returns `SG_NULL_POINTER` for a NULL `schedule` or `needed`.
#[unsafe(no_mangle)]
pub extern "C" fn sg_schedule_node_min_angle(
    schedule: *const sg_schedule,
    buf: *mut f64,
    len: usize,
    needed: *mut usize,
) -> sg_status {
    ffi_boundary!({
        // SAFETY: a live handle by the caller's contract.
        let s = unsafe { ptr::handle(schedule, "schedule")? };
        // SAFETY: `buf` writable for `len` elements by the caller's contract.
        unsafe { ptr::copy_slice(&s.node_min_angle, buf, len, needed, "node min angle") }
    })
}

/// Copies the angle histogram out, `angle_bins` counts over `[0, 180]` degrees in equal
/// bins, summing to `angle_count` (two-call pattern).
///
/// Returns `SG_NULL_POINTER` for a NULL `schedule` or `needed`.
#[unsafe(no_mangle)]
pub extern "C" fn sg_schedule_angle_histogram(
    schedule: *const sg_schedule,
    buf: *mut usize,
    len: usize,
    needed: *mut usize,
) -> sg_status {
    ffi_boundary!({
        // SAFETY: a live handle by the caller's contract.
        let s = unsafe { ptr::handle(schedule, "schedule")? };
        // SAFETY: `buf` writable for `len` elements by the caller's contract.
        unsafe {
            ptr::copy_slice(
                &s.schedule.angle_histogram.counts,
                buf,
                len,
                needed,
                "angle histogram",
            )
        }
    })
}

/// Copies each cell's area out, `cell_count` doubles (two-call pattern).
///
/// Returns `SG_NULL_POINTER` for a NULL `schedule` or `needed`.
#[unsafe(no_mangle)]
pub extern "C" fn sg_schedule_cell_area(
    schedule: *const sg_schedule,
    buf: *mut f64,
    len: usize,
    needed: *mut usize,
) -> sg_status {
    ffi_boundary!({
        // SAFETY: a live handle by the caller's contract.
        let s = unsafe { ptr::handle(schedule, "schedule")? };
        // SAFETY: `buf` writable for `len` elements by the caller's contract.
        unsafe { ptr::copy_slice(&s.schedule.cell_area, buf, len, needed, "cell area") }
    })
}

/// Copies each cell's planarity out, `cell_count` doubles: for a quad the distance
/// between its diagonals over their mean length, NaN for a triangle or a collapsed quad
/// (two-call pattern).
///
/// Returns `SG_NULL_POINTER` for a NULL `schedule` or `needed`.
#[unsafe(no_mangle)]
pub extern "C" fn sg_schedule_cell_planarity(
    schedule: *const sg_schedule,
    buf: *mut f64,
    len: usize,
    needed: *mut usize,
) -> sg_status {
    ffi_boundary!({
        // SAFETY: a live handle by the caller's contract.
        let s = unsafe { ptr::handle(schedule, "schedule")? };
        // SAFETY: `buf` writable for `len` elements by the caller's contract.
        unsafe { ptr::copy_slice(&s.cell_planarity, buf, len, needed, "cell planarity") }
    })
}

/// Copies each member's length group at tolerance number `tolerance_index` out,
/// `member_count` group indices (group 0 the shortest), two-call pattern.
///
/// Returns `SG_NULL_POINTER` for a NULL `schedule` or `needed`; `SG_INVALID_ARGUMENT` for
/// `tolerance_index >= tolerance_count`.
#[unsafe(no_mangle)]
pub extern "C" fn sg_schedule_member_groups(
    schedule: *const sg_schedule,
    tolerance_index: usize,
    buf: *mut u32,
    len: usize,
    needed: *mut usize,
) -> sg_status {
    ffi_boundary!({
        // SAFETY: a live handle by the caller's contract.
        let s = unsafe { ptr::handle(schedule, "schedule")? };
        let groups = s
            .schedule
            .length_groups
            .get(tolerance_index)
            .ok_or_else(|| {
                Error::invalid(format!(
                    "tolerance_index {tolerance_index}: the schedule has {} tolerances",
                    s.tolerances.len()
                ))
            })?;
        // SAFETY: `buf` writable for `len` indices by the caller's contract.
        unsafe { ptr::copy_slice(&groups.member_group, buf, len, needed, "member groups") }
    })
}

/// Frees a schedule. NULL is fine.
#[unsafe(no_mangle)]
pub extern "C" fn sg_schedule_free(schedule: *mut sg_schedule) {
    ffi_boundary!(value(), {
        // SAFETY: NULL or a live handle from this library, freed once, by the caller's contract.
        unsafe { ptr::free(schedule) }
    })
}
