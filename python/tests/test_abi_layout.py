"""The ctypes structs have the C compiler's layout: sizeof, and offsetof of every field, of
every struct of include/springgrid.h, compared with ctypes.sizeof and the fields' offsets."""

import ctypes
import os
import shutil
import subprocess

import pytest

from springgrid import _lib

ROOT = os.path.abspath(os.path.join(os.path.dirname(__file__), "..", ".."))
HEADER = os.path.join(ROOT, "include", "springgrid.h")


def structs():
    return {name: cls for name, cls in vars(_lib).items()
            if isinstance(cls, type) and issubclass(cls, ctypes.Structure)
            and name.startswith("sg_")}


def c_program():
    lines = ["#include <stddef.h>", "#include <stdio.h>", '#include "springgrid.h"',
             "int main(void) {"]
    for name, cls in sorted(structs().items()):
        lines.append(f'    printf("{name} size %zu\\n", sizeof({name}));')
        for field, _ in cls._fields_:
            lines.append(f'    printf("{name} {field} %zu\\n", offsetof({name}, {field}));')
    lines += ["    return 0;", "}"]
    return "\n".join(lines) + "\n"


def python_layout():
    out = {}
    for name, cls in structs().items():
        out[(name, "size")] = ctypes.sizeof(cls)
        for field, _ in cls._fields_:
            out[(name, field)] = getattr(cls, field).offset
    return out


def test_every_header_struct_is_mirrored():
    if not os.path.exists(HEADER):
        pytest.skip("include/springgrid.h not found next to python/")
    import re

    text = open(HEADER).read()
    # `typedef struct { ... } sg_name;` (the opaque handles are `typedef struct sg_x sg_x;`)
    names = set(re.findall(r"^typedef struct \{.*?^\} (sg_\w+);", text, re.M | re.S))
    assert names and names == set(structs())


def test_layouts_match_the_c_compiler(tmp_path):
    cc = shutil.which("gcc") or shutil.which("cc")
    if cc is None:
        pytest.skip("no C compiler (gcc) on PATH")
    if not os.path.exists(HEADER):
        pytest.skip("include/springgrid.h not found next to python/")
    src = tmp_path / "layout.c"
    src.write_text(c_program())
    exe = tmp_path / "layout"
    p = subprocess.run([cc, "-std=c11", "-Wall", "-Werror", "-I", os.path.dirname(HEADER),
                        str(src), "-o", str(exe)], capture_output=True, text=True)
    assert p.returncode == 0, p.stderr
    run = subprocess.run([str(exe)], capture_output=True, text=True, check=True)
    c = {}
    for line in run.stdout.splitlines():
        name, field, value = line.split()
        c[(name, field)] = int(value)
    py = python_layout()
    assert set(c) == set(py)
    wrong = {k: (c[k], py[k]) for k in c if c[k] != py[k]}
    assert not wrong, f"(C, ctypes) differ: {wrong}"
    # the ABI 2 additions are among them
    for k in [("sg_generate_options", "filter"), ("sg_generate_report", "topology"),
              ("sg_grid_inputs", "tolerance"), ("sg_filter_options", "cut_corners")]:
        assert k in c
