using System;
using System.Collections.Generic;

namespace SpringGrid.Native
{
    /// <summary>The quality numbers of a grid (sg_quality_summary). Statistics with no samples are NaN.</summary>
    public sealed class QualitySummary
    {
        public long NodeCount, CellCount, TriangleCount, QuadCount, InvalidCells, FoldedQuads;
        /// <summary>Mean q, Eq. (23); larger is more regular.</summary>
        public double QMean;
        public double QStd, QMin, QMax;
        public long InteriorVertices, RegularVertices, SingularVertices, BoundaryVertices, NonEvaluableVertices, IsolatedNodes;
        /// <summary>Mean delta, degrees, Eqs. (25-27); smaller is more fluent.</summary>
        public double DeltaMean;
        public double DeltaMax;
        public long EdgeCount;
        public double EdgeLengthMean, EdgeLengthStd, EdgeLengthMin, EdgeLengthMax;

        internal QualitySummary(SgQualitySummary s)
        {
            NodeCount = L(s.node_count); CellCount = L(s.cell_count); TriangleCount = L(s.triangle_count);
            QuadCount = L(s.quad_count); InvalidCells = L(s.invalid_cells); FoldedQuads = L(s.folded_quads);
            QMean = s.q_mean; QStd = s.q_std; QMin = s.q_min; QMax = s.q_max;
            InteriorVertices = L(s.interior_vertices); RegularVertices = L(s.regular_vertices);
            SingularVertices = L(s.singular_vertices); BoundaryVertices = L(s.boundary_vertices);
            NonEvaluableVertices = L(s.non_evaluable_vertices); IsolatedNodes = L(s.isolated_nodes);
            DeltaMean = s.delta_mean; DeltaMax = s.delta_max; EdgeCount = L(s.edge_count);
            EdgeLengthMean = s.edge_length_mean; EdgeLengthStd = s.edge_length_std;
            EdgeLengthMin = s.edge_length_min; EdgeLengthMax = s.edge_length_max;
        }

        internal static long L(UIntPtr v) { return checked((long)v.ToUInt64()); }
    }

    /// <summary>How a relaxation run ended (sg_relax_report).</summary>
    public sealed class RelaxReport
    {
        public long Iterations;
        public double Residual;
        public bool Converged;
        public double Mass, TimeStep;
        /// <summary>Whether the run stopped at its step limit (the guard) before converging.</summary>
        public bool HitStepLimit;

        internal RelaxReport(SgRelaxReport r)
        {
            Iterations = QualitySummary.L(r.iterations); Residual = r.residual; Converged = r.converged != 0;
            Mass = r.mass; TimeStep = r.time_step; HitStepLimit = r.hit_step_limit != 0;
        }
    }

    /// <summary>What the pipeline settled on (sg_generate_report).</summary>
    public sealed class GenerateReport
    {
        public long N, M;
        public LinePair LinePair;
        public Phase Phase;
        public Pattern Pattern;
        public RelaxReport NodeAdjustment, Relaxation;
        /// <summary>Largest angle distortion of the LSCM parameterization, radians; NaN for a ring
        /// (which uses its cylinder map, not LSCM).</summary>
        public double LscmAngleDistortion;
        /// <summary>Patch or Ring: what the surface was gridded as (never Auto). ABI 2.</summary>
        public Topology Topology;
        /// <summary>How many warnings the result has (sg_generate_report.warnings, ABI 3); they are
        /// <see cref="GridResult.Warnings"/>.</summary>
        public long WarningCount;
        /// <summary>With <see cref="GenerateOptions.Uniform"/>, the cone the lattice was laid on:
        /// lattice symmetry units (60 degrees for triangles, 90 for squares) added to the full
        /// turn, 0 for a patch's flat lattice; 0 when Uniform is off. ABI 5.</summary>
        public int UniformTurn;
        /// <summary>With <see cref="GenerateOptions.Uniform"/>, the cone's angle over a full turn,
        /// 1 + UniformTurn / units (1 for a patch); 0 when Uniform is off. ABI 5.</summary>
        public double UniformBeta;

