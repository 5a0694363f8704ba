// Plain C# (no RhinoCommon): compiled and tested under Mono by gh-component/tests/run.sh.
// The false-colour map of Grid Quality: q per cell (higher is better) or delta per vertex
// (lower is better) onto a red-yellow-blue ramp, blue = good. Colours are ARGB ints, which
// System.Drawing.Color.FromArgb(int) takes as they are.
using System;

namespace SpringGrid.Grasshopper.Core
{
    internal enum ColourBy { Q = 0, Delta = 1 }

    /// <summary>A mesh as plain arrays with one colour per vertex: what Grid Quality outputs.</summary>
    internal sealed class ColouredMesh
    {
        /// <summary>3 doubles per vertex.</summary>
        public double[] Vertices;
        /// <summary>4 indices per face, -1 as the 4th of a triangle.</summary>
        public int[] Faces;
        /// <summary>One ARGB colour per vertex.</summary>
        public int[] Colours;
    }

    internal static class FalseColour
    {
        /// <summary>The colour of a missing value (NaN: a boundary or singular vertex's delta).</summary>
        public const int NoValue = unchecked((int)0xFFA0A0A0);

        // ColorBrewer's RdYlBu, bad (red) to good (blue).
        private static readonly int[] Stops =
        {
            0xD7191C, 0xFDAE61, 0xFFFFBF, 0xABD9E9, 0x2C7BB6,
        };

        /// <summary>The colour at <paramref name="t"/> in [0, 1] (clamped), 0 bad (red), 1 good (blue),
        /// interpolated linearly between the ramp's stops; NaN gives <see cref="NoValue"/>.</summary>
        public static int Ramp(double t)
        {
            if (double.IsNaN(t)) return NoValue;
            if (t < 0) t = 0;
            if (t > 1) t = 1;
            double x = t * (Stops.Length - 1);
            int i = Math.Min((int)Math.Floor(x), Stops.Length - 2);
            double f = x - i;
            int a = Stops[i], b = Stops[i + 1];
            int r = Lerp((a >> 16) & 0xFF, (b >> 16) & 0xFF, f);
            int g = Lerp((a >> 8) & 0xFF, (b >> 8) & 0xFF, f);
            int bl = Lerp(a & 0xFF, b & 0xFF, f);
            return unchecked((int)0xFF000000) | (r << 16) | (g << 8) | bl;
        }

        private static int Lerp(int a, int b, double f) { return (int)Math.Round(a + (b - a) * f, MidpointRounding.AwayFromZero); }

        /// <summary>The smallest and largest finite value; false if there is none.</summary>
        public static bool FiniteRange(double[] values, out double lo, out double hi)
        {
            lo = double.PositiveInfinity; hi = double.NegativeInfinity;
            foreach (var v in values)
            {
                if (double.IsNaN(v) || double.IsInfinity(v)) continue;
                if (v < lo) lo = v;
                if (v > hi) hi = v;
            }
            return lo <= hi;
        }

        /// <summary>Where <paramref name="value"/> sits on the ramp (0 bad, 1 good) for the range
        /// [lo, hi]; q is better high, delta better low. An empty range (lo == hi) puts every value at "good".</summary>
        public static double Position(double value, double lo, double hi, ColourBy by)
        {
            if (double.IsNaN(value)) return double.NaN;
            double t = hi > lo ? (value - lo) / (hi - lo) : 1.0;
            if (hi > lo && by == ColourBy.Delta) t = 1.0 - t;
            return t;
        }

        /// <summary>A false-colour mesh of the grid (<paramref name="nodes"/>, 4-wide <paramref name="cells"/>).
        /// By q: every cell gets its own vertices (unwelded) in its q colour, <paramref name="values"/>
        /// one q per cell. By delta: the grid's vertices, each in its delta colour, <paramref name="values"/>
        /// one delta per node. <paramref name="lo"/>/<paramref name="hi"/> NaN take the values' finite range.</summary>
        public static ColouredMesh Build(double[] nodes, int[] cells, double[] values, ColourBy by, double lo = double.NaN, double hi = double.NaN)
        {
            if (nodes == null) throw new ArgumentNullException("nodes");
            if (cells == null) throw new ArgumentNullException("cells");
            if (values == null) throw new ArgumentNullException("values");
            if (nodes.Length % 3 != 0) throw new ArgumentException("nodes needs 3 doubles per node", "nodes");
            if (cells.Length % 4 != 0) throw new ArgumentException("cells needs 4 indices per cell", "cells");
            int nodeCount = nodes.Length / 3, cellCount = cells.Length / 4;
            int want = by == ColourBy.Q ? cellCount : nodeCount;
            if (values.Length != want)
                throw new ArgumentException("colouring by " + by + " needs " + want + " values, got " + values.Length, "values");
            GridTopology.CheckCells(cells, nodeCount);
            if (double.IsNaN(lo) || double.IsNaN(hi))
            {
                double flo, fhi;
                if (!FiniteRange(values, out flo, out fhi)) { flo = 0; fhi = 0; }
                if (double.IsNaN(lo)) lo = flo;
                if (double.IsNaN(hi)) hi = fhi;
            }
            if (hi < lo) throw new ArgumentException("the colour range's end " + hi + " is below its start " + lo);

            var m = new ColouredMesh();
            if (by == ColourBy.Delta)
            {
                m.Vertices = (double[])nodes.Clone();
                m.Faces = (int[])cells.Clone();
                m.Colours = new int[nodeCount];
                for (int i = 0; i < nodeCount; i++) m.Colours[i] = Ramp(Position(values[i], lo, hi, by));
                return m;
            }
            int corners = 0;
            for (int c = 0; c < cellCount; c++) corners += cells[4 * c + 3] < 0 ? 3 : 4;
            m.Vertices = new double[3 * corners];
            m.Faces = new int[4 * cellCount];
            m.Colours = new int[corners];
            int v = 0;
            for (int c = 0; c < cellCount; c++)
            {
                int colour = Ramp(Position(values[c], lo, hi, by));
                int k = cells[4 * c + 3] < 0 ? 3 : 4;
                for (int j = 0; j < 4; j++)
                {
                    if (j >= k) { m.Faces[4 * c + j] = -1; continue; }
                    int n = cells[4 * c + j];
                    Array.Copy(nodes, 3 * n, m.Vertices, 3 * v, 3);
                    m.Colours[v] = colour;
                    m.Faces[4 * c + j] = v++;
                }
            }
            return m;
        }
    }
}
