"""Linear analysis and the paper's GMNAI (section 9.2): geometric and material nonlinear
analysis with an imperfection, load-displacement curve, first yield and ultimate load."""

from __future__ import annotations

import math
import sys
import time
from dataclasses import dataclass, field

import numpy as np

from . import opensees as osb
from .model import Frame, Steel, Tube, as_frame


@dataclass
class LinearResult:
    """A first-order elastic analysis under `load` (kN/m2 for a grid, the load factor of a
    hand-made frame's reference loads), self-weight included when asked.

    - `displacements` (N, 3) m of the frame's nodes; `max_displacement` the largest
      translation (m) at `max_displacement_node`; `max_deflection` the largest downward one;
    - `utilisation` per member: the largest (|N| / A + M / W) / fy over its element ends
      (axial plus resultant bending against yield, elastic); `max_utilisation`, `critical_member`;
    - `reactions` {node: (Fx, Fy, Fz, Mx, My, Mz)} kN, kNm; `reaction_total` their force sum,
      `applied_total` the applied loads' sum, `balance_error` |R + F| / |F|."""

    tube: Tube
    load: float
    displacements: np.ndarray
    max_displacement: float
    max_displacement_node: int
    max_deflection: float
    utilisation: np.ndarray
    max_utilisation: float
    critical_member: int
    reactions: dict
    reaction_total: np.ndarray
    applied_total: np.ndarray
    balance_error: float
    seconds: float


def _steel(steel):
    return Steel() if steel is None else steel


def _self_weight_total(built):
    return np.array([0.0, 0.0, -built.weight.sum()])


def linear(grid, *, tube, load=1.0, steel=None, self_weight=False, divisions=3,
           supports="hinged", support_nodes=None, plan_load=False):
    """Linear elastic analysis of `grid` (a Grid, GridResult, (nodes, cells) or a Frame) with
    `tube` ((diameter, thickness) mm, "180x12" or a Tube) members under a uniform vertical
    `load` in kN/m2 (lumped by tributary area), self-weight (78.5 kN/m3) when `self_weight`.
    Members are split into `divisions` elements (self-weight lumps to their nodes).
    Returns a LinearResult."""
    t0 = time.perf_counter()
    tube, steel = Tube.parse(tube), _steel(steel)
    frame = as_frame(grid, supports=supports, support_nodes=support_nodes, plan_load=plan_load)
    o = osb.ops()
    built = osb.build(frame, tube, steel, nonlinear=False, divisions=divisions)
    osb.add_reference_load(frame, scale=load)
    applied = frame.total_load * load
    if self_weight:
        osb.add_self_weight(built)
        applied = applied + _self_weight_total(built)
    osb.analysis_setup(osb.constraints_for(frame))
    o.test("NormDispIncr", 1e-10, 10)
    o.algorithm("Linear")
    o.integrator("LoadControl", 1.0)
    o.analysis("Static")
    if o.analyze(1) != 0:
        raise RuntimeError("the linear analysis failed: is the frame a mechanism "
                           "(too few supports, or a pinned joint left free to spin)?")
    u = osb.displacements(built)[: len(frame.nodes)]
    o.reactions()
    # only held DOFs carry reactions (a pinned joint's node reports its members' share too)
    reactions = {v: tuple(r * f for r, f in zip(o.nodeReaction(v + 1), frame.supports[v]))
                 for v in frame.supports}
    rsum = np.sum([r[:3] for r in reactions.values()], axis=0)
    stress, _, _ = osb.end_stress(built, tube)
    util = np.zeros(len(frame.members))
    np.maximum.at(util, built.member_of, stress / steel.fy_kpa)
    norms = np.linalg.norm(u, axis=1)
    k = int(np.argmax(norms))
    scale = max(np.linalg.norm(applied), 1e-300)
    return LinearResult(
        tube=tube, load=load, displacements=u, max_displacement=float(norms[k]),
        max_displacement_node=k, max_deflection=float(max(0.0, -u[:, 2].min())),
        utilisation=util, max_utilisation=float(util.max()), critical_member=int(util.argmax()),
        reactions=reactions, reaction_total=rsum, applied_total=applied,
        balance_error=float(np.linalg.norm(rsum + applied) / scale),
        seconds=time.perf_counter() - t0)


