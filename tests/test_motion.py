"""Motion models (`cirn_mj.robustness.motion`): grid is today's task, noisy follows LoCoBot's noise and
stops at contact, physics moves a MuJoCo base that stops at its bumper and pushes light
objects; both are reproducible, and the replanning oracle still succeeds under them."""

from __future__ import annotations

import math

import numpy as np
import pytest

from cirn_mj.envs.env import ObjectNavEnv
from cirn_mj.core.errors import CirnError
from cirn_mj.robustness.motion import LOCOBOT_LINEAR, LOCOBOT_ROTATIONAL, STOP_TOLERANCE, NoisyMover, load_motion
from cirn_mj.robustness.physics import CONTACT_MARGIN, PhysicsMover
from cirn_mj.nav.navgraph import CollisionChecker
from cirn_mj.spec.rules import LOOK_DOWN, LOOK_UP, MOVE_AHEAD, ROTATE_LEFT, ROTATE_RIGHT
from cirn_mj.render.sim import Pose

from conftest import SCENES, run_cli, states_facing

KITCHEN = SCENES["kitchen"]  # holds a garbage can standing on the floor: pushable


@pytest.fixture(scope="module")
def kitchen(scene_cache):
    return scene_cache(KITCHEN)


@pytest.mark.parametrize("spec, message", [
    ("wobbly", "unknown motion model 'wobbly'; allowed: grid, noisy, physics"),
    ("noisy:-1", "noise multiplier '-1' in 'noisy:-1' must be a number >= 0"),
    ("noisy:x", "noise multiplier 'x' in 'noisy:x' must be a number >= 0"),
    ("physics:2", "only noisy takes a value"),
])
def test_bad_motion_specs_get_one_sentence(spec, message):
    with pytest.raises(CirnError, match=message.replace("(", r"\(").replace(")", r"\)")):
        load_motion(spec)


def test_continuous_motion_needs_online_mode_and_the_cli_says_so(capsys):
    with pytest.raises(CirnError, match="runs in online mode only"):
        ObjectNavEnv(scenes=[KITCHEN], mode="cached", motion="physics")
    result = run_cli(capsys, "eval", "--suite", "zs-18-4", "--agent", "random", "--motion", "physics",
                     "--mode", "cached", "--out", "/tmp/never-written")
    assert result.returncode == 2 and "runs in online mode only" in result.stderr
    result = run_cli(capsys, "eval", "--suite", "zs-18-4", "--agent", "random", "--motion", "wobbly")
    assert result.returncode == 2 and "unknown motion model 'wobbly'" in result.stderr


def test_truncated_gaussians_have_locobots_moments_and_bounds():
    rng = np.random.default_rng(0)
    draws = np.array([LOCOBOT_LINEAR.translation.sample(rng) for _ in range(4000)])
    sd = np.sqrt(LOCOBOT_LINEAR.translation.variance)
    mean = np.array(LOCOBOT_LINEAR.translation.mean)
    # A normal cut at 3 sd keeps its mean and 98.7% of its sd.
    assert np.all(np.abs(draws.mean(axis=0) - mean) < 4 * sd / np.sqrt(len(draws)))
    assert np.allclose(draws.std(axis=0), 0.9866 * sd, rtol=0.05)
    assert np.all(np.abs(draws - mean) <= 3 * sd + 1e-12)
    low = LOCOBOT_ROTATIONAL.rotation.sample
    turns = np.array([low(rng, (-0.95 * math.radians(45),))[0] for _ in range(2000)])
    assert turns.min() >= -0.95 * math.radians(45)


def _free_pose(graph, checker, clearance=0.6):
    """A grid pose with nothing within `clearance` around it."""
    for cell in range(graph.n_cells):
        x, y, _, _ = graph.pose_of(cell * 16)
        ring = [(x + clearance * math.cos(a), y + clearance * math.sin(a)) for a in np.linspace(0, 2 * math.pi, 16)]
        if not any(checker.touches(*p) for p in ring):
            return Pose(x, y, 0.0, 0.0)
    raise AssertionError("no open spot")


