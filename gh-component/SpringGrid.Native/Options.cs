// Managed mirrors of the C option structs. Defaults come from the library's own
// sg_*_options_default(), so they never drift from the Rust DEFAULTs.
using System;

namespace SpringGrid.Native
{
    /// <summary>Pipeline stages reported to the progress callback (SG_STAGE_*).</summary>
    /// <remarks>The numbers are the C constants, not the order in time: <see cref="Filtering"/> (ABI 2,
    /// only with trims) comes between <see cref="Connection"/> and <see cref="Relaxation"/>.</remarks>
    public enum Stage : uint
    {
        Parameterization = 0, InitialGrid = 1, NodeAdjustment = 2, Connection = 3, Relaxation = 4, Quality = 5,
        Filtering = 6, Planarity = 7,
    }

    /// <summary>Cell patterns (SG_PATTERN_M1..M4).</summary>
    public enum Pattern : uint { M1 = 1, M2 = 2, M3 = 3, M4 = 4 }

    public enum Phase : uint { Auto = 0, Rising = 1, Falling = 2 }

    public enum LinePair : uint { Auto = 0, First = 1, Second = 2 }

    public enum SizeMode : uint { Counts = 0, EdgeLength = 1 }

    public enum InitialLines : uint { Straight = 0, Blended = 1 }

    /// <summary>The built-in example surfaces (SG_EXAMPLE_*). SunValley is a ring (ABI 2): its
    /// <see cref="ExampleInfo.Corners"/> are all -1.</summary>
    public enum Example : uint
    {
        Patch = 0, Waist = 1, SunValley = 2, SevenSided = 3, ThreeSided = 4,
        /// <summary>The examples below carry their own defaults and trims (see <see cref="Examples"/>); a
        /// trimmed one's surface is its untrimmed base.</summary>
        Saddle = 5, Taper = 6, PatchHole = 7, PatchOutline = 8, SunValleyTrimmed = 9,
    }

    /// <summary>What the surface is gridded as (SG_TOPOLOGY_*, ABI 2). Auto: two boundary loops are a
    /// ring, one loop with three corners is three-sided, else a patch.</summary>
    /// <summary>Relaxation solver (SG_SOLVER_*): Multilevel, nonlinear multigrid on the node
    /// matrix (the default); Verlet, the paper's dynamic relaxation; Projective, a prefactored
    /// sparse solve per step (experimental).</summary>
    public enum Solver : uint { Verlet = 0, Projective = 1, Multilevel = 2 }

    public enum Topology : uint { Auto = 0, Patch = 1, Ring = 2, ThreeSided = 3 }

    /// <summary>What a grid result warns about (SG_WARNING_*, ABI 3); see <see cref="GridWarning"/>.
    /// A number this binding does not know keeps its value (a newer library).</summary>
    public enum WarningKind : uint { FoldedCells = 1, PoorCells = 2, OffSurface = 3, EdgeLength = 4, StepLimit = 5, CornerCap = 6, Planarity = 7 }

    /// <summary>What a trim loop does (SG_TRIM_*, ABI 2): a hole removes the grid inside it
    /// (paper 7.3), an outline keeps only the grid inside it (paper 7.4).</summary>
    public enum TrimKind : uint { Hole = 0, Outline = 1 }

    /// <summary>Thresholds of the grid filter (sg_filter_options, paper Eqs. 18-19): S_in / S_out of
    /// a cell against the trimmed region. The library checks the values (InvalidArgument).</summary>
    public sealed class FilterOptions
    {
        /// <summary>A quad with S_in / S_out at most this is removed (Eq. 18). Default 1/3.</summary>
        public double RemoveAtMost;
        /// <summary>A quad above this is kept whole; in between, its best corner triangle stays (Eq. 18). Default 3.</summary>
        public double KeepAbove;
        /// <summary>A triangle above this is kept (Eq. 19). Default 1.</summary>
        public double TriangleKeepAbove;
        /// <summary>Remove ears left on a created boundary. Default true.</summary>
        public bool RemoveEars;
        /// <summary>An ear whose own ratio is at least this stays. Default infinity (all go).</summary>
        public double EarKeepAbove;
        /// <summary>Cut convex two-triangle corners of the created boundary. Default true.</summary>
        public bool CutCorners;

        /// <summary>The library's defaults (sg_filter_options_default).</summary>
        public static FilterOptions Default()
        {
            Library.EnsureLoaded();
            return new FilterOptions(NativeMethods.sg_filter_options_default());
        }

        internal FilterOptions(SgFilterOptions o)
        {
            RemoveAtMost = o.remove_at_most; KeepAbove = o.keep_above; TriangleKeepAbove = o.triangle_keep_above;
            RemoveEars = o.remove_ears != 0; EarKeepAbove = o.ear_keep_above; CutCorners = o.cut_corners != 0;
        }

        internal SgFilterOptions ToNative()
        {
            return new SgFilterOptions
            {
                remove_at_most = RemoveAtMost, keep_above = KeepAbove, triangle_keep_above = TriangleKeepAbove,
                remove_ears = RelaxOptions.B(RemoveEars), ear_keep_above = EarKeepAbove, cut_corners = RelaxOptions.B(CutCorners),
            };
        }
    }

