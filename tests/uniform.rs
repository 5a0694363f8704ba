//! Uniform member lengths (issue 15, item 2; the paper's section 10): one lattice of equal
//! cells over a conformal map, cut by the boundary. On the Sun Valley it must meet the
//! issue's targets against the default grid; on surfaces made here (a cone ring, a tapering
//! twisted patch) it must even the lengths with no irregular vertex inside.

use springgrid::{
    DVec3, Example, GridOptions, GridResult, GridSize, Pattern, ScheduleOptions, SurfaceMesh,
    Topology, generate,
};

use crate::invariants;
use crate::surfaces::mesh_of;

fn run(mesh: &SurfaceMesh, options: &GridOptions) -> GridResult {
    generate(mesh, options, &mut |_, _, _| true).unwrap()
}

fn cv(r: &GridResult) -> f64 {
    r.schedule(&ScheduleOptions::DEFAULT)
        .unwrap()
        .length
        .cv
        .unwrap()
}

/// `f(u, v)` over `u` in `[0, 1)` closing round, `v` in `[0, 1]`: a ring of `2 nu nv`
/// triangles.
fn ring_of(f: impl Fn(f64, f64) -> DVec3, nu: usize, nv: usize) -> SurfaceMesh {
    let mut p = Vec::new();
    for j in 0..=nv {
        for i in 0..nu {
            p.push(f(i as f64 / nu as f64, j as f64 / nv as f64));
        }
    }
    let at = |i: usize, j: usize| (j * nu + i % nu) as u32;
    let mut t = Vec::new();
    for j in 0..nv {
        for i in 0..nu {
            t.push([at(i, j), at(i + 1, j), at(i + 1, j + 1)]);
            t.push([at(i, j), at(i + 1, j + 1), at(i, j + 1)]);
        }
    }
    SurfaceMesh::new(p, t).unwrap()
}

#[test]
fn sun_valley_uniform_meets_the_issue_targets() {
    let ex = Example::SunValley;
    let mesh = ex.default_mesh();
    let options = GridOptions::DEFAULT
        .with_size(GridSize::EdgeLength(ex.default_edge_length()))
        .with_pattern(Pattern::M4);
    let default = run(&mesh, &options);
    let uniform = run(&mesh, &options.with_uniform(true));
    invariants::check(&mesh, &uniform);
    let q = &uniform.quality;
    assert_eq!(uniform.resolved.topology, Topology::Ring);
    // The ring's circumference grows more slowly than a flat annulus's: a cone of 2/3 turn.
    let cone = uniform.resolved.uniform.unwrap();
    assert_eq!(cone.turn, -2, "{cone:?}");
    assert!(uniform.relaxation.converged);
    // Issue 15: cv <= 0.12, mean q >= 0.98, mean δ at most 1.3 times the default grid's, at
    // most 2 irregular vertices per 100 nodes (here none).
    let (c, c0) = (cv(&uniform), cv(&default));
    assert!(c <= 0.12, "cv {c} (default {c0})");
    assert!(c0 > 0.3, "default cv {c0}");
    assert!(q.q_mean.unwrap() >= 0.98, "{q}");
    let (d, d0) = (q.delta_mean.unwrap(), default.quality.delta_mean.unwrap());
    assert!(d <= 1.3 * d0, "δ {d} against the default's {d0}");
    assert_eq!(q.singular_vertices, 0);
    let l = q.edge_length_mean.unwrap();
    assert!((l - 2.5).abs() < 0.15, "mean edge {l}");
}

/// A cone ring is developable: flat, with the angle of a cone, so a lattice on the cone it
/// unrolls to fits it exactly. Half-angle 30° unrolls to half a turn: three 60° units fewer.
#[test]
fn a_cone_ring_takes_its_own_cone() {
    let mesh = ring_of(
        |u, v| {
            let t = std::f64::consts::TAU * u;
            // Slant distance from the apex 10..30, radius half of it (half-angle 30°).
            let s = 10.0 + 20.0 * v;
            DVec3::new(0.5 * s * t.cos(), 0.5 * s * t.sin(), -s * 3f64.sqrt() / 2.0)
        },
        96,
        24,
    );
    let options = GridOptions::DEFAULT
        .with_size(GridSize::EdgeLength(1.5))
        .with_uniform(true);
    let r = run(&mesh, &options);
    invariants::check(&mesh, &r);
    let cone = r.resolved.uniform.unwrap();
    assert_eq!(cone.turn, -3, "{cone:?}");
    assert!((cone.best_beta.unwrap() - 0.5).abs() < 0.02, "{cone:?}");
    // Lengths even but for the cut cells along the two loops.
    let c = cv(&r);
    assert!(c < 0.08, "cv {c}");
    assert!(r.quality.q_mean.unwrap() > 0.98, "{}", r.quality);
    // A flat lattice on it would leave the inner cells twice as large.
    let default = run(&mesh, &options.with_uniform(false));
    assert!(cv(&default) > 3.0 * c, "default cv {}", cv(&default));
}

