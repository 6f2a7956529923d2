"""A top-down map of a room for videos: the floor, every object's footprint (the target's
goal instances in green), the path walked so far and the agent with its heading and view.

Drawn with OpenCV from the scene's manifest (footprint polygon, instance AABBs): it costs
well under a millisecond a step, where a second MuJoCo render from above would not show the
path anyway.
"""

from __future__ import annotations

import math

import cv2
import numpy as np

from cirn_mj.scene import Scene
from cirn_mj.sim import AGENT_RADIUS, CAMERA_FOVY, Pose

FLOOR = (236, 226, 212)  # RGB
OBJECT = (170, 170, 170)
GOAL = (40, 200, 60)
PATH = (255, 140, 30)
AGENT = (60, 130, 255)
MARGIN = 24  # pixels around the room


class RoomMap:
    """The static part of a room's map, drawn once; `draw(...)` adds one step on a copy."""

    def __init__(self, scene: Scene, target: str, size: int = 600):
        self.size = size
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
            lo, hi = self.to_px(np.array([inst.aabb[:2]]))[0], self.to_px(np.array([inst.aabb[3:5]]))[0]
            if inst.cls == target:
                goals.append((lo, hi))
                continue
            cv2.rectangle(base, tuple(lo), tuple(hi), OBJECT, -1)
            cv2.rectangle(base, tuple(lo), tuple(hi), (120, 120, 120), 1)
        for lo, hi in goals:  # on top of the furniture they stand on
            cv2.rectangle(base, tuple(lo), tuple(hi), GOAL, -1)
            cv2.rectangle(base, tuple(lo), tuple(hi), (0, 120, 0), 2)
        cv2.polylines(base, [self.to_px(scene.footprint)], True, (90, 90, 90), 3)
        self.base = base

    def to_px(self, xy: np.ndarray) -> np.ndarray:
        """World floor coordinates (n, 2) to integer pixels (column, row), y up."""
        xy = np.asarray(xy, dtype=np.float64)
        return np.round(np.stack([(xy[:, 0] - self.origin[0]) * self.scale,
                                  (self.origin[1] - xy[:, 1]) * self.scale], axis=1)).astype(np.int32)

    def draw(self, poses: list[Pose], step: int) -> np.ndarray:
        """The map with the path up to `step` and the agent at `poses[step]`."""
        out = self.base.copy()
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
