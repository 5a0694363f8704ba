// Tests of the plugin's RhinoCommon-free logic (SpringGrid.Grasshopper/Core/*.cs), compiled with
// those sources and SpringGrid.Native.dll under Mono: the same self-contained runner as
// BindingTests.cs (every static Test* method runs; last line "N passed, M failed").
// Environment (set by tests/run.sh):
//   SPRINGGRID_REPO   the repository root (manifest.yml, Cargo.toml, csproj files, icons)
using System;
using System.Collections.Generic;
using System.IO;
using System.Linq;
using System.Reflection;
using SpringGrid.Grasshopper.Core;
using SpringGrid.Native;

internal sealed class CoreTestFailure : Exception
{
    public CoreTestFailure(string message) : base(message) { }
}

internal static class CoreTests
{
    private static int Main()
    {
        int passed = 0, failed = 0;
        var tests = typeof(CoreTests).GetMethods(BindingFlags.Static | BindingFlags.NonPublic | BindingFlags.Public)
            .Where(m => m.Name.StartsWith("Test", StringComparison.Ordinal) && m.GetParameters().Length == 0)
            .OrderBy(m => m.Name, StringComparer.Ordinal).ToList();
        foreach (var t in tests)
        {
            try
            {
                t.Invoke(null, null);
                passed++;
                Console.WriteLine("ok   " + t.Name);
            }
            catch (TargetInvocationException e)
            {
                failed++;
                Console.WriteLine("FAIL " + t.Name + ": " + e.InnerException);
            }
        }
        Console.WriteLine(passed + " passed, " + failed + " failed");
        return failed == 0 ? 0 : 1;
    }

    // ---- built-in examples: the library's own defaults

    private static void TestExampleGridsTakeTheLibrarysDefaults()
    {
        var names = ExampleGrids.Names();
        Equal(Examples.Count, names.Length, "every example named");
        Equal(Example.SunValley, ExampleGrids.Parse(" SunValley "), "name as a panel gives it");
        var e = Throws<SpringGridException>(() => ExampleGrids.Parse("torus"), "unknown name");
        True(e.Message.Contains("three-sided"), "the message lists the names: " + e.Message);
        var own = ExampleGrids.Generate("saddle");
        var coarser = ExampleGrids.Generate("saddle", 2 * Examples.Options(Example.Saddle).EdgeLength);
        True(coarser.NodeCount < own.NodeCount, "a given edge length replaces the example's");
        // Every example's grid through the plugin's Core, for scripts/example_grids.py (run.sh).
        var dump = Environment.GetEnvironmentVariable("SPRINGGRID_EXAMPLE_DUMP");
        if (dump == null) return;
        // Then scripts/example_grids.py's VARIANTS: the Sun Valley's own defaults with uniform on.
        File.WriteAllLines(dump, names.Select(n => GridHash.Line(n, ExampleGrids.Generate(n)))
            .Concat(new[] { GridHash.Line("sunvalley+uniform", ExampleGrids.Generate("sunvalley", uniform: true)) }).ToArray());
    }

    // ---- assertions

    private static void True(bool cond, string what)
    {
        if (!cond) throw new CoreTestFailure(what);
    }

    private static void Equal<T>(T want, T got, string what)
    {
        if (!EqualityComparer<T>.Default.Equals(want, got)) throw new CoreTestFailure(what + ": expected " + want + ", got " + got);
    }

    private static void Near(double want, double got, double tol, string what)
    {
        if (!(Math.Abs(want - got) <= tol)) throw new CoreTestFailure(what + ": expected " + want.ToString("R") + ", got " + got.ToString("R"));
    }

    private static TEx Throws<TEx>(Action a, string what) where TEx : Exception
    {
        try
        {
            a();
        }
        catch (TEx e)
        {
            return e;
        }
        catch (Exception e)
        {
            throw new CoreTestFailure(what + ": expected " + typeof(TEx).Name + ", got " + e.GetType().Name + ": " + e.Message);
        }
        throw new CoreTestFailure(what + ": expected " + typeof(TEx).Name + ", nothing thrown");
    }

    private static bool Has(Findings f, Level level, string text)
    {
        return f.Messages.Any(m => m.Level == level && m.Text.Contains(text));
    }

    private static string Repo(string relative)
    {
        var root = Environment.GetEnvironmentVariable("SPRINGGRID_REPO");
        True(!string.IsNullOrEmpty(root), "SPRINGGRID_REPO not set (run tests/run.sh)");
        return Path.Combine(root, relative);
    }

    // ---- fixtures

    /// <summary>A w x h lattice of unit quads, counter-clockwise, nodes row by row.</summary>
    private static void QuadLattice(int w, int h, out double[] nodes, out int[] cells)
    {
        nodes = new double[3 * (w + 1) * (h + 1)];
        for (int j = 0; j <= h; j++)
            for (int i = 0; i <= w; i++)
            {
                int k = 3 * (j * (w + 1) + i);
                nodes[k] = i; nodes[k + 1] = j;
            }
        var c = new List<int>();
        for (int j = 0; j < h; j++)
            for (int i = 0; i < w; i++)
            {
                int a = j * (w + 1) + i;
                c.AddRange(new[] { a, a + 1, a + w + 2, a + w + 1 });
            }
        cells = c.ToArray();
    }

    /// <summary>Line triples normalized so a line and its reverse compare equal.</summary>
    private static HashSet<string> LineSet(int[] lines)
    {
        var r = new HashSet<string>();
        for (int i = 0; i < lines.Length; i += 3)
            r.Add(Math.Min(lines[i], lines[i + 2]) + "-" + lines[i + 1] + "-" + Math.Max(lines[i], lines[i + 2]));
        return r;
    }

    private static GridResult Generate(Pattern pattern, int n = 8, int m = 6)
    {
        using (var s = Surface.FromExample(Example.Patch, 24, 16))
        {
            var o = GenerateOptions.Default();
            o.N = n; o.M = m; o.Pattern = pattern;
            return GridGenerator.Generate(s, o);
        }
    }

    // ---- defaults and ranges