        internal GenerateReport(SgGenerateReport r)
        {
            N = QualitySummary.L(r.n); M = QualitySummary.L(r.m);
            LinePair = (LinePair)r.line_pair; Phase = (Phase)r.phase; Pattern = (Pattern)r.pattern;
            NodeAdjustment = new RelaxReport(r.node_adjustment); Relaxation = new RelaxReport(r.relaxation);
            LscmAngleDistortion = r.lscm_angle_distortion;
            Topology = (Topology)r.topology;
            WarningCount = QualitySummary.L(r.warnings);
            UniformTurn = r.uniform_turn; UniformBeta = r.uniform_beta;
        }
    }

    /// <summary>Quality indexes of a grid: per-cell q, per-node delta and the summary.</summary>
    public sealed class QualityResult
    {
        /// <summary>q of each cell, in [0, 1], in cell order.</summary>
        public double[] CellQ;
        /// <summary>delta of each node, degrees; NaN where a node has no fluency index.</summary>
        public double[] VertexDelta;
        public QualitySummary Summary;
    }

    /// <summary>Everything <see cref="GridGenerator.Generate"/> produced, copied into managed arrays
    /// (nothing native is held: no Dispose needed).</summary>
    public sealed class GridResult
    {
        /// <summary>Node positions, 3 doubles per node.</summary>
        public double[] Nodes;
        /// <summary>Cells, 4 node indices each, counter-clockwise; a triangle's 4th entry is -1
        /// (the C ABI's SG_NO_NODE = UINT32_MAX).</summary>
        public int[] Cells;
        /// <summary>Grid lines, 3 node indices a v b each (consecutive nodes of one line through v).</summary>
        public int[] Lines;
        /// <summary>q of each cell, in [0, 1].</summary>
        public double[] CellQ;
        /// <summary>delta of each node, degrees; NaN where a node has no fluency index.</summary>
        public double[] VertexDelta;
        public QualitySummary Summary;
        public GenerateReport Report;
        /// <summary>What is worth a look on this grid (folded or poor cells, nodes off the surface, a
        /// missed edge length, a step limit; ABI 3), in the library's order; empty for a clean grid.
        /// A grid with warnings is still a result, not an error.</summary>
        public IReadOnlyList<GridWarning> Warnings;

        public int NodeCount { get { return Nodes.Length / 3; } }
        public int CellCount { get { return Cells.Length / 4; } }
    }

    /// <summary>One warning of a grid result (sg_grid_result_warning, ABI 3).</summary>
    public sealed class GridWarning
    {
        /// <summary>The SG_WARNING_* number.</summary>
        public readonly WarningKind Code;
        /// <summary>The library's short name of <see cref="Code"/> ("folded-cells", "poor-cells",
        /// "off-surface", "edge-length", "step-limit", "corner-cap", "planarity", as in grid.json; "unknown" for another number).</summary>
        public readonly string Name;
        /// <summary>The library's sentence about it, with its figures.</summary>
        public readonly string Message;

        public GridWarning(WarningKind code, string name, string message)
        {
            Code = code;
            Name = name;
            Message = message;
        }

        public override string ToString() { return Name + ": " + Message; }
    }

    /// <summary>What <see cref="Filtering"/>.Filter
    /// produced, copied into managed arrays.</summary>
    public sealed class FilterResult
    {
        /// <summary>The kept nodes, 3 doubles each (unmoved: a subset of the input's).</summary>
        public double[] Nodes;
        /// <summary>The kept cells, 4 indices into <see cref="Nodes"/> each, -1 as a triangle's 4th.</summary>
        public int[] Cells;
        /// <summary>The input's grid lines a v b whose nodes all stay, renumbered.</summary>
        public int[] Lines;
        /// <summary>Per kept node, its index in the input grid.</summary>
        public int[] NodeOrigin;
        /// <summary>Per kept node, the trim loop it lies on (a boundary edge the filtering created),
        /// or -1: the nodes to hold on their loops when relaxing the result.</summary>
        public int[] TrimLoop;
        /// <summary>Per input cell, S_in / S_out (Eq. 18); infinity for a cell wholly inside.</summary>
        public double[] Ratios;

        public int NodeCount { get { return Nodes.Length / 3; } }
        public int CellCount { get { return Cells.Length / 4; } }
    }
}
