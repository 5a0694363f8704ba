//! The subcommands.

use std::fs;
use std::io::BufWriter;
use std::time::Instant;

use springgrid::{
    CornerSpec, DVec3, Example, GridInputs, GridOptions, GridResult, GridSize, LinePair, Pattern,
    SpringCoefficients, Strictness, SurfaceMesh, TrimKind, connection, generate_with, lscm,
    quality,
};
use springgrid_io::{ColourBy, ReadLimits, read_grid, read_surface_file, write_mesh_obj};

use crate::args::{
    Cli, ColourArg, Command, CompareArgs, ExampleArgs, FlattenArgs, GenerateArgs, LinePairArg,
    QualityArgs, SpringArgs,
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

/// How a command that did its work ended.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Outcome {
    /// Done.
    Done,
    /// Done, with warnings, and `--strict-warnings` asked for a failing status.
    Warned,
}

/// The exit status of a run that wrote its output but had warnings under `--strict-warnings`.
pub const WARNING_STATUS: u8 = 3;

pub fn run(cli: Cli) -> Result<Outcome, String> {
    match cli.command {
        Command::Generate(a) => generate_cmd(*a, cli.quiet),
        Command::Flatten(a) => flatten_cmd(a).map(|()| Outcome::Done),
        Command::Example(a) => example_cmd(a).map(|()| Outcome::Done),
        Command::Quality(a) => quality_cmd(a).map(|()| Outcome::Done),
        Command::Compare(a) => compare_cmd(a, cli.quiet).map(|()| Outcome::Done),
    }
}

/// Prints a warning on stderr (always, even with --quiet: it is about the result, not
/// progress).
fn warn(message: &str) {
    use std::io::Write as _;
    let _ = writeln!(std::io::stderr().lock(), "springgrid: warning: {message}");
}

/// Reads a surface mesh within `limits`, warning about the unused vertices it drops.
fn read_mesh(path: &std::path::Path, limits: &ReadLimits) -> Result<SurfaceMesh, String> {
    let file = read_surface_file(path, limits).map_err(|e| match e {
        // Name the file where the reader could not (a surface check, an unknown format).
        springgrid_io::IoError::Surface(_) | springgrid_io::IoError::UnsupportedFormat { .. } => {
            format!("{}: {e}", path.display())
        }
        e => e.to_string(),
    })?;
    if file.unused_vertices > 0 {
        let (n, what) = match file.unused_vertices {
            1 => ("1".to_string(), "vertex no face uses was"),
            n => (n.to_string(), "vertices no face uses were"),
        };
        warn(&format!(
            "{}: {n} {what} dropped (LSCM cannot place them); vertex numbers in --corners \
             count the file's vertices without them",
            path.display(),
        ));
    }
    Ok(file.mesh)
}

/// The edge length that gives about `nodes` nodes of an equilateral triangle grid over
/// `mesh`, from its area computed in a frame scaled by its bounding box (so coordinates of
/// 1e150 or 1e-150 neither overflow nor underflow); an error if the mesh's extent is not a
/// finite, non-zero number.
pub fn default_edge_length(mesh: &SurfaceMesh, nodes: f64) -> Result<f64, String> {
    let p = mesh.positions();
    let lo = p.iter().fold(DVec3::splat(f64::INFINITY), |a, &b| a.min(b));
    let hi = p
        .iter()
        .fold(DVec3::splat(f64::NEG_INFINITY), |a, &b| a.max(b));
    let extent = (hi - lo).max_element();
    if !(extent.is_finite() && extent > 0.0) {
        return Err(format!(
            "the surface's extent ({extent:e} model units) is not a usable number, so no default \
             edge length can be derived from it: scale the model into a sensible range, or give \
             --n and --m"
        ));
    }
    let scaled_area: f64 = mesh
        .triangles()
        .iter()
        .map(|t| {
            let [a, b, c] = t.map(|v| (p[v as usize] - lo) / extent);
            0.5 * (b - a).cross(c - a).length()
        })
        .sum();
    let l = extent * (scaled_area / (nodes * 3f64.sqrt() / 2.0)).sqrt();
    if l.is_finite() && l > 0.0 {
        Ok(l)
    } else {
        Err(format!(
            "the surface's area is zero or not a number in model units ({extent:e} across), so \
             no default edge length can be derived from it: give --edge-length or --n and --m"
        ))
    }
}

