// Compiled here against the Grasshopper stand-ins (sdk-stubs/, tests/run.sh); built for Rhino with the real SDK.
using System;
using Grasshopper.Kernel;
using Rhino.Geometry;
using SpringGrid.Grasshopper.Core;
using SpringGrid.Grasshopper.Geometry;
using SpringGrid.Native;

namespace SpringGrid.Grasshopper.Components
{
    /// <summary>Spring-net relaxation (sg_relax) of an existing grid mesh on a surface.</summary>
    public sealed class RelaxGridComponent : SpringGridComponentBase
    {
        public RelaxGridComponent()
            : base("Relax Grid", "Relax",
                "Relaxes an existing triangle/quad grid as a spring net held on a surface (paper sections 4, 5.2). Esc cancels.",
                PluginInfo.SubGrid, "relax_grid") { }

        public override Guid ComponentGuid => new Guid(PluginInfo.RelaxGridId);
        public override GH_Exposure Exposure => GH_Exposure.primary;

        private const int InGrid = 0, InSurface = 1, InFair = 2, InRelax = 3;

        protected override void RegisterInputParams(GH_InputParamManager p)
        {
            p.AddMeshParameter("Grid", "G", "The grid as a mesh of triangles and quads (consistently oriented)", GH_ParamAccess.item);
            p.AddBrepParameter("Surface", "S", "The surface (or one-face Brep) that holds the nodes", GH_ParamAccess.item);
            p.AddBooleanParameter("Fairness lines", "FL", "Derive grid lines through regular nodes for the fairness springs", GH_ParamAccess.item, true);
            RegisterRelaxInputs(p);
        }

        protected override void RegisterOutputParams(GH_OutputParamManager p)
        {
            p.AddMeshParameter("Grid", "G", "The relaxed grid", GH_ParamAccess.item);
            p.AddPointParameter("Nodes", "N", "Relaxed nodes on the exact surface", GH_ParamAccess.list);
            p.AddLineParameter("Edges", "E", "Grid edges", GH_ParamAccess.list);
            p.AddNumberParameter("q mean", "qm", "Mean q after relaxation", GH_ParamAccess.item);
            p.AddNumberParameter("delta mean", "dm", "Mean delta after relaxation, degrees", GH_ParamAccess.item);
            p.AddIntegerParameter("Iterations", "It", "Relaxation steps taken", GH_ParamAccess.item);
            p.AddBooleanParameter("Converged", "C", "Whether the residual fell below the tolerance", GH_ParamAccess.item);
        }

        protected override void SolveInstance(IGH_DataAccess da)
        {
            Mesh grid = null;
            Brep brep = null;
            if (!da.GetData(InGrid, ref grid) || !da.GetData(InSurface, ref brep)) return;
            bool fair = true;
            da.GetData(InFair, ref fair);
            var relax = ReadRelaxInputs(da, InRelax);
            var findings = new Findings();
            relax.Check(findings);
            if (grid == null || !grid.IsValid || grid.Faces.Count == 0) findings.Error("The grid is not a valid mesh with faces");
            double tol = ModelTolerance;
            var surface = findings.HasErrors ? null : BrepInput.Read(brep, tol, findings);
            if (Report(findings) || surface == null) return;

            double[] nodes;
            int[] cells;
            MeshArrays.ToGridArrays(grid, out nodes, out cells);
            int[] edges, lines;
            try
            {
                edges = GridTopology.Edges(cells, nodes.Length / 3);
                lines = fair ? GridTopology.Lines(cells, nodes.Length / 3) : null;
            }
            catch (ArgumentException e)
            {
                Report(Core.RuntimeMessages.FromException(e));
                return;
            }
            // The surface mesh is tied to the grid's own mean edge length.
            double meanEdge = 0;
            for (int e = 0; e < edges.Length; e += 2)
                meanEdge += nodes.Length == 0 ? 0 : new Point3d(nodes[3 * edges[e]], nodes[3 * edges[e] + 1], nodes[3 * edges[e] + 2])
                    .DistanceTo(new Point3d(nodes[3 * edges[e + 1]], nodes[3 * edges[e + 1] + 1], nodes[3 * edges[e + 1] + 2]));
            meanEdge /= Math.Max(1, edges.Length / 2);
            if (!(meanEdge > 0))
            {
                AddRuntimeMessage(GH_RuntimeMessageLevel.Error, "The grid's edges have no length");
                return;
            }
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
            var relaxed = Run(() =>
            {
                using (var s = Native.Surface.FromMesh(xyz, triangles))
                {
                    var options = RelaxOptions.Default();
                    relax.ApplyTo(options);
                    return Relaxation.Relax(s, nodes, cells, lines, options, KeepGoing, out report);
                }
            });
            if (relaxed == null) return;
            if (!report.Converged) AddRuntimeMessage(GH_RuntimeMessageLevel.Remark, "The relaxation stopped at its step limit before converging");
            surface.PullToSurface(relaxed);
            var quality = Run(() => Quality.Evaluate(relaxed, cells));
            if (quality == null) return;

            da.SetData(0, MeshArrays.FromGrid(relaxed, cells));
            da.SetDataList(1, MeshArrays.Points(relaxed));
            da.SetDataList(2, MeshArrays.Lines(relaxed, edges));
            da.SetData(3, quality.Summary.QMean);
            da.SetData(4, quality.Summary.DeltaMean);
            da.SetData(5, (int)report.Iterations);
            da.SetData(6, report.Converged);
        }
    }
}
