"""How fast the environment steps: online (MuJoCo renders each step), cached, vectorised.

For each scene, a fixed random action sequence (no Done, so episodes run on) is stepped in
online mode, and, block by block in turn, the views it visited are rendered again with
`mjr_render` + `mjr_readPixels` alone (`limit_render_per_s`, as in `bench render`);
`online_ratio` is the online rate over that limit. The same sequence is stepped in cached mode, and a
vectorised env of 4096 episodes over all the scenes steps random actions. Cache build
time and size are read from the caches (built first where missing). Medians over scenes.

The motion models (issue 14) step the same sequence online under `grid`, `noisy` and
`physics` motion, block by block in turn; `physics_ratio` and `noisy_motion_ratio` are their
rates over the online grid env's, and `physics_sim_ms_per_action` is the simulation's share
(the mover alone, no rendering) of a physics action.

Agents that see pixels (issue 32): `rgbd_*`, measured by `cirn_mj.bench.pixels`.
"""

from __future__ import annotations

import time

import numpy as np

from cirn_mj.bench import gl_machine, median
from cirn_mj.bench.pixels import rgbd_env_rates, rgbd_eval_rates
from cirn_mj.bench.render import time_limit
from cirn_mj.envs.env import ObjectNavEnv
from cirn_mj.envs.vector_env import VectorObjectNavEnv
from cirn_mj.nav.navcache import load_scene_cache
from cirn_mj.render.sim import Pose
from cirn_mj.scenegen.prepare import prepare_scenes
from cirn_mj.spec.rules import DONE

VECTOR_ENVS = 4096
BLOCK = 25


def _run(env: ObjectNavEnv, scene: str, actions: np.ndarray) -> tuple[float, list[int]]:
    env.reset(seed=0, options={"scene": scene})
    states = []
    start = time.perf_counter()
    for a in actions:
        _, _, terminated, truncated, info = env.step(int(a))
        states.append(info["state"])
        if terminated or truncated:
            env.reset(seed=len(states), options={"scene": scene})
    return time.perf_counter() - start, states


def _steps(env: ObjectNavEnv, actions: np.ndarray) -> tuple[float, list[int]]:
    """Seconds for `actions` in a running episode (no Done, no truncation), and the states."""
    states = []
    start = time.perf_counter()
    for a in actions:
        states.append(env.step(int(a))[4]["state"])
    return time.perf_counter() - start, states


def _limit(env: ObjectNavEnv, scene: str, states: list[int]) -> float:
    graph = env.scene_cache(scene).graph
    return time_limit(env._renderer(scene), [Pose(*graph.pose_of(s)) for s in states])


NOISY_PERCEPTION = "noisy:3"


def _vector_rate(scenes, perception: str, actions: np.ndarray, seed: int) -> float:
    """Env steps per second of a vector env stepping `actions` (after one warm-up step)."""
    vector = VectorObjectNavEnv(scenes, actions.shape[1], max_steps=30, seed=seed, perception=perception)
    vector.reset()
    vector.step(actions[0])
    start = time.perf_counter()
    for a in actions:
        vector.step(a)
    return actions.size / (time.perf_counter() - start)


MOTIONS = ("grid", "noisy", "physics")


def _motion_rates(scenes: list[str], actions: np.ndarray) -> dict:
    """Online actions per second under each motion model, in alternating blocks, and the
    physics simulation's own milliseconds per action."""
    from cirn_mj.robustness.physics import PhysicsMover

    envs = {m: ObjectNavEnv(scenes=scenes, mode="online", max_steps=10 ** 9, motion=m) for m in MOTIONS}
    seconds = dict.fromkeys(MOTIONS, 0.0)
    sim_seconds = 0.0
    try:
        for scene in scenes:
            for env in envs.values():
                env.reset(seed=0, options={"scene": scene})
                _steps(env, actions[:5])  # warm up: renderer, mover
            for k in range(0, len(actions), BLOCK):
                for motion, env in envs.items():
                    seconds[motion] += _steps(env, actions[k:k + BLOCK])[0]
            cache = envs["physics"].scene_cache(scene)
            mover = PhysicsMover(cache.scene, 16)
            try:
                mover.reset(Pose(*cache.graph.pose_of(0)), 0)
                start = time.perf_counter()
                for step, a in enumerate(actions, 1):
                    mover.step(int(a), step)
                sim_seconds += time.perf_counter() - start
            finally:
                mover.close()
    finally:
        for env in envs.values():
            env.close()
    n = len(actions) * len(scenes)
    rate = {m: n / seconds[m] for m in MOTIONS}
    return {"online_grid_actions_per_s": rate["grid"],
            "noisy_motion_actions_per_s": rate["noisy"],
            "noisy_motion_ratio": rate["noisy"] / rate["grid"],
            "physics_actions_per_s": rate["physics"],
            "physics_ratio": rate["physics"] / rate["grid"],  # target >= 0.5 (issue 14)
            "physics_sim_ms_per_action": 1000 * sim_seconds / n,
            "online_grid_ms_per_action": 1000 / rate["grid"]}


