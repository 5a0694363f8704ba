//! Regularity index of grid cells (paper section 8.1, Eqs. 20-24): the shape quality `q` of
//! each triangle or quadrilateral, and the mean and sample standard deviation over a grid.

use springgrid_geometry::{Cell, DVec3, Grid};

/// `4√3`, the factor that makes an equilateral triangle score 1 in Eq. (21).
const FOUR_SQRT3: f64 = 6.928_203_230_275_509;

/// The cell moved to its first corner and scaled to a box of size about one, so that neither
/// the squared lengths nor the areas overflow or underflow at any model scale (q is
/// scale-free; 1e100-sized cells scored 1 when their areas overflowed to infinity).
#[inline]
fn to_unit_box<const N: usize>(p: [DVec3; N]) -> [DVec3; N] {
    let o = p[0];
    let size = p
        .iter()
        .map(|&q| (q - o).abs().max_element())
        .fold(0.0, f64::max);
    if size > 0.0 && size.is_finite() {
        p.map(|q| (q - o) / size)
    } else {
        p
    }
}

/// Area of the 3D triangle `a b c` (non-negative), model units².
#[inline]
fn area(a: DVec3, b: DVec3, c: DVec3) -> f64 {
    0.5 * (b - a).cross(c - a).length()
}

/// Shape quality of the triangle `A B C`, Eq. (21):
/// `q_tri = 4√3 · S_ABC / (l_AB² + l_BC² + l_AC²)`.
///
/// Points are 3D positions in model units; the result is dimensionless and in `[0, 1]`:
/// 1 for an equilateral triangle, 0 for a degenerate one (collinear or coincident corners).
/// The area is the unsigned 3D area, so the corner order does not matter. Rounding is clamped
/// to `[0, 1]`; non-finite input gives 0. Cost `O(1)`.
///
/// ```
/// use springgrid_quality::q_tri;
/// use springgrid_geometry::DVec3;
/// let h = 3f64.sqrt() / 2.0;
/// let q = q_tri(DVec3::ZERO, DVec3::X, DVec3::new(0.5, h, 0.0));
/// assert!((q - 1.0).abs() < 1e-12);
/// ```
pub fn q_tri(a: DVec3, b: DVec3, c: DVec3) -> f64 {
    let [a, b, c] = to_unit_box([a, b, c]);
    let sum_sq = a.distance_squared(b) + b.distance_squared(c) + a.distance_squared(c);
    // Eq. (21)
    clamp_unit(FOUR_SQRT3 * area(a, b, c) / sum_sq)
}

/// Shape quality of the quadrilateral `A B C D` (corners in cyclic order), Eq. (22):
///
/// `q_qua = 4 · ⁴√(S_ABC·S_BCD / ((l_AB²+l_AD²)(l_AB²+l_BC²))) · ⁴√(S_CDA·S_ABD / ((l_BC²+l_CD²)(l_CD²+l_AD²)))`.
///
/// Dimensionless, in `[0, 1]`: 1 for a square, `2ab/(a²+b²)` for an `a × b` rectangle, `sin θ`
/// for a rhombus of angle `θ`, 0 when any corner triangle is degenerate (including a cell that
/// repeats a node). Cost `O(1)`.
///
/// The four `S` are unsigned 3D triangle areas, exactly as the paper writes them, so **a
/// non-convex (dart), self-intersecting (bow-tie) or folded quadrilateral is not penalised by
/// its orientation**: it scores as if its reflex corner were convex. Use [`quad_is_folded`]
/// (or [`cell_is_folded`]) to detect those cells; [`crate::QualityReport::folded_quads`]
/// counts them.
///
/// Computed as the geometric mean of the four corner ratios `4·S_corner / (l₁² + l₂²)`, each
/// in `[0, 1]` (this regrouping of Eq. 22's product avoids overflow and underflow for very
/// large or small coordinates). Rounding is clamped to `[0, 1]`; non-finite input gives 0.
///
/// ```
/// use springgrid_quality::q_qua;
/// use springgrid_geometry::DVec3;
/// // A 2 x 1 rectangle: 2ab / (a² + b²) = 4 / 5.
/// let q = q_qua(DVec3::ZERO, DVec3::new(2.0, 0.0, 0.0), DVec3::new(2.0, 1.0, 0.0), DVec3::Y);
/// assert!((q - 0.8).abs() < 1e-12);
/// ```
pub fn q_qua(a: DVec3, b: DVec3, c: DVec3, d: DVec3) -> f64 {
    let [a, b, c, d] = to_unit_box([a, b, c, d]);
    let (ab, bc, cd, ad) = (
        a.distance_squared(b),
        b.distance_squared(c),
        c.distance_squared(d),
        a.distance_squared(d),
    );
    // Eq. (22), one factor per corner: S_ABC at B, S_BCD at C, S_CDA at D, S_ABD at A.
    let r_b = 4.0 * area(a, b, c) / (ab + bc);
    let r_c = 4.0 * area(b, c, d) / (bc + cd);
    let r_d = 4.0 * area(c, d, a) / (cd + ad);
    let r_a = 4.0 * area(a, b, d) / (ab + ad);
    let (r_a, r_b, r_c, r_d) = (
        clamp_unit(r_a),
        clamp_unit(r_b),
        clamp_unit(r_c),
        clamp_unit(r_d),
    );
    clamp_unit((r_a * r_b).sqrt().sqrt() * (r_c * r_d).sqrt().sqrt())
}

