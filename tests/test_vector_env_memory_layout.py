"""The vector env's compact layout (per-room target columns, no NavGraphs kept) gives, slot
for slot, the values the wide tables (states x every target) gave, recomputed here from the
per-scene caches: best similarity in view (bit for bit), goal, goal distance, rewards."""

from __future__ import annotations

import numpy as np
import pytest

from cirn_mj.spec import rules
from cirn_mj.spec.embeddings import load_embeddings
from cirn_mj.nav.navgraph import UNREACHABLE
from cirn_mj.spec.taxonomy import CLASS_ID, TARGETS, VOCABULARY
from cirn_mj.envs.vector_env import VectorObjectNavEnv, _Rows

from conftest import SCENES

NAMES = sorted(SCENES.values())


@pytest.fixture(scope="module")
def vec(scene_cache, navcache_dir):
    for name in NAMES:
        scene_cache(name)  # built once for the session
    n = max(scene_cache(name).graph.n_states for name in NAMES)
    # Every target of every room type: each room has columns for its own type's targets
    # only, so the others (most pairs) take the no-column path.
    return VectorObjectNavEnv(NAMES, n, max_steps=30, cache_directory=navcache_dir, autoreset=False)


def _wide_tables(cache, target_classes, room_type):
    """(view_sim, goal, dist), each (states, targets), as the wide layout computed them:
    on the views cut to MAX_DETECTIONS, best similarity for every target, goal and distance
    only for the room type's targets present in the room (never a goal otherwise)."""
    g = cache.graph
    keep = rules.keep_most_visible(cache.det_pixels, cache.det_offsets)
    keep = np.ones(len(cache.det_pixels), bool) if keep is None else keep
    inst, distance = cache.det_instance[keep], cache.det_distance[keep]
    rows_all = np.repeat(np.arange(g.n_states), np.diff(cache.det_offsets))
    rows = rows_all[keep]
    offsets = np.concatenate([[0], np.cumsum(np.bincount(rows, minlength=g.n_states))])
    cls = g.instance_class[inst]
    emb = load_embeddings()
    allowed = {CLASS_ID[t] for t in TARGETS[room_type]} & set(g.instance_class.tolist())
    view_sim = np.empty((g.n_states, len(target_classes)), np.float32)
    goal = np.zeros((g.n_states, len(target_classes)), bool)
    dist = np.full((g.n_states, len(target_classes)), UNREACHABLE, np.int64)
    for ti, c in enumerate(target_classes):
        sim = emb.similarities(VOCABULARY[c], VOCABULARY).astype(np.float32)
        view_sim[:, ti] = rules.best_similarity(sim, cls, offsets)
        if c in allowed:
            goal[:, ti] = rules.views_seeing(cls, distance, rows, g.n_states, c)
            assert np.array_equal(goal[:, ti], g.goal_states(c))  # the two definitions agree
            dist[:, ti] = g.distances_to(goal[:, ti])
    return view_sim, goal, dist


def test_every_slot_reads_what_the_wide_tables_held(vec, scene_cache):
    n = vec.num_envs
    no_column = 0
    for k, name in enumerate(NAMES):
        cache = scene_cache(name)
        g, base = cache.graph, int(vec.state_offsets[k])
        view_sim, goal, dist = _wide_tables(cache, vec.target_classes, cache.scene.room_type)
        local = np.arange(n) % g.n_states
        for ti, c in enumerate(vec.target_classes):
            no_column += vec._column[k, ti] < 0
            vec.set_episodes(np.full(n, k), np.full(n, c), base + local)
            assert np.array_equal(vec.best_sim.view(np.int32), view_sim[local, ti].view(np.int32)), (name, c)
            assert np.array_equal(vec.optimal, dist[local, ti] + 1), (name, c)
            assert np.array_equal(vec.distance_to_goal(), dist[local, ti]), (name, c)
            assert np.array_equal(vec.goal_states(k, c), goal[:, ti]), (name, c)
            # A Done: success exactly on goal states.
            _, reward, terminated, _, info = vec.step(np.full(n, rules.DONE))
            assert terminated.all() and np.array_equal(info["success"], goal[local, ti]), (name, c)
            assert np.array_equal(reward, np.where(goal[local, ti], rules.SUCCESS_REWARD,
                                                   rules.STEP_PENALTY).astype(np.float32))
            # A turn (and a move): the shaped reward and new best of the wide tables.
            for action in (rules.ROTATE_LEFT, rules.MOVE_AHEAD):
                vec.set_episodes(np.full(n, k), np.full(n, c), base + local)
                actions = np.full(n, action)
                _, reward, terminated, truncated, info = vec.step(actions)
                after = g.next_state[local, action]
                want = rules.judge_steps(actions, goal[after, ti], view_sim[after, ti], view_sim[local, ti],
                                         np.ones(n), np.full(n, 30))
                assert np.array_equal(reward, want[0]) and reward.dtype == np.float32, (name, c, action)
                assert np.array_equal(vec.best_sim.view(np.int32), want[4].view(np.int32)), (name, c, action)
                assert np.array_equal(info["state"], base + after)
                assert np.array_equal(info["distance_to_goal"], dist[after, ti])
    assert no_column > len(NAMES) * 10  # other room types' targets: the path without a column


def test_graphs_are_rebuilt_equal_to_the_caches(vec, scene_cache):
    assert not hasattr(vec, "graphs")
    for k, name in enumerate(NAMES):
        want, got = scene_cache(name).graph, vec.graph(k)
        for field in ("cells", "next_state", "visible", "instance_class"):
            a, b = getattr(want, field), getattr(got, field)
            assert a.dtype == b.dtype and np.array_equal(a, b), (name, field)


def test_per_target_tables_are_as_narrow_as_a_room_type(vec):
    """Columns for a room type's targets (6 at most), not for all 22; one byte each for the
    goal distance and for the class giving the best similarity."""
    states = int(vec.state_offsets[-1])
    assert vec._per_target.shape == (states, max(len(t) for t in TARGETS.values()))
    assert vec._per_target.dtype.itemsize == 2
    per_state = sum(t.nbytes for t in (vec.next_state, vec._per_target, vec.det_count, vec.det_offset,
                                       vec._starts)) / states
    # next_state 20 + columns 12 + detection count 1 and offset 4 + starts; the wide layout
    # took over 170 bytes a state here.
    assert per_state < 60, per_state


def test_rows_grow_in_place_and_widen_for_wider_rows():
    rows = _Rows((2,), np.dtype([("dist", np.int8), ("best", np.uint8)]))
    parts = []
    for i in range(300):
        part = np.zeros((37 + i, 2), dtype=[("dist", np.int8 if i != 150 else np.int16), ("best", np.uint8)])
        part["dist"] = 200 if i == 150 else i % 100
        part["best"] = i % 256
        parts.append(part)
        rows.add(part)
    out = rows.array()
    assert out.dtype["dist"] == np.int16 and len(out) == sum(len(p) for p in parts)
    assert np.array_equal(out["dist"], np.concatenate([p["dist"].astype(np.int16) for p in parts]))
    assert np.array_equal(out["best"], np.concatenate([p["best"] for p in parts]))
