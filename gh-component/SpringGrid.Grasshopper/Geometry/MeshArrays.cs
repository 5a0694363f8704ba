// Not compiled here (needs RhinoCommon); see gh-component/README.md.
// Rhino meshes to and from the binding's plain arrays; the only place RhinoCommon geometry meets
// SpringGrid.Native.
using Rhino.Geometry;

namespace SpringGrid.Grasshopper.Geometry
{
    internal static class MeshArrays
    {
        /// <summary>Vertices as x y z doubles and faces as triangles (quads split along 0-2).</summary>
        internal static void ToArrays(Mesh mesh, out double[] xyz, out int[] triangles)
        {
            var m = mesh.DuplicateMesh();
            m.Faces.ConvertQuadsToTriangles();
            m.Vertices.CombineIdentical(true, true);
            xyz = new double[3 * m.Vertices.Count];
            for (int i = 0; i < m.Vertices.Count; i++)
            {
                Point3d p = m.Vertices.Point3dAt(i);
                xyz[3 * i] = p.X; xyz[3 * i + 1] = p.Y; xyz[3 * i + 2] = p.Z;
            }
            triangles = new int[3 * m.Faces.Count];
            for (int f = 0; f < m.Faces.Count; f++)
            {
                var face = m.Faces[f];
                triangles[3 * f] = face.A; triangles[3 * f + 1] = face.B; triangles[3 * f + 2] = face.C;
            }
        }

        /// <summary>A grid (nodes, 4-wide cells with -1 padding for triangles) as a Rhino mesh.</summary>
        internal static Mesh FromGrid(double[] nodes, int[] cells)
        {
            var mesh = new Mesh();
            for (int i = 0; i < nodes.Length; i += 3) mesh.Vertices.Add(nodes[i], nodes[i + 1], nodes[i + 2]);
            for (int c = 0; c < cells.Length; c += 4)
            {
                if (cells[c + 3] < 0) mesh.Faces.AddFace(cells[c], cells[c + 1], cells[c + 2]);
                else mesh.Faces.AddFace(cells[c], cells[c + 1], cells[c + 2], cells[c + 3]);
            }
            mesh.Normals.ComputeNormals();
            mesh.Compact();
            return mesh;
        }
    }
}
