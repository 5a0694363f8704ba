//! Options of the spring-mass relaxation: the paper's spring coefficients (section 4.3) and
//! the integration settings.

use serde::{Deserialize, Serialize};

/// Elastic coefficients of the springs (paper section 4.3), N/m, and the drag, kg/s.
///
/// The paper's ranges: `k_s`, `k_c` 2800-3200; `k_p` 8000-10000; `k_g`, `k_f`, `k_v` 260-300;
/// drag `k_ve` 25-30. Constraint coefficients only act on constraints that are not strict
/// (strict ones are met by projection, an infinite coefficient).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct SpringCoefficients {
    /// Grid-edge springs `k_g` (Eq. 3). Default value: [`SpringCoefficients::DEFAULT_K_G`].
    pub k_g: f64,
    /// Face-edge springs `k_f` (Eq. 5). Default value: [`SpringCoefficients::DEFAULT_K_F`].
    pub k_f: f64,
    /// Visual springs on quad diagonals `k_v` (Eq. 6). Default value: [`SpringCoefficients::DEFAULT_K_V`].
    pub k_v: f64,
    /// Surface constraint springs `k_s` (Eq. 9). Default value: [`SpringCoefficients::DEFAULT_K_S`].
    pub k_s: f64,
    /// Curve constraint springs `k_c` (Eq. 10). Default value: [`SpringCoefficients::DEFAULT_K_C`].
    pub k_c: f64,
    /// Point constraint springs `k_p` (Eq. 11). Default value: [`SpringCoefficients::DEFAULT_K_P`].
    pub k_p: f64,
    /// Drag (resistance) coefficient `k_ve` (Eq. 12). Default value: [`SpringCoefficients::DEFAULT_DRAG`].
    pub drag: f64,
    /// Slack factor `f_g` of the grid-edge springs, `e_g = f_g l̄` (Eq. 2), in `(0, 1)` (the
    /// paper: "smaller than 1.0"; at 1 or more the grid-edge springs no longer hold the net taut).
    /// Default value: [`SpringCoefficients::DEFAULT_F_G`].
    pub f_g: f64,
    /// Fairness springs (beyond the paper): through every interior node and each pair of
    /// opposite grid edges, a spring pulling the node toward the midpoint of its two line
    /// neighbours, which straightens the grid lines (fluency). 0 turns it off.
    /// Default value: [`SpringCoefficients::DEFAULT_K_FAIR`].
    pub k_fair: f64,
}

impl SpringCoefficients {
    /// Default `k_g`: inside the paper's range 260-300.
    pub const DEFAULT_K_G: f64 = 280.0;
    /// Default `k_f`: inside the paper's range 260-300.
    pub const DEFAULT_K_F: f64 = 280.0;
    /// Default `k_v`: inside the paper's range 260-300.
    pub const DEFAULT_K_V: f64 = 280.0;
    /// Default `k_s`: inside the paper's range 2800-3200.
    pub const DEFAULT_K_S: f64 = 3000.0;
    /// Default `k_c`: inside the paper's range 2800-3200.
    pub const DEFAULT_K_C: f64 = 3000.0;
    /// Default `k_p`: inside the paper's range 8000-10000.
    pub const DEFAULT_K_P: f64 = 9000.0;
    /// Default drag: inside the paper's range 25-30.
    pub const DEFAULT_DRAG: f64 = 27.0;
    /// Default `f_g`: the paper's "good default".
    pub const DEFAULT_F_G: f64 = 0.8;
    /// Default fairness coefficient.
    pub const DEFAULT_K_FAIR: f64 = 100.0;

    /// All defaults.
    pub const DEFAULT: Self = Self {
        k_g: Self::DEFAULT_K_G,
        k_f: Self::DEFAULT_K_F,
        k_v: Self::DEFAULT_K_V,
        k_s: Self::DEFAULT_K_S,
        k_c: Self::DEFAULT_K_C,
        k_p: Self::DEFAULT_K_P,
        drag: Self::DEFAULT_DRAG,
        f_g: Self::DEFAULT_F_G,
        k_fair: Self::DEFAULT_K_FAIR,
    };

