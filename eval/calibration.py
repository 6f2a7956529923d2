"""How hard a set of episodes is for an agent that aims at nothing: the `random` agent's
success, run by the evaluation runner exactly as `cirn-mj eval --agent random` runs it
(`cirn-mj episodes stats` prints it beside the episodes' lengths)."""

from __future__ import annotations

import numpy as np

from cirn_mj.agents import make_agent
from cirn_mj.eval.runner import run_episodes, specs_for
from cirn_mj.nav.episodes import Episode


def random_policy_success(episodes: list[Episode], seed: int = 0, cache_directory=None,
                          max_steps: int | None = None) -> np.ndarray:
    """Success (bool per episode) of the `random` agent on `episodes`, run by the evaluation
    runner as `cirn-mj eval --agent random` runs it (evaluation lengths by default)."""
    specs = specs_for(episodes, "calibration", seed)
    records = run_episodes(make_agent("random", seed=seed), specs, max_steps=max_steps,
                           cache_directory=cache_directory)
    success = {r.id: r.success for r in records}
    return np.array([success[s.id] for s in specs], dtype=bool)


__all__ = ["random_policy_success"]
