// Plain C# (no RhinoCommon): compiled and tested under Mono by gh-component/tests/run.sh.
// Edges and grid lines of a grid given as 4-wide cells (-1 as a triangle's 4th entry): the
// Spring Grid "Edges" output and the fairness lines Relax Grid derives from a plain mesh.
using System;
using System.Collections.Generic;

namespace SpringGrid.Grasshopper.Core
{
    internal static class GridTopology
    {
        /// <summary>Throws ArgumentException unless every cell has 3 or 4 distinct nodes below
        /// <paramref name="nodeCount"/> (-1 only as the 4th entry).</summary>
        public static void CheckCells(int[] cells, int nodeCount)
        {
            if (cells == null) throw new ArgumentNullException("cells");
            if (cells.Length % 4 != 0) throw new ArgumentException("cells needs 4 indices per cell, got " + cells.Length, "cells");
            for (int c = 0; c < cells.Length; c += 4)
            {
                int k = cells[c + 3] == -1 ? 3 : 4;
                for (int j = 0; j < k; j++)
                {
                    int n = cells[c + j];
                    if (n < 0 || n >= nodeCount)
                        throw new ArgumentException("cell " + c / 4 + " names node " + n + "; the grid has " + nodeCount + " nodes", "cells");
                    for (int i = 0; i < j; i++)
                        if (cells[c + i] == n) throw new ArgumentException("cell " + c / 4 + " repeats node " + n, "cells");
                }
            }
        }

        /// <summary>The grid's unique edges, 2 node indices each (smaller first), sorted: the cells'
        /// sides, each shared side once. Cost O(E log E).</summary>
        public static int[] Edges(int[] cells, int nodeCount)
        {
            CheckCells(cells, nodeCount);
            var keys = new List<long>(cells.Length);
            for (int c = 0; c < cells.Length; c += 4)
            {
                int k = cells[c + 3] == -1 ? 3 : 4;
                for (int j = 0; j < k; j++)
                {
                    int a = cells[c + j], b = cells[c + (j + 1) % k];
                    keys.Add(a < b ? ((long)a << 32) | (uint)b : ((long)b << 32) | (uint)a);
                }
            }
            keys.Sort();
            var r = new List<int>();
            for (int i = 0; i < keys.Count; i++)
            {
                if (i > 0 && keys[i] == keys[i - 1]) continue;
                r.Add((int)(keys[i] >> 32));
                r.Add((int)(keys[i] & 0xFFFFFFFF));
            }
            return r.ToArray();
        }

        /// <summary>Grid lines through the regular interior nodes, 3 indices a v b each (the input
        /// <c>lines</c> of sg_relax): at a node whose cells close a fan of 4 (quads) or 6 (triangles)
        /// edge neighbours, the pairs of opposite neighbours. Boundary, singular and non-manifold
        /// nodes get none. The cells must be oriented consistently.</summary>
        public static int[] Lines(int[] cells, int nodeCount)
        {
            CheckCells(cells, nodeCount);
            // For each node, its cells' (previous, next) corners around it.
            var fans = new List<int>[nodeCount];
            for (int c = 0; c < cells.Length; c += 4)
            {
                int k = cells[c + 3] == -1 ? 3 : 4;
                for (int j = 0; j < k; j++)
                {
                    int v = cells[c + j];
                    if (fans[v] == null) fans[v] = new List<int>();
                    fans[v].Add(cells[c + (j + k - 1) % k]);
                    fans[v].Add(cells[c + (j + 1) % k]);
                }
            }
            var lines = new List<int>();
            var ring = new List<int>();
            for (int v = 0; v < nodeCount; v++)
            {
                var fan = fans[v];
                if (fan == null) continue;
                int count = fan.Count / 2;
                if (count != 4 && count != 6) continue;
                if (!Ring(fan, ring)) continue;
                int half = count / 2;
                for (int i = 0; i < half; i++)
                {
                    lines.Add(ring[i]); lines.Add(v); lines.Add(ring[i + half]);
                }
            }
            return lines.ToArray();
        }

        // Chains the (prev, next) pairs into one closed cycle of distinct neighbours: the cell after
        // (p, n) is the one whose prev is n. False for an open (boundary) or non-manifold fan.
        private static bool Ring(List<int> fan, List<int> ring)
        {
            ring.Clear();
            int count = fan.Count / 2;
            var byPrev = new Dictionary<int, int>();
            for (int i = 0; i < count; i++)
            {
                if (byPrev.ContainsKey(fan[2 * i])) return false;
                byPrev.Add(fan[2 * i], i);
            }
            int cur = 0;
            for (int step = 0; step < count; step++)
            {
                int next = fan[2 * cur + 1];
                if (ring.Contains(next)) return false;
                ring.Add(next);
                if (!byPrev.TryGetValue(next, out cur)) return false;
            }
            return cur == 0;
        }
    }
}