    private static void TestDefaultsEqualTheLibrarys()
    {
        var o = GenerateOptions.Default();
        Equal(o.N, (long)Rules.Lines.Default, "n");
        Equal(o.M, (long)Rules.Polylines.Default, "m");
        Equal(o.Pattern, (Pattern)Rules.Pattern.Default, "pattern");
        Equal(o.SizeControl, Rules.SizeControl, "size control");
        Equal(o.Topology, (Topology)Rules.Topology.Default, "topology");
        Equal(o.Uniform, Rules.Uniform, "uniform");
        var c = o.Relaxation.Coefficients;
        Equal(c.Kg, Rules.Kg.Default, "k_g"); Equal(c.Kf, Rules.Kf.Default, "k_f"); Equal(c.Kv, Rules.Kv.Default, "k_v");
        Equal(c.Drag, Rules.Drag.Default, "drag"); Equal(c.KFair, Rules.KFair.Default, "k_fair");
        Equal(o.Relaxation.MaxIterations, (long)Rules.RelaxationSteps.Default, "relaxation steps");
        var r = RelaxOptions.Default();
        Equal(r.Coefficients.Kg, Rules.Kg.Default, "relax k_g");
        Equal(r.MaxIterations, (long)Rules.RelaxationSteps.Default, "relax steps");
    }

    private static void TestRangesGiveErrorsAndRemarks()
    {
        var f = new Findings();
        True(Rules.Lines.Check(1, f) && Rules.Lines.Check(5000, f), "1 and 5000 lines");
        True(!Rules.Lines.Check(0, f) && !Rules.Lines.Check(5001, f), "0 and 5001 lines");
        True(Has(f, Level.Error, "Lines (n) must be from 1 to 5000, got 0"), string.Join("; ", f.Messages));
        Equal(2, f.Messages.Count, "two errors");

        foreach (var bad in new[] { 0.0, -1.0, double.NaN, double.PositiveInfinity })
        {
            var g = new Findings();
            True(!Rules.EdgeLength.Check(bad, g) && g.HasErrors, "edge length " + bad);
        }
        True(Rules.EdgeLength.Check(1e-3, new Findings()), "small positive edge length");

        var k = new Findings();
        True(Rules.Kg.Check(280, k) && k.Messages.Count == 0, "paper value is silent");
        True(Rules.Kg.Check(500, k) && !k.HasErrors && Has(k, Level.Remark, "outside the paper's range 260-300"), "500 is a remark");
        True(!Rules.Kg.Check(-1, k) && Has(k, Level.Error, "at least 0"), "negative is an error");
        True(Rules.KFair.Check(0, new Findings()), "k_fair 0 turns fairness off");

        var p = new Findings();
        True(!Rules.Pattern.Check(0, p) && !Rules.Pattern.Check(5, p) && Rules.Pattern.Check(1, p), "patterns 1-4");
        True(!Rules.RelaxationSteps.Check(0, p), "0 steps");
        True(!Rules.ColourBy.Check(2, p) && Rules.ColourBy.Check(1, p), "colour by 0/1");
        True(Rules.Topology.Check(0, p) && Rules.Topology.Check(3, p) && !Rules.Topology.Check(4, p) && !Rules.Topology.Check(-1, p), "topology 0-3");
    }

    private static void TestSpringGridInputsCheck()
    {
        var i = new SpringGridInputs();
        True(i.Check(false).Messages.Count == 0, "defaults are fine");
        i.EdgeLength = 2.5;
        var f = i.Check(countsGiven: true);
        True(!f.HasErrors && Has(f, Level.Remark, "n and m are ignored"), "edge length overrides counts");
        i.Relax.Drag = double.NaN;
        i.Pattern = 7;
        f = i.Check(false);
        True(Has(f, Level.Error, "Drag must be a finite number") && Has(f, Level.Error, "Pattern must be from 1 to 4"), string.Join("; ", f.Messages));
        i = new SpringGridInputs { Topology = 4 };
        True(Has(i.Check(false), Level.Error, "Topology must be from 0 to 3"), "topology 4");
        // Uniform lengths: fine alone, an Error with size control (the library refuses the pair).
        True(new SpringGridInputs { Uniform = true }.Check(false).Messages.Count == 0, "uniform alone is fine");
        f = new SpringGridInputs { Uniform = true, SizeControl = true }.Check(false);
        True(Has(f, Level.Error, "turn Size control off"), string.Join("; ", f.Messages));
    }

    private static void TestInputsDriveTheLibrary()
    {
        var i = new SpringGridInputs { N = 7, M = 5, Pattern = 1 };
        i.Relax.MaxIterations = 40;
        var o = GenerateOptions.Default();
        i.ApplyTo(o);
        Equal(SizeMode.Counts, o.Size, "counts");
        Equal(40L, o.Relaxation.MaxIterations, "steps");
        GridResult r;
        using (var s = Surface.FromExample(Example.Patch, 24, 16)) r = GridGenerator.Generate(s, o);
        Equal(7L, r.Report.N, "n reported"); Equal(5L, r.Report.M, "m reported");
        Equal(Pattern.M1, r.Report.Pattern, "pattern reported");
        True(r.Report.Relaxation.Iterations <= 40, "step limit honoured");
        for (int c = 0; c < r.CellCount; c++) True(r.Cells[4 * c + 3] >= 0, "M1 cell " + c + " is a quad");

        var e = new SpringGridInputs { EdgeLength = 6.0 };
        var eo = GenerateOptions.Default();
        e.ApplyTo(eo);
        Equal(SizeMode.EdgeLength, eo.Size, "edge length mode");
        using (var s = Surface.FromExample(Example.Patch, 24, 16)) r = GridGenerator.Generate(s, eo);
        Near(6.0, r.Summary.EdgeLengthMean, 1.5, "mean edge length near the target");

        // Topology: 2 grids the Sun Valley ring, 1 (patch) rejects it with the library's text.
        var ring = new SpringGridInputs { EdgeLength = 8.0, Topology = 2 };
        var ro = GenerateOptions.Default();
        ring.ApplyTo(ro);
        Equal(Topology.Ring, ro.Topology, "topology ring");
        using (var s = Surface.FromExample(Example.SunValley, 40, 10))
        {
            r = GridGenerator.Generate(s, ro);
            Equal(Topology.Ring, r.Report.Topology, "ring reported");
            ro.Topology = Topology.Patch;
            var m = RuntimeMessages.FromException(Throws<SpringGridException>(() => GridGenerator.Generate(s, ro), "ring as patch"));
            True(m.Level == Level.Error && m.Text.Contains("boundary loop") && m.Text.EndsWith("(SG_INVALID_GEOMETRY)"), m.Text);
        }

        // Uniform: the input reaches the library, which reports the cone (a patch's is flat).
        var u = new SpringGridInputs { EdgeLength = 6.0, Uniform = true };
        var uo = GenerateOptions.Default();
        u.ApplyTo(uo);
        True(uo.Uniform, "uniform applied");
        using (var s = Surface.FromExample(Example.Patch, 24, 16)) r = GridGenerator.Generate(s, uo);
        True(r.Report.UniformTurn == 0 && r.Report.UniformBeta == 1.0, "a patch's flat lattice: turn 0, beta 1");
    }

