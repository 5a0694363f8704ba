"""One Sun Valley GMNAI with keyword overrides, progress on stderr, a one-line summary:

    python scripts/structure_run.py 180x12 '{"divisions": "auto", "test": "EnergyIncr"}'
"""
import json
import sys

import springgrid
from springgrid import structure as st

tube = sys.argv[1] if len(sys.argv) > 1 else "180x12"
kw = json.loads(sys.argv[2]) if len(sys.argv) > 2 else {}
with springgrid.Surface.example("sunvalley") as s:
    grid = springgrid.generate(s, pattern="m4", edge_length=2.5)
r = st.ultimate_load(grid, tube=tube, progress=True, name="sunvalley M4", **kw)
split = int((r.divisions > 1).sum())
print(f"{tube} {json.dumps(kw)}: ultimate {'>= ' if r.lower_bound else ''}"
      f"{r.ultimate_load:.2f} kN/m2 at {r.ultimate_displacement:.3f} m, {r.stopped_by}, "
      f"first yield {r.first_yield_load:.2f}, steps {r.steps}, cpu {r.cpu_seconds:.0f} s, "
      f"split {split}, elements {r.model_size['elements']}, unsplit N/Ncr "
      f"{r.unsplit_ncr:.3f}, max N/Ncr {r.compression_ratio.max():.3f}, "
      f"recoveries {len(r.recoveries)}", flush=True)
