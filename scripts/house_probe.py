"""A first look at agents in houses, before the house suites exist (issue 33, item 4).

    python scripts/house_probe.py [--houses 10] [--episodes 60] [--steps 500]

Draws episodes in the `houses` set's val houses (generated first if missing) the way
`ObjectNavEnv` draws them, with the `not-visible` start rule (the target out of view at the
start), and runs `approach` and `random` (cached) and `frontier` (online, it sees pixels) on
them with a budget of `--steps` actions. Prints SR and SPL per agent. Val houses only: no
test house is looked at.
"""

from __future__ import annotations

import argparse
import time

import numpy as np

from cirn_mj.agents import make_agent
from cirn_mj.envs.env import ObjectNavEnv
from cirn_mj.envs.sensors import needs_render
from cirn_mj.eval.runner import agent_sensors, run_episodes, specs_for
from cirn_mj.nav.episodes import Episode
from cirn_mj.scenegen.prepare import prepare_scenes


def drawn_episodes(houses: list[str], count: int) -> list[Episode]:
    env = ObjectNavEnv(houses, mode="cached", start_rule="not-visible")
    episodes = []
    try:
        for k in range(count):
            _, info = env.reset(seed=k, options={"scene": houses[k % len(houses)]})
            episodes.append(Episode(info["scene"], info["target"],
                                    tuple(float(v) for v in info["pose"]), int(info["optimal_length"])))
    finally:
        env.close()
    return episodes


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--houses", type=int, default=10)
    parser.add_argument("--episodes", type=int, default=60)
    parser.add_argument("--steps", type=int, default=500)
    args = parser.parse_args()
    houses = [f"house_h100_val_{k:02d}" for k in range(args.houses)]
    prepare_scenes(houses)
    episodes = drawn_episodes(houses, args.episodes)
    specs = specs_for(episodes, "house", 0)
    lengths = [e.optimal_length for e in episodes]
    print(f"{len(episodes)} episodes in {len(houses)} val houses; L mean {np.mean(lengths):.1f}, "
          f"median {np.median(lengths):.0f}; budget {args.steps} actions")
    for name in ("random", "approach", "frontier"):
        agent = make_agent(name)
        mode = "online" if needs_render(agent_sensors(agent)[0]) else "cached"
        start = time.perf_counter()
        records = run_episodes(agent, specs, mode=mode, max_steps=args.steps)
        sr = 100 * np.mean([r.success for r in records])
        spl = 100 * np.mean([r.success * r.L / max(r.L, len(r.actions)) for r in records])
        print(f"{name:9s} SR {sr:5.1f}  SPL {spl:5.1f}  ({mode}, {time.perf_counter() - start:.0f} s)")


if __name__ == "__main__":
    main()
