// Tests of SpringGrid.Native under Mono: a self-contained runner (no NUnit). Every static method
// named Test* runs; the last line printed is "N passed, M failed" and the exit code is non-zero on
// any failure. Environment (set by tests/run.sh):
//   SPRINGGRID_LAYOUT   the output of layout.c (the C compiler's struct layouts) to compare with
//   SPRINGGRID_CS_DUMP  where to write the pipeline's result in the format of tests/c's c_dump,
//                       which `cargo test -p springgrid-ffi ... c_dump_matches_rust_api` compares
//                       bit for bit with the Rust API's
using System;
using System.Collections.Generic;
using System.IO;
using System.Linq;
using System.Reflection;
using System.Runtime.InteropServices;
using System.Text;
using System.Threading;
using SpringGrid.Native;

internal sealed class TestFailure : Exception
{
    public TestFailure(string message) : base(message) { }
}

internal sealed class CallbackBoom : Exception
{
    public CallbackBoom(string message) : base(message) { }
}

internal static class BindingTests
{
    private static int Main()
    {
        int passed = 0, failed = 0;
        var tests = typeof(BindingTests).GetMethods(BindingFlags.Static | BindingFlags.NonPublic | BindingFlags.Public)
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

    // ---- assertions

    private static void True(bool cond, string what)
    {
        if (!cond) throw new TestFailure(what);
    }

    private static void Equal<T>(T want, T got, string what)
    {
        if (!EqualityComparer<T>.Default.Equals(want, got)) throw new TestFailure(what + ": expected " + want + ", got " + got);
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
            throw new TestFailure(what + ": expected " + typeof(TEx).Name + ", got " + e.GetType().Name + ": " + e.Message);
        }
        throw new TestFailure(what + ": expected " + typeof(TEx).Name + ", nothing thrown");
    }

    /// <summary>A SpringGridException with this status whose native text contains <paramref name="text"/>.</summary>
    private static SpringGridException Fails(Status status, string text, Action a, string what)
    {
        var e = Throws<SpringGridException>(a, what);
        Equal(status, e.Status, what + " status (" + e.Message + ")");
        True(e.NativeMessage.Length > 0, what + ": empty native message");
        True(e.Message.Contains(e.NativeMessage), what + ": Message lacks the native text");
        if (text != null)
            True(e.NativeMessage.IndexOf(text, StringComparison.OrdinalIgnoreCase) >= 0,
                what + ": native message \"" + e.NativeMessage + "\" lacks \"" + text + "\"");
        return e;
    }

    private static void BitsEqual(double[] want, double[] got, string what)
    {
        Equal(want.Length, got.Length, what + " length");
        for (int i = 0; i < want.Length; i++)
            if (BitConverter.DoubleToInt64Bits(want[i]) != BitConverter.DoubleToInt64Bits(got[i]))
                throw new TestFailure(what + "[" + i + "]: " + want[i].ToString("R") + " != " + got[i].ToString("R"));
    }

    private static void SameInts(int[] want, int[] got, string what)
    {
        Equal(want.Length, got.Length, what + " length");
        for (int i = 0; i < want.Length; i++) Equal(want[i], got[i], what + "[" + i + "]");
    }

    // ---- fixtures

    /// <summary>A (w+1) x (h+1) vertex grid over [0,w] x [0,h] with a gentle bump (as tests/c's square_mesh).</summary>
    private static void SquareMesh(int w, int h, double bump, out double[] xyz, out int[] tris)
    {
        xyz = new double[3 * (w + 1) * (h + 1)];
        for (int j = 0; j <= h; j++)
            for (int i = 0; i <= w; i++)
            {
                int k = 3 * (j * (w + 1) + i);
                xyz[k] = i; xyz[k + 1] = j; xyz[k + 2] = bump * Math.Sin(0.7 * i) * Math.Cos(0.5 * j);
            }
        var t = new List<int>();
        for (int j = 0; j < h; j++)
            for (int i = 0; i < w; i++)
            {
                int a = j * (w + 1) + i, b = a + 1, c = a + w + 2, d = a + w + 1;
                t.AddRange(new[] { a, b, c, a, c, d });
            }
        tris = t.ToArray();
    }

    /// <summary>The configuration of tests/c's dump_generate and ffi's c_dump test: patch 30 x 20, edge length 3.</summary>
    private static GenerateOptions DumpOptions()
    {
        var o = GenerateOptions.Default();
        o.Size = SizeMode.EdgeLength;
        o.EdgeLength = 3.0;
        return o;
    }

    private static GridResult cached;

