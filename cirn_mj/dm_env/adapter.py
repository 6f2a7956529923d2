"""`ObjectNavDmEnv`: `ObjectNavEnv` as a `dm_env.Environment`, and `make`, which builds one.

dm_env is the interface Acme-style agents consume: `reset()` and `step(action)` return
`TimeStep`s, and the specs say what observations and actions are. The adapter holds a
gymnasium `ObjectNavEnv` and changes nothing of the task: the same episodes, observations,
rewards and ends, in dm_env's terms:

- `reset()` gives a FIRST step; `step` a MID one, or a LAST one when the episode ends, with
  discount 0.0 when it was terminated (the agent called Done) and 1.0 when it was truncated
  at its length (the episode did not end by the agent's doing, so a value estimate may
  bootstrap past it). Rewards are Python floats.
- `step` on a fresh adapter, or after a LAST step without `reset`, starts the next episode
  and returns its FIRST step, ignoring the action (dm_env's rule).
- With a suite, the episodes are the suite's committed ones, in the order `cirn-mj eval`
  runs them (`eval.evaluate.select_specs`), each reset the next, with its per-episode seed
  (perception and motion noise are keyed by it); after the last one the first comes again.
  Without one, each reset draws an episode as `ObjectNavEnv.reset()` does.
"""

from __future__ import annotations

from collections.abc import Sequence

import dm_env
import numpy as np
from dm_env import specs

from cirn_mj.core.errors import CirnError, unknown
from cirn_mj.dm_env.convert import as_spec_value, spec_of
from cirn_mj.spec.rules import N_ACTIONS


class ObjectNavDmEnv(dm_env.Environment):
    """A `dm_env.Environment` over `env` (an `ObjectNavEnv`). `episodes`: the `EpisodeSpec`s
    to play in order (None: draw them as the env does, the first draw seeded by `seed`)."""

    def __init__(self, env, episodes: Sequence | None = None, seed: int | None = None):
        if episodes is not None and not episodes:
            raise CirnError("an adapter given episodes to play needs at least one")
        self.gym_env = env
        self.episodes = list(episodes) if episodes is not None else None
        self._next = 0  # index of the next episode of `episodes`
        self._seed = seed
        self._observation_spec = spec_of(env.observation_space)
        self._action_spec = specs.DiscreteArray(N_ACTIONS, dtype=np.int64, name="action")
        self._needs_reset = True
        self.episode = None  # the EpisodeSpec being played (suite mode)
        self.info: dict = {}  # the gymnasium env's info of the latest step or reset

    def reset(self) -> dm_env.TimeStep:
        if self.episodes is None:
            obs, self.info = self.gym_env.reset(seed=self._seed)
            self._seed = None  # seed the first draw only; later draws continue its generator
        else:
            self.episode = self.episodes[self._next]
            self._next = (self._next + 1) % len(self.episodes)
            e = self.episode.episode
            # As the evaluation runner resets for each episode (eval.runner._run_single); the
            # episode's length is the env's (`max_steps`, by default the evaluation lengths).
            obs, self.info = self.gym_env.reset(options={
                "scene": e.scene, "target": e.target, "start": e.start,
                "episode_seed": self.episode.seed})
        self._needs_reset = False
        return dm_env.restart(self._observation(obs))

    def step(self, action) -> dm_env.TimeStep:
        if self._needs_reset:
            return self.reset()
        obs, reward, terminated, truncated, self.info = self.gym_env.step(_as_int(action))
        observation, reward = self._observation(obs), float(reward)
        if terminated:
            self._needs_reset = True
            return dm_env.termination(reward, observation)
        if truncated:
            self._needs_reset = True
            return dm_env.truncation(reward, observation, discount=1.0)
        return dm_env.transition(reward, observation, discount=1.0)

    def observation_spec(self):
        return self._observation_spec

    def action_spec(self) -> specs.DiscreteArray:
        return self._action_spec

    def close(self) -> None:
        self.gym_env.close()

    def _observation(self, obs: dict):
        return as_spec_value(obs, self._observation_spec)


def _as_int(action) -> int:
    """The action as an int: dm_env agents give numpy scalars or 0-d arrays."""
    array = np.asarray(action)
    if array.shape != () or not np.issubdtype(array.dtype, np.integer):
        raise CirnError(f"action {action!r} must be one integer from 0 to {N_ACTIONS - 1}")
    return int(array)


def make(suite=None, scene: str | Sequence[str] | None = None, perception="gt", motion="grid", *,
         groups: Sequence[str] | None = None, per_room: int | None = None,
         seed: int | None = None, **kwargs) -> ObjectNavDmEnv:
    """A dm_env environment of the benchmark's task.

    `suite` (a name or a `Suite`): play its committed episodes of `groups` (default: the
    evaluation groups, test_class then train_class), the first `per_room` of each room type
    per group (all by default), in the order `cirn-mj eval` runs them; with `scene` too, only
    those in that scene (or scenes). `scene` alone: draw episodes in it as `ObjectNavEnv`
    does (neither: over the canonical test rooms), the first draw seeded by `seed`.
    `perception` and `motion` are `ObjectNavEnv`'s; every other keyword argument (`mode`,
    `observations`, `max_steps`, ...) is passed to it."""
    from cirn_mj.envs.env import ObjectNavEnv

    if "scenes" in kwargs:
        raise CirnError("give the scenes as scene=..., not scenes=...")
    scenes = [scene] if isinstance(scene, str) else (list(scene) if scene is not None else None)
    if suite is None:
        if groups is not None or per_room is not None:
            raise CirnError("groups and per_room choose a suite's episodes; give suite=... too")
        env = ObjectNavEnv(scenes=scenes, perception=perception, motion=motion, **kwargs)
        return ObjectNavDmEnv(env, seed=seed)
    episodes = suite_episodes(suite, groups, per_room, scenes)
    env = ObjectNavEnv(scenes=sorted({s.episode.scene for s in episodes}), perception=perception,
                       motion=motion, **kwargs)
    return ObjectNavDmEnv(env, episodes)


def suite_episodes(suite, groups: Sequence[str] | None = None, per_room: int | None = None,
                   scenes: Sequence[str] | None = None) -> list:
    """The `EpisodeSpec`s `make(suite=...)` plays, in order: those `cirn-mj eval` runs
    (`select_specs`: ids, per-episode seeds), group after group, kept to `scenes` if given."""
    from cirn_mj.eval.evaluate import select_specs
    from cirn_mj.tasks import EVAL_GROUPS, load_suite

    suite = load_suite(suite)
    groups = tuple(EVAL_GROUPS if groups is None else ([groups] if isinstance(groups, str)
                                                        else groups))
    for group in groups:
        if group not in suite.datasets_groups():
            raise unknown("episode group", group, suite.datasets_groups())
    if per_room is not None and (isinstance(per_room, bool) or not isinstance(per_room, int)
                                 or per_room < 1):
        raise CirnError(f"per_room must be a positive integer, got {per_room!r}")
    chosen = select_specs(suite, groups, per_room)
    episodes = [spec for group in groups for spec in chosen[group]]
    if scenes is not None:
        episodes = [spec for spec in episodes if spec.episode.scene in set(scenes)]
        if not episodes:
            raise CirnError(f"suite {suite.name!r} has no episodes of groups {', '.join(groups)} "
                            f"in scene {', '.join(scenes)}")
    return episodes
