"""Each task rule has one home, the `rules` module of `cirn_mj`, and the rest of the code asks it.

The success distance is the rule most often copied: a `d <= SUCCESS_DISTANCE` in float64, or a
literal 1.5, decides differently from the rule's float32 test at the limit and drifts when the
rule changes. `test_no_module_but_rules_compares_with_the_success_distance` parses every module
of `cirn_mj`, its agents and its evaluation code (found by walking the installed packages'
folders, wherever modules move within them) and fails on any comparison with it outside
`rules.py`. The other tests check that callers which used to hold copies now follow the rule."""

from __future__ import annotations

import ast
import importlib.util
from pathlib import Path

import numpy as np
import pytest

from cirn_mj.spec import rules

PACKAGES = ("cirn_mj", "cirn_mj.agents", "cirn_mj.eval")  # agents/ and eval/ install under cirn_mj
RULES_MODULE = "rules.py"
RULE_NAMES = {"SUCCESS_DISTANCE", "SUCCESS_DISTANCE_F32"}
LIMIT = 1.5  # the success distance as a literal: what a copy of the rule looks like
DISTANCE_WORDS = ("dist", "reach")
COMPARING_CALLS = {"less", "less_equal", "greater", "greater_equal", "isclose", "minimum", "maximum"}


def module_files() -> list[Path]:
    """Every .py file under the folders of PACKAGES (subpackages included), once."""
    files: set[Path] = set()
    for name in PACKAGES:
        for folder in importlib.util.find_spec(name).submodule_search_locations:
            files.update(p.resolve() for p in Path(folder).rglob("*.py"))
    return sorted(files)


def _rule_aliases(tree: ast.AST) -> set[str]:
    """The names a module refers to the success distance by: the rule's own, and any it
    imports it as."""
    names = set(RULE_NAMES)
    for node in ast.walk(tree):
        if isinstance(node, ast.ImportFrom):
            names |= {a.asname for a in node.names if a.name in RULE_NAMES and a.asname}
    for node in ast.walk(tree):  # LIMIT = SUCCESS_DISTANCE
        if isinstance(node, ast.Assign) and _is_rule(node.value, names):
            names |= {t.id for t in node.targets if isinstance(t, ast.Name)}
    return names


def _is_rule(node: ast.AST, aliases: set[str]) -> bool:
    return (isinstance(node, ast.Name) and node.id in aliases) or \
        (isinstance(node, ast.Attribute) and node.attr in RULE_NAMES)


def _is_literal_limit(node: ast.AST) -> bool:
    """1.5 itself, or wrapped in a call such as np.float32(1.5)."""
    if isinstance(node, ast.Call):
        return any(_is_literal_limit(a) for a in node.args)
    return isinstance(node, ast.Constant) and type(node.value) in (int, float) and node.value == LIMIT


def _distance_like(node: ast.AST) -> bool:
    """Whether an expression names a distance: an identifier, attribute or string key in it
    holds one of DISTANCE_WORDS (`distance`, `obs["distance"][:n]`, `det.dist`, `reach`)."""
    for sub in ast.walk(node):
        word = sub.id if isinstance(sub, ast.Name) else sub.attr if isinstance(sub, ast.Attribute) else \
            sub.value if isinstance(sub, ast.Constant) and isinstance(sub.value, str) else ""
        if any(w in word.lower() for w in DISTANCE_WORDS):
            return True
    return False


def rule_copies(source: str) -> list[tuple[int, str]]:
    """(line, what) for each comparison in `source` that copies the success rule."""
    tree = ast.parse(source)
    aliases = _rule_aliases(tree)
    found = []
    for node in ast.walk(tree):
        if isinstance(node, ast.Compare):
            operands = [node.left, *node.comparators]
        elif isinstance(node, ast.Call) and getattr(node.func, "attr", getattr(node.func, "id", "")) in COMPARING_CALLS:
            operands = list(node.args)
        else:
            continue
        if any(_is_rule(o, aliases) for o in operands):
            found.append((node.lineno, "compares with SUCCESS_DISTANCE"))
        elif any(_is_literal_limit(o) for o in operands) and any(_distance_like(o) for o in operands):
            found.append((node.lineno, f"compares a distance with the literal {LIMIT}"))
    return found


