// Compile-time stand-ins for Grasshopper 1's plugin registration, document and enums (see
// Kernel.Component.cs for what these files are and are not).
using System;
using System.Drawing;

namespace Grasshopper
{
    public class Instances
    {
        internal Instances() { }
        public static Kernel.GH_ComponentServer ComponentServer { get { throw null; } }
    }
}

namespace Grasshopper.Kernel
{
    public abstract class GH_AssemblyInfo
    {
        public virtual string Name { get { throw null; } }
        public virtual string Description { get { throw null; } }
        public virtual Guid Id { get { throw null; } }
        public virtual string Version { get { throw null; } }
        public virtual string AuthorName { get { throw null; } }
        public virtual string AuthorContact { get { throw null; } }
        public virtual Bitmap Icon { get { throw null; } }
    }

    public abstract class GH_AssemblyPriority
    {
        public abstract GH_LoadingInstruction PriorityLoad();
    }

    public class GH_ComponentServer
    {
        internal GH_ComponentServer() { }
        public void AddCategoryIcon(string fullCategoryName, Bitmap icon) { throw null; }
        public void AddCategorySymbolName(string fullCategoryName, char symbol) { throw null; }
    }

    public class GH_Document
    {
        internal GH_Document() { }
        /// <summary>No keyboard under the stubs: Esc is never down.</summary>
        public static bool IsEscapeKeyDown() { return false; }
    }

    public enum GH_Exposure
    {
        primary = 2,
        secondary = 4,
    }

    public enum GH_ParamAccess
    {
        item = 0,
        list = 1,
    }

    public enum GH_RuntimeMessageLevel
    {
        Blank = 0,
        Warning = 10,
        Error = 20,
        Remark = 255,
    }

    public enum GH_LoadingInstruction
    {
        Proceed = 0,
    }
}
