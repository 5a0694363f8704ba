//! Corner cutting on a created boundary (paper 7.3: "the edges around the boundary are
//! adjusted ... by connecting the related nodes"): a boundary node left with only two
//! triangles sits at a convex corner of the filtered outline (120° in a triangle lattice).
//! Held on a smooth trim curve, that corner is forced towards 180° and both triangles shear,
//! so the node is dropped and its two outer neighbours connected instead, where that makes the
//! better triangle once the boundary nodes sit on the trim. The cut leaves the inner node one
//! triangle short (an irregular vertex), so it is only made where it pays. A quad corner node
//! left in one quad with both its edges created is the same corner in a quad pattern: on the
//! trim it flattens the quad towards a triangle with a 180° corner, so the quad becomes the
//! triangle of its other three nodes where that is predicted better (no valence changes).

use springgrid_geometry::{Cell, DVec2};

use crate::cleanup::{EdgeCounts, edge_key};

/// How much worse than the quad it replaces a quad corner's triangle may be predicted and still
/// be made: the prediction (boundary nodes moved onto the trim, nothing relaxed) undersells
/// the triangle, which the relaxation evens out more easily than the flattened quad, and this
/// cut changes no valence. The value first measured on the trimmed examples (`patch-outline`
/// M1 0.457 to 0.590, M2 0.309 to 0.602). A corner of two triangles gets no margin: its cut
/// costs an irregular vertex, and with none `patch-outline` M3 and M4 keep their min q with
/// 1 and 4 fewer singular vertices.
const CUT_MARGIN: f64 = 0.05;

/// The corner cuts made: `(kept cell, removed cell, new triangle)` in input indices (kept and
/// removed are the same cell when a quad's corner is cut, the quad becoming the triangle).
pub(crate) type Cut = (usize, usize, [u32; 3]);

