"""`VectorObjectNavEnv`: N cached episodes stepped at once in numpy, for training.

It plays by the same rules as `ObjectNavEnv`, the same functions of `cirn_mj.rules` (tested
against it): the same transitions, the same observations (fixed-size detection arrays, at
most `MAX_DETECTIONS` per view), the same reward, success, termination and truncation. Everything an episode can need is put in
flat tables over all states of all its scenes when it is built:

- `next_state` (all states x 5), scenes' state ids shifted to one global range;
- every state's detections, flat with offsets (observations are gathered per step);
- per (state, target): the best similarity to the target among the classes in view, whether
  Done succeeds, and the distance to the nearest goal.

Finished episodes are reset in the same `step` call (gymnasium's "same-step" autoreset):
`terminated` / `truncated` / `info["success"]` describe the step that ended the old
episode, while the observation returned is the new episode's first. New episodes are drawn
as `ObjectNavEnv.reset` draws them: a scene uniformly (among those holding an allowed,
findable target), a target class uniformly among the allowed ones present in it, a start
uniformly among the states `NavGraph.start_states` allows under the start rule. With
`autoreset=False` (evaluation) ended episodes are left as they are until `set_episodes`
starts new ones in their slots.
"""

from __future__ import annotations

import numpy as np

from cirn_mj import rules
from cirn_mj.embeddings import load_embeddings
from cirn_mj.errors import CirnError
from cirn_mj.navcache import load_scene_cache
from cirn_mj.navgraph import DEFAULT_START_RULE, UNREACHABLE, check_start_rule
from cirn_mj.perception import as_perception
from cirn_mj.rules import MAX_DETECTIONS, episode_length
from cirn_mj.taxonomy import CLASS_ID, TARGETS, VOCABULARY


