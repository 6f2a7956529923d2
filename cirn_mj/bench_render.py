"""How fast views are rendered into detections, against plain MuJoCo and the GL limit.

For the same poses of each scene, three paths are timed:

- `views_per_s`: `SceneRenderer.detect` (segment render, read-back, id decode, detections);
- `raw_views_per_s`: the obvious MuJoCo way, `mujoco.Renderer` with segmentation on,
  `update_scene(data, camera=...)` and `render()` per view (no detections at all);
- `limit_views_per_s`: `mjr_render` + `mjr_readPixels` alone on the prepared scene, the
  most any path through MuJoCo's renderer can do;

and `ratio = views_per_s / limit_views_per_s` says how much of the limit the fast path keeps.
The medians over scenes are reported. `write_synthetic_scene` makes a box room to benchmark
(and test) on when no generated scenes are at hand.
"""

from __future__ import annotations

import json
import os
import platform
import statistics
import time
from collections.abc import Sequence
from pathlib import Path

import mujoco
import numpy as np

from cirn_mj.navgraph import HORIZONS
from cirn_mj.scene import Scene, load_scene
from cirn_mj.sim import AGENT_CAMERA, AGENT_RADIUS, IMAGE_SIZE, Pose, SceneRenderer, set_pose
from cirn_mj.taxonomy import CLASS_ID, room_classes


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
    """Seconds for `mjr_render` + `mjr_readPixels` alone of `poses` (camera vectors are
    prepared before the clock; one untimed view first, as for every path)."""
    r = renderer
    scn, con, rect, pixels, eyes = r._seg_scene, r._con, r._rect, r._pixels, r._eyes
    frames = [(p.camera_pos, p.forward, p.up) for p in poses]
    r._gl.make_current()
    mujoco.mjr_render(rect, scn, con)
    mujoco.mjr_readPixels(pixels, None, rect, con)
    start = time.perf_counter()
    for pos, forward, up in frames:
        for eye in eyes:
            eye.pos[:] = pos
            eye.forward[:] = forward
            eye.up[:] = up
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

    def median(key: str) -> float:
        return float(statistics.median(s[key] for s in per_scene))

    result = {key: median(key) for key in ("views_per_s", "raw_views_per_s", "limit_views_per_s")}
    result["ratio"] = float(statistics.median(s["views_per_s"] / s["limit_views_per_s"]
                                              for s in per_scene))
    result.update({
        "size": size, "scenes": len(per_scene), "views_per_scene": views_per_scene,
        "geoms": int(statistics.median(s["geoms"] for s in per_scene)),
        "per_scene": per_scene,
        "machine": {"platform": platform.platform(), "cpu_count": os.cpu_count(),
                    "mujoco": mujoco.__version__,
                    "gl_backend": os.environ.get("MUJOCO_GL", "egl"), "gl_renderer": gl_name,
                    "lp_num_threads": os.environ.get("LP_NUM_THREADS")},
    })
    return result


# --- a synthetic scene, for benchmarks and tests before generated scenes exist -----------

_CUBE_OBJ = """# unit cube, centred at the origin
v -0.5 -0.5 -0.5
v 0.5 -0.5 -0.5
v 0.5 0.5 -0.5
v -0.5 0.5 -0.5
v -0.5 -0.5 0.5
v 0.5 -0.5 0.5
v 0.5 0.5 0.5
v -0.5 0.5 0.5
f 1 3 2
f 1 4 3
f 5 6 7
f 5 7 8
f 1 2 6
f 1 6 5
f 2 3 7
f 2 7 6
f 3 4 8
f 3 8 7
f 4 1 5
f 4 5 8
"""


def _fmt(values) -> str:
    return " ".join(f"{float(v):.6g}" for v in values)


BoxSpec = tuple[str, Sequence[float], Sequence[float]]  # class, centre xyz, half-sizes xyz


