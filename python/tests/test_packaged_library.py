"""The wheel's layout: a library next to the package is the one loaded (springgrid/_lib.py)."""

import os
import shutil

import springgrid as sg
from springgrid import _lib


def test_library_next_to_the_package_wins(tmp_path):
    # the wheel puts libspringgrid beside the modules; it is loaded before SPRINGGRID_LIB
    name = _lib._names()[0]
    shutil.copy(sg.library_path(), tmp_path / name)
    lib = _lib.load(env={"SPRINGGRID_LIB": str(tmp_path / "elsewhere" / name)},
                    package_dir=str(tmp_path), find_library=lambda n: None, system_names=[])
    assert os.path.realpath(lib._name) == os.path.realpath(tmp_path / name)
    assert lib.sg_abi_version() == _lib.ABI_VERSION
    assert lib.sg_version().decode() == sg.library_version()


def test_without_a_packaged_library_springgrid_lib_is_used(tmp_path):
    lib = _lib.load(env={"SPRINGGRID_LIB": sg.library_path()}, package_dir=str(tmp_path),
                    find_library=lambda n: None, system_names=[])
    assert os.path.realpath(lib._name) == os.path.realpath(sg.library_path())


def test_the_message_names_the_wheel(tmp_path):
    try:
        _lib.load(env={}, package_dir=str(tmp_path), find_library=lambda n: None,
                  system_names=[])
    except sg.LibraryNotFound as e:
        assert "wheel" in str(e) and "build_wheel.sh" in str(e)
    else:
        raise AssertionError("no LibraryNotFound")
