"""The library's import graph has no circle (module-level and function-level imports alike),
each library layer imports only from its own or lower layers, the design doc's picture of
the layers is the one the code draws, and the public API is importable from the top.
The graph and the picture come from `scripts/layers.py`."""

from __future__ import annotations

import subprocess
import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "scripts"))
import layers  # noqa: E402  (scripts/ is not a package)


def test_the_library_has_no_import_circle():
    graph = layers.import_graph()
    assert len(graph) > 100  # the whole package was read
    assert "cirn_mj.nav.navcache" in graph["cirn_mj.envs.vector_env"]  # edges are found
    assert "cirn_mj.scenegen.prepare" in graph["cirn_mj.envs.env"]  # function-level ones too
    assert layers.circles(graph) == []


def test_the_circle_finder_finds_circles():
    graph = {"a": {"b"}, "b": {"c"}, "c": {"a"}, "d": {"a"}, "e": {"e"}}
    assert layers.circles(graph) == [["a", "b", "c"]]
    assert layers.circles({"x": {"y"}, "y": set()}) == []


def test_each_layer_imports_only_from_its_own_or_lower_layers():
    graph = layers.import_graph()
    in_layers = {m.split(".")[1] for m in graph if layers.layer_of(m) < len(layers.LAYERS)}
    assert in_layers == set(layers.LAYERS)
    assert layers.upward_imports(graph) == []
    assert layers.upward_imports({"cirn_mj.core.files": {"cirn_mj.nav.navcache"}}) == [
        "cirn_mj.core.files -> cirn_mj.nav.navcache"]


def test_ls_cirn_mj_shows_the_layers_and_the_jobs():
    folders = {p.name for p in (layers.ROOT / "cirn_mj").iterdir() if (p / "__init__.py").is_file()}
    assert folders == set(layers.LAYERS) | {"train", "dm_env", "bench", "viewer", "cli"}
    loose = sorted(p.name for p in (layers.ROOT / "cirn_mj").glob("*.py"))
    assert loose == ["__init__.py"]  # every module lives in a layer


def test_the_design_doc_pictures_the_layers_the_code_has():
    text = layers.DESIGN.read_text()
    assert layers.redraw(text, layers.mermaid(layers.import_graph())) == text, \
        "docs/design.md's picture is stale: run `python scripts/layers.py --write`"
    assert "  envs --> robustness" in text


def test_the_public_api_is_importable_from_the_top_and_costs_nothing_until_used():
    code = ("import sys, cirn_mj; heavy = [m for m in ('torch', 'cirn_mj.envs.env', 'trimesh') "
            "if m in sys.modules]; assert not heavy, heavy; "
            "from cirn_mj import ObjectNavEnv, VectorObjectNavEnv, load_suite, evaluate, load_scene; "
            "from cirn_mj.envs.env import ObjectNavEnv as env; assert ObjectNavEnv is env; "
            "assert load_suite('zs-18-4').name == 'zs-18-4' and callable(evaluate); "
            "assert load_scene('kitchen_test_03').room_type == 'kitchen'; "
            "import gymnasium; assert gymnasium.spec('cirn_mj/ObjectNav-v0').entry_point == "
            "'cirn_mj.envs.env:ObjectNavEnv'")
    subprocess.run([sys.executable, "-c", code], check=True)


def test_every_module_says_what_it_is():
    import ast

    bare = [str(path.relative_to(layers.ROOT)) for path in layers.library_modules().values()
            if not ast.get_docstring(ast.parse(path.read_text()))]
    assert bare == []


def test_every_package_of_the_library_is_shipped():
    import tomllib

    config = tomllib.loads((layers.ROOT / "pyproject.toml").read_text())["tool"]["setuptools"]
    packages = {name for name, path in layers.library_modules().items()
                if path.name == "__init__.py"}
    assert packages <= set(config["packages"])
