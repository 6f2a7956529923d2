"""What every continuous motion model shares: the grid's step lengths, a pose advanced in its
own frame, the camera's two horizons, and the `Mover` interface (`reset`, `step`) that
`cirn_mj.robustness.motion`'s `noisy` and `cirn_mj.robustness.physics`'s `physics` implement."""

from __future__ import annotations

import math

from cirn_mj.render.sim import Pose
from cirn_mj.spec.rules import LOOK_UP

MOVE_STEP = 0.25  # metres of a MoveAhead along an axis (the grid's step)
TURN_STEP = 45.0  # degrees of a RotateLeft/RotateRight
HORIZON_RANGE = (0.0, 30.0)  # degrees down: LookUp/LookDown move between them in 30-degree steps
LOOK_STEP = 30.0


def move_length(heading_deg: float) -> float:
    """A MoveAhead's intended length, as the grid's: one cell along an axis, a diagonal's
    0.354 m at odd multiples of 45 degrees (the nearest one to a continuous heading)."""
    return MOVE_STEP * (math.sqrt(2.0) if int(round(heading_deg / TURN_STEP)) % 2 else 1.0)


def advance(pose: Pose, forward: float, right: float, turn_deg: float) -> tuple[float, float, float]:
    """(x, y, heading) after moving `forward` and `right` in the pose's frame, then turning."""
    h = math.radians(pose.heading_deg)
    x = pose.x + forward * math.cos(h) + right * math.sin(h)
    y = pose.y + forward * math.sin(h) - right * math.cos(h)
    return x, y, pose.heading_deg + turn_deg


def look(horizon: float, action: int) -> float:
    step = -LOOK_STEP if action == LOOK_UP else LOOK_STEP
    return min(max(horizon + step, HORIZON_RANGE[0]), HORIZON_RANGE[1])


class Mover:
    """A continuous motion model in one scene: `reset(pose, episode_seed)`, then `step(action,
    step)` returns the new true pose. `renderer` is the renderer whose views match the
    model's world (None: the env's own, for a world that never changes)."""

    renderer = None
    pushed_objects: tuple[str, ...] = ()

    def reset(self, pose: Pose, episode_seed: int) -> None:
        raise NotImplementedError

    def step(self, action: int, step: int) -> Pose:
        raise NotImplementedError

    def object_poses(self) -> dict[str, list[float]]:
        """Bodies that can move, with their position and quaternion now (physics only)."""
        return {}

    def close(self) -> None:
        pass
