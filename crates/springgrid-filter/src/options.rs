//! The options of grid filtering: the thresholds of Eqs. (18) and (19) and the ear cleanup.

use serde::{Deserialize, Serialize};

use crate::error::FilterError;

/// Options of [`crate::filter`].
///
/// The ratios are `S_in / S_out` of a cell: its area inside the kept region over its area
/// outside (paper Eq. 18), `f64::INFINITY` for a cell wholly inside.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct FilterOptions {
    /// Eq. (18): a quad whose ratio is at most this is removed.
    /// Default: [`FilterOptions::DEFAULT_REMOVE_AT_MOST`] (`1/3`, the paper's value: a quad
    /// less than a quarter inside goes). Must be finite, `>= 0` and `<= keep_above`.
    pub remove_at_most: f64,
    /// Eq. (18): a quad whose ratio is above this is kept whole; a quad between
    /// `remove_at_most` and this keeps one corner triangle.
    /// Default: [`FilterOptions::DEFAULT_KEEP_ABOVE`] (`3`, the paper's value: a quad more
    /// than three quarters inside stays). Must be finite and `>= remove_at_most`.
    pub keep_above: f64,
    /// Eq. (19): a triangle whose ratio is above this is kept, otherwise removed.
    /// Default: [`FilterOptions::DEFAULT_TRIANGLE_KEEP_ABOVE`] (`1`, the paper's value: a
    /// triangle stays when more than half of it is inside). Must be finite and `>= 0`.
    pub triangle_keep_above: f64,
    /// Whether to remove the ears the filtering leaves: a kept cell with a node no other
    /// kept cell uses, whose two edges there are both boundary edges created by the
    /// filtering, and whose own ratio is below `ear_keep_above`. Relaxation would pull all of
    /// such a cell's boundary nodes onto the trim curve and flatten it.
    /// Default: `true`.
    pub remove_ears: bool,
    /// The ratio at or above which a created ear is left in place. Default: infinity (every
    /// created ear goes, even one wholly inside: its tip would still be pulled onto the trim
    /// and the cell flattened; the paper's "eliminated edges" of section 7.3). Must be `> 0`.
    pub ear_keep_above: f64,
    /// Whether to cut convex corners of the created boundary: a node left with only two
    /// triangles is dropped and its outer neighbours connected (paper 7.3, "connecting the
    /// related nodes"), so holding the boundary on a smooth trim does not shear them.
    /// Default: `true`.
    pub cut_corners: bool,
}

impl FilterOptions {
    /// Default of [`FilterOptions::remove_at_most`]: `1/3` (paper Eq. 18).
    pub const DEFAULT_REMOVE_AT_MOST: f64 = 1.0 / 3.0;
    /// Default of [`FilterOptions::keep_above`]: `3` (paper Eq. 18).
    pub const DEFAULT_KEEP_ABOVE: f64 = 3.0;
    /// Default of [`FilterOptions::triangle_keep_above`]: `1` (paper Eq. 19).
    pub const DEFAULT_TRIANGLE_KEEP_ABOVE: f64 = 1.0;

    /// All defaults: the paper's thresholds and ear removal on.
    pub const DEFAULT: Self = Self {
        remove_at_most: Self::DEFAULT_REMOVE_AT_MOST,
        keep_above: Self::DEFAULT_KEEP_ABOVE,
        triangle_keep_above: Self::DEFAULT_TRIANGLE_KEEP_ABOVE,
        remove_ears: true,
        ear_keep_above: f64::INFINITY,
        cut_corners: true,
    };

    /// Sets [`FilterOptions::remove_at_most`].
    pub const fn with_remove_at_most(mut self, ratio: f64) -> Self {
        self.remove_at_most = ratio;
        self
    }

    /// Sets [`FilterOptions::keep_above`].
    pub const fn with_keep_above(mut self, ratio: f64) -> Self {
        self.keep_above = ratio;
        self
    }

    /// Sets [`FilterOptions::triangle_keep_above`].
    pub const fn with_triangle_keep_above(mut self, ratio: f64) -> Self {
        self.triangle_keep_above = ratio;
        self
    }

    /// Sets [`FilterOptions::remove_ears`].
    pub const fn with_remove_ears(mut self, remove: bool) -> Self {
        self.remove_ears = remove;
        self
    }

    /// Sets [`FilterOptions::cut_corners`].
    pub const fn with_cut_corners(mut self, on: bool) -> Self {
        self.cut_corners = on;
        self
    }

    /// Sets [`FilterOptions::ear_keep_above`].
    pub const fn with_ear_keep_above(mut self, ratio: f64) -> Self {
        self.ear_keep_above = ratio;
        self
    }

    /// Checks every field against the range its documentation gives.
    ///
    /// # Errors
    /// [`FilterError::InvalidOption`] naming the first field out of range.
    pub fn validate(&self) -> Result<(), FilterError> {
        let bad = |field: &'static str, value: f64, requirement: &'static str| {
            Err(FilterError::InvalidOption {
                field,
                value,
                requirement,
            })
        };
        if !(self.remove_at_most.is_finite() && self.remove_at_most >= 0.0) {
            return bad("remove_at_most", self.remove_at_most, "a finite ratio >= 0");
        }
        if !(self.keep_above.is_finite() && self.keep_above >= self.remove_at_most) {
            return bad(
                "keep_above",
                self.keep_above,
                "a finite ratio >= remove_at_most",
            );
        }
        if !(self.triangle_keep_above.is_finite() && self.triangle_keep_above >= 0.0) {
            return bad(
                "triangle_keep_above",
                self.triangle_keep_above,
                "a finite ratio >= 0",
            );
        }
        if self.ear_keep_above.is_nan() || self.ear_keep_above <= 0.0 {
            return bad(
                "ear_keep_above",
                self.ear_keep_above,
                "a ratio > 0 (infinity allowed)",
            );
        }
        Ok(())
    }
}

impl Default for FilterOptions {
    fn default() -> Self {
        Self::DEFAULT
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn defaults_are_the_papers() {
        let o = FilterOptions::default();
        assert_eq!(o.remove_at_most, 1.0 / 3.0);
        assert_eq!(o.keep_above, 3.0);
        assert_eq!(o.triangle_keep_above, 1.0);
        assert!(o.remove_ears);
        o.validate().unwrap();
    }

    #[test]
    fn bad_options_are_named() {
        let e = FilterOptions::DEFAULT
            .with_remove_at_most(f64::NAN)
            .validate()
            .unwrap_err();
        assert!(e.to_string().contains("remove_at_most"), "{e}");
        let e = FilterOptions::DEFAULT
            .with_keep_above(0.2)
            .validate()
            .unwrap_err();
        assert!(e.to_string().contains("keep_above"), "{e}");
        let e = FilterOptions::DEFAULT
            .with_triangle_keep_above(-1.0)
            .validate()
            .unwrap_err();
        assert!(e.to_string().contains("triangle_keep_above"), "{e}");
        FilterOptions::DEFAULT
            .with_remove_ears(false)
            .with_keep_above(1.0)
            .with_remove_at_most(1.0)
            .validate()
            .unwrap();
    }
}
