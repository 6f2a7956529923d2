"""What the agent of a record observed, and where it was: replayed exactly for the viewer.

A run's perception model (`run.json`'s `"perception"`: "gt" or "noisy:S") turns each view's
ground-truth detections into the agent's observation (`cirn_mj.robustness.perception`). Its noise is a
pure function of the episode's seed, the step and the view's state id, so the viewer
recomputes the observation from the record alone: the ground truth packed as the env packs it
(`env.pack_detections`), then `load_perception(spec).apply_one(obs, episode_seed, step, state)`
as `ObjectNavEnv._observe` calls it (step = the actions taken so far, state = the record's
state id of that view).

The episode seed is the eval runner's per-episode seed (`runner.specs_for`): episode `i` of a
group (record id `<group>-<iiii>`) of a suite with seed `seed` got
`SeedSequence([seed, i]).generate_state(1)[0]` (`episode_seed`).

A record of a run under a continuous motion model (`run.json`'s `"motion"`: "noisy" or
"physics") carries `poses`, one `[x, y, heading_deg, horizon_deg]` per state; its views are
rendered at those poses instead of being read from the navigation cache (`record_poses`).
A physics run's record also carries `objects`, the track of each body the agent could push:
`{body: ((step, x, y, z, qw, qx, qy, qz), ...)}`, an entry at step 0 and one whenever the
body moved; the body's world pose at step k is its latest entry with step <= k
(`object_poses_at`). The viewer draws the body there, in the ego views and in the room.

The record's run settings are read with `getattr` (`perception`, `poses`, `objects`), so records without
them (ground-truth, grid runs) are what they always were.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from cirn_mj.core.errors import CirnError
from cirn_mj.render.sim import Pose
from cirn_mj.robustness.perception import FALSE_POSITIVE, is_false_positive

GROUND_TRUTH = "gt"


def record_perception(record) -> str:
    """The perception model the record's run observed with ("gt" when it says none)."""
    return str(getattr(record, "perception", None) or GROUND_TRUTH)


def record_poses(record) -> list[Pose] | None:
    """The record's continuous poses, one per state, or None for a grid episode (whose poses
    are its states')."""
    poses = getattr(record, "poses", None)
    if poses is None:
        return None
    try:
        out = [Pose(*(float(v) for v in p)) for p in poses]
    except (TypeError, ValueError):
        raise CirnError(f"episode {record.id} has malformed poses; each must be [x, y, heading "
                        "degrees, horizon degrees]") from None
    if len(out) != len(record.states):
        raise CirnError(f"episode {record.id} has {len(out)} poses for {len(record.states)} states; "
                        "expected one pose per state")
    if not np.isfinite([(p.x, p.y, p.heading_deg, p.horizon_deg) for p in out]).all():
        raise CirnError(f"episode {record.id} has a pose that is not finite")
    return out


ObjectPose = tuple[np.ndarray, np.ndarray]  # world position (3,), quaternion w, x, y, z (4,)


def record_objects(record) -> dict[str, np.ndarray] | None:
    """The record's object tracks, body -> (m, 8) array of [step, x, y, z, qw, qx, qy, qz] rows in
    step order, or None when it has none (grid and noisy motion)."""
    objects = getattr(record, "objects", None)
    if not objects:
        return None
    out = {}
    for body, track in objects.items():
        try:
            rows = np.array([[float(v) for v in entry] for entry in track], dtype=np.float64)
        except (TypeError, ValueError):
            rows = np.empty((0, 0))
        if rows.ndim != 2 or rows.shape[1] != 8 or len(rows) == 0:
            raise CirnError(f"episode {record.id} has a malformed track of object {body!r}; each "
                            "entry must be [step, x, y, z, qw, qx, qy, qz]")
        if not np.isfinite(rows).all() or np.any(np.linalg.norm(rows[:, 4:], axis=1) < 1e-6):
            raise CirnError(f"episode {record.id} has a pose of object {body!r} that is not finite "
                            "or not a rotation")
        steps = rows[:, 0]
        if steps[0] != 0 or np.any(np.diff(steps) < 0) or np.any(steps != np.round(steps)):
            raise CirnError(f"episode {record.id} has a track of object {body!r} whose steps are not "
                            "whole numbers rising from 0")
        out[str(body)] = rows
    return out


