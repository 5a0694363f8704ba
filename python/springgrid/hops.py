"""A Hops endpoint: Grasshopper's Hops component (or Rhino.Compute) calls `generate` over HTTP.

    pip install 'springgrid[hops]'           # ghhops-server, rhino3dm, flask
    python -m springgrid.hops --port 5000    # then, in Grasshopper: a Hops component with
                                             # path http://127.0.0.1:5000/generate
    python -m springgrid.hops --processes 4  # 4 requests at once (a parallel sweep)

Two components, the same outputs:
- `/generate`: a Mesh (one or two boundary loops; quads are split), an EdgeLength (0: the
  library's default counts n = m) and a Pattern ("m1".."m4"; empty: the library's default);
- `/generate_example`: the same with the name of a built-in Example instead of the mesh
  (EdgeLength 0: the example's own default edge length).
(Two, not one with an optional mesh: Hops makes every input it creates required, so
Grasshopper would not solve a component whose Mesh input is left empty.)
Outputs: the nodes (points), the grid edges (lines), the cells (one mesh of triangles and
quads), q per cell, the mean q and delta, and a one-line report. A library error
(`InvalidGeometry`, `InvalidArgument`, ...) comes back as the Hops component's error message.

The server is McNeel's ghhops-server on Flask: GET /generate describes the component, POST
/solve (what Hops sends, the Resthopper schema with `"pointer": "generate"`) or POST /generate
solves it. `--host 0.0.0.0` serves other machines (there is no authentication: keep it on a
trusted network, or behind Rhino.Compute's own front end). A mesh from Grasshopper arrives
with single-precision vertices (as Rhino keeps them unless double precision is on); the grid
is generated on those.
"""

from __future__ import annotations

import argparse

try:
    import ghhops_server as hs
    from flask import Flask
except ImportError as e:  # pragma: no cover - depends on the environment
    raise ImportError(
        "springgrid.hops needs ghhops-server and flask: pip install 'springgrid[hops]'"
    ) from e

from . import _lib
from .pipeline import generate as _generate
from .rhino import grid_mesh, surface_from_mesh, unique_edges
from .surface import Surface, example_info

#: The components' URIs (the Hops paths are http://HOST:PORT/generate and .../generate_example).
URI = "/generate"
EXAMPLE_URI = "/generate_example"


class _Optional:
    """A Hops input whose tree may arrive empty (a client that sends no data for it, which
    ghhops-server's own parameters cannot read; Hops itself always sends data, its inputs
    being required with defaults): then it is `missing`. Also skips their pprint of the data."""

    missing = None

    def from_input(self, input_data):
        tree = input_data.get("InnerTree") or {}
        branch = tree.get("{0}") or tree.get("0") or []
        if not branch:
            return self.missing
        items = [self._coerce_value(i["type"], i["data"]) for i in branch]
        return items[0] if self.access == hs.HopsParamAccess.ITEM else items


class _MeshIn(_Optional, hs.HopsMesh):
    pass


class _TextIn(_Optional, hs.HopsString):
    missing = ""


class _NumberIn(_Optional, hs.HopsNumber):
    missing = 0.0


def _options():
    return [
        _NumberIn("EdgeLength", "L", "Target mean edge length, model units (0: the default: "
                  "the example's own, or the library's counts for a mesh)", optional=True),
        _TextIn("Pattern", "P", "Connection pattern m1, m2, m3 or m4 (empty: the library's "
                "default)", optional=True),
    ]


def mesh_inputs():
    """The inputs of /generate: Mesh, EdgeLength, Pattern."""
    return [_MeshIn("Mesh", "M", "The surface: a mesh with one boundary loop (a patch) or "
                    "two (a ring)")] + _options()


def example_inputs():
    """The inputs of /generate_example: Example, EdgeLength, Pattern."""
    return [_TextIn("Example", "E", "A built-in example: " + ", ".join(_lib.EXAMPLES),
                    optional=True)] + _options()


OUTPUTS = [
    hs.HopsPoint("Nodes", "N", "The grid nodes", hs.HopsParamAccess.LIST),
    hs.HopsLine("Edges", "E", "Every grid edge once", hs.HopsParamAccess.LIST),
    hs.HopsMesh("Cells", "C", "The cells as one mesh of triangles and quads"),
    hs.HopsNumber("CellQ", "Q", "The quality index q per cell (paper Eqs. 23-24)",
                  hs.HopsParamAccess.LIST),
    hs.HopsNumber("QMean", "q", "Mean q (1: every cell regular)"),
    hs.HopsNumber("DeltaMean", "d", "Mean fluency index delta, degrees (Eqs. 25-27)"),
    hs.HopsString("Report", "R", "Counts, topology, relaxation and warnings"),
]


