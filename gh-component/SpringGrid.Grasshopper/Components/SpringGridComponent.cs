// Not compiled here (needs the Grasshopper SDK); see gh-component/README.md.
using System;
using System.Linq;
using Grasshopper.Kernel;
using SpringGrid.Grasshopper.Geometry;
using SpringGrid.Native;

namespace SpringGrid.Grasshopper.Components
{
    /// <summary>The whole pipeline: surface mesh in, relaxed grid and its quality out.</summary>
    public sealed class SpringGridComponent : SpringGridComponentBase
    {
        public SpringGridComponent()
            : base("SpringGrid", "SGrid", "Generates a regular, fluent grid on a four-sided free-form surface (spring net-like method).") { }

        // Never change once released.
        public override Guid ComponentGuid => new Guid("0f6b1a52-8d2e-4f0a-b8f5-3a7c9e2d4b11");

        protected override void RegisterMoreInputs(GH_InputParamManager p)
        {
            p.AddIntegerParameter("Lines", "N", "Interior lines (1-5000); ignored when Edge length is given", GH_ParamAccess.item, 20);
            p.AddIntegerParameter("Polylines", "M", "Interior polylines (1-5000); ignored when Edge length is given", GH_ParamAccess.item, 20);
            p.AddNumberParameter("Edge length", "L", "Target mean edge length, model units (optional)", GH_ParamAccess.item);
            p.AddIntegerParameter("Pattern", "P", "1 M1 quads, 2 M2 diagrid, 3 M3 triangles, 4 M4 alternating triangles", GH_ParamAccess.item, 4);
            p.AddBooleanParameter("Size control", "SC", "Grade the cells with the surface (paper section 6)", GH_ParamAccess.item, false);
            p[3].Optional = true; // Edge length (index 0 is the surface)
        }

        protected override void RegisterOutputParams(GH_OutputParamManager p)
        {
            p.AddMeshParameter("Grid", "G", "The grid as a mesh (triangles and quads)", GH_ParamAccess.item);
            p.AddNumberParameter("q", "q", "Shape regularity q of each cell, in [0, 1]", GH_ParamAccess.list);
            p.AddNumberParameter("q mean", "qm", "Mean q (larger is more regular)", GH_ParamAccess.item);
            p.AddNumberParameter("delta mean", "dm", "Mean fluency index delta, degrees (smaller is more fluent)", GH_ParamAccess.item);
            p.AddIntegerParameter("Singular", "Sg", "Singular interior vertices", GH_ParamAccess.item);
        }

        protected override void SolveInstance(IGH_DataAccess da)
        {
            int n = 20, m = 20, pattern = 4;
            double edgeLength = 0;
            bool sizeControl = false;
            if (!da.GetData(1, ref n) || !da.GetData(2, ref m)) return;
            bool byLength = da.GetData(3, ref edgeLength);
            if (!da.GetData(4, ref pattern) || !da.GetData(5, ref sizeControl)) return;
            if (pattern < 1 || pattern > 4)
            {
                AddRuntimeMessage(GH_RuntimeMessageLevel.Error, "Pattern must be 1, 2, 3 or 4.");
                return;
            }

            using (var surface = ReadSurface(da))
            {
                if (surface == null) return;
                var options = GenerateOptions.Default();
                options.N = n;
                options.M = m;
                if (byLength)
                {
                    options.Size = SizeMode.EdgeLength;
                    options.EdgeLength = edgeLength;
                }
                options.Pattern = (Pattern)pattern;
                options.SizeControl = sizeControl;

                var result = Run(() => GridGenerator.Generate(surface, options, KeepGoing));
                if (result == null) return;
                if (!result.Report.Relaxation.Converged)
                    AddRuntimeMessage(GH_RuntimeMessageLevel.Remark, "The relaxation stopped at its step limit before converging.");

                da.SetData(0, MeshArrays.FromGrid(result.Nodes, result.Cells));
                da.SetDataList(1, result.CellQ.ToList());
                da.SetData(2, result.Summary.QMean);
                da.SetData(3, result.Summary.DeltaMean);
                da.SetData(4, (int)result.Summary.SingularVertices);
            }
        }
    }
}
