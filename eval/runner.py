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
    sensors = agent_sensors(agent, mode)
    engine = _engine(agent, engine, mode, motion.name, sensors[0], on_step)
    if not specs:
        return []
    run = {"batched": _run_batched, "single": _run_single, "lockstep": _run_lockstep}[engine]
    results = []

    def emit(result: EpisodeRecord) -> None:
        results.append(result)
        if on_result is not None:
            on_result(result)
        if progress is not None:
            progress(1)

    kwargs = {} if engine == "batched" else {"sensors": sensors}
    run(agent, list(specs), mode=mode, batch=batch, max_steps=max_steps, emit=emit,
        cache_directory=cache_directory, on_step=on_step, perception=perception, motion=motion,
        **kwargs)
    return results


ENGINES = ("batched", "single", "lockstep")


def agent_sensors(agent, mode: str | None = None) -> tuple[tuple[str, ...], int]:
    """The sensors `agent` (a class or an instance) declares (`observations`, `image_size`:
    `cirn_mj.envs.sensors`), checked: one sentence for an unknown name, a privileged one
    without `privileged = True`, a size outside 32..640, or pixels in cached `mode`."""
    from cirn_mj.envs import sensors

    who = f"agent {getattr(agent, '__name__', type(agent).__name__)}"
    size = getattr(agent, "image_size", None)
    size = sensors.IMAGE_SIZE if size is None else size
    names = sensors.check_observations(getattr(agent, "observations", ()) or (), size,
                                       privileged=is_privileged(agent), who=who)
    if mode is not None:
        sensors.check_mode(names, mode, who=who)
    return names, int(size)


def _engine(agent, engine, mode: str, motion: str, names, on_step) -> str:
    """The engine asked for, or the fastest that can run `agent` as asked: the vector env
    (cached, batched agents without sensors), lockstep slots (batched agents with sensors,
    grid motion), else one by one (continuous motion, privileged agents, the live viewer)."""
    if engine is not None and engine not in ENGINES:
        raise ValueError(f"unknown engine {engine!r}; allowed: {', '.join(ENGINES)}")
    if motion != "grid" or on_step is not None:
        if engine not in (None, "single"):
            raise ValueError(f"engine {engine!r} cannot run continuous motion or on_step: "
                             "those step episodes one by one")
        return "single"
    batched = is_batched(agent) and not is_privileged(agent)
    if engine is None:
        if not batched:
            return "single"
        if names:
            return "lockstep"
        return "batched" if mode == "cached" else "single"
    if engine == "batched" and (names or mode != "cached"):
        raise ValueError("the batched engine runs cached episodes without sensors")
    return engine


def _room_types(specs) -> dict[str, str]:
    return {name: load_scene(name).room_type for name in sorted({s.episode.scene for s in specs})}


def _task(spec: EpisodeSpec, room_type: str, max_steps: int, privileged: bool, plan=None) -> Task:
    e = spec.episode
    return Task(scene=e.scene, room_type=room_type, target=e.target, target_id=CLASS_ID[e.target],
                max_steps=max_steps, seed=spec.seed,
                shortest_path=tuple(e.shortest_path) if privileged else None,
                plan=plan if privileged else None)


# --- one by one, or several in lockstep --------------------------------------------------------

class _Slot:
    """One `ObjectNavEnv` playing one episode at a time, as the single and lockstep engines
    do: `start` an episode, `advance` it by an action, `fail` it; `emit` takes its records."""

    def __init__(self, env, rooms, max_steps, emit, privileged: bool, on_step=None):
        self.env, self.rooms, self.max_steps, self.emit = env, rooms, max_steps, emit
        self.privileged, self.on_step = privileged, on_step
        self.models = (env.perception.name, env.motion.label)
        self.playing: _Playing | None = None
        self.obs = self.info = None

    def start(self, spec: EpisodeSpec, agent=None) -> bool:
        """Reset the env to `spec`'s episode (and `agent`, when stepped one by one); False
        when the agent's reset failed (that episode's record is emitted)."""
        from cirn_mj.envs.env import episode_length

        env, e = self.env, spec.episode
        room = self.rooms[e.scene]
        length = episode_length(self.max_steps, room)
        self.obs, info = env.reset(options={"scene": e.scene, "target": e.target, "start": e.start,
                                            "max_steps": length, "episode_seed": spec.seed})
        self.info = info
        self.playing = _Playing(spec, room, self.models, info["optimal_length"], states=[info["state"]],
                                geodesic_m=info["geodesic_m"], poses=info.get("poses"))
        self.playing.track_objects(0, info.get("objects"))
        if agent is not None:
            plan = env.planned_action if env.continuous else None
            try:
                agent.reset(_task(spec, room, length, self.privileged, plan))
            except Exception as error:
                self.fail("agent_error", _error_message(error))
                return False
        if self.on_step is not None:
            self.on_step(self.playing.record(RUNNING))
        return True

    def fail(self, end: str, message: str) -> None:
        self.emit(self.playing.record(end, False, self.info["distance_to_goal"], message))
        self.playing = None

    def advance(self, raw) -> bool:
        """Step by the agent's answer `raw`; True when the episode ended (record emitted)."""
        action = as_action(raw)
        if action is None:
            self.fail("invalid_action", _bad_action_message(raw))
            return True
        env, playing = self.env, self.playing
        self.obs, _, terminated, truncated, info = env.step(action)
        self.info = info
        playing.actions.append(action)
        playing.states.append(info["state"])
        playing.path_m = info["path_m"]
        if env.continuous:  # Done adds no pose to the env's; a record has one per state
            playing.poses.append(info["pose"])
            playing.track_objects(len(playing.actions), info.get("objects"))
        if self.on_step is not None:
            self.on_step(playing.record(RUNNING))
        if terminated or truncated:
            self.emit(playing.record(end_label(terminated, info["success"]), info["success"],
                                     info["distance_to_goal"]))
            self.playing = None
            return True
        return False


