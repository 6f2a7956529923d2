"""The package layout: agents/, tasks/ and eval/ install as cirn_mj.agents, cirn_mj.tasks and
cirn_mj.eval (editable and wheel installs), and `import cirn_mj` alone registers the env
without importing torch or OpenGL."""

from __future__ import annotations

import importlib.util
import subprocess
import sys
import zipfile
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]


def test_editable_install_maps_the_top_level_folders():
    import cirn_mj.agents
    import cirn_mj.eval
    import cirn_mj.tasks

    assert Path(cirn_mj.agents.__file__).parent == ROOT / "agents"
    assert Path(cirn_mj.tasks.__file__).parent == ROOT / "tasks"
    assert Path(cirn_mj.eval.__file__).parent == ROOT / "eval"
    for generic in ("agents", "tasks", "eval"):
        spec = importlib.util.find_spec(generic)
        assert spec is None or ROOT / generic not in map(Path, spec.submodule_search_locations or []), \
            f"a top-level {generic!r} package is importable"


def test_import_registers_the_env_without_torch_or_opengl():
    code = ("import sys, cirn_mj, gymnasium\n"
            "assert 'cirn_mj/ObjectNav-v0' in gymnasium.registry\n"
            "heavy = [m for m in sys.modules if m.split('.')[0] in ('torch', 'OpenGL')]\n"
            "assert not heavy, heavy\n"
            "env = gymnasium.make('cirn_mj/ObjectNav-v0', scenes=['bathroom_test_00'])\n"
            "print(type(env.unwrapped).__name__)\n")
    result = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, cwd="/")
    assert result.returncode == 0, result.stderr
    assert result.stdout.strip() == "ObjectNavEnv"


def test_wheel_install(tmp_path):
    """A regular (non-editable) install from a wheel: only cirn_mj in site-packages, with the
    suites, their episodes and the entry points; importable from there."""
    build = subprocess.run([sys.executable, "-m", "pip", "wheel", "--no-deps", "--no-build-isolation",
                            "-q", "-w", str(tmp_path / "dist"), str(ROOT)], capture_output=True, text=True)
    if build.returncode != 0 and "No module named" in build.stderr:
        pytest.skip(f"cannot build a wheel here: {build.stderr.strip()[-200:]}")
    assert build.returncode == 0, build.stderr[-2000:]
    wheel = next((tmp_path / "dist").glob("cirn_mj-*.whl"))
    names = zipfile.ZipFile(wheel).namelist()
    tops = {n.split("/")[0] for n in names if not n.split("/")[0].endswith((".dist-info", ".data"))}
    assert tops == {"cirn_mj"}, tops
    for must in ("cirn_mj/agents/__init__.py", "cirn_mj/agents/cirn.py", "cirn_mj/tasks/zs-18-4.toml",
                 "cirn_mj/tasks/episodes/zs-18-4/val.json.gz", "cirn_mj/eval/metrics.py",
                 "cirn_mj/data/embeddings_minilm.npz"):
        assert must in names, must
    entry_points = zipfile.ZipFile(wheel).read(
        next(n for n in names if n.endswith("entry_points.txt"))).decode()
    assert "[cirn_mj.agents]" in entry_points and "cirn = cirn_mj.agents.cirn:CirnAgent" in entry_points
    target = tmp_path / "site"
    install = subprocess.run([sys.executable, "-m", "pip", "install", "--no-deps", "-q", "--target",
                              str(target), str(wheel)], capture_output=True, text=True)
    assert install.returncode == 0, install.stderr[-2000:]
    code = ("import cirn_mj.agents, cirn_mj.tasks, cirn_mj.eval.metrics as m\n"
            "from cirn_mj.tasks import load_suite\n"
            "print(cirn_mj.agents.__file__); print(len(load_suite('zs-18-4').episodes('val')))\n")
    result = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, cwd="/",
                            env={"PYTHONPATH": str(target), "PATH": "/usr/bin:/bin"})
    assert result.returncode == 0, result.stderr[-2000:]
    file, count = result.stdout.split()
    assert Path(file).is_relative_to(target) and count == "1000"
