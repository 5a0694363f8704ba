#!/usr/bin/env bash
# Builds the macOS Yak package of the Grasshopper plugin:
#   1. cargo build --release for aarch64-apple-darwin and x86_64-apple-darwin, lipo into one
#      universal libspringgrid.dylib;
#   2. dotnet build -c Release of SpringGrid.Grasshopper (net48 and net7.0);
#   3. a dist folder: manifest.yml, icon.png and per framework folder (net48/, net7.0/) the
#      .gha, SpringGrid.Native.dll, its dllmap config and the dylib (Rhino 8 loads the folder of
#      its runtime; the binding loads the native library from the assembly's own folder);
#   4. yak build --platform mac in it.
#
# Usage: bash gh-component/packaging/package.sh [--check] [--dist DIR]
#   --check  on any OS, builds nothing: validates manifest.yml against Cargo.toml (name,
#            version = workspace version, authors, description, url, keywords, icon) and prints
#            the dist layout the build would produce. tests/run.sh runs it.
#   --dist   where to assemble the package (default: gh-component/packaging/dist)
#   --manifest FILE   check FILE instead of packaging/manifest.yml (the tests feed broken copies)
set -euo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
repo="$(cd "$here/../.." && pwd)"
dist="$here/dist"
check=0
manifest_arg=""
while [ $# -gt 0 ]; do
    case "$1" in
        --check) check=1 ;;
        --dist) dist="$2"; shift ;;
        --manifest) manifest_arg="$2"; shift ;;
        -h|--help) sed -n '2,18p' "$0"; exit 0 ;;
        *) echo "package.sh: unknown argument '$1' (try --help)" >&2; exit 2 ;;
    esac
    shift
done

die() { echo "package.sh: error: $*" >&2; exit 1; }
need() { command -v "$1" >/dev/null 2>&1 || die "'$1' not found: $2"; }

manifest="${manifest_arg:-$here/manifest.yml}"
[ -f "$manifest" ] || die "no manifest at $manifest"

