"""`VectorObjectNavEnv`: N cached episodes stepped at once in numpy, for training.

It plays by the same rules as `ObjectNavEnv`, the same functions of `cirn_mj.spec.rules` (tested
against it): the same transitions, the same observations (fixed-size detection arrays, at
most `MAX_DETECTIONS` per view), the same reward, success, termination and truncation. Everything an episode can need is put in
flat tables over all states of all its scenes when it is built:

- `next_state` (all states x 5), scenes' state ids shifted to one global range;
- every state's detections, flat with offsets (the perception model reads each view's
  rows where they lie, in one compiled pass: the ground truth gathered, or a noisy view);
- per (state, target the scene can be asked for): the distance to the nearest goal (Done
  succeeds exactly where it is 0) and which class in view is the most similar to the target
  (the best similarity is looked up from it). These columns are the scene's own: a room uses
  the few targets of its room type, not all of the suite's, and `_column` maps (scene,
  target) to its column. A target without one (another room type's, or absent from the
  room) is never a goal there, and its best similarity is taken from the view's detections.

Over thousands of rooms the tables take gigabytes, so they are filled room by room into
arrays grown in place (no per-room pieces that would be resident beside the whole), and the
env keeps no `NavGraph`s: `graph(k)` rebuilds one exactly from the tables when asked.

It is a `gymnasium.vector.VectorEnv`. `single_action_space` is `Discrete(6)`;
`single_observation_space` is `ObjectNavEnv`'s detection space (`cirn_mj.envs.spaces`) as
wide as this env's observations: `max_detections`, the busiest view of its scenes plus the
false positives its perception model may add, at most `MAX_DETECTIONS` (48). Padding every
view to 48 would cost a fifth of the step's speed; `count` says how many slots are real in
both envs. `observation_space` and `action_space` are the batched spaces
(`gymnasium.vector.utils.batch_space`).

Finished episodes are reset in the same `step` call (gymnasium's `AutoresetMode.SAME_STEP`,
`metadata["autoreset_mode"]`): `terminated` / `truncated` / `info` describe the step that
ended the old episode (`info["success"]`, `info["state"]`, ... are the old episode's, as
training counts them; gymnasium's own `SyncVectorEnv` would put the new episode's reset info
there instead), while the observation returned is the new episode's first. As gymnasium
specifies for same-step, `info["final_obs"]` holds each ended slot's last observation (an
object array of dicts, None elsewhere; `FinalObservations`, whose dicts are made only when
read) and `info["final_info"]` its info, `info["_final_obs"]` / `info["_final_info"]` marking
the ended slots; both keys are absent from steps where nothing ended. New episodes are drawn
as `ObjectNavEnv.reset` draws them: a scene uniformly (among those holding an allowed,
findable target), a target class uniformly among the allowed ones present in it, a start
uniformly among the states `NavGraph.start_states` allows under the start rule. With
`autoreset=False` (evaluation) the mode is `AutoresetMode.DISABLED`: ended episodes are left
as they are until `set_episodes` starts given ones in their slots, or
`reset(options={"reset_mask": mask})` draws new ones in the masked slots.
"""

from __future__ import annotations

import copy
from dataclasses import dataclass, field

import numpy as np
from gymnasium import spaces
from gymnasium.vector import AutoresetMode, VectorEnv
from gymnasium.vector.utils import batch_space

from cirn_mj.core.errors import CirnError
from cirn_mj.envs.spaces import detection_space
from cirn_mj.nav.navcache import IMAGE_SIZE, load_scene_cache, visible_instances
from cirn_mj.nav.navgraph import DEFAULT_START_RULE, UNREACHABLE, NavGraph, check_start_rule
from cirn_mj.robustness.perception import as_perception
from cirn_mj.spec import rules
from cirn_mj.spec.embeddings import load_embeddings
from cirn_mj.spec.rules import MAX_DETECTIONS, N_ACTIONS, episode_length
from cirn_mj.spec.taxonomy import CLASS_ID, TARGETS, VOCABULARY


@dataclass
class _SceneRows:
    """The flat tables' rows as `VectorObjectNavEnv` builds them, scene after scene."""

    next_state: _Rows
    per_target: _Rows
    records: _Rows
    counts: _Rows
    starts: _Rows
    n_columns: int
    best_dtype: np.dtype
    offsets: list[int] = field(default_factory=lambda: [0])


