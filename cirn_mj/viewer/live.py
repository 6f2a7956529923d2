"""Live mode: an agent runs a suite's episodes while the viewer shows each step as it happens.

The evaluation runner (`run_episodes`, one episode at a time, cached observations, or online
for agents that ask for pixels) calls back
after every step with the episode so far; the viewer follows it, paced to the panel's
"Steps per second" so that a person can watch. Finished episodes join the episode picker and
stay browsable while the run goes on. Untick "Follow the live episode" (or pick another
episode) to browse; the run then goes on at full speed.
"""

from __future__ import annotations

import math
import threading
import time
from dataclasses import replace

from cirn_mj.core.errors import CirnError
from cirn_mj.eval.records import EpisodeRecord
from cirn_mj.viewer.server import EpisodeViewer, start_server, stop_server, wait_until_interrupted

LIVE_GROUP = "test_class"  # the episodes of unseen classes: what a suite is about


def live_specs(suite, count: int):
    """`count` episodes of the suite's test group, taking room types in turn."""
    from cirn_mj.eval.evaluate import select_specs
    from cirn_mj.world.scene import load_scene

    per_room = math.ceil(count / max(len(suite.targets(LIVE_GROUP)), 1))
    specs = select_specs(suite, (LIVE_GROUP,), per_room)[LIVE_GROUP]
    rooms = {name: load_scene(name).room_type for name in {s.episode.scene for s in specs}}
    by_room: dict[str, list] = {}
    for spec in specs:
        by_room.setdefault(rooms[spec.episode.scene], []).append(spec)
    queues = list(by_room.values())
    turns = [q[k] for k in range(max(map(len, queues), default=0)) for q in queues if k < len(q)]
    return turns[:count]


class _Stopped(Exception):
    """Raised from the step callback to end the run early."""


class LiveRun:
    """Runs `agent` on `specs` and feeds the viewer; `run()` blocks until done or `stop()`."""

    def __init__(self, viewer: EpisodeViewer, agent, specs, suite, agent_name: str, pace: bool = True):
        from cirn_mj.eval.evaluate import agent_label

        self.viewer, self.agent, self.specs, self.suite = viewer, agent, specs, suite
        self.agent_label = agent_label(agent_name)
        self.pace = pace
        self.finished: list[EpisodeRecord] = []
        self._stop = threading.Event()
        self._last_step = 0.0

    def _labelled(self, record: EpisodeRecord) -> EpisodeRecord:
        return replace(record, suite=self.suite.name, agent=self.agent_label)

    def on_step(self, record: EpisodeRecord) -> None:
        if self._stop.is_set():
            raise _Stopped
        self.viewer.live_step(self._labelled(record))
        if self.pace and self.viewer.following():
            wait = 1.0 / max(float(self.viewer.g_speed.value), 1.0) - (time.perf_counter() - self._last_step)
            if wait > 0 and self._stop.wait(wait):
                raise _Stopped
        self._last_step = time.perf_counter()

    def on_result(self, record: EpisodeRecord) -> None:
        record = self._labelled(record)
        self.finished.append(record)
        self.viewer.add_record(record)
        self.viewer.set_live_status(f"live: {len(self.finished)} of {len(self.specs)} episodes done")

    def run(self) -> None:
        from cirn_mj.envs.sensors import needs_render
        from cirn_mj.eval.runner import agent_sensors, run_episodes

        # Agents that ask for pixels see them rendered online, as `cirn-mj eval` gives them.
        mode = "online" if needs_render(agent_sensors(self.agent)[0]) else "cached"
        self.viewer.set_live_status(f"live: running {len(self.specs)} episodes of {self.suite.name}")
        try:
            run_episodes(self.agent, self.specs, mode=mode, max_steps=self.suite.eval_steps,
                         on_result=self.on_result, on_step=self.on_step, engine="single")
        except _Stopped:
            return
        self.viewer.set_live_status(f"live: all {len(self.specs)} episodes done; pick one to replay")

    def stop(self) -> None:
        self._stop.set()


def serve_live(agent_name: str | None, suite_name: str | None, episodes: int, host: str, port: int,
               checkpoint: str | None = None) -> None:
    """`cirn-mj view --live`: bad names fail before the server starts."""
    from cirn_mj.agents import make_agent
    from cirn_mj.tasks import load_suite

    if not agent_name or not suite_name:
        raise CirnError("view --live needs --agent NAME and --suite NAME")
    if episodes < 1:
        raise CirnError(f"--episodes must be at least 1, got {episodes}")
    suite = load_suite(suite_name)
    agent = make_agent(agent_name, checkpoint=checkpoint, suite=suite, seed=suite.seed)
    from cirn_mj.eval.runner import agent_sensors

    agent_sensors(agent)  # a bad observation name or image size fails before the server starts
    specs = live_specs(suite, episodes)
    server = start_server(host, port)
    viewer = EpisodeViewer(server, [], live=True)
    run = LiveRun(viewer, agent, specs, suite, agent_name)
    thread = threading.Thread(target=run.run, name="cirn-mj-live", daemon=True)
    thread.start()
    print(f"cirn-mj view: {agent_name} live on {len(specs)} episodes of {suite.name} at "
          f"http://{host}:{port} (Ctrl-C to stop)", flush=True)
    try:
        wait_until_interrupted()
    finally:
        run.stop()
        thread.join(timeout=5)
        viewer.close()
        stop_server(server)
