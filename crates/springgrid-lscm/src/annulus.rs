//! The conformal map of a ringed surface (two boundary loops, annulus topology; paper section
//! 7.1) onto a cylinder: a radial coordinate `ρ` from 0 on the inner loop to 1 on the outer
//! loop, and an angular coordinate `θ` running once around with period `P`.
//!
//! Why this and not "cut, then LSCM": LSCM of a cut annulus has a free boundary, so its two
//! loops do not come out as two parallel lines, the cut's two copies do not match, and the
//! initial grid's lines would have to cross a seam that moves. The cylinder map is the
//! annulus's own conformal structure: `ρ` is harmonic with `ρ = 0, 1` on the loops, `θ` its
//! harmonic conjugate, both boundary loops are straight lines `ρ = const`, and the period `P`
//! (the circumference of the cylinder of height 1) is the annulus's conformal modulus. Uniform
//! steps of `ρ` and `θ` then make near-square cells whose size grades with the ring's
//! circumference, which is what a grid of fixed count around must do to stay regular.
//!
//! The conjugate is found on a cut: a shortest edge path from the inner to the outer loop
//! makes the mesh a disk; `θ` jumps by `P` across it. `θ` and `P` together minimise the
//! least-squares conformal energy `Σ_t A_t |∇θ - n × ∇ρ|²`, one sparse Cholesky solve.

use std::collections::VecDeque;

use faer::linalg::solvers::Solve;
use faer::sparse::{SparseColMat, Triplet};
use faer::{Mat, Side};
use springgrid_geometry::{AnnulusMap, DVec3, SurfaceMesh};

use crate::LscmError;
use crate::unit_scale::unit_scaled;