@dataclass
class UltimateResult:
    """The GMNAI of one frame and section.

    - `displacement`, `load`: the load-displacement curve (m: the largest vertical
      displacement of all nodes, as the paper's Fig. 34; load factor: kN/m2 for a grid);
    - `first_yield_load` ("a" in Fig. 34: the first extreme fibre at yield, interpolated
      between steps; None if nothing yielded), `first_yield_displacement`;
    - `ultimate_load` ("b": the curve's maximum), `ultimate_displacement`;
    - `peak_reached`: the load fell past the peak by `drop` ("peak") or levelled off
      ("plateau"); else `stopped_by` says why the run ended: "max_displacement",
      "max_steps" or "no_convergence" (the ultimate load is then the largest load carried);
    - `imperfection`: amplitude used (m), `control`: (node, dof) driven, `steps`; `seconds`
      wall-clock and `cpu_seconds` of this process (OpenSees runs in it, single-threaded)."""

    tube: Tube
    displacement: np.ndarray
    load: np.ndarray
    first_yield_load: float
    first_yield_displacement: float
    ultimate_load: float
    ultimate_displacement: float
    peak_reached: bool
    stopped_by: str
    imperfection: float
    control: tuple
    steps: int
    seconds: float
    cpu_seconds: float = 0.0
    load_unit: str = "kN/m2"
    name: str = ""
    model_size: dict = field(default_factory=dict)

    @property
    def label(self):
        return f"{self.name} {self.tube.label}".strip()


def imperfection_shape(frame, tube, steel=None):
    """The first vibration mode (OpenSees `eigen`) of the elastic frame, one element per
    member, with masses lumped from its reference load and self-weight: (frame nodes, 3)
    translations, normalised to a largest translation of 1 and signed to point along the load
    (so it weakens the structure).

    This stands in for the paper's first elastic buckling mode: OpenSees has no linear
    buckling eigenproblem, and for a shell whose mass is distributed like its load the lowest
    vibration and buckling modes are alike. One element per member because the imperfection
    is a shape of the joints (members stay straight between them) and because ARPACK on the
    split model is ten times slower."""
    steel = _steel(steel)
    o = osb.ops()
    osb.build(frame, tube, steel, nonlinear=False, divisions=1, masses=True)
    o.constraints(*osb.constraints_for(frame))
    o.numberer("Plain")  # the grid's own order keeps the band narrow; RCM was 5x slower here
    lam = o.eigen("-genBandArpack", 2)  # ARPACK converges poorly when asked for one mode
    if not lam or not lam[0] > 0:
        raise RuntimeError("eigen found no positive first mode: is the frame a mechanism?")
    n = len(frame.nodes)
    shape = np.array([o.nodeEigenvector(k + 1, 1)[:3] for k in range(n)])
    peak = np.linalg.norm(shape, axis=1).max()
    if not peak > 0:
        raise RuntimeError("the first mode has no translation")
    shape /= peak
    if np.sum(shape * frame.loads) < 0:
        shape = -shape
    return shape


