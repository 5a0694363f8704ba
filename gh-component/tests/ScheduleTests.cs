// Tests of the schedule binding (SpringGrid.Native.Schedule) under Mono: struct layouts against
// the C compiler's, hand-made grids worked out by hand, errors, and a generated grid against its
// quality summary. Run by tests/run.sh; prints "N passed, M failed".
using System;
using System.Collections.Generic;
using System.IO;
using System.Linq;
using System.Reflection;
using System.Runtime.InteropServices;
using SpringGrid.Native;

internal static class ScheduleTests
{
    private sealed class TestFailure : Exception { public TestFailure(string m) : base(m) { } }

    private static int Main()
    {
        int passed = 0, failed = 0;
        foreach (var t in typeof(ScheduleTests).GetMethods(BindingFlags.Static | BindingFlags.NonPublic)
                     .Where(m => m.Name.StartsWith("Test", StringComparison.Ordinal)).OrderBy(m => m.Name, StringComparer.Ordinal))
        {
            try { t.Invoke(null, null); passed++; Console.WriteLine("ok   " + t.Name); }
            catch (TargetInvocationException e) { failed++; Console.WriteLine("FAIL " + t.Name + ": " + e.InnerException); }
        }
        Console.WriteLine("ScheduleTests: " + passed + " passed, " + failed + " failed");
        return failed == 0 ? 0 : 1;
    }

    private static void True(bool c, string what) { if (!c) throw new TestFailure(what); }
    private static void Near(double want, double got, string what)
    {
        if (!(Math.Abs(want - got) <= 1e-12)) throw new TestFailure(what + ": want " + want.ToString("R") + ", got " + got.ToString("R"));
    }

    private static void Lattice(int rows, int cols, double dy, out double[] nodes, out int[] cells)
    {
        nodes = new double[3 * rows * cols];
        for (int i = 0; i < rows * cols; i++) { nodes[3 * i] = i % cols; nodes[3 * i + 1] = (i / cols) * dy; }
        var c = new List<int>();
        for (int r = 0; r + 1 < rows; r++)
            for (int k = 0; k + 1 < cols; k++) { int a = r * cols + k; c.AddRange(new[] { a, a + 1, a + cols + 1, a + cols }); }
        cells = c.ToArray();
    }

    private static void TestLayoutsMatchHeader()
    {
        var path = Environment.GetEnvironmentVariable("SPRINGGRID_SCHEDULE_LAYOUT");
        True(!string.IsNullOrEmpty(path), "SPRINGGRID_SCHEDULE_LAYOUT not set (run tests/run.sh)");
        var types = new Dictionary<string, Type> { { "sg_schedule_options", typeof(SgScheduleOptions) }, { "sg_schedule_summary", typeof(SgScheduleSummary) } };
        int lines = 0;
        foreach (var line in File.ReadAllLines(path))
        {
            var p = line.Split(' ');
            long want = long.Parse(p[2]);
            long got = p[1] == "-" ? Marshal.SizeOf(types[p[0]]) : Marshal.OffsetOf(types[p[0]], p[1]).ToInt64();
            True(want == got, p[0] + " " + p[1] + ": C " + want + ", C# " + got);
            lines++;
        }
        True(lines == 20, "layout lines: " + lines);
    }

    private static void TestDefaultsAreTheLibrarys()
    {
        var d = ScheduleOptions.Default();
        var fresh = new ScheduleOptions();
        True(d.LengthBins == fresh.LengthBins && d.AngleBins == fresh.AngleBins, "new ScheduleOptions() has the library's bins");
        True(fresh.Tolerances.SequenceEqual(new[] { 0.001, 0.005 }), "tolerances 1 mm and 5 mm");
    }

    private static void TestUnitSquareGrid()
    {
        double[] nodes; int[] cells;
        Lattice(3, 3, 1.0, out nodes, out cells);
        var s = Schedule.Compute(nodes, cells);
        True(s.MemberCount == 12 && s.Summary.MemberCount == 12, "12 members");
        True(s.MemberLengths.All(l => l == 1.0) && s.Summary.LengthCv == 0.0, "unit members");
        True(s.DistinctLengths.SequenceEqual(new long[] { 1, 1 }), "one length");
        True(s.NodeValence.SequenceEqual(new[] { 2, 3, 2, 3, 4, 3, 2, 3, 2 }), "valences");
        True(s.NodeMinAngle.All(a => a == 90.0), "right angles");
        True(s.AngleHistogram[18] == 16 && s.AngleHistogram.Sum() == 16, "angles in [90, 95)");
        True(s.CellArea.All(a => a == 1.0) && s.Summary.AreaTotal == 4.0, "unit cells");
        True(s.CellPlanarity.All(p => p == 0.0), "planar");
        True(s.LengthHistogram.Sum() == 12, "histogram sums to the member count");
        True(s.Members[0] == 0 && s.Members[1] == 1 && s.Members[2] == 0 && s.Members[3] == 3, "sorted members");
    }

