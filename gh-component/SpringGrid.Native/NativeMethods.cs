// P/Invoke declarations of libspringgrid's C ABI (include/springgrid.h, ABI version 2).
//
// Layout rules, checked against the C compiler's offsetof by tests/BindingTests.cs:
// - size_t is UIntPtr (pointer-sized on every platform Rhino runs on);
// - C `bool` is a `byte` field (0/1): every struct stays blittable, so the `*_default()`
//   functions can return it by value and no marshalling copy is made; the managed option
//   classes (Options.cs) convert to and from `bool`;
// - fixed C arrays (`uint32_t vertices[4]`) are spelled out as separate fields, for the same reason;
// - pointer fields (sg_grid_inputs, sg_constraints) are IntPtr to arrays pinned by Pins (Interop.cs)
//   for the duration of the call (no unsafe code: mcs runs with -unsafe-).
// - handles are SafeHandle subclasses (Handles.cs): the marshaller adds a reference for the
//   duration of each call, so a handle cannot be freed while native code uses it.
using System;
using System.Runtime.InteropServices;

namespace SpringGrid.Native
{
    /// <summary>The progress callback of <c>sg_generate</c> / <c>sg_relax</c> (<c>sg_progress_fn</c>).
    /// Return true to go on, false to cancel. Must never let an exception escape (see ProgressBridge).</summary>
    [UnmanagedFunctionPointer(CallingConvention.Cdecl)]
    [return: MarshalAs(UnmanagedType.U1)]
    internal delegate bool ProgressFn(IntPtr userData, uint stage, UIntPtr iteration, double residual);

    [StructLayout(LayoutKind.Sequential)]
    internal struct SgCorners
    {
        public byte given;
        public uint v0, v1, v2, v3;
    }

    [StructLayout(LayoutKind.Sequential)]
    internal struct SgLscmOptions
    {
        public byte pins_given;
        public uint pin0, pin1;
    }

    [StructLayout(LayoutKind.Sequential)]
    internal struct SgSpringCoefficients
    {
        public double k_g, k_f, k_v, k_s, k_c, k_p, drag, f_g, k_fair;
    }

    [StructLayout(LayoutKind.Sequential)]
    internal struct SgStrictness
    {
        public byte surface, curves, points;
    }

    [StructLayout(LayoutKind.Sequential)]
    internal struct SgRelaxOptions
    {
        public SgSpringCoefficients coefficients;
        public SgStrictness strict;
        public UIntPtr max_iterations;
        public double tolerance;
        public double mass;
        public double time_step;
        public uint solver; // ABI 3
    }

    [StructLayout(LayoutKind.Sequential)]
    internal struct SgFilterOptions
    {
        public double remove_at_most;
        public double keep_above;
        public double triangle_keep_above;
        public byte remove_ears;
        public double ear_keep_above;
        public byte cut_corners;
    }

    [StructLayout(LayoutKind.Sequential)]
    internal struct SgGenerateOptions
    {
        public uint size;
        public UIntPtr n;
        public UIntPtr m;
        public double edge_length;
        public SgCorners corners;
        public uint line_pair;
        public uint pattern;
        public uint phase;
        public double rho;
        public uint lines;
        public byte size_control;
        public SgLscmOptions lscm;
        public SgRelaxOptions node_adjustment;
        public SgRelaxOptions relaxation;
        // ABI 2
        public uint topology;
        public double ring_grid_edge;
        public SgFilterOptions filter;
        public SgSideGrouping sides;
        // ABI 3
        public UIntPtr max_nodes;
        public double planar;
        // ABI 5
        public byte uniform;
    }

    /// <summary>sg_side_grouping (ABI 2): boundary curves per side, all 0 for none.</summary>
    [StructLayout(LayoutKind.Sequential)]
    internal struct SgSideGrouping
    {
        public uint c0, c1, c2, c3;
        public uint first;
    }

    /// <summary>sg_grid_inputs (ABI 2): every pointer is a pinned managed array or IntPtr.Zero.</summary>
    [StructLayout(LayoutKind.Sequential)]
    internal struct SgGridInputs
    {
        public IntPtr trim_points;       // const double *, 3 per point
        public UIntPtr trim_point_count;
        public IntPtr trim_loop_sizes;   // const uint32_t *
        public IntPtr trim_kinds;        // const uint32_t *, NULL = all holes
        public UIntPtr trim_loop_count;
        public IntPtr anchor_points;     // const double *, 3 per anchor
        public IntPtr anchor_nodes;      // const uint32_t *, row col per anchor, NULL = nearest
        public UIntPtr anchor_count;
        public double tolerance;
    }

