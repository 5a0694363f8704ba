//! What the pipeline reports as it goes and what it settled on: its stages (for the progress
//! callback and the errors) and the resolved counts and choices.

use serde::{Deserialize, Serialize};
use springgrid_connect::{DiagonalPhase, Pattern};
use springgrid_initial::LinePair;

use crate::options::{GridOptions, Topology};

/// A pipeline stage, as reported to the progress callback.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
pub enum Stage {
    /// LSCM parameterization.
    Parameterization,
    /// The initial structured grid.
    InitialGrid,
    /// Relaxation of the initial quad grid.
    NodeAdjustment,
    /// Node connection into the pattern.
    Connection,
    /// Filtering against the trim curves (only with trims).
    Filtering,
    /// Relaxation of the connected grid.
    Relaxation,
    /// Planar quads (only with [`GridOptions::planar`]).
    Planarity,
    /// Quality indexes.
    Quality,
}

impl Stage {
    /// A short name for messages.
    pub fn name(self) -> &'static str {
        match self {
            Stage::Parameterization => "parameterization",
            Stage::InitialGrid => "initial grid",
            Stage::NodeAdjustment => "node adjustment",
            Stage::Connection => "connection",
            Stage::Filtering => "filtering",
            Stage::Relaxation => "relaxation",
            Stage::Planarity => "planarity",
            Stage::Quality => "quality",
        }
    }
}

/// The counts and choices the pipeline settled on.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Resolved {
    /// Patch or ring.
    pub topology: Topology,
    /// Interior lines `n` (a ring: nodes around; three-sided: divisions per side of the
    /// triangle lattice, or per half side of the three quad patches).
    pub n: usize,
    /// Interior polylines `m` (a ring: interior rings; three-sided: equal to `n`).
    pub m: usize,
    /// The divided pair of sides.
    pub line_pair: LinePair,
    /// The diagonal phase.
    pub phase: DiagonalPhase,
    /// The pattern.
    pub pattern: Pattern,
    /// Whether the grid-edge springs follow their grid curves (Eqs. 15-17).
    pub size_control: bool,
    /// Longest over shortest grid curve of the first initial grid, across and along (the
    /// larger); beyond [`GridOptions::GRADING_RATIO`] automatic size control grades the
    /// cells. 1 where it was not measured (rings, three-sided lattices).
    pub curve_ratio: f64,
    /// How many `(n, m)` were run to choose these (1: the formula's alone; more when a
    /// graded grid searched its neighbouring counts).
    pub counts_tried: usize,
    /// The uniform lattice's cone, with [`crate::GridOptions::uniform`]; `None` otherwise.
    #[serde(default)]
    pub uniform: Option<UniformCone>,
}

/// The cone a uniform lattice was laid on (`layout::uniform`): the conformal map `ζ` taken
/// to the power `β = 1 + turn / units`, so the lattice takes `turn / units` of a turn's
/// nodes fewer (or more) round a ring's inside than round its outside than a flat lattice
/// would. A patch's lattice is flat: `turn` 0, `β` 1.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct UniformCone {
    /// Lattice symmetry units (60° for triangles, 90° for squares) added to the full turn.
    pub turn: i32,
    /// The cone's angle over a full turn, `1 + turn / units`.
    pub beta: f64,
    /// The best cone of the map before rounding to whole units (`None` for a patch).
    pub best_beta: Option<f64>,
}

impl Resolved {
    /// A sentence saying what was chosen and why (the CLI prints it, `grid.json` keeps it).
    pub fn why(&self) -> String {
        let grading = if self.size_control {
            if self.curve_ratio > GridOptions::GRADING_RATIO {
                format!(
                    "the grid curves differ {:.2} times in length (over {}): cells grade with \
                     size control (Eqs. 15-17)",
                    self.curve_ratio,
                    GridOptions::GRADING_RATIO
                )
            } else {
                "size control (Eqs. 15-17) as asked".to_string()
            }
        } else if self.curve_ratio > 1.0 {
            format!(
                "the grid curves differ {:.2} times in length (at most {}): uniform grid-edge \
                 springs (Eq. 2)",
                self.curve_ratio,
                GridOptions::GRADING_RATIO
            )
        } else {
            "uniform grid-edge springs (Eq. 2)".to_string()
        };
        if let Some(u) = self.uniform {
            let cone = if u.turn == 0 {
                "flat".to_string()
            } else {
                format!(
                    "a cone of {:.3} turns ({:+} lattice symmetry units{})",
                    u.beta,
                    u.turn,
                    u.best_beta
                        .map_or_else(String::new, |b| format!(", the best fit {b:.3}"))
                )
            };
            return format!(
                "{} topology, pattern {}, uniform lengths: one lattice of equal cells over the \
                 conformal map, {cone}, cut by the boundary",
                self.topology.name(),
                self.pattern,
            );
        }
        let search = if self.counts_tried > 1 {
            format!(
                "; n = {}, m = {} the best of {} neighbouring counts",
                self.n, self.m, self.counts_tried
            )
        } else {
            String::new()
        };
        format!(
            "{} topology, pattern {}, lines on the {} pair of sides; {grading}{search}",
            self.topology.name(),
            self.pattern,
            match self.line_pair {
                LinePair::First => "first",
                LinePair::Second => "second",
            }
        )
    }
}
