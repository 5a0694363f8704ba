//! Internal and external boundaries (paper 7.3, 7.4) and the trimmed Sun Valley (Fig. 33):
//! the grid generated on the untrimmed surface, filtered by Eqs. (18-19), relaxed with its new
//! boundary on the trim curves.

use springgrid::{
    Example, GridInputs, GridOptions, GridResult, GridSize, Pattern, SurfaceMesh, Topology,
    TrimKind, generate_with,
};

use crate::invariants;

fn run(ex: Example, pattern: Pattern) -> (SurfaceMesh, GridResult) {
    run_with_trims(ex, &ex.trim_uv(), pattern)
}

/// `ex`'s base surface at `ex`'s defaults, cut by loops given in the base's own `(u, v)`.
fn run_with_trims(
    ex: Example,
    trims: &[(TrimKind, Vec<(f64, f64)>)],
    pattern: Pattern,
) -> (SurfaceMesh, GridResult) {
    let mesh = ex.default_mesh();
    let (nu, nv) = ex.default_resolution();
    let mut options = GridOptions::DEFAULT
        .with_size(GridSize::EdgeLength(ex.default_edge_length()))
        .with_pattern(pattern);
    if !ex.is_ring() {
        options = options.with_corners(springgrid::CornerSpec::Vertices(Example::corner_vertices(
            nu, nv,
        )));
    }
    let base = ex.base();
    let inputs = GridInputs {
        trims: trims
            .iter()
            .map(|(kind, uv)| springgrid::Trim {
                points: uv.iter().map(|&(u, v)| base.point(u, v)).collect(),
                kind: *kind,
            })
            .collect(),
        ..GridInputs::default()
    };
    let r = generate_with(&mesh, &inputs, &options, &mut |_, _, _| true).unwrap();
    (mesh, r)
}

/// The example's own `(u, v)` of a surface point, through the mesh vertex grid.
fn param_of(ex: Example, mesh: &SurfaceMesh, p: springgrid::DVec3) -> (f64, f64) {
    let index = springgrid::geometry::SurfaceIndex::new(mesh);
    let sp = index.closest_point_exact(p);
    let (nu, nv) = ex.default_resolution();
    let ring = ex.is_ring();
    let w = if ring { nu } else { nu + 1 };
    let tri = mesh.triangles()[sp.triangle as usize];
    let uv = tri.map(|v| {
        (
            (v as usize % w) as f64 / nu as f64,
            (v as usize / w) as f64 / nv as f64,
        )
    });
    let mut u = [uv[0].0, uv[1].0, uv[2].0];
    if ring {
        for x in &mut u[1..] {
            *x -= (*x - uv[0].0).round();
        }
    }
    let b = sp.barycentric;
    let uu = u[0] * b[0] + u[1] * b[1] + u[2] * b[2];
    let vv = uv[0].1 * b[0] + uv[1].1 * b[1] + uv[2].1 * b[2];
    (if ring { uu.rem_euclid(1.0) } else { uu }, vv)
}

/// Even-odd point in polygon, with a ring's period of 1 in `u`.
fn inside(poly: &[(f64, f64)], (u, v): (f64, f64), ring: bool) -> bool {
    let shifts: &[f64] = if ring { &[-1.0, 0.0, 1.0] } else { &[0.0] };
    shifts.iter().any(|s| {
        let u = u + s;
        let mut c = false;
        for k in 0..poly.len() {
            let (a, b) = (poly[k], poly[(k + 1) % poly.len()]);
            if (a.1 > v) != (b.1 > v) && u < a.0 + (v - a.1) / (b.1 - a.1) * (b.0 - a.0) {
                c = !c;
            }
        }
        c
    })
}

/// Shrinks (`f < 1`) or grows a polygon about its centroid.
fn scaled(poly: &[(f64, f64)], f: f64) -> Vec<(f64, f64)> {
    let n = poly.len() as f64;
    let c = poly
        .iter()
        .fold((0.0, 0.0), |s, p| (s.0 + p.0 / n, s.1 + p.1 / n));
    poly.iter()
        .map(|p| (c.0 + f * (p.0 - c.0), c.1 + f * (p.1 - c.1)))
        .collect()
}

/// What every trimmed grid must satisfy: the invariants, every node on the trimmed surface,
/// every node on a created boundary held on its trim curve, and min q along the trims (the
/// issue's 0.5, quads and triangles alike: a quad left with a corner node flattened on the
/// trim is cut to its triangle).
fn check_trimmed(ex: Example, mesh: &SurfaceMesh, r: &GridResult) {
    check_trimmed_by(ex, &ex.trim_uv(), mesh, r);
}

