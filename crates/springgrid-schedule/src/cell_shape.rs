//! Each cell's area and, for a quadrilateral, its planarity.

use springgrid_geometry::{DVec3, tolerance};

/// Area of a triangle, model units squared.
pub fn triangle_area(a: DVec3, b: DVec3, c: DVec3) -> f64 {
    0.5 * (b - a).cross(c - a).length()
}

/// Area of a quadrilateral `A B C D`: half the length of the cross product of its diagonals,
/// `|AC × BD| / 2`, which is the exact area of a planar quad (convex or not) and, for a warped
/// one, the area of its projection onto the plane it leans on most (its vector area).
pub fn quad_area(a: DVec3, b: DVec3, c: DVec3, d: DVec3) -> f64 {
    0.5 * (c - a).cross(d - b).length()
}

/// Planarity of a quadrilateral `A B C D`: the distance between the lines of its diagonals
/// `AC` and `BD`, divided by their mean length. 0 for a planar quad; dimensionless. Diagonals
/// that are parallel (a degenerate quad) give the distance from `B` to the line `AC`. `None`
/// when a diagonal has no length (two opposite corners coincide).
///
/// ```
/// use springgrid_geometry::DVec3;
/// // The unit square with one corner lifted by h: the distance is h / sqrt(2 h² + 4).
/// let h = 0.5_f64;
/// let p = springgrid_schedule::quad_planarity(
///     DVec3::new(0.0, 0.0, 0.0), DVec3::new(1.0, 0.0, 0.0),
///     DVec3::new(1.0, 1.0, h), DVec3::new(0.0, 1.0, 0.0),
/// ).unwrap();
/// let mean = ((2.0 + h * h).sqrt() + 2f64.sqrt()) / 2.0;
/// assert!((p - h / (2.0 * h * h + 4.0).sqrt() / mean).abs() < 1e-15);
/// ```
pub fn quad_planarity(a: DVec3, b: DVec3, c: DVec3, d: DVec3) -> Option<f64> {
    let (ac, bd) = (c - a, d - b);
    let (l1, l2) = (ac.length(), bd.length());
    let mean = 0.5 * (l1 + l2);
    if l1 <= tolerance::COINCIDENT_RELATIVE * mean || l2 <= tolerance::COINCIDENT_RELATIVE * mean {
        return None;
    }
    let n = ac.cross(bd);
    let distance = if n.length() > tolerance::COINCIDENT_RELATIVE * l1 * l2 {
        (b - a).dot(n).abs() / n.length()
    } else {
        (b - a).cross(ac).length() / l1
    };
    Some(distance / mean)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_planar_non_convex_quad_is_planar_and_has_its_area() {
        // A dart: (0,0) (2,0) (1,0.5) (1,2), tilted out of the xy plane; area by the shoelace
        // formula 0.5 * |(2*0.5 - 0) + (1*2 - 1*0.5) + (0 - 0)| = 0.5 * 2.5 = 1.25.
        let tilt = |x: f64, y: f64| DVec3::new(x, y * 0.6, y * 0.8);
        let (a, b, c, d) = (
            tilt(0.0, 0.0),
            tilt(2.0, 0.0),
            tilt(1.0, 0.5),
            tilt(1.0, 2.0),
        );
        assert!((quad_area(a, b, c, d) - 1.25).abs() < 1e-14);
        assert!(quad_planarity(a, b, c, d).unwrap() < 1e-15);
    }

    #[test]
    fn a_collapsed_quad_has_no_planarity() {
        let p = DVec3::new(1.0, 1.0, 0.0);
        assert_eq!(quad_planarity(p, DVec3::ZERO, p, DVec3::X), None);
    }

    #[test]
    fn the_right_triangle_has_half_its_legs_product() {
        let area = triangle_area(
            DVec3::ZERO,
            DVec3::new(3.0, 0.0, 0.0),
            DVec3::new(0.0, 4.0, 0.0),
        );
        assert_eq!(area, 6.0);
    }
}
