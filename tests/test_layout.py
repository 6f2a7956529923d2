"""The package layout: agents/, tasks/, eval/ and scenes_xml/ install as cirn_mj.agents,
cirn_mj.tasks, cirn_mj.eval and cirn_mj.scenes_xml (editable and wheel installs), the shipped
data is found in either, a wheel built from the checkout runs an evaluation and a viewer export
on its own, and `import cirn_mj` alone registers the env without importing torch or OpenGL."""

from __future__ import annotations

import importlib.metadata
import importlib.util
import json
import os
import re
import shutil
import site
import subprocess
import sys
import zipfile
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]


def _python_outside_the_checkout(code: str) -> str:
    """Run `code` in a fresh interpreter started from `/` (so the checkout is not on its
    path); its stdout."""
    result = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, cwd="/")
    assert result.returncode == 0, result.stderr
    return result.stdout


def test_editable_install_maps_the_top_level_folders():
    import cirn_mj.agents
    import cirn_mj.eval
    import cirn_mj.tasks

    assert Path(cirn_mj.agents.__file__).parent == ROOT / "agents"
    assert Path(cirn_mj.tasks.__file__).parent == ROOT / "tasks"
    assert Path(cirn_mj.eval.__file__).parent == ROOT / "eval"
    # In a fresh interpreter outside the checkout: `python -m pytest` puts the working folder
    # (the checkout) on this process's sys.path, which no install does.
    code = ("import importlib.util, json\n"
            "found = {}\n"
            "for generic in ('agents', 'tasks', 'eval', 'scenes_xml'):\n"
            "    spec = importlib.util.find_spec(generic)\n"
            "    found[generic] = list(spec.submodule_search_locations or []) if spec else []\n"
            "print(json.dumps(found))\n")
    for generic, places in json.loads(_python_outside_the_checkout(code)).items():
        assert ROOT / generic not in map(Path, places), f"a top-level {generic!r} package is importable"


def test_editable_install_finds_the_shipped_data_in_the_checkout(monkeypatch):
    from cirn_mj.core import paths
    from cirn_mj.agents.learned import CHECKPOINTS_DIR
    from cirn_mj.world.scene import load_scene, scenes_dir
    from cirn_mj.tasks.suite import SUITES_DIR

    monkeypatch.delenv("CIRN_MJ_SCENES", raising=False)
    assert scenes_dir() == ROOT / "scenes_xml"
    assert load_scene("kitchen_test_00").xml_path == ROOT / "scenes_xml" / "kitchen_test_00.xml"
    assert paths.suites_dir() == SUITES_DIR == ROOT / "tasks"
    assert paths.checkpoints_dir() == CHECKPOINTS_DIR == ROOT / "agents" / "checkpoints"
    assert paths.checkout_root() == ROOT
    assert paths.data_dir() == ROOT / "cirn_mj" / "data"
    monkeypatch.setenv("CIRN_MJ_SCENES", "/elsewhere")
    assert scenes_dir() == Path("/elsewhere")


def test_import_registers_the_env_without_torch_or_opengl():
    code = ("import sys, cirn_mj, gymnasium\n"
            "assert 'cirn_mj/ObjectNav-v0' in gymnasium.registry\n"
            "heavy = [m for m in sys.modules if m.split('.')[0] in ('torch', 'OpenGL')]\n"
            "assert not heavy, heavy\n"
            "env = gymnasium.make('cirn_mj/ObjectNav-v0', scenes=['bathroom_test_00'])\n"
            "print(type(env.unwrapped).__name__)\n")
    assert _python_outside_the_checkout(code).strip() == "ObjectNavEnv"


# --- a wheel that stands on its own --------------------------------------------------------------

# What the checkout holds that is not source: environments, build outputs, caches, results.
_NOT_SOURCE_TOP = {".git", ".venv", ".ci-venv", "build", "dist", "results", ".pytest_cache", ".cache"}
_NOT_SOURCE_ANYWHERE = ("__pycache__", "*.egg-info", "*.pyc")


def _source_copy(dest: Path) -> Path:
    """The working tree without environments and build outputs, so that building the wheel
    neither writes build/ into the checkout nor picks up a stale egg-info."""
    anywhere = shutil.ignore_patterns(*_NOT_SOURCE_ANYWHERE)

    def ignore(folder: str, names: list[str]) -> set[str]:
        skip = set(anywhere(folder, names))
        return skip | (_NOT_SOURCE_TOP & set(names) if Path(folder) == ROOT else set())

    shutil.copytree(ROOT, dest, ignore=ignore)
    return dest


