// The grid filter on its own (sg_filter, ABI 2; paper 7.3-7.4, Eqs. 18-19): a grid cut down by
// trim loops in a parameter plane. GridGenerator.Generate with GridInputs runs the same filter
// inside the pipeline; this is for a grid that already exists (the Trim Grid component).
using System;
using System.Collections.Generic;

namespace SpringGrid.Native
{
    public static class Filtering
    {
        /// <summary>Filters the grid (<paramref name="nodes"/>, <paramref name="cells"/>,
        /// <paramref name="lines"/> as in <see cref="Relaxation.Relax(Surface, double[], int[], int[], RelaxOptions, Func{Stage, long, double, bool})"/>)
        /// against <paramref name="loopsUv"/>, closed polygons with u v per point in the plane of
        /// <paramref name="nodeUv"/> (u v per node). <paramref name="period"/> is the period of u
        /// when the plane wraps (a ring or a closed surface), 0 for none. Each quad follows Eq. (18),
        /// each triangle Eq. (19); ears and two-triangle corners on the new boundary are cleaned
        /// up. <paramref name="options"/> null means the paper's thresholds.
        /// Errors: ArgumentNullException / ArgumentException for null or ragged arrays;
        /// SpringGridException InvalidArgument for counts that do not match, NaN or infinite values,
        /// loops of fewer than 3 points, unknown kinds, a negative or non-finite period or bad
        /// options; InvalidGeometry for loops that cross themselves or each other or leave no cell.</summary>
        /// <remarks>Cost: about O(C log C) plus clipping where loops pass through cells (10 000 quads
        /// and two 500-point holes take about 10 ms).</remarks>
        public static FilterResult Filter(double[] nodes, int[] cells, int[] lines, double[] nodeUv, IList<TrimLoop> loopsUv,
            double period = 0, FilterOptions options = null)
        {
            if (nodeUv == null) throw new ArgumentNullException("nodeUv");
            if (loopsUv == null) throw new ArgumentNullException("loopsUv");
            using (var g = Grid.Create(nodes, cells, lines))
                return Filter(g, nodeUv, loopsUv, period, options);
        }

        internal static FilterResult Filter(GridHandle grid, double[] nodeUv, IList<TrimLoop> loopsUv, double period, FilterOptions options)
        {
            if (grid == null) throw new ArgumentNullException("grid");
            if (nodeUv == null) throw new ArgumentNullException("nodeUv");
            if (loopsUv == null) throw new ArgumentNullException("loopsUv");
            var nodeCount = Interop.Count(nodeUv.Length, 2, "nodeUv");
            uint[] sizes, kinds;
            var points = GridInputs.FlattenLoops(loopsUv, 2, "loopsUv", out sizes, out kinds);
            var pointCount = (UIntPtr)(points.Length / 2);
            var loopCount = (UIntPtr)sizes.Length;
            // The C side wants non-NULL loop arrays even for no loops; a 1-entry buffer with count 0.
            if (points.Length == 0) points = new double[1];
            if (sizes.Length == 0) { sizes = new uint[1]; kinds = new uint[1]; }
            Library.EnsureLoaded();
            var o = (options ?? FilterOptions.Default()).ToNative();
            FilterResultHandle h;
            var status = NativeMethods.sg_filter(grid, nodeUv, nodeCount, points, pointCount, sizes, kinds, loopCount,
                period, ref o, out h);
            using (h)
            {
                Interop.Check(status, "sg_filter");
                var r = new FilterResult();
                GridHandle kept;
                Interop.Check(NativeMethods.sg_filter_result_grid(h, out kept), "sg_filter_result_grid");
                using (kept)
                {
                    r.Nodes = Interop.TwoCall<double>((double[] b, UIntPtr l, out UIntPtr n) => NativeMethods.sg_grid_nodes(kept, b, l, out n), "sg_grid_nodes");
                    r.Cells = Interop.ToManaged(Interop.TwoCall<uint>((uint[] b, UIntPtr l, out UIntPtr n) => NativeMethods.sg_grid_cells(kept, b, l, out n), "sg_grid_cells"));
                    r.Lines = Interop.ToManaged(Interop.TwoCall<uint>((uint[] b, UIntPtr l, out UIntPtr n) => NativeMethods.sg_grid_lines(kept, b, l, out n), "sg_grid_lines"));
                }
                r.NodeOrigin = Interop.ToManaged(Interop.TwoCall<uint>((uint[] b, UIntPtr l, out UIntPtr n) => NativeMethods.sg_filter_result_node_origin(h, b, l, out n), "sg_filter_result_node_origin"));
                r.TrimLoop = Interop.ToManaged(Interop.TwoCall<uint>((uint[] b, UIntPtr l, out UIntPtr n) => NativeMethods.sg_filter_result_trim_loops(h, b, l, out n), "sg_filter_result_trim_loops"));
                r.Ratios = Interop.TwoCall<double>((double[] b, UIntPtr l, out UIntPtr n) => NativeMethods.sg_filter_result_ratios(h, b, l, out n), "sg_filter_result_ratios");
                return r;
            }
        }
    }

