"""The vectorised env against the single env, and the episode sampler."""

from __future__ import annotations

import gzip
import json

import numpy as np
import pytest

from cirn_mj.envs.env import ObjectNavEnv
from cirn_mj.eval.calibration import random_policy_success
from cirn_mj.nav.episodes import (SCHEMA_VERSION, load_episodes, sample_episodes,
                              save_episodes)
from cirn_mj.core.errors import CirnError
from cirn_mj.nav.navcache import build_caches
from cirn_mj.envs.vector_env import VectorObjectNavEnv
from cirn_mj.spec.taxonomy import CLASS_ID, VOCABULARY
from conftest import replay_slot

SCENES = ["bathroom_test_00", "bathroom_test_01", "bedroom_test_02"]


@pytest.fixture(scope="module")
def cache_dir(tmp_path_factory):
    directory = tmp_path_factory.mktemp("navcache")
    build_caches(SCENES, directory, progress=False)
    return directory


@pytest.mark.parametrize("max_steps", [30, None])
def test_vector_env_replays_exactly_as_the_single_env(cache_dir, max_steps):
    n, steps = 48, 60
    vec = VectorObjectNavEnv(SCENES, n, max_steps=max_steps, seed=3, cache_directory=cache_dir)
    obs0, _ = vec.reset()
    starts = [(int(vec.scene[i]), vec.target_classes[vec.target[i]], int(vec.state[i])) for i in range(n)]
    rng = np.random.default_rng(0)
    actions = np.where(rng.random((steps, n)) < 0.06, 5, rng.integers(0, 5, size=(steps, n)))
    record = [vec.step(a) for a in actions]
    single = ObjectNavEnv(scenes=SCENES, mode="cached", max_steps=max_steps, cache_directory=cache_dir)
    k = vec.max_detections
    compared = ended = 0
    for i, (scene, target, state) in enumerate(starts):
        _, local = vec.local_state(state)
        pose = single.scene_cache(SCENES[scene]).graph.pose_of(local)
        obs, _ = single.reset(options={"scene": SCENES[scene], "target": VOCABULARY[target], "start": pose})
        assert obs["count"] == obs0["count"][i]
        assert np.array_equal(obs["boxes"][:k], obs0["boxes"][i])
        n, done = replay_slot(single, record, actions[:steps], i, k)
        compared, ended = compared + n, ended + done
    assert compared > 500 and ended > 20


def test_vector_env_autoresets_and_rejects_bad_actions(cache_dir):
    vec = VectorObjectNavEnv(SCENES, 16, max_steps=5, seed=0, cache_directory=cache_dir)
    vec.reset()
    for _ in range(5):
        _, _, term, trunc, _ = vec.step(np.zeros(16, dtype=np.int64))
    assert trunc.all() and not term.any()
    assert (vec.steps == 0).all(), "every episode restarted in the same step"
    with pytest.raises(CirnError, match="action 6 is not an action; allowed: 0..5"):
        vec.step(np.full(16, 6))
    with pytest.raises(CirnError, match="16 integers"):
        vec.step(np.zeros(3, dtype=np.int64))
    _, _, term, _, _ = vec.step(np.full(16, 5))  # still usable
    assert term.all()


def test_sampler_is_deterministic_and_valid(cache_dir, tmp_path):
    a = sample_episodes(SCENES, 60, seed=5, cache_directory=cache_dir)
    b = sample_episodes(SCENES, 60, seed=5, cache_directory=cache_dir)
    c = sample_episodes(SCENES, 60, seed=6, cache_directory=cache_dir)
    assert a == b and a != c
    assert len({(e.scene, e.target, e.start) for e in a}) == 60
    env = ObjectNavEnv(scenes=SCENES, mode="cached", cache_directory=cache_dir)
    for e in a[:25]:
        obs, info = env.reset(options={"scene": e.scene, "target": e.target, "start": e.start})
        assert info["optimal_length"] == e.optimal_length == len(e.shortest_path) >= 1
        assert e.start[3] == 0.0
        for action in e.shortest_path:
            obs, reward, term, trunc, info = env.step(action)
        assert term and info["success"], e
    p1, p2 = save_episodes(tmp_path / "a.json.gz", a), save_episodes(tmp_path / "b.json.gz", b)
    assert p1.read_bytes() == p2.read_bytes(), "same episodes, same bytes"
    assert load_episodes(p1) == a


def test_episode_file_errors(tmp_path):
    with pytest.raises(CirnError, match="does not exist"):
        load_episodes(tmp_path / "none.json.gz")
    bad = tmp_path / "bad.json.gz"
    bad.write_bytes(b"not gzip")
    with pytest.raises(CirnError, match="not gzipped JSON"):
        load_episodes(bad)
    old = tmp_path / "old.json.gz"
    old.write_bytes(gzip.compress(json.dumps({"schema_version": 99, "episodes": []}).encode()))
    with pytest.raises(CirnError, match=f"schema version 99; this cirn-mj reads version {SCHEMA_VERSION}"):
        load_episodes(old)


def test_random_policy_is_rarely_successful_and_oracle_always(cache_dir):
    episodes = sample_episodes(SCENES, 300, seed=1, cache_directory=cache_dir)
    success = random_policy_success(episodes, seed=0, cache_directory=cache_dir)
    assert 0.0 < success.mean() < 0.3
    short = np.array([e.optimal_length <= 3 for e in episodes])
    assert success[short].mean() > success[~short].mean()


