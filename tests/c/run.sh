#!/usr/bin/env bash
# The C tests of libspringgrid: builds the library, compiles the C programs against the header
# with -Wall -Wextra -Werror (and the header once as C++), runs them (the API test against the
# shared library, the README example against the static one), compares the C ABI's result with
# the Rust API's, generates the storm from the header (tests/c/storm.py: every sg_ function
# called with NULL, 0, huge counts, NaN, inf, bad enums and garbage structs; none may return
# SG_PANIC), and runs the programs again under valgrind (0 errors, 0 bytes lost).
#
# Usage: bash tests/c/run.sh [--no-valgrind]
set -euo pipefail
cd "$(dirname "$0")/../.."

valgrind=1
[ "${1:-}" = "--no-valgrind" ] && valgrind=0

cargo build --release --locked --quiet -p springgrid-ffi -p springgrid-cli
target=$(cargo metadata --format-version 1 --no-deps --locked \
    | sed -n 's/.*"target_directory":"\([^"]*\)".*/\1/p')
lib="$target/release"
test -f "$lib/libspringgrid.so" && test -f "$lib/libspringgrid.a"

out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
cflags=(-std=c11 -Wall -Wextra -Werror -pedantic -g -I include)

gcc "${cflags[@]}" tests/c/test_api.c -o "$out/test_api" \
    -L "$lib" -lspringgrid -Wl,-rpath,"$lib" -lm -lpthread
gcc "${cflags[@]}" tests/c/test_schedule.c -o "$out/test_schedule" \
    -L "$lib" -lspringgrid -Wl,-rpath,"$lib" -lm
python3 tests/c/storm.py include/springgrid.h "$out/storm.c"
gcc "${cflags[@]}" "$out/storm.c" -o "$out/storm" \
    -L "$lib" -lspringgrid -Wl,-rpath,"$lib" -lm
gcc "${cflags[@]}" tests/c/example_grids.c -o "$out/example_grids" \
    -L "$lib" -lspringgrid -Wl,-rpath,"$lib" -lm -lpthread
gcc "${cflags[@]}" tests/c/example.c -o "$out/example" "$lib/libspringgrid.a" -lm -ldl -lpthread
g++ -std=c++17 -Wall -Wextra -Werror -pedantic -fsyntax-only -I include tests/c/header_cpp.cpp

echo "--- test_api"
"$out/test_api" "$out/c_dump.txt"
echo "--- test_schedule"
"$out/test_schedule"
echo "--- example"
"$out/example"
echo "--- storm"
"$out/storm"

echo "--- every example: the C ABI's grid with the example's own defaults is the command line's"
"$out/example_grids" "$out/c_examples.txt"
python3 scripts/example_grids.py check "$out/c_examples.txt" --cli "$lib/springgrid"

echo "--- the C ABI's result equals the Rust API's"
SPRINGGRID_C_DUMP="$out/c_dump.txt" cargo test --release --locked --quiet -p springgrid-ffi \
    --lib -- --exact tests::c_dump::c_dump_matches_rust_api

if [ "$valgrind" = 1 ]; then
    vg=(valgrind --quiet --error-exitcode=1 --leak-check=full
        --errors-for-leak-kinds=definite,indirect --show-leak-kinds=definite,indirect)
    echo "--- valgrind test_api"
    "${vg[@]}" "$out/test_api"
    echo "--- valgrind test_schedule"
    "${vg[@]}" "$out/test_schedule"
    echo "--- valgrind example"
    "${vg[@]}" "$out/example"
    echo "--- valgrind storm"
    "${vg[@]}" "$out/storm"
fi
echo "C tests passed"
