// Helpers shared by the managed API: status to exception, the two-call array pattern, the
// progress-callback bridge and index conversion.
using System;
using System.Collections.Generic;
using System.Runtime.ExceptionServices;
using System.Runtime.InteropServices;
using System.Text;

namespace SpringGrid.Native
{
    internal delegate Status ArrayFill<T>(T[] buf, UIntPtr len, out UIntPtr needed);

    internal static class Interop
    {
        /// <summary>Throws <see cref="SpringGridException"/> for any status but Ok, with the native
        /// last error; must be called on the thread of the failing call, right after it.</summary>
        internal static void Check(Status status, string function)
        {
            if (status == Status.Ok) return;
            throw new SpringGridException(function, status, StatusName(status), LastErrorMessage());
        }

        internal static string StatusName(Status status)
        {
            return Marshal.PtrToStringAnsi(NativeMethods.sg_status_name((uint)status));
        }

        /// <summary>The calling thread's last native error (empty before the first error).</summary>
        internal static string LastErrorMessage()
        {
            UIntPtr needed;
            if (NativeMethods.sg_last_error_message(null, UIntPtr.Zero, out needed) != Status.Ok) return "(unreadable)";
            var buf = new byte[(int)needed.ToUInt64()];
            if (NativeMethods.sg_last_error_message(buf, (UIntPtr)buf.Length, out needed) != Status.Ok) return "(unreadable)";
            int n = Array.IndexOf(buf, (byte)0);
            return Encoding.UTF8.GetString(buf, 0, n < 0 ? buf.Length : n);
        }

        /// <summary>The two-call pattern: ask the size with a NULL buffer, allocate, fill.</summary>
        internal static T[] TwoCall<T>(ArrayFill<T> fill, string function)
        {
            UIntPtr needed;
            Check(fill(null, UIntPtr.Zero, out needed), function);
            var buf = new T[checked((int)needed.ToUInt64())];
            Check(fill(buf, (UIntPtr)buf.Length, out needed), function);
            if (needed.ToUInt64() != (ulong)buf.Length)
                throw new InvalidOperationException(function + " changed its size between the two calls");
            return buf;
        }

        /// <summary>Managed int indices to the C uint32: -1 becomes SG_NO_NODE (UINT32_MAX); other
        /// negative values become huge indices that the library rejects as out of range.</summary>
        internal static uint[] ToNative(int[] indices)
        {
            var r = new uint[indices.Length];
            for (int i = 0; i < r.Length; i++) r[i] = unchecked((uint)indices[i]);
            return r;
        }

        /// <summary>C uint32 indices to int: SG_NO_NODE becomes -1.</summary>
        internal static int[] ToManaged(uint[] indices)
        {
            var r = new int[indices.Length];
            for (int i = 0; i < r.Length; i++)
            {
                uint v = indices[i];
                if (v != uint.MaxValue && v > int.MaxValue) throw new OverflowException("index " + v + " does not fit an int");
                r[i] = unchecked((int)v);
            }
            return r;
        }

        internal static UIntPtr Count(int arrayLength, int width, string name)
        {
            if (arrayLength % width != 0)
                throw new ArgumentException(name + " has " + arrayLength + " entries, not a multiple of " + width, name);
            return (UIntPtr)(arrayLength / width);
        }
    }

    /// <summary>Wraps the caller's managed progress callback for native code: no exception ever
    /// crosses into native code; one thrown by the callback cancels the run and is rethrown by
    /// <see cref="RethrowIfFailed"/> after the native call returned. The bridge (and so the
    /// delegate native code holds) must be kept alive until then: callers end with GC.KeepAlive.</summary>
    internal sealed class ProgressBridge
    {
        private readonly Func<Stage, long, double, bool> user;
        private ExceptionDispatchInfo error;
        internal readonly ProgressFn Fn;

        internal ProgressBridge(Func<Stage, long, double, bool> user)
        {
            this.user = user;
            Fn = Invoke;
        }

        internal static ProgressBridge Create(Func<Stage, long, double, bool> user)
        {
            return user == null ? null : new ProgressBridge(user);
        }

        private bool Invoke(IntPtr userData, uint stage, UIntPtr iteration, double residual)
        {
            if (error != null) return false;
            try
            {
                return user((Stage)stage, (long)iteration.ToUInt64(), residual);
            }
            catch (Exception e)
            {
                error = ExceptionDispatchInfo.Capture(e);
                return false;
            }
        }

        internal void RethrowIfFailed()
        {
            if (error != null) error.Throw();
        }
    }

    /// <summary>Managed arrays pinned for one native call whose struct argument points at them
    /// (sg_grid_inputs, sg_constraints): <c>using (var pins = new Pins()) { s.field = pins.Of(array); call(); }</c>.
    /// The GC cannot move a pinned array; Dispose unpins all. Null or empty arrays give NULL.</summary>
    internal sealed class Pins : IDisposable
    {
        private readonly List<GCHandle> handles = new List<GCHandle>();

        internal IntPtr Of(Array array)
        {
            if (array == null || array.Length == 0) return IntPtr.Zero;
            var h = GCHandle.Alloc(array, GCHandleType.Pinned);
            handles.Add(h);
            return h.AddrOfPinnedObject();
        }

        public void Dispose()
        {
            foreach (var h in handles) h.Free();
            handles.Clear();
        }
    }
}