    /// <summary>sg_constraints of sg_relax: every pointer is a pinned managed array or IntPtr.Zero.</summary>
    [StructLayout(LayoutKind.Sequential)]
    internal struct SgConstraints
    {
        public IntPtr curve_points;        // const double *, x y z
        public IntPtr curve_point_counts;  // const size_t *
        public UIntPtr curve_count;
        public IntPtr node_curve;          // const uint32_t *, per node
        public UIntPtr node_curve_count;
        public IntPtr point_nodes;         // const uint32_t *
        public IntPtr point_targets;       // const double *, x y z
        public UIntPtr point_count;
    }

    [StructLayout(LayoutKind.Sequential)]
    internal struct SgQualitySummary
    {
        public UIntPtr node_count, cell_count, triangle_count, quad_count, invalid_cells, folded_quads;
        public double q_mean, q_std, q_min, q_max;
        public UIntPtr interior_vertices, regular_vertices, singular_vertices, boundary_vertices,
            non_evaluable_vertices, isolated_nodes;
        public double delta_mean, delta_max;
        public UIntPtr edge_count;
        public double edge_length_mean, edge_length_std, edge_length_min, edge_length_max;
    }

    [StructLayout(LayoutKind.Sequential)]
    internal struct SgRelaxReport
    {
        public UIntPtr iterations;
        public double residual;
        public byte converged;
        public double mass;
        public double time_step;
        public byte hit_step_limit; // ABI 3
    }

    [StructLayout(LayoutKind.Sequential)]
    internal struct SgGenerateReport
    {
        public UIntPtr n, m;
        public uint line_pair, phase, pattern;
        public SgRelaxReport node_adjustment;
        public SgRelaxReport relaxation;
        public double lscm_angle_distortion;
        public uint topology; // ABI 2
        public UIntPtr warnings; // ABI 3
        public int uniform_turn; // ABI 5
        public double uniform_beta; // ABI 5: 0 when uniform is off
    }

    [StructLayout(LayoutKind.Sequential)]
    internal struct SgExampleInfo
    {
        public UIntPtr default_nu, default_nv;
        public double default_edge_length;
        public uint c0, c1, c2, c3;
    }

    /// <summary>The raw C functions. Every fallible one returns <see cref="Status"/>;
    /// callers go through <see cref="Interop.Check"/>.</summary>
    internal static class NativeMethods
    {
        internal const string Lib = "springgrid";
        private const CallingConvention Cc = CallingConvention.Cdecl;

        // library
        [DllImport(Lib, CallingConvention = Cc)] internal static extern IntPtr sg_version(); // static, never freed
        [DllImport(Lib, CallingConvention = Cc)] internal static extern uint sg_abi_version();
        [DllImport(Lib, CallingConvention = Cc)] internal static extern IntPtr sg_status_name(uint status); // static
        [DllImport(Lib, CallingConvention = Cc)]
        internal static extern Status sg_last_error_message(byte[] buf, UIntPtr len, out UIntPtr needed);

        // options
        [DllImport(Lib, CallingConvention = Cc)] internal static extern SgGenerateOptions sg_generate_options_default();
        [DllImport(Lib, CallingConvention = Cc)] internal static extern SgRelaxOptions sg_relax_options_default();
        [DllImport(Lib, CallingConvention = Cc)] internal static extern SgLscmOptions sg_lscm_options_default();
        [DllImport(Lib, CallingConvention = Cc)] internal static extern SgSpringCoefficients sg_spring_coefficients_default();
        [DllImport(Lib, CallingConvention = Cc)] internal static extern SgFilterOptions sg_filter_options_default();
        [DllImport(Lib, CallingConvention = Cc)] internal static extern SgGridInputs sg_grid_inputs_default();

