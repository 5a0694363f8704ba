"""Generate a grid on the built-in patch, print its quality, and write a .3dm if rhino3dm is
installed: to the file named, else to springgrid_patch.3dm in a springgrid folder of the
system's temporary directory (never into the current directory).

    SPRINGGRID_LIB=target/release/libspringgrid.so python python/examples/generate_patch.py [out.3dm]
"""

import os
import sys
import tempfile

import springgrid

if len(sys.argv) > 1:
    out = sys.argv[1]
else:
    folder = os.path.join(tempfile.gettempdir(), "springgrid")
    os.makedirs(folder, exist_ok=True)
    out = os.path.join(folder, "springgrid_patch.3dm")

with springgrid.Surface.example("patch") as surface:
    result = springgrid.generate(surface, edge_length=2.4, pattern="m4")

q = result.quality
print(f"{q.node_count} nodes, {q.cell_count} cells, mean q {q.q_mean:.4f}, "
      f"mean delta {q.delta_mean:.2f} deg, {q.singular_vertices} singular vertices, "
      f"{result.report.iterations} relaxation steps")
assert q.q_mean > 0.98 and q.singular_vertices == 0

try:
    from springgrid import rhino
except ImportError:
    print("rhino3dm not installed: no .3dm written (pip install rhino3dm)")
else:
    rhino.write_3dm(result, out, colour_by="q")
    print(f"wrote {out}")
