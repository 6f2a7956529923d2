"""The viewer under a noisy perception model and under continuous motion: what it shows of each
step is what the agent observed (the env's own observation, noise included), at the pose the
record says, with the objects a physics run's agent pushed where they were then; and the room
as the browser gets it (a few merged meshes, the pushable objects apart so that they move)."""

from __future__ import annotations

import math
from dataclasses import replace

import numpy as np
import pytest

from cirn_mj.agents import make_agent
from cirn_mj.agents.states import cirn_state, similarity_table, stack_observations
from cirn_mj.envs.env import ObjectNavEnv, pack_detections
from cirn_mj.nav.episodes import Episode
from cirn_mj.core.errors import CirnError
from cirn_mj.eval.runner import run_episodes, specs_for
from cirn_mj.spec.rules import MOVE_AHEAD
from cirn_mj.render.sim import Pose, SceneRenderer
from cirn_mj.tasks import load_suite
from cirn_mj.viewer import panel
from cirn_mj.viewer.bench import random_walk
from cirn_mj.viewer.frames import FALSE_POSITIVE_COLOUR, FrameRenderer
from cirn_mj.viewer.observed import (FALSE_POSITIVE, episode_seed, object_poses_at, record_objects,
                                     record_poses)
from cirn_mj.viewer.room import OBJECTS, body_meshes, pushable_bodies, room_meshes, room_model
from cirn_mj.viewer.topdown import RoomMap

from conftest import SCENES, states_facing, write_small_suite

SCENE_LIST = sorted(SCENES.values())
NOISY = "noisy:5"
STEPS = 40  # actions per episode: enough for misses, flicker and false positives at severity 5


@pytest.fixture(scope="module")
def suite(tmp_path_factory, scene_cache):
    for name in SCENE_LIST:
        scene_cache(name)
    path = write_small_suite(tmp_path_factory.mktemp("observed_suite"), "viewer-noisy", per_group=4, seed=11)
    return load_suite(str(path))


@pytest.fixture(scope="module")
def noisy_records(suite):
    """A noisy run's records, labelled with their run as `load_records` labels them."""
    specs = specs_for(suite.episodes("test_class")[:3], "test_class", suite.seed)
    records = run_episodes(make_agent("random", seed=3), specs, max_steps=STEPS, perception=NOISY)
    by_id = {s.id: s for s in specs}
    return [(replace(replace(r, suite=suite.name, agent="random"), perception=NOISY), by_id[r.id])
            for r in sorted(records, key=lambda r: r.id)]


@pytest.fixture(scope="module")
def renderer(suite):
    r = FrameRenderer(suite_seeds={suite.name: suite.seed})
    yield r
    r.close()


def detections_of(obs):
    n = obs["count"]
    return [np.asarray(obs[k][:n]) for k in ("instance", "class_id", "boxes", "pixels", "distance")]


def frame_detections(d):
    return [d.instance, d.class_id, d.boxes, d.pixels, d.distance]


def test_episode_seeds_are_the_runners():
    specs = specs_for([None] * 1201, "test_class", 1234)
    for i in (0, 1, 57, 1200):
        assert episode_seed(specs[i].id, 1234) == specs[i].seed
    with pytest.raises(CirnError, match="not of the form"):
        episode_seed("bench", 0)


def test_noisy_frames_are_what_the_agent_observed(noisy_records, renderer, suite):
    """Replaying each record in the env under the same perception and episode seed: every
    step's observed detections and CIRN state equal the env's observation, the ground truth
    the cached one; misses and false positives are marked."""
    table = similarity_table()
    missed = spurious = 0
    for record, spec in noisy_records:
        seed = episode_seed(record.id, suite.seed)
        assert seed == spec.seed
        options = {"scene": record.scene, "target": record.target, "start": list(record.start),
                   "max_steps": STEPS, "episode_seed": seed}
        noisy = ObjectNavEnv(scenes=[record.scene], mode="cached", perception=NOISY)
        truth = ObjectNavEnv(scenes=[record.scene], mode="cached")
        obs, _ = noisy.reset(options=options)
        gt, _ = truth.reset(options=options)
        for step in range(record.steps + 1):
            frame = renderer.frame(record, step)
            assert frame.perception == NOISY
            for a, b in zip(frame_detections(frame.observed), detections_of(obs)):
                np.testing.assert_array_equal(a, b)
            for a, b in zip(frame_detections(frame.truth), detections_of(gt)):
                np.testing.assert_array_equal(a, b)
            state, _ = frame.cirn_state
            np.testing.assert_array_equal(state, cirn_state(stack_observations([obs]), table)[0])
            seen = set(obs["instance"][: obs["count"]].tolist())
            assert set(frame.missed.instance.tolist()) == set(gt["instance"][: gt["count"]].tolist()) - seen
            assert frame.false_positive.tolist() == [i == FALSE_POSITIVE for i in frame.observed.instance]
            missed += len(frame.missed)
            spurious += int(frame.false_positive.sum())
            if frame.false_positive.any():
                image = frame.annotated()
                assert (image == FALSE_POSITIVE_COLOUR).all(axis=2).any(), "false positives in cyan"
                text = panel.step_markdown(record, frame)
                assert "missed (dashed)" in text and "false positive" in text
            if step < len(record.actions):
                obs, *_ = noisy.step(record.actions[step])
                gt, *_ = truth.step(record.actions[step])
        noisy.close()
        truth.close()
    assert missed > 0 and spurious > 0, "severity 5 misses objects and invents some"
    assert f"perception `{NOISY}`" in panel.episode_markdown(noisy_records[0][0])


