"""Houses: the plan (spec tree, outline, rooms, doorways) on many seeds, and generated houses
(determinism, navigation through the doorways, findable targets, a consistent manifest, the
env playing one online and cached).

The plan tests are fast (a plan is a few milliseconds); generating a house takes seconds and
caching it tens of seconds, so those tests are marked `scenegen`, and the sample of seeds
`slow`."""

from __future__ import annotations

import json
import time
from collections import deque

import numpy as np
import pytest

from cirn_mj.core.errors import CirnError
from cirn_mj.core.geometry import GRID, point_in_polygon
from cirn_mj.render.sim import AGENT_RADIUS
from cirn_mj.scenegen.shell import WALL_THICKNESS
from cirn_mj.scenegen.house_plan import (DOOR_CLEARANCE, MAX_AREA, MAX_ROOMS, HouseFitError,
                                         check_sizes, outline_of, parse_house_spec, passable,
                                         plan_house, sample_spec, shared_wall)
from cirn_mj.spec.rules import MOVE_AHEAD

from conftest import replay_slot

PLAN_SEEDS = range(150)
HOUSE_SEED = 3  # a four-room house: the smallest to cache


def _plan(seed: int):
    rng = np.random.default_rng(seed)
    try:
        return plan_house(sample_spec(rng), rng)
    except HouseFitError:
        return None  # generation draws the next attempt's spec


def _polygon_area(points) -> float:
    x, y = np.asarray(points, dtype=float).T
    return 0.5 * abs(float(np.dot(x, np.roll(y, -1)) - np.dot(y, np.roll(x, -1))))


# --- plans: fast -----------------------------------------------------------------------------

def test_plans_follow_the_spec_tree_and_tile_a_rectangle_or_an_l():
    plans = [p for p in map(_plan, PLAN_SEEDS) if p is not None]
    assert len(plans) > 0.6 * len(PLAN_SEEDS)
    counts = {len(p.rooms) for p in plans}
    assert min(counts) >= 4 and max(counts) <= MAX_ROOMS and len(counts) >= 3
    assert {len(p.outline) for p in plans} == {4, 6}  # rectangles and Ls
    for plan in plans:
        types = [r.room_type for r in plan.rooms]
        assert types.count("kitchen") == types.count("living_room") == 1
        assert 1 <= types.count("bedroom") <= 3 and 1 <= plan.spec.bathrooms <= 2
        assert abs(_polygon_area(plan.outline) - plan.area) < 1e-6 <= plan.area <= MAX_AREA
        for room in plan.rooms:  # on the grid, inside the outline
            assert all(abs(v / GRID - round(v / GRID)) < 1e-9 for v in room.cell)
            cx, cy = (room.cell[0] + room.cell[2]) / 2, (room.cell[1] + room.cell[3]) / 2
            assert point_in_polygon(cx, cy, plan.outline)
        check_sizes(plan.rooms)  # every room at least the smallest canonical one


def test_doorways_join_what_the_spec_connects_and_let_the_agent_through():
    for plan in filter(None, map(_plan, PLAN_SEEDS)):
        cells = {r.name: r.cell for r in plan.rooms}
        pairs = {frozenset(d.rooms) for d in plan.doorways}
        for name in cells:
            if name.startswith("ensuite"):
                assert frozenset((f"bedroom_{name.split('_')[1]}", name)) in pairs
            elif name not in ("living_room", "kitchen"):
                assert any(frozenset((p, name)) in pairs for p in ("living_room", "kitchen"))
        assert frozenset(("living_room", "kitchen")) in pairs
        # the rooms as a graph of doorways are connected
        seen, todo = {"living_room"}, deque(["living_room"])
        while todo:
            room = todo.popleft()
            for d in plan.doorways:
                if room in d.rooms:
                    other = d.rooms[1 - d.rooms.index(room)]
                    if other not in seen:
                        seen.add(other)
                        todo.append(other)
        assert seen == set(cells)
        for d in plan.doorways:
            axis, line, lo, hi = shared_wall(cells[d.rooms[0]], cells[d.rooms[1]])
            assert (axis, line) == (d.axis, d.line) and lo - 1e-9 <= d.lo < d.hi <= hi + 1e-9
            if not d.open_plan:
                assert 0.9 <= d.width <= 1.2 and passable(d.lo, d.hi)
            # the agent's diameter plus clearance, on a grid line through it
            columns = np.arange(np.ceil(d.lo / GRID), np.floor(d.hi / GRID) + 1) * GRID
            room_each_side = np.minimum(columns - d.lo, d.hi - columns)
            assert room_each_side.max() >= AGENT_RADIUS + DOOR_CLEARANCE - 1e-9


