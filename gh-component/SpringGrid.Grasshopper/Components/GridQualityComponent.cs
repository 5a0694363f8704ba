// Not compiled here (needs the Grasshopper SDK); see gh-component/README.md.
using System;
using System.Linq;
using Grasshopper.Kernel;
using Rhino.Geometry;
using SpringGrid.Native;

namespace SpringGrid.Grasshopper.Components
{
    /// <summary>Quality indexes of any triangle/quad mesh (not only SpringGrid's).</summary>
    public sealed class GridQualityComponent : GH_Component
    {
        public GridQualityComponent()
            : base("Grid Quality", "GQ", "Shape regularity q per cell and fluency delta per vertex of a grid", "SpringGrid", "Grid") { }

        // Never change once released.
        public override Guid ComponentGuid => new Guid("7d3e5c20-1b4a-4f6e-9c8d-2e5f7a9b0c22");

        protected override void RegisterInputParams(GH_InputParamManager p)
        {
            p.AddMeshParameter("Grid", "G", "Grid as a mesh of triangles and quads", GH_ParamAccess.item);
        }

        protected override void RegisterOutputParams(GH_OutputParamManager p)
        {
            p.AddNumberParameter("q", "q", "Shape regularity of each cell, in [0, 1]", GH_ParamAccess.list);
            p.AddNumberParameter("delta", "d", "Fluency index of each vertex, degrees (NaN: none)", GH_ParamAccess.list);
            p.AddNumberParameter("q mean", "qm", "Mean q", GH_ParamAccess.item);
            p.AddNumberParameter("delta mean", "dm", "Mean delta, degrees", GH_ParamAccess.item);
        }

        protected override void SolveInstance(IGH_DataAccess da)
        {
            Mesh mesh = null;
            if (!da.GetData(0, ref mesh) || mesh == null) return;
            var nodes = new double[3 * mesh.Vertices.Count];
            for (int i = 0; i < mesh.Vertices.Count; i++)
            {
                var v = mesh.Vertices.Point3dAt(i);
                nodes[3 * i] = v.X; nodes[3 * i + 1] = v.Y; nodes[3 * i + 2] = v.Z;
            }
            var cells = new int[4 * mesh.Faces.Count];
            for (int f = 0; f < mesh.Faces.Count; f++)
            {
                var face = mesh.Faces[f];
                cells[4 * f] = face.A; cells[4 * f + 1] = face.B; cells[4 * f + 2] = face.C;
                cells[4 * f + 3] = face.IsQuad ? face.D : -1;
            }
            QualityResult q;
            try
            {
                q = Quality.Evaluate(nodes, cells);
            }
            catch (SpringGridException e)
            {
                AddRuntimeMessage(e.IsInputError ? GH_RuntimeMessageLevel.Warning : GH_RuntimeMessageLevel.Error, e.NativeMessage);
                return;
            }
            da.SetDataList(0, q.CellQ.ToList());
            da.SetDataList(1, q.VertexDelta.ToList());
            da.SetData(2, q.Summary.QMean);
            da.SetData(3, q.Summary.DeltaMean);
        }
    }
}
