//! Exact rescaling by powers of two, so that kernels meet coordinates of order one at any
//! model scale (a squared length underflows below about 1e-154 and overflows above 1e154).
//! A power of two changes only exponents: results scaled back are those of the unscaled
//! points wherever those were representable.

use glam::DVec3;

/// The binary exponent `e` of the largest finite coordinate of `points`
/// (`2^e <= |x| < 2^(e+1)`), or `None` when no coordinate is finite and non-zero.
pub fn largest_exponent(points: &[DVec3]) -> Option<i32> {
    let largest = points
        .iter()
        .flat_map(|p| p.to_array())
        .map(f64::abs)
        .filter(|x| x.is_finite())
        .fold(0.0, f64::max);
    (largest > 0.0).then(|| largest.log2().floor() as i32)
}

/// `2^e`, with `e` kept where both the factor and its inverse are normal numbers.
pub fn power_of_two(e: i32) -> f64 {
    2f64.powi(e.clamp(-1020, 1020))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_exponent_of_the_largest_coordinate() {
        let p = [
            DVec3::new(0.5, -3.0, f64::NAN),
            DVec3::new(1e-300, 2.0, 0.0),
        ];
        assert_eq!(largest_exponent(&p), Some(1));
        assert_eq!(largest_exponent(&[DVec3::ZERO]), None);
        assert_eq!(largest_exponent(&[DVec3::splat(1e-300)]), Some(-997));
        assert_eq!(power_of_two(-3), 0.125);
        assert_eq!(power_of_two(5000), 2f64.powi(1020));
    }
}