class VectorObjectNavEnv(VectorEnv):
    """`num_envs` cached episodes on `scenes`, stepped together (see the module docstring):
    a `gymnasium.vector.VectorEnv`.

    `reset(seed=, options=)` starts new episodes in every slot (or in
    `options["reset_mask"]`'s); `step(actions)` takes one action per slot and returns
    (observations, rewards, terminated, truncated, info) as arrays over slots;
    `set_episodes` places given episodes in given slots (evaluation, tests). Observations
    are dicts of arrays with a leading slot axis, as `ObjectNavEnv`'s stacked, cut to
    `max_detections` slots (`single_observation_space` says so)."""

    def __init__(self, scenes, num_envs: int, max_steps: int | None = None, targets=None,
                 seed: int | None = None, embeddings=None, cache_directory=None,
                 start_rule: str = DEFAULT_START_RULE, autoreset: bool = True, perception="gt"):
        """`targets`: allowed target classes per room type (a dict, e.g. a class split's
        `train`), or None for every target class (taxonomy.TARGETS); a house allows those of
        its rooms' types (`_scene_targets`); a scene lacking some of them plays
        the others (one lacking all is never drawn, but `set_episodes` may still use it).
        `max_steps`: episode length (None: the evaluation lengths, 100 or 200 by room type;
        or a dict from room type to length). `perception`: what the agents observe
        (`cirn_mj.robustness.perception`, "gt" or e.g. "noisy:3"); rewards and success stay ground truth."""
        from cirn_mj.scenegen.prepare import prepare_scenes

        if num_envs < 1:
            raise CirnError(f"num_envs must be at least 1, got {num_envs}")
        self.num_envs = int(num_envs)
        self.scenes = list(scenes)
        self.start_rule = check_start_rule(start_rule)
        self.autoreset = bool(autoreset)
        self.perception = as_perception(perception)
        targets = dict(TARGETS if targets is None else targets)
        self.rng = np.random.default_rng(seed)
        self._np_random_seed = -1 if seed is None else int(seed)
        self._similarity_tables(targets, embeddings or load_embeddings())
        prepare_scenes(self.scenes, cache_directory, caches=False, progress=False)
        draw = self._build_tables(targets, max_steps, cache_directory)
        self._index_draws(draw, targets)
        self._episode_arrays()
        self._gym_spaces()

    def _gym_spaces(self) -> None:
        """gymnasium's attributes: the spaces, one slot's and the batch's, and the autoreset mode."""
        # Same-step: an ended slot's next episode starts inside the `step` that ended it.
        # Without autoreset (evaluation) nothing restarts a slot but `set_episodes` or
        # `reset(options={"reset_mask": ...})`: gymnasium's "disabled".
        mode = AutoresetMode.SAME_STEP if self.autoreset else AutoresetMode.DISABLED
        self.metadata = {"autoreset_mode": mode}
        # ObjectNavEnv's detection space, as wide as this env's observations are: padding
        # every view to MAX_DETECTIONS (48) would cost a fifth of the step's speed.
        self.single_observation_space = detection_space(IMAGE_SIZE, self.max_detections)
        self.single_action_space = spaces.Discrete(N_ACTIONS)
        self.action_space = batch_space(self.single_action_space, self.num_envs)
        self._observation_space = None

    @property
    def observation_space(self) -> spaces.Dict:
        """The batched `single_observation_space` (`gymnasium.vector.utils.batch_space`),
        made at the first read: `target_name`'s Text space batches into a Tuple of one Text
        per slot, 0.3 s at 4,096 slots, which an env that is only stepped need not pay."""
        if self._observation_space is None:
            self._observation_space = batch_space(self.single_observation_space, self.num_envs)
        return self._observation_space

    @property
    def np_random(self) -> np.random.Generator:
        """The generator episodes are drawn from (`rng`: gymnasium's name for it)."""
        return self.rng

    @np_random.setter
    def np_random(self, value: np.random.Generator) -> None:
        self.rng, self._np_random_seed = value, -1

    @property
    def np_random_seed(self) -> int:
        """The seed `rng` was last made from (constructor or `reset`), -1 if unknown."""
        return self._np_random_seed

    def _similarity_tables(self, targets: dict, embeddings) -> None:
        """The target classes in play, and each vocabulary class's similarity to each."""
        self.target_classes = sorted({CLASS_ID[c] for cs in targets.values() for c in cs})
        if not self.target_classes:
            raise CirnError("no target classes given")
        sim = np.stack([embeddings.similarities(VOCABULARY[c], VOCABULARY)
                        for c in self.target_classes]).astype(np.float32)  # (T, V)
        # (T, V + 1): the last column, -inf, is the best similarity of an empty view (and
        # what a padding detection's class -1 reads).
        self._sim = np.concatenate([sim, np.full((len(sim), 1), rules.NOTHING_IN_VIEW, np.float32)], axis=1)
        self._sim_rows = sim
        self._lookups = [_exact_lookup(row) for row in sim]

    def _build_tables(self, targets: dict, max_steps, cache_directory) -> list[list[tuple]]:
        """Every scene's rows of the flat tables, one cache at a time (kept only as the compact
        rows: thousands of rooms fit); each scene's episode draws (target, first start, starts)."""
        # A room's columns are its room type's distinct targets: as wide as the widest type
        # (a house's, those of its rooms' types: `_add_scene` widens the table for it).
        n_columns = max(len({CLASS_ID[c] for c in cs}) for cs in targets.values())
        self._column = np.full((len(self.scenes), len(self.target_classes)), -1, dtype=np.int8)
        best_dtype = _index_dtype(len(VOCABULARY))
        self._cells, self._instance_class, self._n_instances = [], [], []
        # Goal distances fit int8 in today's rooms (at most 30 actions); a room needing more
        # widens the table.
        rows = _SceneRows(next_state=_Rows((5,), np.int32),
                          per_target=_Rows((n_columns,), np.dtype([("dist", np.int8), ("best", best_dtype)])),
                          records=_Rows((self.ROW,), np.int16), counts=_Rows((), np.uint8),
                          starts=_Rows((), np.int32), n_columns=n_columns, best_dtype=best_dtype)
        self.scene_max_steps = np.empty(len(self.scenes), dtype=np.int32)
        draw = []
        for k, name in enumerate(self.scenes):
            cache = load_scene_cache(name, cache_directory)
            draw.append(self._add_scene(k, cache, targets, rows))
            self.scene_max_steps[k] = episode_length(max_steps, cache.scene.room_type)
        self.state_offsets = np.array(rows.offsets, dtype=np.int64)
        self.next_state = rows.next_state.array()
        self._per_target = rows.per_target.array()
        self._flatten_detections(rows.records, rows.counts)
        self._starts = rows.starts.array()
        return draw

    def _add_scene(self, k: int, cache, targets: dict, rows: _SceneRows) -> list[tuple]:
        """Scene k's transitions, detections and per-target rows; its draws."""
        g = cache.graph
        base, n = rows.offsets[-1], g.n_states
        rows.next_state.add((g.next_state.astype(np.int64) + base).astype(self._state_dtype(base + n)))
        rows.offsets.append(base + n)
        # What `graph(k)` needs beyond the tables (a few bytes a state).
        self._cells.append(np.array(g.cells))
        self._instance_class.append(np.array(g.instance_class))
        self._n_instances.append(g.visible.shape[1])
        inst, boxes, pixels, distance, det_offsets = self._truncated_detections(cache)
        counts = np.diff(det_offsets)
        cls = g.instance_class[inst]
        rows.records.add(self._detection_rows(cls, inst, boxes, pixels, distance))
        rows.counts.add(counts.astype(np.uint8))  # at most MAX_DETECTIONS (48) a view
        allowed = [t for t in _scene_targets(cache.scene, targets) if CLASS_ID[t] in g.instance_class]
        width = len({CLASS_ID[t] for t in allowed})
        if width > rows.n_columns:  # a house asks for more classes than any room type
            fill = np.zeros((), dtype=rows.per_target.dtype)
            fill["dist"], fill["best"] = UNREACHABLE, len(VOCABULARY)
            rows.per_target.widen(width, fill)
            rows.n_columns = width
        dist = np.full((n, rows.n_columns), UNREACHABLE, dtype=np.int32)
        best = np.full((n, rows.n_columns), len(VOCABULARY), dtype=rows.best_dtype)
        state_of = np.repeat(np.arange(n), counts)  # the state of each detection
        t_index = {c: i for i, c in enumerate(self.target_classes)}
        for c in dict.fromkeys(CLASS_ID[t] for t in allowed):  # distinct, in order
            ti, j = t_index[c], int((self._column[k] >= 0).sum())
            self._column[k, ti] = j
            dist[:, j] = g.distances_to(rules.views_seeing(cls, distance, state_of, n, c))
            # Best similarity in view (-inf: nothing in view), kept as the class giving it.
            best[:, j] = self._lookups[ti](rules.best_similarity(self._sim_rows[ti], cls, det_offsets))
        rows_of = np.empty((n, rows.n_columns), dtype=[("dist", _signed_dtype(dist.max(initial=0))),
                                                       ("best", rows.best_dtype)])
        rows_of["dist"], rows_of["best"] = dist, best
        rows.per_target.add(rows_of)
        draws = []
        for t in allowed:  # as drawn before: repeated targets count twice
            ti = t_index[CLASS_ID[t]]
            s = g.start_states(dist[:, self._column[k, ti]], self.start_rule) + base
            if len(s):
                draws.append((ti, rows.starts.n, len(s)))
                rows.starts.add(s.astype(self._state_dtype(base + n)))
        return draws

    def _index_draws(self, draw: list[list[tuple]], targets: dict) -> None:
        """Episode draws: per scene its targets; per (scene, target) its starts, flat."""
        self._n_targets = np.array([len(d) for d in draw], dtype=np.int64)
        self._drawable = np.flatnonzero(self._n_targets > 0)
        if not len(self._drawable):
            raise CirnError(f"none of the {len(self.scenes)} scenes holds a findable target among "
                            f"{targets}")
        width = int(self._n_targets.max())
        self._targets_of = np.zeros((len(self.scenes), width), dtype=np.int64)
        self._start_off = np.zeros((len(self.scenes), width), dtype=np.int64)
        self._start_cnt = np.zeros((len(self.scenes), width), dtype=np.int64)
        for k, d in enumerate(draw):
            for j, (ti, off, cnt) in enumerate(d):
                self._targets_of[k, j], self._start_off[k, j], self._start_cnt[k, j] = ti, off, cnt
        self._target_ids = np.array(self.target_classes, dtype=np.int32)
        self._target_names = np.array([VOCABULARY[c] for c in self.target_classes])

    def _episode_arrays(self) -> None:
        """Each env's episode: scene, target (an index into `target_classes`), state, steps."""
        n = self.num_envs
        self.scene = np.zeros(n, dtype=np.int64)
        self.target = np.zeros(n, dtype=np.int64)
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

    @staticmethod
    def _row_fields(rows: np.ndarray) -> dict:
        """The detection arrays of rows (..., ROW) C-contiguous, as views (no copy)."""
        return {"class_id": rows[..., 0], "instance": rows[..., 1], "boxes": rows[..., 2:6],
                "pixels": rows.view(np.int32)[..., 3], "distance": rows.view(np.float32)[..., 4]}

    def _flatten_detections(self, records: "_Rows", counts: "_Rows") -> None:
        shift = records.n
        # A last all-padding row (class and instance -1) is what every empty slot reads.
        records.add(self._detection_rows(np.array([-1]), np.array([-1]), np.zeros((1, 4)), np.zeros(1), np.zeros(1)))
        self._records = records.array()
        self._table_fields = self._row_fields(self._records)
        self._pad_row = shift
        self.det_count = counts.array()
        # Where each state's rows start: int32 while the rows fit (half of int64's bytes).
        self.det_offset = np.zeros(len(self.det_count), dtype=self._state_dtype(shift + 1))
        np.cumsum(self.det_count[:-1], dtype=self.det_offset.dtype, out=self.det_offset[1:])
        # Observations are as wide as the busiest view of these scenes (at most
        # MAX_DETECTIONS, as in ObjectNavEnv), plus room for the most false positives a noisy
        # perception model can add to it: then no view is ever cut that ObjectNavEnv's 48
        # slots would keep. Slots past `count` are padding in both. The ground truth is
        # gathered only as wide as the busiest view; the perception model widens it.
        busiest = max(1, int(self.det_count.max(initial=0)))
        self.max_detections = int(min(MAX_DETECTIONS, busiest + self.perception.max_false_positives))
        self._gather_width = int(min(MAX_DETECTIONS, busiest))
        self._arange_k = np.arange(self._gather_width)

    def _lookup(self, state, scene, target):
        """(distance to the nearest goal, best similarity in view) of each (state, scene,
        target), as the wide per-target tables held them: one gather of the scene's column
        (dist int8, best class); a target without a column in its scene is never a goal
        there (UNREACHABLE) and its best similarity is read off the view's detections."""
        col = self._column[scene, target]
        row = self._per_target[state, col]
        dist, best = row["dist"], self._sim[target, row["best"]]
        missing = col < 0
        if missing.any():
            dist = np.where(missing, UNREACHABLE, dist)
            classes = self._records[self._detection_slots(state[missing])[0], 0]  # padding: -1
            best[missing] = self._sim[target[missing, None], classes].max(axis=1)
        return dist, best

    # --- API ----------------------------------------------------------------------------------
    def reset(self, seed: int | None = None, options: dict | None = None):
        """New episodes in every slot, or in the slots `options["reset_mask"]` (bool per
        slot) marks, drawn from `rng`, which a `seed` makes anew first. Returns (observations,
        info) of every slot (`info` as `step`'s, `success` all False)."""
        which = self._reset_slots(options)
        if seed is not None:
            self.rng = np.random.default_rng(seed)
            self._np_random_seed = int(seed)
        self._new_episodes(np.flatnonzero(which))
        return self._observe(), self._info(np.zeros(self.num_envs, dtype=bool))

    def step(self, actions):
        """One action per slot. `terminated`, `truncated` and `info` describe this step of
        each slot's episode; under autoreset an ended slot's observation is its new episode's
        first, and `info` also holds gymnasium's same-step keys for the ended slots:
        `final_obs` (a `FinalObservations`), `final_info` and their masks."""
        actions = rules.check_actions(actions, self.num_envs)
        self.steps += 1
        self.state[:] = rules.next_states(self.next_state, self.state, actions)
        dist, view_best = self._lookup(self.state, self.scene, self.target)
        reward, success, terminated, truncated, self.best_sim = rules.judge_steps(
            actions, dist == 0, view_best, self.best_sim, self.steps,
            self.scene_max_steps[self.scene])
        info = self._info(success, dist)
        ended = terminated | truncated
        if self.autoreset and ended.any():
            idx = np.flatnonzero(ended)
            info.update(self._final_keys(idx, ended, info))
            self._new_episodes(idx)
        return self._observe(), reward, terminated, truncated, info

    def _reset_slots(self, options: dict | None) -> np.ndarray:
        """The slots `reset` starts anew (bool per slot): gymnasium's `reset_mask` option."""
        options = dict(options or {})
        mask = options.pop("reset_mask", None)
        if options:
            raise CirnError(f"unknown reset option(s) {', '.join(map(str, options))}; allowed: reset_mask")
        if mask is None:
            return np.ones(self.num_envs, dtype=bool)
        mask = np.asarray(mask)
        if mask.dtype != np.bool_ or mask.shape != (self.num_envs,):
            raise CirnError(f"reset_mask must be {self.num_envs} bools, got {mask.dtype} of shape {mask.shape}")
        return mask

    def _final_keys(self, idx: np.ndarray, ended: np.ndarray, info: dict) -> dict:
        """gymnasium's same-step keys for the slots `idx` that ended (`ended`: their mask):
        `final_info`, this step's info (the same arrays: it describes the ended step, as
        `info` itself does here), and `final_obs`, made only when read (`FinalObservations`)
        from the few values its observations need, copied before the slots restart."""
        episode = self._episode(idx)
        final_info = dict(info)
        final_info.update({f"_{key}": ended for key in info})
        return {"final_obs": FinalObservations(self.num_envs, idx, lambda: self._observe(episode)),
                "_final_obs": ended, "final_info": final_info, "_final_info": ended}

    # --- pieces -------------------------------------------------------------------------------
    def _new_episodes(self, idx: np.ndarray) -> None:
        """New episodes, drawn from `rng`, in the slots `idx`."""
        n = len(idx)
        scene = self._drawable[self.rng.integers(len(self._drawable), size=n)]
        j = (self.rng.random(n) * self._n_targets[scene]).astype(np.int64)
        pick = (self.rng.random(n) * self._start_cnt[scene, j]).astype(np.int64)
        self.scene[idx] = scene
        self.target[idx] = self._targets_of[scene, j]
        self.state[idx] = self._starts[self._start_off[scene, j] + pick]
        self.steps[idx] = 0
        self._start_values(idx)
        if not self.perception.identity:  # drawn only then: gt runs keep their random stream
            self.episode_seed[idx] = self.rng.integers(2**31, size=n)

    def _start_values(self, slots) -> None:
        dist, best = self._lookup(self.state[slots], self.scene[slots], self.target[slots])
        self.best_sim[slots] = best
        self.optimal[slots] = dist.astype(np.int64) + 1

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
        self._start_values(slots)

    def observe(self) -> dict:
        """The current observations of every slot (what `reset` and `step` return)."""
        return self._observe()

    def _detection_slots(self, state) -> tuple[np.ndarray, np.ndarray]:
        """(rows of `_records`, (len(state), gather width): each view's, then the padding
        row; each view's count of detections)."""
        count = np.minimum(self.det_count[state], self._gather_width)
        slot = self.det_offset[state][:, None] + self._arange_k
        slot[self._arange_k >= count[:, None]] = self._pad_row
        return slot, count

    def _episode(self, slots=None) -> tuple:
        """What the observations of `slots` (default: all, the arrays themselves) are made
        from: global state, target index, and for a noisy perception model the keys of its
        noise (steps, episode seed, scene; the identity reads none, and gets the state)."""
        if slots is None:
            return self.state, self.target, self.steps, self.episode_seed, self.scene
        state = self.state[slots]
        if self.perception.identity:
            return state, self.target[slots], state, state, state
        return state, self.target[slots], self.steps[slots], self.episode_seed[slots], self.scene[slots]

    def _observe(self, episode: tuple | None = None) -> dict:
        """The observations of `episode` (`_episode`'s tuple; default: every slot's now)."""
        state, target, steps, episode_seed, scene = episode or self._episode()
        # The model reads each view's detections where they lie in the table, in one
        # compiled pass: the ground truth is gathered into the observation's arrays directly,
        # a noisy model writes only its noisy observation. The noise is keyed by the scene's
        # own state id, as ObjectNavEnv's; the identity reads no keys.
        local = state if self.perception.identity else state - self.state_offsets[scene]
        seen = self.perception.apply_flat(
            self._table_fields, self.det_offset[state], self.det_count[state],
            self._gather_width, episode_seed, steps, local, width=self.max_detections)
        return {"count": seen.pop("count"), **seen, "target": self._target_ids[target],
                "target_name": self._target_names[target]}

    def _info(self, success: np.ndarray, dist: np.ndarray | None = None) -> dict:
        if dist is None:
            dist, _ = self._lookup(self.state, self.scene, self.target)
        return {"success": success, "scene": self.scene.copy(), "state": self.state.copy(),
                "steps": self.steps.copy(), "optimal_length": self.optimal.copy(),
                "distance_to_goal": dist.astype(np.int32)}

    def distance_to_goal(self, slots=None) -> np.ndarray:
        """int32 per slot of `slots` (default: all): the fewest actions (without Done) to a
        goal of its target, UNREACHABLE where none can be reached (`info["distance_to_goal"]`)."""
        slots = np.arange(self.num_envs) if slots is None else np.atleast_1d(np.asarray(slots, dtype=np.int64))
        return self._lookup(self.state[slots], self.scene[slots], self.target[slots])[0].astype(np.int32)

    def goal_states(self, k: int, target_id: int) -> np.ndarray:
        """(states of scene k,) bool, by the scene's own state ids: where Done succeeds for
        class `target_id` in this env (never, for a target the scene has no column for)."""
        a, b = self.state_offsets[k], self.state_offsets[k + 1]
        col = self._column[k, self.target_classes.index(int(target_id))] \
            if int(target_id) in self.target_classes else -1
        if col < 0:
            return np.zeros(b - a, dtype=bool)
        return self._per_target[a:b, col]["dist"] == 0

    def graph(self, k: int) -> NavGraph:
        """Scene k's `NavGraph`, rebuilt from the tables (equal to its cache's): the env keeps
        none, as their transitions and visibility tables would double the env's memory.
        A new object at each call; keep it while it is needed."""
        k = int(k)
        a, b = int(self.state_offsets[k]), int(self.state_offsets[k + 1])
        counts = self.det_count[a:b].astype(np.int64)
        offsets = np.concatenate([[0], np.cumsum(counts)])
        first = int(self.det_offset[a]) if b > a else 0
        rows = self._records[first:first + int(offsets[-1])]
        pixels = np.ascontiguousarray(rows[:, 6:8]).view(np.int32)[:, 0]
        distance = np.ascontiguousarray(rows[:, 8:10]).view(np.float32)[:, 0]
        # The success rule's visibility, from the views as cut (the cache's is judged on them).
        visible = visible_instances(offsets, rows[:, 1], pixels, distance, self._n_instances[k])
        return NavGraph(self._cells[k], (self.next_state[a:b] - a).astype(np.int32), visible,
                        self._instance_class[k])

    def local_state(self, global_state: int) -> tuple[int, int]:
        """(scene index, the scene's own state id) of a global state id."""
        k = int(np.searchsorted(self.state_offsets, global_state, side="right") - 1)
        return k, int(global_state - self.state_offsets[k])


