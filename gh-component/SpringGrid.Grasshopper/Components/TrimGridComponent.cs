// Not compiled here (needs the Grasshopper SDK); see gh-component/README.md.
using System;
using System.Collections.Generic;
using Grasshopper.Kernel;
using Rhino.Geometry;
using SpringGrid.Grasshopper.Core;
using SpringGrid.Grasshopper.Geometry;
using SpringGrid.Native;

namespace SpringGrid.Grasshopper.Components
{
    /// <summary>Filters a grid by closed curves. Needs springgrid ABI 2: with ABI 1 it checks its
    /// inputs, converts them, and reports "trimming needs springgrid ABI 2" (no fake output).</summary>
    public sealed class TrimGridComponent : SpringGridComponentBase
    {
        public TrimGridComponent()
            : base("Trim Grid", "Trim", "Keeps the part of a grid inside a closed boundary curve and outside hole curves (needs springgrid ABI 2)",
                PluginInfo.SubGrid, "trim_grid") { }

        public override Guid ComponentGuid => new Guid(PluginInfo.TrimGridId);
        public override GH_Exposure Exposure => GH_Exposure.secondary;

        protected override void RegisterInputParams(GH_InputParamManager p)
        {
            p.AddMeshParameter("Grid", "G", "The grid as a mesh of triangles and quads", GH_ParamAccess.item);
            p.AddBrepParameter("Surface", "S", "The surface the grid lies on", GH_ParamAccess.item);
            p.AddCurveParameter("Boundary", "B", "Closed outer boundary curve (optional)", GH_ParamAccess.item);
            p.AddCurveParameter("Holes", "H", "Closed hole curves (optional)", GH_ParamAccess.list);
            p[2].Optional = true;
            p[3].Optional = true;
        }

        protected override void RegisterOutputParams(GH_OutputParamManager p)
        {
            p.AddMeshParameter("Grid", "G", "The trimmed grid", GH_ParamAccess.item);
            p.AddIntegerParameter("Kept", "K", "Indices of the input cells kept", GH_ParamAccess.list);
        }

        protected override void SolveInstance(IGH_DataAccess da)
        {
            Mesh grid = null;
            Brep brep = null;
            if (!da.GetData(0, ref grid) || !da.GetData(1, ref brep)) return;
            Curve boundary = null;
            bool hasBoundary = da.GetData(2, ref boundary) && boundary != null;
            var holes = new List<Curve>();
            da.GetDataList(3, holes);
            var findings = new Findings();
            if (grid == null || !grid.IsValid || grid.Faces.Count == 0) findings.Error("The grid is not a valid mesh with faces");
            if (!hasBoundary && holes.Count == 0) findings.Error("Give a boundary curve, hole curves or both");
            double tol = ModelTolerance;
            var constraints = new GridConstraints { FirstIsOuter = hasBoundary };
            var curves = new List<Curve>();
            if (hasBoundary) curves.Add(boundary);
            curves.AddRange(holes);
            for (int i = 0; i < curves.Count && !findings.HasErrors; i++)
            {
                var c = curves[i];
                if (c == null || !c.IsClosed) { findings.Error("Curve " + i + " is not closed"); break; }
                Polyline pl;
                var pc = c.ToPolyline(tol, Rhino.RhinoMath.ToRadians(2.0), 0, 0);
                if (pc == null || !pc.TryGetPolyline(out pl)) { findings.Error("Curve " + i + " could not be turned into a polyline"); break; }
                try { constraints.Loops.Add(Loops.Closed(MeshArrays.FromPoints(pl), tol, 10 * tol)); }
                catch (ArgumentException e) { findings.Error("Curve " + i + ": " + e.Message); }
            }
            var surface = findings.HasErrors ? null : BrepInput.Read(brep, tol, findings);
            if (Report(findings) || surface == null) return;

            double[] nodes;
            int[] cells;
            MeshArrays.ToGridArrays(grid, out nodes, out cells);
            var mesh = surface.Mesh(SurfaceMeshing.For(Math.Sqrt(surface.Area / Math.Max(1, cells.Length / 4)), surface.Area, tol), untrimmed: true);
            if (mesh == null)
            {
                AddRuntimeMessage(GH_RuntimeMessageLevel.Error, "Rhino could not mesh the surface");
                return;
            }
            double[] xyz;
            int[] triangles;
            MeshArrays.ToSurfaceArrays(mesh, out xyz, out triangles);
            // The one ABI 2 entry point; with ABI 1 it reports "trimming needs springgrid ABI 2".
            var trimmed = Run(() =>
            {
                using (var s = Native.Surface.FromMesh(xyz, triangles))
                    return PendingAbi2.TrimAndAnchor(s, nodes, cells, constraints, null, KeepGoing);
            });
            if (trimmed == null) return;
            da.SetData(0, MeshArrays.FromGrid(trimmed.Nodes, trimmed.Cells));
        }
    }
}
