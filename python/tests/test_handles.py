"""Handles are freed exactly once: by close(), a with block or the garbage collector."""

import gc
import weakref

import pytest

import springgrid as sg


def test_context_manager_and_close_twice():
    with sg.Surface.example("patch", 4, 4) as s:
        assert not s.closed
    assert s.closed
    s.close()  # no double free
    s.close()
    assert not s._finalizer.alive


def test_closed_handle_use_raises():
    s = sg.Surface.example("patch", 4, 4)
    s.close()
    for use in (lambda: s.vertex_count, lambda: s.positions, lambda: s.lscm(),
                lambda: sg.generate(s), lambda: sg.flatten(s)):
        with pytest.raises(sg.ClosedError, match="closed"):
            use()
    with pytest.raises(sg.ClosedError):
        with s:
            pass
    assert "closed" in repr(s)


def test_gc_frees_once():
    s = sg.Surface.example("patch", 4, 4)
    fin = s._finalizer
    ref = weakref.ref(s)
    del s
    gc.collect()
    assert ref() is None and not fin.alive


def test_results_outlive_their_surface():
    with sg.Surface.example("patch", 12, 8) as s:
        r = sg.generate(s, n=4, m=4, max_iterations=5)
        p = s.lscm()
    g = r.grid()
    r.close()
    assert g.node_count == 36 and len(p.uv) == 13 * 9
    with pytest.raises(sg.ClosedError):
        r.grid()
    g.close()
    p.close()
    assert r.quality.node_count == 36  # copied-out data stays


def test_every_handle_kind_closes():
    with sg.Surface.example("patch", 8, 8) as s:
        with s.lscm() as p:
            with sg.initial_grid(s, p.uv, n=3, m=3) as ig:
                with ig.connect() as g:
                    pass
                assert g.closed
            with pytest.raises(sg.ClosedError):
                ig.rows
        with pytest.raises(sg.ClosedError):
            p.pins
