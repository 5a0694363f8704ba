"""One Sun Valley GMNAI with keyword overrides, progress on stderr, a one-line summary:

    python scripts/structure_run.py 180x12 '{"divisions": "auto", "test": "EnergyIncr"}'

Besides `ultimate_load`'s keywords the JSON may hold "solver" and "edge_length" (the grid's:
`springgrid.generate(..., solver=, edge_length=)`, default the example's 2.5 m and the
default solvers) and "hardening" (the steel's plateau slope over E; default the grid's,
`GRID_HARDENING`).
"""
import json
import sys

import springgrid
from springgrid import structure as st

tube = sys.argv[1] if len(sys.argv) > 1 else "180x12"
kw = json.loads(sys.argv[2]) if len(sys.argv) > 2 else {}
given = dict(kw)
grid_kw = {"edge_length": kw.pop("edge_length", 2.5)}
if "solver" in kw:
    grid_kw["solver"] = kw.pop("solver")
if "hardening" in kw:
    kw["steel"] = st.Steel(hardening=float(kw.pop("hardening")))
with springgrid.Surface.example("sunvalley") as s:
    grid = springgrid.generate(s, pattern="m4", **grid_kw)
r = st.ultimate_load(grid, tube=tube, progress=True, name="sunvalley M4", **kw)
split = int((r.divisions > 1).sum())
print(f"{tube} {json.dumps(given)}: ultimate {'>= ' if r.lower_bound else ''}"
      f"{r.ultimate_load:.2f} kN/m2 at {r.ultimate_displacement:.3f} m, {r.stopped_by}, "
      f"first yield {r.first_yield_load:.2f}, steps {r.steps}, cpu {r.cpu_seconds:.0f} s, "
      f"split {split}, elements {r.model_size['elements']}, unsplit N/Ncr "
      f"{r.unsplit_ncr:.3f}, max N/Ncr {r.compression_ratio.max():.3f}, "
      f"recoveries {len(r.recoveries)}, test {r.test}, hardening {r.steel.hardening:g}",
      flush=True)
