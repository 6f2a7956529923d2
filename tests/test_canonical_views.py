"""Detections on the canonical scenes agree with geometry: every box lies within the pinhole
projection of its instance's manifest AABB, and targets can be seen."""

from __future__ import annotations

import numpy as np
import pytest

from cirn_mj.render.pictures import open_grid_points
from cirn_mj.render.sim import CAMERA_FOVY, Pose, SceneRenderer
from cirn_mj.spec.taxonomy import CLASS_ID, TARGETS

SIZE = 160


def projected_box(pose: Pose, aabb: np.ndarray, size: int) -> tuple[float, float, float, float] | None:
    """Pixel bounds of the 8 AABB corners, or None when a corner is behind the camera."""
    f = pose.forward
    up = pose.up
    right = np.cross(f, up)
    corners = np.array([[x, y, z] for x in aabb[[0, 3]] for y in aabb[[1, 4]] for z in aabb[[2, 5]]])
    d = corners - pose.camera_pos
    depth = d @ f
    if np.any(depth <= 0.02):
        return None
    focal = (size / 2) / np.tan(np.radians(CAMERA_FOVY / 2))
    u = size / 2 + focal * (d @ right) / depth
    v = size / 2 - focal * (d @ up) / depth
    return u.min(), v.min(), u.max(), v.max()


@pytest.mark.parametrize("name", ["kitchen_test_01", "living_room_test_02", "bedroom_test_03",
                                  "bathroom_test_04"])
def test_boxes_lie_within_projected_aabbs(name):
    rng = np.random.default_rng(1)
    checked = 0
    with SceneRenderer(name, SIZE) as renderer:
        points = open_grid_points(renderer.scene)
        aabbs = renderer.scene.aabbs
        for _ in range(12):
            x, y = points[int(rng.integers(len(points)))]
            pose = Pose(x, y, 45.0 * int(rng.integers(8)), 30.0 * int(rng.integers(2)))
            det = renderer.detect(pose)
            for inst, box in zip(det.instance, det.boxes):
                proj = projected_box(pose, aabbs[inst], SIZE)
                if proj is None:
                    continue
                u0, v0, u1, v1 = proj
                assert box[0] >= np.floor(u0) - 1 and box[2] <= np.ceil(u1) + 1, (inst, box, proj)
                assert box[1] >= np.floor(v0) - 1 and box[3] <= np.ceil(v1) + 1, (inst, box, proj)
                checked += 1
    assert checked > 30


@pytest.mark.parametrize("name", ["kitchen_val_00", "living_room_val_00", "bedroom_val_00",
                                  "bathroom_val_00"])
def test_every_target_is_visible_from_somewhere(name):
    """From the open grid points, each target class of the room is detected in some view:
    nothing the benchmark asks for is hidden inside furniture."""
    with SceneRenderer(name, SIZE) as renderer:
        room = renderer.scene.room_type
        wanted = {CLASS_ID[c] for c in TARGETS[room]}
        seen = set()
        for x, y in open_grid_points(renderer.scene)[::2]:
            for heading in range(0, 360, 45):
                for horizon in (0.0, 30.0):
                    seen |= set(renderer.detect(Pose(x, y, heading, horizon)).class_id.tolist())
            if wanted <= seen:
                break
        assert wanted <= seen, {c for c in TARGETS[room] if CLASS_ID[c] not in seen}