def test_vector_env_accepts_scenes_lacking_requested_targets(cache_dir):
    """A requested class a scene lacks is skipped, and a scene with none of them is never
    drawn (as the sampler does), instead of an error."""
    bath, bed = SCENES[0], SCENES[2]
    vec = VectorObjectNavEnv([bath, bed], 64, seed=0, cache_directory=cache_dir,
                             targets={"bathroom": ("Mirror", "Laptop")})
    vec.reset()
    assert set(vec.scene.tolist()) == {0}
    assert {vec.target_classes[t] for t in vec.target} == {CLASS_ID["Mirror"]}
    with pytest.raises(CirnError, match="none of the 1 scenes holds a findable target"):
        VectorObjectNavEnv([bed], 4, cache_directory=cache_dir, targets={"bathroom": ("Mirror",)})


def test_vector_env_tables_are_compact_and_exact(cache_dir):
    """Thousands of rooms must fit in memory: the tables are narrow integers and a 20-byte
    detection row, under three quarters of the wide layout, with every value exact."""
    from cirn_mj.nav.navcache import load_scene_cache

    vec = VectorObjectNavEnv(SCENES, 4, seed=0, cache_directory=cache_dir)
    states, n_t = int(vec.state_offsets[-1]), len(vec.target_classes)
    wide = states * (5 * 8 + n_t * (4 + 1 + 4) + 8 + 8) + len(vec._records) * 32
    tables = sum(v.nbytes for v in vars(vec).values() if isinstance(v, np.ndarray))
    assert tables < 0.75 * wide
    assert vec.next_state.dtype == np.int32 and vec._per_target["dist"].dtype == np.int8
    cache = load_scene_cache(SCENES[1], cache_dir)
    base = int(vec.state_offsets[1])
    for local in range(0, cache.graph.n_states, 97):
        vec.set_episodes(np.array([1]), np.array([vec.target_classes[0]]), np.array([base + local]), slots=[0])
        obs = vec.observe()
        inst, boxes, pixels, distance = cache.detections(local)
        k = int(obs["count"][0])
        order = np.argsort(-pixels, kind="stable")[:k] if len(inst) > k else np.arange(len(inst))
        keep = np.sort(order)
        assert np.array_equal(obs["instance"][0, :k], inst[keep])
        assert np.array_equal(obs["boxes"][0, :k], boxes[keep])
        assert np.array_equal(obs["pixels"][0, :k], pixels[keep])
        assert np.array_equal(obs["distance"][0, :k], distance[keep])
        assert obs["distance"].dtype == np.float32 and obs["pixels"].dtype == np.int32
        assert np.array_equal(vec.next_state[base + local], cache.graph.next_state[local] + base)


def test_noisy_perception_is_the_same_in_every_env_and_leaves_the_rules_alone(cache_dir):
    """The noise is a function of (episode seed, step, view): the vector env, the cached and the
    online single env observe the same noisy detections; rewards and success are those of the
    ground truth."""
    n, steps = 8, 25
    noisy = VectorObjectNavEnv(SCENES, n, seed=5, cache_directory=cache_dir, perception="noisy:4",
                               autoreset=False)
    clean = VectorObjectNavEnv(SCENES, n, seed=5, cache_directory=cache_dir, autoreset=False)
    clean.reset()
    scene, target, state = clean.scene.copy(), clean.target.copy(), clean.state.copy()
    seeds = np.arange(n) * 7919 + 11
    classes = np.array([clean.target_classes[t] for t in target])
    noisy.set_episodes(scene, classes, state, episode_seed=seeds)
    clean.set_episodes(scene, classes, state)
    rng = np.random.default_rng(1)
    actions = rng.integers(0, 5, size=(steps, n))
    v_obs = [noisy.observe()]
    for a in actions:
        o, r, te, tr, info = noisy.step(a)
        _, r0, te0, tr0, info0 = clean.step(a)
        assert np.array_equal(r, r0) and np.array_equal(info["success"], info0["success"])
        v_obs.append(o)
    changed = 0
    for mode, slots in (("cached", range(n)), ("online", range(2))):
        single = ObjectNavEnv(scenes=SCENES, mode=mode, cache_directory=cache_dir, perception="noisy:4")
        for i in slots:
            _, local = noisy.local_state(int(state[i]))
            pose = single.scene_cache(SCENES[scene[i]]).graph.pose_of(local)
            obs, _ = single.reset(options={"scene": SCENES[scene[i]], "target": VOCABULARY[classes[i]],
                                           "start": pose, "episode_seed": int(seeds[i])})
            for t in range(steps + 1):
                if t:
                    obs, *_ = single.step(int(actions[t - 1, i]))
                # The vector env is as wide as its busiest view plus the most false positives
                # (so that nothing is ever cut); the single env is 48 wide: the rest is padding.
                width = noisy.max_detections
                assert obs["count"] == v_obs[t]["count"][i] <= width, (mode, i, t)
                for key in ("class_id", "instance", "boxes", "pixels", "distance"):
                    assert np.array_equal(obs[key][:width], v_obs[t][key][i]), (mode, i, t, key)
                    assert not np.any(obs[key][width:] > 0), (mode, i, t, key)
                truth = single._truth
                changed += int(not np.array_equal(truth["class_id"], obs["class_id"]))
        single.close()
    assert changed > 20  # the noise did change what was seen
    assert noisy.max_detections == min(48, clean.max_detections + noisy.perception.max_false_positives)
