//! The schedule's options.

use std::borrow::Cow;

use serde::{Deserialize, Serialize};

/// Options of [`crate::schedule`].
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct ScheduleOptions {
    /// The fabrication tolerances at which distinct member lengths are counted, model units
    /// ([`crate::LengthGroups`]), each finite and `>= 0`, any number of them.
    ///
    /// Default value: [`ScheduleOptions::DEFAULT_TOLERANCES`], 1 mm and 5 mm for a model in
    /// metres (as every built-in example is).
    pub tolerances: Cow<'static, [f64]>,
    /// Number of equal bins of the member-length histogram, over `[min, max]`; `1..=`
    /// [`ScheduleOptions::MAX_BINS`].
    ///
    /// Default value: [`ScheduleOptions::DEFAULT_LENGTH_BINS`] (20).
    pub length_bins: usize,
    /// Number of equal bins of the angle histogram, over `[0°, 180°]`; `1..=`
    /// [`ScheduleOptions::MAX_BINS`].
    ///
    /// Default value: [`ScheduleOptions::DEFAULT_ANGLE_BINS`] (36, 5° each).
    pub angle_bins: usize,
}

impl ScheduleOptions {
    /// Default tolerances: 0.001 and 0.005 (1 mm and 5 mm in metres).
    pub const DEFAULT_TOLERANCES: &'static [f64] = &[0.001, 0.005];
    /// Default number of member-length bins.
    pub const DEFAULT_LENGTH_BINS: usize = 20;
    /// Default number of angle bins.
    pub const DEFAULT_ANGLE_BINS: usize = 36;
    /// The most bins a histogram may have (a bin count is a picture's resolution, not a
    /// memory request).
    pub const MAX_BINS: usize = 100_000;

    /// The default options.
    pub const DEFAULT: Self = Self {
        tolerances: Cow::Borrowed(Self::DEFAULT_TOLERANCES),
        length_bins: Self::DEFAULT_LENGTH_BINS,
        angle_bins: Self::DEFAULT_ANGLE_BINS,
    };

    /// With these tolerances (model units).
    pub fn with_tolerances(mut self, tolerances: impl Into<Vec<f64>>) -> Self {
        self.tolerances = Cow::Owned(tolerances.into());
        self
    }

    /// With this many member-length bins.
    pub fn with_length_bins(mut self, bins: usize) -> Self {
        self.length_bins = bins;
        self
    }

    /// With this many angle bins.
    pub fn with_angle_bins(mut self, bins: usize) -> Self {
        self.angle_bins = bins;
        self
    }
}

impl Default for ScheduleOptions {
    fn default() -> Self {
        Self::DEFAULT
    }
}
