"""Several grids or sections side by side: one table of linear and ultimate results."""

from __future__ import annotations

import csv
import io

from .analysis import linear, ultimate_load
from .model import Steel, Tube, as_frame

COLUMNS = [
    ("grid", "grid"), ("tube", "tube (mm)"), ("nodes", "nodes"), ("members", "members"),
    ("steel_t", "steel (t)"), ("steel_kg_m2", "steel (kg/m2)"),
    ("deflection_mm", "deflection at 1 kN/m2 (mm)"), ("utilisation", "utilisation at 1 kN/m2"),
    ("first_yield", "first yield a (kN/m2)"), ("ultimate", "ultimate b (kN/m2)"),
    ("criterion", "capacity by"), ("stopped_by", "run ended by"),
    ("split", "members split"), ("unsplit_ncr", "unsplit N/Ncr"), ("steps", "steps"),
    ("cpu_seconds", "GMNAI CPU (s)"), ("seconds", "GMNAI wall (s)"),
]


class Table:
    """Rows of dicts (keys as COLUMNS), with `markdown()` and `csv()`. In the markdown an
    ultimate load that is only a lower bound (no limit point, plateau or deformation limit
    reached) reads ">= b"."""

    def __init__(self, rows, results=None):
        self.rows = rows
        self.results = results or []

    def _cells(self, row):
        out = []
        for key, _ in COLUMNS:
            v = row.get(key)
            if v is None:
                out.append("-")
            elif isinstance(v, bool):
                out.append("yes" if v else "no")
            elif key == "ultimate" and row.get("lower_bound"):
                out.append(f">= {v:.2f}")  # the run stopped short of a limit point
            elif isinstance(v, float):
                out.append(f"{v:.3f}" if key in ("utilisation", "unsplit_ncr") else f"{v:.2f}")
            else:
                out.append(str(v))
        return out

    def markdown(self):
        head = "| " + " | ".join(h for _, h in COLUMNS) + " |"
        rule = "|" + "|".join("---" if i < 2 else "---:" for i in range(len(COLUMNS))) + "|"
        body = ["| " + " | ".join(self._cells(r)) + " |" for r in self.rows]
        return "\n".join([head, rule] + body) + "\n"

    def csv(self):
        buf = io.StringIO()
        w = csv.writer(buf)
        w.writerow([k for k, _ in COLUMNS])
        for r in self.rows:
            w.writerow(["" if r.get(k) is None else r.get(k) for k, _ in COLUMNS])
        return buf.getvalue()


def compare(grids, tubes, *, steel=None, self_weight=False, progress=None, progress_steps=None,
            divisions="auto", **ultimate_kw):
    """Every grid x tube: steel weight, linear deflection and utilisation at 1 kN/m2, the
    first-yield and ultimate loads of `ultimate_load` (keywords passed on). `grids`:
    {name: grid or Frame}; `tubes`: Tubes or "180x12" strings. Returns a Table whose
    `results` are the UltimateResults in row order. `progress`: a callable(message) per
    analysis; `progress_steps`: passed to ultimate_load as its `progress`. `steel`: None
    (default) leaves each analysis its own default (`ultimate_load`'s for a grid has a
    plateau slope of E / 1000, `GRID_HARDENING`)."""
    unit_weight = (steel or Steel()).unit_weight
    rows, results = [], []
    for name, grid in grids.items():
        frame = as_frame(grid, name=name) if not hasattr(grid, "members") else grid
        frame.name = name
        length = frame.member_lengths().sum()
        area = None
        if frame.cells is not None:
            area = -frame.total_load[2]  # reference 1 kN/m2 over the tributary areas
        for t in tubes:
            tube = Tube.parse(t)
            if progress:
                progress(f"{name} {tube.label}: linear")
            lin = linear(frame, tube=tube, load=1.0, steel=steel, self_weight=self_weight,
                         divisions=divisions)
            if progress:
                progress(f"{name} {tube.label}: GMNAI")
            ult = ultimate_load(frame, tube=tube, steel=steel, self_weight=self_weight,
                                name=name, divisions=divisions, progress=progress_steps,
                                **ultimate_kw)
            tonnes = tube.area * length * unit_weight / 9.81
            rows.append({
                "grid": name, "tube": tube.label, "nodes": len(frame.nodes),
                "members": len(frame.members), "steel_t": tonnes,
                "steel_kg_m2": tonnes * 1000 / area if area else None,
                "deflection_mm": lin.max_deflection * 1000, "utilisation": lin.max_utilisation,
                "first_yield": ult.first_yield_load, "ultimate": ult.ultimate_load,
                "lower_bound": ult.lower_bound, "criterion": ult.criterion,
                "stopped_by": ult.stopped_by, "split": int((ult.divisions > 1).sum()),
                "unsplit_ncr": ult.unsplit_ncr, "steps": ult.steps,
                "cpu_seconds": ult.cpu_seconds, "seconds": ult.seconds,
            })
            results.append(ult)
    return Table(rows, results)
