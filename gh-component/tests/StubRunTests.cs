// Runs the plugin's components under Mono against the SDK stand-ins' minimal runtime behaviour
// (gh-component/sdk-stubs) and the real libspringgrid: the same self-contained runner as
// BindingTests.cs (every static Test* method runs; last line "N passed, M failed").
//
// What this proves: every component's constructor registers its parameters without throwing (the
// (Param_Integer) casts of RegisterInputParams hit integer inputs); Grid Quality's and Flatten's
// SolveInstance read only inputs that exist with the access they were registered with, write only
// outputs that exist with theirs, pass the mesh through Geometry/MeshArrays to the binding and
// back, and turn bad input into an Error runtime message with no output. What it cannot prove:
// anything Grasshopper itself does (wires, default values of unwired inputs, data trees,
// previews, the Rhino document), Rhino's meshing and Brep code (the stand-ins throw there, so
// Spring Grid, Relax Grid and Trim Grid are constructed but not solved), and that the real SDK
// behaves like the stand-ins beyond the signatures tests/check_sdk_stubs.py checks.
using System;
using System.Collections;
using System.Collections.Generic;
using System.Drawing;
using System.Linq;
using System.Reflection;
using Grasshopper.Kernel;
using Grasshopper.Kernel.Parameters;
using Rhino.Geometry;
using SpringGrid.Grasshopper.Components;

internal sealed class StubRunFailure : Exception
{
    public StubRunFailure(string message) : base(message) { }
}

/// <summary>What Grasshopper hands SolveInstance: inputs set by the test, outputs recorded. Every
/// call is held against the component's registered parameters (index and access).</summary>
internal sealed class DataAccess : IGH_DataAccess
{
    private readonly GH_Component component;
    public readonly Dictionary<int, object> Inputs = new Dictionary<int, object>();
    public readonly Dictionary<int, object> Outputs = new Dictionary<int, object>();

    public DataAccess(GH_Component component) { this.component = component; }

    private void Expect(List<IGH_Param> list, int index, GH_ParamAccess access, string call)
    {
        if (index < 0 || index >= list.Count)
            throw new StubRunFailure(call + "(" + index + "): the component has " + list.Count + " such parameters");
        if (list[index].Access != access)
            throw new StubRunFailure(call + "(" + index + ") on a parameter registered with access " + list[index].Access);
    }

    public bool GetData<T>(int index, ref T destination)
    {
        Expect(component.Params.Input, index, GH_ParamAccess.item, "GetData");
        object v;
        if (!Inputs.TryGetValue(index, out v)) return false;
        destination = (T)v;
        return true;
    }

    public bool GetDataList<T>(int index, List<T> list)
    {
        Expect(component.Params.Input, index, GH_ParamAccess.list, "GetDataList");
        object v;
        if (!Inputs.TryGetValue(index, out v)) return false;
        list.AddRange(((IEnumerable)v).Cast<T>());
        return true;
    }

    public bool SetData(int paramIndex, object data)
    {
        Expect(component.Params.Output, paramIndex, GH_ParamAccess.item, "SetData");
        Outputs[paramIndex] = data;
        return true;
    }

    public bool SetDataList(int paramIndex, IEnumerable data)
    {
        Expect(component.Params.Output, paramIndex, GH_ParamAccess.list, "SetDataList");
        Outputs[paramIndex] = data.Cast<object>().ToList();
        return true;
    }
}

internal static class StubRunTests
{
    private static int Main()
    {
        int passed = 0, failed = 0;
        var tests = typeof(StubRunTests).GetMethods(BindingFlags.Static | BindingFlags.NonPublic | BindingFlags.Public)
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
        return failed == 0 && passed > 0 ? 0 : 1;
    }

    private static void True(bool cond, string what)
    {
        if (!cond) throw new StubRunFailure(what);
    }

    private static void Equal<T>(T want, T got, string what)
    {
        if (!EqualityComparer<T>.Default.Equals(want, got)) throw new StubRunFailure(what + ": expected " + want + ", got " + got);
    }

    private static void Near(double want, double got, double tol, string what)
    {
        if (!(Math.Abs(want - got) <= tol)) throw new StubRunFailure(what + ": expected " + want.ToString("R") + ", got " + got.ToString("R"));
    }

    /// <summary>SolveInstance is protected, as in Grasshopper (which calls it from ComputeData).</summary>
    private static DataAccess Solve(GH_Component c, Dictionary<int, object> inputs)
    {
        c.ClearRuntimeMessages();
        var da = new DataAccess(c);
        foreach (var kv in inputs) da.Inputs[kv.Key] = kv.Value;
        var solve = c.GetType().GetMethod("SolveInstance", BindingFlags.Instance | BindingFlags.NonPublic);
        try
        {
            solve.Invoke(c, new object[] { da });
        }
        catch (TargetInvocationException e)
        {
            throw e.InnerException;
        }
        return da;
    }

