//! Command-line arguments.

use std::path::PathBuf;

use clap::{Args, Parser, Subcommand, ValueEnum};
use springgrid::relaxation::Solver;
use springgrid::{Example, Pattern, SpringCoefficients};

/// Regular, fluent grids on free-form surfaces for grid shells (the spring net-like method).
#[derive(Debug, Parser)]
#[command(name = "springgrid", version, about, long_about = None)]
pub struct Cli {
    #[command(subcommand)]
    pub command: Command,
    /// No progress on stderr (warnings are still printed: they are about the result).
    #[arg(long, short, global = true)]
    pub quiet: bool,
}

#[derive(Debug, Subcommand)]
pub enum Command {
    /// Generate a grid on a surface mesh (OBJ, PLY or STL) or a built-in example.
    #[command(allow_negative_numbers = true)]
    Generate(Box<GenerateArgs>),
    /// Flatten a surface mesh by LSCM alone and report the angle distortion.
    Flatten(FlattenArgs),
    /// Write a built-in example's surface mesh as OBJ or PLY, with its trims as `l` loops, to
    /// try file input with.
    Example(ExampleArgs),
    /// The quality indexes of any triangle, quad or mixed grid given as OBJ.
    Quality(QualityArgs),
    /// Every pattern and the plain mapping grid on a built-in example, as a table.
    #[command(allow_negative_numbers = true)]
    Compare(CompareArgs),
}

#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
pub enum PatternArg {
    M1,
    M2,
    M3,
    M4,
}

impl From<PatternArg> for Pattern {
    fn from(p: PatternArg) -> Self {
        match p {
            PatternArg::M1 => Pattern::M1,
            PatternArg::M2 => Pattern::M2,
            PatternArg::M3 => Pattern::M3,
            PatternArg::M4 => Pattern::M4,
        }
    }
}

#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
pub enum TopologyArg {
    Auto,
    Patch,
    Ring,
    ThreeSided,
}

impl From<TopologyArg> for springgrid::Topology {
    fn from(t: TopologyArg) -> Self {
        match t {
            TopologyArg::Auto => springgrid::Topology::Auto,
            TopologyArg::Patch => springgrid::Topology::Patch,
            TopologyArg::Ring => springgrid::Topology::Ring,
            TopologyArg::ThreeSided => springgrid::Topology::ThreeSided,
        }
    }
}

#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
pub enum LinePairArg {
    Auto,
    First,
    Second,
}

#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
pub enum ColourArg {
    /// Cells coloured by regularity q.
    Q,
    /// Cells coloured by fluency delta.
    Delta,
    /// Quads coloured by planarity (diagonal distance over mean diagonal).
    Planarity,
    /// Cells coloured by their mean member length against the grid's mean edge.
    Length,
}