def test_a_ground_truth_run_draws_no_noise_marks(noisy_records, renderer):
    record = replace(noisy_records[0][0], perception="gt")
    frame = renderer.frame(record, 0)
    assert frame.observed is frame.truth and len(frame.missed) == 0 and not frame.false_positive.any()
    assert "observed through" not in panel.step_markdown(record, frame)


def test_a_suite_that_cannot_be_found_is_one_sentence(noisy_records):
    record = replace(noisy_records[0][0], suite="no-such-suite")
    r = FrameRenderer()
    try:
        with pytest.raises(CirnError, match="no-such-suite"):
            r.frame(record, 0)
    finally:
        r.close()


def test_continuous_poses_drive_the_frames_and_the_paths(scene_cache, renderer):
    """A record with `poses` (grid poses shifted by 5 cm): its frames are rendered and
    detected at those poses, and both the top-down map's and the 3D view's paths follow them."""
    grid = random_walk("bathroom_test_00", 6, seed=2)
    cache = scene_cache(grid.scene)
    shifted = tuple((x + 0.05, y + 0.05, h, v) for x, y, h, v in
                    (cache.graph.pose_of(s) for s in grid.states))
    record = replace(replace(grid, id="bench-0001"), poses=shifted)
    poses = renderer.poses(record)
    assert poses == [Pose(*p) for p in shifted] == record_poses(record)
    online = SceneRenderer(cache.scene)
    try:
        for step in (0, record.steps):
            frame = renderer.frame(record, step)
            assert frame.pose == Pose(*shifted[step])
            np.testing.assert_array_equal(frame.rgb, online.render_rgb(frame.pose))
            det = online.detect(frame.pose)
            obs = pack_detections(det.instance, det.boxes, det.pixels, det.distance.astype(np.float32),
                                  cache.graph.instance_class)
            for a, b in zip(frame_detections(frame.truth), detections_of(obs)):
                np.testing.assert_array_equal(a, b)
        grid_frame = renderer.frame(grid, 0)
        assert not np.array_equal(grid_frame.rgb, renderer.frame(record, 0).rgb), "5 cm shows"
    finally:
        online.close()
    room = RoomMap(cache.scene, record.target)
    k = record.steps
    np.testing.assert_array_equal(room.draw(poses, k), room.draw([Pose(*p) for p in shifted], k))
    assert not np.array_equal(room.draw(poses, k), room.draw(renderer.poses(grid), k))

    from cirn_mj.viewer.server import loopback_viewer

    with loopback_viewer([record]) as (viewer, _):
        viewer.open(record)
        line = viewer.server.scene.get_handle_by_name("/episode/path/line")
        np.testing.assert_allclose(line.points[:, 0, :2], [p[:2] for p in shifted[:-1]], atol=1e-6)
        np.testing.assert_allclose(line.points[:, 1, :2], [p[:2] for p in shifted[1:]], atol=1e-6)
        viewer.g_slider.value = k
        assert viewer.step == k and f"x {shifted[k][0]:.2f} y {shifted[k][1]:.2f}" in viewer.g_step.content
        assert "continuous motion" in viewer.g_episode.content
    with pytest.raises(CirnError, match="poses for"):
        record_poses(replace(grid, poses=shifted[:-1]))


def test_the_room_goes_to_the_browser_as_a_few_merged_meshes(scene_cache):
    from mjviser.conversions import merge_geoms

    scene = scene_cache("bathroom_test_00").scene
    model = room_model(scene)
    meshes = room_meshes(model)
    assert set(meshes) == {"opaque", "alpha_89"}, "opaque geoms in one, the glass apart"
    shown = [g for g in range(model.ngeom) if model.geom_rgba[g, 3] > 0]
    assert sum(len(m.faces) for m in meshes.values()) == sum(len(merge_geoms(model, [g]).faces) for g in shown)
    lo, hi = meshes["opaque"].bounds
    x0, y0, x1, y1 = scene.bounds
    assert lo[0] < x0 + 0.2 and lo[1] < y0 + 0.2 and hi[0] > x1 - 0.2 and hi[1] > y1 - 0.2, "world coordinates"


