"""The library's import graph, its circles, its layers, and the picture of them in the design doc.

    python scripts/layers.py            # print the mermaid diagram of the layers
    python scripts/layers.py --write    # redraw it in docs/design.md (between its markers)
    python scripts/layers.py --check    # exit 1 on an import circle or an upward import

Every module of the installed `cirn_mj` is parsed (the checkout's `cirn_mj/`, and `agents/`,
`eval/`, `tasks/`, which install as `cirn_mj.agents`, `cirn_mj.eval`, `cirn_mj.tasks`); every
`import` and `from ... import` anywhere in a module (inside functions too) is an edge to the
library module it names. `tests/test_import_graph.py` holds the graph to: no circle, and each
library layer importing only from its own or lower ones; and holds the committed picture to
the one this draws.
"""

from __future__ import annotations

import ast
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
FOLDERS = {"cirn_mj": "cirn_mj", "agents": "cirn_mj.agents", "eval": "cirn_mj.eval",
           "tasks": "cirn_mj.tasks"}
# The library's layers, lowest first: a module imports from its own layer or lower ones only.
# Above them are the jobs, which may use any layer and each other.
LAYERS = ("core", "spec", "world", "render", "nav", "scenegen", "robustness", "envs")
JOBS = ("agents", "tasks", "train", "eval", "dm_env", "bench", "viewer", "cli")
DESIGN = ROOT / "docs" / "design.md"
BEGIN, END = "<!-- layers: drawn by scripts/layers.py -->", "<!-- /layers -->"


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
                    component = [stack.pop()]
                    while component[-1] != node:
                        component.append(stack.pop())
                    on_stack.difference_update(component)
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


def layer_of(module: str) -> int:
    parts = module.split(".")
    if len(parts) > 1 and parts[1] in LAYERS:
        return LAYERS.index(parts[1])
    return len(LAYERS)  # a job, or the top package


def upward_imports(graph: dict[str, set[str]]) -> list[str]:
    return [f"{m} -> {e}" for m, edges in sorted(graph.items()) for e in sorted(edges)
            if layer_of(m) < len(LAYERS) and layer_of(e) > layer_of(m)]


def package_edges(graph: dict[str, set[str]]) -> dict[str, set[str]]:
    """Which subpackage imports which (the top package's own module left out)."""
    def package(module: str) -> str:
        return module.split(".")[1] if module.count(".") else ""
    edges: dict[str, set[str]] = {}
    for module, targets in graph.items():
        for target in targets:
            a, b = package(module), package(target)
            if a and b and a != b:
                edges.setdefault(a, set()).add(b)
    return edges


def _reduced(edges: dict[str, set[str]], node: str) -> list[str]:
    """`node`'s library layers not reachable through another of them (the picture's edges)."""
    def below(layer: str) -> set[str]:
        seen, todo = set(), [layer]
        while todo:
            for nxt in edges.get(todo.pop(), ()):
                if nxt in LAYERS and nxt not in seen:
                    seen.add(nxt)
                    todo.append(nxt)
        return seen
    direct = {e for e in edges.get(node, ()) if e in LAYERS}
    return sorted((e for e in direct if not any(e in below(o) for o in direct - {e})),
                  key=LAYERS.index)


def mermaid(graph: dict[str, set[str]]) -> str:
    """The layers as a mermaid flowchart: each library layer and job with arrows to the layers
    it imports directly and does not already reach through another."""
    edges = package_edges(graph)
    lines = ["```mermaid", "flowchart BT", "  subgraph jobs"]
    lines += [f"    {job}" for job in JOBS]
    lines += ["  end", "  subgraph library"]
    lines += [f"    {layer}" for layer in LAYERS]
    lines.append("  end")
    for node in (*LAYERS, *JOBS):
        lines += [f"  {node} --> {target}" for target in _reduced(edges, node)]
    return "\n".join(lines + ["```"])


def redraw(text: str, picture: str) -> str:
    """`text` (the design doc) with the picture between the markers replaced by `picture`."""
    head, _, rest = text.partition(BEGIN)
    _, _, tail = rest.partition(END)
    if not rest:
        raise SystemExit(f"{DESIGN} lacks the marker {BEGIN!r}")
    return f"{head}{BEGIN}\n{picture}\n{END}{tail}"


def main(argv: list[str]) -> int:
    graph = import_graph()
    if "--check" in argv:
        problems = [" <-> ".join(c) for c in circles(graph)] + upward_imports(graph)
        print("\n".join(problems) or "no import circle, no upward import")
        return 1 if problems else 0
    if "--write" in argv:
        DESIGN.write_text(redraw(DESIGN.read_text(), mermaid(graph)))
        print(f"redrew the layers in {DESIGN}")
        return 0
    print(mermaid(graph))
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
