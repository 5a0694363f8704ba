// Compiled here against the RhinoCommon stand-ins (sdk-stubs/, tests/run.sh); built for Rhino with the real SDK.
// Rhino meshes, points and lines to and from the binding's plain arrays; the only place
// RhinoCommon geometry meets SpringGrid.Native. No decisions here: those live in Core/.
using System.Collections.Generic;
using System.Drawing;
using Rhino.Geometry;
using SpringGrid.Grasshopper.Core;

namespace SpringGrid.Grasshopper.Geometry
{
    internal static class MeshArrays
    {
        /// <summary>A surface mesh as x y z doubles and triangles (quads split along 0-2),
        /// identical vertices merged (Rhino meshes of a Brep repeat vertices along seams).</summary>
        internal static void ToSurfaceArrays(Mesh mesh, out double[] xyz, out int[] triangles)
        {
            var m = mesh.DuplicateMesh();
            m.Faces.ConvertQuadsToTriangles();
            m.Vertices.CombineIdentical(true, true);
            m.Compact();
            xyz = Positions(m);
            triangles = new int[3 * m.Faces.Count];
            for (int f = 0; f < m.Faces.Count; f++)
            {
                var face = m.Faces[f];
                triangles[3 * f] = face.A; triangles[3 * f + 1] = face.B; triangles[3 * f + 2] = face.C;
            }
        }

        /// <summary>A grid mesh as nodes and 4-wide cells (-1 as a triangle's 4th entry), vertices as they are.</summary>
        internal static void ToGridArrays(Mesh mesh, out double[] nodes, out int[] cells)
        {
            nodes = Positions(mesh);
            cells = new int[4 * mesh.Faces.Count];
            for (int f = 0; f < mesh.Faces.Count; f++)
            {
                var face = mesh.Faces[f];
                cells[4 * f] = face.A; cells[4 * f + 1] = face.B; cells[4 * f + 2] = face.C;
                cells[4 * f + 3] = face.IsQuad ? face.D : -1;
            }
        }

        internal static double[] Positions(Mesh m)
        {
            var xyz = new double[3 * m.Vertices.Count];
            for (int i = 0; i < m.Vertices.Count; i++)
            {
                Point3d p = m.Vertices.Point3dAt(i);
                xyz[3 * i] = p.X; xyz[3 * i + 1] = p.Y; xyz[3 * i + 2] = p.Z;
            }
            return xyz;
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
            return mesh;
        }

        /// <summary>Core's false-colour mesh as a Rhino mesh with vertex colours.</summary>
        internal static Mesh FromColoured(ColouredMesh c)
        {
            var mesh = FromGrid(c.Vertices, c.Faces);
            for (int i = 0; i < c.Colours.Length; i++) mesh.VertexColors.Add(Color.FromArgb(c.Colours[i]));
            return mesh;
        }

        internal static List<Point3d> Points(double[] xyz)
        {
            var r = new List<Point3d>(xyz.Length / 3);
            for (int i = 0; i < xyz.Length; i += 3) r.Add(new Point3d(xyz[i], xyz[i + 1], xyz[i + 2]));
            return r;
        }

        internal static double[] FromPoints(IList<Point3d> points)
        {
            var xyz = new double[3 * points.Count];
            for (int i = 0; i < points.Count; i++)
            {
                xyz[3 * i] = points[i].X; xyz[3 * i + 1] = points[i].Y; xyz[3 * i + 2] = points[i].Z;
            }
            return xyz;
        }

        /// <summary>Lines from <paramref name="edges"/> (2 node indices each, Core.GridTopology.Edges).</summary>
        internal static List<Line> Lines(double[] nodes, int[] edges)
        {
            var r = new List<Line>(edges.Length / 2);
            for (int e = 0; e < edges.Length; e += 2)
            {
                int a = 3 * edges[e], b = 3 * edges[e + 1];
                r.Add(new Line(nodes[a], nodes[a + 1], nodes[a + 2], nodes[b], nodes[b + 1], nodes[b + 2]));
            }
            return r;
        }
    }
}
