"""Why does a GMNAI run stop? Runs `ultimate_load` on the Sun Valley with a hook that keeps the
last converged states (every model node's displacement, every element's local end forces),
and when the run ends examines them: the members whose interior nodes bow out of their chord
(member buckling, which only a split member can show), the members' axial forces against
their Euler loads pi^2 EI / L^2 (of the member length) and squash loads, where the last step's
displacement increment sits (joints or member interiors, supports), and then replays the
failing step with OpenSees' convergence test printing its norms, OpenSees' own warnings in
a log (a force-based element that cannot find compatible forces says so there).

    python scripts/structure_diagnose.py --tube 180x12 --divisions 3 --out out/diagnose

Writes OUT/state.npz (the last converged states), OUT/opensees.log and, after a stop, OUT/trace.log
(one Newton step traced: `trace`), and a report on stdout.
One OpenSees analysis at a time: it is a single-threaded process."""

from __future__ import annotations

import argparse
import json
import math
import os
import sys
import time

import numpy as np

os.environ["SPRINGGRID_OPENSEES_VERBOSE"] = "1"  # keep OpenSees' log: we point it at a file

import springgrid  # noqa: E402
from springgrid.structure import analysis, model  # noqa: E402
from springgrid.structure import opensees as osb  # noqa: E402


def main(argv=None):
    ap = argparse.ArgumentParser()
    ap.add_argument("--tube", default="180x12")
    ap.add_argument("--divisions", default="3")
    ap.add_argument("--edge-length", type=float, default=2.5)
    ap.add_argument("--out", default="out/diagnose")
    ap.add_argument("--keep", type=int, default=4, help="converged states kept")
    ap.add_argument("--replay-iterations", type=int, default=30)
    ap.add_argument("--kw", default="{}", help="extra ultimate_load keywords, JSON")
    ap.add_argument("--trace-step", type=float, default=0.005,
                    help="the traced displacement-controlled step after a stop (m)")
    ap.add_argument("--trace-iterations", type=int, default=12)
    a = ap.parse_args(argv)
    os.makedirs(a.out, exist_ok=True)
    o = osb.ops()
    log = os.path.join(a.out, "opensees.log")
    o.logFile(log, "-noEcho")
    divisions = a.divisions if a.divisions == "auto" else int(a.divisions)

    with springgrid.Surface.example("sunvalley") as s:
        grid = springgrid.generate(s, pattern="m4", edge_length=a.edge_length)
    frame = model.frame_from_grid(grid, name="sunvalley M4")
    tube = model.Tube.parse(a.tube)

    captured = {}
    real_build = osb.build

    def build(fr, *args, **kw):
        b = real_build(fr, *args, **kw)
        if kw.get("nonlinear"):
            captured["built"], captured["frame"] = b, fr
        return b

    osb.build = build
    states = []
    history = {"load": [], "disp": [], "ncomp": []}  # per step: each member's compression

    def hook(step, load, disp):
        b = captured["built"]
        u = np.array([o.nodeDisp(k + 1) for k in range(b.node_count)])
        f = np.array([o.eleResponse(t, "localForce") for t in b.elements])
        comp = np.zeros(len(captured["frame"].members))
        np.maximum.at(comp, b.member_of, np.maximum(f[:, 0], 0.0))  # f[0] > 0: compression
        history["load"].append(load)
        history["disp"].append(disp)
        history["ncomp"].append(comp)
        states.append({"step": step, "load": load, "disp": disp, "u": u, "f": f,
                       "cpu": time.process_time()})
        del states[:-a.keep]
        print(f"step {step}: load {load:.4f}, displacement {disp:.4f} m, "
              f"cpu {time.process_time():.0f} s", flush=True)

    kw = json.loads(a.kw)
    r = analysis.ultimate_load(frame, tube=tube, divisions=divisions, progress=hook, **kw)
    print(f"ended: {r.stopped_by}, ultimate {r.ultimate_load:.4f} at "
          f"{r.ultimate_displacement:.4f} m, {r.steps} steps, cpu {r.cpu_seconds:.0f} s, "
          f"recoveries {r.recoveries}", flush=True)
    b, fr = captured["built"], captured["frame"]
    np.savez_compressed(os.path.join(a.out, "state.npz"), coords=b.coords,
                        member_of=b.member_of, elements=np.array(b.elements),
                        curve_u=r.displacement, curve_l=r.load,
                        **{f"u{k}": s["u"] for k, s in enumerate(states)},
                        **{f"f{k}": s["f"] for k, s in enumerate(states)},
                        steps=np.array([s["step"] for s in states]))
    examine(o, b, fr, tube, states)
    compression_history(o, fr, tube, history, os.path.join(a.out, "compression.npz"))
    if r.stopped_by == "no_convergence":
        trace(o, r, b, fr, os.path.join(a.out, "trace.log"), a.trace_step, a.trace_iterations)
        replay(o, a, r, b, fr, log)