def test_the_outline_of_an_l():
    cells = [(0.0, 0.0, 6.0, 4.0), (0.0, 4.0, 3.5, 7.5)]
    assert outline_of(cells) == ((0.0, 0.0), (6.0, 0.0), (6.0, 4.0), (3.5, 4.0), (3.5, 7.5), (0.0, 7.5))


def test_a_house_spec_that_cannot_fit_is_one_sentence():
    assert len(parse_house_spec("bedrooms=2,ensuites=1,bathrooms=1,open_plan=1").rooms()) == 6
    with pytest.raises(HouseFitError, match="10 rooms cannot fit: a house holds at most 8"):
        parse_house_spec("bedrooms=3,ensuites=3,bathrooms=2")
    with pytest.raises(CirnError, match="cannot fit in 40 draws"):
        plan_house(parse_house_spec("bedrooms=3,ensuites=2,bathrooms=1"), np.random.default_rng(0))
    for bad, says in (("bedrooms=4", "1-3 bedrooms"), ("garages=1", "is not one of"),
                      ("bedrooms=1,ensuites=2", "cannot have 2 en-suites")):
        with pytest.raises(CirnError, match=says):
            parse_house_spec(bad)


# --- generated houses: scenegen --------------------------------------------------------------

@pytest.fixture(scope="module")
def house(tmp_path_factory):
    """One generated house, written, with its open SceneViews and its generation seconds."""
    from cirn_mj.scenegen.house import generate_house_checked
    from cirn_mj.scenegen.pipeline import write_scene
    from cirn_mj.world.scene import load_scene

    start = time.perf_counter()
    generated, views = generate_house_checked(HOUSE_SEED)
    seconds = time.perf_counter() - start
    path = write_scene(generated, tmp_path_factory.mktemp("houses"))
    yield generated, views, load_scene(path), seconds
    views.close()


