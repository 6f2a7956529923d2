"""The navigation graph and its cache, checked against MuJoCo and the env.

Collisions are re-checked independently of `CollisionChecker` (which reads contacts from
`mj_collision`): here the signed distance from the agent's cylinder, posed with `set_pose`,
to every scene geom comes from `mujoco.mj_geomDistance`. Shortest paths are checked by the
Bellman equation over the whole graph, by a plain forward BFS, and by replaying them in the
env; visibility by recomputing goals from the cached detections and by rendering again.
"""

from __future__ import annotations

import math
import shutil
import subprocess
import sys
import xml.etree.ElementTree as ET
from collections import deque

import mujoco
import numpy as np
import pytest

from cirn_mj.render.detections import aabb_distance
from cirn_mj.envs.env import ObjectNavEnv
from cirn_mj.core.errors import CirnError
from cirn_mj.nav.navcache import load_scene_cache, scene_key
from cirn_mj.nav.navgraph import GRID, HEADINGS, SWEEP_STEP, UNREACHABLE, NavGraph
from cirn_mj.spec.rules import (DONE, LOOK_DOWN, LOOK_UP, MIN_PIXELS, MOVE_AHEAD, ROTATE_LEFT, ROTATE_RIGHT,
                           SUCCESS_DISTANCE)
from cirn_mj.world.scene import SCENES_DIR, load_scene
from cirn_mj.render.sim import AGENT_BODY, AGENT_GEOM, Pose, SceneRenderer, compile_with_agent, set_pose
from cirn_mj.spec.taxonomy import CLASS_ID, TARGETS

from conftest import SCENES

GRAPH_SCENES = [SCENES["bathroom"], SCENES["bedroom"], SCENES["kitchen"]]
TOUCH = 1e-4  # metres: the two collision routines may differ by rounding at contact


class Clearance:
    """Signed distance from the agent's cylinder at (x, y) to the nearest scene geom."""

    def __init__(self, scene):
        self.model = compile_with_agent(scene)
        self.data = mujoco.MjData(self.model)
        self.agent = self.model.geom(AGENT_GEOM).id
        agent_body = self.model.body(AGENT_BODY).id
        rootid = self.model.body_rootid[self.model.geom_bodyid]
        self.others = [g for g in range(self.model.ngeom) if rootid[g] != agent_body]

    def __call__(self, x: float, y: float) -> float:
        set_pose(self.model, self.data, Pose(x, y))
        return min(mujoco.mj_geomDistance(self.model, self.data, self.agent, g, 1.0, None)
                   for g in self.others)

    def path(self, a, b, n: int) -> float:
        """Smallest clearance at n + 1 evenly spaced points from a to b."""
        return min(self(a[0] + (b[0] - a[0]) * t / n, a[1] + (b[1] - a[1]) * t / n)
                   for t in range(n + 1))


def sweep_points(a, b) -> int:
    """How many intervals the graph builder cuts a move into (at most SWEEP_STEP each)."""
    return max(1, math.ceil(math.dist(a, b) / SWEEP_STEP))


def grid_step(heading: int) -> tuple[int, int]:
    """Expected grid offset of MoveAhead at `heading`: along Pose.forward, 0.25 per axis."""
    forward = Pose(0.0, 0.0, 45.0 * heading).forward
    return int(np.sign(round(forward[0], 6))), int(np.sign(round(forward[1], 6)))


@pytest.fixture(scope="module", params=GRAPH_SCENES)
def cache(request, scene_cache):
    return scene_cache(request.param)


@pytest.fixture(scope="module")
def clearance(cache):
    return Clearance(cache.scene)


def candidate_points(scene):
    """Grid points (i, j) inside the room's footprint."""
    x0, y0, x1, y1 = scene.bounds
    return [(i, j) for i in range(math.ceil(x0 / GRID), math.floor(x1 / GRID) + 1)
            for j in range(math.ceil(y0 / GRID), math.floor(y1 / GRID) + 1)
            if scene.contains(i * GRID, j * GRID)]


# --- cells and moves against MuJoCo ----------------------------------------------------------

def test_free_cells_are_free(cache, clearance):
    graph = cache.graph
    assert graph.n_cells > 20
    assert len(np.unique(graph.cells, axis=0)) == graph.n_cells
    for i, j in graph.cells:
        x, y = i * GRID, j * GRID
        assert cache.scene.contains(x, y)
        assert clearance(x, y) > -TOUCH, f"cell ({x}, {y}) touches a scene geom"


