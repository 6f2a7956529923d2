"""Running an agent on given episodes: one record per episode, whatever the agent does.

Two engines, one result type (`records.EpisodeRecord`):

- *batched* (cached mode, agents with `act_batch`): `VectorObjectNavEnv` without autoreset
  steps B slots at once; a slot whose episode ended takes the next pending one.
- *single* (online mode, or agents with only `act`): one `ObjectNavEnv`, episodes one after
  another (in online mode grouped by scene, so renderers are reused).

Both follow the env's rules to the letter, so an agent that acts the same on the same
observations gets the same records from either (tested). An agent that raises, or returns
something that is not an action, fails that episode with the reason recorded; the run goes
on. `on_result` is called with each episode's record as it finishes (the evaluation CLI appends it to
`episodes.jsonl` there and then, which is what makes runs resumable).
"""

from __future__ import annotations

import traceback
from collections.abc import Callable, Sequence
from dataclasses import dataclass, field

import numpy as np

from cirn_mj.agents import Task, is_batched, is_privileged
from cirn_mj.eval.records import ENDS, RUNNING, EpisodeRecord, end_label
from cirn_mj.nav.episodes import Episode
from cirn_mj.spec.rules import (ALLOWED_ACTIONS, BadAction, as_action, check_action_shape,
                                invalid_actions)
from cirn_mj.spec.taxonomy import CLASS_ID
from cirn_mj.world.scene import load_scene

__all__ = ["ENDS", "EpisodeSpec", "episode_seed", "run_episodes", "specs_for"]


@dataclass(frozen=True)
class EpisodeSpec:
    """An episode to run: its id in the dataset, the episode, and its per-episode seed."""

    id: str
    episode: Episode
    seed: int


@dataclass
class _Playing:
    """An episode being played: what its record will be made of."""

    spec: EpisodeSpec
    room_type: str
    models: tuple[str, str]  # the (perception, motion) the episode runs under, by name
    L: int = 0
    actions: list[int] = field(default_factory=list)
    states: list[int] = field(default_factory=list)  # the scene's state ids, start first
    geodesic_m: float | None = None
    path_m: float = 0.0
    poses: list | None = None  # true poses under continuous motion
    objects: dict | None = None  # physics: pushed objects' tracks (records.EpisodeRecord.objects)

    def track_objects(self, step: int, now: dict) -> None:
        """Add an entry for each body that moved (over a millimetre or so) since its last."""
        if not now:
            return
        if self.objects is None:
            self.objects = {}
        for body, pose in now.items():
            track = self.objects.setdefault(body, [])
            if not track or max(abs(a - b) for a, b in zip(track[-1][1:], pose)) > 1e-3:
                track.append([step, *pose])

    def record(self, end: str, success: bool = False, distance: int = -1,
               error: str | None = None) -> EpisodeRecord:
        e = self.spec.episode
        return EpisodeRecord.finished(self.spec.id, e.scene, self.room_type, e.target, e.start,
                                      self.L, self.actions, self.states, end, success, distance, error,
                                      self.geodesic_m, self.path_m, self.poses, self.objects,
                                      *self.models)


def _bad_action_message(action) -> str:
    return f"agent returned {action!r}, not an action; {ALLOWED_ACTIONS}"


def _error_message(error: BaseException) -> str:
    where = traceback.extract_tb(error.__traceback__)[-1] if error.__traceback__ else None
    at = f" (at {where.filename.rsplit('/', 1)[-1]}:{where.lineno})" if where else ""
    return f"{type(error).__name__}: {error}{at}"


