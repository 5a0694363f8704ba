"""springgrid.structure: the grid as a steel grid shell, analysed with OpenSees (openseespy).

The paper's section 9.2 check: a space frame of tubes on the grid (members = cell edges,
hinged supports on the boundary, a uniform vertical load in kN/m2 lumped by tributary area),
a linear analysis, and the geometric and material nonlinear analysis with an imperfection
(GMNAI) giving the load-displacement curve, the first-yield load and the ultimate load.

    import springgrid
    from springgrid import structure
    with springgrid.Surface.example("sunvalley") as s:
        grid = springgrid.generate(s, edge_length=2.5)
    lin = structure.linear(grid, tube="180x12", load=1.0)
    ult = structure.ultimate_load(grid, tube="180x12", progress=True)
    structure.plot_curves([ult], "sunvalley.png")

Needs the `[structure]` extra (openseespy, numpy, matplotlib for plots).
"""

from .analysis import (GRID_HARDENING, GRID_SYSTEM, LinearResult, UltimateResult, euler_load,
                       imperfection_shape, linear, member_divisions, slenderness, ultimate_load)
from .compare import Table, compare
from .model import (FIXED, HINGED, Frame, Steel, Tube, cell_edges, frame_from_grid,
                    read_obj_grid, tributary_areas)
from .plot import plot_curves

__all__ = [
    "Tube", "Steel", "Frame", "HINGED", "FIXED", "frame_from_grid", "tributary_areas",
    "cell_edges", "read_obj_grid", "linear", "ultimate_load", "member_divisions", "slenderness",
    "imperfection_shape", "GRID_HARDENING", "GRID_SYSTEM",
    "euler_load", "LinearResult", "UltimateResult", "compare", "Table", "plot_curves",
]