/// Maps a ringed surface onto a cylinder (see the module docs).
///
/// # Errors
/// [`LscmError::NotARing`] when the mesh does not have exactly two boundary loops;
/// [`LscmError::IsolatedVertex`] for a vertex no triangle uses;
/// [`LscmError::IllConditioned`] / [`LscmError::NonFiniteResult`] for a numerically singular
/// mesh; [`LscmError::SolverFailed`] for springgrid's own failure.
///
/// # Runtime
/// Two sparse Cholesky factorisations of `V`-square cotangent Laplacians (about the cost of
/// one LSCM solve), plus `O(V + F)` for the cut.
pub fn annulus_map(mesh: &SurfaceMesh) -> Result<AnnulusMap, LscmError> {
    // The map is dimensionless: a mesh near 1e100 or 1e-80 maps as its exact unit-size copy.
    if let Some((scaled, _)) = unit_scaled(mesh) {
        return annulus_map(&scaled);
    }
    let loops = mesh.boundary_loops();
    if loops.len() != 2 {
        return Err(LscmError::NotARing { loops: loops.len() });
    }
    // An unused vertex would count in V below and pass for a handle: name it instead.
    let mut used = vec![false; mesh.positions().len()];
    for &v in mesh.triangles().iter().flatten() {
        used[v as usize] = true;
    }
    if let Some(vertex) = used.iter().position(|&u| !u) {
        return Err(LscmError::IsolatedVertex {
            vertex: vertex as u32,
        });
    }
    // An annulus has Euler characteristic V - E + F = 0; two loops on a handle do not.
    let mut edges: Vec<(u32, u32)> = mesh
        .triangles()
        .iter()
        .flat_map(|t| (0..3).map(move |k| (t[k].min(t[(k + 1) % 3]), t[k].max(t[(k + 1) % 3]))))
        .collect();
    edges.sort_unstable();
    edges.dedup();
    let euler = mesh.positions().len() as i64 - edges.len() as i64 + mesh.triangles().len() as i64;
    if euler != 0 {
        return Err(LscmError::NotAnAnnulus { euler });
    }
    let (outer_loop, inner_loop) = if mesh.loop_length(0) >= mesh.loop_length(1) {
        (0, 1)
    } else {
        (1, 0)
    };
    let v_count = mesh.positions().len();
    let tris = mesh.triangles();
    let frames: Vec<TriangleFrame> = (0..tris.len())
        .map(|t| TriangleFrame::new(mesh.triangle_points(t)))
        .collect();

    // ρ: harmonic, Dirichlet 0 / 1 on the loops.
    let mut fixed: Vec<Option<f64>> = vec![None; v_count];
    for &v in &loops[inner_loop] {
        fixed[v as usize] = Some(0.0);
    }
    for &v in &loops[outer_loop] {
        fixed[v as usize] = Some(1.0);
    }
    let radial = solve_laplace(mesh, &frames, &fixed, &vec![DVec3::ZERO; tris.len()], None)?.0;

    // The cut and, per triangle corner, whether it sits on the cut's far side (`+P`).
    let far =
        cut_sides(mesh, &loops[inner_loop], &loops[outer_loop]).ok_or(LscmError::SolverFailed {
            detail: "no edge path joins the ring's two loops".into(),
        })?;

    // θ: least squares against g = n × ∇ρ per triangle, θ_corner = θ_v + P far_corner.
    // Normal equations: L θ = b_g - P b_h; θ = x_g - P x_h; then P minimises the energy.
    let g: Vec<DVec3> = frames
        .iter()
        .zip(tris)
        .map(|(f, tri)| f.normal.cross(f.gradient(tri.map(|v| radial[v as usize]))))
        .collect();
    let h: Vec<DVec3> = frames
        .iter()
        .zip(&far)
        .map(|(f, c)| f.gradient(c.map(f64::from)))
        .collect();
    let mut pinned = vec![None; v_count];
    pinned[loops[inner_loop][0] as usize] = Some(0.0);
    let (x_g, x_h) = {
        let x = solve_laplace(mesh, &frames, &pinned, &g, Some(&h))?;
        (x.0, x.1)
    };
    let (mut num, mut den) = (0.0, 0.0);
    for (t, tri) in tris.iter().enumerate() {
        let f = &frames[t];
        let r0 = f.gradient(tri.map(|v| x_g[v as usize])) - g[t];
        let r1 = h[t] - f.gradient(tri.map(|v| x_h[v as usize]));
        num += f.area * r0.dot(r1);
        den += f.area * r1.dot(r1);
    }
    if den.is_nan() || den <= 0.0 {
        return Err(LscmError::SolverFailed {
            detail: "the ring's cut has no far side".into(),
        });
    }
    let p = -num / den;
    let angular: Vec<f64> = x_g.iter().zip(&x_h).map(|(a, b)| a - p * b).collect();
    // The sign of the jump only says which side of the cut was labelled far; θ itself keeps
    // the mesh's orientation either way.
    let period = p.abs();
    if let Some(vertex) = angular
        .iter()
        .chain(&radial)
        .position(|x| !x.is_finite())
        .map(|i| i % v_count)
    {
        return Err(LscmError::NonFiniteResult {
            vertex: vertex as u32,
        });
    }
    let angular = angular.iter().map(|a| a.rem_euclid(period)).collect();
    Ok(AnnulusMap {
        radial,
        angular,
        period,
        inner_loop,
        outer_loop,
    })
}

/// A triangle's unit normal, area and hat-function gradients.
struct TriangleFrame {
    normal: DVec3,
    area: f64,
    /// `∇φ_k`, the gradient of corner `k`'s hat function in the triangle's plane.
    grad: [DVec3; 3],
}

impl TriangleFrame {
    fn new(p: [DVec3; 3]) -> Self {
        let n = (p[1] - p[0]).cross(p[2] - p[0]);
        let double_area = n.length();
        let normal = n / double_area;
        // ∇φ_k = n × e_k / 2A with e_k the edge opposite corner k, counter-clockwise.
        let grad = [0, 1, 2].map(|k| normal.cross(p[(k + 2) % 3] - p[(k + 1) % 3]) / double_area);
        Self {
            normal,
            area: 0.5 * double_area,
            grad,
        }
    }

