#!/usr/bin/env bash
# The C# binding tests (gh-component/SpringGrid.Native) under Mono: builds libspringgrid,
# compiles the binding and tests/BindingTests.cs with Debian's mcs (C# 7.2, warnings as errors),
# checks the binding's struct layouts against the C compiler's, runs the tests against the shared
# library, and compares the binding's pipeline result bit for bit with the Rust API's (the same
# Rust test that checks tests/c's dump).
#
# Usage: bash gh-component/tests/run.sh
set -euo pipefail
cd "$(dirname "$0")/../.."

if ! command -v mcs >/dev/null || ! command -v mono >/dev/null; then
    echo "--- installing mono-mcs and mono-runtime"
    apt-get update -qq && apt-get install -y -qq mono-mcs mono-runtime >/dev/null
fi

cargo build --release --locked --quiet -p springgrid-ffi
target=$(cargo metadata --format-version 1 --no-deps --locked \
    | sed -n 's/.*"target_directory":"\([^"]*\)".*/\1/p')
lib="$target/release"
test -f "$lib/libspringgrid.so"

out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
csc=(mcs -langversion:7.2 -unsafe- -warnaserror+ -nologo)

echo "--- compile"
"${csc[@]}" -target:library -out:"$out/SpringGrid.Native.dll" gh-component/SpringGrid.Native/*.cs
"${csc[@]}" -out:"$out/SpringGrid.Native.Tests.exe" -r:"$out/SpringGrid.Native.dll" gh-component/tests/BindingTests.cs
gcc -std=c11 -Wall -Wextra -Werror -pedantic -I include gh-component/tests/layout.c -o "$out/layout"
"$out/layout" > "$out/layout.txt"

version=$(sed -n 's/^#define SPRINGGRID_VERSION "\(.*\)"$/\1/p' include/springgrid.h)

echo "--- BindingTests (library found through LD_LIBRARY_PATH)"
SPRINGGRID_LAYOUT="$out/layout.txt" SPRINGGRID_CS_DUMP="$out/cs_dump.txt" \
    SPRINGGRID_EXPECTED_VERSION="$version" LD_LIBRARY_PATH="$lib${LD_LIBRARY_PATH:+:$LD_LIBRARY_PATH}" \
    mono --debug "$out/SpringGrid.Native.Tests.exe"

echo "--- the C# binding's result equals the Rust API's"
SPRINGGRID_C_DUMP="$out/cs_dump.txt" cargo test --release --locked --quiet -p springgrid-ffi \
    --lib -- --exact tests::c_dump::c_dump_matches_rust_api

echo "--- BindingTests (library and dllmap next to the assembly, as the plugin ships them)"
cp "$lib/libspringgrid.so" gh-component/SpringGrid.Native/SpringGrid.Native.dll.config "$out/"
(cd / && env -u LD_LIBRARY_PATH SPRINGGRID_LAYOUT="$out/layout.txt" \
    mono "$out/SpringGrid.Native.Tests.exe" | tail -n 1)
echo "C# binding tests passed"
