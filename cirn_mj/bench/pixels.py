"""How fast agents that see pixels run (issue 32), part of `cirn-mj bench env`.

- `rgbd_steps_per_s`: `ObjectNavEnv(mode="online", observations=("rgb", "depth", "pose"),
  image_size=128)` stepping random actions (no Done) in one process, scene by scene.
- `rgbd_floor_per_s`: the renders those steps cannot do without, of the same views, in
  blocks taking turns with the env's so that a drifting machine slows both alike: the
  detections' segmentation pass (`SceneRenderer.detect`, 300 px) and the colour pass with
  its depth (`render_rgbd`, 128 px). `rgbd_ratio` = env steps / floor views (target >= 0.8):
  what the env adds on top of rendering.
- `rgbd_eval_steps_per_s`: `cirn-mj eval --mode online` of a random agent that asks for
  the same sensors at 128 px, on zs-18-4's episodes, with one worker and with two
  (`rgbd_eval_workers_ratio`, target >= 1.7): env steps over the wall time of the whole
  evaluation (workers' start included).
"""

from __future__ import annotations

import json
import tempfile
import time
from pathlib import Path

import numpy as np

from cirn_mj.bench import median
from cirn_mj.envs.env import ObjectNavEnv
from cirn_mj.render.sim import Pose
from cirn_mj.spec.rules import DONE

SIZE = 128
SENSORS = ("rgb", "depth", "pose")
BLOCK = 25


class RandomSightedAgent:
    """Random actions without Done, asking for rgb, depth and pose at 128 px (the bench's
    agent: its episodes run to their step limit)."""

    observations = SENSORS
    image_size = SIZE

    def __init__(self, seed: int = 0):
        self._rng = np.random.default_rng(seed)

    def reset(self, task) -> None:
        self._rng = np.random.default_rng(task.seed)

    def act(self, observation) -> int:
        return int(self._rng.integers(0, DONE))

    def act_batch(self, observations, first) -> np.ndarray:
        return self._rng.integers(0, DONE, size=len(first))


def _floor(env: ObjectNavEnv, scene: str, poses: list[Pose]) -> float:
    renderer = env._renderer(scene)
    start = time.perf_counter()
    for pose in poses:
        renderer.detect(pose)
        renderer.render_rgbd(pose)
    return time.perf_counter() - start


def rgbd_env_rates(scenes: list[str], actions: np.ndarray) -> dict:
    """The env with pixels against its render floor, scene by scene (medians)."""
    env = ObjectNavEnv(scenes=scenes, mode="online", max_steps=10 ** 9, observations=SENSORS,
                       image_size=SIZE)
    rows = []
    try:
        for scene in scenes:
            env.reset(seed=0, options={"scene": scene})
            for a in actions[:5]:  # warm up: renderer, tables
                env.step(int(a))
            t_env = t_floor = 0.0
            for k in range(0, len(actions), BLOCK):
                poses = []
                start = time.perf_counter()
                for a in actions[k:k + BLOCK]:
                    poses.append(env.step(int(a))[4]["pose"])
                t_env += time.perf_counter() - start
                t_floor += _floor(env, scene, [Pose(*p) for p in poses])
            rows.append({"env": len(actions) / t_env, "floor": len(actions) / t_floor})
    finally:
        env.close()
    return {"rgbd_steps_per_s": median(rows, "env"), "rgbd_floor_per_s": median(rows, "floor"),
            "rgbd_ratio": median(rows, "env", over="floor"), "rgbd_image_size": SIZE}


def rgbd_eval_rates(episodes_per_room: int = 30, suite: str = "zs-18-4") -> dict:
    """`evaluate` of `RandomSightedAgent` online with one worker, then two: steps a second."""
    from cirn_mj.eval.evaluate import EvalRequest, evaluate

    rates = {}
    for workers in (1, 2):
        with tempfile.TemporaryDirectory() as out:
            request = EvalRequest(suite=suite, agent=f"{__name__}:RandomSightedAgent",
                                  mode="online", workers=workers, episodes=episodes_per_room)
            start = time.perf_counter()
            evaluate(request, out=out, progress=False)
            seconds = time.perf_counter() - start
            steps = sum(len(json.loads(line)["actions"]) for path in Path(out).rglob("episodes.jsonl")
                        for line in path.read_text().splitlines())
        rates[workers] = steps / seconds
    return {"rgbd_eval_steps_per_s": rates[2], "rgbd_eval_steps_per_s_1_worker": rates[1],
            "rgbd_eval_workers_ratio": rates[2] / rates[1],
            "rgbd_eval_episodes_per_room": episodes_per_room}
