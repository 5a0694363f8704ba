"""A Frame as an OpenSees model (openseespy): nodes, members split into elements, supports,
loads, masses. One model lives in the OpenSees interpreter at a time (`ops.wipe()` first).

Tags: the frame's node i is OpenSees node i + 1; member interior nodes and pinned-joint end
nodes follow. Element sections: an elastic tube (`elasticBeamColumn`) for linear analysis, a
fiber tube (`patch circ` of Steel02 or Steel01 as `Steel.model` says, torsion elastic through
-GJ) in force-based (or, on request, displacement-based) beam-columns with Gauss-Lobatto
integration for nonlinear analysis, so the end sections are integration points and first
yield can be read from the element end forces.

BLAS: openseespy's shared library (Mumps built in) brings its own LAPACK, which takes BLAS
from the system's libblas.so.3, on Debian the unoptimised reference BLAS (libblas3); the
Sun Valley's GMNAI (180 x 12) spends a quarter of its CPU there, mostly in Mumps' dgemm_
and dtrsm_. So `ops` first loads an optimised single-threaded OpenBLAS when one is found
(`openblas_dir`): its libblas.so.3 and liblapack.so.3, with RTLD_GLOBAL, before openseespy
is imported; the dynamic loader then reuses them for those sonames (no LD_LIBRARY_PATH,
nothing changed on the system). BLAS then takes 8 % of the CPU, and a section's GMNAI
12-25 % less CPU. Looked for in this order:

- `SPRINGGRID_OPENBLAS`: a directory holding libblas.so.3 and liblapack.so.3; "none", "0",
  "off" or "" for none (the system BLAS);
- `<sys.prefix>/lib/openblas-serial`: where python/tests/run_structure.sh unpacks Debian's
  libopenblas0-serial (downloaded with apt-get download, not installed) into its venv;
- `/usr/lib/<multiarch>/openblas-serial`: libopenblas0-serial, if installed.

When none is there, or openseespy was imported before `ops` first ran, OpenSees uses the
system BLAS, silently; `blas_libraries()` tells which got loaded. Results do not depend on it
(the same steps and capacities); `OPENBLAS_NUM_THREADS` is set to 1 unless set already.
"""

from __future__ import annotations

import ctypes
import os
import sys
import sysconfig
from dataclasses import dataclass

import numpy as np

from .model import Frame, Steel, Tube

G_ACC = 9.81  # m/s2, for masses from weights (eigen only needs their distribution)


OPENBLAS_ENV = "SPRINGGRID_OPENBLAS"
OPENBLAS_LIBS = ("libblas.so.3", "liblapack.so.3")
_OPENBLAS_OFF = ("", "0", "none", "off", "no", "false")
_preload = {}  # once per process: {"dir": the directory preloaded, or None}


def openblas_dir(environ=None, prefix=None, system_dirs=None):
    """The directory of an OpenBLAS libblas.so.3 and liblapack.so.3 that `ops` preloads, or
    None: $SPRINGGRID_OPENBLAS when set (a switch-off word gives None), else
    `<prefix>/lib/openblas-serial` (prefix: sys.prefix, the venv), else Debian's
    /usr/lib/<multiarch>/openblas-serial. A directory counts only with both files."""
    environ = os.environ if environ is None else environ

    def complete(d):
        return all(os.path.isfile(os.path.join(d, n)) for n in OPENBLAS_LIBS)

    if OPENBLAS_ENV in environ:
        d = environ[OPENBLAS_ENV].strip()
        if d.lower() in _OPENBLAS_OFF:
            return None
        return os.path.abspath(d) if complete(d) else None
    if system_dirs is None:
        arch = sysconfig.get_config_var("MULTIARCH") or "x86_64-linux-gnu"
        system_dirs = [f"/usr/lib/{arch}/openblas-serial"]
    for d in [os.path.join(sys.prefix if prefix is None else prefix, "lib",
                           "openblas-serial"), *system_dirs]:
        if complete(d):
            return os.path.abspath(d)
    return None