    private static GridResult PatchResult()
    {
        if (cached == null)
            using (var s = Surface.FromExample(Example.Patch, 30, 20))
                cached = GridGenerator.Generate(s, DumpOptions());
        return cached;
    }

    // ---- library

    private static void TestVersionAndAbi()
    {
        True(System.Text.RegularExpressions.Regex.IsMatch(Library.Version, @"^\d+\.\d+\.\d+$"), "version " + Library.Version);
        var want = Environment.GetEnvironmentVariable("SPRINGGRID_EXPECTED_VERSION");
        if (!string.IsNullOrEmpty(want)) Equal(want, Library.Version, "version");
        Equal(Library.ExpectedAbiVersion, Library.AbiVersion, "ABI version");
        Equal(1u, Library.ExpectedAbiVersion, "binding's ABI version");
    }

    private static void TestAbiMismatchIsAClearError()
    {
        var e = Throws<InvalidOperationException>(() => Library.CheckAbi(2), "ABI 2");
        True(e.Message.Contains("ABI version 2") && e.Message.Contains("ABI version 1"), e.Message);
        Library.CheckAbi(1);
    }

    private static void TestStatusNames()
    {
        foreach (Status s in Enum.GetValues(typeof(Status)))
        {
            var snake = System.Text.RegularExpressions.Regex.Replace(s.ToString(), "(?<!^)([A-Z])", "_$1").ToUpperInvariant();
            Equal("SG_" + snake, Library.StatusName(s), "name of " + s);
        }
        Equal("SG_UNKNOWN_STATUS", Library.StatusName((Status)99), "unknown status");
    }

    private static void TestStructLayoutsMatchHeader()
    {
        var path = Environment.GetEnvironmentVariable("SPRINGGRID_LAYOUT");
        True(!string.IsNullOrEmpty(path), "SPRINGGRID_LAYOUT not set (run tests/run.sh)");
        var types = new Dictionary<string, Type>
        {
            { "sg_corners", typeof(SgCorners) }, { "sg_lscm_options", typeof(SgLscmOptions) },
            { "sg_spring_coefficients", typeof(SgSpringCoefficients) }, { "sg_strictness", typeof(SgStrictness) },
            { "sg_relax_options", typeof(SgRelaxOptions) }, { "sg_generate_options", typeof(SgGenerateOptions) },
            { "sg_quality_summary", typeof(SgQualitySummary) }, { "sg_relax_report", typeof(SgRelaxReport) },
            { "sg_generate_report", typeof(SgGenerateReport) }, { "sg_example_info", typeof(SgExampleInfo) },
        };
        // C arrays are spelled out as fields; the array's offset is its first element's.
        var rename = new Dictionary<string, string>
        {
            { "sg_corners.vertices", "v0" }, { "sg_lscm_options.pins", "pin0" }, { "sg_example_info.corners", "c0" },
        };
        int checkedLines = 0;
        foreach (var line in File.ReadAllLines(path))
        {
            var p = line.Split(' ');
            var t = types[p[0]];
            long want = long.Parse(p[2]);
            if (p[1] == "-")
                Equal(want, (long)Marshal.SizeOf(t), "sizeof(" + p[0] + ")");
            else
            {
                string f;
                if (!rename.TryGetValue(p[0] + "." + p[1], out f)) f = p[1];
                Equal(want, Marshal.OffsetOf(t, f).ToInt64(), "offsetof(" + p[0] + ", " + p[1] + ")");
            }
            checkedLines++;
        }
        True(checkedLines > 40, "layout file too short");
    }

    private static void TestDefaultsMirrorTheHeader()
    {
        var o = GenerateOptions.Default();
        Equal(SizeMode.Counts, o.Size, "size");
        Equal(20L, o.N, "n"); Equal(20L, o.M, "m");
        Equal(Pattern.M4, o.Pattern, "pattern"); Equal(Phase.Auto, o.Phase, "phase");
        Equal(LinePair.Auto, o.LinePair, "line pair"); Equal(InitialLines.Blended, o.Lines, "lines");
        Equal(0.1, o.Rho, "rho"); Equal(false, o.SizeControl, "size control");
        True(o.Corners == null && o.LscmPins == null, "corners and pins detected");
        Equal(100L, o.NodeAdjustment.MaxIterations, "node adjustment steps");
        Equal(300L, o.Relaxation.MaxIterations, "relaxation steps");
        Equal(280.0, o.Relaxation.Coefficients.Kg, "k_g"); Equal(9000.0, o.Relaxation.Coefficients.Kp, "k_p");
        Equal(27.0, o.Relaxation.Coefficients.Drag, "drag"); Equal(0.8, o.Relaxation.Coefficients.Fg, "f_g");
        Equal(1e-4, o.Relaxation.Tolerance, "tolerance");
        True(o.Relaxation.StrictSurface && o.Relaxation.StrictCurves && o.Relaxation.StrictPoints, "strict");
    }

