// Plain C# (no RhinoCommon): compiled and tested under Mono by gh-component/tests/run.sh.
// How finely a Brep is meshed for the kernel, from the grid edge length the user asked for.
// The kernel works on the surface mesh (LSCM, projection of every node), so the mesh must be
// finer than the grid and close to the exact surface; the final nodes are pulled onto the
// exact surface afterwards (Geometry/BrepMeshing.cs), so the chord error only has to be small
// against the grid, not against model tolerance.
using System;

namespace SpringGrid.Grasshopper.Core
{
    /// <summary>Rhino MeshingParameters values (model units), computed from the grid edge length.</summary>
    internal sealed class MeshSpacing
    {
        /// <summary>The grid edge length the spacing was derived from.</summary>
        public double GridEdge;
        /// <summary>MeshingParameters.MaximumEdgeLength.</summary>
        public double MaxEdge;
        /// <summary>MeshingParameters.MinimumEdgeLength.</summary>
        public double MinEdge;
        /// <summary>MeshingParameters.Tolerance: the largest distance from a mesh edge's middle to the surface.</summary>
        public double ChordTolerance;
        /// <summary>Triangles the spacing gives on the area, roughly (equilateral triangles of MaxEdge).</summary>
        public double EstimatedTriangles;
        /// <summary>True when MaxEdge was raised to stay within <see cref="SurfaceMeshing.TriangleBudget"/>.</summary>
        public bool Coarsened;
    }

    internal static class SurfaceMeshing
    {
        /// <summary>Surface mesh edges per grid edge: LSCM and the projection need a few triangles per cell.</summary>
        public const double TrianglesPerGridEdge = 3.0;
        /// <summary>Chord tolerance as a fraction of the grid edge length (0.2 %: far below what q and
        /// delta resolve, and the nodes are pulled onto the exact surface at the end).</summary>
        public const double ChordFraction = 0.002;
        /// <summary>Smallest mesh edge as a fraction of the grid edge length.</summary>
        public const double MinEdgeFraction = 0.01;
        /// <summary>Most triangles the surface mesh may have; beyond it the mesh is coarsened (LSCM is a sparse solve over all of them).</summary>
        public const double TriangleBudget = 200000;

        /// <summary>The grid edge length that n lines and m polylines give on a patch of <paramref name="area"/>:
        /// (n+1)(m+1) roughly square cells.</summary>
        public static double GridEdgeFromCounts(double area, int n, int m)
        {
            if (!(area > 0) || double.IsInfinity(area)) throw new ArgumentOutOfRangeException("area", "must be finite and positive, got " + area);
            if (n < 1) throw new ArgumentOutOfRangeException("n");
            if (m < 1) throw new ArgumentOutOfRangeException("m");
            return Math.Sqrt(area / ((n + 1.0) * (m + 1.0)));
        }

        /// <summary>The meshing spacing for a grid of edge length <paramref name="gridEdge"/> on a surface of
        /// <paramref name="area"/>; the chord tolerance is never below <paramref name="modelTolerance"/>.</summary>
        public static MeshSpacing For(double gridEdge, double area, double modelTolerance)
        {
            if (!(gridEdge > 0) || double.IsInfinity(gridEdge)) throw new ArgumentOutOfRangeException("gridEdge", "must be finite and positive, got " + gridEdge);
            if (!(area > 0) || double.IsInfinity(area)) throw new ArgumentOutOfRangeException("area", "must be finite and positive, got " + area);
            if (!(modelTolerance >= 0)) throw new ArgumentOutOfRangeException("modelTolerance");
            var s = new MeshSpacing { GridEdge = gridEdge };
            s.MaxEdge = gridEdge / TrianglesPerGridEdge;
            double estimate = Triangles(area, s.MaxEdge);
            if (estimate > TriangleBudget)
            {
                s.MaxEdge = Math.Sqrt(area / (EquilateralArea * TriangleBudget));
                s.Coarsened = true;
                estimate = Triangles(area, s.MaxEdge);
            }
            s.EstimatedTriangles = estimate;
            s.MinEdge = Math.Min(gridEdge * MinEdgeFraction, s.MaxEdge);
            s.ChordTolerance = Math.Max(gridEdge * ChordFraction, modelTolerance);
            return s;
        }

        private const double EquilateralArea = 0.43301270189221935; // sqrt(3) / 4

        private static double Triangles(double area, double edge) { return area / (EquilateralArea * edge * edge); }
    }
}
