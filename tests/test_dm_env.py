"""`cirn_mj.dm_env`: the task as a `dm_env.Environment`. dm_env's own conformance tests
(`EnvironmentTestMixin`) in both modes, the TimeStep semantics (discounts, the step after
the end), the specs derived from the gymnasium spaces, and the same records as the gymnasium
env on the same episodes."""

from __future__ import annotations

import dm_env as deepmind_env
import numpy as np
import pytest
from absl.testing import absltest
from dm_env import specs, test_utils
from gymnasium import spaces

from cirn_mj import dm_env
from cirn_mj.agents.heuristics import ApproachAgent
from cirn_mj.core.errors import CirnError
from cirn_mj.envs.env import ObjectNavEnv
from cirn_mj.spec.rules import DONE, MOVE_AHEAD, ROTATE_LEFT

SCENE = "bathroom_test_00"  # the conftest's smallest cached scene
SUITE = "zs-18-4"


@pytest.fixture(autouse=True)
def _cached(scene_cache):
    scene_cache(SCENE)  # build the scene's cache once per session, before any env reads it


# An action sequence that ends episodes both ways: truncation at 3 actions, then Done.
ACTIONS = [ROTATE_LEFT, MOVE_AHEAD, ROTATE_LEFT, ROTATE_LEFT, DONE, MOVE_AHEAD, DONE,
           ROTATE_LEFT, ROTATE_LEFT, ROTATE_LEFT, ROTATE_LEFT]


class _Conformance(test_utils.EnvironmentTestMixin):
    def make_action_sequence(self):
        yield from (np.int64(a) for a in ACTIONS)


class DrawnEpisodesConform(_Conformance, absltest.TestCase):
    def make_object_under_test(self):
        return dm_env.make(scene=SCENE, max_steps=3, seed=0)


class SuiteEpisodesConform(_Conformance, absltest.TestCase):
    def make_object_under_test(self):
        return dm_env.make(suite=SUITE, scene=SCENE, max_steps=3)


def test_timesteps_follow_dm_envs_discount_rules():
    env = dm_env.make(scene=SCENE, max_steps=2, seed=1)
    first = env.reset()
    assert first.first() and first.reward is None and first.discount is None
    mid = env.step(ROTATE_LEFT)
    assert mid.mid() and mid.discount == 1.0 and type(mid.reward) is float
    truncated = env.step(ROTATE_LEFT)  # the second of 2 actions: truncation
    assert truncated.last() and truncated.discount == 1.0 and env.info["steps"] == 2
    env.reset()
    done = env.step(DONE)  # Done terminates, successful or not
    assert done.last() and done.discount == 0.0 and type(done.reward) is float
    # A step after the end without reset starts a new episode; its action is ignored.
    again = env.step(DONE)
    assert again.first() and env.info["steps"] == 0
    assert env.step(ROTATE_LEFT).mid()


def test_a_suite_is_played_in_evals_order_and_its_step_after_the_end_is_the_next_episode():
    episodes = dm_env.suite_episodes(SUITE, scenes=[SCENE])
    assert [s.id.split("-")[0] for s in episodes[:1]] == ["test_class"]
    env = dm_env.make(suite=SUITE, scene=SCENE)
    assert [s.id for s in env.episodes] == [s.id for s in episodes]
    for spec in episodes[:3]:
        step = env.reset() if spec is episodes[0] else env.step(DONE)  # DONE ends, then restarts
        if spec is not episodes[0]:
            assert step.first()
        assert env.episode.id == spec.id
        assert (env.info["scene"], env.info["target"]) == (spec.episode.scene, spec.episode.target)
        assert str(step.observation["target_name"]) == spec.episode.target
        pose = env.info["pose"]
        assert tuple(float(v) for v in pose[:2]) == pytest.approx(spec.episode.start[:2])
        assert env.step(DONE).last()
    # after the last episode the first comes again
    two = dm_env.ObjectNavDmEnv(env.gym_env, episodes[:2])
    played = []
    for _ in range(3):
        two.reset()
        played.append(two.episode.id)
    assert played == [episodes[0].id, episodes[1].id, episodes[0].id]


def _run_gym(env: ObjectNavEnv, spec, agent) -> dict:
    """One episode as the evaluation runner plays it (eval.runner._run_single)."""
    from cirn_mj.agents import Task
    from cirn_mj.spec.taxonomy import CLASS_ID

    e = spec.episode
    obs, info = env.reset(options={"scene": e.scene, "target": e.target, "start": e.start,
                                   "episode_seed": spec.seed})
    agent.reset(Task(e.scene, "bathroom", e.target, CLASS_ID[e.target], env.max_steps, spec.seed))
    rewards, ends = [], []
    while True:
        obs, reward, terminated, truncated, info = env.step(agent.act(obs))
        rewards.append(float(reward))
        ends.append((bool(terminated), bool(truncated)))
        if terminated or truncated:
            return {"rewards": rewards, "ends": ends, "obs": obs, "success": info["success"]}


