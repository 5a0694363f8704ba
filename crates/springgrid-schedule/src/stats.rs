//! Summary statistics and fixed-bin histograms of a list of numbers.

use serde::{Deserialize, Serialize};

/// Count, extremes, mean, sample standard deviation and coefficient of variation of a list.
///
/// Every statistic is `None` for an empty list (so the schedule serializes to JSON `null`
/// rather than NaN).
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, Deserialize)]
pub struct Stats {
    /// Number of values.
    pub count: usize,
    /// Smallest value.
    pub min: Option<f64>,
    /// Arithmetic mean.
    pub mean: Option<f64>,
    /// Largest value.
    pub max: Option<f64>,
    /// Sample standard deviation (`count − 1`, as the quality report's Eq. 24); 0 for one value.
    pub std: Option<f64>,
    /// Coefficient of variation, `std / mean`; `None` when the mean is 0.
    pub cv: Option<f64>,
}

impl Stats {
    /// The statistics of `values`. Cost `O(n)`.
    ///
    /// ```
    /// let s = springgrid_schedule::Stats::of(&[1.0, 2.0, 3.0]);
    /// assert_eq!((s.min, s.mean, s.max, s.std), (Some(1.0), Some(2.0), Some(3.0), Some(1.0)));
    /// assert_eq!(s.cv, Some(0.5));
    /// ```
    pub fn of(values: &[f64]) -> Self {
        if values.is_empty() {
            return Self::default();
        }
        let n = values.len() as f64;
        let mean = values.iter().sum::<f64>() / n;
        let std = if values.len() == 1 {
            0.0
        } else {
            (values.iter().map(|x| (x - mean) * (x - mean)).sum::<f64>() / (n - 1.0)).sqrt()
        };
        let min = values.iter().copied().fold(f64::INFINITY, f64::min);
        let max = values.iter().copied().fold(f64::NEG_INFINITY, f64::max);
        Self {
            count: values.len(),
            min: Some(min),
            mean: Some(mean),
            max: Some(max),
            std: Some(std),
            cv: (mean != 0.0).then(|| std / mean),
        }
    }
}

/// Counts of values in `counts.len()` equal bins spanning `[lo, hi]`: bin `k` holds
/// `lo + k w <= x < lo + (k + 1) w` with `w = (hi − lo) / bins`, and the last bin also holds
/// `x = hi`. When `lo == hi` (all values equal) every value is in bin 0.
#[derive(Debug, Clone, PartialEq, Default, Serialize, Deserialize)]
pub struct Histogram {
    /// Lower end of the first bin.
    pub lo: f64,
    /// Upper end of the last bin.
    pub hi: f64,
    /// Number of values in each bin; sums to the number of values.
    pub counts: Vec<usize>,
}

impl Histogram {
    /// The histogram of `values` in `bins` equal bins over `[lo, hi]`; values outside the
    /// range are clamped into the first or last bin. `bins` of 0 is taken as 1.
    /// Cost `O(n + bins)`.
    ///
    /// ```
    /// let h = springgrid_schedule::Histogram::new(&[0.0, 0.5, 1.0, 1.0], 0.0, 1.0, 2);
    /// assert_eq!(h.counts, vec![1, 3]);
    /// ```
    pub fn new(values: &[f64], lo: f64, hi: f64, bins: usize) -> Self {
        let bins = bins.max(1);
        let mut counts = vec![0; bins];
        let width = (hi - lo) / bins as f64;
        for &x in values {
            let k = if width > 0.0 {
                // `as usize` saturates: a value below `lo` (or NaN) lands in bin 0.
                (((x - lo) / width).floor() as usize).min(bins - 1)
            } else {
                0
            };
            counts[k] += 1;
        }
        Self { lo, hi, counts }
    }

    /// Width of one bin.
    pub fn bin_width(&self) -> f64 {
        (self.hi - self.lo) / self.counts.len().max(1) as f64
    }

    /// Total number of values.
    pub fn total(&self) -> usize {
        self.counts.iter().sum()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn an_empty_list_has_no_statistics() {
        let s = Stats::of(&[]);
        assert_eq!(s.count, 0);
        assert_eq!(s.mean, None);
        assert_eq!(s.cv, None);
    }

    #[test]
    fn equal_values_share_bin_zero() {
        let h = Histogram::new(&[2.0, 2.0, 2.0], 2.0, 2.0, 5);
        assert_eq!(h.counts, vec![3, 0, 0, 0, 0]);
        assert_eq!(h.bin_width(), 0.0);
    }

    #[test]
    fn bin_edges_go_up() {
        // 0.25 is the lower edge of bin 1 of four over [0, 1].
        let h = Histogram::new(&[0.0, 0.25, 0.5, 0.99, 1.0], 0.0, 1.0, 4);
        assert_eq!(h.counts, vec![1, 1, 1, 2]);
        assert_eq!(h.total(), 5);
    }
}
