//! Sutherland-Hodgman clipping of a (possibly concave) polygon by a convex window, and the
//! shoelace area of the result.
//!
//! With a convex window the clipped polygon may carry zero-width "bridges" along the window's
//! edges where a concave subject leaves and re-enters, but its shoelace area is still exactly
//! the area of subject ∩ window: the shoelace integrates the winding number, and the bridges
//! enclose nothing.

use springgrid_geometry::DVec2;

use crate::trim::twice_signed_area;

/// Reusable buffers for [`clipped_signed_area`].
#[derive(Debug, Default)]
pub(crate) struct Scratch {
    a: Vec<DVec2>,
    b: Vec<DVec2>,
}

/// Signed area of `subject ∩ window`: positive when `subject` is counter-clockwise.
///
/// `window` must be convex and counter-clockwise; `subject` is any simple polygon (for a
/// self-crossing one the result weights each region by its winding number).
///
/// # Runtime
/// `O(#subject × #window)`.
pub(crate) fn clipped_signed_area(
    subject: &[DVec2],
    window: &[DVec2],
    scratch: &mut Scratch,
) -> f64 {
    let Scratch {
        a: input,
        b: output,
    } = scratch;
    input.clear();
    input.extend_from_slice(subject);
    let m = window.len();
    for k in 0..m {
        let (wa, wb) = (window[k], window[(k + 1) % m]);
        let edge = wb - wa;
        output.clear();
        let Some(&last) = input.last() else {
            return 0.0;
        };
        let mut prev = last;
        let mut prev_side = edge.perp_dot(prev - wa);
        for &cur in input.iter() {
            let side = edge.perp_dot(cur - wa);
            if side >= 0.0 {
                if prev_side < 0.0 {
                    output.push(prev + (cur - prev) * (prev_side / (prev_side - side)));
                }
                output.push(cur);
            } else if prev_side >= 0.0 {
                output.push(prev + (cur - prev) * (prev_side / (prev_side - side)));
            }
            prev = cur;
            prev_side = side;
        }
        std::mem::swap(input, output);
    }
    if input.len() < 3 {
        return 0.0;
    }
    0.5 * twice_signed_area(input)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn unit_square() -> Vec<DVec2> {
        vec![
            DVec2::new(0.0, 0.0),
            DVec2::new(1.0, 0.0),
            DVec2::new(1.0, 1.0),
            DVec2::new(0.0, 1.0),
        ]
    }

    #[test]
    fn concave_subject_leaving_and_reentering() {
        // A U shape whose two prongs pass through the window and whose base lies below it.
        let u = vec![
            DVec2::new(-1.0, -1.0),
            DVec2::new(2.0, -1.0),
            DVec2::new(2.0, 2.0),
            DVec2::new(0.75, 2.0),
            DVec2::new(0.75, 0.5),
            DVec2::new(0.25, 0.5),
            DVec2::new(0.25, 2.0),
            DVec2::new(-1.0, 2.0),
        ];
        let mut s = Scratch::default();
        let got = clipped_signed_area(&u, &unit_square(), &mut s);
        // The window minus the notch 0.5 x 0.5.
        assert!((got - 0.75).abs() < 1e-15, "{got}");
        let mut rev = u.clone();
        rev.reverse();
        assert!((clipped_signed_area(&rev, &unit_square(), &mut s) + 0.75).abs() < 1e-15);
    }

    #[test]
    fn disjoint_is_zero() {
        let far: Vec<DVec2> = unit_square()
            .iter()
            .map(|p| *p + DVec2::new(3.0, 0.0))
            .collect();
        assert_eq!(
            clipped_signed_area(&far, &unit_square(), &mut Scratch::default()),
            0.0
        );
    }
}