    private static void TestPins()
    {
        var f = new Findings();
        True(Pins.Check(null, 10, f) == null && Pins.Check(new int[0], 10, f) == null && !f.HasErrors, "no pins: automatic");
        var ok = Pins.Check(new[] { 3, 7 }, 10, f);
        True(ok != null && ok[0] == 3 && ok[1] == 7 && !f.HasErrors, "two pins");
        Pins.Check(new[] { 3 }, 10, f);
        True(Has(f, Level.Error, "exactly 2"), "one pin");
        var g = new Findings();
        Pins.Check(new[] { 3, 10 }, 10, g);
        True(Has(g, Level.Error, "not a vertex index"), "pin out of range");
        var h = new Findings();
        Pins.Check(new[] { 4, 4 }, 10, h);
        True(Has(h, Level.Error, "different"), "same pin twice");
        // The checked pins are what the library wants.
        using (var s = Surface.FromExample(Example.Patch, 6, 4))
        {
            var info = Surface.GetExampleInfo(Example.Patch, 6, 4);
            var pins = Pins.Check(new[] { info.Corners[0], info.Corners[1] }, s.VertexCount, new Findings());
            var uv = Lscm.Flatten(s, pins);
            Near(0, uv[2 * pins[0]], 1e-9, "first pin at u = 0");
            Near(0, uv[2 * pins[1] + 1], 1e-9, "second pin at v = 0");
        }
    }

    // ---- status to runtime message

    private static void TestStatusBecomesARuntimeMessage()
    {
        var cancelled = RuntimeMessages.FromException(new SpringGridException("sg_generate", Status.Cancelled, "SG_CANCELLED", "cancelled by the callback"));
        Equal(Level.Warning, cancelled.Level, "cancelled level");
        Equal("cancelled", cancelled.Text, "cancelled text");
        var input = RuntimeMessages.FromException(new SpringGridException("sg_surface_new", Status.InvalidGeometry, "SG_INVALID_GEOMETRY", "vertex 3 is NaN"));
        Equal(Level.Error, input.Level, "input level");
        Equal("vertex 3 is NaN (SG_INVALID_GEOMETRY)", input.Text, "input text");
        var failed = RuntimeMessages.FromException(new SpringGridException("sg_relax", Status.Failed, "SG_FAILED", "diverged"));
        True(failed.Level == Level.Error && failed.Text.StartsWith("the computation failed: diverged"), failed.Text);
        var panic = RuntimeMessages.FromException(new SpringGridException("sg_lscm", Status.Panic, "SG_PANIC", "index out of bounds"));
        True(panic.Text.Contains("please report") && panic.Text.Contains("sg_lscm") && panic.Text.Contains("index out of bounds"), panic.Text);
        var abi = RuntimeMessages.FromException(new InvalidOperationException("libspringgrid has ABI version 1 but SpringGrid.Native was built for ABI version 2"));
        True(abi.Level == Level.Error && abi.Text.StartsWith("libspringgrid has ABI version 1"), abi.Text);
        var arg = RuntimeMessages.FromException(new ArgumentException("cells needs 4 indices per cell"));
        True(arg.Level == Level.Error && arg.Text.StartsWith("invalid input: cells needs"), arg.Text);
        Throws<ArgumentNullException>(() => RuntimeMessages.FromException(null), "null");
    }

    private static void TestGridWarningsBecomeRuntimeWarnings()
    {
        var made = new GridResult
        {
            Warnings = new[]
            {
                new GridWarning(WarningKind.FoldedCells, "folded-cells", "3 cells are folded"),
                new GridWarning((WarningKind)42, "unknown", "something new"),
            },
        };
        var ms = RuntimeMessages.FromResult(made);
        Equal(2, ms.Count, "one message per warning");
        True(ms.All(m => m.Level == Level.Warning), string.Join("; ", ms));
        Equal("3 cells are folded", ms[0].Text, "first text");
        Equal("something new", ms[1].Text, "unknown kind kept");
        Equal(0, RuntimeMessages.FromResult(new GridResult()).Count, "no warnings, no report");
        Throws<ArgumentNullException>(() => RuntimeMessages.FromResult(null), "null");

        using (var s = Surface.FromExample(Example.Patch, 30, 20))
        {
            var o = GenerateOptions.Default();
            o.Size = SizeMode.EdgeLength;
            o.EdgeLength = 3.0;
            var clean = GridGenerator.Generate(s, o);
            True(!RuntimeMessages.FromResult(clean).Any(m => m.Level != Level.Remark), "clean grid: " + string.Join("; ", RuntimeMessages.FromResult(clean)));

            o.EdgeLength = 1e9;
            var far = GridGenerator.Generate(s, o);
            var edge = far.Warnings.Single(w => w.Code == WarningKind.EdgeLength);
            True(RuntimeMessages.FromResult(far).Any(m => m.Level == Level.Warning && m.Text == edge.Message), "edge-length warning shown");

            o.EdgeLength = 3.0;
            o.Relaxation.MaxIterations = 2;
            var cut = GridGenerator.Generate(s, o);
            True(!cut.Report.Relaxation.Converged, "2 steps do not converge");
            var shown = RuntimeMessages.FromResult(cut);
            bool limit = cut.Warnings.Any(w => w.Code == WarningKind.StepLimit);
            Equal(limit ? 0 : 1, shown.Count(m => m.Level == Level.Remark && m.Text == RuntimeMessages.NotConverged), "not-converged Remark only without a StepLimit warning");
            Equal(cut.Warnings.Count, shown.Count(m => m.Level == Level.Warning), "every warning shown");
        }
    }

