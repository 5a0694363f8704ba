#!/usr/bin/env bash
# The Python binding's tests: builds libspringgrid in release, makes a venv under python/.venv
# with pytest, numpy, rhino3dm and the Hops endpoint's ghhops-server and flask (a failed
# rhino3dm or Hops install skips those tests with the reason), installs the package editable,
# and runs pytest with SPRINGGRID_LIB set. The no-numpy path runs inside the same session
# (tests/test_no_numpy.py hides numpy), and once more in a venv without numpy at all. Last,
# the wheel: python/packaging/build_wheel.sh builds it, a fresh venv in a temporary folder
# installs it offline (--no-index --no-deps), and tests/wheel_check.py runs from another
# folder with SPRINGGRID_LIB and LD_LIBRARY_PATH unset; its grids must equal, bit for bit,
# those of the checkout's package on target/release.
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
# the Hops endpoint's packages (springgrid[hops]); once installed, tests/test_hops.py must run
if "${pip[@]}" "ghhops-server>=1.5" "flask>=2"; then
    export SPRINGGRID_REQUIRE_HOPS=1
else
    echo "warning: pip could not install ghhops-server and flask; the Hops tests will be skipped"
fi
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
    python/tests/test_abi_layout.py python/tests/test_library.py python/tests/test_schedule.py "$@"
echo "--- the wheel: built, installed into a fresh venv, run from elsewhere with no variable set"
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
bash python/packaging/build_wheel.sh --out "$tmp/dist" | tail -n 1 >"$tmp/wheel.txt"
wheel=$(cat "$tmp/wheel.txt")
case "$wheel" in
    */springgrid-*-py3-none-manylinux*_x86_64.whl|*/springgrid-*-py3-none-manylinux*_aarch64.whl) ;;
    *) echo "the wheel is not a py3-none-manylinux platform wheel: $wheel"; exit 1 ;;
esac
"$python" - "$wheel" <<'PY'
import sys, zipfile
names = zipfile.ZipFile(sys.argv[1]).namelist()
assert "springgrid/libspringgrid.so" in names, names
wheel_info = [n for n in names if n.endswith(".dist-info/WHEEL")][0]
assert "Root-Is-Purelib: false" in zipfile.ZipFile(sys.argv[1]).read(wheel_info).decode()
PY
"$python" -m venv "$tmp/venv"
"$tmp/venv/bin/python" -m pip install --quiet --disable-pip-version-check --no-index --no-deps "$wheel"
mkdir "$tmp/elsewhere"
repo=$PWD
(cd "$tmp/elsewhere" && env -u SPRINGGRID_LIB -u LD_LIBRARY_PATH -u PYTHONPATH \
    "$tmp/venv/bin/python" - wheel "$repo" <"$repo/python/tests/wheel_check.py") >"$tmp/wheel.json"
(cd "$tmp/elsewhere" && PYTHONPATH="$repo/python" \
    "$repo/$venv/bin/python" - source "$repo" <"$repo/python/tests/wheel_check.py") >"$tmp/source.json"
diff "$tmp/source.json" "$tmp/wheel.json" \
    || { echo "the installed wheel's grids differ from target/release's"; exit 1; }
# the README's example, as a user would run it against the installed wheel (no rhino3dm there)
(cd "$tmp/elsewhere" && env -u SPRINGGRID_LIB -u LD_LIBRARY_PATH -u PYTHONPATH \
    "$tmp/venv/bin/python" "$repo/python/examples/generate_patch.py" "$tmp/elsewhere/patch.3dm") \
    | tee "$tmp/example.txt"
grep -q "mean q" "$tmp/example.txt" || { echo "generate_patch.py printed no quality"; exit 1; }
echo "wheel ok: $(basename "$wheel") installs and gives target/release's grids bit for bit"

echo "Python tests passed"