    // ---- surface

    private static void TestSurfaceFromArrays()
    {
        double[] xyz; int[] tris;
        SquareMesh(4, 3, 0.05, out xyz, out tris);
        using (var s = Surface.FromMesh(xyz, tris))
        {
            Equal(20, s.VertexCount, "vertices"); Equal(24, s.TriangleCount, "triangles");
            Equal(1, s.BoundaryLoopCount, "loops");
            BitsEqual(xyz, s.Positions(), "positions");
            SameInts(tris, s.Triangles(), "triangles");
            var corners = s.PatchCorners();
            Equal(4, corners.Length, "corners");
            var want = new HashSet<int> { 0, 4, 19, 15 };
            True(want.SetEquals(corners), "detected corners " + string.Join(",", corners));
            SameInts(new[] { 4, 19, 15, 0 }, s.PatchCorners(new[] { 4, 19, 15, 0 }), "given corners");
            Fails(Status.InvalidArgument, null, () => s.PatchCorners(new[] { 0, 4, 19, 7 }), "corner off the boundary");
        }
    }

    private static void TestSurfaceErrors()
    {
        double[] xyz; int[] tris;
        SquareMesh(2, 2, 0, out xyz, out tris);

        var nan = (double[])xyz.Clone();
        nan[4] = double.NaN;
        Fails(Status.InvalidGeometry, "NaN", () => Surface.FromMesh(nan, tris), "NaN coordinate");
        var inf = (double[])xyz.Clone();
        inf[0] = double.PositiveInfinity;
        Fails(Status.InvalidGeometry, "infinite", () => Surface.FromMesh(inf, tris), "infinite coordinate");

        var outOfRange = (int[])tris.Clone();
        outOfRange[5] = 9;
        Fails(Status.InvalidGeometry, "names vertex 9", () => Surface.FromMesh(xyz, outOfRange), "index out of range");
        var negative = (int[])tris.Clone();
        negative[0] = -3;
        Fails(Status.InvalidGeometry, null, () => Surface.FromMesh(xyz, negative), "negative index");

        var repeated = tris.Concat(tris.Take(3)).ToArray();
        Fails(Status.InvalidGeometry, null, () => Surface.FromMesh(xyz, repeated), "repeated triangle");
        Fails(Status.InvalidGeometry, null, () => Surface.FromMesh(new double[0], new int[0]), "empty mesh");

        Throws<ArgumentNullException>(() => Surface.FromMesh(null, tris), "null xyz");
        Throws<ArgumentNullException>(() => Surface.FromMesh(xyz, null), "null triangles");
        Throws<ArgumentException>(() => Surface.FromMesh(xyz.Take(10).ToArray(), tris), "xyz not a multiple of 3");
        Throws<ArgumentException>(() => Surface.FromMesh(xyz, tris.Take(4).ToArray()), "triangles not a multiple of 3");

        Fails(Status.InvalidArgument, null, () => Surface.FromExample(Example.Patch, 2001, 10), "resolution too high");
        Fails(Status.InvalidArgument, null, () => Surface.FromExample((Example)7), "unknown example");
        Throws<ArgumentOutOfRangeException>(() => Surface.FromExample(Example.Patch, -1, 2), "negative resolution");
    }

    private static void TestExampleInfo()
    {
        var info = Surface.GetExampleInfo(Example.Patch, 30, 20);
        True(info.DefaultNu > 0 && info.DefaultNv > 0 && info.DefaultEdgeLength > 0, "defaults");
        using (var s = Surface.FromExample(Example.Patch, 30, 20))
        {
            Equal(31 * 21, s.VertexCount, "vertices of a 30 x 20 patch");
            SameInts(info.Corners, s.PatchCorners(info.Corners), "the example's corners are the patch corners");
            True(new HashSet<int>(info.Corners).SetEquals(s.PatchCorners()), "and the detected ones");
        }
        Fails(Status.InvalidArgument, null, () => Surface.GetExampleInfo((Example)9), "unknown example");
    }

    private static void TestLastErrorIsPerThread()
    {
        Fails(Status.InvalidArgument, null, () => Surface.FromExample((Example)7), "unknown example");
        string mine = Interop.LastErrorMessage();
        var t = new Thread(() =>
        {
            try { Surface.FromMesh(new double[0], new int[0]); } catch (SpringGridException) { }
        });
        t.Start();
        t.Join();
        Equal(mine, Interop.LastErrorMessage(), "this thread's last error");
    }

