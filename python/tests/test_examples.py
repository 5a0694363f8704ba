"""The examples run (outside Rhino the script-editor example falls back to printing)."""

import os
import runpy
import subprocess
import sys

HERE = os.path.join(os.path.dirname(__file__), "..", "examples")


def test_generate_patch(tmp_path):
    out = tmp_path / "patch.3dm"
    p = subprocess.run([sys.executable, os.path.join(HERE, "generate_patch.py"), str(out)],
                       capture_output=True, text=True)
    assert p.returncode == 0, p.stderr
    assert "mean q" in p.stdout
    try:
        import rhino3dm  # noqa: F401
    except ImportError:
        assert "rhino3dm not installed" in p.stdout
    else:
        assert out.stat().st_size > 0


def test_generate_patch_writes_nothing_into_the_current_directory(tmp_path):
    cwd, tmp = tmp_path / "cwd", tmp_path / "tmp"
    cwd.mkdir()
    tmp.mkdir()
    env = dict(os.environ, TMPDIR=str(tmp))
    p = subprocess.run([sys.executable, os.path.abspath(os.path.join(HERE, "generate_patch.py"))],
                       capture_output=True, text=True, cwd=cwd, env=env)
    assert p.returncode == 0, p.stderr
    assert list(cwd.iterdir()) == []
    if "wrote " in p.stdout:
        assert (tmp / "springgrid" / "springgrid_patch.3dm").stat().st_size > 0


def test_rhino8_script_imports_outside_rhino():
    mod = runpy.run_path(os.path.join(HERE, "rhino8_script_editor.py"), run_name="example")
    assert mod["IN_RHINO"] is False
    r = mod["main"]()
    assert r.quality.q_mean > 0.98
