using System;
using System.Collections.Generic;
using System.Runtime.InteropServices;
using System.Text;

namespace SpringGrid.Native
{
    /// <summary>The whole spring net-like pipeline (sg_generate, and sg_generate_with for trims and anchors).</summary>
    public static class GridGenerator
    {
        /// <summary>Runs parameterization, initial grid, node adjustment, connection, relaxation and
        /// quality on <paramref name="surface"/>: a four-sided patch or a ring (two boundary loops),
        /// as <see cref="GenerateOptions.Topology"/> says (by default from the boundary loops).
        /// <paramref name="options"/> null means the defaults. <paramref name="progress"/> (stage,
        /// iteration, residual), called on this thread at each stage start (iteration 0) and after
        /// each relaxation step, returns false to cancel: the call then throws SpringGridException
        /// with <see cref="Status.Cancelled"/>. An exception thrown by <paramref name="progress"/>
        /// cancels the run and is rethrown here unchanged. Other failures: SpringGridException with
        /// the library's message.</summary>
        public static GridResult Generate(Surface surface, GenerateOptions options = null,
            Func<Stage, long, double, bool> progress = null)
        {
            if (surface == null) throw new ArgumentNullException("surface");
            var native = (options ?? GenerateOptions.Default()).ToNative();
            var h = surface.Handle;
            return Run(progress, "sg_generate", (ProgressFn fn, out GridResultHandle r) =>
                NativeMethods.sg_generate(h, ref native, fn, IntPtr.Zero, out r));
        }

        /// <summary><see cref="Generate(Surface, GenerateOptions, Func{Stage, long, double, bool})"/> with
        /// trim loops and anchors (sg_generate_with, ABI 2; paper 7.3, 7.4 and 4.1.3): the grid is
        /// generated on the untrimmed <paramref name="surface"/>, filtered against the trims (stage
        /// <see cref="Stage.Filtering"/>, between Connection and Relaxation) and relaxed with the new
        /// boundary nodes held on their loops and each anchor holding its node. Null
        /// <paramref name="inputs"/> is plain sg_generate (empty inputs give the same grid through sg_generate_with). Besides Generate's errors:
        /// ArgumentNullException / ArgumentException for null or ragged arrays (see
        /// <see cref="GridInputs"/>), SpringGridException InvalidArgument for NaN or infinite points,
        /// a loop of fewer than 3 points, an unknown kind or a bad tolerance, and InvalidGeometry for
        /// a trim off the surface, crossing loops, an anchor too far from the surface or trims that
        /// leave no cell.</summary>
        public static GridResult Generate(Surface surface, GenerateOptions options, GridInputs inputs,
            Func<Stage, long, double, bool> progress = null)
        {
            if (surface == null) throw new ArgumentNullException("surface");
            if (inputs == null) return Generate(surface, options, progress);
            return Generate(surface, options, inputs.Flatten(), progress);
        }

        internal static GridResult Generate(Surface surface, GenerateOptions options, FlatGridInputs inputs,
            Func<Stage, long, double, bool> progress)
        {
            if (surface == null) throw new ArgumentNullException("surface");
            var native = (options ?? GenerateOptions.Default()).ToNative();
            var h = surface.Handle;
            return Run(progress, "sg_generate_with", (ProgressFn fn, out GridResultHandle r) =>
            {
                using (var pins = new Pins())
                {
                    var i = inputs.Pin(pins);
                    return NativeMethods.sg_generate_with(h, ref native, ref i, fn, IntPtr.Zero, out r);
                }
            });
        }

        private delegate Status GenerateCall(ProgressFn progress, out GridResultHandle result);

        private static GridResult Run(Func<Stage, long, double, bool> progress, string function, GenerateCall call)
        {
            var bridge = ProgressBridge.Create(progress);
            var progressFn = bridge == null ? null : bridge.Fn;
            GridResultHandle h;
            var status = call(progressFn, out h);
            GC.KeepAlive(progressFn); // native code held the delegate's thunk until here
            using (h)
            {
                if (bridge != null) bridge.RethrowIfFailed();
                Interop.Check(status, function);
                return Read(h);
            }
        }

