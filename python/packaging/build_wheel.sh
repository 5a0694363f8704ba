#!/usr/bin/env bash
# Builds the Linux wheel of the Python package with libspringgrid inside:
#   1. `pip wheel ./python` (python/setup.py runs `cargo build --release --locked -p
#      springgrid-ffi` and puts target/release/libspringgrid.so next to the modules): a
#      py3-none-linux_<arch> wheel;
#   2. auditwheel (from PyPI, in a tool venv) checks the library's external symbols, strips its
#      debug info and retags the wheel with the manylinux tag it really satisfies (the oldest
#      glibc whose symbol versions it uses: cargo's build on this glibc 2.36 machine gives
#      manylinux_2_35, for hypot@GLIBC_2.35).
# --glibc 2.17 links against an older glibc instead: cargo-zigbuild and ziglang (both from
# PyPI) build the library for <arch>-unknown-linux-gnu.2.17, and the wheel is
# manylinux_2_17 (manylinux2014: every Linux of the last decade). That is a second release
# build of the whole dependency tree in its own target folder (about 3 CPU-minutes), so the
# tests use the default.
# The wheel runs on any Python >= 3.8 (ctypes, no Python ABI) of that OS and architecture.
#
# Usage: bash python/packaging/build_wheel.sh [--out DIR] [--glibc X.Y] [--no-audit]
#   --out DIR    where the wheel goes (default: python/dist); prints its path last
#   --glibc X.Y  build the library against glibc X.Y with cargo-zigbuild (e.g. 2.17, 2.28)
#   --no-audit   skip auditwheel: keep the linux_<arch> wheel (unstripped; for machines
#                without PyPI)
# Environment: PYTHON (default python3); SPRINGGRID_WHEEL_LIB, a prebuilt library instead of
# cargo's (see python/setup.py).
set -euo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
repo="$(cd "$here/../.." && pwd)"
out="$repo/python/dist"
audit=1
glibc=""
while [ $# -gt 0 ]; do
    case "$1" in
        --out) out="$2"; shift ;;
        --glibc) glibc="$2"; shift ;;
        --no-audit) audit=0 ;;
        -h|--help) sed -n '2,25p' "$0"; exit 0 ;;
        *) echo "build_wheel.sh: unknown argument '$1' (try --help)" >&2; exit 2 ;;
    esac
    shift
done
die() { echo "build_wheel.sh: error: $*" >&2; exit 1; }
[ "$(uname -s)" = Linux ] || die "this is the Linux build; on macOS run build_wheel_macos.sh, on Windows build_wheel.ps1"
python=${PYTHON:-python3}
command -v "$python" >/dev/null || die "$python not found (set PYTHON)"
mkdir -p "$out"
out="$(cd "$out" && pwd)"
raw="$(mktemp -d)"
trap 'rm -rf "$raw"' EXIT

tools="$repo/python/.venv-wheel-tools"
tool_venv() { # pip-installs its arguments into the tool venv unless their commands are there
    [ -x "$tools/bin/python" ] || "$python" -m venv "$tools"
    "$tools/bin/python" -m pip install --quiet --disable-pip-version-check "$@"
}

if [ -n "$glibc" ]; then
    [[ "$glibc" =~ ^2\.[0-9]+$ ]] || die "--glibc wants a glibc version such as 2.17, not '$glibc'"
    [ -x "$tools/bin/cargo-zigbuild" ] && [ -x "$tools/bin/python-zig" ] || tool_venv cargo-zigbuild ziglang
    triple="$(uname -m)-unknown-linux-gnu"
    echo "--- cargo zigbuild --release --target $triple.$glibc -p springgrid-ffi"
    (cd "$repo" && PATH="$tools/bin:$PATH" cargo zigbuild --release --locked -p springgrid-ffi --target "$triple.$glibc")
    target_dir="$(cd "$repo" && cargo metadata --format-version 1 --no-deps --locked | sed -n 's/.*"target_directory":"\([^"]*\)".*/\1/p')"
    export SPRINGGRID_WHEEL_LIB="$target_dir/$triple/release/libspringgrid.so"
fi

rm -rf "$repo/python/build"  # setuptools keeps build/lib between builds: no stale module in the wheel
echo "--- pip wheel ./python (cargo build --release -p springgrid-ffi inside)"
"$python" -m pip wheel --quiet --disable-pip-version-check --no-deps -w "$raw" "$repo/python"
wheel=("$raw"/springgrid-*.whl)
[ -f "${wheel[0]}" ] || die "pip wheel produced no wheel in $raw"
case "${wheel[0]}" in
    *-none-any.whl) die "pip made a pure wheel (${wheel[0]##*/}): setup.py's platform wheel was not used" ;;
esac

if [ "$audit" = 0 ]; then
    rm -f "$out"/springgrid-*.whl
    cp "${wheel[0]}" "$out/"
    echo "$out/$(basename "${wheel[0]}")"
    exit 0
fi

echo "--- auditwheel repair --strip (auditwheel and patchelf from PyPI)"
[ -x "$tools/bin/auditwheel" ] && [ -x "$tools/bin/patchelf" ] || tool_venv "auditwheel>=6" patchelf
PATH="$tools/bin:$PATH" auditwheel show "${wheel[0]}"
rm -f "$out"/springgrid-*.whl
PATH="$tools/bin:$PATH" auditwheel repair --strip -w "$out" "${wheel[0]}" >/dev/null 2>"$raw/repair.log" \
    || { cat "$raw/repair.log" >&2; die "auditwheel repair failed"; }
repaired=("$out"/springgrid-*manylinux*.whl)
[ -f "${repaired[0]}" ] || { cat "$raw/repair.log" >&2; die "auditwheel wrote no manylinux wheel to $out"; }
echo "${repaired[0]}"