/// Whether the quadrilateral `A B C D` is non-convex, self-intersecting or folded: some corner's
/// oriented triangle (`(next − v) × (prev − v)`) does not face the same side as the quad's
/// vector area `½ (C − A) × (D − B)`, or the vector area is zero.
///
/// Such cells are the ones [`q_qua`] cannot see, because Eq. (22) uses unsigned areas. Works for
/// non-planar (skew) quads too: a corner counts as folded when its normal is 90° or more away
/// from the mean normal. A cell repeating a node is folded. Cost `O(1)`.
pub fn quad_is_folded(a: DVec3, b: DVec3, c: DVec3, d: DVec3) -> bool {
    let normal = (c - a).cross(d - b);
    let p = [a, b, c, d];
    // `!(x > 0)` rather than `x <= 0` so that NaN counts as folded.
    !(0..4).all(|k| {
        let (v, next, prev) = (p[k], p[(k + 1) % 4], p[(k + 3) % 4]);
        (next - v).cross(prev - v).dot(normal) > 0.0
    })
}

/// Shape quality `q` of one grid cell, Eq. (20): [`q_tri`] for a triangle, [`q_qua`] for a
/// quadrilateral, corners in the cell's order.
///
/// Never panics: a cell naming a node index `>= grid.nodes.len()` or a non-finite node scores 0
/// (it has no usable shape; [`crate::validate`] reports it). Cost `O(1)`.
pub fn cell_q(grid: &Grid, cell: &Cell) -> f64 {
    match corners(grid, cell) {
        // Eq. (20)
        Some(Corners::Tri([a, b, c])) => q_tri(a, b, c),
        Some(Corners::Quad([a, b, c, d])) => q_qua(a, b, c, d),
        None => 0.0,
    }
}

/// Whether a grid cell is folded: see [`quad_is_folded`]. A triangle is never folded (it has
/// no reflex corner; a degenerate triangle already scores `q = 0`). A cell naming a missing or
/// non-finite node is reported folded. Cost `O(1)`.
pub fn cell_is_folded(grid: &Grid, cell: &Cell) -> bool {
    match corners(grid, cell) {
        Some(Corners::Tri(_)) => false,
        Some(Corners::Quad([a, b, c, d])) => quad_is_folded(a, b, c, d),
        None => true,
    }
}

