"""Room culling in houses (`render.sim._HouseRooms`, `cull_kernel.visible_rooms`): views of a
generated house must keep every segment id of the plain path (`optimise=False`), on poses
of the graph and anywhere else (jittered, any heading and horizon, inside walls); culling
must leave out a good share of the geoms the frustum keeps; and each of its conservative
rules (doorways, walls the near plane may clip) is needed: without it the ids differ.

Generating the house takes a few seconds, so the tests are marked `scenegen`."""

from __future__ import annotations

import numpy as np
import pytest

from cirn_mj.core.geometry import GRID
from cirn_mj.render.detections import SEGMENT_ID_MASK
from cirn_mj.render.sim import Pose, SceneRenderer

HOUSE_SEED = 5  # six rooms in an L, the kitchen open to the living room

pytestmark = pytest.mark.scenegen


@pytest.fixture(scope="module")
def renderers(tmp_path_factory):
    from cirn_mj.nav.navgraph import build_transitions
    from cirn_mj.scenegen.house import generate_house
    from cirn_mj.scenegen.pipeline import write_scene
    from cirn_mj.world.scene import load_scene

    path = write_scene(generate_house(HOUSE_SEED), tmp_path_factory.mktemp("house"))
    scene = load_scene(path)
    with SceneRenderer(scene, optimise=False) as plain, SceneRenderer(scene) as fast, \
            SceneRenderer(scene, cull_rooms=False) as frustum:
        cells, _ = build_transitions(scene, fast.model)
        yield scene, plain, fast, frustum, cells.astype(np.float64) * GRID


def ids(renderer: SceneRenderer, pose: Pose) -> np.ndarray:
    view = renderer._render_ids(pose.camera_pos, pose.forward, pose.up)
    return view.astype(np.uint32) & SEGMENT_ID_MASK


def poses(scene, points: np.ndarray, n: int, seed: int) -> list[Pose]:
    """Graph points (half of them moved by up to 12 cm), a fifth anywhere in the bounds;
    headings on the grid's eight and any; horizons 0 and 30 and any from -40 to 89."""
    rng = np.random.default_rng(seed)
    x0, y0, x1, y1 = scene.bounds
    out = []
    for i in range(n):
        if i % 5 == 4:
            x, y = rng.uniform(x0 - 0.05, x1 + 0.05), rng.uniform(y0 - 0.05, y1 + 0.05)
        else:
            x, y = points[rng.integers(len(points))] + (rng.uniform(-0.12, 0.12, 2) if i % 2 else 0)
        heading = float(rng.integers(8) * 45) if i % 3 else float(rng.uniform(0, 360))
        horizon = float(rng.choice([0.0, 30.0])) if i % 4 else float(rng.uniform(-40, 89))
        out.append(Pose(float(x), float(y), heading, horizon))
    return out


def mismatches(scene, plain, fast, points, n: int, seed: int) -> int:
    return sum(not np.array_equal(ids(plain, p), ids(fast, p)) for p in poses(scene, points, n, seed))


def test_room_culling_is_on_in_a_house_and_keeps_every_id(renderers):
    scene, plain, fast, _, points = renderers
    assert fast._cull.rooms is not None and fast._cull.rooms.n_rooms == len(scene.rooms) == 6
    assert mismatches(scene, plain, fast, points, 500, seed=1) == 0
    for pose in poses(scene, points, 20, seed=2):  # detections too, and the instance labels
        a, b = plain.detect(pose), fast.detect(pose)
        assert all(np.array_equal(getattr(a, f), getattr(b, f))
                   for f in ("instance", "class_id", "boxes", "pixels", "distance"))
        assert np.array_equal(plain.render_segmentation(pose), fast.render_segmentation(pose))


def test_room_culling_leaves_out_what_the_frustum_keeps(renderers):
    """Over graph poses, a quarter fewer geoms drawn than with the frustum alone, and some
    views leave out every geom of a room in the frustum."""
    scene, _, fast, frustum, points = renderers
    drawn = {"fast": [], "frustum": []}
    for pose in poses(scene, points, 200, seed=3):
        for name, r in (("fast", fast), ("frustum", frustum)):
            r._cull.hide_outside(pose.camera_pos, pose.forward, pose.up)
            drawn[name].append(int((r._cull._segid >= 0).sum()))
            r._cull.restore()
    assert np.array_equal(fast._cull._segid, fast._cull._shown)  # restored after the view
    assert np.mean(drawn["fast"]) < 0.8 * np.mean(drawn["frustum"])
    assert all(a <= b for a, b in zip(drawn["fast"], drawn["frustum"]))


