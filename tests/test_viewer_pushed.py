"""The top-down map and the side panel of a physics run's record: the objects its agent pushed
are drawn on the map where they were at each step, and the step line says how far each went;
records without object tracks (grid, noisy motion) are shown as they always were."""

from __future__ import annotations

from dataclasses import replace

import numpy as np
import pytest
import test_viewer_observed as observed_tests

from cirn_mj.core.errors import CirnError
from cirn_mj.viewer import panel
from cirn_mj.viewer.frames import ANNOTATION_SCALE, FrameRenderer
from cirn_mj.viewer.observed import object_poses_at, record_objects, record_poses
from cirn_mj.viewer.topdown import FLOOR, OBJECT, RoomMap
from cirn_mj.viewer.video import video_frames

CAN, KITCHEN = observed_tests.CAN, observed_tests.KITCHEN
pushed = observed_tests.pushed  # the fixture: a physics run's record whose agent pushed the can


@pytest.fixture(scope="module")
def renderer():
    r = FrameRenderer()
    yield r
    r.close()


@pytest.fixture(scope="module")
def kitchen(scene_cache):
    return scene_cache(KITCHEN).scene


def can_pixels(room: RoomMap, step: int) -> np.ndarray:
    """(n, 2) pixels (column, row) where the tracked objects drawn at `step` change the map's
    static part: the can's footprint (the map's only tracked body here)."""
    out = room.base.copy()
    room.draw_objects(out, step)
    rows, cols = np.nonzero((out != room.base).any(axis=2))
    return np.stack([cols, rows], axis=1)


def test_the_map_draws_the_pushed_can_where_it_was(pushed, kitchen):
    """At the last step the can is drawn moved from where it stood, by its track's
    displacement (in map pixels: x right, y up); at step 0 the map is the grid record's."""
    record, _ = pushed
    tracks = record_objects(record)
    assert set(tracks) == {CAN}
    room = RoomMap(kitchen, record.target, tracks=tracks)
    still = RoomMap(kitchen, record.target)
    can = next(i for i in kitchen.instances if i.body == CAN)
    # The static part leaves the can out: its start box's centre is floor there.
    centre = room.to_px(np.array([0.5 * (can.lo[:2] + can.hi[:2])]))[0]
    assert tuple(room.base[centre[1], centre[0]]) == FLOOR
    assert tuple(still.base[centre[1], centre[0]]) == OBJECT
    # ... and is the same as before everywhere else.
    lo, hi = room.to_px(np.array([can.aabb[:2]]))[0], room.to_px(np.array([can.aabb[3:5]]))[0]
    outside = np.ones(room.base.shape[:2], dtype=bool)
    outside[hi[1] - 2:lo[1] + 3, lo[0] - 2:hi[0] + 3] = False  # rows run down: hi's row is the top
    np.testing.assert_array_equal(room.base[outside], still.base[outside])

    poses = record_poses(record)
    np.testing.assert_array_equal(room.draw(poses, 0), still.draw(poses, 0))  # step 0: where it stood
    k = record.steps
    first, last = can_pixels(room, 0), can_pixels(room, k)
    assert len(first) > 20 and len(last) > 20
    (p0, _), (pk, _) = object_poses_at(tracks, 0)[CAN], object_poses_at(tracks, k)[CAN]
    expected = np.array([pk[0] - p0[0], -(pk[1] - p0[1])]) * room.scale  # pixels: column, row
    moved = last.mean(axis=0) - first.mean(axis=0)
    assert np.linalg.norm(expected) > 5, "the can was pushed more than a few pixels"
    cosine = moved @ expected / (np.linalg.norm(moved) * np.linalg.norm(expected))
    assert cosine > 0.95, (moved, expected)
    assert abs(np.linalg.norm(moved) - np.linalg.norm(expected)) < 0.25 * np.linalg.norm(expected) + 2
    # The full map at the last step: the can is at its new place, not where it stood.
    drawn, grid = room.draw(poses, k), still.draw(poses, k)
    differ = (drawn != grid).any(axis=2)
    rows, cols = np.nonzero(differ)
    assert differ.any()
    changed = np.stack([cols, rows], axis=1)
    near = np.minimum(np.linalg.norm(changed[:, None] - first.mean(0), axis=2),
                      np.linalg.norm(changed[:, None] - last.mean(0), axis=2))
    assert near.max() < 3 * max(hi[0] - lo[0], lo[1] - hi[1]), "only around the can's two places"


def test_a_record_without_tracks_draws_the_map_as_before(pushed, kitchen, renderer):
    """Grid and noisy-motion records (no tracks) get the static map: no tracks, `{}` and
    `None` draw the same pixels, and the video's map is that one; a physics record's video
    map draws the can moved."""
    record, _ = pushed
    grid = replace(record, id="push-0010", poses=None, objects=None)
    assert record_objects(grid) is None
    poses = renderer.poses(grid)
    maps = [RoomMap(renderer.scene_cache(KITCHEN).scene, grid.target, size=renderer.size * ANNOTATION_SCALE,
                    **kw) for kw in ({}, {"tracks": None}, {"tracks": {}})]
    width = renderer.size * ANNOTATION_SCALE
    for step in (0, grid.steps):
        images = [m.draw(poses, step) for m in maps]
        for image in images[1:]:
            np.testing.assert_array_equal(image, images[0])
    frames = list(video_frames(grid, renderer))
    np.testing.assert_array_equal(frames[-1][:width, width:], maps[0].draw(poses, grid.steps))
    physics = list(video_frames(record, renderer))
    room = RoomMap(renderer.scene_cache(KITCHEN).scene, record.target, size=width,
                   tracks=record_objects(record))
    own = renderer.poses(record)
    np.testing.assert_array_equal(physics[-1][:width, width:], room.draw(own, record.steps))
    still = RoomMap(renderer.scene_cache(KITCHEN).scene, record.target, size=width)
    assert not np.array_equal(physics[-1][:width, width:], still.draw(own, record.steps))
    with pytest.raises(CirnError, match="moves object 'NoSuchBody_0'"):
        RoomMap(renderer.scene_cache(KITCHEN).scene, record.target,
                tracks={"NoSuchBody_0": np.array([[0, 0, 0, 0, 1, 0, 0, 0]], dtype=float)})


def test_the_step_line_says_what_was_pushed_only_with_tracks(pushed, renderer):
    record, _ = pushed
    tracks = record_objects(record)
    k = record.steps
    (p0, _), (pk, _) = object_poses_at(tracks, 0)[CAN], object_poses_at(tracks, k)[CAN]
    text = panel.step_markdown(record, renderer.frame(record, k))
    assert f"pushed: {CAN} {np.hypot(*(pk[:2] - p0[:2])):.2f} m" in text
    assert "pushed: nothing yet" in panel.step_markdown(record, renderer.frame(record, 0))
    assert panel.pushed_text(record, k).startswith(f"pushed: {CAN} ")
    for other in (replace(record, id="push-0011", objects=None),  # noisy motion: poses, no tracks
                  replace(record, id="push-0012", poses=None, objects=None)):  # grid
        assert panel.pushed_text(other, k) is None
        for step in (0, k):
            assert "pushed" not in panel.step_markdown(other, renderer.frame(other, step))