    /// Sets `k_g`.
    pub const fn with_k_g(mut self, v: f64) -> Self {
        self.k_g = v;
        self
    }
    /// Sets `k_f`.
    pub const fn with_k_f(mut self, v: f64) -> Self {
        self.k_f = v;
        self
    }
    /// Sets `k_v`.
    pub const fn with_k_v(mut self, v: f64) -> Self {
        self.k_v = v;
        self
    }
    /// Sets the fairness coefficient.
    pub const fn with_k_fair(mut self, v: f64) -> Self {
        self.k_fair = v;
        self
    }
    /// Sets `f_g`.
    pub const fn with_f_g(mut self, v: f64) -> Self {
        self.f_g = v;
        self
    }
    /// Sets the drag.
    pub const fn with_drag(mut self, v: f64) -> Self {
        self.drag = v;
        self
    }
}

impl Default for SpringCoefficients {
    fn default() -> Self {
        Self::DEFAULT
    }
}

/// Which constraints are strict (met exactly by projection after each step, paper 4.3)
/// rather than springs.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
pub struct Strictness {
    /// Nodes projected onto the surface each step. Default: true.
    pub surface: bool,
    /// Boundary nodes projected onto their curves each step. Default: true.
    pub curves: bool,
    /// Point-constrained nodes placed on their points each step. Default: true.
    pub points: bool,
}

impl Strictness {
    /// Everything strict: nodes stay on the surface and the boundary exactly.
    pub const ALL: Self = Self {
        surface: true,
        curves: true,
        points: true,
    };
    /// Nothing strict: the paper's constraint springs alone.
    pub const NONE: Self = Self {
        surface: false,
        curves: false,
        points: false,
    };
}

impl Default for Strictness {
    fn default() -> Self {
        Self::ALL
    }
}

/// How the equilibrium of the spring net is found.
///
/// Every solver stops on the same residual (see [`RelaxOptions::tolerance`]), so their
/// iteration counts and results compare directly.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Default, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum Solver {
    /// The paper's dynamic relaxation (section 4.3): explicit Verlet integration of the
    /// resultant force with drag (Eqs. 12-13), strict constraints by projection after each
    /// step. Its step count grows with the node count (about with its square root).
    Verlet,
    /// Preconditioned descent with one prefactored sparse solve per step, in the manner of
    /// projective dynamics' global step: the step is the spring force in the directions the
    /// strict constraints leave free (the surface's tangent plane, a curve's tangent), divided
    /// by the constant stiffness matrix of the net (the springs' coefficients as a weighted
    /// graph Laplacian, factored once by sparse Cholesky), then projected back onto the
    /// constraints, with heavy-ball momentum. Experimental: it converges in tens of steps on
    /// the node adjustment of grids up to 16k nodes, but not yet on every connected grid.
    Projective,
    /// Nonlinear multigrid (the full approximation scheme) on the structured node matrix:
    /// the matrix coarsened by two in each direction down to a few rows, each coarse level a
    /// quad spring net of its own with the nodes kept on the surface by projection, the fine
    /// residual restricted to it as a constant force; its correction is interpolated
    /// bilinearly on the matrix and projected back onto the surface, and every level smoothed
    /// by damped Jacobi sweeps of the spring forces. One iteration is one V-cycle. Needs the
    /// nodes' matrix coordinates ([`SpringNet::with_matrix_nodes`](crate::SpringNet::with_matrix_nodes));
    /// without them (or on a grid too small to coarsen) it runs [`Solver::Verlet`]. A run
    /// that stalls (60 cycles without converging, or a residual 20 times its best) goes on
    /// with Verlet for the steps left, from its best state (on a matrix with missing slots,
    /// a trimmed grid's, from the state it started from); its report then counts cycles
    /// plus steps and gives Verlet's mass and time step (0 otherwise). The default of
    /// [`RelaxOptions`]: it converges in 10-20 cycles at any size on an untrimmed grid
    /// (README, "Solvers").
    #[default]
    Multilevel,
}

impl Solver {
    /// Every solver.
    pub const ALL: [Solver; 3] = [Solver::Verlet, Solver::Projective, Solver::Multilevel];

    /// The solver's lower-case name: `verlet` or `projective`.
    pub fn name(self) -> &'static str {
        match self {
            Solver::Verlet => "verlet",
            Solver::Projective => "projective",
            Solver::Multilevel => "multilevel",
        }
    }
}

impl std::str::FromStr for Solver {
    type Err = String;
    fn from_str(s: &str) -> Result<Self, Self::Err> {
        match s.to_ascii_lowercase().as_str() {
            "verlet" => Ok(Solver::Verlet),
            "projective" => Ok(Solver::Projective),
            "multilevel" => Ok(Solver::Multilevel),
            _ => Err(format!(
                "unknown solver '{s}': use verlet, projective or multilevel"
            )),
        }
    }
}