/// Cuts every convex corner of two triangles whose both outer edges are boundary edges the
/// filtering created (not boundary edges of `input`), until none is left. `shapes` holds one
/// entry per input cell (`None` once removed); `node_uv` orients the new triangle.
///
/// # Runtime
/// `O(C log C)` per pass; a pass that cuts nothing ends it.
pub(crate) fn cut_corners(
    input: &[Cell],
    shapes: &mut [Option<Cell>],
    node_uv: &[DVec2],
    period: Option<f64>,
    project: &dyn Fn(DVec2) -> DVec2,
) -> Vec<Cut> {
    let input_edges = EdgeCounts::new(input.iter());
    let mut cuts = Vec::new();
    loop {
        let edges = EdgeCounts::new(shapes.iter().flatten());
        let created =
            |a: u32, b: u32| edges.get(edge_key(a, b)) == 1 && input_edges.get(edge_key(a, b)) != 1;
        let mut around: Vec<Vec<usize>> = vec![Vec::new(); node_uv.len()];
        for (c, s) in shapes.iter().enumerate() {
            if let Some(s) = s {
                for &v in s.nodes() {
                    around[v as usize].push(c);
                }
            }
        }
        let mut touched = vec![false; node_uv.len()];
        let mut any = false;
        // A node's point unwrapped near `v`'s, then where the boundary nodes would sit.
        let p_of = |v: u32| {
            move |n: u32| {
                let q = node_uv[n as usize];
                match period {
                    Some(per) => DVec2::new(
                        springgrid_geometry::unwrap_near(q.x, node_uv[v as usize].x, per),
                        q.y,
                    ),
                    None => q,
                }
            }
        };
        let cut_quad_corner = |v: u32,
                               c: usize,
                               shapes: &[Option<Cell>],
                               created: &dyn Fn(u32, u32) -> bool,
                               edges: &EdgeCounts,
                               p: &dyn Fn(u32) -> DVec2|
         -> Option<Cut> {
            let Some(Cell::Quad(q)) = shapes[c] else {
                return None;
            };
            let k = q.iter().position(|&x| x == v)?;
            let (x2, b, x1) = (q[(k + 1) % 4], q[(k + 2) % 4], q[(k + 3) % 4]);
            if !created(v, x1) || !created(v, x2) || edges.get(edge_key(x1, x2)) > 0 {
                return None;
            }
            let spread = (p(x2) - p(v)).perp_dot(p(x1) - p(v));
            let new = (p(x2) - p(x1)).perp_dot(p(b) - p(x1));
            let turn = (p(x2) - p(v)).perp_dot(p(b) - p(v)).signum();
            if spread * turn <= 0.0 || new * turn <= 0.0 {
                return None;
            }
            let (v_on, x1_on, x2_on) = (project(p(v)), project(p(x1)), project(p(x2)));
            let kept = quad_quality([v_on, x2_on, p(b), x1_on]);
            let cut = shape_quality(x1_on, x2_on, p(b)) * turn;
            (cut > kept - CUT_MARGIN).then_some((c, c, [x1, x2, b]))
        };
        for v in 0..node_uv.len() as u32 {
            let cells = &around[v as usize];
            if cells.len() == 1 {
                if let Some(cut) = cut_quad_corner(v, cells[0], shapes, &created, &edges, &p_of(v))
                {
                    if cut.2.iter().chain([&v]).all(|&n| !touched[n as usize]) {
                        shapes[cells[0]] = Some(Cell::Tri(cut.2));
                        for n in cut.2.iter().chain([&v]) {
                            touched[*n as usize] = true;
                        }
                        cuts.push(cut);
                        any = true;
                    }
                }
                continue;
            }
            if cells.len() != 2 {
                continue;
            }
            let (c1, c2) = (cells[0], cells[1]);
            let (Some(Cell::Tri(t1)), Some(Cell::Tri(t2))) = (shapes[c1], shapes[c2]) else {
                continue;
            };
            // Rotate each so it starts at v: t = (v, a, b).
            let rot = |t: [u32; 3]| {
                let k = t.iter().position(|&x| x == v).unwrap();
                [t[k], t[(k + 1) % 3], t[(k + 2) % 3]]
            };
            let (mut t1, mut t2) = (rot(t1), rot(t2));
            // Order them around v so they share (v, b): t1 = (v, x1, b), t2 = (v, b, x2).
            if t1[2] != t2[1] {
                std::mem::swap(&mut t1, &mut t2);
            }
            if t1[2] != t2[1] {
                continue;
            }
            let (x1, b, x2) = (t1[1], t1[2], t2[2]);
            if x1 == x2 || !created(v, x1) || !created(v, x2) || edges.get(edge_key(x1, x2)) > 0 {
                continue;
            }
            if [v, x1, b, x2].iter().any(|&n| touched[n as usize]) {
                continue;
            }
            let p = |n: u32| {
                let q = node_uv[n as usize];
                match period {
                    Some(per) => DVec2::new(
                        springgrid_geometry::unwrap_near(q.x, node_uv[v as usize].x, per),
                        q.y,
                    ),
                    None => q,
                }
            };
            let area = |a: DVec2, b: DVec2, c: DVec2| (b - a).perp_dot(c - a);
            let old = area(p(v), p(x1), p(b));
            let new = area(p(x1), p(b), p(x2));
            // Only a convex corner (the two triangles span less than 180° at v) whose new
            // triangle turns the same way, with real area.
            let spread = (p(x1) - p(v)).perp_dot(p(x2) - p(v));
            if old == 0.0 || spread * old.signum() <= 0.0 || new * old.signum() <= 1e-3 * old.abs()
            {
                continue;
            }
            // Predicted shapes with the boundary nodes on the trim: the corner's two triangles
            // against the cut's one, each signed by the corner's turn so that a grid running
            // clockwise in the plane (a ring's) is judged as one running counter-clockwise is.
            // The cut leaves `b` a triangle short (an irregular vertex), so it is made only
            // where it is predicted strictly better, without the quad cut's margin.
            let (v_on, x1_on, x2_on) = (project(p(v)), project(p(x1)), project(p(x2)));
            if !cut_pays(
                [[v_on, x1_on, p(b)], [v_on, p(b), x2_on]],
                [x1_on, p(b), x2_on],
                old.signum(),
            ) {
                continue;
            }
            shapes[c1] = Some(Cell::Tri([x1, b, x2]));
            shapes[c2] = None;
            cuts.push((c1, c2, [x1, b, x2]));
            for n in [v, x1, b, x2] {
                touched[n as usize] = true;
            }
            any = true;
        }
        if !any {
            return cuts;
        }
    }
}

/// Whether cutting a corner of two triangles pays: the cut's one triangle `cut` is predicted
/// better than the worse of the corner's two, `kept`, all three read with the corner's `turn`
/// (`1.0` counter-clockwise in the plane, `-1.0` clockwise), so that a mirrored corner is
/// judged as its mirror image is.
fn cut_pays(kept: [[DVec2; 3]; 2], cut: [DVec2; 3], turn: f64) -> bool {
    let q = |t: [DVec2; 3]| shape_quality(t[0], t[1], t[2]) * turn;
    q(cut) > q(kept[0]).min(q(kept[1]))
}

