// Plain C# (no RhinoCommon): compiled and tested under Mono by gh-component/tests/run.sh.
// A built-in example as the plugin runs it: by the library's name, with the library's own
// defaults for it (edge length, pattern, topology, corners, trims; SpringGrid.Native.Examples),
// so a canvas gives the grid the command line, C and Python give for the same example.
using System;
using SpringGrid.Native;

namespace SpringGrid.Grasshopper.Core
{
    internal static class ExampleGrids
    {
        /// <summary>Every example's name, in the library's order.</summary>
        public static string[] Names()
        {
            var names = new string[Examples.Count];
            for (int i = 0; i < names.Length; i++) names[i] = Examples.Name((Example)i);
            return names;
        }

        /// <summary>The example named <paramref name="name"/> (case and surrounding blanks ignored, as a
        /// panel gives them); SpringGridException InvalidArgument listing every name otherwise.</summary>
        public static Example Parse(string name)
        {
            if (name == null) throw new ArgumentNullException("name");
            return Examples.FromName(name.Trim().ToLowerInvariant());
        }

        /// <summary>The example's grid with its own defaults; <paramref name="edgeLength"/> above 0
        /// replaces the example's edge length, as the command line's --edge-length does, and
        /// <paramref name="uniform"/> turns uniform member lengths on, as its --uniform does.</summary>
        public static GridResult Generate(string name, double edgeLength = 0, bool uniform = false)
        {
            var example = Parse(name);
            var options = Examples.Options(example);
            options.Uniform = uniform;
            if (edgeLength > 0)
            {
                options.Size = SizeMode.EdgeLength;
                options.EdgeLength = edgeLength;
            }
            var inputs = Examples.Inputs(example);
            using (var surface = Surface.FromExample(example))
                return GridGenerator.Generate(surface, options, inputs.IsEmpty ? null : inputs);
        }
    }
}