/// A patch tapering 1:3 with a twist, not a built-in example: the lattice over its LSCM map
/// keeps the lengths within half the default grid's spread; inside, only a quad grid's cut
/// corner may leave a node irregular (the issue's limit: 2 per 100 nodes).
#[test]
fn a_tapering_twisted_patch_evens_its_lengths() {
    let mesh = mesh_of(
        |u, v| {
            let w = 30.0 * (1.0 - 2.0 / 3.0 * v);
            let x = w * (u - 0.5);
            let y = 40.0 * v;
            let twist = 0.4 * v;
            DVec3::new(
                x * twist.cos(),
                y,
                x * twist.sin() + 4.0 * (std::f64::consts::PI * u).sin(),
            )
        },
        40,
        40,
    );
    for pattern in [Pattern::M1, Pattern::M4] {
        let options = GridOptions::DEFAULT
            .with_size(GridSize::EdgeLength(2.0))
            .with_pattern(pattern);
        let default = run(&mesh, &options);
        let uniform = run(&mesh, &options.with_uniform(true));
        invariants::check_without_valence(&mesh, &uniform);
        let singular = uniform.quality.singular_vertices;
        let nodes = uniform.grid.nodes.len();
        assert!(
            100 * singular <= 2 * nodes,
            "{pattern}: {singular} of {nodes} nodes"
        );
        if pattern == Pattern::M4 {
            assert_eq!(singular, 0);
        }
        let (c, c0) = (cv(&uniform), cv(&default));
        assert!(c < c0 / 2.0, "{pattern}: cv {c} against {c0}");
        let q = uniform.quality.q_mean.unwrap();
        assert!(q > 0.95, "{pattern}: mean q {q}");
    }
}

#[test]
fn uniform_refuses_what_a_node_matrix_alone_honours() {
    let mesh = Example::Patch.default_mesh();
    for (o, name) in [
        (GridOptions::DEFAULT.with_planar(Some(1e-3)), "planar"),
        (
            GridOptions {
                rho: 0.05,
                ..GridOptions::DEFAULT
            },
            "rho",
        ),
    ] {
        let e = generate(&mesh, &o.with_uniform(true), &mut |_, _, _| true).unwrap_err();
        assert!(e.to_string().contains(name), "{e}");
    }
}

/// A tube 800 times as long as its radius lays flat as an annulus of outer radius e^800,
/// beyond a double: refused with a message, nothing made.
#[test]
fn a_ring_too_long_to_lay_flat_is_refused() {
    let mesh = ring_of(
        |u, v| {
            let t = std::f64::consts::TAU * u;
            DVec3::new(t.cos(), t.sin(), 800.0 * v)
        },
        16,
        40,
    );
    let options = GridOptions::DEFAULT
        .with_size(GridSize::EdgeLength(5.0))
        .with_uniform(true);
    let e = generate(&mesh, &options, &mut |_, _, _| true).unwrap_err();
    assert!(e.to_string().contains("without uniform lengths"), "{e}");
}

mod properties {
    use proptest::prelude::*;

    use super::*;

    proptest! {
        #![proptest_config(ProptestConfig {
            cases: std::env::var("UNIFORM_RING_CASES").ok().and_then(|c| c.parse().ok()).unwrap_or(16),
            ..ProptestConfig::default()
        })]

        /// Any ring between a cone and a funnel, off-centre, ten cells wide: a uniform
        /// triangle grid with every inside node regular, on the surface, its
        /// cut nodes on the loops, nothing folded (the invariants of every grid), and either
        /// converged or stopped at the guard with a warning. (M1 can fold a cut corner
        /// triangle on such narrow rings, with a warning: README.)
        #[test]
        fn uniform_rings_are_regular_inside(
            half_angle in 15.0f64..75.0, flare in -0.6f64..0.6, inner in 6.0f64..15.0,
            width in 8.0f64..20.0, shift in 0.0f64..0.3,
        ) {
            let (s, c) = half_angle.to_radians().sin_cos();
            let mesh = ring_of(
                |u, v| {
                    let t = std::f64::consts::TAU * u;
                    let slant = inner + width * v;
                    // A cone bent by `flare` (a funnel below 0, a dome above).
                    let r = s * slant * (1.0 + flare * v * v);
                    DVec3::new(r * t.cos() + shift * width * v, r * t.sin(), -c * slant)
                },
                64,
                16,
            );
            let options = GridOptions::DEFAULT
                .with_size(GridSize::EdgeLength(width / 10.0))
                .with_uniform(true);
            match generate(&mesh, &options, &mut |_, _, _| true) {
                Ok(r) => {
                    invariants::check(&mesh, &r);
                    // Converged, or stopped at its guard and reported as such (with a warning
                    // when it was still moving more than STEP_LIMIT_RESIDUAL of an edge a
                    // step): the cut lattice can keep turning round a ring (README, "Uniform
                    // member lengths").
                    let said = r
                        .warnings
                        .iter()
                        .any(|w| w.kind == springgrid::WarningKind::StepLimit);
                    let rep = &r.relaxation;
                    prop_assert!(
                        rep.converged
                            || (rep.hit_step_limit
                                && (said || rep.residual < springgrid::STEP_LIMIT_RESIDUAL)),
                        "{:?}", rep
                    );
                }
                // A ring nearer a tube than the narrowest cone is refused, saying so.
                Err(e) => prop_assert!(e.to_string().contains("nearly a tube"), "{}", e),
            }
        }
    }
}
