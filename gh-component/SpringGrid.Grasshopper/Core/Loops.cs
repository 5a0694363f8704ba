// Plain C# (no RhinoCommon): compiled and tested under Mono by gh-component/tests/run.sh.
// Trim curves as the kernel wants them: closed polylines as flat x y z arrays, the closing
// point not repeated, no zero-length segments. Rhino hands over a polyline's points with the
// first repeated at the end (Geometry/BrepInput.cs); this is the clean-up in between.
using System;
using System.Collections.Generic;

namespace SpringGrid.Grasshopper.Core
{
    internal static class Loops
    {
        /// <summary>The closed loop through <paramref name="xyz"/> (3 doubles per point): points closer
        /// than <paramref name="tolerance"/> to the previous kept point are dropped, and so is a last
        /// point that repeats the first. Throws ArgumentException for NaN coordinates, a loop that is
        /// not closed (first and last points farther apart than <paramref name="closeTolerance"/>, when
        /// that is positive) or fewer than 3 distinct points.</summary>
        public static double[] Closed(double[] xyz, double tolerance, double closeTolerance = 0)
        {
            if (xyz == null) throw new ArgumentNullException("xyz");
            if (xyz.Length % 3 != 0) throw new ArgumentException("a loop needs 3 doubles per point, got " + xyz.Length, "xyz");
            if (!(tolerance >= 0)) throw new ArgumentOutOfRangeException("tolerance");
            for (int i = 0; i < xyz.Length; i++)
                if (double.IsNaN(xyz[i]) || double.IsInfinity(xyz[i]))
                    throw new ArgumentException("loop point " + i / 3 + " is NaN or infinite", "xyz");
            int n = xyz.Length / 3;
            if (closeTolerance > 0 && n > 1 && Distance(xyz, 0, n - 1) > closeTolerance)
                throw new ArgumentException("the curve is not closed: its ends are " + Distance(xyz, 0, n - 1).ToString("G4")
                    + " apart (tolerance " + closeTolerance.ToString("G4") + ")", "xyz");
            var kept = new List<int>();
            for (int i = 0; i < n; i++)
                if (kept.Count == 0 || Distance(xyz, i, kept[kept.Count - 1]) > tolerance) kept.Add(i);
            while (kept.Count > 1 && Distance(xyz, kept[kept.Count - 1], kept[0]) <= tolerance) kept.RemoveAt(kept.Count - 1);
            if (kept.Count < 3)
                throw new ArgumentException("a closed loop needs at least 3 distinct points, got " + kept.Count, "xyz");
            var r = new double[3 * kept.Count];
            for (int i = 0; i < kept.Count; i++) Array.Copy(xyz, 3 * kept[i], r, 3 * i, 3);
            return r;
        }

        /// <summary>The loop's length, closing segment included.</summary>
        public static double Perimeter(double[] loop)
        {
            int n = loop.Length / 3;
            double s = 0;
            for (int i = 0; i < n; i++) s += Distance(loop, i, (i + 1) % n);
            return s;
        }

        private static double Distance(double[] xyz, int a, int b)
        {
            double dx = xyz[3 * a] - xyz[3 * b], dy = xyz[3 * a + 1] - xyz[3 * b + 1], dz = xyz[3 * a + 2] - xyz[3 * b + 2];
            return Math.Sqrt(dx * dx + dy * dy + dz * dz);
        }
    }
}
