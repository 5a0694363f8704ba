//! The subcommands.

use std::fs;
use std::io::BufWriter;
use std::time::Instant;

use springgrid::{
    CornerSpec, DVec3, Example, GridInputs, GridOptions, GridResult, GridSize, LinePair, Pattern,
    SpringCoefficients, Strictness, SurfaceMesh, TrimKind, connection, generate_with, lscm,
    quality,
};
use springgrid_io::{ColourBy, read_grid, read_surface, write_mesh_obj};

use crate::args::{
    Cli, ColourArg, Command, CompareArgs, FlattenArgs, GenerateArgs, LinePairArg, QualityArgs,
    SpringArgs,
};
use crate::output::{QualitySummary, write_all, write_svg};
use crate::progress::Progress;

/// Prints a line to stdout, ignoring a closed pipe (`springgrid ... | head` must not panic).
macro_rules! say {
    ($($t:tt)*) => {{
        use std::io::Write as _;
        let _ = writeln!(std::io::stdout().lock(), $($t)*);
    }};
}

pub fn run(cli: Cli) -> Result<(), String> {
    match cli.command {
        Command::Generate(a) => generate_cmd(*a, cli.quiet),
        Command::Flatten(a) => flatten_cmd(a),
        Command::Quality(a) => quality_cmd(a),
        Command::Compare(a) => compare_cmd(a, cli.quiet),
    }
}

fn parse_corners(s: &str) -> Result<CornerSpec, String> {
    if s.eq_ignore_ascii_case("auto") {
        return Ok(CornerSpec::Auto);
    }
    let v: Result<Vec<u32>, _> = s.split(',').map(|t| t.trim().parse::<u32>()).collect();
    match v {
        Ok(v) if v.len() == 4 => Ok(CornerSpec::Vertices([v[0], v[1], v[2], v[3]])),
        _ => Err(format!(
            "--corners takes 'auto' or four vertex indices i,j,k,l, not '{s}'"
        )),
    }
}

fn parse_sides(s: &str) -> Result<CornerSpec, String> {
    let (counts, first) = match s.split_once('@') {
        Some((c, f)) => (
            c,
            f.trim()
                .parse::<u32>()
                .map_err(|_| format!("--sides: '{f}' after @ is not a curve number"))?,
        ),
        None => (s, 0),
    };
    let v: Result<Vec<u32>, _> = counts.split(',').map(|t| t.trim().parse::<u32>()).collect();
    match v {
        Ok(v) if v.len() == 4 => Ok(CornerSpec::Grouped {
            counts: [v[0], v[1], v[2], v[3]],
            first,
        }),
        _ => Err(format!(
            "--sides takes four curve counts a,b,c,d (optionally @first), not '{s}'"
        )),
    }
}

fn coefficients(s: &SpringArgs) -> SpringCoefficients {
    SpringCoefficients {
        k_g: s.k_g,
        k_f: s.k_f,
        k_v: s.k_v,
        drag: s.drag,
        f_g: s.f_g,
        k_fair: s.k_fair,
        k_s: s.k_s,
        k_c: s.k_c,
        k_p: s.k_p,
    }
}

/// Mesh and default edge length of the input: a file, or the example.
fn load(
    input: Option<&std::path::Path>,
    example: Example,
) -> Result<(SurfaceMesh, String, f64, Option<CornerSpec>), String> {
    match input {
        Some(path) => {
            let mesh = read_surface(path).map_err(|e| e.to_string())?;
            // About 2,000 nodes of an equilateral triangle grid.
            let l = (mesh.area() / (2000.0 * 3f64.sqrt() / 2.0)).sqrt();
            Ok((mesh, path.display().to_string(), l, None))
        }
        None => Ok((
            example.default_mesh(),
            format!("example:{}", example.name()),
            example.default_edge_length(),
            example.default_corners().map(CornerSpec::Vertices),
        )),
    }
}