    private static void TestRealFailuresBecomeRuntimeMessages()
    {
        using (var s = Surface.FromExample(Example.Patch, 12, 8))
        {
            var e = Throws<SpringGridException>(() => GridGenerator.Generate(s, null, (st, it, res) => false), "cancel");
            var m = RuntimeMessages.FromException(e);
            True(m.Level == Level.Warning && m.Text == RuntimeMessages.Cancelled, m.ToString());
            var o = GenerateOptions.Default();
            o.N = 0;
            m = RuntimeMessages.FromException(Throws<SpringGridException>(() => GridGenerator.Generate(s, o), "n = 0"));
            True(m.Level == Level.Error && m.Text.EndsWith("(SG_INVALID_ARGUMENT)") && m.Text.Length > 30, m.Text);
        }
        var nan = new double[] { 0, 0, 0, 1, 0, 0, double.NaN, 1, 0 };
        var g = RuntimeMessages.FromException(Throws<SpringGridException>(() => Surface.FromMesh(nan, new[] { 0, 1, 2 }), "NaN"));
        True(g.Text.Contains("NaN") && g.Text.EndsWith("(SG_INVALID_GEOMETRY)"), g.Text);
    }

    // ---- false colour

    private static void TestRampEndsAndStops()
    {
        Equal(unchecked((int)0xFFD7191C), FalseColour.Ramp(0), "bad end is red");
        Equal(unchecked((int)0xFF2C7BB6), FalseColour.Ramp(1), "good end is blue");
        Equal(unchecked((int)0xFFFFFFBF), FalseColour.Ramp(0.5), "middle stop");
        Equal(FalseColour.Ramp(0), FalseColour.Ramp(-3), "clamped below");
        Equal(FalseColour.Ramp(1), FalseColour.Ramp(7), "clamped above");
        Equal(FalseColour.NoValue, FalseColour.Ramp(double.NaN), "NaN is grey");
        // Halfway between the first two stops (D7191C, FDAE61): (234, 100, 63) after rounding.
        Equal(unchecked((int)0xFFEA643F), FalseColour.Ramp(0.125), "halfway between stops");
    }

    private static void TestPositionDirections()
    {
        Near(1, FalseColour.Position(1.0, 0.5, 1.0, ColourBy.Q), 0, "best q is good");
        Near(0, FalseColour.Position(0.5, 0.5, 1.0, ColourBy.Q), 0, "worst q is bad");
        Near(1, FalseColour.Position(2.0, 2.0, 10.0, ColourBy.Delta), 0, "smallest delta is good");
        Near(0.25, FalseColour.Position(8.0, 2.0, 10.0, ColourBy.Delta), 1e-15, "delta reversed");
        Near(1, FalseColour.Position(3.0, 3.0, 3.0, ColourBy.Delta), 0, "empty range is good");
        True(double.IsNaN(FalseColour.Position(double.NaN, 0, 1, ColourBy.Q)), "NaN stays NaN");
    }

    private static void TestFalseColourMeshByCellIsUnwelded()
    {
        // A quad 0-1-2-3 and a triangle 1-4-2 sharing the side 1-2.
        var nodes = new double[] { 0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 1, 0, 2, 0.5, 0 };
        var cells = new[] { 0, 1, 2, 3, 1, 4, 2, -1 };
        var m = FalseColour.Build(nodes, cells, new[] { 0.9, 0.5 }, ColourBy.Q);
        Equal(7, m.Vertices.Length / 3, "4 + 3 corners");
        Equal(7, m.Colours.Length, "one colour per corner");
        Equal(-1, m.Faces[7], "triangle padding kept");
        for (int j = 0; j < 3; j++)
        {
            int v = m.Faces[4 + j], n = cells[4 + j];
            for (int d = 0; d < 3; d++) Equal(nodes[3 * n + d], m.Vertices[3 * v + d], "triangle corner " + j + " position");
        }
        True(m.Colours.Take(4).All(c => c == FalseColour.Ramp(1)), "best cell blue");
        True(m.Colours.Skip(4).All(c => c == FalseColour.Ramp(0)), "worst cell red");
        var fixedRange = FalseColour.Build(nodes, cells, new[] { 0.9, 0.5 }, ColourBy.Q, 0.0, 1.0);
        Equal(FalseColour.Ramp(0.9), fixedRange.Colours[0], "given range");
        Throws<ArgumentException>(() => FalseColour.Build(nodes, cells, new[] { 0.9 }, ColourBy.Q), "one value for two cells");
        Throws<ArgumentException>(() => FalseColour.Build(nodes, cells, new[] { 0.9, 0.5 }, ColourBy.Q, 1.0, 0.0), "reversed range");
        Throws<ArgumentException>(() => FalseColour.Build(nodes, new[] { 0, 1, 9, 3 }, new[] { 0.9 }, ColourBy.Q), "node out of range");
    }

    private static void TestFalseColourMeshByVertex()
    {
        var nodes = new double[] { 0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 1, 0 };
        var cells = new[] { 0, 1, 2, 3 };
        var m = FalseColour.Build(nodes, cells, new[] { 2.0, double.NaN, 10.0, 6.0 }, ColourBy.Delta);
        True(m.Vertices.SequenceEqual(nodes) && m.Faces.SequenceEqual(cells), "welded: the grid itself");
        Equal(FalseColour.Ramp(1), m.Colours[0], "smallest delta blue");
        Equal(FalseColour.NoValue, m.Colours[1], "no delta grey");
        Equal(FalseColour.Ramp(0), m.Colours[2], "largest delta red");
        Equal(FalseColour.Ramp(0.5), m.Colours[3], "middle");
    }

