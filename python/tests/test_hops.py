"""The Hops endpoint (springgrid.hops): requests as Grasshopper's Hops component sends them.

Hops first GETs the component's path (http://HOST:PORT/generate or .../generate_example) for
its inputs and outputs, then POSTs the Resthopper schema to http://HOST:PORT/solve with
`"pointer": "generate"` (the path's last segment) and one data tree per input:
`{"ParamName", "InnerTree": {"{0}": [{"type", "data"}]}}`, each `data` the JSON of the value
(a number "2.4", a string "\\"m4\\"", a mesh its CommonObject.ToJSON dictionary). The answers
are checked against `springgrid.generate` called directly on the same surface and options.

tests/run.sh installs ghhops-server and flask and sets SPRINGGRID_REQUIRE_HOPS=1, so there a
missing package fails instead of skipping.
"""

import json
import math
import os
import struct
import threading
import urllib.error
import urllib.request

import pytest

if os.environ.get("SPRINGGRID_REQUIRE_HOPS"):
    import flask  # noqa: F401
    import ghhops_server  # noqa: F401
    import rhino3dm
else:
    pytest.importorskip("ghhops_server", reason="pip install 'springgrid[hops]'")
    pytest.importorskip("flask", reason="pip install 'springgrid[hops]'")
    rhino3dm = pytest.importorskip("rhino3dm", reason="pip install 'springgrid[hops]'")

import springgrid as sg  # noqa: E402
from springgrid import hops  # noqa: E402
from springgrid.rhino import unique_edges  # noqa: E402


def tree(type_name=None, value=None, data=None):
    if type_name is None:
        return {}
    if data is None:
        data = json.dumps(value)
    # Hops adds an "id" to each item (Guid.Empty unless set)
    return {"{0}": [{"type": type_name, "data": data, "id": "00000000-0000-0000-0000-000000000000"}]}


def hops_request(mesh=None, example=None, edge_length=None, pattern=None):
    """The body Hops posts to /solve (Resthopper.IO.Schema as serialized by Hops): for the
    component /generate_example when `example` is given, else for /generate."""
    first = (("Example", tree("System.String", example)) if example is not None else
             ("Mesh", tree("Rhino.Geometry.Mesh", data=json.dumps(mesh.Encode())) if mesh else {}))
    values = [
        first,
        ("EdgeLength", tree("System.Double", edge_length) if edge_length is not None else {}),
        ("Pattern", tree("System.String", pattern) if pattern is not None else {}),
    ]
    return {
        "absoluteTolerance": 0.001,
        "angleTolerance": 1.0,
        "modelUnits": "Meters",
        "dataVersion": 8,
        "algo": None,
        "filename": None,
        "pointer": "generate_example" if example is not None else "generate",
        "cacheSolve": False,
        "values": [{"ParamName": n, "InnerTree": t} for n, t in values],
    }


@pytest.fixture(scope="module")
def client():
    app, _ = hops.create_app()
    return app.test_client()


def outputs(body):
    """{ParamName: [decoded data, ...]} of a Hops answer."""
    out = {}
    for v in body["values"]:
        (items,) = v["InnerTree"].values()
        out[v["ParamName"]] = [(i["type"], json.loads(i["data"])) for i in items]
    return out


def check_against(out, expected):
    """The Hops outputs equal the direct GridResult `expected`, value for value."""
    nodes = [tuple(float(x) for x in p) for p in expected.nodes]
    assert [t for t, _ in out["Nodes"]] == ["Rhino.Geometry.Point3d"] * len(nodes)
    assert [(d["X"], d["Y"], d["Z"]) for _, d in out["Nodes"]] == nodes
    edges = unique_edges(expected.cells)
    assert len(out["Edges"]) == len(edges)
    for (t, d), (a, b) in zip(out["Edges"], edges):
        assert t == "Rhino.Geometry.Line"
        assert (d["From"]["X"], d["From"]["Y"], d["From"]["Z"]) == nodes[a]
        assert (d["To"]["X"], d["To"]["Y"], d["To"]["Z"]) == nodes[b]
    ((t, mesh_json),) = out["Cells"]
    assert t == "Rhino.Geometry.Mesh"
    mesh = rhino3dm.CommonObject.Decode(mesh_json)
    assert len(mesh.Vertices) == len(nodes) and mesh.Faces.Count == len(expected.cells)
    for i, c in enumerate(expected.cells):
        face = tuple(mesh.Faces[i])
        assert face[: len(c)] == tuple(c) and (len(c) == 4 or face[3] == face[2])
    assert [d for _, d in out["CellQ"]] == [float(q) for q in expected.cell_q]
    assert out["QMean"] == [("System.Double", expected.quality.q_mean)]
    assert out["DeltaMean"] == [("System.Double", expected.quality.delta_mean)]
    ((t, report),) = out["Report"]
    assert t == "System.String" and '"' not in report
    assert report.startswith(f"{len(nodes)} nodes, {len(expected.cells)} cells")
    assert f"pattern {expected.report.pattern}" in report


