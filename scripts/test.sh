#!/usr/bin/env bash
# springgrid's whole test suite: what CI runs (.ci/run calls this) and what the README's test
# command runs. It installs what the suites need when it is missing, then runs every suite.
set -euo pipefail
cd "$(dirname "$0")/.."

step() { printf '\n==> %s\n' "$*"; }

step "rust toolchain components"
rustup component list --installed 2>/dev/null | grep -q '^rustfmt' || rustup component add rustfmt
rustup component list --installed 2>/dev/null | grep -q '^clippy' || rustup component add clippy

step "format"
cargo fmt --all -- --check

step "lints (all targets: the benchmarks and examples are type-checked here too)"
cargo clippy --workspace --all-targets --locked -- -D warnings

step "docs"
RUSTDOCFLAGS="-D warnings" cargo doc --workspace --no-deps --locked --quiet

step "unit, property, integration and command-line tests"
cargo test --workspace --locked

step "the README's first command runs"
out=$(mktemp -d)
cargo run --release --locked --quiet -p springgrid-cli -- generate --quiet --out "$out" >/dev/null
test -s "$out/grid.obj" && test -s "$out/grid.json" && test -s "$out/grid.svg"
rm -rf "$out"

step "C ABI: header current (pinned cbindgen), version macros, C tests under valgrind"
CBINDGEN_VERSION=0.29.4
if [ "$(cbindgen --version 2>/dev/null)" != "cbindgen $CBINDGEN_VERSION" ]; then
    cargo install cbindgen --version "$CBINDGEN_VERSION" --locked --quiet
fi
command -v gcc >/dev/null && command -v g++ >/dev/null \
    || { apt-get update -qq && apt-get install -y -qq gcc g++; }
command -v valgrind >/dev/null || { apt-get update -qq && apt-get install -y -qq valgrind; }
header=$(mktemp)
cbindgen --quiet --config ffi/cbindgen.toml --crate springgrid-ffi --output "$header"
diff -u include/springgrid.h "$header" \
    || { echo "include/springgrid.h is stale: regenerate it (see ffi/cbindgen.toml)"; exit 1; }
rm -f "$header"
version=$(sed -n 's/^version = "\(.*\)"$/\1/p' Cargo.toml | head -n 1)
IFS=. read -r major minor patch <<<"$version"
{ grep -qx "#define SPRINGGRID_VERSION \"$version\"" include/springgrid.h \
    && grep -qx "#define SPRINGGRID_VERSION_MAJOR $major" include/springgrid.h \
    && grep -qx "#define SPRINGGRID_VERSION_MINOR $minor" include/springgrid.h \
    && grep -qx "#define SPRINGGRID_VERSION_PATCH $patch" include/springgrid.h; } \
    || { echo "the header's version macros differ from Cargo.toml's $version"; exit 1; }
bash tests/c/run.sh

step "C# binding layer under Mono (installs mono-mcs and mono-runtime when missing)"
bash gh-component/tests/run.sh

step "Python package: ctypes over the C ABI, with and without numpy, .3dm round trip"
bash python/tests/run.sh

step "Python springgrid.structure: OpenSees frame checks (installs openseespy, libblas3, liblapack3; unpacks libopenblas0-serial into the venv)"
bash python/tests/run_structure.sh

echo
echo "all suites passed"