#[derive(Debug, Args)]
pub struct GenerateArgs {
    /// Surface mesh (.obj, .ply or .stl). Without it, the example is used.
    pub input: Option<PathBuf>,
    #[arg(long, default_value = "patch", value_parser = parse_example, help = example_help("Built-in example used when no INPUT is given"))]
    pub example: Example,
    /// Patch, ring or three-sided; auto takes a built-in example's own topology, and for an
    /// input file two boundary loops as a ring, one with three corners as three-sided, else a
    /// patch.
    #[arg(long, value_enum, default_value = "auto")]
    pub topology: TopologyArg,
    /// Holes to cut: closed polylines on the untrimmed surface, as OBJ `l` elements or JSON
    /// (`[[[x,y,z],...],...]`, or `{"holes": [...], "outlines": [...]}`).
    #[arg(long, value_name = "FILE")]
    pub trims: Option<PathBuf>,
    /// Outlines to keep (a complex outer boundary): closed polylines, OBJ `l` or JSON.
    #[arg(long, value_name = "FILE")]
    pub outline: Option<PathBuf>,
    /// Anchors: points the nearest node is held on, as OBJ `v`/`p` or JSON
    /// (`[[x,y,z],...]`, or `[{"point": [x,y,z], "node": [row, col]}, ...]`).
    #[arg(long, value_name = "FILE")]
    pub anchors: Option<PathBuf>,
    /// Keep the convex two-triangle corners the filtering leaves along a trim (by default
    /// they are cut: the node dropped and its neighbours connected).
    #[arg(long)]
    pub keep_trim_corners: bool,
    /// Factor on k_g for rings (weak uniform-length pull, so cells grade with the ring).
    #[arg(long, default_value_t = springgrid::GridOptions::DEFAULT_RING_GRID_EDGE,
          value_parser = non_negative)]
    pub ring_grid_edge: f64,
    /// Node-connection pattern: m1, m2 quads; m3, m4 triangles [default: the example's, m4;
    /// for an input file the library's, m4].
    #[arg(long, value_enum)]
    pub pattern: Option<PatternArg>,
    /// Interior lines between the divided pair of sides (with --m).
    #[arg(long, requires = "m", conflicts_with = "edge_length", value_parser = count)]
    pub n: Option<usize>,
    /// Interior polylines across them (with --n).
    #[arg(long, requires = "n", value_parser = count)]
    pub m: Option<usize>,
    /// Target mean edge length, model units, finite and positive (default: the example's,
    /// or for an input file the length that gives about 2,000 nodes by the surface's area).
    #[arg(long, value_parser = positive)]
    pub edge_length: Option<f64>,
    /// The most grid nodes a request may give; a larger one is refused before anything is
    /// allocated, with its estimate of nodes, memory and time.
    #[arg(long, default_value_t = springgrid::GridOptions::DEFAULT_MAX_NODES,
          value_parser = at_least_one)]
    pub max_nodes: usize,
    /// Exit with status 3 (after writing the grid) when the result has warnings.
    #[arg(long)]
    pub strict_warnings: bool,
    #[command(flatten)]
    pub input_limits: InputLimitArgs,
    /// Patch corners: auto, or four boundary vertex indices i,j,k,l (0-based).
    #[arg(long, default_value = "auto")]
    pub corners: String,
    /// Group the boundary curves into four sides (paper 7.2): four counts of consecutive
    /// curves, optionally `@k` for the curve vertex that is corner 0 (curves are numbered in
    /// boundary order from the loop's first vertex), e.g. `2,1,2,2` or `1,2,2,2@1`. Points
    /// inside merged sides hold their nearest boundary node. Overrides --corners.
    #[arg(long)]
    pub sides: Option<String>,
    /// Grid size control (paper section 6, Eqs. 15-17): cells grade with the surface. auto
    /// (the default) switches it on where the surface narrows (its grid curves differ in
    /// length by more than 1.5 times); `--size-control` alone is `on`.
    #[arg(long, default_value = "auto", num_args = 0..=1, default_missing_value = "on")]
    pub size_control: springgrid::SizeControl,
    /// Which pair of opposite sides carries the n lines: auto (the longer pair, so rows run
    /// along the longer sides), first (sides 0 and 2, from corner 0) or second.
    #[arg(long, value_enum, default_value = "auto")]
    pub line_pair: LinePairArg,
    /// Output folder for grid.obj, grid.json and grid.svg.
    #[arg(long, default_value = "out")]
    pub out: PathBuf,
    /// Uniform member lengths: one lattice of equal cells over a conformal map of the whole
    /// surface, cut by its boundary, instead of a grid tiled from its sides. Every interior
    /// node stays regular; the cells along the boundary are cut.
    #[arg(long)]
    pub uniform: bool,
    /// Planar quads (M1, M2): after the relaxation, make every quad planar to TOL (diagonal
    /// distance over mean diagonal; 0.001, the default, is 0.1 %, about 1 mm per metre),
    /// balanced against staying on the surface and keeping the cells' shape.
    #[arg(long, value_name = "TOL", num_args = 0..=1,
          default_missing_value = "0.001", value_parser = positive)]
    pub planar: Option<f64>,
    /// Planarity stage: the pull of each node to the surface, relative to the quad-plane
    /// projection's (larger: nearer the surface, less planar).
    #[arg(long, default_value_t = springgrid::PlanarWeights::DEFAULT_SURFACE, value_parser = positive)]
    pub planar_surface: f64,
    /// Planarity stage: the pull of each edge and quad diagonal to its relaxed length,
    /// relative to the quad-plane projection's (keeps q).
    #[arg(long, default_value_t = springgrid::PlanarWeights::DEFAULT_REGULARITY, value_parser = non_negative)]
    pub planar_regularity: f64,
    /// Planarity stage's solver: sliding (the nodes slide along the surface toward a net whose
    /// quads can be planar, the cells kept square), projection (the nodes keep their places
    /// and leave the surface to flatten the quads), or auto (the default: sliding, and where
    /// it stops short of the tolerance projection too, the flatter grid kept).
    #[arg(long, default_value = "auto", value_parser = planar_solver)]
    pub planar_solver: springgrid::PlanarSolver,
    /// What the picture is coloured by.
    #[arg(long, value_enum, default_value = "q")]
    pub colour: ColourArg,
    #[command(flatten)]
    pub springs: SpringArgs,
}

