#!/usr/bin/env bash
# Builds the macOS universal2 wheel of the Python package (Intel and Apple silicon, one file).
# NOT RUN HERE (no macOS in CI); build_wheel.sh is the Linux build that the tests run.
#   1. cargo build --release for x86_64-apple-darwin and aarch64-apple-darwin with
#      MACOSX_DEPLOYMENT_TARGET=11.0 (the first macOS on Apple silicon, so the lowest that a
#      universal2 wheel can claim), lipo into one universal libspringgrid.dylib whose install
#      name is @loader_path/libspringgrid.dylib (not a path into target/);
#   2. `pip wheel ./python` with SPRINGGRID_WHEEL_LIB=that dylib and
#      SPRINGGRID_WHEEL_PLAT=macosx_11_0_universal2 (see python/setup.py): the wheel
#      springgrid-VERSION-py3-none-macosx_11_0_universal2.whl;
#   3. checks: both architectures in the dylib, no dependency outside /usr/lib and /System
#      (otool -L), the wheel's tag, and (--test) a fresh venv that installs it offline and
#      generates the patch example from another folder with no variable set.
# The same universal dylib is what the Yak package ships (gh-component/packaging/package.sh
# builds it with the same commands); --dylib-only stops after step 1 and prints its path.
#
# Usage: bash python/packaging/build_wheel_macos.sh [--out DIR] [--test] [--dylib-only]
# Needs: the Xcode command line tools (lipo, otool, install_name_tool), Rust with
#   rustup target add x86_64-apple-darwin aarch64-apple-darwin, python3 with pip.
set -euo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
repo="$(cd "$here/../.." && pwd)"
out="$repo/python/dist"
test=0
dylib_only=0
while [ $# -gt 0 ]; do
    case "$1" in
        --out) out="$2"; shift ;;
        --test) test=1 ;;
        --dylib-only) dylib_only=1 ;;
        -h|--help) sed -n '2,21p' "$0"; exit 0 ;;
        *) echo "build_wheel_macos.sh: unknown argument '$1' (try --help)" >&2; exit 2 ;;
    esac
    shift
done
die() { echo "build_wheel_macos.sh: error: $*" >&2; exit 1; }
need() { command -v "$1" >/dev/null 2>&1 || die "'$1' not found: $2"; }
[ "$(uname -s)" = Darwin ] || die "this is the macOS build; on Linux run build_wheel.sh, on Windows build_wheel.ps1"
need cargo "install Rust from https://rustup.rs"
need rustup "install Rust from https://rustup.rs"
need lipo "install the Xcode command line tools: xcode-select --install"
need otool "install the Xcode command line tools: xcode-select --install"
need install_name_tool "install the Xcode command line tools: xcode-select --install"
python=${PYTHON:-python3}
need "$python" "install Python 3.8 or later (or set PYTHON)"

export MACOSX_DEPLOYMENT_TARGET=11.0
cd "$repo"
for t in x86_64-apple-darwin aarch64-apple-darwin; do
    rustup target list --installed | grep -qx "$t" || die "Rust target $t missing: rustup target add $t"
    echo "--- cargo build --release --target $t -p springgrid-ffi"
    cargo build --release --locked --target "$t" -p springgrid-ffi
done
target_dir="$(cargo metadata --format-version 1 --no-deps --locked | sed -n 's/.*"target_directory":"\([^"]*\)".*/\1/p')"
universal="$target_dir/universal-apple-darwin/release/libspringgrid.dylib"
mkdir -p "$(dirname "$universal")"
lipo -create -output "$universal" \
    "$target_dir/x86_64-apple-darwin/release/libspringgrid.dylib" \
    "$target_dir/aarch64-apple-darwin/release/libspringgrid.dylib"
install_name_tool -id "@loader_path/libspringgrid.dylib" "$universal"
info="$(lipo -info "$universal")"
[[ "$info" == *x86_64* && "$info" == *arm64* ]] || die "lipo output is not universal: $info"
# every dependency must be the system's (libSystem, libiconv, ...): nothing to bundle
# (otool -L prints a header line per architecture of a fat file; dependencies are tab-indented)
foreign="$(otool -L "$universal" | grep $'^\t' | awk '{print $1}' \
    | grep -v -e '^/usr/lib/' -e '^/System/' -e '^@loader_path/libspringgrid.dylib$' || true)"
[ -z "$foreign" ] || die "libspringgrid.dylib depends on non-system libraries: $foreign"
if [ "$dylib_only" = 1 ]; then
    echo "$universal"
    exit 0
fi

echo "--- pip wheel ./python (universal2)"
mkdir -p "$out"
out="$(cd "$out" && pwd)"
rm -rf "$repo/python/build" "$out"/springgrid-*.whl
SPRINGGRID_WHEEL_LIB="$universal" SPRINGGRID_WHEEL_PLAT=macosx_11_0_universal2 \
    "$python" -m pip wheel --quiet --disable-pip-version-check --no-deps -w "$out" "$repo/python"
wheel=("$out"/springgrid-*-py3-none-macosx_11_0_universal2.whl)
[ -f "${wheel[0]}" ] || die "pip wheel produced no py3-none-macosx_11_0_universal2 wheel in $out"

if [ "$test" = 1 ]; then
    echo "--- test: fresh venv, offline install, run from another folder"
    tmp="$(mktemp -d)"
    trap 'rm -rf "$tmp"' EXIT
    "$python" -m venv "$tmp/venv"
    "$tmp/venv/bin/python" -m pip install --quiet --no-index --no-deps "${wheel[0]}"
    mkdir "$tmp/elsewhere"
    (cd "$tmp/elsewhere" && env -u SPRINGGRID_LIB -u DYLD_LIBRARY_PATH -u PYTHONPATH \
        "$tmp/venv/bin/python" - wheel "$repo" <"$repo/python/tests/wheel_check.py")
fi
echo "${wheel[0]}"