/// Mean (Eq. 23) and sample standard deviation with `N − 1` (Eq. 24) of `values`.
///
/// `None` for an empty slice; the deviation is 0 when `N = 1` (Eq. 24 is undefined there; one
/// sample has no spread). Two passes, for accuracy when the spread is small. Cost `O(N)`.
///
/// ```
/// use springgrid_quality::mean_std;
/// let (m, s) = mean_std(&[1.0, 2.0, 3.0]).unwrap();
/// assert_eq!((m, s), (2.0, 1.0));
/// ```
pub fn mean_std(values: &[f64]) -> Option<(f64, f64)> {
    if values.is_empty() {
        return None;
    }
    let n = values.len() as f64;
    // Eq. (23)
    let mean = values.iter().sum::<f64>() / n;
    if values.len() == 1 {
        return Some((mean, 0.0));
    }
    // Eq. (24)
    let ss = values.iter().map(|q| (q - mean) * (q - mean)).sum::<f64>();
    Some((mean, (ss / (n - 1.0)).sqrt()))
}

/// The positions of a cell's corners.
#[derive(Debug, Clone, Copy)]
pub(crate) enum Corners {
    Tri([DVec3; 3]),
    Quad([DVec3; 4]),
}

/// A cell's corner positions, or `None` when it names a missing or non-finite node.
pub(crate) fn corners(grid: &Grid, cell: &Cell) -> Option<Corners> {
    let at = |i: u32| {
        grid.nodes
            .get(i as usize)
            .copied()
            .filter(|p| p.is_finite())
    };
    Some(match *cell {
        Cell::Tri([a, b, c]) => Corners::Tri([at(a)?, at(b)?, at(c)?]),
        Cell::Quad([a, b, c, d]) => Corners::Quad([at(a)?, at(b)?, at(c)?, at(d)?]),
    })
}

/// `x` clamped to `[0, 1]`, with NaN (0/0 from coincident corners, or non-finite input) as 0.
#[inline]
fn clamp_unit(x: f64) -> f64 {
    if x > 0.0 { x.min(1.0) } else { 0.0 }
}

#[cfg(test)]
mod tests {
    #[test]
    fn q_is_the_same_at_any_scale() {
        let h = 3f64.sqrt() / 2.0;
        let tri = [
            DVec3::ZERO,
            DVec3::new(1.0, 0.1, 0.0),
            DVec3::new(0.5, h, 0.3),
        ];
        let quad = [
            DVec3::ZERO,
            DVec3::new(2.0, 0.0, 0.1),
            DVec3::new(2.1, 1.0, 0.0),
            DVec3::new(0.0, 1.2, 0.0),
        ];
        let (qt, qq) = (
            q_tri(tri[0], tri[1], tri[2]),
            q_qua(quad[0], quad[1], quad[2], quad[3]),
        );
        for s in [1e-200, 1e-79, 1e100, 1e150, 1e300] {
            let t = tri.map(|p| p * s);
            let q = quad.map(|p| p * s);
            assert!((q_tri(t[0], t[1], t[2]) - qt).abs() < 1e-12, "tri at {s}");
            assert!(
                (q_qua(q[0], q[1], q[2], q[3]) - qq).abs() < 1e-12,
                "quad at {s}"
            );
        }
    }

    use super::*;

    const EPS: f64 = 1e-12;

    fn v(x: f64, y: f64) -> DVec3 {
        DVec3::new(x, y, 0.0)
    }

    #[test]
    fn equilateral_triangle_is_one() {
        // S = √3/4, Σl² = 3: 4√3 · (√3/4) / 3 = 1.
        let h = 3f64.sqrt() / 2.0;
        assert!((q_tri(v(0.0, 0.0), v(1.0, 0.0), v(0.5, h)) - 1.0).abs() < EPS);
        // Tilted out of plane: still equilateral.
        let q = q_tri(DVec3::X, DVec3::Y, DVec3::Z);
        assert!((q - 1.0).abs() < EPS);
    }

    #[test]
    fn right_isosceles_triangle_is_sqrt3_over_2() {
        // Legs 1: S = 1/2, Σl² = 1 + 1 + 2 = 4: 4√3 · (1/2) / 4 = √3/2.
        let q = q_tri(v(0.0, 0.0), v(1.0, 0.0), v(0.0, 1.0));
        assert!((q - 3f64.sqrt() / 2.0).abs() < EPS);
    }

