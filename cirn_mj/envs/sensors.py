"""The sensors an agent may ask for beside the detections: `rgb`, `depth`, `pose`, and the
privileged `segmentation`. One home for their names, shapes and rules.

- `rgb`: (N, N, 3) uint8, the ego camera's colour image (N = the image size, 32..640,
  default 300), top row first.
- `depth`: (N, N) float32 metres along the camera's optical axis (its z, not the ray's
  length), from the same render pass's depth buffer, linearised; 0 where nothing is drawn
  closer than the far plane (rooms are closed, so in practice nowhere).
- `pose`: (3,) float32 (x, y, heading in radians) relative to the episode's start, as
  habitat's GPS+compass sensor gives it: x along the start heading, y to its left (counter-
  clockwise), heading the turn since the start wrapped to [-pi, pi). It is the true pose on
  the grid and under `physics` motion; under `noisy` motion it is wheel odometry
  (`Odometry`): the distance each move really travelled, along the heading the commanded
  turns give, so the agent does not get the actuation noise for free.
- `segmentation`: (S, S) int32 instance index per pixel (-1: nothing or the room's shell)
  at the detections' own size S (300), the pass the detections are read from. Instance
  ids are ground truth, so only agents with `privileged = True` may ask for it.

Pixels are rendered online only: caches hold detections, no images (`pose` needs no
render and works in both modes).
"""

from __future__ import annotations

import math

import numpy as np
from gymnasium import spaces

from cirn_mj.core.errors import CirnError
from cirn_mj.render.sim import IMAGE_SIZE

OBSERVATIONS = ("rgb", "depth", "pose", "segmentation")
PRIVILEGED_OBSERVATIONS = ("segmentation",)
PIXEL_OBSERVATIONS = ("rgb", "depth", "segmentation")  # rendered: online mode only
IMAGE_SIZES = (32, 640)  # smallest and largest image size an agent may ask for


def check_observations(names, image_size: int, privileged: bool = True,
                       who: str = "the env") -> tuple[str, ...]:
    """`names` as a tuple in `OBSERVATIONS` order, or one sentence naming the first name or
    size that is not allowed. `privileged=False` refuses `segmentation`."""
    if isinstance(names, str):
        names = (names,)
    names = tuple(names or ())
    for name in names:
        if name not in OBSERVATIONS:
            raise CirnError(f"unknown observation {name!r} (asked for by {who}); allowed: "
                            f"{', '.join(OBSERVATIONS)}")
        if name in PRIVILEGED_OBSERVATIONS and not privileged:
            raise CirnError(f"{who} asks for {name!r}, which only agents with privileged = True "
                            f"may have; allowed: {', '.join(n for n in OBSERVATIONS if n not in PRIVILEGED_OBSERVATIONS)}")
    if isinstance(image_size, bool) or not isinstance(image_size, (int, np.integer)) \
            or not IMAGE_SIZES[0] <= image_size <= IMAGE_SIZES[1]:
        raise CirnError(f"image size {image_size!r} is not allowed; allowed: whole numbers of "
                        f"pixels from {IMAGE_SIZES[0]} to {IMAGE_SIZES[1]}")
    return tuple(n for n in OBSERVATIONS if n in names)


def needs_render(names) -> bool:
    return any(n in PIXEL_OBSERVATIONS for n in names)


def check_mode(names, mode: str, who: str = "the env") -> None:
    """Pixels need online rendering: one sentence where `mode` cannot give them."""
    pixels = [n for n in names if n in PIXEL_OBSERVATIONS]
    if pixels and mode != "online":
        raise CirnError(f"{who} asks for {', '.join(pixels)}, which are rendered online; mode "
                        f"{mode!r} reads cached detections and holds no images: use mode 'online'")


def sensor_spaces(names, image_size: int, detection_size: int) -> dict:
    """The observation-space entries of the sensors in `names`."""
    entries = {
        "rgb": lambda: spaces.Box(0, 255, (image_size, image_size, 3), np.uint8),
        "depth": lambda: spaces.Box(0.0, np.inf, (image_size, image_size), np.float32),
        "pose": lambda: spaces.Box(-np.inf, np.inf, (3,), np.float32),
        "segmentation": lambda: spaces.Box(-1, np.iinfo(np.int32).max,
                                           (detection_size, detection_size), np.int32),
    }
    return {name: entries[name]() for name in names}


def relative_pose(start: tuple, now: tuple) -> np.ndarray:
    """(x, y, heading radians) of pose `now` in the frame of pose `start` (each (x, y,
    heading degrees, ...)): GPS+compass."""
    h0 = math.radians(start[2])
    dx, dy = now[0] - start[0], now[1] - start[1]
    turn = math.radians(now[2] - start[2])
    turn = (turn + math.pi) % (2 * math.pi) - math.pi
    return np.array([math.cos(h0) * dx + math.sin(h0) * dy,
                     -math.sin(h0) * dx + math.cos(h0) * dy, turn], dtype=np.float32)


class Odometry:
    """Wheel odometry under `noisy` motion: the estimate starts at the true start pose, turns
    by the commanded 45 degrees and moves each MoveAhead by the distance the agent really
    travelled (encoders measure it), along the estimated heading. Heading errors and
    sideways slip are what it does not see, as a robot's odometry does not."""

    def __init__(self, start: tuple):
        self.pose = (float(start[0]), float(start[1]), float(start[2]))

    def step(self, action: int, before: tuple, after: tuple) -> tuple:
        from cirn_mj.robustness.mover import TURN_STEP
        from cirn_mj.spec.rules import MOVE_AHEAD, ROTATE_LEFT, ROTATE_RIGHT

        x, y, heading = self.pose
        if action == MOVE_AHEAD:
            travelled = math.hypot(after[0] - before[0], after[1] - before[1])
            x += travelled * math.cos(math.radians(heading))
            y += travelled * math.sin(math.radians(heading))
        elif action in (ROTATE_LEFT, ROTATE_RIGHT):
            heading = (heading + (TURN_STEP if action == ROTATE_LEFT else -TURN_STEP)) % 360.0
        self.pose = (x, y, heading)
        return self.pose


__all__ = ["IMAGE_SIZE", "IMAGE_SIZES", "OBSERVATIONS", "Odometry", "PIXEL_OBSERVATIONS",
           "PRIVILEGED_OBSERVATIONS", "check_mode", "check_observations", "needs_render",
           "relative_pose", "sensor_spaces"]
