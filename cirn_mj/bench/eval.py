"""How fast evaluation runs: agents on a suite's committed episodes, in cached mode.

`eval_agent_steps_per_s` per agent: env steps per second of the whole runner (env, the
agent's state building and network, bookkeeping): random one by one, CIRN batched.
`cached_env_steps_per_s`: `ObjectNavEnv` in cached mode stepping random actions on the same
scenes, in the same run — the single env with no agent at all. `suite_seconds`: CIRN on the
suite's test-class and train-class episodes (about 2,000), the issue's one-minute target.
"""

from __future__ import annotations

import time

import numpy as np

from cirn_mj.eval.runner import run_episodes, specs_for


def bench_eval(suite: str = "zs-18-4", episodes: int = 1000) -> dict:
    from cirn_mj.agents import make_agent
    from cirn_mj.agents.learned import shipped_checkpoint
    from cirn_mj.core.provenance import machine
    from cirn_mj.envs.env import ObjectNavEnv
    from cirn_mj.scenegen.prepare import prepare_scenes
    from cirn_mj.tasks import load_suite

    s = load_suite(suite)
    specs = []
    for group in ("test_class", "train_class"):
        specs += specs_for(s.episodes(group), group, s.seed)
    prepare_scenes(sorted({x.episode.scene for x in specs}), progress=False)
    subset = specs[:: max(1, len(specs) // episodes)][:episodes]
    out = {"suite": suite, "episodes": len(subset), "machine": machine()}
    has_cirn = shipped_checkpoint("cirn", suite).is_file()
    agents = {"random": make_agent("random", seed=0),
              "cirn": make_agent("cirn", suite=s) if has_cirn else make_agent("cirn")}
    out["cirn_checkpoint"] = "shipped" if has_cirn else "untrained (no shipped checkpoint)"
    rates = {}
    for name, agent in agents.items():
        run_episodes(agent, subset[:20], max_steps=s.eval_steps)  # warm up: caches, tables
        start = time.perf_counter()
        results = run_episodes(agent, subset, max_steps=s.eval_steps)
        seconds = time.perf_counter() - start
        rates[name] = sum(r.P for r in results) / seconds
    out["eval_agent_steps_per_s"] = rates
    env = ObjectNavEnv(scenes=sorted({x.episode.scene for x in subset}), mode="cached", max_steps=10 ** 9)
    rng = np.random.default_rng(0)
    steps, start = 0, time.perf_counter()
    for x in subset[:200]:
        env.reset(options={"scene": x.episode.scene, "target": x.episode.target, "start": x.episode.start})
        for a in rng.integers(0, 5, size=100):  # no Done: whole episodes of steps
            env.step(int(a))
        steps += 100
    out["cached_env_steps_per_s"] = steps / (time.perf_counter() - start)
    start = time.perf_counter()
    run_episodes(agents["cirn"], specs, max_steps=s.eval_steps)
    out["suite_seconds"] = time.perf_counter() - start
    out["suite_episodes"] = len(specs)
    return out
