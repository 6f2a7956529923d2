"""An episode drawn over the room: its path, the agent at the current step (a cylinder with a
heading arrow), the target's goal instances, and the ego camera's frustum carrying that step's
RGB frame. Used by the live server and by the `.viser` export alike.
"""

from __future__ import annotations

import numpy as np
import viser.transforms as vtf

from cirn_mj.eval.records import RUNNING, EpisodeRecord
from cirn_mj.render.sim import AGENT_HALF_HEIGHT, AGENT_RADIUS, CAMERA_FOVY, CAMERA_HEIGHT, Pose
from cirn_mj.spec.rules import ACTIONS
from cirn_mj.world.scene import Scene

ROOT = "/episode"
PATH_HEIGHT = 0.04  # metres above the floor, so the path is not hidden in it
PATH_START, PATH_END = np.array([60, 110, 255]), np.array([255, 140, 30])  # RGB along the path
AGENT_COLOUR = (60, 130, 255)
GOAL_COLOUR = (40, 200, 60)
FAIL_COLOUR = (220, 50, 50)
FRUSTUM_SCALE = 0.45


def camera_wxyz(pose: Pose) -> np.ndarray:
    """Orientation of the ego camera in viser's (OpenCV) camera convention: +z forward,
    +x right, +y down."""
    forward, up = pose.forward, pose.up
    right = np.cross(forward, up)
    return vtf.SO3.from_matrix(np.stack([right, -up, forward], axis=1)).wxyz


def heading_wxyz(pose: Pose) -> np.ndarray:
    return vtf.SO3.from_z_radians(np.radians(pose.heading_deg)).wxyz


def action_text(record: EpisodeRecord, step: int) -> str:
    """What happened at a step: the action taken from its view, or how the episode ended."""
    if step < len(record.actions):
        return ACTIONS[record.actions[step]]
    return f"end: {record.end}"


class EpisodeOverlay:
    """Scene nodes of one episode at a time under `/episode`."""

    def __init__(self, server):
        self.server = server
        self._agent = self._frustum = self._label = None

    def show_episode(self, record: EpisodeRecord, poses: list[Pose], scene: Scene) -> None:
        """Replace the drawn episode: path, goals, agent and frustum (at step 0)."""
        s = self.server.scene
        s.remove_by_name(ROOT)
        s.add_frame(ROOT, show_axes=False)
        self.draw_path(poses, record)
        for k, inst in enumerate(i for i in scene.instances if i.cls == record.target):
            lo, hi = inst.aabb[:3], inst.aabb[3:]
            s.add_box(f"{ROOT}/goals/{k}", color=GOAL_COLOUR, dimensions=tuple(hi - lo + 0.06),
                      opacity=0.35, position=tuple((lo + hi) / 2), cast_shadow=False,
                      receive_shadow=False)
            s.add_label(f"{ROOT}/goals/{k}/label", f"goal: {record.target}",
                        position=(0.0, 0.0, float(hi[2] - lo[2]) / 2 + 0.15))
        self._agent = s.add_frame(f"{ROOT}/agent", show_axes=False)
        s.add_cylinder(f"{ROOT}/agent/body", radius=AGENT_RADIUS, height=2 * AGENT_HALF_HEIGHT,
                       color=AGENT_COLOUR, opacity=0.55, position=(0.0, 0.0, AGENT_HALF_HEIGHT + 0.05),
                       cast_shadow=False, receive_shadow=False)
        s.add_arrows(f"{ROOT}/agent/heading", points=np.array([[[0.0, 0.0, 0.06], [0.55, 0.0, 0.06]]]),
                     colors=(255, 255, 255), shaft_radius=0.035, head_radius=0.09, head_length=0.15)
        self._label = s.add_label(f"{ROOT}/agent/label", "", position=(0.0, 0.0, CAMERA_HEIGHT + 0.35))
        self._frustum = s.add_camera_frustum(f"{ROOT}/frustum", fov=np.radians(CAMERA_FOVY), aspect=1.0,
                                             scale=FRUSTUM_SCALE, color=AGENT_COLOUR, thickness=0.015,
                                             cast_shadow=False, receive_shadow=False)

    def draw_path(self, poses: list[Pose], record: EpisodeRecord) -> None:
        """The positions visited, as a line from blue (start) to orange (latest), with a
        marker at the start and one at the end (green on success, red otherwise)."""
        s = self.server.scene
        points = np.array([[p.x, p.y, PATH_HEIGHT] for p in poses])
        s.add_icosphere(f"{ROOT}/path/start", radius=0.09, color=tuple(int(c) for c in PATH_START),
                        position=tuple(points[0]), cast_shadow=False, receive_shadow=False)
        if len(points) > 1:
            segments = np.stack([points[:-1], points[1:]], axis=1)
            t = np.linspace(0.0, 1.0, len(segments))[:, None]
            colours = (PATH_START * (1 - t) + PATH_END * t).astype(np.uint8)
            s.add_line_segments(f"{ROOT}/path/line", segments, np.repeat(colours[:, None], 2, axis=1),
                                thickness=0.05)
        finished = record.end not in ("", RUNNING)
        if finished and len(points) > 1:
            s.add_icosphere(f"{ROOT}/path/end", radius=0.09,
                            color=GOAL_COLOUR if record.success else FAIL_COLOUR,
                            position=tuple(points[-1]), cast_shadow=False, receive_shadow=False)

    def show_step(self, record: EpisodeRecord, step: int, pose: Pose, rgb: np.ndarray) -> None:
        """Move the agent and its frustum to `pose` and put that step's frame on the frustum."""
        self._agent.position = (pose.x, pose.y, 0.0)
        self._agent.wxyz = heading_wxyz(pose)
        self._label.text = f"step {step}: {action_text(record, step)}"
        self._frustum.position = tuple(pose.camera_pos)
        self._frustum.wxyz = camera_wxyz(pose)
        self._frustum.image = rgb
