"""`ObjectNavEnv`: the gymnasium contract, online and cached modes agreeing, the episode
rules of cirn_mj.spec.rules (Done, rewards, shaping, truncation, blocked moves) and bad input."""

from __future__ import annotations

import math

import gymnasium as gym
import numpy as np
import pytest
from gymnasium.error import InvalidAction, ResetNeeded
from gymnasium.utils.env_checker import check_env

from cirn_mj.spec.embeddings import load_embeddings
from cirn_mj.envs.env import BadAction, EpisodeOver, ObjectNavEnv
from cirn_mj.core.errors import CirnError
from cirn_mj.nav.navgraph import GRID
from cirn_mj.spec.rules import (DONE, LOOK_DOWN, LOOK_UP, MIN_PIXELS, MOVE_AHEAD, ROTATE_LEFT, ROTATE_RIGHT,
                           TRAIN_STEPS, eval_steps)
from cirn_mj.spec.taxonomy import CLASS_ID, TARGETS, VOCABULARY

from conftest import SCENES

BATHROOM = SCENES["bathroom"]


@pytest.fixture
def env(scene_cache):
    scene_cache(BATHROOM)
    return ObjectNavEnv([BATHROOM], mode="cached")


def target_in(cache) -> str:
    """The first target class of the scene's room type that the scene holds."""
    return next(c for c in TARGETS[cache.scene.room_type] if CLASS_ID[c] in cache.graph.instance_class)


def reset_at(env, cache, state: int, target: str | None = None):
    return env.reset(options={"scene": cache.scene.name, "target": target or target_in(cache),
                              "start": cache.graph.pose_of(state)})


def assert_same_obs(a: dict, b: dict):
    assert a.keys() == b.keys()
    for key in a:
        assert type(a[key]) is type(b[key]) or np.asarray(a[key]).dtype == np.asarray(b[key]).dtype, key
        np.testing.assert_array_equal(a[key], b[key], err_msg=key)


# --- the gymnasium contract --------------------------------------------------------------------

def test_check_env_passes(scene_cache):
    scene_cache(BATHROOM)
    # Through gymnasium.make, so that the checker also tries the rgb_array render mode.
    env = gym.make("cirn_mj/ObjectNav-v0", scenes=[BATHROOM])
    check_env(env.unwrapped)
    env.close()


def test_gymnasium_make(scene_cache):
    scene_cache(BATHROOM)
    env = gym.make("cirn_mj/ObjectNav-v0", scenes=[BATHROOM], max_steps=TRAIN_STEPS)
    assert isinstance(env.unwrapped, ObjectNavEnv)
    obs, info = env.reset(seed=3)
    assert env.observation_space.contains(obs)
    assert info["scene"] == BATHROOM and info["target"] in TARGETS["bathroom"]
    obs, reward, terminated, truncated, info = env.step(env.action_space.sample())
    assert env.observation_space.contains(obs) and isinstance(reward, float)
    assert env.unwrapped.max_steps == TRAIN_STEPS
    env.close()


def test_reset_seed_and_random_starts(env):
    a, info_a = env.reset(seed=11)
    b, info_b = env.reset(seed=11)
    assert_same_obs(a, b)
    assert info_a == info_b
    starts = set()
    for seed in range(20):
        _, info = env.reset(seed=seed)
        x, y, heading, horizon = info["pose"]
        assert horizon == 0.0 and heading % 45 == 0
        # A random start is reachable, and optimal_length counts Done.
        assert info["distance_to_goal"] >= 0
        assert info["optimal_length"] == info["distance_to_goal"] + 1
        assert info["steps"] == 0 and info["path"] == [info["state"]]
        starts.add(info["state"])
    assert len(starts) > 10


