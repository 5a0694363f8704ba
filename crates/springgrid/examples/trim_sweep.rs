//! Seeded random trims, none used for tuning: on the patch and the Sun Valley, each case an
//! elliptic hole (a third of them wavy) or, on the patch, a squircle outline, every pattern,
//! with the default solvers or a chosen pair. Prints per case the lowest q of a cell touching
//! a trim, and a summary: how many cases fall below the 0.5 rule.
//! `cargo run --release -p springgrid --example trim_sweep -- [CASES] [ADJUST RELAX]`;
//! with `TRIM_SWEEP_DEBUG=1` each cell below 0.5 on a trim is listed with its nodes (`T` on the
//! trim, `B` on another curve) and how many cells each node is in; `TRIM_SWEEP_TOL` sets the
//! final relaxation's tolerance (1e-5: near the equilibrium, to tell a solver stopping short
//! from a worse grid), `TRIM_SWEEP_ADJUST_TOL` node adjustment's.
use springgrid::relaxation::Solver;
use springgrid::{Example, GridInputs, GridSize, Pattern, Trim, TrimKind, generate_with};

/// A small deterministic generator (xorshift64*), so the cases are the same on every machine.
struct Rng(u64);
impl Rng {
    fn next(&mut self) -> f64 {
        self.0 ^= self.0 >> 12;
        self.0 ^= self.0 << 25;
        self.0 ^= self.0 >> 27;
        (self.0.wrapping_mul(0x2545_f491_4f6c_dd1d) >> 11) as f64 / (1u64 << 53) as f64
    }
    fn range(&mut self, lo: f64, hi: f64) -> f64 {
        lo + (hi - lo) * self.next()
    }
}

fn main() {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let cases: usize = args
        .first()
        .map_or(12, |a| a.parse().expect("a case count"));
    let solvers: Option<(Solver, Solver)> = args.get(1).map(|a| {
        let b = args.get(2).expect("ADJUST and RELAX");
        (a.parse().expect("a solver"), b.parse().expect("a solver"))
    });
    let mut rng = Rng(0x5eed_1234_abcd_0001);
    let (mut below, mut runs, mut worst) = (0, 0, f64::INFINITY);
    for case in 0..cases {
        let ex = if case % 2 == 0 {
            Example::Patch
        } else {
            Example::SunValley
        };
        let outline = ex == Example::Patch && case % 4 == 0;
        let (cu, cv) = (rng.range(0.3, 0.7), rng.range(0.3, 0.7));
        let (ru, rv) = (rng.range(0.06, 0.16), rng.range(0.06, 0.16));
        let (turn, wave) = (
            rng.range(0.0, std::f64::consts::PI),
            if case % 3 == 0 {
                rng.range(0.0, 0.2)
            } else {
                0.0
            },
        );
        let uv: Vec<(f64, f64)> = (0..200)
            .map(|k| {
                let a = std::f64::consts::TAU * k as f64 / 200.0;
                if outline {
                    let f = |x: f64| x.abs().sqrt().copysign(x);
                    (0.5 + ru * 2.5 * f(a.cos()), 0.5 + rv * 2.5 * f(a.sin()))
                } else {
                    let r = 1.0 + wave * (3.0 * a + 0.4).cos();
                    let (x, y) = (ru * r * a.cos(), rv * r * a.sin());
                    (
                        cu + turn.cos() * x - turn.sin() * y,
                        cv + turn.sin() * x + turn.cos() * y,
                    )
                }
            })
            .collect();
        let inputs = GridInputs {
            trims: vec![Trim {
                points: uv.iter().map(|&(u, v)| ex.point(u, v)).collect(),
                kind: if outline {
                    TrimKind::Outline
                } else {
                    TrimKind::Hole
                },
            }],
            ..GridInputs::default()
        };
        println!(
            "case {case}: {} {} at ({cu:.4}, {cv:.4}), radii ({ru:.4}, {rv:.4}), turn {turn:.4}, wave {wave:.4}",
            ex.name(),
            if outline { "outline" } else { "hole" }
        );
        let mesh = ex.default_mesh();
        for pattern in [Pattern::M1, Pattern::M2, Pattern::M3, Pattern::M4] {
            let mut o = ex.grid_options().with_pattern(pattern);
            if let Ok(t) = std::env::var("TRIM_SWEEP_TOL") {
                o.relaxation.tolerance = t.parse().expect("a tolerance");
            }
            if let Ok(t) = std::env::var("TRIM_SWEEP_ADJUST_TOL") {
                o.node_adjustment.tolerance = t.parse().expect("a tolerance");
            }
            o.size = GridSize::EdgeLength(ex.default_edge_length());
            if let Some((a, r)) = solvers {
                o.node_adjustment.solver = a;
                o.relaxation.solver = r;
            }
            let r = match generate_with(&mesh, &inputs, &o, &mut |_, _, _| true) {
                Ok(r) => r,
                Err(e) => {
                    println!("case {case} {} {pattern}: refused: {e}", ex.name());
                    continue;
                }
            };
            let base = r.curves.len() - 1;
            let on_trim =
                |v: u32| r.constraints.node_curve[v as usize].is_some_and(|c| c as usize >= base);
            let trim_min = r
                .grid
                .cells
                .iter()
                .zip(&r.quality.cell_q)
                .filter(|(c, _)| c.nodes().iter().any(|&v| on_trim(v)))
                .map(|(_, &q)| q)
                .fold(f64::INFINITY, f64::min);
            if std::env::var("TRIM_SWEEP_DEBUG").is_ok() && trim_min < 0.5 {
                for (c, &q) in r.grid.cells.iter().zip(&r.quality.cell_q) {
                    if q < 0.5 && c.nodes().iter().any(|&v| on_trim(v)) {
                        let info: Vec<String> = c
                            .nodes()
                            .iter()
                            .map(|&v| {
                                let cells = r
                                    .grid
                                    .cells
                                    .iter()
                                    .filter(|d| d.nodes().contains(&v))
                                    .count();
                                format!(
                                    "{v}{}:{cells}",
                                    if on_trim(v) {
                                        "T"
                                    } else if r.constraints.node_curve[v as usize].is_some() {
                                        "B"
                                    } else {
                                        ""
                                    }
                                )
                            })
                            .collect();
                        eprintln!("   cell q {q:.3}: {}", info.join(" "));
                    }
                }
            }
            runs += 1;
            worst = worst.min(trim_min);
            if trim_min < 0.5 {
                below += 1;
            }
            println!(
                "case {case} {} {pattern} {}: min q along the trim {trim_min:.3}, mean q {:.4}, {} + {} iterations",
                ex.name(),
                if outline { "outline" } else { "hole" },
                r.quality.q_mean.unwrap_or(f64::NAN),
                r.node_adjustment.iterations,
                r.relaxation.iterations
            );
        }
    }
    println!("{below} of {runs} runs below min q 0.5 along the trim; the lowest {worst:.3}");
}
