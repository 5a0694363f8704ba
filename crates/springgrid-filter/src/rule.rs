//! The filtering rule of one cell: its inside ratio `S_in / S_out`, and Eq. (18) for quads or
//! Eq. (19) for triangles.

use serde::{Deserialize, Serialize};
use springgrid_geometry::{Cell, DVec2, tolerance};

use crate::clip::Scratch;
use crate::options::FilterOptions;
use crate::region::Region;

/// What filtering did to one input cell.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize, Deserialize)]
pub enum CellFate {
    /// The cell is in the filtered grid unchanged.
    Kept,
    /// The cell is gone: by Eq. (18) or (19), or by the boundary cleanup.
    Removed,
    /// A quad replaced by one of its corner triangles (Eq. 18's middle case): the triangle's
    /// input node indices, counter-clockwise like the quad.
    Triangle([u32; 3]),
}

/// Eq. (18)'s three outcomes for a quad.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(crate) enum QuadRule {
    Remove,
    Triangle,
    Keep,
}

/// Eq. (18): `ratio <= remove_at_most` removes, `ratio > keep_above` keeps, and in between
/// one corner triangle stays.
pub(crate) fn quad_rule(ratio: f64, options: &FilterOptions) -> QuadRule {
    if ratio <= options.remove_at_most {
        QuadRule::Remove
    } else if ratio > options.keep_above {
        QuadRule::Keep
    } else {
        QuadRule::Triangle
    }
}

/// Eq. (19): a triangle stays when `ratio > triangle_keep_above`.
pub(crate) fn triangle_rule(ratio: f64, options: &FilterOptions) -> bool {
    ratio > options.triangle_keep_above
}

/// The rule's verdict on one input cell.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct Decision {
    /// `S_in / S_out` of the whole cell (`f64::INFINITY` when wholly inside).
    pub ratio: f64,
    pub fate: CellFate,
    /// `S_in` of the shape kept (the cell or its triangle); 0 when removed.
    pub kept_in: f64,
    /// `S_in / S_out` of the shape kept.
    pub kept_ratio: f64,
}

/// Applies Eqs. (18)-(19) to cells, sharing one clip buffer.
#[derive(Debug)]
pub(crate) struct Rule<'a> {
    region: &'a Region,
    options: &'a FilterOptions,
    /// Cells (and triangles) with less parameter-plane area than this count as degenerate
    /// and are judged by their centroid.
    area_floor: f64,
    scratch: Scratch,
}

/// Signed area of the triangle `a b c`.
fn signed_area(a: DVec2, b: DVec2, c: DVec2) -> f64 {
    0.5 * (b - a).perp_dot(c - a)
}

impl<'a> Rule<'a> {
    pub fn new(region: &'a Region, options: &'a FilterOptions, area_floor: f64) -> Self {
        Self {
            region,
            options,
            area_floor,
            scratch: Scratch::default(),
        }
    }

    /// `(signed area, area inside R)` of the triangle `a b c`, in either orientation.
    fn triangle(&mut self, a: DVec2, b: DVec2, c: DVec2) -> (f64, f64) {
        let s = signed_area(a, b, c);
        let window = if s > 0.0 {
            [a, b, c]
        } else if s < 0.0 {
            [a, c, b]
        } else {
            return (0.0, 0.0);
        };
        (s, self.region.inside_area(&window, &mut self.scratch))
    }

    /// `S_in / S_out` of a shape of (unsigned) `area` with `inside` of it in R.
    fn ratio(&self, inside: f64, area: f64, centroid: DVec2) -> f64 {
        if area <= self.area_floor {
            return if self.region.contains(centroid) {
                f64::INFINITY
            } else {
                0.0
            };
        }
        let outside = area - inside;
        // Rounding leaves a sliver of "outside" on a cell wholly inside an outline.
        if outside <= tolerance::DEGENERATE_AREA_RELATIVE * area {
            f64::INFINITY
        } else {
            inside / outside
        }
    }

