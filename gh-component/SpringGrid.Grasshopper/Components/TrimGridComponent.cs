// Compiled here against the Grasshopper stand-ins (sdk-stubs/, tests/run.sh); built for Rhino with the real SDK.
using System;
using System.Collections.Generic;
using Grasshopper.Kernel;
using Rhino.Geometry;
using SpringGrid.Grasshopper.Core;
using SpringGrid.Grasshopper.Geometry;
using SpringGrid.Native;

namespace SpringGrid.Grasshopper.Components
{
    /// <summary>Filters an existing grid by closed curves (sg_filter, paper 7.3-7.4, Eqs. 18-19) in the
    /// surface's (u, v) parameters, and optionally relaxes the result with the nodes of the new
    /// boundary held on their curves (sg_relax with curve constraints).</summary>
    public sealed class TrimGridComponent : SpringGridComponentBase
    {
        public TrimGridComponent()
            : base("Trim Grid", "Trim",
                "Keeps the part of a grid inside a closed boundary curve and outside hole curves (paper Eqs. 18-19), "
                + "then relaxes it with the new boundary on the curves. Esc cancels.",
                PluginInfo.SubGrid, "trim_grid") { }

        public override Guid ComponentGuid => new Guid(PluginInfo.TrimGridId);
        public override GH_Exposure Exposure => GH_Exposure.secondary;

        private const int InGrid = 0, InSurface = 1, InBoundary = 2, InHoles = 3, InRelax = 4;

        protected override void RegisterInputParams(GH_InputParamManager p)
        {
            p.AddMeshParameter("Grid", "G", "The grid as a mesh of triangles and quads (consistently oriented)", GH_ParamAccess.item);
            p.AddBrepParameter("Surface", "S", "The surface the grid lies on (its untrimmed surface gives the (u, v) plane)", GH_ParamAccess.item);
            p.AddCurveParameter("Boundary", "B", "Closed outer boundary curve on the surface (optional)", GH_ParamAccess.item);
            p.AddCurveParameter("Holes", "H", "Closed hole curves on the surface (optional)", GH_ParamAccess.list);
            p.AddBooleanParameter("Relax", "R", "Relax the trimmed grid with its new boundary nodes held on the curves", GH_ParamAccess.item, true);
            p[InBoundary].Optional = true;
            p[InHoles].Optional = true;
            p[InRelax].Optional = true;
        }

        protected override void RegisterOutputParams(GH_OutputParamManager p)
        {
            p.AddMeshParameter("Grid", "G", "The trimmed grid", GH_ParamAccess.item);
            p.AddIntegerParameter("Origin", "O", "Per node of the trimmed grid, its index in the input grid", GH_ParamAccess.list);
            p.AddIntegerParameter("On trim", "T", "Per node, the curve it was put on (0 the boundary if given, then the holes), -1 for none", GH_ParamAccess.list);
            p.AddNumberParameter("Ratio", "Rt", "Per input cell, S_in / S_out in the (u, v) plane (Eq. 18)", GH_ParamAccess.list);
        }

