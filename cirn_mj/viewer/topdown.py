"""A top-down map of a room for videos: the floor, every object's footprint (the target's
goal instances in green), the path walked so far and the agent with its heading and view.

Drawn with OpenCV from the scene's manifest (footprint polygon, instance AABBs): it costs
well under a millisecond a step, where a second MuJoCo render from above would not show the
path anyway.

A physics run's record carries the track of each body its agent could push
(`observed.record_objects`): given those tracks, the map leaves those bodies out of its static
part and draws each one per step where its track says it was then (`observed.object_poses_at`):
its box carried by the body's motion since step 0 (rotation included: the box's corners moved
and drawn as their convex hull seen from above). A map without tracks is the one it always was.
"""

from __future__ import annotations

import math

import cv2
import numpy as np

from cirn_mj.core.errors import CirnError
from cirn_mj.render.sim import AGENT_RADIUS, CAMERA_FOVY, Pose
from cirn_mj.viewer.observed import object_poses_at
from cirn_mj.world.scene import Scene

FLOOR = (236, 226, 212)  # RGB
OBJECT = (170, 170, 170)
GOAL = (40, 200, 60)
PATH = (255, 140, 30)
AGENT = (60, 130, 255)
WALL = (90, 90, 90)
MARGIN = 24  # pixels around the room


def quat_matrix(quat: np.ndarray) -> np.ndarray:
    """The rotation matrix of a quaternion (w, x, y, z), normalised first."""
    w, x, y, z = np.asarray(quat, dtype=np.float64) / np.linalg.norm(quat)
    return np.array([[1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y)],
                     [2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x)],
                     [2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y)]])


def box_corners(aabb: np.ndarray) -> np.ndarray:
    """The 8 corners (8, 3) of an AABB (x0, y0, z0, x1, y1, z1)."""
    lo, hi = np.asarray(aabb[:3], dtype=np.float64), np.asarray(aabb[3:], dtype=np.float64)
    return np.array([[x, y, z] for x in (lo[0], hi[0]) for y in (lo[1], hi[1]) for z in (lo[2], hi[2])])


def moved_footprint(aabb: np.ndarray, start: tuple[np.ndarray, np.ndarray],
                    now: tuple[np.ndarray, np.ndarray]) -> np.ndarray:
    """The floor outline (k, 2) of a box that was `aabb` with its body at
    `start` (world position, quaternion w, x, y, z) and whose body is at `now`: its corners
    carried along, their convex hull from above."""
    (p0, q0), (p1, q1) = start, now
    r0, r1 = quat_matrix(q0), quat_matrix(q1)
    p0, p1 = np.asarray(p0, dtype=np.float64), np.asarray(p1, dtype=np.float64)
    moved = (box_corners(aabb) - p0) @ r0 @ r1.T + p1  # body frame, then the new world frame
    hull = cv2.convexHull(moved[:, :2].astype(np.float32)).reshape(-1, 2)
    return hull.astype(np.float64)


