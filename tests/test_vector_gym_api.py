"""`VectorObjectNavEnv` as a `gymnasium.vector.VectorEnv`: its spaces hold what it returns,
its autoreset is gymnasium's same-step (final observation and info where gymnasium puts
them), seeds repeat trajectories, and gymnasium's vector wrappers run on it."""

from __future__ import annotations

import copy
import pickle

import gymnasium
import numpy as np
import pytest
from gymnasium import spaces
from gymnasium.utils.env_checker import check_reset_return_type, data_equivalence
from gymnasium.utils.passive_env_checker import data_shares_objects
from gymnasium.vector import AutoresetMode
from gymnasium.vector.utils import batch_space, iterate
from gymnasium.wrappers.vector import DictInfoToList, RecordEpisodeStatistics

from cirn_mj.core.errors import CirnError
from cirn_mj.envs.env import ObjectNavEnv
from cirn_mj.envs.spaces import detection_space
from cirn_mj.envs.vector_env import FinalObservations, VectorObjectNavEnv
from cirn_mj.nav.navcache import IMAGE_SIZE
from cirn_mj.robustness.perception import FALSE_POSITIVE

from conftest import SCENES

NAMES = [SCENES["bathroom"], SCENES["bedroom"]]
N = 12


@pytest.fixture(scope="module")
def caches(scene_cache, navcache_dir):
    for name in NAMES:
        scene_cache(name)  # built once for the session
    return navcache_dir


def make(caches, **kwargs) -> VectorObjectNavEnv:
    kwargs = {"max_steps": 6, "seed": 0, **kwargs}
    return VectorObjectNavEnv(NAMES, kwargs.pop("n", N), cache_directory=caches, **kwargs)


def random_actions(steps: int, n: int = N, seed: int = 0) -> np.ndarray:
    """Moves, and Done one time in five: episodes end by Done and by truncation."""
    rng = np.random.default_rng(seed)
    return np.where(rng.random((steps, n)) < 0.2, 5, rng.integers(0, 5, size=(steps, n)))


def test_is_a_vector_env_with_the_single_envs_spaces(caches):
    env = make(caches)
    assert isinstance(env, gymnasium.vector.VectorEnv) and env.unwrapped is env
    assert env.num_envs == N and env.metadata["autoreset_mode"] == AutoresetMode.SAME_STEP
    assert make(caches, autoreset=False).metadata["autoreset_mode"] == AutoresetMode.DISABLED
    assert env.single_action_space == spaces.Discrete(6)
    assert env.action_space == batch_space(spaces.Discrete(6), N)
    assert env.single_observation_space == detection_space(IMAGE_SIZE, env.max_detections)
    assert env.observation_space == batch_space(env.single_observation_space, N)
    # ObjectNavEnv's space, cut to this env's width: the same keys, kinds, dtypes and shapes.
    single = ObjectNavEnv(scenes=NAMES, mode="cached", cache_directory=caches).observation_space
    assert list(single) == list(env.single_observation_space)
    for key, ours in env.single_observation_space.items():
        theirs = single[key]
        assert type(ours) is type(theirs) and ours.dtype == theirs.dtype, key
        if isinstance(ours, spaces.Box):
            assert ours.shape == (env.max_detections, *theirs.shape[1:]), key


@pytest.mark.parametrize("perception", ["gt", "noisy:4"])
def test_what_it_returns_lies_in_its_spaces(caches, perception):
    env = make(caches, perception=perception)
    check_reset_return_type(env)  # gymnasium's check: (obs in observation_space, info dict)
    previous = env.reset(seed=1)
    instances, finals = [], 0
    for actions in random_actions(25):
        obs, reward, terminated, truncated, info = returned = env.step(actions)
        assert obs in env.observation_space
        assert all(o in env.single_observation_space for o in iterate(env.observation_space, obs))
        for key in ("success", "state", "distance_to_goal"):
            assert info[key].shape == (N,)
        assert reward.shape == terminated.shape == truncated.shape == (N,)
        # Each call returns new data: a user may keep and modify it (gymnasium's check).
        assert not data_shares_objects(previous, returned)
        for i in np.flatnonzero(info.get("_final_obs", [])):
            assert info["final_obs"][i] in env.single_observation_space
            finals += 1
        instances.append(obs["instance"])
        previous = returned
    assert finals > N
    if perception != "gt":  # the space holds false positives: the test met some
        assert (np.concatenate(instances) == FALSE_POSITIVE).any()


def test_a_seed_repeats_the_trajectories(caches):
    def run(env, seed):
        steps = [env.reset(seed=seed)] + [env.step(a) for a in random_actions(20)]
        assert env.np_random_seed == seed
        return steps

    # Made from other seeds, reset with the same: the same episodes, step for step.
    same = run(make(caches, seed=1), 7)
    assert sum("final_obs" in step[4] for step in same[1:]) > 3
    # data_equivalence reads final_obs slot by slot (each dict made from its episode)
    assert data_equivalence(same, run(make(caches, seed=2), 7), exact=True)
    assert not data_equivalence(same, run(make(caches, seed=1), 8))


