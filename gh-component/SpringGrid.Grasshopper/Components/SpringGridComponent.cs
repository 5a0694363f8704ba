// Compiled here against the Grasshopper stand-ins (sdk-stubs/, tests/run.sh); built for Rhino with the real SDK.
using System;
using System.Collections.Generic;
using Grasshopper.Kernel;
using Grasshopper.Kernel.Parameters;
using Rhino.Geometry;
using SpringGrid.Grasshopper.Core;
using SpringGrid.Grasshopper.Geometry;
using SpringGrid.Native;

namespace SpringGrid.Grasshopper.Components
{
    /// <summary>The whole pipeline: a four-sided patch or a ring in (trimmed or not, with anchors),
    /// the relaxed grid and its quality out.</summary>
    public sealed class SpringGridComponent : SpringGridComponentBase
    {
        public SpringGridComponent()
            : base("Spring Grid", "SGrid",
                "A regular, fluent grid on a four-sided free-form surface or a ring by the spring net-like method "
                + "(parameterization, initial grid, relaxation, node connection, filtering by the trims, quality). Esc cancels.",
                PluginInfo.SubGrid, "spring_grid") { }

        public override Guid ComponentGuid => new Guid(PluginInfo.SpringGridId);
        public override GH_Exposure Exposure => GH_Exposure.primary;

        private const int InSurface = 0, InN = 1, InM = 2, InEdge = 3, InPattern = 4, InSizeControl = 5,
            InAnchors = 6, InTrims = 7, InTopology = 8, InRelax = 9;
        /// <summary>After the relaxation inputs, so the inputs before it keep their places.</summary>
        private const int InUniform = InRelax + RelaxInputCount;

        protected override void RegisterInputParams(GH_InputParamManager p)
        {
            p.AddBrepParameter("Surface", "S", "A four-sided surface, a ring (closed in one direction) or a one-face Brep; its trims are followed", GH_ParamAccess.item);
            p.AddIntegerParameter("Lines", "N", "Interior lines n (1-5000); ignored when Edge length is given", GH_ParamAccess.item, Rules.Lines.Default);
            p.AddIntegerParameter("Polylines", "M", "Interior polylines m (1-5000); ignored when Edge length is given", GH_ParamAccess.item, Rules.Polylines.Default);
            p.AddNumberParameter("Edge length", "L", "Target mean edge length, model units (optional; replaces N and M)", GH_ParamAccess.item);
            p.AddIntegerParameter("Pattern", "P", "1 M1 quads, 2 M2 diagrid, 3 M3 triangles, 4 M4 alternating triangles", GH_ParamAccess.item, Rules.Pattern.Default);
            p.AddBooleanParameter("Size control", "SC", "Grade the cells with the surface (paper section 6)", GH_ParamAccess.item, Rules.SizeControl);
            p.AddPointParameter("Anchors", "A", "Points on the surface to hold the nearest grid nodes at", GH_ParamAccess.list);
            p.AddBooleanParameter("Use trims", "T", "Follow the Brep's own trims (holes removed, an outer trim kept inside); false grids the untrimmed surface", GH_ParamAccess.item, true);
            p.AddIntegerParameter("Topology", "Tp", "0 auto (two loops a ring, three corners three-sided, else a patch), 1 four-sided patch, 2 ring, 3 three-sided", GH_ParamAccess.item, Rules.Topology.Default);
            RegisterRelaxInputs(p);
            p.AddBooleanParameter("Uniform", "U", "Uniform member lengths: one lattice of equal cells over a conformal map of the surface, "
                + "cut by its boundary, instead of a grid tiled from its sides (Size control must be off)", GH_ParamAccess.item, Rules.Uniform);
            p[InEdge].Optional = true;
            p[InUniform].Optional = true;
            p[InAnchors].Optional = true;
            var pattern = (Param_Integer)p[InPattern];
            pattern.AddNamedValue("M1 quads", 1);
            pattern.AddNamedValue("M2 diagrid", 2);
            pattern.AddNamedValue("M3 triangles", 3);
            pattern.AddNamedValue("M4 alternating triangles", 4);
            var topology = (Param_Integer)p[InTopology];
            topology.AddNamedValue("Auto", 0);
            topology.AddNamedValue("Patch", 1);
            topology.AddNamedValue("Ring", 2);
            topology.AddNamedValue("Three-sided", 3);
        }

