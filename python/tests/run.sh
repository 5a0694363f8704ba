#!/usr/bin/env bash
# The Python binding's tests: builds libspringgrid in release, makes a venv under python/.venv
# with pytest, numpy and rhino3dm (a failed rhino3dm install skips the .3dm tests with the
# reason), installs the package editable, and runs pytest with SPRINGGRID_LIB set. The no-numpy
# path runs inside the same session (tests/test_no_numpy.py hides numpy), and once more in a
# venv without numpy at all.
#
# Usage: bash python/tests/run.sh [pytest args]
set -euo pipefail
cd "$(dirname "$0")/../.."

cargo build --release --locked --quiet -p springgrid-ffi -p springgrid-cli
target=$(cargo metadata --format-version 1 --no-deps --locked \
    | sed -n 's/.*"target_directory":"\([^"]*\)".*/\1/p')
export SPRINGGRID_LIB="$target/release/libspringgrid.so"
test -f "$SPRINGGRID_LIB"

python=${PYTHON:-python3}
venv=python/.venv
[ -x "$venv/bin/python" ] || "$python" -m venv "$venv"
pip=("$venv/bin/python" -m pip install --quiet --disable-pip-version-check)
"${pip[@]}" pytest numpy
"${pip[@]}" rhino3dm || echo "warning: pip could not install rhino3dm; the .3dm tests will be skipped"
"${pip[@]}" --no-build-isolation -e python 2>/dev/null || "${pip[@]}" -e python

run_pytest() {
    # pytest's 5 ("no tests collected") must not pass silently
    local rc=0
    "$@" || rc=$?
    if [ "$rc" = 5 ]; then echo "pytest collected no tests"; exit 1; fi
    [ "$rc" = 0 ] || exit "$rc"
}

echo "--- pytest (numpy and rhino3dm installed)"
run_pytest "$venv/bin/python" -m pytest -q -rs python/tests "$@"

echo "--- pytest without numpy installed"
bare=python/.venv-bare
[ -x "$bare/bin/python" ] || "$python" -m venv "$bare"
"$bare/bin/python" -m pip install --quiet --disable-pip-version-check pytest
"$bare/bin/python" -c 'import numpy' 2>/dev/null && { echo "numpy in the bare venv"; exit 1; }
PYTHONPATH=python run_pytest "$bare/bin/python" -m pytest -q -rs -p no:cacheprovider \
    python/tests/test_surface.py python/tests/test_generate.py python/tests/test_no_numpy.py \
    python/tests/test_handles.py python/tests/test_c_dump.py python/tests/test_rings_trims.py \
    python/tests/test_abi_layout.py python/tests/test_library.py "$@"
echo "Python tests passed"
