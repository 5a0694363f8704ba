"""The springgrid wheel: the ctypes package plus libspringgrid, as a platform wheel.

The Python code is pure, but the wheel carries a native library, so it is tagged
`py3-none-<platform>` (any Python 3, no Python ABI used, one OS and architecture) and installs
into platlib. `build_py` puts the library next to the modules (springgrid/_lib.py looks there
first), so an installed wheel needs no SPRINGGRID_LIB or LD_LIBRARY_PATH.

Where the library comes from:
- SPRINGGRID_WHEEL_LIB=/path/to/libspringgrid.so|.dylib|springgrid.dll: that file (the macOS
  and Windows scripts under packaging/ pass a universal dylib or a cross-built DLL this way);
- otherwise `cargo build --release --locked -p springgrid-ffi` in the checkout around this
  folder, and the library from its target directory.
SPRINGGRID_WHEEL_PLAT=<platform tag> (e.g. macosx_11_0_universal2) replaces the platform tag
that bdist_wheel would guess from the running interpreter.

An editable install (`pip install -e python`) copies nothing: it uses the library found at run
time (SPRINGGRID_LIB, the loader path), as before. Build the wheel with `pip wheel ./python`
or python/packaging/build_wheel.sh (Linux, then auditwheel), build_wheel_macos.sh,
build_wheel.ps1.
"""

import json
import os
import subprocess
import sys

from setuptools import Distribution, setup
from setuptools.command.build_py import build_py

try:  # setuptools >= 70.1 (what pyproject.toml asks a build to use)
    from setuptools.command.bdist_wheel import bdist_wheel
except ImportError:  # an older setuptools without build isolation: wheel's, if installed
    try:
        from wheel.bdist_wheel import bdist_wheel
    except ImportError:
        bdist_wheel = None

HERE = os.path.dirname(os.path.abspath(__file__))
REPO = os.path.dirname(HERE)


def library_file_name(platform=None):
    """The library's file name on `platform` (sys.platform by default)."""
    platform = platform or sys.platform
    if platform == "darwin":
        return "libspringgrid.dylib"
    if platform == "win32":
        return "springgrid.dll"
    return "libspringgrid.so"


def _cargo_library():
    """Builds libspringgrid in release with cargo and returns its path."""
    if not os.path.exists(os.path.join(REPO, "Cargo.toml")):
        raise SystemExit(
            f"springgrid wheel: no Cargo.toml in {REPO}: build the wheel from a springgrid "
            "checkout, or set SPRINGGRID_WHEEL_LIB to a built libspringgrid"
        )
    cargo = ["cargo", "build", "--release", "--locked", "-p", "springgrid-ffi"]
    try:
        subprocess.check_call(cargo, cwd=REPO)
        meta = subprocess.check_output(
            ["cargo", "metadata", "--format-version", "1", "--no-deps", "--locked"], cwd=REPO
        )
    except FileNotFoundError:
        raise SystemExit(
            "springgrid wheel: cargo not found: install Rust (https://rustup.rs) or set "
            "SPRINGGRID_WHEEL_LIB to a built libspringgrid"
        )
    target = json.loads(meta)["target_directory"]
    return os.path.join(target, "release", library_file_name())


def wheel_library():
    """The library file the wheel carries (see the module docstring)."""
    given = os.environ.get("SPRINGGRID_WHEEL_LIB")
    path = given or _cargo_library()
    if not os.path.isfile(path):
        what = "SPRINGGRID_WHEEL_LIB" if given else "cargo build"
        raise SystemExit(f"springgrid wheel: {what} gave no library file at {path}")
    name = os.path.basename(path)
    if name not in {library_file_name(p) for p in ("linux", "darwin", "win32")}:
        raise SystemExit(
            f"springgrid wheel: {path} is not named libspringgrid.so, libspringgrid.dylib or "
            "springgrid.dll (springgrid/_lib.py looks for those names)"
        )
    return path


class BinaryDistribution(Distribution):
    """A distribution with a native part: bdist_wheel then makes a non-pure, platlib wheel."""

    def has_ext_modules(self):
        return True


class BuildPyWithLibrary(build_py):
    """build_py, then the library copied into build_lib/springgrid/ (not for editable installs)."""

    def run(self):
        super().run()
        if getattr(self, "editable_mode", False):
            return
        src = wheel_library()
        dst = os.path.join(self.build_lib, "springgrid", os.path.basename(src))
        self.copy_file(src, dst, preserve_mode=True)


commands = {"build_py": BuildPyWithLibrary}

if bdist_wheel is not None:

    class PlatformWheel(bdist_wheel):
        """Tagged py3-none-<platform>: any Python 3 (ctypes only), this platform's library."""

        def finalize_options(self):
            plat = os.environ.get("SPRINGGRID_WHEEL_PLAT")
            if plat and self.plat_name is None:
                self.plat_name = plat
            super().finalize_options()
            self.root_is_pure = False

        def get_tag(self):
            _, _, plat = super().get_tag()
            return "py3", "none", plat

    commands["bdist_wheel"] = PlatformWheel

setup(distclass=BinaryDistribution, cmdclass=commands)
