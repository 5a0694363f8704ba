// Compile-time stand-ins for the RhinoCommon members examples/rhino8_spring_grid.cs (the Rhino 8
// script editor example) uses beyond the plugin's: picking, the command line, the document's
// object and view tables (see Rhino.cs for what these files are and are not). Every body throws:
// the script's Rhino part is compiled here, never run.
using System;
using Rhino.Geometry;

namespace Rhino
{
    public class RhinoApp
    {
        internal RhinoApp() { }
        public static event EventHandler EscapeKeyPressed { add { throw null; } remove { throw null; } }
        public static void Wait() { throw null; }
        public static void WriteLine(string message) { throw null; }
    }
}

namespace Rhino.Commands
{
    public enum Result
    {
        Success = 0,
    }
}

namespace Rhino.DocObjects
{
    public enum ObjectType
    {
        Surface = 8,
    }

    public class ObjRef
    {
        internal ObjRef() { }
        public Brep Brep() { throw null; }
    }
}

namespace Rhino.DocObjects.Tables
{
    public class ObjectTable
    {
        internal ObjectTable() { }
        public Guid AddMesh(Mesh mesh) { throw null; }
        public Guid AddLine(Point3d from, Point3d to) { throw null; }
    }

    public class ViewTable
    {
        internal ViewTable() { }
        public void Redraw() { throw null; }
    }
}

namespace Rhino.Input
{
    public class RhinoGet
    {
        internal RhinoGet() { }
        public static Rhino.Commands.Result GetOneObject(string prompt, bool acceptNothing, Rhino.DocObjects.ObjectType filter, out Rhino.DocObjects.ObjRef rhObject) { throw null; }
        public static Rhino.Commands.Result GetNumber(string prompt, bool acceptNothing, ref double outputNumber, double lowerLimit, double upperLimit) { throw null; }
    }
}