def preload_openblas():
    """Load `openblas_dir()`'s libblas.so.3 and liblapack.so.3 globally, once per process,
    unless openseespy's library is loaded already; the directory loaded, or None (the
    system BLAS then)."""
    if "dir" in _preload:
        return _preload["dir"]
    _preload["dir"] = None
    if not sys.platform.startswith("linux") or "openseespylinux.opensees" in sys.modules:
        return None
    d = openblas_dir()
    if d is None:
        return None
    os.environ.setdefault("OPENBLAS_NUM_THREADS", "1")
    try:
        for name in OPENBLAS_LIBS:
            ctypes.CDLL(os.path.join(d, name), mode=ctypes.RTLD_GLOBAL)
    except OSError:  # e.g. libgfortran.so.5 missing: OpenSees falls back to the system BLAS
        return None
    _preload["dir"] = d
    return d


def blas_libraries():
    """The BLAS and LAPACK libraries mapped in this process (paths from /proc/self/maps):
    the ones OpenSees calls, once `ops` has loaded it. Empty where /proc is not there."""
    found = set()
    try:
        with open("/proc/self/maps") as f:
            for line in f:
                fields = line.rstrip("\n").split(None, 5)
                path = fields[5] if len(fields) == 6 else ""
                if os.path.basename(path).startswith(("libblas.so", "liblapack.so",
                                                      "libopenblas")):
                    found.add(path)
    except OSError:
        pass
    return sorted(found)


def ops():
    """The openseespy module; a clear error if it cannot be loaded. The first call preloads
    OpenBLAS when found (see the module's docstring)."""
    preload_openblas()
    try:
        import openseespy.opensees as o
    except ImportError as e:
        raise ImportError("springgrid.structure needs openseespy: pip install "
                          "'springgrid[structure]' (on Debian also apt-get install libblas3 "
                          "liblapack3)") from e
    except RuntimeError as e:  # openseespy raises this when its shared library cannot load
        raise ImportError(f"openseespy is installed but does not load ({e}); on Debian "
                          "apt-get install libblas3 liblapack3") from e
    return o


@dataclass
class Built:
    """What `build` made: every OpenSees node's coordinates (row k is tag k + 1), each
    element's (tag, member index), the supported tags, and the element count per member
    (`divisions`: an int, or one count per member)."""

    coords: np.ndarray
    elements: list
    member_of: np.ndarray
    support_tags: list
    node_count: int
    divisions: object


# the nonlinear beam-columns `build` offers: OpenSees element and its extra arguments.
# "mixed" is Denavit and Hajjar's mixed (Hellinger-Reissner) beam-column with geometric
# nonlinearity inside the element (-geomNonlinear: the axial force works on the member's own
# bowing, P-delta between its end nodes), so one element per member sees the member buckle;
# forceBeamColumn and dispBeamColumn are geometrically linear inside (their corotational
# chord follows the end nodes only). "mixed" is experimental (see ultimate_load's `element`).
ELEMENTS = {
    "force": ("forceBeamColumn", ()),
    "disp": ("dispBeamColumn", ()),
    "mixed": ("mixedBeamColumn", ("-geomNonlinear",)),
}


def layout(frame: Frame, divisions):
    """Coordinates of every model node (frame nodes, then member interior nodes, then extra
    end nodes of pinned joints) and each member's chain of node indices (0-based).
    `divisions`: elements per member, one count for all or one per member."""
    n = len(frame.nodes)
    per_member = np.broadcast_to(np.asarray(divisions, dtype=np.int64), (len(frame.members),))
    if np.any(per_member < 1):
        raise ValueError("divisions must be at least 1 element per member")
    coords = [frame.nodes]
    chains = []
    extra = []
    next_index = n
    seen_at_pinned = set()
    pin_ties = []
    for a, b in frame.members:
        ends = []
        for v in (int(a), int(b)):
            if v in frame.pinned and v in seen_at_pinned:
                extra.append(frame.nodes[v])
                pin_ties.append((v, next_index))
                ends.append(next_index)
                next_index += 1
            else:
                if v in frame.pinned:
                    seen_at_pinned.add(v)
                ends.append(v)
        chains.append(ends)
    if extra:
        coords.append(np.array(extra))
    inner = []
    for m, (a, b) in enumerate(frame.members):
        pa, pb = frame.nodes[a], frame.nodes[b]
        mids = []
        d = int(per_member[m])
        for k in range(1, d):
            inner.append(pa + (pb - pa) * (k / d))
            mids.append(next_index)
            next_index += 1
        chains[m] = [chains[m][0]] + mids + [chains[m][1]]
    if inner:
        coords.append(np.array(inner))
    return np.vstack(coords), chains, pin_ties


