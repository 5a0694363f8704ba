//! Options of the whole pipeline: one field per stage, each the stage's own options struct.

use serde::{Deserialize, Serialize};
use springgrid_connect::{DiagonalPhase, Pattern};
use springgrid_filter::FilterOptions;
use springgrid_geometry::CornerSpec;
use springgrid_initial::{InitialGridOptions, LinePair, LineShape};
use springgrid_lscm::LscmOptions;
use springgrid_planar::{PlanarSolver, PlanarWeights};
use springgrid_relax::{RelaxOptions, Solver, SpringCoefficients};

/// How large the cells are.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub enum GridSize {
    /// `n` lines between the divided pair of sides and `m` polylines across them (the node
    /// matrix is `(m + 2) x (n + 2)`).
    Counts {
        /// Interior lines.
        n: usize,
        /// Interior polylines.
        m: usize,
    },
    /// A target mean edge length, m: the counts follow from the side lengths and the pattern
    /// (row height `√3/2 L` for triangles, cell size `L/√2` for the M2 diagrid).
    EdgeLength(f64),
}

/// The surface's topology, which decides how the initial grid is laid out.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
pub enum Topology {
    /// From the mesh: one boundary loop is a patch (three-sided when it has exactly three
    /// curve vertices and the corners are automatic), two are a ring.
    #[default]
    Auto,
    /// A four-sided patch (paper 5.1), its boundary cut at four corners.
    Patch,
    /// A ringed surface (paper 7.1): two boundary loops, a periodic node matrix.
    Ring,
    /// A surface with three boundary curves (paper 7.2, Figs. 20-21), with no degenerate
    /// corner: a triangular lattice for triangle patterns, three quad patches meeting at the
    /// centre for M1, and for M2 a patch whose fourth corner is the middle of its longest side.
    ThreeSided,
}

impl Topology {
    /// The lower-case name used on the command line.
    pub fn name(self) -> &'static str {
        match self {
            Topology::Auto => "auto",
            Topology::Patch => "patch",
            Topology::Ring => "ring",
            Topology::ThreeSided => "three-sided",
        }
    }
}

impl std::str::FromStr for Topology {
    type Err = String;
    fn from_str(s: &str) -> Result<Self, Self::Err> {
        [
            Topology::Auto,
            Topology::Patch,
            Topology::Ring,
            Topology::ThreeSided,
        ]
        .into_iter()
        .find(|t| t.name() == s)
        .ok_or_else(|| format!("unknown topology '{s}': choose auto, patch, ring or three-sided"))
    }
}

/// Grid size control (paper section 6, Eqs. 15-17): grid-edge springs whose slack and
/// coefficient follow their own grid curve, so that cells grade with the surface.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
pub enum SizeControl {
    /// On when the surface narrows: when its grid curves across (or along) differ in length
    /// by more than [`GridOptions::GRADING_RATIO`] (longest over shortest), with an edge-length
    /// request. Counts then come from the harmonic mean of the curve lengths, so that cells
    /// shrink in both directions where the surface narrows.
    #[default]
    Auto,
    /// Always on (Eqs. 15-17 as published).
    On,
    /// Always off: the uniform grid-edge springs of Eq. (2), on the counts the sides give
    /// (no recount from the measured grid curves).
    Off,
}

impl SizeControl {
    /// The lower-case name used on the command line.
    pub fn name(self) -> &'static str {
        match self {
            Self::Auto => "auto",
            Self::On => "on",
            Self::Off => "off",
        }
    }
}

impl std::str::FromStr for SizeControl {
    type Err = String;
    fn from_str(s: &str) -> Result<Self, Self::Err> {
        [Self::Auto, Self::On, Self::Off]
            .into_iter()
            .find(|t| t.name() == s)
            .ok_or_else(|| format!("unknown size control '{s}': choose auto, on or off"))
    }
}