class FinalObservations(np.ndarray):
    """`info["final_obs"]` of a same-step autoreset: as gymnasium's `SyncVectorEnv` gives it,
    a (num_envs,) object array holding, for each slot that ended (`info["_final_obs"]`), the
    last observation of its episode (a dict in `single_observation_space`), None elsewhere.

    The dicts are made at the first read of the array (an index, iteration, a ufunc or numpy
    function, repr, copy, pickle): a step ends hundreds of episodes, whose dicts would cost
    more than the step itself. Until then it holds only the function that observes them.
    `np.asarray` does not read through it (an ndarray subclass is returned as it is): index it
    or call `filled()` first. `batch()` gives the ended slots and their observations as arrays
    over those slots, without any dicts."""

    def __new__(cls, n: int, slots: np.ndarray, observe):
        array = np.empty(n, dtype=object).view(cls)  # None in every slot
        array._pending = (slots, observe)
        return array

    def __array_finalize__(self, obj) -> None:
        # Views and results are taken of a filled array (every read fills first).
        self._pending = None
        self._batch = getattr(obj, "_batch", None)

    def batch(self) -> tuple[np.ndarray, dict]:
        """(the ended slots, their final observations stacked over them), computed once."""
        if self._batch is None:
            slots, observe = self._pending
            self._batch = (slots, observe())
        return self._batch

    def filled(self) -> "FinalObservations":
        """The array, its dicts made (once)."""
        if self._pending is not None:
            slots, observations = self.batch()
            self._pending = None
            keys = list(observations)
            plain = self.view(np.ndarray)
            # Each slot's dict holds rows of the stacked arrays (views, no copies).
            for i, values in zip(slots, zip(*(list(observations[k]) for k in keys))):
                plain[i] = dict(zip(keys, values))
        return self

    def __getitem__(self, key):
        return np.ndarray.__getitem__(self.filled(), key)

    def __setitem__(self, key, value) -> None:
        np.ndarray.__setitem__(self.filled(), key, value)

    def __iter__(self):
        return iter(self.filled().view(np.ndarray))

    def __repr__(self) -> str:
        return repr(self.filled().view(np.ndarray))

    def __str__(self) -> str:
        return str(self.filled().view(np.ndarray))

    def tolist(self) -> list:
        return self.filled().view(np.ndarray).tolist()

    def copy(self, order="C") -> np.ndarray:
        return self.filled().view(np.ndarray).copy(order)

    def __copy__(self) -> np.ndarray:
        return self.copy()

    def __deepcopy__(self, memo) -> np.ndarray:
        return copy.deepcopy(self.filled().view(np.ndarray), memo)

    def __reduce__(self):
        return self.filled().view(np.ndarray).__reduce__()  # unpickles as a plain object array

    def __array_ufunc__(self, ufunc, method, *inputs, **kwargs):
        inputs = tuple(x.filled().view(np.ndarray) if isinstance(x, FinalObservations) else x
                       for x in inputs)
        return getattr(ufunc, method)(*inputs, **kwargs)

    def __array_function__(self, func, types, args, kwargs):
        self.filled()
        return super().__array_function__(func, types, args, kwargs)


