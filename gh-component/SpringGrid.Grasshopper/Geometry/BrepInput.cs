// Compiled here against the RhinoCommon stand-ins (sdk-stubs/, tests/run.sh); built for Rhino with the real SDK.
// Rhino to kernel: a one-face Brep (a Surface arrives as one) meshed with Rhino's mesher at a
// spacing tied to the grid edge length (Core/SurfaceMeshing.cs), its trim loops as closed
// polylines (Core/Loops.cs), and the final nodes pulled onto the exact surface.
using System;
using System.Collections.Generic;
using Rhino.Geometry;
using SpringGrid.Grasshopper.Core;

namespace SpringGrid.Grasshopper.Geometry
{
    internal sealed class BrepInput
    {
        /// <summary>The face the grid lies on (a BrepFace is a Surface: ClosestPoint ignores its trims).</summary>
        public BrepFace Face;
        /// <summary>True unless the face is its whole untrimmed surface.</summary>
        public bool IsTrimmed;
        /// <summary>The face's loops as closed polylines, outer first (empty for an untrimmed face);
        /// Core/Trims.ForGenerate turns them into the binding's GridInputs.</summary>
        public readonly List<FaceLoop> TrimLoops = new List<FaceLoop>();
        public double Area;

        /// <summary>Reads <paramref name="brep"/>; null (with an Error in <paramref name="f"/>) unless it has exactly one face.</summary>
        public static BrepInput Read(Brep brep, double tolerance, Findings f)
        {
            if (brep == null || !brep.IsValid)
            {
                f.Error("The surface is not a valid surface or Brep");
                return null;
            }
            if (brep.Faces.Count != 1)
            {
                f.Error("The Brep has " + brep.Faces.Count + " faces; Spring Grid works on one four-sided face (explode the Brep or merge its faces)");
                return null;
            }
            var r = new BrepInput { Face = brep.Faces[0], IsTrimmed = !brep.IsSurface };
            var area = AreaMassProperties.Compute(brep);
            r.Area = area == null ? 0 : area.Area;
            if (!(r.Area > 0))
            {
                f.Error("The surface has no area");
                return null;
            }
            if (r.IsTrimmed)
            {
                // Outer loop first, then the holes.
                var outer = new List<BrepLoop>();
                var inner = new List<BrepLoop>();
                foreach (var loop in r.Face.Loops)
                {
                    if (loop.LoopType == BrepLoopType.Outer) outer.Add(loop);
                    else if (loop.LoopType == BrepLoopType.Inner) inner.Add(loop);
                }
                outer.AddRange(inner);
                foreach (var loop in outer)
                {
                    var xyz = LoopPolyline(loop, tolerance);
                    if (xyz == null)
                    {
                        f.Error("Trim loop " + loop.LoopIndex + " could not be turned into a polyline");
                        return null;
                    }
                    try
                    {
                        r.TrimLoops.Add(new FaceLoop
                        {
                            Xyz = Loops.Closed(xyz, tolerance, 10 * tolerance),
                            IsOuter = loop.LoopType == BrepLoopType.Outer,
                            AlongSurfaceEdges = AlongSurfaceEdges(loop),
                        });
                    }
                    catch (ArgumentException e)
                    {
                        f.Error("Trim loop " + loop.LoopIndex + ": " + e.Message);
                        return null;
                    }
                }
            }
            return r;
        }

        /// <summary>Every trim of <paramref name="loop"/> lies on a side of the untrimmed surface (or its
        /// seam or a collapsed side): the loop is the surface's own boundary and trims nothing.</summary>
        private static bool AlongSurfaceEdges(BrepLoop loop)
        {
            foreach (var t in loop.Trims)
            {
                var iso = t.IsoStatus;
                if (iso != IsoStatus.North && iso != IsoStatus.South && iso != IsoStatus.East && iso != IsoStatus.West) return false;
            }
            return true;
        }

        /// <summary>The surface parameters (u v per point) of the closest points of <paramref name="xyz"/>
        /// (3 doubles per point) on the untrimmed surface; null if Rhino finds no closest point.</summary>
        public double[] Parameters(double[] xyz)
        {
            var uv = new double[2 * (xyz.Length / 3)];
            for (int i = 0; i < xyz.Length / 3; i++)
            {
                double u, v;
                if (!Face.ClosestPoint(new Point3d(xyz[3 * i], xyz[3 * i + 1], xyz[3 * i + 2]), out u, out v)) return null;
                uv[2 * i] = u; uv[2 * i + 1] = v;
            }
            return uv;
        }

        /// <summary>Whether the surface closes on itself in u (<paramref name="direction"/> 0) or v (1),
        /// and that direction's domain length (the period of its parameter).</summary>
        public bool IsClosed(int direction, out double period)
        {
            period = Face.Domain(direction).Length;
            return Face.IsClosed(direction);
        }

        private static double[] LoopPolyline(BrepLoop loop, double tolerance)
        {
            var curve = loop.To3dCurve();
            if (curve == null) return null;
            var pc = curve.ToPolyline(tolerance, Rhino.RhinoMath.ToRadians(2.0), 0, 0);
            Polyline pl;
            if (pc == null || !pc.TryGetPolyline(out pl)) return null;
            return MeshArrays.FromPoints(pl);
        }

        /// <summary>Rhino's mesh of the face, or of its untrimmed surface, at <paramref name="spacing"/>;
        /// null if Rhino's mesher returns nothing.</summary>
        public Mesh Mesh(MeshSpacing spacing, bool untrimmed)
        {
            var mp = new MeshingParameters
            {
                MaximumEdgeLength = spacing.MaxEdge,
                MinimumEdgeLength = spacing.MinEdge,
                Tolerance = spacing.ChordTolerance,
                RelativeTolerance = 0,
                GridAspectRatio = 1.5,
                RefineGrid = true,
                SimplePlanes = false,
                JaggedSeams = false,
            };
            var brep = untrimmed ? Brep.CreateFromSurface(Face.UnderlyingSurface()) : Face.DuplicateFace(false);
            if (brep == null) return null;
            var parts = Rhino.Geometry.Mesh.CreateFromBrep(brep, mp);
            if (parts == null || parts.Length == 0) return null;
            var mesh = new Mesh();
            foreach (var p in parts) mesh.Append(p);
            return mesh;
        }

        /// <summary>Moves every node (3 doubles each) to its closest point on the exact surface.</summary>
        public void PullToSurface(double[] nodes)
        {
            for (int i = 0; i < nodes.Length; i += 3)
            {
                double u, v;
                var p = new Point3d(nodes[i], nodes[i + 1], nodes[i + 2]);
                if (!Face.ClosestPoint(p, out u, out v)) continue;
                var q = Face.PointAt(u, v);
                nodes[i] = q.X; nodes[i + 1] = q.Y; nodes[i + 2] = q.Z;
            }
        }
    }
}