def test_noisy_moves_follow_locobots_noise_in_open_space(kitchen):
    mover = NoisyMover(kitchen.scene)
    start = _free_pose(kitchen.graph, mover.checker)
    along, across = [], []
    for seed in range(400):
        mover.reset(start, seed)
        end = mover.step(MOVE_AHEAD, 1)
        along.append(end.x - start.x)  # heading 0: along +x, the right is -y
        across.append(start.y - end.y)
    sd = np.sqrt(LOCOBOT_LINEAR.translation.variance)
    assert abs(np.mean(along) - (0.25 + 0.014)) < 4 * sd[0] / 20
    assert abs(np.mean(across) - 0.009) < 4 * sd[1] / 20
    mover.reset(start, 7)
    turned = mover.step(ROTATE_LEFT, 1)
    assert 45 - 3 * 6.3 < turned.heading_deg < 45 + 4 * 6.3 + 2  # 45 degrees, LoCoBot's spread
    assert mover.step(LOOK_DOWN, 2).horizon_deg == 30 and mover.step(LOOK_DOWN, 3).horizon_deg == 30
    assert mover.step(LOOK_UP, 4).horizon_deg == 0


def test_noisy_motion_is_a_function_of_the_episode_seed(kitchen):
    def poses(seed):
        env = ObjectNavEnv(scenes=[KITCHEN], mode="online", motion="noisy")
        env.reset(seed=3, options={"episode_seed": seed})
        out = [env.step(a)[4]["pose"] for a in [0, 0, 1, 0, 2, 0, 0]]
        env.close()
        return out

    assert poses(11) == poses(11)
    assert poses(11) != poses(12)