@pytest.mark.parametrize("perception", ["gt", "noisy:3"])
def test_same_step_autoreset_gives_the_new_episode_and_the_final_one_in_info(caches, perception):
    resetting = make(caches, seed=4, perception=perception)
    staying = make(caches, seed=4, perception=perception, autoreset=False)
    replay = make(caches, perception=perception, autoreset=False)
    resetting.reset(), staying.reset()
    actions = random_actions(10, seed=3)
    # Until a slot first ends, the two envs agree; at that step the resetting one restarts it.
    for t, a in enumerate(actions):
        obs, _, term, trunc, info = resetting.step(a)
        kept, _, kept_term, kept_trunc, kept_info = staying.step(a)
        ended = term | trunc
        assert np.array_equal(term, kept_term) and np.array_equal(trunc, kept_trunc)
        if ended.any():
            break
    assert ended.any() and not ended.all(), "pick actions that end some slots, not all"
    final = info["final_obs"]
    assert isinstance(final, FinalObservations) and isinstance(final, np.ndarray)
    assert np.array_equal(info["_final_obs"], ended) and np.array_equal(info["_final_info"], ended)
    slots, batch = final.batch()
    assert np.array_equal(slots, np.flatnonzero(ended))
    for i in range(N):
        if ended[i]:  # the old episode's last observation and info, in info
            assert data_equivalence(final[i], {k: v[i] for k, v in kept.items()}, exact=True)
            for key, value in kept_info.items():
                assert info["final_info"][key][i] == value[i] and info["final_info"][f"_{key}"][i]
        else:
            assert final[i] is None
            assert data_equivalence({k: v[i] for k, v in obs.items()}, {k: v[i] for k, v in kept.items()})
    # The observation returned for an ended slot is its new episode's first.
    assert (resetting.steps[ended] == 0).all() and (resetting.steps[~ended] == t + 1).all()
    idx = np.flatnonzero(ended)
    replay.set_episodes(resetting.scene[idx], np.array(resetting.target_classes)[resetting.target[idx]],
                        resetting.state[idx], slots=np.arange(len(idx)),
                        episode_seed=resetting.episode_seed[idx])
    first = replay.observe()
    for j, i in enumerate(idx):
        assert data_equivalence({k: v[i] for k, v in obs.items()}, {k: v[j] for k, v in first.items()},
                                exact=True)


def test_final_observations_read_alike_every_way(caches):
    env = make(caches, seed=5)
    env.reset()
    infos = [env.step(a)[4] for a in random_actions(8, seed=5)]
    info = next(i for i in infos if "final_obs" in i)
    final, mask = info["final_obs"], info["_final_obs"]
    assert np.array_equal(final != None, mask)  # noqa: E711 (a ufunc over the slots)
    listed = final.tolist()
    for other in (np.asarray(final), copy.deepcopy(final), pickle.loads(pickle.dumps(final)), list(final)):
        assert data_equivalence(list(other), listed, exact=True)
    assert type(pickle.loads(pickle.dumps(final))) is np.ndarray


def test_reset_mask_restarts_only_the_masked_slots(caches):
    env = make(caches, autoreset=False, max_steps=30)
    env.reset(seed=2)
    ended = np.zeros(N, dtype=bool)
    for a in random_actions(4, seed=2):
        _, _, term, trunc, _ = env.step(a)
        ended |= term | trunc
    assert ended.any() and not ended.all()
    state, steps = env.state.copy(), env.steps.copy()
    obs, info = env.reset(options={"reset_mask": ended})  # gymnasium's way when autoreset is off
    assert (env.steps[ended] == 0).all() and np.array_equal(env.steps[~ended], steps[~ended])
    assert np.array_equal(env.state[~ended], state[~ended])
    assert obs in env.observation_space and not info["success"].any()
    with pytest.raises(CirnError, match="unknown reset option.*allowed: reset_mask"):
        env.reset(options={"scene": 0})
    with pytest.raises(CirnError, match=f"reset_mask must be {N} bools"):
        env.reset(options={"reset_mask": np.ones(3, dtype=bool)})


def test_gymnasium_vector_wrappers_run_on_it(caches):
    env = RecordEpisodeStatistics(make(caches, seed=6))
    env.reset(seed=6)
    returns, lengths = np.zeros(N), np.zeros(N, dtype=int)
    recorded = 0
    for a in random_actions(30, seed=6):
        _, reward, term, trunc, info = env.step(a)
        returns += reward
        lengths += 1
        ended = term | trunc
        if ended.any():  # the wrapper's statistics are the episodes' sums and lengths
            assert np.array_equal(info["_episode"], ended)
            assert np.allclose(info["episode"]["r"][ended], returns[ended])
            assert np.array_equal(info["episode"]["l"][ended], lengths[ended])
            recorded += int(ended.sum())
            returns[ended], lengths[ended] = 0, 0
    assert recorded > N and env.episode_count == recorded
    # DictInfoToList wants arrays over the slots; it reads final_obs slot by slot.
    listed = DictInfoToList(make(caches, seed=6, n=4, max_steps=1))
    listed.reset(seed=0)
    _, _, _, _, per_slot = listed.step(np.zeros(4, dtype=np.int64))
    assert len(per_slot) == 4
    assert all(slot["final_obs"] in listed.single_observation_space for slot in per_slot)
