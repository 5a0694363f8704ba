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

    private static void TestExamplesCarryTheLibrarysDefaults()
    {
        Equal(10, Examples.Count, "example count");
        var names = new List<string>();
        for (int i = 0; i < Examples.Count; i++)
        {
            var e = (Example)i;
            Equal(e, Examples.FromName(Examples.Name(e)), "name round trip " + i);
            names.Add(Examples.Name(e));
        }
        Equal("", Examples.Name((Example)99), "no name");
        Fails(Status.InvalidArgument, "sunvalley", () => Examples.FromName("torus"), "unknown name lists the names");
        Fails(Status.InvalidArgument, null, () => Examples.Options((Example)99), "unknown example");
        var o = Examples.Options(Example.SunValley);
        Equal(SizeMode.EdgeLength, o.Size, "sunvalley size");
        Equal(Topology.Ring, o.Topology, "sunvalley topology");
        Equal(Surface.GetExampleInfo(Example.SunValley).DefaultEdgeLength, o.EdgeLength, "sunvalley edge length");
        True(Examples.Inputs(Example.Patch).IsEmpty, "patch has no trims");
        Equal(TrimKind.Outline, Examples.Inputs(Example.PatchOutline).Trims[0].Kind, "outline kind");
        // Every example's grid with its own defaults, for scripts/example_grids.py (run.sh).
        var dump = Environment.GetEnvironmentVariable("SPRINGGRID_EXAMPLE_DUMP");
        if (dump == null) return;
        var lines = new List<string>();
        foreach (var n in names)
            lines.Add(GridHash.Line(n, Examples.Generate(Examples.FromName(n))));
        // scripts/example_grids.py's VARIANTS: the Sun Valley's own defaults with Uniform on.
        var uniform = Examples.Options(Example.SunValley);
        uniform.Uniform = true;
        using (var s = Surface.FromExample(Example.SunValley))
            lines.Add(GridHash.Line("sunvalley+uniform", GridGenerator.Generate(s, uniform)));
        File.WriteAllLines(dump, lines);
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
        Equal(5u, Library.ExpectedAbiVersion, "binding's ABI version");
    }

    private static void TestAbiMismatchIsAClearError()
    {
        var e = Throws<InvalidOperationException>(() => Library.CheckAbi(1), "ABI 1");
        True(e.Message.Contains("ABI version 1") && e.Message.Contains("ABI version 5"), e.Message);
        Throws<InvalidOperationException>(() => Library.CheckAbi(4), "ABI 4");
        Library.CheckAbi(5);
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
            // ABI 2
            { "sg_filter_options", typeof(SgFilterOptions) }, { "sg_grid_inputs", typeof(SgGridInputs) },
            { "sg_constraints", typeof(SgConstraints) }, { "sg_side_grouping", typeof(SgSideGrouping) },
        };
        // C arrays are spelled out as fields; the array's offset is its first element's.
        var rename = new Dictionary<string, string>
        {
            { "sg_corners.vertices", "v0" }, { "sg_lscm_options.pins", "pin0" }, { "sg_example_info.corners", "c0" },
            { "sg_side_grouping.counts", "c0" },
        };
        int checkedLines = 0;
        var seen = new HashSet<string>();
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
            seen.Add(p[0]);
        }
        True(checkedLines >= 86, "layout file too short: " + checkedLines + " lines");
        True(seen.SetEquals(types.Keys), "layout.c checks every mirrored struct");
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
        Equal(10000L, o.Relaxation.MaxIterations, "relaxation steps");
        Equal(280.0, o.Relaxation.Coefficients.Kg, "k_g"); Equal(9000.0, o.Relaxation.Coefficients.Kp, "k_p");
        Equal(27.0, o.Relaxation.Coefficients.Drag, "drag"); Equal(0.8, o.Relaxation.Coefficients.Fg, "f_g");
        Equal(1e-4, o.Relaxation.Tolerance, "tolerance");
        Equal(Solver.Verlet, o.NodeAdjustment.Solver, "node adjustment solver");
        True(o.Relaxation.StrictSurface && o.Relaxation.StrictCurves && o.Relaxation.StrictPoints, "strict");
        // ABI 2
        Equal(Topology.Auto, o.Topology, "topology");
        Equal(0.05, o.RingGridEdge, "ring grid edge");
        var f = FilterOptions.Default();
        foreach (var fo in new[] { f, o.Filter })
        {
            Equal(1.0 / 3.0, fo.RemoveAtMost, "remove at most"); Equal(3.0, fo.KeepAbove, "keep above");
            Equal(1.0, fo.TriangleKeepAbove, "triangle keep above");
            True(fo.RemoveEars && fo.CutCorners && double.IsPositiveInfinity(fo.EarKeepAbove), "ears and corners");
        }
        var gi = NativeMethods.sg_grid_inputs_default();
        var mine = new GridInputs();
        True(mine.IsEmpty && gi.trim_loop_count == UIntPtr.Zero && gi.anchor_count == UIntPtr.Zero
            && gi.trim_points == IntPtr.Zero && gi.anchor_nodes == IntPtr.Zero, "no inputs");
        Equal(gi.tolerance, mine.Tolerance, "GridInputs tolerance = sg_grid_inputs_default's");
        // Options survive the round trip to the C struct.
        o.Topology = Topology.Ring; o.RingGridEdge = 0.25; o.Filter.KeepAbove = 4; o.Filter.RemoveEars = false;
        var n = o.ToNative();
        True(n.topology == 2 && n.ring_grid_edge == 0.25 && n.filter.keep_above == 4 && n.filter.remove_ears == 0
            && n.filter.cut_corners == 1, "to native");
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
        Fails(Status.InvalidArgument, null, () => Surface.FromExample((Example)99), "unknown example");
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
        Fails(Status.InvalidArgument, null, () => Surface.GetExampleInfo((Example)99), "unknown example");
        // The ring has no corners.
        var ring = Surface.GetExampleInfo(Example.SunValley, 40, 10);
        SameInts(new[] { -1, -1, -1, -1 }, ring.Corners, "ring corners");
        True(ring.DefaultEdgeLength > 0, "ring edge length");
        using (var s = Surface.FromExample(Example.SunValley, 40, 10))
            Equal(2, s.BoundaryLoopCount, "ring boundary loops");
    }

    private static void TestLastErrorIsPerThread()
    {
        Fails(Status.InvalidArgument, null, () => Surface.FromExample((Example)99), "unknown example");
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

    private static void TestCleanGridHasNoQualityWarnings()
    {
        // the default patch grid: no folded or poor cells, on the surface, at its edge length (a
        // step limit, StepLimit, would not be a fault of the grid)
        var r = PatchResult();
        True(r.Warnings != null, "warnings list");
        True(!r.Warnings.Any(w => w.Code != WarningKind.StepLimit), string.Join("; ", r.Warnings));
        Equal((long)r.Warnings.Count, r.Report.WarningCount, "report's warning count");
    }

    private static void TestUnreachableEdgeLengthWarns()
    {
        using (var s = Surface.FromExample(Example.Patch, 30, 20))
        {
            var o = GenerateOptions.Default();
            o.Size = SizeMode.EdgeLength;
            o.EdgeLength = 1e9;
            var r = GridGenerator.Generate(s, o);
            var found = r.Warnings.Where(w => w.Code == WarningKind.EdgeLength).ToList();
            Equal(1, found.Count, "one edge-length warning among: " + string.Join("; ", r.Warnings));
            Equal("edge-length", found[0].Name, "name");
            True(found[0].Message.Trim().Length > 0, "message");
            Equal("edge-length: " + found[0].Message, found[0].ToString(), "ToString");
            Equal((long)r.Warnings.Count, r.Report.WarningCount, "report's warning count");
            True(r.NodeCount > 0, "still a result, not an error");
        }
        Equal("folded-cells", GridGenerator.WarningName((uint)WarningKind.FoldedCells), "name 1");
        Equal("step-limit", GridGenerator.WarningName((uint)WarningKind.StepLimit), "name 5");
        Equal("unknown", GridGenerator.WarningName(99), "unknown name");
    }

    private static void TestSolverReachesTheLibrary()
    {
        Equal(Solver.Multilevel, RelaxOptions.Default().Solver, "default solver");
        using (var s = Surface.FromExample(Example.Patch, 30, 20))
        {
            var o = GenerateOptions.Default();
            o.N = 8; o.M = 6;
            Equal(Solver.Multilevel, o.Relaxation.Solver, "default relaxation solver");
            Equal(Solver.Verlet, o.NodeAdjustment.Solver, "default node adjustment solver");
            var v = GridGenerator.Generate(s, o).Report;
            o.NodeAdjustment.Solver = Solver.Projective;
            o.Relaxation.Solver = Solver.Projective;
            var p = GridGenerator.Generate(s, o).Report;
            True(p.Relaxation.Iterations > 0 && p.NodeAdjustment.Iterations > 0, "projective ran");
            True(p.NodeAdjustment.Iterations != v.NodeAdjustment.Iterations
                 || p.Relaxation.Iterations != v.Relaxation.Iterations, "the solvers take different step counts");
            True(!(p.Relaxation.Converged && p.Relaxation.HitStepLimit), "converged runs did not hit the guard");
            o.Relaxation.Solver = (Solver)7;
            Fails(Status.InvalidArgument, "relaxation.solver", () => GridGenerator.Generate(s, o), "unknown solver");
        }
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
            // ABI 2: two boundary loops are a ring by default; asked for a patch, it is not one.
            Equal(2, holedSurface.BoundaryLoopCount, "boundary loops");
            var patch = Small();
            patch.Topology = Topology.Patch;
            Fails(Status.InvalidGeometry, "the surface has 2", () => GridGenerator.Generate(holedSurface, patch), "two boundary loops as a patch");
            var badTopology = Small();
            badTopology.Topology = (Topology)7;
            Fails(Status.InvalidArgument, null, () => GridGenerator.Generate(holedSurface, badTopology), "unknown topology");
        }
        // Three boundary loops are neither a patch nor a ring.
        SquareMesh(6, 6, 0, out xyz, out tris);
        var twoHoles = new List<int>();
        for (int t = 0; t < tris.Length / 3; t++)
            if (t != 14 && t != 15 && t != 56 && t != 57) twoHoles.AddRange(tris.Skip(3 * t).Take(3));
        using (var three = Surface.FromMesh(xyz, twoHoles.ToArray()))
        {
            Equal(3, three.BoundaryLoopCount, "boundary loops");
            Fails(Status.InvalidGeometry, "3 boundary loops", () => GridGenerator.Generate(three, Small()), "three boundary loops");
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
            Equal(Topology.Patch, r.Report.Topology, "a patch's topology");
            True(!double.IsNaN(r.Report.LscmAngleDistortion), "a patch's LSCM distortion");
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

    // ---- ABI 2: side groupings and three-sided surfaces

    private static void TestSideGroupingAndThreeSided()
    {
        using (var s = Surface.FromExample(Example.SevenSided, 0, 0))
        {
            var o = GenerateOptions.Default();
            Equal(null, o.SideCounts, "no grouping by default");
            o.Size = SizeMode.EdgeLength;
            o.EdgeLength = 3.0;
            o.SideCounts = new[] { 2, 1, 2, 2 };
            var r = GridGenerator.Generate(s, o);
            True(r.Summary.QMean > 0.97, "q mean " + r.Summary.QMean);
            o.SideCounts = new[] { 2, 1, 2, 3 };
            Fails(Status.InvalidArgument, "adding up to 7", () => GridGenerator.Generate(s, o), "a grouping of 8 on 7 curves");
            o.SideCounts = new[] { 2, 1, 2 };
            Throws<ArgumentException>(() => GridGenerator.Generate(s, o), "three counts");
        }
        using (var s = Surface.FromExample(Example.ThreeSided, 40, 0))
        {
            var o = GenerateOptions.Default();
            o.Size = SizeMode.EdgeLength;
            o.EdgeLength = 3.0;
            var r = GridGenerator.Generate(s, o);
            Equal(Topology.ThreeSided, r.Report.Topology, "three-sided by detection");
            True(r.Summary.QMean > 0.98, "q mean " + r.Summary.QMean);
            Equal(0L, r.Summary.SingularVertices, "singular vertices");
        }
    }

    // ---- ABI 2: rings

    private static void TestSunValleyRing()
    {
        using (var s = Surface.FromExample(Example.SunValley, 80, 20))
        {
            Equal(2, s.BoundaryLoopCount, "two boundary loops");
            var o = GenerateOptions.Default();
            o.Size = SizeMode.EdgeLength;
            o.EdgeLength = 5.0;
            var r = GridGenerator.Generate(s, o);
            Equal(Topology.Ring, r.Report.Topology, "topology");
            True(r.Summary.QMean > 0.98, "q mean " + r.Summary.QMean);
            Equal(0L, r.Summary.SingularVertices, "singular vertices");
            True(double.IsNaN(r.Report.LscmAngleDistortion), "no LSCM on a ring: NaN distortion, got " + r.Report.LscmAngleDistortion);
            // Asking for the ring explicitly gives the same grid, bit for bit.
            o.Topology = Topology.Ring;
            BitsEqual(r.Nodes, GridGenerator.Generate(s, o).Nodes, "topology ring = auto");
            o.Topology = Topology.Patch;
            Fails(Status.InvalidGeometry, null, () => GridGenerator.Generate(s, o), "a ring as a patch");
            o.Topology = Topology.Auto;
            o.RingGridEdge = -1;
            Fails(Status.InvalidArgument, "ring_grid_edge", () => GridGenerator.Generate(s, o), "negative ring_grid_edge");
        }
    }

    // ---- ABI 5: uniform member lengths

    private static void TestUniformLengths()
    {
        // Off by default, and off in the report: beta 0.
        var d = GenerateOptions.Default();
        Equal(false, d.Uniform, "uniform off by default");
        Equal((byte)0, d.ToNative().uniform, "uniform off in the native struct");
        var o = Examples.Options(Example.SunValley);
        Equal(false, o.Uniform, "the Sun Valley's own options: uniform off");
        Equal(Pattern.M4, o.Pattern, "the Sun Valley's pattern");
        using (var s = Surface.FromExample(Example.SunValley))
        {
            var plain = GridGenerator.Generate(s, o);
            Equal(0, plain.Report.UniformTurn, "off: turn 0");
            Equal(0.0, plain.Report.UniformBeta, "off: beta 0");
            // On: a cone of -2 lattice units (2/3 of a turn) round the ring, members far more even.
            o.Uniform = true;
            Equal((byte)1, o.ToNative().uniform, "uniform on in the native struct");
            var uniform = GridGenerator.Generate(s, o);
            Equal(Topology.Ring, uniform.Report.Topology, "ring");
            Equal(-2, uniform.Report.UniformTurn, "the Sun Valley's cone");
            True(Math.Abs(uniform.Report.UniformBeta - 2.0 / 3.0) < 1e-12, "beta " + uniform.Report.UniformBeta);
            Equal(0L, uniform.Summary.SingularVertices, "no irregular node");
            double cvPlain = Schedule.Compute(plain).Summary.LengthCv, cvUniform = Schedule.Compute(uniform).Summary.LengthCv;
            True(cvUniform < cvPlain && cvUniform <= 0.12 && cvPlain > 0.3, "member cv " + cvUniform + " against the default's " + cvPlain);
            // With planar quads (M1, where planar alone is fine): refused, naming planar.
            o.Pattern = Pattern.M1;
            o.Planar = 0.001;
            Fails(Status.InvalidArgument, "planar", () => GridGenerator.Generate(s, o), "uniform with planar");
            o.Planar = 0;
            o.SizeControl = true;
            Fails(Status.InvalidArgument, "size_control", () => GridGenerator.Generate(s, o), "uniform with size control");
        }
        // A patch's lattice is flat.
        using (var s = Surface.FromExample(Example.Patch, 30, 20))
        {
            var p = GenerateOptions.Default();
            p.Size = SizeMode.EdgeLength;
            p.EdgeLength = 3.0;
            p.Uniform = true;
            var r = GridGenerator.Generate(s, p);
            True(r.Report.Topology == Topology.Patch && r.Report.UniformTurn == 0 && r.Report.UniformBeta == 1.0, "flat patch lattice");
        }
    }

    // ---- ABI 2: trims and anchors through sg_generate_with

    private const double HoleX = 6.0, HoleY = 4.0, HoleR = 2.0;

    /// <summary>The plate z of tests/c's square_mesh(24, 16) scaled by 1/2: 12 x 8.</summary>
    private static double PlateZ(double x, double y) { return 0.05 * Math.Sin(0.7 * 2 * x) * Math.Cos(0.5 * 2 * y); }

    private static Surface Plate()
    {
        double[] xyz; int[] tris;
        SquareMesh(24, 16, 0.05, out xyz, out tris);
        for (int k = 0; k < xyz.Length; k += 3) { xyz[k] *= 0.5; xyz[k + 1] *= 0.5; }
        return Surface.FromMesh(xyz, tris);
    }

    private static double[] Circle(int k = 48)
    {
        var c = new double[3 * k];
        for (int i = 0; i < k; i++)
        {
            double a = 2.0 * 3.14159265358979 * i / k;
            double x = HoleX + HoleR * Math.Cos(a), y = HoleY + HoleR * Math.Sin(a);
            c[3 * i] = x; c[3 * i + 1] = y; c[3 * i + 2] = PlateZ(x, y);
        }
        return c;
    }

    private static readonly double[] AnchorPoint = { 2.02, 2.03, 0.05 * Math.Sin(0.7 * 4.04) * Math.Cos(0.5 * 4.06) };

    private static GridInputs HoleAndAnchor()
    {
        return new GridInputs().AddTrim(Circle(), TrimKind.Hole).AddAnchor((double[])AnchorPoint.Clone());
    }

    private static GenerateOptions PlateOptions()
    {
        var o = GenerateOptions.Default();
        o.Size = SizeMode.EdgeLength;
        o.EdgeLength = 0.5;
        return o;
    }

    private static void TestPlateWithAHoleAndAnAnchor()
    {
        using (var s = Plate())
        {
            var stages = new List<Stage>();
            var r = GridGenerator.Generate(s, PlateOptions(), HoleAndAnchor(), (st, it, res) =>
            {
                if (stages.Count == 0 || stages[stages.Count - 1] != st) stages.Add(st);
                return true;
            });
            int inside = 0, anchored = 0;
            for (int i = 0; i < r.NodeCount; i++)
            {
                double dx = r.Nodes[3 * i] - HoleX, dy = r.Nodes[3 * i + 1] - HoleY;
                if (Math.Sqrt(dx * dx + dy * dy) < HoleR - 0.01) inside++;
                double ax = r.Nodes[3 * i] - AnchorPoint[0], ay = r.Nodes[3 * i + 1] - AnchorPoint[1];
                if (Math.Sqrt(ax * ax + ay * ay) < 1e-3) anchored++;
            }
            Equal(0, inside, "nodes inside the hole");
            Equal(1, anchored, "nodes on the anchor");
            True(r.Summary.QMin > 0.3 && r.Summary.QMean > 0.95, "q min " + r.Summary.QMin + ", q mean " + r.Summary.QMean);
            Equal(r.NodeCount, r.VertexDelta.Length, "delta per node");
            Equal(r.CellCount, r.CellQ.Length, "q per cell");
            // Filtering comes between connection and relaxation in time.
            SameInts(new[] { 0, 1, 2, 3, 6, 4, 5 }, stages.Select(x => (int)x).ToArray(), "stages with a trim");

            // Empty inputs are sg_generate's grid (through sg_generate_with), null is sg_generate itself.
            var plain = GridGenerator.Generate(s, PlateOptions());
            BitsEqual(plain.Nodes, GridGenerator.Generate(s, PlateOptions(), new GridInputs()).Nodes, "empty inputs");
            BitsEqual(plain.Nodes, GridGenerator.Generate(s, PlateOptions(), (GridInputs)null).Nodes, "null inputs");
            True(plain.NodeCount > r.NodeCount, "the hole removed nodes");

            // An outline keeps only the grid inside it.
            var outline = new GridInputs().AddTrim(Circle(), TrimKind.Outline);
            var disc = GridGenerator.Generate(s, PlateOptions(), outline);
            for (int i = 0; i < disc.NodeCount; i++)
            {
                double dx = disc.Nodes[3 * i] - HoleX, dy = disc.Nodes[3 * i + 1] - HoleY;
                True(Math.Sqrt(dx * dx + dy * dy) < HoleR + 0.01, "node " + i + " outside the outline");
            }
            // An anchor at a named matrix node instead of the nearest one.
            var named = new GridInputs().AddAnchor((double[])AnchorPoint.Clone(), 2, 3);
            var rn = GridGenerator.Generate(s, PlateOptions(), named);
            True(Enumerable.Range(0, rn.NodeCount).Any(i => Math.Abs(rn.Nodes[3 * i] - AnchorPoint[0]) < 1e-3
                && Math.Abs(rn.Nodes[3 * i + 1] - AnchorPoint[1]) < 1e-3), "a node on the named anchor");
        }
    }

    private static void TestCancelAtTheFilteringStage()
    {
        using (var s = Plate())
        {
            int seen = 0;
            var after = new List<Stage>();
            Fails(Status.Cancelled, null, () => GridGenerator.Generate(s, PlateOptions(), HoleAndAnchor(), (st, it, res) =>
            {
                if (seen > 0) after.Add(st);
                if (st != Stage.Filtering) return true;
                seen++;
                return false;
            }), "cancel at filtering");
            Equal(1, seen, "filtering callbacks");
            Equal(0, after.Count, "callbacks after the cancel");
            // A throwing callback at the filtering stage is rethrown as itself.
            Throws<CallbackBoom>(() => GridGenerator.Generate(s, PlateOptions(), HoleAndAnchor(), (st, it, res) =>
            {
                if (st == Stage.Filtering) throw new CallbackBoom("filtering");
                return true;
            }), "throw at filtering");
        }
    }

    private static void TestGridInputErrors()
    {
        using (var s = Plate())
        {
            var o = PlateOptions();
            Action<string, Status, string, Action<GridInputs>> bad = (what, status, text, change) =>
            {
                var i = HoleAndAnchor();
                change(i);
                Fails(status, text, () => GridGenerator.Generate(s, o, i), what);
            };
            bad("NaN trim point", Status.InvalidArgument, "NaN", i => i.Trims[0].Points[4] = double.NaN);
            bad("infinite trim point", Status.InvalidArgument, null, i => i.Trims[0].Points[4] = double.PositiveInfinity);
            bad("NaN anchor", Status.InvalidArgument, "NaN", i => i.Anchors[0].Point[1] = double.NaN);
            bad("2-point loop", Status.InvalidArgument, "at least 3", i => i.AddTrim(new double[] { 1, 1, 0, 2, 1, 0 }));
            bad("unknown kind", Status.InvalidArgument, "kind 7", i => i.Trims[0].Kind = (TrimKind)7);
            bad("trim off the surface", Status.InvalidGeometry, "leaves the surface", i => i.Trims[0].Points[4] += 5.0);
            bad("figure eight", Status.InvalidGeometry, "cross", i =>
            {
                i.Trims[0].Points = new double[] { 4, 2, 0, 8, 6, 0, 8, 2, 0, 4, 6, 0 };
                i.Tolerance = 1.0;
            });
            bad("anchor far from the surface", Status.InvalidGeometry, "from the surface", i => i.Anchors[0].Point = new double[] { 2, 2, 40 });
            bad("negative tolerance", Status.InvalidArgument, "tolerance", i => i.Tolerance = -1.0);
            bad("NaN tolerance", Status.InvalidArgument, "tolerance", i => i.Tolerance = double.NaN);
            bad("a hole over everything", Status.InvalidGeometry, "cells were removed", i =>
            {
                i.Trims[0].Points = new double[] { -1, -1, 0, 13, -1, 0, 13, 9, 0, -1, 9, 0 };
                i.Tolerance = 10.0;
            });
            Fails(Status.InvalidArgument, "tolerance", () => GridGenerator.Generate(s, o, new GridInputs { Tolerance = -1 }), "bad tolerance, no trims");

            // Loop sizes that do not add up cannot be built from GridInputs; the flat arrays can.
            var flat = HoleAndAnchor().Flatten();
            flat.LoopSizes[0] -= 1;
            Fails(Status.InvalidArgument, "add up", () => GridGenerator.Generate(s, o, flat, null), "sizes not adding up");

            // Managed argument errors, before any native call.
            Throws<ArgumentNullException>(() => GridGenerator.Generate(s, o, new GridInputs().AddTrim(null)), "null loop");
            Throws<ArgumentNullException>(() => GridGenerator.Generate(s, o, new GridInputs().AddAnchor(null)), "null anchor");
            Throws<ArgumentException>(() => GridGenerator.Generate(s, o, new GridInputs().AddTrim(new double[] { 1, 2, 3, 4 })), "loop not x y z");
            Throws<ArgumentException>(() => GridGenerator.Generate(s, o, new GridInputs().AddAnchor(new double[] { 1, 2 })), "anchor not x y z");
            Throws<ArgumentNullException>(() => GridGenerator.Generate(null, o, HoleAndAnchor()), "null surface");
            // The library stays usable, and the same surface gives the same trimmed grid.
            True(GridGenerator.Generate(s, o, HoleAndAnchor()).NodeCount > 0, "generate after errors");
        }
    }

    // ---- ABI 2: the filter on its own

    /// <summary>tests/c's test_rings_trims_anchors: 4 x 4 unit quads (nodes row by row, uv = xy).</summary>
    private static void QuadGrid(out double[] nodes, out int[] cells, out double[] uv)
    {
        nodes = new double[3 * 25];
        uv = new double[2 * 25];
        for (int j = 0; j < 5; j++)
            for (int i = 0; i < 5; i++)
            {
                int v = 5 * j + i;
                nodes[3 * v] = i; nodes[3 * v + 1] = j;
                uv[2 * v] = i; uv[2 * v + 1] = j;
            }
        var c = new List<int>();
        for (int j = 0; j < 4; j++)
            for (int i = 0; i < 4; i++)
            {
                int a = 5 * j + i;
                c.AddRange(new[] { a, a + 1, a + 6, a + 5 });
            }
        cells = c.ToArray();
    }

    /// <summary>A hole over [0.9, 3.1]²: the middle four cells wholly, the rest by a 0.1-wide strip.</summary>
    private static readonly double[] SquareHoleUv = { 0.9, 0.9, 3.1, 0.9, 3.1, 3.1, 0.9, 3.1 };

    private static void TestFilterAQuadGridWithASquareHole()
    {
        double[] nodes, uv; int[] cells;
        QuadGrid(out nodes, out cells, out uv);
        var r = Filtering.Filter(nodes, cells, null, uv, new[] { new TrimLoop(SquareHoleUv) });
        Equal(12, r.CellCount, "cells kept");
        Equal(24, r.NodeCount, "nodes kept");
        Equal(24, r.NodeOrigin.Length, "node origins");
        Equal(0, r.NodeOrigin[0], "origin of node 0");
        Equal(13, r.NodeOrigin[12], "node 12, the centre, is gone");
        for (int i = 0; i < r.NodeCount; i++)
            for (int k = 0; k < 3; k++)
                Equal(nodes[3 * r.NodeOrigin[i] + k], r.Nodes[3 * i + k], "kept node " + i + " is its origin");
        Equal(24, r.TrimLoop.Length, "trim loop per node");
        Equal(8, r.TrimLoop.Count(l => l == 0), "nodes on the trim");
        True(r.TrimLoop.All(l => l == 0 || l == -1), "trim loops 0 or -1");
        Equal(-1, r.TrimLoop[0], "node 0 is on no trim");
        Equal(16, r.Ratios.Length, "a ratio per input cell");
        True(Math.Abs(r.Ratios[0] - 99.0) < 1e-9, "corner cell ratio " + r.Ratios[0]);
        Equal(0.0, r.Ratios[5], "a cell wholly in the hole");
        True(r.Cells.All(c => c >= -1 && c < 24), "cells index the kept nodes");
        Equal(0, r.Lines.Length, "no lines in, none out");
        // The filtered grid is a valid grid.
        Equal(12L, Quality.Evaluate(r.Nodes, r.Cells).Summary.QuadCount, "12 quads");

        // Outline: only the middle.
        var inner = Filtering.Filter(nodes, cells, null, uv, new[] { new TrimLoop(SquareHoleUv, TrimKind.Outline) });
        Equal(4, inner.CellCount, "cells inside the outline");
        // Lines are carried over.
        var lines = new[] { 0, 1, 2, 5, 6, 7, 11, 12, 13 };
        var withLines = Filtering.Filter(nodes, cells, lines, uv, new[] { new TrimLoop(SquareHoleUv) });
        True(withLines.Lines.Length > 0 && withLines.Lines.Length < lines.Length, "lines through the removed centre go: " + withLines.Lines.Length / 3);
        // No loops keeps everything.
        Equal(16, Filtering.Filter(nodes, cells, null, uv, new TrimLoop[0]).CellCount, "no loops");
        // A periodic plane: the same hole shifted by one period gives the same result.
        var shifted = (double[])SquareHoleUv.Clone();
        for (int k = 0; k < shifted.Length; k += 2) shifted[k] += 10.0;
        Equal(12, Filtering.Filter(nodes, cells, null, uv, new[] { new TrimLoop(shifted) }, 10.0).CellCount, "hole one period away");
    }

    private static void TestFilterErrors()
    {
        double[] nodes, uv; int[] cells;
        QuadGrid(out nodes, out cells, out uv);
        var hole = new[] { new TrimLoop(SquareHoleUv) };
        Fails(Status.InvalidArgument, "node_count", () => Filtering.Filter(nodes, cells, null, uv.Take(48).ToArray(), hole), "24 uv for 25 nodes");
        Fails(Status.InvalidArgument, "period", () => Filtering.Filter(nodes, cells, null, uv, hole, -2.0), "negative period");
        Fails(Status.InvalidArgument, null, () => Filtering.Filter(nodes, cells, null, uv, hole, double.NaN), "NaN period");
        Fails(Status.InvalidArgument, "kind 7", () => Filtering.Filter(nodes, cells, null, uv, new[] { new TrimLoop(SquareHoleUv, (TrimKind)7) }), "unknown kind");
        var nanUv = (double[])uv.Clone();
        nanUv[7] = double.NaN;
        Fails(Status.InvalidArgument, null, () => Filtering.Filter(nodes, cells, null, nanUv, hole), "NaN uv");
        Fails(Status.InvalidArgument, "at least 3", () => Filtering.Filter(nodes, cells, null, uv, new[] { new TrimLoop(new[] { 0.5, 0.5, 2.5, 2.5 }) }), "2-point loop");
        var cross = new[] { 0.9, 0.9, 3.1, 3.1, 3.1, 0.9, 0.9, 3.1 };
        Fails(Status.InvalidGeometry, null, () => Filtering.Filter(nodes, cells, null, uv, new[] { new TrimLoop(cross) }), "crossing loop");
        Fails(Status.InvalidGeometry, null, () => Filtering.Filter(nodes, cells, null, uv, new[] { new TrimLoop(new[] { -1.0, -1, 5, -1, 5, 5, -1, 5 }) }), "a hole over everything");
        var fo = FilterOptions.Default();
        fo.KeepAbove = 0.1;
        Fails(Status.InvalidArgument, null, () => Filtering.Filter(nodes, cells, null, uv, hole, 0, fo), "keep_above below remove_at_most");
        Throws<ArgumentNullException>(() => Filtering.Filter(nodes, cells, null, null, hole), "null uv");
        Throws<ArgumentNullException>(() => Filtering.Filter(nodes, cells, null, uv, null), "null loops");
        Throws<ArgumentNullException>(() => Filtering.Filter(null, cells, null, uv, hole), "null nodes");
        Throws<ArgumentNullException>(() => Filtering.Filter(nodes, cells, null, uv, new[] { new TrimLoop(null) }), "null loop points");
        Throws<ArgumentException>(() => Filtering.Filter(nodes, cells, null, uv.Take(49).ToArray(), hole), "uv not u v");
        Throws<ArgumentException>(() => Filtering.Filter(nodes, cells, null, uv, new[] { new TrimLoop(new[] { 1.0, 2, 3 }) }), "loop not u v");
        Fails(Status.InvalidArgument, null, () => Filtering.Filter(nodes, cells.Take(60).Concat(new[] { 0, 1, 2, 99 }).ToArray(), null, uv, hole), "cell out of range");
    }

    // ---- relaxation with curve and point constraints (sg_constraints)

    private static void TestRelaxTheFilteredGridWithItsTrimNodesOnTheLoop()
    {
        // The flat 4 x 4 plate; its grid filtered by the square hole; relaxed with the 8 trim
        // nodes held on the hole's loop (as a closed polyline) and node 0 at a point.
        double[] xyz; int[] tris;
        SquareMesh(4, 4, 0, out xyz, out tris);
        double[] nodes, uv; int[] cells;
        QuadGrid(out nodes, out cells, out uv);
        var f = Filtering.Filter(nodes, cells, null, uv, new[] { new TrimLoop(SquareHoleUv) });
        var loop3d = new double[12];
        for (int k = 0; k < 4; k++) { loop3d[3 * k] = SquareHoleUv[2 * k]; loop3d[3 * k + 1] = SquareHoleUv[2 * k + 1]; }
        var c = new RelaxConstraints { NodeCurve = f.TrimLoop };
        Equal(0, c.AddClosedCurve(loop3d), "curve index");
        Equal(15, c.Curves[0].Length, "closed: the first point repeated");
        var target = new double[] { 0.1, 0.05, 0 };
        c.HoldNode(0, target);
        var o = RelaxOptions.Default();
        o.MaxIterations = 200;
        using (var s = Surface.FromMesh(xyz, tris))
        {
            RelaxReport report;
            var relaxed = Relaxation.Relax(s, f.Nodes, f.Cells, f.Lines, c, o, null, out report);
            Equal(f.Nodes.Length, relaxed.Length, "node count kept");
            for (int i = 0; i < f.NodeCount; i++)
            {
                if (f.TrimLoop[i] != 0) continue;
                double x = relaxed[3 * i], y = relaxed[3 * i + 1];
                // On the square's boundary: within [0.9, 3.1]² and on one of its sides.
                double side = Math.Min(Math.Min(Math.Abs(x - 0.9), Math.Abs(x - 3.1)), Math.Min(Math.Abs(y - 0.9), Math.Abs(y - 3.1)));
                True(side < 1e-9 && x > 0.9 - 1e-9 && x < 3.1 + 1e-9 && y > 0.9 - 1e-9 && y < 3.1 + 1e-9,
                    "trim node " + i + " at (" + x + ", " + y + ") is off the loop");
            }
            for (int k = 0; k < 3; k++) True(Math.Abs(relaxed[k] - target[k]) < 1e-9, "node 0 held at its point");
            // Without the constraints the trim nodes move off the loop's lines.
            var free = Relaxation.Relax(s, f.Nodes, f.Cells, null, o, null, out report);
            True(Enumerable.Range(0, f.NodeCount).Any(i => f.TrimLoop[i] == 0 && Math.Abs(free[3 * i] - relaxed[3 * i]) + Math.Abs(free[3 * i + 1] - relaxed[3 * i + 1]) > 1e-3),
                "the constraints made a difference");

            // Constraints that do not fit the grid: the library's messages.
            var shortNodeCurve = new RelaxConstraints { NodeCurve = f.TrimLoop.Take(5).ToArray() };
            shortNodeCurve.AddClosedCurve(loop3d);
            Fails(Status.InvalidArgument, "for 5 nodes", () => Relaxation.Relax(s, f.Nodes, f.Cells, null, shortNodeCurve, o, null, out report), "node_curve too short");
            var unknownCurve = new RelaxConstraints { NodeCurve = f.TrimLoop.Select(l => l == 0 ? 3 : -1).ToArray() };
            unknownCurve.AddClosedCurve(loop3d);
            Fails(Status.InvalidArgument, null, () => Relaxation.Relax(s, f.Nodes, f.Cells, null, unknownCurve, o, null, out report), "unknown curve");
            var onePoint = new RelaxConstraints();
            onePoint.AddCurve(new double[] { 1, 1, 0 });
            onePoint.NodeCurve = Enumerable.Repeat(-1, f.NodeCount).ToArray();
            onePoint.NodeCurve[1] = 0;
            Fails(Status.InvalidArgument, null, () => Relaxation.Relax(s, f.Nodes, f.Cells, null, onePoint, o, null, out report), "1-point curve");
            var farNode = new RelaxConstraints();
            farNode.HoldNode(500, target);
            Fails(Status.InvalidArgument, null, () => Relaxation.Relax(s, f.Nodes, f.Cells, null, farNode, o, null, out report), "point node out of range");
            var nanTarget = new RelaxConstraints();
            nanTarget.HoldNode(0, new[] { 0, double.NaN, 0 });
            Fails(Status.InvalidArgument, "not finite", () => Relaxation.Relax(s, f.Nodes, f.Cells, null, nanTarget, o, null, out report), "NaN target");
            Throws<ArgumentException>(() => new RelaxConstraints().HoldNode(0, new double[] { 1, 2 }), "target not x y z");
            Throws<ArgumentException>(() => new RelaxConstraints().AddCurve(new double[] { 1, 2 }), "curve not x y z");
            // Empty constraints are no constraints: the same nodes as without, bit for bit.
            BitsEqual(free, Relaxation.Relax(s, f.Nodes, f.Cells, null, new RelaxConstraints(), o, null, out report), "empty constraints");
            // Cancellation and a throwing callback, through the constrained call.
            Fails(Status.Cancelled, null, () => Relaxation.Relax(s, f.Nodes, f.Cells, null, c, o, (st, it, res) => false, out report), "cancel");
            Throws<CallbackBoom>(() => Relaxation.Relax(s, f.Nodes, f.Cells, null, c, o, (st, it, res) => { throw new CallbackBoom("x"); }, out report), "boom");
        }
    }
}
