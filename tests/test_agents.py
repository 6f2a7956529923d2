"""The agent protocol: naming agents every way, the runner with and without act_batch,
privileged information, agents that misbehave, and the built-in agents."""

from __future__ import annotations

import numpy as np
import pytest

from cirn_mj.agents import Agent, Task, is_batched, load_agent_class, make_agent, registered_agents
from cirn_mj.nav.episodes import sample_episodes
from cirn_mj.core.errors import CirnError
from cirn_mj.eval.metrics import compute_metrics
from cirn_mj.eval.runner import run_episodes, specs_for
from cirn_mj.spec.rules import within_reach
from cirn_mj.spec.taxonomy import TARGETS

from conftest import SCENES

SCENE_LIST = sorted(SCENES.values())


@pytest.fixture(scope="module")
def specs(scene_cache):
    for name in SCENE_LIST:
        scene_cache(name)
    return specs_for(sample_episodes(SCENE_LIST, 40, seed=3), "t")


class GreedyBoxAgent:
    """A deterministic agent for tests: turns until the target is in view, walks at it, Done
    when close; with `act_batch`, the same rule on every row (so both engines must agree)."""

    def reset(self, task):
        pass

    def act(self, observation):
        return int(self.act_batch({k: np.asarray(v)[None] for k, v in observation.items()},
                                  np.array([False]))[0])

    def act_batch(self, observations, first):
        n = observations["count"]
        k = observations["class_id"].shape[1]
        valid = np.arange(k) < n[:, None]
        target = observations["class_id"] == observations["target"][:, None]
        near = within_reach(observations["distance"])
        seen = (valid & target).any(1)
        close = (valid & target & near).any(1)
        return np.where(close, 5, np.where(seen, 0, 1)).astype(np.int64)


# --- naming ---------------------------------------------------------------------------------------

def test_builtins_are_registered_entry_points():
    eps = registered_agents()
    assert {"random", "oracle", "cirn", "ssnet"} <= set(eps)
    assert all(eps[n].value.startswith("cirn_mj.agents.") for n in ("random", "oracle", "cirn", "ssnet"))
    assert load_agent_class("random").__name__ == "RandomAgent"


def test_module_and_file_names(tmp_path):
    assert load_agent_class("cirn_mj.agents.oracle:OracleAgent").__name__ == "OracleAgent"
    outside = tmp_path / "elsewhere" / "my_agent.py"
    outside.parent.mkdir()
    outside.write_text("class Mine:\n    def reset(self, task):\n        pass\n"
                       "    def act(self, obs):\n        return 5\n")
    agent = make_agent(f"{outside}:Mine")
    assert agent.act({}) == 5 and not is_batched(agent)


@pytest.mark.parametrize("name, message", [
    ("nobody", "unknown agent 'nobody'; allowed: approach, cirn, cirn-il, frontier, oracle, random, spin, ssnet"),
    ("/no/such/file.py:X", "agent file '/no/such/file.py' does not exist"),
    ("no_such_module_xyz:X", "agent module 'no_such_module_xyz' is not importable"),
    ("cirn_mj.agents.oracle:Missing", "has no attribute 'Missing'"),
    ("cirn_mj.agents:Task", "has no reset(task) method"),
])
def test_bad_agent_names(name, message):
    with pytest.raises(CirnError, match=message.replace("(", r"\(").replace(")", r"\)")):
        load_agent_class(name)


def test_plugin_that_fails_to_import_or_lacks_act(tmp_path):
    broken = tmp_path / "broken.py"
    broken.write_text("import no_such_dependency_abc\n")
    with pytest.raises(CirnError, match="fails to import: ModuleNotFoundError"):
        load_agent_class(f"{broken}:A")
    lazy = tmp_path / "lazy.py"
    lazy.write_text("class A:\n    def reset(self, task):\n        pass\n")
    with pytest.raises(CirnError) as error:
        load_agent_class(f"{lazy}:A")
    assert str(error.value) == (f"agent '{lazy}:A' (A) has no act(observation) method; an agent needs "
                                "reset(task) and act(observation) (see agents/example_agent.py)")


