#!/usr/bin/env python3
"""Every pattern on every built-in example with default settings, as a Markdown table.

Runs the release `springgrid` binary (build it first: cargo build --release -p springgrid-cli)
and reads each grid.json. Usage: python3 scripts/example_table.py [path/to/springgrid]
"""
import json
import subprocess
import sys
import tempfile
from pathlib import Path

root = Path(__file__).resolve().parent.parent
binary = sys.argv[1] if len(sys.argv) > 1 else str(root / "target/release/springgrid")
examples = [
    "patch", "waist", "saddle", "taper", "sunvalley", "patch-hole", "patch-outline",
    "sunvalley-trimmed", "seven-sided", "three-sided",
]
print("| example | pattern | nodes | mean q | min q | mean δ (°) | singular | mean l / requested | graded | warnings |")
print("|---|---|---:|---:|---:|---:|---:|---:|---|---|")
with tempfile.TemporaryDirectory() as tmp:
    for e in examples:
        for p in ["m1", "m2", "m3", "m4"]:
            out = Path(tmp) / f"{e}-{p}"
            run = subprocess.run(
                [binary, "generate", "--example", e, "--pattern", p, "--quiet", "--out", str(out)],
                capture_output=True, text=True)
            if run.returncode != 0:
                print(f"| {e} | {p} | failed: {run.stderr.strip().splitlines()[-1]} |")
                continue
            j = json.loads((out / "grid.json").read_text())
            q = j["quality"]
            s = j["settings"]
            req = s["requested"]["size"].get("EdgeLength")
            ratio = f"{q['edge_length_mean'] / req:.3f}" if req else "-"
            graded = "yes" if s.get("resolved", {}).get("size_control", s.get("size_control")) else "no"
            warns = ", ".join(w["kind"] for w in j.get("warnings", [])
                              if w["kind"] != "step-limit") or "-"
            print(f"| {e} | {p.upper()} | {len(j['nodes'])} | {q['q_mean']:.4f} | {q['q_min']:.3f} "
                  f"| {q['delta_mean']:.2f} | {q['singular_vertices']} | {ratio} | {graded} | {warns} |")
