// Not compiled here (needs the Grasshopper SDK); see gh-component/README.md.
// What every SpringGrid component shares: the surface input and turning binding errors into
// runtime messages. Components stay thin: guard returns, one binding call, outputs.
using System;
using Grasshopper.Kernel;
using Rhino.Geometry;
using SpringGrid.Grasshopper.Geometry;
using SpringGrid.Native;

namespace SpringGrid.Grasshopper.Components
{
    public abstract class SpringGridComponentBase : GH_Component
    {
        protected const int SurfaceInput = 0;

        protected SpringGridComponentBase(string name, string nickname, string description)
            : base(name, nickname, description, "SpringGrid", "Grid") { }

        protected override void RegisterInputParams(GH_InputParamManager p)
        {
            p.AddMeshParameter("Surface", "S", "The four-sided free-form surface as a mesh", GH_ParamAccess.item);
            RegisterMoreInputs(p);
        }

        protected abstract void RegisterMoreInputs(GH_InputParamManager p);

        /// <summary>Reads the surface input into a native surface, or reports why not and returns null.</summary>
        protected Native.Surface ReadSurface(IGH_DataAccess da)
        {
            Mesh mesh = null;
            if (!da.GetData(SurfaceInput, ref mesh) || mesh == null) return null;
            if (!mesh.IsValid)
            {
                AddRuntimeMessage(GH_RuntimeMessageLevel.Error, "The surface mesh is not valid.");
                return null;
            }
            double[] xyz;
            int[] triangles;
            MeshArrays.ToArrays(mesh, out xyz, out triangles);
            return Run(() => Native.Surface.FromMesh(xyz, triangles));
        }

        /// <summary>Runs a binding call; a SpringGridException becomes a runtime message (input errors as
        /// warnings of what to fix, cancellation as a remark, anything else as an error).</summary>
        protected T Run<T>(Func<T> call) where T : class
        {
            try
            {
                return call();
            }
            catch (SpringGridException e) when (e.Status == Status.Cancelled)
            {
                AddRuntimeMessage(GH_RuntimeMessageLevel.Remark, "Cancelled.");
            }
            catch (SpringGridException e)
            {
                AddRuntimeMessage(e.IsInputError ? GH_RuntimeMessageLevel.Warning : GH_RuntimeMessageLevel.Error, e.NativeMessage);
            }
            catch (Exception e) when (e is ArgumentException || e is InvalidOperationException || e is DllNotFoundException)
            {
                AddRuntimeMessage(GH_RuntimeMessageLevel.Error, e.Message);
            }
            return null;
        }

        /// <summary>Progress callback: Esc in Rhino cancels the run.</summary>
        protected static bool KeepGoing(Stage stage, long iteration, double residual)
        {
            return !GH_Document.IsEscapeKeyDown();
        }
    }
}