    private static void TestHandlesAreReleased()
    {
        var s = Surface.FromExample(Example.Patch, 8, 6);
        var field = typeof(Surface).GetField("handle", BindingFlags.NonPublic | BindingFlags.Instance);
        var h = (SafeHandle)field.GetValue(s);
        True(!h.IsInvalid && !h.IsClosed, "open handle");
        s.Dispose();
        True(h.IsClosed, "closed after Dispose");
        s.Dispose(); // twice is safe
        Throws<ObjectDisposedException>(() => { var n = s.VertexCount; }, "use after Dispose");
        Throws<ObjectDisposedException>(() => GridGenerator.Generate(s), "generate after Dispose");
        // Undisposed handles are released by their finalizers without trouble.
        for (int i = 0; i < 200; i++) Surface.FromExample(Example.Waist, 4, 4);
        GC.Collect();
        GC.WaitForPendingFinalizers();
        GC.Collect();
    }

    // ---- LSCM

    private static void TestLscmFlattensADevelopableSurfaceExactly()
    {
        // A planar mesh (and a cylinder) are developable: LSCM maps them without angle distortion.
        double[] xyz; int[] tris;
        SquareMesh(6, 4, 0, out xyz, out tris);
        var cyl = (double[])xyz.Clone();
        for (int k = 0; k < cyl.Length; k += 3)
        {
            double a = xyz[k] / 6.0 * 2.0; // 2 radians of a radius-5 cylinder
            cyl[k] = 5 * Math.Sin(a); cyl[k + 2] = 5 * (1 - Math.Cos(a));
        }
        using (var s = Surface.FromMesh(xyz, tris))
        {
            var uv = Lscm.Flatten(s);
            Equal(2 * s.VertexCount, uv.Length, "uv length");
            double max, mean;
            Lscm.AngleDistortion(s, uv, out max, out mean);
            True(max < 1e-9, "planar distortion " + max);
            // Pinned: vertex 0 at (0,0), vertex 6 at (6,0), so the flat square maps to itself.
            var pinned = Lscm.Flatten(s, new[] { 0, 6 });
            for (int v = 0; v < s.VertexCount; v++)
            {
                True(Math.Abs(pinned[2 * v] - xyz[3 * v]) < 1e-9 && Math.Abs(pinned[2 * v + 1] - xyz[3 * v + 1]) < 1e-9,
                    "vertex " + v + " at (" + pinned[2 * v] + ", " + pinned[2 * v + 1] + ")");
            }
            Fails(Status.InvalidArgument, null, () => Lscm.Flatten(s, new[] { 3, 3 }), "equal pins");
            Fails(Status.InvalidArgument, null, () => Lscm.Flatten(s, new[] { 0, 999 }), "pin out of range");
            Throws<ArgumentException>(() => Lscm.Flatten(s, new[] { 1 }), "one pin");
            Fails(Status.InvalidArgument, null, () => Lscm.AngleDistortion(s, uv.Take(10).ToArray(), out max, out mean), "short uv");
        }
        using (var s = Surface.FromMesh(cyl, tris))
        {
            double max, mean;
            Lscm.AngleDistortion(s, Lscm.Flatten(s), out max, out mean);
            True(max < 0.05, "cylinder distortion " + max); // the mesh is a polyhedral cylinder: small, not zero
        }
        Throws<ArgumentNullException>(() => Lscm.Flatten(null), "null surface");
    }

    // ---- pipeline

    private static void TestGenerateOnThePatchExample()
    {
        var r = PatchResult();
        True(r.Summary.QMean > 0.98, "q_mean " + r.Summary.QMean);
        Equal(0L, r.Summary.SingularVertices, "singular vertices");
        Equal(0L, r.Summary.FoldedQuads + r.Summary.InvalidCells, "folded or invalid cells");
        Equal((long)r.NodeCount, r.Summary.NodeCount, "node count");
        Equal((long)r.CellCount, r.Summary.CellCount, "cell count");
        Equal(r.CellCount, r.CellQ.Length, "q per cell");
        Equal(r.NodeCount, r.VertexDelta.Length, "delta per node");
        Equal(0, r.Nodes.Length % 3, "nodes");
        Equal(Pattern.M4, r.Report.Pattern, "pattern");
        True(r.Report.N > 0 && r.Report.M > 0, "counts");
        True(r.Report.Relaxation.Iterations > 0, "relaxation ran");
        // M4 is all triangles: every 4th entry is the -1 padding, the others valid node indices.
        for (int c = 0; c < r.CellCount; c++)
        {
            Equal(-1, r.Cells[4 * c + 3], "padding of cell " + c);
            for (int k = 0; k < 3; k++) True(r.Cells[4 * c + k] >= 0 && r.Cells[4 * c + k] < r.NodeCount, "index");
        }
        Equal(r.Summary.TriangleCount, (long)r.CellCount, "triangles");
        True(r.VertexDelta.Any(double.IsNaN) && r.VertexDelta.Any(d => !double.IsNaN(d)), "delta NaN on the boundary only");
        Equal(0, r.Lines.Length % 3, "lines");
        True(r.Lines.Length > 0, "grid lines");
    }

