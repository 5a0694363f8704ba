#! python3
# r: springgrid
"""Rhino 8 script editor: generate a springgrid grid and add it to the active document.

Pick a mesh when asked (or press Enter for the built-in patch): a four-sided patch (one
boundary loop) or a ring (two). Then, optionally, closed curves on it as trims (holes, or
outlines that keep only the grid inside) and points that anchor the nearest node. The native
library is found next to the springgrid package, through SPRINGGRID_LIB, or on the system
path. Outside Rhino the RhinoCommon imports fail quietly and `main()` grids the built-in patch
and prints the result instead.
"""

import springgrid

try:  # only inside Rhino
    import Rhino
    import scriptcontext as sc
    import System.Drawing
    from Rhino.Geometry import Line, Mesh, Point3d
    IN_RHINO = True
except ImportError:
    IN_RHINO = False


def pick_surface():
    """The mesh the user picks, as a springgrid Surface; the built-in patch if none."""
    if IN_RHINO:
        rc, ref = Rhino.Input.RhinoGet.GetOneObject(
            "Mesh to grid (Enter for the built-in patch)", True,
            Rhino.DocObjects.ObjectType.Mesh)
        if rc == Rhino.Commands.Result.Success and ref is not None:
            m = ref.Mesh()
            m.Faces.ConvertQuadsToTriangles()
            positions = [(v.X, v.Y, v.Z) for v in m.Vertices]
            triangles = [(f.A, f.B, f.C) for f in m.Faces]
            return springgrid.Surface.from_mesh(positions, triangles)
    return springgrid.Surface.example("patch")


TRIM_POINTS = 64  # polygon points per trim curve


def pick_trims():
    """Closed curves as Trims (all holes or all outlines); [] if none or outside Rhino."""
    if not IN_RHINO:
        return []
    rc, refs = Rhino.Input.RhinoGet.GetMultipleObjects(
        "Closed trim curves on the mesh (Enter for none)", True,
        Rhino.DocObjects.ObjectType.Curve)
    if rc != Rhino.Commands.Result.Success or not refs:
        return []
    rc, outline = Rhino.Input.RhinoGet.GetBool("The curves are", True, "Holes", "Outlines", False)
    kind = "outline" if rc == Rhino.Commands.Result.Success and outline else "hole"
    trims = []
    for ref in refs:
        curve = ref.Curve()
        if curve is None or not curve.IsClosed:
            print("springgrid: skipped a curve that is not closed")
            continue
        ts = curve.DivideByCount(TRIM_POINTS, True) or []
        points = [curve.PointAt(t) for t in ts]
        trims.append(springgrid.Trim([(p.X, p.Y, p.Z) for p in points], kind=kind))
    return trims


def pick_anchors():
    """Points that each hold the nearest grid node; [] if none or outside Rhino."""
    if not IN_RHINO:
        return []
    rc, refs = Rhino.Input.RhinoGet.GetMultipleObjects(
        "Anchor points (Enter for none)", True, Rhino.DocObjects.ObjectType.Point)
    if rc != Rhino.Commands.Result.Success or not refs:
        return []
    return [(p.X, p.Y, p.Z) for p in (ref.Point().Location for ref in refs)]


def layer(name, colour):
    index = sc.doc.Layers.FindByFullPath(name, -1)
    if index < 0:
        index = sc.doc.Layers.Add(name, colour)
    attributes = Rhino.DocObjects.ObjectAttributes()
    attributes.LayerIndex = index
    return attributes


def add_to_document(result):
    """Nodes as points, edges as lines and faces as a mesh, one layer each."""
    nodes = [Point3d(float(x), float(y), float(z)) for x, y, z in result.nodes]
    a = layer("springgrid nodes", System.Drawing.Color.Black)
    for p in nodes:
        sc.doc.Objects.AddPoint(p, a)
    a = layer("springgrid edges", System.Drawing.Color.DimGray)
    seen = set()
    for c in result.cells:
        for i in range(len(c)):
            e = tuple(sorted((c[i], c[(i + 1) % len(c)])))
            if e not in seen:
                seen.add(e)
                sc.doc.Objects.AddLine(Line(nodes[e[0]], nodes[e[1]]), a)
    mesh = Mesh()
    for p in nodes:
        mesh.Vertices.Add(p)
    for c in result.cells:
        if len(c) == 3:
            mesh.Faces.AddFace(c[0], c[1], c[2])
        else:
            mesh.Faces.AddFace(c[0], c[1], c[2], c[3])
    mesh.Normals.ComputeNormals()
    sc.doc.Objects.AddMesh(mesh, layer("springgrid faces", System.Drawing.Color.LightGray))
    sc.doc.Views.Redraw()


def main():
    with pick_surface() as surface:
        result = springgrid.generate(
            surface, edge_length=springgrid.example_info().default_edge_length,
            trims=pick_trims(), anchors=pick_anchors())
    q = result.quality
    print(f"springgrid: a {result.report.topology}, {q.node_count} nodes, {q.cell_count} cells, "
          f"mean q {q.q_mean:.4f}, mean delta {q.delta_mean:.2f} deg")
    if IN_RHINO:
        add_to_document(result)
    return result


if __name__ == "__main__":
    main()