def run_episodes(agent, specs: Sequence[EpisodeSpec], mode: str = "cached", batch: int = 256,
                 max_steps=None, on_result: Callable[[EpisodeRecord], None] | None = None,
                 cache_directory=None, progress: Callable[[int], None] | None = None,
                 engine: str | None = None,
                 on_step: Callable[[EpisodeRecord], None] | None = None,
                 perception="gt", motion="grid") -> list[EpisodeRecord]:
    """Run `agent` on `specs`; results in the order episodes finish (ids say which is which).

    `max_steps`: None (the evaluation lengths), an int, or a dict room type -> length.
    `engine`: "batched" or "single" (default: batched when possible).
    `on_step(record)`: called with a snapshot of the running episode (end "running", its
    `actions` and `states` so far) when it starts and after each step, as the live viewer
    shows them; episodes then run one by one (the single engine).
    `perception`: what the agent observes ("gt", "noisy:3", `cirn_mj.robustness.perception`); its noise
    is keyed by each episode's seed, so both engines and both modes give the same records.
    `motion`: how actions move the agent ("grid", "noisy[:M]", "physics"; `cirn_mj.robustness.motion`);
    the last two run online and one by one; `noisy`'s noise is keyed by the episode's seed
    too, and `physics` has none (it ignores the seed)."""
    from cirn_mj.robustness.motion import check_motion_mode, load_motion

    motion = load_motion(motion)
    check_motion_mode(motion.name, mode)
    if motion.name != "grid":
        engine = "single"
    if on_step is not None and engine == "batched":
        raise ValueError("on_step needs the single engine (episodes stepped one by one)")
    if engine is None:
        engine = "batched" if mode == "cached" and is_batched(agent) and not is_privileged(agent) \
            and on_step is None else "single"
    if not specs:
        return []
    run = _run_batched if engine == "batched" else _run_single
    results = []

    def emit(result: EpisodeRecord) -> None:
        results.append(result)
        if on_result is not None:
            on_result(result)
        if progress is not None:
            progress(1)

    run(agent, list(specs), mode=mode, batch=batch, max_steps=max_steps, emit=emit,
        cache_directory=cache_directory, on_step=on_step, perception=perception, motion=motion)
    return results


def _room_types(specs) -> dict[str, str]:
    return {name: load_scene(name).room_type for name in sorted({s.episode.scene for s in specs})}


def _task(spec: EpisodeSpec, room_type: str, max_steps: int, privileged: bool, plan=None) -> Task:
    e = spec.episode
    return Task(scene=e.scene, room_type=room_type, target=e.target, target_id=CLASS_ID[e.target],
                max_steps=max_steps, seed=spec.seed,
                shortest_path=tuple(e.shortest_path) if privileged else None,
                plan=plan if privileged else None)


# --- one by one --------------------------------------------------------------------------------

def _run_single(agent, specs, mode, batch, max_steps, emit, cache_directory, on_step=None,
                perception="gt", motion="grid"):
    from cirn_mj.envs.env import ObjectNavEnv, episode_length

    rooms = _room_types(specs)
    if mode == "online":  # renderers are built per scene: take each scene's episodes together
        specs = sorted(specs, key=lambda s: s.episode.scene)
    env = ObjectNavEnv(scenes=sorted(rooms), mode=mode, cache_directory=cache_directory,
                       max_renderers=2, perception=perception, motion=motion)
    plan = env.planned_action if env.continuous else None
    privileged = is_privileged(agent)
    models = (env.perception.name, env.motion.label)
    try:
        for spec in specs:
            e = spec.episode
            length = episode_length(max_steps, rooms[e.scene])
            obs, info = env.reset(options={"scene": e.scene, "target": e.target, "start": e.start,
                                           "max_steps": length, "episode_seed": spec.seed})
            playing = _Playing(spec, rooms[e.scene], models, info["optimal_length"], states=[info["state"]],
                               geodesic_m=info["geodesic_m"], poses=info.get("poses"))
            playing.track_objects(0, info.get("objects"))
            try:
                agent.reset(_task(spec, rooms[e.scene], length, privileged, plan))
            except Exception as error:
                emit(playing.record("agent_error", False, info["distance_to_goal"], _error_message(error)))
                continue
            if on_step is not None:
                on_step(playing.record(RUNNING))
            while True:
                try:
                    raw = agent.act(obs)
                except Exception as error:
                    emit(playing.record("agent_error", False, info["distance_to_goal"],
                                        _error_message(error)))
                    break
                action = as_action(raw)
                if action is None:
                    emit(playing.record("invalid_action", False, info["distance_to_goal"],
                                        _bad_action_message(raw)))
                    break
                obs, _, terminated, truncated, info = env.step(action)
                playing.actions.append(action)
                playing.states.append(info["state"])
                playing.path_m = info["path_m"]
                if env.continuous:  # Done adds no pose to the env's; a record has one per state
                    playing.poses.append(info["pose"])
                    playing.track_objects(len(playing.actions), info.get("objects"))
                if on_step is not None:
                    on_step(playing.record(RUNNING))
                if terminated or truncated:
                    emit(playing.record(end_label(terminated, info["success"]), info["success"],
                                        info["distance_to_goal"]))
                    break
    finally:
        env.close()


