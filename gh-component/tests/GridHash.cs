// The dump line of scripts/example_grids.py for a grid: "name nodes cells fnv1a64", FNV-1a 64
// over the node coordinates' f64 bits (8 little-endian bytes each) then the cells (4 indices per
// cell, a triangle padded with SG_NO_NODE, 4 little-endian bytes each). Shared by BindingTests and
// CoreTests.
using System;
using SpringGrid.Native;

internal static class GridHash
{
    private static ulong Bytes(ulong h, ulong v, int count)
    {
        for (int i = 0; i < count; i++)
        {
            h ^= (v >> (8 * i)) & 0xff;
            h *= 0x100000001b3UL;
        }
        return h;
    }

    internal static string Line(string name, GridResult r)
    {
        ulong h = 0xcbf29ce484222325UL;
        foreach (var x in r.Nodes) h = Bytes(h, (ulong)BitConverter.DoubleToInt64Bits(x), 8);
        foreach (var c in r.Cells) h = Bytes(h, unchecked((uint)c), 4);  // -1 is SG_NO_NODE
        return name + " " + (r.Nodes.Length / 3) + " " + (r.Cells.Length / 4) + " " + h.ToString("x16");
    }
}
