"""Uniform member lengths (`generate(uniform=True)`, ABI 5; issue 15): one lattice of equal
cells over a conformal map, cut by the boundary. Off by default; on the Sun Valley at its own
edge length (M4) a cone of -2 lattice units with far more even members than the default
grid; refused with planar quads."""

import inspect

import pytest

import springgrid as sg
from springgrid.options import generate_struct


def test_off_by_default():
    assert sg.defaults()["uniform"] is False
    assert inspect.signature(sg.generate).parameters["uniform"].default is False
    assert sg.options_defaults()["generate"]["uniform"] is False
    assert generate_struct(sg.defaults()).uniform is False
    assert generate_struct(dict(sg.defaults(), uniform=True)).uniform is True


def test_sunvalley_m4_uniform_takes_a_cone_and_evens_the_members():
    with sg.Surface.example("sunvalley") as s:
        plain = sg.generate(s)
        uniform = sg.generate(s, uniform=True)
    assert (plain.report.uniform_turn, plain.report.uniform_beta) == (0, 0.0)  # off: beta 0
    rep = uniform.report
    assert (rep.topology, rep.pattern) == ("ring", "m4")
    assert rep.uniform_turn == -2
    assert rep.uniform_beta == pytest.approx(2 / 3, abs=1e-12)
    assert uniform.quality.singular_vertices == 0 and uniform.quality.q_mean > 0.98
    cv_plain, cv_uniform = sg.schedule(plain).length_cv, sg.schedule(uniform).length_cv
    assert cv_uniform < cv_plain, (cv_uniform, cv_plain)
    assert cv_plain > 0.3 and cv_uniform <= 0.12, (cv_uniform, cv_plain)


def test_a_patch_lattice_is_flat(patch):
    r = sg.generate(patch, edge_length=3.0, uniform=True)
    assert (r.report.topology, r.report.uniform_turn, r.report.uniform_beta) == ("patch", 0, 1.0)


def test_refused_with_planar_and_with_size_control(patch):
    with pytest.raises(sg.InvalidArgument, match="planar.*uniform lengths"):
        sg.generate(patch, edge_length=3.0, pattern="m1", planar=0.001, uniform=True)
    with pytest.raises(sg.InvalidArgument, match="size_control"):
        sg.generate(patch, edge_length=3.0, size_control=True, uniform=True)
    # planar alone is still fine on M1
    r = sg.generate(patch, edge_length=3.0, pattern="m1", planar=0.001)
    assert r.report.uniform_beta == 0.0
