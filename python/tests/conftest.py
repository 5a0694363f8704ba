"""Shared fixtures: the named test meshes and one generated grid on the patch example."""

import pytest

import springgrid as sg

# Must match ffi/src/tests/c_dump.rs: the patch at 30 x 20, edge length 3, other defaults.
DUMP_NU, DUMP_NV, DUMP_EDGE = 30, 20, 3.0


def square(n=3, h=1.0):
    """An (n+1) x (n+1) vertex flat square, 2 n^2 counter-clockwise triangles (seen from +z)."""
    pos = [(i * h, j * h, 0.0) for j in range(n + 1) for i in range(n + 1)]
    tri = []
    for j in range(n):
        for i in range(n):
            a, b = j * (n + 1) + i, j * (n + 1) + i + 1
            c, d = b + n + 1, a + n + 1
            tri += [(a, b, c), (a, c, d)]
    return pos, tri


@pytest.fixture
def patch():
    with sg.Surface.example("patch", DUMP_NU, DUMP_NV) as s:
        yield s


@pytest.fixture(scope="session")
def result():
    with sg.Surface.example("patch", DUMP_NU, DUMP_NV) as s:
        return sg.generate(s, edge_length=DUMP_EDGE)