# ---- metadata: the manifest against the workspace (the same rules as Core/PluginInfo.cs's PackageCheck)
workspace() { # value of a [workspace.package] key in Cargo.toml (strings; arrays joined by newlines)
    awk -v key="$1" '
        /^\[/ { section = $0; next }
        section == "[workspace.package]" && $1 == key {
            sub(/^[^=]*=[ \t]*/, ""); gsub(/^\[|\]$/, "");
            n = split($0, parts, /"[ \t]*,[ \t]*"/);
            for (i = 1; i <= n; i++) { gsub(/"/, "", parts[i]); print parts[i] }
            exit
        }' "$repo/Cargo.toml"
}
scalar() { sed -n "s/^$1:[[:space:]]*\"\{0,1\}\([^\"]*\)\"\{0,1\}[[:space:]]*\$/\1/p" "$manifest" | head -n 1; }
list() { awk -v key="$1:" '$0 == key { on = 1; next } on && /^[[:space:]]+- / { sub(/^[[:space:]]+- /, ""); print; next } { on = 0 }' "$manifest"; }

problems=()
version="$(workspace version)"
[ -n "$version" ] || problems+=("Cargo.toml has no [workspace.package] version")
name="$(scalar name)"
[[ "$name" =~ ^[A-Za-z0-9_-]+$ ]] || problems+=("name '$name' is empty or has characters other than letters, digits, - and _")
[ "$(echo "$name" | tr '[:upper:]' '[:lower:]')" = "springgrid" ] || problems+=("name '$name' is not the GH_AssemblyInfo name SpringGrid (up to case)")
mversion="$(scalar version)"
[ "$mversion" = "$version" ] || problems+=("version '$mversion' is not the workspace version '$version'")
[ "$(list authors)" = "$(workspace authors)" ] && [ -n "$(list authors)" ] || problems+=("authors '$(list authors | paste -sd, -)' are not the workspace authors '$(workspace authors | paste -sd, -)'")
grep -q '^description: >' "$manifest" && [ -n "$(sed -n '/^description: >/{n;p;}' "$manifest" | tr -d '[:space:]')" ] \
    || problems+=("description is missing (expected a folded 'description: >' block)")
url="$(scalar url)"
[ "$url" = "$(workspace repository)" ] || problems+=("url '$url' is not the workspace repository '$(workspace repository)'")
[ -n "$(list keywords)" ] || problems+=("keywords must be a non-empty list")
icon="$(scalar icon)"
[ -n "$icon" ] || problems+=("icon is missing")
for v in "$repo/gh-component/SpringGrid.Native/SpringGrid.Native.csproj" "$repo/gh-component/SpringGrid.Grasshopper/SpringGrid.Grasshopper.csproj"; do
    grep -q "<Version>$version</Version>" "$v" || problems+=("$(basename "$v") <Version> is not $version")
done
if [ ${#problems[@]} -gt 0 ]; then
    printf 'package.sh: manifest problem: %s\n' "${problems[@]}" >&2
    exit 1
fi

frameworks=(net48 net7.0)
layout() {
    echo "manifest.yml"
    echo "$icon"
    for fw in "${frameworks[@]}"; do
        for f in SpringGrid.Grasshopper.gha SpringGrid.Native.dll SpringGrid.Native.dll.config libspringgrid.dylib; do
            echo "$fw/$f"
        done
    done
}

if [ "$check" = 1 ]; then
    echo "manifest ok: $name $version"
    echo "dist layout ($dist):"
    layout | sed 's/^/  /'
    echo "package: $name-$version-rh8-mac.yak (yak build --platform mac)"
    exit 0
fi

# ---- the build (macOS only)
[ "$(uname -s)" = "Darwin" ] || die "the macOS package needs macOS (lipo, the Apple targets); use --check elsewhere, package.ps1 on Windows"
need cargo "install Rust from https://rustup.rs"
need rustup "install Rust from https://rustup.rs"
need lipo "install the Xcode command line tools: xcode-select --install"
need dotnet "install the .NET SDK 7 or later from https://dotnet.microsoft.com/download"
yak="${YAK:-/Applications/Rhino 8.app/Contents/Resources/bin/yak}"
[ -x "$yak" ] || yak="$(command -v yak || true)"
[ -n "$yak" ] && [ -x "$yak" ] || die "yak not found: install Rhino 8 (it ships /Applications/Rhino 8.app/Contents/Resources/bin/yak) or set YAK=/path/to/yak"

cd "$repo"
for t in aarch64-apple-darwin x86_64-apple-darwin; do
    rustup target list --installed | grep -qx "$t" || die "Rust target $t missing: rustup target add $t"
    echo "--- cargo build --release --target $t -p springgrid-ffi"
    cargo build --release --locked --target "$t" -p springgrid-ffi
done
target_dir="$(cargo metadata --format-version 1 --no-deps --locked | sed -n 's/.*"target_directory":"\([^"]*\)".*/\1/p')"
universal="$target_dir/universal-apple-darwin/release/libspringgrid.dylib"
mkdir -p "$(dirname "$universal")"
lipo -create -output "$universal" \
    "$target_dir/aarch64-apple-darwin/release/libspringgrid.dylib" \
    "$target_dir/x86_64-apple-darwin/release/libspringgrid.dylib"
# The binding finds the library next to itself; give it an id that does not point into target/.
install_name_tool -id "@loader_path/libspringgrid.dylib" "$universal"
lipo -info "$universal" | grep -q arm64 && lipo -info "$universal" | grep -q x86_64 || die "lipo output is not universal: $(lipo -info "$universal")"

echo "--- dotnet build -c Release"
dotnet build -c Release "$repo/gh-component/SpringGrid.Grasshopper/SpringGrid.Grasshopper.csproj"

rm -rf "$dist"
mkdir -p "$dist"
cp "$manifest" "$dist/manifest.yml"
cp "$repo/gh-component/SpringGrid.Grasshopper/Icons/springgrid.png" "$dist/$icon"
for fw in "${frameworks[@]}"; do
    bin="$repo/gh-component/SpringGrid.Grasshopper/bin/Release/$fw"
    [ -f "$bin/SpringGrid.Grasshopper.gha" ] || die "dotnet build produced no $bin/SpringGrid.Grasshopper.gha"
    mkdir -p "$dist/$fw"
    cp "$bin/SpringGrid.Grasshopper.gha" "$bin/SpringGrid.Native.dll" "$dist/$fw/"
    cp "$repo/gh-component/SpringGrid.Native/SpringGrid.Native.dll.config" "$dist/$fw/"
    cp "$universal" "$dist/$fw/libspringgrid.dylib"
done
diff <(layout | sort) <(cd "$dist" && find . -type f | sed 's|^\./||' | sort) || die "dist layout differs from the expected one (above)"

echo "--- yak build --platform mac"
(cd "$dist" && "$yak" build --platform mac)
ls "$dist"/*.yak
