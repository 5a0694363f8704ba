// springgrid from Rhino 8's script editor (C#): pick a surface, mesh it, call the binding
// (SpringGrid.Native) directly, add the grid to the document.
//
// Set the #r path to where SpringGrid.Native.dll and the native library (springgrid.dll /
// libspringgrid.dylib) are, e.g. the installed package folder
// (%APPDATA%\McNeel\Rhinoceros\packages\8.0\springgrid\0.1.0\net7.0 on Windows).
//
// What is compiled where: the region between "BEGIN CORE" and "END CORE" uses only the binding
// and System; gh-component/tests/run.sh cuts it out, compiles it with mcs -langversion:7.2 and runs
// it on the built-in patch example (tests/ScriptDriver.cs). The whole script, its top-level
// statements wrapped in a method (mcs has no C# 9), is also compiled against the RhinoCommon
// stand-ins in gh-component/sdk-stubs (checked against the typed SDK stubs); it is not run here.
#r "SpringGrid.Native.dll"

using System;
using System.Collections.Generic;
using Rhino;
using Rhino.DocObjects;
using Rhino.Geometry;
using Rhino.Input;
using SpringGrid.Native;

var doc = RhinoDoc.ActiveDoc;
ObjRef picked;
if (RhinoGet.GetOneObject("Surface for the grid", false, ObjectType.Surface, out picked) == Rhino.Commands.Result.Success)
{
    double edge = 3.0;
    RhinoGet.GetNumber("Grid edge length", false, ref edge, 1e-6, 1e6);
    Brep brep = picked.Brep();
    // Rhino's mesher, 3 surface triangles per grid edge, chord tolerance 0.2 % of the edge
    // (the plugin's Core/SurfaceMeshing.cs makes the same choice).
    var mp = new MeshingParameters
    {
        MaximumEdgeLength = edge / 3,
        MinimumEdgeLength = edge / 100,
        Tolerance = Math.Max(edge * 0.002, doc.ModelAbsoluteTolerance),
        RefineGrid = true,
        JaggedSeams = false,
        SimplePlanes = false,
    };
    var mesh = new Mesh();
    foreach (var part in Mesh.CreateFromBrep(brep, mp)) mesh.Append(part);
    mesh.Faces.ConvertQuadsToTriangles();
    mesh.Vertices.CombineIdentical(true, true);
    mesh.Compact();
    var xyz = new double[3 * mesh.Vertices.Count];
    for (int i = 0; i < mesh.Vertices.Count; i++)
    {
        var p = mesh.Vertices.Point3dAt(i);
        xyz[3 * i] = p.X; xyz[3 * i + 1] = p.Y; xyz[3 * i + 2] = p.Z;
    }
    var tris = new int[3 * mesh.Faces.Count];
    for (int f = 0; f < mesh.Faces.Count; f++)
    {
        tris[3 * f] = mesh.Faces[f].A; tris[3 * f + 1] = mesh.Faces[f].B; tris[3 * f + 2] = mesh.Faces[f].C;
    }

    // Esc cancels: RhinoApp.Wait() lets Rhino see the key between relaxation steps.
    bool escape = false;
    EventHandler onEscape = (sender, args) => escape = true;
    RhinoApp.EscapeKeyPressed += onEscape;
    try
    {
        var grid = SpringGridScript.Run(xyz, tris, edge, Pattern.M4, () => { RhinoApp.Wait(); return escape; });
        var face = brep.Faces[0];
        var gridMesh = new Mesh();
        for (int i = 0; i < grid.Nodes.Length; i += 3)
        {
            double u, v;
            var p = new Point3d(grid.Nodes[i], grid.Nodes[i + 1], grid.Nodes[i + 2]);
            if (face.ClosestPoint(p, out u, out v)) p = face.PointAt(u, v); // onto the exact surface
            gridMesh.Vertices.Add(p);
        }
        for (int c = 0; c < grid.Cells.Length; c += 4)
        {
            if (grid.Cells[c + 3] < 0) gridMesh.Faces.AddFace(grid.Cells[c], grid.Cells[c + 1], grid.Cells[c + 2]);
            else gridMesh.Faces.AddFace(grid.Cells[c], grid.Cells[c + 1], grid.Cells[c + 2], grid.Cells[c + 3]);
        }
        gridMesh.Normals.ComputeNormals();
        doc.Objects.AddMesh(gridMesh);
        for (int e = 0; e < grid.Edges.Length; e += 2)
            doc.Objects.AddLine(gridMesh.Vertices.Point3dAt(grid.Edges[e]), gridMesh.Vertices.Point3dAt(grid.Edges[e + 1]));
        doc.Views.Redraw();
        RhinoApp.WriteLine(grid.Summary);
    }
    catch (SpringGridException e)
    {
        RhinoApp.WriteLine(e.Status == Status.Cancelled ? "springgrid: cancelled" : "springgrid: " + e.Message);
    }
    finally
    {
        RhinoApp.EscapeKeyPressed -= onEscape;
    }
}