        private static GridResult Read(GridResultHandle h)
        {
            var r = new GridResult();
            r.Nodes = Interop.TwoCall<double>((double[] b, UIntPtr l, out UIntPtr n) => NativeMethods.sg_grid_result_nodes(h, b, l, out n), "sg_grid_result_nodes");
            r.Cells = Interop.ToManaged(Interop.TwoCall<uint>((uint[] b, UIntPtr l, out UIntPtr n) => NativeMethods.sg_grid_result_cells(h, b, l, out n), "sg_grid_result_cells"));
            r.Lines = Interop.ToManaged(Interop.TwoCall<uint>((uint[] b, UIntPtr l, out UIntPtr n) => NativeMethods.sg_grid_result_lines(h, b, l, out n), "sg_grid_result_lines"));
            r.CellQ = Interop.TwoCall<double>((double[] b, UIntPtr l, out UIntPtr n) => NativeMethods.sg_grid_result_cell_q(h, b, l, out n), "sg_grid_result_cell_q");
            r.VertexDelta = Interop.TwoCall<double>((double[] b, UIntPtr l, out UIntPtr n) => NativeMethods.sg_grid_result_vertex_delta(h, b, l, out n), "sg_grid_result_vertex_delta");
            SgQualitySummary s;
            Interop.Check(NativeMethods.sg_grid_result_get_summary(h, out s), "sg_grid_result_get_summary");
            r.Summary = new QualitySummary(s);
            SgGenerateReport rep;
            Interop.Check(NativeMethods.sg_grid_result_get_report(h, out rep), "sg_grid_result_get_report");
            r.Report = new GenerateReport(rep);
            r.Warnings = ReadWarnings(h);
            return r;
        }

        private static IReadOnlyList<GridWarning> ReadWarnings(GridResultHandle h)
        {
            var count = checked((int)NativeMethods.sg_grid_result_warning_count(h).ToUInt64());
            var warnings = new List<GridWarning>(count);
            for (int i = 0; i < count; i++)
            {
                uint code;
                UIntPtr needed;
                Interop.Check(NativeMethods.sg_grid_result_warning(h, (UIntPtr)i, out code, null, UIntPtr.Zero, out needed), "sg_grid_result_warning");
                var buf = new byte[checked((int)needed.ToUInt64())];
                Interop.Check(NativeMethods.sg_grid_result_warning(h, (UIntPtr)i, out code, buf, (UIntPtr)buf.Length, out needed), "sg_grid_result_warning");
                int n = Array.IndexOf(buf, (byte)0);
                var message = Encoding.UTF8.GetString(buf, 0, n < 0 ? buf.Length : n);
                warnings.Add(new GridWarning((WarningKind)code, WarningName(code), message));
            }
            return warnings.AsReadOnly();
        }

        /// <summary>The library's short name of an SG_WARNING_* number (sg_warning_name).</summary>
        internal static string WarningName(uint code)
        {
            return Marshal.PtrToStringAnsi(NativeMethods.sg_warning_name(code));
        }
    }

    /// <summary>The LSCM parameterization (sg_lscm).</summary>
    public static class Lscm
    {
        /// <summary>Flattens <paramref name="surface"/>: 2 doubles (u v, model units) per vertex.
        /// <paramref name="pins"/>: two vertex indices (the first maps to (0,0), the second to (d,0)),
        /// or null for automatic pins.</summary>
        public static double[] Flatten(Surface surface, int[] pins = null)
        {
            if (surface == null) throw new ArgumentNullException("surface");
            var o = NativeOptions(pins);
            ParameterizationHandle h;
            var status = NativeMethods.sg_lscm(surface.Handle, ref o, out h);
            using (h)
            {
                Interop.Check(status, "sg_lscm");
                return Interop.TwoCall<double>((double[] b, UIntPtr l, out UIntPtr n) => NativeMethods.sg_parameterization_uv(h, b, l, out n), "sg_parameterization_uv");
            }
        }

        /// <summary>Largest and mean angle distortion (radians) of the map <paramref name="uv"/> of <paramref name="surface"/>.</summary>
        public static void AngleDistortion(Surface surface, double[] uv, out double max, out double mean)
        {
            if (surface == null) throw new ArgumentNullException("surface");
            if (uv == null) throw new ArgumentNullException("uv");
            var count = Interop.Count(uv.Length, 2, "uv");
            Interop.Check(NativeMethods.sg_angle_distortion(surface.Handle, uv, count, out max, out mean), "sg_angle_distortion");
        }

        internal static SgLscmOptions NativeOptions(int[] pins)
        {
            if (pins == null) return new SgLscmOptions();
            if (pins.Length != 2) throw new ArgumentException("pins needs 2 vertex indices, got " + pins.Length, "pins");
            var p = Interop.ToNative(pins);
            return new SgLscmOptions { pins_given = 1, pin0 = p[0], pin1 = p[1] };
        }
    }

    /// <summary>Quality indexes of any grid (sg_grid_new + sg_evaluate).</summary>
    public static class Quality
    {
        /// <summary>Evaluates the grid of <paramref name="nodes"/> (3 doubles per node) and
        /// <paramref name="cells"/> (4 indices per cell, -1 as the 4th entry of a triangle).</summary>
        public static QualityResult Evaluate(double[] nodes, int[] cells)
        {
            using (var g = Grid.Create(nodes, cells, null))
            {
                QualityHandle h;
                var status = NativeMethods.sg_evaluate(g, out h);
                using (h)
                {
                    Interop.Check(status, "sg_evaluate");
                    var r = new QualityResult();
                    r.CellQ = Interop.TwoCall<double>((double[] b, UIntPtr l, out UIntPtr n) => NativeMethods.sg_quality_cell_q(h, b, l, out n), "sg_quality_cell_q");
                    r.VertexDelta = Interop.TwoCall<double>((double[] b, UIntPtr l, out UIntPtr n) => NativeMethods.sg_quality_vertex_delta(h, b, l, out n), "sg_quality_vertex_delta");
                    SgQualitySummary s;
                    Interop.Check(NativeMethods.sg_quality_get_summary(h, out s), "sg_quality_get_summary");
                    r.Summary = new QualitySummary(s);
                    return r;
                }
            }
        }
    }