@pytest.mark.parametrize("rule, nearest", [("paper", 0), ("not-visible", 1)])
def test_start_rules(rule, nearest, scene_cache):
    """The paper's rule starts anywhere the target is reachable, in view included (L = 1);
    "not-visible" never starts where a Done would already succeed."""
    name = SCENES["bathroom"]
    env = ObjectNavEnv(scenes=[name], mode="cached", start_rule=rule)
    distances = [env.reset(seed=seed)[1]["distance_to_goal"] for seed in range(300)]
    assert min(distances) == nearest
    graph = scene_cache(name).graph
    dist = graph.distances_to(graph.goal_states(env.target_id))
    starts = graph.start_states(dist, rule)
    assert set(starts) == {s for s in range(graph.n_states) if s % 2 == 0 and dist[s] >= nearest}
    with pytest.raises(CirnError, match="unknown start rule 'anywhere'; allowed: paper, not-visible"):
        ObjectNavEnv(scenes=[name], start_rule="anywhere")


# --- online and cached observations are the same ---------------------------------------------

@pytest.mark.parametrize("room_type", sorted(SCENES))
def test_online_and_cached_agree(room_type, scene_cache):
    """Random walks (one ended by a failed Done, two by truncation) and a shortest path
    to success: identical observations, rewards, terminated, truncated and info."""
    name = SCENES[room_type]
    graph = scene_cache(name).graph
    length = 40
    cached = ObjectNavEnv([name], mode="cached", max_steps=length)
    online = ObjectNavEnv([name], mode="online", max_steps=length)
    rng = np.random.default_rng(7)
    try:
        for episode in range(4):
            obs_c, info_c = cached.reset(seed=episode)
            obs_o, info_o = online.reset(seed=episode)
            assert_same_obs(obs_c, obs_o)
            assert info_c == info_o
            if episode < 3:  # mostly moving, so the views change
                actions = list(rng.choice(5, length, p=[0.5, 0.2, 0.2, 0.05, 0.05]))
                if episode == 0:
                    actions[-1] = DONE
            else:
                dist = cached.goal_distances(name, CLASS_ID[info_c["target"]])
                actions = graph.shortest_path(info_c["state"], dist)
            for k, action in enumerate(actions):
                out_c, out_o = cached.step(action), online.step(action)
                assert_same_obs(out_c[0], out_o[0])
                assert out_c[1:] == out_o[1:]  # reward, terminated, truncated, info
                assert out_c[2] or out_c[3] or k < len(actions) - 1
            *_, terminated, truncated, info = out_c
            assert (terminated, truncated) == ((True, False) if episode in (0, 3) else (False, True))
            assert info["success"] == (terminated and info["distance_to_goal"] == 0)
            assert info["success"] or episode != 3
    finally:
        online.close()


def test_online_images_match_detections(scene_cache):
    scene_cache(BATHROOM)
    env = ObjectNavEnv([BATHROOM], mode="online", observations=("rgb", "segmentation"),
                       render_mode="rgb_array")
    try:
        obs, _ = env.reset(seed=0)
        for action in (ROTATE_LEFT, MOVE_AHEAD, LOOK_DOWN, ROTATE_RIGHT):
            assert env.observation_space.contains(obs)
            seg = obs["segmentation"]
            labels, counts = np.unique(seg[seg >= 0], return_counts=True)
            detected = labels[counts >= MIN_PIXELS]
            np.testing.assert_array_equal(obs["instance"][:obs["count"]], detected)
            assert obs["rgb"].shape == (env.size, env.size, 3) and obs["rgb"].std() > 0
            np.testing.assert_array_equal(env.render(), obs["rgb"])
            obs, *_ = env.step(action)
    finally:
        env.close()
    with pytest.raises(CirnError, match="online"):
        ObjectNavEnv([BATHROOM], mode="cached", observations=("rgb",))


# --- episode rules -------------------------------------------------------------------------------