def build(frame: Frame, tube: Tube, steel: Steel, *, nonlinear=False, divisions=3,
          offsets=None, fibers=(12, 2), integration_points=3, masses=False, element="force",
          element_iterations=None):
    """Build the model in the OpenSees interpreter (after `wipe`). `nonlinear`: corotational
    geometry and fiber sections (else linear geometry and elastic sections), in `element`
    "force" (forceBeamColumn) or "disp" (dispBeamColumn) beam-columns; `offsets`: added
    to every node's coordinates (the imperfection, rows as `layout`'s); `masses`: lumped
    translational masses from the reference load and self-weight (for `eigen`)."""
    o = ops()
    o.wipe()
    if not os.environ.get("SPRINGGRID_OPENSEES_VERBOSE"):
        o.logFile(os.devnull, "-noEcho")  # OpenSees' own warnings; our results say what failed
    o.model("basic", "-ndm", 3, "-ndf", 6)
    coords, chains, pin_ties = layout(frame, divisions)
    if offsets is not None:
        coords = coords + offsets
    for k, p in enumerate(coords):
        o.node(k + 1, float(p[0]), float(p[1]), float(p[2]))
    for v, flags in frame.supports.items():
        o.fix(v + 1, *flags)
    for v, dup in pin_ties:
        o.equalDOF(v + 1, dup + 1, 1, 2, 3)

    kind = "Corotational" if nonlinear else "Linear"
    o.geomTransf(kind, 1, 0.0, 0.0, 1.0)  # vecxz = global z
    o.geomTransf(kind, 2, 1.0, 0.0, 0.0)  # for members near vertical
    E, G = steel.E_kpa, steel.G_kpa
    A, I, J = tube.area, tube.inertia, tube.polar_inertia
    if nonlinear:
        if steel.elastic:
            o.uniaxialMaterial("Elastic", 1, E)
        elif steel.model == "Steel02":
            o.uniaxialMaterial("Steel02", 1, steel.fy_kpa, E, steel.hardening, 20.0, 0.925,
                               0.15)
        elif steel.model == "Steel01":
            o.uniaxialMaterial("Steel01", 1, steel.fy_kpa, E, steel.hardening)
        else:
            raise ValueError(f"Steel.model must be 'Steel01' or 'Steel02', got {steel.model!r}")
        o.section("Fiber", 1, "-GJ", G * J)
        o.patch("circ", 1, int(fibers[0]), int(fibers[1]), 0.0, 0.0, tube.inner_radius,
                tube.outer_radius, 0.0, 360.0)
        o.beamIntegration("Lobatto", 1, 1, int(integration_points))

    if element not in ELEMENTS:
        raise ValueError(f"element must be one of {sorted(ELEMENTS)}, got {element!r}")
    beam, beam_args = ELEMENTS[element]
    if element_iterations is not None and element == "force":
        # forceBeamColumn's own state determination: (iterations, tolerance), OpenSees'
        # default (10, 1e-12)
        beam_args = tuple(beam_args) + ("-iter", int(element_iterations[0]),
                                         float(element_iterations[1]))
    elements = []
    member_of = []
    weight = np.zeros(len(coords))
    tag = 0
    for m, chain in enumerate(chains):
        axis = coords[chain[-1]] - coords[chain[0]]
        axis = axis / np.linalg.norm(axis)
        transf = 2 if abs(axis[2]) > 0.9 else 1
        for i, j in zip(chain[:-1], chain[1:]):
            tag += 1
            if nonlinear:
                o.element(beam, tag, i + 1, j + 1, transf, 1, *beam_args)
            else:
                o.element("elasticBeamColumn", tag, i + 1, j + 1, A, E, G, J, I, I, transf)
            elements.append(tag)
            member_of.append(m)
            w = A * steel.unit_weight * np.linalg.norm(coords[j] - coords[i])
            weight[i] += w / 2
            weight[j] += w / 2
    if masses:
        load = np.linalg.norm(frame.loads, axis=1)
        m_all = weight.copy()
        m_all[: len(frame.nodes)] += load
        m_all = np.maximum(m_all, 1e-9 * max(m_all.max(), 1.0)) / G_ACC
        for k, mk in enumerate(m_all):
            o.mass(k + 1, mk, mk, mk, 0.0, 0.0, 0.0)
    built = Built(coords=coords, elements=elements, member_of=np.array(member_of),
                  support_tags=[v + 1 for v in frame.supports], node_count=len(coords),
                  divisions=divisions)
    built.weight = weight
    return built