        protected override void SolveInstance(IGH_DataAccess da)
        {
            Mesh grid = null;
            Brep brep = null;
            if (!da.GetData(InGrid, ref grid) || !da.GetData(InSurface, ref brep)) return;
            Curve boundary = null;
            bool hasBoundary = da.GetData(InBoundary, ref boundary) && boundary != null;
            var holes = new List<Curve>();
            da.GetDataList(InHoles, holes);
            bool relax = true;
            da.GetData(InRelax, ref relax);
            var findings = new Findings();
            if (grid == null || !grid.IsValid || grid.Faces.Count == 0) findings.Error("The grid is not a valid mesh with faces");
            if (!hasBoundary && holes.Count == 0) findings.Error("Give a boundary curve, hole curves or both");
            double tol = ModelTolerance;
            var curves = new List<Curve>();
            if (hasBoundary) curves.Add(boundary);
            curves.AddRange(holes);
            var loopsXyz = new List<double[]>();
            for (int i = 0; i < curves.Count && !findings.HasErrors; i++)
            {
                var c = curves[i];
                if (c == null || !c.IsClosed) { findings.Error("Curve " + i + " is not closed"); break; }
                Polyline pl;
                var pc = c.ToPolyline(tol, Rhino.RhinoMath.ToRadians(2.0), 0, 0);
                if (pc == null || !pc.TryGetPolyline(out pl)) { findings.Error("Curve " + i + " could not be turned into a polyline"); break; }
                try { loopsXyz.Add(Loops.Closed(MeshArrays.FromPoints(pl), tol, 10 * tol)); }
                catch (ArgumentException e) { findings.Error("Curve " + i + ": " + e.Message); }
            }
            var surface = findings.HasErrors ? null : BrepInput.Read(brep, tol, findings);
            if (Report(findings) || surface == null) return;

            double[] nodes;
            int[] cells;
            MeshArrays.ToGridArrays(grid, out nodes, out cells);
            int[] lines = null;
            if (relax)
            {
                try { lines = GridTopology.Lines(cells, nodes.Length / 3); }
                catch (ArgumentException e) { Report(Core.RuntimeMessages.FromException(e)); return; }
            }

            // The filter's plane: the surface's own (u, v), a closed direction as the periodic u.
            var nodeUv = surface.Parameters(nodes);
            var loopsUv = new List<TrimLoop>();
            for (int i = 0; i < loopsXyz.Count && nodeUv != null; i++)
            {
                var uv = surface.Parameters(loopsXyz[i]);
                if (uv == null) { nodeUv = null; break; }
                loopsUv.Add(new TrimLoop(uv, hasBoundary && i == 0 ? TrimKind.Outline : TrimKind.Hole));
            }
            if (nodeUv == null)
            {
                AddRuntimeMessage(GH_RuntimeMessageLevel.Error, "Rhino found no closest point on the surface for a grid node or curve point");
                return;
            }
            double periodU, periodV;
            bool closedU = surface.IsClosed(0, out periodU), closedV = surface.IsClosed(1, out periodV);
            var planeFindings = new Findings();
            var plane = Trims.Plane(nodeUv, loopsUv, closedU, closedV, periodU, periodV, planeFindings);
            if (Report(planeFindings) || plane == null) return;

            var filtered = Run(() => Filtering.Filter(nodes, cells, lines, plane.NodeUv, plane.Loops, plane.Period));
            if (filtered == null) return;
            var outNodes = filtered.Nodes;
            if (relax)
            {
                double meanEdge = Math.Sqrt(surface.Area / Math.Max(1, cells.Length / 4));
                var mesh = surface.Mesh(SurfaceMeshing.For(meanEdge, surface.Area, tol), untrimmed: true);
                if (mesh == null)
                {
                    AddRuntimeMessage(GH_RuntimeMessageLevel.Error, "Rhino could not mesh the surface");
                    return;
                }
                double[] xyz;
                int[] triangles;
                MeshArrays.ToSurfaceArrays(mesh, out xyz, out triangles);
                RelaxReport report = null;
                outNodes = Run(() =>
                {
                    using (var s = Native.Surface.FromMesh(xyz, triangles))
                        return Relaxation.Relax(s, filtered.Nodes, filtered.Cells, filtered.Lines, Trims.OnLoops(filtered, loopsXyz),
                            RelaxOptions.Default(), KeepGoing, out report);
                });
                if (outNodes == null) return;
                if (!report.Converged) AddRuntimeMessage(GH_RuntimeMessageLevel.Remark, "The relaxation stopped at its step limit before converging");
                surface.PullToSurface(outNodes);
            }
            da.SetData(0, MeshArrays.FromGrid(outNodes, filtered.Cells));
            da.SetDataList(1, filtered.NodeOrigin);
            da.SetDataList(2, filtered.TrimLoop);
            da.SetDataList(3, filtered.Ratios);
        }
    }
}