def bench_env(scenes: list[str], steps_per_scene: int = 200, vector_steps: int = 100,
              seed: int = 0) -> dict:
    prepare_scenes(scenes, progress=False)
    rng = np.random.default_rng(seed)
    online = ObjectNavEnv(scenes=scenes, mode="online", max_steps=10 ** 9)
    cached = ObjectNavEnv(scenes=scenes, mode="cached", max_steps=10 ** 9)
    per_scene = []
    try:
        for scene in scenes:
            actions = rng.integers(0, DONE, size=steps_per_scene)
            _run(online, scene, actions[:10])  # warm up: renderer, tables
            # Online steps and the limit take turns in blocks over the same views, so that a
            # machine whose speed drifts slows both alike.
            t_online = t_limit = 0.0
            states: list[int] = []
            online.reset(seed=0, options={"scene": scene})
            for k in range(0, steps_per_scene, BLOCK):
                seconds, block_states = _steps(online, actions[k:k + BLOCK])
                t_online += seconds
                t_limit += _limit(online, scene, block_states)
                states += block_states
            _run(cached, scene, actions[:10])
            t_cached, _ = _run(cached, scene, actions)
            cache = load_scene_cache(scene)
            per_scene.append({"scene": scene, "online_steps_per_s": steps_per_scene / t_online,
                              "limit_render_per_s": steps_per_scene / t_limit,
                              "cached_steps_per_s": steps_per_scene / t_cached,
                              "cache_build_s": cache.build_seconds, "states": cache.graph.n_states})
    finally:
        online.close()
    all_actions = rng.integers(0, 6, size=(vector_steps, VECTOR_ENVS))
    # Clean and noisy perception in alternating blocks, so that both see the same machine.
    rates: dict[str, list[float]] = {"gt": [], NOISY_PERCEPTION: []}
    for _ in range(2):
        for perception in rates:
            rates[perception].append(_vector_rate(scenes, perception, all_actions, seed))
    vector_rate, noisy_rate = max(rates["gt"]), max(rates[NOISY_PERCEPTION])
    motion = _motion_rates(scenes, np.random.default_rng(seed + 1).integers(0, DONE, size=steps_per_scene))
    pixel_actions = np.random.default_rng(seed + 2).integers(0, DONE, size=steps_per_scene)
    pixels = {**rgbd_env_rates(scenes, pixel_actions), **rgbd_eval_rates()}

    return {
        "online_steps_per_s": median(per_scene, "online_steps_per_s"),
        "limit_render_per_s": median(per_scene, "limit_render_per_s"),
        "online_ratio": median(per_scene, "online_steps_per_s", over="limit_render_per_s"),
        "cached_steps_per_s": median(per_scene, "cached_steps_per_s"),
        "vector_steps_per_s": vector_rate,
        "vector_noisy_steps_per_s": noisy_rate,
        "vector_noisy_ratio": noisy_rate / vector_rate,  # target >= 0.8 (issue 14)
        # what the noise adds to an env step, in absolute terms (a training env step is ~50 us);
        # negative where the noisy path, which reads the table in place, beats the clean gather
        "vector_noise_ns_per_step": 1e9 * (1 / noisy_rate - 1 / vector_rate),
        "vector_noisy_perception": NOISY_PERCEPTION,
        "vector_envs": VECTOR_ENVS,
        **motion,
        **pixels,
        "cache_build_s_per_scene": median(per_scene, "cache_build_s"),
        "states_per_scene": median(per_scene, "states"),
        "scenes": len(per_scene), "steps_per_scene": steps_per_scene,
        "per_scene": per_scene,
        "machine": gl_machine(),
    }
