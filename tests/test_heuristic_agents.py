"""The heuristic reference agents `spin` and `approach` (agents/heuristics.py): their names,
their actions on made-up observations, and a short real evaluation."""

from __future__ import annotations

import json

import numpy as np
import pytest

from cirn_mj.agents import Agent, is_batched, load_agent_class, make_agent, registered_agents
from cirn_mj.agents.heuristics import ApproachAgent, SpinAgent
from cirn_mj.spec.rules import (DONE, LOOK_DOWN, MAX_DETECTIONS, MOVE_AHEAD, ROTATE_LEFT, ROTATE_RIGHT,
                           SUCCESS_DISTANCE)
from cirn_mj.render.sim import IMAGE_SIZE

from conftest import SCENES, run_cli, write_small_suite

TARGET, OTHER = 3, 40
R, L, A = ROTATE_RIGHT, ROTATE_LEFT, MOVE_AHEAD


def observation(*detections, target: int = TARGET) -> dict:
    """An observation as `ObjectNavEnv` gives it: detections (class id, box, distance), each
    with 100 pixels and its own instance index."""
    k = MAX_DETECTIONS
    obs = {"count": len(detections), "class_id": np.full(k, -1, np.int32),
           "instance": np.full(k, -1, np.int32), "boxes": np.zeros((k, 4), np.int32),
           "pixels": np.zeros(k, np.int32), "distance": np.zeros(k, np.float32),
           "target": target, "target_name": "Thing"}
    for i, (cls, box, distance) in enumerate(detections):
        obs["class_id"][i], obs["instance"][i], obs["boxes"][i] = cls, i, box
        obs["pixels"][i], obs["distance"][i] = 100, distance
    return obs


def other(step: int) -> tuple:
    """A detection of a class that is not the target, different at every step (so that no
    move looks blocked)."""
    return (OTHER, (10, 10, 20 + step % 50, 30), 2.0 + 0.01 * step)


CENTRE = (130, 100, 170, 140)
LEFT = (5, 100, 45, 140)
RIGHT = (255, 100, 295, 140)


def play(agent, observations) -> list[int]:
    agent.reset(None)
    return [agent.act(o) for o in observations]


# --- names ---------------------------------------------------------------------------------------

def test_names_load_and_follow_the_protocol():
    assert load_agent_class("spin") is SpinAgent and load_agent_class("approach") is ApproachAgent
    eps = registered_agents()
    assert eps["spin"].value == "cirn_mj.agents.heuristics:SpinAgent"
    assert eps["approach"].value == "cirn_mj.agents.heuristics:ApproachAgent"
    for name in ("spin", "approach"):
        agent = make_agent(name, seed=3)
        assert isinstance(agent, Agent) and is_batched(agent) and not getattr(agent, "privileged", False)


# --- spin ----------------------------------------------------------------------------------------

def test_spin_turns_one_way_and_moves_ahead_every_fourth_action():
    assert play(SpinAgent(), [observation() for _ in range(12)]) == [R, R, R, A] * 3
    far_target = [observation((TARGET, CENTRE, 1.6), other(t)) for t in range(8)]
    assert play(SpinAgent(), far_target) == [R, R, R, A] * 2  # beyond reach: no Done


def test_spin_calls_done_when_the_target_is_detected_within_reach():
    views = [observation(other(0)), observation(other(1)),
             observation(other(2), (TARGET, LEFT, SUCCESS_DISTANCE))]  # exactly 1.5 m: in reach
    assert play(SpinAgent(), views) == [R, R, DONE]
    near_other = [observation((OTHER, CENTRE, 0.5))]  # another class in reach: no Done
    assert play(SpinAgent(), near_other) == [R]
    # A stale row past `count` (as batches of narrower arrays never have) is not a detection.
    stale = observation((TARGET, CENTRE, 1.0))
    stale["count"] = 0
    assert play(SpinAgent(), [stale]) == [R]


def test_spin_starts_over_each_episode():
    agent = SpinAgent()
    assert play(agent, [observation()] * 2) == [R, R]
    assert play(agent, [observation()] * 4) == [R, R, R, A]


# --- approach ------------------------------------------------------------------------------------

def test_approach_turns_toward_the_box_and_walks_at_it():
    assert play(ApproachAgent(), [observation((TARGET, LEFT, 3.0))]) == [L]
    assert play(ApproachAgent(), [observation((TARGET, RIGHT, 3.0))]) == [R]
    assert play(ApproachAgent(), [observation((TARGET, CENTRE, 3.0))]) == [A]
    wide = (20, 100, 200, 140)  # its centre is left, but it spans the image centre: walk at it
    assert play(ApproachAgent(), [observation((TARGET, wide, 3.0))]) == [A]
    # Of two instances the one with more pixels is aimed at; another class never is.
    two = observation((TARGET, LEFT, 3.0), (TARGET, RIGHT, 3.0), (OTHER, CENTRE, 2.0))
    two["pixels"][1] = 500
    assert play(ApproachAgent(), [two]) == [R]