    private static void TestGenerateQuadPattern()
    {
        using (var s = Surface.FromExample(Example.Patch, 30, 20))
        {
            var o = GenerateOptions.Default();
            o.N = 8; o.M = 6; o.Pattern = Pattern.M1;
            var r = GridGenerator.Generate(s, o);
            Equal(10 * 8, r.NodeCount, "node matrix (m+2) x (n+2)");
            Equal(9 * 7, r.CellCount, "quads");
            True(r.Cells.All(i => i >= 0), "no padding in quads");
            Equal((long)r.CellCount, r.Summary.QuadCount, "quad count");
        }
    }

    private static void TestGenerateIsDeterministicAndMatchesQualityEvaluate()
    {
        var a = PatchResult();
        GridResult b;
        using (var s = Surface.FromExample(Example.Patch, 30, 20))
            b = GridGenerator.Generate(s, DumpOptions());
        BitsEqual(a.Nodes, b.Nodes, "nodes of two runs");
        SameInts(a.Cells, b.Cells, "cells of two runs");
        BitsEqual(a.CellQ, b.CellQ, "q of two runs");
        // sg_evaluate on the returned arrays recomputes the same indexes to the last bit, which
        // also proves the -1 padding round-trips to SG_NO_NODE.
        var q = Quality.Evaluate(a.Nodes, a.Cells);
        BitsEqual(a.CellQ, q.CellQ, "q recomputed");
        BitsEqual(a.VertexDelta, q.VertexDelta, "delta recomputed");
        BitsEqual(new[] { a.Summary.QMean, a.Summary.QStd, a.Summary.DeltaMean, a.Summary.EdgeLengthMean },
            new[] { q.Summary.QMean, q.Summary.QStd, q.Summary.DeltaMean, q.Summary.EdgeLengthMean }, "summary recomputed");
        Equal(a.Summary.SingularVertices, q.Summary.SingularVertices, "singular recomputed");
    }

    private static void TestGenerateWritesTheCDumpForTheRustComparison()
    {
        var path = Environment.GetEnvironmentVariable("SPRINGGRID_CS_DUMP");
        if (string.IsNullOrEmpty(path)) return; // run.sh sets it and then runs the Rust comparison
        var r = PatchResult();
        Func<double, string> hex = x => BitConverter.DoubleToInt64Bits(x).ToString("x16");
        var sb = new StringBuilder();
        sb.Append("nodes ").Append(r.NodeCount).Append('\n');
        for (int i = 0; i < r.NodeCount; i++)
            sb.Append(hex(r.Nodes[3 * i])).Append(' ').Append(hex(r.Nodes[3 * i + 1])).Append(' ').Append(hex(r.Nodes[3 * i + 2])).Append('\n');
        sb.Append("cells ").Append(r.CellCount).Append('\n');
        for (int i = 0; i < r.CellCount; i++)
            sb.Append(string.Join(" ", Enumerable.Range(0, 4).Select(k => unchecked((uint)r.Cells[4 * i + k]).ToString()))).Append('\n');
        sb.Append("q ").Append(r.CellCount).Append('\n');
        foreach (var q in r.CellQ) sb.Append(hex(q)).Append('\n');
        sb.Append("delta ").Append(r.NodeCount).Append('\n');
        foreach (var d in r.VertexDelta) sb.Append(double.IsNaN(d) ? "none" : hex(d)).Append('\n');
        sb.Append("summary ").Append(hex(r.Summary.QMean)).Append(' ').Append(hex(r.Summary.QStd)).Append(' ')
            .Append(hex(r.Summary.DeltaMean)).Append(' ').Append(hex(r.Summary.EdgeLengthMean)).Append(' ')
            .Append(r.Summary.SingularVertices).Append('\n');
        sb.Append("iterations ").Append(r.Report.NodeAdjustment.Iterations).Append(' ').Append(hex(r.Report.NodeAdjustment.Residual))
            .Append(' ').Append(r.Report.Relaxation.Iterations).Append(' ').Append(hex(r.Report.Relaxation.Residual)).Append('\n');
        File.WriteAllText(path, sb.ToString(), new UTF8Encoding(false));
    }

