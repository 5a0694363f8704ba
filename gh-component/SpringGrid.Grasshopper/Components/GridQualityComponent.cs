// Compiled here against the Grasshopper stand-ins (sdk-stubs/, tests/run.sh); built for Rhino with the real SDK.
using System;
using Grasshopper.Kernel;
using Grasshopper.Kernel.Parameters;
using Rhino.Geometry;
using SpringGrid.Grasshopper.Core;
using SpringGrid.Grasshopper.Geometry;
using SpringGrid.Native;

namespace SpringGrid.Grasshopper.Components
{
    /// <summary>Quality indexes of any triangle/quad mesh (not only SpringGrid's), with a false-colour mesh.</summary>
    public sealed class GridQualityComponent : SpringGridComponentBase
    {
        public GridQualityComponent()
            : base("Grid Quality", "GQ", "Shape regularity q per cell and fluency delta per vertex of any triangle/quad grid, with a false-colour mesh",
                PluginInfo.SubAnalysis, "grid_quality") { }

        public override Guid ComponentGuid => new Guid(PluginInfo.GridQualityId);
        public override GH_Exposure Exposure => GH_Exposure.primary;

        protected override void RegisterInputParams(GH_InputParamManager p)
        {
            p.AddMeshParameter("Grid", "G", "Grid as a mesh of triangles and quads", GH_ParamAccess.item);
            p.AddIntegerParameter("Colour by", "C", "0 colours cells by q, 1 vertices by delta", GH_ParamAccess.item, Rules.ColourBy.Default);
            p.AddIntervalParameter("Range", "R", "Values mapped from red (bad) to blue (good); empty for the values' own range", GH_ParamAccess.item);
            p[2].Optional = true;
            var by = (Param_Integer)p[1];
            by.AddNamedValue("q per cell", 0);
            by.AddNamedValue("delta per vertex", 1);
        }

        protected override void RegisterOutputParams(GH_OutputParamManager p)
        {
            p.AddNumberParameter("q", "q", "Shape regularity of each cell, in [0, 1] (Eq. 23)", GH_ParamAccess.list);
            p.AddNumberParameter("delta", "d", "Fluency index of each vertex, degrees (NaN: none)", GH_ParamAccess.list);
            p.AddNumberParameter("q mean", "qm", "Mean q", GH_ParamAccess.item);
            p.AddNumberParameter("q std", "qs", "Standard deviation of q (Eq. 24)", GH_ParamAccess.item);
            p.AddNumberParameter("delta mean", "dm", "Mean delta, degrees", GH_ParamAccess.item);
            p.AddNumberParameter("delta max", "dx", "Largest delta, degrees", GH_ParamAccess.item);
            p.AddIntegerParameter("Singular", "Sg", "Interior vertices of irregular valence", GH_ParamAccess.item);
            p.AddMeshParameter("Colours", "M", "The grid in false colour", GH_ParamAccess.item);
        }

        protected override void SolveInstance(IGH_DataAccess da)
        {
            Mesh mesh = null;
            if (!da.GetData(0, ref mesh)) return;
            int by = Rules.ColourBy.Default;
            da.GetData(1, ref by);
            Interval range = Interval.Unset;
            bool hasRange = da.GetData(2, ref range) && range.IsValid;
            var findings = new Findings();
            Rules.ColourBy.Check(by, findings);
            if (mesh == null || !mesh.IsValid || mesh.Faces.Count == 0) findings.Error("The grid is not a valid mesh with faces");
            if (Report(findings)) return;

            double[] nodes;
            int[] cells;
            MeshArrays.ToGridArrays(mesh, out nodes, out cells);
            var q = Run(() => Quality.Evaluate(nodes, cells));
            if (q == null) return;
            var colourBy = (ColourBy)by;
            var coloured = Run(() => FalseColour.Build(nodes, cells, colourBy == ColourBy.Q ? q.CellQ : q.VertexDelta, colourBy,
                hasRange ? range.Min : double.NaN, hasRange ? range.Max : double.NaN));
            if (coloured == null) return;

            da.SetDataList(0, q.CellQ);
            da.SetDataList(1, q.VertexDelta);
            da.SetData(2, q.Summary.QMean);
            da.SetData(3, q.Summary.QStd);
            da.SetData(4, q.Summary.DeltaMean);
            da.SetData(5, q.Summary.DeltaMax);
            da.SetData(6, (int)q.Summary.SingularVertices);
            da.SetData(7, MeshArrays.FromColoured(coloured));
        }
    }
}