/// Where the edge length of a run came from, so messages can say who chose it.
#[derive(Debug, Clone, Copy, PartialEq)]
enum LengthOrigin {
    /// `--edge-length`.
    Given(f64),
    /// Derived from the input file's area ([`default_edge_length`]).
    FromSurface(f64),
    /// The built-in example's own.
    Example(f64),
    /// `--n` and `--m`: no edge length.
    Counts,
}

/// The core's error restated for the command line: the edge length in world units and who
/// chose it, and the options that fix it.
fn restate_error(e: springgrid::GridError, origin: LengthOrigin) -> String {
    if !matches!(e, springgrid::GridError::TooLarge { .. }) {
        return e.to_string();
    }
    let m = e.to_string();
    let m = m
        .strip_prefix("request too large: ")
        .unwrap_or(&m)
        .to_string();
    let m = m.replace(
        "raise the cap with max_nodes (--max-nodes on the command line)",
        "raise the cap with --max-nodes",
    );
    let (who, fix) = match origin {
        LengthOrigin::Counts => return format!("request too large: {m}"),
        LengthOrigin::Given(l) => (
            format!("the edge length {l}"),
            "choose a larger --edge-length".to_string(),
        ),
        LengthOrigin::FromSurface(l) => (
            format!(
                "the default edge length {l:.6} (derived from the surface's area for about \
                 {DEFAULT_NODES} nodes; no --edge-length was given)"
            ),
            "give a larger --edge-length, or --n and --m, for this surface".to_string(),
        ),
        LengthOrigin::Example(l) => (
            format!("the example's default edge length {l}"),
            "give a larger --edge-length, or --n and --m".to_string(),
        ),
    };
    // The core names the length in model units: name who chose it.
    let m = match m
        .strip_prefix("the edge length ")
        .and_then(|rest| rest.find(" would give").map(|k| &rest[k..]))
    {
        Some(rest) => format!("{who}{rest}"),
        None => m,
    };
    format!(
        "request too large: {}",
        m.replace("choose a larger edge length", &fix)
    )
}

/// A core warning restated for the command line: the corner hint names the option, and is
/// dropped when the corners were not the user's (a built-in example's own).
fn restate_warning(message: &str, corners_given: bool) -> String {
    const HINT: &str = " The corners were given by hand: check that they are the surface's four \
                        corners, or let them be detected (corners auto).";
    let replacement = if corners_given {
        " The corners were given with --corners: check that they are the surface's four \
         corners, or let them be detected (--corners auto)."
    } else {
        ""
    };
    message.replace(HINT, replacement)
}

/// The node count the default edge length of an input file aims at.
const DEFAULT_NODES: f64 = 2000.0;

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

/// Mesh, name and default options of the input: a file (the library defaults with the edge
/// length for about [`DEFAULT_NODES`] nodes), or the example (its own defaults,
/// [`Example::grid_options`], as every binding takes them).
fn load(
    input: Option<&std::path::Path>,
    example: Example,
    limits: &ReadLimits,
) -> Result<(SurfaceMesh, String, GridOptions), String> {
    match input {
        Some(path) => {
            let mesh = read_mesh(path, limits)?;
            let l = default_edge_length(&mesh, DEFAULT_NODES)
                .map_err(|e| format!("{}: {e}", path.display()))?;
            let options = GridOptions::DEFAULT.with_size(GridSize::EdgeLength(l));
            Ok((mesh, path.display().to_string(), options))
        }
        None => Ok((
            example.default_mesh(),
            format!("example:{}", example.name()),
            example.grid_options(),
        )),
    }
}