def chains_of(o, b, members):
    chains = [[] for _ in range(members)]
    for t, m in zip(b.elements, b.member_of):
        i, j = o.eleNodes(t)
        if not chains[m]:
            chains[m] = [i - 1]
        chains[m].append(j - 1)
    return chains


def examine(o, b, fr, tube, states):
    steel = model.Steel()
    last = states[-1]
    x = b.coords + last["u"][:, :3]
    chains = chains_of(o, b, len(fr.members))
    L = fr.member_lengths()
    pe = math.pi ** 2 * steel.E_kpa * tube.inertia / L ** 2
    npl = tube.area * steel.fy_kpa
    f = last["f"]
    # tension positive, mean over the member's elements (end i of each)
    n_el = -f[:, 0]
    N = np.zeros(len(fr.members))
    np.add.at(N, b.member_of, n_el)
    N /= np.bincount(b.member_of, minlength=len(fr.members))
    mom = np.hypot(np.maximum(abs(f[:, 4]), abs(f[:, 10])), np.maximum(abs(f[:, 5]),
                                                                        abs(f[:, 11])))
    M = np.zeros(len(fr.members))
    np.maximum.at(M, b.member_of, mom)
    Z = ((tube.diameter / 1000) ** 3 - (tube.diameter / 1000 - 2 * tube.thickness / 1000) ** 3) / 6
    mpl = Z * steel.fy_kpa
    bow = np.zeros(len(fr.members))
    for m, ch in enumerate(chains):
        p = x[ch]
        c = p[-1] - p[0]
        lc = np.linalg.norm(c)
        c /= lc
        d = p[1:-1] - p[0]
        off = d - np.outer(d @ c, c)
        bow[m] = np.linalg.norm(off, axis=1).max() / L[m] if len(ch) > 2 else 0.0
    lam = L / tube.radius_of_gyration
    print(f"\nmembers: {len(L)}, length {L.min():.2f}..{L.max():.2f} m (mean {L.mean():.2f}); "
          f"slenderness L/i {lam.min():.0f}..{lam.max():.0f}; Npl {npl:.0f} kN, "
          f"Mpl {mpl:.1f} kNm; Euler {pe.min():.0f}..{pe.max():.0f} kN")
    comp = -np.minimum(N, 0)
    print(f"step {last['step']} load {last['load']:.4f}: compression max {comp.max():.0f} kN, "
          f"tension max {np.maximum(N, 0).max():.0f} kN")
    ratio = comp / pe
    print("largest compression / Euler (member: N kN, Pe kN, N/Pe, N/Npl, M/Mpl, bow/L, L):")
    for m in np.argsort(-ratio)[:12]:
        print(f"  {m}: {N[m]:.0f}, {pe[m]:.0f}, {ratio[m]:.3f}, {N[m] / npl:.3f}, "
              f"{M[m] / mpl:.3f}, {bow[m]:.2e}, {L[m]:.2f}  nodes {fr.members[m].tolist()}")
    print("largest bow (interior node off the chord / L):")
    for m in np.argsort(-bow)[:12]:
        print(f"  {m}: bow {bow[m]:.2e}, N {N[m]:.0f}, N/Pe {N[m] / pe[m]:.3f}, "
              f"N/Npl {N[m] / npl:.3f}, M/Mpl {M[m] / mpl:.3f}, L {L[m]:.2f}")
    if len(states) >= 2:
        prev = states[-2]
        du = last["u"][:, :3] - prev["u"][:, :3]
        n = len(fr.nodes)
        # increment at interior nodes relative to the chord's linear interpolation
        rel = np.zeros(len(fr.members))
        for m, ch in enumerate(chains):
            if len(ch) > 2:
                k = len(ch) - 1
                lin = [du[ch[0]] + (du[ch[-1]] - du[ch[0]]) * (i / k) for i in range(1, k)]
                rel[m] = np.linalg.norm(du[ch[1:-1]] - np.array(lin), axis=1).max()
        dn = np.linalg.norm(du, axis=1)
        print(f"last step's increment: largest {dn.max() * 1000:.2f} mm at model node "
              f"{int(dn.argmax())} ({'joint' if dn.argmax() < n else 'interior'}); joints max "
              f"{dn[:n].max() * 1000:.2f} mm; largest member-relative interior move "
              f"{rel.max() * 1000:.3f} mm (member {int(rel.argmax())})")
        supp = np.array(sorted(fr.supports))
        near = np.isin(fr.members, supp).any(axis=1)
        print(f"members at supports: {near.sum()}; their largest N/Pe {ratio[near].max():.3f}, "
              f"largest M/Mpl {(M[near] / mpl).max():.3f}; elsewhere M/Mpl "
              f"{(M[~near] / mpl).max():.3f}")
        dN = N - (-np.zeros_like(N))
        print(f"members with M/Mpl > 0.95: {(M / mpl > 0.95).sum()}, > 1.0: "
              f"{(M / mpl > 1.0).sum()}; with |N|/Npl > 0.5: {(abs(N) / npl > 0.5).sum()}")
        del dN