OUTPUT_SCHEMA = [("Nodes", "Point"), ("Edges", "Line"), ("Cells", "Mesh"), ("CellQ", "Number"),
                 ("QMean", "Number"), ("DeltaMean", "Number"), ("Report", "Text")]


def test_component_descriptions(client):
    # what Hops reads to build its inputs and outputs; every input has AtLeast 1 (Hops makes
    # them all required), and Number/Text inputs carry defaults so Hops always sends them
    r = client.get("/generate")
    assert r.status_code == 200
    d = json.loads(r.data)
    assert d["Uri"] == "/generate"
    assert [(i["Name"], i["ParamType"], i["AtLeast"], i["AtMost"]) for i in d["Inputs"]] == [
        ("Mesh", "Mesh", 1, 1), ("EdgeLength", "Number", 1, 1), ("Pattern", "Text", 1, 1)]
    assert [i.get("Default") for i in d["Inputs"]] == [None, 0.0, ""]
    assert [(o["Name"], o["ParamType"]) for o in d["Outputs"]] == OUTPUT_SCHEMA
    d = json.loads(client.get("/generate_example").data)
    assert d["Uri"] == "/generate_example"
    assert [(i["Name"], i["ParamType"], i.get("Default")) for i in d["Inputs"]] == [
        ("Example", "Text", "patch"), ("EdgeLength", "Number", 0.0), ("Pattern", "Text", "")]
    assert [(o["Name"], o["ParamType"]) for o in d["Outputs"]] == OUTPUT_SCHEMA
    # GET / lists both components
    listed = json.loads(client.get("/").data)
    assert [c["Uri"] for c in listed] == ["/generate", "/generate_example"]


def test_solve_an_example_as_hops_sends_it(client):
    r = client.post("/solve", data=json.dumps(hops_request(example="patch", edge_length=0.0,
                                                           pattern="m4")))
    assert r.status_code == 200, r.data
    out = outputs(json.loads(r.data))
    with sg.Surface.example("patch") as s:
        expected = sg.generate(s, edge_length=sg.example_info("patch").default_edge_length,
                               pattern="m4")
    check_against(out, expected)
    assert expected.quality.q_mean > 0.9  # a real grid, not an empty one


def test_solve_a_mesh(client):
    # a rhino3dm mesh of the waist example, as Grasshopper would pass a Mesh parameter
    with sg.Surface.example("waist") as s:
        positions, triangles = s.positions, s.triangles
        mesh = rhino3dm.Mesh()
        for p in positions:
            mesh.Vertices.Add(*(float(x) for x in p))
        for t in triangles:
            mesh.Faces.AddFace(*(int(i) for i in t))
        edge = 2.0 * sg.example_info("waist").default_edge_length
        body = hops_request(mesh=mesh, edge_length=edge, pattern="m1")
    r = client.post("/solve", data=json.dumps(body))
    assert r.status_code == 200, r.data
    # a rhino3dm (and a Rhino) mesh keeps single-precision vertices: the server grids those
    single = [struct.unpack("<3f", struct.pack("<3f", *(float(x) for x in p))) for p in positions]
    v = mesh.Vertices
    assert [(v[i].X, v[i].Y, v[i].Z) for i in range(len(v))] == single
    with sg.Surface.from_mesh(single, triangles) as s:
        expected = sg.generate(s, edge_length=edge, pattern="m1")
    check_against(outputs(json.loads(r.data)), expected)
    assert expected.report.pattern == "m1"


def test_a_ring_with_empty_options(client):
    # Example given, the options as empty trees (a client that sends no data): the defaults
    r = client.post("/solve", data=json.dumps(hops_request(example="sunvalley")))
    assert r.status_code == 200, r.data
    with sg.Surface.example("sunvalley") as s:
        expected = sg.generate(s, edge_length=sg.example_info("sunvalley").default_edge_length)
    out = outputs(json.loads(r.data))
    check_against(out, expected)
    assert "topology ring" in out["Report"][0][1]


def test_library_error_is_the_components_error(client):
    r = client.post("/solve", data=json.dumps(hops_request(example="patch", pattern="m9")))
    assert r.status_code != 200
    errors = json.loads(r.data)["errors"]
    assert errors and "m9" in errors[0]
    r = client.post("/solve", data=json.dumps(hops_request(example="no-such-example")))
    assert r.status_code != 200 and "no-such-example" in json.loads(r.data)["errors"][0]
    r = client.post("/solve", data=json.dumps(hops_request(example="patch", edge_length=-1.0)))
    assert r.status_code != 200 and "SG_INVALID_ARGUMENT" in json.loads(r.data)["errors"][0]
    # /generate with an empty Mesh tree says what to do
    r = client.post("/solve", data=json.dumps(hops_request(edge_length=2.0)))
    assert r.status_code != 200 and "generate_example" in json.loads(r.data)["errors"][0]