/// A quad's shape as its worst corner triangle's [`shape_quality`] over a square's (`√3/2`):
/// 1 for a square, 0 when a corner flattens to 180°; signed by the turn of its first corner.
fn quad_quality(p: [DVec2; 4]) -> f64 {
    let turn = (p[1] - p[0]).perp_dot(p[3] - p[0]).signum();
    let worst = (0..4)
        .map(|k| shape_quality(p[(k + 3) % 4], p[k], p[(k + 1) % 4]) * turn)
        .fold(f64::INFINITY, f64::min);
    worst / (0.5 * 3f64.sqrt())
}

/// `4√3 A / (a² + b² + c²)`: 1 for an equilateral triangle, 0 for a flat one, negative
/// when it turns clockwise.
fn shape_quality(a: DVec2, b: DVec2, c: DVec2) -> f64 {
    let area = 0.5 * (b - a).perp_dot(c - a);
    let sum = a.distance_squared(b) + b.distance_squared(c) + c.distance_squared(a);
    if sum > 0.0 {
        4.0 * 3f64.sqrt() * area / sum
    } else {
        0.0
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A corner v sticking out above the trim y = 0 (x1 = 0, x2 = 2), b inside below it;
    /// the cells above v were removed, so v-x1 and v-x2 are created edges:
    /// ```text
    ///        w     w2
    ///          v
    ///   x1 ---------- x2      (the trim)
    ///          b
    /// ```
    fn corner_on_a_trim() -> (Vec<DVec2>, Vec<Cell>) {
        let uv = vec![
            DVec2::new(0.0, 0.0),  // 0 x1
            DVec2::new(2.0, 0.0),  // 1 x2
            DVec2::new(1.0, -1.7), // 2 b
            DVec2::new(1.0, 0.5),  // 3 v
            DVec2::new(0.0, 1.5),  // 4 w
            DVec2::new(2.0, 1.5),  // 5 w2
        ];
        let input = vec![
            Cell::Tri([3, 0, 2]),
            Cell::Tri([3, 2, 1]),
            Cell::Tri([0, 3, 4]),
            Cell::Tri([3, 1, 5]),
        ];
        (uv, input)
    }

    #[test]
    fn a_sharp_corner_on_a_straight_trim_is_cut_and_a_mild_one_kept() {
        let (mut uv, input) = corner_on_a_trim();
        let on_trim = |p: DVec2| DVec2::new(p.x, 0.0);
        let fresh = || vec![Some(input[0]), Some(input[1]), None, None];
        // On the trim, v flattens the corner's two triangles (q 0.76) while x1 b x2 is
        // equilateral-like (q 1.0): cut.
        let mut shapes = fresh();
        let cuts = cut_corners(&input, &mut shapes, &uv, None, &on_trim);
        assert_eq!(cuts, vec![(0, 1, [0, 2, 1])]);
        assert_eq!(shapes[0], Some(Cell::Tri([0, 2, 1])));
        assert_eq!(shapes[1], None);
        // With b close under the trim the two triangles stay better than the cut: kept.
        uv[2] = DVec2::new(1.0, -0.8);
        let mut shapes = fresh();
        assert!(cut_corners(&input, &mut shapes, &uv, None, &on_trim).is_empty());
        assert_eq!(shapes, fresh());
    }

    /// The same corner mirrored (`x -> -x`), so that its cells run clockwise in the plane as a
    /// ring's do: the cut is made exactly where the counter-clockwise corner's is. Before the
    /// corner's turn signed the prediction, the clockwise corner read its qualities negated and
    /// kept the 0.263 triangle of `sunvalley-trimmed` M3.
    #[test]
    fn a_clockwise_corner_is_cut_as_its_mirror_image() {
        let (ccw, input) = corner_on_a_trim();
        let on_trim = |p: DVec2| DVec2::new(p.x, 0.0);
        let fresh = || vec![Some(input[0]), Some(input[1]), None, None];
        for b_y in [-1.7, -0.8] {
            let mut uv = ccw.clone();
            uv[2].y = b_y;
            let mirrored: Vec<DVec2> = uv.iter().map(|p| DVec2::new(-p.x, p.y)).collect();
            let (mut a, mut m) = (fresh(), fresh());
            let cut_ccw = cut_corners(&input, &mut a, &uv, None, &on_trim);
            let cut_cw = cut_corners(&input, &mut m, &mirrored, None, &on_trim);
            assert_eq!(cut_ccw, cut_cw, "b at y = {b_y}");
            assert_eq!(a, m);
            // Cut for the deep b (the corner's two triangles flatten on the trim), kept for the
            // shallow one.
            assert_eq!(cut_cw.len(), usize::from(b_y < -1.0), "b at y = {b_y}");
        }
    }

    #[test]
    fn a_cut_pays_only_when_predicted_better_whichever_way_the_corner_turns() {
        let flat = [
            DVec2::new(0.0, 0.0),
            DVec2::new(2.0, 0.0),
            DVec2::new(1.0, 0.1),
        ];
        let fair = [
            DVec2::new(0.0, 0.0),
            DVec2::new(2.0, 0.0),
            DVec2::new(1.0, 1.7),
        ];
        let flip = |t: [DVec2; 3]| [t[0], t[2], t[1]];
        // Counter-clockwise: a fair cut beats a corner with one flat triangle, not the reverse.
        assert!(cut_pays([fair, flat], fair, 1.0));
        assert!(!cut_pays([fair, fair], flat, 1.0));
        // The same triangles turned clockwise, read with turn -1: the same answers.
        assert!(cut_pays([flip(fair), flip(flat)], flip(fair), -1.0));
        assert!(!cut_pays([flip(fair), flip(fair)], flip(flat), -1.0));
        // A tie is no gain: the cut costs an irregular vertex.
        assert!(!cut_pays([fair, fair], fair, 1.0));
    }

    /// A quad whose corner node `v` is left in it alone, with both its edges created: held on a
    /// straight trim, `v` flattens the quad to a triangle with a 180° corner (M1 and M2 on the
    /// `patch-outline`), so `v` goes and the quad becomes that triangle; held where it stands
    /// as a square's corner, the quad stays.
    #[test]
    fn a_quad_flattened_on_the_trim_becomes_its_triangle() {
        //          v            (w, w2 above it were removed)
        //   x1 ---------- x2    (the trim)
        //          b
        let uv = vec![
            DVec2::new(0.0, 0.0),  // 0 x1
            DVec2::new(2.0, 0.0),  // 1 x2
            DVec2::new(1.0, -1.5), // 2 b
            DVec2::new(1.0, 0.5),  // 3 v
            DVec2::new(0.0, 1.5),  // 4 w
            DVec2::new(2.0, 1.5),  // 5 w2
        ];
        let input = vec![
            Cell::Quad([0, 2, 1, 3]),
            Cell::Tri([0, 3, 4]),
            Cell::Tri([3, 1, 5]),
        ];
        let fresh = || vec![Some(input[0]), None, None];
        let mut shapes = fresh();
        let on_trim = |p: DVec2| DVec2::new(p.x, 0.0);
        let cuts = cut_corners(&input, &mut shapes, &uv, None, &on_trim);
        assert_eq!(cuts.len(), 1);
        let Some(Cell::Tri(t)) = shapes[0] else {
            panic!("{shapes:?}");
        };
        let mut sorted = t;
        sorted.sort_unstable();
        assert_eq!(sorted, [0, 1, 2]);
        // Counter-clockwise like the quad.
        let [a, b, c] = t.map(|n| uv[n as usize]);
        assert!((b - a).perp_dot(c - a) > 0.0);
        // A square's corner held in place: the quad is better than the triangle.
        let mut square = uv.clone();
        square[2] = DVec2::new(1.0, -1.0);
        square[3] = DVec2::new(1.0, 1.0);
        let mut shapes = fresh();
        assert!(cut_corners(&input, &mut shapes, &square, None, &|p| p).is_empty());
        assert_eq!(shapes, fresh());
    }

    #[test]
    fn a_reflex_corner_is_left_alone() {
        // Node 0 with two triangles spanning more than 180 degrees.
        let uv = vec![
            DVec2::new(0.0, 0.0),
            DVec2::new(1.0, 0.2),
            DVec2::new(0.0, 1.0),
            DVec2::new(-1.0, 0.2),
            DVec2::new(0.0, -1.0),
        ];
        let input = vec![
            Cell::Tri([0, 1, 2]),
            Cell::Tri([0, 2, 3]),
            Cell::Tri([0, 3, 4]),
            Cell::Tri([0, 4, 1]),
        ];
        let mut shapes = vec![Some(input[0]), Some(input[1]), None, None];
        // Two triangles over 0: angles 1-0-2 and 2-0-3 sum below 180 here, so make it reflex:
        // move 1 and 3 below 0.
        let mut uv2 = uv.clone();
        uv2[1] = DVec2::new(1.0, -0.5);
        uv2[3] = DVec2::new(-1.0, -0.5);
        assert!(cut_corners(&input, &mut shapes, &uv2, None, &|p| p).is_empty());
    }
}