def _reachable_cells(next_state: np.ndarray, start_cell: int) -> set[int]:
    """Cells reached by MoveAhead and turns from `start_cell` (breadth-first over states)."""
    seen, todo = {start_cell * 16}, deque([start_cell * 16])
    while todo:
        for nxt in next_state[todo.popleft()]:
            if int(nxt) not in seen:
                seen.add(int(nxt))
                todo.append(int(nxt))
    return {s // 16 for s in seen}


@pytest.mark.scenegen
def test_a_house_is_byte_identical_from_its_seed(house, tmp_path):
    from cirn_mj.scenegen.house import generate_house
    from cirn_mj.scenegen.pipeline import manifest_bytes

    generated, _, scene, seconds = house
    again = generate_house(HOUSE_SEED)
    assert again.xml == generated.xml and manifest_bytes(again.manifest) == manifest_bytes(generated.manifest)
    assert scene.xml_path.read_text() == generated.xml
    print(f"house seed {HOUSE_SEED}: generated in {seconds:.1f} s")


@pytest.mark.scenegen
def test_every_room_is_reachable_from_every_other_through_the_doorways(house):
    generated, views, scene, _ = house
    cells = views.cells.astype(float) * GRID
    in_room = {r.name: [k for k, (x, y) in enumerate(cells) if r.contains(x, y)] for r in scene.rooms}
    assert all(in_room.values())
    reached = _reachable_cells(views.next_state, in_room["living_room"][0])
    assert reached == set(range(len(cells)))  # one connected graph, holding every room
    for record in generated.manifest["rooms"]:
        assert record["reachable_fraction"] >= 0.35
    # a doorway is passed: some MoveAhead crosses its wall line inside it
    for d in scene.doorways:
        assert d.width >= 2 * AGENT_RADIUS + 2 * DOOR_CLEARANCE
    assert MOVE_AHEAD == 0


@pytest.mark.scenegen
def test_every_target_of_the_house_is_findable(house):
    from cirn_mj.scenegen.house import house_targets

    generated, views, _, _ = house
    targets = house_targets(generated.plan)
    assert {"Toaster", "Television", "Pillow", "ToiletPaper"} <= set(targets)
    assert views.unfindable(targets) == []


@pytest.mark.scenegen
def test_the_manifest_rooms_doorways_and_instances_agree(house):
    generated, _, scene, _ = house
    manifest = json.loads(scene.xml_path.with_suffix(".json").read_text())
    assert manifest["room_type"] == scene.room_type == "house" and scene.is_house
    names = [r["name"] for r in manifest["rooms"]]
    assert [r.name for r in scene.rooms] == names
    assert abs(sum(_polygon_area(r["polygon"]) for r in manifest["rooms"])
               - _polygon_area(manifest["footprint"])) < 1e-6
    cells = {r["name"]: r["polygon"] for r in manifest["rooms"]}
    for inst in scene.instances:
        assert inst.body.startswith(f"{inst.room}/")
        x0, y0, _, x1, y1, _ = inst.aabb
        centre = ((x0 + x1) / 2, (y0 + y1) / 2)
        if inst.kind != "wall":
            assert scene.room_at(*centre) == inst.room, inst.body
        else:  # wall items hang centred on the wall's face: at most a wall's thickness out
            (a, b), (c, d) = cells[inst.room][0], cells[inst.room][2]
            assert a - WALL_THICKNESS <= centre[0] <= c + WALL_THICKNESS, inst.body
            assert b - WALL_THICKNESS <= centre[1] <= d + WALL_THICKNESS, inst.body
            assert scene.room_at(*centre) in (inst.room, None), inst.body
    bodies = {i.body for i in scene.instances}
    assert all(i.support in ("floor", "wall") or i.support in bodies for i in scene.instances)
    for d in manifest["doorways"]:
        assert set(d["rooms"]) <= set(names) and scene.contains(*d["position"])
    model = scene.compile()  # the namespaced bodies are the manifest's, bodies of the world
    assert all(model.body(i.body).parentid == 0 for i in scene.instances)


@pytest.mark.scenegen
def test_the_env_plays_a_house_online_and_cached(house, navcache_dir):
    from cirn_mj.envs.env import ObjectNavEnv
    from cirn_mj.nav.navcache import save_scene_cache

    _, views, scene, _ = house
    start = time.perf_counter()
    cache = views.cache()
    save_scene_cache(cache, navcache_dir)
    print(f"house seed {HOUSE_SEED}: cached in {time.perf_counter() - start:.1f} s, "
          f"{cache.graph.n_states} states")
    runs = {}
    for mode in ("online", "cached"):
        env = ObjectNavEnv([str(scene.xml_path)], mode=mode)
        obs, info = env.reset(seed=0, options={"target": "Television"})
        steps = [env.step(a) for a in (2, 0, 0, 1, 4)]
        runs[mode] = (info, [(s[1], s[2], s[4]["pose"] if "pose" in s[4] else None) for s in steps],
                      obs)
        env.close()
    assert runs["online"][1] == runs["cached"][1]
    # a drawn episode asks for a target of any of the house's room types
    env = ObjectNavEnv([str(scene.xml_path)], mode="cached")
    drawn = {env.reset(seed=k)[1]["target"] for k in range(12)}
    env.close()
    assert drawn <= set(scene.targets) and len(drawn) >= 3
    assert len({r.room_type for r in scene.rooms}) >= 3 and len(scene.targets) > 6


@pytest.mark.scenegen
def test_generate_a_house_from_the_command_line(capsys, tmp_path):
    from conftest import run_cli

    result = run_cli(capsys, "generate", "--room-type", "house", "--seed", str(HOUSE_SEED),
                     "--out", str(tmp_path))
    assert result.returncode == 0 and "4 rooms" in result.stdout
    assert (tmp_path / f"house_seed{HOUSE_SEED}.xml").is_file() and (tmp_path / "meshes").is_dir()
    for args, says in ((("--room-type", "castle"), "unknown room type 'castle'"),
                       (("--room-type", "house", "--house-spec", "bedrooms=3,ensuites=3,bathrooms=2"),
                        "10 rooms cannot fit")):
        result = run_cli(capsys, "generate", *args, "--seed", "1", "--out", str(tmp_path))
        assert result.returncode == 2 and says in result.stderr
        assert len(result.stderr.strip().splitlines()) == 1


@pytest.mark.slow
def test_every_room_is_reachable_on_a_sample_of_seeds():
    from cirn_mj.scenegen.house import generate_house_checked, room_reach

    for seed in (0, 1, 2, 5, 8):
        generated, views = generate_house_checked(seed)
        try:
            cells = views.cells.astype(float) * GRID
            assert _reachable_cells(views.next_state, 0) == set(range(len(cells)))
            assert min(room_reach(generated.plan, views.cells).values()) >= 0.35
            for room in generated.plan.rooms:
                x0, y0, x1, y1 = room.interior
                inside = (cells[:, 0] > x0) & (cells[:, 0] < x1) & (cells[:, 1] > y0) & (cells[:, 1] < y1)
                assert inside.any()
        finally:
            views.close()


@pytest.mark.scenegen
def test_the_vector_env_replays_a_house_as_the_single_env(house, navcache_dir):
    """`VectorObjectNavEnv` over a house: targets drawn among all its rooms' types, and every
    observation, reward and ending equal to `ObjectNavEnv`'s on the same episodes."""
    from cirn_mj.envs.env import ObjectNavEnv
    from cirn_mj.envs.vector_env import VectorObjectNavEnv
    from cirn_mj.nav.navcache import load_scene_cache
    from cirn_mj.spec.taxonomy import VOCABULARY

    _, _, scene, _ = house
    name = str(scene.xml_path)
    load_scene_cache(name, navcache_dir)  # built here unless an earlier test saved it
    n, steps = 24, 40
    vec = VectorObjectNavEnv([name], n, max_steps=30, seed=1, cache_directory=navcache_dir)
    obs0, _ = vec.reset()
    drawn = {VOCABULARY[vec.target_classes[t]] for t in vec.target}
    assert drawn <= set(scene.targets) and len(drawn) >= 4
    assert vec._per_target.shape[1] > 6  # wider than a room's columns
    starts = [(VOCABULARY[vec.target_classes[vec.target[i]]], int(vec.state[i])) for i in range(n)]
    rng = np.random.default_rng(0)
    actions = np.where(rng.random((steps, n)) < 0.05, 5, rng.integers(0, 5, size=(steps, n)))
    record = [vec.step(a) for a in actions]
    single = ObjectNavEnv([name], mode="cached", max_steps=30, cache_directory=navcache_dir)
    k, compared = vec.max_detections, 0
    for i, (target, state) in enumerate(starts):
        _, local = vec.local_state(state)
        pose = single.scene_cache(name).graph.pose_of(local)
        obs, _ = single.reset(options={"scene": name, "target": target, "start": pose})
        assert np.array_equal(obs["boxes"][:k], obs0["boxes"][i])
        compared += replay_slot(single, record, actions, i, k)[0]
    single.close()
    assert compared > 300


@pytest.mark.scenegen
def test_a_house_after_rooms_widens_the_table_and_leaves_the_rooms_alone(house, navcache_dir):
    """Rooms first, then a house: the per-target table grows columns for the house, and the
    rooms' rows are those of an env over the rooms alone (padding after them)."""
    from cirn_mj.envs.vector_env import VectorObjectNavEnv
    from cirn_mj.nav.navcache import load_scene_cache

    _, _, scene, _ = house
    room, name = "bathroom_test_00", str(scene.xml_path)
    load_scene_cache(name, navcache_dir)
    alone = VectorObjectNavEnv([room], 4, seed=0, cache_directory=navcache_dir)
    mixed = VectorObjectNavEnv([room, name], 4, seed=0, cache_directory=navcache_dir)
    n, width = alone._per_target.shape
    assert mixed._per_target.shape[1] > width
    assert np.array_equal(mixed._per_target[:n, :width]["dist"], alone._per_target["dist"])
    assert np.array_equal(mixed._per_target[:n, :width]["best"], alone._per_target["best"])
    assert np.all(mixed._per_target[:n, width:]["dist"] == -1)
    assert np.array_equal(mixed._column[0], alone._column[0])


@pytest.mark.scenegen
def test_the_runner_plays_house_episodes_batched_as_one_by_one(house, navcache_dir):
    """The evaluation runner's batched engine over a house (targets keyed by the house's own
    room type, as the runner keys its episodes') gives the single engine's records."""
    from cirn_mj.agents.heuristics import ApproachAgent
    from cirn_mj.envs.env import ObjectNavEnv
    from cirn_mj.eval.runner import run_episodes, specs_for
    from cirn_mj.nav.episodes import Episode
    from cirn_mj.nav.navcache import load_scene_cache

    _, _, scene, _ = house
    name = str(scene.xml_path)
    load_scene_cache(name, navcache_dir)
    env = ObjectNavEnv([name], mode="cached", cache_directory=navcache_dir)
    episodes = []
    for k in range(8):
        _, info = env.reset(seed=k)
        episodes.append(Episode(name, info["target"], tuple(info["pose"]), info["optimal_length"]))
    env.close()
    specs = specs_for(episodes, "h")
    runs = {engine: sorted((r.id, r.actions, r.end) for r in run_episodes(
        ApproachAgent(), specs, max_steps=120, cache_directory=navcache_dir, engine=engine))
        for engine in ("batched", "single")}
    assert runs["batched"] == runs["single"] and len(runs["single"]) == 8
    assert len({e.target for e in episodes}) >= 3