def test_noisy_moves_never_enter_and_never_slide_along_an_obstacle(kitchen):
    checker = CollisionChecker(kitchen.scene)
    # Without noise a move toward a wall at 45 degrees must stop on its own line, touching.
    exact = NoisyMover(kitchen.scene, multiplier=0.0)
    graph = kitchen.graph
    blocked = [s for s in range(0, graph.n_states, 2)
               if graph.next_state[s, MOVE_AHEAD] == s and (s // 2) % 2 == 1][:25]  # odd headings
    assert blocked
    for state in blocked:
        pose = Pose(*graph.pose_of(state))
        exact.reset(pose, 0)
        end = exact.step(MOVE_AHEAD, 1)
        h = math.radians(pose.heading_deg)
        dx, dy = end.x - pose.x, end.y - pose.y
        assert abs(-dx * math.sin(h) + dy * math.cos(h)) < 1e-9  # no sideways motion at all
        assert dx * math.cos(h) + dy * math.sin(h) < 0.25 * math.sqrt(2)  # short of a full diagonal
        assert not checker.touches(end.x, end.y)
        ahead = (end.x + 2 * STOP_TOLERANCE * math.cos(h), end.y + 2 * STOP_TOLERANCE * math.sin(h))
        assert checker.touches(*ahead)  # it stopped at contact
    # With noise, a long random walk never ends a move inside anything.
    noisy = NoisyMover(kitchen.scene, multiplier=2.0)
    noisy.reset(Pose(*graph.pose_of(0)), 5)
    rng = np.random.default_rng(1)
    for step in range(1, 301):
        pose = noisy.step(int(rng.choice([MOVE_AHEAD] * 3 + [ROTATE_LEFT, ROTATE_RIGHT])), step)
        assert not checker.touches(pose.x, pose.y)


def test_physics_base_moves_a_step_turns_and_stops_at_its_bumper(kitchen):
    mover = PhysicsMover(kitchen.scene, 64)
    try:
        start = _free_pose(kitchen.graph, CollisionChecker(kitchen.scene))
        mover.reset(start, 0)
        moved = mover.step(MOVE_AHEAD, 1)
        assert abs(moved.x - start.x - 0.25) < 0.02 and abs(moved.y - start.y) < 0.005
        turned = mover.step(ROTATE_LEFT, 2)
        assert abs(turned.heading_deg - 45) < 2
        assert abs(mover.step(LOOK_DOWN, 3).horizon_deg - 30) < 0.5
        # Drive into walls from many blocked grid states: never inside, never sliding on.
        graph = kitchen.graph
        blocked = [s for s in range(0, graph.n_states, 2) if graph.next_state[s, MOVE_AHEAD] == s][::7][:20]
        bumps = 0
        for state in blocked:
            pose = Pose(*graph.pose_of(state))
            mover.reset(pose, 0)
            for k in range(3):
                after = mover.step(MOVE_AHEAD, k + 1)
                assert mover.penetration() < 0.002
                if mover.bumped:  # it stopped within a few centimetres of the trip, no sliding on
                    assert math.dist(mover.bumped_at, (after.x, after.y)) < 0.03
                    bumps += 1
        assert bumps >= len(blocked) // 2  # (others push the can, or were blocked only on the grid)
    finally:
        mover.close()


def test_physics_pushes_a_garbage_can_and_the_views_show_it_moved(kitchen):
    graph, scene = kitchen.graph, kitchen.scene
    can = next(i for i in scene.instances if i.body == "GarbageCan_0")
    index = scene.instances.index(can)
    centre = 0.5 * (can.lo + can.hi)
    mover = PhysicsMover(scene, 128)
    try:
        # The can stands by a wall, and the bumper refuses to press it into one: approaches
        # with the can in the base's way, 0.35-0.9 m ahead, nearest first, until one pushes it.
        candidates = states_facing(graph, centre)
        assert candidates
        pushed = False
        for s in candidates[:12]:
            mover.reset(Pose(*graph.pose_of(s)), 0)
            look = Pose(*graph.pose_of(s))
            before = mover.renderer.detect(look)
            start = mover.object_poses()["GarbageCan_0"][:2]
            for k in range(4):
                mover.step(MOVE_AHEAD, k + 1)
            where = mover.object_poses()["GarbageCan_0"]
            if math.dist(where[:2], start) > 0.03:
                pushed = True
                after = mover.renderer.detect(look)  # the same camera pose, the can elsewhere
                b = before.boxes[list(before.instance).index(index)] if index in before.instance else None
                a = after.boxes[list(after.instance).index(index)] if index in after.instance else None
                assert b is None or a is None or not np.array_equal(a, b)
                assert not np.allclose(mover.renderer.instance_aabbs[index], can.aabb)
                break
        assert pushed, "no approach pushed the garbage can"
    finally:
        mover.close()
    # Through the runner, the record keeps the can's track, which the viewer draws from.
    from cirn_mj.nav.episodes import Episode
    from cirn_mj.eval.runner import run_episodes, specs_for

    class Pusher:
        def reset(self, task):
            pass

        def act(self, observation):
            return MOVE_AHEAD

    target = next(i.cls for i in scene.instances if i.cls in ("Apple", "Toaster", "Microwave", "Fridge"))
    episode = Episode(KITCHEN, target, graph.pose_of(s), 2)
    record = run_episodes(Pusher(), specs_for([episode], "push"), mode="online", motion="physics",
                          max_steps=6)[0]
    track = record.objects["GarbageCan_0"]
    assert len(track) > 1 and track[0][0] == 0 and math.dist(track[-1][1:3], track[0][1:3]) > 0.03
    from cirn_mj.eval.records import EpisodeRecord

    assert EpisodeRecord.from_json(record.to_json()).objects == record.objects


@pytest.mark.parametrize("motion", ["noisy", "physics"])
def test_the_replanning_oracle_succeeds_in_most_episodes(motion, kitchen):
    from cirn_mj.agents import make_agent
    from cirn_mj.nav.episodes import sample_episodes
    from cirn_mj.eval.runner import run_episodes, specs_for

    episodes = sample_episodes([KITCHEN], 12, seed=4)
    records = run_episodes(make_agent("oracle"), specs_for(episodes, "t"), mode="online", motion=motion)
    assert sum(r.success for r in records) >= 9
    for r in records:
        assert r.poses is not None and len(r.poses) == len(r.states)
        assert r.path_m > 0 or r.geodesic_m == 0  # (turning on the spot walks nowhere)
        assert r.geodesic_m is not None


def test_grid_motion_gives_todays_records_from_either_engine(kitchen):
    from cirn_mj.agents import make_agent
    from cirn_mj.nav.episodes import sample_episodes
    from cirn_mj.eval.runner import run_episodes, specs_for

    specs = specs_for(sample_episodes([KITCHEN], 16, seed=2), "t")
    batched = {r.id: r.to_json() for r in run_episodes(make_agent("approach"), specs, engine="batched")}
    single = {r.id: r.to_json() for r in run_episodes(make_agent("approach"), specs, engine="single",
                                                       motion="grid")}
    assert batched == single
    for row in single.values():
        assert "poses" not in row  # grid records carry no poses
        graph = kitchen.graph
        assert row["path_m"] == pytest.approx(graph.path_metres(row["states"]), abs=1e-4)


# --- physics: what the module docstring promises (issue 31) ----------------------------------
def test_every_pushable_class_stands_on_a_floor_and_the_viewer_asks_motion():
    import json

    from cirn_mj.robustness import physics
    from cirn_mj.core.paths import scenes_dir
    from cirn_mj.world.scene import load_scene
    from cirn_mj.viewer.room import pushable_bodies

    on_floor = set()
    for path in sorted(scenes_dir().glob("*_t*_*.json")):
        manifest = json.loads(path.read_text())
        on_floor |= {i["class"] for i in manifest["instances"] if i["support"] == "floor"}
    assert set(physics.PUSHABLE) <= on_floor, set(physics.PUSHABLE) - on_floor
    scene = load_scene(KITCHEN)
    assert pushable_bodies(scene) == physics.physics_spec(scene)[1] == ("GarbageCan_0",)
    # One rule: the viewer's answer follows physics'.
    with pytest.MonkeyPatch.context() as mp:
        mp.setattr(physics, "is_pushable", lambda instance: False)
        assert pushable_bodies(scene) == ()


@pytest.mark.parametrize("contacts, trips", [
    ([(0, -1, 1.0, 0.029)], True),  # a wall straight ahead, 2.9 cm away
    ([(0, -1, 1.0, 0.031)], False),  # beyond the look-ahead
    ([(0, -1, 0.5, 0.014)], True),  # 60 degrees off: 2.8 cm of travel to it
    ([(0, -1, 0.5, 0.016)], False),
    ([(0, -1, 0.1, 0.002)], True),  # grazing, 84 degrees off: it trips just before the touch
    ([(0, -1, 0.0, 0.0005)], False),  # running parallel to a wall it does not touch
    ([(-1, 0, 1.0, 0.01)], False),  # normal from the wall to the base: the wall is behind it
    ([(0, 1, 0.9, 0.02), (1, -1, 0.9, 0.01)], True),  # it pushes a can that would reach a wall
    ([(0, 1, -0.5, 0.02), (1, -1, 0.9, 0.0)], False),  # a can it moves away from, by a wall
    ([(0, 1, 0.9, 0.0), (1, 2, 0.8, 0.0), (-1, 2, -0.7, 0.02)], True),  # can pushes hamper into wall
    ([(0, 1, 0.9, 0.0), (1, -2, 1.0, -0.001)], False),  # the floor is no obstacle
])
def test_the_bumper_rule(contacts, trips):
    from cirn_mj.robustness.physics import bumper_trips

    assert bumper_trips(contacts) is trips


def _one_wall(mover):
    """Make the mover's room one wall (the longest piece of the shell): every other geom but
    the floor stops colliding. Returns the wall's id, its inner face's inward normal and a
    point of that face, and the unit vector along it."""
    from cirn_mj.robustness.physics import geom_boxes

    m, d = mover.model, mover.data
    walls = [g for g in range(m.ngeom) if m.geom(g).name.startswith("shell_wall")]
    boxes = geom_boxes(m, d, walls)
    wall = walls[int(np.argmax(np.max(boxes[:, 3:5] - boxes[:, :2], axis=1)))]
    box = boxes[walls.index(wall)]
    for g in range(m.ngeom):
        if g not in (wall, mover._agent_geom, m.geom("shell_floor").id):
            m.geom_contype[g] = m.geom_conaffinity[g] = 0
    axis = int(np.argmin(box[3:5] - box[:2]))  # the wall's thin axis
    centre = 0.5 * (box[:3] + box[3:])
    inward = np.zeros(2)
    inward[axis] = 1.0 if centre[axis] < np.mean(mover.renderer.scene.bounds[axis::2]) else -1.0
    face = centre[:2] + inward * 0.5 * (box[3 + axis] - box[axis])
    along = np.array([inward[1], -inward[0]])
    return wall, inward, face, along, 0.5 * (box[4 - axis] - box[1 - axis])


@pytest.mark.parametrize("angle", [30, 60, 80, 85, 88, 89.5])
def test_the_base_never_slides_along_a_wall(kitchen, angle):
    """Driven at a wall `angle` degrees off its normal, the base follows exactly the path it
    takes with no wall there until the bumper trips, touches the wall never, and then stays."""
    paths = {}
    for with_wall in (True, False):
        mover = PhysicsMover(kitchen.scene, 16)
        try:
            wall, inward, face, along, half = _one_wall(mover)
            if not with_wall:
                mover.model.geom_contype[wall] = mover.model.geom_conaffinity[wall] = 0
            heading = -inward * math.cos(math.radians(angle)) + along * math.sin(math.radians(angle))
            start = face + inward * (0.2 + 0.05) - along * (half - 0.3)  # 5 cm off, near one end
            touched = []
            mover.monitor = lambda mv: touched.extend(
                d for g1, g2, d in zip(mv.data.contact.geom1[:mv.data.ncon], mv.data.contact.geom2[:mv.data.ncon],
                                       mv.data.contact.dist[:mv.data.ncon]) if wall in (g1, g2) and d < 0)
            mover.reset(Pose(*start, math.degrees(math.atan2(heading[1], heading[0])), 0.0), 0)
            path, bumped = [], None
            for k in range(8):
                pose = mover.step(MOVE_AHEAD, k + 1)
                path.append((pose.x, pose.y))
                if mover.bumped and bumped is None:
                    bumped = k
            assert not touched
            paths[with_wall] = (np.array(path), bumped)
        finally:
            mover.close()
    (near, bumped), (free, never) = paths[True], paths[False]
    assert never is None
    # How close the path with no wall comes to the wall's face (the base's edge to it).
    closest = float(np.min((free - face) @ inward)) - 0.2
    if bumped is None:  # it ran past: the wall changed nothing
        assert closest > 0 and np.array_equal(near, free)
    else:
        assert np.array_equal(near[:bumped], free[:bumped])  # no force from the wall before the trip
        assert np.abs(near[bumped:] - near[bumped]).max() < 0.02  # then it stays where it stopped
    if closest < 0:  # the path with no wall goes through it: the bumper must have tripped
        assert bumped is not None
    if closest > CONTACT_MARGIN:
        assert bumped is None


def test_a_pushed_can_is_not_pressed_into_the_wall(kitchen):
    """Pushing the garbage can straight at the wall it stands by trips the bumper: the can
    stays about where it stood, never in the wall, and the base stops short of it."""
    graph, scene = kitchen.graph, kitchen.scene
    can = next(i for i in scene.instances if i.body == "GarbageCan_0")
    centre = 0.5 * (can.lo + can.hi)[:2]
    mover = PhysicsMover(scene, 16)
    try:
        from cirn_mj.robustness.physics import FIXED

        overlap = []
        can_owner = 1 + mover.pushed_objects.index("GarbageCan_0")

        def watch(mv):
            n = mv.data.ncon
            owner = mv.geom_owner[mv.data.contact.geom[:n]]
            for (a, b), dist in zip(owner, mv.data.contact.dist[:n]):
                if {a, b} == {can_owner, FIXED}:
                    overlap.append(-dist)

        mover.monitor = watch
        # Grid poses facing the nearest wall (heading along its inward normal, reversed) with
        # the can straight ahead.
        wall_gap = [centre[0] - scene.bounds[0], scene.bounds[2] - centre[0],
                    centre[1] - scene.bounds[1], scene.bounds[3] - centre[1]]
        heading = (180.0, 0.0, 270.0, 90.0)[int(np.argmin(wall_gap))]
        ux, uy = math.cos(math.radians(heading)), math.sin(math.radians(heading))

        def across(s):
            x, y = graph.pose_of(s)[:2]
            return abs(ux * (centre[1] - y) - uy * (centre[0] - x))

        starts = [s for s in range(0, graph.n_states, 2) if graph.pose_of(s)[2] == heading
                  and 0.3 < math.dist(graph.pose_of(s)[:2], centre) < 0.8 and across(s) < 0.2]
        assert starts
        for s in starts:
            mover.reset(Pose(*graph.pose_of(s)), 0)
            before = mover.object_poses()["GarbageCan_0"][:2]
            bumps = sum(mover.step(MOVE_AHEAD, k + 1) is not None and mover.bumped for k in range(5))
            assert bumps >= 1
            assert math.dist(mover.object_poses()["GarbageCan_0"][:2], before) < 0.03
        assert max(overlap, default=0.0) < 0.002
    finally:
        mover.close()


def test_noisy_never_moves_backward_at_any_multiplier(kitchen):
    m, length = 5.0, 0.25
    # The bound on the error before the multiplier, as it was, let a strong noise go backward.
    gaussian = LOCOBOT_LINEAR.translation
    old = [length + m * gaussian.sample(np.random.default_rng(k), (-0.95 * length, None))[0] for k in range(300)]
    assert min(old) < 0
    mover = NoisyMover(kitchen.scene, multiplier=m)
    start = _free_pose(kitchen.graph, mover.checker)
    forward = []
    for seed in range(300):
        mover.reset(start, seed)
        end = mover.step(MOVE_AHEAD, 1)
        forward.append(end.x - start.x)  # heading 0
    assert min(forward) >= 0  # (a sweep may stop it short, never behind where it stood)
    assert np.std(forward) > 0.1  # the noise is five times LoCoBot's
    # Up to M = 1.08 the bound never binds: the draws are LoCoBot's truncated normals as drawn.
    for m in (0.5, 1.0, 1.08):
        a = [gaussian.sample(np.random.default_rng(k), (-0.95 * length / m, None)) for k in range(200)]
        b = [gaussian.sample(np.random.default_rng(k)) for k in range(200)]
        assert np.array_equal(a, b)


def test_physics_runs_repeat_and_a_monitor_changes_nothing(scene_cache):
    """The same start and actions give the same run: after other episodes on the same mover,
    on a fresh mover, whatever the seed, and with a monitor watching every step (which makes
    the turns and looks run step by step)."""
    cache = scene_cache(SCENES["bedroom"])  # a laundry hamper to push
    graph = cache.graph
    rng = np.random.default_rng(5)
    start = Pose(*graph.pose_of(int(rng.integers(graph.n_states))))
    actions = rng.choice([MOVE_AHEAD] * 3 + [ROTATE_LEFT, ROTATE_RIGHT, LOOK_DOWN, LOOK_UP], size=40)

    def run(mover, seed=0):
        mover.reset(start, seed)
        return np.array([np.concatenate([[mover.step(int(a), k + 1).x], mover.data.qpos])
                         for k, a in enumerate(actions)])

    mover, fresh = PhysicsMover(cache.scene, 16), PhysicsMover(cache.scene, 16)
    try:
        first = run(mover)
        mover.reset(Pose(*graph.pose_of(0)), 0)
        for k in range(10):
            mover.step(MOVE_AHEAD, k + 1)
        assert np.array_equal(run(mover, seed=99), first)
        steps = []
        fresh.monitor = lambda m: steps.append(m.data.time)
        assert np.array_equal(run(fresh), first)
        assert len(steps) == 30 * len(actions)
    finally:
        mover.close()
        fresh.close()
