// Compile-time stand-ins for RhinoCommon's surfaces, Breps and curves (see Rhino.cs for what these
// files are and are not). The class chain is RhinoCommon's (BrepFace : SurfaceProxy : Surface :
// GeometryBase : CommonObject); every body throws: no test runs a Brep.
using System.Collections.Generic;
using Rhino.Geometry;
using Rhino.Geometry.Collections;

namespace Rhino.Geometry
{
    public class GeometryBase : Rhino.Runtime.CommonObject
    {
        internal GeometryBase() { }
    }

    public class Surface : GeometryBase
    {
        internal Surface() { }
        public bool ClosestPoint(Point3d testPoint, out double u, out double v) { throw null; }
        public Interval Domain(int direction) { throw null; }
        public bool IsClosed(int direction) { throw null; }
        public Point3d PointAt(double u, double v) { throw null; }
    }

    public class SurfaceProxy : Surface
    {
        internal SurfaceProxy() { }
    }

    public class BrepFace : SurfaceProxy
    {
        internal BrepFace() { }
        public BrepLoopList Loops { get { throw null; } }
        public Surface UnderlyingSurface() { throw null; }
        public Brep DuplicateFace(bool duplicateMeshes) { throw null; }
    }

    public class Brep : GeometryBase
    {
        internal Brep() { }
        public BrepFaceList Faces { get { throw null; } }
        public bool IsSurface { get { throw null; } }
        public static Brep CreateFromSurface(Surface surface) { throw null; }
    }

    public class BrepLoop : GeometryBase
    {
        internal BrepLoop() { }
        public int LoopIndex { get { throw null; } }
        public BrepLoopType LoopType { get { throw null; } }
        public BrepTrimList Trims { get { throw null; } }
        public Curve To3dCurve() { throw null; }
    }

    public class Curve : GeometryBase
    {
        internal Curve() { }
        public bool IsClosed { get { throw null; } }
        public PolylineCurve ToPolyline(double tolerance, double angleTolerance, double minimumLength, double maximumLength) { throw null; }
        public bool TryGetPolyline(out Polyline polyline) { throw null; }
    }

    public class CurveProxy : Curve
    {
        internal CurveProxy() { }
    }

    public class BrepTrim : CurveProxy
    {
        internal BrepTrim() { }
        public IsoStatus IsoStatus { get { throw null; } }
    }

    public class PolylineCurve : Curve
    {
        internal PolylineCurve() { }
    }

    public class Polyline : Rhino.Collections.Point3dList
    {
        internal Polyline() { }
    }

    public class AreaMassProperties
    {
        internal AreaMassProperties() { }
        public static AreaMassProperties Compute(Brep brep) { throw null; }
        public double Area { get { throw null; } }
    }
}

namespace Rhino.Geometry.Collections
{
    public class BrepFaceList
    {
        internal BrepFaceList() { }
        public int Count { get { throw null; } }
        public BrepFace this[int index] { get { throw null; } }
    }

    public class BrepLoopList : IEnumerable<BrepLoop>
    {
        internal BrepLoopList() { }
        public IEnumerator<BrepLoop> GetEnumerator() { throw null; }
        System.Collections.IEnumerator System.Collections.IEnumerable.GetEnumerator() { throw null; }
    }

    public class BrepTrimList : IEnumerable<BrepTrim>
    {
        internal BrepTrimList() { }
        public IEnumerator<BrepTrim> GetEnumerator() { throw null; }
        System.Collections.IEnumerator System.Collections.IEnumerable.GetEnumerator() { throw null; }
    }
}

namespace Rhino.Collections
{
    /// <summary>RhinoCommon's Point3dList : RhinoList&lt;Point3d&gt; (an IList&lt;Point3d&gt;), flattened:
    /// the stubs have no RhinoList&lt;T&gt;. Backed by a List so the run test can build polylines.</summary>
    public class Point3dList : IList<Point3d>
    {
        private readonly List<Point3d> items;
        internal Point3dList() { items = new List<Point3d>(); }
        public int Count { get { return items.Count; } }
        public Point3d this[int index] { get { return items[index]; } set { items[index] = value; } }
        public void Add(Point3d item) { items.Add(item); }
        public void Clear() { items.Clear(); }
        public bool Contains(Point3d item) { return items.Contains(item); }
        public void CopyTo(Point3d[] array, int arrayIndex) { items.CopyTo(array, arrayIndex); }
        public int IndexOf(Point3d item) { return items.IndexOf(item); }
        public void Insert(int index, Point3d item) { items.Insert(index, item); }
        public bool Remove(Point3d item) { return items.Remove(item); }
        public void RemoveAt(int index) { items.RemoveAt(index); }
        public IEnumerator<Point3d> GetEnumerator() { return items.GetEnumerator(); }
        bool ICollection<Point3d>.IsReadOnly { get { return false; } }
        System.Collections.IEnumerator System.Collections.IEnumerable.GetEnumerator() { return items.GetEnumerator(); }
    }
}
