#!/usr/bin/env python3
"""Planar quads (issue 15, `--planar`) by each planarity solver, as a Markdown table.

    python3 scripts/planar_table.py [OUT_DIR]

Builds the release `springgrid` binary, then runs M1 at default settings plus `--planar`
(tolerance 0.1 %) with `--planar-solver projection`, `sliding` and `auto` (the default) on every
built-in quad example (three-sided's M1 is three patches, included too) and on the two held-out
surfaces of `held_out_surfaces.py` (at a 2 m edge), and prints, from each grid.json: planarity
before and after (mean / max), the largest node distance from the surface, mean and min q, mean
delta, steps, the solver whose grid was kept, whether the regularity guard stopped it, the wall
time of the whole run and the warning count. The grids and their pictures stay in OUT_DIR
(default out/planar)."""
import json
import subprocess
import sys
import time
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))
from held_out_surfaces import table_setup  # noqa: E402

root = Path(__file__).resolve().parent.parent
out = Path(sys.argv[1] if len(sys.argv) > 1 else root / "out" / "planar")
out.mkdir(parents=True, exist_ok=True)
exe, inputs = table_setup(root, out)

print("| surface (M1) | solver asked | planarity before (mean / max) | after (mean / max) "
      "| off surface | mean q | min q | mean δ (°) | steps | kept | s | warnings |")
print("|---|---|---:|---:|---:|---:|---:|---:|---:|---|---:|---:|")
for name, source in inputs:
    for solver in ["projection", "sliding", "auto"]:
        d = out / f"{name.split()[0]}-{solver}"
        t0 = time.perf_counter()
        r = subprocess.run([exe, "-q", "generate", *source, "--pattern", "m1", "--planar",
                            "--planar-solver", solver, "--out", str(d)],
                           capture_output=True, text=True)
        seconds = time.perf_counter() - t0
        if r.returncode != 0:
            print(f"| {name} | {solver} | failed: {r.stderr.strip()[:80]} |||||||||")
            continue
        g = json.loads((d / "grid.json").read_text())
        p, q = g["planarity"], g["quality"]
        kept = p["solver"] + (" (guard)" if p["guarded"] else "")
        print(f"| {name} | {solver} | {100 * p['before_mean']:.3f} % / {100 * p['before_max']:.3f} % "
              f"| {100 * p['mean']:.3f} % / {100 * p['max']:.3f} % "
              f"| {100 * p['max_surface_distance']:.1f} cm | {q['q_mean']:.4f} | {q['q_min']:.3f} "
              f"| {q['delta_mean']:.2f} | {p['iterations']} | {kept} | {seconds:.1f} "
              f"| {len(g['warnings'])} |")