def write_synthetic_scene(directory: str | os.PathLike, name: str = "synthetic_room",
                          boxes: Sequence[BoxSpec] | None = None,
                          n_instances: int = 40, geoms_per_instance: int = 4,
                          room: tuple[float, float] = (4.0, 3.0), room_type: str = "kitchen",
                          seed: int = 0, with_mesh: bool = True) -> Path:
    """Write a box room `room` metres wide (x) and deep (y) as `<name>.xml` + `<name>.json`.

    `boxes`: (class, centre xyz, half-sizes xyz), one single-box instance each, for tests
    that need known geometry. Without it, `n_instances` random instances of
    `geoms_per_instance` primitives (boxes and cylinders) stand in the room. `with_mesh`
    adds one mesh instance so that `meshdir` resolution is exercised. Returns the xml path.
    """
    directory = Path(directory)
    (directory / "meshes").mkdir(parents=True, exist_ok=True)
    (directory / "meshes" / "cube.obj").write_text(_CUBE_OBJ)
    rng = np.random.default_rng(seed)
    w, d = room
    wall, height = 0.1, 2.5
    shell = [
        f'<geom name="floor" type="plane" size="{w} {d} 0.1" pos="{w / 2} {d / 2} 0" '
        'rgba="0.6 0.5 0.4 1"/>',
        f'<geom name="ceiling" type="box" size="{w / 2 + wall} {d / 2 + wall} {wall / 2}" '
        f'pos="{w / 2} {d / 2} {height + wall / 2}" rgba="0.9 0.9 0.9 1"/>',
    ]
    for k, (cx, cy, hx, hy) in enumerate([(w / 2, -wall / 2, w / 2 + wall, wall / 2),
                                          (w / 2, d + wall / 2, w / 2 + wall, wall / 2),
                                          (-wall / 2, d / 2, wall / 2, d / 2),
                                          (w + wall / 2, d / 2, wall / 2, d / 2)]):
        shell.append(f'<geom name="wall_{k}" type="box" size="{hx} {hy} {height / 2}" '
                     f'pos="{cx} {cy} {height / 2}" rgba="0.85 0.85 0.8 1"/>')

    bodies, records = [], []
    counter: dict[str, int] = {}

    def add_instance(cls: str, geoms: list[str], aabb, kind="fixture", support="floor"):
        index = counter.get(cls, 0)
        counter[cls] = index + 1
        body = f"{cls}_{index}"
        bodies.append(f'<body name="{body}">' + "".join(geoms) + "</body>")
        records.append({"body": body, "class": cls, "class_id": CLASS_ID[cls], "kind": kind,
                        "support": support, "aabb": [round(float(v), 6) for v in aabb]})

    if boxes is not None:
        for cls, centre, half in boxes:
            c, h = np.asarray(centre, float), np.asarray(half, float)
            add_instance(cls, [f'<geom type="box" pos="{_fmt(c)}" size="{_fmt(h)}" '
                               'rgba="0.8 0.2 0.2 1"/>'], np.concatenate([c - h, c + h]))
    else:
        classes = room_classes(room_type)
        for _ in range(n_instances):
            cls = classes[int(rng.integers(len(classes)))]
            cx, cy = rng.uniform(0.3, w - 0.3), rng.uniform(0.3, d - 0.3)
            geoms, lo, hi = [], np.full(3, np.inf), np.full(3, -np.inf)
            z = 0.0
            for _ in range(geoms_per_instance):  # a small stack of parts
                r, hz = rng.uniform(0.03, 0.15), rng.uniform(0.03, 0.2)
                gx, gy = cx + rng.uniform(-0.1, 0.1), cy + rng.uniform(-0.1, 0.1)
                rgba = _fmt([*rng.uniform(0.1, 0.9, 3), 1])
                kind = "box" if rng.random() < 0.6 else "cylinder"
                size = f"{r} {r} {hz}" if kind == "box" else f"{r} {hz}"
                geoms.append(f'<geom type="{kind}" size="{size}" pos="{gx} {gy} {z + hz}" '
                             f'rgba="{rgba}"/>')
                lo = np.minimum(lo, [gx - r, gy - r, z])
                hi = np.maximum(hi, [gx + r, gy + r, z + 2 * hz])
                z += 2 * hz
            add_instance(cls, geoms, np.concatenate([lo, hi]))
    if with_mesh:
        c, s = np.array([w - 0.3, d - 0.3, 0.1]), 0.2
        add_instance("Box", [f'<geom type="mesh" mesh="cube" pos="{_fmt(c)}" '
                             'rgba="0.2 0.3 0.8 1"/>'],
                     np.concatenate([c - s / 2, c + s / 2]), kind="small")

    xml = f"""<mujoco model="{name}">
  <compiler meshdir="meshes" angle="radian"/>
  <visual>
    <quality offsamples="0" numslices="12" numstacks="6"/>
    <global offwidth="{IMAGE_SIZE}" offheight="{IMAGE_SIZE}"/>
    <headlight ambient="0.4 0.4 0.4" diffuse="0.4 0.4 0.4"/>
  </visual>
  <asset><mesh name="cube" file="cube.obj" scale="0.2 0.2 0.2"/></asset>
  <worldbody>
    <light name="sun" pos="{w / 2} {d / 2} {height - 0.1}" dir="0 0 -1"/>
    {chr(10).join('    ' + g for g in shell).strip()}
    {chr(10).join('    ' + b for b in bodies).strip()}
  </worldbody>
</mujoco>
"""
    manifest = {"format": 1, "generator_version": "synthetic", "name": name,
                "room_type": room_type, "seed": seed, "split": "train",
                "footprint": [[0, 0], [w, 0], [w, d], [0, d]], "bounds": [0, 0, w, d],
                "instances": records}
    xml_path = directory / f"{name}.xml"
    xml_path.write_text(xml)
    xml_path.with_suffix(".json").write_text(json.dumps(manifest, indent=1))
    return xml_path


def main() -> None:  # python -m cirn_mj.bench_render [scene ...]
    import sys
    import tempfile
    names = sys.argv[1:]
    with tempfile.TemporaryDirectory() as tmp:
        if not names:
            names = [str(write_synthetic_scene(tmp, f"synthetic_{i}", seed=i)) for i in range(3)]
        print(json.dumps(bench_render(names), indent=1))


if __name__ == "__main__":
    main()