    /// <summary>Spring coefficients (paper section 4.3), N/m; drag kg/s. See sg_spring_coefficients.</summary>
    public sealed class SpringCoefficients
    {
        public double Kg, Kf, Kv, Ks, Kc, Kp, Drag, Fg, KFair;

        internal SpringCoefficients(SgSpringCoefficients c)
        {
            Kg = c.k_g; Kf = c.k_f; Kv = c.k_v; Ks = c.k_s; Kc = c.k_c; Kp = c.k_p; Drag = c.drag; Fg = c.f_g; KFair = c.k_fair;
        }

        internal SgSpringCoefficients ToNative()
        {
            return new SgSpringCoefficients { k_g = Kg, k_f = Kf, k_v = Kv, k_s = Ks, k_c = Kc, k_p = Kp, drag = Drag, f_g = Fg, k_fair = KFair };
        }
    }

    /// <summary>Options of one relaxation run (sg_relax_options).</summary>
    public sealed class RelaxOptions
    {
        public SpringCoefficients Coefficients;
        public bool StrictSurface, StrictCurves, StrictPoints;
        /// <summary>Step limit: a guard only, runs stop on their residual.</summary>
        public long MaxIterations;
        public double Tolerance;
        /// <summary>Particle mass, kg; 0 = automatic.</summary>
        public double Mass;
        /// <summary>Time step, s; 0 = automatic.</summary>
        public double TimeStep;
        /// <summary>The solver; an undefined value gives InvalidArgument from the library.</summary>
        public Solver Solver;

        /// <summary>The library's defaults (sg_relax_options_default).</summary>
        public static RelaxOptions Default()
        {
            Library.EnsureLoaded();
            return new RelaxOptions(NativeMethods.sg_relax_options_default());
        }

        internal RelaxOptions(SgRelaxOptions o)
        {
            Coefficients = new SpringCoefficients(o.coefficients);
            StrictSurface = o.strict.surface != 0; StrictCurves = o.strict.curves != 0; StrictPoints = o.strict.points != 0;
            MaxIterations = (long)o.max_iterations.ToUInt64();
            Tolerance = o.tolerance; Mass = o.mass; TimeStep = o.time_step;
            Solver = (Solver)o.solver;
        }

        internal SgRelaxOptions ToNative()
        {
            if (Coefficients == null) throw new ArgumentNullException("Coefficients");
            if (MaxIterations < 0) throw new ArgumentOutOfRangeException("MaxIterations", "must not be negative");
            return new SgRelaxOptions
            {
                coefficients = Coefficients.ToNative(),
                strict = new SgStrictness { surface = B(StrictSurface), curves = B(StrictCurves), points = B(StrictPoints) },
                max_iterations = (UIntPtr)(ulong)MaxIterations,
                tolerance = Tolerance, mass = Mass, time_step = TimeStep,
                solver = (uint)Solver,
            };
        }

        internal static byte B(bool b) { return b ? (byte)1 : (byte)0; }
    }

    /// <summary>Options of the whole pipeline (sg_generate_options). Range checks are the library's:
    /// a bad value gives a <see cref="SpringGridException"/> with status InvalidArgument.</summary>
    public sealed class GenerateOptions
    {
        public SizeMode Size;
        /// <summary>Interior lines, 1..5000 (with SizeMode.Counts).</summary>
        public long N;
        /// <summary>Interior polylines, 1..5000 (with SizeMode.Counts).</summary>
        public long M;
        /// <summary>Target mean edge length, model units (with SizeMode.EdgeLength).</summary>
        public double EdgeLength;
        /// <summary>Four boundary vertex indices, or null to detect the corners.</summary>
        public int[] Corners;
        public LinePair LinePair;
        public Pattern Pattern;
        public Phase Phase;
        /// <summary>Sampling factor rho of Eq. (14), in (0, 0.2).</summary>
        public double Rho;
        public InitialLines Lines;
        /// <summary>Grid size control (paper section 6).</summary>
        public bool SizeControl;
        /// <summary>Two pinned LSCM vertices, or null for automatic pins.</summary>
        public int[] LscmPins;
        public RelaxOptions NodeAdjustment;
        public RelaxOptions Relaxation;
        /// <summary>Patch, ring or from the number of boundary loops (the default). ABI 2.</summary>
        public Topology Topology;
        /// <summary>Factor on k_g for rings, finite and non-negative (default 0.05): a weak
        /// uniform-length pull that lets the cells grade with the ring's circumference. ABI 2.</summary>
        public double RingGridEdge;
        /// <summary>Filtering against the trims of <see cref="GridInputs"/>. ABI 2.</summary>
        public FilterOptions Filter;
        /// <summary>Boundary curves per side (four counts, paper 7.2), or null to use
        /// <see cref="Corners"/>; replaces the corners when set. ABI 2.</summary>
        public int[] SideCounts;
        /// <summary>The curve vertex that is corner 0 when <see cref="SideCounts"/> is set.</summary>
        public int FirstCurve;
        /// <summary>The most nodes a request may give (default a million); a larger request is
        /// refused before anything is allocated, naming its estimate. ABI 3.</summary>
        public long MaxNodes;
        /// <summary>Planar quads (M1, M2; issue 15): after the relaxation the quads are made
        /// planar to this tolerance (diagonal distance over mean diagonal; 0.001 is 0.1 %).
        /// 0 (the default): off. Refused for M3 and M4.</summary>
        public double Planar;
        /// <summary>Uniform member lengths (issue 15): one lattice of equal cells over a
        /// conformal map of the surface, cut by its boundary, instead of a node matrix tiled
        /// from its sides (every interior node regular). False (the default): off. With it on,
        /// LinePair, Phase, Lines, Rho, SizeControl and Planar must keep their defaults (else
        /// InvalidArgument, naming them). The cone it was laid on is
        /// <see cref="GenerateReport.UniformTurn"/> and <see cref="GenerateReport.UniformBeta"/>. ABI 5.</summary>
        public bool Uniform;