def test_records_carry_their_runs_perception_and_motion(tmp_path):
    """`load_records` labels each record with the perception and motion of its run.json, so the
    viewer shows a noisy run as its agent saw it."""
    import json

    from cirn_mj.eval.records import load_records

    folder = tmp_path / "zs-18-4" / "random"
    folder.mkdir(parents=True)
    row = {"id": "test_class-0001", "scene": SCENE_LIST[0], "room_type": "bathroom", "target": "Towel",
           "start": [0.5, 0.5, 0, 0], "L": 3, "actions": [1], "states": [0, 2], "success": False,
           "P": 1, "spl": 0.0, "end": "max_steps", "poses": [[0.5, 0.5, 0, 0], [0.51, 0.5, 44.0, 0]]}
    (folder / "episodes.jsonl").write_text(json.dumps(row) + "\n")
    (folder / "run.json").write_text(json.dumps({"suite": "zs-18-4", "agent": "random",
                                                 "perception": "noisy:2", "motion": "noisy"}))
    record = load_records(tmp_path)[0]
    assert (record.perception, record.motion) == ("noisy:2", "noisy")
    assert record.poses[1] == (0.51, 0.5, 44.0, 0.0)
    assert "perception" not in record.to_json() and record.to_json()["poses"][1] == [0.51, 0.5, 44.0, 0.0]


# --- physics motion: the objects the agent pushed ------------------------------------------------
KITCHEN = SCENES["kitchen"]  # its garbage can stands on the floor: physics motion can push it
CAN = "GarbageCan_0"
PUSH_STEPS = 6


class Pusher:
    """Always MoveAhead."""

    def reset(self, task):
        pass

    def act(self, observation):
        return MOVE_AHEAD


@pytest.fixture(scope="module")
def pushed(scene_cache):
    """A physics run's record (and its spec) whose agent walked into the kitchen's garbage can
    and pushed it: MoveAhead from a start with the can ahead in its way, looking down 30
    degrees so that the can stays in view."""
    cache = scene_cache(KITCHEN)
    graph, scene = cache.graph, cache.scene
    can = next(i for i in scene.instances if i.body == CAN)
    centre = 0.5 * (can.lo + can.hi)
    # The can stands by a wall and the bumper refuses to press it into one: starts with the
    # can in the base's way 0.35-0.9 m ahead (pushing it along the wall), nearest first.
    candidates = states_facing(graph, centre)
    target = next(i.cls for i in scene.instances if i.cls in ("Toaster", "Apple", "Microwave", "Fridge"))
    for s in candidates[:12]:
        x, y, h, _ = graph.pose_of(s)
        specs = specs_for([Episode(KITCHEN, target, (x, y, h, 30.0), 2)], "push")
        record = run_episodes(Pusher(), specs, mode="online", motion="physics", max_steps=PUSH_STEPS)[0]
        track = record.objects[CAN]
        if math.dist(track[-1][1:3], track[0][1:3]) > 0.1:
            return record, specs[0]
    raise AssertionError("no start facing the garbage can pushed it")


def test_frames_show_pushed_objects_where_they_were(pushed, renderer):
    """Step k of a physics record is the env's view at step k: the agent's pose and the pushed
    can where its track says, in the detections (instances, boxes, pixels, distances), the
    CIRN state and the RGB; step 0 is the grid's view, and grid frames stay grid frames."""
    record, spec = pushed
    assert record.steps == PUSH_STEPS and record.actions == (MOVE_AHEAD,) * PUSH_STEPS
    env = ObjectNavEnv(scenes=[record.scene], mode="online", motion="physics")
    try:
        obs, _ = env.reset(options={"scene": record.scene, "target": record.target,
                                    "start": list(record.start), "max_steps": PUSH_STEPS,
                                    "episode_seed": spec.seed})
        assert spec.seed == episode_seed(record.id, 0)
        for action in record.actions:
            obs, *_ = env.step(action)
        last = renderer.frame(record, record.steps)
        assert last.pose == Pose(*record.poses[-1])
        for a, b in zip(frame_detections(last.truth), detections_of(obs)):
            np.testing.assert_array_equal(a, b)
        assert last.observed is last.truth
        np.testing.assert_array_equal(last.cirn_state[0],
                                      cirn_state(stack_observations([obs]), similarity_table())[0])
        # The env's own renderer (the physics world's) draws the same picture.
        np.testing.assert_array_equal(last.rgb, env._view_renderer().render_rgb(last.pose))
    finally:
        env.close()
    scene = renderer.scene_cache(record.scene).scene
    can = [i.body for i in scene.instances].index(CAN)
    assert can in last.truth.instance, "the pushed can is in view"
    # Without its track the can would be drawn where it stood: another view.
    still = renderer.frame(replace(record, id="push-0001", objects=None), record.steps)
    where = list(last.truth.instance).index(can)
    assert can not in still.truth.instance or not np.array_equal(
        still.truth.boxes[list(still.truth.instance).index(can)], last.truth.boxes[where])
    assert not np.array_equal(still.rgb, last.rgb)
    # Step 0, rendered after the last step: the grid's view of the start, exactly.
    grid = replace(record, id="push-0002", poses=None, objects=None)
    first, grid_first = renderer.frame(record, 0), renderer.frame(grid, 0)
    np.testing.assert_array_equal(first.rgb, grid_first.rgb)
    for a, b in zip(frame_detections(first.truth), frame_detections(grid_first.truth)):
        np.testing.assert_array_equal(a, b)
    online = SceneRenderer(scene)
    try:
        np.testing.assert_array_equal(first.rgb, online.render_rgb(first.pose))
    finally:
        online.close()


