//! Options of the planarity stage.

use serde::{Deserialize, Serialize};

/// How strongly the planarity projections are balanced against the other two goals. Each
/// weight multiplies a projection target in the averaging step; the quad-plane projection has
/// weight 1 (doubling as it stiffens), so these are ratios to it. Dimensionless.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct PlanarWeights {
    /// Closeness to the surface: the pull of each node towards its closest surface point.
    /// Larger keeps nodes nearer the surface and leaves the quads less planar.
    ///
    /// Default value: [`PlanarWeights::DEFAULT_SURFACE`]. Range: `> 0`, useful `0.01..10`.
    pub surface: f64,
    /// Regularity: the pull of each edge and each quad diagonal back to its length in the
    /// relaxed grid (a spring to the relaxed length, which keeps the cell shapes, hence `q`).
    ///
    /// Default value: [`PlanarWeights::DEFAULT_REGULARITY`]. Range: `>= 0`, useful `0..1`.
    pub regularity: f64,
}

impl PlanarWeights {
    /// Default [`PlanarWeights::surface`].
    pub const DEFAULT_SURFACE: f64 = 0.1;
    /// Default [`PlanarWeights::regularity`].
    pub const DEFAULT_REGULARITY: f64 = 0.003;
    /// All defaults.
    pub const DEFAULT: Self = Self {
        surface: Self::DEFAULT_SURFACE,
        regularity: Self::DEFAULT_REGULARITY,
    };

    /// Sets the surface weight.
    #[must_use]
    pub const fn with_surface(mut self, w: f64) -> Self {
        self.surface = w;
        self
    }
    /// Sets the regularity weight.
    #[must_use]
    pub const fn with_regularity(mut self, w: f64) -> Self {
        self.regularity = w;
        self
    }
}

impl Default for PlanarWeights {
    fn default() -> Self {
        Self::DEFAULT
    }
}

/// Which solver [`crate::planarize`] runs.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
pub enum PlanarSolver {
    /// The sliding solver, and where it stops short of the tolerance the projection solver
    /// too from the same grid; the flatter of the two grids is kept (the report's `solver`
    /// says which). The default.
    #[default]
    Auto,
    /// Damped Gauss-Newton on all nodes at once, the nodes free to slide along the surface
    /// toward a conjugate net, the cells kept square and the lines fair, stiffened only as
    /// far as a regularity guard allows (`sliding`'s module description).
    Sliding,
    /// Jacobi-averaged projections (Kangaroo2 / ShapeOp style), each edge and diagonal held
    /// near its relaxed length: the nodes keep their places on the surface and leave it to
    /// flatten the quads (the planarity stage of the eighth session).
    Projection,
}

impl PlanarSolver {
    /// The solver's name on the command line.
    pub const fn name(self) -> &'static str {
        match self {
            Self::Auto => "auto",
            Self::Projection => "projection",
            Self::Sliding => "sliding",
        }
    }
}

impl std::str::FromStr for PlanarSolver {
    type Err = String;
    fn from_str(s: &str) -> Result<Self, String> {
        match s {
            "auto" => Ok(Self::Auto),
            "projection" => Ok(Self::Projection),
            "sliding" => Ok(Self::Sliding),
            _ => Err(format!(
                "unknown planarity solver {s:?}: auto (the default), sliding or projection"
            )),
        }
    }
}

/// Options of [`crate::planarize`].
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct PlanarOptions {
    /// The largest quad planarity wanted ([`crate::quad_planarity`]: diagonal distance over
    /// mean diagonal): the solver stops once every quad is at or below it.
    ///
    /// Default value: [`PlanarOptions::DEFAULT_TOLERANCE`] (0.1 %, about 1 mm per metre).
    /// Range: `> 0`.
    pub tolerance: f64,
    /// The balance against the surface and regularity.
    ///
    /// Default value: [`PlanarWeights::DEFAULT`].
    pub weights: PlanarWeights,
    /// Step limit.
    ///
    /// Default value: [`PlanarOptions::DEFAULT_MAX_ITERATIONS`]. Range: `1..=`
    /// [`PlanarOptions::MAX_ITERATIONS_CAP`].
    pub max_iterations: usize,
    /// Largest node move of a step, relative to the mean edge, below which the nodes have
    /// settled for the current plane weight.
    ///
    /// Default value: [`PlanarOptions::DEFAULT_SETTLED`].
    pub settled: f64,
    /// Largest quad-plane weight: each time the nodes settle short of the tolerance the plane
    /// weight (1 at first) doubles, to at most this; there the solver stops and reports the
    /// miss.
    ///
    /// Default value: [`PlanarOptions::DEFAULT_MAX_STIFFENING`]. Range: `>= 1`.
    pub max_stiffening: f64,
    /// The solver.
    ///
    /// Default value: [`PlanarSolver::Auto`].
    #[serde(default)]
    pub solver: PlanarSolver,
}

