"""The installed wheel's check, run by tests/run.sh (not a pytest module).

run.sh feeds this file on stdin (`python - MODE CHECKOUT`) from a temporary directory, so
nothing of the checkout is on sys.path:

- MODE "wheel": the interpreter of a fresh venv where only the built wheel is installed, with
  SPRINGGRID_LIB and LD_LIBRARY_PATH unset. It checks that springgrid comes from that venv,
  not from CHECKOUT, and that the library it loaded is the one packaged next to the module.
- MODE "source": the package of the checkout (PYTHONPATH) on target/release's library
  (SPRINGGRID_LIB), the reference.

Either way it generates a grid on built-in examples (a patch and the Sun Valley ring, at their
default edge length), checks each grid's consistency, and prints one JSON line with the
counts, the quality and a SHA-256 of the node coordinates and cells: run.sh requires the
two modes to print the same line, i.e. the wheel's library gives the same grid bit for bit.
"""

import hashlib
import json
import os
import struct
import sys

import springgrid as sg

mode, checkout = sys.argv[1], os.path.realpath(sys.argv[2])
package_dir = os.path.dirname(os.path.realpath(sg.__file__))
library = os.path.realpath(sg.library_path())
if mode == "wheel":
    for var in ("SPRINGGRID_LIB", "LD_LIBRARY_PATH", "DYLD_LIBRARY_PATH"):
        assert var not in os.environ, f"{var} is set: the wheel must work without it"
    assert not package_dir.startswith(checkout + os.sep), f"springgrid imported from {package_dir}"
    assert os.path.realpath(sys.prefix) in package_dir, (package_dir, sys.prefix)
    assert os.path.dirname(library) == package_dir, f"loaded {library}, not the packaged one"
else:
    assert mode == "source", mode
    assert os.path.realpath(os.environ["SPRINGGRID_LIB"]) == library, library

out = {"abi": sg.abi_version(), "version": sg.library_version()}
for name in ("patch", "sunvalley"):
    edge = sg.example_info(name).default_edge_length
    with sg.Surface.example(name) as surface:
        r = sg.generate(surface, edge_length=edge)
    n = len(r.nodes)
    assert n > 0 and len(r.cells) > 0, name
    assert all(len(c) in (3, 4) and all(0 <= i < n for i in c) for c in r.cells), name
    assert r.quality.node_count == n and r.quality.cell_count == len(r.cells), name
    assert 0 < r.quality.q_mean <= 1, (name, r.quality.q_mean)
    h = hashlib.sha256()
    for p in r.nodes:
        h.update(struct.pack("<3d", *(float(x) for x in p)))
    for c in r.cells:
        h.update(struct.pack(f"<{len(c)}I", *(int(i) for i in c)))
    out[name] = {
        "nodes": n,
        "cells": len(r.cells),
        "topology": r.report.topology,
        "q_mean": r.quality.q_mean.hex(),
        "delta_mean": r.quality.delta_mean.hex(),
        "sha256": h.hexdigest(),
    }
print(json.dumps(out, sort_keys=True))
