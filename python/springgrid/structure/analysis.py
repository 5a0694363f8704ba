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


# divisions="auto": a member is split (into AUTO_SPLIT elements, the paper's count) when it is
# compressed under the reference load and its relative slenderness exceeds AUTO_SLENDERNESS
AUTO_SLENDERNESS = 0.5
AUTO_SPLIT = 3


def member_divisions(frame, tube, steel=None, divisions="auto", self_weight=False):
    """Elements per member, an int array. An int `divisions` applies to every member;
    "auto" splits into `AUTO_SPLIT` (3) elements the members that could buckle on their own
    and keeps the rest in one element:

    a member is split when it is in compression in a linear analysis under the reference load
    (and self-weight when asked) and its relative slenderness lambda_bar = sqrt(A fy / N_cr),
    N_cr = pi^2 E I / L^2 of the member length, exceeds 0.5. The source is EN 1993-1-1:2005,
    5.3.2(6), eq. (5.8): a compression member's bow imperfection, and with it its own
    second-order (P-delta) effect, must be in the global analysis when lambda_bar > 0.5
    sqrt(A fy / N_Ed), i.e. when N_Ed > N_cr / 4. A member's compression never exceeds its
    squash load A fy, so a member with lambda_bar <= 0.5 never reaches N_cr / 4, and a
    member in tension does not buckle: one force-based element (exact for the spread of
    plasticity, blind only to its own bowing) is enough for both. The sign is taken from
    the linear analysis because the rule must be known before the run; `ultimate_load`
    reports how far the unsplit members' compression got (`UltimateResult.unsplit_ncr`),
    so a member whose force changed sign on the way is seen."""
    steel = _steel(steel)
    m = len(frame.members)
    if not isinstance(divisions, str):
        out = np.broadcast_to(np.asarray(divisions, dtype=np.int64), (m,)).copy()
        if np.any(out < 1):
            raise ValueError("divisions must be at least 1 element per member")
        return out
    if divisions != "auto":
        raise ValueError(f"divisions must be an int, one per member, or 'auto', got "
                         f"{divisions!r}")
    axial = linear_axial(frame, tube, steel, self_weight=self_weight)
    lam = slenderness(frame, tube, steel)
    squash = tube.area * steel.fy_kpa
    split = (axial < -1e-6 * squash) & (lam > AUTO_SLENDERNESS)
    return np.where(split, AUTO_SPLIT, 1).astype(np.int64)


def slenderness(frame, tube, steel=None):
    """Each member's relative slenderness sqrt(A fy / N_cr), N_cr = pi^2 E I / L^2 of its
    length (EN 1993-1-1 6.3.1.2; pinned ends, the conservative end for a grid's joints)."""
    steel = _steel(steel)
    pe = math.pi ** 2 * steel.E_kpa * tube.inertia / frame.member_lengths() ** 2
    return np.sqrt(tube.area * steel.fy_kpa / pe)


def _solve_linear(frame, what):
    """One linear static step of the built model under its load pattern; `what` ends the
    error's message (why a linear analysis fails)."""
    o = osb.ops()
    osb.analysis_setup(osb.constraints_for(frame))
    o.test("NormDispIncr", 1e-10, 10)
    o.algorithm("Linear")
    o.integrator("LoadControl", 1.0)
    o.analysis("Static")
    if o.analyze(1) != 0:
        raise RuntimeError(f"the linear analysis failed: is the frame a mechanism{what}?")


def linear_axial(frame, tube, steel=None, self_weight=False):
    """Each member's axial force (kN, tension positive) in a linear elastic analysis under
    the reference load (load factor 1) and self-weight when asked, one element per member."""
    steel = _steel(steel)
    o = osb.ops()
    built = osb.build(frame, tube, steel, nonlinear=False, divisions=1)
    osb.add_reference_load(frame)
    if self_weight:
        osb.add_self_weight(built)
    _solve_linear(frame, "")
    return np.array([-o.eleResponse(tag, "localForce")[0] for tag in built.elements])