/// Options of [`crate::generate`].
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct GridOptions {
    /// Patch or ring. Default: [`Topology::Auto`] (from the number of boundary loops).
    pub topology: Topology,
    /// Cell size. Default: `Counts { n: 20, m: 20 }`. For a ring, `n` is the count around
    /// and `m` the number of interior rings; an edge length sets the count around from the
    /// loops' length and the rings from the ring's conformal modulus.
    pub size: GridSize,
    /// The four patch corners. Default: detected.
    pub corners: CornerSpec,
    /// Which pair of sides is divided into `n + 1`. `None` (the default) takes the longer
    /// pair, so the rows of a triangle grid run along the longer sides.
    pub line_pair: Option<LinePair>,
    /// Node-connection pattern. Default: [`Pattern::M4`].
    pub pattern: Pattern,
    /// Diagonal phase of M3/M4, and in M2 the parity of the diagrid's kept nodes (rising:
    /// `r + c` even; [`Pattern::diagrid_parity`]). `None` (the default) splits the more obtuse
    /// corner at each end of the rows and, when the size is an edge length, picks the parity
    /// of `m` that splits the more obtuse corner at the far end too; in M2 on an untrimmed
    /// patch it splits the corners over 90° and leaves the acute ones whole, picking the
    /// parities of `n` and `m` as well when the size is an edge length.
    pub phase: Option<DiagonalPhase>,
    /// Shape of the initial lines in the parameter plane. Default: [`LineShape::Blended`].
    pub lines: LineShape,
    /// Sampling factor `ρ` of Eq. (14). Default: 0.1.
    pub rho: f64,
    /// Grid size control (paper section 6, Eqs. 15-17): grid-edge springs whose slack and
    /// coefficient follow their own grid curve, so cells grade with the surface instead of
    /// being pulled to one size. Default: [`SizeControl::Auto`] (on where the surface narrows).
    pub size_control: SizeControl,
    /// Factor on node adjustment's grid-edge coefficient `k_g` for rings. A ring of fixed
    /// count around has cells that must grade with its circumference to stay regular, which
    /// the uniform-length pull of the grid-edge springs (Eq. 2) fights; the face and visual
    /// springs, which are scale-free, keep the cells regular. The ring's final relaxation has
    /// no grid-edge springs at all ([`GridOptions::RING_RELAXATION_GRID_EDGE`]): the grading
    /// is node adjustment's, the connected grid only made regular. Default:
    /// [`GridOptions::DEFAULT_RING_GRID_EDGE`].
    pub ring_grid_edge: f64,
    /// Filtering against trim curves (Eqs. 18-19). Default: the paper's thresholds.
    #[serde(skip)]
    pub filter: FilterOptions,
    /// LSCM options.
    #[serde(skip)]
    pub lscm: LscmOptions,
    /// Node adjustment: relaxation of the initial quad grid (paper 5.2). Default: the
    /// relaxation defaults with at most [`GridOptions::DEFAULT_ADJUSTMENT_ITERATIONS`] steps,
    /// since the connected grid is relaxed again with its own cells.
    pub node_adjustment: RelaxOptions,
    /// Relaxation of the connected grid with its own cells (paper 5.3).
    pub relaxation: RelaxOptions,
    /// The most nodes a request may give; a larger one is refused, before anything is
    /// allocated for it, with its estimate of nodes, memory and time. Default:
    /// [`GridOptions::DEFAULT_MAX_NODES`].
    pub max_nodes: usize,
    /// Planar quads (issue 15): after the relaxation, the quads of an M1 or M2 grid are made
    /// planar to this tolerance (diagonal distance over mean diagonal; 0.001 is 0.1 %, about
    /// 1 mm per metre) as far as [`GridOptions::planar_weights`] allow. `None` (the
    /// default): off. Refused for the triangle patterns M3 and M4.
    #[serde(default)]
    pub planar: Option<f64>,
    /// The balance of the planarity stage against closeness to the surface and regularity.
    /// Default: [`PlanarWeights::DEFAULT`].
    #[serde(default)]
    pub planar_weights: PlanarWeights,
    /// The planarity stage's solver. Default: [`PlanarSolver::Auto`].
    #[serde(default)]
    pub planar_solver: PlanarSolver,
    /// Uniform member lengths (issue 15): one lattice of equal cells over a conformal map of
    /// the surface, cut by its boundary, instead of a node matrix tiled from its sides; every
    /// interior node is regular and the count changes across the surface by itself
    /// (`layout::uniform`). Default: off.
    #[serde(default)]
    pub uniform: bool,
}

impl GridOptions {
    /// The spring coefficients of the final relaxation, tuned so the better triangle pattern
    /// meets the targets (see the README's "Defaults and why").
    pub const DEFAULT_COEFFICIENTS: SpringCoefficients = SpringCoefficients::DEFAULT;

    /// Step limit of node adjustment: by then the quad grid's nodes are spread evenly, and
    /// the final relaxation, with the pattern's own cells, decides the cell shapes.
    pub const DEFAULT_ADJUSTMENT_ITERATIONS: usize = 100;

    /// Solver of node adjustment: the paper's Verlet for its 100 steps. Its result is only
    /// the set of nodes the pattern connects; run to convergence (with
    /// [`Solver::Multilevel`]) it spreads them differently and moves where the trims cut
    /// the cells (README, "Solvers": a held-out outline's M4 min q along the trim 0.53 ->
    /// 0.32). The final relaxation converges with [`Solver::Multilevel`], the default of
    /// [`RelaxOptions`].
    pub const DEFAULT_ADJUSTMENT_SOLVER: Solver = Solver::Verlet;

    /// Ratio of the longest to the shortest grid curve across (or along) a patch beyond which
    /// [`SizeControl::Auto`] grades the cells: 1.5, below which a structured grid of uniform
    /// cells stays regular (measured on the built-in examples, README "Grading").
    pub const GRADING_RATIO: f64 = 1.5;

    /// How far (as a ratio of cell counts) the counts from a patch's sides may miss the counts
    /// from its first grid's measured curves before an edge-length request is recounted from
    /// the curves: the 5 % on the mean edge.
    pub const COUNT_TOLERANCE: f64 = 0.05;