    private static void TestFalseColourOfAGeneratedGrid()
    {
        var r = Generate(Pattern.M4);
        var m = FalseColour.Build(r.Nodes, r.Cells, r.CellQ, ColourBy.Q);
        int worst = Array.IndexOf(r.CellQ, r.CellQ.Min()), best = Array.IndexOf(r.CellQ, r.CellQ.Max());
        Equal(FalseColour.Ramp(0), m.Colours[m.Faces[4 * worst]], "worst cell red");
        Equal(FalseColour.Ramp(1), m.Colours[m.Faces[4 * best]], "best cell blue");
        var d = FalseColour.Build(r.Nodes, r.Cells, r.VertexDelta, ColourBy.Delta);
        int grey = d.Colours.Count(c => c == FalseColour.NoValue), nan = r.VertexDelta.Count(double.IsNaN);
        Equal(nan, grey, "grey exactly where delta is NaN");
    }

    // ---- edges and lines

    private static void TestEdgesOfHandMadeGrids()
    {
        double[] nodes;
        int[] cells;
        QuadLattice(2, 2, out nodes, out cells);
        var e = GridTopology.Edges(cells, 9);
        Equal(12, e.Length / 2, "2 x 2 lattice has 12 edges");
        True(e.SequenceEqual(new[] { 0, 1, 0, 3, 1, 2, 1, 4, 2, 5, 3, 4, 3, 6, 4, 5, 4, 7, 5, 8, 6, 7, 7, 8 }), string.Join(",", e));
        var mixed = GridTopology.Edges(new[] { 0, 1, 2, 3, 1, 4, 2, -1 }, 5);
        Equal(6, mixed.Length / 2, "quad + triangle sharing a side");
        Throws<ArgumentException>(() => GridTopology.Edges(new[] { 0, 1, 1, 2 }, 3), "repeated node");
        Throws<ArgumentException>(() => GridTopology.Edges(new[] { 0, 1, 2 }, 3), "not 4-wide");
        Throws<ArgumentException>(() => GridTopology.Edges(new[] { 0, -1, 2, 3 }, 4), "-1 before the 4th entry");
    }

    private static void TestEdgesMatchTheLibrarysCount()
    {
        foreach (var p in new[] { Pattern.M1, Pattern.M2, Pattern.M4 })
        {
            var r = Generate(p);
            var e = GridTopology.Edges(r.Cells, r.NodeCount);
            Equal(r.Summary.EdgeCount, (long)(e.Length / 2), p + " edge count");
            Equal(1L, r.NodeCount - e.Length / 2 + r.CellCount, p + " Euler characteristic of a disk");
        }
    }

    private static void TestLinesOfHandMadeLattices()
    {
        double[] nodes;
        int[] cells;
        QuadLattice(3, 3, out nodes, out cells);
        var lines = GridTopology.Lines(cells, 16);
        var want = new HashSet<string> { "4-5-6", "1-5-9", "5-6-7", "2-6-10", "8-9-10", "5-9-13", "9-10-11", "6-10-14" };
        True(want.SetEquals(LineSet(lines)), "3 x 3 lattice lines: " + string.Join(" ", LineSet(lines)));

        // A hexagon fan of 6 triangles around node 0: 3 lines through it, none through the rim.
        var fan = new List<int>();
        for (int k = 0; k < 6; k++) fan.AddRange(new[] { 0, 1 + k, 1 + (k + 1) % 6, -1 });
        var hex = GridTopology.Lines(fan.ToArray(), 7);
        True(new HashSet<string> { "1-0-4", "2-0-5", "3-0-6" }.SetEquals(LineSet(hex)), "hexagon: " + string.Join(" ", LineSet(hex)));

        // Valence 5 (singular) and an open fan get none.
        var pent = new List<int>();
        for (int k = 0; k < 5; k++) pent.AddRange(new[] { 0, 1 + k, 1 + (k + 1) % 5, -1 });
        Equal(0, GridTopology.Lines(pent.ToArray(), 6).Length, "valence 5");
        Equal(0, GridTopology.Lines(fan.Take(20).ToArray(), 7).Length, "open fan of 5 triangles");
    }

    private static void TestLinesAreUsableBySgRelax()
    {
        var r = Generate(Pattern.M1);
        var lines = GridTopology.Lines(r.Cells, r.NodeCount);
        True(lines.Length > 0, "lines found");
        var ours = LineSet(lines);
        var theirs = LineSet(r.Lines);
        // Every line we derive at a regular quad node is one of the library's own grid lines.
        True(ours.IsSubsetOf(theirs), "derived lines not among the library's: " + string.Join(" ", ours.Except(theirs).Take(5)));
        using (var s = Surface.FromExample(Example.Patch, 24, 16))
        {
            var o = RelaxOptions.Default();
            o.MaxIterations = 30;
            RelaxReport report;
            var relaxed = Relaxation.Relax(s, r.Nodes, r.Cells, lines, o, null, out report);
            Equal(r.Nodes.Length, relaxed.Length, "relaxed with derived lines");
            True(report.Iterations >= 1, "steps taken");
        }
    }

    // ---- surface meshing