class _Rows:
    """A table filled room by room: one array grown in place by `ndarray.resize` (a realloc,
    which for big arrays remaps pages instead of copying), at most 1/8 over its final size.
    Per-room pieces concatenated at the end were resident twice over: the allocator kept the
    freed pieces' memory beside the whole (0.4 GiB of 1.3 at 800 rooms). Rows of a wider
    dtype than the table's widen the table."""

    GROWTH = 1.125

    def __init__(self, shape: tuple, dtype):
        self._a = np.zeros((0, *shape), dtype=dtype)
        self.n = 0

    def add(self, rows: np.ndarray) -> None:
        if not np.can_cast(rows.dtype, self._a.dtype):
            self._a = self._a.astype(np.promote_types(rows.dtype, self._a.dtype))
        need = self.n + len(rows)
        if need > len(self._a):
            self._a.resize((max(need, int(len(self._a) * self.GROWTH) + 4096), *self._a.shape[1:]),
                           refcheck=False)
        self._a[self.n:need] = rows
        self.n = need

    @property
    def dtype(self) -> np.dtype:
        return self._a.dtype

    def widen(self, width: int, fill) -> None:
        """A (rows, columns) table made `width` columns wide, the new columns `fill`."""
        wide = np.empty((len(self._a), width), dtype=self._a.dtype)
        wide[:, :self._a.shape[1]] = self._a
        wide[:, self._a.shape[1]:] = fill
        self._a = wide

    def array(self) -> np.ndarray:
        """The rows, as one array of exactly `n` (the table is handed over)."""
        a, self._a = self._a, None
        a.resize((self.n, *a.shape[1:]), refcheck=False)
        return a