def _setuptools_major() -> int:
    try:
        return int(importlib.metadata.version("setuptools").split(".")[0])
    except (importlib.metadata.PackageNotFoundError, ValueError):
        return 0


def _site_dirs() -> list[str]:
    """This interpreter's site-packages folders (the installed dependencies), without the
    .pth files in them being run: that is where an editable install's finder hooks in."""
    dirs = [*site.getsitepackages(),
            *(p for p in sys.path if Path(p).name in ("site-packages", "dist-packages"))]
    return [d for d in dict.fromkeys(dirs) if Path(d).is_dir()]


# Runs in the wheel-installed package, from a folder outside the checkout: the checks that no
# module comes from the checkout, a scene by bare name, then `cirn-mj eval` of the shipped CIRN
# checkpoint (one episode per test room type, caches built on first use) and a viewer export.
_WHEEL_RUN = r"""
import json, sys
from pathlib import Path


def run(out: Path) -> dict:
    import cirn_mj
    from cirn_mj.core import paths
    from cirn_mj.cli import main
    from cirn_mj.world.scene import load_scene, scenes_dir

    scene = load_scene("kitchen_test_00")
    model = scene.compile()  # its meshes, through meshdir="meshes", beside the wheel's MJCF
    assert main(["eval", "--suite", "zs-18-4", "--agent", "cirn", "--group", "test",
                 "--episodes", "1", "--out", str(out)]) == 0
    folder = out / "zs-18-4" / "cirn"
    records = [json.loads(line) for line in (folder / "episodes.jsonl").read_text().splitlines()]
    export = out / "episode.viser"
    assert main(["view", str(folder), "--episode", records[0]["id"], "--export", str(export)]) == 0
    room = out / "room.viser"
    assert main(["view", "kitchen_test_00", "--export", str(room)]) == 0
    places = set()
    for name, module in list(sys.modules.items()):
        if name == "cirn_mj" or name.startswith("cirn_mj."):
            places.update(p for p in [getattr(module, "__file__", None),
                                      *(getattr(module, "__path__", None) or [])] if p)
    return {"cirn_mj": cirn_mj.__file__,
            "editable_finders": [repr(f) for f in sys.meta_path if "editable" in repr(f).lower()],
            "sys_path": sys.path,
            "scenes_dir": str(scenes_dir()), "suites_dir": str(paths.suites_dir()),
            "checkpoints_dir": str(paths.checkpoints_dir()),
            "scene": str(scene.xml_path), "nmesh": model.nmesh,
            "episodes": len(records), "errors": [r["error"] for r in records if r["error"]],
            "run": json.loads((folder / "run.json").read_text()),
            "export_bytes": export.stat().st_size, "room_bytes": room.stat().st_size,
            "module_places": sorted(places)}


if __name__ == "__main__":  # the cache builds spawn workers, which import this file again
    print(json.dumps(run(Path(sys.argv[1]))))
"""