    private static void TestMeshSpacingFollowsTheEdgeLength()
    {
        Near(Math.Sqrt(2400.0 / (21 * 21)), SurfaceMeshing.GridEdgeFromCounts(2400, 20, 20), 1e-12, "edge from counts");
        var s = SurfaceMeshing.For(3.0, 2400, 0.001);
        Near(1.0, s.MaxEdge, 1e-12, "3 triangles per grid edge");
        Near(0.03, s.MinEdge, 1e-12, "min edge");
        Near(0.006, s.ChordTolerance, 1e-12, "chord 0.2 % of the edge");
        True(!s.Coarsened, "not coarsened");
        Near(2400 / (Math.Sqrt(3) / 4), s.EstimatedTriangles, 1e-6, "triangle estimate");
        var twice = SurfaceMeshing.For(6.0, 2400, 0.001);
        Near(2 * s.ChordTolerance, twice.ChordTolerance, 1e-12, "chord scales with the edge");
        Near(0.01, SurfaceMeshing.For(3.0, 2400, 0.01).ChordTolerance, 0, "never below model tolerance");
        var fine = SurfaceMeshing.For(0.01, 1e6, 0);
        True(fine.Coarsened, "budget exceeded");
        Near(SurfaceMeshing.TriangleBudget, fine.EstimatedTriangles, 1e-6, "coarsened to the budget");
        True(fine.MinEdge <= fine.MaxEdge, "min <= max");
        Throws<ArgumentOutOfRangeException>(() => SurfaceMeshing.For(0, 1, 0), "zero edge");
        Throws<ArgumentOutOfRangeException>(() => SurfaceMeshing.For(1, double.NaN, 0), "NaN area");
        Throws<ArgumentOutOfRangeException>(() => SurfaceMeshing.GridEdgeFromCounts(1, 0, 3), "n = 0");
    }

    // ---- trim loops

    private static void TestClosedLoops()
    {
        // Rhino's polyline repeats the first point at the end and may have a doubled vertex.
        var square = new double[] { 0, 0, 0, 1, 0, 0, 1, 0, 0, 1, 1, 0, 0, 1, 0, 0, 0, 0 };
        var l = Loops.Closed(square, 1e-9, 1e-6);
        True(l.SequenceEqual(new double[] { 0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 1, 0 }), string.Join(",", l));
        Near(4, Loops.Perimeter(l), 1e-12, "perimeter closes the loop");
        var open = new double[] { 0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 1, 0 };
        True(Throws<ArgumentException>(() => Loops.Closed(open, 1e-9, 1e-6), "open").Message.Contains("not closed"), "open message");
        Equal(12, Loops.Closed(open, 1e-9).Length, "closing not checked without a close tolerance");
        True(Throws<ArgumentException>(() => Loops.Closed(new double[] { 0, 0, 0, 1, 0, 0, 0, 0, 0 }, 1e-9), "two points").Message.Contains("at least 3"), "size");
        Throws<ArgumentException>(() => Loops.Closed(new double[] { 0, 0, double.NaN, 1, 0, 0, 1, 1, 0 }, 1e-9), "NaN");
        Throws<ArgumentException>(() => Loops.Closed(new double[] { 0, 0 }, 1e-9), "not x y z");
    }

    // ---- identity and packaging metadata

    private static void TestComponentIdsAreFixedAndDistinct()
    {
        // These literals are the released ids: a .gh file refers to components by them.
        var pinned = new Dictionary<string, string>
        {
            { "assembly", "5b0c7f0e-3c57-4c52-9a51-6f3b2d1e8a01" }, { "spring grid", "0f6b1a52-8d2e-4f0a-b8f5-3a7c9e2d4b11" },
            { "grid quality", "7d3e5c20-1b4a-4f6e-9c8d-2e5f7a9b0c22" }, { "relax grid", "ae9027e5-0919-4c6a-897c-8fd19399b78d" },
            { "flatten", "4f6ac0cc-20da-4267-a3d3-4f7c4230e483" }, { "trim grid", "242da061-b857-4607-baf5-75bb550088c6" },
        };
        var actual = new Dictionary<string, string>
        {
            { "assembly", PluginInfo.AssemblyId }, { "spring grid", PluginInfo.SpringGridId }, { "grid quality", PluginInfo.GridQualityId },
            { "relax grid", PluginInfo.RelaxGridId }, { "flatten", PluginInfo.FlattenId }, { "trim grid", PluginInfo.TrimGridId },
        };
        foreach (var kv in pinned) Equal(kv.Value, actual[kv.Key], kv.Key + " id");
        var all = actual.Values.Select(v => new Guid(v)).ToList();
        Equal(all.Count, all.Distinct().Count(), "ids distinct");
        Equal(5, PluginInfo.ComponentIds.Length, "five components");
        // Every component file uses its id through PluginInfo.
        foreach (var f in Directory.GetFiles(Repo("gh-component/SpringGrid.Grasshopper/Components"), "*Component.cs"))
            True(File.ReadAllText(f).Contains("new Guid(PluginInfo."), Path.GetFileName(f) + " uses a PluginInfo id");
    }

    private static void TestManifestAgreesWithTheWorkspace()
    {
        var manifest = File.ReadAllText(Repo("gh-component/packaging/manifest.yml"));
        var cargo = File.ReadAllText(Repo("Cargo.toml"));
        var problems = PackageCheck.Problems(manifest, cargo);
        True(problems.Count == 0, "manifest problems: " + string.Join("; ", problems));
        var m = Manifest.Parse(manifest);
        Equal("springgrid", m.Scalar("name"), "name");
        True(m.Scalar("description").StartsWith("Regular, fluent triangular") && !m.Scalar("description").Contains("\n"), "folded description");
        True(m.List("keywords").Contains("gridshell"), "keywords");
        var version = PackageCheck.CargoWorkspaceValue(cargo, "version");
        Equal(PluginInfo.Version, version, "PluginInfo.Version");
        foreach (var p in new[] { "gh-component/SpringGrid.Native/SpringGrid.Native.csproj", "gh-component/SpringGrid.Grasshopper/SpringGrid.Grasshopper.csproj" })
            Equal(version, PackageCheck.CsprojVersion(File.ReadAllText(Repo(p))), p + " <Version>");
        True(File.ReadAllText(Repo("include/springgrid.h")).Contains("#define SPRINGGRID_VERSION \"" + version + "\""), "header version");
    }

