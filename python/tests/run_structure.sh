#!/usr/bin/env bash
# springgrid.structure's tests (OpenSees through openseespy): builds libspringgrid in release,
# installs Debian's libblas3 and liblapack3 when missing (openseespy's shared library needs
# them), makes a venv under python/.venv-structure with pytest, numpy, matplotlib and
# openseespy (the `[structure]` extra), and runs python/tests/test_structure.py with
# SPRINGGRID_REQUIRE_OPENSEES=1, so a missing OpenSees fails rather than skips.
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

echo "--- pytest: springgrid.structure (OpenSees)"
rc=0
SPRINGGRID_REQUIRE_OPENSEES=1 PYTHONPATH=python "$venv/bin/python" -m pytest -q -rs \
    -p no:cacheprovider python/tests/test_structure.py "$@" || rc=$?
# pytest's 5 ("no tests collected") must not pass silently
if [ "$rc" = 5 ]; then echo "pytest collected no tests"; exit 1; fi
[ "$rc" = 0 ] || exit "$rc"
echo "structure tests passed"