def _scene_targets(scene, targets: dict) -> list[str]:
    """The classes of `targets` (room type -> classes) that episodes in `scene` may ask for:
    its room type's, or in a house those of each of its rooms' types in the taxonomy's order
    (or those listed for "house", in that order),
    a class as often as its types list it (as `taxonomy.targets_of` gives `Scene.targets`,
    which `ObjectNavEnv` draws from)."""
    if not scene.is_house:
        return list(targets.get(scene.room_type, ()))
    if scene.room_type in targets:  # keyed by the house itself (the runner's episodes' targets)
        allowed = set(targets[scene.room_type])
        return [c for c in scene.targets if c in allowed]
    types = {room.room_type for room in scene.rooms}
    return [c for t in TARGETS if t in types for c in targets.get(t, ())]


def _index_dtype(n: int):
    """The smallest unsigned integer holding 0..n."""
    return np.uint8 if n <= np.iinfo(np.uint8).max else np.uint16 if n <= np.iinfo(np.uint16).max else np.uint32


def _signed_dtype(largest: int):
    """The smallest signed integer holding -1..largest."""
    return next(t for t in (np.int8, np.int16, np.int32, np.int64) if largest <= np.iinfo(t).max)


def _exact_lookup(row: np.ndarray):
    """A function from float32 values taken from `row` (or -inf) to the index of an entry of
    `row` holding exactly those bits (len(row) for -inf): `row[index]` gives the value back
    bit for bit, so a class index (one byte) can stand for a similarity (four)."""
    bits = row.view(np.int32)
    order = np.argsort(bits, kind="stable")
    keys = bits[order]
    empty = np.array([rules.NOTHING_IN_VIEW], dtype=np.float32).view(np.int32)[0]

    def lookup(values: np.ndarray) -> np.ndarray:
        want = np.ascontiguousarray(values, dtype=np.float32).view(np.int32)
        pos = np.minimum(np.searchsorted(keys, want), len(keys) - 1)
        found = keys[pos] == want
        if not (found | (want == empty)).all():
            raise CirnError("a best similarity that is not one of the class similarities")
        return np.where(found, order[pos], len(row))

    return lookup