    private static void TestManifestCheckFindsMistakes()
    {
        var manifest = File.ReadAllText(Repo("gh-component/packaging/manifest.yml"));
        var cargo = File.ReadAllText(Repo("Cargo.toml"));
        Func<string, string, bool> flags = (text, what) => PackageCheck.Problems(text, cargo).Any(p => p.Contains(what));
        True(flags(manifest.Replace("version: 0.1.0", "version: 0.2.0"), "is not the workspace version"), "wrong version");
        True(flags(manifest.Replace("version: 0.1.0", "version: one"), "not SemVer"), "bad version");
        True(flags(manifest.Replace("name: springgrid", "name: spring grid"), "may only have"), "bad name");
        True(flags(manifest.Replace("name: springgrid", "name: gridder"), "GH_AssemblyInfo name"), "other name");
        True(flags(manifest.Replace("  - springgrid developers\n", ""), "authors must be"), "no authors");
        True(flags(manifest.Replace("github.com/springgrid", "example.org/springgrid"), "workspace repository"), "other url");
        True(flags(manifest.Replace("keywords:", "tags:"), "keywords must be"), "no keywords");
        True(flags(manifest.Replace("  - lscm\n", "  - LSCM\n"), "lower-case"), "keyword case");
        True(flags(manifest + "name: again\n", "given twice"), "duplicate key");
        True(PackageCheck.Problems(manifest, cargo.Replace("version = \"0.1.0\"", "version = \"0.3.0\"")).Any(p => p.Contains("PluginInfo.Version")), "workspace moved on");
        Equal("springgrid developers", PackageCheck.CargoWorkspaceValue(cargo, "authors"), "authors from Cargo.toml");
        Equal(null, PackageCheck.CargoWorkspaceValue(cargo, "nothing"), "absent key");
    }

    private static void TestIconsAre24PixelPngs()
    {
        var dir = Repo("gh-component/SpringGrid.Grasshopper/Icons");
        foreach (var name in new[] { "spring_grid", "relax_grid", "flatten", "trim_grid", "grid_quality", "springgrid" })
        {
            var b = File.ReadAllBytes(Path.Combine(dir, name + ".png"));
            True(b.Take(8).SequenceEqual(new byte[] { 0x89, 0x50, 0x4E, 0x47, 0x0D, 0x0A, 0x1A, 0x0A }), name + " PNG signature");
            int w = (b[16] << 24) | (b[17] << 16) | (b[18] << 8) | b[19], h = (b[20] << 24) | (b[21] << 16) | (b[22] << 8) | b[23];
            True(w == 24 && h == 24, name + " is " + w + "x" + h);
        }
        // Each component names an icon that exists.
        foreach (var f in Directory.GetFiles(Repo("gh-component/SpringGrid.Grasshopper/Components"), "*Component.cs"))
        {
            var m = System.Text.RegularExpressions.Regex.Match(File.ReadAllText(f), "PluginInfo\\.Sub\\w+, \"(\\w+)\"\\)");
            True(m.Success, Path.GetFileName(f) + " names its icon");
            True(File.Exists(Path.Combine(dir, m.Groups[1].Value + ".png")), Path.GetFileName(f) + ": icon " + m.Groups[1].Value);
        }
    }

    // ---- trims and anchors (Core/Trims.cs), against the real library

    /// <summary>A flat 12 x 8 plate, 0.5-unit triangles (a trimmed face's untrimmed surface).</summary>
    private static Surface Plate(out double[] xyz, out int[] tris)
    {
        QuadLattice(24, 16, out xyz, out tris);
        var t = new List<int>();
        for (int c = 0; c < tris.Length; c += 4) t.AddRange(new[] { tris[c], tris[c + 1], tris[c + 2], tris[c], tris[c + 2], tris[c + 3] });
        tris = t.ToArray();
        for (int k = 0; k < xyz.Length; k++) xyz[k] *= 0.5;
        return Surface.FromMesh(xyz, tris);
    }

    private static double[] CircleXyz(double cx, double cy, double r, int k)
    {
        var c = new double[3 * k];
        for (int i = 0; i < k; i++)
        {
            double a = 2 * Math.PI * i / k;
            c[3 * i] = cx + r * Math.Cos(a); c[3 * i + 1] = cy + r * Math.Sin(a);
        }
        return c;
    }

    private static void TestFaceLoopsBecomeGridInputs()
    {
        var edge = new FaceLoop { IsOuter = true, AlongSurfaceEdges = true, Xyz = new double[] { 0, 0, 0, 12, 0, 0, 12, 8, 0, 0, 8, 0 } };
        var hole = new FaceLoop { Xyz = CircleXyz(6, 4, 2, 48) };
        var f = new Findings();
        var g = Trims.ForGenerate(new[] { edge, hole }, new double[] { 2.02, 2.03, 0 }, f);
        True(!f.HasErrors && g != null, string.Join("; ", f.Messages));
        Equal(1, g.Trims.Count, "the outer loop along the surface's edges trims nothing");
        Equal(TrimKind.Hole, g.Trims[0].Kind, "inner loop = hole");
        Equal(1, g.Anchors.Count, "anchor");
        True(g.Anchors[0].Row == -1 && g.Anchors[0].Column == -1, "nearest node");
        // A real outer trim is an outline.
        var cut = new FaceLoop { IsOuter = true, Xyz = new double[] { 1, 1, 0, 11, 1, 0, 11, 7, 0, 1, 7, 0 } };
        var o = Trims.ForGenerate(new[] { cut, hole }, null, new Findings());
        Equal(TrimKind.Outline, o.Trims[0].Kind, "outer = outline");
        Equal(0, o.Anchors.Count, "no anchors");
        True(Trims.ForGenerate(null, null, new Findings()).IsEmpty, "nothing: empty inputs");
        // Errors.
        var bad = new Findings();
        True(Trims.ForGenerate(new[] { cut, cut }, null, bad) == null && Has(bad, Level.Error, "2 outer loops"), "two outer loops");
        bad = new Findings();
        True(Trims.ForGenerate(null, new double[] { 1, 2 }, bad) == null && Has(bad, Level.Error, "x y z"), "ragged anchors");
        bad = new Findings();
        True(Trims.ForGenerate(null, new[] { 1, double.NaN, 0 }, bad) == null && Has(bad, Level.Error, "Anchor 0"), "NaN anchor");

        // What the component then runs: the hole, the outline and the anchor hold in the result.
        double[] xyz; int[] tris;
        using (var s = Plate(out xyz, out tris))
        {
            var opts = GenerateOptions.Default();
            new SpringGridInputs { EdgeLength = 0.5 }.ApplyTo(opts);
            var r = GridGenerator.Generate(s, opts, g);
            int inside = 0, anchored = 0;
            for (int i = 0; i < r.NodeCount; i++)
            {
                double dx = r.Nodes[3 * i] - 6, dy = r.Nodes[3 * i + 1] - 4;
                if (Math.Sqrt(dx * dx + dy * dy) < 1.99) inside++;
                if (Math.Abs(r.Nodes[3 * i] - 2.02) < 1e-3 && Math.Abs(r.Nodes[3 * i + 1] - 2.03) < 1e-3) anchored++;
            }
            Equal(0, inside, "no node in the hole");
            Equal(1, anchored, "one node on the anchor");
            var ro = GridGenerator.Generate(s, opts, o);
            for (int i = 0; i < ro.NodeCount; i++)
                True(ro.Nodes[3 * i] > 0.99 && ro.Nodes[3 * i] < 11.01 && ro.Nodes[3 * i + 1] > 0.99 && ro.Nodes[3 * i + 1] < 7.01, "node " + i + " inside the outline");
            // A hole off the surface: the library's message as an Error.
            var far = Trims.ForGenerate(new[] { new FaceLoop { Xyz = CircleXyz(6, 4, 2, 48).Select((v, k) => k % 3 == 2 ? 30.0 : v).ToArray() } }, null, new Findings());
            var m = RuntimeMessages.FromException(Throws<SpringGridException>(() => GridGenerator.Generate(s, opts, far), "trim off the surface"));
            True(m.Level == Level.Error && m.Text.Contains("leaves the surface") && m.Text.EndsWith("(SG_INVALID_GEOMETRY)"), m.Text);
        }
    }

