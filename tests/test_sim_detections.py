"""Rendering ego views and extracting detections, checked against geometry.

The fixture is a 6 m x 4 m box room with single-box instances at known places; boxes from
`detect` must match the pinhole projection of the instance's AABB corners (fovy 90 on a
square image: f = H / 2 / tan(45°) = H / 2), hidden instances must not be detected, and the
fast path must agree with plain MuJoCo rendering of the same pose.
"""

from __future__ import annotations

import json
import math

import mujoco
import numpy as np
import pytest

from cirn_mj.bench.render import bench_poses, bench_render
from cirn_mj.spec.rules import MIN_PIXELS
from cirn_mj.render.detections import (DetectionExtractor, Detections, aabb_distance,
                                extract_detections)
from cirn_mj.core.errors import CirnError
from cirn_mj.world.scene import load_scene
from cirn_mj.render.sim import AGENT_CAMERA, CAMERA_HEIGHT, Pose, SceneRenderer, set_pose

from synthetic_scene import write_synthetic_scene

SIZE = 120  # small images keep the tests fast; the geometry is the same at any size
BOXES = [
    ("Apple", (3.0, 2.0, 1.5), (0.25, 0.25, 0.25)),  # 0: straight ahead of (1, 2) at heading 0
    ("Toaster", (0.4, 2.0, 1.5), (0.1, 0.1, 0.1)),  # 1: behind that camera
    ("Bread", (5.0, 2.0, 1.5), (0.08, 0.08, 0.08)),  # 2: hidden behind the Apple
    ("Spatula", (3.0, 0.8, 1.5), (0.03, 0.03, 0.03)),  # 3: in view but a few pixels only
    ("Mug", (2.0, 2.0, 0.3), (0.1, 0.1, 0.1)),  # 4: below the Apple, seen looking down
    ("CoffeeMachine", (2.5, 3.5, 1.0), (0.15, 0.15, 0.3)),  # 5: at heading 45 from (1, 2)
]
APPLE, TOASTER, BREAD, SPATULA, MUG, COFFEE, MESH_BOX = range(7)


@pytest.fixture(scope="module")
def renderer(tmp_path_factory):
    xml = write_synthetic_scene(tmp_path_factory.mktemp("scene"), "known_boxes", boxes=BOXES,
                                room=(6.0, 4.0))
    with SceneRenderer(xml, size=SIZE) as r:
        yield r


def projected_box(pose: Pose, aabb: np.ndarray, size: int) -> np.ndarray:
    """Continuous image extent (x1, y1, x2, y2) of an AABB's corners through the pinhole."""
    corners = np.array([[aabb[i], aabb[j], aabb[k]] for i in (0, 3) for j in (1, 4)
                        for k in (2, 5)])
    forward, up = pose.forward, pose.up
    right = np.cross(forward, up)
    rel = corners - pose.camera_pos
    depth = rel @ forward
    assert (depth > 0).all(), "the test pose must see the whole box in front of the camera"
    f = size / 2 / math.tan(math.radians(45))
    u = size / 2 + f * (rel @ right) / depth
    v = size / 2 - f * (rel @ up) / depth
    return np.array([u.min(), v.min(), u.max(), v.max()])


def detection_of(dets: Detections, instance: int) -> int:
    hits = np.flatnonzero(dets.instance == instance)
    assert len(hits) == 1, f"instance {instance} not detected once in {dets.instance}"
    return int(hits[0])


@pytest.mark.parametrize("pose, instance", [
    (Pose(1.0, 2.0, 0, 0), APPLE),
    (Pose(1.0, 2.0, 0, 30), MUG),
    (Pose(1.0, 2.0, 45, 0), COFFEE),
    (Pose(1.7, 1.6, 20, 0), APPLE),  # off-centre and an odd heading
    (Pose(2.0, 2.0, 180, 0), TOASTER),
])
def test_boxes_match_projection(renderer, pose, instance):
    dets = renderer.detect(pose)
    box = dets.boxes[detection_of(dets, instance)]
    expected = projected_box(pose, renderer.scene.instances[instance].aabb, SIZE)
    np.testing.assert_allclose(box, expected, atol=2.0)


