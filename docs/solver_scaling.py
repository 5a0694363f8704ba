#!/usr/bin/env python3
"""Iterations and time of each relaxation solver against the node count, as an SVG.

    python3 docs/solver_scaling.py --measure   # runs the solvers example, writes docs/solver-scaling.csv
    python3 docs/solver_scaling.py             # docs/solver-scaling.csv -> docs/images/solver-scaling.svg

--measure runs `cargo run --release -p springgrid-relax --example solvers -- patch EDGE m4
multilevel,verlet 3e-4 SCALE` at the four sizes of the relax bench (about 1k, 4k, 16k and 64k
nodes; one thread, the default tolerance) and keeps its printed figures. The SVG is written by
hand (no plotting library): log-log axes, one line per solver and stage.
"""
import csv
import math
import re
import subprocess
import sys
from pathlib import Path

here = Path(__file__).resolve().parent
CSV = here / "solver-scaling.csv"
SVG = here / "images" / "solver-scaling.svg"
SIZES = [("1.7", "1"), ("0.85", "1"), ("0.42", "2"), ("0.21", "3")]
FIELDS = ["nodes", "solver", "adj_iterations", "adj_s", "rel_iterations", "rel_s", "total_s",
          "q_mean", "q_min"]
LINE = re.compile(
    r"(?P<solver>verlet|multilevel|projective)\s+nodes=\s*(?P<nodes>\d+) adj it=\s*(?P<ai>\d+).*?"
    r"t=(?P<at>[\d.]+)s \| rel it=\s*(?P<ri>\d+).*?t=(?P<rt>[\d.]+)s \| total=(?P<tt>[\d.]+)s "
    r"q=(?P<q>[\d.]+) min=(?P<qmin>[\d.]+)")


def measure():
    rows = []
    for edge, scale in SIZES:
        out = subprocess.run(
            ["cargo", "run", "--quiet", "--release", "-p", "springgrid-relax", "--example",
             "solvers", "--", "patch", edge, "m4", "multilevel,verlet", "3e-4", scale],
            capture_output=True, text=True, check=True, cwd=here.parent).stdout
        for m in LINE.finditer(out):
            rows.append([m["nodes"], m["solver"], m["ai"], m["at"], m["ri"], m["rt"], m["tt"],
                         m["q"], m["qmin"]])
            print(",".join(rows[-1]))
    with CSV.open("w", newline="") as f:
        w = csv.writer(f)
        w.writerow(FIELDS)
        w.writerows(rows)


def panel(x0, y0, w, h, title, ylabel, series, ylog_min, ylog_max):
    """One log-log panel; series: [(label, colour, dash, [(nodes, value)])]."""
    xs = [math.log10(n) for n in (1e3, 1e5)]
    out = [f'<g font-family="sans-serif" font-size="11">',
           f'<rect x="{x0}" y="{y0}" width="{w}" height="{h}" fill="none" stroke="#888"/>',
           f'<text x="{x0 + w / 2}" y="{y0 - 8}" text-anchor="middle" font-size="13">{title}</text>',
           f'<text x="{x0 - 42}" y="{y0 + h / 2}" text-anchor="middle" '
           f'transform="rotate(-90 {x0 - 42} {y0 + h / 2})">{ylabel}</text>',
           f'<text x="{x0 + w / 2}" y="{y0 + h + 32}" text-anchor="middle">grid nodes</text>']

    def px(n):
        return x0 + (math.log10(n) - xs[0]) / (xs[1] - xs[0]) * w

    def py(v):
        return y0 + h - (math.log10(v) - ylog_min) / (ylog_max - ylog_min) * h

    for e in range(3, 6):
        for k in (1, 2, 5):
            n = k * 10 ** e
            if n > 1e5:
                continue
            out.append(f'<line x1="{px(n):.1f}" y1="{y0}" x2="{px(n):.1f}" y2="{y0 + h}" '
                       f'stroke="#eee"/>')
            out.append(f'<text x="{px(n):.1f}" y="{y0 + h + 14}" text-anchor="middle">'
                       f'{n // 1000}k</text>')
    for e in range(math.floor(ylog_min), math.ceil(ylog_max) + 1):
        for k in (1, 2, 5):
            v = k * 10.0 ** e
            if not (ylog_min <= math.log10(v) <= ylog_max):
                continue
            out.append(f'<line x1="{x0}" y1="{py(v):.1f}" x2="{x0 + w}" y2="{py(v):.1f}" '
                       f'stroke="#eee"/>')
            label = f"{v:g}"
            out.append(f'<text x="{x0 - 4}" y="{py(v) + 4:.1f}" text-anchor="end">{label}</text>')
    for i, (label, colour, dash, pts) in enumerate(series):
        d = " ".join(f"{px(n):.1f},{py(v):.1f}" for n, v in pts)
        out.append(f'<polyline points="{d}" fill="none" stroke="{colour}" stroke-width="2" '
                   f'stroke-dasharray="{dash}"/>')
        for n, v in pts:
            out.append(f'<circle cx="{px(n):.1f}" cy="{py(v):.1f}" r="3" fill="{colour}"/>')
        ly = y0 + 14 + 15 * i
        out.append(f'<line x1="{x0 + 8}" y1="{ly - 4}" x2="{x0 + 30}" y2="{ly - 4}" '
                   f'stroke="{colour}" stroke-width="2" stroke-dasharray="{dash}"/>')
        out.append(f'<text x="{x0 + 34}" y="{ly}">{label}</text>')
    out.append("</g>")
    return "\n".join(out)


def plot():
    rows = list(csv.DictReader(CSV.open()))
    colours = {"verlet": "#c0392b", "multilevel": "#2471a3", "projective": "#7d3c98"}
    it_series, t_series = [], []
    for solver in ("verlet", "multilevel"):
        rs = sorted((r for r in rows if r["solver"] == solver), key=lambda r: int(r["nodes"]))
        if not rs:
            continue
        unit = "cycles" if solver == "multilevel" else "steps"
        for stage, dash in (("adj", ""), ("rel", "5,3")):
            name = "node adjustment" if stage == "adj" else "relaxation"
            it_series.append((f"{solver} {name} ({unit})", colours[solver], dash,
                              [(int(r["nodes"]), int(r[f"{stage}_iterations"])) for r in rs]))
        t_series.append((f"{solver}: both relaxations", colours[solver], "",
                         [(int(r["nodes"]), float(r["adj_s"]) + float(r["rel_s"])) for r in rs]))
        t_series.append((f"{solver}: whole generate", colours[solver], "2,3",
                         [(int(r["nodes"]), float(r["total_s"])) for r in rs]))
    width, height = 900, 360
    body = [
        f'<svg xmlns="http://www.w3.org/2000/svg" width="{width}" height="{height}" '
        f'viewBox="0 0 {width} {height}">',
        '<rect width="100%" height="100%" fill="white"/>',
        panel(70, 40, 340, 260, "Iterations to the residual 3e-4 (patch, M4)", "iterations",
              it_series, 0.5, 3.2),
        panel(530, 40, 340, 260, "Time, one thread (s)", "seconds", t_series, -2, 2.2),
        '</svg>']
    SVG.parent.mkdir(parents=True, exist_ok=True)
    SVG.write_text("\n".join(body) + "\n")
    print(f"wrote {SVG}")


if __name__ == "__main__":
    if "--measure" in sys.argv:
        measure()
    plot()
