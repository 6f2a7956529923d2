"""The library's import graph has no circle: module-level and function-level imports alike.

Every module of the installed `cirn_mj` is parsed (the checkout's `cirn_mj/`, and `agents/`,
`eval/`, `tasks/`, which install as `cirn_mj.agents`, `cirn_mj.eval`, `cirn_mj.tasks`), every
`import` and `from ... import` anywhere in it (inside functions too) is an edge to the module
it names, and the graph's strongly connected components must all be single modules.
"""

from __future__ import annotations

import ast
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
FOLDERS = {"cirn_mj": "cirn_mj", "agents": "cirn_mj.agents", "eval": "cirn_mj.eval",
           "tasks": "cirn_mj.tasks"}


def library_modules() -> dict[str, Path]:
    """Dotted name -> file of every module of the installed package."""
    modules = {}
    for folder, package in FOLDERS.items():
        for path in sorted((ROOT / folder).rglob("*.py")):
            parts = list(path.relative_to(ROOT / folder).with_suffix("").parts)
            if parts[-1] == "__init__":
                parts = parts[:-1]
            modules[".".join([package, *parts])] = path
    return modules


def imported(name: str, path: Path, modules) -> set[str]:
    """The library modules that module `name` (file `path`) imports anywhere in its body."""
    package = name.split(".") if path.name == "__init__.py" else name.split(".")[:-1]
    out = set()
    for node in ast.walk(ast.parse(path.read_text(), str(path))):
        if isinstance(node, ast.Import):
            out.update(a.name for a in node.names if a.name in modules)
        elif isinstance(node, ast.ImportFrom):
            base = package[:len(package) - node.level + 1] if node.level else []
            source = ".".join(base + ([node.module] if node.module else []))
            for alias in node.names:  # `from pkg import module` imports the module
                full = f"{source}.{alias.name}"
                if full in modules:
                    out.add(full)
                elif source in modules:
                    out.add(source)
    out.discard(name)
    return out


def import_graph() -> dict[str, set[str]]:
    modules = library_modules()
    return {name: imported(name, path, modules) for name, path in modules.items()}


def circles(graph: dict[str, set[str]]) -> list[list[str]]:
    """The strongly connected components of more than one module (Tarjan, iteratively)."""
    index, low, on_stack, stack, found = {}, {}, set(), [], []
    for root in graph:
        if root in index:
            continue
        work = [(root, iter(sorted(graph[root])))]
        index[root] = low[root] = len(index)
        stack.append(root)
        on_stack.add(root)
        while work:
            node, children = work[-1]
            child = next(children, None)
            if child is None:
                work.pop()
                if work:
                    low[work[-1][0]] = min(low[work[-1][0]], low[node])
                if low[node] == index[node]:
                    component = []
                    while True:
                        member = stack.pop()
                        on_stack.discard(member)
                        component.append(member)
                        if member == node:
                            break
                    if len(component) > 1:
                        found.append(sorted(component))
            elif child not in index:
                index[child] = low[child] = len(index)
                stack.append(child)
                on_stack.add(child)
                work.append((child, iter(sorted(graph[child]))))
            elif child in on_stack:
                low[node] = min(low[node], index[child])
    return found


def test_the_library_has_no_import_circle():
    graph = import_graph()
    assert len(graph) > 100  # the whole package was read
    assert "cirn_mj.nav.navcache" in graph["cirn_mj.envs.vector_env"]  # edges are found
    assert "cirn_mj.scenegen.prepare" in graph["cirn_mj.envs.env"]  # function-level ones too
    assert circles(graph) == []


def test_the_circle_finder_finds_circles():
    graph = {"a": {"b"}, "b": {"c"}, "c": {"a"}, "d": {"a"}, "e": {"e"}}
    assert circles(graph) == [["a", "b", "c"]]
    assert circles({"x": {"y"}, "y": set()}) == []


# The library's layers, lowest first: a module imports from its own layer or lower ones only.
# Above them are the jobs (agents, tasks, eval, train, bench, cli, viewer), which may use any
# layer; `docs/design.md` draws this picture.
LAYERS = ("core", "spec", "world", "render", "nav", "scenegen", "robustness", "envs")


def layer_of(module: str) -> int:
    parts = module.split(".")
    if len(parts) > 1 and parts[1] in LAYERS:
        return LAYERS.index(parts[1])
    return len(LAYERS)  # a job, or the top package


def upward_imports(graph: dict[str, set[str]]) -> list[str]:
    return [f"{m} -> {e}" for m, edges in sorted(graph.items()) for e in sorted(edges)
            if layer_of(m) < len(LAYERS) and layer_of(e) > layer_of(m)]


def test_each_layer_imports_only_from_its_own_or_lower_layers():
    graph = import_graph()
    assert {m.split(".")[1] for m in graph if layer_of(m) < len(LAYERS)} == set(LAYERS)
    assert upward_imports(graph) == []
    assert upward_imports({"cirn_mj.core.files": {"cirn_mj.nav.navcache"}}) == [
        "cirn_mj.core.files -> cirn_mj.nav.navcache"]


def test_the_public_api_is_importable_from_the_top_and_costs_nothing_until_used():
    code = ("import sys, cirn_mj; heavy = [m for m in ('torch', 'cirn_mj.envs.env', 'trimesh') "
            "if m in sys.modules]; assert not heavy, heavy; "
            "from cirn_mj import ObjectNavEnv, VectorObjectNavEnv, load_suite, evaluate, load_scene; "
            "from cirn_mj.envs.env import ObjectNavEnv as env; assert ObjectNavEnv is env; "
            "assert load_suite('zs-18-4').name == 'zs-18-4' and callable(evaluate); "
            "assert load_scene('kitchen_test_03').room_type == 'kitchen'; "
            "import gymnasium; assert gymnasium.spec('cirn_mj/ObjectNav-v0').entry_point == "
            "'cirn_mj.envs.env:ObjectNavEnv'")
    import subprocess
    import sys

    subprocess.run([sys.executable, "-c", code], check=True)