    fn gradient(&self, values: [f64; 3]) -> DVec3 {
        self.grad[0] * values[0] + self.grad[1] * values[1] + self.grad[2] * values[2]
    }
}

/// Minimises `Σ_t A_t |∇x - g_t|²` over the vertices not in `fixed` (the cotangent Laplacian,
/// `L x = Σ A ∇φ · g`), and, when `h` is given, also `Σ_t A_t |∇y - h_t|²` with the same
/// fixed values set to zero. Returns `(x, y)` (`y` empty without `h`).
fn solve_laplace(
    mesh: &SurfaceMesh,
    frames: &[TriangleFrame],
    fixed: &[Option<f64>],
    g: &[DVec3],
    h: Option<&[DVec3]>,
) -> Result<(Vec<f64>, Vec<f64>), LscmError> {
    let mut index = vec![u32::MAX; fixed.len()];
    let mut free = 0usize;
    for (v, f) in fixed.iter().enumerate() {
        if f.is_none() {
            index[v] = free as u32;
            free += 1;
        }
    }
    let columns = if h.is_some() { 2 } else { 1 };
    let mut rhs = Mat::<f64>::zeros(free, columns);
    let mut triplets = Vec::with_capacity(9 * frames.len());
    for (t, tri) in mesh.triangles().iter().enumerate() {
        let f = &frames[t];
        for i in 0..3 {
            let fi = index[tri[i] as usize];
            if fi == u32::MAX {
                continue;
            }
            let fi = fi as usize;
            rhs[(fi, 0)] += f.area * f.grad[i].dot(g[t]);
            if let Some(h) = h {
                rhs[(fi, 1)] += f.area * f.grad[i].dot(h[t]);
            }
            for j in 0..3 {
                let w = f.area * f.grad[i].dot(f.grad[j]);
                match (index[tri[j] as usize], fixed[tri[j] as usize]) {
                    (u32::MAX, Some(value)) => rhs[(fi, 0)] -= w * value,
                    (fj, _) if fj as usize <= fi => triplets.push(Triplet::new(fi, fj as usize, w)),
                    _ => {}
                }
            }
        }
    }
    let solver_failed = |detail: String| LscmError::SolverFailed { detail };
    let lower = SparseColMat::<usize, f64>::try_new_from_triplets(free, free, &triplets)
        .map_err(|e| solver_failed(format!("{e:?}")))?;
    let llt = lower.sp_cholesky(Side::Lower).map_err(|e| match e {
        faer::sparse::linalg::LltError::Numeric(
            faer::linalg::cholesky::llt::factor::LltError::NonPositivePivot { index },
        ) => LscmError::IllConditioned { pivot: index },
        faer::sparse::linalg::LltError::Generic(e) => solver_failed(format!("{e:?}")),
    })?;
    llt.solve_in_place(rhs.as_mut());
    let scatter = |c: usize, fixed_as_zero: bool| -> Vec<f64> {
        (0..fixed.len())
            .map(|v| match fixed[v] {
                Some(value) => {
                    if fixed_as_zero {
                        0.0
                    } else {
                        value
                    }
                }
                None => rhs[(index[v] as usize, c)],
            })
            .collect()
    };
    let x = scatter(0, false);
    let y = if h.is_some() {
        scatter(1, true)
    } else {
        Vec::new()
    };
    Ok((x, y))
}