    private static void TestGenerateOptionErrors()
    {
        using (var s = Surface.FromExample(Example.Patch, 12, 8))
        {
            Action<Action<GenerateOptions>, string> bad = (change, what) =>
            {
                var o = GenerateOptions.Default();
                o.N = 4; o.M = 4;
                change(o);
                Fails(Status.InvalidArgument, null, () => GridGenerator.Generate(s, o), what);
            };
            bad(o => o.N = 0, "n = 0");
            Fails(Status.InvalidArgument, "n = 0", () => { var o = Small(); o.N = 0; GridGenerator.Generate(s, o); }, "n = 0 message");
            bad(o => o.M = 5001, "m = 5001");
            bad(o => o.Rho = 0.5, "rho = 0.5");
            bad(o => o.Pattern = (Pattern)9, "unknown pattern");
            bad(o => o.Size = (SizeMode)5, "unknown size mode");
            bad(o => { o.Size = SizeMode.EdgeLength; o.EdgeLength = -1; }, "negative edge length");
            bad(o => { o.Size = SizeMode.EdgeLength; o.EdgeLength = double.NaN; }, "NaN edge length");
            bad(o => o.Corners = new[] { 0, 1, 2, 500000 }, "corner out of range");
            bad(o => o.LscmPins = new[] { 5, 5 }, "equal pins");
            bad(o => o.Relaxation.Coefficients.Kg = -1, "negative coefficient");
            var c = GenerateOptions.Default();
            c.Corners = new[] { 1, 2 };
            Throws<ArgumentException>(() => GridGenerator.Generate(s, c), "two corners");
            Throws<ArgumentNullException>(() => GridGenerator.Generate(null), "null surface");
        }
        // Not a four-sided patch: a square with a hole has two boundary loops.
        double[] xyz; int[] tris;
        SquareMesh(4, 4, 0, out xyz, out tris);
        var holed = new List<int>();
        for (int t = 0; t < tris.Length / 3; t++)
            if (t < 10 || t > 13) holed.AddRange(tris.Skip(3 * t).Take(3)); // drop 2 quads of the middle row
        using (var holedSurface = Surface.FromMesh(xyz, holed.ToArray()))
        {
            Equal(2, holedSurface.BoundaryLoopCount, "boundary loops");
            Fails(Status.InvalidGeometry, "2 boundary loops", () => GridGenerator.Generate(holedSurface), "two boundary loops");
        }
    }

    // ---- progress and cancellation

    private static GenerateOptions Small()
    {
        var o = GenerateOptions.Default();
        o.N = 6; o.M = 5;
        return o;
    }

    private static void TestProgressReportsStagesInOrder()
    {
        var stages = new List<Stage>();
        long lastIteration = 0;
        bool iterationsGrow = true;
        using (var s = Surface.FromExample(Example.Patch, 12, 8))
        {
            var r = GridGenerator.Generate(s, Small(), (stage, it, res) =>
            {
                if (stages.Count == 0 || stages[stages.Count - 1] != stage) { stages.Add(stage); lastIteration = 0; }
                if (it != 0 && it != lastIteration + 1) iterationsGrow = false;
                lastIteration = it;
                return true;
            });
            True(r.NodeCount == 8 * 7, "result with a callback");
        }
        SameInts(new[] { 0, 1, 2, 3, 4, 5 }, stages.Select(x => (int)x).ToArray(), "stages");
        True(iterationsGrow, "iterations count up from 1 in a stage");
    }

    private static void TestCancelAtTheFirstCall()
    {
        int calls = 0;
        using (var s = Surface.FromExample(Example.Patch, 12, 8))
        {
            Fails(Status.Cancelled, null, () => GridGenerator.Generate(s, Small(), (st, it, res) => { calls++; return false; }), "cancel at once");
            Equal(1, calls, "callback calls");
            // The library stays usable.
            True(GridGenerator.Generate(s, Small()).NodeCount > 0, "generate after cancel");
        }
    }

    private static void TestCancelLater()
    {
        int calls = 0;
        Stage last = Stage.Parameterization;
        using (var s = Surface.FromExample(Example.Patch, 12, 8))
        {
            Fails(Status.Cancelled, null, () => GridGenerator.Generate(s, Small(), (st, it, res) =>
            {
                calls++;
                last = st;
                return !(st == Stage.Relaxation && it == 5);
            }), "cancel in the relaxation");
        }
        Equal(Stage.Relaxation, last, "last stage seen");
        True(calls > 5, "calls " + calls);
    }