/// [`check_trimmed`] for loops of one's own on `ex`'s base surface.
fn check_trimmed_by(
    ex: Example,
    trims: &[(TrimKind, Vec<(f64, f64)>)],
    mesh: &SurfaceMesh,
    r: &GridResult,
) {
    let min_q = 0.5;
    invariants::check_without_valence(mesh, r);
    let base_curves = r.curves.len() - trims.len();
    for (i, p) in r.grid.nodes.iter().enumerate() {
        let uv = param_of(ex, mesh, *p);
        for (kind, poly) in trims {
            // 2% of the loop's size either side of it counts as on the trim.
            match kind {
                TrimKind::Hole => assert!(
                    !inside(&scaled(poly, 0.98), uv, ex.is_ring()),
                    "node {i} in a hole"
                ),
                TrimKind::Outline => assert!(
                    inside(&scaled(poly, 1.02), uv, ex.is_ring()),
                    "node {i} outside"
                ),
            }
        }
    }
    let on_trim: Vec<bool> = r
        .constraints
        .node_curve
        .iter()
        .map(|c| c.is_some_and(|c| c as usize >= base_curves))
        .collect();
    assert!(on_trim.iter().filter(|&&t| t).count() > 20);
    let trim_min_q = r
        .grid
        .cells
        .iter()
        .zip(&r.quality.cell_q)
        .filter(|(c, _)| c.nodes().iter().any(|&v| on_trim[v as usize]))
        .map(|(_, &q)| q)
        .fold(f64::INFINITY, f64::min);
    assert!(trim_min_q >= min_q, "min q along the trims {trim_min_q}");
}

#[test]
fn trimmed_sun_valley_meets_table_3() {
    let ex = Example::SunValleyTrimmed;
    let (mesh, r) = run(ex, Pattern::M4);
    assert_eq!(r.resolved.topology, Topology::Ring);
    check_trimmed(ex, &mesh, &r);
    let q = &r.quality;
    assert!(q.q_mean.unwrap() >= 0.987, "{q}");
    // Against the untrimmed mapping grid at the same mean edge length (paper: 5.24 / 3.69).
    let l = q.edge_length_mean.unwrap();
    let mapping = invariants::sun_valley_mapping_delta(r.resolved.n, l);
    let delta = q.delta_mean.unwrap();
    assert!(delta <= 1.42 * mapping, "δ {delta} vs mapping {mapping}");
}

/// M3 and M4 on the trimmed Sun Valley: the ring's cells run clockwise in its parameter
/// plane, and a trim corner there is cut exactly where its mirror image would be (before, the
/// prediction read the clockwise corner's qualities negated and kept a 0.263 triangle at the
/// lower tip of the second opening in M3, 0.513 in M4).
#[test]
fn trimmed_sun_valley_triangles_keep_half_along_the_trims() {
    let ex = Example::SunValleyTrimmed;
    for pattern in [Pattern::M3, Pattern::M4] {
        let (mesh, r) = run(ex, pattern);
        check_trimmed(ex, &mesh, &r);
        let q = &r.quality;
        assert!(q.q_min.unwrap() >= 0.5, "{pattern}: {q}");
        assert!(q.q_mean.unwrap() >= 0.99, "{pattern}: {q}");
    }
}

/// A closed loop of `count` points about `(cu, cv)` with half-axes `(ru, rv)` turned by `turn`
/// radians, its radius waved by `wave cos(3a + 0.4)`.
/// A squircle centred on the parameter square, half-widths `(ru, rv)`, `count` points.
fn squircle_uv((ru, rv): (f64, f64), count: usize) -> Vec<(f64, f64)> {
    (0..count)
        .map(|k| {
            let a = std::f64::consts::TAU * k as f64 / count as f64;
            let f = |x: f64| x.abs().sqrt().copysign(x);
            (0.5 + ru * f(a.cos()), 0.5 + rv * f(a.sin()))
        })
        .collect()
}

fn loop_uv(
    (cu, cv): (f64, f64),
    (ru, rv): (f64, f64),
    turn: f64,
    wave: f64,
    count: usize,
) -> Vec<(f64, f64)> {
    (0..count)
        .map(|k| {
            let a = std::f64::consts::TAU * k as f64 / count as f64;
            let r = 1.0 + wave * (3.0 * a + 0.4).cos();
            let (x, y) = (ru * r * a.cos(), rv * r * a.sin());
            (
                cu + turn.cos() * x - turn.sin() * y,
                cv + turn.sin() * x + turn.cos() * y,
            )
        })
        .collect()
}