impl std::fmt::Display for Solver {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(self.name())
    }
}

/// Options of one relaxation run.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct RelaxOptions {
    /// Spring coefficients.
    pub coefficients: SpringCoefficients,
    /// Which constraints are strict.
    pub strict: Strictness,
    /// The solver. Default value: [`Solver::Multilevel`] ([`Solver::Verlet`] is the paper's).
    /// Absent from a serialized options object, it takes the default.
    #[serde(default)]
    pub solver: Solver,
    /// Step limit: a guard against a run that does not converge, reported by
    /// [`RelaxReport::hit_step_limit`](crate::RelaxReport::hit_step_limit). At most
    /// [`RelaxOptions::MAX_ITERATIONS_CAP`]. Default value: [`RelaxOptions::DEFAULT_MAX_ITERATIONS`].
    pub max_iterations: usize,
    /// Stop when the residual falls below this value. The residual, the same for every
    /// solver, is the largest displacement a Jacobi step would make, relative to the mean
    /// edge length `l̄`: `max_i |Π_i(x_i + F_i / K_i) - x_i| / l̄`, where `F_i` is the
    /// resultant force on node `i` (Eq. 13 without the drag), `K_i` the sum of the
    /// coefficients of the springs on it, and `Π_i` its strict projection (onto the surface,
    /// its boundary curve or its point). It is zero exactly at an equilibrium, and does not
    /// depend on a solver's step length, mass or time step.
    /// Default value: [`RelaxOptions::DEFAULT_TOLERANCE`].
    pub tolerance: f64,
    /// Lumped mass of every particle, kg. `None` (the default) chooses it so that the slowest
    /// mode of the net is about critically damped by the drag, which converges in the fewest
    /// steps (see the crate docs).
    pub mass: Option<f64>,
    /// Time step, s. `None` (the default) takes a safe fraction of the explicit stability
    /// limit `2 / ω_max` of the stiffest particle.
    pub time_step: Option<f64>,
}

impl RelaxOptions {
    /// Default step limit: a guard only; grids of 16k nodes converge in under 1,000 Verlet
    /// steps at the default tolerance.
    pub const DEFAULT_MAX_ITERATIONS: usize = 10_000;
    /// The largest step limit accepted.
    pub const MAX_ITERATIONS_CAP: usize = 1_000_000;
    /// Default residual tolerance (relative to the mean edge length): 1e-4. Measured with the
    /// default multilevel solver on the built-in examples (README "Defaults and why"): at
    /// 3e-4 the three-sided lattice stops 0.001 of mean q short of its equilibrium (0.9973
    /// against 0.9983 at 1e-5), at 1e-4 it is within 0.0003; with the paper's Verlet 1e-4
    /// costs up to 2,800 steps where 3e-4 took a few hundred.
    pub const DEFAULT_TOLERANCE: f64 = 1e-4;
    /// All defaults.
    pub const DEFAULT: Self = Self {
        coefficients: SpringCoefficients::DEFAULT,
        strict: Strictness::ALL,
        solver: Solver::Multilevel,
        max_iterations: Self::DEFAULT_MAX_ITERATIONS,
        tolerance: Self::DEFAULT_TOLERANCE,
        mass: None,
        time_step: None,
    };

    /// Sets the coefficients.
    pub const fn with_coefficients(mut self, c: SpringCoefficients) -> Self {
        self.coefficients = c;
        self
    }
    /// Sets the solver.
    pub const fn with_solver(mut self, solver: Solver) -> Self {
        self.solver = solver;
        self
    }
    /// Sets the maximum number of steps.
    pub const fn with_max_iterations(mut self, n: usize) -> Self {
        self.max_iterations = n;
        self
    }
    /// Sets the displacement tolerance.
    pub const fn with_tolerance(mut self, t: f64) -> Self {
        self.tolerance = t;
        self
    }
    /// Sets which constraints are strict.
    pub const fn with_strict(mut self, s: Strictness) -> Self {
        self.strict = s;
        self
    }
    /// Sets the particle mass.
    pub const fn with_mass(mut self, m: f64) -> Self {
        self.mass = Some(m);
        self
    }
    /// Sets the time step.
    pub const fn with_time_step(mut self, dt: f64) -> Self {
        self.time_step = Some(dt);
        self
    }
}

impl Default for RelaxOptions {
    fn default() -> Self {
        Self::DEFAULT
    }
}