def test_agents_are_checked_against_the_protocol():
    """The loader's check is the `Agent` protocol's: what it accepts is an `Agent`."""
    from pathlib import Path

    import cirn_mj.agents

    example = Path(cirn_mj.agents.__file__).with_name("example_agent.py")
    assert example.is_file(), "the error message points at it"
    for name in ("random", "oracle", "cirn", "ssnet", f"{example}:TurnAndLookAgent"):
        assert isinstance(make_agent(name), Agent), name


def test_constructor_gets_only_what_it_accepts(tmp_path):
    path = tmp_path / "kw.py"
    path.write_text("class A:\n    def __init__(self, seed=0):\n        self.seed = seed\n"
                    "    def reset(self, t):\n        pass\n    def act(self, o):\n        return 1\n")
    assert make_agent(f"{path}:A", seed=7).seed == 7
    with pytest.raises(CirnError, match="takes no checkpoint"):
        make_agent(f"{path}:A", checkpoint="x.pt")


# --- the runner ---------------------------------------------------------------------------------

def test_oracle_succeeds_everywhere_with_spl_1(specs):
    results = run_episodes(make_agent("oracle"), specs)
    m = compute_metrics(results)
    assert m["L>=1"]["SR"] == 100.0 and m["L>=1"]["SPL"] == 100.0
    assert all(r.P == r.L and r.end == "success" for r in results)


def test_privileged_information_only_for_privileged_agents(specs):
    seen = []

    class Spy:
        def reset(self, task):
            seen.append(task)

        def act(self, obs):
            return 5

    run_episodes(Spy(), specs[:3])
    assert all(isinstance(t, Task) and t.shortest_path is None for t in seen)
    assert {t.room_type for t in seen} <= set(TARGETS) and all(t.max_steps in (100, 200) for t in seen)


def test_batched_and_single_engines_agree(specs):
    agent = GreedyBoxAgent()
    batched = {r.id: r for r in run_episodes(agent, specs, batch=7)}
    single = {r.id: r for r in run_episodes(agent, specs, engine="single")}
    assert batched.keys() == single.keys() == {s.id for s in specs}
    for key in batched:
        assert batched[key].to_json() == single[key].to_json(), key
    assert 0 < np.mean([r.success for r in batched.values()]) < 1


def test_random_agent_is_reproducible_per_episode(specs):
    a = {r.id: r.actions for r in run_episodes(make_agent("random", seed=1), specs)}
    b = {r.id: r.actions for r in run_episodes(make_agent("random", seed=1), specs[::-1])}
    assert a == b, "an episode's actions do not depend on which episodes ran before it"


def test_misbehaving_agents_fail_their_episode_and_the_run_goes_on(specs):
    class Flaky:
        def reset(self, task):
            self.n = 0
            self.target = task.target

        def act(self, obs):
            self.n += 1
            if self.target == "Mirror" and self.n == 2:
                raise RuntimeError("boom")
            if self.target == "Towel":
                return 9
            return 1 if self.n < 3 else 5

    results = run_episodes(Flaky(), specs)
    assert len(results) == len(specs)
    ends = {r.end for r in results}
    assert {"agent_error", "invalid_action", "done"} <= ends | {"success"}
    boom = [r for r in results if r.end == "agent_error"]
    assert boom and all("RuntimeError: boom" in r.error and r.P == 1 for r in boom)
    bad = [r for r in results if r.end == "invalid_action"]
    assert bad and all("returned 9, not an action" in r.error for r in bad)

    class BadBatch(GreedyBoxAgent):
        def act_batch(self, observations, first):
            return np.full(len(first), 7)

    results = run_episodes(BadBatch(), specs[:10], batch=4)
    assert len(results) == 10 and all(r.end == "invalid_action" and r.P == 0 for r in results)


