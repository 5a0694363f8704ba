// The member and node schedule of a grid (sg_grid_new + sg_schedule_new): what a fabricator prices.
using System;

namespace SpringGrid.Native
{
    /// <summary>Options of <see cref="Schedule.Compute(double[], int[], ScheduleOptions)"/>.</summary>
    public sealed class ScheduleOptions
    {
        /// <summary>Fabrication tolerances at which distinct member lengths are counted, model units,
        /// each finite and &gt;= 0. Default 0.001 and 0.005 (1 mm and 5 mm in metres).</summary>
        public double[] Tolerances = { 0.001, 0.005 };
        /// <summary>Equal bins of the member-length histogram over [min, max], at least 1. Default 20
        /// (the library's, checked by tests/ScheduleTests.cs).</summary>
        public long LengthBins = 20;
        /// <summary>Equal bins of the angle histogram over [0, 180] degrees, at least 1. Default 36.</summary>
        public long AngleBins = 36;

        /// <summary>The library's defaults (sg_schedule_options_default).</summary>
        public static ScheduleOptions Default()
        {
            Library.EnsureLoaded();
            var d = ScheduleNativeMethods.sg_schedule_options_default();
            return new ScheduleOptions { LengthBins = QualitySummary.L(d.length_bins), AngleBins = QualitySummary.L(d.angle_bins) };
        }
    }

    /// <summary>The schedule's numbers (sg_schedule_summary). Lengths and areas in model units,
    /// angles in degrees; statistics with no samples are NaN.</summary>
    public sealed class ScheduleSummary
    {
        public long MemberCount;
        public double LengthMin, LengthMean, LengthMax, LengthStd;
        /// <summary>Coefficient of variation of the member lengths, std / mean.</summary>
        public double LengthCv;
        public long LengthBins, ToleranceCount, NodeCount;
        public int ValenceMin, ValenceMax;
        public long AngleCount;
        public double AngleMin, AngleMean, AngleMax;
        public long AngleBins, CellCount;
        public double AreaTotal, AreaMin, AreaMean, AreaMax;
        public long PlanarityCount;
        /// <summary>Quad planarity: distance between the diagonals over their mean length.</summary>
        public double PlanarityMean, PlanarityMax;

        internal ScheduleSummary(SgScheduleSummary s)
        {
            MemberCount = QualitySummary.L(s.member_count);
            LengthMin = s.length_min; LengthMean = s.length_mean; LengthMax = s.length_max; LengthStd = s.length_std;
            LengthCv = s.length_cv;
            LengthBins = QualitySummary.L(s.length_bins); ToleranceCount = QualitySummary.L(s.tolerance_count);
            NodeCount = QualitySummary.L(s.node_count);
            ValenceMin = checked((int)s.valence_min); ValenceMax = checked((int)s.valence_max);
            AngleCount = QualitySummary.L(s.angle_count);
            AngleMin = s.angle_min; AngleMean = s.angle_mean; AngleMax = s.angle_max;
            AngleBins = QualitySummary.L(s.angle_bins); CellCount = QualitySummary.L(s.cell_count);
            AreaTotal = s.area_total; AreaMin = s.area_min; AreaMean = s.area_mean; AreaMax = s.area_max;
            PlanarityCount = QualitySummary.L(s.planarity_count);
            PlanarityMean = s.planarity_mean; PlanarityMax = s.planarity_max;
        }
    }

    /// <summary>A grid's schedule. Members are the grid's unique cell edges (a &lt; b, sorted), the
    /// order of every per-member array. "Distinct lengths at tolerance t": the sorted lengths grouped
    /// greedily, the shortest ungrouped member opening a group that takes every length up to its own
    /// plus t; the count never grows with t. The angles at a node are its cells' corner angles.</summary>
    public sealed class Schedule
    {
        public ScheduleSummary Summary;
        /// <summary>Members, 2 node indices each.</summary>
        public int[] Members;
        public double[] MemberLengths;
        /// <summary>Member counts in equal bins over [LengthMin, LengthMax].</summary>
        public long[] LengthHistogram;
        public double[] Tolerances;
        /// <summary>Distinct member lengths at each of <see cref="Tolerances"/>.</summary>
        public long[] DistinctLengths;
        /// <summary>MemberGroups[k][m]: the length group of member m at tolerance k (0 the shortest).</summary>
        public int[][] MemberGroups;
        public int[] NodeValence;
        /// <summary>Smallest angle at each node, degrees; NaN for a node no cell uses.</summary>
        public double[] NodeMinAngle;
        /// <summary>Angle counts in equal bins over [0, 180] degrees.</summary>
        public long[] AngleHistogram;
        public double[] CellArea;
        /// <summary>Planarity of each cell; NaN for a triangle.</summary>
        public double[] CellPlanarity;

        public int MemberCount { get { return Members.Length / 2; } }

