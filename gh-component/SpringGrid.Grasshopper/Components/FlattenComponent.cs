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
    /// <summary>LSCM (least-squares conformal map) of a disk-like mesh into the plane.</summary>
    public sealed class FlattenComponent : SpringGridComponentBase
    {
        public FlattenComponent()
            : base("Flatten", "LSCM", "Flattens a disk-like mesh into the XY plane by LSCM, the pipeline's parameterization",
                PluginInfo.SubAnalysis, "flatten") { }

        public override Guid ComponentGuid => new Guid(PluginInfo.FlattenId);
        public override GH_Exposure Exposure => GH_Exposure.secondary;

        protected override void RegisterInputParams(GH_InputParamManager p)
        {
            p.AddMeshParameter("Mesh", "M", "A mesh with one boundary loop (a disk)", GH_ParamAccess.item);
            int i = p.AddIntegerParameter("Pins", "P", "Two vertex indices: the first maps to (0,0), the second to (d,0); empty for automatic", GH_ParamAccess.list);
            p[i].Optional = true;
        }

        protected override void RegisterOutputParams(GH_OutputParamManager p)
        {
            p.AddMeshParameter("Flat", "F", "The mesh mapped into the XY plane (same vertices and faces, model units)", GH_ParamAccess.item);
            p.AddPointParameter("UV", "UV", "u v of each vertex as points (z = 0)", GH_ParamAccess.list);
            p.AddNumberParameter("Distortion max", "Dx", "Largest angle distortion, degrees (0 for a developable surface)", GH_ParamAccess.item);
            p.AddNumberParameter("Distortion mean", "Dm", "Mean angle distortion, degrees", GH_ParamAccess.item);
        }

        protected override void SolveInstance(IGH_DataAccess da)
        {
            Mesh mesh = null;
            if (!da.GetData(0, ref mesh)) return;
            if (mesh == null || !mesh.IsValid)
            {
                AddRuntimeMessage(GH_RuntimeMessageLevel.Error, "The mesh is not valid");
                return;
            }
            var pinList = new List<int>();
            da.GetDataList(1, pinList);
            double[] xyz;
            int[] triangles;
            MeshArrays.ToSurfaceArrays(mesh, out xyz, out triangles);
            var findings = new Findings();
            var pins = Core.Pins.Check(pinList.ToArray(), xyz.Length / 3, findings);
            if (Report(findings)) return;

            double max = 0, mean = 0;
            var uv = Run(() =>
            {
                using (var s = Native.Surface.FromMesh(xyz, triangles))
                {
                    var r = Lscm.Flatten(s, pins);
                    Lscm.AngleDistortion(s, r, out max, out mean);
                    return r;
                }
            });
            if (uv == null) return;
            // The welded triangle mesh in the plane (vertex i of the output is vertex i of xyz).
            var flatXyz = new double[xyz.Length];
            for (int i = 0; i < uv.Length / 2; i++) { flatXyz[3 * i] = uv[2 * i]; flatXyz[3 * i + 1] = uv[2 * i + 1]; }
            var cells = new int[4 * (triangles.Length / 3)];
            for (int t = 0; t < triangles.Length / 3; t++)
            {
                cells[4 * t] = triangles[3 * t]; cells[4 * t + 1] = triangles[3 * t + 1]; cells[4 * t + 2] = triangles[3 * t + 2];
                cells[4 * t + 3] = -1;
            }
            da.SetData(0, MeshArrays.FromGrid(flatXyz, cells));
            da.SetDataList(1, MeshArrays.Points(flatXyz));
            da.SetData(2, Rhino.RhinoMath.ToDegrees(max));
            da.SetData(3, Rhino.RhinoMath.ToDegrees(mean));
        }
    }
}
