// Plain C# (no RhinoCommon): compiled and tested under Mono by gh-component/tests/run.sh.
// Trim loops and anchors as the binding wants them (ABI 2). Spring Grid: a trimmed face's loops
// become GridInputs trims (outer loop an outline, inner loops holes) and its anchor points
// GridInputs anchors. Trim Grid: curves and grid nodes in the surface's own (u, v) parameters
// become Filtering.Filter's plane (a closed direction as the periodic u), and the filtered
// grid's trim nodes become relaxation constraints on the curves.
using System;
using System.Collections.Generic;
using SpringGrid.Native;

namespace SpringGrid.Grasshopper.Core
{
    /// <summary>One loop of a trimmed face, as Geometry/BrepInput reads it.</summary>
    internal sealed class FaceLoop
    {
        /// <summary>A closed polyline, x y z per point, the closing point not repeated (Loops.Closed).</summary>
        public double[] Xyz;
        /// <summary>The face's outer loop (Rhino BrepLoopType.Outer); otherwise an inner loop (a hole).</summary>
        public bool IsOuter;
        /// <summary>Every trim of the loop runs along the untrimmed surface's own edges (Rhino: IsoStatus
        /// North, South, East or West): the loop trims nothing.</summary>
        public bool AlongSurfaceEdges;
    }

    /// <summary>Trim Grid's filter plane: node and loop (u, v), the periodic direction first.</summary>
    internal sealed class TrimPlane
    {
        public double[] NodeUv;
        public readonly List<TrimLoop> Loops = new List<TrimLoop>();
        /// <summary>The period of u, 0 when the surface is open in both directions.</summary>
        public double Period;
        /// <summary>True when the surface is closed in v: u and v were swapped so it wraps in u.</summary>
        public bool Swapped;
    }

    internal static class Trims
    {
        /// <summary>Spring Grid's GridInputs: inner loops are holes; the outer loop is an outline unless
        /// it runs along the surface's own edges (then it trims nothing and is left out, so the
        /// grid keeps the surface's own boundary). <paramref name="anchors"/>: x y z per point, or
        /// null. Errors (in <paramref name="f"/>, and null returned): ragged anchors, NaN anchors,
        /// more than one outer loop. The loops' own checks are Loops.Closed's.</summary>
        public static GridInputs ForGenerate(IList<FaceLoop> loops, double[] anchors, Findings f)
        {
            if (f == null) throw new ArgumentNullException("f");
            var inputs = new GridInputs();
            int outers = 0;
            if (loops != null)
                foreach (var l in loops)
                {
                    if (l == null || l.Xyz == null) throw new ArgumentNullException("loops");
                    if (l.IsOuter && ++outers > 1)
                    {
                        f.Error("The face has " + outers + " outer loops; a face has one (is the Brep valid?)");
                        return null;
                    }
                    if (l.IsOuter && l.AlongSurfaceEdges) continue;
                    inputs.AddTrim(l.Xyz, l.IsOuter ? TrimKind.Outline : TrimKind.Hole);
                }
            if (anchors != null)
            {
                if (anchors.Length % 3 != 0)
                {
                    f.Error("Anchors need x y z per point, got " + anchors.Length + " numbers");
                    return null;
                }
                for (int i = 0; i < anchors.Length; i += 3)
                {
                    if (!Finite(anchors[i]) || !Finite(anchors[i + 1]) || !Finite(anchors[i + 2]))
                    {
                        f.Error("Anchor " + i / 3 + " is not a finite point");
                        return null;
                    }
                    inputs.AddAnchor(new[] { anchors[i], anchors[i + 1], anchors[i + 2] });
                }
            }
            return inputs;
        }

        /// <summary>Trim Grid's plane from surface parameters: <paramref name="nodeUv"/> (u v per grid
        /// node) and <paramref name="loopsUv"/> (u v per point, with their kinds), the surface closed in
        /// u and/or v with the periods of its domain. A surface closed in v only is swapped so the
        /// filter's periodic direction is u. Closed in both (a torus) is an Error: its loops cannot be
        /// told inside from outside.</summary>
        public static TrimPlane Plane(double[] nodeUv, IList<TrimLoop> loopsUv, bool closedU, bool closedV,
            double periodU, double periodV, Findings f)
        {
            if (nodeUv == null) throw new ArgumentNullException("nodeUv");
            if (loopsUv == null) throw new ArgumentNullException("loopsUv");
            if (f == null) throw new ArgumentNullException("f");
            if (closedU && closedV)
            {
                f.Error("The surface is closed in both directions (a torus); Trim Grid needs it open in at least one");
                return null;
            }
            var p = new TrimPlane { Swapped = closedV };
            double period = closedU ? periodU : closedV ? periodV : 0;
            if ((closedU || closedV) && !(period > 0 && Finite(period)))
            {
                f.Error("The surface's closed direction has no positive period, got " + period);
                return null;
            }
            p.Period = period;
            p.NodeUv = p.Swapped ? Swap(nodeUv) : (double[])nodeUv.Clone();
            foreach (var l in loopsUv)
                p.Loops.Add(new TrimLoop(p.Swapped ? Swap(l.Points) : (double[])l.Points.Clone(), l.Kind));
            return p;
        }

        /// <summary>Relaxation constraints holding each trim node of <paramref name="filtered"/> on its
        /// loop: <paramref name="loopsXyz"/>[i] is loop i of the filter as a closed x y z polyline.</summary>
        public static RelaxConstraints OnLoops(FilterResult filtered, IList<double[]> loopsXyz)
        {
            if (filtered == null) throw new ArgumentNullException("filtered");
            if (loopsXyz == null) throw new ArgumentNullException("loopsXyz");
            var c = new RelaxConstraints();
            foreach (var l in loopsXyz) c.AddClosedCurve(l);
            foreach (var t in filtered.TrimLoop)
                if (t >= loopsXyz.Count) throw new ArgumentException("node on trim loop " + t + " but only " + loopsXyz.Count + " loops", "loopsXyz");
            c.NodeCurve = (int[])filtered.TrimLoop.Clone();
            return c;
        }

        private static double[] Swap(double[] uv)
        {
            if (uv.Length % 2 != 0) throw new ArgumentException("u v pairs needed, got " + uv.Length + " numbers", "uv");
            var r = new double[uv.Length];
            for (int i = 0; i < uv.Length; i += 2) { r[i] = uv[i + 1]; r[i + 1] = uv[i]; }
            return r;
        }

        private static bool Finite(double x) { return !double.IsNaN(x) && !double.IsInfinity(x); }
    }
}