def _run_dm(env, agent) -> dict:
    from cirn_mj.agents import Task
    from cirn_mj.spec.taxonomy import CLASS_ID

    step = env.reset()
    e = env.episode
    agent.reset(Task(e.episode.scene, "bathroom", e.episode.target, CLASS_ID[e.episode.target],
                     env.gym_env.max_steps, e.seed))
    rewards, ends = [], []
    while not step.last():
        step = env.step(agent.act(step.observation))
        rewards.append(step.reward)
        ends.append((step.last() and step.discount == 0.0, step.last() and step.discount == 1.0))
    return {"rewards": rewards, "ends": ends, "obs": step.observation,
            "success": env.info["success"]}


def test_the_adapter_gives_the_gymnasium_envs_records_on_the_same_episodes():
    adapter = dm_env.make(suite=SUITE, scene=SCENE, perception="noisy:2")
    episodes = adapter.episodes[:6]
    gym_env = ObjectNavEnv(scenes=[SCENE], perception="noisy:2")
    outcomes = set()
    for spec in episodes:
        ours, theirs = _run_dm(adapter, ApproachAgent()), _run_gym(gym_env, spec, ApproachAgent())
        assert ours["rewards"] == theirs["rewards"] and ours["ends"] == theirs["ends"]
        assert ours["success"] == theirs["success"]
        assert ours["obs"].keys() == theirs["obs"].keys()
        for key, value in theirs["obs"].items():
            np.testing.assert_array_equal(np.asarray(ours["obs"][key]), np.asarray(value), key)
        outcomes.add((theirs["success"], len(theirs["rewards"])))
    assert len(outcomes) > 1  # the episodes differ: the comparison is not of one trivial case


def test_specs_are_derived_from_the_gymnasium_spaces():
    env = dm_env.make(scene=SCENE)
    spec, space = env.observation_spec(), env.gym_env.observation_space
    assert spec.keys() == space.spaces.keys()
    assert spec["count"] == specs.DiscreteArray(space["count"].n, dtype=np.int64, name="count")
    assert isinstance(spec["target_name"], specs.StringArray)
    box = spec["boxes"]
    assert (box.shape, box.dtype, box.minimum, box.maximum) == ((48, 4), np.int32, 0, 300)
    assert env.action_spec() == specs.DiscreteArray(6, dtype=np.int64, name="action")
    # The observations an agent may ask for (images, the pose sensor) convert generically.
    extra = spaces.Dict({"rgb": spaces.Box(0, 255, (64, 64, 3), np.uint8),
                         "depth": spaces.Box(0.0, np.inf, (64, 64), np.float32),
                         "pose": spaces.Box(-np.inf, np.inf, (3,), np.float32),
                         "floor": spaces.Discrete(3, start=-1),
                         "pair": spaces.Tuple((spaces.MultiBinary(2),
                                               spaces.MultiDiscrete([2, 5])))})
    got = dm_env.spec_of(extra)
    assert got["rgb"] == specs.BoundedArray((64, 64, 3), np.uint8, 0, 255, name="rgb")
    assert got["depth"] == specs.BoundedArray((64, 64), np.float32, 0.0, np.inf, name="depth")
    assert got["pose"] == specs.Array((3,), np.float32, name="pose")
    assert got["floor"] == specs.BoundedArray((), np.int64, -1, 1, name="floor")
    np.testing.assert_array_equal(got["pair"][1].maximum, [1, 4])
    sample = extra.sample()
    value = dm_env.as_spec_value(sample, got)
    for key in ("rgb", "depth", "pose", "floor"):
        got[key].validate(value[key])
    with pytest.raises(CirnError, match="is a Graph, which has no dm_env spec here; supported:"):
        dm_env.spec_of(spaces.Dict({"g": spaces.Graph(spaces.Discrete(2), None)}))


def test_bad_input_is_one_sentence():
    with pytest.raises(CirnError, match="unknown suite 'zs-99'"):
        dm_env.make(suite="zs-99")
    with pytest.raises(CirnError, match="unknown episode group 'test'; allowed: test_class"):
        dm_env.make(suite=SUITE, groups=["test"])
    with pytest.raises(CirnError, match="has no episodes of groups test_class, train_class in "
                                        "scene kitchen_train_00"):
        dm_env.make(suite=SUITE, scene="kitchen_train_00")
    with pytest.raises(CirnError, match="give suite=... too"):
        dm_env.make(scene=SCENE, per_room=2)
    env = dm_env.make(scene=SCENE, seed=0)
    env.reset()
    with pytest.raises(CirnError, match="must be one integer from 0 to 5"):
        env.step(1.5)


def test_the_package_is_a_dm_env_environment_made_by_name():
    import cirn_mj.dm_env.adapter as adapter

    assert dm_env.make is adapter.make
    assert issubclass(dm_env.ObjectNavDmEnv, deepmind_env.Environment)


def test_pixels_reach_a_dm_env_agent_as_their_specs_say(scene_cache):
    scene_cache("kitchen_test_00")
    env = dm_env.make(scene="kitchen_test_00", mode="online", observations=("rgb", "depth", "pose"),
                      image_size=40)
    spec = env.observation_spec()
    assert spec["rgb"].shape == (40, 40, 3) and spec["rgb"].dtype == np.uint8
    assert spec["depth"].shape == (40, 40) and spec["pose"].shape == (3,)
    timestep = env.reset()
    for _ in range(4):
        for key in ("rgb", "depth", "pose"):
            spec[key].validate(timestep.observation[key])
        assert timestep.observation["depth"].max() > 0.3
        timestep = env.step(ROTATE_LEFT)
    env.close()
