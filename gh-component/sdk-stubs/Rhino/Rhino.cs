// Compile-time stand-ins for exactly the RhinoCommon types and members that SpringGrid.Grasshopper
// and examples/rhino8_spring_grid.cs use (plus the few tests/StubRunTests.cs reads), written from
// RhinoCommon's public SDK surface (PyPI rhino-stubs-typed 8.20.25157, generated from
// RhinoCommon.dll, and McNeel's documentation); NOT McNeel's code. tests/check_sdk_stubs.py holds
// every type and member here against those typed stubs. Bodies throw unless a runtime behaviour is
// needed by tests/StubRunTests.cs; such behaviour is the simplest one consistent with the docs.
using System;

namespace Rhino
{
    public class RhinoDoc
    {
        internal RhinoDoc() { }
        /// <summary>No document is open under the stubs: null (code must handle that, as in Rhino
        /// between documents).</summary>
        public static RhinoDoc ActiveDoc { get { return null; } }
        public double ModelAbsoluteTolerance { get { throw null; } }
        public Rhino.DocObjects.Tables.ObjectTable Objects { get { throw null; } }
        public Rhino.DocObjects.Tables.ViewTable Views { get { throw null; } }
    }

    public static class RhinoMath
    {
        public static double ToDegrees(double radians) { return radians * (180.0 / Math.PI); }
        public static double ToRadians(double degrees) { return degrees * (Math.PI / 180.0); }
    }
}

namespace Rhino.Runtime
{
    public class CommonObject
    {
        internal CommonObject() { }
        public bool IsValid { get { return IsValidCore(); } }
        internal virtual bool IsValidCore() { throw null; }
    }
}
