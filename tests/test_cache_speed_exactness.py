"""The renderer's speed-ups (frustum culling, the segmentation pass's own framebuffer) must
not change a single id, detection or cache byte: each is compared with the plain path
(`SceneRenderer(optimise=False)`, `build_scene_cache(optimise=False)`), which renders as
the code did before them. A culling test that is too eager is shown to fail the same
comparison, so the comparisons have teeth.
"""

from __future__ import annotations

import mujoco
import numpy as np
import pytest

from cirn_mj.render.detections import SEGMENT_ID_MASK
from cirn_mj.nav.navcache import build_scene_cache, cache_bytes
from cirn_mj.nav.navgraph import NavGraph, build_transitions
from cirn_mj.world.scene import load_scene
from cirn_mj.render.sim import Pose, SceneRenderer
from synthetic_scene import write_synthetic_scene

SCENES = ("bathroom_test_00", "kitchen_test_00")  # the smallest bathroom; a busy kitchen


def graph_poses(scene, step: int) -> list[Pose]:
    cells, next_state = build_transitions(scene)
    graph = NavGraph(cells, next_state, np.zeros((0, 0), bool), scene.class_ids)
    return [Pose(*graph.pose_of(s)) for s in range(0, graph.n_states, step)]


def ids(renderer: SceneRenderer, pose: Pose) -> np.ndarray:
    """The view's segment ids as plain integers (the plain path's pixels carry alpha)."""
    view = renderer._render_ids(pose.camera_pos, pose.forward, pose.up)
    return view.astype(np.uint32) & SEGMENT_ID_MASK


def same_detections(a, b) -> bool:
    return all(np.array_equal(getattr(a, f), getattr(b, f)) and
               getattr(a, f).dtype == getattr(b, f).dtype
               for f in ("instance", "class_id", "boxes", "pixels", "distance"))


@pytest.fixture(scope="module", params=SCENES)
def pair(request):
    scene = load_scene(request.param)
    with SceneRenderer(scene, optimise=False) as plain, SceneRenderer(scene) as fast:
        yield scene, plain, fast


def test_speed_ups_are_on(pair):
    """Otherwise the comparisons below would compare the plain path with itself."""
    _, plain, fast = pair
    assert fast._cull is not None and fast._target is not None
    assert plain._cull is None and plain._target is None
    assert fast._target._ids.dtype == np.uint8  # under 256 geoms: one byte an id


def test_ids_past_one_byte_take_two(tmp_path):
    """A room of more than 255 geoms has ids past 255: its pass keeps two bytes an id and
    still gives the plain path's ids, the high ones included."""
    scene = load_scene(write_synthetic_scene(tmp_path, n_instances=80, geoms_per_instance=4))
    rng = np.random.default_rng(2)
    with SceneRenderer(scene, optimise=False) as plain, SceneRenderer(scene) as fast:
        assert fast._seg_scene.ngeom > 255 and fast._target._ids.dtype == np.uint16
        highest = 0
        for _ in range(40):
            pose = Pose(float(rng.uniform(0.3, 3.7)), float(rng.uniform(0.3, 2.7)),
                        45.0 * int(rng.integers(8)), 30.0 * int(rng.integers(2)))
            expected = ids(plain, pose)
            assert np.array_equal(expected, ids(fast, pose)), pose
            highest = max(highest, int(expected.max()))
        assert highest > 255


def test_ids_and_detections_match_the_plain_path(pair):
    scene, plain, fast = pair
    for pose in graph_poses(scene, step=3):
        assert np.array_equal(ids(plain, pose), ids(fast, pose)), pose
        assert same_detections(plain.detect(pose), fast.detect(pose)), pose
    pose = graph_poses(scene, step=1)[5]
    assert np.array_equal(plain.render_segmentation(pose), fast.render_segmentation(pose))
    assert np.array_equal(plain.render_rgb(pose), fast.render_rgb(pose))  # buffer unchanged


def test_culling_does_cull(pair):
    """From a pose in a room, some geoms are left out (else culling saves nothing)."""
    scene, _, fast = pair
    pose = graph_poses(scene, step=1)[0]
    fast._cull.hide_outside(pose.camera_pos, pose.forward, pose.up)
    hidden = int((fast._cull._segid == -1).sum() - (fast._cull._shown == -1).sum())
    fast._cull.restore()
    assert 0 < hidden < fast._seg_scene.ngeom
    assert np.array_equal(fast._cull._segid, fast._cull._shown)  # restored after the view


def test_a_too_narrow_frustum_is_caught(pair, monkeypatch):
    """Culling against half the field of view drops geoms that are in view: the id
    comparison must notice (this is what would happen with a wrong plane or radius)."""
    scene, plain, fast = pair
    monkeypatch.setattr(fast._cull, "_tangents", 0.5 * fast._cull._tangents)
    assert any(not np.array_equal(ids(plain, p), ids(fast, p)) for p in graph_poses(scene, 7))


def test_moved_geoms_stay_exact(pair):
    """After `sync` (objects moved, as the physics motion model moves them) culling reads
    the new positions: moving an instance across the room keeps the ids equal."""
    scene, plain, fast = pair
    body = scene.instances[0].body
    poses = graph_poses(scene, step=11)
    try:
        for renderer in (plain, fast):
            model = renderer.model
            model.body_pos[model.body(body).id] += (0.6, -0.4, 0.0)
            mujoco.mj_kinematics(model, renderer.data)
            renderer.sync()
        for pose in poses:
            assert np.array_equal(ids(plain, pose), ids(fast, pose)), pose
    finally:
        for renderer in (plain, fast):
            model = renderer.model
            model.body_pos[model.body(body).id] -= (0.6, -0.4, 0.0)
            mujoco.mj_kinematics(model, renderer.data)
            renderer.sync()


@pytest.mark.parametrize("name", ["bathroom_test_00", "bedroom_test_00"])
def test_cache_bytes_match_the_plain_path(name):
    scene = load_scene(name)
    fast, plain = build_scene_cache(scene), build_scene_cache(scene, optimise=False)
    fast.build_seconds = plain.build_seconds = 0.0  # the one field that is a timing
    assert cache_bytes(fast) == cache_bytes(plain)
