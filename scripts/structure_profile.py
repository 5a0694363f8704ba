"""Where a Sun Valley GMNAI's CPU goes: the model builds, the eigen analysis (imperfection),
the linear analysis of `member_divisions`, and every `analyze` try (converged or failed, with
its Newton iterations and CPU), so a run's time splits into steps x iterations x CPU per
iteration. Keyword overrides as scripts/structure_run.py's (JSON):

    python scripts/structure_profile.py 180x12 '{"system": "UmfPack"}'

Prints a summary (with the BLAS / LAPACK libraries OpenSees runs on: OpenBLAS when
springgrid.structure found it, see springgrid/structure/opensees.py; SPRINGGRID_OPENBLAS=none
for the system's), each try (return code, iterations, CPU s, and the test's displacement and
unbalance norms with --norms) and the load-displacement curve. One OpenSees run at a time."""
import json
import sys
import time

import numpy as np

import springgrid
from springgrid import structure as st
from springgrid.structure import analysis
from springgrid.structure import opensees as osb

args = [a for a in sys.argv[1:] if a != "--norms"]
show_norms = "--norms" in sys.argv
tube = args[0] if args else "180x12"
kw = json.loads(args[1]) if len(args) > 1 else {}
o = osb.ops()
spent = {}


def timed(name, f):
    def g(*a, **k):
        c = time.process_time()
        try:
            return f(*a, **k)
        finally:
            n, s = spent.get(name, (0, 0.0))
            spent[name] = (n + 1, s + time.process_time() - c)
    return g


tries, norms = [], []
real_analyze = o.analyze


def analyze(*a):
    c = time.process_time()
    rc = real_analyze(*a)
    tries.append((rc, o.testIter(), time.process_time() - c))
    norms.append(list(o.testNorms()))
    return rc


o.analyze = analyze
o.eigen = timed("eigen", o.eigen)
osb.build = timed("build", osb.build)
analysis.linear_axial = timed("linear_axial", analysis.linear_axial)
o.eleResponse = timed("eleResponse", o.eleResponse)
o.nodeDisp = timed("nodeDisp", o.nodeDisp)

with springgrid.Surface.example("sunvalley") as s:
    grid = springgrid.generate(s, pattern="m4", edge_length=kw.pop("edge_length", 2.5))
c0 = time.process_time()
r = st.ultimate_load(grid, tube=tube, progress=True, name="sunvalley M4", **kw)
total = time.process_time() - c0
ok = [t for t in tries if t[0] == 0]
bad = [t for t in tries if t[0] != 0]
its = sum(t[1] for t in tries)
print(f"{tube} {json.dumps(kw)}: ultimate {r.ultimate_load:.3f} {r.load_unit}, {r.stopped_by}, "
      f"steps {r.steps}, cpu {r.cpu_seconds:.1f} s, wall {r.seconds:.1f} s, system {r.system}")
print(f"  BLAS / LAPACK: {', '.join(osb.blas_libraries()) or 'unknown'} (OpenBLAS preloaded "
      f"from {osb.preload_openblas() or 'nowhere'}; {osb.OPENBLAS_ENV}=none for the system's)")
print(f"  analyze: {len(tries)} tries, {len(ok)} converged ({sum(t[1] for t in ok)} "
      f"iterations, {sum(t[2] for t in ok):.1f} s), {len(bad)} failed "
      f"({sum(t[1] for t in bad)} iterations, {sum(t[2] for t in bad):.1f} s); "
      f"{sum(t[2] for t in tries) / max(its, 1):.3f} s per iteration")
for name, (n, sec) in sorted(spent.items()):
    print(f"  {name}: {sec:.2f} s in {n} calls")
print(f"  everything else: {total - sum(t[2] for t in tries) - spent['eigen'][1]:.2f} s "
      "(builds, linear analysis, per-step bookkeeping; the timings above overlap)")
for t, n in zip(tries, norms):
    line = f"  try rc {t[0]} iterations {t[1]} cpu {t[2]:.2f}"
    if show_norms:
        k, m = len(n) // 2, min(t[1], len(n) // 2)  # norms of the iterations done
        fmt = dict(precision=2, max_line_width=10_000)
        line += (f" disp {np.array2string(np.array(n[:m]), **fmt)}"
                 f" unbalance {np.array2string(np.array(n[k:k + m]), **fmt)}")
    print(line)
print("  curve:", [(round(float(u), 4), round(float(v), 3)) for u, v in zip(r.displacement,
                                                                               r.load)])
