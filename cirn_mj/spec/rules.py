"""The task's rules, in one place: actions, success, reward, the detection cut and episode lengths.

Every part that plays the task calls these definitions: `ObjectNavEnv` (one episode, online
or cached), `VectorObjectNavEnv` (thousands at once, for training and evaluation), the
navigation cache (which states a target is visible from), the eval runner and the viewer.
A perception or motion model that changes what the agent sees or where it goes plugs in
around them; the rules themselves say what counts (docs/design.md, "The task's rules").

The functions work on numpy arrays so that the single env (one view, one episode) and the
vector env (flat tables over many views, many episodes) share them. Where the single env calls
with plain scalars (one action, one view), a function takes a scalar path that computes the
same thing without numpy's per-call overhead (a few microseconds a call, which would triple
the cost of a cached step); `tests/test_rules.py` checks both paths agree.

- **Actions** (6): MoveAhead (0.25 m on the grid), RotateLeft, RotateRight (45 degrees),
  LookUp, LookDown (horizon 0 or 30 degrees down), Done. Done never moves the agent and always
  ends the episode; a blocked move or a look past the limits is a no-op (the navigation
  graph's transition table says where each action leads).
- **Success**: Done while an instance of the target class is *detected* (at least
  `MIN_PIXELS` visible pixels) within `SUCCESS_DISTANCE` of the camera (to the closest point
  of the instance's box). Distances are float32 in observations and caches; the test is
  decided on float32 everywhere, so online and cached, single and vector envs agree even at
  exactly 1.5 m.
- **Reward**: +5 on success; -0.01 on every other step (a failed Done too), except that a
  move on which the best cosine similarity to the target among the classes seen so far
  rises earns +0.1 x that new best instead. The reset view sets the starting best.
- **Detections per view**: at most `MAX_DETECTIONS`; a busier view keeps those with the most
  pixels (ties: the lower instance index), in instance order.
- **Episode length**: 100 actions at evaluation, 200 in living rooms; 30 in training.
"""

from __future__ import annotations

import numpy as np
from gymnasium.error import InvalidAction

from cirn_mj.core.errors import CirnError

# --- actions -----------------------------------------------------------------------------------
ACTIONS = ("MoveAhead", "RotateLeft", "RotateRight", "LookUp", "LookDown", "Done")
MOVE_AHEAD, ROTATE_LEFT, ROTATE_RIGHT, LOOK_UP, LOOK_DOWN, DONE = range(len(ACTIONS))
N_ACTIONS = len(ACTIONS)
ALLOWED_ACTIONS = f"allowed: 0..{N_ACTIONS - 1} ({', '.join(ACTIONS)})"


class BadAction(CirnError, InvalidAction):
    """An action that is not an integer in 0..5."""


def as_action(action) -> int | None:
    """`action` as an int when it is one of the six (a Python or numpy integer, or a 0-d
    integer array; not a bool), else None."""
    if isinstance(action, (bool, np.bool_)):
        return None
    if isinstance(action, np.ndarray):
        if action.shape != () or not np.issubdtype(action.dtype, np.integer):
            return None
    elif not isinstance(action, (int, np.integer)):
        return None
    action = int(action)
    return action if 0 <= action < N_ACTIONS else None


def bad_action_message(action) -> str:
    """One sentence saying that `action` is not an action, and what is."""
    return f"action {action!r} is not an action; {ALLOWED_ACTIONS}"


def check_action(action) -> int:
    """`action` as an int, or `BadAction` naming it and the allowed values."""
    checked = as_action(action)
    if checked is None:
        raise BadAction(bad_action_message(action))
    return checked


def invalid_actions(actions: np.ndarray) -> np.ndarray:
    """Per entry of an integer array: not one of the six actions."""
    return (actions < 0) | (actions >= N_ACTIONS)


def check_action_shape(actions, n: int) -> np.ndarray:
    """`actions` as an int64 array when it is `n` integers (of any value: `invalid_actions`
    says which are not actions), or `BadAction` saying what it is instead."""
    actions = np.asarray(actions)
    if actions.shape != (n,) or not np.issubdtype(actions.dtype, np.integer):
        raise BadAction(f"actions must be {n} integers; got shape {actions.shape} of "
                        f"{actions.dtype}; {ALLOWED_ACTIONS}")
    return actions.astype(np.int64, copy=False)