    private static void TestExceptionInCallbackIsRethrownAfterTheCall()
    {
        int calls = 0;
        using (var s = Surface.FromExample(Example.Patch, 12, 8))
        {
            var boom = new CallbackBoom("boom at call 3");
            var e = Throws<CallbackBoom>(() => GridGenerator.Generate(s, Small(), (st, it, res) =>
            {
                if (++calls == 3) throw boom;
                return true;
            }), "callback exception");
            True(ReferenceEquals(boom, e), "the same exception object");
            Equal(3, calls, "no call after the exception");
            True(e.StackTrace != null && e.StackTrace.Contains("BindingTests"), "stack trace kept");
            // And after the first call (not just mid-run); the library stays usable.
            calls = 0;
            Throws<InvalidTimeZoneException>(() => GridGenerator.Generate(s, Small(), (st, it, res) => { calls++; throw new InvalidTimeZoneException(); }), "first call throws");
            Equal(1, calls, "one call");
            True(GridGenerator.Generate(s, Small(), (st, it, res) => true).NodeCount > 0, "generate after a callback exception");
        }
    }

    private static void TestCallbackDelegateSurvivesGarbageCollection()
    {
        // A collection during the run must not free the delegate native code calls.
        int calls = 0;
        using (var s = Surface.FromExample(Example.Patch, 12, 8))
        {
            GridGenerator.Generate(s, Small(), (st, it, res) =>
            {
                if (++calls % 10 == 0) { GC.Collect(); GC.WaitForPendingFinalizers(); }
                return true;
            });
        }
        True(calls > 20, "calls " + calls);
    }

    private static void TestConcurrentGenerateOnOneSurface()
    {
        using (var s = Surface.FromExample(Example.Patch, 12, 8))
        {
            var results = new GridResult[4];
            var errors = new Exception[4];
            var threads = Enumerable.Range(0, 4).Select(i => new Thread(() =>
            {
                try { results[i] = GridGenerator.Generate(s, Small()); } catch (Exception e) { errors[i] = e; }
            })).ToList();
            threads.ForEach(t => t.Start());
            threads.ForEach(t => t.Join());
            for (int i = 0; i < 4; i++) True(errors[i] == null, "thread " + i + ": " + errors[i]);
            for (int i = 1; i < 4; i++) BitsEqual(results[0].Nodes, results[i].Nodes, "thread " + i);
        }
    }

    // ---- quality

    private static void TestQualityOfHandMadeCells()
    {
        // A unit square and an equilateral triangle are perfectly regular: q = 1.
        var square = Quality.Evaluate(new double[] { 0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 1, 0 }, new[] { 0, 1, 2, 3 });
        True(Math.Abs(square.CellQ[0] - 1) < 1e-12, "square q " + square.CellQ[0]);
        Equal(1L, square.Summary.QuadCount, "quad");
        var tri = Quality.Evaluate(new double[] { 0, 0, 0, 1, 0, 0, 0.5, Math.Sqrt(3) / 2, 0 }, new[] { 0, 1, 2, -1 });
        True(Math.Abs(tri.CellQ[0] - 1) < 1e-12, "equilateral q " + tri.CellQ[0]);
        Equal(1L, tri.Summary.TriangleCount, "triangle");
        True(tri.VertexDelta.All(double.IsNaN), "boundary nodes have no delta");
        Equal(4L, square.Summary.EdgeCount, "edges");
        True(Math.Abs(square.Summary.EdgeLengthMean - 1) < 1e-15, "edge length");
        // No cells: statistics are NaN.
        var none = Quality.Evaluate(new double[] { 0, 0, 0 }, new int[0]);
        True(double.IsNaN(none.Summary.QMean), "no cells, NaN q");
        Equal(1L, none.Summary.IsolatedNodes, "isolated node");
    }

    private static void TestQualityErrors()
    {
        var nodes = new double[] { 0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 1, 0 };
        var nan = (double[])nodes.Clone();
        nan[7] = double.NaN;
        Fails(Status.InvalidArgument, "NaN", () => Quality.Evaluate(nan, new[] { 0, 1, 2, 3 }), "NaN node");
        Fails(Status.InvalidArgument, null, () => Quality.Evaluate(nodes, new[] { 0, 1, 2, 4 }), "index out of range");
        Fails(Status.InvalidArgument, null, () => Quality.Evaluate(nodes, new[] { 0, 1, -1, 3 }), "padding in the first three");
        Throws<ArgumentNullException>(() => Quality.Evaluate(null, new[] { 0, 1, 2, 3 }), "null nodes");
        Throws<ArgumentNullException>(() => Quality.Evaluate(nodes, null), "null cells");
        Throws<ArgumentException>(() => Quality.Evaluate(nodes, new[] { 0, 1, 2 }), "cells not a multiple of 4");
        Throws<ArgumentException>(() => Quality.Evaluate(nodes.Take(11).ToArray(), new[] { 0, 1, 2, 3 }), "nodes not a multiple of 3");
    }