        /// <summary>The schedule of the grid of <paramref name="nodes"/> (3 doubles per node) and
        /// <paramref name="cells"/> (4 indices per cell, -1 as the 4th entry of a triangle); null
        /// options for the defaults. Throws <see cref="SpringGridException"/> for bad input.</summary>
        public static Schedule Compute(double[] nodes, int[] cells, ScheduleOptions options = null)
        {
            if (options == null) options = ScheduleOptions.Default();
            if (options.LengthBins < 0 || options.AngleBins < 0)
                throw new ArgumentOutOfRangeException("options", "bin counts must be at least 1");
            var tolerances = options.Tolerances ?? new double[0];
            using (var g = Grid.Create(nodes, cells, null))
            {
                var o = new SgScheduleOptions { length_bins = (UIntPtr)(ulong)options.LengthBins, angle_bins = (UIntPtr)(ulong)options.AngleBins };
                ScheduleHandle h;
                var status = ScheduleNativeMethods.sg_schedule_new(g, ref o, tolerances, (UIntPtr)tolerances.Length, out h);
                using (h)
                {
                    Interop.Check(status, "sg_schedule_new");
                    SgScheduleSummary s;
                    Interop.Check(ScheduleNativeMethods.sg_schedule_get_summary(h, out s), "sg_schedule_get_summary");
                    var r = new Schedule { Summary = new ScheduleSummary(s) };
                    r.Members = Interop.ToManaged(Interop.TwoCall<uint>((uint[] b, UIntPtr l, out UIntPtr n) => ScheduleNativeMethods.sg_schedule_members(h, b, l, out n), "sg_schedule_members"));
                    r.MemberLengths = Interop.TwoCall<double>((double[] b, UIntPtr l, out UIntPtr n) => ScheduleNativeMethods.sg_schedule_member_lengths(h, b, l, out n), "sg_schedule_member_lengths");
                    r.LengthHistogram = Longs(Interop.TwoCall<UIntPtr>((UIntPtr[] b, UIntPtr l, out UIntPtr n) => ScheduleNativeMethods.sg_schedule_length_histogram(h, b, l, out n), "sg_schedule_length_histogram"));
                    r.Tolerances = Interop.TwoCall<double>((double[] b, UIntPtr l, out UIntPtr n) => ScheduleNativeMethods.sg_schedule_tolerances(h, b, l, out n), "sg_schedule_tolerances");
                    r.DistinctLengths = Longs(Interop.TwoCall<UIntPtr>((UIntPtr[] b, UIntPtr l, out UIntPtr n) => ScheduleNativeMethods.sg_schedule_distinct_lengths(h, b, l, out n), "sg_schedule_distinct_lengths"));
                    r.MemberGroups = new int[r.Tolerances.Length][];
                    for (int k = 0; k < r.Tolerances.Length; k++)
                    {
                        var index = (UIntPtr)k;
                        r.MemberGroups[k] = Interop.ToManaged(Interop.TwoCall<uint>((uint[] b, UIntPtr l, out UIntPtr n) => ScheduleNativeMethods.sg_schedule_member_groups(h, index, b, l, out n), "sg_schedule_member_groups"));
                    }
                    r.NodeValence = Interop.ToManaged(Interop.TwoCall<uint>((uint[] b, UIntPtr l, out UIntPtr n) => ScheduleNativeMethods.sg_schedule_node_valence(h, b, l, out n), "sg_schedule_node_valence"));
                    r.NodeMinAngle = Interop.TwoCall<double>((double[] b, UIntPtr l, out UIntPtr n) => ScheduleNativeMethods.sg_schedule_node_min_angle(h, b, l, out n), "sg_schedule_node_min_angle");
                    r.AngleHistogram = Longs(Interop.TwoCall<UIntPtr>((UIntPtr[] b, UIntPtr l, out UIntPtr n) => ScheduleNativeMethods.sg_schedule_angle_histogram(h, b, l, out n), "sg_schedule_angle_histogram"));
                    r.CellArea = Interop.TwoCall<double>((double[] b, UIntPtr l, out UIntPtr n) => ScheduleNativeMethods.sg_schedule_cell_area(h, b, l, out n), "sg_schedule_cell_area");
                    r.CellPlanarity = Interop.TwoCall<double>((double[] b, UIntPtr l, out UIntPtr n) => ScheduleNativeMethods.sg_schedule_cell_planarity(h, b, l, out n), "sg_schedule_cell_planarity");
                    return r;
                }
            }
        }

        /// <summary>The schedule of a generated grid.</summary>
        public static Schedule Compute(GridResult result, ScheduleOptions options = null)
        {
            if (result == null) throw new ArgumentNullException("result");
            return Compute(result.Nodes, result.Cells, options);
        }

        private static long[] Longs(UIntPtr[] v)
        {
            var r = new long[v.Length];
            for (int i = 0; i < v.Length; i++) r[i] = QualitySummary.L(v[i]);
            return r;
        }
    }
}