    #[test]
    fn degenerate_triangles_are_zero() {
        assert_eq!(q_tri(v(0.0, 0.0), v(1.0, 0.0), v(3.0, 0.0)), 0.0);
        assert_eq!(q_tri(v(0.0, 0.0), v(0.0, 0.0), v(1.0, 0.0)), 0.0);
        // All coincident: 0/0 must not leak out as NaN.
        assert_eq!(q_tri(v(1.0, 1.0), v(1.0, 1.0), v(1.0, 1.0)), 0.0);
        assert_eq!(q_tri(v(f64::NAN, 0.0), v(1.0, 0.0), v(0.0, 1.0)), 0.0);
    }

    #[test]
    fn triangle_is_order_independent() {
        let (a, b, c) = (v(0.0, 0.0), v(2.0, 0.3), v(0.4, 1.1));
        assert!((q_tri(a, b, c) - q_tri(c, b, a)).abs() < EPS);
    }

    #[test]
    fn square_is_one() {
        // Every corner: S = 1/2, l₁² + l₂² = 2, ratio 4·(1/2)/2 = 1; q = ⁴√(1·1·1·1) = 1.
        let q = q_qua(v(0.0, 0.0), v(1.0, 0.0), v(1.0, 1.0), v(0.0, 1.0));
        assert!((q - 1.0).abs() < EPS);
    }

    #[test]
    fn rectangle_is_2ab_over_a2_plus_b2() {
        // An a × b rectangle: every corner triangle has S = ab/2 and legs a, b, so every factor
        // of Eq. (22) is the same, S / (a² + b²) = ab / (2(a² + b²)). With four of them,
        // q = 4 · ⁴√((ab / (2(a² + b²)))⁴) = 4 · ab / (2(a² + b²)) = 2ab / (a² + b²).
        for (a, b) in [(2.0, 1.0), (3.0, 0.5), (1.0, 1.0), (0.01, 7.0)] {
            let q = q_qua(v(0.0, 0.0), v(a, 0.0), v(a, b), v(0.0, b));
            let expected = 2.0 * a * b / (a * a + b * b);
            assert!((q - expected).abs() < EPS, "{a} x {b}: {q} vs {expected}");
        }
        // 2 x 1 by hand: 2·2·1 / (4 + 1) = 0.8.
        assert!((q_qua(v(0.0, 0.0), v(2.0, 0.0), v(2.0, 1.0), v(0.0, 1.0)) - 0.8).abs() < EPS);
    }

    #[test]
    fn rhombus_by_hand() {
        // Unit rhombus with a 60° corner at A: A(0,0) B(1,0) C(3/2, √3/2) D(1/2, √3/2).
        // Corner A (60°): S_ABD = ½·1·1·sin60° = √3/4, l_AB² + l_AD² = 2.
        // Corner B (120°): S_ABC = ½ sin120° = √3/4, l_AB² + l_BC² = 2; likewise C and D.
        // Each factor S/(l²+l²) = √3/8, so q = 4 · ⁴√((√3/8)⁴) = 4 · √3/8 = √3/2.
        let h = 3f64.sqrt() / 2.0;
        let q = q_qua(v(0.0, 0.0), v(1.0, 0.0), v(1.5, h), v(0.5, h));
        assert!((q - h).abs() < EPS);
        // Any rhombus: q = sin θ (here 30°: 1/2).
        let (c, s) = (30f64.to_radians().cos(), 30f64.to_radians().sin());
        let q = q_qua(v(0.0, 0.0), v(1.0, 0.0), v(1.0 + c, s), v(c, s));
        assert!((q - 0.5).abs() < EPS);
    }

