"""Sweeping design options through the Hops endpoint, in parallel, as Grasshopper does.

A Hops component with Parallel Computing on sends one /solve request per combination of its
input lists, concurrently; this script does the same from plain Python: edge lengths x
patterns on a built-in example, `--workers` requests at a time, then the options ranked by
mean q. Without --url it starts the endpoint (springgrid.hops) on 127.0.0.1 itself.

    pip install 'springgrid[hops]'
    python examples/hops_sweep.py                         # local server, patch example
    python examples/hops_sweep.py --url http://HOST:5000  # a running `python -m springgrid.hops`
"""

import argparse
import itertools
import json
import threading
import time
import urllib.request
from concurrent.futures import ThreadPoolExecutor


def request(example, edge_length, pattern):
    """The /solve body Hops sends to the component /generate_example for these inputs."""
    def item(type_name, value):
        return {"{0}": [{"type": type_name, "data": json.dumps(value)}]}

    return {
        "pointer": "generate_example",
        "values": [
            {"ParamName": "Example", "InnerTree": item("System.String", example)},
            {"ParamName": "EdgeLength", "InnerTree": item("System.Double", edge_length)},
            {"ParamName": "Pattern", "InnerTree": item("System.String", pattern)},
        ],
    }


def solve(url, example, edge_length, pattern):
    """One option: (edge_length, pattern, node count, mean q, mean delta)."""
    body = json.dumps(request(example, edge_length, pattern)).encode()
    req = urllib.request.Request(url.rstrip("/") + "/solve", data=body,
                                 headers={"Content-Type": "application/json"})
    with urllib.request.urlopen(req, timeout=300) as r:
        out = {v["ParamName"]: v["InnerTree"] for v in json.loads(r.read())["values"]}
    first = lambda name: json.loads(next(iter(out[name].values()))[0]["data"])  # noqa: E731
    nodes = len(next(iter(out["Nodes"].values())))
    return edge_length, pattern, nodes, first("QMean"), first("DeltaMean")


def sweep(url, example="patch", edge_lengths=(1.5, 2.0, 2.5, 3.0), patterns=("m1", "m4"),
          workers=4):
    """Every (edge length, pattern) option solved, `workers` at a time, best mean q first."""
    options = list(itertools.product(edge_lengths, patterns))
    with ThreadPoolExecutor(max_workers=workers) as pool:
        rows = list(pool.map(lambda o: solve(url, example, *o), options))
    return sorted(rows, key=lambda r: -r[3])


def local_server():
    """springgrid.hops on a free port of 127.0.0.1, in a thread; returns (url, stop)."""
    from werkzeug.serving import make_server

    from springgrid import hops

    app, _ = hops.create_app()
    server = make_server("127.0.0.1", 0, app, threaded=True)
    thread = threading.Thread(target=server.serve_forever, daemon=True)
    thread.start()

    def stop():
        server.shutdown()
        thread.join(timeout=10)

    return f"http://127.0.0.1:{server.port}", stop


def main(argv=None):
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--url", help="a running endpoint (default: start one on 127.0.0.1)")
    p.add_argument("--example", default="patch")
    p.add_argument("--edge-lengths", default="1.5,2,2.5,3")
    p.add_argument("--patterns", default="m1,m4")
    p.add_argument("--workers", type=int, default=4)
    args = p.parse_args(argv)
    url, stop = (args.url, None) if args.url else local_server()
    try:
        t = time.perf_counter()
        rows = sweep(url, args.example, [float(e) for e in args.edge_lengths.split(",")],
                     args.patterns.split(","), args.workers)
        seconds = time.perf_counter() - t
    finally:
        if stop:
            stop()
    print(f"{'edge':>6} {'pattern':>7} {'nodes':>6} {'q mean':>8} {'delta mean':>10}")
    for e, pattern, nodes, q, d in rows:
        print(f"{e:6.2f} {pattern:>7} {nodes:6d} {q:8.4f} {d:10.3f}")
    print(f"{len(rows)} options in {seconds:.1f} s with {args.workers} parallel requests")
    assert all(0 < r[3] <= 1 for r in rows)
    return rows


if __name__ == "__main__":
    main()
