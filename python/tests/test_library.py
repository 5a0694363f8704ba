"""The library itself: loading, versions, statuses, last error."""

import ctypes
import os

import pytest

import springgrid as sg
from springgrid import _lib


def test_versions():
    assert sg.library_version().count(".") == 2
    assert sg.abi_version() == sg.ABI_VERSION == 5


def test_status_names():
    assert sg.status_name(0) == "SG_OK"
    assert sg.status_name(3) == "SG_INVALID_GEOMETRY"
    assert sg.status_name(7) == "SG_PANIC"
    assert sg.status_name(99) == "SG_UNKNOWN_STATUS"


def test_last_error_is_kept_until_the_next_error():
    with pytest.raises(sg.InvalidArgument):
        sg.Surface.example("patch", 5000, 1)
    msg = sg.last_error_message()
    assert msg
    with sg.Surface.example("patch", 4, 4):
        pass
    assert sg.last_error_message() == msg  # success leaves it


def test_exception_carries_status_and_native_message():
    with pytest.raises(sg.InvalidArgument) as e:
        sg.Surface.example("patch", 5000, 1)
    assert e.value.status == _lib.INVALID_ARGUMENT
    assert e.value.message == sg.last_error_message()
    assert "SG_INVALID_ARGUMENT" in str(e.value)
    assert isinstance(e.value, sg.SpringGridError) and isinstance(e.value, ValueError)


def test_every_header_function_has_a_prototype():
    header = os.path.join(os.path.dirname(__file__), "..", "..", "include", "springgrid.h")
    if not os.path.exists(header):
        pytest.skip("include/springgrid.h not found next to python/")
    import re

    names = set(re.findall(r"^\S.*?\b(sg_\w+)\(", open(header).read(), re.M))
    assert names and names == set(_lib.PROTOTYPES)


def test_struct_sizes_are_plausible():
    # alignment-exact mirrors: the defaults round-trip through the library unchanged
    d = sg.options_defaults()
    assert d["generate"]["n"] == d["generate"]["m"] == 20
    assert d["relax"]["max_iterations"] == 10000
    assert d["relax"]["solver"] == _lib.SOLVERS["multilevel"]
    assert d["generate"]["node_adjustment"]["solver"] == _lib.SOLVERS["verlet"]
    assert d["generate"]["node_adjustment"]["max_iterations"] == 100
    assert d["connect"] == {"pattern": 4, "phase": 1}
    assert ctypes.sizeof(_lib.sg_corners) == 20


def test_search_error_lists_every_place(tmp_path):
    missing = tmp_path / "nowhere" / "libspringgrid.so"
    with pytest.raises(sg.LibraryNotFound) as e:
        _lib.load(env={"SPRINGGRID_LIB": str(missing)}, package_dir=str(tmp_path),
                  find_library=lambda name: None, system_names=["libspringgrid-missing.so"])
    text = str(e.value)
    assert str(tmp_path / _lib._names()[0]) in text  # next to the package
    assert f"SPRINGGRID_LIB={missing}" in text and "no such file" in text
    assert "find_library" in text
    assert "libspringgrid-missing.so" in text  # the system loader path
    assert "cargo build --release -p springgrid-ffi" in text


def test_search_without_env_says_so(tmp_path):
    with pytest.raises(sg.LibraryNotFound, match="SPRINGGRID_LIB \\(not set\\)"):
        _lib.load(env={}, package_dir=str(tmp_path), find_library=lambda name: None,
                  system_names=["libspringgrid-missing.so"])


def test_search_finds_the_env_file():
    path = os.environ.get("SPRINGGRID_LIB")
    if not path:
        pytest.skip("SPRINGGRID_LIB not set")
    lib = _lib.load(env={"SPRINGGRID_LIB": path}, package_dir="/nonexistent")
    assert lib.sg_abi_version() == _lib.ABI_VERSION


def test_search_prefers_the_package_dir(tmp_path):
    path = os.environ.get("SPRINGGRID_LIB")
    if not path:
        pytest.skip("SPRINGGRID_LIB not set")
    os.symlink(os.path.abspath(path), tmp_path / _lib._names()[0])
    lib = _lib.load(env={"SPRINGGRID_LIB": "/nonexistent.so"}, package_dir=str(tmp_path))
    assert lib._name == str(tmp_path / _lib._names()[0])
