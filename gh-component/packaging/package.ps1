# Builds the Windows (x64) Yak package of the Grasshopper plugin. NOT RUN HERE (no Windows in
# CI); package.sh --check validates the same manifest and layout on any OS.
#   1. cargo build --release -p springgrid-ffi  (x86_64-pc-windows-msvc: springgrid.dll)
#   2. dotnet build -c Release of SpringGrid.Grasshopper (net48 and net7.0)
#   3. a dist folder: manifest.yml, icon.png and per framework folder (net48\, net7.0\) the .gha,
#      SpringGrid.Native.dll and springgrid.dll next to it (the binding preloads it from there)
#   4. yak build --platform win in it
#
# Usage (PowerShell 5+ or pwsh, from anywhere):
#   powershell -ExecutionPolicy Bypass -File gh-component\packaging\package.ps1 [-Dist DIR] [-Yak PATH]
param(
    [string]$Dist = (Join-Path $PSScriptRoot 'dist'),
    [string]$Yak = 'C:\Program Files\Rhino 8\System\Yak.exe'
)
$ErrorActionPreference = 'Stop'
Set-StrictMode -Version Latest

function Fail([string]$message) {
    Write-Error "package.ps1: error: $message"
    exit 1
}

function Need([string]$tool, [string]$hint) {
    if (-not (Get-Command $tool -ErrorAction SilentlyContinue)) { Fail "'$tool' not found: $hint" }
}

function Run([string]$what, [scriptblock]$block) {
    Write-Host "--- $what"
    & $block
    if ($LASTEXITCODE -ne 0) { Fail "$what failed (exit code $LASTEXITCODE)" }
}

$repo = (Resolve-Path (Join-Path $PSScriptRoot '..\..')).Path
$manifest = Join-Path $PSScriptRoot 'manifest.yml'
if (-not (Test-Path $manifest)) { Fail "no manifest at $manifest" }

# The manifest's version must be the workspace version (package.sh --check checks the rest).
$cargo = Get-Content (Join-Path $repo 'Cargo.toml') -Raw
if ($cargo -notmatch '(?ms)^\[workspace\.package\].*?^version\s*=\s*"([^"]+)"') { Fail 'Cargo.toml has no [workspace.package] version' }
$version = $Matches[1]
$manifestText = Get-Content $manifest -Raw
if ($manifestText -notmatch "(?m)^version:\s*$([regex]::Escape($version))\s*$") { Fail "manifest.yml's version is not the workspace version $version" }

if ([Environment]::Is64BitOperatingSystem -eq $false) { Fail 'the Windows package is x64 only' }
Need 'cargo' 'install Rust from https://rustup.rs (target x86_64-pc-windows-msvc, with the Visual Studio C++ build tools)'
Need 'dotnet' 'install the .NET SDK 7 or later from https://dotnet.microsoft.com/download'
if (-not (Test-Path $Yak)) {
    $found = Get-Command 'yak' -ErrorAction SilentlyContinue
    if ($found) { $Yak = $found.Source } else { Fail "yak not found at '$Yak': install Rhino 8 or pass -Yak C:\path\to\Yak.exe" }
}

Push-Location $repo
try {
    Run 'cargo build --release -p springgrid-ffi' { cargo build --release --locked -p springgrid-ffi }
    $meta = cargo metadata --format-version 1 --no-deps --locked | ConvertFrom-Json
    $native = Join-Path $meta.target_directory 'release\springgrid.dll'
    if (-not (Test-Path $native)) { Fail "cargo produced no $native" }

    $project = Join-Path $repo 'gh-component\SpringGrid.Grasshopper\SpringGrid.Grasshopper.csproj'
    Run 'dotnet build -c Release' { dotnet build -c Release $project }

    if (Test-Path $Dist) { Remove-Item -Recurse -Force $Dist }
    New-Item -ItemType Directory -Path $Dist | Out-Null
    Copy-Item $manifest (Join-Path $Dist 'manifest.yml')
    Copy-Item (Join-Path $repo 'gh-component\SpringGrid.Grasshopper\Icons\springgrid.png') (Join-Path $Dist 'icon.png')
    foreach ($fw in @('net48', 'net7.0')) {
        $bin = Join-Path $repo "gh-component\SpringGrid.Grasshopper\bin\Release\$fw"
        $gha = Join-Path $bin 'SpringGrid.Grasshopper.gha'
        if (-not (Test-Path $gha)) { Fail "dotnet build produced no $gha" }
        $out = Join-Path $Dist $fw
        New-Item -ItemType Directory -Path $out | Out-Null
        Copy-Item $gha, (Join-Path $bin 'SpringGrid.Native.dll'), $native $out
    }

    Push-Location $Dist
    try { Run 'yak build --platform win' { & $Yak build --platform win } } finally { Pop-Location }
    Get-ChildItem (Join-Path $Dist '*.yak') | ForEach-Object { Write-Host $_.FullName }
}
finally {
    Pop-Location
}
