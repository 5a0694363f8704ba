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

step "lints"
cargo clippy --workspace --all-targets --locked -- -D warnings

step "docs"
RUSTDOCFLAGS="-D warnings" cargo doc --workspace --no-deps --locked --quiet

step "unit, property, integration and command-line tests"
cargo test --workspace --locked

step "benchmarks compile"
cargo bench --workspace --locked --no-run --quiet

step "the README's first command runs"
out=$(mktemp -d)
cargo run --release --locked --quiet -p springgrid-cli -- generate --quiet --out "$out" >/dev/null
test -s "$out/grid.obj" && test -s "$out/grid.json" && test -s "$out/grid.svg"
rm -rf "$out"

echo
echo "all suites passed"
