#!/usr/bin/env python3
"""One set of defaults: every built-in example gives the same grid from the command line and
from each binding of the C ABI, bit for bit.

Each binding's test writes one line per example (what `sg_example_count()` numbers):

    name node_count cell_count fnv1a64

where the hash is FNV-1a 64 taken a word at a time (h = (h ^ w) * 0x100000001b3 mod 2^64,
from h = 0xcbf29ce484222325) over the grid's node coordinates (x y z per node, each word the
IEEE-754 binary64 bits) followed by its cells (4 node indices per cell, a triangle padded with
0xFFFFFFFF), as `sg_grid_result_nodes` and `sg_grid_result_cells` give them. This script runs `springgrid generate --example NAME`
(no other option: the example's own defaults) for each example named, hashes the nodes and
faces of its grid.json the same way (serde_json writes each f64 so it reads back to the same
bits) and compares.

A name `NAME+FLAG` (e.g. `sunvalley+uniform`) is the example's own defaults with one switch
on: `springgrid generate --example NAME --FLAG` on the command line, the binding's option of
that name (`uniform`) in the dumps. VARIANTS lists those each binding writes after the
examples.

Usage: example_grids.py check DUMP... [--cli PATH]   (default PATH: target/release/springgrid)
       example_grids.py cli OUT                       (write the command line's own dump)
"""

from __future__ import annotations

import argparse
import json
import os
import struct
import subprocess
import sys
import tempfile

NO_NODE = 0xFFFFFFFF
ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))


def fnv1a_words(words, h: int = 0xCBF29CE484222325) -> int:
    for w in words:
        h = ((h ^ w) * 0x100000001B3) & 0xFFFFFFFFFFFFFFFF
    return h


def grid_hash(nodes, cells) -> str:
    """The dump line's hash of `nodes` ((x, y, z) floats) and `cells` (3 or 4 indices)."""
    flat = [c for p in nodes for c in p]
    bits = struct.unpack(f"<{len(flat)}Q", struct.pack(f"<{len(flat)}d", *flat))
    padded = [int(i) for c in cells for i in (list(c) + [NO_NODE] * (4 - len(c)))]
    return f"{fnv1a_words(padded, fnv1a_words(bits)):016x}"


def dump_line(name, nodes, cells) -> str:
    return f"{name} {len(nodes)} {len(cells)} {grid_hash(nodes, cells)}"


def read_dump(path):
    out = {}
    with open(path) as f:
        for line in f:
            if line.strip():
                name, rest = line.split(maxsplit=1)
                if name in out:
                    raise SystemExit(f"{path}: example {name} twice")
                out[name] = rest.strip()
    if not out:
        raise SystemExit(f"{path}: no example")
    return out


#: The `NAME+FLAG` lines every binding's dump has after the examples' own.
VARIANTS = ["sunvalley+uniform"]


def cli_line(cli, name, tmp):
    folder = os.path.join(tmp, name)
    example, *flags = name.split("+")
    subprocess.run([cli, "generate", "--quiet", "--example", example, "--out", folder]
                   + [f"--{f}" for f in flags], check=True, stdout=subprocess.DEVNULL)
    with open(os.path.join(folder, "grid.json")) as f:
        g = json.load(f)
    return dump_line(name, g["nodes"], g["faces"]).split(maxsplit=1)[1]


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    sub = ap.add_subparsers(dest="cmd", required=True)
    c = sub.add_parser("check", help="compare binding dumps with the command line")
    c.add_argument("dumps", nargs="+")
    c.add_argument("--cli", default=os.path.join(ROOT, "target", "release", "springgrid"))
    w = sub.add_parser("cli", help="write the command line's dump for the examples of a dump")
    w.add_argument("names_from")
    w.add_argument("out")
    w.add_argument("--cli", default=os.path.join(ROOT, "target", "release", "springgrid"))
    a = ap.parse_args(argv)

    if a.cmd == "cli":
        names = list(read_dump(a.names_from))
        with tempfile.TemporaryDirectory() as tmp, open(a.out, "w") as f:
            for n in names:
                f.write(f"{n} {cli_line(a.cli, n, tmp)}\n")
        return 0

    dumps = {p: read_dump(p) for p in a.dumps}
    names = list(next(iter(dumps.values())))
    bad = []
    for p, d in dumps.items():
        if list(d) != names:
            bad.append(f"{p}: examples {list(d)}, not {names}")
    bad += [f"no {v} line: each binding's dump ends with VARIANTS" for v in VARIANTS if v not in names]
    with tempfile.TemporaryDirectory() as tmp:
        for n in names:
            want = cli_line(a.cli, n, tmp)
            for p, d in dumps.items():
                if d.get(n) != want:
                    bad.append(f"{n}: {os.path.basename(p)} gives {d.get(n)}, the command line {want}")
    if bad:
        print("\n".join(bad), file=sys.stderr)
        return 1
    variants = [n for n in names if "+" in n]
    print(f"{len(names) - len(variants)} examples and {len(variants)} variant"
          f"{'' if len(variants) == 1 else 's'} ({', '.join(variants)}), the same grid bit for bit "
          f"from the command line and "
          f"{', '.join(os.path.basename(p) for p in dumps)}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