fn generate_cmd(a: GenerateArgs, quiet: bool) -> Result<Outcome, String> {
    let (mesh, name, defaults) = load(a.input.as_deref(), a.example, &a.input_limits.limits())?;
    let default_l = match defaults.size {
        GridSize::EdgeLength(l) => l,
        GridSize::Counts { .. } => unreachable!("the defaults of an input ask for an edge length"),
    };
    let origin = match (a.n, a.edge_length) {
        (Some(_), _) => LengthOrigin::Counts,
        (None, Some(l)) => LengthOrigin::Given(l),
        (None, None) if a.input.is_some() => LengthOrigin::FromSurface(default_l),
        (None, None) => LengthOrigin::Example(default_l),
    };
    let corners_given = a.sides.is_some() || !a.corners.eq_ignore_ascii_case("auto");
    let size = match (a.n, a.m, a.edge_length) {
        (Some(n), Some(m), _) => GridSize::Counts { n, m },
        (_, _, Some(l)) => GridSize::EdgeLength(l),
        _ => defaults.size,
    };
    let corners = match (parse_corners(&a.corners)?, &a.sides) {
        (_, Some(sides)) => parse_sides(sides)?,
        (CornerSpec::Auto, None) => defaults.corners,
        (c, None) => c,
    };
    let mut options = defaults
        .with_size(size)
        .with_pattern(a.pattern.map_or(defaults.pattern, Pattern::from))
        .with_corners(corners)
        .with_coefficients(coefficients(&a.springs))
        .with_max_nodes(a.max_nodes);
    options.relaxation.max_iterations = a.springs.max_iterations;
    if let Some(s) = a.springs.solver {
        options.node_adjustment.solver = s;
        options.relaxation.solver = s;
    }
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
    if a.topology != crate::args::TopologyArg::Auto {
        options.topology = a.topology.into();
    }
    options.ring_grid_edge = a.ring_grid_edge;
    options.filter.cut_corners = !a.keep_trim_corners;
    options.planar = a.planar;
    options.uniform = a.uniform;
    options.planar_weights = springgrid::PlanarWeights::DEFAULT
        .with_surface(a.planar_surface)
        .with_regularity(a.planar_regularity);
    options.planar_solver = a.planar_solver;
    let mut inputs = match a.input {
        Some(_) => GridInputs::default(),
        None => a.example.grid_inputs(),
    };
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
    .map_err(|e| restate_error(e, origin))?;
    let mut result = result;
    for w in &mut result.warnings {
        w.message = restate_warning(&w.message, corners_given);
    }
    let colour = match a.colour {
        ColourArg::Q => ColourBy::Regularity,
        ColourArg::Delta => ColourBy::Fluency,
        ColourArg::Planarity => ColourBy::Planarity,
        ColourArg::Length => ColourBy::Length,
    };
    let schedule = result
        .schedule(&springgrid::ScheduleOptions::DEFAULT)
        .map_err(|e| e.to_string())?;
    write_all(&a.out, &name, &options, &result, &schedule, colour)?;
    print_result(&name, &result, start.elapsed().as_secs_f64());
    say!("{}", crate::schedule_output::summary_line(&schedule));
    say!(
        "wrote {0}/grid.obj, {0}/grid.json, {0}/grid.svg, {0}/schedule.csv, {0}/nodes.csv, {0}/lengths.svg",
        a.out.display()
    );
    for w in &result.warnings {
        warn(&format!("{} [{}]", w.message, w.kind.name()));
    }
    Ok(if a.strict_warnings && !result.warnings.is_empty() {
        Outcome::Warned
    } else {
        Outcome::Done
    })
}

