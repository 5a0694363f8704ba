//! The member and node schedule of a finished grid, on demand (`springgrid-schedule`).
//!
//! Not part of [`crate::generate`]: the schedule is a read of the final grid that costs
//! `O(E log E + C)` and allocates per-member arrays, so only callers that want it pay for it.

use springgrid_schedule::{Schedule, ScheduleError, ScheduleOptions};

use crate::pipeline::GridResult;

impl GridResult {
    /// The schedule of the final grid (see [`springgrid_schedule::schedule`]): member lengths
    /// and their distinct groups at each tolerance, node valences and angles, cell areas and
    /// quad planarity, in the grid's own (world) units.
    ///
    /// # Errors
    /// [`ScheduleError`] only for bad `options` (a negative or non-finite tolerance, zero
    /// bins): a generated grid always passes the grid checks.
    ///
    /// ```
    /// use springgrid::{Example, GridOptions, GridSize, ScheduleOptions, generate};
    /// let mesh = Example::Patch.mesh(30, 20);
    /// let options = GridOptions::DEFAULT.with_size(GridSize::EdgeLength(6.0));
    /// let r = generate(&mesh, &options, &mut |_, _, _| true).unwrap();
    /// let s = r.schedule(&ScheduleOptions::DEFAULT).unwrap();
    /// assert_eq!(s.members.len(), r.quality.edge_count);
    /// assert!(s.length_groups[1].count() <= s.length_groups[0].count());
    /// ```
    pub fn schedule(&self, options: &ScheduleOptions) -> Result<Schedule, ScheduleError> {
        springgrid_schedule::schedule(&self.grid, options)
    }
}