/// The spring coefficients and relaxation limits (paper section 4.3).
#[derive(Debug, Args, Clone)]
pub struct SpringArgs {
    /// Grid-edge spring coefficient k_g (paper range 260-300).
    #[arg(long, default_value_t = SpringCoefficients::DEFAULT_K_G, value_parser = positive)]
    pub k_g: f64,
    /// Face-edge spring coefficient k_f (paper range 260-300).
    #[arg(long, default_value_t = SpringCoefficients::DEFAULT_K_F, value_parser = positive)]
    pub k_f: f64,
    /// Visual spring coefficient k_v (paper range 260-300).
    #[arg(long, default_value_t = SpringCoefficients::DEFAULT_K_V, value_parser = positive)]
    pub k_v: f64,
    /// Drag coefficient (paper range 25-30).
    #[arg(long, default_value_t = SpringCoefficients::DEFAULT_DRAG, value_parser = positive)]
    pub drag: f64,
    /// Grid-edge slack factor f_g (Eq. 2: slack e_g = f_g times the mean edge), strictly
    /// between 0 and 1.
    #[arg(long, default_value_t = SpringCoefficients::DEFAULT_F_G, value_parser = slack_factor)]
    pub f_g: f64,
    /// Fairness spring coefficient (beyond the paper; 0 turns it off).
    #[arg(long, default_value_t = SpringCoefficients::DEFAULT_K_FAIR, value_parser = non_negative)]
    pub k_fair: f64,
    /// Use the paper's constraint springs (k_s, k_c, k_p) instead of exact projection onto
    /// the surface, the sides and the corners.
    #[arg(long)]
    pub soft_constraints: bool,
    /// Surface constraint spring coefficient k_s (with --soft-constraints; paper 2800-3200).
    #[arg(long, default_value_t = SpringCoefficients::DEFAULT_K_S, value_parser = positive)]
    pub k_s: f64,
    /// Curve constraint spring coefficient k_c (with --soft-constraints; paper 2800-3200).
    #[arg(long, default_value_t = SpringCoefficients::DEFAULT_K_C, value_parser = positive)]
    pub k_c: f64,
    /// Point constraint spring coefficient k_p (with --soft-constraints; paper 8000-10000).
    #[arg(long, default_value_t = SpringCoefficients::DEFAULT_K_P, value_parser = positive)]
    pub k_p: f64,
    /// Step limit of the final relaxation, 1 to 1,000,000: a guard only, runs stop when
    /// their residual falls below the tolerance; a run that reaches it is reported.
    #[arg(long, default_value_t = springgrid::RelaxOptions::DEFAULT_MAX_ITERATIONS,
          value_parser = iterations)]
    pub max_iterations: usize,
    /// Solver of both relaxations (node adjustment and final): `multilevel`, nonlinear
    /// multigrid on the node matrix, `verlet`, the paper's dynamic relaxation, or
    /// `projective`, a prefactored sparse solve per step (experimental) [default: the
    /// library's, verlet for node adjustment's 100 steps and multilevel for the final
    /// relaxation]
    #[arg(long)]
    pub solver: Option<Solver>,
}

/// The caps of the surface mesh reader (they bound memory and time whatever the file holds).
#[derive(Debug, Args, Clone)]
pub struct InputLimitArgs {
    /// The largest input file read, MB.
    #[arg(long, default_value_t = springgrid_io::ReadLimits::DEFAULT_MAX_BYTES >> 20,
          value_parser = clap::value_parser!(u64).range(1..))]
    pub max_input_mb: u64,
    /// The most vertices, and the most triangles, an input file may hold.
    #[arg(long, default_value_t = springgrid_io::ReadLimits::DEFAULT_MAX_ELEMENTS,
          value_parser = at_least_one)]
    pub max_input_elements: usize,
}

impl InputLimitArgs {
    pub fn limits(&self) -> springgrid_io::ReadLimits {
        springgrid_io::ReadLimits::DEFAULT
            .with_max_bytes(self.max_input_mb.saturating_mul(1 << 20))
            .with_max_elements(self.max_input_elements)
    }
}

#[derive(Debug, Args)]
pub struct FlattenArgs {
    /// Surface mesh (.obj, .ply or .stl).
    pub input: PathBuf,
    /// Where to write the planar mesh (OBJ, z = 0).
    #[arg(long)]
    pub out: PathBuf,
    #[command(flatten)]
    pub input_limits: InputLimitArgs,
}

