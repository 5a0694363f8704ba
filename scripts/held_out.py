#!/usr/bin/env python3
"""Held-out surfaces (never used for tuning): every pattern with default settings at a 2 m edge.

    python3 scripts/held_out.py [OUT_DIR]

Writes two OBJ meshes, a twisted arched strip tapering 26 m -> 9 m over 45 m (twist 25 deg) and
a skewed saddle whose waist narrows 1:3.5 off centre, runs `springgrid generate` (release
build) with M1-M4 on each, and prints mean q, min q, mean delta, singular vertices, mean edge
against the request and the warning count from the command's report."""
import re
import subprocess
import sys
from pathlib import Path

root = Path(__file__).resolve().parent.parent
out = Path(sys.argv[1] if len(sys.argv) > 1 else root / "out" / "held-out")
out.mkdir(parents=True, exist_ok=True)
EDGE = 2.0


from held_out_surfaces import SURFACES, write  # noqa: E402


subprocess.run(["cargo", "build", "--release", "--quiet", "-p", "springgrid-cli"], cwd=root,
               check=True)
exe = root / "target" / "release" / "springgrid"
print("| surface | pattern | mean q | min q | mean δ (°) | singular | mean l / requested | warnings |")
print("|---|---|---:|---:|---:|---:|---:|---:|")
for name, f in SURFACES:
    mesh = out / f"{name}.obj"
    write(mesh, f)
    for p in ["m1", "m2", "m3", "m4"]:
        r = subprocess.run([str(exe), "generate", str(mesh), "--pattern", p, "--edge-length",
                            str(EDGE), "--out", str(out / f"{name}-{p}")],
                           capture_output=True, text=True, check=True)
        t = r.stdout + r.stderr

        def num(label):
            m = re.search(label + r"\s+([-\d.]+|NaN|nan)", t)
            return m[1] if m else "?"
        warnings = sum("warning" in line.lower() for line in t.splitlines())
        edge = float(num("mean edge length")) / EDGE
        q_mean, delta = num(r"mean q \(Eq. 23\)"), num(r"mean delta \(deg\)")
        print(f"| {name} | {p.upper()} | {q_mean} | {num('min q')} | {delta} | "
              f"{num('singular vertices')} | {edge:.3f} | {warnings} |")
