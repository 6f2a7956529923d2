"""`cirn-mj analyse`: behaviour numbers read from an agent's records and the scene caches."""

from __future__ import annotations

import numpy as np
from conftest import SCENES, run_cli, write_small_suite


def test_analyse_reads_what_an_agent_did(tmp_path, capsys, scene_cache):
    from cirn_mj.eval.episode_analysis import analyse_results

    for name in SCENES.values():
        scene_cache(name)
    suite = write_small_suite(tmp_path / "suite", "mini-analyse", per_group=8)
    out = tmp_path / "results"
    for agent in ("spin", "random"):
        assert run_cli(capsys, "eval", "--suite", str(suite), "--agent", agent, "--out", str(out)).returncode == 0
    numbers = analyse_results(out, "mini-analyse", ["spin", "random"], "train_class")
    spin, random = numbers["spin"], numbers["random"]
    assert spin["episodes"] == random["episodes"] > 0
    assert spin["ended: failed Done"] == 0  # spin calls Done only in reach
    assert spin["starts in reach: Done at once"] in (None, 100.0)
    assert 20 <= spin["actions that are MoveAhead"] <= 30  # one step in four
    for agent in numbers.values():
        assert agent["SR, Done at first in-reach view"] >= agent["SR"]
        ends = agent["ended: success"] + agent["ended: failed Done"] + agent["ended: step limit"]
        assert abs(ends - 100) < 0.2 and agent["ended: success"] == agent["SR"]
    assert random["ended: failed Done"] > 0  # random calls Done anywhere
    shown = run_cli(capsys, "analyse", str(out), "--suite", "mini-analyse", "--agents", "spin", "random")
    assert shown.returncode == 0 and "| SR, Done at first in-reach view |" in shown.stdout
    missing = run_cli(capsys, "analyse", str(out), "--suite", "mini-analyse", "--agents", "cirn")
    assert missing.returncode == 2 and "no records of 'cirn'" in missing.stderr


class _StubGraph:
    def __init__(self, instance_class):
        self.instance_class = np.asarray(instance_class)


class _StubCache:
    """A scene cache of two views: state 0 sees 48 crowding instances and, least visible
    of all, the target within reach (the 49th: the agent's observation cuts it); state 1
    sees the target alone, within reach."""

    def __init__(self, target_id: int, other_id: int):
        self.graph = _StubGraph([other_id] * 48 + [target_id])
        crowd = np.arange(48)
        self.views = {0: (np.append(crowd, 48), np.append(np.full(48, 100), 20), np.full(49, 1.0)),
                      1: (np.array([48]), np.array([500]), np.array([1.2]))}

    def detections(self, state):
        inst, pixels, distance = self.views[state]
        return (inst.astype(np.int16), np.zeros((len(inst), 4), np.int16), pixels.astype(np.int32),
                distance.astype(np.float32))


def test_analysis_judges_the_view_the_agent_observed():
    """A target cut from a busy view (`rules.MAX_DETECTIONS`) was neither detected nor in reach
    for the agent: its first in-reach view is the next one, and the ideal stop's SPL pays."""
    from cirn_mj.eval.episode_analysis import _Views, analyse_records
    from cirn_mj.spec.rules import DONE, MOVE_AHEAD, MAX_DETECTIONS
    from cirn_mj.spec.taxonomy import CLASS_ID

    assert MAX_DETECTIONS == 48  # the stub's crowd fills exactly the observation
    views = _Views()
    views._caches["stub"] = _StubCache(CLASS_ID["Microwave"], CLASS_ID["Chair"])
    assert views("stub", 0, "Microwave") == (False, False)
    assert views("stub", 1, "Microwave") == (True, True)
    assert views("stub", 0, "Chair") == (True, True)
    row = {"id": "train_class-0000", "scene": "stub", "target": "Microwave", "states": [0, 1],
           "actions": [MOVE_AHEAD, DONE], "success": True, "L": 1, "P": 2, "end": "success"}
    numbers = analyse_records([row], views)
    assert numbers["first view in reach (mean step)"] == 1.0
    assert numbers["first target detection (median step)"] == 1.0
    assert numbers["starts in reach: Done at once"] is None
    assert numbers["SPL, Done at first in-reach view"] == 50.0
    assert numbers["successes: actions after first in reach"] == 0.0


def test_in_reach_is_where_done_succeeds(scene_cache):
    """On a real cache, the analysis' "in reach" is the env's success test: the goal states
    of each class present (the cache's visibility table, which the envs' success reads)."""
    from cirn_mj.eval.episode_analysis import _Views

    name = SCENES["bathroom"]
    cache = scene_cache(name)
    views = _Views()
    names = {inst.cls for inst in cache.scene.instances}
    for cls in sorted(names):
        instances = [k for k, inst in enumerate(cache.scene.instances) if inst.cls == cls]
        goal = cache.graph.visible[:, instances].any(axis=1)
        reach = np.array([views(name, s, cls)[1] for s in range(cache.graph.n_states)])
        np.testing.assert_array_equal(reach, goal, err_msg=cls)
        assert goal.any()
