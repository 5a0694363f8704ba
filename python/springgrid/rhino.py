"""Rhino .3dm files through rhino3dm (optional: `pip install springgrid[rhino3dm]`).

`write_3dm` stores a GridResult as points (nodes), line curves (edges) and a mesh (faces)
with false-colour vertex colours, one layer each; `read_3dm_mesh` makes a Surface of the
first mesh of a file and `read_3dm_curves` reads its curves as polylines (trim curves);
`surface_from_mesh` and `grid_mesh` convert between rhino3dm meshes and springgrid (the Hops
endpoint, springgrid.hops, uses them).
"""

from __future__ import annotations

import math

try:
    import rhino3dm
except ImportError as e:  # pragma: no cover - depends on the environment
    raise ImportError(
        "springgrid.rhino needs rhino3dm: pip install rhino3dm (or springgrid[rhino3dm])"
    ) from e

from .errors import invalid
from .surface import Surface

LAYERS = {"nodes": "springgrid nodes", "edges": "springgrid edges", "faces": "springgrid faces"}
_LAYER_COLOURS = {"nodes": (20, 20, 20, 255), "edges": (80, 80, 80, 255),
                  "faces": (200, 200, 200, 255)}
_NONE_COLOUR = (160, 160, 160)


def false_colour(t):
    """t in [0, 1] -> (r, g, b) on a blue-cyan-green-yellow-red ramp; None -> grey."""
    if t is None or (isinstance(t, float) and math.isnan(t)):
        return _NONE_COLOUR
    t = min(1.0, max(0.0, float(t)))
    stops = [(0, 0, 255), (0, 255, 255), (0, 255, 0), (255, 255, 0), (255, 0, 0)]
    x = t * (len(stops) - 1)
    i = min(int(x), len(stops) - 2)
    f = x - i
    a, b = stops[i], stops[i + 1]
    return tuple(int(round(a[k] + (b[k] - a[k]) * f)) for k in range(3))


def unique_edges(cells):
    """Every edge of the cells once, as (a, b) with a < b, in first-seen order."""
    seen, out = set(), []
    for c in cells:
        for i in range(len(c)):
            e = tuple(sorted((int(c[i]), int(c[(i + 1) % len(c)]))))
            if e not in seen:
                seen.add(e)
                out.append(e)
    return out


def _vertex_values(result, colour_by):
    """Per node a value in [0, 1] (None: no value), 1 = bad (red)."""
    n = len(result.nodes)
    if colour_by == "q":
        # a node's q: the mean q of its cells; low q is bad
        acc, cnt = [0.0] * n, [0] * n
        for c, q in zip(result.cells, result.cell_q):
            for v in c:
                acc[v] += float(q)
                cnt[v] += 1
        qs = [acc[i] / cnt[i] if cnt[i] else None for i in range(n)]
        lo = min((q for q in qs if q is not None), default=0.0)
        span = (1.0 - lo) or 1.0
        return [None if q is None else (1.0 - q) / span for q in qs]
    if colour_by == "delta":
        ds = list(result.vertex_delta)
        hi = max((d for d in ds if d is not None), default=0.0) or 1.0
        return [None if d is None else d / hi for d in ds]
    raise invalid(f"colour_by must be 'q' or 'delta', got {colour_by!r}")


def _layer(model, kind):
    layer = rhino3dm.Layer()
    layer.Name = LAYERS[kind]
    layer.Color = _LAYER_COLOURS[kind]
    return model.Layers.Add(layer)


def _attributes(index):
    a = rhino3dm.ObjectAttributes()
    a.LayerIndex = index
    return a


def to_model(result, colour_by="q"):
    """A rhino3dm.File3dm of `result`: nodes, edges and faces, one layer each."""
    values = _vertex_values(result, colour_by)
    model = rhino3dm.File3dm()
    nodes = [tuple(float(x) for x in p) for p in result.nodes]
    a_nodes = _attributes(_layer(model, "nodes"))
    for p in nodes:
        model.Objects.AddPoint(rhino3dm.Point3d(*p), a_nodes)
    a_edges = _attributes(_layer(model, "edges"))
    for a, b in unique_edges(result.cells):
        line = rhino3dm.LineCurve(rhino3dm.Point3d(*nodes[a]), rhino3dm.Point3d(*nodes[b]))
        model.Objects.AddCurve(line, a_edges)
    mesh = grid_mesh(nodes, result.cells)
    for v in values:
        mesh.VertexColors.Add(*false_colour(v))
    mesh.Normals.ComputeNormals()
    model.Objects.AddMesh(mesh, _attributes(_layer(model, "faces")))
    return model


def write_3dm(result, path, colour_by="q", version=8):
    """Writes `result` (a GridResult) to the .3dm file `path`; colour_by "q" or "delta"."""
    model = to_model(result, colour_by)
    if not model.Write(str(path), version):
        raise OSError(f"rhino3dm could not write {path}")
    return path


def _read(path):
    model = rhino3dm.File3dm.Read(str(path))
    if model is None:
        raise OSError(f"rhino3dm could not read {path}")
    return model


def read_3dm_mesh(path):
    """A Surface from the first mesh object of the .3dm file `path` (quads split in two)."""
    for obj in _read(path).Objects:
        if isinstance(obj.Geometry, rhino3dm.Mesh):
            return surface_from_mesh(obj.Geometry)
    raise invalid(f"{path} has no mesh object")


def surface_from_mesh(mesh):
    """A Surface from a rhino3dm.Mesh (quads split in two along their first diagonal)."""
    v = mesh.Vertices
    positions = [(v[i].X, v[i].Y, v[i].Z) for i in range(len(v))]
    triangles = []
    for i in range(mesh.Faces.Count):
        a, b, c, d = mesh.Faces[i]
        triangles.append((a, b, c))
        if c != d:
            triangles.append((a, c, d))
    return Surface.from_mesh(positions, triangles)


def grid_mesh(nodes, cells):
    """A rhino3dm.Mesh with a vertex per node ((x, y, z)) and a face per cell (3 or 4 indices)."""
    mesh = rhino3dm.Mesh()
    for p in nodes:
        mesh.Vertices.Add(*(float(x) for x in p))
    for c in cells:
        mesh.Faces.AddFace(*[int(v) for v in c])
    return mesh


def read_3dm_curves(path, samples=64):
    """Every curve of the .3dm file as a polyline (list of (x, y, z)): polylines and lines
    exactly, other curves sampled at `samples` + 1 parameters."""
    out = []
    for obj in _read(path).Objects:
        g = obj.Geometry
        if isinstance(g, rhino3dm.PolylineCurve):
            out.append([(p.X, p.Y, p.Z) for p in (g.Point(i) for i in range(g.PointCount))])
        elif isinstance(g, rhino3dm.Curve):
            d = g.Domain
            ts = [d.T0 + (d.T1 - d.T0) * i / samples for i in range(samples + 1)]
            if isinstance(g, rhino3dm.LineCurve):
                ts = [d.T0, d.T1]
            out.append([(p.X, p.Y, p.Z) for p in (g.PointAt(t) for t in ts)])
    return out
