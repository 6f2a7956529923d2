"""Two reference agents that learn nothing: `spin` and `approach`.

They read only the observation (the detection arrays and the target's class id) and are
deterministic. They exist to show what the task gives away for free: both call Done only
when it succeeds (the observation carries each detection's distance, and the success rule is
"the target class detected within `rules.SUCCESS_DISTANCE`", checked by `rules.within_reach`),
so every one of their episodes ends in success or at the step limit, and a failed Done never
costs them an episode. The rooms are small (a few metres across), many episodes start
near the target (the paper's start rule; on zs-18-4, 11% of the train-class episodes start
with it in reach and 54% within 4 actions of it), and the limits are 100 actions (200 in
living rooms), so wandering about while watching for the target already finds it in a good
share of episodes. A learned agent's SR and SPL mean something only beside these.

- `spin` (`SpinAgent`): RotateRight, RotateRight, RotateRight, MoveAhead, repeated, with Done
  as soon as the target is detected within reach. Its heading changes by 135 degrees between
  moves, so it drifts about the room in short hops while looking in every direction; it never
  aims at anything. Whatever it scores is the share of the benchmark that the success rule,
  the room sizes and the episode lengths give away: on zs-18-4 31.9% SR / 21.9 SPL on the
  test classes and 48.1 / 35.6 on the train classes (L >= 1), nearly all of it from episodes
  that start within 4 actions of the target (100% SR at L = 1, 0% at L >= 10; 7.3 / 9.1% SR
  at L >= 5). Without the distances (Done on the first sight of the target) it drops to 22.6
  and 32.8% SR.
- `approach` (`ApproachAgent`): the same Done rule, plus the obvious use of the target's box:
  turn toward it when its centre lies more than half a turn's width off the image centre,
  otherwise MoveAhead; look down (up) when the box is cut by the bottom (top) edge of the
  image. A MoveAhead that changed nothing in the observation was blocked (a blocked move
  leaves the agent in place, and the same state always shows the same detections); then it
  turns right and, while approaching, side-steps two moves before aiming again. With the
  target not in view it sweeps: a turn in place at the horizon (seven RotateLefts, which show
  all eight headings and leave it facing a new one), then four MoveAheads (1 m), and again.
  Sweeping also looking down 30 degrees, or only looking down, did not help on the val
  episodes (SR within a point, or 2-4 points lower): the camera's 90-degree field of view
  already reaches 45 degrees below the horizon. On zs-18-4 it scores 84.8 / 62.5 (test
  classes) and 89.0 / 67.6 (train classes), 77.4 and 79.8% SR at L >= 5: what a learned
  policy that sees the target's box and distance should at least match.

Both implement `act` (one episode, after `reset`) and `act_batch` (many slots, `first` marking
the slots whose episode begins), which act identically.
"""

from __future__ import annotations

import math

import numpy as np

from cirn_mj.render.sim import IMAGE_SIZE
from cirn_mj.spec.rules import (DONE, LOOK_DOWN, LOOK_UP, MOVE_AHEAD, ROTATE_LEFT, ROTATE_RIGHT,
                                within_reach)


def target_in_reach(class_id, distance, count, target) -> np.ndarray:
    """Per slot of a batch: a detection of the target class within reach (`rules.within_reach`)."""
    class_id = np.asarray(class_id)
    real = np.arange(class_id.shape[1]) < np.asarray(count).reshape(-1, 1)
    is_target = class_id == np.asarray(target).reshape(-1, 1)
    return (real & is_target & within_reach(distance)).any(axis=1)


def _as_batch(observation: dict) -> dict:
    """One observation as a batch of one (only the keys these agents read)."""
    return {"count": np.array([int(observation["count"])]),
            "target": np.array([int(observation["target"])]),
            **{k: np.asarray(observation[k])[None] for k in ("class_id", "instance", "boxes",
                                                               "pixels", "distance")}}


class SpinAgent:
    """`spin`: three RotateRights then a MoveAhead, over and over; Done when the target is
    detected within reach (see the module docstring)."""

    PERIOD = 4  # every fourth action is a MoveAhead

    def __init__(self):
        self._steps = np.zeros(1, dtype=np.int64)

    def reset(self, task) -> None:
        self._steps = np.zeros(1, dtype=np.int64)

    def act(self, observation: dict) -> int:
        return int(self._act(_as_batch(observation), self._steps)[0])

    def act_batch(self, observations: dict, first: np.ndarray) -> np.ndarray:
        first = np.asarray(first, dtype=bool)
        if len(self._steps) != len(first):
            self._steps = np.zeros(len(first), dtype=np.int64)
        self._steps[first] = 0
        return self._act(observations, self._steps)

    def _act(self, obs: dict, steps: np.ndarray) -> np.ndarray:
        done = target_in_reach(obs["class_id"], obs["distance"], obs["count"], obs["target"])
        ahead = steps % self.PERIOD == self.PERIOD - 1
        actions = np.where(done, DONE, np.where(ahead, MOVE_AHEAD, ROTATE_RIGHT))
        steps += 1
        return actions.astype(np.int64)