def test_approach_calls_done_within_reach_and_not_beyond():
    views = [observation((TARGET, CENTRE, 2.5)), observation((TARGET, CENTRE, 2.0)),
             observation((TARGET, RIGHT, 1.4))]
    assert play(ApproachAgent(), views) == [A, A, DONE]
    assert play(ApproachAgent(), [observation((TARGET, CENTRE, 1.6))]) == [A]


def test_approach_looks_down_at_a_box_cut_by_the_image_bottom():
    low = (130, 250, 170, IMAGE_SIZE)
    views = [observation((TARGET, low, 2.0)), observation((TARGET, (130, 150, 170, 200), 2.0))]
    assert play(ApproachAgent(), views) == [LOOK_DOWN, A]


def test_approach_side_steps_when_a_move_toward_the_target_is_blocked():
    seen = observation((TARGET, CENTRE, 2.0))
    # The same view after a MoveAhead: the move was blocked. Turn, two moves, aim again.
    views = [seen, seen, observation((TARGET, LEFT, 2.2), other(1)),
             observation((TARGET, LEFT, 2.1), other(2)), observation((TARGET, LEFT, 2.0), other(3))]
    assert play(ApproachAgent(), views) == [A, R, A, A, L]


def test_approach_sweeps_a_full_turn_then_walks_and_turns_when_blocked():
    views = [observation(other(t)) for t in range(11)]
    assert play(ApproachAgent(), views) == [L] * 7 + [A] * 4
    blocked = [observation(other(t)) for t in range(8)] + [observation(other(7))]
    assert play(ApproachAgent(), blocked)[-2:] == [A, R]


def test_act_and_act_batch_agree():
    """The batch path steps each slot as `act` would, and `first` starts a slot over."""
    rng = np.random.default_rng(0)
    boxes = [CENTRE, LEFT, RIGHT, (130, 250, 170, IMAGE_SIZE)]
    episodes = [[observation(*(((TARGET if rng.random() < 0.5 else OTHER), boxes[rng.integers(4)],
                                float(rng.uniform(1.0, 4.0))) for _ in range(rng.integers(3))))
                 for _ in range(30)] for _ in range(4)]
    for cls in (SpinAgent, ApproachAgent):
        one = [play(cls(), e) for e in episodes]
        agent, batched = cls(), []
        for t in range(30):
            obs = {k: np.stack([np.asarray(e[t][k]) for e in episodes]) for k in episodes[0][0]}
            batched.append(agent.act_batch(obs, np.full(4, t == 0)).tolist())
        assert [list(x) for x in zip(*batched)] == one, cls.__name__
        # A slot whose episode begins anew acts as a fresh agent.
        obs = {k: np.stack([np.asarray(e[0][k]) for e in episodes]) for k in episodes[0][0]}
        restart = agent.act_batch(obs, np.array([True, False, True, False]))
        assert restart[[0, 2]].tolist() == [one[0][0], one[2][0]], cls.__name__


# --- a real evaluation ---------------------------------------------------------------------------

@pytest.fixture(scope="module")
def mini(tmp_path_factory, scene_cache):
    """A copy of zs-18-4 whose committed episodes lie on the four scenes the tests cache
    (zs-18-4's own first five episodes per room type lie on 30 scenes, too many caches to
    build for a test)."""
    for name in SCENES.values():
        scene_cache(name)
    return write_small_suite(tmp_path_factory.mktemp("suite"), "mini-heuristics", per_group=10)


@pytest.mark.parametrize("agent", ["spin", "approach"])
def test_a_short_evaluation_succeeds_and_is_deterministic(agent, mini, tmp_path, capsys):
    runs = []
    for out in ("a", "b"):
        result = run_cli(capsys, "eval", "--suite", str(mini), "--agent", agent, "--episodes", "5",
                         "--out", str(tmp_path / out))
        assert result.returncode == 0, result.stderr[-2000:]
        lines = (tmp_path / out / "mini-heuristics" / agent / "episodes.jsonl").read_text().splitlines()
        runs.append(sorted((json.loads(x) for x in lines), key=lambda r: r["id"]))
    first, second = runs
    assert len(first) == 20 and first == second
    assert any(r["success"] for r in first)
    # Done is called only when it succeeds: every episode ends in success or at the limit.
    assert {r["end"] for r in first} <= {"success", "max_steps"}


@pytest.mark.parametrize("agent", ["spin", "approach"])
def test_the_batched_and_single_engines_agree(agent, mini):
    from cirn_mj.eval.evaluate import select_specs
    from cirn_mj.eval.runner import run_episodes
    from cirn_mj.tasks import load_suite

    suite = load_suite(mini)
    specs = [s for group in select_specs(suite, ("test_class", "train_class"), 3).values() for s in group]

    class OneByOne:  # the same agent without act_batch: the runner steps it one by one
        def __init__(self):
            self.inner = make_agent(agent)

        def reset(self, task):
            self.inner.reset(task)

        def act(self, observation):
            return self.inner.act(observation)

    batched = run_episodes(make_agent(agent), specs, max_steps=suite.eval_steps)
    single = run_episodes(OneByOne(), specs, max_steps=suite.eval_steps)
    def by_id(records):
        return [r.to_json() for r in sorted(records, key=lambda r: r.id)]

    assert by_id(batched) == by_id(single)
    assert len(batched) == len(specs) >= 10