fn print_result(name: &str, r: &GridResult, seconds: f64) {
    say!(
        "{name}: pattern {}, n = {}, m = {}, {} nodes, {} cells, {} + {} relaxation steps ({}), {seconds:.2} s",
        r.resolved.pattern,
        r.resolved.n,
        r.resolved.m,
        r.grid.nodes.len(),
        r.grid.cells.len(),
        r.node_adjustment.iterations,
        r.relaxation.iterations,
        if r.relaxation.converged {
            "converged"
        } else {
            "step limit"
        },
    );
    say!("chosen: {}", r.resolved.why());
    if let Some(p) = &r.planar {
        say!(
            "planarity: {} quads, mean {:.3} %, max {:.3} % (was {:.3} %, {:.3} %), tolerance {:.3} % {}, nodes up to {:.4} off the surface (mean {:.4}), {} steps, {} solver{}",
            p.after.quads,
            100.0 * p.after.mean,
            100.0 * p.after.max,
            100.0 * p.before.mean,
            100.0 * p.before.max,
            100.0 * p.tolerance,
            if p.reached {
                "reached".to_owned()
            } else {
                format!("missed by {:.3} %", 100.0 * p.missed_by)
            },
            p.max_surface_distance,
            p.mean_surface_distance,
            p.iterations,
            p.solver.name(),
            if p.guarded {
                ", stiffening stopped by the regularity guard"
            } else {
                ""
            }
        );
    }
    say!("{}", r.quality);
}