class _Approacher:
    """One episode of `approach`: what it remembers between steps."""

    SWEEP_TURNS = 7  # RotateLefts per sweep: all eight headings seen, a new one faced after
    WALK = 4  # MoveAheads between sweeps (1 m)
    # A 45-degree turn shifts a point near the image centre by about half the image width;
    # turning pays when the box centre lies more than half of that off the centre.
    MARGIN = 0.5 * IMAGE_SIZE * math.tan(math.radians(22.5))

    def __init__(self):
        self.looking_down = False  # episodes start at horizon 0; the agent tracks its looks
        self.routine: list[int] = []  # the rest of the current sweep-and-walk
        self.sidestep: list[int] = []  # moves left of a side-step around an obstacle
        self.last_action: int | None = None
        self.last_view: tuple | None = None

    def act(self, obs: dict, row: int) -> int:
        n = int(obs["count"][row])
        view = (n, obs["instance"][row, :n].tobytes(), obs["boxes"][row, :n].tobytes(),
                obs["pixels"][row, :n].tobytes(), obs["distance"][row, :n].tobytes())
        # A blocked move leaves the agent where it was, and a state always shows the same
        # detections; a move that changed nothing was blocked (or nothing is in view either
        # way, where turning away is as good).
        blocked = self.last_action == MOVE_AHEAD and view == self.last_view
        self.last_view = view
        action = self._choose(obs, row, n, blocked)
        if action == LOOK_DOWN:
            self.looking_down = True
        elif action == LOOK_UP:
            self.looking_down = False
        self.last_action = action
        return action

    def _choose(self, obs, row, n, blocked) -> int:
        target = obs["class_id"][row, :n] == int(obs["target"][row])
        if (target & within_reach(obs["distance"][row, :n])).any():
            return DONE
        if blocked:
            # Toward the target: turn and side-step two moves, then aim again. Sweeping:
            # turn, and go on with the walk in the new direction.
            self.sidestep = [MOVE_AHEAD, MOVE_AHEAD] if target.any() else []
            return ROTATE_RIGHT
        if self.sidestep:
            return self.sidestep.pop(0)
        if target.any():
            return self._aim(obs["boxes"][row, :n][target], obs["pixels"][row, :n][target])
        if not self.routine:
            self.routine = self._next_sweep()
        return self.routine.pop(0)

    def _aim(self, boxes: np.ndarray, pixels: np.ndarray) -> int:
        x1, y1, x2, y2 = (int(v) for v in boxes[int(np.argmax(pixels))])  # the most visible one
        if self.last_action not in (LOOK_DOWN, LOOK_UP):  # never two looks in a row
            if y2 >= IMAGE_SIZE and y1 > 0 and not self.looking_down:
                return LOOK_DOWN
            if y1 <= 0 and y2 < IMAGE_SIZE and self.looking_down:
                return LOOK_UP
        centre, middle = 0.5 * (x1 + x2), 0.5 * IMAGE_SIZE
        if not x1 <= middle < x2 and abs(centre - middle) > self.MARGIN:
            return ROTATE_LEFT if centre < middle else ROTATE_RIGHT
        return MOVE_AHEAD

    def _next_sweep(self) -> list[int]:
        """A turn in place at the horizon (looking up first if an approach left it looking
        down), then a walk of `WALK` moves."""
        look = [LOOK_UP] if self.looking_down else []
        return look + [ROTATE_LEFT] * self.SWEEP_TURNS + [MOVE_AHEAD] * self.WALK


class ApproachAgent:
    """`approach`: sweep the room, aim at the target's box and walk to it, side-step when
    blocked, Done within reach (see the module docstring)."""

    def __init__(self):
        self._slots: list[_Approacher] = [_Approacher()]

    def reset(self, task) -> None:
        self._slots = [_Approacher()]

    def act(self, observation: dict) -> int:
        return self._slots[0].act(_as_batch(observation), 0)

    def act_batch(self, observations: dict, first: np.ndarray) -> np.ndarray:
        first = np.asarray(first, dtype=bool)
        if len(self._slots) != len(first):
            self._slots = [_Approacher() for _ in first]
        for i in np.flatnonzero(first):
            self._slots[i] = _Approacher()
        obs = {k: np.asarray(observations[k]) for k in ("count", "target", "class_id", "instance",
                                                          "boxes", "pixels", "distance")}
        return np.array([slot.act(obs, i) for i, slot in enumerate(self._slots)], dtype=np.int64)


__all__ = ["ApproachAgent", "SpinAgent", "target_in_reach"]
