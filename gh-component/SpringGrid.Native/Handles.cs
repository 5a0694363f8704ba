// SafeHandles of the opaque C handles: each ReleaseHandle calls the matching sg_*_free exactly
// once (SafeHandle makes Dispose idempotent and runs the release on finalization otherwise).
using System;
using Microsoft.Win32.SafeHandles;

namespace SpringGrid.Native
{
    internal sealed class SurfaceHandle : SafeHandleZeroOrMinusOneIsInvalid
    {
        public SurfaceHandle() : base(true) { }
        protected override bool ReleaseHandle() { NativeMethods.sg_surface_free(handle); return true; }
    }

    internal sealed class ParameterizationHandle : SafeHandleZeroOrMinusOneIsInvalid
    {
        public ParameterizationHandle() : base(true) { }
        protected override bool ReleaseHandle() { NativeMethods.sg_parameterization_free(handle); return true; }
    }

    internal sealed class GridHandle : SafeHandleZeroOrMinusOneIsInvalid
    {
        public GridHandle() : base(true) { }
        protected override bool ReleaseHandle() { NativeMethods.sg_grid_free(handle); return true; }
    }

    internal sealed class QualityHandle : SafeHandleZeroOrMinusOneIsInvalid
    {
        public QualityHandle() : base(true) { }
        protected override bool ReleaseHandle() { NativeMethods.sg_quality_free(handle); return true; }
    }

    internal sealed class GridResultHandle : SafeHandleZeroOrMinusOneIsInvalid
    {
        public GridResultHandle() : base(true) { }
        protected override bool ReleaseHandle() { NativeMethods.sg_grid_result_free(handle); return true; }
    }

    internal sealed class FilterResultHandle : SafeHandleZeroOrMinusOneIsInvalid
    {
        public FilterResultHandle() : base(true) { }
        protected override bool ReleaseHandle() { NativeMethods.sg_filter_result_free(handle); return true; }
    }
}
