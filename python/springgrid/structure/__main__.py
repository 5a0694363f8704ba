"""Batch: python -m springgrid.structure --example sunvalley --tubes 180x12,219x12,245x12 --out DIR

Generates the example's grid (or reads OBJ grids), runs `linear` and `ultimate_load` for every
grid x tube with progress on stderr, and writes DIR/structure.csv, DIR/structure.md and the
load-displacement plot DIR/load-displacement.png (and .svg)."""

from __future__ import annotations

import argparse
import os
import sys
import time


# the paper's ultimate loads for its Sun Valley models (section 9.2, Fig. 34), kN/m2: drawn as
# reference lines beside ours (a magnitude to compare with: our Sun Valley is a reconstruction)
PAPER_SUNVALLEY = {"180x12": 9.83, "219x12": 12.55, "245x12": 14.42}


def _divisions(text):
    if text == "auto":
        return text
    try:
        value = int(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"an int or 'auto', got {text!r}") from None
    if value < 1:
        raise argparse.ArgumentTypeError("at least 1 element per member")
    return value


def _say(msg):
    print(f"springgrid.structure: {msg}", file=sys.stderr, flush=True)


def main(argv=None):
    ap = argparse.ArgumentParser(prog="python -m springgrid.structure", description=__doc__,
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--example", help="a built-in example (sunvalley, patch, ...)")
    ap.add_argument("--pattern", default="m4", help="pattern(s) for --example, comma-separated "
                    "(m1..m4; default m4)")
    ap.add_argument("--edge-length", type=float, help="target edge length (m); default the "
                    "example's own")
    ap.add_argument("--grid", action="append", default=[], help="an OBJ grid (v and f lines); "
                    "repeatable")
    ap.add_argument("--tubes", default="180x12,219x12,245x12",
                    help="sections DIAMETERxTHICKNESS in mm, comma-separated")
    ap.add_argument("--supports", default="hinged", choices=["hinged", "fixed"])
    ap.add_argument("--self-weight", action="store_true", help="apply 78.5 kN/m3 steel first")
    ap.add_argument("--plan-load", action="store_true", help="load per plan area, not surface")
    ap.add_argument("--hardening", type=float, help="steel's post-yield slope over E (default "
                    "1e-3 for a grid's GMNAI, GRID_HARDENING; 1e-4 is the plateau of Steel())")
    ap.add_argument("--imperfection", type=float, help="amplitude in m (default span / 300)")
    ap.add_argument("--divisions", type=_divisions, default="auto",
                    help="elements per member: an int for all, or 'auto' (default: 3 for the "
                    "compressed members with relative slenderness above 0.5, 1 for the rest)")
    ap.add_argument("--control", default="displacement", choices=["displacement", "arc-length"])
    ap.add_argument("--max-steps", type=int, default=300)
    ap.add_argument("--deformation-limit", type=float,
                    help="largest tolerable vertical displacement (m) that sets the capacity "
                    "when no limit point comes first (default span / 50; 0: none)")
    ap.add_argument("--out", default="out/structure", help="output folder")
    ap.add_argument("--quiet", action="store_true")
    a = ap.parse_args(argv)

    import springgrid
    from . import compare, frame_from_grid, plot_curves, read_obj_grid

    grids = {}
    if a.example:
        info = springgrid.example_info(a.example)
        edge = a.edge_length or info.default_edge_length
        for pattern in a.pattern.split(","):
            with springgrid.Surface.example(a.example) as s:
                t0 = time.perf_counter()
                r = springgrid.generate(s, pattern=pattern.strip(), edge_length=edge)
            name = f"{a.example} {pattern.strip().upper()}"
            _say(f"{name}: {len(r.nodes)} nodes, {len(r.cells)} cells, mean q "
                 f"{r.quality.q_mean:.4f} ({time.perf_counter() - t0:.1f} s)")
            grids[name] = frame_from_grid(r, supports=a.supports, plan_load=a.plan_load,
                                          name=name)
    for path in a.grid:
        name = os.path.splitext(os.path.basename(path))[0]
        grids[name] = frame_from_grid(read_obj_grid(path), supports=a.supports,
                                      plan_load=a.plan_load, name=name)
    if not grids:
        ap.error("give --example NAME or --grid FILE.obj")
    tubes = [t.strip() for t in a.tubes.split(",") if t.strip()]

    step_report = None if a.quiet else True
    steel = None
    if a.hardening is not None:
        from .model import Steel
        steel = Steel(hardening=a.hardening)
    table = compare(grids, tubes, steel=steel, self_weight=a.self_weight, progress=None if a.quiet else _say,
                    imperfection=a.imperfection, divisions=a.divisions, control=a.control,
                    max_steps=a.max_steps, deformation_limit=a.deformation_limit,
                    progress_steps=step_report)
    reference = None
    if a.example == "sunvalley":
        reference = {f"paper {t}: {PAPER_SUNVALLEY[t]}": PAPER_SUNVALLEY[t] for t in tubes
                     if t in PAPER_SUNVALLEY}
    os.makedirs(a.out, exist_ok=True)
    with open(os.path.join(a.out, "structure.csv"), "w") as f:
        f.write(table.csv())
    with open(os.path.join(a.out, "structure.md"), "w") as f:
        f.write(table.markdown())
    for ext in ("png", "svg"):
        plot_curves(table.results, os.path.join(a.out, f"load-displacement.{ext}"),
                    reference=reference)
    print(table.markdown())
    _say(f"wrote {a.out}/structure.csv, structure.md, load-displacement.png and .svg")
    return 0


if __name__ == "__main__":
    sys.exit(main())