/// Cuts the ring along a shortest edge path from `inner` to `outer` and returns, per triangle
/// corner, whether the corner is a cut vertex seen from the cut's far side.
fn cut_sides(mesh: &SurfaceMesh, inner: &[u32], outer: &[u32]) -> Option<Vec<[bool; 3]>> {
    let v_count = mesh.positions().len();
    let tris = mesh.triangles();
    let mut on_boundary = vec![0u8; v_count];
    for &v in inner {
        on_boundary[v as usize] = 1;
    }
    for &v in outer {
        on_boundary[v as usize] = 2;
    }
    let mut incident: Vec<Vec<u32>> = vec![Vec::new(); v_count];
    for (t, tri) in tris.iter().enumerate() {
        for &v in tri {
            incident[v as usize].push(t as u32);
        }
    }
    // Breadth-first from the whole inner loop through interior vertices to the outer loop.
    let mut parent = vec![u32::MAX; v_count];
    let mut seen = vec![false; v_count];
    let mut queue = VecDeque::new();
    for &v in inner {
        seen[v as usize] = true;
        queue.push_back(v);
    }
    let mut end = u32::MAX;
    'search: while let Some(v) = queue.pop_front() {
        for &t in &incident[v as usize] {
            for &w in &tris[t as usize] {
                if seen[w as usize] {
                    continue;
                }
                // An inner vertex may step to the outer loop or into the interior; an interior
                // vertex anywhere but back to the inner loop.
                if on_boundary[w as usize] == 2 {
                    parent[w as usize] = v;
                    end = w;
                    break 'search;
                }
                if on_boundary[w as usize] == 0 {
                    seen[w as usize] = true;
                    parent[w as usize] = v;
                    queue.push_back(w);
                }
            }
        }
    }
    // A valid two-loop mesh is connected, so the outer loop is always reached.
    if end == u32::MAX {
        return None;
    }
    let mut path = vec![end];
    while parent[*path.last().unwrap() as usize] != u32::MAX {
        path.push(parent[*path.last().unwrap() as usize]);
    }
    path.reverse();
    let mut on_path = vec![false; v_count];
    for &v in &path {
        on_path[v as usize] = true;
    }
    let blocked = |a: u32, b: u32| {
        path.windows(2)
            .any(|w| (w[0] == a && w[1] == b) || (w[0] == b && w[1] == a))
    };
    let mut far = vec![[false; 3]; tris.len()];
    for (i, &w) in path.iter().enumerate() {
        // Split w's fan at the cut edges into its two sides; the near side holds the triangle
        // to the left of a cut edge (the one that has it counter-clockwise).
        let fan = &incident[w as usize];
        let mut side = vec![usize::MAX; fan.len()];
        let mut label = 0;
        for start in 0..fan.len() {
            if side[start] != usize::MAX {
                continue;
            }
            side[start] = label;
            let mut stack = vec![start];
            while let Some(a) = stack.pop() {
                for b in 0..fan.len() {
                    if side[b] == usize::MAX {
                        let shared = shared_other(tris[fan[a] as usize], tris[fan[b] as usize], w);
                        if let Some(x) = shared
                            && !blocked(w, x)
                        {
                            side[b] = label;
                            stack.push(b);
                        }
                    }
                }
            }
            label += 1;
        }
        let next = if i + 1 < path.len() {
            (w, path[i + 1])
        } else {
            (path[i - 1], w)
        };
        let near = fan
            .iter()
            .position(|&t| has_directed_edge(tris[t as usize], next.0, next.1))
            .map(|k| side[k]);
        for (k, &t) in fan.iter().enumerate() {
            if Some(side[k]) != near {
                let corner = tris[t as usize].iter().position(|&x| x == w).unwrap();
                far[t as usize][corner] = true;
            }
        }
    }
    debug_assert!(path.iter().all(|&v| on_path[v as usize]));
    Some(far)
}

/// The vertex other than `w` on the edge two triangles share through `w`, if they share one.
fn shared_other(a: [u32; 3], b: [u32; 3], w: u32) -> Option<u32> {
    a.iter().copied().find(|&x| x != w && b.contains(&x))
}

fn has_directed_edge(t: [u32; 3], a: u32, b: u32) -> bool {
    (0..3).any(|k| t[k] == a && t[(k + 1) % 3] == b)
}

#[cfg(test)]
mod tests {
    use super::*;
    use springgrid_geometry::unwrap_near;
    use std::f64::consts::TAU;

