// Compile-time stand-ins for exactly the Grasshopper 1 SDK types and members that
// SpringGrid.Grasshopper uses (plus the few tests/StubRunTests.cs reads), written from its public
// SDK surface (PyPI grasshopper-stubs-typed 8.20.25157, generated from
// Grasshopper.dll, and McNeel's documentation for the protected members those stubs omit); NOT
// McNeel's code. tests/check_sdk_stubs.py holds every type and member here against those typed
// stubs (protected ones against its commented allow-list). The class chain is Grasshopper's
// (GH_Component : GH_ActiveObject : GH_DocumentObject : GH_InstanceDescription).
//
// Runtime behaviour, for tests/StubRunTests.cs: the constructor registers the parameters (as
// Grasshopper's PostConstructor does: RegisterInputParams, then RegisterOutputParams), the
// managers record what is added (an integer input is a Param_Integer, so a component's cast of it
// works or fails as in Grasshopper), and runtime messages are recorded per level. What
// Grasshopper does around SolveInstance (collecting data, iterating, previews) is not stood in for.
using System;
using System.Collections.Generic;
using System.Drawing;
using Grasshopper.Kernel.Parameters;

namespace Grasshopper.Kernel
{
    public abstract class GH_InstanceDescription
    {
        private readonly string name, category;

        internal GH_InstanceDescription(string name, string nickname, string description, string category, string subCategory)
        {
            this.name = name;
            this.category = category;
        }

        public string Name { get { return name; } }
        public string Category { get { return category; } }
    }

    public abstract class GH_DocumentObject : GH_InstanceDescription
    {
        internal GH_DocumentObject(string name, string nickname, string description, string category, string subCategory)
            : base(name, nickname, description, category, subCategory) { }

        public abstract Guid ComponentGuid { get; }
        public virtual GH_Exposure Exposure { get { return GH_Exposure.primary; } }
        protected virtual Bitmap Icon { get { return null; } }
    }

    public abstract class GH_ActiveObject : GH_DocumentObject
    {
        private readonly Dictionary<GH_RuntimeMessageLevel, List<string>> messages = new Dictionary<GH_RuntimeMessageLevel, List<string>>();

        internal GH_ActiveObject(string name, string nickname, string description, string category, string subCategory)
            : base(name, nickname, description, category, subCategory) { }

        public virtual void AddRuntimeMessage(GH_RuntimeMessageLevel level, string text)
        {
            List<string> list;
            if (!messages.TryGetValue(level, out list)) messages[level] = list = new List<string>();
            list.Add(text);
        }

        public IList<string> RuntimeMessages(GH_RuntimeMessageLevel level)
        {
            List<string> list;
            return messages.TryGetValue(level, out list) ? new List<string>(list) : new List<string>();
        }

        /// <summary>The worst level recorded: Error over Warning over Remark over Blank.</summary>
        public GH_RuntimeMessageLevel RuntimeMessageLevel
        {
            get
            {
                foreach (var l in new[] { GH_RuntimeMessageLevel.Error, GH_RuntimeMessageLevel.Warning, GH_RuntimeMessageLevel.Remark })
                    if (messages.ContainsKey(l) && messages[l].Count > 0) return l;
                return GH_RuntimeMessageLevel.Blank;
            }
        }

        public void ClearRuntimeMessages() { messages.Clear(); }
    }

    public abstract class GH_Component : GH_ActiveObject
    {
        private readonly GH_ComponentParamServer parameters = new GH_ComponentParamServer();

        protected GH_Component(string name, string nickname, string description, string category, string subCategory)
            : base(name, nickname, description, category, subCategory)
        {
            RegisterInputParams(new GH_InputParamManager(this));
            RegisterOutputParams(new GH_OutputParamManager(this));
        }

        public GH_ComponentParamServer Params { get { return parameters; } }

        protected abstract void RegisterInputParams(GH_InputParamManager pManager);
        protected abstract void RegisterOutputParams(GH_OutputParamManager pManager);
        protected abstract void SolveInstance(IGH_DataAccess DA);

        protected class GH_InputParamManager
        {
            private readonly GH_Component owner;
            internal GH_InputParamManager(GH_Component owner) { this.owner = owner; }

            private int Add(IGH_Param p)
            {
                owner.parameters.Input.Add(p);
                return owner.parameters.Input.Count - 1;
            }

            public IGH_Param this[int index] { get { return owner.parameters.Input[index]; } }