class VectorObjectNavEnv:
    """`num_envs` cached episodes on `scenes`, stepped together (see the module docstring).

    `reset(seed)` starts new episodes in every slot; `step(actions)` takes one action per
    slot and returns (observations, rewards, terminated, truncated, info) as arrays over
    slots; `set_episodes` places given episodes in given slots (evaluation, tests).
    Observations are dicts of arrays with a leading slot axis, as `ObjectNavEnv`'s stacked."""

    def __init__(self, scenes, num_envs: int, max_steps: int | None = None, targets=None,
                 seed: int | None = None, embeddings=None, cache_directory=None,
                 start_rule: str = DEFAULT_START_RULE, autoreset: bool = True, perception="gt"):
        """`targets`: allowed target classes per room type (a dict, e.g. a class split's
        `train`), or None for every target class (taxonomy.TARGETS); a scene lacking some of them plays
        the others (one lacking all is never drawn, but `set_episodes` may still use it).
        `max_steps`: episode length (None: the evaluation lengths, 100 or 200 by room type;
        or a dict from room type to length). `perception`: what the agents observe
        (`cirn_mj.perception`, "gt" or e.g. "noisy:3"); rewards and success stay ground truth."""
        if num_envs < 1:
            raise CirnError(f"num_envs must be at least 1, got {num_envs}")
        self.num_envs = int(num_envs)
        self.scenes = list(scenes)
        self.start_rule = check_start_rule(start_rule)
        self.autoreset = bool(autoreset)
        self.perception = as_perception(perception)
        targets = dict(TARGETS if targets is None else targets)
        embeddings = embeddings or load_embeddings()
        self.rng = np.random.default_rng(seed)
        # The target classes in play, and each class's similarity to each of them.
        self.target_classes = sorted({CLASS_ID[c] for cs in targets.values() for c in cs})
        if not self.target_classes:
            raise CirnError("no target classes given")
        t_index = {c: i for i, c in enumerate(self.target_classes)}
        sim = np.stack([embeddings.similarities(VOCABULARY[c], VOCABULARY)
                        for c in self.target_classes]).astype(np.float32)  # (T, V)
        n_t = len(self.target_classes)

        offsets, nxt, det_parts, view_sim, goal, dist = [0], [], [], [], [], []
        scene_targets, start_lists, self.graphs = [], [], []
        self.scene_max_steps = np.empty(len(self.scenes), dtype=np.int32)
        # One cache at a time, kept only as the compact rows below: thousands of rooms fit.
        for k, name in enumerate(self.scenes):
            cache = load_scene_cache(name, cache_directory)
            g = cache.graph
            self.graphs.append(g)  # per scene, in `scenes` order
            base = offsets[-1]
            nxt.append((g.next_state + base).astype(self._state_dtype(base + g.n_states)))
            offsets.append(base + g.n_states)
            inst, boxes, pixels, distance, det_offsets = self._truncated_detections(cache)
            counts = np.diff(det_offsets)
            cls = g.instance_class[inst]
            det_parts.append((self._detection_rows(cls, inst, boxes, pixels, distance), counts))
            # Best similarity in view, per state and target (-inf: nothing in view).
            vs = np.stack([rules.best_similarity(sim[ti], cls, det_offsets) for ti in range(n_t)],
                          axis=1) if n_t else np.zeros((g.n_states, 0), np.float32)
            view_sim.append(vs)
            gl = np.zeros((g.n_states, n_t), dtype=bool)
            dd = np.full((g.n_states, n_t), UNREACHABLE, dtype=np.int32)
            allowed = [t for t in targets.get(cache.scene.room_type, ()) if CLASS_ID[t] in g.instance_class]
            rows = np.repeat(np.arange(g.n_states), counts)  # the state of each detection
            for c in allowed:
                ti = t_index[CLASS_ID[c]]
                gl[:, ti] = rules.views_seeing(cls, distance, rows, g.n_states, CLASS_ID[c])
                dd[:, ti] = g.distances_to(gl[:, ti])
            goal.append(gl)
            dist.append(dd.astype(np.int16) if dd.max(initial=0) < np.iinfo(np.int16).max else dd)
            valid = [(t_index[CLASS_ID[c]],
                      g.start_states(dd[:, t_index[CLASS_ID[c]]], self.start_rule) + base)
                     for c in allowed]
            valid = [(ti, s) for ti, s in valid if len(s)]
            scene_targets.append([ti for ti, _ in valid])
            start_lists.append([s for _, s in valid])
            self.scene_max_steps[k] = episode_length(max_steps, cache.scene.room_type)

        self.state_offsets = np.array(offsets, dtype=np.int64)
        self.next_state = _concatenate(nxt)
        self.view_sim = _concatenate(view_sim)
        self.goal = _concatenate(goal)
        self.dist = _concatenate(dist)
        self._flatten_detections(det_parts)
        # Episode draws: per scene its targets; per (scene, target) its starts, flat.
        self._n_targets = np.array([len(t) for t in scene_targets], dtype=np.int64)
        self._drawable = np.flatnonzero(self._n_targets > 0)
        if not len(self._drawable):
            raise CirnError(f"none of the {len(self.scenes)} scenes holds a findable target among "
                            f"{targets}")
        width = int(self._n_targets.max())
        self._targets_of = np.zeros((len(self.scenes), width), dtype=np.int64)
        self._start_off = np.zeros((len(self.scenes), width), dtype=np.int64)
        self._start_cnt = np.zeros((len(self.scenes), width), dtype=np.int64)
        flat, pos = [], 0
        for k, (ts, ss) in enumerate(zip(scene_targets, start_lists)):
            for j, (ti, s) in enumerate(zip(ts, ss)):
                self._targets_of[k, j] = ti
                self._start_off[k, j], self._start_cnt[k, j] = pos, len(s)
                flat.append(s)
                pos += len(s)
        self._starts = _concatenate(flat)
        self._target_ids = np.array(self.target_classes, dtype=np.int32)
        self._target_names = np.array([VOCABULARY[c] for c in self.target_classes])

        n = self.num_envs
        self.scene = np.zeros(n, dtype=np.int64)
        self.target = np.zeros(n, dtype=np.int64)  # index into target_classes
        self.state = np.zeros(n, dtype=np.int64)
        self.steps = np.zeros(n, dtype=np.int64)
        self.best_sim = np.zeros(n, dtype=np.float32)
        self.optimal = np.zeros(n, dtype=np.int64)
        self.episode_seed = np.zeros(n, dtype=np.int64)  # keys a noisy perception's noise

    # --- tables -------------------------------------------------------------------------------
    @staticmethod
    def _truncated_detections(cache):
        """The cache's flat detections, views cut by `rules.keep_most_visible` as
        `pack_detections` cuts them."""
        off = cache.det_offsets
        arrays = [cache.det_instance, cache.det_boxes, cache.det_pixels, cache.det_distance]
        keep = rules.keep_most_visible(cache.det_pixels, off)
        if keep is None:
            return (*arrays, off)
        counts = np.diff(off)
        new_counts = np.add.reduceat(keep.astype(np.int64), off[:-1]) * (counts > 0)
        return (*(x[keep] for x in arrays), np.concatenate([[0], np.cumsum(new_counts)]))

    # A detection's row: class, instance, x1, y1, x2, y2 as int16, then its pixel count
    # (int32) and distance (float32) each as two int16 halves. 20 bytes instead of 32 with
    # every value exact; a step gathers each slot with one row copy and splits the row.
    ROW = 10

    @staticmethod
    def _state_dtype(n_states: int):
        return np.int32 if n_states < np.iinfo(np.int32).max else np.int64

    @classmethod
    def _detection_rows(cls_, classes, inst, boxes, pixels, distance) -> np.ndarray:
        rows = np.empty((len(inst), cls_.ROW), dtype=np.int16)
        rows[:, 0] = classes
        rows[:, 1] = inst
        rows[:, 2:6] = boxes
        rows[:, 6:8] = np.ascontiguousarray(pixels, dtype=np.int32).view(np.int16).reshape(-1, 2)
        rows[:, 8:10] = np.ascontiguousarray(distance, dtype=np.float32).view(np.int16).reshape(-1, 2)
        return rows

    def _flatten_detections(self, parts) -> None:
        counts = [c for _, c in parts]
        shift = int(sum(int(c.sum()) for c in counts))
        self.det_count = _concatenate(counts).astype(np.int32)
        self.det_offset = np.concatenate([[0], np.cumsum(self.det_count[:-1], dtype=np.int64)])
        # A last all-padding row (class and instance -1) is what every empty slot reads.
        pad = self._detection_rows(np.array([-1]), np.array([-1]), np.zeros((1, 4)), np.zeros(1), np.zeros(1))
        self._records = _concatenate([rows for rows, _ in parts] + [pad])
        parts.clear()
        self._pad_row = shift
        # Observations are as wide as the busiest view of these scenes (at most
        # MAX_DETECTIONS, as in ObjectNavEnv), plus room for the most false positives a noisy
        # perception model can add to it: then no view is ever cut that ObjectNavEnv's 48
        # slots would keep. Slots past `count` are padding in both. The ground truth is
        # gathered only as wide as the busiest view; the perception model widens it.
        busiest = max(1, int(self.det_count.max(initial=0)))
        self.max_detections = int(min(MAX_DETECTIONS, busiest + self.perception.max_false_positives))
        self._gather_width = int(min(MAX_DETECTIONS, busiest))
        self._arange_k = np.arange(self._gather_width)

    # --- API ----------------------------------------------------------------------------------
    def reset(self, seed: int | None = None):
        if seed is not None:
            self.rng = np.random.default_rng(seed)
        self._new_episodes(np.ones(self.num_envs, dtype=bool))
        return self._observe(), self._info(np.zeros(self.num_envs, dtype=bool))

    def step(self, actions):
        actions = rules.check_actions(actions, self.num_envs)
        self.steps += 1
        self.state[:] = rules.next_states(self.next_state, self.state, actions)
        here = (self.state, self.target)
        reward, success, terminated, truncated, self.best_sim = rules.judge_steps(
            actions, self.goal[here], self.view_sim[here], self.best_sim, self.steps,
            self.scene_max_steps[self.scene])
        info = self._info(success)
        ended = terminated | truncated
        if self.autoreset and ended.any():
            self._new_episodes(ended)
        return self._observe(), reward, terminated, truncated, info

    # --- pieces -------------------------------------------------------------------------------
    def _new_episodes(self, which: np.ndarray) -> None:
        idx = np.flatnonzero(which)
        n = len(idx)
        scene = self._drawable[self.rng.integers(len(self._drawable), size=n)]
        j = (self.rng.random(n) * self._n_targets[scene]).astype(np.int64)
        pick = (self.rng.random(n) * self._start_cnt[scene, j]).astype(np.int64)
        self.scene[idx] = scene
        self.target[idx] = self._targets_of[scene, j]
        self.state[idx] = self._starts[self._start_off[scene, j] + pick]
        self.steps[idx] = 0
        self.best_sim[idx] = self.view_sim[self.state[idx], self.target[idx]]
        self.optimal[idx] = self.dist[self.state[idx], self.target[idx]] + 1
        if not self.perception.identity:  # drawn only then: gt runs keep their random stream
            self.episode_seed[idx] = self.rng.integers(2**31, size=n)

    def set_episodes(self, scene, target_class, state, slots=None, episode_seed=None) -> None:
        """Start episodes at given (scene index, target class id, global state) in `slots`
        (default: all, in order) — for replaying given episodes in tests and evaluation;
        `episode_seed` keys a noisy perception's noise (as `ObjectNavEnv`'s reset option)."""
        slots = np.arange(self.num_envs) if slots is None else np.asarray(slots, dtype=np.int64)
        t_index = {c: i for i, c in enumerate(self.target_classes)}
        try:
            target = [t_index[int(c)] for c in np.atleast_1d(target_class)]
        except KeyError as error:
            raise CirnError(f"target class id {error.args[0]} is not one this env was built "
                            f"for ({', '.join(self._target_names)})") from None
        self.scene[slots] = scene
        self.target[slots] = target
        self.state[slots] = state
        self.steps[slots] = 0
        self.episode_seed[slots] = 0 if episode_seed is None else episode_seed
        self.best_sim[slots] = self.view_sim[self.state[slots], self.target[slots]]
        self.optimal[slots] = self.dist[self.state[slots], self.target[slots]] + 1

    def observe(self) -> dict:
        """The current observations of every slot (what `reset` and `step` return)."""
        return self._observe()

    def _observe(self) -> dict:
        count = np.minimum(self.det_count[self.state], self._gather_width)
        slot = self.det_offset[self.state][:, None] + self._arange_k
        slot[self._arange_k >= count[:, None]] = self._pad_row
        rec = np.take(self._records, slot, axis=0)  # (N, K, ROW) int16
        obs = {"count": count.astype(np.int64), "class_id": rec[..., 0].astype(np.int32),
               "instance": rec[..., 1].astype(np.int32), "boxes": rec[..., 2:6].astype(np.int32),
               "pixels": np.ascontiguousarray(rec[..., 6:8]).view(np.int32)[..., 0],
               "distance": np.ascontiguousarray(rec[..., 8:10]).view(np.float32)[..., 0],
               "target": self._target_ids[self.target],
               "target_name": self._target_names[self.target]}
        if self.perception.identity:
            return obs
        local = self.state - self.state_offsets[self.scene]  # the scene's own state id, as ObjectNavEnv's
        return self.perception.apply(obs, self.episode_seed, self.steps, local, width=self.max_detections)

    def _info(self, success: np.ndarray) -> dict:
        return {"success": success, "scene": self.scene.copy(), "state": self.state.copy(),
                "steps": self.steps.copy(), "optimal_length": self.optimal.copy(),
                "distance_to_goal": self.dist[self.state, self.target].astype(np.int32)}

    def local_state(self, global_state: int) -> tuple[int, int]:
        """(scene index, the scene's own state id) of a global state id."""
        k = int(np.searchsorted(self.state_offsets, global_state, side="right") - 1)
        return k, int(global_state - self.state_offsets[k])


def _concatenate(parts: list) -> np.ndarray:
    """`np.concatenate(parts)`, emptying `parts` as it copies, so that the pieces and the
    whole are not held at once (over thousands of rooms the tables take gigabytes)."""
    if not parts:
        return np.zeros(0)
    first = parts[0]
    out = np.empty((sum(len(p) for p in parts), *first.shape[1:]), dtype=np.result_type(*parts))
    at = 0
    for i in range(len(parts)):
        piece, parts[i] = parts[i], None
        out[at:at + len(piece)] = piece
        at += len(piece)
        del piece
    parts.clear()
    return out