#[derive(Debug, Args)]
pub struct ExampleArgs {
    /// The built-in example.
    #[arg(value_parser = parse_example, help = example_help("The built-in example"))]
    pub example: Example,
    /// Where to write its surface mesh: OBJ, or ASCII PLY for a `.ply` name; its trims, if
    /// any, go beside it as `<stem>-trims.obj` (holes) and `<stem>-outlines.obj`, closed `l`
    /// loops.
    #[arg(long)]
    pub out: PathBuf,
    /// Mesh divisions along u (default: the example's, for about 10,000 triangles); smaller
    /// gives a smaller file.
    #[arg(long, value_parser = count)]
    pub nu: Option<usize>,
    /// Mesh divisions along v (default: the example's; the three-sided dome ignores it).
    #[arg(long, value_parser = count)]
    pub nv: Option<usize>,
}

#[derive(Debug, Args)]
pub struct QualityArgs {
    /// A grid as OBJ (triangles, quads or both).
    pub grid: PathBuf,
    /// Print the report as JSON instead of a table.
    #[arg(long)]
    pub json: bool,
}

#[derive(Debug, Args)]
pub struct CompareArgs {
    #[arg(long, default_value = "patch", value_parser = parse_example,
          help = example_help("Built-in example"))]
    pub example: Example,
    /// Target mean edge length, finite and positive (default: the example's).
    #[arg(long, value_parser = positive)]
    pub edge_length: Option<f64>,
    /// Output folder for one picture per grid.
    #[arg(long, default_value = "out/compare")]
    pub out: PathBuf,
}

fn parse_example(s: &str) -> Result<Example, String> {
    s.parse()
}

/// The help of an example argument: `lead`, then every built-in example.
fn example_help(lead: &str) -> String {
    let trimmed: Vec<&str> = Example::ALL
        .iter()
        .filter(|e| !e.trims().is_empty())
        .map(|e| e.name())
        .collect();
    format!(
        "{lead}: {} ({} bring their own trims)",
        Example::ALL.map(Example::name).join(", "),
        trimmed.join(", ")
    )
}

fn number(s: &str) -> Result<f64, String> {
    s.trim()
        .parse::<f64>()
        .map_err(|_| format!("`{s}` is not a number"))
}

/// A finite number above 0.
fn planar_solver(s: &str) -> Result<springgrid::PlanarSolver, String> {
    s.parse()
}

fn positive(s: &str) -> Result<f64, String> {
    let x = number(s)?;
    if x.is_finite() && x > 0.0 {
        Ok(x)
    } else {
        Err(format!("must be finite and positive, not {s}"))
    }
}

/// A finite number, 0 or more.
fn non_negative(s: &str) -> Result<f64, String> {
    let x = number(s)?;
    if x.is_finite() && x >= 0.0 {
        Ok(x)
    } else {
        Err(format!("must be finite and 0 or more, not {s}"))
    }
}

/// `f_g`, strictly inside (0, 1): the grid-edge springs are slack at `f_g` times the mean
/// edge (Eq. 2), so they pull; at 1 or above they push the grid off the surface.
fn slack_factor(s: &str) -> Result<f64, String> {
    let x = number(s)?;
    if x > 0.0 && x < 1.0 {
        Ok(x)
    } else {
        Err(format!(
            "f_g must be strictly between 0 and 1 (Eq. 2: the grid-edge springs' slack length is \
             f_g times the mean edge; the paper's default is {}), not {s}",
            SpringCoefficients::DEFAULT_F_G
        ))
    }
}

/// The most relaxation steps accepted.
pub const MAX_ITERATIONS: usize = 1_000_000;

fn iterations(s: &str) -> Result<usize, String> {
    match s.trim().parse::<i128>() {
        Ok(n) if (1..=MAX_ITERATIONS as i128).contains(&n) => Ok(n as usize),
        Ok(_) => Err(format!(
            "must be between 1 and {MAX_ITERATIONS} (a relaxation converges in a few hundred \
             steps), not {s}"
        )),
        Err(_) => Err(format!("`{s}` is not a whole number")),
    }
}

fn at_least_one(s: &str) -> Result<usize, String> {
    match s.trim().parse::<i128>() {
        Ok(n) if n >= 1 && n <= usize::MAX as i128 => Ok(n as usize),
        Ok(_) => Err(format!("must be a positive whole number, not {s}")),
        Err(_) => Err(format!("`{s}` is not a whole number")),
    }
}

/// `--n` / `--m`: a whole number, at least 1.
fn count(s: &str) -> Result<usize, String> {
    at_least_one(s)
}
