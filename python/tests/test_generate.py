"""The pipeline: defaults, options, results, errors, progress and cancellation."""

import inspect
import math

import pytest

import springgrid as sg
from springgrid import _lib


def test_keyword_defaults_are_the_librarys():
    lib = _lib.lib()
    g = lib.sg_generate_options_default()
    sig = inspect.signature(sg.generate).parameters
    assert sig["n"].default == g.n and sig["m"].default == g.m
    assert sig["rho"].default == g.rho
    assert sig["pattern"].default == "m4" and _lib.PATTERNS["m4"] == g.pattern
    assert sig["line_pair"].default == "auto" and sig["phase"].default == "auto"
    assert sig["lines"].default == "blended" and sig["size_control"].default is False
    assert sig["k_g"].default == g.relaxation.coefficients.k_g
    assert sig["k_p"].default == g.relaxation.coefficients.k_p
    assert sig["max_iterations"].default == g.relaxation.max_iterations
    assert sig["node_adjustment_iterations"].default == g.node_adjustment.max_iterations
    assert sig["tolerance"].default == g.relaxation.tolerance
    assert sig["topology"].default == "auto" and _lib.TOPOLOGIES["auto"] == g.topology
    assert sig["ring_grid_edge"].default == g.ring_grid_edge
    assert sig["keep_above"].default == g.filter.keep_above
    assert sig["remove_ears"].default is g.filter.remove_ears
    assert sig["trims"].default is None and sig["anchors"].default is None
    assert sig["input_tolerance"].default == lib.sg_grid_inputs_default().tolerance
    assert sg.defaults() == {k: p.default for k, p in sig.items()
                                         if k not in ("surface", "progress")}
    r = inspect.signature(sg.relax).parameters
    assert sg.defaults("relax") == {k: p.default for k, p in r.items() if k in sg.defaults("relax")}
    assert r["max_iterations"].default == lib.sg_relax_options_default().max_iterations


def test_result_contents(result):
    q = result.quality
    assert q.node_count == len(result.nodes) == result.node_count
    assert q.cell_count == len(result.cells) == len(result.cell_q)
    assert all(len(c) == 3 for c in result.cells)  # M4: triangles
    assert len(result.vertex_delta) == q.node_count
    assert any(d is None for d in result.vertex_delta)  # boundary nodes
    assert all(d is None or d >= 0 for d in result.vertex_delta)
    assert q.q_mean > 0.98 and q.singular_vertices == 0
    assert result.report.pattern == "m4" and result.report.phase in ("rising", "falling")
    assert result.report.iterations == result.report.relaxation.iterations > 0
    assert result.report.residual == result.report.relaxation.residual
    assert len(result.lines) > 0
    assert (result.report.m + 2) * (result.report.n + 2) == q.node_count
    with result.grid() as g:
        again = g.evaluate()
        assert again.q_mean == pytest.approx(q.q_mean, rel=1e-12)


def test_clean_grid_has_no_quality_warnings(result):
    # the default patch grid: no folded or poor cells, on the surface, at its edge length (a
    # step limit, kind 5, would not be a fault of the grid)
    assert [w for w in result.warnings if w.code in (1, 2, 3, 4)] == []
    assert len(result.warnings) == result.report.warnings


def test_unreachable_edge_length_warns(patch):
    r = sg.generate(patch, edge_length=1e9)
    found = [w for w in r.warnings if w.kind == "edge-length"]
    assert len(found) == 1, r.warnings
    w = found[0]
    assert isinstance(w, sg.GridWarning)
    assert w.code == _lib.WARNINGS["edge-length"] == 4
    assert w.message.strip() and str(w) == "edge-length: " + w.message
    assert len(r.warnings) == r.report.warnings
    assert len(r.nodes) > 0  # still a result, not an error
    names = {_lib.lib().sg_warning_name(c).decode(): c for c in _lib.WARNINGS.values()}
    assert names == _lib.WARNINGS


@pytest.mark.parametrize("pattern", ["m1", "m2", "m3", "m4"])
def test_patterns_and_counts(patch, pattern):
    with sg.generate(patch, pattern=pattern, n=6, m=5, max_iterations=20,
                     node_adjustment_iterations=10) as r:
        assert r.report.pattern == pattern and (r.report.n, r.report.m) == (6, 5)
        assert r.report.relaxation.iterations <= 20
        assert r.report.node_adjustment.iterations <= 10


def test_options_are_passed(patch):
    opts = dict(n=6, m=5, max_iterations=10, node_adjustment_iterations=5)
    a = sg.generate(patch, **opts)
    b = sg.generate(patch, line_pair="second", phase="rising", lines="straight",
                    size_control=True, rho=0.05, k_g=290.0, **opts)
    assert b.report.line_pair == "second" and b.report.phase == "rising"
    assert a.report.line_pair == "first"
    corners = sg.example_info("patch", 30, 20).corners
    c = sg.generate(patch, corners=corners, lscm_pins=(corners[0], corners[1]), **opts)
    assert c.quality.node_count == 56