def compression_history(o, fr, tube, history, path):
    """Each member's largest compression over the run against its Euler load, and the linear
    analysis' sign of its force at the reference load (which members a rule could pick
    before the run)."""
    steel = model.Steel()
    L = fr.member_lengths()
    pe = math.pi ** 2 * steel.E_kpa * tube.inertia / L ** 2
    npl = tube.area * steel.fy_kpa
    lam_bar = np.sqrt(npl / pe)
    nc = np.array(history["ncomp"])
    ratio = nc / pe  # steps x members
    peak = ratio.max(axis=0)
    lin = analysis.linear(fr, tube=tube, divisions=1)
    b = osb.build(fr, tube, steel, nonlinear=False, divisions=1)
    osb.add_reference_load(fr)
    osb.analysis_setup(osb.constraints_for(fr))
    o.test("NormDispIncr", 1e-10, 10)
    o.algorithm("Linear")
    o.integrator("LoadControl", 1.0)
    o.analysis("Static")
    o.analyze(1)
    f = np.array([o.eleResponse(t, "localForce") for t in b.elements])
    lin_comp = f[:, 0] > 0
    np.savez_compressed(path, load=history["load"], disp=history["disp"], ncomp=nc, pe=pe,
                        lam_bar=lam_bar, lin_axial=-f[:, 0])
    print(f"\ncompression over the run ({len(nc)} steps, linear max deflection "
          f"{lin.max_deflection * 1000:.1f} mm at 1 kN/m2):")
    for th in (0.05, 0.1, 0.15, 0.25, 0.5):
        sel = peak > th
        print(f"  members ever above N/Pe {th}: {sel.sum()}; of them lambda_bar > 0.5: "
              f"{(sel & (lam_bar > 0.5)).sum()}, compressed in the linear analysis: "
              f"{(sel & lin_comp).sum()}, both: {(sel & lin_comp & (lam_bar > 0.5)).sum()}")
    print(f"  largest N/Pe {peak.max():.3f} (member {int(peak.argmax())}, lambda_bar "
          f"{lam_bar[peak.argmax()]:.2f}, at step {int(ratio[:, peak.argmax()].argmax()) + 1}); "
          f"members compressed in the linear analysis: {lin_comp.sum()}, with lambda_bar > "
          f"0.5: {(lin_comp & (lam_bar > 0.5)).sum()}")
    for k in range(len(nc)):
        print(f"  step {k + 1}: load {history['load'][k]:.3f}, disp {history['disp'][k]:.3f}, "
              f"max N/Pe {ratio[k].max():.3f}, members > 0.1: {(ratio[k] > 0.1).sum()}, "
              f"> 0.25: {(ratio[k] > 0.25).sum()}")