fn flatten_cmd(a: FlattenArgs) -> Result<(), String> {
    let mesh = read_mesh(&a.input, &a.input_limits.limits())?;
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
        say!(
            "{}: {} nodes, {} cells\n{report}",
            a.grid.display(),
            grid.nodes.len(),
            grid.cells.len()
        );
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
        for w in &r.warnings {
            warn(&format!(
                "{pattern}: {} [{}]",
                restate_warning(&w.message, false),
                w.kind.name()
            ));
        }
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

/// Writes `positions` and `triangles` as an ASCII PLY file (each coordinate in Rust's
/// shortest round-trip form, so it reads back to the same bits), `comment` in its header.
fn write_mesh_ply(
    positions: &[DVec3],
    triangles: &[[u32; 3]],
    comment: &str,
    w: &mut dyn std::io::Write,
) -> std::io::Result<()> {
    writeln!(w, "ply\nformat ascii 1.0\ncomment {comment}")?;
    writeln!(
        w,
        "element vertex {}\nproperty double x\nproperty double y\nproperty double z",
        positions.len()
    )?;
    writeln!(
        w,
        "element face {}\nproperty list uchar uint vertex_indices\nend_header",
        triangles.len()
    )?;
    for p in positions {
        writeln!(w, "{:?} {:?} {:?}", p.x, p.y, p.z)?;
    }
    for [a, b, c] in triangles {
        writeln!(w, "3 {a} {b} {c}")?;
    }
    Ok(())
}

/// Writes a built-in example's surface mesh (OBJ, or PLY for a `.ply` name), and its trims as
/// closed `l` loops beside it.
fn example_cmd(a: ExampleArgs) -> Result<(), String> {
    let (du, dv) = a.example.default_resolution();
    let mesh = a.example.mesh(a.nu.unwrap_or(du), a.nv.unwrap_or(dv));
    let ply = a
        .out
        .extension()
        .is_some_and(|e| e.eq_ignore_ascii_case("ply"));
    let write = |path: &std::path::Path,
                 body: &dyn Fn(&mut dyn std::io::Write) -> std::io::Result<()>| {
        let file =
            fs::File::create(path).map_err(|e| format!("cannot write {}: {e}", path.display()))?;
        let mut w = BufWriter::new(file);
        body(&mut w)
            .and_then(|()| std::io::Write::flush(&mut w))
            .map_err(|e| format!("cannot write {}: {e}", path.display()))
    };
    let comment = format!(
        "springgrid example {}: {}",
        a.example.name(),
        a.example.description()
    );
    write(&a.out, &|w| {
        if ply {
            return write_mesh_ply(mesh.positions(), mesh.triangles(), &comment, w);
        }
        writeln!(w, "# {comment}")?;
        write_mesh_obj(mesh.positions(), mesh.triangles(), &mut &mut *w)
    })?;
    say!(
        "wrote {} ({} vertices, {} triangles)",
        a.out.display(),
        mesh.positions().len(),
        mesh.triangles().len()
    );
    let trims = a.example.trims();
    let stem = a
        .out
        .file_stem()
        .map_or_else(|| "example".into(), |s| s.to_string_lossy().into_owned());
    for (kind, suffix, option) in [
        (TrimKind::Hole, "trims", "--trims"),
        (TrimKind::Outline, "outlines", "--outline"),
    ] {
        let loops: Vec<&springgrid::Trim> = trims.iter().filter(|t| t.kind == kind).collect();
        if loops.is_empty() {
            continue;
        }
        let path = a.out.with_file_name(format!("{stem}-{suffix}.obj"));
        write(&path, &|w| {
            writeln!(
                w,
                "# {} of springgrid example {}: closed loops",
                suffix,
                a.example.name()
            )?;
            let mut first = 1;
            for t in &loops {
                for p in &t.points {
                    writeln!(w, "v {:?} {:?} {:?}", p.x, p.y, p.z)?;
                }
                let n = t.points.len();
                let indices: Vec<String> = (first..first + n).map(|i| i.to_string()).collect();
                writeln!(w, "l {} {first}", indices.join(" "))?;
                first += n;
            }
            Ok(())
        })?;
        say!(
            "wrote {} ({} loops; give it as {option})",
            path.display(),
            loops.len()
        );
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_written_ply_reads_back_to_the_same_mesh() {
        let mesh = Example::SunValley.mesh(12, 4);
        let dir = std::env::temp_dir().join(format!("sg-cli-ply-{}", std::process::id()));
        fs::create_dir_all(&dir).unwrap();
        let path = dir.join("ring.ply");
        let mut f = fs::File::create(&path).unwrap();
        write_mesh_ply(mesh.positions(), mesh.triangles(), "a ring", &mut f).unwrap();
        drop(f);
        let back = read_surface_file(&path, &ReadLimits::DEFAULT).unwrap().mesh;
        assert_eq!(back.positions(), mesh.positions());
        assert_eq!(back.triangles(), mesh.triangles());
        fs::remove_dir_all(&dir).unwrap();
    }

    /// A 4 x 3 rectangle of unit squares (area 12), scaled by `s`.
    fn rectangle(s: f64) -> SurfaceMesh {
        let mut p = Vec::new();
        for j in 0..=3 {
            for i in 0..=4 {
                p.push(DVec3::new(i as f64, j as f64, 0.0) * s);
            }
        }
        let mut t = Vec::new();
        for j in 0..3u32 {
            for i in 0..4u32 {
                let a = j * 5 + i;
                t.push([a, a + 1, a + 6]);
                t.push([a, a + 6, a + 5]);
            }
        }
        SurfaceMesh::new(p, t).unwrap()
    }

    #[test]
    fn the_default_edge_length_scales_with_the_surface() {
        // Area 12 over 2,000 equilateral triangles' share of area: sqrt(12 / (2000 * sqrt3/2)).
        let expected = (12.0 / (DEFAULT_NODES * 3f64.sqrt() / 2.0)).sqrt();
        let unit = default_edge_length(&rectangle(1.0), DEFAULT_NODES).unwrap();
        assert!((unit - expected).abs() < 1e-15, "{unit} vs {expected}");
        // (SurfaceMesh::new itself calls triangles degenerate below about 1e-77 and above about
        // 1e154, where its area underflows or overflows.)
        for s in [1e-60, 1e-3, 1e3, 1e150] {
            let l = default_edge_length(&rectangle(s), DEFAULT_NODES).unwrap();
            assert!(
                ((l / s) - expected).abs() < 1e-12 * expected,
                "scale {s}: {l} vs {}",
                expected * s
            );
        }
    }

    #[test]
    fn the_default_length_named_as_such_in_a_too_large_error() {
        let e = springgrid::GridError::TooLarge {
            edge_length: Some(0.076),
            n: 8225,
            m: 5,
            nodes: 8227 * 7,
            max_nodes: 1_000_000,
        };
        let m = restate_error(e.clone(), LengthOrigin::FromSurface(0.076));
        assert!(
            m.contains("the default edge length 0.076000 (derived from the surface's area"),
            "{m}"
        );
        assert!(m.contains("--edge-length, or --n and --m"), "{m}");
        let m = restate_error(e, LengthOrigin::Given(0.076));
        assert!(m.contains("the edge length 0.076 would give"), "{m}");
        assert!(m.contains("choose a larger --edge-length"), "{m}");
    }
}