            public int AddBooleanParameter(string name, string nickname, string description, GH_ParamAccess access, bool @default) { return Add(new StubParam(name, access, @default)); }
            public int AddBrepParameter(string name, string nickname, string description, GH_ParamAccess access) { return Add(new StubParam(name, access, null)); }
            public int AddCurveParameter(string name, string nickname, string description, GH_ParamAccess access) { return Add(new StubParam(name, access, null)); }
            public int AddIntegerParameter(string name, string nickname, string description, GH_ParamAccess access) { return Add(new Param_Integer(name, access, null)); }
            public int AddIntegerParameter(string name, string nickname, string description, GH_ParamAccess access, int @default) { return Add(new Param_Integer(name, access, @default)); }
            public int AddIntervalParameter(string name, string nickname, string description, GH_ParamAccess access) { return Add(new StubParam(name, access, null)); }
            public int AddMeshParameter(string name, string nickname, string description, GH_ParamAccess access) { return Add(new StubParam(name, access, null)); }
            public int AddNumberParameter(string name, string nickname, string description, GH_ParamAccess access) { return Add(new StubParam(name, access, null)); }
            public int AddNumberParameter(string name, string nickname, string description, GH_ParamAccess access, double @default) { return Add(new StubParam(name, access, @default)); }
            public int AddPointParameter(string name, string nickname, string description, GH_ParamAccess access) { return Add(new StubParam(name, access, null)); }
        }

        protected class GH_OutputParamManager
        {
            private readonly GH_Component owner;
            internal GH_OutputParamManager(GH_Component owner) { this.owner = owner; }

            private int Add(string name, GH_ParamAccess access)
            {
                owner.parameters.Output.Add(new StubParam(name, access, null));
                return owner.parameters.Output.Count - 1;
            }


            public int AddBooleanParameter(string name, string nickname, string description, GH_ParamAccess access) { return Add(name, access); }
            public int AddIntegerParameter(string name, string nickname, string description, GH_ParamAccess access) { return Add(name, access); }
            public int AddLineParameter(string name, string nickname, string description, GH_ParamAccess access) { return Add(name, access); }
            public int AddMeshParameter(string name, string nickname, string description, GH_ParamAccess access) { return Add(name, access); }
            public int AddNumberParameter(string name, string nickname, string description, GH_ParamAccess access) { return Add(name, access); }
            public int AddPointParameter(string name, string nickname, string description, GH_ParamAccess access) { return Add(name, access); }
        }
    }

    public class GH_ComponentParamServer
    {
        private readonly List<IGH_Param> input = new List<IGH_Param>(), output = new List<IGH_Param>();
        internal GH_ComponentParamServer() { }
        public List<IGH_Param> Input { get { return input; } }
        public List<IGH_Param> Output { get { return output; } }
    }

    public interface IGH_Param
    {
        GH_ParamAccess Access { get; }
        bool Optional { get; set; }
        int SourceCount { get; }
    }

    /// <summary>Not an SDK type: the stand-ins' parameter for every kind the plugin adds except
    /// integers (Param_Integer). Internal, so the plugin cannot see it.</summary>
    internal sealed class StubParam : IGH_Param
    {
        internal StubParam(string name, GH_ParamAccess access, object persistent)
        {
            StubName = name; StubAccess = access; StubPersistent = persistent;
        }
        internal readonly string StubName;
        internal readonly GH_ParamAccess StubAccess;
        internal readonly object StubPersistent;
        public GH_ParamAccess Access { get { return StubAccess; } }
        public bool Optional { get; set; }
        /// <summary>No wires under the stubs.</summary>
        public int SourceCount { get { return 0; } }
    }

    public interface IGH_DataAccess
    {
        bool GetData<T>(int index, ref T destination);
        bool GetDataList<T>(int index, List<T> list);
        bool SetData(int paramIndex, object data);
        bool SetDataList(int paramIndex, System.Collections.IEnumerable data);
    }
}

namespace Grasshopper.Kernel.Parameters
{
    /// <summary>Grasshopper's Param_Integer : GH_PersistentParam&lt;GH_Integer&gt;, flattened to an IGH_Param.</summary>
    public class Param_Integer : IGH_Param
    {
        private readonly List<KeyValuePair<string, int>> named = new List<KeyValuePair<string, int>>();

        internal Param_Integer(string name, GH_ParamAccess access, int? persistent)
        {
            StubName = name; StubAccess = access; StubPersistent = persistent;
        }
        internal readonly string StubName;
        internal readonly GH_ParamAccess StubAccess;
        internal readonly int? StubPersistent;

        public GH_ParamAccess Access { get { return StubAccess; } }
        public bool Optional { get; set; }
        public int SourceCount { get { return 0; } }
        public void AddNamedValue(string name, int value) { named.Add(new KeyValuePair<string, int>(name, value)); }
    }
}