def test_done_always_terminates(env, scene_cache):
    cache = scene_cache(BATHROOM)
    graph = cache.graph
    target = target_in(cache)
    goal = graph.goal_states(CLASS_ID[target])
    assert goal.any() and (~goal).any()
    rng = np.random.default_rng(3)
    for s in list(rng.choice(np.flatnonzero(goal), 3)) + list(rng.choice(np.flatnonzero(~goal), 3)):
        reset_at(env, cache, int(s), target)
        obs, reward, terminated, truncated, info = env.step(DONE)
        assert terminated and not truncated
        assert info["success"] == bool(goal[s])
        assert reward == (5.0 if goal[s] else -0.01)
        with pytest.raises(EpisodeOver):
            env.step(ROTATE_LEFT)
    # Done on the last allowed step still terminates (and does not also truncate).
    env = ObjectNavEnv([BATHROOM], max_steps=5)
    reset_at(env, cache, int(np.flatnonzero(~goal)[0]), target)
    for _ in range(4):
        assert not any(env.step(ROTATE_LEFT)[2:4])
    _, _, terminated, truncated, _ = env.step(DONE)
    assert terminated and not truncated


def test_poses_metres_and_starts_kept_per_scene_are_the_graphs(env, scene_cache):
    """The env keeps, per scene, the poses, move lengths and start states it has asked the
    graph for: episodes after the first read them back, and still report what the graph says."""
    graph = scene_cache(BATHROOM).graph
    rng = np.random.default_rng(3)
    for episode in range(6):
        _, info = env.reset(seed=episode, options={"max_steps": 40})
        assert info["state"] in env._starts(BATHROOM, env.target_id)
        walked, done = 0.0, False
        while not done:
            before = info["state"]
            _, _, terminated, truncated, info = env.step(int(rng.integers(0, DONE)))
            walked += graph.path_metres((before, info["state"]))  # 0.0 within a cell
            assert info["pose"] == graph.pose_of(info["state"]) and info["path_m"] == walked
            done = terminated or truncated
    assert np.array_equal(env._starts(BATHROOM, env.target_id),
                          graph.start_states(env.goal_distances(BATHROOM, env.target_id)))


def test_step_penalty_and_similarity_shaping(scene_cache):
    """Rewards of random walks against the rule, recomputed from the cached detections and
    the embeddings' similarities (looked up by class name, not by the env's table)."""
    embeddings = load_embeddings()
    names = list(embeddings.names)
    kinds = set()
    for room_type in ("bathroom", "bedroom"):
        cache = scene_cache(SCENES[room_type])
        env = ObjectNavEnv([cache.scene.name], mode="cached", max_steps=60)
        rng = np.random.default_rng(5)

        def best_in_view(state, target):
            sims = embeddings.similarities(target)
            seen = {VOCABULARY[cache.scene.instances[i].class_id]
                    for i in cache.detections(state)[0].tolist()}
            return max((float(sims[names.index(c)]) for c in seen), default=-math.inf)

        for episode in range(4):
            obs, info = env.reset(seed=episode)
            target = info["target"]
            best = best_in_view(info["state"], target)
            done = False
            while not done:
                action = int(rng.choice(5, p=[0.5, 0.2, 0.2, 0.05, 0.05]))
                obs, reward, terminated, truncated, info = env.step(action)
                view = best_in_view(info["state"], target)
                if view > best + 1e-6:
                    assert reward == pytest.approx(0.1 * view, abs=1e-6)
                    assert reward != -0.01
                    kinds.add("shaping")
                else:
                    assert reward == pytest.approx(-0.01)
                    kinds.add("penalty")
                best = max(best, view)
                done = terminated or truncated
    assert kinds == {"shaping", "penalty"}