def add_self_weight(built, pattern=2, series=2):
    """A Linear pattern of the lumped self-weight (kN, -z)."""
    o = ops()
    o.timeSeries("Linear", series)
    o.pattern("Plain", pattern, series)
    for k, w in enumerate(built.weight):
        if w > 0:
            o.load(k + 1, 0.0, 0.0, -float(w), 0.0, 0.0, 0.0)


def add_reference_load(frame, pattern=1, series=1, scale=1.0):
    """A Linear pattern of the frame's reference load (load factor 1 = `frame.loads` x
    `scale`)."""
    o = ops()
    o.timeSeries("Linear", series)
    o.pattern("Plain", pattern, series)
    for k, f in enumerate(frame.loads):
        if np.any(f != 0):
            o.load(k + 1, *(float(x) * scale for x in f), 0.0, 0.0, 0.0)


def constraints_for(frame):
    """The constraint handler: pinned joints tie nodes by equalDOF."""
    if not frame.pinned:
        return ("Plain",)
    # Penalty, not Transformation: OpenSees' DisplacementControl misreads the transformed
    # system (the two-bar arch then stalls at 1e-3 of its load); 1e12 kN/m is ~1e6 x a
    # tube's EA/L
    return ("Penalty", 1e12, 1e12)


def analysis_setup(constraints=("Plain",), numberer="RCM", system="UmfPack"):
    """Constraint handler, numberer and linear solver (`system`: an OpenSees system name,
    with its options after a space, e.g. "Mumps")."""
    o = ops()
    o.constraints(*[c if i == 0 else float(c) for i, c in enumerate(constraints)])
    o.numberer(numberer)
    o.system(*system.split())


def displacements(built):
    """(nodes, 3) translations of every model node."""
    o = ops()
    return np.array([o.nodeDisp(k + 1)[:3] for k in range(built.node_count)])


def end_stress(built, tube):
    """Per element, the largest elastic extreme-fibre stress at its two ends, kPa:
    |N| / A + sqrt(My^2 + Mz^2) / W from the local end forces; and that end's N (tension
    positive) and resultant moment M."""
    o = ops()
    A, W = tube.area, tube.section_modulus
    out = np.empty(len(built.elements))
    axial = np.empty(len(built.elements))
    moment = np.empty(len(built.elements))
    for k, tag in enumerate(built.elements):
        f = o.eleResponse(tag, "localForce")
        n1, n2 = abs(f[0]), abs(f[6])
        m1 = (f[4] ** 2 + f[5] ** 2) ** 0.5
        m2 = (f[10] ** 2 + f[11] ** 2) ** 0.5
        s1, s2 = n1 / A + m1 / W, n2 / A + m2 / W
        if s1 >= s2:
            out[k], axial[k], moment[k] = s1, -f[0], m1
        else:
            out[k], axial[k], moment[k] = s2, f[6], m2
    return out, axial, moment