    private static string Messages(GH_Component c)
    {
        return string.Join(" | ", new[] { GH_RuntimeMessageLevel.Error, GH_RuntimeMessageLevel.Warning, GH_RuntimeMessageLevel.Remark }
            .SelectMany(l => c.RuntimeMessages(l).Select(m => l + ": " + m)));
    }

    /// <summary>A (k+1) x (k+1) lattice of unit squares in the plane z = 0, as quads or as
    /// triangles (each square split along its diagonal from the lower left).</summary>
    private static Mesh Lattice(int k, bool triangles)
    {
        var m = new Mesh();
        for (int j = 0; j <= k; j++)
            for (int i = 0; i <= k; i++) m.Vertices.Add(i, j, 0);
        for (int j = 0; j < k; j++)
            for (int i = 0; i < k; i++)
            {
                int a = j * (k + 1) + i, b = a + 1, c = b + k + 1, d = a + k + 1;
                if (triangles) { m.Faces.AddFace(a, b, c); m.Faces.AddFace(a, c, d); }
                else m.Faces.AddFace(a, b, c, d);
            }
        return m;
    }

    private static List<double> Numbers(object o)
    {
        return ((List<object>)o).Select(x => (double)x).ToList();
    }

    // ---- registration

    public static void TestEveryComponentRegistersItsParameters()
    {
        // Counts from the components' RegisterInputParams/RegisterOutputParams; the six shared
        // relaxation inputs come from SpringGridComponentBase.RegisterRelaxInputs.
        var expected = new Dictionary<GH_Component, int[]>
        {
            { new SpringGridComponent(), new[] { 9 + 6 + 1, 11 } },
            { new RelaxGridComponent(), new[] { 3 + 6, 7 } },
            { new TrimGridComponent(), new[] { 5, 4 } },
            { new FlattenComponent(), new[] { 2, 4 } },
            { new GridQualityComponent(), new[] { 4, 8 + 10 } },
        };
        var guids = new HashSet<Guid>();
        foreach (var kv in expected)
        {
            var c = kv.Key;
            Equal(kv.Value[0], c.Params.Input.Count, c.Name + " inputs");
            Equal(kv.Value[1], c.Params.Output.Count, c.Name + " outputs");
            Equal("SpringGrid", c.Category, c.Name + " category");
            True(guids.Add(c.ComponentGuid), c.Name + " has its own ComponentGuid");
            True(c.Params.Output.All(p => !p.Optional), c.Name + ": outputs are not optional");
        }
        var sg = expected.Keys.OfType<SpringGridComponent>().Single();
        True(sg.Params.Input[4] is Param_Integer && sg.Params.Input[8] is Param_Integer, "Pattern and Topology are integer inputs");
        True(sg.Params.Input[3].Optional && sg.Params.Input[6].Optional, "Edge length and Anchors are optional");
        Equal(GH_ParamAccess.list, sg.Params.Input[6].Access, "Anchors access");
        // Uniform (ABI 5) comes after the six relaxation inputs: the others keep their places.
        True(sg.Params.Input[15].Optional && !(sg.Params.Input[15] is Param_Integer), "Uniform is the last input, optional");
        Equal(GH_ParamAccess.item, sg.Params.Input[15].Access, "Uniform access");
    }

    public static void TestIconsAreEmbeddedAsTheComponentsLoadThem()
    {
        // run.sh embeds Icons/*.png under the csproj's LogicalName; Icon is protected, as in Grasshopper.
        var icon = typeof(GH_DocumentObject).GetProperty("Icon", BindingFlags.Instance | BindingFlags.NonPublic);
        foreach (GH_Component c in new GH_Component[] { new SpringGridComponent(), new RelaxGridComponent(), new TrimGridComponent(), new FlattenComponent(), new GridQualityComponent() })
        {
            var b = (Bitmap)icon.GetValue(c);
            True(b != null, c.Name + " has an icon");
            Equal(24, b.Width, c.Name + " icon width");
            Equal(24, b.Height, c.Name + " icon height");
        }
        var info = new SpringGrid.Grasshopper.SpringGridInfo();
        True(info.Icon != null && info.Icon.Width == 24, "the assembly icon");
        True(info.Id != Guid.Empty && info.Name == "SpringGrid", "the assembly's identity");
    }

    // ---- Grid Quality

