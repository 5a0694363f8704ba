// The dump line of scripts/example_grids.py for a grid: "name nodes cells fnv1a64", FNV-1a 64
// taken a word at a time over the node coordinates' f64 bits then the cells (4 indices per cell,
// a triangle padded with SG_NO_NODE). Shared by BindingTests and CoreTests.
using System;
using SpringGrid.Native;

internal static class GridHash
{
    private static ulong Word(ulong h, ulong w)
    {
        return unchecked((h ^ w) * 0x100000001b3UL);
    }

    internal static string Line(string name, GridResult r)
    {
        ulong h = 0xcbf29ce484222325UL;
        foreach (var x in r.Nodes) h = Word(h, unchecked((ulong)BitConverter.DoubleToInt64Bits(x)));
        foreach (var c in r.Cells) h = Word(h, unchecked((uint)c));  // -1 is SG_NO_NODE
        return name + " " + (r.Nodes.Length / 3) + " " + (r.Cells.Length / 4) + " " + h.ToString("x16");
    }
}