def test_behind_and_occluded_not_detected(renderer):
    dets = renderer.detect(Pose(1.0, 2.0, 0, 0))
    assert APPLE in dets.instance
    assert TOASTER not in dets.instance  # behind the camera
    assert BREAD not in dets.instance  # straight behind the Apple
    # From the side the Bread is in plain view.
    assert BREAD in renderer.detect(Pose(5.0, 0.5, 90, 0)).instance


def test_few_pixels_dropped(renderer):
    pose = Pose(1.0, 2.0, 0, 0)
    seg = renderer.render_segmentation(pose)
    seen = int((seg == SPATULA).sum())
    assert 0 < seen < MIN_PIXELS
    assert SPATULA not in renderer.detect(pose).instance
    # A lower threshold keeps it: the drop is the threshold's doing, not the renderer's.
    kept = extract_detections(seg, renderer.scene.instances, pose.camera_pos, min_pixels=1)
    assert kept.pixels[detection_of(kept, SPATULA)] == seen


def test_shell_is_never_detected(renderer):
    corner = Pose(0.3, 0.3, 225, 0)  # faces the corner at (0, 0): only walls and floor
    seg = renderer.render_segmentation(corner)
    assert (seg == -1).all()
    assert len(renderer.detect(corner)) == 0
    rgb = renderer.render_rgb(corner)
    assert rgb.std() > 1.0  # the walls are there, shaded, just not instances
    for pose in bench_poses(renderer.scene, 20):
        seg = renderer.render_segmentation(pose)
        assert set(np.unique(seg)) <= set(range(-1, len(renderer.scene.instances)))


def test_distance_to_closest_point_of_box(renderer):
    dets = renderer.detect(Pose(1.0, 2.0, 0, 0))
    assert dets.distance[detection_of(dets, APPLE)] == pytest.approx(1.75)
    above = np.array([2.0, 2.0, 1.5])  # over the Mug: straight down to its top face
    assert aabb_distance(above, renderer.scene.aabbs[[MUG]])[0] == pytest.approx(1.1)
    corner = np.array([3.5, 2.5, 2.0])  # off a corner of the Apple: 0.25 on each axis
    assert aabb_distance(corner, renderer.scene.aabbs[[APPLE]])[0] == pytest.approx(
        0.25 * math.sqrt(3))
    # Detected, but 1.75 m away: past the success distance, so Done would fail here.
    assert not dets.sees(renderer.scene.instances[APPLE].class_id)


def reference_detections(seg: np.ndarray, min_pixels: int):
    """Brute force: per label, np.where over the whole image."""
    out = {}
    for label in np.unique(seg):
        if label < 0:
            continue
        ys, xs = np.nonzero(seg == label)
        if len(xs) >= min_pixels:
            out[int(label)] = ([xs.min(), ys.min(), xs.max() + 1, ys.max() + 1], len(xs))
    return out


def assert_matches_reference(dets: Detections, seg: np.ndarray, min_pixels: int = MIN_PIXELS):
    ref = reference_detections(seg, min_pixels)
    assert dets.instance.tolist() == sorted(ref)
    for k, label in enumerate(dets.instance.tolist()):
        assert dets.boxes[k].tolist() == ref[label][0]
        assert dets.pixels[k] == ref[label][1]


def test_segmentation_agrees_with_detect(renderer):
    for pose in [Pose(1.0, 2.0, 0, 30), Pose(4.5, 2.5, 45, 30)] + bench_poses(renderer.scene, 10):
        seg = renderer.render_segmentation(pose)
        dets = renderer.detect(pose)
        assert_matches_reference(dets, seg)
        again = extract_detections(seg, renderer.scene.instances, pose.camera_pos)
        np.testing.assert_array_equal(again.boxes, dets.boxes)
        np.testing.assert_allclose(again.distance, dets.distance)