@pytest.mark.parametrize("room_type", sorted(SCENES))
def test_truncation(room_type, scene_cache):
    name = SCENES[room_type]
    cache = scene_cache(name)
    for max_steps, expected in ((TRAIN_STEPS, 30), (None, eval_steps(room_type))):
        env = ObjectNavEnv([name], mode="cached", max_steps=max_steps)
        env.reset(seed=0)
        assert env.max_steps == expected
        for k in range(1, expected + 1):
            _, _, terminated, truncated, info = env.step(ROTATE_LEFT if k % 3 else LOOK_DOWN)
            assert not terminated and truncated == (k == expected)
            assert info["steps"] == k
        with pytest.raises(EpisodeOver):
            env.step(ROTATE_LEFT)
    assert eval_steps("living_room") == 200
    assert {eval_steps(r) for r in ("kitchen", "bedroom", "bathroom")} == {100}
    assert cache.scene.room_type == room_type


def test_failed_looks_and_blocked_moves_leave_pose_unchanged(env, scene_cache):
    cache = scene_cache(BATHROOM)
    graph = cache.graph
    nxt = graph.next_state[:, MOVE_AHEAD]
    blocked = np.flatnonzero(nxt == np.arange(graph.n_states))
    free = np.flatnonzero(nxt != np.arange(graph.n_states))
    assert len(blocked) and len(free)
    for s, action in ((0, LOOK_UP), (1, LOOK_DOWN)):  # horizon 0 up, 30 down: no-ops
        _, start = reset_at(env, cache, s)
        _, _, _, _, info = env.step(action)
        assert info["pose"] == start["pose"] and info["steps"] == 1
    for s in blocked[:: max(1, len(blocked) // 5)]:
        _, start = reset_at(env, cache, int(s))
        _, reward, terminated, truncated, info = env.step(MOVE_AHEAD)
        assert info["pose"] == start["pose"] and info["state"] == start["state"]
        assert reward == pytest.approx(-0.01)  # same view: nothing new to be rewarded for
        assert not terminated and not truncated
    for s in free[:: max(1, len(free) // 5)]:
        _, start = reset_at(env, cache, int(s))
        _, _, _, _, info = env.step(MOVE_AHEAD)
        (x0, y0, h0, v0), (x1, y1, h1, v1) = start["pose"], info["pose"]
        assert (h1, v1) == (h0, v0)
        assert (round(abs(x1 - x0), 9), round(abs(y1 - y0), 9)) in ((GRID, 0), (0, GRID), (GRID, GRID))


# --- bad input -------------------------------------------------------------------------------------

def assert_usable(env, cache):
    """After a bad call the env resets and steps as usual."""
    obs, info = env.reset(options={"scene": cache.scene.name, "target": target_in(cache)})
    assert env.observation_space.contains(obs)
    _, _, _, _, info = env.step(ROTATE_LEFT)
    assert info["steps"] == 1


@pytest.mark.parametrize("options, message", [
    ({"scene": "garage_99"}, "garage_99"),
    ({"target": "Unicorn"}, "Unicorn"),
    ({"target": "Fridge"}, "not in scene"),
    ({"start": (0.1, 0.3, 0.0, 0.0)}, "off the 0.25 m grid"),
    ({"start": (0.0, 0.0, 30.0, 0.0)}, "heading 30"),
    ({"start": (0.0, 0.0, 0.0, 15.0)}, "horizon 15"),
    ({"start": (100.0, 100.0, 0.0, 0.0)}, "not a free grid point"),
    ({"start": (1.0, 2.0)}, "must be"),
    ({"start": "north"}, "must be"),
    ({"start": (math.nan, 0.0, 0.0, 0.0)}, "finite"),
    ({"goal": "Mirror"}, "reset option 'goal'"),
])
def test_bad_reset_options(env, scene_cache, options, message):
    cache = scene_cache(BATHROOM)
    if "target" not in options:
        options = {"target": target_in(cache), **options}
    if "Fridge" in options.values():
        assert CLASS_ID["Fridge"] not in cache.graph.instance_class
    with pytest.raises(CirnError, match=message):
        env.reset(options={"scene": BATHROOM, **options})
    assert_usable(env, cache)


def test_start_inside_furniture(env, scene_cache):
    cache = scene_cache(BATHROOM)
    scene, cells = cache.scene, {tuple(c) for c in cache.graph.cells.tolist()}
    x0, y0, x1, y1 = scene.bounds
    inside = [(i * GRID, j * GRID)
              for i in range(math.ceil(x0 / GRID), math.floor(x1 / GRID) + 1)
              for j in range(math.ceil(y0 / GRID), math.floor(y1 / GRID) + 1)
              if scene.contains(i * GRID, j * GRID) and (i, j) not in cells]
    # Of those, one under an instance's AABB: a point in furniture, not just near a wall.
    aabbs = scene.aabbs
    under = [p for p in inside if ((aabbs[:, 0] < p[0]) & (p[0] < aabbs[:, 3])
                                   & (aabbs[:, 1] < p[1]) & (p[1] < aabbs[:, 4])
                                   & (aabbs[:, 2] < 0.5)).any()]
    assert under
    with pytest.raises(CirnError, match="not a free grid point"):
        env.reset(options={"scene": BATHROOM, "target": target_in(cache),
                           "start": (*under[0], 0.0, 0.0)})
    assert_usable(env, cache)


@pytest.mark.parametrize("action", [6, -1, 1.5, "a", None, True, np.array([1]), np.float32(2)])
def test_bad_actions(env, scene_cache, action):
    cache = scene_cache(BATHROOM)
    _, info = env.reset(seed=0)
    with pytest.raises(BadAction, match="allowed: 0..5") as error:
        env.step(action)
    assert isinstance(error.value, InvalidAction) and isinstance(error.value, CirnError)
    # Nothing happened: the step count and the state are as before, and a good step works.
    _, _, _, _, after = env.step(ROTATE_LEFT)
    assert after["steps"] == 1 and after["path"][0] == info["state"]
    for good in (np.int64(ROTATE_RIGHT), np.array(ROTATE_LEFT)):
        env.step(good)
    assert_usable(env, cache)


def test_step_after_the_end(env, scene_cache):
    cache = scene_cache(BATHROOM)
    with pytest.raises(EpisodeOver, match="reset"):  # never reset
        env.step(ROTATE_LEFT)
    env.reset(seed=0)
    env.step(DONE)
    with pytest.raises(EpisodeOver) as error:
        env.step(ROTATE_LEFT)
    assert isinstance(error.value, ResetNeeded)
    assert_usable(env, cache)


def test_bad_constructor_arguments():
    with pytest.raises(CirnError, match="mode 'offline'"):
        ObjectNavEnv([BATHROOM], mode="offline")
    with pytest.raises(CirnError, match="render mode 'human'"):
        ObjectNavEnv([BATHROOM], render_mode="human")


def test_start_at_a_goal(env, scene_cache):
    """A start given by the user may already be a goal: optimal length 1 (just Done)."""
    cache = scene_cache(BATHROOM)
    target = target_in(cache)
    goal = np.flatnonzero(cache.graph.goal_states(CLASS_ID[target]))
    _, info = reset_at(env, cache, int(goal[0]), target)
    assert info["distance_to_goal"] == 0 and info["optimal_length"] == 1
    _, reward, terminated, _, info = env.step(DONE)
    assert terminated and info["success"] and reward == 5.0


def test_noisy_observations_lie_in_the_observation_space(scene_cache):
    """Noisy perception's false positives carry instance -2: the shared detection space
    (`cirn_mj.envs.spaces`) holds them, as it holds the vector env's."""
    scene_cache(BATHROOM)
    env = ObjectNavEnv([BATHROOM], perception="noisy:5")
    obs, _ = env.reset(seed=0)
    seen_false = False
    for step in range(60):
        assert env.observation_space.contains(obs)
        seen_false |= bool((obs["instance"][:obs["count"]] == -2).any())
        obs, _, terminated, truncated, _ = env.step(step % 4)
        if terminated or truncated:
            obs, _ = env.reset()
    assert seen_false