def test_excluded_points_collide_or_are_cut_off(cache, clearance):
    cells = {tuple(c) for c in cache.graph.cells.tolist()}
    excluded = [c for c in candidate_points(cache.scene) if c not in cells]
    colliding = 0
    for i, j in excluded:
        if clearance(i * GRID, j * GRID) < TOUCH:
            colliding += 1
            continue
        # Free, so it must be unreachable: no collision-free move to any graph cell.
        for h in range(HEADINGS):
            di, dj = grid_step(h)
            n = (i + di, j + dj)
            if n in cells:
                a, b = (i * GRID, j * GRID), (n[0] * GRID, n[1] * GRID)
                # 5x finer than the builder's sweep, and a superset of its points.
                assert clearance.path(a, b, 5 * sweep_points(a, b)) < TOUCH, \
                    f"free point {a} was left out but moves freely to graph cell {b}"
    assert colliding > 0, "a furnished room has grid points inside furniture"


def test_move_edges_are_collision_free_and_blocks_are_real(cache, clearance):
    graph = cache.graph
    index = {tuple(c): k for k, c in enumerate(graph.cells.tolist())}
    edges = blocked_between_cells = 0
    for k, (i, j) in enumerate(graph.cells.tolist()):
        for h in range(HEADINGS):
            s = graph.state_of(k, h, 0)
            di, dj = grid_step(h)
            a, b = (i * GRID, j * GRID), ((i + di) * GRID, (j + dj) * GRID)
            nxt = int(graph.next_state[s, MOVE_AHEAD])
            if nxt != s:
                edges += 1
                assert graph.split_state(nxt)[0] == index.get((i + di, j + dj))
                mid = ((a[0] + b[0]) / 2, (a[1] + b[1]) / 2)
                assert clearance(*mid) > -TOUCH, f"move {a} -> {b}: midpoint {mid} collides"
                assert clearance.path(a, b, sweep_points(a, b)) > -TOUCH, f"move {a} -> {b} collides"
            elif (i + di, j + dj) in index:
                # Both ends are free cells, so something on the way must be in the way.
                blocked_between_cells += 1
                assert clearance.path(a, b, sweep_points(a, b)) < TOUCH, \
                    f"move {a} -> {b} between free cells is blocked, but its path is clear"
    assert edges > graph.n_cells  # a room, not a maze of isolated cells


