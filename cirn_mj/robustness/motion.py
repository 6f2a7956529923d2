"""Motion models: how an action moves the agent (the robustness track's second axis).

- `grid` (the default): the navigation graph's transitions, exactly the task as the paper
  plays it (0.25 m moves, 45-degree turns, two horizons; a blocked move is a no-op).
- `noisy[:M]`: each action runs from a continuous pose with truncated-Gaussian errors,
  LoCoBot's actuation noise as habitat-sim models it (`pyrobot_noisy_controls.py`,
  robot "LoCoBot", controller "ILQR", parameters contributed from PyRobot), times a
  multiplier M (default 1). A MoveAhead's error along the heading is truncated, after the
  multiplier, so that the move always goes at least 5% of its length forward: at any M it
  never goes backward (at M <= 1.08 the 3-sigma window already ensures it, so the draws are
  LoCoBot's own). A move is swept with MuJoCo's collision check and stops at the first
  contact; it never slides along the obstacle.
- `physics`: the agent is a MuJoCo body, a LoCoBot-sized base (radius `AGENT_RADIUS`) on
  planar joints driven by velocity actuators through simulated time, the camera on a tilt
  joint under a position servo. MoveAhead holds a velocity command along the heading, a turn
  a yaw-rate command. Garbage cans and laundry hampers standing on the floor (`is_pushable`)
  are free bodies the base can push, and the views show them where they end up; at rest
  they sleep (MuJoCo's sleeping islands) until something touches them.

  The bumper (`bumper_trips`), checked before every simulation step of a MoveAhead and of
  the coasting after it, stops the base (its velocity zeroed, the command zero for the rest
  of the action) when the base, or an object it pushes (one it is closing on within
  `CONTACT_MARGIN`, or one such an object closes on), would reach a fixed obstacle within
  `CONTACT_MARGIN` (3 cm) of further travel along the heading: the obstacle's distance is
  below 3 cm times the cosine between its contact normal and the heading. So the base stops
  before it touches anything it closes on, at any angle, and never slides along a wall: it
  moves on only past obstacles it runs parallel to or away from, without touching them. The
  objects it pushes stop with it, where they are, short of the obstacle (their velocity is
  zeroed too); one pushed along a wall may touch it and slide on it, pressed only by the
  small part of the push across the heading (no object overlaps a wall or fixture by 1 cm:
  `python -m cirn_mj.eval.probe_physics`). The floor is no obstacle; objects on furniture are
  fixed ones.

Continuous poses need online rendering: `noisy` and `physics` run in `mode="online"` only.
An episode still starts on a grid state, and the task's rules (success, reward) judge the
views rendered from the true pose. `noisy`'s noise is a pure function of (episode seed,
step), so a run repeats exactly; `physics` has no noise and ignores the seed: the same start
and actions give the same run whatever the seed. Bad specs get one sentence (`load_motion`).

This module holds the models' specs and `noisy`; the physics mover is
`cirn_mj.robustness.physics`, and what both movers share `cirn_mj.robustness.mover`.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from cirn_mj.core.errors import CirnError, unknown
from cirn_mj.render.sim import Pose
from cirn_mj.robustness.mover import TURN_STEP, Mover, advance, look, move_length
from cirn_mj.spec.rules import DONE, LOOK_DOWN, LOOK_UP, MOVE_AHEAD, ROTATE_LEFT
from cirn_mj.world.scene import Scene

MOTIONS = ("grid", "noisy", "physics")
STOP_TOLERANCE = 0.002  # metres: how closely a swept move finds its first contact


def check_motion_mode(motion: str, mode: str) -> None:
    """Continuous motion needs online rendering: one sentence otherwise."""
    if motion != "grid" and mode != "online":
        raise CirnError(f"motion model {motion!r} runs in online mode only (its poses leave the "
                        f"grid, whose views the cache holds); use --mode online or --motion grid")


# --- LoCoBot's actuation noise ---------------------------------------------------------------
@dataclass(frozen=True)
class TruncatedGaussian:
    """Independent normals, each truncated to 3 standard deviations around its mean (and
    optionally below at `low`), as habitat-sim samples them. habitat-sim's second list is the
    diagonal of a covariance: the standard deviation is its square root."""

    mean: tuple[float, ...]
    variance: tuple[float, ...]

    def sample(self, rng: np.random.Generator, low: tuple[float | None, ...] | None = None) -> np.ndarray:
        out = np.empty(len(self.mean))
        for i, (mu, var) in enumerate(zip(self.mean, self.variance)):
            sd = math.sqrt(var)
            lo, hi = mu - 3 * sd, mu + 3 * sd
            if low is not None and low[i] is not None:
                lo = max(lo, low[i])
            # Rejection from the normal: the window always holds most of its mass here.
            for _ in range(1000):
                value = rng.normal(mu, sd) if sd > 0 else mu
                if lo <= value <= hi:
                    break
            else:  # pragma: no cover - a window this far in the tail is never configured
                value = min(max(mu, lo), hi)
            out[i] = value
        return out


@dataclass(frozen=True)
class ActionNoise:
    """The noise of one kind of action: translation (along, across the heading; metres) and
    rotation (radians)."""

    translation: TruncatedGaussian
    rotation: TruncatedGaussian


# habitat-sim `pyrobot_noise_models["LoCoBot"].ILQR` (its default robot and controller).
LOCOBOT_LINEAR = ActionNoise(TruncatedGaussian((0.014, 0.009), (0.006, 0.005)),
                             TruncatedGaussian((0.008,), (0.004,)))
LOCOBOT_ROTATIONAL = ActionNoise(TruncatedGaussian((0.003, 0.003), (0.002, 0.003)),
                                 TruncatedGaussian((0.023,), (0.012,)))


@dataclass(frozen=True)
class MotionSpec:
    """A parsed motion model spec: its name and, for `noisy`, the noise multiplier."""

    name: str
    multiplier: float = 1.0

    @property
    def label(self) -> str:
        if self.name == "noisy" and self.multiplier != 1.0:
            return f"noisy:{self.multiplier:g}"
        return self.name


def load_motion(spec) -> MotionSpec:
    """`grid`, `noisy`, `noisy:M` (M >= 0, a multiplier on LoCoBot's noise) or `physics`."""
    if isinstance(spec, MotionSpec):
        return spec
    if not isinstance(spec, str):
        raise CirnError(f"motion model {spec!r} must be a string; allowed: {', '.join(MOTIONS)}")
    name, sep, arg = spec.strip().partition(":")
    if name not in MOTIONS:
        raise unknown("motion model", spec, MOTIONS)
    if not sep:
        return MotionSpec(name)
    if name != "noisy":
        raise CirnError(f"motion model {spec!r}: only noisy takes a value (its noise multiplier, "
                        f"e.g. 'noisy:0.5'); allowed: {', '.join(MOTIONS)}")
    try:
        multiplier = float(arg)
    except ValueError:
        multiplier = float("nan")
    if not (multiplier >= 0 and math.isfinite(multiplier)):
        raise CirnError(f"noise multiplier {arg!r} in {spec!r} must be a number >= 0 (1 is "
                        f"LoCoBot's noise)")
    return MotionSpec(name, multiplier)


def _rng(episode_seed: int, step: int) -> np.random.Generator:
    """The generator of one action's noise: a pure function of the episode seed and step."""
    return np.random.default_rng([int(episode_seed) & 0xFFFFFFFFFFFFFFFF, int(step), 0x6D6F74])


class NoisyMover(Mover):
    """`noisy`: LoCoBot's truncated-Gaussian actuation noise, moves swept for collisions."""

    def __init__(self, scene: Scene, multiplier: float = 1.0):
        from cirn_mj.nav.navgraph import CollisionChecker

        self.multiplier = float(multiplier)
        self.checker = CollisionChecker(scene)
        self.pose: Pose | None = None
        self._seed = 0

    def reset(self, pose: Pose, episode_seed: int) -> None:
        self.pose, self._seed = pose, int(episode_seed)

    def step(self, action: int, step: int) -> Pose:
        pose = self.pose
        if action == DONE:
            return pose
        if action in (LOOK_UP, LOOK_DOWN):  # the camera's tilt servo is taken as exact
            self.pose = Pose(pose.x, pose.y, pose.heading_deg, look(pose.horizon_deg, action))
            return self.pose
        rng, m = _rng(self._seed, step), self.multiplier
        if action == MOVE_AHEAD:
            # The along-track error is truncated so that a move always goes at least 5% of its
            # length forward: the bound applies to the error times M, so no M moves backward
            # (the across error and the rotation are not truncated).
            length = move_length(pose.heading_deg)
            low = -0.95 * length / m if m > 0 else None
            along, across = m * LOCOBOT_LINEAR.translation.sample(rng, (low, None))
            turn = m * LOCOBOT_LINEAR.rotation.sample(rng)[0]
            forward, right, turn_deg = length + along, across, math.degrees(turn)
        else:
            sign = 1.0 if action == ROTATE_LEFT else -1.0
            forward, right = m * LOCOBOT_ROTATIONAL.translation.sample(rng)
            noise = m * LOCOBOT_ROTATIONAL.rotation.sample(rng, (-0.95 * math.radians(TURN_STEP),))[0]
            turn_deg = sign * (TURN_STEP + math.degrees(noise))
        x, y, heading = advance(pose, forward, right, turn_deg)
        x, y = self._sweep((pose.x, pose.y), (x, y))
        self.pose = Pose(x, y, heading % 360.0, pose.horizon_deg)
        return self.pose

    def _sweep(self, a: tuple[float, float], b: tuple[float, float]) -> tuple[float, float]:
        """The furthest point of the segment a->b the agent reaches before its first contact
        (a itself is free): the sweep checks points `SWEEP_STEP` apart, then bisects the first
        blocked interval to `STOP_TOLERANCE`. The agent stops there: no sliding."""
        from cirn_mj.nav.navgraph import SWEEP_STEP

        touches = self.checker.touches
        length = math.dist(a, b)
        n = max(1, math.ceil(length / SWEEP_STEP))
        free_t = 0.0
        for k in range(1, n + 1):
            t = k / n
            if touches(a[0] + (b[0] - a[0]) * t, a[1] + (b[1] - a[1]) * t):
                lo, hi = free_t, t
                while (hi - lo) * length > STOP_TOLERANCE:
                    mid = 0.5 * (lo + hi)
                    if touches(a[0] + (b[0] - a[0]) * mid, a[1] + (b[1] - a[1]) * mid):
                        hi = mid
                    else:
                        lo = mid
                free_t = lo
                break
            free_t = t
        return a[0] + (b[0] - a[0]) * free_t, a[1] + (b[1] - a[1]) * free_t


def make_mover(spec: MotionSpec, scene: Scene, size: int, image_size: int | None = None) -> Mover:
    """The mover of a continuous motion model in `scene` (`size`: its renderer's detection
    views, `image_size` its pictures, where it has a renderer of its own)."""
    if spec.name == "noisy":
        return NoisyMover(scene, spec.multiplier)
    if spec.name == "physics":
        from cirn_mj.robustness.physics import PhysicsMover  # MuJoCo's physics, on first use

        return PhysicsMover(scene, size, image_size=image_size)
    raise CirnError(f"motion model {spec.name!r} moves on the grid: it has no mover")


__all__ = ["LOCOBOT_LINEAR", "LOCOBOT_ROTATIONAL", "MOTIONS", "MotionSpec", "NoisyMover",
           "check_motion_mode", "load_motion", "make_mover"]
