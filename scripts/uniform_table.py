#!/usr/bin/env python3
"""Uniform member lengths (issue 15, `--uniform`) against the default grid, as a Markdown table.

    python3 scripts/uniform_table.py [OUT_DIR]

Builds the release `springgrid` binary, then runs M1 and M4 with and without `--uniform` at
default settings on every built-in example and on the two held-out surfaces of
`held_out_surfaces.py` (at a 2 m edge), and prints, from each grid.json: nodes, mean and min q,
mean delta, singular (irregular interior) vertices, the member-length coefficient of variation,
relaxation steps, the cone the uniform lattice took and the warning count. The grids and their
pictures stay in OUT_DIR (default out/uniform)."""
import json
import subprocess
import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))
from held_out_surfaces import table_setup  # noqa: E402

root = Path(__file__).resolve().parent.parent
out = Path(sys.argv[1] if len(sys.argv) > 1 else root / "out" / "uniform")
out.mkdir(parents=True, exist_ok=True)
exe, inputs = table_setup(root, out)

print("| surface | pattern | grid | nodes | mean q | min q | mean δ (°) | singular | cv of lengths "
      "| steps | cone | warnings |")
print("|---|---|---|---:|---:|---:|---:|---:|---:|---:|---|---:|")
for name, source in inputs:
    for p in ["m1", "m4"]:
        for uniform in [False, True]:
            d = out / f"{name.split()[0]}-{p}{'-uniform' if uniform else ''}"
            cmd = [exe, "generate", *source, "--pattern", p, "--quiet", "--out", str(d)]
            r = subprocess.run(cmd + (["--uniform"] if uniform else []), capture_output=True,
                               text=True)
            label = "uniform" if uniform else "default"
            if r.returncode != 0:
                print(f"| {name} | {p.upper()} | {label} | failed: "
                      f"{r.stderr.strip().splitlines()[-1]} |")
                continue
            j = json.loads((d / "grid.json").read_text())
            q, s = j["quality"], j["schedule"]
            cone = (j["settings"].get("resolved") or {}).get("uniform")
            cone = "-" if not cone else (f"{cone['turn']:+d} units (β {cone['beta']:.3f})"
                                         if cone["turn"] else "flat")
            steps = j["relaxation"]["iterations"]
            conv = "" if j["relaxation"]["converged"] else " (not converged)"
            print(f"| {name} | {p.upper()} | {label} | {q['nodes']} | {q['q_mean']:.4f} "
                  f"| {q['q_min']:.3f} | {q['delta_mean']:.2f} | {q['singular_vertices']} "
                  f"| {s['length']['cv']:.3f} | {steps}{conv} | {cone} | {len(j['warnings'])} |")