impl PlanarOptions {
    /// Default [`PlanarOptions::tolerance`]: 0.1 %.
    pub const DEFAULT_TOLERANCE: f64 = 1e-3;
    /// Default [`PlanarOptions::max_iterations`].
    pub const DEFAULT_MAX_ITERATIONS: usize = 20_000;
    /// Default [`PlanarOptions::settled`].
    pub const DEFAULT_SETTLED: f64 = 1e-6;
    /// Default [`PlanarOptions::max_stiffening`]: 2^10.
    pub const DEFAULT_MAX_STIFFENING: f64 = 1024.0;
    /// Largest accepted [`PlanarOptions::max_iterations`].
    pub const MAX_ITERATIONS_CAP: usize = 10_000_000;
    /// All defaults.
    pub const DEFAULT: Self = Self {
        tolerance: Self::DEFAULT_TOLERANCE,
        weights: PlanarWeights::DEFAULT,
        max_iterations: Self::DEFAULT_MAX_ITERATIONS,
        settled: Self::DEFAULT_SETTLED,
        max_stiffening: Self::DEFAULT_MAX_STIFFENING,
        solver: PlanarSolver::Auto,
    };

    /// Sets the tolerance.
    #[must_use]
    pub const fn with_tolerance(mut self, t: f64) -> Self {
        self.tolerance = t;
        self
    }
    /// Sets the weights.
    #[must_use]
    pub const fn with_weights(mut self, w: PlanarWeights) -> Self {
        self.weights = w;
        self
    }
    /// Sets the step limit.
    #[must_use]
    pub const fn with_max_iterations(mut self, n: usize) -> Self {
        self.max_iterations = n;
        self
    }

    /// Sets the solver.
    #[must_use]
    pub const fn with_solver(mut self, s: PlanarSolver) -> Self {
        self.solver = s;
        self
    }

    /// Sets the largest plane weight (1: no stiffening, the weights as given).
    #[must_use]
    pub const fn with_max_stiffening(mut self, w: f64) -> Self {
        self.max_stiffening = w;
        self
    }

    /// Checks every field.
    ///
    /// # Errors
    /// A sentence naming the first field out of range and its range.
    pub fn validate(&self) -> Result<(), String> {
        if !(self.tolerance.is_finite() && self.tolerance > 0.0) {
            return Err(format!(
                "the planarity tolerance must be finite and positive (0.001 is 0.1 %), not {}",
                self.tolerance
            ));
        }
        if !(self.weights.surface.is_finite() && self.weights.surface > 0.0) {
            return Err(format!(
                "the planarity surface weight must be finite and positive, not {}",
                self.weights.surface
            ));
        }
        if !(self.weights.regularity.is_finite() && self.weights.regularity >= 0.0) {
            return Err(format!(
                "the planarity regularity weight must be finite and at least 0, not {}",
                self.weights.regularity
            ));
        }
        if self.max_iterations == 0 || self.max_iterations > Self::MAX_ITERATIONS_CAP {
            return Err(format!(
                "the planarity step limit must be between 1 and {}, not {}",
                Self::MAX_ITERATIONS_CAP,
                self.max_iterations
            ));
        }
        if !(self.settled.is_finite() && self.settled >= 0.0) {
            return Err(format!(
                "the planarity settling threshold must be finite and at least 0, not {}",
                self.settled
            ));
        }
        if !(self.max_stiffening.is_finite() && self.max_stiffening >= 1.0) {
            return Err(format!(
                "the largest planarity plane weight must be finite and at least 1, not {}",
                self.max_stiffening
            ));
        }
        Ok(())
    }
}

impl Default for PlanarOptions {
    fn default() -> Self {
        Self::DEFAULT
    }
}