    /// A flat annulus `r0 ≤ |x| ≤ r1`, `nt` around, `nr` rings, optionally lifted into a cone.
    fn annulus(r0: f64, r1: f64, nt: usize, nr: usize, lift: f64) -> SurfaceMesh {
        let mut p = Vec::new();
        for j in 0..=nr {
            let r = r0 * (r1 / r0).powf(j as f64 / nr as f64);
            for i in 0..nt {
                let a = TAU * (i as f64 + 0.5 * (j % 2) as f64) / nt as f64;
                p.push(DVec3::new(r * a.cos(), r * a.sin(), lift * r));
            }
        }
        let mut t = Vec::new();
        let n = nt as u32;
        for j in 0..nr as u32 {
            for i in 0..n {
                let a = j * n + i;
                let b = j * n + (i + 1) % n;
                let c = (j + 1) * n + (i + 1) % n;
                let d = (j + 1) * n + i;
                // Counter-clockwise seen from +z.
                if j % 2 == 0 {
                    t.push([a, d, b]);
                    t.push([b, d, c]);
                } else {
                    t.push([a, c, b]);
                    t.push([a, d, c]);
                }
            }
        }
        SurfaceMesh::new(p, t).unwrap()
    }

    #[test]
    fn flat_annulus_maps_to_log_polar_coordinates() {
        let mesh = annulus(1.0, std::f64::consts::E, 96, 24, 0.0);
        let map = annulus_map(&mesh).unwrap();
        // Modulus 2π / ln(R / r) = 2π.
        assert!((map.period - TAU).abs() < 0.01 * TAU, "{}", map.period);
        for (v, p) in mesh.positions().iter().enumerate() {
            let rho = p.truncate().length().ln();
            assert!(
                (map.radial[v] - rho).abs() < 2e-3,
                "{v}: {} vs {rho}",
                map.radial[v]
            );
        }
        // θ is the polar angle up to a shift (and scale period / 2π = 1).
        let p0 = mesh.positions()[0];
        let shift = map.angular[0] - p0.y.atan2(p0.x);
        for (v, p) in mesh.positions().iter().enumerate() {
            let want = (p.y.atan2(p.x) + shift).rem_euclid(map.period);
            let d = unwrap_near(map.angular[v], want, map.period) - want;
            assert!(d.abs() < 0.01, "{v}: {} vs {want}", map.angular[v]);
        }
    }

    #[test]
    fn angular_coordinate_runs_counter_clockwise_with_the_mesh() {
        let mesh = annulus(2.0, 5.0, 40, 8, 0.7);
        let map = annulus_map(&mesh).unwrap();
        for t in 0..mesh.triangles().len() {
            let th = map.triangle_angles(&mesh, t);
            let r = mesh.triangles()[t].map(|v| map.radial[v as usize]);
            // The (θ, ρ) triangle is clockwise when (ρ, θ) keeps orientation: (θ, ρ) swaps axes.
            let area = (th[1] - th[0]) * (r[2] - r[0]) - (th[2] - th[0]) * (r[1] - r[0]);
            assert!(area < 0.0, "triangle {t}: {area}");
        }
    }

    #[test]
    fn an_unused_vertex_is_named_not_taken_for_a_handle() {
        let mesh = annulus(2.0, 5.0, 12, 3, 0.0);
        let unused = mesh.positions().len() as u32;
        let mut p = mesh.positions().to_vec();
        p.push(DVec3::new(9.0, 9.0, 9.0));
        let with_unused = SurfaceMesh::new(p, mesh.triangles().to_vec()).unwrap();
        assert_eq!(
            annulus_map(&with_unused),
            Err(LscmError::IsolatedVertex { vertex: unused })
        );
    }

    #[test]
    fn a_patch_is_not_a_ring() {
        let mesh =
            SurfaceMesh::new(vec![DVec3::ZERO, DVec3::X, DVec3::Y], vec![[0, 1, 2]]).unwrap();
        assert_eq!(annulus_map(&mesh), Err(LscmError::NotARing { loops: 1 }));
    }
}