    /// <summary>Constraints of <see cref="Relaxation.Relax(Surface, double[], int[], int[], RelaxConstraints, RelaxOptions, Func{Stage, long, double, bool}, out RelaxReport)"/>
    /// besides the surface (sg_constraints): nodes held on polylines (Eq. 10) and at points (Eq. 11).</summary>
    public sealed class RelaxConstraints
    {
        /// <summary>Polylines, x y z per point, at least 2 points each. A closed loop repeats its first
        /// point at the end (<see cref="AddClosedCurve"/>).</summary>
        public readonly List<double[]> Curves = new List<double[]>();
        /// <summary>Per grid node, the index in <see cref="Curves"/> of the curve holding it, or -1;
        /// null holds no node on a curve. Otherwise its length must be the grid's node count.
        /// <see cref="FilterResult.TrimLoop"/> is such an array for the trim loops as curves.</summary>
        public int[] NodeCurve;
        /// <summary>Nodes held at points, with <see cref="PointTargets"/> (x y z each).</summary>
        public readonly List<int> PointNodes = new List<int>();
        public readonly List<double> PointTargets = new List<double>();

        /// <summary>Adds an open polyline (x y z per point) and returns its index.</summary>
        public int AddCurve(double[] xyz)
        {
            if (xyz == null) throw new ArgumentNullException("xyz");
            Interop.Count(xyz.Length, 3, "xyz");
            Curves.Add(xyz);
            return Curves.Count - 1;
        }

        /// <summary>Adds a closed polygon (x y z per point, the closing point not repeated, as a
        /// <see cref="TrimLoop"/>) as a polyline back to its first point, and returns its index.</summary>
        public int AddClosedCurve(double[] xyz)
        {
            if (xyz == null) throw new ArgumentNullException("xyz");
            Interop.Count(xyz.Length, 3, "xyz");
            var closed = new double[xyz.Length + 3];
            Array.Copy(xyz, closed, xyz.Length);
            if (xyz.Length >= 3) Array.Copy(xyz, 0, closed, xyz.Length, 3);
            return AddCurve(closed);
        }

        /// <summary>Holds <paramref name="node"/> at <paramref name="xyz"/>.</summary>
        public void HoldNode(int node, double[] xyz)
        {
            if (xyz == null) throw new ArgumentNullException("xyz");
            if (xyz.Length != 3) throw new ArgumentException("a point target needs x y z, got " + xyz.Length + " values", "xyz");
            PointNodes.Add(node);
            PointTargets.AddRange(xyz);
        }

        internal FlatConstraints Flatten()
        {
            var f = new FlatConstraints();
            int total = 0;
            f.CurvePointCounts = new UIntPtr[Curves.Count];
            for (int i = 0; i < Curves.Count; i++)
            {
                if (Curves[i] == null) throw new ArgumentNullException("Curves[" + i + "]");
                f.CurvePointCounts[i] = Interop.Count(Curves[i].Length, 3, "Curves[" + i + "]");
                total = checked(total + Curves[i].Length);
            }
            f.CurvePoints = new double[total];
            int at = 0;
            foreach (var c in Curves) { Array.Copy(c, 0, f.CurvePoints, at, c.Length); at += c.Length; }
            f.NodeCurve = NodeCurve == null ? null : Interop.ToNative(NodeCurve);
            if (PointTargets.Count != 3 * PointNodes.Count)
                throw new ArgumentException("PointTargets needs x y z for each of the " + PointNodes.Count + " PointNodes, has "
                    + PointTargets.Count + " values", "PointTargets");
            f.PointNodes = Interop.ToNative(PointNodes.ToArray());
            f.PointTargets = PointTargets.ToArray();
            return f;
        }
    }

    internal sealed class FlatConstraints
    {
        internal double[] CurvePoints;
        internal UIntPtr[] CurvePointCounts;
        internal uint[] NodeCurve;
        internal uint[] PointNodes;
        internal double[] PointTargets;

        internal SgConstraints Pin(Pins pins)
        {
            return new SgConstraints
            {
                curve_points = pins.Of(CurvePoints),
                curve_point_counts = pins.Of(CurvePointCounts),
                curve_count = (UIntPtr)CurvePointCounts.Length,
                node_curve = pins.Of(NodeCurve),
                node_curve_count = (UIntPtr)(NodeCurve == null ? 0 : NodeCurve.Length),
                point_nodes = pins.Of(PointNodes),
                point_targets = pins.Of(PointTargets),
                point_count = (UIntPtr)PointNodes.Length,
            };
        }
    }
}
