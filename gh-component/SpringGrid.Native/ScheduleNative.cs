// P/Invoke declarations of the schedule's part of the C ABI (sg_schedule_*, ffi/src/schedule.rs),
// kept beside Schedule.cs; the layout rules are NativeMethods.cs's (size_t is UIntPtr, blittable).
// tests/ScheduleTests.cs checks these layouts against the C compiler's offsetof.
using System;
using System.Runtime.InteropServices;
using Microsoft.Win32.SafeHandles;

namespace SpringGrid.Native
{
    [StructLayout(LayoutKind.Sequential)]
    internal struct SgScheduleOptions
    {
        public UIntPtr length_bins;
        public UIntPtr angle_bins;
    }

    [StructLayout(LayoutKind.Sequential)]
    internal struct SgScheduleSummary
    {
        public UIntPtr member_count;
        public double length_min, length_mean, length_max, length_std, length_cv;
        public UIntPtr length_bins;
        public UIntPtr tolerance_count;
        public UIntPtr node_count;
        public uint valence_min, valence_max;
        public UIntPtr angle_count;
        public double angle_min, angle_mean, angle_max;
        public UIntPtr angle_bins;
        public UIntPtr cell_count;
        public double area_total, area_min, area_mean, area_max;
        public UIntPtr planarity_count;
        public double planarity_mean, planarity_max;
    }

    internal sealed class ScheduleHandle : SafeHandleZeroOrMinusOneIsInvalid
    {
        public ScheduleHandle() : base(true) { }
        protected override bool ReleaseHandle() { ScheduleNativeMethods.sg_schedule_free(handle); return true; }
    }

    internal static class ScheduleNativeMethods
    {
        private const string Lib = NativeMethods.Lib;
        private const CallingConvention Cc = CallingConvention.Cdecl;

        [DllImport(Lib, CallingConvention = Cc)] internal static extern SgScheduleOptions sg_schedule_options_default();
        [DllImport(Lib, CallingConvention = Cc)]
        internal static extern Status sg_schedule_new(GridHandle g, ref SgScheduleOptions options, double[] tolerances,
            UIntPtr toleranceCount, out ScheduleHandle schedule);
        [DllImport(Lib, CallingConvention = Cc)]
        internal static extern Status sg_schedule_get_summary(ScheduleHandle s, out SgScheduleSummary summary);
        [DllImport(Lib, CallingConvention = Cc)]
        internal static extern Status sg_schedule_members(ScheduleHandle s, uint[] buf, UIntPtr len, out UIntPtr needed);
        [DllImport(Lib, CallingConvention = Cc)]
        internal static extern Status sg_schedule_member_lengths(ScheduleHandle s, double[] buf, UIntPtr len, out UIntPtr needed);
        [DllImport(Lib, CallingConvention = Cc)]
        internal static extern Status sg_schedule_length_histogram(ScheduleHandle s, UIntPtr[] buf, UIntPtr len, out UIntPtr needed);
        [DllImport(Lib, CallingConvention = Cc)]
        internal static extern Status sg_schedule_tolerances(ScheduleHandle s, double[] buf, UIntPtr len, out UIntPtr needed);
        [DllImport(Lib, CallingConvention = Cc)]
        internal static extern Status sg_schedule_distinct_lengths(ScheduleHandle s, UIntPtr[] buf, UIntPtr len, out UIntPtr needed);
        [DllImport(Lib, CallingConvention = Cc)]
        internal static extern Status sg_schedule_node_valence(ScheduleHandle s, uint[] buf, UIntPtr len, out UIntPtr needed);
        [DllImport(Lib, CallingConvention = Cc)]
        internal static extern Status sg_schedule_node_min_angle(ScheduleHandle s, double[] buf, UIntPtr len, out UIntPtr needed);
        [DllImport(Lib, CallingConvention = Cc)]
        internal static extern Status sg_schedule_angle_histogram(ScheduleHandle s, UIntPtr[] buf, UIntPtr len, out UIntPtr needed);
        [DllImport(Lib, CallingConvention = Cc)]
        internal static extern Status sg_schedule_cell_area(ScheduleHandle s, double[] buf, UIntPtr len, out UIntPtr needed);
        [DllImport(Lib, CallingConvention = Cc)]
        internal static extern Status sg_schedule_cell_planarity(ScheduleHandle s, double[] buf, UIntPtr len, out UIntPtr needed);
        [DllImport(Lib, CallingConvention = Cc)]
        internal static extern Status sg_schedule_member_groups(ScheduleHandle s, UIntPtr toleranceIndex, uint[] buf,
            UIntPtr len, out UIntPtr needed);
        [DllImport(Lib, CallingConvention = Cc)] internal static extern void sg_schedule_free(IntPtr s);
    }
}
