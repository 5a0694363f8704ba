//! Colour ramps for quality pictures, and the mapping of `q` and `δ` onto them.

use std::fmt;

/// An sRGB colour, 8 bits a channel. Displays as `#rrggbb`.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Rgb {
    /// Red.
    pub r: u8,
    /// Green.
    pub g: u8,
    /// Blue.
    pub b: u8,
}

impl Rgb {
    /// The colour `(r, g, b)`.
    pub const fn new(r: u8, g: u8, b: u8) -> Self {
        Self { r, g, b }
    }

    /// Relative luminance (Rec. 709 weights on the 8-bit channels), in `[0, 1]`.
    pub fn luminance(self) -> f64 {
        (0.2126 * f64::from(self.r) + 0.7152 * f64::from(self.g) + 0.0722 * f64::from(self.b))
            / 255.0
    }
}

impl fmt::Display for Rgb {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "#{:02x}{:02x}{:02x}", self.r, self.g, self.b)
    }
}

/// Matplotlib's viridis sampled at `0, 0.1, …, 1`: perceptually uniform, readable in grey and
/// by colour-blind viewers, dark purple to yellow.
const VIRIDIS: [Rgb; 11] = [
    Rgb::new(0x44, 0x01, 0x54),
    Rgb::new(0x48, 0x24, 0x75),
    Rgb::new(0x41, 0x44, 0x87),
    Rgb::new(0x35, 0x5f, 0x8d),
    Rgb::new(0x2a, 0x78, 0x8e),
    Rgb::new(0x21, 0x91, 0x8c),
    Rgb::new(0x22, 0xa8, 0x84),
    Rgb::new(0x44, 0xbf, 0x70),
    Rgb::new(0x7a, 0xd1, 0x51),
    Rgb::new(0xbd, 0xdf, 0x26),
    Rgb::new(0xfd, 0xe7, 0x25),
];

const RED_YELLOW_GREEN: [Rgb; 3] = [
    Rgb::new(0xd7, 0x30, 0x27),
    Rgb::new(0xfe, 0xe0, 0x8b),
    Rgb::new(0x1a, 0x98, 0x50),
];

/// Viridis at `t` in `[0, 1]` (clamped; NaN reads as 0), linear between 11 samples.
///
/// ```
/// use springgrid_io::{Rgb, viridis};
/// assert_eq!(viridis(0.0), Rgb::new(0x44, 0x01, 0x54));
/// assert_eq!(viridis(1.0).to_string(), "#fde725");
/// ```
pub fn viridis(t: f64) -> Rgb {
    ramp(&VIRIDIS, t)
}

/// A diverging red (0) - pale yellow (0.5) - green (1) ramp (ColorBrewer RdYlGn ends), for
/// viewers who expect traffic-light colours; `t` clamped, NaN reads as 0.
pub fn red_yellow_green(t: f64) -> Rgb {
    ramp(&RED_YELLOW_GREEN, t)
}

/// Cell regularity at or below which a cell takes the bad end of the ramp.
pub const Q_BAD: f64 = 0.5;
/// Cell regularity of the good end of the ramp (the ideal cell).
pub const Q_GOOD: f64 = 1.0;
/// Fluency `δ` (degrees) at or above which a vertex takes the bad end of the ramp.
pub const DELTA_BAD_DEGREES: f64 = 10.0;

/// Quad planarity (diagonal distance over mean diagonal) at or above which a cell takes the
/// bad end of the ramp: 1 %.
pub const PLANARITY_BAD: f64 = 0.01;

/// Position on the ramp (0 bad, 1 good) of a quad planarity: `0` → 1, `≥ 1 %` → 0.
pub fn planarity_position(planarity: f64) -> f64 {
    unit(1.0 - planarity / PLANARITY_BAD)
}

/// Relative deviation of a cell's mean member length from the grid's mean at or above which
/// the cell takes the bad end of the ramp: 50 %.
pub const LENGTH_BAD: f64 = 0.5;

/// Position on the ramp (0 bad, 1 good) of a cell whose mean member length is `ratio` times
/// the grid's mean: `1` → 1, `≤ 0.5` or `≥ 1.5` → 0.
pub fn length_position(ratio: f64) -> f64 {
    unit(1.0 - (ratio - 1.0).abs() / LENGTH_BAD)
}

/// Position on the ramp (0 bad, 1 good) of a cell regularity `q`: `q ≤ 0.5` → 0, `q = 1` → 1.
pub fn regularity_position(q: f64) -> f64 {
    unit((q - Q_BAD) / (Q_GOOD - Q_BAD))
}

/// Position on the ramp (0 bad, 1 good) of a fluency `δ` in degrees: `0°` → 1, `≥ 10°` → 0.
pub fn fluency_position(delta_degrees: f64) -> f64 {
    unit(1.0 - delta_degrees / DELTA_BAD_DEGREES)
}

fn unit(t: f64) -> f64 {
    if t.is_nan() { 0.0 } else { t.clamp(0.0, 1.0) }
}

fn ramp(stops: &[Rgb], t: f64) -> Rgb {
    let x = unit(t) * (stops.len() - 1) as f64;
    let k = (x.floor() as usize).min(stops.len() - 2);
    let f = x - k as f64;
    let (a, b) = (stops[k], stops[k + 1]);
    let mix = |a: u8, b: u8| {
        (f64::from(a) + (f64::from(b) - f64::from(a)) * f)
            .round()
            .clamp(0.0, 255.0) as u8
    };
    Rgb::new(mix(a.r, b.r), mix(a.g, b.g), mix(a.b, b.b))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn viridis_hits_its_samples_and_clamps() {
        assert_eq!(viridis(0.5), Rgb::new(0x21, 0x91, 0x8c));
        assert_eq!(viridis(-3.0), viridis(0.0));
        assert_eq!(viridis(7.0), viridis(1.0));
        assert_eq!(viridis(f64::NAN), viridis(0.0));
        assert_eq!(viridis(f64::INFINITY), viridis(1.0));
        // Halfway between two samples is their channel-wise mean.
        let m = viridis(0.05);
        assert_eq!(m, Rgb::new(0x46, 0x13, 0x65));
    }

    #[test]
    fn viridis_brightens_monotonically() {
        let mut last = -1.0;
        for i in 0..=100 {
            let l = viridis(i as f64 / 100.0).luminance();
            assert!(l >= last - 1e-3, "luminance drops at {i}");
            last = l;
        }
    }

    #[test]
    fn red_yellow_green_ends() {
        assert_eq!(red_yellow_green(0.0).to_string(), "#d73027");
        assert_eq!(red_yellow_green(0.5).to_string(), "#fee08b");
        assert_eq!(red_yellow_green(1.0).to_string(), "#1a9850");
    }

    #[test]
    fn quality_positions() {
        assert_eq!(regularity_position(1.0), 1.0);
        assert_eq!(regularity_position(0.75), 0.5);
        assert_eq!(regularity_position(0.2), 0.0);
        assert_eq!(regularity_position(f64::NAN), 0.0);
        assert_eq!(fluency_position(0.0), 1.0);
        assert_eq!(fluency_position(5.0), 0.5);
        assert_eq!(fluency_position(45.0), 0.0);
    }
}
