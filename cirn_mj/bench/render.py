"""How fast views are rendered into detections, against plain MuJoCo and the GL limit.

For the same poses of each scene, three paths are timed:

- `views_per_s`: `SceneRenderer.detect` (segment render, read-back, id decode, detections);
- `raw_views_per_s`: the obvious MuJoCo way, `mujoco.Renderer` with segmentation on,
  `update_scene(data, camera=...)` and `render()` per view (no detections at all);
- `limit_views_per_s`: `mjr_render` + `mjr_readPixels` alone on the prepared scene, the
  most any path through MuJoCo's renderer can do;

and `ratio = views_per_s / limit_views_per_s` says how much of the limit the fast path keeps.
The medians over scenes are reported.
"""

from __future__ import annotations

import os
import time
from collections.abc import Sequence

import mujoco
import numpy as np

from cirn_mj.bench import gl_machine, median
from cirn_mj.nav.navgraph import HORIZONS
from cirn_mj.render.sim import AGENT_CAMERA, AGENT_RADIUS, IMAGE_SIZE, Pose, SceneRenderer, set_pose
from cirn_mj.world.scene import Scene, load_scene


def bench_poses(scene: Scene, n: int, seed: int = 0) -> list[Pose]:
    """`n` deterministic poses inside the footprint: headings multiples of 45°, horizon 0/30."""
    rng = np.random.default_rng(seed)
    x0, y0, x1, y1 = scene.bounds
    margin = AGENT_RADIUS
    poses: list[Pose] = []
    while len(poses) < n:
        x = float(rng.uniform(x0 + margin, x1 - margin))
        y = float(rng.uniform(y0 + margin, y1 - margin))
        heading = 45.0 * int(rng.integers(8))
        horizon = HORIZONS[int(rng.integers(2))]
        if scene.contains(x, y):
            poses.append(Pose(x, y, heading, horizon))
    return poses


def _rate(n: int, seconds: float) -> float:
    return n / seconds if seconds > 0 else float("inf")


def time_limit(renderer: SceneRenderer, poses: Sequence[Pose]) -> float:
    """Seconds for the plain `mjr_render` + `mjr_readPixels` of `poses` into MuJoCo's own
    buffer, every geom drawn (camera vectors are prepared before the clock; one untimed view
    first, as for every path). The renderer's segmentation pass culls and draws into its own
    smaller buffer, so this is the plain MuJoCo baseline, no longer a lower bound for it."""
    r = renderer
    scn, con, rect, pixels, eyes = r._seg_scene, r._con, r._rect, r._pixels, r._eyes
    frames = [(p.camera_pos, p.forward, p.up) for p in poses]
    r._gl.make_current()
    mujoco.mjr_render(rect, scn, con)
    mujoco.mjr_readPixels(pixels, None, rect, con)
    start = time.perf_counter()
    for pos, forward, up in frames:
        for eye_pos, eye_forward, eye_up in eyes:
            eye_pos[:] = pos
            eye_forward[:] = forward
            eye_up[:] = up
        mujoco.mjr_render(rect, scn, con)
        mujoco.mjr_readPixels(pixels, None, rect, con)
    return time.perf_counter() - start


class _Paths:
    """The three ways to turn a pose into a view, each timed on its own clock."""

    def __init__(self, renderer: SceneRenderer, size: int):
        self.renderer = renderer
        self.raw = mujoco.Renderer(renderer.model, size, size)
        self.raw.enable_segmentation_rendering()
        self.seconds = {"fast": 0.0, "limit": 0.0, "raw": 0.0}

    # Each path makes its own GL context current before its clock starts: switching
    # contexts (which only the benchmark does, three paths in one process) costs
    # milliseconds on Mesa and would be charged to whichever path runs next.

    # ... and the first view after a switch is slow too (Mesa revalidates its state), so
    # each block starts with one untimed view of its first pose, for every path alike.

    def fast(self, poses: Sequence[Pose]) -> None:
        detect = self.renderer.detect
        self.renderer._gl.make_current()
        detect(poses[0])
        start = time.perf_counter()
        for pose in poses:
            detect(pose)
        self.seconds["fast"] += time.perf_counter() - start

    def limit(self, poses: Sequence[Pose]) -> None:
        self.seconds["limit"] += time_limit(self.renderer, poses)

    def raw_views(self, poses: Sequence[Pose]) -> None:
        """What a user of `mujoco.Renderer` would write: pose the agent, update, render."""
        model, data, raw = self.renderer.model, self.renderer.data, self.raw
        if raw._gl_context:
            raw._gl_context.make_current()
        set_pose(model, data, poses[0])
        raw.update_scene(data, camera=AGENT_CAMERA)
        raw.render()
        start = time.perf_counter()
        for pose in poses:
            set_pose(model, data, pose)
            raw.update_scene(data, camera=AGENT_CAMERA)
            raw.render()
        self.seconds["raw"] += time.perf_counter() - start

    def run(self, poses: Sequence[Pose]) -> None:
        self.fast(poses)
        self.limit(poses)
        self.raw_views(poses)

    def close(self) -> None:
        self.raw.close()


def _gl_renderer_name() -> str:
    try:
        from OpenGL import GL
        return GL.glGetString(GL.GL_RENDERER).decode()
    except Exception:  # PyOpenGL missing or no current context: the name is only a label
        return "unknown"


def bench_render(scenes: Sequence[Scene | str | os.PathLike], views_per_scene: int = 200,
                 size: int = IMAGE_SIZE, warmup: int = 10, block: int = 25) -> dict:
    """Views per second of the fast, raw and limit paths (medians over `scenes`)."""
    per_scene = []
    gl_name = "unknown"
    for item in scenes:
        scene = item if isinstance(item, Scene) else load_scene(item)
        poses = bench_poses(scene, views_per_scene)
        with SceneRenderer(scene, size) as renderer:
            gl_name = _gl_renderer_name()
            paths = _Paths(renderer, size)
            try:
                paths.run(poses[:warmup])
                paths.seconds = dict.fromkeys(paths.seconds, 0.0)
                # Blocks of poses take turns, so that a machine whose speed drifts (a shared
                # VM, frequency scaling) slows all three paths alike and the ratio holds.
                for k in range(0, len(poses), block):
                    paths.run(poses[k:k + block])
            finally:
                paths.close()
            n, seconds = len(poses), paths.seconds
            per_scene.append({"scene": scene.name, "geoms": int(renderer.model.ngeom),
                              "views_per_s": _rate(n, seconds["fast"]),
                              "raw_views_per_s": _rate(n, seconds["raw"]),
                              "limit_views_per_s": _rate(n, seconds["limit"])})
    if not per_scene:
        raise ValueError("bench_render needs at least one scene")

    result = {key: median(per_scene, key) for key in ("views_per_s", "raw_views_per_s", "limit_views_per_s")}
    result["ratio"] = median(per_scene, "views_per_s", over="limit_views_per_s")
    result.update({
        "size": size, "scenes": len(per_scene), "views_per_scene": views_per_scene,
        "geoms": int(median(per_scene, "geoms")),
        "per_scene": per_scene,
        "machine": gl_machine(gl_renderer=gl_name),
    })
    return result