def test_mesh_instance_is_rendered(renderer):
    dets = renderer.detect(Pose(4.5, 2.5, 45, 30))  # looks at the mesh cube in the corner
    assert renderer.scene.instances[MESH_BOX].cls == "Box"
    assert MESH_BOX in dets.instance


@pytest.mark.parametrize("flip", [False, True])
def test_extractor_on_random_blobs(flip):
    rng = np.random.default_rng(3)
    h, w, n = 37, 53, 6
    seg = np.full((h, w), -1)
    for label in range(n):  # overlapping rectangles, some split by later ones
        y, x = rng.integers(0, h - 3), rng.integers(0, w - 3)
        seg[y:y + rng.integers(1, 15), x:x + rng.integers(1, 20)] = label
    seg[rng.random((h, w)) < 0.05] = -1  # speckle
    extractor = DetectionExtractor(np.arange(n), np.zeros((n, 6)), h, w, min_pixels=3,
                                   flip_rows=flip)
    dets = extractor(seg[::-1].copy() if flip else seg, np.zeros(3))
    assert_matches_reference(dets, seg, min_pixels=3)


@pytest.mark.parametrize("width", [52, 53, 64])  # rows of whole uint64 words, and not
def test_segment_ids_match_the_reference_word_by_word_or_not(width):
    """`from_segment_ids` on uint8 and uint16 ids (read a word of eight or four at a time,
    rows starting and ending inside words or not) and on uint32 RGBA pixels with alpha
    above the ids, against the label image's reference. Long runs, one-pixel runs and ids
    past the lookup's end all occur."""
    rng = np.random.default_rng(5)
    h, n = 30, 5  # 52 x 30 one-byte ids: whole words, rows starting inside them
    lookup = np.array([0, 0, 1, 2, 3, 4, 5, 0])  # ids 2..6: instances 0..4; 1, 7, past: none
    ids = np.ones((h, width), dtype=np.uint16)
    for _ in range(12):
        y, x = rng.integers(0, h - 2), rng.integers(0, width - 2)
        ids[y:y + rng.integers(1, 12), x:x + rng.integers(1, 30)] = rng.integers(0, 10)
    ids[rng.random((h, width)) < 0.03] = 9  # single pixels past the lookup: nothing
    speckle = rng.random((h, width)) < 0.1  # and any id, so that runs end at every column
    ids[speckle] = rng.integers(0, 10, int(speckle.sum()))
    seg = np.take(lookup, ids, mode="clip") - 1
    extractor = DetectionExtractor(np.arange(n), np.zeros((n, 6)), h, width, min_pixels=2)
    for pixels in (ids.astype(np.uint8).reshape(-1), ids.reshape(-1),
                   (ids.astype(np.uint32) | 0xFF000000).reshape(-1)):
        dets = extractor.from_segment_ids(pixels, lookup, np.zeros(3))
        assert_matches_reference(dets, seg, min_pixels=2)
    with pytest.raises(ValueError, match="0..5"):  # would write past the tallies
        extractor.from_segment_ids(ids.reshape(-1), np.array([0, 6]), np.zeros(3))


def test_distances_are_numpys_to_the_bit():
    """The compiled distance adds the squares in numpy's order, so that caches built by
    any version agree: checked against numpy's own expression of it."""
    rng = np.random.default_rng(2)
    for _ in range(200):
        point = rng.normal(size=3) * 3
        low = rng.normal(size=(7, 3)) * 2
        boxes = np.concatenate([low, low + rng.random((7, 3))], axis=1)
        outside = np.maximum(np.maximum(boxes[:, :3] - point, point - boxes[:, 3:]), 0.0)
        assert np.array_equal(aabb_distance(point, boxes), np.sqrt((outside ** 2).sum(axis=1)))


def test_extractor_rejects_bad_labels():
    extractor = DetectionExtractor([0, 1], np.zeros((2, 6)), 4, 4)
    with pytest.raises(ValueError, match="-1..1"):
        extractor(np.full((4, 4), 2), np.zeros(3))
    assert len(extractor(np.full((4, 4), -1), np.zeros(3))) == 0


