"""The viewer under a noisy perception model and under continuous motion: what it shows of each
step is what the agent observed (the env's own observation, noise included), at the pose the
record says; and the room as the browser gets it (a few merged meshes)."""

from __future__ import annotations

from dataclasses import replace

import numpy as np
import pytest

from cirn_mj.agents import make_agent
from cirn_mj.agents.states import cirn_state, similarity_table, stack_observations
from cirn_mj.env import ObjectNavEnv, pack_detections
from cirn_mj.errors import CirnError
from cirn_mj.eval.runner import run_episodes, specs_for
from cirn_mj.sim import Pose, SceneRenderer
from cirn_mj.tasks import load_suite
from cirn_mj.viewer import panel
from cirn_mj.viewer.bench import random_walk
from cirn_mj.viewer.frames import FALSE_POSITIVE_COLOUR, FrameRenderer
from cirn_mj.viewer.observed import FALSE_POSITIVE, episode_seed, record_poses
from cirn_mj.viewer.room import room_meshes, room_model
from cirn_mj.viewer.topdown import RoomMap

from conftest import SCENES, write_small_suite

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

    from cirn_mj.viewer.server import EpisodeViewer, free_port, start_server, stop_server

    server = start_server("127.0.0.1", free_port())
    viewer = EpisodeViewer(server, [record])
    try:
        viewer.open(record)
        line = server.scene.get_handle_by_name("/episode/path/line")
        np.testing.assert_allclose(line.points[:, 0, :2], [p[:2] for p in shifted[:-1]], atol=1e-6)
        np.testing.assert_allclose(line.points[:, 1, :2], [p[:2] for p in shifted[1:]], atol=1e-6)
        viewer.g_slider.value = k
        assert viewer.step == k and f"x {shifted[k][0]:.2f} y {shifted[k][1]:.2f}" in viewer.g_step.content
        assert "continuous motion" in viewer.g_episode.content
    finally:
        viewer.close()
        stop_server(server)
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