def linear(grid, *, tube, load=1.0, steel=None, self_weight=False, divisions="auto",
           supports="hinged", support_nodes=None, plan_load=False):
    """Linear elastic analysis of `grid` (a Grid, GridResult, (nodes, cells) or a Frame) with
    `tube` ((diameter, thickness) mm, "180x12" or a Tube) members under a uniform vertical
    `load` in kN/m2 (lumped by tributary area), self-weight (78.5 kN/m3) when `self_weight`.
    Members are split into `divisions` elements (an int, one per member, or "auto" as
    `member_divisions`; self-weight lumps to their nodes). Returns a LinearResult."""
    t0 = time.perf_counter()
    tube, steel = Tube.parse(tube), _steel(steel)
    frame = as_frame(grid, supports=supports, support_nodes=support_nodes, plan_load=plan_load)
    divisions = member_divisions(frame, tube, steel, divisions, self_weight=self_weight)
    o = osb.ops()
    built = osb.build(frame, tube, steel, nonlinear=False, divisions=divisions)
    osb.add_reference_load(frame, scale=load)
    applied = frame.total_load * load
    if self_weight:
        osb.add_self_weight(built)
        applied = applied + _self_weight_total(built)
    _solve_linear(frame, " (too few supports, or a pinned joint left free to spin)")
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
    - `ultimate_load` ("b": the capacity), `ultimate_displacement`: the lowest of the limit
      load (the curve's maximum) and the load at the largest tolerable deformation, as
      EN 1993-1-6 (8.7.2) defines the resistance from a nonlinear analysis;
    - `stopped_by`, how the run ended: "peak" (the load fell `drop` below a maximum on the
      converged path, at a larger displacement), "plateau" (it levelled off),
      "deformation_limit" (the largest vertical displacement reached `deformation_limit`
      with the load still rising: the capacity is the load there, interpolated), or
      "no_convergence", "reversed" (the load fell with the path running back),
      "max_displacement", "max_steps": then the ultimate load is only the largest load
      carried, a lower bound (`lower_bound` True); `peak_reached` is True for "peak" and
      "plateau" only; `criterion` names what set the capacity; `final_drop`: how far
      (fraction of the maximum) the load had fallen at the last converged step;
    - `recoveries`: each failed step that a recovery got through, as (step, integrator,
      algorithm, step factor);
    - `divisions`: elements per member (int array), `compression_ratio`: each member's
      largest compression over the converged path over its Euler load pi^2 EI / L^2;
      `unsplit_ncr`: the largest of these among the members in one element (which cannot
      show their own buckling: above 0.25, EN 1993-1-1 5.3.2(6)'s N_cr / 4, such a member
      should have been split, and the capacity may be too high);
    - `test`: the convergence test used ("Unbalance", "EnergyIncr", "NormDispIncr"), `steel`
      the steel (a grid's default has `GRID_HARDENING`), `system` the linear solver;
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
    recoveries: list = field(default_factory=list)
    final_drop: float = 0.0
    deformation_limit: float = 0.0
    divisions: np.ndarray = None
    compression_ratio: np.ndarray = None
    unsplit_ncr: float = 0.0
    test: str = ""
    steel: Steel = None
    system: str = ""

    @property
    def lower_bound(self):
        """True when the run ended before a limit point or the deformation limit:
        `ultimate_load` is then only the largest load carried."""
        return self.stopped_by not in ("peak", "plateau", "deformation_limit")

    @property
    def criterion(self):
        """What set the capacity: "limit point", "plateau", "deformation limit" or, for a
        lower bound, "lower bound"."""
        return {"peak": "limit point", "plateau": "plateau",
                "deformation_limit": "deformation limit"}.get(self.stopped_by, "lower bound")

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
    # ARPACK's start vector comes from a seed that runs on between calls in one process: the
    # same frame's mode differs in its last digits from one call to the next, and a GMNAI's
    # adaptive steps can turn that into a different path (219 x 12 took 30 steps alone and
    # 39 as the batch command's second tube); rounded, the mode is the same each time
    shape = np.round(shape, 6)
    if np.sum(shape * frame.loads) < 0:
        shape = -shape
    return shape


# Tried in order when a step fails (OpenSees has gone back to the last converged state):
# (integrator, algorithm, step factor). "same" keeps the integrator; "arc-length" switches to
# OpenSees ArcLength (it follows the path through a limit point and a snap-back of the
# control node, which displacement control cannot), "displacement" to displacement control;
# the integrator a recovery switched to is kept for the rest of the run. The last entry,
# displacement control with twice the iterations, is a safety net: on the Sun Valley in 3
# elements per member (with the NormDispIncr test) the arc-length tries all stalled at
# 0.89 m where a 2.5 mm displacement-controlled step converged in 11 Newton iterations
# (scripts/structure_diagnose.py).
RECOVERY = (
    ("arc-length", "Newton", 0.5),
    ("arc-length", "NewtonLineSearch", 0.25),
    ("arc-length", "KrylovNewton", 0.125),
    ("arc-length", "NewtonLineSearch", 1 / 32),
    ("displacement", "Newton", 1 / 16),
)
RECOVERY_ITERATIONS = 2  # the last recovery's iterations, x `iterations`

# A grid shell's default steel in `ultimate_load`: Steel02 with a post-yield slope of E / 1000
# instead of `Steel`'s E / 10000 (EN 1993-1-5 C.6's "nominal plateau slope"; its linear
# hardening model is E / 100). On the Sun Valley (2.5 m, `auto`) the members of the outer
# ring and to the supports yield right through in tension from about 1.25 m of deflection
# (member 4097: N = A fy, four of the six members at its joint at A fy); a split member's
# interior nodes are then held along the member and in rotation by the plateau tangent
# alone, 1e-4 of the elastic stiffness, while a move of theirs unloads one of its elements
# elastically: Newton's predictor slides them by centimetres, the next residual is the
# member's squash load, and no step, integrator or algorithm converges (219 x 12 and 245 x
# 12 stopped at 1.39 and 1.38 m). With E / 1000 all three tubes reach the deformation limit;
# the price is measured: +1.9 to +2.0 % of load at 2 m (219 x 12 in one element per member
# 18.83 -> 19.19 kN/m2, 180 x 12 `auto` 15.17 -> 15.47), first yield within 0.01 kN/m2.
# docs/structure-divisions.md has the account; `steel=Steel()` restores E / 10000.
GRID_HARDENING = 1e-3
MAX_INCREASES = 3  # "Unbalance": OpenSees' maxIncr, how often a try's norms may grow
# A grid's linear solver in `ultimate_load` (OpenSees `system`): MUMPS, a multifrontal LU
# with pivoting like UmfPack. On the Sun Valley (2.5 m, `auto`, 2,402 nodes, 14,400 DOFs) a
# Newton iteration costs 0.64 s of CPU with Mumps against 1.0-1.1 s with UmfPack (one step's
# tries back to back; Debian's reference BLAS, whose dgemm in UmfPack's frontal updates was
# 28 % of a run's CPU), and whole runs back to back on a loaded machine took 0.63-0.69 of
# UmfPack's CPU (180 x 12 208 -> 135 s, 219 x 12 208 -> 144 s, 245 x 12 147 -> 95 s) on
# UmfPack's path step for step (the same steps, iterations, recoveries and capacities to
# 1e-3 kN/m2); in 3 elements per member (60,000 DOFs) the first 3 steps' loads agree to 5
# digits. SparseSYM (LDL^T, no pivoting) costs 0.72-0.77 s per iteration.
# A hand-made frame keeps UmfPack: its solves cost nothing, and on the perfectly plastic
# cantilever (a singular hinge section, test_plastic_hinge_...) UmfPack's recoveries reach
# the plateau where Mumps and SparseSYM stop on the knife-edge step.
GRID_SYSTEM = "Mumps"

def ultimate_load(grid, *, tube, imperfection=None, steel=None, self_weight=False,
                  divisions="auto", supports="hinged", support_nodes=None, plan_load=False,
                  imperfection_mode=None, control="displacement", first_step=None,
                  max_step=None, min_step=None, max_steps=300, max_displacement=None,
                  deformation_limit=None, drop=0.05,
                  plateau=0.005, plateau_length=None, near_peak=0.25, fibers=(12, 2),
                  integration_points=3, iterations=10, recovery=RECOVERY, element="force",
                  test=None, tolerance=None, unbalance=1e-5, element_iterations=None,
                  system=None, progress=None,
                  name=""):
    """Geometric (corotational) and material (fiber Steel02 tube) nonlinear analysis of
    `grid` with an initial imperfection, to its ultimate load: the limit point of the
    load-displacement curve, followed a little down the descending branch, or the load at
    the largest tolerable deformation when that comes first.

    - `imperfection`: amplitude in m (default span / 300, the span being the grid's larger
      plan extent), applied to the joints as the first vibration mode (`imperfection_shape`)
      or as the given `imperfection_mode` ((nodes, 3), largest translation 1); 0 for none;
    - `control`: "displacement" (displacement control of the node and direction that move most
      under a small first load step, with steps that double when Newton converges in 3
      iterations or fewer, grow by 1.5 in 4 or 5 and shrink by 0.6 when it takes 8 or more)
      or "arc-length" (OpenSees ArcLength) from the start;
    - `recovery`: what is tried, in order, when a step fails ((integrator, algorithm, step
      factor) tuples, integrator "same", "arc-length" or "displacement"; default
      `RECOVERY`: arc length with Newton, NewtonLineSearch and KrylovNewton at 1/2, 1/4,
      1/8 of the step, NewtonLineSearch at 1/32, then displacement control with Newton at
      1/16 and twice the iterations); the first that converges carries on (its integrator is
      kept). If none converges, the run ends with "no_convergence";
    - `element`: "force" (forceBeamColumn, the default: exact for elastic members, a plastic
      hinge within 0.1 % of Z fy) or "disp" (dispBeamColumn, displacement-based like the
      paper's BEAM188: it overestimates a plastic hinge, +9 % on a cantilever in 3
      elements, +6 % in 6) or "mixed" (mixedBeamColumn -geomNonlinear, P-delta inside the
      element: a pinned member in one element with integration_points=4 buckles at about
      1.03 pi^2 EI / L^2, 0.87 with 3 points; experimental: on the Sun Valley in one
      element per member Newton needed short steps, 0.25 m in 144 s of CPU);
    - `first_step`, `max_step`: the control displacement's first and largest step (m; default
      span / 2000 and span / 400); once the curve's slope is below `near_peak` of the
      elastic one, steps are at most `first_step`, so the limit point is not stepped over;
      `min_step`: the shortest step a run goes on with after a recovery cut one (the
      recovery's own tries go shorter; default first_step / 2 for a grid, none for a
      hand-made frame);
    - the run ends with "peak" when the load on the converged path has fallen `drop` below
      its maximum at a larger displacement ("reversed" if the path ran back); "plateau"
      when the load has stayed within `plateau` (a fraction of its maximum) of the maximum
      over the last `plateau_length` of displacement (default 5 x `first_step`);
      "deformation_limit" when the largest vertical displacement reaches
      `deformation_limit` first (EN 1993-1-6, 8.7.2: the resistance is the lowest of the
      limit load and the load at the largest tolerable deformation; default span / 50 for a
      grid, none for a hand-made Frame; 0 for none); "max_displacement" at
      `max_displacement` (default span / 10); "max_steps"; "no_convergence" when no
      recovery converges. "peak", "plateau" and "deformation_limit" make `ultimate_load`
      the capacity; otherwise it is the largest load carried, a lower bound
      (`UltimateResult.lower_bound`);
    - `divisions`: elements per member: "auto" (default, `member_divisions`: 3 elements,
      the paper's count, for the members in compression with relative slenderness above
      0.5, which could buckle on their own, EN 1993-1-1 5.3.2(6); 1 for the rest), an int
      for all (3 as the paper everywhere; 1 models each member as one force-based element
      whose corotational chord follows the joints but not its own bowing, so a member's
      own buckling is missed) or one count per member;
    - `iterations`: Newton iterations per try of a step; `test`: "Unbalance" (the default
      for a grid: OpenSees' NormDispOrUnbalance, converged when the out-of-balance force's
      norm is below `unbalance`, default 1e-5, of the applied load's norm at the last
      converged load factor, or the displacement correction's norm below `tolerance` x span,
      default 1e-8; ANSYS and Abaqus stop at 5e-3 of the force by default), "EnergyIncr"
      (half the displacement increment times the unbalance, to `tolerance` x span, default
      1e-12, in kN m; the former grid default) or "NormDispIncr" (the displacement
      increment's norm over every translation and rotation, to `tolerance` x span, default
      1e-8; the default for a hand-made frame, where it is the stricter and reached). On the
      Sun Valley (2.5 m, `auto`) the energy test stalled from 1.27 m on (180 x 12): Newton
      ran a limit cycle of period 7 on the two interior nodes of one split ring member at its
      squash load in tension (rotations of 1-6 mrad back and forth, the unbalance 0.3 to 270
      kN), smaller steps made it worse (5 mm failed in 30 iterations where 20 mm converged
      in 6: more fibres sit at their loading / unloading kink), and the run crawled in
      1-5 mm steps to a stop at 1.33 m; the force test takes those steps in 2-4 iterations.
      It also removed 219 x 12's "peak" (a 6 % load drop in one arc-length step at 1.25 m,
      not reproduced: the load rises smoothly through it). Each iteration of the Sun
      Valley's 60,000-DOF 3-element model costs about 1.25 s of CPU, so failed tries are kept
      short;
    - `steel`: default `Steel()` for a hand-made frame and, for a grid, Steel02 with a
      plateau slope of E / 1000 (`GRID_HARDENING`: with E / 10000 a split member yielded
      right through in tension stops Newton; +2 % of load at 2 m);
    - `element_iterations`: (iterations, tolerance) of forceBeamColumn's own state
      determination; default (50, 1e-10) for a grid (with OpenSees' 10 and 1e-12 an element
      of a split member that had yielded through failed it on the Sun Valley, 219 x 12 and
      245 x 12 at 1.14 m, and no step could go on), OpenSees' own for a hand-made frame;
    - `self_weight`: applied first and held; the load factor is then the load on top of it;
    - `system`: OpenSees' linear solver for the nonlinear run ("UmfPack", "Mumps",
      "SparseSYM", ...); default `GRID_SYSTEM` ("Mumps") for a grid, "UmfPack" for a
      hand-made frame;
    - `progress`: True for a line on stderr per step, or a callable(step, load, displacement).
    Returns an UltimateResult (loads in kN/m2 for a grid)."""
    t0, c0 = time.perf_counter(), time.process_time()
    tube = Tube.parse(tube)
    if control not in ("displacement", "arc-length"):
        raise ValueError(f"control must be 'displacement' or 'arc-length', got {control!r}")
    for kind, _, factor in recovery:
        if kind not in ("same", "arc-length", "displacement") or not factor > 0:
            raise ValueError(f"recovery entries are ('same' | 'arc-length' | 'displacement', "
                             f"algorithm, factor > 0), got {(kind, factor)!r}")
    frame = as_frame(grid, supports=supports, support_nodes=support_nodes, plan_load=plan_load)
    if name:
        frame.name = name
    if steel is None:  # a grid shell's default plateau slope is GRID_HARDENING (see there)
        steel = Steel(hardening=GRID_HARDENING) if frame.cells is not None else Steel()
    span = frame.span
    amp = span / 300.0 if imperfection is None else float(imperfection)
    first_step = span / 2000.0 if first_step is None else float(first_step)
    max_step = span / 400.0 if max_step is None else float(max_step)
    if min_step is None:  # a grid shell's steps go back up to half the first after a cut
        min_step = first_step / 2 if frame.cells is not None else 0.0
    min_step = float(min_step)
    max_displacement = span / 10.0 if max_displacement is None else float(max_displacement)
    if deformation_limit is None:  # a grid shell's; a hand-made frame has none by default
        deformation_limit = span / 50.0 if frame.cells is not None else 0.0
    deformation_limit = float(deformation_limit)
    plateau_length = 5 * first_step if plateau_length is None else float(plateau_length)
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
    if element_iterations is None and frame.cells is not None:
        element_iterations = (50, 1e-10)
    divisions = member_divisions(frame, tube, steel, divisions, self_weight=self_weight)
    pe = math.pi ** 2 * steel.E_kpa * tube.inertia / frame.member_lengths() ** 2
    built = osb.build(frame, tube, steel, nonlinear=True, divisions=divisions,
                      fibers=fibers, integration_points=integration_points, element=element,
                      element_iterations=element_iterations)
    split = int((divisions > 1).sum())
    report(f"model: {built.node_count} nodes, {len(built.elements)} elements, "
           f"{len(frame.supports)} supports, {split} of {len(frame.members)} members split")
    if test is None:
        test = "Unbalance" if frame.cells is not None else "NormDispIncr"
    if test not in ("EnergyIncr", "NormDispIncr", "Unbalance"):
        raise ValueError(f"test must be 'EnergyIncr', 'NormDispIncr' or 'Unbalance', got "
                         f"{test!r}")
    if tolerance is None:
        tolerance = 1e-12 if test == "EnergyIncr" else 1e-8
    tol = float(tolerance) * max(span, 1.0)
    # "Unbalance": converged when the out-of-balance force's norm is below `unbalance` of
    # the applied load's norm (at the last converged load factor, at least the reference
    # load's), or the displacement correction's norm below `tolerance` x span
    ref_norm = float(np.linalg.norm(frame.loads))
    unbalance_tol = float(unbalance)

    # a try whose norms keep growing (OpenSees' maxIncr, MAX_INCREASES) is given up before
    # its last iteration (a diverging or cycling try; on the Sun Valley the batch command's
    # three runs kept every step and iteration count and spent 1-16 s less CPU each)
    def issue_test(its, lam=1.0):
        if test == "Unbalance":
            # all six arguments: openseespy refuses the test with fewer
            o.test("NormDispOrUnbalance", tol, unbalance_tol * ref_norm * max(abs(lam), 1.0),
                   its, 0, 2, MAX_INCREASES)
        else:
            o.test(test, tol, its)

    if system is None:  # see GRID_SYSTEM
        system = GRID_SYSTEM if frame.cells is not None else "UmfPack"

    def setup():
        osb.analysis_setup(osb.constraints_for(frame), system=system)
        issue_test(iterations)
        o.algorithm("Newton")

    compression = np.zeros(len(frame.members))

    def track_compression():
        # each member's largest compression so far (localForce[0] > 0 at end i: compression)
        n = np.array([o.eleResponse(t, "localForce")[0] for t in built.elements])
        np.maximum.at(compression, built.member_of, np.maximum(n, 0.0))

    setup()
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
        setup()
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
    peak = peak_u = 0.0
    stopped = "max_steps"
    step = first_step
    steps = 0
    recoveries = []

    def record():
        u = osb.displacements(built) - u_dead
        return float(np.abs(u[:, 2]).max()), float(o.getLoadFactor(1)), \
            float(abs(o.nodeDisp(node + 1, dof) - u_dead[node, dof - 1]))

    state = {"mode": control, "algorithm": "Newton", "iterations": iterations}

    def attempt(mode, algorithm, s, its=iterations):
        if algorithm != state["algorithm"]:
            o.algorithm(*algorithm.split())
            state["algorithm"] = algorithm
        if test == "Unbalance":
            issue_test(its, o.getLoadFactor(1))
            state["iterations"] = its
        elif its != state["iterations"]:
            issue_test(its)
            state["iterations"] = its
        if mode == "arc-length":
            o.integrator("ArcLength", s * arc_scale, 0.0)
        else:
            o.integrator("DisplacementControl", node + 1, dof, sign * s)
        # the analysis object is kept: no renumbering per step
        return o.analyze(1) == 0

    v0, l0, _ = record()
    curve_u.append(v0)
    curve_l.append(l0)
    slope0 = l0 / max(v0, 1e-300)  # the elastic stiffness (load per m) of the probe step
    while steps < max_steps:
        if not attempt(state["mode"], state["algorithm"], step):
            for k, (kind, algorithm, factor) in enumerate(recovery):
                mode = state["mode"] if kind == "same" else kind
                its = iterations * (RECOVERY_ITERATIONS if k == len(recovery) - 1 else 1)
                report(f"step {steps + 1} failed at {step:.3g} m: trying {mode} "
                       f"{algorithm} at {step * factor:.3g} m")
                if attempt(mode, algorithm, step * factor, its):
                    recoveries.append((steps + 1, mode, algorithm, factor))
                    state["mode"] = mode
                    step *= factor
                    break
            else:
                stopped = "no_convergence"
                break
        steps += 1
        iters = o.testIter()
        track_compression()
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
        if lam > peak:
            peak, peak_u = lam, v
        report(f"step {steps}: load {lam:.4g} {frame.load_unit}, displacement {v:.4g} m"
               f" ({iters} iterations, {state['mode']} {state['algorithm']})",
               step=steps, load=lam, displacement=v)
        if peak > 0 and lam < (1 - drop) * peak:
            # a peak only if the fall is ahead of the maximum: arc length can turn back
            # down the rising branch, and that fall proves nothing
            stopped = "peak" if v > peak_u else "reversed"
            break
        if deformation_limit > 0 and v >= deformation_limit:
            # the largest tolerable deformation (EN 1993-1-6, 8.7.2) reached before a limit
            # point: the capacity is the load there, interpolated on the last step
            w = (deformation_limit - curve_u[-2]) / max(v - curve_u[-2], 1e-300)
            limit_load = curve_l[-2] + min(max(w, 0.0), 1.0) * (lam - curve_l[-2])
            stopped = "deformation_limit"
            break
        if uc >= max_displacement or v >= max_displacement:
            stopped = "max_displacement"
            break
        if _plateau(curve_u, curve_l, plateau_length, plateau * peak):
            stopped = "plateau"
            break
        # 4-5 Newton iterations are usual once the steel yields: grow unless it took more
        used = step
        if iters <= 3:
            step = min(step * 2.0, max_step)
        elif iters <= 5:
            step = min(step * 1.5, max_step)
        elif iters >= 8:
            step *= 0.6
        # near the limit point (the curve's slope below `near_peak` of the first step's,
        # still rising) a step moves the curve no further than the first step did, so the
        # peak is not stepped over; the control's units per metre of the curve come from
        # the last step (arc length is a norm over every DOF and displacement control
        # follows one node, neither is the curve's largest displacement)
        rise, run = curve_l[-1] - curve_l[-2], curve_u[-1] - curve_u[-2]
        if 0 <= rise and run > 0 and rise / run < near_peak * slope0:
            step = min(step, first_step * max(used / run, 1.0))
        # a recovery's short step is for the failed step only: on the Sun Valley shorter
        # steps put more yielded fibres at their loading / unloading kink (5 mm failed in
        # 30 Newton iterations where 20 mm converged in 6) and a run cut to 1-2 cm steps
        # crawled at 6-10 iterations each where a sibling path took 5 cm in 3
        step = max(step, min_step)
    curve_u, curve_l = np.array(curve_u), np.array(curve_l)
    ratio = compression / pe
    unsplit = ratio[divisions == 1]
    if stopped == "deformation_limit":
        ultimate, ultimate_u = float(limit_load), deformation_limit
    else:
        k = int(np.argmax(curve_l))
        ultimate, ultimate_u = float(curve_l[k]), float(curve_u[k])
    return UltimateResult(
        tube=tube, displacement=curve_u, load=curve_l, first_yield_load=yield_load,
        first_yield_displacement=yield_disp, ultimate_load=ultimate,
        ultimate_displacement=ultimate_u, peak_reached=stopped in ("peak", "plateau"),
        stopped_by=stopped, imperfection=amp, control=(node, dof), steps=steps,
        seconds=time.perf_counter() - t0, cpu_seconds=time.process_time() - c0,
        load_unit=frame.load_unit, name=frame.name,
        model_size={"nodes": built.node_count, "elements": len(built.elements),
                    "members": len(frame.members), "frame_nodes": len(frame.nodes)},
        recoveries=recoveries, final_drop=float(1 - curve_l[-1] / peak) if peak > 0 else 0.0,
        deformation_limit=deformation_limit, divisions=divisions, compression_ratio=ratio,
        unsplit_ncr=float(unsplit.max()) if len(unsplit) else 0.0, test=test, steel=steel,
        system=system)


def _plateau(u, load, length, band):
    """True when the load has stayed within `band` of the peak (neither rising nor falling
    more) over the last `length` of displacement: a limit reached as a flat top, a plastic
    mechanism, rather than a peak with a descending branch."""
    far = [j for j in range(len(u) - 1) if u[-1] - u[j] >= length]
    if not far:
        return False
    seg = np.asarray(load[far[-1]:])
    return seg.max() - seg.min() < band and seg.max() >= max(load) - band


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
