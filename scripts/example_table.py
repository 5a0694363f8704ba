#!/usr/bin/env python3
"""Every pattern on every built-in example with default settings, as a Markdown table.

Runs the release `springgrid` binary (build it first: cargo build --release -p springgrid-cli)
and reads each grid.json. Usage: python3 scripts/example_table.py [--schedule] [path/to/springgrid]
With --schedule, the member and node schedule of each grid instead of its quality (M4 on every
example, and M1 where the quads' planarity is of interest).
"""
import json
import subprocess
import sys
import tempfile
from pathlib import Path

root = Path(__file__).resolve().parent.parent
args = [a for a in sys.argv[1:] if a != "--schedule"]
schedule = "--schedule" in sys.argv[1:]
binary = args[0] if args else str(root / "target/release/springgrid")
examples = [
    "patch", "waist", "saddle", "taper", "sunvalley", "patch-hole", "patch-outline",
    "sunvalley-trimmed", "seven-sided", "three-sided",
]


def run(tmp, e, p):
    """grid.json of `springgrid generate --example e --pattern p`, or the error's last line."""
    out = Path(tmp) / f"{e}-{p}"
    r = subprocess.run(
        [binary, "generate", "--example", e, "--pattern", p, "--quiet", "--out", str(out)],
        capture_output=True, text=True)
    if r.returncode != 0:
        return None, r.stderr.strip().splitlines()[-1]
    return json.loads((out / "grid.json").read_text()), None


def schedule_table():
    print("| example | pattern | nodes | members | length min / mean / max | cv | distinct @ 1 mm "
          "| @ 5 mm | min angle (°) | quad planarity mean / max |")
    print("|---|---|---:|---:|---|---:|---:|---:|---:|---|")
    with tempfile.TemporaryDirectory() as tmp:
        for e in examples:
            for p in ["m4", "m1"]:
                j, err = run(tmp, e, p)
                if j is None:
                    print(f"| {e} | {p} | failed: {err} |")
                    continue
                s = j["schedule"]
                ln = s["length"]
                d = {x["tolerance"]: x["distinct"] for x in s["distinct_lengths"]}
                pl = s.get("planarity") or {}
                plan = (f"{100 * pl['mean']:.2f} % / {100 * pl['max']:.2f} %"
                        if pl.get("count") else "-")
                print(f"| {e} | {p.upper()} | {len(j['nodes'])} | {s['member_count']} "
                      f"| {ln['min']:.3f} / {ln['mean']:.3f} / {ln['max']:.3f} | {ln['cv']:.3f} "
                      f"| {d.get(0.001, '-')} | {d.get(0.005, '-')} | {s['angle']['min']:.1f} "
                      f"| {plan} |")


if schedule:
    schedule_table()
    sys.exit(0)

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