def test_a_batch_of_the_wrong_shape_fails_every_running_episode(specs):
    """`rules.check_action_shape` judges the batch: a wrong shape or a float batch fails all
    running episodes with its sentence; the run still returns one record per episode."""
    class Short(GreedyBoxAgent):
        def act_batch(self, observations, first):
            return np.zeros(len(first) - 1, dtype=np.int64)

    class Floats(GreedyBoxAgent):
        def act_batch(self, observations, first):
            return np.zeros(len(first))

    for agent, shown in ((Short(), "got shape (3,) of int64"), (Floats(), "got shape (4,) of float64")):
        results = run_episodes(agent, specs[:6], batch=4)
        assert len(results) == 6 and all(r.end == "invalid_action" and r.P == 0 for r in results)
        assert all("actions must be 4 integers" in r.error and shown in r.error for r in results)


def test_end_labels():
    from cirn_mj.eval.records import ENDS, end_label

    assert [end_label(True, True), end_label(True, False), end_label(False, False)] == \
        ["success", "done", "max_steps"]
    assert {end_label(t, s) for t in (True, False) for s in (True, False)} <= set(ENDS)


@pytest.mark.parametrize("engine", ["batched", "single"])
def test_records_carry_the_perception_and_motion_they_ran_under(specs, engine):
    for perception in ("gt", "noisy:3"):
        records = run_episodes(GreedyBoxAgent(), specs[:3], engine=engine, perception=perception,
                               max_steps=4)
        assert [(r.perception, r.motion) for r in records] == [(perception, "grid")] * 3
        assert all("perception" not in r.to_json() for r in records)  # run.json says it, not each line


def test_records_under_noisy_motion_say_so(specs):
    records = run_episodes(GreedyBoxAgent(), specs[:2], mode="online", perception="noisy:2",
                           motion="noisy:0.5", max_steps=3)
    assert [(r.perception, r.motion) for r in records] == [("noisy:2", "noisy:0.5")] * 2


def test_learned_agents_act_through_the_protocol(specs):
    for name in ("cirn", "ssnet"):
        agent = make_agent(name)
        results = run_episodes(agent, specs[:8], batch=4)
        assert len(results) == 8 and all(r.end in ("success", "done", "max_steps") for r in results)
        single = run_episodes(agent, specs[:2], engine="single")
        assert all(0 <= a < 6 for r in single for a in r.actions)


@pytest.mark.parametrize("suite", ["zs-18-4", "zs-14-8", "cross-kitchen-bedroom", "cross-kitchen-living_room",
                                   "cross-living_room-bathroom", "cross-living_room-kitchen"])
def test_oracle_succeeds_on_every_suite(suite, scene_cache):
    """Every committed episode of the suite that lies on a scene the tests cache (the whole
    set with `pytest -m slow`): the oracle's SR and SPL are 100%."""
    from cirn_mj.tasks import GROUPS, load_suite

    s = load_suite(suite)
    mine = []
    for group in GROUPS:
        mine += [x for x in specs_for(s.episodes(group), group, s.seed) if x.episode.scene in SCENE_LIST]
    assert mine, "some episodes lie on the cached scenes"
    m = compute_metrics(run_episodes(make_agent("oracle"), mine, max_steps=s.eval_steps))
    assert m["L>=1"]["SR"] == 100.0 and m["L>=1"]["SPL"] == 100.0, m


@pytest.mark.slow
@pytest.mark.parametrize("suite", ["zs-18-4", "zs-14-8", "cross-kitchen-bedroom", "cross-kitchen-living_room",
                                   "cross-living_room-bathroom", "cross-living_room-kitchen"])
def test_oracle_succeeds_on_every_episode_of_every_suite(suite):
    from cirn_mj.tasks import GROUPS, load_suite

    s = load_suite(suite)
    specs = [x for g in GROUPS for x in specs_for(s.episodes(g), g, s.seed)]
    m = compute_metrics(run_episodes(make_agent("oracle"), specs, max_steps=s.eval_steps))
    assert m["L>=1"]["SR"] == 100.0 and m["L>=1"]["SPL"] == 100.0