def trace(o, r, b, fr, path, step, iterations):
    """One displacement-controlled Newton step from the last converged state with the
    convergence test printing every iteration's correction and residual vectors (OpenSees'
    print flag 4), mapped back to model nodes: where Newton's corrections and the
    out-of-balance forces sit, iteration by iteration (an interior node of a split member
    names its member). It fails like the run did, and OpenSees goes back to the last
    converged state."""
    import re

    eq = {}
    for k in range(b.node_count):
        for d, e in enumerate(o.nodeDOFs(k + 1)):
            if e >= 0:
                eq[e] = (k, d)
    interior = {}
    for t, m in zip(b.elements, b.member_of):
        for v in o.eleNodes(t):
            if v - 1 >= len(fr.nodes):
                interior[v - 1] = int(m)
    node, dof = r.control
    o.logFile(path, "-noEcho")
    o.test("EnergyIncr", 1e-12 * fr.span, iterations, 4)
    o.algorithm("Newton")
    sign = 1.0 if o.nodeDisp(node + 1, dof) > 0 else -1.0
    o.integrator("DisplacementControl", node + 1, dof, sign * step)
    ok = o.analyze(1)
    o.logFile(os.devnull, "-noEcho")
    text = open(path).read()
    its = re.findall(r"iteration: (\d+) current EnergyIncr: (\S+) \(max[^\n]*\s*Norm deltaX: "
                     r"(\S+), Norm R: (\S+)\s*deltaX: ([^\n]*)\s*deltaR: ([^\n]*)", text)
    names = "ux uy uz rx ry rz".split()

    def where(e):
        k, d = eq[e]
        return f"{k}{'' if k not in interior else f'(m{interior[k]})'} {names[d]}"

    print(f"\ntrace: a {step} m displacement-controlled Newton step, "
          f"{'converged' if ok == 0 else 'failed'} (log {path}); per iteration: energy, "
          f"|dx|, |R|, the largest corrections and residuals at (model node (member if "
          f"interior), dof)")
    for it, energy, nx, nr, xs, rs in its:
        x, res = np.array(xs.split(), float), np.array(rs.split(), float)
        top_x = [f"{where(e)} {x[e]:.2e}" for e in np.argsort(-np.abs(x))[:3]]
        top_r = [f"{where(e)} {res[e]:.2e}" for e in np.argsort(-np.abs(res))[:3]]
        print(f"  {it}: {float(energy):.2e}, {float(nx):.2e}, {float(nr):.3g} | dx: "
              f"{'; '.join(top_x)} | R: {'; '.join(top_r)}")


def replay(o, a, r, b, fr, log):
    """The failed step again, with the test printing every iteration's norm into the log."""
    span = fr.span
    node, dof = r.control
    tol = 1e-8 * span
    print(f"\nreplay from step {r.steps} (log: {log})", flush=True)
    for test in ("NormDispIncr", "NormUnbalance"):
        for algo, s in (("Newton", 0.0025), ("Newton", 0.0005), ("ModifiedNewton", 0.0005)):
            with open(log, "a") as fh:
                fh.write(f"\n=== replay {test} {algo} displacement control step {s} m ===\n")
            o.logFile(log, "-append", "-noEcho")
            t_tol = tol if test == "NormDispIncr" else 1e-3
            o.test(test, t_tol, a.replay_iterations, 1)
            o.algorithm(algo)
            sign = 1.0 if o.nodeDisp(node + 1, dof) > 0 else -1.0
            o.integrator("DisplacementControl", node + 1, dof, sign * s)
            c0 = time.process_time()
            ok = o.analyze(1)
            print(f"  {test} {algo} dc {s}: {'converged' if ok == 0 else 'failed'} "
                  f"({o.testIter()} iterations, {time.process_time() - c0:.0f} s)", flush=True)
            if ok == 0:
                return


if __name__ == "__main__":
    sys.exit(main())
