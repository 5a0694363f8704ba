#!/usr/bin/env bash
# springgrid.structure's tests (OpenSees through openseespy): builds libspringgrid in release,
# installs Debian's libblas3 and liblapack3 when missing (openseespy's shared library needs
# them), makes a venv under python/.venv-structure with pytest, numpy, matplotlib and
# openseespy (the `[structure]` extra), and runs python/tests/test_structure.py with
# SPRINGGRID_REQUIRE_OPENSEES=1, so a missing OpenSees fails rather than skips.
#
# OpenBLAS: Debian's libopenblas0-serial is fetched with `apt-get download` (not installed:
# the system's libblas.so.3 alternative stays as it is) and its openblas-serial/ libraries
# unpacked into $venv/lib/openblas-serial, once (skipped when there). springgrid.structure
# preloads them before openseespy (see springgrid/structure/opensees.py), which makes the
# Sun Valley's GMNAI faster with the same results. Without apt-get or a network the step is
# skipped with a warning and OpenSees keeps the system BLAS; SPRINGGRID_OPENBLAS=none skips
# it too. When the libraries are there, SPRINGGRID_REQUIRE_OPENBLAS=1 makes the preload test
# fail rather than skip.
#
# Usage: bash python/tests/run_structure.sh [pytest args]
set -euo pipefail
cd "$(dirname "$0")/../.."

cargo build --release --locked --quiet -p springgrid-ffi
target=$(cargo metadata --format-version 1 --no-deps --locked \
    | sed -n 's/.*"target_directory":"\([^"]*\)".*/\1/p')
export SPRINGGRID_LIB="$target/release/libspringgrid.so"
test -f "$SPRINGGRID_LIB"

have_lib() { ldconfig -p 2>/dev/null | grep -q "$1"; }
if ! have_lib libblas.so.3 || ! have_lib liblapack.so.3; then
    apt-get update -qq && apt-get install -y -qq libblas3 liblapack3
fi

python=${PYTHON:-python3}
venv=python/.venv-structure
[ -x "$venv/bin/python" ] || "$python" -m venv "$venv"
"$venv/bin/python" -m pip install --quiet --disable-pip-version-check pytest numpy matplotlib \
    openseespy
"$venv/bin/python" -c 'import openseespy.opensees' >/dev/null

# OpenBLAS (serial) into the venv, from the .deb, without installing it
openblas="$venv/lib/openblas-serial"
fetch_openblas() {
    command -v apt-get >/dev/null && command -v dpkg-deb >/dev/null || return 1
    have_lib libgfortran.so.5 || apt-get install -y -qq libgfortran5 || return 1
    local tmp
    tmp=$(mktemp -d)
    # apt-get download writes to the working directory; as root it warns that _apt cannot
    # reach it (harmless)
    ( cd "$tmp" && { apt-get download libopenblas0-serial 2>/dev/null \
        || { apt-get update -qq && apt-get download libopenblas0-serial 2>/dev/null; }; } ) \
        && dpkg-deb -x "$tmp"/libopenblas0-serial_*.deb "$tmp/root" \
        && src=$(find "$tmp/root" -type d -name openblas-serial | head -n 1) \
        && [ -n "$src" ] && [ -f "$src/libblas.so.3" ] && [ -f "$src/liblapack.so.3" ] \
        && rm -rf "$openblas.new" && cp -a "$src" "$openblas.new" \
        && rm -rf "$openblas" && mv "$openblas.new" "$openblas"
    local rc=$?
    rm -rf "$tmp"
    return $rc
}
if [ "${SPRINGGRID_OPENBLAS:-}" = none ]; then
    echo "SPRINGGRID_OPENBLAS=none: OpenSees on the system BLAS"
elif [ -f "$openblas/libblas.so.3" ] && [ -f "$openblas/liblapack.so.3" ]; then
    export SPRINGGRID_REQUIRE_OPENBLAS=1
elif fetch_openblas; then
    echo "OpenBLAS (libopenblas0-serial) unpacked into $openblas"
    export SPRINGGRID_REQUIRE_OPENBLAS=1
else
    echo "warning: could not fetch libopenblas0-serial; OpenSees keeps the system BLAS"
fi

echo "--- pytest: springgrid.structure (OpenSees)"
rc=0
SPRINGGRID_REQUIRE_OPENSEES=1 PYTHONPATH=python "$venv/bin/python" -m pytest -q -rs \
    -p no:cacheprovider python/tests/test_structure.py "$@" || rc=$?
# pytest's 5 ("no tests collected") must not pass silently
if [ "$rc" = 5 ]; then echo "pytest collected no tests"; exit 1; fi
[ "$rc" = 0 ] || exit "$rc"
echo "structure tests passed"