fn generate_cmd(a: GenerateArgs, quiet: bool) -> Result<(), String> {
    let (mesh, name, default_l, example_corners) = load(a.input.as_deref(), a.example)?;
    let size = match (a.n, a.m, a.edge_length) {
        (Some(n), Some(m), _) => GridSize::Counts { n, m },
        (_, _, Some(l)) => GridSize::EdgeLength(l),
        _ => GridSize::EdgeLength(default_l),
    };
    let corners = match (parse_corners(&a.corners)?, example_corners, &a.sides) {
        (_, _, Some(sides)) => parse_sides(sides)?,
        (CornerSpec::Auto, Some(c), None) => c,
        (c, _, None) => c,
    };
    let mut options = GridOptions::DEFAULT
        .with_size(size)
        .with_pattern(a.pattern.into())
        .with_corners(corners)
        .with_coefficients(coefficients(&a.springs));
    options.relaxation.max_iterations = a.springs.max_iterations;
    options.size_control = a.size_control;
    options.line_pair = match a.line_pair {
        LinePairArg::Auto => None,
        LinePairArg::First => Some(LinePair::First),
        LinePairArg::Second => Some(LinePair::Second),
    };
    if a.springs.soft_constraints {
        options.node_adjustment.strict = Strictness::NONE;
        options.relaxation.strict = Strictness::NONE;
    }
    options.topology = a.topology.into();
    options.ring_grid_edge = a.ring_grid_edge;
    options.filter.cut_corners = !a.keep_trim_corners;
    let mut inputs = GridInputs::default();
    if a.input.is_none() {
        inputs.trims = a.example.trims();
    }
    if let Some(p) = &a.trims {
        inputs
            .trims
            .extend(crate::inputs::read_trims(p, TrimKind::Hole)?);
    }
    if let Some(p) = &a.outline {
        inputs
            .trims
            .extend(crate::inputs::read_trims(p, TrimKind::Outline)?);
    }
    if let Some(p) = &a.anchors {
        inputs.anchors = crate::inputs::read_anchors(p)?;
    }
    let mut progress = Progress::new(quiet);
    let start = Instant::now();
    let result = generate_with(&mesh, &inputs, &options, &mut |s, i, r| {
        progress.report(s, i, r)
    })
    .map_err(|e| e.to_string())?;
    let colour = match a.colour {
        ColourArg::Q => ColourBy::Regularity,
        ColourArg::Delta => ColourBy::Fluency,
    };
    write_all(&a.out, &name, &options, &result, colour)?;
    print_result(&name, &result, start.elapsed().as_secs_f64());
    say!(
        "wrote {0}/grid.obj, {0}/grid.json, {0}/grid.svg",
        a.out.display()
    );
    Ok(())
}

fn print_result(name: &str, r: &GridResult, seconds: f64) {
    say!(
        "{name}: pattern {}, n = {}, m = {}, {} + {} relaxation steps ({}), {seconds:.2} s",
        r.resolved.pattern,
        r.resolved.n,
        r.resolved.m,
        r.node_adjustment.iterations,
        r.relaxation.iterations,
        if r.relaxation.converged {
            "converged"
        } else {
            "step limit"
        },
    );
    say!("{}", r.quality);
}

fn flatten_cmd(a: FlattenArgs) -> Result<(), String> {
    let mesh = read_surface(&a.input).map_err(|e| e.to_string())?;
    let p = lscm::lscm(&mesh, &lscm::LscmOptions::DEFAULT).map_err(|e| e.to_string())?;
    let d = lscm::angle_distortion(&mesh, &p.uv);
    let flat: Vec<DVec3> = p.uv.iter().map(|q| DVec3::new(q.x, q.y, 0.0)).collect();
    let file =
        fs::File::create(&a.out).map_err(|e| format!("cannot write {}: {e}", a.out.display()))?;
    write_mesh_obj(&flat, mesh.triangles(), &mut BufWriter::new(file))
        .map_err(|e| format!("cannot write {}: {e}", a.out.display()))?;
    say!(
        "{}: {} vertices, {} triangles flattened by LSCM; angle distortion max {:.4} deg, mean {:.4} deg; pins {} and {}",
        a.input.display(),
        mesh.positions().len(),
        mesh.triangles().len(),
        d.max_abs.to_degrees(),
        d.mean_abs.to_degrees(),
        p.pins[0],
        p.pins[1]
    );
    say!("wrote {}", a.out.display());
    Ok(())
}

fn quality_cmd(a: QualityArgs) -> Result<(), String> {
    let grid = read_grid(&a.grid).map_err(|e| e.to_string())?;
    let report = quality::try_evaluate(&grid).map_err(|e| e.to_string())?;
    if a.json {
        #[derive(serde::Serialize)]
        struct Out<'a> {
            quality: QualitySummary,
            report: &'a springgrid::QualityReport,
        }
        let text = serde_json::to_string_pretty(&Out {
            quality: QualitySummary::from(&report),
            report: &report,
        })
        .map_err(|e| e.to_string())?;
        say!("{text}");
    } else {
        say!("{}: {report}", a.grid.display());
    }
    Ok(())
}