def object_poses_at(tracks: dict[str, np.ndarray] | None, step: int) -> dict[str, ObjectPose]:
    """Each tracked body's pose at `step`: its latest entry with step <= `step` ({} without
    tracks)."""
    if not tracks:
        return {}
    poses = {}
    for body, rows in tracks.items():
        k = int(np.searchsorted(rows[:, 0], step, side="right")) - 1
        row = rows[max(k, 0)]
        poses[body] = (row[1:4].copy(), row[4:8].copy())
    return poses


def episode_index(record_id: str) -> int:
    """The index `i` of a record id `<group>-<iiii>`, as `runner.specs_for` names episodes."""
    group, sep, index = str(record_id).rpartition("-")
    if not sep or not group or not index.isdigit():
        raise CirnError(f"episode id {record_id!r} is not of the form <group>-<index> (e.g. "
                        "test_class-0042), so its per-episode seed cannot be recomputed")
    return int(index)


def episode_seed(record_id: str, suite_seed: int) -> int:
    """The seed the eval runner gave episode `record_id` of a suite whose seed is `suite_seed`
    (`runner.specs_for`, which `evaluate.select_specs` calls with the suite's seed)."""
    from cirn_mj.eval.runner import episode_seed as seed_of

    return seed_of(suite_seed, episode_index(record_id))


def suite_seed(name: str) -> int:
    """The seed of the suite named `name` (`load_suite(name).seed`)."""
    from cirn_mj.tasks import load_suite

    if not name:
        raise CirnError("the episode belongs to no suite, so the seed of its perception noise "
                        "cannot be recomputed; view it from the results folder `cirn-mj eval` wrote")
    try:
        return int(load_suite(name).seed)
    except CirnError as error:
        raise CirnError(f"suite {name!r} of the episode is not found ({error}), and its noisy "
                        "perception depends on the suite's seed") from None


@dataclass(frozen=True)
class ViewDetections:
    """One view's detections in observation order: `instance` (scene instance index, or
    `FALSE_POSITIVE` for a false positive), class ids, boxes (x1, y1, x2, y2; x2, y2
    exclusive), visible pixels, distance (float32 metres)."""

    instance: np.ndarray
    class_id: np.ndarray
    boxes: np.ndarray
    pixels: np.ndarray
    distance: np.ndarray

    @classmethod
    def of_observation(cls, obs: dict) -> ViewDetections:
        """The first `count` slots of an env observation (`pack_detections`' keys)."""
        n = int(obs["count"])
        return cls(np.asarray(obs["instance"][:n], dtype=np.int32),
                   np.asarray(obs["class_id"][:n], dtype=np.int32),
                   np.asarray(obs["boxes"][:n], dtype=np.int32).reshape(n, 4),
                   np.asarray(obs["pixels"][:n], dtype=np.int32),
                   np.asarray(obs["distance"][:n], dtype=np.float32))

    def __len__(self) -> int:
        return len(self.class_id)

    def rows(self, keep: np.ndarray) -> ViewDetections:
        return ViewDetections(self.instance[keep], self.class_id[keep], self.boxes[keep],
                              self.pixels[keep], self.distance[keep])

    @property
    def false_positive(self) -> np.ndarray:
        """(n,) bool: the detections that are false positives."""
        return is_false_positive(self.instance)

    def missing_from(self, observed: ViewDetections) -> ViewDetections:
        """The detections of this (ground-truth) view whose instance `observed` lacks."""
        return self.rows(~np.isin(self.instance, observed.instance[observed.instance >= 0]))


__all__ = ["FALSE_POSITIVE", "GROUND_TRUTH", "ObjectPose", "ViewDetections", "episode_index",
           "episode_seed", "object_poses_at", "record_objects", "record_perception", "record_poses",
           "suite_seed"]