/// Held-out trims (not tuned on): three openings of other sizes in the Sun Valley's wall, one
/// waved, and the patch cut to a squircle. Every triangle pattern keeps min q 0.5 along the
/// trims with the trimmed grid's invariants.
#[test]
fn held_out_trims_keep_half_along_the_trims() {
    let holes = vec![
        (
            TrimKind::Hole,
            loop_uv((0.1, 0.45), (0.04, 0.12), 0.0, 0.0, 160),
        ),
        (
            TrimKind::Hole,
            loop_uv((0.42, 0.6), (0.05, 0.1), 0.0, 0.1, 160),
        ),
        (
            TrimKind::Hole,
            loop_uv((0.8, 0.5), (0.035, 0.2), 0.0, 0.0, 160),
        ),
    ];
    let outline = vec![(TrimKind::Outline, squircle_uv((0.38, 0.36), 240))];
    for (ex, trims) in [(Example::SunValley, &holes), (Example::Patch, &outline)] {
        for pattern in [Pattern::M3, Pattern::M4] {
            let (mesh, r) = run_with_trims(ex, trims, pattern);
            eprintln!("HELD {ex:?} {pattern} {}", r.quality);
            check_trimmed_by(ex, trims, &mesh, &r);
            assert!(
                r.quality.q_mean.unwrap() >= 0.98,
                "{ex:?} {pattern}: {}",
                r.quality
            );
        }
    }
}

/// Two of the `trim_sweep` example's seeded random trims (parameters rounded), on which a
/// multilevel relaxation that stalled handed Verlet its best state and the trim's cells fell
/// to min q 0.13 (Sun Valley M1) and 0.24 (patch M3): a stalled run on a trimmed matrix now
/// goes on from its start. On the same outline M4 left a triangle flattened against the trim
/// at q 0.33 with either solver; it is shaved off (`springgrid_filter::flat_trim_triangles`).
#[test]
fn a_stalled_multilevel_run_on_a_trimmed_grid_keeps_its_trim_cells() {
    let hole = vec![(
        TrimKind::Hole,
        loop_uv((0.6081, 0.5502), (0.1415, 0.0792), 1.9982, 0.0911, 200),
    )];
    let outline = vec![(
        TrimKind::Outline,
        squircle_uv((0.1027 * 2.5, 0.1184 * 2.5), 200),
    )];
    for (ex, trims, pattern) in [
        (Example::SunValley, &hole, Pattern::M1),
        (Example::Patch, &outline, Pattern::M3),
        (Example::Patch, &outline, Pattern::M4),
    ] {
        let (mesh, r) = run_with_trims(ex, trims, pattern);
        assert_eq!(
            r.relaxation.solver,
            springgrid::relaxation::Solver::Multilevel
        );
        check_trimmed_by(ex, trims, &mesh, &r);
    }
}

/// A trimmed grid's final relaxation converges in hundreds of steps: its multilevel cycles
/// stall on the holed matrix, and Verlet (100 steps from the start) then the projective solver
/// finish (before: Verlet alone, 1,612 steps on patch-outline M1, 2,075 on the trimmed Sun
/// Valley M3, 2,674 on patch-outline M3).
#[test]
fn trimmed_grids_converge_in_hundreds_of_steps() {
    for (ex, pattern, limit) in [
        (Example::PatchOutline, Pattern::M1, 400),
        (Example::SunValleyTrimmed, Pattern::M3, 500),
        (Example::PatchOutline, Pattern::M3, 1000),
    ] {
        let (mesh, r) = run(ex, pattern);
        let rel = &r.relaxation;
        assert!(
            rel.converged && !rel.hit_step_limit && rel.iterations <= limit,
            "{} {pattern}: {rel:?}",
            ex.name()
        );
        check_trimmed(ex, &mesh, &r);
    }
}

#[test]
fn patch_with_a_hole() {
    for pattern in [Pattern::M4, Pattern::M1, Pattern::M2] {
        let ex = Example::PatchHole;
        let (mesh, r) = run(ex, pattern);
        check_trimmed(ex, &mesh, &r);
        assert!(r.quality.q_mean.unwrap() > 0.98, "{pattern}: {}", r.quality);
    }
}

#[test]
fn patch_cut_to_a_free_outline() {
    for pattern in [Pattern::M4, Pattern::M1, Pattern::M2] {
        let ex = Example::PatchOutline;
        let (mesh, r) = run(ex, pattern);
        check_trimmed(ex, &mesh, &r);
        assert!(r.quality.q_mean.unwrap() > 0.98, "{pattern}: {}", r.quality);
        if !pattern.is_triangular() {
            // The quads' cuts cost no singular vertex (the triangles' cost what the cut needs,
            // reported as the quality report's singular count).
            assert_eq!(r.quality.singular_vertices, 0, "{pattern}");
        }
        // Nothing of the patch's own boundary is left: every boundary node is on the outline.
        assert!(
            r.constraints
                .node_curve
                .iter()
                .all(|c| c.is_none_or(|c| c == 4))
        );
    }
}

