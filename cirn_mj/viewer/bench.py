"""`cirn-mj bench-view`: how fast the viewer is, beside the online env on the same scene.

- `frames_per_s`: viewer frames of one episode (RGB render, detections from the navigation
  cache, the CIRN state), first time, one process; `rgb_per_s`: `SceneRenderer.render_rgb`
  alone on the same poses; `annotate_ms`: drawing the boxes of a frame;
- `online_env_steps_per_s`: `ObjectNavEnv(mode="online")` (a segmentation render and the
  detections per step) on the same actions, the rate the viewer is compared with;
- `video_frames_per_s`: `write_video` of the episode (frames, map, VP9/H.264 encoding);
- with a browser (headless Chromium, software WebGL): `open_panel_s` (page load until the
  panel shows the episode), `open_s` (until the canvas shows the room too),
  `slider_ms_median` / `slider_ms_max` (in the page, a key press on the timeline slider until
  the panel shows the new step, frames already rendered) and `server_step_ms` (the server's
  part of it: frame lookup, boxes, state, messages).

The episode is a seeded random walk of `steps` actions (no Done) from a free state.
"""

from __future__ import annotations

import statistics
import tempfile
import time
from pathlib import Path

import numpy as np

from cirn_mj.eval.records import EpisodeRecord

SEED = 0


def random_walk(scene: str, steps: int, seed: int = SEED) -> EpisodeRecord:
    """A record of `steps` random moves and turns (never Done) on `scene`."""
    from cirn_mj.nav.navcache import load_scene_cache
    from cirn_mj.spec.rules import DONE

    cache = load_scene_cache(scene)
    graph, rng = cache.graph, np.random.default_rng(seed)
    target = cache.scene.instances[0].cls
    state = graph.state_of(int(rng.integers(graph.n_cells)), int(rng.integers(8)), 0)
    states, actions = [state], []
    for _ in range(steps):
        action = int(rng.integers(0, DONE))
        state = int(graph.next_state[state, action])
        actions.append(action)
        states.append(state)
    return EpisodeRecord(id="bench-0000", scene=cache.scene.name, room_type=cache.scene.room_type,
                         target=target, start=tuple(graph.pose_of(states[0])), L=0,
                         actions=tuple(actions), states=tuple(states), success=False, P=len(actions),
                         spl=0.0, end="max_steps", suite="bench", agent="random-walk")


def _online_env_rate(record: EpisodeRecord) -> float:
    from cirn_mj.envs.env import ObjectNavEnv

    env = ObjectNavEnv(scenes=[record.scene], mode="online")
    try:
        options = {"scene": record.scene, "target": record.target, "start": list(record.start),
                   "max_steps": len(record.actions) + 1}
        env.reset(options=options)
        env.reset(options=options)  # the first reset builds the renderer: not timed
        start = time.perf_counter()
        for action in record.actions:
            env.step(action)
        return len(record.actions) / (time.perf_counter() - start)
    finally:
        env.close()


def _frame_rates(record: EpisodeRecord) -> dict:
    from cirn_mj.viewer.frames import FrameRenderer

    renderer = FrameRenderer()
    try:
        poses = renderer.poses(record)
        r = renderer.scene_renderer(record.scene)  # warm: context and scene built before timing
        r.render_rgb(poses[0])
        start = time.perf_counter()
        for pose in poses:
            r.render_rgb(pose)
        rgb = len(poses) / (time.perf_counter() - start)
        start = time.perf_counter()
        frames = renderer.render_all(record)
        per_frame = len(frames) / (time.perf_counter() - start)
        start = time.perf_counter()
        for f in frames:
            f.annotated()
        annotate_ms = 1000 * (time.perf_counter() - start) / len(frames)
    finally:
        renderer.close()
    return {"frames_per_s": per_frame, "rgb_per_s": rgb, "annotate_ms": annotate_ms}


def _video_rate(record: EpisodeRecord) -> dict:
    from cirn_mj.viewer.video import write_video

    with tempfile.TemporaryDirectory() as folder:
        start = time.perf_counter()
        _, codec = write_video(record, Path(folder) / "bench.mp4")
        return {"video_frames_per_s": (record.steps + 1) / (time.perf_counter() - start), "video_codec": codec}


def _browser_timings(record: EpisodeRecord, slider_steps: int = 20) -> dict:
    from cirn_mj.viewer import browser
    from cirn_mj.viewer.server import loopback_viewer

    with loopback_viewer([record]) as (viewer, url), browser.headless_chromium() as context:
        viewer.open(record)
        start = time.perf_counter()
        page = browser.open_viewer(context, url)
        page_s = time.perf_counter() - start
        browser.wait_for_scene(page)
        open_s = time.perf_counter() - start
        for future in viewer.frames.prefetch(record):
            future.result()
        in_page, server_ms = [], []
        for k in range(1, min(slider_steps, record.steps) + 1):
            in_page.append(browser.move_slider(page, "ArrowRight", k))
            server_ms.append(1000 * viewer.last_step_seconds)
    return {"open_panel_s": page_s, "open_s": open_s,
            "slider_ms_median": 1000 * statistics.median(in_page), "slider_ms_max": 1000 * max(in_page),
            "server_step_ms": statistics.mean(server_ms)}


def bench_view(scene: str = "living_room_test_00", steps: int = 200, browser: bool = True) -> dict:
    import os

    from cirn_mj.viewer.browser import browser_missing

    record = random_walk(scene, steps)
    result = {"scene": record.scene, "steps": steps, "cpus": os.cpu_count()}
    result.update(_frame_rates(record))
    result["online_env_steps_per_s"] = _online_env_rate(record)
    result["frames_vs_online_env"] = result["frames_per_s"] / result["online_env_steps_per_s"]
    result.update(_video_rate(record))
    if browser:
        why = browser_missing()
        if why:
            result["browser"] = f"skipped: {why}"
        else:
            result.update(_browser_timings(record))
    return result