def test_a_bad_mesh_is_the_components_error(client):
    # a closed mesh (a tetrahedron) is not a patch or a ring: InvalidGeometry's message
    mesh = rhino3dm.Mesh()
    for p in [(0, 0, 0), (1, 0, 0), (0, 1, 0), (0, 0, 1)]:
        mesh.Vertices.Add(*p)
    for f in [(0, 2, 1), (0, 1, 3), (1, 2, 3), (0, 3, 2)]:
        mesh.Faces.AddFace(*f)
    r = client.post("/solve", data=json.dumps(hops_request(mesh=mesh, edge_length=0.5)))
    assert r.status_code != 200
    assert "SG_INVALID_GEOMETRY" in json.loads(r.data)["errors"][0]


def test_over_http_on_localhost():
    # the same requests through a real HTTP server on 127.0.0.1 (what a remote Hops sees)
    from werkzeug.serving import make_server

    app, _ = hops.create_app()
    server = make_server("127.0.0.1", 0, app, threaded=True)
    thread = threading.Thread(target=server.serve_forever, daemon=True)
    thread.start()
    base = f"http://127.0.0.1:{server.port}"
    try:
        with urllib.request.urlopen(base + "/generate_example", timeout=30) as r:
            assert "json" in r.headers["Content-Type"]
            assert json.loads(r.read())["Name"] == "SpringGridExample"
        bodies = [hops_request(example="patch", edge_length=e, pattern="m4")
                  for e in (2.0, 3.0)]
        answers = []
        for body in bodies:  # a small sweep of design options, one request each
            req = urllib.request.Request(base + "/solve", data=json.dumps(body).encode(),
                                         headers={"Content-Type": "application/json"})
            with urllib.request.urlopen(req, timeout=60) as r:
                answers.append(outputs(json.loads(r.read())))
    finally:
        server.shutdown()
        thread.join(timeout=10)
    for e, out in zip((2.0, 3.0), answers):
        with sg.Surface.example("patch") as s:
            check_against(out, sg.generate(s, edge_length=e, pattern="m4"))
    assert len(answers[0]["Nodes"]) > len(answers[1]["Nodes"])  # shorter edges, more nodes
    assert not math.isnan(answers[0]["QMean"][0][1])


def test_main_help(capsys):
    with pytest.raises(SystemExit) as e:
        hops.main(["--help"])
    assert e.value.code == 0
    assert "/generate" in capsys.readouterr().out


def test_sweep_example_matches_direct_calls(capsys):
    # examples/hops_sweep.py: a Hops-style parallel sweep of edge lengths x patterns
    import runpy

    path = os.path.join(os.path.dirname(__file__), "..", "examples", "hops_sweep.py")
    mod = runpy.run_path(path, run_name="example")
    rows = mod["main"](["--edge-lengths", "2,3", "--patterns", "m1,m4", "--workers", "2"])
    assert "4 options in" in capsys.readouterr().out
    assert sorted((e, p) for e, p, *_ in rows) == [(2.0, "m1"), (2.0, "m4"), (3.0, "m1"),
                                                   (3.0, "m4")]
    assert [r[3] for r in rows] == sorted((r[3] for r in rows), reverse=True)
    for e, pattern, nodes, q, d in rows:
        with sg.Surface.example("patch") as s:
            r = sg.generate(s, edge_length=e, pattern=pattern)
        assert (nodes, q, d) == (len(r.nodes), r.quality.q_mean, r.quality.delta_mean)


def test_command_line_server_in_processes(tmp_path):
    # `python -m springgrid.hops --processes 2` on a free port of 127.0.0.1, two requests at
    # once, then the server is stopped (by its own pid)
    import socket
    import subprocess
    import sys
    import time
    from concurrent.futures import ThreadPoolExecutor

    if sys.platform == "win32":
        pytest.skip("werkzeug forks for --processes")
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        port = s.getsockname()[1]
    base = f"http://127.0.0.1:{port}"
    log = open(tmp_path / "server.log", "w")
    server = subprocess.Popen(
        [sys.executable, "-m", "springgrid.hops", "--port", str(port), "--processes", "2"],
        stdout=log, stderr=subprocess.STDOUT)
    try:
        deadline = time.monotonic() + 60
        while True:
            try:
                with urllib.request.urlopen(base + "/generate_example", timeout=5) as r:
                    assert json.loads(r.read())["Uri"] == "/generate_example"
                break
            except (urllib.error.URLError, ConnectionError):
                assert server.poll() is None, (tmp_path / "server.log").read_text()
                assert time.monotonic() < deadline, "the server did not start in 60 s"
                time.sleep(0.2)

        def post(pattern):
            body = json.dumps(hops_request(example="patch", edge_length=2.5, pattern=pattern))
            req = urllib.request.Request(base + "/solve", data=body.encode(),
                                         headers={"Content-Type": "application/json"})
            with urllib.request.urlopen(req, timeout=120) as r:
                return outputs(json.loads(r.read()))

        with ThreadPoolExecutor(2) as pool:
            answers = list(pool.map(post, ["m1", "m4"]))
    finally:
        server.terminate()
        server.wait(timeout=30)
        log.close()
    for pattern, out in zip(["m1", "m4"], answers):
        with sg.Surface.example("patch") as s:
            check_against(out, sg.generate(s, edge_length=2.5, pattern=pattern))
