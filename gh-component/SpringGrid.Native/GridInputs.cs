// The inputs of sg_generate_with besides the surface and the options (ABI 2): trim loops and
// anchors in model coordinates. Managed lists here; flattened into the C arrays of
// sg_grid_inputs (points loop after loop, per-loop sizes and kinds, anchors with their optional
// matrix node) only for the call, pinned, so the sizes always add up by construction.
using System;
using System.Collections.Generic;

namespace SpringGrid.Native
{
    /// <summary>A closed trim polygon, the closing point not repeated: x y z per point (model units)
    /// for <see cref="GridInputs"/>, u v per point (the parameter plane) for <see cref="Filtering"/>.
    /// At least 3 points; the library checks that (InvalidArgument) and that the loop stays on the
    /// surface and crosses nothing (InvalidGeometry).</summary>
    public sealed class TrimLoop
    {
        public double[] Points;
        public TrimKind Kind;

        public TrimLoop(double[] points, TrimKind kind = TrimKind.Hole)
        {
            Points = points;
            Kind = kind;
        }
    }

    /// <summary>A point to hold a grid node at (paper 4.1.3): the nearest node, or the node at matrix
    /// <see cref="Row"/>, <see cref="Column"/> when both are given (-1 = nearest).</summary>
    public sealed class Anchor
    {
        /// <summary>x y z, model units; at most the tolerance from the surface.</summary>
        public double[] Point;
        public int Row, Column;

        public Anchor(double[] point, int row = -1, int column = -1)
        {
            Point = point;
            Row = row;
            Column = column;
        }
    }

    /// <summary>Trims and anchors for <see cref="GridGenerator.Generate(Surface, GenerateOptions, GridInputs, Func{Stage, long, double, bool})"/>
    /// (sg_grid_inputs). The grid is generated on the untrimmed surface, filtered against the trims
    /// (Eqs. 18-19, stage <see cref="Stage.Filtering"/>) and relaxed with the new boundary nodes held
    /// on their loops and each anchor holding its node. Empty (the default) is plain sg_generate.</summary>
    public sealed class GridInputs
    {
        public readonly List<TrimLoop> Trims = new List<TrimLoop>();
        public readonly List<Anchor> Anchors = new List<Anchor>();
        /// <summary>How far from the surface a trim point or an anchor may be, model units; 0 (the
        /// default, as sg_grid_inputs_default) means twice the surface mesh's mean edge length;
        /// negative or non-finite is an InvalidArgument.</summary>
        public double Tolerance;

        public bool IsEmpty
        {
            get { return Trims.Count == 0 && Anchors.Count == 0; }
        }

        /// <summary>Adds a loop (x y z per point) and returns this.</summary>
        public GridInputs AddTrim(double[] xyz, TrimKind kind = TrimKind.Hole)
        {
            Trims.Add(new TrimLoop(xyz, kind));
            return this;
        }

        /// <summary>Adds an anchor (x y z) and returns this.</summary>
        public GridInputs AddAnchor(double[] xyz, int row = -1, int column = -1)
        {
            Anchors.Add(new Anchor(xyz, row, column));
            return this;
        }

        /// <summary>The C arrays. Throws ArgumentNullException for a null loop, anchor or point array,
        /// ArgumentException for a loop not 3 doubles per point or an anchor not 3 doubles; everything
        /// else (NaN, short loops, unknown kinds, the tolerance) is the library's to check.</summary>
        internal FlatGridInputs Flatten()
        {
            var f = new FlatGridInputs { Tolerance = Tolerance };
            f.TrimPoints = FlattenLoops(Trims, 3, "Trims", out f.LoopSizes, out f.Kinds);
            f.AnchorPoints = new double[3 * Anchors.Count];
            bool anyNode = false;
            var nodes = new uint[2 * Anchors.Count];
            for (int i = 0; i < Anchors.Count; i++)
            {
                var a = Anchors[i];
                if (a == null) throw new ArgumentNullException("Anchors[" + i + "]");
                if (a.Point == null) throw new ArgumentNullException("Anchors[" + i + "].Point");
                if (a.Point.Length != 3)
                    throw new ArgumentException("anchor " + i + " has " + a.Point.Length + " coordinates, not x y z", "Anchors");
                Array.Copy(a.Point, 0, f.AnchorPoints, 3 * i, 3);
                nodes[2 * i] = unchecked((uint)a.Row);
                nodes[2 * i + 1] = unchecked((uint)a.Column);
                anyNode |= a.Row != -1 || a.Column != -1;
            }
            f.AnchorNodes = anyNode ? nodes : null; // NULL: the nearest node for every anchor
            return f;
        }

        /// <summary>Loops (width doubles per point) into one array, loop after loop, with per-loop
        /// sizes and kinds.</summary>
        internal static double[] FlattenLoops(IList<TrimLoop> loops, int width, string name, out uint[] sizes, out uint[] kinds)
        {
            sizes = new uint[loops.Count];
            kinds = new uint[loops.Count];
            int total = 0;
            for (int i = 0; i < loops.Count; i++)
            {
                var l = loops[i];
                if (l == null) throw new ArgumentNullException(name + "[" + i + "]");
                if (l.Points == null) throw new ArgumentNullException(name + "[" + i + "].Points");
                sizes[i] = (uint)Interop.Count(l.Points.Length, width, name + "[" + i + "].Points").ToUInt64();
                kinds[i] = (uint)l.Kind;
                total = checked(total + l.Points.Length);
            }
            var points = new double[total];
            int at = 0;
            foreach (var l in loops)
            {
                Array.Copy(l.Points, 0, points, at, l.Points.Length);
                at += l.Points.Length;
            }
            return points;
        }
    }

    /// <summary>sg_grid_inputs as managed arrays (internal: the tests break them on purpose).</summary>
    internal sealed class FlatGridInputs
    {
        internal double[] TrimPoints;
        internal uint[] LoopSizes;
        internal uint[] Kinds;
        internal double[] AnchorPoints;
        internal uint[] AnchorNodes;
        internal double Tolerance;

        /// <summary>The C struct pointing into arrays pinned by <paramref name="pins"/>; valid until it is disposed.</summary>
        internal SgGridInputs Pin(Pins pins)
        {
            var s = NativeMethods.sg_grid_inputs_default();
            s.trim_points = pins.Of(TrimPoints);
            s.trim_point_count = Interop.Count(TrimPoints == null ? 0 : TrimPoints.Length, 3, "trim points");
            s.trim_loop_sizes = pins.Of(LoopSizes);
            s.trim_kinds = pins.Of(Kinds);
            s.trim_loop_count = (UIntPtr)(LoopSizes == null ? 0 : LoopSizes.Length);
            s.anchor_points = pins.Of(AnchorPoints);
            s.anchor_nodes = pins.Of(AnchorNodes);
            s.anchor_count = Interop.Count(AnchorPoints == null ? 0 : AnchorPoints.Length, 3, "anchor points");
            s.tolerance = Tolerance;
            return s;
        }
    }
}