@pytest.mark.packaging
def test_wheel_stands_on_its_own(tmp_path):
    """`pip wheel .` (no setuptools warning), installed `--no-deps --target` a folder: only
    cirn_mj in it, with the suites, episodes, checkpoints, embeddings and canonical scenes; from
    a folder outside the checkout, with the checkout unimportable, it evaluates the shipped CIRN
    checkpoint and exports an episode for the viewer, reading every file from the install."""
    src = _source_copy(tmp_path / "src")
    args = [sys.executable, "-m", "pip", "wheel", "--no-deps", "--disable-pip-version-check",
            "-w", str(tmp_path / "dist"), str(src)]
    if _setuptools_major() >= 77:  # offline and fast; otherwise pip fetches the build requirements
        args.insert(4, "--no-build-isolation")
    build = subprocess.run(args, capture_output=True, text=True)
    if build.returncode != 0 and "No module named" in build.stderr:
        pytest.skip(f"cannot build a wheel here: {build.stderr.strip()[-200:]}")
    assert build.returncode == 0, build.stdout[-2000:] + build.stderr[-2000:]
    output = (build.stdout + build.stderr).splitlines()
    warnings = [line for line in output if re.search(r"\w*Warning\b", line)]  # pip's own say WARNING
    assert not warnings, "setuptools warned:\n" + "\n".join(warnings)

    wheel = next((tmp_path / "dist").glob("cirn_mj-*.whl"))
    with zipfile.ZipFile(wheel) as archive:
        names = set(archive.namelist())
        meta = archive.read(next(n for n in names if n.endswith(".dist-info/METADATA"))).decode()
        entry_points = archive.read(next(n for n in names if n.endswith("entry_points.txt"))).decode()
    tops = {n.split("/")[0] for n in names if not n.split("/")[0].endswith((".dist-info", ".data"))}
    assert tops == {"cirn_mj"}, tops
    installs_as = {"cirn_mj": "cirn_mj", "agents": "cirn_mj/agents", "tasks": "cirn_mj/tasks",
                   "eval": "cirn_mj/eval", "scenes_xml": "cirn_mj/scenes_xml"}
    # Every module and every data file an installed cirn-mj reads.
    shipped = [path for pattern in ("cirn_mj/**/*.py", "agents/**/*.py", "tasks/*.py", "eval/*.py",
                                    "cirn_mj/data/*", "agents/checkpoints/*.pt", "tasks/*.toml",
                                    "tasks/episodes/*/*.json.gz", "scenes_xml/*.xml", "scenes_xml/*.json",
                                    "scenes_xml/meshes/*")
               for path in ROOT.glob(pattern)]
    missing = []
    for path in shipped:
        top, *rest = path.relative_to(ROOT).parts
        if "__pycache__" not in rest:
            name = "/".join([installs_as[top], *rest])
            missing += [] if name in names else [name]
    assert not missing, f"not in the wheel: {missing[:10]}"
    assert {"cirn_mj/scenes_xml/kitchen_test_00.xml", "cirn_mj/scenes_xml/index.json"} <= names
    assert "cirn_mj/scenes_xml/contact_sheet.png" not in names
    assert "License-Expression: MIT" in meta
    assert any(n.endswith(".dist-info/licenses/LICENSE") for n in names)
    assert "[cirn_mj.agents]" in entry_points and "cirn = cirn_mj.agents.cirn:CirnAgent" in entry_points

    target = tmp_path / "site"
    install = subprocess.run([sys.executable, "-m", "pip", "install", "--no-deps", "-q",
                              "--disable-pip-version-check", "--target", str(target), str(wheel)],
                             capture_output=True, text=True)
    assert install.returncode == 0, install.stderr[-2000:]

    # `python -S`: no site module, so no .pth file runs and no editable finder can map cirn_mj
    # to the checkout; PYTHONPATH is the install, then the dependencies' site-packages.
    work = tmp_path / "work"
    work.mkdir()
    (work / "run.py").write_text(_WHEEL_RUN)
    env = {k: v for k, v in os.environ.items() if k not in ("PYTHONPATH", "PYTHONHOME", "CIRN_MJ_SCENES")}
    env.update(PYTHONPATH=os.pathsep.join([str(target), *_site_dirs()]),
               CIRN_MJ_CACHE=str(tmp_path / "cache"))
    result = subprocess.run([sys.executable, "-S", "run.py", str(tmp_path / "out")], cwd=work,
                            env=env, capture_output=True, text=True, timeout=600)
    assert result.returncode == 0, result.stdout[-2000:] + result.stderr[-3000:]
    facts = json.loads(result.stdout.strip().splitlines()[-1])

    installed = target / "cirn_mj"
    assert Path(facts["cirn_mj"]) == installed / "__init__.py"
    assert not facts["editable_finders"], facts["editable_finders"]
    assert not [p for p in facts["sys_path"] if p and Path(p).resolve() in (ROOT, ROOT / "tests")]
    foreign = [p for p in facts["module_places"] if Path(p).exists() and not Path(p).is_relative_to(target)]
    assert not foreign, f"cirn_mj modules from outside the install: {foreign[:5]}"
    assert Path(facts["scenes_dir"]) == installed / "scenes_xml"
    assert Path(facts["scene"]) == installed / "scenes_xml" / "kitchen_test_00.xml" and facts["nmesh"] > 0
    assert Path(facts["suites_dir"]) == installed / "tasks"
    assert Path(facts["checkpoints_dir"]) == installed / "agents" / "checkpoints"
    assert Path(facts["run"]["checkpoint"]).parent == installed / "agents" / "checkpoints", facts["run"]
    assert facts["episodes"] == 4 and not facts["errors"], facts
    assert facts["export_bytes"] > 10_000 and facts["room_bytes"] > 10_000
    assert any((tmp_path / "cache").glob("*.npz")), "caches are built into $CIRN_MJ_CACHE"