    /// Decides one cell; `uv` are its corners' parameter-plane points, unwrapped so that the
    /// cell is connected in the plane.
    pub fn decide(&mut self, cell: &Cell, uv: &[DVec2]) -> Decision {
        let centroid = uv.iter().copied().sum::<DVec2>() / uv.len() as f64;
        match *cell {
            Cell::Tri(_) => {
                let (s, inside) = self.triangle(uv[0], uv[1], uv[2]);
                let ratio = self.ratio(inside, s.abs(), centroid);
                if triangle_rule(ratio, self.options) {
                    Decision {
                        ratio,
                        fate: CellFate::Kept,
                        kept_in: inside,
                        kept_ratio: ratio,
                    }
                } else {
                    removed(ratio)
                }
            }
            Cell::Quad(nodes) => self.quad(nodes, [uv[0], uv[1], uv[2], uv[3]], centroid),
        }
    }

    /// Eq. (18), generalised: in the middle range keep the corner triangle with the largest
    /// overlap with R (see the crate documentation for why this is the paper's Fig. 27 rule).
    fn quad(&mut self, nodes: [u32; 4], [a, b, c, d]: [DVec2; 4], centroid: DVec2) -> Decision {
        let [na, nb, nc, nd] = nodes;
        // ABD + BCD covers the quad even when it is not convex: with signed areas the part of
        // one triangle outside the quad cancels.
        let (s_abd, in_abd) = self.triangle(a, b, d);
        let (s_bcd, in_bcd) = self.triangle(b, c, d);
        let total = s_abd + s_bcd;
        let sigma = total.signum();
        let area = total.abs();
        let inside = (sigma * (s_abd.signum() * in_abd + s_bcd.signum() * in_bcd)).clamp(0.0, area);
        let ratio = self.ratio(inside, area, centroid);
        match quad_rule(ratio, self.options) {
            QuadRule::Remove => return removed(ratio),
            QuadRule::Keep => {
                return Decision {
                    ratio,
                    fate: CellFate::Kept,
                    kept_in: inside,
                    kept_ratio: ratio,
                };
            }
            QuadRule::Triangle => {}
        }
        // A split is usable when both its triangles turn the quad's way: then they lie in
        // the quad. At least one split of a simple quad is.
        let same = |s: f64| s != 0.0 && s.signum() == sigma;
        let mut candidates: Vec<([u32; 3], [DVec2; 3], f64, f64)> = Vec::with_capacity(4);
        if same(s_abd) && same(s_bcd) {
            candidates.push(([na, nb, nd], [a, b, d], s_abd, in_abd));
            candidates.push(([nb, nc, nd], [b, c, d], s_bcd, in_bcd));
        }
        let (s_abc, s_cda) = (signed_area(a, b, c), signed_area(c, d, a));
        if same(s_abc) && same(s_cda) {
            let (_, in_abc) = self.triangle(a, b, c);
            let (_, in_cda) = self.triangle(c, d, a);
            candidates.push(([na, nb, nc], [a, b, c], s_abc, in_abc));
            candidates.push(([nc, nd, na], [c, d, a], s_cda, in_cda));
        }
        // Overlaps closer than this count as equal, so the paper's tie (l_BE/l_BC = l_AF/l_AD)
        // keeps ABD, the first candidate, whatever the rounding.
        let tie = tolerance::DEGENERATE_AREA_RELATIVE * area;
        let mut best: Option<&([u32; 3], [DVec2; 3], f64, f64)> = None;
        for cand in &candidates {
            if best.is_none_or(|b| cand.3 > b.3 + tie) {
                best = Some(cand);
            }
        }
        let Some(&(tri, [p, q, r], s, tri_in)) = best else {
            // A self-crossing quad: no corner triangle lies in it, so judge it whole by the
            // triangle threshold of Eq. (19).
            return if triangle_rule(ratio, self.options) {
                Decision {
                    ratio,
                    fate: CellFate::Kept,
                    kept_in: inside,
                    kept_ratio: ratio,
                }
            } else {
                removed(ratio)
            };
        };
        Decision {
            ratio,
            fate: CellFate::Triangle(tri),
            kept_in: tri_in,
            kept_ratio: self.ratio(tri_in, s.abs(), (p + q + r) / 3.0),
        }
    }
}

