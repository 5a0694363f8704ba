// The built-in examples' own defaults (sg_example_*): the options and trims a run on an example
// takes, read from the library, so that C#, Grasshopper, Python, C and the command line give the
// same grid for the same example.
using System;
using System.Runtime.InteropServices;

namespace SpringGrid.Native
{
    /// <summary>The built-in examples by the library's numbers and names, and what a run on one takes
    /// by default: <see cref="Options"/> (its edge length, pattern, topology and corners) and
    /// <see cref="Inputs"/> (its trims). <see cref="Generate"/> with both is the command line's
    /// <c>springgrid generate --example NAME</c>, bit for bit.</summary>
    public static class Examples
    {
        /// <summary>Number of built-in examples (sg_example_count): they are numbered 0 to Count - 1.</summary>
        public static int Count
        {
            get { Library.EnsureLoaded(); return (int)ExampleNativeMethods.sg_example_count(); }
        }

        /// <summary>The example's name ("patch", "sunvalley", ...; sg_example_name), "" for a number
        /// that is not an example.</summary>
        public static string Name(Example example)
        {
            Library.EnsureLoaded();
            return Marshal.PtrToStringAnsi(ExampleNativeMethods.sg_example_name((uint)example));
        }

        /// <summary>The example named <paramref name="name"/> (sg_example_from_name); SpringGridException
        /// InvalidArgument, listing every name, for an unknown one.</summary>
        public static Example FromName(string name)
        {
            if (name == null) throw new ArgumentNullException("name");
            Library.EnsureLoaded();
            uint n;
            Interop.Check(ExampleNativeMethods.sg_example_from_name(name, out n), "sg_example_from_name");
            return (Example)n;
        }

        /// <summary>The options a run on the example takes by default (sg_example_generate_options):
        /// the library defaults with the example's edge length, pattern, topology and, for a
        /// four-sided example, its corners on the mesh <see cref="Surface.FromExample"/> gives at
        /// <paramref name="nu"/> x <paramref name="nv"/> (0: the default resolution).</summary>
        public static GenerateOptions Options(Example example, int nu = 0, int nv = 0)
        {
            if (nu < 0) throw new ArgumentOutOfRangeException("nu", "must not be negative");
            if (nv < 0) throw new ArgumentOutOfRangeException("nv", "must not be negative");
            Library.EnsureLoaded();
            SgGenerateOptions o;
            Interop.Check(ExampleNativeMethods.sg_example_generate_options((uint)example, (UIntPtr)nu, (UIntPtr)nv, out o),
                "sg_example_generate_options");
            return new GenerateOptions(o);
        }

        /// <summary>The example's trims as <see cref="GridInputs"/> (sg_example_trim_points,
        /// _loop_sizes, _kinds): empty for an untrimmed example.</summary>
        public static GridInputs Inputs(Example example)
        {
            Library.EnsureLoaded();
            uint e = (uint)example;
            var points = Interop.TwoCall<double>((double[] b, UIntPtr l, out UIntPtr n) =>
                ExampleNativeMethods.sg_example_trim_points(e, b, l, out n), "sg_example_trim_points");
            var sizes = Interop.TwoCall<uint>((uint[] b, UIntPtr l, out UIntPtr n) =>
                ExampleNativeMethods.sg_example_trim_loop_sizes(e, b, l, out n), "sg_example_trim_loop_sizes");
            var kinds = Interop.TwoCall<uint>((uint[] b, UIntPtr l, out UIntPtr n) =>
                ExampleNativeMethods.sg_example_trim_kinds(e, b, l, out n), "sg_example_trim_kinds");
            var inputs = new GridInputs();
            int at = 0;
            for (int k = 0; k < sizes.Length; k++)
            {
                var loop = new double[3 * sizes[k]];
                Array.Copy(points, at, loop, 0, loop.Length);
                at += loop.Length;
                inputs.AddTrim(loop, (TrimKind)kinds[k]);
            }
            return inputs;
        }

        /// <summary>The example's grid with its own defaults: <see cref="Surface.FromExample"/> at the
        /// default resolution, <see cref="Options"/> and <see cref="Inputs"/>.</summary>
        public static GridResult Generate(Example example, Func<Stage, long, double, bool> progress = null)
        {
            var options = Options(example);
            var inputs = Inputs(example);
            using (var surface = Surface.FromExample(example))
                return GridGenerator.Generate(surface, options, inputs.IsEmpty ? null : inputs, progress);
        }
    }

    /// <summary>The raw sg_example_* functions of Examples.</summary>
    internal static class ExampleNativeMethods
    {
        private const CallingConvention Cc = CallingConvention.Cdecl;

        [DllImport(NativeMethods.Lib, CallingConvention = Cc)] internal static extern uint sg_example_count();
        [DllImport(NativeMethods.Lib, CallingConvention = Cc)] internal static extern IntPtr sg_example_name(uint example); // static
        [DllImport(NativeMethods.Lib, CallingConvention = Cc)]
        internal static extern Status sg_example_from_name([MarshalAs(UnmanagedType.LPStr)] string name, out uint example);
        [DllImport(NativeMethods.Lib, CallingConvention = Cc)]
        internal static extern Status sg_example_generate_options(uint example, UIntPtr nu, UIntPtr nv, out SgGenerateOptions options);
        [DllImport(NativeMethods.Lib, CallingConvention = Cc)]
        internal static extern Status sg_example_trim_points(uint example, double[] buf, UIntPtr len, out UIntPtr needed);
        [DllImport(NativeMethods.Lib, CallingConvention = Cc)]
        internal static extern Status sg_example_trim_loop_sizes(uint example, uint[] buf, UIntPtr len, out UIntPtr needed);
        [DllImport(NativeMethods.Lib, CallingConvention = Cc)]
        internal static extern Status sg_example_trim_kinds(uint example, uint[] buf, UIntPtr len, out UIntPtr needed);
    }
}