def check_actions(actions, n: int) -> np.ndarray:
    """`n` actions as an int64 array, or `BadAction` naming the first bad one."""
    actions = check_action_shape(actions, n)
    bad = invalid_actions(actions)
    if bad.any():
        raise BadAction(bad_action_message(int(actions[bad][0])))
    return actions


def _scalar(value) -> bool:
    """A Python or numpy scalar rather than an array or a sequence (cheaper than np.ndim)."""
    return not hasattr(value, "__len__")


def next_states(next_state: np.ndarray, state, action) -> np.ndarray:
    """Where `action` leads from `state` by the transition table (states x 5 moving
    actions); Done stays put."""
    if _scalar(action):
        return state if action == DONE else int(next_state[state, action])
    state, action = np.asarray(state), np.asarray(action)
    moved = next_state[state, np.minimum(action, DONE - 1)]
    return np.where(action == DONE, state, moved)


# --- success -----------------------------------------------------------------------------------
MIN_PIXELS = 16  # fewest visible pixels for an instance to count as detected (and for success)
SUCCESS_DISTANCE = 1.5  # metres from the camera to the closest point of the instance's AABB
SUCCESS_DISTANCE_F32 = np.float32(SUCCESS_DISTANCE)


def within_reach(distance) -> np.ndarray:
    """Per detection: close enough for success (decided on float32 distances)."""
    return np.asarray(distance).astype(np.float32, copy=False) <= SUCCESS_DISTANCE_F32


def sees_target(class_id, distance, target_id: int) -> bool:
    """Done would succeed in this view: a detection of `target_id` within reach. `class_id`
    and `distance` are one view's detections (already at least `MIN_PIXELS` pixels each)."""
    return bool(((np.asarray(class_id) == target_id) & within_reach(distance)).any())


def view_sees_target(class_id, pixels, distance, target_id: int) -> bool:
    """`sees_target` on a view's detections as the detector gives them (any number): cut
    first by `keep_most_visible`, as the agent's observation is."""
    keep = keep_most_visible(pixels, [0, len(class_id)])
    if keep is not None:
        class_id, distance = np.asarray(class_id)[keep], np.asarray(distance)[keep]
    return sees_target(class_id, distance, target_id)


def views_seeing(class_id, distance, view_of, n_views: int, target_id: int) -> np.ndarray:
    """`sees_target` for many views at once: detections flat, `view_of` the view of each."""
    out = np.zeros(n_views, dtype=bool)
    out[np.asarray(view_of)[(np.asarray(class_id) == target_id) & within_reach(distance)]] = True
    return out


# --- reward ------------------------------------------------------------------------------------
SUCCESS_REWARD = 5.0
STEP_PENALTY = -0.01
SHAPING_SCALE = 0.1
NOTHING_IN_VIEW = -np.inf  # the best similarity of a view with no detections


def best_similarity(similarity: np.ndarray, class_id, offsets) -> np.ndarray:
    """Per view, the highest similarity to the target among the classes in it
    (`NOTHING_IN_VIEW` for an empty view), float32. `similarity` is indexed by class id;
    detections are flat with `offsets` (views + 1) bounding each view's."""
    if len(offsets) == 2:  # one view
        a, b = offsets
        if b == a:
            return np.array([NOTHING_IN_VIEW], dtype=np.float32)
        return similarity[class_id[a:b]].max(keepdims=True).astype(np.float32, copy=False)
    offsets = np.asarray(offsets)
    counts = np.diff(offsets)
    out = np.full(len(counts), NOTHING_IN_VIEW, dtype=np.float32)
    nonempty = counts > 0
    if nonempty.any():
        values = np.asarray(similarity, dtype=np.float32)[np.asarray(class_id)]
        out[nonempty] = np.maximum.reduceat(values, offsets[:-1][nonempty])
    return out