        protected override void RegisterOutputParams(GH_OutputParamManager p)
        {
            p.AddPointParameter("Nodes", "N", "Grid nodes on the exact surface", GH_ParamAccess.list);
            p.AddLineParameter("Edges", "E", "Grid edges (members)", GH_ParamAccess.list);
            p.AddMeshParameter("Faces", "F", "The grid as a mesh of triangles and quads", GH_ParamAccess.item);
            p.AddNumberParameter("q", "q", "Shape regularity q of each cell, in [0, 1] (Eq. 23)", GH_ParamAccess.list);
            p.AddNumberParameter("Fluency", "d", "Fluency index delta of each node, degrees (NaN: boundary or singular)", GH_ParamAccess.list);
            p.AddNumberParameter("q mean", "qm", "Mean q (larger is more regular)", GH_ParamAccess.item);
            p.AddNumberParameter("q min", "qn", "Smallest q", GH_ParamAccess.item);
            p.AddNumberParameter("delta mean", "dm", "Mean delta, degrees (smaller is more fluent)", GH_ParamAccess.item);
            p.AddNumberParameter("delta max", "dx", "Largest delta, degrees", GH_ParamAccess.item);
            p.AddIntegerParameter("Singular", "Sg", "Interior nodes of irregular valence", GH_ParamAccess.item);
            p.AddIntegerParameter("Iterations", "It", "Relaxation steps taken", GH_ParamAccess.item);
        }

        protected override void SolveInstance(IGH_DataAccess da)
        {
            Brep brep = null;
            if (!da.GetData(InSurface, ref brep)) return;
            var input = new SpringGridInputs();
            da.GetData(InN, ref input.N);
            da.GetData(InM, ref input.M);
            double edge = 0;
            if (da.GetData(InEdge, ref edge)) input.EdgeLength = edge;
            da.GetData(InPattern, ref input.Pattern);
            da.GetData(InSizeControl, ref input.SizeControl);
            var anchors = new List<Point3d>();
            da.GetDataList(InAnchors, anchors);
            bool useTrims = true;
            da.GetData(InTrims, ref useTrims);
            da.GetData(InTopology, ref input.Topology);
            var relax = ReadRelaxInputs(da, InRelax);
            input.Relax.Kg = relax.Kg; input.Relax.Kf = relax.Kf; input.Relax.Kv = relax.Kv;
            input.Relax.Drag = relax.Drag; input.Relax.KFair = relax.KFair; input.Relax.MaxIterations = relax.MaxIterations;
            da.GetData(InUniform, ref input.Uniform);

            var findings = input.Check(countsGiven: Params.Input[InN].SourceCount > 0 || Params.Input[InM].SourceCount > 0);
            double tol = ModelTolerance;
            var surface = BrepInput.Read(brep, tol, findings);
            if (Report(findings) || surface == null) return;

            // Trims and anchors (sg_generate_with): the grid is made on the untrimmed surface, filtered
            // by the loops and relaxed with its new boundary on them and the anchors held.
            if (!useTrims && surface.IsTrimmed) AddRuntimeMessage(GH_RuntimeMessageLevel.Remark, "Use trims is off: the grid covers the untrimmed surface");
            var inputFindings = new Findings();
            var gridInputs = Trims.ForGenerate(useTrims ? surface.TrimLoops : null, anchors.Count > 0 ? MeshArrays.FromPoints(anchors) : null, inputFindings);
            if (Report(inputFindings) || gridInputs == null) return;

            double gridEdge = input.ByEdgeLength ? input.EdgeLength : SurfaceMeshing.GridEdgeFromCounts(surface.Area, input.N, input.M);
            var spacing = SurfaceMeshing.For(gridEdge, surface.Area, tol);
            if (spacing.Coarsened)
                AddRuntimeMessage(GH_RuntimeMessageLevel.Remark, "The surface mesh was coarsened to about " + (int)spacing.EstimatedTriangles + " triangles");
            var mesh = surface.Mesh(spacing, untrimmed: true);
            if (mesh == null)
            {
                AddRuntimeMessage(GH_RuntimeMessageLevel.Error, "Rhino could not mesh the surface");
                return;
            }
            double[] xyz;
            int[] triangles;
            MeshArrays.ToSurfaceArrays(mesh, out xyz, out triangles);

            var result = Run(() =>
            {
                using (var s = Native.Surface.FromMesh(xyz, triangles))
                {
                    var options = GenerateOptions.Default();
                    input.ApplyTo(options);
                    return GridGenerator.Generate(s, options, gridInputs, KeepGoing);
                }
            });
            if (result == null) return;
            foreach (var m in Core.RuntimeMessages.FromResult(result)) Report(m);

            // The kernel's nodes lie on the surface mesh; pull them onto the exact surface and
            // evaluate the quality of what is output.
            surface.PullToSurface(result.Nodes);
            var quality = Run(() => Quality.Evaluate(result.Nodes, result.Cells));
            if (quality == null) return;

            da.SetDataList(0, MeshArrays.Points(result.Nodes));
            da.SetDataList(1, MeshArrays.Lines(result.Nodes, GridTopology.Edges(result.Cells, result.NodeCount)));
            da.SetData(2, MeshArrays.FromGrid(result.Nodes, result.Cells));
            da.SetDataList(3, quality.CellQ);
            da.SetDataList(4, quality.VertexDelta);
            da.SetData(5, quality.Summary.QMean);
            da.SetData(6, quality.Summary.QMin);
            da.SetData(7, quality.Summary.DeltaMean);
            da.SetData(8, quality.Summary.DeltaMax);
            da.SetData(9, (int)quality.Summary.SingularVertices);
            da.SetData(10, (int)result.Report.Relaxation.Iterations);
        }
    }
}