    /// Default [`GridOptions::ring_grid_edge`]: measured on `sunvalley` (README, "Rings").
    pub const DEFAULT_RING_GRID_EDGE: f64 = 0.05;

    /// Factor on the final relaxation's grid-edge coefficient for rings: none. Measured on
    /// `sunvalley` with the converging solvers (README, "Rings"): 0.05 there, the former
    /// default, settles M4 at mean q 0.9988; 0 at 0.9992, and the trimmed ring's M3/M4 keep
    /// their min q.
    pub const RING_RELAXATION_GRID_EDGE: f64 = 0.0;

    /// Default [`GridOptions::max_nodes`]: a million nodes, about a gigabyte and a minute.
    pub const DEFAULT_MAX_NODES: usize = 1_000_000;

    /// All defaults.
    pub const DEFAULT: Self = Self {
        max_nodes: Self::DEFAULT_MAX_NODES,
        topology: Topology::Auto,
        ring_grid_edge: Self::DEFAULT_RING_GRID_EDGE,
        filter: FilterOptions::DEFAULT,
        size: GridSize::Counts {
            n: InitialGridOptions::DEFAULT_N,
            m: InitialGridOptions::DEFAULT_M,
        },
        corners: CornerSpec::Auto,
        line_pair: None,
        pattern: Pattern::M4,
        phase: None,
        lines: LineShape::Blended,
        rho: InitialGridOptions::DEFAULT_RHO,
        size_control: SizeControl::Auto,
        lscm: LscmOptions::DEFAULT,
        node_adjustment: RelaxOptions::DEFAULT
            .with_max_iterations(Self::DEFAULT_ADJUSTMENT_ITERATIONS)
            .with_solver(Self::DEFAULT_ADJUSTMENT_SOLVER),
        relaxation: RelaxOptions::DEFAULT,
        planar: None,
        planar_weights: PlanarWeights::DEFAULT,
        planar_solver: PlanarSolver::Auto,
        uniform: false,
    };

    /// Sets the size.
    pub const fn with_size(mut self, size: GridSize) -> Self {
        self.size = size;
        self
    }
    /// Sets the topology.
    pub const fn with_topology(mut self, topology: Topology) -> Self {
        self.topology = topology;
        self
    }
    /// Sets the pattern.
    pub const fn with_pattern(mut self, pattern: Pattern) -> Self {
        self.pattern = pattern;
        self
    }
    /// Turns grid size control (Eqs. 15-17) on or off (see [`SizeControl`] for automatic).
    pub const fn with_size_control(mut self, on: bool) -> Self {
        self.size_control = if on {
            SizeControl::On
        } else {
            SizeControl::Off
        };
        self
    }
    /// Sets the corners.
    pub const fn with_corners(mut self, corners: CornerSpec) -> Self {
        self.corners = corners;
        self
    }
    /// Sets both relaxations' spring coefficients.
    pub const fn with_coefficients(mut self, c: SpringCoefficients) -> Self {
        self.node_adjustment.coefficients = c;
        self.relaxation.coefficients = c;
        self
    }
    /// Sets both relaxations' iteration limits.
    pub const fn with_max_iterations(mut self, n: usize) -> Self {
        self.node_adjustment.max_iterations = n;
        self.relaxation.max_iterations = n;
        self
    }
    /// Sets the node cap.
    pub const fn with_max_nodes(mut self, n: usize) -> Self {
        self.max_nodes = n;
        self
    }
    /// Turns the planarity stage on with tolerance `tol` (`None`: off).
    pub const fn with_planar(mut self, tol: Option<f64>) -> Self {
        self.planar = tol;
        self
    }
    /// Uniform member lengths on or off ([`GridOptions::uniform`]).
    pub const fn with_uniform(mut self, on: bool) -> Self {
        self.uniform = on;
        self
    }
    /// Sets the fairness coefficient of both relaxations.
    pub const fn with_fairness(mut self, k: f64) -> Self {
        self.node_adjustment.coefficients.k_fair = k;
        self.relaxation.coefficients.k_fair = k;
        self
    }
}

impl GridOptions {
    /// Node adjustment's options as run on `topology` (a ring weakens its grid-edge springs
    /// by [`GridOptions::ring_grid_edge`]).
    pub fn node_adjustment_options(&self, topology: Topology) -> RelaxOptions {
        let mut stage = self.node_adjustment;
        if topology == Topology::Ring {
            stage.coefficients.k_g *= self.ring_grid_edge;
        }
        stage
    }

    /// The final relaxation's options as run on `topology` (a ring's has no grid-edge springs,
    /// [`GridOptions::RING_RELAXATION_GRID_EDGE`], unless its lengths are uniform).
    pub fn relaxation_options(&self, topology: Topology) -> RelaxOptions {
        let mut stage = self.relaxation;
        // Uniform lengths keep the grid-edge springs' uniform pull at full strength.
        if topology == Topology::Ring && !self.uniform {
            stage.coefficients.k_g *= Self::RING_RELAXATION_GRID_EDGE;
        }
        stage
    }
}

impl Default for GridOptions {
    fn default() -> Self {
        Self::DEFAULT
    }
}