# --- many at once ------------------------------------------------------------------------------

def _run_batched(agent, specs, mode, batch, max_steps, emit, cache_directory, on_step=None,
                 perception="gt", motion="grid"):
    run = _BatchedRun(specs, batch, max_steps, emit, cache_directory, perception, motion)
    run.first[run.start(list(range(run.n)))] = True
    obs = run.env.observe()
    while any(r is not None for r in run.running):
        obs = run.step(agent, obs)


class _BatchedRun:
    """The batched engine: `n` slots of one `VectorObjectNavEnv`, each playing one episode
    at a time; a slot whose episode ends takes the next pending one."""

    def __init__(self, specs, batch, max_steps, emit, cache_directory, perception, motion):
        from cirn_mj.envs.vector_env import VectorObjectNavEnv

        self.rooms = _room_types(specs)
        scenes = sorted(self.rooms)
        targets: dict[str, set[str]] = {}
        for s in specs:
            targets.setdefault(self.rooms[s.episode.scene], set()).add(s.episode.target)
        self.n = n = min(batch, len(specs))
        self.env = VectorObjectNavEnv(scenes, n, max_steps=max_steps, targets=targets,
                                      cache_directory=cache_directory, autoreset=False,
                                      perception=perception)
        self.scene_index = {name: k for k, name in enumerate(scenes)}
        self.models = (self.env.perception.name, motion.label)
        limit = int(self.env.scene_max_steps.max())
        self.act_buf = np.zeros((n, limit), dtype=np.int64)
        self.state_buf = np.zeros((n, limit + 1), dtype=np.int64)
        self.running: list[_Playing | None] = [None] * n
        self.pending = iter(specs)
        self.first = np.zeros(n, dtype=bool)
        self.rows = np.arange(n)
        self.emit = emit
        self.geodesic: dict[tuple[int, int], np.ndarray] = {}
        self.graphs: dict[int, object] = {}

    def graph(self, k: int):
        """Scene k's NavGraph, rebuilt by the env once (it keeps none, to stay small)."""
        if k not in self.graphs:
            self.graphs[k] = self.env.graph(k)
        return self.graphs[k]

    def metres(self, k: int, target_id: int) -> np.ndarray:
        """Geodesic metres to the target from each state of scene k (as `ObjectNavEnv`'s)."""
        if (k, target_id) not in self.geodesic:
            graph = self.graph(k)
            self.geodesic[(k, target_id)] = graph.metres_to(graph.goal_states(target_id))
        return self.geodesic[(k, target_id)]

    def start(self, slots: list[int]) -> list[int]:
        """Fill `slots` with the next pending episodes; the slots that got one."""
        env = self.env
        filled, scene_ids, target_ids, states, seeds = [], [], [], [], []
        for slot in slots:
            spec = next(self.pending, None)
            if spec is None:
                self.running[slot] = None
                continue
            e = spec.episode
            k = self.scene_index[e.scene]
            local = self.graph(k).state_at(*e.start)
            if local is None:
                raise ValueError(f"episode {spec.id}: start {e.start} is not a state of {e.scene!r}")
            filled.append(slot)
            scene_ids.append(k)
            geodesic_m = self.metres(k, CLASS_ID[e.target])[local]
            target_ids.append(CLASS_ID[e.target])
            states.append(env.state_offsets[k] + local)
            seeds.append(spec.seed)
            self.running[slot] = _Playing(spec, self.rooms[e.scene], self.models,
                                          geodesic_m=float(geodesic_m))
        if filled:
            env.set_episodes(np.array(scene_ids), np.array(target_ids), np.array(states),
                             slots=filled, episode_seed=np.array(seeds))
            for slot in filled:
                self.running[slot].L = int(env.optimal[slot])
                self.state_buf[slot, 0] = env.state[slot]
        return filled

    def finish(self, slot: int, end: str, success: bool, error: str | None = None) -> None:
        env, playing, t = self.env, self.running[slot], int(self.env.steps[slot])
        base = env.state_offsets[env.scene[slot]]
        playing.actions = self.act_buf[slot, :t].tolist()
        playing.states = (self.state_buf[slot, :t + 1] - base).tolist()
        playing.path_m = self.graph(int(env.scene[slot])).path_metres(playing.states)
        self.emit(playing.record(end, success, int(env.distance_to_goal([slot])[0]), error))

    def actions(self, agent, obs, active) -> tuple[np.ndarray, dict[int, tuple[str, str]]]:
        """The agent's batch of actions, and the running episodes it failed (slot -> end and
        message). A batch of the wrong shape fails every running episode; a slot whose entry
        is not an action fails that episode alone."""
        failed: dict[int, tuple[str, str]] = {}
        try:
            actions = check_action_shape(agent.act_batch(obs, self.first.copy()), self.n)
        except BadAction as error:
            failed = {i: ("invalid_action", f"act_batch returned something else: {error}")
                      for i in np.flatnonzero(active)}
            actions = np.zeros(self.n, dtype=np.int64)
        except Exception as error:
            failed = {i: ("agent_error", _error_message(error)) for i in np.flatnonzero(active)}
            actions = np.zeros(self.n, dtype=np.int64)
        for i in np.flatnonzero(active & invalid_actions(actions)):
            failed.setdefault(int(i), ("invalid_action", _bad_action_message(int(actions[i]))))
        return actions, failed

    def step(self, agent, obs):
        """One step of every running episode; the observation of the next."""
        env = self.env
        active = np.array([r is not None for r in self.running])
        actions, failed = self.actions(agent, obs, active)
        # Failed episodes end where they stand, before the others step; their slots idle
        # through this step and take new episodes after it.
        for i, (end, message) in failed.items():
            self.finish(i, end, False, message)
            self.running[i] = None
        stepping = active.copy()
        stepping[list(failed)] = False
        actions = np.where(stepping, actions, 1)  # idle slots turn on the spot, ignored
        t = env.steps.copy()
        obs, _, terminated, truncated, info = env.step(actions)
        self.act_buf[self.rows[stepping], t[stepping]] = actions[stepping]
        self.state_buf[self.rows[stepping], t[stepping] + 1] = env.state[stepping]
        ended = list(failed)
        for i in np.flatnonzero(stepping & (terminated | truncated)):
            self.finish(int(i), end_label(terminated[i], info["success"][i]),
                        bool(info["success"][i]))
            ended.append(int(i))
        self.first[:] = False
        if ended:
            self.first[self.start(ended)] = True
            obs = env.observe()
        return obs


def episode_seed(seed: int, index: int) -> int:
    """The per-episode seed of episode `index` of a run seeded `seed` (the suite's seed in
    `cirn-mj eval`): stochastic agents and the perception and motion noise are keyed by it."""
    return int(np.random.SeedSequence([int(seed), int(index)]).generate_state(1)[0])


def specs_for(episodes: Sequence[Episode], prefix: str, seed: int = 0) -> list[EpisodeSpec]:
    """Episode ids `<prefix>-<index>` and per-episode seeds derived from `seed`."""
    return [EpisodeSpec(f"{prefix}-{i:04d}", e, episode_seed(seed, i)) for i, e in enumerate(episodes)]