    // ---- relaxation

    private static void TestRelaxTheGeneratedGridAgain()
    {
        using (var s = Surface.FromExample(Example.Patch, 12, 8))
        {
            var r = GridGenerator.Generate(s, Small());
            RelaxReport report;
            var o = RelaxOptions.Default();
            o.MaxIterations = 20;
            var relaxed = Relaxation.Relax(s, r.Nodes, r.Cells, r.Lines, o, null, out report);
            Equal(r.Nodes.Length, relaxed.Length, "node count kept");
            True(relaxed.All(x => !double.IsNaN(x) && !double.IsInfinity(x)), "finite");
            True(report.Iterations >= 1 && report.Iterations <= 20, "iterations " + report.Iterations);
            int calls = 0;
            Fails(Status.Cancelled, null, () => Relaxation.Relax(s, r.Nodes, r.Cells, r.Lines, o, (st, it, res) =>
            {
                calls++;
                Equal(Stage.Relaxation, st, "stage");
                return false;
            }), "cancel relax");
            Equal(1, calls, "relax callback calls");
            Throws<CallbackBoom>(() => Relaxation.Relax(s, r.Nodes, r.Cells, null, o, (st, it, res) => { throw new CallbackBoom("x"); }), "relax callback exception");
        }
    }
    // ---- the pending ABI 2 entry point (PendingAbi2.cs): real argument checks, then an honest failure

    private static void TestTrimAndAnchorNeedAbi2()
    {
        True(!PendingAbi2.IsAvailable, "ABI 2 entry point available with an ABI 1 binding");
        var square = new double[] { 0, 0, 0, 10, 0, 0, 10, 10, 0, 0, 10, 0 };
        var c = new GridConstraints { FirstIsOuter = true };
        True(c.IsEmpty, "new constraints are empty");
        c.Loops.Add(square);
        var e = Throws<AbiFeatureMissingException>(() => PendingAbi2.EnsureAvailable(c), "one loop");
        True(e.Message.StartsWith("trimming needs springgrid ABI 2", StringComparison.Ordinal), e.Message);
        True(e.Message.Contains("1 trim loop"), e.Message);
        Equal(2u, e.RequiredAbi, "required ABI"); Equal(1u, e.LoadedAbi, "loaded ABI");
        True(e is NotSupportedException, "a NotSupportedException");

        var anchors = new GridConstraints { Anchors = new double[] { 1, 2, 3 } };
        True(Throws<AbiFeatureMissingException>(() => PendingAbi2.EnsureAvailable(anchors), "anchors").Message.Contains("1 anchor"), "anchor count in message");

        // Bad input is reported as such, before the ABI.
        var twoPoints = new GridConstraints();
        twoPoints.Loops.Add(new double[] { 0, 0, 0, 1, 0, 0 });
        True(Throws<ArgumentException>(() => PendingAbi2.EnsureAvailable(twoPoints), "2-point loop").Message.Contains("at least 3"), "loop size message");
        var nan = new GridConstraints { Anchors = new[] { 0, double.NaN, 0 } };
        True(Throws<ArgumentException>(() => PendingAbi2.EnsureAvailable(nan), "NaN anchor").Message.Contains("NaN"), "NaN message");
        Throws<ArgumentException>(() => PendingAbi2.EnsureAvailable(new GridConstraints { Anchors = new double[] { 1, 2 } }), "anchors not x y z");
        Throws<ArgumentNullException>(() => PendingAbi2.EnsureAvailable(null), "null constraints");

        using (var s = Surface.FromExample(Example.Patch, 12, 8))
        {
            var r = GridGenerator.Generate(s, Small());
            Throws<ArgumentNullException>(() => PendingAbi2.TrimAndAnchor(null, r.Nodes, r.Cells, c), "null surface");
            Throws<ArgumentException>(() => PendingAbi2.TrimAndAnchor(s, r.Nodes, r.Cells.Take(5).ToArray(), c), "cells not 4-wide");
            var t = Throws<AbiFeatureMissingException>(() => PendingAbi2.TrimAndAnchor(s, r.Nodes, r.Cells, c), "trim a real grid");
            True(t.Message.StartsWith("trimming needs springgrid ABI 2", StringComparison.Ordinal), t.Message);
        }
    }
}