def ultimate_load(grid, *, tube, imperfection=None, steel=None, self_weight=False,
                  divisions=3, supports="hinged", support_nodes=None, plan_load=False,
                  imperfection_mode=None, control="displacement", first_step=None,
                  max_step=None, max_steps=300, max_displacement=None, drop=0.15,
                  plateau=0.005, fibers=(12, 2), integration_points=3, iterations=10,
                  max_halvings=3,
                  progress=None, name=""):
    """Geometric (corotational) and material (fiber Steel01 tube) nonlinear analysis of
    `grid` with an initial imperfection, to its ultimate load.

    - `imperfection`: amplitude in m (default span / 300, the span being the grid's larger
      plan extent), applied to the joints as the first vibration mode (`imperfection_shape`)
      or as the given `imperfection_mode` ((nodes, 3), largest translation 1); 0 for none;
    - `control`: "displacement" (displacement control of the node and direction that move most
      under a small first load step, with steps that grow when Newton converges fast and
      shrink on failure) or "arc-length" (OpenSees ArcLength);
    - `first_step`, `max_step`: the control displacement's first and largest step (m; default
      span / 2000 and span / 200); the run ends when the load has dropped `drop` below its
      peak, after `max_steps`, at `max_displacement` (default span / 10) or when no step
      converges even at 1/64 of the first;
    - `iterations`: Newton iterations per step before the step is retried at half its size,
      `max_halvings` times in a row at most (each iteration of Sun Valley's 60,000-DOF model
      costs about 3 s, so failed tries are kept short);
    - `self_weight`: applied first and held; the load factor is then the load on top of it;
    - `progress`: True for a line on stderr per step, or a callable(step, load, displacement).
    Returns an UltimateResult (loads in kN/m2 for a grid)."""
    t0, c0 = time.perf_counter(), time.process_time()
    tube, steel = Tube.parse(tube), _steel(steel)
    frame = as_frame(grid, supports=supports, support_nodes=support_nodes, plan_load=plan_load)
    if name:
        frame.name = name
    span = frame.span
    amp = span / 300.0 if imperfection is None else float(imperfection)
    first_step = span / 2000.0 if first_step is None else float(first_step)
    max_step = span / 200.0 if max_step is None else float(max_step)
    max_displacement = span / 10.0 if max_displacement is None else float(max_displacement)
    report = _reporter(progress)

    if amp > 0:
        shape = imperfection_mode
        if shape is None:
            report(f"imperfection: first vibration mode, amplitude {amp:.4g} m")
            shape = imperfection_shape(frame, tube, steel)
        shape = np.asarray(shape, dtype=float)
        if shape.shape != frame.nodes.shape:
            raise ValueError(f"imperfection_mode must be ({len(frame.nodes)}, 3)")
        frame = Frame(frame.nodes + amp * shape, frame.members, frame.supports, frame.loads,
                      pinned=frame.pinned, cells=frame.cells, span=frame.span,
                      load_unit=frame.load_unit, name=frame.name)
    o = osb.ops()
    built = osb.build(frame, tube, steel, nonlinear=True, divisions=divisions,
                      fibers=fibers, integration_points=integration_points)
    report(f"model: {built.node_count} nodes, {len(built.elements)} elements, "
           f"{len(frame.supports)} supports")
    osb.analysis_setup(osb.constraints_for(frame))
    tol = 1e-8 * max(span, 1.0)
    o.test("NormDispIncr", tol, iterations)
    o.algorithm("Newton")
    u_dead = np.zeros((built.node_count, 3))
    if self_weight:
        osb.add_self_weight(built)
        o.integrator("LoadControl", 0.2)
        o.analysis("Static")
        if o.analyze(5) != 0:
            raise RuntimeError("the structure does not carry its self-weight")
        o.loadConst("-time", 0.0)
        u_dead = osb.displacements(built)
        o.wipeAnalysis()
        osb.analysis_setup(osb.constraints_for(frame))
        o.test("NormDispIncr", tol, iterations)
        o.algorithm("Newton")
    osb.add_reference_load(frame)

    # a small elastic step to find the control node and direction
    probe = 1e-3
    o.integrator("LoadControl", probe)
    o.analysis("Static")
    if o.analyze(1) != 0:
        raise RuntimeError("the first load step failed: is the frame a mechanism?")
    du_all = osb.displacements(built) - u_dead
    du = du_all[: len(frame.nodes)]
    node = int(np.argmax(np.abs(du).max(axis=1)))
    # arc length is a norm over every DOF: scale the step from the largest nodal move
    arc_scale = np.linalg.norm(du_all) / max(np.abs(du_all).max(), 1e-300)
    dof = int(np.argmax(np.abs(du[node]))) + 1
    sign = 1.0 if du[node, dof - 1] > 0 else -1.0

    curve_u, curve_l = [0.0], [0.0]
    fy = steel.fy_kpa
    yield_load = yield_disp = None
    last_sigma = 0.0
    peak = 0.0
    stopped = "max_steps"
    step = first_step
    steps = 0

    def record():
        u = osb.displacements(built) - u_dead
        return float(np.abs(u[:, 2]).max()), float(o.getLoadFactor(1)), \
            float(abs(o.nodeDisp(node + 1, dof) - u_dead[node, dof - 1]))

    def set_integrator(s):
        if control == "arc-length":
            o.integrator("ArcLength", s * arc_scale, 0.0)
        else:
            o.integrator("DisplacementControl", node + 1, dof, sign * s)

    if control not in ("displacement", "arc-length"):
        raise ValueError(f"control must be 'displacement' or 'arc-length', got {control!r}")
    v0, l0, _ = record()
    curve_u.append(v0)
    curve_l.append(l0)
    halvings = 0
    while steps < max_steps:
        set_integrator(step)  # the analysis object is kept: no renumbering per step
        if o.analyze(1) != 0:
            # OpenSees reverts to the last converged state; retry with half the step
            halvings += 1
            step /= 2
            if halvings > max_halvings:
                stopped = "no_convergence"
                break
            continue
        halvings = 0
        steps += 1
        iters = o.testIter()
        v, lam, uc = record()
        curve_u.append(v)
        curve_l.append(lam)
        if yield_load is None and not steel.elastic:
            sigma = osb.end_stress(built, tube)[0].max()
            if sigma >= fy:
                w = (fy - last_sigma) / max(sigma - last_sigma, 1e-300)
                yield_load = curve_l[-2] + w * (lam - curve_l[-2])
                yield_disp = curve_u[-2] + w * (v - curve_u[-2])
            last_sigma = sigma
        peak = max(peak, lam)
        report(f"step {steps}: load {lam:.4g} {frame.load_unit}, displacement {v:.4g} m"
               f" ({iters} iterations)", step=steps, load=lam, displacement=v)
        if peak > 0 and lam < (1 - drop) * peak:
            stopped = "peak"
            break
        if uc >= max_displacement or v >= max_displacement:
            stopped = "max_displacement"
            break
        if steps > 3 and lam > 0 and curve_l[-1] - curve_l[-4] < plateau * peak:
            stopped = "plateau"  # a limit point: three steps gained less than `plateau`
            break
        if iters <= 3:
            step = min(step * 1.5, max_step)
        elif iters >= 6:
            step *= 0.6
    curve_u, curve_l = np.array(curve_u), np.array(curve_l)
    k = int(np.argmax(curve_l))
    return UltimateResult(
        tube=tube, displacement=curve_u, load=curve_l, first_yield_load=yield_load,
        first_yield_displacement=yield_disp, ultimate_load=float(curve_l[k]),
        ultimate_displacement=float(curve_u[k]), peak_reached=stopped in ("peak", "plateau"),
        stopped_by=stopped, imperfection=amp, control=(node, dof), steps=steps,
        seconds=time.perf_counter() - t0, cpu_seconds=time.process_time() - c0,
        load_unit=frame.load_unit, name=frame.name,
        model_size={"nodes": built.node_count, "elements": len(built.elements),
                    "members": len(frame.members), "frame_nodes": len(frame.nodes)})


def _reporter(progress):
    if progress is None or progress is False:
        return lambda msg, **kw: None
    if progress is True:
        def say(msg, **kw):
            print(f"springgrid.structure: {msg}", file=sys.stderr, flush=True)
        return say

    def call(msg, step=None, load=None, displacement=None):
        if step is not None:
            progress(step, load, displacement)
    return call


def euler_load(tube, length, steel=None):
    """pi^2 E I / L^2 of a pinned column, kN (the closed form the checks compare with)."""
    steel = _steel(steel)
    return math.pi ** 2 * steel.E_kpa * tube.inertia / length ** 2