def test_no_module_but_rules_compares_with_the_success_distance():
    files = module_files()
    homes = [f for f in files if f.name == RULES_MODULE and "cirn_mj" in f.parts]
    assert len(homes) == 1, homes  # the rule's one home was found
    assert len(files) > 60 and any(f.name == "example_agent.py" for f in files)
    assert any(f.name == "episode_analysis.py" for f in files)
    copies = [f"{f}:{line}: {what}" for f in files if f not in homes
              for line, what in rule_copies(f.read_text(encoding="utf-8"))]
    assert not copies, "call rules.within_reach / sees_target instead:\n" + "\n".join(copies)


@pytest.mark.parametrize("source", [
    "from cirn_mj.spec.rules import SUCCESS_DISTANCE\nok = d <= SUCCESS_DISTANCE",
    "from cirn_mj import rules\nok = rules.SUCCESS_DISTANCE >= dist",
    "from cirn_mj.spec.rules import SUCCESS_DISTANCE_F32 as LIMIT\nok = 0 < d < LIMIT",
    "ok = [c for c in cells if near[c] <= SUCCESS_DISTANCE]",
    "ok = np.less_equal(d, rules.SUCCESS_DISTANCE)",
    "ok = np.any(target & (observation['distance'][:n] <= 1.5))",
    "ok = detection.dist < np.float32(1.5)",
    "ok = 1.5 >= reach_m",
    "from cirn_mj import rules\nLIMIT = rules.SUCCESS_DISTANCE\nok = d <= LIMIT",
])
def test_the_check_finds_copies_of_the_rule(source):
    assert len(rule_copies(source)) == 1


@pytest.mark.parametrize("source", [
    "ok = within_reach(distance)",
    "key = f'dist{SUCCESS_DISTANCE}'",
    "LIMIT = SUCCESS_DISTANCE",
    "ok = height < 1.5",
    "wait(seconds=1.5)",
    "ok = distance <= 2.5",
    "ok = [c for c in order if reach[c]]",
])
def test_the_check_leaves_other_code_alone(source):
    assert rule_copies(source) == []


def test_cells_in_reach_decides_as_success_does():
    """The findability check's pre-filter keeps a cell whose float64 distance is over 1.5 m
    but rounds to it in float32 (such a cell exists: bedroom_test_06's cell 31 is
    1.5000000000000002 m from its window), and drops one a float32 step beyond."""
    from cirn_mj.nav.navcache import cells_in_reach

    box = np.array([[0.0, 0.0, 0.0, 1.0, 1.0, 1.0]])  # AABB x1, y1, z1, x2, y2, z2
    step = float(np.spacing(rules.SUCCESS_DISTANCE_F32))
    gaps = [1.0, 1.5, 1.5 + step / 4, 1.5 + step, 0.2, 3.0]
    points = np.array([[1.0 + g, 0.5] for g in gaps])
    assert cells_in_reach(points, box) == [4, 0, 1, 2]  # nearest first
    assert (1.5 + step / 4 > rules.SUCCESS_DISTANCE) and rules.within_reach(1.5 + step / 4)


def test_the_example_agent_asks_the_rule(monkeypatch):
    """The copy-anywhere agent calls Done by `rules.within_reach`: at exactly the limit, not a
    float32 step beyond, and where the rule says once the rule changes."""
    from cirn_mj.agents.example_agent import TurnAndLookAgent

    def observation(distance):
        obs = {"count": 2, "target": 7, "class_id": np.array([3, 7, -1], np.int32),
               "distance": np.array([0.5, distance, 0.0], np.float32)}
        return obs

    agent = TurnAndLookAgent()
    agent.reset(None)
    limit = rules.SUCCESS_DISTANCE_F32
    assert agent.act(observation(limit)) == rules.DONE
    assert agent.act(observation(np.nextafter(limit, np.float32(2)))) == rules.MOVE_AHEAD
    monkeypatch.setattr(rules, "SUCCESS_DISTANCE_F32", np.float32(2.0))
    assert agent.act(observation(1.8)) == rules.DONE


def test_the_train_bench_rolls_out_the_rules_actions_and_step_reward():
    """`bench train`'s network-only floor feeds the loss the task's actions and step reward."""
    import torch

    from cirn_mj.bench.train import ready_rollout

    actions, rewards, dones = ready_rollout(n=4096, rollout=3)
    assert actions.shape == (3, 4096) and set(actions.unique().tolist()) == set(range(rules.N_ACTIONS))
    assert len(rewards) == len(dones) == 3
    assert all(torch.equal(r, torch.full((4096,), rules.STEP_PENALTY)) for r in rewards)
    assert all(not d.any() for d in dones)
