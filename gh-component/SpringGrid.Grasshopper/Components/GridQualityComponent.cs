// Compiled here against the Grasshopper stand-ins (sdk-stubs/, tests/run.sh); built for Rhino with the real SDK.
using System;
using System.Collections.Generic;
using System.Linq;
using Grasshopper.Kernel;
using Grasshopper.Kernel.Parameters;
using Rhino.Geometry;
using SpringGrid.Grasshopper.Core;
using SpringGrid.Grasshopper.Geometry;
using SpringGrid.Native;

namespace SpringGrid.Grasshopper.Components
{
    /// <summary>Quality indexes of any triangle/quad mesh (not only SpringGrid's), with a false-colour mesh,
    /// and its member and node schedule (outputs 8 on, Schedule.Compute): member lengths and their
    /// distinct groups at fabrication tolerances, node valences and angles, cell areas and planarity.</summary>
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
            p.AddNumberParameter("Tolerances", "T", "Fabrication tolerances for counting distinct member lengths, model units; empty for 0.001 and 0.005 (1 mm and 5 mm in metres)", GH_ParamAccess.list);
            p[3].Optional = true;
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
            // The schedule (added after the quality outputs, so saved definitions keep their wires).
            p.AddLineParameter("Members", "Mb", "The members: every unique cell edge, sorted by node indices", GH_ParamAccess.list);
            p.AddNumberParameter("Lengths", "L", "Length of each member", GH_ParamAccess.list);
            p.AddNumberParameter("Length stats", "LS", "Member lengths: min, mean, max and coefficient of variation (std / mean)", GH_ParamAccess.list);
            p.AddIntegerParameter("Length groups", "LG", "Length group of each member at the first tolerance (0 the shortest; greedy groups no wider than the tolerance)", GH_ParamAccess.list);
            p.AddIntegerParameter("Distinct lengths", "DL", "Number of distinct member lengths at each tolerance", GH_ParamAccess.list);
            p.AddIntegerParameter("Length histogram", "LH", "Members in 20 equal bins from the shortest to the longest", GH_ParamAccess.list);
            p.AddIntegerParameter("Valence", "V", "Members meeting at each node", GH_ParamAccess.list);
            p.AddNumberParameter("Min angle", "A", "Smallest angle between consecutive members at each node, degrees (NaN: no cell)", GH_ParamAccess.list);
            p.AddNumberParameter("Cell area", "CA", "Area of each cell", GH_ParamAccess.list);
            p.AddNumberParameter("Planarity", "P", "Of each quad: distance between its diagonals over their mean length (NaN for a triangle)", GH_ParamAccess.list);
        }

        protected override void SolveInstance(IGH_DataAccess da)
        {
            Mesh mesh = null;
            if (!da.GetData(0, ref mesh)) return;
            int by = Rules.ColourBy.Default;
            da.GetData(1, ref by);
            Interval range = Interval.Unset;
            bool hasRange = da.GetData(2, ref range) && range.IsValid;
            var tolerances = new List<double>();
            da.GetDataList(3, tolerances);
            var findings = new Findings();
            Rules.ColourBy.Check(by, findings);
            if (tolerances.Any(t => !(t >= 0) || double.IsInfinity(t))) findings.Error("Tolerances must be finite numbers >= 0 (model units)");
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
            var options = new ScheduleOptions();
            if (tolerances.Count > 0) options.Tolerances = tolerances.ToArray();
            var schedule = Run(() => Schedule.Compute(nodes, cells, options));
            if (schedule == null) return;

            da.SetDataList(0, q.CellQ);
            da.SetDataList(1, q.VertexDelta);
            da.SetData(2, q.Summary.QMean);
            da.SetData(3, q.Summary.QStd);
            da.SetData(4, q.Summary.DeltaMean);
            da.SetData(5, q.Summary.DeltaMax);
            da.SetData(6, (int)q.Summary.SingularVertices);
            da.SetData(7, MeshArrays.FromColoured(coloured));
            var sum = schedule.Summary;
            da.SetDataList(8, MeshArrays.Lines(nodes, schedule.Members));
            da.SetDataList(9, schedule.MemberLengths);
            da.SetDataList(10, new[] { sum.LengthMin, sum.LengthMean, sum.LengthMax, sum.LengthCv });
            da.SetDataList(11, schedule.MemberGroups.Length > 0 ? schedule.MemberGroups[0] : new int[0]);
            da.SetDataList(12, schedule.DistinctLengths.Select(n => (int)n));
            da.SetDataList(13, schedule.LengthHistogram.Select(n => (int)n));
            da.SetDataList(14, schedule.NodeValence);
            da.SetDataList(15, schedule.NodeMinAngle);
            da.SetDataList(16, schedule.CellArea);
            da.SetDataList(17, schedule.CellPlanarity);
        }
    }
}
