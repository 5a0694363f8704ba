# Builds the Windows wheel of the Python package with springgrid.dll inside.
# NOT RUN HERE (no Windows in CI); build_wheel.sh is the Linux build that the tests run.
#   1. cargo build --release -p springgrid-ffi for the MSVC target (x86_64-pc-windows-msvc by
#      default, aarch64-pc-windows-msvc with -Arch arm64): springgrid.dll, which needs only
#      system DLLs (the Rust MSVC target links the C runtime's vcruntime140.dll, present on any
#      machine with Rhino 8 or a python.org Python);
#   2. pip wheel .\python with SPRINGGRID_WHEEL_LIB=that DLL and SPRINGGRID_WHEEL_PLAT=win_amd64
#      (or win_arm64; see python\setup.py): springgrid-VERSION-py3-none-win_amd64.whl;
#   3. with -Test: a fresh venv installs it offline and python\tests\wheel_check.py generates
#      the examples from another folder with SPRINGGRID_LIB unset.
# The same springgrid.dll is the one the Yak package ships (gh-component\packaging\package.ps1).
#
# Usage (PowerShell 5+ or pwsh, from anywhere):
#   powershell -ExecutionPolicy Bypass -File python\packaging\build_wheel.ps1 [-Out DIR] [-Arch x64|arm64] [-Python py] [-Test]
param(
    [string]$Out = '',
    [ValidateSet('x64', 'arm64')][string]$Arch = 'x64',
    [string]$Python = 'python',
    [switch]$Test
)
$ErrorActionPreference = 'Stop'
Set-StrictMode -Version Latest

function Fail([string]$message) {
    Write-Error "build_wheel.ps1: error: $message"
    exit 1
}

function Run([string]$what, [scriptblock]$block) {
    Write-Host "--- $what"
    & $block
    if ($LASTEXITCODE -ne 0) { Fail "$what failed (exit code $LASTEXITCODE)" }
}

$repo = (Resolve-Path (Join-Path $PSScriptRoot '..\..')).Path
if ($Out -eq '') { $Out = Join-Path $repo 'python\dist' }
if (-not (Get-Command 'cargo' -ErrorAction SilentlyContinue)) { Fail "'cargo' not found: install Rust from https://rustup.rs (with the Visual Studio C++ build tools)" }
if (-not (Get-Command $Python -ErrorAction SilentlyContinue)) { Fail "'$Python' not found: install Python 3.8+ or pass -Python" }
$target = @{ 'x64' = 'x86_64-pc-windows-msvc'; 'arm64' = 'aarch64-pc-windows-msvc' }[$Arch]
$plat = @{ 'x64' = 'win_amd64'; 'arm64' = 'win_arm64' }[$Arch]

Push-Location $repo
try {
    Run "cargo build --release --target $target -p springgrid-ffi" { cargo build --release --locked --target $target -p springgrid-ffi }
    $meta = cargo metadata --format-version 1 --no-deps --locked | ConvertFrom-Json
    $dll = Join-Path $meta.target_directory "$target\release\springgrid.dll"
    if (-not (Test-Path $dll)) { Fail "cargo produced no $dll" }

    New-Item -ItemType Directory -Force -Path $Out | Out-Null
    $Out = (Resolve-Path $Out).Path
    Remove-Item -Force -ErrorAction SilentlyContinue (Join-Path $Out 'springgrid-*.whl')
    $build = Join-Path $repo 'python\build'
    if (Test-Path $build) { Remove-Item -Recurse -Force $build }
    $env:SPRINGGRID_WHEEL_LIB = $dll
    $env:SPRINGGRID_WHEEL_PLAT = $plat
    try {
        Run 'pip wheel .\python' { & $Python -m pip wheel --quiet --disable-pip-version-check --no-deps -w $Out (Join-Path $repo 'python') }
    }
    finally {
        Remove-Item Env:\SPRINGGRID_WHEEL_LIB, Env:\SPRINGGRID_WHEEL_PLAT -ErrorAction SilentlyContinue
    }
    $wheel = Get-ChildItem (Join-Path $Out "springgrid-*-py3-none-$plat.whl") | Select-Object -First 1
    if ($null -eq $wheel) { Fail "pip wheel produced no py3-none-$plat wheel in $Out" }

    if ($Test) {
        $tmp = Join-Path ([System.IO.Path]::GetTempPath()) ("springgrid-wheel-" + [guid]::NewGuid())
        try {
            Run 'python -m venv' { & $Python -m venv (Join-Path $tmp 'venv') }
            $vpy = Join-Path $tmp 'venv\Scripts\python.exe'
            Run 'pip install the wheel (offline)' { & $vpy -m pip install --quiet --no-index --no-deps $wheel.FullName }
            $elsewhere = Join-Path $tmp 'elsewhere'
            New-Item -ItemType Directory -Path $elsewhere | Out-Null
            Remove-Item Env:\SPRINGGRID_LIB, Env:\PYTHONPATH -ErrorAction SilentlyContinue
            Push-Location $elsewhere
            try {
                Run 'wheel_check.py' { Get-Content -Raw (Join-Path $repo 'python\tests\wheel_check.py') | & $vpy - wheel $repo }
            }
            finally { Pop-Location }
        }
        finally { Remove-Item -Recurse -Force -ErrorAction SilentlyContinue $tmp }
    }
    Write-Host $wheel.FullName
}
finally {
    Pop-Location
}
