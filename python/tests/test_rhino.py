"""The .3dm round trip through rhino3dm (skipped when rhino3dm is not installed)."""

import pytest

rhino3dm = pytest.importorskip("rhino3dm", reason="rhino3dm is not installed (pip install rhino3dm)")

import springgrid as sg  # noqa: E402
from springgrid import rhino  # noqa: E402


@pytest.mark.parametrize("colour_by", ["q", "delta"])
def test_round_trip(result, tmp_path, colour_by):
    path = tmp_path / f"grid_{colour_by}.3dm"
    rhino.write_3dm(result, path, colour_by=colour_by)
    model = rhino3dm.File3dm.Read(str(path))
    layers = {layer.Index: layer.Name for layer in model.Layers}
    assert sorted(layers.values()) == sorted(rhino.LAYERS.values())
    kinds = {}
    for obj in model.Objects:
        kinds.setdefault(layers[obj.Attributes.LayerIndex], []).append(obj.Geometry)
    nodes, edges, faces = (kinds[rhino.LAYERS[k]] for k in ("nodes", "edges", "faces"))
    assert len(nodes) == len(result.nodes)
    assert all(isinstance(g, rhino3dm.Point) for g in nodes)
    assert len(edges) == len(rhino.unique_edges(result.cells)) == result.quality.edge_count
    assert len(faces) == 1 and faces[0].Faces.Count == len(result.cells)
    assert faces[0].VertexColors.Count == len(result.nodes)
    # read back: the faces mesh becomes a Surface, the edges polylines
    with rhino.read_3dm_mesh(path) as s:
        assert s.vertex_count == len(result.nodes) and s.triangle_count == len(result.cells)
    curves = rhino.read_3dm_curves(path)
    assert len(curves) == len(edges) and all(len(c) == 2 for c in curves)


def test_trim_curves_and_quads(tmp_path):
    model = rhino3dm.File3dm()
    mesh = rhino3dm.Mesh()
    for p in [(0, 0, 0), (1, 0, 0), (1, 1, 0), (0, 1, 0)]:
        mesh.Vertices.Add(*p)
    mesh.Faces.AddFace(0, 1, 2, 3)
    model.Objects.AddMesh(mesh)
    pl = rhino3dm.Polyline(0)
    for p in [(0, 0, 0), (1, 0, 0), (1, 1, 0)]:
        pl.Add(*p)
    model.Objects.AddCurve(rhino3dm.PolylineCurve(pl))
    model.Objects.AddCircle(rhino3dm.Circle(1.0))
    path = tmp_path / "in.3dm"
    assert model.Write(str(path), 8)
    with rhino.read_3dm_mesh(path) as s:
        assert (s.vertex_count, s.triangle_count) == (4, 2)
    curves = rhino.read_3dm_curves(path, samples=16)
    assert len(curves) == 2 and len(curves[0]) == 3 and len(curves[1]) == 17


def test_bad_colour_and_no_mesh(result, tmp_path):
    with pytest.raises(sg.InvalidArgument):
        rhino.write_3dm(result, tmp_path / "x.3dm", colour_by="speed")
    path = tmp_path / "empty.3dm"
    rhino3dm.File3dm().Write(str(path), 8)
    with pytest.raises(sg.InvalidArgument, match="no mesh"):
        rhino.read_3dm_mesh(path)