/// One row of the comparison table.
struct Row {
    name: String,
    report: springgrid::QualityReport,
    steps: String,
    seconds: f64,
}

fn compare_cmd(a: CompareArgs, quiet: bool) -> Result<(), String> {
    let ex = a.example;
    let mesh = ex.default_mesh();
    let l = a.edge_length.unwrap_or(ex.default_edge_length());
    fs::create_dir_all(&a.out).map_err(|e| format!("cannot create {}: {e}", a.out.display()))?;
    let mut rows = Vec::new();
    for pattern in Pattern::ALL {
        let options = GridOptions::DEFAULT
            .with_size(GridSize::EdgeLength(l))
            .with_pattern(pattern)
            .with_corners(
                ex.default_corners()
                    .map_or(CornerSpec::Auto, CornerSpec::Vertices),
            );
        if !quiet {
            eprintln!("{} {pattern} ...", ex.name());
        }
        let start = Instant::now();
        let inputs = GridInputs {
            trims: ex.trims(),
            ..GridInputs::default()
        };
        let r = generate_with(&mesh, &inputs, &options, &mut |_, _, _| true)
            .map_err(|e| e.to_string())?;
        let seconds = start.elapsed().as_secs_f64();
        let name = format!("spring net {pattern}");
        write_svg(
            &a.out.join(format!("{pattern}.svg")),
            &r.grid,
            &r.quality,
            ColourBy::Regularity,
            &name,
        )?;
        // The plain mapping grid for comparison: a patch's with the same node matrix size; a
        // ring's with the same count around and the same mean edge length (paper Table 3),
        // in both triangle patterns for a triangle grid.
        let mappings: Vec<(Pattern, springgrid::Grid)> = if ex.is_ring() {
            let l = r.quality.edge_length_mean.unwrap_or(l);
            let patterns: &[Pattern] = match pattern {
                Pattern::M4 => &[Pattern::M3, Pattern::M4],
                Pattern::M1 => &[Pattern::M1],
                _ => &[],
            };
            patterns
                .iter()
                .map(|&p| (p, ex.mapping_grid(p, r.resolved.n, l)))
                .collect()
        } else if pattern == Pattern::M1 || pattern == Pattern::M4 {
            let nodes = ex.mapping_nodes(r.resolved.m + 2, r.resolved.n + 2);
            let grid = connection::connect(
                &nodes,
                &springgrid::ConnectOptions::DEFAULT.with_pattern(pattern),
            )
            .map_err(|e| e.to_string())?
            .grid;
            vec![(pattern, grid)]
        } else {
            Vec::new()
        };
        for (p, mapped) in mappings {
            let report = quality::evaluate(&mapped);
            let mname = format!("mapping {p}");
            write_svg(
                &a.out.join(format!("mapping-{p}.svg")),
                &mapped,
                &report,
                ColourBy::Regularity,
                &mname,
            )?;
            rows.push(Row {
                name: mname,
                report,
                steps: "-".into(),
                seconds: 0.0,
            });
        }
        let steps = format!(
            "{} + {}",
            r.node_adjustment.iterations, r.relaxation.iterations
        );
        rows.push(Row {
            name,
            report: r.quality,
            steps,
            seconds,
        });
    }
    say!(
        "Example `{}` ({}), target edge length {l} m:\n",
        ex.name(),
        ex.description()
    );
    say!(
        "| grid | nodes | cells | mean l (m) | mean q | s | min q | mean δ (°) | max δ (°) | singular | steps | time (s) |"
    );
    say!("|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|");
    for r in &rows {
        let q = &r.report;
        let f = |v: Option<f64>, d: usize| v.map_or("-".to_string(), |v| format!("{v:.d$}"));
        say!(
            "| {} | {} | {} | {} | {} | {} | {} | {} | {} | {} | {} | {:.2} |",
            r.name,
            q.node_count,
            q.cell_count,
            f(q.edge_length_mean, 3),
            f(q.q_mean, 4),
            f(q.q_std, 4),
            f(q.q_min, 3),
            f(q.delta_mean, 2),
            f(q.delta_max, 1),
            q.singular_vertices,
            r.steps,
            r.seconds
        );
    }
    say!("\npictures in {}", a.out.display());
    Ok(())
}