def test_without_doorways_or_clipped_walls_ids_differ(renderers, monkeypatch):
    """The comparison has teeth: culling that forgets the doorways, or that a wall the near
    plane clips lets the view through, changes ids."""
    scene, plain, fast, _, points = renderers
    rooms = fast._cull.rooms
    monkeypatch.setattr(rooms, "WALL_REACH", -1.0)
    assert mismatches(scene, plain, fast, points, 300, seed=5) > 0
    monkeypatch.undo()
    monkeypatch.setattr(rooms, "portal_always", np.zeros_like(rooms.portal_always))
    assert mismatches(scene, plain, fast, points, 40, seed=6) > 0


def test_a_geom_that_moves_into_another_room_changes_rooms(renderers):
    """`sync` (objects pushed by the physics motion model) reads each geom's rooms again."""
    _, _, fast, _, _ = renderers
    rooms = fast._cull.rooms
    masks = rooms.geom_rooms()
    g = int(np.flatnonzero((masks > 0) & ((masks & (masks - 1)) == 0))[0])  # in one room
    geom = rooms._objids[g]
    old = fast.data.geom_xpos[geom].copy()
    home = int(masks[g]).bit_length() - 1
    other = (home + 1) % rooms.n_rooms
    x0, y0, x1, y1 = rooms.cells[other]
    try:
        fast.data.geom_xpos[geom, :2] = ((x0 + x1) / 2, (y0 + y1) / 2)
        moved = rooms.geom_rooms()[g]
    finally:
        fast.data.geom_xpos[geom] = old
    assert moved & (1 << other) and not moved & (1 << home)


def test_directions_of_the_frustum_and_of_a_doorway():
    from cirn_mj.render.cull_kernel import N_BINS, _frustum_bins, _portal_bins, visible_rooms

    tangents = np.ones(4)
    for horizon, expect_all in ((0.0, False), (30.0, False), (89.0, True)):
        pose = Pose(0.0, 0.0, 90.0, horizon)
        f, u = pose.forward, pose.up
        s = np.cross(f, u)
        bins = np.zeros(N_BINS, dtype=np.bool_)
        _frustum_bins((tuple(f), tuple(s / np.linalg.norm(s)), tuple(np.cross(s, f))), tangents, bins)
        assert bins.all() == expect_all
        assert bins[N_BINS // 4] and (expect_all or not bins[3 * N_BINS // 4])  # +y, not -y
    door = np.array([1.0, -0.5, 1.0, 0.5])  # a doorway across the x axis, 1 m ahead
    bins = np.zeros(N_BINS, dtype=np.bool_)
    _portal_bins(0.0, 0.0, door, 0.1, bins)
    assert bins[0] and bins[N_BINS - 1] and not bins[N_BINS // 4]
    assert 100 < bins.sum() < 140  # 90 degrees and a bin either side: 180 + 2 of 720
    bins[:] = False
    _portal_bins(1.0, 0.0, door, 0.1, bins)  # standing in it: every direction
    assert bins.all()
    # two rooms side by side, a doorway between them: from the first looking at the
    # doorway, the second is reached; looking away, not; from outside, everything is
    cells = np.array([[0.0, 0.0, 2.0, 2.0], [2.0, 0.0, 4.0, 2.0]])
    portals = np.array([[2.0, 0.8, 2.0, 1.2]])
    reached = np.zeros((3, N_BINS), dtype=np.bool_)
    for heading, seen in ((0.0, True), (180.0, False)):
        pose = Pose(1.0, 1.0, heading, 0.0)
        visible_rooms(pose.camera_pos, pose.forward, pose.up, tangents, 0.05, cells, portals,
                      np.array([[0, 1]]), np.array([True]), 0.08, 0.1, reached)
        assert reached[0].any() and reached[1].any() == seen and not reached[2].any()
    pose = Pose(5.0, 1.0, 0.0, 0.0)
    visible_rooms(pose.camera_pos, pose.forward, pose.up, tangents, 0.05, cells, portals,
                  np.array([[0, 1]]), np.array([True]), 0.08, 0.1, reached)
    assert reached.all()
