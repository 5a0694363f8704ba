// =====================================================================================
// NOT IN THE C ABI YET. Trimming a grid by closed curves and holding nodes at anchor points
// need entry points that include/springgrid.h (ABI 1) does not have; they are planned for
// ABI 2. This file is the ONE place the plugin routes trims and anchors to: the inputs are
// checked for real, then the call fails with AbiFeatureMissingException ("trimming needs
// springgrid ABI 2"). Nothing here calls native code. When ABI 2 lands, only the body of
// PendingAbi2.TrimAndAnchor changes (and Library.ExpectedAbiVersion becomes 2).
// =====================================================================================
using System;
using System.Collections.Generic;

namespace SpringGrid.Native
{
    /// <summary>A feature the plugin has inputs for but the loaded library's C ABI does not
    /// offer yet. The message starts with "trimming needs springgrid ABI N".</summary>
    [Serializable]
    public sealed class AbiFeatureMissingException : NotSupportedException
    {
        public uint RequiredAbi { get; }
        public uint LoadedAbi { get; }

        public AbiFeatureMissingException(string feature, uint requiredAbi, uint loadedAbi)
            : base("trimming needs springgrid ABI " + requiredAbi + " (" + feature + "); this SpringGrid.Native "
                + "speaks ABI " + loadedAbi + ", which has no trim or anchor entry points yet")
        {
            RequiredAbi = requiredAbi;
            LoadedAbi = loadedAbi;
        }
    }

    /// <summary>Trim loops and anchor points in model coordinates: the input of the ABI 2 entry point.</summary>
    internal sealed class GridConstraints
    {
        /// <summary>Closed polylines, 3 doubles per point, the closing point not repeated, at least
        /// 3 points each. The first is the outer boundary when <see cref="FirstIsOuter"/>; the rest are holes.</summary>
        public readonly List<double[]> Loops = new List<double[]>();
        public bool FirstIsOuter { get; set; }
        /// <summary>Anchor points, 3 doubles each: the nearest grid node is held there. Null or empty for none.</summary>
        public double[] Anchors { get; set; }

        public bool IsEmpty
        {
            get { return Loops.Count == 0 && (Anchors == null || Anchors.Length == 0); }
        }

        /// <summary>Throws ArgumentException naming the first bad loop or anchor.</summary>
        public void Validate()
        {
            for (int i = 0; i < Loops.Count; i++)
            {
                var loop = Loops[i];
                if (loop == null) throw new ArgumentNullException("Loops[" + i + "]");
                Interop.Count(loop.Length, 3, "Loops[" + i + "]");
                if (loop.Length < 9)
                    throw new ArgumentException("trim loop " + i + " has " + loop.Length / 3 + " points; a closed loop needs at least 3", "Loops");
                CheckFinite(loop, "trim loop " + i);
            }
            if (Anchors != null)
            {
                Interop.Count(Anchors.Length, 3, "Anchors");
                CheckFinite(Anchors, "anchors");
            }
        }

        private static void CheckFinite(double[] xyz, string what)
        {
            for (int k = 0; k < xyz.Length; k++)
                if (double.IsNaN(xyz[k]) || double.IsInfinity(xyz[k]))
                    throw new ArgumentException(what + ": point " + k / 3 + " is NaN or infinite", what);
        }
    }

    /// <summary>The ABI 2 entry point (not native yet; see the banner above). Callers that would
    /// do expensive work before reaching <see cref="TrimAndAnchor"/> (Spring Grid generates the
    /// untrimmed grid first) call <see cref="EnsureAvailable"/> up front to fail fast.</summary>
    internal static class PendingAbi2
    {
        /// <summary>The ABI that will carry trimming and anchors.</summary>
        internal const uint RequiredAbi = 2;

        /// <summary>False with this binding: it loads only ABI <see cref="Library.ExpectedAbiVersion"/> libraries.</summary>
        internal static bool IsAvailable
        {
            get { return Library.ExpectedAbiVersion >= RequiredAbi; }
        }

        /// <summary>Validates <paramref name="constraints"/> (ArgumentException) and throws
        /// <see cref="AbiFeatureMissingException"/> unless the ABI 2 entry point exists.</summary>
        internal static void EnsureAvailable(GridConstraints constraints)
        {
            if (constraints == null) throw new ArgumentNullException("constraints");
            constraints.Validate();
            if (IsAvailable) return;
            var what = new List<string>();
            if (constraints.Loops.Count > 0) what.Add(constraints.Loops.Count + " trim loop(s)");
            if (constraints.Anchors != null && constraints.Anchors.Length > 0) what.Add(constraints.Anchors.Length / 3 + " anchor(s)");
            if (what.Count == 0) what.Add("no constraints given");
            throw new AbiFeatureMissingException(string.Join(", ", what.ToArray()), RequiredAbi, Library.ExpectedAbiVersion);
        }

        /// <summary>Trims the grid (<paramref name="nodes"/>, <paramref name="cells"/> as in
        /// <see cref="Quality.Evaluate"/>) on <paramref name="surface"/> by the loops of
        /// <paramref name="constraints"/>, holds the nearest nodes at its anchors and relaxes the
        /// result. Checks every argument (ArgumentNullException / ArgumentException) and then throws
        /// <see cref="AbiFeatureMissingException"/>: ABI 1 has no such entry point.</summary>
        internal static GridResult TrimAndAnchor(Surface surface, double[] nodes, int[] cells, GridConstraints constraints,
            RelaxOptions options = null, Func<Stage, long, double, bool> progress = null)
        {
            if (surface == null) throw new ArgumentNullException("surface");
            if (nodes == null) throw new ArgumentNullException("nodes");
            if (cells == null) throw new ArgumentNullException("cells");
            if (constraints == null) throw new ArgumentNullException("constraints");
            Interop.Count(nodes.Length, 3, "nodes");
            Interop.Count(cells.Length, 4, "cells");
            EnsureAvailable(constraints);
            throw new InvalidOperationException("unreachable: EnsureAvailable throws with ABI 1");
        }
    }
}