def test_tracks_give_each_steps_pose_and_bad_ones_are_one_sentence(pushed):
    record, _ = pushed
    tracks = record_objects(record)
    rows = tracks[CAN]
    assert rows[0, 0] == 0 and list(rows[:, 0]) == sorted(rows[:, 0])
    for step in range(record.steps + 1):
        latest = max((e for e in record.objects[CAN] if e[0] <= step), key=lambda e: e[0])
        pos, quat = object_poses_at(tracks, step)[CAN]
        assert tuple(pos) == latest[1:4] and tuple(quat) == latest[4:]
    assert record_objects(replace(record, objects=None)) is None and object_poses_at(None, 3) == {}
    for bad, message in (({CAN: ((0, 1, 2),)}, "malformed track"),
                         ({CAN: ((1, 0, 0, 0, 1, 0, 0, 0),)}, "whole numbers rising from 0"),
                         ({CAN: ((0, 0, 0, 0, 0, 0, 0, 0),)}, "not a rotation")):
        with pytest.raises(CirnError, match=message):
            record_objects(replace(record, objects=bad))
    r = FrameRenderer()
    try:
        with pytest.raises(CirnError, match="moves object 'NoSuchBody_0', which scene"):
            r.frame(replace(record, objects={"NoSuchBody_0": ((0, 0, 0, 0, 1, 0, 0, 0),)}), 0)
    finally:
        r.close()


def test_the_3d_room_moves_pushed_objects_with_the_slider(pushed, scene_cache, tmp_path):
    """Pushable bodies are their own meshes (the rest merged as before, no face lost); the
    viewer moves them to the track's pose of the step shown, and back home for an episode
    without tracks; a `.viser` export of the episode moves them too."""
    record, _ = pushed
    scene = scene_cache(KITCHEN).scene
    model = room_model(scene)
    assert pushable_bodies(scene) == (CAN,)
    rest = room_meshes(model, (CAN,))
    pos, quat, parts = body_meshes(model, CAN)
    assert sum(len(m.faces) for m in rest.values()) + sum(len(m.faces) for m in parts.values()) == \
        sum(len(m.faces) for m in room_meshes(model).values())
    can = next(i for i in scene.instances if i.body == CAN)
    import viser.transforms as vtf

    corners = parts["opaque"].vertices @ vtf.SO3(quat).as_matrix().T + pos
    np.testing.assert_allclose(np.concatenate([corners.min(0), corners.max(0)]), can.aabb, atol=1e-6)

    from cirn_mj.viewer.server import loopback_viewer

    grid = replace(record, id="push-0003", poses=None, objects=None)
    with loopback_viewer([record, grid]) as (viewer, _):
        viewer.open(record)
        handle = viewer.server.scene.get_handle_by_name(f"{OBJECTS}/{CAN}")
        np.testing.assert_allclose(handle.position, pos)
        viewer.g_slider.value = record.steps
        assert viewer.step == record.steps
        track = record.objects[CAN][-1]
        np.testing.assert_allclose(handle.position, track[1:4])
        np.testing.assert_allclose(handle.wxyz, track[4:])
        viewer.open(grid)
        np.testing.assert_allclose(handle.position, pos)
        np.testing.assert_allclose(handle.wxyz, quat)
    from cirn_mj.viewer import export

    moves = []
    real = export.RoomView.place
    with pytest.MonkeyPatch.context() as mp:
        mp.setattr(export.RoomView, "place",
                   lambda self, poses: (moves.append(poses), real(self, poses)))
        out = export.export_episode(record, tmp_path / "push.viser")
    assert out.stat().st_size > 0 and len(moves) == record.steps + 1
    np.testing.assert_allclose(moves[-1][CAN][0], record.objects[CAN][-1][1:4])