#[test]
fn bad_trims_are_refused_with_their_reason() {
    let ex = Example::Patch;
    let mesh = ex.mesh(30, 20);
    let o = GridOptions::DEFAULT.with_size(GridSize::Counts { n: 8, m: 6 });
    let trim = |pts: Vec<(f64, f64, f64)>| GridInputs {
        trims: vec![springgrid::Trim::hole(
            pts.into_iter()
                .map(|(u, v, dz)| ex.point(u, v) + springgrid::DVec3::new(0.0, 0.0, dz))
                .collect(),
        )],
        ..GridInputs::default()
    };
    let err = |i: &GridInputs| {
        generate_with(&mesh, i, &o, &mut |_, _, _| true)
            .unwrap_err()
            .to_string()
    };
    let off = trim(vec![(0.4, 0.4, 0.0), (0.6, 0.4, 9.0), (0.5, 0.6, 0.0)]);
    assert!(err(&off).contains("leaves the surface"), "{}", err(&off));
    let eight = trim(vec![
        (0.3, 0.3, 0.0),
        (0.7, 0.7, 0.0),
        (0.7, 0.3, 0.0),
        (0.3, 0.7, 0.0),
    ]);
    assert!(err(&eight).contains("cross"), "{}", err(&eight));
    let two = trim(vec![(0.3, 0.3, 0.0), (0.7, 0.7, 0.0)]);
    assert!(err(&two).contains("at least 3"), "{}", err(&two));
    let everything = trim(vec![
        (-0.1, -0.1, 0.0),
        (1.1, -0.1, 0.0),
        (1.1, 1.1, 0.0),
        (-0.1, 1.1, 0.0),
    ]);
    let e = generate_with(
        &mesh,
        &GridInputs {
            tolerance: Some(50.0),
            ..everything
        },
        &o,
        &mut |_, _, _| true,
    )
    .unwrap_err()
    .to_string();
    assert!(e.contains("removed"), "{e}");
}

/// The default (Verlet node adjustment, multilevel final relaxation) and `Solver::Multilevel`
/// on both stages, against the paper's Verlet on both, on the same example.
fn multilevel_against_verlet(ex: Example, pattern: Pattern) -> [GridResult; 3] {
    use springgrid::relaxation::Solver;
    let mesh = ex.default_mesh();
    let inputs = ex.grid_inputs();
    let default = ex.grid_options().with_pattern(pattern);
    assert_eq!(
        (default.node_adjustment.solver, default.relaxation.solver),
        (Solver::Verlet, Solver::Multilevel)
    );
    let both = |s: Solver| {
        let mut o = default;
        o.node_adjustment.solver = s;
        o.relaxation.solver = s;
        o
    };
    let run = |o: &GridOptions| generate_with(&mesh, &inputs, o, &mut |_, _, _| true).unwrap();
    let r = [
        run(&default),
        run(&both(Solver::Multilevel)),
        run(&both(Solver::Verlet)),
    ];
    for g in &r[..2] {
        invariants::check_without_valence(&mesh, g);
    }
    r
}

#[test]
fn multilevel_does_not_fold_trimmed_triangle_grids() {
    // Regression: a multilevel run that diverged on a trimmed grid handed Verlet its best
    // positions but the diverged state's curve hints, and the trim nodes were projected onto
    // far parts of their trims (patch-outline M3 mean q 0.924 with folded cells, trimmed Sun
    // Valley M3 min q 0.021).
    for ex in [Example::PatchOutline, Example::SunValleyTrimmed] {
        let [d, m, v] = multilevel_against_verlet(ex, Pattern::M3);
        let (qv, mv) = (v.quality.q_mean.unwrap(), v.quality.q_min.unwrap());
        for (name, g, min_q_band) in [("default", &d, 0.02), ("multilevel", &m, 0.06)] {
            let kinds: Vec<_> = g.warnings.iter().map(|w| w.kind).collect();
            assert!(
                !kinds.contains(&springgrid::WarningKind::FoldedCells),
                "{} {name}: {kinds:?}",
                ex.name()
            );
            let (q, mq) = (g.quality.q_mean.unwrap(), g.quality.q_min.unwrap());
            eprintln!("{} {name}: {q} {mq} against Verlet's {qv} {mv}", ex.name());
            // Multilevel node adjustment converges and moves where the trims cut the cells
            // (why the default keeps Verlet's 100 steps there): its min q is a wider band.
            assert!(
                q > qv - 0.002 && mq > mv - min_q_band,
                "{} {name}: {q} {mq} against Verlet's {qv} {mv}",
                ex.name()
            );
        }
    }
}
