"""Python's results equal the Rust API's bit for bit: the dump of tests/c/test_api.c, written
from Python and checked by the Rust test `c_dump_matches_rust_api`."""

import os
import shutil
import struct
import subprocess

import pytest

from conftest import DUMP_NU, DUMP_NV  # noqa: F401 - the result fixture uses them

ROOT = os.path.abspath(os.path.join(os.path.dirname(__file__), "..", ".."))
NAN = float("nan")


def bits(x):
    return struct.pack(">d", float(NAN if x is None else x)).hex()


def dump(r):
    """The format of dump_generate in tests/c/test_api.c."""
    q, rep = r.quality, r.report
    out = [f"nodes {len(r.nodes)}"]
    out += [" ".join(bits(v) for v in p) for p in r.nodes]
    out.append(f"cells {len(r.cells)}")
    out += [" ".join(str(v) for v in list(c) + [0xFFFFFFFF] * (4 - len(c))) for c in r.cells]
    out.append(f"q {len(r.cell_q)}")
    out += [bits(v) for v in r.cell_q]
    out.append(f"delta {len(r.vertex_delta)}")
    out += ["none" if d is None else bits(d) for d in r.vertex_delta]
    out.append(f"summary {bits(q.q_mean)} {bits(q.q_std)} {bits(q.delta_mean)} "
               f"{bits(q.edge_length_mean)} {q.singular_vertices}")
    out.append(f"iterations {rep.node_adjustment.iterations} {bits(rep.node_adjustment.residual)} "
               f"{rep.relaxation.iterations} {bits(rep.relaxation.residual)}")
    return "\n".join(out) + "\n"


def run_rust_check(cargo, path):
    """`SPRINGGRID_C_DUMP=path cargo test ... c_dump_matches_rust_api`, as tests/c/run.sh."""
    return subprocess.run(
        [cargo, "test", "--release", "--locked", "--quiet", "-p", "springgrid-ffi", "--lib",
         "--", "--exact", "tests::c_dump::c_dump_matches_rust_api"],
        cwd=ROOT, env=dict(os.environ, SPRINGGRID_C_DUMP=str(path)),
        capture_output=True, text=True)


def test_dump_matches_rust_api(result, tmp_path):
    cargo = shutil.which("cargo")
    if cargo is None:
        pytest.skip("cargo is not on PATH: cannot run the Rust test c_dump_matches_rust_api")
    if not os.path.exists(os.path.join(ROOT, "ffi", "src", "tests", "c_dump.rs")):
        pytest.skip("the springgrid workspace (ffi/src/tests/c_dump.rs) is not next to python/")
    path = tmp_path / "py_dump.txt"
    path.write_text(dump(result))
    p = run_rust_check(cargo, path)
    assert p.returncode == 0, p.stdout + p.stderr
    assert "1 passed" in p.stdout, "the Rust test did not run:\n" + p.stdout  # not filtered away


def test_dump_detects_a_difference(result, tmp_path):
    """The comparison is not vacuous: one changed bit fails it."""
    cargo = shutil.which("cargo")
    if cargo is None:
        pytest.skip("cargo is not on PATH")
    lines = dump(result).splitlines(True)
    lines[1] = "0" * 16 + lines[1][16:]  # node 0's x
    path = tmp_path / "bad.txt"
    path.write_text("".join(lines))
    assert run_rust_check(cargo, path).returncode != 0