    #[test]
    fn degenerate_quads_are_zero() {
        // Repeated node: S_ABC = 0.
        assert_eq!(
            q_qua(v(0.0, 0.0), v(1.0, 0.0), v(1.0, 0.0), v(0.0, 1.0)),
            0.0
        );
        // Three collinear corners.
        assert_eq!(
            q_qua(v(0.0, 0.0), v(1.0, 0.0), v(2.0, 0.0), v(0.0, 1.0)),
            0.0
        );
        // All coincident.
        assert_eq!(q_qua(DVec3::ONE, DVec3::ONE, DVec3::ONE, DVec3::ONE), 0.0);
    }

    #[test]
    fn bow_tie_is_not_penalised_but_is_flagged() {
        // The unit square's corners visited crosswise, A(0,0) B(1,0) C(0,1) D(1,1): sides
        // AB = CD = 1, BC = DA = √2. All four unsigned areas S_ABC, S_BCD, S_CDA, S_ABD are 1/2
        // and every corner has l₁² + l₂² = 1 + 2 = 3, so every corner ratio is 4·(1/2)/3 = 2/3
        // and q = 2/3, although the cell is self-intersecting.
        let (a, b, c, d) = (v(0.0, 0.0), v(1.0, 0.0), v(0.0, 1.0), v(1.0, 1.0));
        assert!((q_qua(a, b, c, d) - 2.0 / 3.0).abs() < EPS);
        assert!(quad_is_folded(a, b, c, d));
        // A dart (reflex corner at C) is positive too, and flagged.
        let dart = [v(0.0, 0.0), v(2.0, 0.0), v(0.8, 0.8), v(0.0, 2.0)];
        assert!(q_qua(dart[0], dart[1], dart[2], dart[3]) > 0.0);
        assert!(quad_is_folded(dart[0], dart[1], dart[2], dart[3]));
        // A convex quad, either orientation, is not folded; a skew (non-planar) one neither.
        let sq = [v(0.0, 0.0), v(1.0, 0.0), v(1.0, 1.0), v(0.0, 1.0)];
        assert!(!quad_is_folded(sq[0], sq[1], sq[2], sq[3]));
        assert!(!quad_is_folded(sq[3], sq[2], sq[1], sq[0]));
        let skew = [sq[0], sq[1], sq[2] + DVec3::Z * 0.3, sq[3]];
        assert!(!quad_is_folded(skew[0], skew[1], skew[2], skew[3]));
        // Repeated node.
        assert!(quad_is_folded(sq[0], sq[1], sq[1], sq[3]));
    }

    #[test]
    fn cell_q_never_panics() {
        let h = 3f64.sqrt() / 2.0;
        let grid = Grid {
            nodes: vec![v(0.0, 0.0), v(1.0, 0.0), v(0.5, h), v(f64::NAN, 0.0)],
            cells: vec![],
        };
        assert!((cell_q(&grid, &Cell::Tri([0, 1, 2])) - 1.0).abs() < EPS);
        assert_eq!(cell_q(&grid, &Cell::Tri([0, 1, 9])), 0.0);
        assert_eq!(cell_q(&grid, &Cell::Tri([0, 1, 3])), 0.0);
        assert_eq!(cell_q(&grid, &Cell::Tri([0, 0, 1])), 0.0);
        assert_eq!(cell_q(&grid, &Cell::Quad([0, 1, 2, u32::MAX])), 0.0);
        assert!(!cell_is_folded(&grid, &Cell::Tri([0, 1, 2])));
        assert!(cell_is_folded(&grid, &Cell::Quad([0, 1, 2, 7])));
    }

    #[test]
    fn mean_std_by_hand() {
        assert_eq!(mean_std(&[]), None);
        assert_eq!(mean_std(&[0.7]), Some((0.7, 0.0)));
        // 2, 4, 4, 4, 5, 5, 7, 9: mean 5, Σ(x−5)² = 9+1+1+1+0+0+4+16 = 32, s = √(32/7).
        let (m, s) = mean_std(&[2.0, 4.0, 4.0, 4.0, 5.0, 5.0, 7.0, 9.0]).unwrap();
        assert!((m - 5.0).abs() < EPS);
        assert!((s - (32.0f64 / 7.0).sqrt()).abs() < EPS);
    }
}