fn removed(ratio: f64) -> Decision {
    Decision {
        ratio,
        fate: CellFate::Removed,
        kept_in: 0.0,
        kept_ratio: 0.0,
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::trim::TrimLoop;
    use crate::validate::prepare_trims;

    const A: DVec2 = DVec2::new(0.0, 0.0);
    const B: DVec2 = DVec2::new(1.0, 0.0);
    const C: DVec2 = DVec2::new(1.0, 1.0);
    const D: DVec2 = DVec2::new(0.0, 1.0);
    const QUAD: Cell = Cell::Quad([0, 1, 2, 3]);
    const ABD: CellFate = CellFate::Triangle([0, 1, 3]);
    const BCD: CellFate = CellFate::Triangle([1, 2, 3]);
    const ABC: CellFate = CellFate::Triangle([0, 1, 2]);

    fn region(trims: &[TrimLoop]) -> Region {
        Region::new(prepare_trims(trims, None).unwrap(), None)
    }

    fn decide(trims: &[TrimLoop], cell: &Cell, uv: &[DVec2]) -> Decision {
        let r = region(trims);
        let o = FilterOptions::DEFAULT;
        Rule::new(&r, &o, 1e-12).decide(cell, uv)
    }

    /// The paper's Fig. 27: the kept region is below the line from F(0, f) to E(1, e), i.e.
    /// ABEF is inside.
    fn fig27(e: f64, f: f64) -> Vec<TrimLoop> {
        let y = |x: f64| f + (e - f) * x;
        vec![TrimLoop::outline(vec![
            DVec2::new(-1.0, -5.0),
            DVec2::new(2.0, -5.0),
            DVec2::new(2.0, y(2.0)),
            DVec2::new(-1.0, y(-1.0)),
        ])]
    }

    #[test]
    fn eq18_thresholds_by_value() {
        let o = FilterOptions::DEFAULT;
        assert_eq!(quad_rule(0.0, &o), QuadRule::Remove);
        assert_eq!(quad_rule(1.0 / 3.0, &o), QuadRule::Remove);
        assert_eq!(quad_rule(0.34, &o), QuadRule::Triangle);
        assert_eq!(quad_rule(3.0, &o), QuadRule::Triangle);
        assert_eq!(quad_rule(3.01, &o), QuadRule::Keep);
        assert_eq!(quad_rule(f64::INFINITY, &o), QuadRule::Keep);
        assert!(!triangle_rule(1.0, &o));
        assert!(triangle_rule(1.01, &o));
    }

    #[test]
    fn eq18_on_a_unit_square() {
        let quad = [A, B, C, D];
        // Inside a quarter: S_in/S_out = 0.25/0.75 = 1/3 exactly, removed.
        let d = decide(&fig27(0.25, 0.25), &QUAD, &quad);
        assert_eq!(d.ratio, 1.0 / 3.0);
        assert_eq!(d.fate, CellFate::Removed);
        // Just above: one triangle, ABD on the tie e = f (the paper's "<=").
        let d = decide(&fig27(0.26, 0.26), &QUAD, &quad);
        assert!(d.ratio > 1.0 / 3.0);
        assert_eq!(d.fate, ABD);
        // Three quarters: ratio exactly 3 is still the middle case.
        let d = decide(&fig27(0.75, 0.75), &QUAD, &quad);
        assert_eq!(d.ratio, 3.0);
        assert_eq!(d.fate, ABD);
        let d = decide(&fig27(0.76, 0.76), &QUAD, &quad);
        assert_eq!(d.fate, CellFate::Kept);
        assert_eq!(d.kept_in, d.ratio / (1.0 + d.ratio));
        // Wholly inside and wholly outside.
        let d = decide(&fig27(7.0, 7.0), &QUAD, &quad);
        assert_eq!(d.ratio, f64::INFINITY);
        assert_eq!(d.fate, CellFate::Kept);
        let d = decide(&fig27(-0.5, -0.5), &QUAD, &quad);
        assert_eq!(d.ratio, 0.0);
        assert_eq!(d.fate, CellFate::Removed);
    }

    #[test]
    fn eq18_reproduces_the_fig27_rule_both_ways() {
        let mut both = [0, 0];
        for i in 0..=20 {
            for j in 0..=20 {
                let (e, f) = (i as f64 / 20.0, j as f64 / 20.0);
                let d = decide(&fig27(e, f), &QUAD, &[A, B, C, D]);
                // S_in = (e + f) / 2.
                if e + f < 2.0 {
                    assert!((d.ratio - (e + f) / (2.0 - e - f)).abs() < 1e-9);
                }
                if quad_rule(d.ratio, &FilterOptions::DEFAULT) != QuadRule::Triangle {
                    continue;
                }
                // Paper Eq. (18): if l_BE/l_BC <= l_AF/l_AD keep ABD, else (by the mirror
                // symmetry) ABC.
                let want = if e <= f { ABD } else { ABC };
                assert_eq!(d.fate, want, "e = {e}, f = {f}");
                both[usize::from(e <= f)] += 1;
            }
        }
        assert!(both[0] > 20 && both[1] > 20, "{both:?}");
    }

    #[test]
    fn the_rule_generalises_past_fig27() {
        // The corner at A cut off by the line from (0.8, 0) to (0, 0.8): BCD is wholly
        // inside and wins.
        let cut = [TrimLoop::hole(vec![
            DVec2::new(-1.0, -1.0),
            DVec2::new(1.8, -1.0),
            DVec2::new(-1.0, 1.8),
        ])];
        let d = decide(&cut, &QUAD, &[A, B, C, D]);
        assert!((d.ratio - 0.68 / 0.32).abs() < 1e-12);
        assert_eq!(d.fate, BCD);
        assert!((d.kept_in - 0.5).abs() < 1e-12);
        assert_eq!(d.kept_ratio, f64::INFINITY);
    }

    #[test]
    fn non_convex_quad() {
        // A dart with its reflex corner at A inside BCD: area 0.5 - 0.2. Only the AC split
        // lies inside it, so ABD and BCD are never chosen.
        let dart = [DVec2::new(0.7, 0.7), B, C, D];
        let full = decide(&[], &QUAD, &dart);
        assert_eq!(full.ratio, f64::INFINITY);
        // Keep x >= 0.6: ABC (area 0.15) is wholly inside, CDA partly.
        let right = [TrimLoop::outline(vec![
            DVec2::new(0.6, -1.0),
            DVec2::new(2.0, -1.0),
            DVec2::new(2.0, 2.0),
            DVec2::new(0.6, 2.0),
        ])];
        let d = decide(&right, &QUAD, &dart);
        // CDA left of x = 0.6 is the triangle D (0.6, 1) (0.6, 1 - 0.3 * 6/7).
        let outside = 0.5 * 0.6 * (0.3 * 6.0 / 7.0);
        assert!(
            (d.ratio - (0.3 - outside) / outside).abs() < 1e-12,
            "{}",
            d.ratio
        );
        assert_eq!(d.fate, ABC);
        assert!((d.kept_in - 0.15).abs() < 1e-12);
    }

    #[test]
    fn eq19_on_a_triangle() {
        let tri = Cell::Tri([0, 1, 2]);
        let pts = [A, B, D];
        // The diagonal y = x halves the triangle: ratio 1, removed.
        let half = |shift: f64| {
            vec![TrimLoop::outline(vec![
                DVec2::new(-10.0, -10.0 + shift),
                DVec2::new(10.0, -10.0),
                DVec2::new(10.0, 10.0 + shift),
            ])]
        };
        let d = decide(&half(0.0), &tri, &pts);
        assert!((d.ratio - 1.0).abs() < 1e-12, "{}", d.ratio);
        assert_eq!(d.ratio, 1.0);
        assert_eq!(d.fate, CellFate::Removed);
        let d = decide(&half(0.01), &tri, &pts);
        assert!(d.ratio > 1.0);
        assert_eq!(d.fate, CellFate::Kept);
        // A clockwise triangle is judged the same.
        let d = decide(&half(0.01), &tri, &[A, D, B]);
        assert_eq!(d.fate, CellFate::Kept);
    }
}