def _slot_env(rooms, mode, cache_directory, perception, motion, sensors, share_with=None,
              renderers: int = 2):
    from cirn_mj.envs.env import ObjectNavEnv
    from cirn_mj.envs.sensors import IMAGE_SIZE

    names, size = sensors
    size = IMAGE_SIZE if size is None else size
    return ObjectNavEnv(scenes=sorted(rooms), mode=mode, cache_directory=cache_directory,
                        max_renderers=renderers, perception=perception, motion=motion,
                        observations=names, image_size=size, share_with=share_with)


def _run_single(agent, specs, mode, batch, max_steps, emit, cache_directory, on_step=None,
                perception="gt", motion="grid", sensors=((), None)):
    rooms = _room_types(specs)
    if mode == "online":  # renderers are built per scene: take each scene's episodes together
        specs = sorted(specs, key=lambda s: s.episode.scene)
    slot = _Slot(_slot_env(rooms, mode, cache_directory, perception, motion, sensors), rooms,
                 max_steps, emit, is_privileged(agent), on_step)
    try:
        for spec in specs:
            if not slot.start(spec, agent):
                continue
            while True:
                try:
                    raw = agent.act(slot.obs)
                except Exception as error:
                    slot.fail("agent_error", _error_message(error))
                    break
                if slot.advance(raw):
                    break
    finally:
        slot.env.close()


def _stack(observations: list[dict]) -> dict:
    """Per-slot observations stacked along a first axis, as `act_batch` takes them."""
    return {key: np.stack([np.asarray(o[key]) for o in observations])
            for key in observations[0]}


def _run_lockstep(agent, specs, mode, batch, max_steps, emit, cache_directory, on_step=None,
                  perception="gt", motion="grid", sensors=((), None)):
    """B = min(batch, LOCKSTEP_SLOTS) `ObjectNavEnv`s sharing scene caches and renderers,
    stepped together so that `act_batch` sees a batch (agents that ask for pixels or poses,
    which the vector env cannot give); a slot whose episode ends takes the next pending one,
    and idle slots repeat their last observation (their actions are ignored)."""
    rooms = _room_types(specs)
    specs = sorted(specs, key=lambda s: s.episode.scene)  # slots move through scenes together
    n = min(batch, LOCKSTEP_SLOTS, len(specs))
    # The slots share one renderer per scene; each plays one scene at a time, so n + 1 kept
    # renderers never rebuild one that a slot still plays in.
    envs = [_slot_env(rooms, mode, cache_directory, perception, motion, sensors, renderers=n + 1)]
    envs += [_slot_env(rooms, mode, cache_directory, perception, motion, sensors,
                       share_with=envs[0], renderers=n + 1) for _ in range(n - 1)]
    slots = [_Slot(env, rooms, max_steps, emit, False) for env in envs]
    pending = iter(specs)
    try:
        first = np.zeros(n, dtype=bool)
        for i, slot in enumerate(slots):
            first[i] = _next_episode(slot, pending)
        last = [slot.obs for slot in slots]
        while any(slot.playing is not None for slot in slots):
            active = np.array([slot.playing is not None for slot in slots])
            actions, failed = _batch_actions(agent, _stack(last), first, active, n)
            first[:] = False
            for i in np.flatnonzero(active):
                slot = slots[i]
                if i in failed:
                    slot.fail(*failed[i])
                    ended = True
                else:
                    ended = slot.advance(actions[i])
                if ended:
                    first[i] = _next_episode(slot, pending)
                last[i] = slot.obs
    finally:
        for env in envs:
            env.close()


LOCKSTEP_SLOTS = 8  # episodes one worker steps together for agents that ask for pixels


def _next_episode(slot: _Slot, pending) -> bool:
    spec = next(pending, None)
    return spec is not None and slot.start(spec)


def _batch_actions(agent, obs, first, active, n) -> tuple[np.ndarray, dict[int, tuple[str, str]]]:
    """The agent's batch of actions, and the running episodes it failed (slot -> end and
    message). A batch of the wrong shape fails every running episode; a slot whose entry
    is not an action fails that episode alone (the engines' one rule for `act_batch`)."""
    failed: dict[int, tuple[str, str]] = {}
    try:
        actions = check_action_shape(agent.act_batch(obs, first.copy()), n)
    except BadAction as error:
        failed = {int(i): ("invalid_action", f"act_batch returned something else: {error}")
                  for i in np.flatnonzero(active)}
        actions = np.zeros(n, dtype=np.int64)
    except Exception as error:
        failed = {int(i): ("agent_error", _error_message(error)) for i in np.flatnonzero(active)}
        actions = np.zeros(n, dtype=np.int64)
    for i in np.flatnonzero(active & invalid_actions(actions)):
        failed.setdefault(int(i), ("invalid_action", _bad_action_message(int(actions[i]))))
    return actions, failed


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

    def step(self, agent, obs):
        """One step of every running episode; the observation of the next."""
        env = self.env
        active = np.array([r is not None for r in self.running])
        actions, failed = _batch_actions(agent, obs, self.first, active, self.n)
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