def solve(mesh=None, example="", edge_length=0.0, pattern=""):
    """The components' body: the GridResult of `springgrid.generate` on `mesh` (a
    rhino3dm.Mesh) or, when it is None, on the built-in `example`."""
    kwargs = {}
    if pattern:
        kwargs["pattern"] = pattern
    if mesh is not None:
        surface = surface_from_mesh(mesh)
    else:
        name = example or "patch"
        surface = Surface.example(name)
        if not edge_length:
            edge_length = example_info(name).default_edge_length
    if edge_length:  # 0: the default; a negative length is the library's InvalidArgument
        kwargs["edge_length"] = float(edge_length)
    with surface:
        return _generate(surface, **kwargs)


def _line(a, b):
    # rhino3dm.Line has no Encode(); Hops reads a Rhino.Geometry.Line as {"From": .., "To": ..}
    return {"From": {"X": a[0], "Y": a[1], "Z": a[2]}, "To": {"X": b[0], "Y": b[1], "Z": b[2]}}


def outputs(result):
    """The Hops outputs (in OUTPUTS' order) of a GridResult."""
    import rhino3dm

    nodes = [tuple(float(x) for x in p) for p in result.nodes]
    q = result.quality
    r = result.report
    # one line without double quotes: Hops shows a System.String output with its JSON
    # escapes, so a JSON document would arrive full of backslashes
    report = "; ".join([
        f"{q.node_count} nodes, {q.cell_count} cells ({q.quad_count} quads, "
        f"{q.triangle_count} triangles)",
        f"topology {r.topology}, pattern {r.pattern}",
        f"q mean {_fmt(q.q_mean)} min {_fmt(q.q_min)}",
        f"delta mean {_fmt(q.delta_mean)} max {_fmt(q.delta_max)} deg",
        f"edge length mean {_fmt(q.edge_length_mean)}",
        f"relaxation {r.iterations} iterations, {'converged' if r.converged else 'NOT converged'}",
    ] + [f"warning {w.kind}: {w.message}".replace('"', "'") for w in result.warnings])
    return (
        [rhino3dm.Point3d(*p) for p in nodes],
        [_line(nodes[a], nodes[b]) for a, b in unique_edges(result.cells)],
        grid_mesh(nodes, result.cells),
        [float(v) for v in result.cell_q],
        float("nan") if q.q_mean is None else q.q_mean,
        float("nan") if q.delta_mean is None else q.delta_mean,
        report,
    )


def _fmt(v):
    return "none" if v is None else f"{v:.6g}"


def create_app():
    """A Flask app serving both components through ghhops-server; returns (app, hops)."""
    app = Flask(__name__)
    hops = hs.Hops(app)
    common = dict(category="SpringGrid", subcategory="Hops", outputs=OUTPUTS)

    # the functions' defaults become the Hops inputs' defaults (ghhops-server reads them)
    @hops.component(URI, name="SpringGrid", nickname="SpringGrid",
                    description="Regular, fluent grid on a surface mesh (springgrid.generate)",
                    inputs=mesh_inputs(), **common)
    def generate(mesh, edge_length=0.0, pattern=""):
        if mesh is None:
            raise ValueError("Mesh is empty: connect a mesh, or use " + EXAMPLE_URI)
        return _answer(solve(mesh, "", edge_length, pattern))

    @hops.component(EXAMPLE_URI, name="SpringGridExample", nickname="SpringGridEx",
                    description="Regular, fluent grid on a built-in example surface "
                    "(springgrid.generate)", inputs=example_inputs(), **common)
    def generate_example(example="patch", edge_length=0.0, pattern=""):
        return _answer(solve(None, example, edge_length, pattern))

    return app, hops


def _answer(result):
    try:
        return outputs(result)
    finally:
        result.close()


def main(argv=None):
    p = argparse.ArgumentParser(
        prog="python -m springgrid.hops",
        description="Serve springgrid.generate to Grasshopper's Hops component "
        "(paths http://HOST:PORT/generate and http://HOST:PORT/generate_example)",
    )
    p.add_argument("--host", default="127.0.0.1",
                   help="address to listen on (0.0.0.0: every interface; default %(default)s)")
    p.add_argument("--port", type=int, default=5000, help="default %(default)s")
    p.add_argument("--processes", type=int, default=1,
                   help="serve N requests at once in N forked processes (not on Windows); "
                   "default 1: one process, a thread per request")
    p.add_argument("--debug", action="store_true", help="Flask's debug mode")
    args = p.parse_args(argv)
    if args.processes < 1:
        p.error("--processes must be at least 1")
    app, _ = create_app()
    # threads: the library's handles and last-error text are per call and per thread, and
    # ctypes releases the GIL during the native call, but the progress callback takes it
    # back at every relaxation step; processes share nothing, so a sweep scales with cores
    app.run(host=args.host, port=args.port, debug=args.debug, threaded=args.processes == 1,
            processes=args.processes)


if __name__ == "__main__":
    main()