    public static void TestGridQualityOnUnitSquares()
    {
        var c = new GridQualityComponent();
        var da = Solve(c, new Dictionary<int, object> { { 0, Lattice(2, false) }, { 1, 0 }, { 2, new Interval(0, 1) } });
        Equal("", Messages(c), "runtime messages");
        Equal(18, da.Outputs.Count, "every output set");
        // A square is a perfectly regular quad (q = 1, Eq. 23); the one interior node has four
        // straight grid lines through it (delta = 0); boundary nodes have no delta (NaN).
        var q = Numbers(da.Outputs[0]);
        Equal(4, q.Count, "q per cell");
        foreach (var v in q) Near(1, v, 1e-12, "q of a unit square");
        var delta = Numbers(da.Outputs[1]);
        Equal(9, delta.Count, "delta per vertex");
        Near(0, delta[4], 1e-9, "delta of the interior node");
        Equal(8, delta.Count(double.IsNaN), "boundary nodes without delta");
        Near(1, (double)da.Outputs[2], 1e-12, "q mean");
        Near(0, (double)da.Outputs[3], 1e-12, "q std");
        Equal(0, (int)da.Outputs[6], "singular vertices");
        // Range [0, 1] and q = 1 everywhere: every colour is the good end of the ramp (RdYlBu blue).
        var coloured = (Mesh)da.Outputs[7];
        Equal(4, coloured.Faces.Count, "coloured faces");
        Equal(coloured.Vertices.Count, coloured.VertexColors.Count, "one colour per vertex");
        Equal(coloured.Vertices.Count, coloured.Normals.Count, "normals computed");
        for (int i = 0; i < coloured.VertexColors.Count; i++)
            Equal(Color.FromArgb(unchecked((int)0xFF2C7BB6)).ToArgb(), coloured.VertexColors[i].ToArgb(), "colour " + i);
    }

    public static void TestGridQualityScheduleOnUnitSquares()
    {
        // 3 x 3 nodes of unit squares: 12 members of length 1, one length at any tolerance,
        // valence 4 in the middle, right angles, unit areas, planar quads.
        var c = new GridQualityComponent();
        var da = Solve(c, new Dictionary<int, object> { { 0, Lattice(2, false) }, { 3, new List<double> { 0.001, 0.005, 0.1 } } });
        Equal("", Messages(c), "runtime messages");
        var lines = ((System.Collections.IEnumerable)da.Outputs[8]).Cast<Line>().ToList();
        var lengths = Numbers(da.Outputs[9]);
        Equal(12, lines.Count, "member lines");
        Equal(12, lengths.Count, "member lengths");
        for (int i = 0; i < 12; i++)
        {
            Near(1, lengths[i], 1e-12, "unit member");
            Near(lengths[i], lines[i].Length, 1e-12, "the line of member " + i);
        }
        var stats = Numbers(da.Outputs[10]);
        Near(1, stats[0], 1e-12, "min"); Near(1, stats[2], 1e-12, "max"); Near(0, stats[3], 1e-12, "cv");
        var distinct = ((System.Collections.IEnumerable)da.Outputs[12]).Cast<int>().ToList();
        True(distinct.SequenceEqual(new[] { 1, 1, 1 }), "one distinct length per tolerance");
        Equal(12, ((System.Collections.IEnumerable)da.Outputs[13]).Cast<int>().Sum(), "histogram sums to the members");
        Equal(4, ((System.Collections.IEnumerable)da.Outputs[14]).Cast<int>().Max(), "valence in the middle");
        foreach (var a in Numbers(da.Outputs[15])) Near(90, a, 1e-12, "right angle");
        foreach (var a in Numbers(da.Outputs[16])) Near(1, a, 1e-12, "unit area");
        foreach (var p in Numbers(da.Outputs[17])) Near(0, p, 1e-12, "planar");

        da = Solve(c, new Dictionary<int, object> { { 0, Lattice(2, false) }, { 3, new List<double> { -1.0 } } });
        Equal(GH_RuntimeMessageLevel.Error, c.RuntimeMessageLevel, "a negative tolerance is an Error");
        True(Messages(c).Contains("Tolerances"), "names the input: " + Messages(c));
    }