    /// <summary>Spring-net relaxation of a grid on a surface (sg_relax), optionally with curve and
    /// point constraints (<see cref="RelaxConstraints"/>).</summary>
    public static class Relaxation
    {
        /// <summary>Relaxes a copy of the grid (<paramref name="nodes"/>, <paramref name="cells"/> as in
        /// <see cref="Quality.Evaluate"/>, <paramref name="lines"/> 3 indices a v b per fairness line or
        /// null) on <paramref name="surface"/> and returns the relaxed nodes; the surface alone holds
        /// the nodes. Progress and cancellation as in <see cref="GridGenerator.Generate(Surface, GenerateOptions, Func{Stage, long, double, bool})"/>.</summary>
        public static double[] Relax(Surface surface, double[] nodes, int[] cells, int[] lines = null,
            RelaxOptions options = null, Func<Stage, long, double, bool> progress = null)
        {
            RelaxReport report;
            return Relax(surface, nodes, cells, lines, null, options, progress, out report);
        }

        public static double[] Relax(Surface surface, double[] nodes, int[] cells, int[] lines,
            RelaxOptions options, Func<Stage, long, double, bool> progress, out RelaxReport report)
        {
            return Relax(surface, nodes, cells, lines, null, options, progress, out report);
        }

        /// <summary>As above, with <paramref name="constraints"/> (null for none): nodes held on
        /// polylines (Eq. 10) and at points (Eq. 11), strictly unless the options say otherwise.
        /// Constraints that do not fit the grid (a node_curve of the wrong length, an unknown curve,
        /// a curve of fewer than 2 points, a node out of range, NaN points) are a SpringGridException
        /// InvalidArgument with the library's message.</summary>
        public static double[] Relax(Surface surface, double[] nodes, int[] cells, int[] lines, RelaxConstraints constraints,
            RelaxOptions options, Func<Stage, long, double, bool> progress, out RelaxReport report)
        {
            if (surface == null) throw new ArgumentNullException("surface");
            var native = (options ?? RelaxOptions.Default()).ToNative();
            var flat = constraints == null ? null : constraints.Flatten();
            using (var g = Grid.Create(nodes, cells, lines))
            {
                var bridge = ProgressBridge.Create(progress);
                var progressFn = bridge == null ? null : bridge.Fn;
                GridHandle outGrid;
                SgRelaxReport rep;
                Status status;
                if (flat == null)
                    status = NativeMethods.sg_relax(surface.Handle, g, IntPtr.Zero, ref native, progressFn, IntPtr.Zero, out outGrid, out rep);
                else
                    using (var pins = new Pins())
                    {
                        var c = flat.Pin(pins);
                        status = NativeMethods.sg_relax_constrained(surface.Handle, g, ref c, ref native, progressFn, IntPtr.Zero, out outGrid, out rep);
                    }
                GC.KeepAlive(progressFn);
                using (outGrid)
                {
                    if (bridge != null) bridge.RethrowIfFailed();
                    Interop.Check(status, "sg_relax");
                    report = new RelaxReport(rep);
                    return Interop.TwoCall<double>((double[] b, UIntPtr l, out UIntPtr n) => NativeMethods.sg_grid_nodes(outGrid, b, l, out n), "sg_grid_nodes");
                }
            }
        }
    }

    internal static class Grid
    {
        internal static GridHandle Create(double[] nodes, int[] cells, int[] lines)
        {
            if (nodes == null) throw new ArgumentNullException("nodes");
            if (cells == null) throw new ArgumentNullException("cells");
            var nodeCount = Interop.Count(nodes.Length, 3, "nodes");
            var cellCount = Interop.Count(cells.Length, 4, "cells");
            var lineCount = lines == null ? UIntPtr.Zero : Interop.Count(lines.Length, 3, "lines");
            Library.EnsureLoaded();
            GridHandle g;
            var status = NativeMethods.sg_grid_new(nodes, nodeCount, Interop.ToNative(cells), cellCount,
                lines == null ? null : Interop.ToNative(lines), lineCount, out g);
            if (status != Status.Ok)
            {
                if (g != null) g.Dispose();
                Interop.Check(status, "sg_grid_new");
            }
            return g;
        }
    }
}
