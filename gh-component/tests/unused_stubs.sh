#!/usr/bin/env bash
# Lists SDK stand-ins (gh-component/sdk-stubs) that nothing uses any more: removes each one-line
# public/protected member in turn and recompiles the stand-ins, the plugin, the whole script
# example and tests/StubRunTests.cs; a member whose removal still compiles is reported. Not part
# of run.sh (it compiles about 150 times, a few minutes); run it after removing SDK calls from
# the plugin. A reported parameterless constructor can be a false positive (C#'s implicit one
# takes its place). Needs mcs (tests/run.sh installs it).
#
# Usage: bash gh-component/tests/unused_stubs.sh
set -uo pipefail
cd "$(dirname "$0")/.."
o=$(mktemp -d)
trap 'rm -rf "$o"' EXIT
csc=(mcs -langversion:7.2 -unsafe- -nologo)
"${csc[@]}" -target:library -out:"$o/SpringGrid.Native.dll" SpringGrid.Native/*.cs >/dev/null || exit 1
awk '
  /^\/\/ ---- BEGIN CORE/ { if (!closed) { print "    }\n}"; closed = 1 } core = 1 }
  core { print; next }
  /^using / { print; usings = 1; next }
  usings && !opened { print "public static class RhinoScriptBody\n{\n    public static void Run()\n    {"; opened = 1 }
  opened { print }
' examples/rhino8_spring_grid.cs > "$o/ScriptFull.cs"
mapfile -t plugin < <(find SpringGrid.Grasshopper -name '*.cs' | sort)

builds() {
    local s=$1
    "${csc[@]}" -target:library -out:"$o/RhinoCommon.dll" -r:System.Drawing $(find "$s/Rhino" -name '*.cs') &&
    "${csc[@]}" -target:library -out:"$o/Grasshopper.dll" -r:System.Drawing -r:"$o/RhinoCommon.dll" $(find "$s/Grasshopper" -name '*.cs') &&
    "${csc[@]}" -target:library -out:"$o/SpringGrid.Grasshopper.dll" -r:System.Drawing -r:"$o/RhinoCommon.dll" \
        -r:"$o/Grasshopper.dll" -r:"$o/SpringGrid.Native.dll" "${plugin[@]}" &&
    "${csc[@]}" -target:library -out:"$o/ScriptFull.dll" -r:"$o/RhinoCommon.dll" -r:"$o/SpringGrid.Native.dll" "$o/ScriptFull.cs" &&
    "${csc[@]}" -out:"$o/StubRunTests.exe" -r:System.Drawing -r:"$o/RhinoCommon.dll" -r:"$o/Grasshopper.dll" \
        -r:"$o/SpringGrid.Native.dll" -r:"$o/SpringGrid.Grasshopper.dll" tests/StubRunTests.cs
} >/dev/null 2>&1

builds sdk-stubs || { echo "the stand-ins and the plugin do not compile as they are: run tests/run.sh first"; exit 1; }
unused=0
while IFS= read -r f; do
    n=0
    while IFS= read -r line; do
        n=$((n + 1))
        [[ $line =~ ^[[:space:]]+(public|protected)\ .*(\{.*\}|\;)[[:space:]]*$ ]] || continue
        [[ $line =~ ^[[:space:]]+(public|protected)\ [a-z\ ]*(class|struct|enum|interface)\  ]] && continue
        rm -rf "$o/s" && cp -r sdk-stubs "$o/s" && sed -i "${n}d" "$o/s/${f#sdk-stubs/}"
        if builds "$o/s"; then echo "unused: $f:$n: ${line#"${line%%[![:space:]]*}"}"; unused=$((unused + 1)); fi
    done < "$f"
done < <(find sdk-stubs -name '*.cs' | sort)
echo "$unused one-line stand-in member(s) unused"