        // surface
        [DllImport(Lib, CallingConvention = Cc)]
        internal static extern Status sg_surface_new(double[] positions, UIntPtr vertexCount, uint[] triangles,
            UIntPtr triangleCount, out SurfaceHandle surface);
        [DllImport(Lib, CallingConvention = Cc)]
        internal static extern Status sg_example_surface(uint example, UIntPtr nu, UIntPtr nv, out SurfaceHandle surface);
        [DllImport(Lib, CallingConvention = Cc)]
        internal static extern Status sg_example_get_info(uint example, UIntPtr nu, UIntPtr nv, out SgExampleInfo info);
        [DllImport(Lib, CallingConvention = Cc)] internal static extern UIntPtr sg_surface_vertex_count(SurfaceHandle s);
        [DllImport(Lib, CallingConvention = Cc)] internal static extern UIntPtr sg_surface_triangle_count(SurfaceHandle s);
        [DllImport(Lib, CallingConvention = Cc)] internal static extern UIntPtr sg_surface_boundary_loop_count(SurfaceHandle s);
        [DllImport(Lib, CallingConvention = Cc)]
        internal static extern Status sg_surface_positions(SurfaceHandle s, double[] buf, UIntPtr len, out UIntPtr needed);
        [DllImport(Lib, CallingConvention = Cc)]
        internal static extern Status sg_surface_triangles(SurfaceHandle s, uint[] buf, UIntPtr len, out UIntPtr needed);
        [DllImport(Lib, CallingConvention = Cc)]
        internal static extern Status sg_surface_patch_corners(SurfaceHandle s, ref SgCorners corners, [Out] uint[] outCorners);
        [DllImport(Lib, CallingConvention = Cc)] internal static extern void sg_surface_free(IntPtr s);

        // LSCM
        [DllImport(Lib, CallingConvention = Cc)]
        internal static extern Status sg_lscm(SurfaceHandle s, ref SgLscmOptions options, out ParameterizationHandle p);
        [DllImport(Lib, CallingConvention = Cc)]
        internal static extern Status sg_parameterization_uv(ParameterizationHandle p, double[] buf, UIntPtr len, out UIntPtr needed);
        [DllImport(Lib, CallingConvention = Cc)]
        internal static extern Status sg_parameterization_pins(ParameterizationHandle p, [Out] uint[] outPins);
        [DllImport(Lib, CallingConvention = Cc)] internal static extern void sg_parameterization_free(IntPtr p);
        [DllImport(Lib, CallingConvention = Cc)]
        internal static extern Status sg_angle_distortion(SurfaceHandle s, double[] uv, UIntPtr uvCount,
            out double max, out double mean);

        // grid
        [DllImport(Lib, CallingConvention = Cc)]
        internal static extern Status sg_grid_new(double[] nodes, UIntPtr nodeCount, uint[] cells, UIntPtr cellCount,
            uint[] lines, UIntPtr lineCount, out GridHandle grid);
        [DllImport(Lib, CallingConvention = Cc)] internal static extern UIntPtr sg_grid_node_count(GridHandle g);
        [DllImport(Lib, CallingConvention = Cc)] internal static extern UIntPtr sg_grid_cell_count(GridHandle g);
        [DllImport(Lib, CallingConvention = Cc)]
        internal static extern Status sg_grid_nodes(GridHandle g, double[] buf, UIntPtr len, out UIntPtr needed);
        [DllImport(Lib, CallingConvention = Cc)]
        internal static extern Status sg_grid_cells(GridHandle g, uint[] buf, UIntPtr len, out UIntPtr needed);
        [DllImport(Lib, CallingConvention = Cc)]
        internal static extern Status sg_grid_lines(GridHandle g, uint[] buf, UIntPtr len, out UIntPtr needed);
        [DllImport(Lib, CallingConvention = Cc)] internal static extern void sg_grid_free(IntPtr g);

        // quality
        [DllImport(Lib, CallingConvention = Cc)] internal static extern Status sg_evaluate(GridHandle g, out QualityHandle q);
        [DllImport(Lib, CallingConvention = Cc)]
        internal static extern Status sg_quality_get_summary(QualityHandle q, out SgQualitySummary summary);
        [DllImport(Lib, CallingConvention = Cc)]
        internal static extern Status sg_quality_cell_q(QualityHandle q, double[] buf, UIntPtr len, out UIntPtr needed);
        [DllImport(Lib, CallingConvention = Cc)]
        internal static extern Status sg_quality_vertex_delta(QualityHandle q, double[] buf, UIntPtr len, out UIntPtr needed);
        [DllImport(Lib, CallingConvention = Cc)] internal static extern void sg_quality_free(IntPtr q);

        // relaxation: with constraints, or NULL (IntPtr.Zero) for the surface alone
        [DllImport(Lib, CallingConvention = Cc)]
        internal static extern Status sg_relax(SurfaceHandle s, GridHandle g, IntPtr constraints, ref SgRelaxOptions options,
            ProgressFn progress, IntPtr userData, out GridHandle outGrid, out SgRelaxReport report);
        [DllImport(Lib, CallingConvention = Cc, EntryPoint = "sg_relax")]
        internal static extern Status sg_relax_constrained(SurfaceHandle s, GridHandle g, ref SgConstraints constraints,
            ref SgRelaxOptions options, ProgressFn progress, IntPtr userData, out GridHandle outGrid, out SgRelaxReport report);

