// Compile-time stand-ins for RhinoCommon's Mesh and its lists (see Rhino.cs for what these files
// are and are not). Unlike the Brep stand-ins these hold data, so that tests/StubRunTests.cs can
// feed a mesh to a component and read the mesh it outputs: vertices, faces, normals and colours
// are plain lists. Rhino's algorithms are not stood in for: CreateFromBrep and Append throw, and
// the clean-ups (ConvertQuadsToTriangles, CombineIdentical, Compact) do what Rhino does only when
// they have nothing to do (no quad, no repeated vertex, no unused vertex) and otherwise throw
// NotSupportedException.
using System.Collections.Generic;
using System.Drawing;
using Rhino.Geometry.Collections;

namespace Rhino.Geometry
{
    public class MeshingParameters
    {
        public MeshingParameters() { }
        public double MaximumEdgeLength { get { throw null; } set { throw null; } }
        public double MinimumEdgeLength { get { throw null; } set { throw null; } }
        public double Tolerance { get { throw null; } set { throw null; } }
        public double RelativeTolerance { get { throw null; } set { throw null; } }
        public double GridAspectRatio { get { throw null; } set { throw null; } }
        public bool RefineGrid { get { throw null; } set { throw null; } }
        public bool SimplePlanes { get { throw null; } set { throw null; } }
        public bool JaggedSeams { get { throw null; } set { throw null; } }
    }

    public class Mesh : GeometryBase
    {
        private readonly MeshVertexList vertices;
        private readonly MeshFaceList faces;
        private readonly MeshVertexNormalList normals;
        private readonly MeshVertexColorList colours = new MeshVertexColorList();

        public Mesh()
        {
            vertices = new MeshVertexList();
            faces = new MeshFaceList();
            normals = new MeshVertexNormalList(this);
        }

        public MeshVertexList Vertices { get { return vertices; } }
        public MeshFaceList Faces { get { return faces; } }
        public MeshVertexNormalList Normals { get { return normals; } }
        public MeshVertexColorList VertexColors { get { return colours; } }

        /// <summary>Minimal check: at least one vertex, every face's indices in range.</summary>
        internal override bool IsValidCore()
        {
            if (vertices.Count == 0) return false;
            for (int f = 0; f < faces.Count; f++)
            {
                var face = faces[f];
                foreach (int i in new[] { face.A, face.B, face.C, face.D })
                    if (i < 0 || i >= vertices.Count) return false;
            }
            return true;
        }

        public static Mesh[] CreateFromBrep(Brep brep, MeshingParameters meshingParameters) { throw null; }
        public void Append(Mesh other) { throw null; }
        public bool Compact()
        {
            var used = new bool[vertices.Count];
            for (int f = 0; f < faces.Count; f++)
            {
                var face = faces[f];
                used[face.A] = used[face.B] = used[face.C] = used[face.D] = true;
            }
            if (System.Array.IndexOf(used, false) >= 0) throw new System.NotSupportedException("stand-in Mesh.Compact: unused vertices");
            return true;
        }

        public Mesh DuplicateMesh()
        {
            var m = new Mesh();
            for (int i = 0; i < vertices.Count; i++) { var p = vertices.Point3dAt(i); m.vertices.Add(p.X, p.Y, p.Z); }
            for (int f = 0; f < faces.Count; f++) m.faces.Add(faces[f]);
            return m;
        }
    }
}

namespace Rhino.Geometry.Collections
{
    public class MeshVertexList
    {
        private readonly List<Point3d> points = new List<Point3d>();
        internal MeshVertexList() { }
        public int Count { get { return points.Count; } }
        /// <summary>RhinoCommon stores single-precision vertices by default; the stand-in keeps
        /// doubles (what Point3dAt returns when double precision is on).</summary>
        public int Add(double x, double y, double z) { points.Add(new Point3d(x, y, z)); return points.Count - 1; }
        public int Add(Point3d vertex) { points.Add(vertex); return points.Count - 1; }
        public Point3d Point3dAt(int index) { return points[index]; }
        public bool CombineIdentical(bool ignoreNormals, bool ignoreAdditional)
        {
            if (new HashSet<Point3d>(points).Count != points.Count)
                throw new System.NotSupportedException("stand-in MeshVertexList.CombineIdentical: repeated vertices");
            return false;
        }
    }

    public class MeshFaceList
    {
        private readonly List<MeshFace> faces = new List<MeshFace>();
        internal MeshFaceList() { }
        public int Count { get { return faces.Count; } }
        public MeshFace this[int index] { get { return faces[index]; } }
        public int AddFace(int vertex1, int vertex2, int vertex3) { faces.Add(new MeshFace(vertex1, vertex2, vertex3)); return faces.Count - 1; }
        public int AddFace(int vertex1, int vertex2, int vertex3, int vertex4) { faces.Add(new MeshFace(vertex1, vertex2, vertex3, vertex4)); return faces.Count - 1; }
        public bool ConvertQuadsToTriangles()
        {
            if (faces.Exists(f => f.IsQuad)) throw new System.NotSupportedException("stand-in MeshFaceList.ConvertQuadsToTriangles: quads");
            return false;
        }

        internal void Add(MeshFace face) { faces.Add(face); }
    }

    public class MeshVertexNormalList
    {
        private readonly Mesh mesh;
        private int count;
        internal MeshVertexNormalList(Mesh mesh) { this.mesh = mesh; }
        public int Count { get { return count; } }
        /// <summary>Only records that there is one normal per vertex (their directions are Rhino's
        /// business and no test reads them).</summary>
        public bool ComputeNormals() { count = mesh.Vertices.Count; return true; }
    }

    public class MeshVertexColorList
    {
        private readonly List<Color> colours = new List<Color>();
        internal MeshVertexColorList() { }
        public int Count { get { return colours.Count; } }
        public Color this[int index] { get { return colours[index]; } }
        public int Add(Color color) { colours.Add(color); return colours.Count - 1; }
    }
}