def judge_steps(action, sees, view_best, best_so_far, steps, max_steps, dtype=np.float32):
    """The outcome of steps just taken, as arrays over episodes: `action` taken, whether the
    view now seen `sees` the target, its best similarity `view_best`, the episode's best
    before the step, the actions taken so far (this one included) and the episode's length.
    Returns (reward, success, terminated, truncated, new best float32), arrays, or Python
    scalars (the new best a float32) when `action` is a scalar. Rewards are
    computed in `dtype`: float32 for the vector env's training batches, float64 where a
    single env hands gymnasium a Python float (-0.01 exactly, not its float32 neighbour)."""
    if _scalar(action):
        return _judge_one_step(action, sees, view_best, best_so_far, steps, max_steps, dtype)
    done = np.asarray(action) == DONE
    view_best = np.asarray(view_best, dtype=np.float32)
    best_so_far = np.asarray(best_so_far, dtype=np.float32)
    success = done & np.asarray(sees, dtype=bool)
    rises = ~done & (view_best > best_so_far)
    reward = np.where(rises, dtype(SHAPING_SCALE) * view_best.astype(dtype), dtype(STEP_PENALTY))
    reward = reward.astype(dtype, copy=False)
    reward[success] = SUCCESS_REWARD
    best = np.where(done, best_so_far, np.maximum(best_so_far, view_best))
    truncated = ~done & (np.asarray(steps) >= np.asarray(max_steps))
    return reward, success, done, truncated, best


def _judge_one_step(action, sees, view_best, best_so_far, steps, max_steps, dtype):
    """`judge_steps` for one episode given as scalars: the same outcome as Python scalars."""
    done = action == DONE
    view_best, best_so_far = np.float32(view_best), np.float32(best_so_far)
    success = bool(done and sees)
    if success:
        reward = SUCCESS_REWARD
    elif not done and view_best > best_so_far:
        reward = float(dtype(SHAPING_SCALE) * dtype(view_best))
    else:
        reward = float(dtype(STEP_PENALTY))
    best = best_so_far if done else max(best_so_far, view_best)
    return reward, success, bool(done), bool(not done and steps >= max_steps), np.float32(best)


# --- detections per view -----------------------------------------------------------------------
MAX_DETECTIONS = 48


def keep_most_visible(pixels, offsets, k: int = MAX_DETECTIONS) -> np.ndarray | None:
    """Which detections to keep (a bool mask over the flat detections) when views with more
    than `k` keep the `k` with most pixels, ties to the earlier; None when no view has more.

    The cut itself is compiled (`cut_kernel.most_visible`), because the noisy perception
    model applies the same cut inside its kernel: one implementation for both. Imported
    here, not at the top, so that a run whose views are never busy does not load numba."""
    if len(offsets) == 2 and offsets[1] - offsets[0] <= k:  # one view, not too busy
        return None
    offsets = np.asarray(offsets, dtype=np.int64)
    if np.diff(offsets).max(initial=0) <= k:
        return None
    from cirn_mj.spec.cut_kernel import cut_views

    pixels = np.ascontiguousarray(pixels)
    keep = np.ones(len(pixels), dtype=bool)
    cut_views(pixels, offsets, int(k), keep)
    return keep


# --- episode lengths ---------------------------------------------------------------------------
TRAIN_STEPS = 30
EVAL_STEPS = {"default": 100, "living_room": 200}


def eval_steps(room_type: str) -> int:
    """Evaluation episode length: 100 actions, 200 in living rooms."""
    return EVAL_STEPS.get(room_type, EVAL_STEPS["default"])


def episode_length(max_steps, room_type: str) -> int:
    """An episode's length from a `max_steps` setting: None (the evaluation lengths), an
    int, or a dict from room type to int (room types it lacks: the evaluation length)."""
    if max_steps is None:
        return eval_steps(room_type)
    if isinstance(max_steps, dict):
        return int(max_steps.get(room_type) or eval_steps(room_type))
    if isinstance(max_steps, bool) or not isinstance(max_steps, (int, np.integer)) or max_steps < 1:
        raise CirnError(f"max_steps must be a positive integer, got {max_steps!r}")
    return int(max_steps)
