// Runs the core of examples/rhino8_spring_grid.cs (cut out by run.sh) on the built-in patch
// example, as the script does on a Rhino surface, and checks what it returns. Exit code 0 on success.
using System;
using SpringGrid.Native;

internal static class ScriptDriver
{
    private static int Main()
    {
        double[] xyz;
        int[] tris;
        using (var patch = Surface.FromExample(Example.Patch, 30, 20))
        {
            xyz = patch.Positions();
            tris = patch.Triangles();
        }
        var g = SpringGridScript.Run(xyz, tris, 3.0, Pattern.M4, null);
        Console.WriteLine(g.Summary);
        int v = g.Nodes.Length / 3, e = g.Edges.Length / 2, f = g.Cells.Length / 4;
        var problems = new System.Collections.Generic.List<string>();
        // A grid on a disk-like patch: Euler characteristic V - E + F = 1.
        if (v - e + f != 1) problems.Add("Euler characteristic " + (v - e + f) + " != 1");
        if (!(g.QMean > 0.98)) problems.Add("q mean " + g.QMean);
        if (g.Iterations <= 0) problems.Add("no relaxation steps");
        for (int i = 0; i < g.Edges.Length; i += 2)
            if (g.Edges[i] >= g.Edges[i + 1] || g.Edges[i + 1] >= v) { problems.Add("bad edge " + i / 2); break; }
        // Cancellation reaches the caller as Status.Cancelled.
        try
        {
            SpringGridScript.Run(xyz, tris, 3.0, Pattern.M4, () => true);
            problems.Add("cancel did not cancel");
        }
        catch (SpringGridException ex)
        {
            if (ex.Status != Status.Cancelled) problems.Add("cancel gave " + ex.Status);
        }
        foreach (var p in problems) Console.WriteLine("FAIL " + p);
        Console.WriteLine(problems.Count == 0 ? "script core ok" : "script core FAILED");
        return problems.Count == 0 ? 0 : 1;
    }
}