        // filtering (ABI 2)
        [DllImport(Lib, CallingConvention = Cc)]
        internal static extern Status sg_filter(GridHandle g, double[] nodeUv, UIntPtr nodeCount, double[] loopPoints,
            UIntPtr loopPointCount, uint[] loopSizes, uint[] loopKinds, UIntPtr loopCount, double period,
            ref SgFilterOptions options, out FilterResultHandle result);
        [DllImport(Lib, CallingConvention = Cc)]
        internal static extern Status sg_filter_result_grid(FilterResultHandle r, out GridHandle grid);
        [DllImport(Lib, CallingConvention = Cc)]
        internal static extern Status sg_filter_result_node_origin(FilterResultHandle r, uint[] buf, UIntPtr len, out UIntPtr needed);
        [DllImport(Lib, CallingConvention = Cc)]
        internal static extern Status sg_filter_result_trim_loops(FilterResultHandle r, uint[] buf, UIntPtr len, out UIntPtr needed);
        [DllImport(Lib, CallingConvention = Cc)]
        internal static extern Status sg_filter_result_ratios(FilterResultHandle r, double[] buf, UIntPtr len, out UIntPtr needed);
        [DllImport(Lib, CallingConvention = Cc)] internal static extern void sg_filter_result_free(IntPtr r);

        // pipeline
        [DllImport(Lib, CallingConvention = Cc)]
        internal static extern Status sg_generate(SurfaceHandle s, ref SgGenerateOptions options, ProgressFn progress,
            IntPtr userData, out GridResultHandle result);
        [DllImport(Lib, CallingConvention = Cc)]
        internal static extern Status sg_generate_with(SurfaceHandle s, ref SgGenerateOptions options, ref SgGridInputs inputs,
            ProgressFn progress, IntPtr userData, out GridResultHandle result);
        [DllImport(Lib, CallingConvention = Cc)] internal static extern UIntPtr sg_grid_result_node_count(GridResultHandle r);
        [DllImport(Lib, CallingConvention = Cc)] internal static extern UIntPtr sg_grid_result_cell_count(GridResultHandle r);
        [DllImport(Lib, CallingConvention = Cc)]
        internal static extern Status sg_grid_result_nodes(GridResultHandle r, double[] buf, UIntPtr len, out UIntPtr needed);
        [DllImport(Lib, CallingConvention = Cc)]
        internal static extern Status sg_grid_result_cells(GridResultHandle r, uint[] buf, UIntPtr len, out UIntPtr needed);
        [DllImport(Lib, CallingConvention = Cc)]
        internal static extern Status sg_grid_result_lines(GridResultHandle r, uint[] buf, UIntPtr len, out UIntPtr needed);
        [DllImport(Lib, CallingConvention = Cc)]
        internal static extern Status sg_grid_result_cell_q(GridResultHandle r, double[] buf, UIntPtr len, out UIntPtr needed);
        [DllImport(Lib, CallingConvention = Cc)]
        internal static extern Status sg_grid_result_vertex_delta(GridResultHandle r, double[] buf, UIntPtr len, out UIntPtr needed);
        [DllImport(Lib, CallingConvention = Cc)]
        internal static extern Status sg_grid_result_get_summary(GridResultHandle r, out SgQualitySummary summary);
        [DllImport(Lib, CallingConvention = Cc)]
        internal static extern Status sg_grid_result_get_report(GridResultHandle r, out SgGenerateReport report);
        [DllImport(Lib, CallingConvention = Cc)]
        internal static extern Status sg_grid_result_grid(GridResultHandle r, out GridHandle grid);
        [DllImport(Lib, CallingConvention = Cc)] internal static extern UIntPtr sg_grid_result_warning_count(GridResultHandle r); // ABI 3
        [DllImport(Lib, CallingConvention = Cc)] // ABI 3
        internal static extern Status sg_grid_result_warning(GridResultHandle r, UIntPtr index, out uint code, byte[] buf, UIntPtr len, out UIntPtr needed);
        [DllImport(Lib, CallingConvention = Cc)] internal static extern IntPtr sg_warning_name(uint code); // ABI 3, static
        [DllImport(Lib, CallingConvention = Cc)] internal static extern void sg_grid_result_free(IntPtr r);
    }
}
