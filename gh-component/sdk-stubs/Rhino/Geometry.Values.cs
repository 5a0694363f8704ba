// Compile-time stand-ins for RhinoCommon value types (see Rhino.cs for what these files are and
// are not). Point3d, Interval, MeshFace and Line carry their fields so the run test can use them.
using System;

namespace Rhino.Geometry
{
    public struct Point3d
    {
        private double x, y, z;
        public Point3d(double x, double y, double z) { this.x = x; this.y = y; this.z = z; }
        public double X { get { return x; } }
        public double Y { get { return y; } }
        public double Z { get { return z; } }
        public double DistanceTo(Point3d other)
        {
            double dx = x - other.x, dy = y - other.y, dz = z - other.z;
            return Math.Sqrt(dx * dx + dy * dy + dz * dz);
        }
    }

    public struct Interval
    {
        private double t0, t1;
        public Interval(double t0, double t1) { this.t0 = t0; this.t1 = t1; }
        /// <summary>RhinoMath.UnsetValue at both ends.</summary>
        public static Interval Unset { get { return new Interval(-1.23432101234321e+308, -1.23432101234321e+308); } }
        public bool IsValid { get { return t0 > -1.23432101234321e+308 && t1 > -1.23432101234321e+308 && !double.IsNaN(t0) && !double.IsNaN(t1); } }
        public double Min { get { return Math.Min(t0, t1); } }
        public double Max { get { return Math.Max(t0, t1); } }
        public double Length { get { return t1 - t0; } }
    }

    public struct Line
    {
        // Runnable, for Grid Quality's Members output in the run test.
        private Point3d from, to;
        public Line(double x0, double y0, double z0, double x1, double y1, double z1)
        {
            from = new Point3d(x0, y0, z0); to = new Point3d(x1, y1, z1);
        }
        public double Length { get { return from.DistanceTo(to); } }
    }

    public struct MeshFace
    {
        private int a, b, c, d;
        internal MeshFace(int a, int b, int c) { this.a = a; this.b = b; this.c = c; d = c; }
        internal MeshFace(int a, int b, int c, int d) { this.a = a; this.b = b; this.c = c; this.d = d; }
        public int A { get { return a; } }
        public int B { get { return b; } }
        public int C { get { return c; } }
        /// <summary>Equal to C for a triangle, as in RhinoCommon.</summary>
        public int D { get { return d; } }
        public bool IsQuad { get { return c != d; } }
    }

    public enum IsoStatus
    {
        West = 3,
        South = 4,
        East = 5,
        North = 6,
    }

    public enum BrepLoopType
    {
        Outer = 1,
        Inner = 2,
    }
}