def test_solver_reaches_the_library(patch):
    assert sg.defaults()["solver"] is None and sg.defaults("relax")["solver"] == "multilevel"
    # Each stage keeps its own default unless one solver is given for both.
    from springgrid import options as so
    g = so.generate_struct(sg.defaults())
    assert (g.node_adjustment.solver, g.relaxation.solver) == (0, 2)
    g = so.generate_struct(dict(sg.defaults(), solver="multilevel"))
    assert (g.node_adjustment.solver, g.relaxation.solver) == (2, 2)
    g = so.generate_struct(dict(sg.defaults(), solver="verlet"))
    assert (g.node_adjustment.solver, g.relaxation.solver) == (0, 0)
    v = sg.generate(patch, n=8, m=6).report
    p = sg.generate(patch, n=8, m=6, solver="Projective").report
    assert p.relaxation.iterations > 0 and p.node_adjustment.iterations > 0
    # Different solvers take different step counts to the same residual.
    assert ((p.node_adjustment.iterations, p.relaxation.iterations)
            != (v.node_adjustment.iterations, v.relaxation.iterations))
    for r in (v.relaxation, p.relaxation):
        assert not (r.converged and r.hit_step_limit)
    with pytest.raises(sg.InvalidArgument, match="solver"):
        sg.generate(patch, n=8, m=6, solver="jacobi")


@pytest.mark.parametrize("kw", [
    dict(rho=0.5), dict(rho=0.0), dict(n=0), dict(m=6000), dict(edge_length=-1.0),
    dict(edge_length=math.nan), dict(k_g=-1.0), dict(drag=math.inf),
    dict(corners=[0, 0, 1, 2]), dict(lscm_pins=(1, 1)), dict(tolerance=-1.0),
    dict(ring_grid_edge=-1.0), dict(ring_grid_edge=math.nan), dict(keep_above=0.1),
    dict(input_tolerance=-1.0),
])
def test_bad_option_values_are_invalid_argument(patch, kw):
    with pytest.raises(sg.InvalidArgument) as e:
        sg.generate(patch, **kw)
    assert e.value.status == 2 and e.value.message


@pytest.mark.parametrize("kw", [dict(pattern="m5"), dict(phase="up"), dict(line_pair="third"),
                                dict(lines="wavy"), dict(corners=[1, 2, 3]), dict(n=-1),
                                dict(topology="torus")])
def test_bad_option_names_are_invalid_argument(patch, kw):
    with pytest.raises(sg.InvalidArgument):
        sg.generate(patch, **kw)


def test_progress_sees_every_stage(patch):
    calls = []
    sg.generate(patch, n=5, m=5, max_iterations=5, node_adjustment_iterations=3,
                progress=lambda *a: calls.append(a))
    stages = [s for s, i, _ in calls if i == 0]
    assert stages == ["parameterization", "initial_grid", "node_adjustment", "connection",
                      "relaxation", "quality"]
    assert any(s == "relaxation" and i > 0 and r > 0 for s, i, r in calls)


@pytest.mark.parametrize("at", [1, 5])
def test_cancel_by_returning_false(patch, at):
    calls = []

    def progress(stage, it, res):
        calls.append(stage)
        return len(calls) < at

    with pytest.raises(sg.Cancelled) as e:
        sg.generate(patch, n=5, m=5, progress=progress)
    assert len(calls) == at and e.value.status == 5
    assert e.value.message == sg.last_error_message()


def test_exception_in_callback_is_reraised(patch):
    class Boom(Exception):
        pass

    def progress(stage, it, res):
        if it == 2:
            raise Boom("from the callback")

    with pytest.raises(Boom, match="from the callback"):
        sg.generate(patch, n=5, m=5, progress=progress)
    # the library is still usable and the next run is clean
    assert sg.generate(patch, n=5, m=5, max_iterations=5).quality.node_count == 49


def test_keyboard_interrupt_cancels_cleanly(patch):
    seen = []

    def progress(stage, it, res):
        seen.append(it)
        if stage == "relaxation" and it == 3:
            raise KeyboardInterrupt

    with pytest.raises(KeyboardInterrupt):
        sg.generate(patch, n=5, m=5, progress=progress)
    assert seen[-1] == 3  # stopped right there, within one step


def test_relax_progress_and_cancel(patch, result):
    with result.grid() as g:
        with pytest.raises(sg.Cancelled):
            sg.relax(patch, g, progress=lambda *a: False)
        with pytest.raises(ZeroDivisionError):
            sg.relax(patch, g, progress=lambda s, i, r: 1 / 0 if i == 1 else True)
        its = []
        _, rep = sg.relax(patch, g, max_iterations=3, progress=lambda s, i, r: its.append(i))
        assert its[0] == 0 and rep.iterations == its[-1] <= 3


def test_progress_must_be_callable(patch):
    with pytest.raises(TypeError):
        sg.generate(patch, progress=42)


def test_real_sigint_during_a_long_solve_cancels_it():
    """Ctrl-C while the native solver runs: the always-installed callback receives the
    KeyboardInterrupt at the next step, cancels, and it is re-raised after the call."""
    import os
    import signal
    import threading
    import time

    if threading.current_thread() is not threading.main_thread() or os.name != "posix":
        pytest.skip("needs the main thread and POSIX signals")
    with sg.Surface.example("patch") as s:
        timer = threading.Timer(0.3, os.kill, (os.getpid(), signal.SIGINT))
        start = time.monotonic()
        timer.start()
        try:
            with pytest.raises(KeyboardInterrupt):
                sg.generate(s, n=80, m=80, tolerance=0.0, max_iterations=10**6)
        finally:
            timer.cancel()
        assert time.monotonic() - start < 30
        assert sg.generate(s, n=4, m=4, max_iterations=3).quality.node_count == 36