def test_rgb_is_an_image(renderer):
    rgb = renderer.render_rgb(Pose(1.0, 2.0, 0, 0))
    assert rgb.shape == (SIZE, SIZE, 3) and rgb.dtype == np.uint8
    assert rgb.std() > 5.0
    # The Apple fills the middle of the view and is red in the fixture.
    centre = rgb[SIZE // 2 - 3:SIZE // 2 + 3, SIZE // 2 - 3:SIZE // 2 + 3].reshape(-1, 3).mean(0)
    assert centre[0] > centre[1] and centre[0] > centre[2]


def test_fast_path_agrees_with_mujoco_camera(renderer):
    """`mujoco.Renderer` through the agent's camera joints sees what `detect` sees."""
    model, data = renderer.model, renderer.data
    body_of_instance = {model.body(i.body).id: k for k, i in enumerate(renderer.scene.instances)}
    with mujoco.Renderer(model, SIZE, SIZE) as raw:
        raw.enable_segmentation_rendering()
        for pose in [Pose(1.0, 2.0, 45, 30), Pose(1.7, 1.6, 20, 0), Pose(4.0, 1.0, 135, 0)]:
            set_pose(model, data, pose)
            cam = model.camera(AGENT_CAMERA).id
            np.testing.assert_allclose(data.cam_xpos[cam], [pose.x, pose.y, CAMERA_HEIGHT])
            np.testing.assert_allclose(-data.cam_xmat[cam].reshape(3, 3)[:, 2], pose.forward,
                                       atol=1e-9)
            raw.update_scene(data, camera=AGENT_CAMERA)
            objid, objtype = np.moveaxis(raw.render(), -1, 0)
            expected = np.full(objid.shape, -1)
            is_geom = objtype == mujoco.mjtObj.mjOBJ_GEOM
            bodies = model.geom_bodyid[objid[is_geom]]
            expected[is_geom] = [body_of_instance.get(b, -1) for b in bodies]
            seg = renderer.render_segmentation(pose)
            assert (seg == expected).mean() > 0.999


def test_bench_render_reports(renderer):
    result = bench_render([renderer.scene], views_per_scene=6, size=64, warmup=2, block=3)
    for key in ("views_per_s", "raw_views_per_s", "limit_views_per_s", "ratio"):
        assert result[key] > 0
    assert result["scenes"] == 1 and result["size"] == 64
    assert result["machine"]["mujoco"] == mujoco.__version__


def test_bench_poses_are_deterministic_and_inside(tmp_path):
    xml = write_synthetic_scene(tmp_path, "poses", n_instances=3)
    manifest_path = xml.with_suffix(".json")  # an L-shaped room: poses avoid the cut corner
    manifest = json.loads(manifest_path.read_text())
    manifest["footprint"] = [[0, 0], [4, 0], [4, 1.5], [2, 1.5], [2, 3], [0, 3]]
    manifest_path.write_text(json.dumps(manifest))
    scene = load_scene(xml)
    a, b = bench_poses(scene, 30), bench_poses(scene, 30)
    assert a == b
    assert all(scene.contains(p.x, p.y) for p in a)
    assert not any(p.x > 2 and p.y > 1.5 for p in a)
    assert {p.heading_deg % 45 for p in a} == {0.0} and {p.horizon_deg for p in a} <= {0.0, 30.0}


def test_two_renderers_share_a_process(renderer):
    """Each renderer owns a GL context and makes it current, so calls may interleave."""
    pose = Pose(1.0, 2.0, 0, 30)
    expected = renderer.render_segmentation(pose)
    with SceneRenderer(renderer.scene, size=SIZE // 2) as other:
        small = other.render_segmentation(pose)
        np.testing.assert_array_equal(renderer.render_segmentation(pose), expected)
        np.testing.assert_array_equal(other.render_segmentation(pose), small)
    assert small.shape == (SIZE // 2, SIZE // 2) and MUG in small


def test_bad_image_size(renderer):
    with pytest.raises(CirnError, match="image size 0"):
        SceneRenderer(renderer.scene, size=0)
