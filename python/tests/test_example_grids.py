"""One set of defaults: `generate(Surface.example(name))` takes the example's own edge length,
pattern, topology, corners and trims from the library and gives the command line's grid, bit
for bit (scripts/example_grids.py compares the hashes)."""

import os
import subprocess
import sys

import pytest

import springgrid as sg

sys.path.insert(0, os.path.join(os.path.dirname(__file__), "..", "..", "scripts"))
import example_grids  # noqa: E402

ROOT = os.path.join(os.path.dirname(__file__), "..", "..")


def _cli():
    lib = os.environ.get("SPRINGGRID_LIB")
    for folder in ([os.path.dirname(lib)] if lib else []) + [os.path.join(ROOT, "target", "release")]:
        path = os.path.join(folder, "springgrid")
        if os.path.exists(path):
            return path
    return None


def test_names_and_defaults_come_from_the_library():
    names = sg.example_names()
    assert len(names) == 10 and names[:3] == ["patch", "waist", "sunvalley"]
    assert [sg.example_number(n) for n in names] == list(range(len(names)))
    with pytest.raises(sg.InvalidArgument, match="unknown example 'torus'.*three-sided"):
        sg.example_number("torus")
    d = sg.example_defaults("sunvalley")
    assert d["edge_length"] == sg.example_info("sunvalley").default_edge_length
    assert (d["topology"], d["pattern"], d["corners"], d["trims"]) == ("ring", "m4", None, None)
    c = sg.example_defaults("patch", 30, 20)["corners"]
    assert c == sg.example_info("patch", 30, 20).corners
    trims = sg.example_defaults("patch-outline")["trims"]
    assert len(trims) == 1 and trims[0].kind == "outline" and len(trims[0].points) == 240


def test_the_readme_call_gives_the_examples_grid():
    # The Python README's own call: once n = m = 20, q 0.899; now the example's edge length.
    with sg.Surface.example("sunvalley") as s:
        r = sg.generate(s)
    assert r.report.topology == "ring"
    assert r.quality.q_mean > 0.99, r.quality
    # What the caller gives still wins, and a size given drops the example's.
    with sg.Surface.example("sunvalley") as s:
        r20 = sg.generate(s, n=20, m=20)
    assert (r20.report.n, r20.report.m) == (20, 20)
    with sg.Surface.example("patch-hole") as s:
        untrimmed = sg.generate(s, trims=None)
        trimmed = sg.generate(s)
    assert trimmed.node_count < untrimmed.node_count


def test_every_example_is_the_command_lines_grid(tmp_path):
    cli = _cli()
    if cli is None:
        pytest.skip("no release springgrid binary (cargo build --release -p springgrid-cli)")
    dump = tmp_path / "python_examples.txt"
    lines = []
    for name in sg.example_names():
        with sg.Surface.example(name) as s:
            r = sg.generate(s)
        lines.append(example_grids.dump_line(name, [tuple(p) for p in r.nodes], r.cells))
    # scripts/example_grids.py's VARIANTS: the Sun Valley's own defaults with uniform on.
    assert example_grids.VARIANTS == ["sunvalley+uniform"]
    with sg.Surface.example("sunvalley") as s:
        r = sg.generate(s, uniform=True)
    lines.append(example_grids.dump_line("sunvalley+uniform", [tuple(p) for p in r.nodes], r.cells))
    dump.write_text("\n".join(lines) + "\n")
    p = subprocess.run([sys.executable, os.path.join(ROOT, "scripts", "example_grids.py"),
                        "check", str(dump), "--cli", cli], capture_output=True, text=True)
    assert p.returncode == 0, p.stderr
    assert "10 examples and 1 variant (sunvalley+uniform), the same grid bit for bit" in p.stdout
