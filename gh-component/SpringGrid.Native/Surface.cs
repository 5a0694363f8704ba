using System;

namespace SpringGrid.Native
{
    /// <summary>Facts about a built-in example surface (sg_example_info).</summary>
    public sealed class ExampleInfo
    {
        public int DefaultNu, DefaultNv;
        /// <summary>Default target edge length, model units (about 2,000 grid nodes).</summary>
        public double DefaultEdgeLength;
        /// <summary>The four corner vertices, counter-clockwise from (u, v) = (0, 0); all -1 for a ring (SunValley).</summary>
        public int[] Corners;
    }

    /// <summary>A validated triangle mesh (sg_surface). Dispose it when done (disposing twice is
    /// fine); results computed from it stay valid after it is disposed.</summary>
    public sealed class Surface : IDisposable
    {
        private readonly SurfaceHandle handle;

        private Surface(SurfaceHandle handle) { this.handle = handle; }

        internal SurfaceHandle Handle
        {
            get
            {
                if (handle.IsClosed) throw new ObjectDisposedException("Surface");
                return handle;
            }
        }

        /// <summary>Builds a surface from <paramref name="xyz"/> (3 doubles per vertex) and
        /// <paramref name="triangles"/> (3 vertex indices per triangle, counter-clockwise seen from
        /// outside). Throws ArgumentNullException for null arrays, ArgumentException for a length
        /// not a multiple of 3, and SpringGridException (InvalidGeometry, with the mesh check's
        /// message) for NaN coordinates, indices out of range, non-manifold meshes, ...</summary>
        public static Surface FromMesh(double[] xyz, int[] triangles)
        {
            if (xyz == null) throw new ArgumentNullException("xyz");
            if (triangles == null) throw new ArgumentNullException("triangles");
            var vertexCount = Interop.Count(xyz.Length, 3, "xyz");
            var triangleCount = Interop.Count(triangles.Length, 3, "triangles");
            Library.EnsureLoaded();
            SurfaceHandle h;
            var status = NativeMethods.sg_surface_new(xyz, vertexCount, Interop.ToNative(triangles), triangleCount, out h);
            return Wrap(status, h, "sg_surface_new");
        }

        /// <summary>A built-in example meshed into 2 nu nv triangles; 0 takes the default resolution.</summary>
        public static Surface FromExample(Example example, int nu = 0, int nv = 0)
        {
            if (nu < 0) throw new ArgumentOutOfRangeException("nu");
            if (nv < 0) throw new ArgumentOutOfRangeException("nv");
            Library.EnsureLoaded();
            SurfaceHandle h;
            var status = NativeMethods.sg_example_surface((uint)example, (UIntPtr)nu, (UIntPtr)nv, out h);
            return Wrap(status, h, "sg_example_surface");
        }

        /// <summary>The example's default resolution and edge length, and its corner vertices at
        /// resolution nu x nv (0 for the default).</summary>
        public static ExampleInfo GetExampleInfo(Example example, int nu = 0, int nv = 0)
        {
            if (nu < 0) throw new ArgumentOutOfRangeException("nu");
            if (nv < 0) throw new ArgumentOutOfRangeException("nv");
            Library.EnsureLoaded();
            SgExampleInfo i;
            Interop.Check(NativeMethods.sg_example_get_info((uint)example, (UIntPtr)nu, (UIntPtr)nv, out i), "sg_example_get_info");
            return new ExampleInfo
            {
                DefaultNu = (int)i.default_nu.ToUInt64(),
                DefaultNv = (int)i.default_nv.ToUInt64(),
                DefaultEdgeLength = i.default_edge_length,
                Corners = Interop.ToManaged(new[] { i.c0, i.c1, i.c2, i.c3 }),
            };
        }

        private static Surface Wrap(Status status, SurfaceHandle h, string function)
        {
            if (status != Status.Ok)
            {
                if (h != null) h.Dispose();
                Interop.Check(status, function);
            }
            return new Surface(h);
        }

        public int VertexCount { get { return checked((int)NativeMethods.sg_surface_vertex_count(Handle).ToUInt64()); } }
        public int TriangleCount { get { return checked((int)NativeMethods.sg_surface_triangle_count(Handle).ToUInt64()); } }
        public int BoundaryLoopCount { get { return checked((int)NativeMethods.sg_surface_boundary_loop_count(Handle).ToUInt64()); } }

        /// <summary>Vertex positions, 3 doubles per vertex.</summary>
        public double[] Positions()
        {
            var h = Handle;
            return Interop.TwoCall<double>((double[] b, UIntPtr l, out UIntPtr n) => NativeMethods.sg_surface_positions(h, b, l, out n),
                "sg_surface_positions");
        }

        /// <summary>Triangles, 3 vertex indices each.</summary>
        public int[] Triangles()
        {
            var h = Handle;
            return Interop.ToManaged(Interop.TwoCall<uint>(
                (uint[] b, UIntPtr l, out UIntPtr n) => NativeMethods.sg_surface_triangles(h, b, l, out n), "sg_surface_triangles"));
        }

        /// <summary>The four patch corners in loop order, from <paramref name="corners"/> (null = detect).</summary>
        public int[] PatchCorners(int[] corners = null)
        {
            var c = NativeCorners(corners);
            var outCorners = new uint[4];
            Interop.Check(NativeMethods.sg_surface_patch_corners(Handle, ref c, outCorners), "sg_surface_patch_corners");
            return Interop.ToManaged(outCorners);
        }

        internal static SgCorners NativeCorners(int[] corners)
        {
            if (corners == null) return new SgCorners();
            if (corners.Length != 4) throw new ArgumentException("corners needs 4 vertex indices, got " + corners.Length, "corners");
            var v = Interop.ToNative(corners);
            return new SgCorners { given = 1, v0 = v[0], v1 = v[1], v2 = v[2], v3 = v[3] };
        }

        public void Dispose() { handle.Dispose(); }
    }
}