    private static void TestRectanglesAtThreeTolerances()
    {
        double[] nodes; int[] cells;
        Lattice(2, 3, 1.003, out nodes, out cells);
        var s = Schedule.Compute(nodes, cells, new ScheduleOptions { Tolerances = new[] { 0.0, 0.001, 0.005 }, LengthBins = 3 });
        True(s.DistinctLengths.SequenceEqual(new long[] { 2, 2, 1 }), "distinct " + string.Join(",", s.DistinctLengths));
        True(s.LengthHistogram.SequenceEqual(new long[] { 4, 0, 3 }), "histogram");
        True(s.MemberGroups[1][0] == 0 && s.MemberGroups[1][1] == 1 && s.MemberGroups[2].All(g => g == 0), "groups");
    }

    private static void TestRegularTriangleAndSkewQuad()
    {
        double h = Math.Sqrt(3.0);
        var t = Schedule.Compute(new[] { 0, 0, 0, 2, 0, 0, 1, h, 0.0 }, new[] { 0, 1, 2, -1 });
        Near(2.0, t.Summary.LengthMean, "side");
        Near(60.0, t.Summary.AngleMin, "min angle"); Near(60.0, t.Summary.AngleMax, "max angle");
        Near(h, t.Summary.AreaTotal, "area");
        True(double.IsNaN(t.CellPlanarity[0]) && t.Summary.PlanarityCount == 0, "a triangle has no planarity");

        var q = Schedule.Compute(new[] { 0, 0, 0, 1, 0, 0, 1, 1, 1, 0, 1, 0.0 }, new[] { 0, 1, 2, 3 });
        Near((1 / Math.Sqrt(6)) / ((Math.Sqrt(3) + Math.Sqrt(2)) / 2), q.CellPlanarity[0], "planarity");
        Near(Math.Sqrt(6) / 2, q.CellArea[0], "skew area");
        Near(60.0, q.NodeMinAngle[2], "corner at C"); Near(90.0, q.NodeMinAngle[0], "corner at A");
    }

    private static void TestBadInputThrows()
    {
        double[] nodes; int[] cells;
        Lattice(2, 2, 1.0, out nodes, out cells);
        foreach (var o in new[] {
            new ScheduleOptions { Tolerances = new[] { -1.0 } }, new ScheduleOptions { Tolerances = new[] { double.NaN } },
            new ScheduleOptions { LengthBins = 0 }, new ScheduleOptions { AngleBins = 0 } })
        {
            try { Schedule.Compute(nodes, cells, o); throw new TestFailure("no exception"); }
            catch (SpringGridException e) { True(e.Status == Status.InvalidArgument && e.Message.Length > 0, e.Message); }
        }
        try { Schedule.Compute(nodes, cells, new ScheduleOptions { AngleBins = -1 }); throw new TestFailure("negative bins"); }
        catch (ArgumentOutOfRangeException) { }
        True(Schedule.Compute(nodes, cells, new ScheduleOptions { Tolerances = new double[0] }).DistinctLengths.Length == 0, "no tolerances");
    }

    private static void TestGeneratedGridMatchesItsQuality()
    {
        using (var surface = Surface.FromExample(Example.Patch, 30, 20))
        {
            var o = GenerateOptions.Default();
            o.Size = SizeMode.EdgeLength; o.EdgeLength = 4.0;
            var r = GridGenerator.Generate(surface, o);
            var s = Schedule.Compute(r);
            True(s.Summary.MemberCount == r.Summary.EdgeCount, "members = edges");
            True(Math.Abs(s.Summary.LengthMean - r.Summary.EdgeLengthMean) <= 1e-12 * r.Summary.EdgeLengthMean, "mean length");
            True(s.DistinctLengths[1] <= s.DistinctLengths[0], "distinct falls with the tolerance");
            True(s.LengthHistogram.Sum() == s.Summary.MemberCount, "histogram sum");
            True(s.NodeValence.Sum() == 2 * s.MemberCount, "every member has two ends");
            Console.WriteLine("patch, edge 4 m: " + s.MemberCount + " members, distinct " + s.DistinctLengths[0] + " at 1 mm, "
                + s.DistinctLengths[1] + " at 5 mm");
        }
    }
}