def test_moves_are_symmetric(cache):
    graph = cache.graph
    s = np.arange(graph.n_states)
    cell, heading, horizon = s // 16, (s % 16) // 2, s % 2
    nxt = graph.next_state[:, MOVE_AHEAD]
    moved = nxt != s
    assert moved.any()
    n_cell = nxt // 16
    back = graph.state_of(n_cell, (heading + 4) % HEADINGS, horizon)
    returned = graph.next_state[back, MOVE_AHEAD]
    np.testing.assert_array_equal(returned[moved] // 16, cell[moved])
    # MoveAhead keeps heading and horizon, and a blocked move stays where it was.
    np.testing.assert_array_equal(nxt % 16, s % 16)


def test_45_degree_moves_change_both_axes(cache):
    graph = cache.graph
    seen = set()
    for s in range(0, graph.n_states, 2):
        nxt = int(graph.next_state[s, MOVE_AHEAD])
        if nxt == s:
            continue
        x, y, heading, _ = graph.pose_of(s)
        nx, ny, nheading, _ = graph.pose_of(nxt)
        h = int(heading // 45)
        assert nheading == heading
        dx, dy = nx - x, ny - y
        assert (dx, dy) == (grid_step(h)[0] * GRID, grid_step(h)[1] * GRID)
        if h % 2:
            assert abs(dx) == abs(dy) == GRID
        else:
            assert sorted((abs(dx), abs(dy))) == [0.0, GRID]
        seen.add(h)
    assert seen == set(range(HEADINGS))


def test_rotations_and_looks_compose(cache):
    nxt = cache.graph.next_state
    s = np.arange(len(nxt))
    np.testing.assert_array_equal(nxt[nxt[s, ROTATE_LEFT], ROTATE_RIGHT], s)
    np.testing.assert_array_equal(nxt[nxt[s, ROTATE_RIGHT], ROTATE_LEFT], s)
    state = s.copy()
    for turn in range(1, HEADINGS + 1):
        state = nxt[state, ROTATE_LEFT]
        # Each Left turns 45 degrees counter-clockwise on the spot.
        np.testing.assert_array_equal(state // 16, s // 16)
        np.testing.assert_array_equal((state % 16) // 2, ((s % 16) // 2 + turn) % HEADINGS)
        assert (turn == HEADINGS) == bool((state == s).all())
    level, down = s % 2 == 0, s % 2 == 1
    np.testing.assert_array_equal(nxt[level, LOOK_UP], s[level])  # already at horizon 0
    np.testing.assert_array_equal(nxt[down, LOOK_DOWN], s[down])  # already at 30 down
    np.testing.assert_array_equal(nxt[level, LOOK_DOWN], s[level] + 1)
    np.testing.assert_array_equal(nxt[nxt[level, LOOK_DOWN], LOOK_UP], s[level])


def test_graph_is_one_connected_group_and_poses_round_trip(cache):
    graph = cache.graph
    seen, todo = {0}, [0]
    while todo:
        s = todo.pop()
        for t in graph.next_state[s]:
            if int(t) not in seen:
                seen.add(int(t))
                todo.append(int(t))
    assert len(seen) == graph.n_states
    for s in range(0, graph.n_states, 7):
        assert graph.state_at(*graph.pose_of(s)) == s
    assert graph.state_at(0.1, 0.0, 0.0, 0.0) is None
    assert graph.state_at(*graph.pose_of(0)[:2], 10.0, 0.0) is None


# --- shortest paths --------------------------------------------------------------------------

def present_targets(cache):
    return [c for c in TARGETS[cache.scene.room_type] if CLASS_ID[c] in cache.graph.instance_class]


def forward_bfs(graph: NavGraph, start: int, goal: np.ndarray) -> int:
    """Fewest actions from `start` to a goal state, by a plain queue: independent of
    `distances_to`, which searches backwards from the goals."""
    depth = {start: 0}
    queue = deque([start])
    while queue:
        s = queue.popleft()
        if goal[s]:
            return depth[s]
        for t in graph.next_state[s].tolist():
            if t not in depth:
                depth[t] = depth[s] + 1
                queue.append(t)
    return UNREACHABLE


def test_distances_satisfy_bellman_and_match_forward_search(cache):
    graph = cache.graph
    rng = np.random.default_rng(0)
    targets = present_targets(cache)
    assert targets
    for target in targets:
        goal = graph.goal_states(CLASS_ID[target])
        dist = graph.distances_to(goal)
        assert (dist[goal] == 0).all() and (dist[~goal] != 0).all()
        reach = dist != UNREACHABLE
        nd = dist[graph.next_state]  # (n_states, 5)
        # Unreachable states only lead to unreachable states; reachable non-goals are one
        # action further than their best successor.
        assert (nd[~reach] == UNREACHABLE).all()
        best = np.where(nd == UNREACHABLE, np.iinfo(np.int32).max, nd).min(axis=1)
        np.testing.assert_array_equal(dist[reach & ~goal], best[reach & ~goal] + 1)
        for s in rng.choice(graph.n_states, 8, replace=False):
            assert forward_bfs(graph, int(s), goal) == dist[s]


def test_shortest_paths_replay_to_success_in_env(cache):
    graph = cache.graph
    env = ObjectNavEnv([cache.scene.name], mode="cached", max_steps=500)
    rng = np.random.default_rng(1)
    replayed = 0
    for target in present_targets(cache):
        dist = graph.distances_to(graph.goal_states(CLASS_ID[target]))
        starts = np.flatnonzero(dist > 0)
        for s in rng.choice(starts, min(4, len(starts)), replace=False):
            path = graph.shortest_path(int(s), dist)
            assert path[-1] == DONE and DONE not in path[:-1]
            assert len(path) == dist[s] + 1
            obs, info = env.reset(options={"scene": cache.scene.name, "target": target,
                                           "start": graph.pose_of(int(s))})
            assert info["state"] == s and info["optimal_length"] == len(path)
            for k, action in enumerate(path):
                obs, reward, terminated, truncated, info = env.step(action)
                assert terminated == (k == len(path) - 1) and not truncated
            assert info["success"] and reward == 5.0
            assert info["distance_to_goal"] == 0 and info["steps"] == len(path)
            replayed += 1
    assert replayed >= 8
    unreachable = graph.distances_to(np.zeros(graph.n_states, bool))
    assert (unreachable == UNREACHABLE).all() and graph.shortest_path(0, unreachable) == []


# --- visibility ------------------------------------------------------------------------------

def test_goal_states_are_detections_within_success_distance(cache):
    graph, scene = cache.graph, cache.scene
    assert len(cache.det_offsets) == graph.n_states + 1
    assert (cache.det_pixels >= MIN_PIXELS).all()
    expected = {c: np.zeros(graph.n_states, bool) for c in set(graph.instance_class.tolist())}
    aabbs = scene.aabbs
    for s in range(graph.n_states):
        instance, boxes, pixels, distance = cache.detections(s)
        pose = Pose(*graph.pose_of(s))
        np.testing.assert_allclose(distance, aabb_distance(pose.camera_pos, aabbs[instance]),
                                   rtol=1e-6, atol=1e-6)
        assert (boxes[:, 2] > boxes[:, 0]).all() and (boxes[:, 3] > boxes[:, 1]).all()
        for inst, d in zip(instance.tolist(), distance.tolist()):
            if d <= SUCCESS_DISTANCE:
                expected[scene.instances[inst].class_id][s] = True
    for class_id, goal in expected.items():
        np.testing.assert_array_equal(graph.goal_states(class_id), goal)
    assert any(expected[CLASS_ID[t]].any() for t in present_targets(cache))


def test_goal_states_seen_again_when_rendered(cache):
    graph, scene = cache.graph, cache.scene
    rng = np.random.default_rng(2)
    checked = 0
    with SceneRenderer(scene) as renderer:
        for target in present_targets(cache):
            cid = CLASS_ID[target]
            goal = graph.goal_states(cid)
            picks = list(rng.choice(np.flatnonzero(goal), min(2, goal.sum()), replace=False)) \
                if goal.any() else []
            picks += list(rng.choice(np.flatnonzero(~goal), 1))
            for s in picks:
                pose = Pose(*graph.pose_of(int(s)))
                det = renderer.detect(pose)
                assert det.sees(cid) == bool(goal[s])
                instance, _, pixels, distance = cache.detections(int(s))
                np.testing.assert_array_equal(det.instance, instance)
                np.testing.assert_array_equal(det.pixels, pixels)
                if goal[s]:
                    # The target's pixels are really in the segmentation image.
                    seg = renderer.render_segmentation(pose)
                    near = [i for i in det.instance[(det.class_id == cid)
                                                    & (det.distance <= SUCCESS_DISTANCE)]]
                    assert max((seg == i).sum() for i in near) >= MIN_PIXELS
                    checked += 1
    assert checked >= 2


# --- the cache file --------------------------------------------------------------------------

@pytest.fixture
def scene_copy(tmp_path, monkeypatch):
    """A private copy of the bathroom scene (and the meshes it needs), found by name."""
    scenes = tmp_path / "scenes"
    scenes.mkdir()
    name = SCENES["bathroom"]
    for suffix in (".xml", ".json"):
        shutil.copy(SCENES_DIR / f"{name}{suffix}", scenes / f"{name}{suffix}")
    shutil.copytree(SCENES_DIR / "meshes", scenes / "meshes")
    monkeypatch.setenv("CIRN_MJ_SCENES", str(scenes))
    return scenes / f"{name}.xml"


def assert_same_cache(a, b):
    for field in ("det_offsets", "det_instance", "det_boxes", "det_pixels", "det_distance"):
        x, y = getattr(a, field), getattr(b, field)
        assert x.dtype == y.dtype, field
        np.testing.assert_array_equal(x, y, err_msg=field)
    for field in ("cells", "next_state", "visible", "instance_class"):
        x, y = getattr(a.graph, field), getattr(b.graph, field)
        assert x.dtype == y.dtype and x.shape == y.shape, field
        np.testing.assert_array_equal(x, y, err_msg=field)


def test_cache_is_keyed_by_scene_contents(scene_copy, tmp_path):
    directory = tmp_path / "cache"
    name = scene_copy.stem
    scene = load_scene(name)
    assert scene.xml_path == scene_copy
    with pytest.raises(CirnError, match="build-cache"):
        load_scene_cache(name, directory, build=False)

    built = load_scene_cache(name, directory)
    first = directory / f"{name}-{built.key}.npz"
    assert sorted(directory.iterdir()) == [first]  # no temporary file left behind
    # Another scene whose name starts with this one's: its cache must survive our rebuild.
    other = directory / f"{name}-copy-{built.key}.npz"
    shutil.copy(first, other)
    written = first.stat().st_mtime_ns
    loaded = load_scene_cache(name, directory)  # read back, not built again
    assert loaded.key == built.key and first.stat().st_mtime_ns == written
    assert_same_cache(built, loaded)

    # Move the largest floor fixture 1 m towards the room's centre: another key, a rebuilt
    # graph, and the stale file gone.
    fixture = max((i for i in scene.instances if i.kind == "fixture" and i.support == "floor"),
                  key=lambda i: (i.hi[0] - i.lo[0]) * (i.hi[1] - i.lo[1]))
    tree = ET.parse(scene_copy)
    body = next(b for b in tree.getroot().iter("body") if b.get("name") == fixture.body)
    x, y, z = (float(v) for v in body.get("pos").split())
    cx, cy = np.mean(scene.footprint, axis=0)
    step = np.array([cx - x, cy - y]) / np.hypot(cx - x, cy - y)
    body.set("pos", f"{x + step[0]:.4f} {y + step[1]:.4f} {z}")
    tree.write(scene_copy)
    moved = load_scene(name)
    assert scene_key(moved) != built.key
    with pytest.raises(CirnError):
        load_scene_cache(moved, directory, build=False)
    rebuilt = load_scene_cache(moved, directory)
    assert rebuilt.key == scene_key(moved)
    assert sorted(directory.iterdir()) == sorted([directory / f"{name}-{rebuilt.key}.npz", other])
    assert not np.array_equal(rebuilt.graph.cells, built.graph.cells) or \
        not np.array_equal(rebuilt.graph.next_state, built.graph.next_state)
    assert_same_cache(rebuilt, load_scene_cache(name, directory, build=False))

    # The manifest and the image size are part of the key too.
    manifest = scene_copy.with_suffix(".json")
    manifest.write_text(manifest.read_text().replace('"seed":', '"seed": ', 1))
    assert scene_key(load_scene(name)) != rebuilt.key
    assert scene_key(moved, size=64) != scene_key(moved)


def test_build_caches_starts_workers_only_for_missing_caches(scene_cache, navcache_dir, tmp_path,
                                                           monkeypatch):
    """Up-to-date caches are found in the calling process: an evaluation whose caches exist
    starts no worker pool (spawning one costs most of a second), and one missing cache is
    the only job handed to the workers."""
    from cirn_mj.nav import navcache

    names = sorted(SCENES.values())
    scene_cache(names[0])  # all four built into navcache_dir
    handed: list[list] = []
    real = navcache.map_with_progress

    def spy(fn, jobs, *args, **kwargs):
        handed.append([job[0] for job in jobs])
        return real(fn, jobs, *args, **kwargs)

    monkeypatch.setattr(navcache, "map_with_progress", spy)
    assert [r[1:] for r in navcache.build_caches(names, navcache_dir, workers=2, progress=False)] \
        == [(0.0, -1)] * 4 and handed == []
    for path in navcache_dir.glob("*.npz"):
        shutil.copy(path, tmp_path / path.name)
    (tmp_path / navcache.cache_file_name(names[2], scene_key(load_scene(names[2])))).unlink()
    results = navcache.build_caches(names, tmp_path, workers=1, progress=False)
    assert handed == [[names[2]]]
    assert [r[0] for r in results] == names and [r[2] > 0 for r in results] == [False, False, True, False]


def test_parallel_build_after_rendering(tmp_path, scene_cache):
    """`build_caches` with worker processes, from a process that has already rendered (as
    any process that used an online env has): a forked worker could deadlock on a GL
    thread's lock, so this runs in a subprocess with a timeout. The workers' caches equal
    the ones built in this process, and a second call finds them up to date."""
    names = [SCENES["bathroom"], "bathroom_val_00"]
    script = f"""
from pathlib import Path
from cirn_mj.nav.navcache import build_caches
from cirn_mj.render.sim import Pose, SceneRenderer
if __name__ == "__main__":
    with SceneRenderer({names[0]!r}) as renderer:
        renderer.detect(Pose(1.0, 1.0))
    built = build_caches({names!r}, Path({str(tmp_path)!r}), workers=2, progress=False)
    again = build_caches({names!r}, Path({str(tmp_path)!r}), workers=2, progress=False)
    assert all(r[2] > 0 for r in built) and [r[1:] for r in again] == [(0.0, -1)] * 2, \\
        (built, again)
"""
    subprocess.run([sys.executable, "-c", script], check=True, timeout=180)
    assert_same_cache(load_scene_cache(names[0], tmp_path, build=False), scene_cache(names[0]))
    assert len(list(tmp_path.glob("*.npz"))) == 2