    public static void TestGridQualityAgreesWithTheBinding()
    {
        var mesh = new Mesh();
        var pts = new[] { 0, 0, 0, 2, 0, 0.3, 2.5, 1.5, 0, 0.2, 1, 0.1, 1, 2.5, 0.4 };
        for (int i = 0; i < pts.Length; i += 3) mesh.Vertices.Add(pts[i], pts[i + 1], pts[i + 2]);
        mesh.Faces.AddFace(0, 1, 2, 3);
        mesh.Faces.AddFace(3, 2, 4);
        var c = new GridQualityComponent();
        var da = Solve(c, new Dictionary<int, object> { { 0, mesh }, { 1, 1 } });
        Equal("", Messages(c), "runtime messages");
        var direct = SpringGrid.Native.Quality.Evaluate(pts.Select(x => (double)x).ToArray(), new[] { 0, 1, 2, 3, 3, 2, 4, -1 });
        var q = Numbers(da.Outputs[0]);
        Equal(direct.CellQ.Length, q.Count, "q count");
        for (int i = 0; i < q.Count; i++) Equal(direct.CellQ[i], q[i], "q[" + i + "] bit for bit");
        Equal(direct.Summary.QMean, (double)da.Outputs[2], "q mean bit for bit");
        Equal(mesh.Vertices.Count, ((Mesh)da.Outputs[7]).Vertices.Count, "colour by delta keeps the vertices");
    }

    public static void TestGridQualityRejectsBadInput()
    {
        var c = new GridQualityComponent();
        var da = Solve(c, new Dictionary<int, object> { { 0, new Mesh() } });
        Equal(GH_RuntimeMessageLevel.Error, c.RuntimeMessageLevel, "an empty mesh is an Error");
        True(c.RuntimeMessages(GH_RuntimeMessageLevel.Error).Any(m => m.Contains("not a valid mesh")), "says why: " + Messages(c));
        Equal(0, da.Outputs.Count, "no output");

        da = Solve(c, new Dictionary<int, object> { { 0, Lattice(1, false) }, { 1, 7 } });
        Equal(GH_RuntimeMessageLevel.Error, c.RuntimeMessageLevel, "Colour by 7 is an Error");
        True(Messages(c).Contains("Colour by"), "names the input: " + Messages(c));
        Equal(0, da.Outputs.Count, "no output");

        da = Solve(c, new Dictionary<int, object>());
        Equal(GH_RuntimeMessageLevel.Blank, c.RuntimeMessageLevel, "no grid: nothing to say (Grasshopper reports the missing input)");
        Equal(0, da.Outputs.Count, "no output");
    }

    // ---- Flatten

    public static void TestFlattenOfAPlaneIsASimilarity()
    {
        // A tilted planar triangle mesh: developable, so LSCM's map is a similarity (zero angle
        // distortion, every edge scaled by the same factor).
        var plane = Lattice(3, true);
        var tilted = new Mesh();
        double ca = Math.Cos(0.6), sa = Math.Sin(0.6);
        for (int i = 0; i < plane.Vertices.Count; i++)
        {
            var p = plane.Vertices.Point3dAt(i);
            tilted.Vertices.Add(p.X, ca * p.Y, sa * p.Y + 5);
        }
        for (int f = 0; f < plane.Faces.Count; f++) tilted.Faces.AddFace(plane.Faces[f].A, plane.Faces[f].B, plane.Faces[f].C);
        var c = new FlattenComponent();
        var da = Solve(c, new Dictionary<int, object> { { 0, tilted } });
        Equal("", Messages(c), "runtime messages");
        var flat = (Mesh)da.Outputs[0];
        Equal(tilted.Vertices.Count, flat.Vertices.Count, "same vertices");
        Equal(tilted.Faces.Count, flat.Faces.Count, "same faces");
        Equal(tilted.Vertices.Count, ((List<object>)da.Outputs[1]).Count, "one UV point per vertex");
        Near(0, (double)da.Outputs[2], 1e-6, "largest angle distortion, degrees");
        Near(0, (double)da.Outputs[3], 1e-6, "mean angle distortion, degrees");
        double scale = double.NaN;
        for (int f = 0; f < flat.Faces.Count; f++)
        {
            var face = flat.Faces[f];
            foreach (var e in new[] { new[] { face.A, face.B }, new[] { face.B, face.C }, new[] { face.C, face.A } })
            {
                double s = flat.Vertices.Point3dAt(e[0]).DistanceTo(flat.Vertices.Point3dAt(e[1]))
                    / tilted.Vertices.Point3dAt(e[0]).DistanceTo(tilted.Vertices.Point3dAt(e[1]));
                if (double.IsNaN(scale)) scale = s;
                Near(scale, s, 1e-9 * scale, "edge scale factor");
            }
            Equal(0.0, flat.Vertices.Point3dAt(face.A).Z, "flat mesh in the XY plane");
        }
    }

    public static void TestFlattenRejectsBadPins()
    {
        var c = new FlattenComponent();
        var da = Solve(c, new Dictionary<int, object> { { 0, Lattice(2, true) }, { 1, new List<int> { 0, 0 } } });
        Equal(GH_RuntimeMessageLevel.Error, c.RuntimeMessageLevel, "two equal pins are an Error: " + Messages(c));
        Equal(0, da.Outputs.Count, "no output");
    }
}