    private static void TestTrimGridPlaneAndRelaxation()
    {
        var uv = new double[] { 0, 1, 2, 3 };
        var loops = new[] { new TrimLoop(new double[] { 0.1, 0.2, 0.3, 0.4, 0.5, 0.6 }, TrimKind.Outline) };
        var f = new Findings();
        var open = Trims.Plane(uv, loops, false, false, 0, 0, f);
        True(!f.HasErrors && open.Period == 0 && !open.Swapped, "open surface: no period");
        True(open.NodeUv.SequenceEqual(uv) && !ReferenceEquals(open.NodeUv, uv), "copied as is");
        Equal(TrimKind.Outline, open.Loops[0].Kind, "kind kept");
        var u = Trims.Plane(uv, loops, true, false, 6.28, 0, f);
        True(u.Period == 6.28 && !u.Swapped && u.NodeUv.SequenceEqual(uv), "closed in u");
        var v = Trims.Plane(uv, loops, false, true, 0, 4.0, f);
        True(v.Period == 4.0 && v.Swapped && v.NodeUv.SequenceEqual(new double[] { 1, 0, 3, 2 }), "closed in v: swapped");
        True(v.Loops[0].Points.SequenceEqual(new[] { 0.2, 0.1, 0.4, 0.3, 0.6, 0.5 }), "loops swapped too");
        True(!f.HasErrors, string.Join("; ", f.Messages));
        var torus = new Findings();
        True(Trims.Plane(uv, loops, true, true, 1, 1, torus) == null && Has(torus, Level.Error, "both directions"), "torus");
        var noPeriod = new Findings();
        True(Trims.Plane(uv, loops, true, false, 0, 0, noPeriod) == null && noPeriod.HasErrors, "closed without a period");

        // The whole Trim Grid path on a 4 x 4 quad lattice in its own plane (uv = xy): filter by a
        // square hole, then relax with the trim nodes held on the hole as a curve.
        double[] nodes; int[] cells;
        QuadLattice(4, 4, out nodes, out cells);
        var nodeUv = new double[2 * 25];
        for (int i = 0; i < 25; i++) { nodeUv[2 * i] = nodes[3 * i]; nodeUv[2 * i + 1] = nodes[3 * i + 1]; }
        var hole = new[] { 0.9, 0.9, 3.1, 0.9, 3.1, 3.1, 0.9, 3.1 };
        var plane = Trims.Plane(nodeUv, new[] { new TrimLoop(hole) }, false, false, 0, 0, new Findings());
        var filtered = Filtering.Filter(nodes, cells, null, plane.NodeUv, plane.Loops, plane.Period);
        Equal(12, filtered.CellCount, "cells kept");
        var holeXyz = new[] { 0.9, 0.9, 0, 3.1, 0.9, 0, 3.1, 3.1, 0, 0.9, 3.1, 0 };
        var c = Trims.OnLoops(filtered, new[] { holeXyz });
        Equal(1, c.Curves.Count, "one curve");
        True(c.NodeCurve.SequenceEqual(filtered.TrimLoop), "node curves = trim loops");
        Throws<ArgumentException>(() => Trims.OnLoops(filtered, new double[0][]), "fewer loops than the filter's");
        double[] xyz; int[] tris;
        QuadLattice(4, 4, out xyz, out tris);
        var t = new List<int>();
        for (int k = 0; k < tris.Length; k += 4) t.AddRange(new[] { tris[k], tris[k + 1], tris[k + 2], tris[k], tris[k + 2], tris[k + 3] });
        using (var s = Surface.FromMesh(xyz, t.ToArray()))
        {
            RelaxReport report;
            var relaxed = Relaxation.Relax(s, filtered.Nodes, filtered.Cells, filtered.Lines, c, RelaxOptions.Default(), null, out report);
            for (int i = 0; i < filtered.NodeCount; i++)
            {
                if (filtered.TrimLoop[i] < 0) continue;
                double x = relaxed[3 * i], y = relaxed[3 * i + 1];
                double side = Math.Min(Math.Min(Math.Abs(x - 0.9), Math.Abs(x - 3.1)), Math.Min(Math.Abs(y - 0.9), Math.Abs(y - 3.1)));
                True(side < 1e-9, "trim node " + i + " on the hole");
            }
        }
    }
}