// ---- BEGIN CORE (binding and System only; compiled and run by gh-component/tests/run.sh)
/// <summary>The script's work on plain arrays: surface mesh in, grid out.</summary>
public static class SpringGridScript
{
    public sealed class Grid
    {
        /// <summary>3 doubles per node.</summary>
        public double[] Nodes;
        /// <summary>4 node indices per cell, -1 as a triangle's 4th.</summary>
        public int[] Cells;
        /// <summary>2 node indices per unique edge.</summary>
        public int[] Edges;
        public double QMean, DeltaMean;
        public long Iterations;
        public string Summary;
    }

    /// <summary>Generates a grid of mean edge length <paramref name="edge"/> on the surface mesh
    /// (<paramref name="xyz"/>, <paramref name="triangles"/>); <paramref name="cancel"/> returning
    /// true stops the run (SpringGridException with Status.Cancelled).</summary>
    public static Grid Run(double[] xyz, int[] triangles, double edge, Pattern pattern, Func<bool> cancel)
    {
        // Qualified: beside "using Rhino.Geometry;" a bare Surface is ambiguous (CS0104).
        using (var surface = SpringGrid.Native.Surface.FromMesh(xyz, triangles))
        {
            var options = GenerateOptions.Default();
            options.Size = SizeMode.EdgeLength;
            options.EdgeLength = edge;
            options.Pattern = pattern;
            var r = GridGenerator.Generate(surface, options, (stage, iteration, residual) => cancel == null || !cancel());
            var g = new Grid
            {
                Nodes = r.Nodes, Cells = r.Cells, Edges = UniqueEdges(r.Cells),
                QMean = r.Summary.QMean, DeltaMean = r.Summary.DeltaMean, Iterations = r.Report.Relaxation.Iterations,
            };
            g.Summary = string.Format(System.Globalization.CultureInfo.InvariantCulture,
                "springgrid: {0} nodes, {1} cells, {2} edges, q mean {3:F4}, delta mean {4:F2} deg, {5} relaxation steps",
                r.NodeCount, r.CellCount, g.Edges.Length / 2, g.QMean, g.DeltaMean, g.Iterations);
            return g;
        }
    }

    private static int[] UniqueEdges(int[] cells)
    {
        var seen = new HashSet<long>();
        var edges = new List<int>();
        for (int c = 0; c < cells.Length; c += 4)
        {
            int k = cells[c + 3] < 0 ? 3 : 4;
            for (int j = 0; j < k; j++)
            {
                int a = cells[c + j], b = cells[c + (j + 1) % k];
                long key = a < b ? ((long)a << 32) | (uint)b : ((long)b << 32) | (uint)a;
                if (seen.Add(key)) { edges.Add(Math.Min(a, b)); edges.Add(Math.Max(a, b)); }
            }
        }
        return edges.ToArray();
    }
}
// ---- END CORE