class RoomMap:
    """The static part of a room's map, drawn once; `draw(...)` adds one step on a copy.

    `tracks`: a physics record's object tracks (`observed.record_objects`): those bodies are
    drawn per step where they were, not in the static part."""

    def __init__(self, scene: Scene, target: str, size: int = 600,
                 tracks: dict[str, np.ndarray] | None = None):
        self.size = size
        self.tracks = dict(tracks or {})
        bodies = {inst.body for inst in scene.instances}
        for body in self.tracks:
            if body not in bodies:
                raise CirnError(f"the episode moves object {body!r}, which scene {scene.name!r} does "
                                "not have; the scene changed since the episode was run")
        # The tracked bodies' instances, biggest first as below, each with its goal colour.
        self._moving = sorted(((inst.aabb, inst.cls == target, inst.body) for inst in scene.instances
                               if inst.body in self.tracks),
                              key=lambda m: -(m[0][3] - m[0][0]) * (m[0][4] - m[0][1]))
        x0, y0, x1, y1 = scene.bounds
        self.scale = (size - 2 * MARGIN) / max(x1 - x0, y1 - y0)
        # Centre the room in the square image.
        self.origin = np.array([x0 - (size / self.scale - (x1 - x0)) / 2,
                                y1 + (size / self.scale - (y1 - y0)) / 2])
        base = np.full((size, size, 3), 255, dtype=np.uint8)
        cv2.fillPoly(base, [self.to_px(scene.footprint)], FLOOR)
        goals = []
        # Biggest first, so that objects standing on furniture stay visible.
        order = sorted(scene.instances, key=lambda i: -(i.aabb[3] - i.aabb[0]) * (i.aabb[4] - i.aabb[1]))
        for inst in order:
            if inst.body in self.tracks:  # drawn per step, where it was then
                continue
            lo, hi = self.to_px(np.array([inst.aabb[:2]]))[0], self.to_px(np.array([inst.aabb[3:5]]))[0]
            if inst.cls == target:
                goals.append((lo, hi))
                continue
            cv2.rectangle(base, tuple(lo), tuple(hi), OBJECT, -1)
            cv2.rectangle(base, tuple(lo), tuple(hi), (120, 120, 120), 1)
        for lo, hi in goals:  # on top of the furniture they stand on
            cv2.rectangle(base, tuple(lo), tuple(hi), GOAL, -1)
            cv2.rectangle(base, tuple(lo), tuple(hi), (0, 120, 0), 2)
        self._walls = self.to_px(scene.footprint)
        cv2.polylines(base, [self._walls], True, WALL, 3)
        self.base = base

    def to_px(self, xy: np.ndarray) -> np.ndarray:
        """World floor coordinates (n, 2) to integer pixels (column, row), y up."""
        xy = np.asarray(xy, dtype=np.float64)
        return np.round(np.stack([(xy[:, 0] - self.origin[0]) * self.scale,
                                  (self.origin[1] - xy[:, 1]) * self.scale], axis=1)).astype(np.int32)

    def draw_objects(self, out: np.ndarray, step: int) -> None:
        """Draw the tracked bodies on `out` where they were at `step` (those at their step-0
        pose exactly as the static part draws a box), then the walls again over them."""
        if not self._moving:
            return
        now = object_poses_at(self.tracks, step)
        start = object_poses_at(self.tracks, 0)
        for goal in (False, True):  # goals on top, as in the static part
            fill, edge, width = (GOAL, (0, 120, 0), 2) if goal else (OBJECT, (120, 120, 120), 1)
            for aabb, is_goal, body in self._moving:
                if is_goal != goal:
                    continue
                (p0, q0), (p1, q1) = start[body], now[body]
                if np.array_equal(p0, p1) and np.array_equal(q0, q1):
                    lo, hi = self.to_px(np.array([aabb[:2]]))[0], self.to_px(np.array([aabb[3:5]]))[0]
                    cv2.rectangle(out, tuple(lo), tuple(hi), fill, -1)
                    cv2.rectangle(out, tuple(lo), tuple(hi), edge, width)
                    continue
                outline = self.to_px(moved_footprint(aabb, start[body], now[body]))
                cv2.fillPoly(out, [outline], fill)
                cv2.polylines(out, [outline], True, edge, width)
        cv2.polylines(out, [self._walls], True, WALL, 3)  # the walls over the objects, as in `base`

    def draw(self, poses: list[Pose], step: int) -> np.ndarray:
        """The map with the path up to `step`, the tracked bodies where they were at `step` and
        the agent at `poses[step]`."""
        out = self.base.copy()
        self.draw_objects(out, step)
        pose = poses[step]
        centre = self.to_px(np.array([[pose.x, pose.y]]))[0]
        # The view: a wedge of the camera's horizontal field of view (square image: = fovy).
        half = math.radians(CAMERA_FOVY) / 2
        h = math.radians(pose.heading_deg)
        reach = 1.2 * self.scale
        wedge = [centre] + [centre + reach * np.array([math.cos(a), -math.sin(a)])
                            for a in np.linspace(h - half, h + half, 9)]
        overlay = out.copy()
        cv2.fillPoly(overlay, [np.round(np.array(wedge)).astype(np.int32)], AGENT)
        cv2.addWeighted(overlay, 0.25, out, 0.75, 0, dst=out)
        points = self.to_px(np.array([[p.x, p.y] for p in poses[:step + 1]]))
        if len(points) > 1:
            cv2.polylines(out, [points], False, PATH, 4, cv2.LINE_AA)
        cv2.circle(out, tuple(points[0]), 7, (60, 110, 255), -1, cv2.LINE_AA)
        radius = max(int(AGENT_RADIUS * self.scale), 4)
        cv2.circle(out, tuple(centre), radius, AGENT, -1, cv2.LINE_AA)
        tip = centre + 1.6 * radius * np.array([math.cos(h), -math.sin(h)])
        cv2.arrowedLine(out, tuple(centre), tuple(np.round(tip).astype(int)), (255, 255, 255), 3,
                        cv2.LINE_AA, tipLength=0.4)
        return out