        /// <summary>The library's defaults (sg_generate_options_default).</summary>
        public static GenerateOptions Default()
        {
            Library.EnsureLoaded();
            return new GenerateOptions(NativeMethods.sg_generate_options_default());
        }

        internal GenerateOptions(SgGenerateOptions o)
        {
            Size = (SizeMode)o.size;
            N = (long)o.n.ToUInt64(); M = (long)o.m.ToUInt64();
            EdgeLength = o.edge_length;
            Corners = o.corners.given != 0 ? new[] { (int)o.corners.v0, (int)o.corners.v1, (int)o.corners.v2, (int)o.corners.v3 } : null;
            LinePair = (LinePair)o.line_pair; Pattern = (Pattern)o.pattern; Phase = (Phase)o.phase;
            Rho = o.rho; Lines = (InitialLines)o.lines; SizeControl = o.size_control != 0;
            LscmPins = o.lscm.pins_given != 0 ? new[] { (int)o.lscm.pin0, (int)o.lscm.pin1 } : null;
            NodeAdjustment = new RelaxOptions(o.node_adjustment);
            Relaxation = new RelaxOptions(o.relaxation);
            Topology = (Topology)o.topology;
            RingGridEdge = o.ring_grid_edge;
            Filter = new FilterOptions(o.filter);
            bool grouped = o.sides.c0 != 0 || o.sides.c1 != 0 || o.sides.c2 != 0 || o.sides.c3 != 0;
            SideCounts = grouped ? new[] { (int)o.sides.c0, (int)o.sides.c1, (int)o.sides.c2, (int)o.sides.c3 } : null;
            FirstCurve = (int)o.sides.first;
            MaxNodes = (long)o.max_nodes.ToUInt64();
            Planar = o.planar;
            Uniform = o.uniform != 0;
        }

        internal SgGenerateOptions ToNative()
        {
            if (N < 0) throw new ArgumentOutOfRangeException("N", "must not be negative");
            if (M < 0) throw new ArgumentOutOfRangeException("M", "must not be negative");
            if (NodeAdjustment == null) throw new ArgumentNullException("NodeAdjustment");
            if (Relaxation == null) throw new ArgumentNullException("Relaxation");
            if (Filter == null) throw new ArgumentNullException("Filter");
            if (SideCounts != null && SideCounts.Length != 4)
                throw new ArgumentException("SideCounts needs four counts, one per side", "SideCounts");
            if (SideCounts != null && Array.Exists(SideCounts, c => c < 1))
                throw new ArgumentOutOfRangeException("SideCounts", "each side needs at least one curve");
            if (FirstCurve < 0) throw new ArgumentOutOfRangeException("FirstCurve", "must not be negative");
            if (MaxNodes < 1) throw new ArgumentOutOfRangeException("MaxNodes", "must be at least 1");
            return new SgGenerateOptions
            {
                size = (uint)Size,
                n = (UIntPtr)(ulong)N,
                m = (UIntPtr)(ulong)M,
                edge_length = EdgeLength,
                corners = Surface.NativeCorners(Corners),
                line_pair = (uint)LinePair, pattern = (uint)Pattern, phase = (uint)Phase,
                rho = Rho, lines = (uint)Lines, size_control = RelaxOptions.B(SizeControl),
                lscm = Lscm.NativeOptions(LscmPins),
                node_adjustment = NodeAdjustment.ToNative(),
                relaxation = Relaxation.ToNative(),
                topology = (uint)Topology,
                ring_grid_edge = RingGridEdge,
                filter = Filter.ToNative(),
                sides = SideCounts == null
                    ? new SgSideGrouping { first = (uint)FirstCurve }
                    : new SgSideGrouping
                    {
                        c0 = (uint)SideCounts[0], c1 = (uint)SideCounts[1],
                        c2 = (uint)SideCounts[2], c3 = (uint)SideCounts[3], first = (uint)FirstCurve,
                    },
                max_nodes = (UIntPtr)(ulong)MaxNodes,
                planar = Planar,
                uniform = RelaxOptions.B(Uniform),
            };
        }
    }
}
