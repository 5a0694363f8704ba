//! The options of the LSCM stage.

use springgrid_geometry::SurfaceMesh;

use crate::LscmError;
use crate::pins::{default_pins, validate_pins};

/// Options for [`crate::lscm`].
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct LscmOptions {
    /// The two vertices whose parameter positions are fixed: the first at `(0, 0)`, the second
    /// at `(d, 0)` with `d` their 3D distance, so the map comes out roughly in model units.
    /// LSCM needs exactly two pins to remove its similarity freedom (Lévy et al. 2002, §4.3).
    ///
    /// Default value: `None`, meaning [`default_pins`]: two far-apart vertices of the
    /// boundary loop with the greatest perimeter.
    pub pins: Option<[u32; 2]>,
}

impl LscmOptions {
    /// The default options: pins chosen automatically.
    pub const DEFAULT: Self = Self { pins: None };

    /// Pins the given two vertices instead of choosing them automatically.
    #[must_use]
    pub const fn with_pins(mut self, pins: [u32; 2]) -> Self {
        self.pins = Some(pins);
        self
    }

    /// The pins [`crate::lscm`] will use on `mesh`: the given ones, or [`default_pins`].
    /// Cost: `O(boundary length)`.
    pub fn resolve_pins(&self, mesh: &SurfaceMesh) -> [u32; 2] {
        self.pins.unwrap_or_else(|| default_pins(mesh))
    }

    /// Checks these options against `mesh` without solving anything, with the same errors
    /// as [`crate::lscm`] reports before it solves.
    ///
    /// # Errors
    /// [`LscmError::PinOutOfRange`], [`LscmError::PinsEqual`], [`LscmError::PinsCoincident`],
    /// [`LscmError::IsolatedVertex`].
    pub fn validate(&self, mesh: &SurfaceMesh) -> Result<(), LscmError> {
        validate_pins(mesh, self.resolve_pins(mesh))
    }
}

impl Default for LscmOptions {
    fn default() -> Self {
        Self::DEFAULT
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn default_and_builder() {
        assert_eq!(LscmOptions::default(), LscmOptions::DEFAULT);
        assert_eq!(LscmOptions::DEFAULT.pins, None);
        assert_eq!(LscmOptions::DEFAULT.with_pins([3, 7]).pins, Some([3, 7]));
    }
}
